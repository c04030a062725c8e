// The blur-amount what-if (effects.aperture_scale, effects.shutter_scale): a trace's frames with
// a scaled lens and a scaled shutter, so a sweep can ask how shading and cache needs grow with the
// blur without building a trace per blur amount.
#pragma once

#include "traces/format/trace.hpp"

namespace blursim::pipeline {

// Scales every frame of `trace` in place. The shutter is scaled about its middle: each vertex's
// shutter-end positions become p(½ ∓ s/2) of its linear clip-space motion, so a scale of 1 keeps
// the trace as it is and 0 freezes it at mid-shutter (and the frame no longer has motion). The
// lens radius is multiplied by the aperture scale (0: a pinhole, the frame no longer has
// defocus). Scales of exactly 1 leave the trace untouched, bit for bit.
void scale_blur(traces::Trace& trace, double aperture_scale, double shutter_scale);

}  // namespace blursim::pipeline

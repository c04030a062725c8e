// The run config (and the trace, where a key defers to it) as the settings the models take:
// the one place where config values are translated for models/.
#pragma once

#include <cstdint>

#include "models/geometry/triangle5d.hpp"
#include "models/raster/sample_pattern.hpp"
#include "models/resolve/pixel_filter.hpp"
#include "models/shading/shading_grid_registry.hpp"
#include "sim/config/run_config.hpp"
#include "traces/format/trace.hpp"

namespace blursim::pipeline {

// Which effects the frame simulates (MODEL.md §10): `auto` follows what the frame carries.
geometry::EffectSwitches effect_switches(const config::RunConfig& c, const traces::Frame& f);

// The sample pattern of `spp` samples per pixel. sampling.shutter_shape / aperture_shape
// `scene` take the trace's shape and taper; a named shape uses sampling.*_taper.
raster::PatternSettings pattern_settings(const config::RunConfig& c, const traces::Frame& f,
                                         std::uint32_t spp);

resolve::PixelFilterSpec filter_spec(const config::RunConfig& c);

// What the frame's shading grid is built from (shading_grid_registry.hpp).
shading::GridFrameSettings grid_frame_settings(const config::RunConfig& c, const traces::Frame& f,
                                               geometry::Viewport viewport, bool defocus);

}  // namespace blursim::pipeline

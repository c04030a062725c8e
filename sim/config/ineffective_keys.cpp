// The table of keys that can be given and do nothing, and the warnings it gives (see the header).
#include "sim/config/ineffective_keys.hpp"

#include <array>
#include <ostream>

#include "models/shading/shading_grid_registry.hpp"

namespace blursim::config {
namespace {

bool supersample(const RunConfig& c) {
  return c.shading.mode == shading::kSupersampleMode;
}
// The modes that run the AAS setup (CPS and texture space choose their cells from its bounds).
bool not_aas(const RunConfig& c) {
  return c.shading.mode != "aas" && c.shading.mode != "aas_split" && c.shading.mode != "cps" &&
         c.shading.mode != "texture_space";
}
bool functional(const RunConfig& c) {
  return c.timing.mode == TimingMode::functional;
}

constexpr std::string_view kNoCache =
    "shading.mode is supersample, which shades every sample and has no memoization cache";
constexpr std::string_view kCacheModes =
    "it counts with shading.mode ds, aas, aas_split, cps or texture_space";
// The rate keys (triangles, tests, lookups, samples per cycle; setup costs; shader cores and
// lanes) also give cycles.estimate in functional mode, so only these are idle there.
constexpr std::string_view kFunctional =
    "timing.mode is functional: no timed model is built, and only the timing rates feed "
    "cycles.estimate";
constexpr std::string_view kCycle = "it counts with timing.mode: cycle";
constexpr std::string_view kNoTimeline = "timing.timeline is false: no timeline.json is written";
constexpr std::string_view kTimeline = "it counts with timing.timeline: true";
constexpr std::string_view kNotAas =
    "shading.mode is none of aas, aas_split, cps and texture_space";
constexpr std::string_view kAas =
    "it counts with shading.mode aas, aas_split, cps or texture_space";

constexpr std::array kRules = {
    IneffectiveRule{"effects.aperture_scale",
                    [](const RunConfig& c) { return c.effects.defocus == EffectMode::off; },
                    "effects.defocus is off, so every sample looks through the lens centre",
                    "it counts with effects.defocus auto or on"},
    IneffectiveRule{"effects.shutter_scale",
                    [](const RunConfig& c) { return c.effects.motion == EffectMode::off; },
                    "effects.motion is off, so every sample is at shading.t_ref",
                    "it counts with effects.motion auto or on"},
    IneffectiveRule{"sampling.shutter_taper",
                    [](const RunConfig& c) {
                      return c.sampling.shutter_shape != traces::ShutterShape::tapered_box;
                    },
                    "sampling.shutter_shape is not tapered_box (scene takes the trace's own "
                    "taper, box has none)",
                    "it counts with sampling.shutter_shape: tapered_box"},
    IneffectiveRule{"sampling.aperture_taper",
                    [](const RunConfig& c) {
                      return c.sampling.aperture_shape != traces::ApertureShape::tapered_disk;
                    },
                    "sampling.aperture_shape is not tapered_disk (scene takes the trace's own "
                    "taper, disk has none)",
                    "it counts with sampling.aperture_shape: tapered_disk"},
    IneffectiveRule{"shading.ds_spacing", [](const RunConfig& c) { return c.shading.mode != "ds"; },
                    "shading.mode is not ds", "it counts with shading.mode: ds"},
    IneffectiveRule{"aas.epsilon", not_aas, kNotAas, kAas},
    IneffectiveRule{"aas.max_spacing", not_aas, kNotAas, kAas},
    IneffectiveRule{"aas.direction", not_aas, kNotAas, kAas},
    IneffectiveRule{"aas.origin", not_aas, kNotAas, kAas},
    IneffectiveRule{"aas.split_px",
                    [](const RunConfig& c) { return c.shading.mode != "aas_split"; },
                    "shading.mode is not aas_split, so no primitive is cut into sub-triangles",
                    "it counts with shading.mode: aas_split"},
    IneffectiveRule{"cache.capacity_quads", supersample, kNoCache, kCacheModes},
    IneffectiveRule{"cache.ways", supersample, kNoCache, kCacheModes},
    IneffectiveRule{"cache.policy", supersample, kNoCache, kCacheModes},
    IneffectiveRule{"cache.across_frames", supersample, kNoCache, kCacheModes},
    IneffectiveRule{"cache.unit_tile_px",
                    [](const RunConfig& c) {
                      return c.cache.raster_units == 1 && c.raster.sort == RasterSort::last;
                    },
                    "cache.raster_units is 1, so one unit owns every tile, and raster.sort is "
                    "last, so no bins",
                    "it counts with cache.raster_units above 1 or raster.sort: middle"},
    IneffectiveRule{"timing.clock_mhz", functional, kFunctional, kCycle},
    IneffectiveRule{"timing.mapper.hit_latency", functional, kFunctional, kCycle},
    IneffectiveRule{"timing.mapper.pending_limit", functional, kFunctional, kCycle},
    IneffectiveRule{"timing.setup.aas_on", not_aas, kNotAas, kAas},
    IneffectiveRule{"timing.setup.alu_width",
                    [](const RunConfig& c) {
                      return not_aas(c) || c.timing.aas_setup_on != AasSetupUnit::setup_alu;
                    },
                    "no AAS setup runs on the setup unit's ALU (timing.setup.aas_on is "
                    "shader_array, or shading.mode is none of aas, aas_split, cps and "
                    "texture_space)",
                    "it counts with timing.setup.aas_on: setup_alu and shading.mode aas, "
                    "aas_split, cps or texture_space"},
    IneffectiveRule{"timing.shader.latency", functional, kFunctional, kCycle},
    IneffectiveRule{"timing.shader.quads_in_flight", functional, kFunctional, kCycle},
    IneffectiveRule{"timing.fifo.ia_setup", functional, kFunctional, kCycle},
    IneffectiveRule{"timing.fifo.setup_raster", functional, kFunctional, kCycle},
    IneffectiveRule{"timing.fifo.raster_depth", functional, kFunctional, kCycle},
    IneffectiveRule{"timing.fifo.depth_mapper", functional, kFunctional, kCycle},
    IneffectiveRule{"timing.fifo.setup_shader", functional, kFunctional, kCycle},
    IneffectiveRule{"timing.fifo.mapper_shader", functional, kFunctional, kCycle},
    IneffectiveRule{"timing.fifo.mapper_rop", functional, kFunctional, kCycle},
    IneffectiveRule{"timing.fifo.latency", functional, kFunctional, kCycle},
    IneffectiveRule{"timing.timeline", functional, kFunctional, kCycle},
    IneffectiveRule{"timing.timeline_start", functional, kFunctional, kCycle},
    IneffectiveRule{"timing.timeline_end", functional, kFunctional, kCycle},
    IneffectiveRule{"timing.timeline_start", [](const RunConfig& c) { return !c.timing.timeline; },
                    kNoTimeline, kTimeline},
    IneffectiveRule{"timing.timeline_end", [](const RunConfig& c) { return !c.timing.timeline; },
                    kNoTimeline, kTimeline},
};

}  // namespace

std::span<const IneffectiveRule> ineffective_rules() {
  return kRules;
}

std::vector<KeyWarning> ineffective_keys(const RunConfig& config, const FlatValues& given) {
  std::vector<KeyWarning> out;
  for (const auto& rule : kRules) {
    const auto it = given.find(std::string(rule.key));
    if (it == given.end() || !rule.idle(config)) continue;
    bool reported = false;  // a key idle for two reasons is reported once, by its first rule
    for (const auto& w : out) reported = reported || w.key == rule.key;
    if (reported) continue;
    out.push_back({std::string(rule.key), it->second.where,
                   "`" + std::string(rule.key) + "` has no effect: " + std::string(rule.why) +
                       "; " + std::string(rule.fix)});
  }
  return out;
}

void report_warnings(const std::vector<KeyWarning>& warnings, bool strict, std::ostream& err,
                     ExitCode code) {
  if (warnings.empty()) return;
  if (!strict) {
    for (const auto& w : warnings) err << "blursim: warning: " << w.str() << '\n';
    return;
  }
  std::string msg = "--strict: " + std::to_string(warnings.size()) +
                    (warnings.size() == 1 ? " key has" : " keys have") +
                    " no effect where it is set (remove it, or set what would make it count):";
  for (const auto& w : warnings) msg += "\n  " + w.str();
  throw UserError(code, msg);
}

}  // namespace blursim::config

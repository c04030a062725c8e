#include "sim/pipeline/functional_pipeline.hpp"

#include <algorithm>
#include <limits>
#include <memory>
#include <optional>
#include <string>

#include "models/common/errors.hpp"
#include "sim/config/shared_raster.hpp"
#include "sim/pipeline/memory_estimate.hpp"
#include "sim/pipeline/model_settings.hpp"
#include "sim/pipeline/raster_loop.hpp"
#include "sim/pipeline/sample_buffers.hpp"
#include "sim/pipeline/shading_mapper.hpp"
#include "sim/pipeline/streamed_resolve.hpp"
#include "sim/pipeline/variant_resolve.hpp"

namespace blursim::pipeline {
namespace {

// The shading groups of a run and its variants (config::shading_leaders): group 0 is the main
// run's; each variant that shades unlike every run before it leads a group of its own.
struct Groups {
  std::vector<std::uint32_t> of;  // per run (0: the main run, 1 + v: variant v)
  std::vector<bool> leads;        // per run
  std::uint32_t count = 0;
};

Groups shading_groups(const config::RunConfig& config, std::span<const RunVariant> variants) {
  std::vector<const config::RunConfig*> runs = {&config};
  for (const RunVariant& v : variants) runs.push_back(v.config);
  const std::vector<std::size_t> leader = config::shading_leaders(runs);
  Groups groups;
  groups.of.resize(runs.size());
  groups.leads.resize(runs.size());
  for (std::size_t r = 0; r < runs.size(); ++r) {
    groups.leads[r] = leader[r] == r;
    groups.of[r] = groups.leads[r] ? groups.count++ : groups.of[leader[r]];
  }
  return groups;
}

// The stacks of a group's stackable variants (stackable_caches; its leader keeps caches of its
// own) that keep their caches across frames as the first of them does (the others keep their own
// MemoCaches), and each one's level in them.
struct StackPlan {
  std::optional<config::CacheAcrossFrames> across_frames;  // none: no stacked variant
  std::vector<std::uint32_t> capacities;                   // ascending, distinct
  std::vector<std::optional<std::uint32_t>> level;         // per variant (of any group)
};

StackPlan plan_stacks(std::span<const RunVariant> variants, const Groups& groups,
                      std::uint32_t group) {
  StackPlan plan;
  plan.level.resize(variants.size());
  const auto member = [&](std::size_t v) {
    return groups.of[1 + v] == group && !groups.leads[1 + v] &&
           stackable_caches(*variants[v].config);
  };
  for (std::size_t v = 0; v < variants.size(); ++v)
    if (member(v)) {
      plan.across_frames = variants[v].config->cache.across_frames;
      break;
    }
  const auto joins = [&](std::size_t v) {
    return member(v) && plan.across_frames == variants[v].config->cache.across_frames;
  };
  for (std::size_t v = 0; v < variants.size(); ++v)
    if (joins(v))
      plan.capacities.push_back(
          static_cast<std::uint32_t>(variants[v].config->cache.capacity_quads));
  std::sort(plan.capacities.begin(), plan.capacities.end());
  plan.capacities.erase(std::unique(plan.capacities.begin(), plan.capacities.end()),
                        plan.capacities.end());
  for (std::size_t v = 0; v < variants.size(); ++v) {
    if (!joins(v)) continue;
    plan.level[v] = static_cast<std::uint32_t>(
        std::lower_bound(plan.capacities.begin(), plan.capacities.end(),
                         static_cast<std::uint32_t>(variants[v].config->cache.capacity_quads)) -
        plan.capacities.begin());
  }
  return plan;
}

}  // namespace

FrameImages render_frame(const config::RunConfig& config, const traces::Frame& frame,
                         PipelineStats& stats, std::ostream* cache_trace,
                         const ProgressFn& progress, WorkObserver* observer, FrameCarry* carry,
                         std::span<RunVariant> variants) {
  const std::uint64_t invocations_before = stats.shading.invocations.value();
  const auto [width, height, spp, band_rows] = frame_size(config, frame);
  if (spp < 1 || spp > 64)
    throw InputError("the trace asks for " + std::to_string(spp) +
                     " samples per pixel; set frame.spp to 1..64");
  const geometry::Viewport viewport{static_cast<float>(width), static_cast<float>(height)};
  const geometry::EffectSwitches effects = effect_switches(config, frame);
  FrameCarry own;
  FrameCarry& kept = carry ? *carry : own;
  kept.caches.resize(1 + variants.size());
  const auto carried = [&](const config::RunConfig& c, std::size_t i) {
    return c.cache.across_frames == config::CacheAcrossFrames::carry ? &kept.caches[i] : nullptr;
  };
  // The frame's textures, decoded once for all its mappers: a function of the texels alone.
  std::vector<shaders::MipTexture> textures;
  textures.reserve(frame.textures.size());
  for (const traces::Texture& t : frame.textures) textures.emplace_back(t);
  ShadingMapper mapper(config, frame, viewport, effects.defocus, stats.shading, cache_trace,
                       observer, textures, ColourWork::all, carried(config, 0));
  SampleBuffers& buffers = SampleBuffers::for_frame(
      kept.buffers,
      {width, height, spp, pattern_settings(config, frame, spp), effects.motion, effects.defocus},
      band_rows, stats.frame);
  if (stats.frame.frames.value() == 1) {  // a variant's frame.* are the main run's
    const traces::BlurRegime regime = traces::blur_regime(frame, width, height);
    stats.blur.set(regime);
    for (const RunVariant& v : variants) v.stats->blur.set(regime);
  }
  const Groups groups = shading_groups(config, variants);
  kept.stacks.resize(groups.count);
  std::vector<CarriedStacks> own_stacks(groups.count);
  std::vector<StackPlan> plans;
  std::vector<CarriedStacks*> stacks;  // per group
  for (std::uint32_t g = 0; g < groups.count; ++g) {
    plans.push_back(plan_stacks(variants, groups, g));
    const StackPlan& plan = plans.back();
    stacks.push_back(plan.across_frames == config::CacheAcrossFrames::carry ? &kept.stacks[g]
                                                                            : &own_stacks[g]);
    if (plan.across_frames && !stacks.back()->stacks)
      stacks.back()->stacks.emplace(sort_last_config(config), plan.capacities);
  }
  // Every group but the first: its leader's colours and resolve.
  std::vector<kernel::FrameVector<glm::vec4>> group_colour(groups.count - 1);
  std::vector<StreamedResolve> group_resolve;
  for (auto& colour : group_colour) {
    colour.resize(buffers.colour.size());
    group_resolve.emplace_back(config, frame, width, height);
  }
  std::vector<ShadingGroup> group_list = {{&mapper, &buffers.colour, stacks[0]}};
  std::vector<ShadingLane> lanes = {{&mapper, observer, &buffers.heat}};
  std::vector<std::unique_ptr<ShadingMapper>> variant_mappers;
  std::vector<std::vector<float>> variant_heat;  // per variant: its heat map, as buffers.heat
  variant_heat.reserve(variants.size());
  std::vector<ColourOverrides> overrides(variants.size());
  std::vector<std::uint64_t> variant_invocations_before;
  for (std::size_t v = 0; v < variants.size(); ++v) {
    const RunVariant& variant = variants[v];
    const std::uint32_t g = groups.of[1 + v];
    const bool leads = groups.leads[1 + v];
    if (!leads && variant.config->shading.mode == shading::kSupersampleMode)
      throw InternalError("a cache variant in supersample mode, which has no cache");
    const std::optional<std::uint32_t> level = plans[g].level[v];
    variant_mappers.push_back(std::make_unique<ShadingMapper>(
        *variant.config, frame, viewport, effects.defocus, variant.stats->shading,
        variant.cache_trace, variant.observer, textures,
        leads ? ColourWork::all : ColourWork::cache_dependent, carried(*variant.config, 1 + v),
        level ? StackLevel{&*stacks[g]->stacks, *level} : StackLevel{}));
    variant_invocations_before.push_back(variant.stats->shading.invocations.value());
    variant_heat.emplace_back(buffers.heat.size(), 0.0f);
    if (leads)
      group_list.push_back({variant_mappers.back().get(), &group_colour[g - 1], stacks[g]});
    lanes.push_back({variant_mappers.back().get(), variant.observer, &variant_heat.back(),
                     leads ? nullptr : &overrides[v], g});
  }
  if (!kept.raster_chunks) kept.raster_chunks = std::make_unique<RasterLoop::InFlight>();
  RasterLoop raster(config, frame, effects, buffers, stats.raster, lanes, group_list,
                    kept.raster_chunks.get());
  StreamedResolve resolve(config, frame, width, height);
  // A cache variant's own resolve, from the first band in which one of its colours differs from
  // its leader's: until then it has added the same samples as its leader's.
  std::vector<std::optional<VariantResolve>> variant_resolve(variants.size());
  std::vector<std::size_t> changed;
  const glm::vec4 background(frame.background, 1.0f);
  const std::uint32_t bands = raster.bands();
  for (std::uint32_t band = 0; band < bands; ++band) {
    buffers.hold_rows(raster.band_first_row(band), background);
    for (auto& colour : group_colour) std::fill(colour.begin(), colour.end(), background);
    raster.run_band(band, [&](double fraction) {
      if (progress) progress((band + fraction) / bands);
    });
    for (std::uint32_t g = 0; g < groups.count; ++g) {
      // The group's colours in the buffers for its resolves, then put back.
      if (g > 0) std::swap(buffers.colour, group_colour[g - 1]);
      StreamedResolve& group = g == 0 ? resolve : group_resolve[g - 1];
      for (std::size_t v = 0; v < variants.size(); ++v) {
        if (groups.of[1 + v] != g || groups.leads[1 + v]) continue;
        if (!variant_resolve[v] && !overrides[v].empty()) variant_resolve[v].emplace(group);
        if (!variant_resolve[v]) continue;
        // Its colours in place of its leader's for its resolve, then put back.
        std::vector<std::pair<std::size_t, glm::vec4>> saved;
        changed.clear();
        for (const auto& [sample, colour] : overrides[v]) {
          saved.push_back({sample, buffers.colour[sample]});
          changed.push_back(sample);
          buffers.colour[sample] = colour;
        }
        variant_resolve[v]->add_rows(buffers, group, changed);
        for (const auto& [sample, colour] : saved) buffers.colour[sample] = colour;
        overrides[v].clear();
      }
      group.add_rows(buffers);
      if (g > 0) std::swap(buffers.colour, group_colour[g - 1]);
    }
  }
  mapper.end_frame();
  for (CarriedStacks* s : stacks)
    s->draw_base += static_cast<std::uint32_t>(frame.draws.size());  // as CarriedCaches'
  if (observer) observer->frame_done();
  const auto count_supersampled_quads = [](const ShadingMapper& m, ShadingStats& st,
                                           std::uint64_t before) {
    if (m.supersample())  // one invocation per sample
      st.quads_shaded.add((st.invocations.value() - before + 3) / 4);
  };
  for (std::size_t v = 0; v < variants.size(); ++v) {
    variant_mappers[v]->end_frame();
    if (variants[v].observer) variants[v].observer->frame_done();
    count_supersampled_quads(*variant_mappers[v], variants[v].stats->shading,
                             variant_invocations_before[v]);
    variants[v].heatmap = io::Image(width, height);
    variants[v].heatmap.add_channel("invocations") = std::move(variant_heat[v]);
    const std::uint32_t g = groups.of[1 + v];
    if (groups.leads[1 + v])
      variants[v].image = group_resolve[g - 1].image();
    else if (variant_resolve[v])
      variants[v].image = variant_resolve[v]->image(g == 0 ? resolve : group_resolve[g - 1]);
    else
      variants[v].image = io::Image();
  }
  count_supersampled_quads(mapper, stats.shading, invocations_before);
  FrameImages out;
  out.image = resolve.image();
  out.heatmap = io::Image(width, height);
  out.heatmap.add_channel("invocations") = buffers.heat;
  out.sample_counts = io::Image(width, height);
  out.sample_counts.add_channel("samples") = buffers.counts;
  return out;
}

void finish_statistics(const config::RunConfig& config, PipelineStats& stats) {
  stats.raster.finish();
  stats.shading.finish(stats.frame.pixels.value());
  stats.image.rmse.set(std::numeric_limits<double>::quiet_NaN());
  stats.image.psnr.set(std::numeric_limits<double>::quiet_NaN());

  // The invariants of MODEL.md §8: a violation is a bug in blursim (exit code 1).
  auto require = [](bool ok, const std::string& what) {
    if (!ok) throw InternalError("statistics invariant violated: " + what);
  };
  const RasterStats& r = stats.raster;
  const ShadingStats& s = stats.shading;
  require(r.samples_covered.value() == r.depth_passed.value() + r.depth_failed.value(),
          "samples_covered = depth.passed + depth.failed");
  require(s.lookups.value() == r.depth_passed.value(), "shading.lookups = depth.passed");
  require(r.sample_tests.value() + r.samples_skipped.value() >= r.samples_covered.value(),
          "covered samples were tested");
  require(r.samples_covered.value() <= r.host_sample_tests.value() &&
              r.host_sample_tests.value() <= r.sample_tests.value(),
          "samples_covered <= sim.host_sample_tests <= raster.sample_tests");
  if (config.shading.mode != shading::kSupersampleMode) {
    require(s.cache_hits.value() + s.cache_misses.value() == s.lookups.value(),
            "cache.hits + cache.misses = shading.lookups");
    require(s.quads_shaded.value() == s.cache_misses.value(), "quads_shaded = cache.misses");
    require(s.unique_quads.value() <= s.quads_shaded.value(), "unique_quads <= quads_shaded");
    require(s.invocations.value() == 4 * s.quads_shaded.value(), "invocations = 4·quads_shaded");
  } else {
    require(s.invocations.value() == s.lookups.value(), "supersample: invocations = lookups");
  }
  std::uint64_t rates = 0;
  for (const stats::Counter* rate : s.cps_rates) rates += rate->value();
  const std::uint64_t cps_expected = config.shading.mode == "cps" ? s.aas_primitives.value() : 0;
  require(rates == s.cps_primitives.value() && s.cps_primitives.value() == cps_expected,
          "the cps.rate_* counts sum to cps.primitives; cps.primitives = aas.primitives in cps "
          "mode, else 0");
  const std::uint64_t tss_expected =
      config.shading.mode == "texture_space" ? s.aas_primitives.value() : 0;
  require(s.tss_primitives.value() == tss_expected &&
              s.tss_cell_px.count() == s.tss_primitives.value() &&
              s.tss_barycentric.value() <= s.tss_primitives.value(),
          "tss.primitives = aas.primitives in texture_space mode, else 0; tss.cell_px has a "
          "sample per tss.primitive; tss.barycentric <= tss.primitives");
}

}  // namespace blursim::pipeline

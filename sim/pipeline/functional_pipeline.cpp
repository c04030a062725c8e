#include "sim/pipeline/functional_pipeline.hpp"

#include <algorithm>
#include <limits>
#include <memory>
#include <string>

#include "models/common/errors.hpp"
#include "models/resolve/framebuffer.hpp"
#include "sim/kernel/threads.hpp"
#include "sim/pipeline/memory_estimate.hpp"
#include "sim/pipeline/model_settings.hpp"
#include "sim/pipeline/raster_loop.hpp"
#include "sim/pipeline/sample_buffers.hpp"
#include "sim/pipeline/shading_mapper.hpp"

namespace blursim::pipeline {
namespace {

// The resolve (MODEL.md §7): every sample's colour through the pixel filter.
FrameImages resolve(const config::RunConfig& c, const traces::Frame& f, const SampleBuffers& b) {
  FrameImages out;
  out.image = io::Image(b.width, b.height);
  auto& r = out.image.add_channel("R");
  auto& g = out.image.add_channel("G");
  auto& bl = out.image.add_channel("B");
  resolve::Framebuffer resolver(b.width, b.height, filter_spec(c), glm::vec4(f.background, 1.0f));
  const auto add_row = [&](std::uint32_t y, const auto& add) {
    for (std::uint32_t x = 0; x < b.width; ++x)
      for (std::uint32_t s = 0; s < b.spp; ++s) {
        const std::size_t i = b.index(x, y) * b.spp + s;
        add(static_cast<float>(x) + b.samples[i].sx, static_cast<float>(y) + b.samples[i].sy,
            b.colour[i]);
      }
  };
  if (resolver.uses_box_fast_path()) {
    // Bands of output rows on any thread: a band's samples come from its rows and the one above
    // (whose samples can round into its first row), which is the only row read twice.
    constexpr std::uint32_t kBandRows = 16;
    kernel::parallel_for((b.height + kBandRows - 1) / kBandRows, [&](std::size_t band) {
      const auto first = static_cast<std::uint32_t>(band) * kBandRows;
      const std::uint32_t last = std::min(b.height, first + kBandRows);
      const auto add = [&](float x_px, float y_px, glm::vec4 rgba) {
        resolver.add_box_sample_to_rows(x_px, y_px, rgba, first, last);
      };
      for (std::uint32_t y = first > 0 ? first - 1 : 0; y < last; ++y) add_row(y, add);
    });
  } else {
    for (std::uint32_t y = 0; y < b.height; ++y)
      add_row(y, [&](float x_px, float y_px, glm::vec4 rgba) {
        resolver.add_sample(x_px, y_px, rgba);
      });
  }
  const auto pixels = resolver.resolve();
  for (std::size_t p = 0; p < pixels.size(); ++p) {
    r[p] = pixels[p].r;
    g[p] = pixels[p].g;
    bl[p] = pixels[p].b;
  }
  out.heatmap = io::Image(b.width, b.height);
  out.heatmap.add_channel("invocations") = b.heat;
  out.sample_counts = io::Image(b.width, b.height);
  out.sample_counts.add_channel("samples") = b.counts;
  return out;
}

}  // namespace

FrameImages render_frame(const config::RunConfig& config, const traces::Frame& frame,
                         PipelineStats& stats, std::ostream* cache_trace,
                         const ProgressFn& progress, WorkObserver* observer, FrameCarry* carry,
                         std::span<CacheVariant> variants) {
  const std::uint64_t invocations_before = stats.shading.invocations.value();
  const auto [width, height, spp] = frame_size(config, frame);
  if (spp < 1 || spp > 64)
    throw InputError("the trace asks for " + std::to_string(spp) +
                     " samples per pixel; set frame.spp to 1..64");
  const geometry::Viewport viewport{static_cast<float>(width), static_cast<float>(height)};
  const geometry::EffectSwitches effects = effect_switches(config, frame);
  ShadingMapper mapper(config, frame, viewport, effects.defocus, stats.shading, cache_trace,
                       observer);
  FrameCarry own;
  SampleBuffers& buffers = SampleBuffers::for_frame(
      (carry ? carry : &own)->buffers,
      {width, height, spp, pattern_settings(config, frame, spp), effects.motion, effects.defocus},
      glm::vec4(frame.background, 1.0f), stats.frame);
  std::vector<ShadingLane> lanes = {{&mapper, observer, &buffers.heat}};
  std::vector<std::unique_ptr<ShadingMapper>> variant_mappers;
  std::vector<std::vector<float>> variant_heat;  // per variant: its heat map, as buffers.heat
  variant_heat.reserve(variants.size());
  std::vector<ColourOverrides> overrides(variants.size());
  for (std::size_t v = 0; v < variants.size(); ++v) {
    const CacheVariant& variant = variants[v];
    if (variant.config->shading.mode == shading::kSupersampleMode)
      throw InternalError("a cache variant in supersample mode, which has no cache");
    variant_mappers.push_back(std::make_unique<ShadingMapper>(
        *variant.config, frame, viewport, effects.defocus, variant.stats->shading,
        variant.cache_trace, variant.observer, ColourWork::cache_dependent));
    variant_heat.emplace_back(buffers.heat.size(), 0.0f);
    lanes.push_back(
        {variant_mappers.back().get(), variant.observer, &variant_heat.back(), &overrides[v]});
  }
  RasterLoop raster(config, frame, effects, buffers, stats.raster, lanes);

  raster.run(progress);
  mapper.end_frame();
  if (observer) observer->frame_done();
  for (std::size_t v = 0; v < variants.size(); ++v) {
    variant_mappers[v]->end_frame();
    if (variants[v].observer) variants[v].observer->frame_done();
    variants[v].heatmap = io::Image(width, height);
    variants[v].heatmap.add_channel("invocations") = std::move(variant_heat[v]);
    variants[v].image = io::Image();
    if (overrides[v].empty()) continue;
    // Its own image: its colours in place of the main run's for the resolve, then put back.
    std::vector<std::pair<std::size_t, glm::vec4>> saved;
    for (auto& [sample, colour] : overrides[v]) {
      saved.push_back({sample, buffers.colour[sample]});
      buffers.colour[sample] = colour;
    }
    variants[v].image = resolve(*variants[v].config, frame, buffers).image;
    for (const auto& [sample, colour] : saved) buffers.colour[sample] = colour;
  }
  if (mapper.supersample())  // one invocation per sample
    stats.shading.quads_shaded.add((stats.shading.invocations.value() - invocations_before + 3) /
                                   4);
  return resolve(config, frame, buffers);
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
}

}  // namespace blursim::pipeline

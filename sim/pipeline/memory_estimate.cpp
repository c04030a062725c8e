#include "sim/pipeline/memory_estimate.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include "models/cache/quad_key.hpp"
#include "models/common/errors.hpp"
#include "models/raster/sample_pattern.hpp"
#include "sim/config/shared_raster.hpp"
#include "sim/pipeline/raster_loop.hpp"
#include "sim/pipeline/sample_buffers.hpp"
#include "sim/pipeline/shading_mapper.hpp"

namespace blursim::pipeline {
namespace {

// What render_frame keeps per visibility sample it holds (SampleBuffers: the whole frame's, or
// one band's in binned rendering).
constexpr std::uint64_t kPerSample =
    sizeof(raster::Sample5D) + sizeof(SampleBins) + sizeof(float) + sizeof(glm::vec4);
// Per pixel: SampleBuffers' heat and counts; the resolve's accumulators (five doubles) and its
// RGBA result; the image's R, G, B and the two maps' one channel each.
constexpr std::uint64_t kPerPixel =
    2 * sizeof(float) + 5 * sizeof(double) + sizeof(glm::vec4) + 5 * sizeof(float);
// A decoded texture: RGBA float texels, the mip chain adding a third.
constexpr double kPerTexel = 4.0 / 3.0 * sizeof(glm::vec4);
// A cache entry of each raster unit: its key, the shaded colours of its data array, and its key
// index's slots (at most half full: two 8-byte slots per entry and more).
constexpr std::uint64_t kPerCacheEntry =
    sizeof(cache::QuadKey) + sizeof(std::array<glm::vec4, 4>) + 4 * sizeof(std::uint64_t);
// An entry of a raster unit's LRU stack (lru_stack.hpp): its key, its list links and level, and
// its key index's slots; and what each stacked variant keeps per slot, the shaded colours.
constexpr std::uint64_t kPerStackEntry =
    sizeof(cache::QuadKey) + 3 * sizeof(std::uint32_t) + 4 * sizeof(std::uint64_t);
constexpr std::uint64_t kPerStackedColours = sizeof(std::array<glm::vec4, 4>);
// A cache variant's own resolve, should one of its colours differ: five doubles per pixel.
constexpr std::uint64_t kPerVariantPixel = 5 * sizeof(double);

std::uint64_t saturating_mul(std::uint64_t a, std::uint64_t b) {
  if (a != 0 && b > std::numeric_limits<std::uint64_t>::max() / a)
    return std::numeric_limits<std::uint64_t>::max();
  return a * b;
}

std::uint64_t saturating_add(std::uint64_t a, std::uint64_t b) {
  return b > std::numeric_limits<std::uint64_t>::max() - a
             ? std::numeric_limits<std::uint64_t>::max()
             : a + b;
}

std::optional<std::uint64_t> read_meminfo_available() {
  std::ifstream in("/proc/meminfo");
  std::string key;
  std::uint64_t kib = 0;
  std::string unit;
  while (in >> key >> kib >> unit) {
    if (key == "MemAvailable:") return kib * 1024;
  }
  return std::nullopt;
}

std::optional<std::uint64_t> read_cgroup_limit() {
  std::ifstream in("/sys/fs/cgroup/memory.max");
  std::string text;
  if (!(in >> text) || text == "max") return std::nullopt;
  try {
    return std::stoull(text);
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

}  // namespace

FrameSize frame_size(const config::RunConfig& config, const traces::Frame& frame) {
  FrameSize s;
  s.width = config.frame.width > 0 ? static_cast<std::uint32_t>(config.frame.width) : frame.width;
  s.height =
      config.frame.height > 0 ? static_cast<std::uint32_t>(config.frame.height) : frame.height;
  s.spp = config.frame.spp > 0 ? static_cast<std::uint32_t>(config.frame.spp) : frame.spp;
  // Sort-middle's bins are the units' squares, so it holds one row of them at a time.
  const std::int64_t rows = config.raster.sort == config::RasterSort::middle
                                ? config.cache.unit_tile_px
                                : config.raster.bin_rows;
  s.band_rows =
      rows > 0 ? static_cast<std::uint32_t>(std::min<std::int64_t>(rows, s.height)) : s.height;
  return s;
}

MemoryEstimate estimate_memory(const config::RunConfig& config, const traces::Trace& trace) {
  MemoryEstimate e;
  e.bytes_per_sample = kPerSample;
  std::uint64_t largest_frame = 0, largest_samples = 0;
  for (const traces::Frame& frame : trace.frames) {
    const FrameSize s = frame_size(config, frame);
    const std::uint64_t pixels = std::uint64_t{s.width} * s.height;
    const std::uint64_t samples = saturating_mul(pixels, s.spp);
    const std::uint64_t held = saturating_mul(std::uint64_t{s.width} * s.band_rows, s.spp);
    std::uint64_t texels = 0;
    for (const traces::Texture& t : frame.textures) texels += std::uint64_t{t.width} * t.height;
    std::uint64_t triangles = 0;
    for (const traces::Draw& d : frame.draws) triangles += d.indices.size() / 3;
    const std::uint64_t bytes = saturating_add(
        saturating_add(
            saturating_add(saturating_mul(held, kPerSample), saturating_mul(pixels, kPerPixel)),
            static_cast<std::uint64_t>(static_cast<double>(texels) * kPerTexel)),
        saturating_add(
            saturating_add(
                RasterLoop::working_set_bytes(held) + RasterLoop::cell_bytes(s.width, s.band_rows),
                saturating_mul(triangles, RasterLoop::bytes_per_triangle(config))),
            saturating_mul(static_cast<std::uint64_t>(config.cache.raster_units) *
                               static_cast<std::uint64_t>(config.cache.capacity_quads),
                           kPerCacheEntry)));
    largest_frame = std::max(largest_frame, bytes);
    if (samples >= largest_samples) {
      largest_samples = samples;
      e.largest = s;
      e.held_samples = held;
    }
    for (const traces::Draw& d : frame.draws) {
      e.trace_bytes +=
          d.vertices.size() * sizeof(traces::Vertex) + d.indices.size() * sizeof(std::uint32_t);
    }
    for (const traces::Texture& t : frame.textures) e.trace_bytes += t.texels.size();
  }
  e.bytes = saturating_add(largest_frame, e.trace_bytes);
  return e;
}

std::uint64_t variants_bytes(const config::RunConfig& main,
                             std::span<const config::RunConfig* const> variants,
                             const traces::Trace& trace) {
  if (variants.empty()) return 0;
  std::vector<const config::RunConfig*> runs = {&main};
  runs.insert(runs.end(), variants.begin(), variants.end());
  const std::vector<std::size_t> leader = config::shading_leaders(runs);
  // The same in every run (config::shared_raster_mismatch).
  const std::uint64_t units = main.cache.raster_units;
  const auto stacked = [&](std::size_t r) { return leader[r] != r && stackable_caches(*runs[r]); };
  std::map<std::size_t, std::uint64_t> stack_slots;  // per group (by its leader): its stacks' depth
  for (std::size_t r = 1; r < runs.size(); ++r)
    if (stacked(r))
      stack_slots[leader[r]] =
          std::max<std::uint64_t>(stack_slots[leader[r]], runs[r]->cache.capacity_quads);
  std::uint64_t bytes = 0;
  for (std::size_t r = 1; r < runs.size(); ++r) {
    const config::RunConfig& v = *runs[r];
    std::uint64_t pixels = 0, samples = 0, band_samples = 0;
    for (const traces::Frame& frame : trace.frames) {
      const FrameSize s = frame_size(v, frame);
      pixels = std::max(pixels, std::uint64_t{s.width} * s.height);
      samples = std::max(samples, std::uint64_t{s.width} * s.height * s.spp);
      band_samples = std::max(band_samples, std::uint64_t{s.width} * s.band_rows * s.spp);
    }
    // Its colour overrides' bit per sample (raster_loop.hpp), should one of its colours differ.
    bytes = saturating_add(bytes, samples / 8 + 1);
    const std::uint64_t entries = stacked(r) ? stack_slots[leader[r]] : v.cache.capacity_quads;
    bytes = saturating_add(
        bytes, saturating_add(saturating_mul(pixels, 2 * sizeof(float) + kPerVariantPixel),
                              saturating_mul(units * entries,
                                             stacked(r) ? kPerStackedColours : kPerCacheEntry)));
    // A shading group's leader: its colours of the held samples, its lookups of the hits in
    // flight and its image.
    if (leader[r] == r)
      bytes = saturating_add(
          bytes, saturating_add(saturating_mul(band_samples, sizeof(glm::vec4)),
                                saturating_add(RasterLoop::group_bytes(samples),
                                               saturating_mul(pixels, 3 * sizeof(float)))));
  }
  for (const auto& [group, slots] : stack_slots)
    bytes = saturating_add(bytes, saturating_mul(units * slots, kPerStackEntry));
  return bytes;
}

std::optional<std::uint64_t> available_memory_bytes() {
  const auto available = read_meminfo_available();
  const auto cgroup = read_cgroup_limit();
  if (available && cgroup) return std::min(*available, *cgroup);
  return available ? available : cgroup;
}

void refuse_if_too_big(const MemoryEstimate& e, std::uint64_t limit,
                       const std::string& limit_source) {
  if (e.bytes <= limit) return;
  const FrameSize& s = e.largest;
  const std::uint64_t samples = std::uint64_t{s.width} * s.height * s.spp;
  std::ostringstream m;
  m << "this run needs about " << format_bytes(e.bytes) << " of memory, more than the "
    << format_bytes(limit) << " it may use (" << limit_source << "): frame.width " << s.width
    << " x frame.height " << s.height << " x frame.spp " << s.spp << " = " << samples
    << " visibility samples";
  if (e.held_samples < samples)
    m << ", " << e.held_samples << " of them held at once (raster.bin_rows),";
  m << " at " << e.bytes_per_sample << " bytes each, plus the per-pixel images and the trace ("
    << format_bytes(e.trace_bytes)
    << "); lower frame.width, frame.height or frame.spp, render in bins of fewer rows "
       "(e.g. --set raster.bin_rows=32), or raise the limit with --max-memory SIZE (e.g. "
       "--max-memory 64G)";
  throw UsageError(m.str());
}

std::string format_bytes(std::uint64_t bytes) {
  static constexpr const char* units[] = {"KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
  if (bytes < 1024) return std::to_string(bytes) + " bytes";
  double v = static_cast<double>(bytes);
  int u = -1;
  while (v >= 1024.0 && u < 5) {
    v /= 1024.0;
    ++u;
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, v < 10.0 ? "%.2f %s" : "%.1f %s", v, units[u]);
  return buf;
}

std::uint64_t parse_bytes(const std::string& text, const std::string& what) {
  auto fail = [&]() -> std::uint64_t {
    throw UsageError(what + ": expected a size in bytes such as 8G, 512M or 1000000, found '" +
                     text + "'");
  };
  std::size_t i = 0;
  while (i < text.size() && std::isdigit(static_cast<unsigned char>(text[i]))) ++i;
  if (i == 0 || i > 15) return fail();
  std::uint64_t value = std::stoull(text.substr(0, i));
  std::string suffix = text.substr(i);
  for (char& ch : suffix) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  if (suffix.ends_with("IB"))
    suffix.resize(suffix.size() - 2);
  else if (suffix.ends_with("B"))
    suffix.resize(suffix.size() - 1);
  int shift = 0;
  if (suffix == "K")
    shift = 10;
  else if (suffix == "M")
    shift = 20;
  else if (suffix == "G")
    shift = 30;
  else if (suffix == "T")
    shift = 40;
  else if (!suffix.empty())
    return fail();
  if (value > (std::numeric_limits<std::uint64_t>::max() >> shift)) return fail();
  return value << shift;
}

}  // namespace blursim::pipeline

// Trace file throughput: write and read, with and without zstd, on a synthetic frame of about
// 1M vertices (16 moving grids of 256×256). Bytes processed are the uncompressed payload, so MB/s
// compare across compression settings; file sizes are counters.
#include <benchmark/benchmark.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "traces/format/reader.hpp"
#include "traces/format/writer.hpp"

namespace {

using namespace blursim::traces;

constexpr std::uint32_t kGridSide = 256;
constexpr std::uint32_t kDraws = 16;

Draw make_grid(std::uint32_t index) {
  Draw draw;
  draw.name = "grid " + std::to_string(index);
  const float depth = 2.0f + 0.5f * static_cast<float>(index);
  const float shift = 0.01f * static_cast<float>(index + 1);
  draw.vertices.reserve(std::size_t{kGridSide} * kGridSide);
  for (std::uint32_t j = 0; j < kGridSide; ++j) {
    for (std::uint32_t i = 0; i < kGridSide; ++i) {
      const float u = static_cast<float>(i) / (kGridSide - 1);
      const float v = static_cast<float>(j) / (kGridSide - 1);
      const float bump = 0.05f * std::sin(13.0f * u) * std::cos(7.0f * v);
      Vertex vertex;
      vertex.clip_open = {2.0f * u - 1.0f, 1.0f - 2.0f * v, 0.9f, depth + bump};
      vertex.clip_close = {2.0f * u - 1.0f + shift, 1.0f - 2.0f * v, 0.9f, depth + bump - shift};
      vertex.normal = {std::sin(u), std::cos(v), 0.5f};
      vertex.uv = {u, v};
      vertex.color = {u, v, 0.5f, 1.0f};
      draw.vertices.push_back(vertex);
    }
  }
  for (std::uint32_t j = 0; j + 1 < kGridSide; ++j) {
    for (std::uint32_t i = 0; i + 1 < kGridSide; ++i) {
      const std::uint32_t a = j * kGridSide + i;
      draw.indices.insert(draw.indices.end(),
                          {a, a + 1, a + kGridSide, a + 1, a + kGridSide + 1, a + kGridSide});
    }
  }
  return draw;
}

const Trace& synthetic_trace() {
  static const Trace trace = [] {
    Trace t;
    t.source = "bench_trace_io synthetic";
    Frame frame;
    frame.width = 1920;
    frame.height = 1080;
    frame.materials.resize(1);
    for (std::uint32_t d = 0; d < kDraws; ++d) frame.draws.push_back(make_grid(d));
    t.frames.push_back(std::move(frame));
    return t;
  }();
  return trace;
}

std::filesystem::path bench_file(bool compress) {
  return std::filesystem::temp_directory_path() / ("blursim-bench-" + std::to_string(::getpid()) +
                                                   (compress ? "-zstd" : "-raw") + ".btrace");
}

void set_counters(benchmark::State& state, const std::filesystem::path& file,
                  std::uint64_t payload) {
  const auto size = std::filesystem::file_size(file);
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * payload));
  state.counters["file_MB"] = static_cast<double>(size) / 1e6;
  state.counters["payload_MB"] = static_cast<double>(payload) / 1e6;
  state.counters["size_ratio"] = static_cast<double>(size) / static_cast<double>(payload);
}

void BM_WriteTrace(benchmark::State& state) {
  const bool compress = state.range(0) != 0;
  const Trace& trace = synthetic_trace();
  const auto file = bench_file(compress);
  for (auto _ : state) write_trace(trace, file, {compress, 3});
  TraceFileInfo info;
  read_trace(file, &info);
  set_counters(state, file, info.payload_bytes);
  state.counters["vertices"] = static_cast<double>(kDraws) * kGridSide * kGridSide;
  std::filesystem::remove(file);
}

void BM_ReadTrace(benchmark::State& state) {
  const bool compress = state.range(0) != 0;
  const auto file = bench_file(compress);
  write_trace(synthetic_trace(), file, {compress, 3});
  TraceFileInfo info;
  for (auto _ : state) benchmark::DoNotOptimize(read_trace(file, &info));
  set_counters(state, file, info.payload_bytes);
  std::filesystem::remove(file);
}

BENCHMARK(BM_WriteTrace)->ArgName("zstd")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ReadTrace)->ArgName("zstd")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();

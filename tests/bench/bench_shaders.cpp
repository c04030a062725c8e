// Shade calls per second for each shader kind, and resolve samples per second for the pixel
// filters. `ratio_to_baseline` is each rate over the rate of its group's baseline measured in the
// same run: for shading, the untextured unlit shader (the cost of the call itself); for resolve,
// the 1-px box fast path.
//
// Shading inputs: 4096 lanes with uniform uv in [0, 4)² and derivatives of 0.25 .. 16 texels of
// the 1024² texture with anisotropy up to 8 (so reads touch every level of the chain and probe
// counts vary), cycled. Resolve: 2^20 samples uniform over a 512² framebuffer (4 spp), added in
// a fixed order, colours from a small table. Rates are per thread CPU second.
#include <benchmark/benchmark.h>

#include "tests/bench/bench_main.hpp"

#include <cmath>
#include <cstdint>
#include <ctime>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "models/resolve/framebuffer.hpp"
#include "models/shaders/mip_texture.hpp"
#include "models/shaders/shader.hpp"

namespace {

using blursim::resolve::Framebuffer;
using blursim::resolve::PixelFilterSpec;
using blursim::shaders::FilterQuality;
using blursim::shaders::MipTexture;
using blursim::shaders::ShadeContext;
using blursim::shaders::ShadeInput;
namespace traces = blursim::traces;

double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

std::map<std::string, double>& baseline_rates() {
  static std::map<std::string, double> rates;
  return rates;
}

void report_rate(benchmark::State& state, const std::string& group, bool baseline, double rate,
                 const char* counter) {
  state.counters[counter] = rate;
  auto& baselines = baseline_rates();
  if (baseline) baselines[group] = rate;  // the last (reported) call wins
  if (baselines.count(group) != 0) state.counters["ratio_to_baseline"] = rate / baselines[group];
}

const MipTexture& texture_1024() {
  static const MipTexture texture = [] {
    traces::Texture t;
    t.name = "bench_1024";
    t.width = 1024;
    t.height = 1024;
    t.format = traces::TexelFormat::rgba8_srgb;
    t.texels.resize(std::size_t{1024} * 1024 * 4);
    std::mt19937 rng(7);
    for (std::uint8_t& b : t.texels) b = static_cast<std::uint8_t>(rng() & 0xff);
    return MipTexture(t);
  }();
  return texture;
}

const std::vector<ShadeInput>& shade_inputs() {
  static const std::vector<ShadeInput> inputs = [] {
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> uv(0.0f, 4.0f);
    std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
    std::uniform_real_distribution<float> log_texels(-2.0f, 4.0f);  // 0.25 .. 16 texels
    std::uniform_real_distribution<float> log_aniso(0.0f, 3.0f);    // 1 .. 8
    std::uniform_real_distribution<float> angle(0.0f, 6.2831853f);
    std::vector<ShadeInput> v(4096);
    for (ShadeInput& in : v) {
      in.normal = {unit(rng), unit(rng), 1.0f};
      in.uv = {uv(rng), uv(rng)};
      in.vertex_color = {0.9f, 0.8f, 0.7f, 1.0f};
      const float major = std::exp2(log_texels(rng)) / 1024.0f;
      const float minor = major / std::exp2(log_aniso(rng));
      const float a = angle(rng);
      in.duv_dx = major * glm::vec2(std::cos(a), std::sin(a));
      in.duv_dy = minor * glm::vec2(-std::sin(a), std::cos(a));
    }
    return v;
  }();
  return inputs;
}

void shade_calls(benchmark::State& state, traces::ShaderKind kind, bool textured,
                 FilterQuality quality, bool baseline) {
  traces::Material material;
  material.shader = kind;
  material.base_color = {1.0f, 0.9f, 0.8f, 1.0f};
  material.pattern_frequency = 37.0f;
  traces::DirectionalLight light;
  light.direction_to_light = {0.0f, 0.6f, 0.8f};
  const ShadeContext ctx{&material, textured ? &texture_1024() : nullptr, &light, quality};
  const std::vector<ShadeInput>& inputs = shade_inputs();
  std::size_t i = 0;
  const double start = thread_cpu_seconds();
  for (auto _ : state) {
    benchmark::DoNotOptimize(blursim::shaders::shade(inputs[i], ctx));
    i = (i + 1) & (inputs.size() - 1);
  }
  const double elapsed = thread_cpu_seconds() - start;
  report_rate(state, "shade", baseline, static_cast<double>(state.iterations()) / elapsed,
              "shades_per_s");
}

struct Sample {
  float x, y;
  std::uint32_t colour;
};

const std::vector<Sample>& resolve_samples() {
  static const std::vector<Sample> samples = [] {
    std::mt19937 rng(13);
    std::uniform_real_distribution<float> pos(0.0f, 512.0f);
    std::vector<Sample> v(std::size_t{1} << 20);
    for (Sample& s : v) s = {pos(rng), pos(rng), static_cast<std::uint32_t>(rng() & 15)};
    return v;
  }();
  return samples;
}

void resolve_samples_per_s(benchmark::State& state, PixelFilterSpec spec, bool general_path,
                           bool baseline) {
  glm::vec4 colours[16];
  for (int k = 0; k < 16; ++k)
    colours[k] = glm::vec4(0.0625f * static_cast<float>(k), 0.5f, 0.25f, 1.0f);
  Framebuffer fb(512, 512, spec, glm::vec4(0.0f));
  const std::vector<Sample>& samples = resolve_samples();
  std::size_t i = 0;
  const double start = thread_cpu_seconds();
  for (auto _ : state) {
    const Sample& s = samples[i];
    if (general_path) {
      fb.add_sample_filtered(s.x, s.y, colours[s.colour]);
    } else {
      fb.add_sample(s.x, s.y, colours[s.colour]);
    }
    i = (i + 1) & (samples.size() - 1);
  }
  const double elapsed = thread_cpu_seconds() - start;
  benchmark::DoNotOptimize(fb.weight_sum(0, 0));
  report_rate(state, "resolve", baseline, static_cast<double>(state.iterations()) / elapsed,
              "samples_per_s");
}

void register_all() {
  using traces::ShaderKind;
  benchmark::RegisterBenchmark("Shade/unlit/untextured", shade_calls, ShaderKind::unlit, false,
                               FilterQuality::bilinear_mip, true);
  benchmark::RegisterBenchmark("Shade/unlit/tex1024_trilinear", shade_calls, ShaderKind::unlit,
                               true, FilterQuality::bilinear_mip, false);
  benchmark::RegisterBenchmark("Shade/unlit/tex1024_anisotropic", shade_calls, ShaderKind::unlit,
                               true, FilterQuality::anisotropic, false);
  benchmark::RegisterBenchmark("Shade/lambert/untextured", shade_calls, ShaderKind::lambert, false,
                               FilterQuality::bilinear_mip, false);
  benchmark::RegisterBenchmark("Shade/lambert/tex1024_trilinear", shade_calls, ShaderKind::lambert,
                               true, FilterQuality::bilinear_mip, false);
  benchmark::RegisterBenchmark("Shade/pattern/untextured", shade_calls, ShaderKind::pattern, false,
                               FilterQuality::bilinear_mip, false);

  benchmark::RegisterBenchmark("Resolve/box_r0.5/fast_path", resolve_samples_per_s,
                               PixelFilterSpec{"box", 0.5f}, false, true);
  benchmark::RegisterBenchmark("Resolve/box_r0.5/general_path", resolve_samples_per_s,
                               PixelFilterSpec{"box", 0.5f}, true, false);
  benchmark::RegisterBenchmark("Resolve/tent_r1", resolve_samples_per_s,
                               PixelFilterSpec{"tent", 1.0f}, false, false);
  benchmark::RegisterBenchmark("Resolve/gaussian_r1.5", resolve_samples_per_s,
                               PixelFilterSpec{"gaussian", 1.5f}, false, false);
  benchmark::RegisterBenchmark("Resolve/blackman_harris_r2", resolve_samples_per_s,
                               PixelFilterSpec{"blackman_harris", 2.0f}, false, false);
}

}  // namespace

int main(int argc, char** argv) {
  return blursim::bench::run_benchmarks(argc, argv, register_all);
}

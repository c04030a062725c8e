// The timed model's parameters (the `timing` config group, MODEL.md §9) and the cost of each work
// item in each unit, shared by the timed units and by cycles.estimate: the estimate is the
// busiest unit's total cost, a lower bound of the timed run's cycles that ignores latency and
// back-pressure.
#pragma once

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "sim/config/run_config.hpp"
#include "sim/kernel/stats.hpp"
#include "sim/pipeline/work_observer.hpp"

namespace blursim::pipeline::timed {

// The timing keys of the run config (declared once, in sim/config/run_config.hpp), plus the
// raster unit count of the cache group, with the cost of each work item.
struct TimingParams : config::RunConfig::Timing {
  std::uint32_t raster_units = 1;

  // The keys' defaults: for `blursim info` and tests.
  TimingParams();
  explicit TimingParams(const config::RunConfig& c);

  static std::uint64_t ceil_div(std::uint64_t a, std::uint64_t b) { return (a + b - 1) / b; }
  // Setup: one cycle to cull; else cycles_per_triangle, plus ceil(AAS ops / ALU width) when the
  // setup unit's ALU runs the AAS setup.
  std::uint64_t setup_cost(const TriangleWork& w) const {
    if (w.culled) return 1;
    return setup_cycles + (aas_setup_on == config::AasSetupUnit::setup_alu
                               ? ceil_div(w.aas_setup_ops, setup_alu_width)
                               : 0);
  }
  // The AAS setup on the shader array: each triangle one lane of a full SIMD batch, so its ops
  // take ops / simd_lanes core cycles (0: no AAS setup, or it runs on the setup ALU).
  std::uint64_t aas_job_cost(const TriangleWork& w) const {
    if (w.culled || w.aas_setup_ops == 0 || aas_setup_on != config::AasSetupUnit::shader_array)
      return 0;
    return ceil_div(w.aas_setup_ops, simd_lanes);
  }
  // A tile is walked in at least one cycle, at raster_rate tests per cycle.
  std::uint64_t raster_cost(std::uint32_t tests) const {
    return std::max<std::uint64_t>(1, ceil_div(tests, raster_rate));
  }
  // Tiles with no covered sample never reach the depth unit.
  std::uint64_t depth_cost(std::uint32_t covered) const {
    return std::max<std::uint64_t>(1, ceil_div(covered, depth_rate));
  }
  // A quad of `lanes` lanes of alu_ops operations each (or timing.shader.alu_ops when set) on a
  // SIMD of simd_lanes lanes.
  std::uint64_t shader_cost(std::uint32_t alu_ops, std::uint32_t lanes) const {
    const std::uint64_t ops = shader_alu_ops > 0 ? shader_alu_ops : alu_ops;
    return std::max<std::uint64_t>(1, ceil_div(std::uint64_t{lanes} * ops, simd_lanes));
  }
};

// The stages of the timed pipeline, in order; cycles.bottleneck is one of these codes.
enum class Stage : std::uint8_t {
  input_assembler = 0,
  setup = 1,
  rasterizer = 2,
  depth = 3,
  mapper = 4,
  shader_array = 5,
  rop = 6
};
inline constexpr int kStages = 7;
const char* stage_name(Stage stage);
// "input_assembler=0, setup=1, ...": the encoding, for statistic descriptions.
std::string stage_codes();

// The unit's name without the "units." prefix: rasterizer, or rasterizer_<u> with several units.
std::string unit_name(Stage stage, std::uint32_t unit, std::uint32_t raster_units);

// Each unit's total cost of the work it is given: cycles.estimate = max over units.
class WorkTotals {
 public:
  explicit WorkTotals(const TimingParams& p);
  void triangle(const TriangleWork& w) {
    ++triangles_;
    setup_ += p_.setup_cost(w);
    shader_ += p_.aas_job_cost(w);
  }
  void lookup(const LookupWork& w) {
    lookups(w.unit, 1, w.outcome == cache::Outcome::miss ? 1 : 0, w.alu_ops_per_quad, w.lanes);
  }
  void lookups(std::uint32_t unit, std::uint64_t n, std::uint64_t misses,
               std::uint32_t alu_ops_per_quad, std::uint32_t lanes) {
    costed_lookups(unit, n, misses, misses > 0 ? p_.shader_cost(alu_ops_per_quad, lanes) : 0);
  }
  // The same, with the shader_cost of their quads found by the caller.
  void costed_lookups(std::uint32_t unit, std::uint64_t n, std::uint64_t misses,
                      std::uint64_t shader_cost) {
    lookups_ += n;
    mapper_[unit] += n;
    shader_ += misses * shader_cost;
  }
  void tile(const TileWork& w) {
    raster_[w.unit] += p_.raster_cost(w.sample_tests);
    if (w.samples_covered > 0) depth_[w.unit] += p_.depth_cost(w.samples_covered);
  }
  // Per stage, the busiest unit's cycles.
  std::vector<double> stage_cycles() const;
  double estimate() const;
  Stage bottleneck() const;

 private:
  TimingParams p_;
  std::uint64_t triangles_ = 0, setup_ = 0, lookups_ = 0, shader_ = 0;
  std::vector<std::uint64_t> raster_, depth_, mapper_;
};

// The functional mode's observer: only the totals behind cycles.estimate.
class EstimateObserver final : public WorkObserver {
 public:
  explicit EstimateObserver(const TimingParams& p) : totals_(p) {}
  void triangle(const TriangleWork& w) override { totals_.triangle(w); }
  void lookup(const LookupWork& w) override { totals_.lookup(w); }
  bool wants_each_lookup() const override { return false; }
  void lookups(std::uint32_t unit, std::uint64_t n, std::uint64_t misses,
               std::uint32_t alu_ops_per_quad, std::uint32_t lanes) override {
    totals_.lookups(unit, n, misses, alu_ops_per_quad, lanes);
  }
  void tile(const TileWork& w) override { totals_.tile(w); }
  void frame_done() override {}
  const WorkTotals& totals() const { return totals_; }

 private:
  WorkTotals totals_;
};

// cycles.estimate (both modes).
void record_estimate(stats::Registry& registry, const WorkTotals& totals);

}  // namespace blursim::pipeline::timed

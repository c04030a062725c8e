#include "sim/pipeline/timed/timing_params.hpp"

namespace blursim::pipeline::timed {

TimingParams::TimingParams() : TimingParams(config::default_run_config()) {}

TimingParams::TimingParams(const config::RunConfig& c)
    : config::RunConfig::Timing(c.timing),
      raster_units(static_cast<std::uint32_t>(c.cache.raster_units)) {}

const char* stage_name(Stage stage) {
  switch (stage) {
    case Stage::input_assembler:
      return "input_assembler";
    case Stage::setup:
      return "setup";
    case Stage::rasterizer:
      return "rasterizer";
    case Stage::depth:
      return "depth";
    case Stage::mapper:
      return "mapper";
    case Stage::shader_array:
      return "shader_array";
    case Stage::rop:
      return "rop";
  }
  return "?";
}

std::string stage_codes() {
  std::string s;
  for (int i = 0; i < kStages; ++i)
    s += std::string(i ? ", " : "") + stage_name(static_cast<Stage>(i)) + "=" + std::to_string(i);
  return s;
}

std::string unit_name(Stage stage, std::uint32_t unit, std::uint32_t raster_units) {
  const bool per_unit =
      stage == Stage::rasterizer || stage == Stage::depth || stage == Stage::mapper;
  std::string name = stage_name(stage);
  if (per_unit && raster_units > 1) name += "_" + std::to_string(unit);
  return name;
}

WorkTotals::WorkTotals(const TimingParams& p)
    : p_(p), raster_(p.raster_units, 0), depth_(p.raster_units, 0), mapper_(p.raster_units, 0) {}

std::vector<double> WorkTotals::stage_cycles() const {
  auto most = [](const std::vector<std::uint64_t>& v) {
    return static_cast<double>(v.empty() ? 0 : *std::max_element(v.begin(), v.end()));
  };
  double mapper_max = 0.0;
  for (std::size_t u = 0; u < mapper_.size(); ++u)
    mapper_max = std::max(mapper_max,
                          static_cast<double>(TimingParams::ceil_div(mapper_[u], p_.mapper_rate)));
  return {
      static_cast<double>(TimingParams::ceil_div(triangles_, p_.ia_rate)),
      static_cast<double>(setup_),
      most(raster_),
      most(depth_),
      mapper_max,
      static_cast<double>(shader_) / static_cast<double>(p_.shader_cores),
      static_cast<double>(TimingParams::ceil_div(lookups_, p_.rop_rate)),
  };
}

double WorkTotals::estimate() const {
  const auto c = stage_cycles();
  return *std::max_element(c.begin(), c.end());
}

Stage WorkTotals::bottleneck() const {
  const auto c = stage_cycles();
  return static_cast<Stage>(std::max_element(c.begin(), c.end()) - c.begin());
}

void record_estimate(stats::Registry& registry, const WorkTotals& totals) {
  registry
      .value("cycles.estimate", "cycles",
             "max over units of the unit's work at its rate (timing.* costs, from the functional "
             "work): a bound that ignores latency and stalls; computed in both timing modes")
      .set(totals.estimate());
  registry
      .value("cycles.estimate_bottleneck", "stage",
             "the stage of cycles.estimate's busiest unit: " + stage_codes())
      .set(static_cast<double>(totals.bottleneck()));
}

}  // namespace blursim::pipeline::timed

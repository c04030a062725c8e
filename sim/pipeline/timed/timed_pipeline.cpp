#include "sim/pipeline/timed/timed_pipeline.hpp"

#include <algorithm>
#include <optional>
#include <vector>

#include "models/common/errors.hpp"
#include "sim/kernel/clock_domain.hpp"
#include "sim/kernel/engine.hpp"
#include "sim/kernel/fifo.hpp"
#include "sim/pipeline/timed/depth_unit.hpp"
#include "sim/pipeline/timed/input_assembler.hpp"
#include "sim/pipeline/timed/mapper.hpp"
#include "sim/pipeline/timed/rasterizer_unit.hpp"
#include "sim/pipeline/timed/rop.hpp"
#include "sim/pipeline/timed/setup_unit.hpp"
#include "sim/pipeline/timed/shader_array.hpp"
#include "sim/pipeline/timed/timeline.hpp"
#include "sim/pipeline/timed/work_records.hpp"

namespace blursim::pipeline::timed {
namespace {

using kernel::Cycle;
using kernel::Engine;
using kernel::Fifo;
using kernel::FifoBase;

// Queued work that makes the driver run the engine, and where a slice stops.
constexpr std::size_t kRunAtQueued = std::size_t{1} << 16;
constexpr std::size_t kRunAtTriangles = std::size_t{1} << 13;

}  // namespace

struct TimedPipeline::Impl {
  explicit Impl(const TimingParams& params)
      : p(params), clock("core", params.clock_mhz), totals(params) {
    const std::uint32_t units = p.raster_units;
    feed.tiles.resize(units);
    feed.lookups.resize(units);
    open_tiles.assign(units, 0);
    if (p.timeline) timeline.emplace(p.timeline_start, p.timeline_end, p.clock_mhz);
    Timeline* tl = timeline ? &*timeline : nullptr;
    auto cfg = [&](std::uint32_t depth) {
      return kernel::FifoConfig{depth, p.fifo_latency, depth};
    };
    auto suffix = [&](std::uint32_t u) {
      return units > 1 ? "_" + std::to_string(u) : std::string();
    };
    ia_setup =
        std::make_unique<Fifo<TriItem>>(engine, "fifos.ia_setup", clock, cfg(p.fifo_ia_setup));
    setup_shader = std::make_unique<Fifo<SetupJob>>(engine, "fifos.setup_shader", clock,
                                                    cfg(p.fifo_setup_shader));
    for (std::uint32_t u = 0; u < units; ++u) {
      setup_raster.push_back(std::make_unique<Fifo<TileBatch>>(
          engine, "fifos.setup_raster" + suffix(u), clock, cfg(p.fifo_setup_raster)));
      raster_depth.push_back(std::make_unique<Fifo<DepthItem>>(
          engine, "fifos.raster_depth" + suffix(u), clock, cfg(p.fifo_raster_depth)));
      depth_mapper.push_back(std::make_unique<Fifo<LookupBatch>>(
          engine, "fifos.depth_mapper" + suffix(u), clock, cfg(p.fifo_depth_mapper)));
      mapper_shader.push_back(std::make_unique<Fifo<QuadItem>>(
          engine, "fifos.mapper_shader" + suffix(u), clock, cfg(p.fifo_mapper_shader)));
      mapper_rop.push_back(std::make_unique<Fifo<Samples>>(engine, "fifos.mapper_rop" + suffix(u),
                                                           clock, cfg(p.fifo_mapper_rop)));
      // A completion's slot is taken at issue; at most pending_limit are outstanding per unit.
      shader_done.push_back(std::make_unique<Fifo<Completion>>(
          engine, "fifos.shader_done" + suffix(u), clock, cfg(p.pending_limit)));
    }

    ia = std::make_unique<InputAssembler>(engine, clock, tl, feed, *ia_setup, p.ia_rate);
    std::vector<Fifo<TileBatch>*> setup_out;
    for (auto& f : setup_raster) setup_out.push_back(f.get());
    setup = std::make_unique<Setup>(engine, clock, tl, feed, *ia_setup, setup_out, *setup_shader);
    for (std::uint32_t u = 0; u < units; ++u) {
      rasters.push_back(std::make_unique<Rasterizer>(engine, clock, tl, units, u, p, feed,
                                                     *setup_raster[u], *raster_depth[u]));
      depths.push_back(std::make_unique<DepthUnit>(engine, clock, tl, units, u, p, *raster_depth[u],
                                                   *depth_mapper[u]));
      mappers.push_back(std::make_unique<Mapper>(engine, clock, tl, units, u, p, feed,
                                                 *depth_mapper[u], *shader_done[u],
                                                 *mapper_shader[u], *mapper_rop[u]));
    }
    std::vector<Fifo<QuadItem>*> shader_in;
    std::vector<Fifo<Completion>*> shader_out;
    std::vector<Fifo<Samples>*> rop_in;
    for (std::uint32_t u = 0; u < units; ++u) {
      shader_in.push_back(mapper_shader[u].get());
      shader_out.push_back(shader_done[u].get());
      rop_in.push_back(mapper_rop[u].get());
    }
    shader =
        std::make_unique<ShaderArray>(engine, clock, tl, p, shader_in, shader_out, *setup_shader);
    rop = std::make_unique<Rop>(engine, clock, tl, p.rop_rate, rop_in);

    if (tl) {
      std::vector<std::pair<FifoBase*, std::vector<TimedUnit*>>> fifos;
      fifos.push_back({ia_setup.get(), {ia.get(), setup.get()}});
      fifos.push_back({setup_shader.get(), {setup.get(), shader.get()}});
      for (std::uint32_t u = 0; u < units; ++u) {
        fifos.push_back({setup_raster[u].get(), {setup.get(), rasters[u].get()}});
        fifos.push_back({raster_depth[u].get(), {rasters[u].get(), depths[u].get()}});
        fifos.push_back({depth_mapper[u].get(), {depths[u].get(), mappers[u].get()}});
        fifos.push_back({mapper_shader[u].get(), {mappers[u].get(), shader.get()}});
        fifos.push_back({mapper_rop[u].get(), {mappers[u].get(), rop.get()}});
      }
      for (auto& [fifo, ends] : fifos) {
        const std::uint32_t id = tl->add_counter(fifo->name(), "occupancy");
        for (TimedUnit* unit : ends) unit->watch(*fifo, id);
      }
    }
  }

  void close_triangle() {
    if (!open) return;
    std::uint32_t spans = 0;
    std::sort(touched.begin(), touched.end());
    for (const std::uint32_t u : touched) {
      feed.spans.push_back(UnitSpan{u, open_tiles[u]});
      open_tiles[u] = 0;
      ++spans;
    }
    touched.clear();
    feed.triangles.push_back(TriRecord{open_cost, open_job, spans});
    open = false;
  }

  // Runs the engine in slices while enough complete triangles are queued that the input
  // assembler cannot take them all within the slice: it takes at most ia_rate per cycle, and at
  // most the free slots of its FIFO plus what setup pops (one triangle per cycle at most).
  void run_slices() {
    for (;;) {
      const std::uint64_t n = feed.triangles.size();
      Cycle slice = 0;
      bool ok = false;
      if (n >= std::uint64_t{p.fifo_ia_setup} + 2) {
        slice = n - p.fifo_ia_setup - 2;
        ok = true;
      }
      if ((n - (n > 0 ? 1 : 0)) / p.ia_rate >= 1) {
        slice = std::max<Cycle>(slice, (n - 1) / p.ia_rate - 1);
        ok = true;
      }
      if (!ok) return;
      wake_input();
      // Cycles [first, first + slice]: slice + 1 steps of the input assembler at most.
      const Cycle first = ran ? clock.next_edge(engine.now() + 1) : 0;
      ran = true;
      engine.advance(clock.time_of(first + slice));  // frame_done's run settles
      if (feed.queued() < kRunAtQueued / 2 && feed.triangles.size() < kRunAtTriangles / 2) return;
    }
  }

  void wake_input() { ia->notify(kernel::wake_on_input, engine.now()); }

  bool ran = false;  // the engine has run: cycles up to its current time are processed

  TimingParams p;
  Engine engine;
  kernel::ClockDomain clock;
  mutable std::optional<Timeline> timeline;  // written once, at the end
  WorkTotals totals;
  Feed feed;
  // The triangle being reported: its setup cost and tiles per raster unit.
  bool open = false;
  std::uint32_t open_cost = 0;
  std::uint32_t open_job = 0;  // its AAS setup's core cycles on the shader array
  std::vector<std::uint32_t> open_tiles;
  std::vector<std::uint32_t> touched;
  // Lookups reported since the last tile, the unit of the first, and whether any went to another
  // unit: a mapper must get exactly its own tiles' lookups.
  std::uint64_t tile_lookups = 0;
  std::uint32_t lookup_unit = 0;
  bool mixed_units = false;
  // The shader_cost of the last lookup's (alu_ops_per_quad, lanes).
  std::uint32_t cost_ops = 0, cost_lanes = 0, cost = 0;

  std::unique_ptr<Fifo<TriItem>> ia_setup;
  std::unique_ptr<Fifo<SetupJob>> setup_shader;
  std::vector<std::unique_ptr<Fifo<TileBatch>>> setup_raster;
  std::vector<std::unique_ptr<Fifo<DepthItem>>> raster_depth;
  std::vector<std::unique_ptr<Fifo<LookupBatch>>> depth_mapper;
  std::vector<std::unique_ptr<Fifo<QuadItem>>> mapper_shader;
  std::vector<std::unique_ptr<Fifo<Samples>>> mapper_rop;
  std::vector<std::unique_ptr<Fifo<Completion>>> shader_done;
  std::unique_ptr<InputAssembler> ia;
  std::unique_ptr<Setup> setup;
  std::vector<std::unique_ptr<Rasterizer>> rasters;
  std::vector<std::unique_ptr<DepthUnit>> depths;
  std::vector<std::unique_ptr<Mapper>> mappers;
  std::unique_ptr<ShaderArray> shader;
  std::unique_ptr<Rop> rop;

  std::vector<const TimedUnit*> units() const {
    std::vector<const TimedUnit*> all{ia.get(), setup.get()};
    for (const auto& r : rasters) all.push_back(r.get());
    for (const auto& d : depths) all.push_back(d.get());
    for (const auto& m : mappers) all.push_back(m.get());
    all.push_back(shader.get());
    all.push_back(rop.get());
    return all;
  }
  const TimedUnit* busiest() const {
    const TimedUnit* best = nullptr;
    for (const TimedUnit* u : units()) {
      if (best == nullptr || u->utilization() > best->utilization() ||
          (u->utilization() == best->utilization() && u->stage() < best->stage()))
        best = u;
    }
    return best;
  }
};

TimedPipeline::TimedPipeline(const TimingParams& params) : impl_(std::make_unique<Impl>(params)) {}
TimedPipeline::~TimedPipeline() = default;

void TimedPipeline::triangle(const TriangleWork& w) {
  Impl& m = *impl_;
  m.close_triangle();
  m.totals.triangle(w);
  m.open = true;
  m.open_cost = static_cast<std::uint32_t>(m.p.setup_cost(w));
  m.open_job = static_cast<std::uint32_t>(m.p.aas_job_cost(w));
  if (m.feed.queued() >= kRunAtQueued || m.feed.triangles.size() >= kRunAtTriangles) m.run_slices();
}

void TimedPipeline::lookup(const LookupWork& w) {
  Impl& m = *impl_;
  // A tile's lookups share their material: its quads' cost is found once per change.
  if (w.alu_ops_per_quad != m.cost_ops || w.lanes != m.cost_lanes) {
    m.cost_ops = w.alu_ops_per_quad;
    m.cost_lanes = w.lanes;
    m.cost = static_cast<std::uint32_t>(m.p.shader_cost(w.alu_ops_per_quad, w.lanes));
  }
  m.totals.costed_lookups(w.unit, 1, w.outcome == cache::Outcome::miss ? 1 : 0, m.cost);
  if (m.tile_lookups++ == 0) m.lookup_unit = w.unit;
  m.mixed_units = m.mixed_units || w.unit != m.lookup_unit;
  m.feed.lookups[w.unit].push_back(LookupRecord{w.key, m.cost, w.outcome, w.lanes == 4});
}

void TimedPipeline::tile(const TileWork& w) {
  Impl& m = *impl_;
  m.totals.tile(w);
  const bool own = m.tile_lookups == 0 || (!m.mixed_units && m.lookup_unit == w.unit);
  if (!own || m.tile_lookups != w.depth_passed)
    throw InternalError("timed pipeline: a raster tile's " + std::to_string(w.depth_passed) +
                        " lookups arrived as " + std::to_string(m.tile_lookups) +
                        ", not all for its raster unit " + std::to_string(w.unit) +
                        " (does the tile span several units' screen tiles?)");
  m.tile_lookups = 0;
  m.mixed_units = false;
  m.feed.tiles[w.unit].push_back(TileRecord{w.sample_tests, w.samples_covered, w.depth_passed});
  if (m.open_tiles[w.unit]++ == 0) m.touched.push_back(w.unit);
}

void TimedPipeline::frame_done() {
  Impl& m = *impl_;
  m.close_triangle();
  m.wake_input();
  m.engine.run();
  m.ran = true;
  if (m.feed.queued() != 0 || !m.feed.spans.empty())
    throw InternalError("timed pipeline: work left over at the end of a frame");
}

const WorkTotals& TimedPipeline::totals() const {
  return impl_->totals;
}
std::uint64_t TimedPipeline::cycles() const {
  return impl_->engine.cycles(impl_->clock);
}
double TimedPipeline::frame_time_ms() const {
  return impl_->engine.frame_time_ms();
}
std::uint64_t TimedPipeline::events() const {
  return impl_->engine.events();
}
Stage TimedPipeline::bottleneck() const {
  return impl_->busiest()->stage();
}
double TimedPipeline::bottleneck_share() const {
  return impl_->busiest()->utilization();
}
std::uint64_t TimedPipeline::hits_on_pending() const {
  std::uint64_t n = 0;
  for (const auto& mapper : impl_->mappers) n += mapper->hits_on_pending();
  return n;
}

void TimedPipeline::record_stats(stats::Registry& registry, double wall_seconds) const {
  const Impl& m = *impl_;
  m.engine.record_stats(registry, m.clock);
  registry
      .value("cycles.bottleneck", "stage",
             "cycle mode: the stage of the unit with the highest busy share (of several raster "
             "units, the busiest): " +
                 stage_codes())
      .set(static_cast<double>(bottleneck()));
  registry.value("cycles.bottleneck_share", "1", "cycle mode: that unit's utilization")
      .set(bottleneck_share());
  std::uint64_t limit_stalls = 0;
  for (const auto& mapper : m.mappers) limit_stalls += mapper->pending_limit_stalls();
  registry
      .counter("timing.hits_on_pending", "lookups",
               "cycle mode: cache hits on a quad whose shading was still in flight, which waited "
               "for it (a timing event: the functional cache counts them as hits)")
      .add(hits_on_pending());
  registry
      .counter("timing.pending_limit_stalls", "stalls",
               "cycle mode: times a mapper stalled with timing.mapper.pending_limit quads pending")
      .add(limit_stalls);
  m.rop->record_samples(registry);
  registry.counter("sim.events", "events", "cycle mode: discrete events processed by the kernel")
      .add(m.engine.events());
  registry
      .value("sim.cycles_per_second", "cycles/s",
             "cycle mode: simulated cycles per wall-clock second of the whole run")
      .set(wall_seconds > 0 ? static_cast<double>(cycles()) / wall_seconds : 0.0);
}

void TimedPipeline::write_timeline(const std::filesystem::path& file) const {
  if (!impl_->timeline) throw InternalError("timed pipeline: no timeline was recorded");
  impl_->timeline->write(file);
}

void declare_timing_statistics(stats::Registry& registry) {
  TimingParams p;
  TimedPipeline model(p);
  model.record_stats(registry, 0.0);
}

}  // namespace blursim::pipeline::timed

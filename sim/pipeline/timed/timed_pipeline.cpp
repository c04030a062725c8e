#include "sim/pipeline/timed/timed_pipeline.hpp"

#include <algorithm>
#include <deque>
#include <functional>
#include <optional>
#include <queue>
#include <unordered_map>
#include <vector>

#include "sim/kernel/clock_domain.hpp"
#include "sim/kernel/engine.hpp"
#include "sim/kernel/errors.hpp"
#include "sim/kernel/fifo.hpp"
#include "sim/kernel/stages.hpp"
#include "sim/kernel/unit.hpp"
#include "sim/pipeline/timed/timeline.hpp"

namespace blursim::pipeline::timed {
namespace {

using kernel::Cycle;
using kernel::Engine;
using kernel::Fifo;
using kernel::FifoBase;
using kernel::kNoCycle;
using kernel::Next;
using kernel::State;

// Round-robin arbitration over a unit's input FIFOs (one per raster unit): the first FIFO from
// `next` on that has an item, with `next` moved past it; nullptr when none has one.
template <class T>
Fifo<T>* next_ready(const std::vector<Fifo<T>*>& inputs, std::size_t& next) {
  for (std::size_t k = 0; k < inputs.size(); ++k) {
    const std::size_t i = (next + k) % inputs.size();
    if (inputs[i]->can_pop()) {
      next = (i + 1) % inputs.size();
      return inputs[i];
    }
  }
  return nullptr;
}

// The queued work of complete triangles, consumed in order by the units.
struct TriRecord {
  std::uint32_t setup_cost = 0;
  std::uint32_t spans = 0;  // entries of Feed::spans: the raster units owning its tiles
};
struct UnitSpan {
  std::uint32_t unit = 0, tiles = 0;
};
struct TileRecord {
  std::uint32_t tests = 0, covered = 0, passed = 0;
};
struct LookupRecord {
  QuadKey key{};
  std::uint32_t shader_cycles = 0;
  Outcome outcome = Outcome::miss;
  bool keyed = false;  // a quad key (not a supersample lookup)
};

struct Feed {
  std::deque<TriRecord> triangles;
  std::deque<UnitSpan> spans;
  std::vector<std::deque<TileRecord>> tiles;
  std::vector<std::deque<LookupRecord>> lookups;
  std::size_t queued() const {
    std::size_t n = triangles.size();
    for (const auto& t : tiles) n += t.size();
    for (const auto& l : lookups) n += l.size();
    return n;
  }
};

// The FIFO items.
struct TriItem {
  std::uint32_t setup_cost = 0, spans = 0;
};
struct TileBatch {
  std::uint32_t tiles = 0;
};
struct DepthItem {
  std::uint32_t covered = 0, passed = 0;
};
struct LookupBatch {
  std::uint32_t lookups = 0;
};
struct QuadItem {
  QuadKey key{};
  std::uint32_t cycles = 0, unit = 0;
  bool keyed = false;
};
struct Completion {
  QuadKey key{};
  bool keyed = false;
};
struct Samples {
  std::uint32_t n = 0;
};

struct KeyHash {
  std::size_t operator()(const QuadKey& k) const {
    return static_cast<std::size_t>(quad_key_hash(k));
  }
};

// A unit that reports its busy intervals and its FIFOs' occupancy to the timeline, if any.
class TimedUnit : public kernel::Unit {
 public:
  TimedUnit(Engine& engine, const std::string& name, const kernel::ClockDomain& clock,
            Timeline* timeline, Stage stage)
      : Unit(engine, "units." + name, clock), timeline_(timeline), stage_(stage) {
    if (timeline_) track_ = timeline_->add_track(name);
  }
  Stage stage() const { return stage_; }
  void watch(const FifoBase& fifo, std::uint32_t counter) { watched_.emplace_back(&fifo, counter); }

 protected:
  virtual Next work(Cycle now) = 0;
  Next step(Cycle now) final {
    const Next next = work(now);
    if (timeline_) {
      if (next.busy_first > 0)
        timeline_->busy(track_, now, now + next.busy_first);
      else if (next.state == State::busy && next.at != kNoCycle)
        timeline_->busy(track_, now, next.at);
      for (const auto& [fifo, id] : watched_)
        timeline_->counter(id, now, static_cast<double>(fifo->size()));
    }
    return next;
  }
  Timeline* timeline_;

 private:
  Stage stage_;
  std::uint32_t track_ = 0;
  std::vector<std::pair<const FifoBase*, std::uint32_t>> watched_;
};

class InputAssembler final : public TimedUnit {
 public:
  InputAssembler(Engine& e, const kernel::ClockDomain& c, Timeline* t, Feed& feed,
                 Fifo<TriItem>& out, std::uint32_t rate)
      : TimedUnit(e, "input_assembler", c, t, Stage::input_assembler),
        feed_(feed),
        out_(out),
        rate_(rate) {
    out.set_producer(*this);
  }

 protected:
  Next work(Cycle /*now*/) override {
    std::uint32_t moved = 0;
    while (moved < rate_ && !feed_.triangles.empty() && out_.can_push()) {
      const TriRecord& t = feed_.triangles.front();
      out_.push(TriItem{t.setup_cost, t.spans});
      feed_.triangles.pop_front();
      ++moved;
    }
    // Out of triangles: the trace has run dry (the driver never lets that happen mid-frame).
    if (moved == 0)
      return feed_.triangles.empty() ? starved() : kernel::wait_for_output(*this, out_);
    if (feed_.triangles.empty()) return busy_then(1, starved());
    if (out_.full()) return busy_then(1, blocked());
    return busy_for(1);
  }

 private:
  Feed& feed_;
  Fifo<TriItem>& out_;
  std::uint32_t rate_;
};

class Setup final : public TimedUnit {
 public:
  Setup(Engine& e, const kernel::ClockDomain& c, Timeline* t, Feed& feed, Fifo<TriItem>& in,
        std::vector<Fifo<TileBatch>*> out)
      : TimedUnit(e, "setup", c, t, Stage::setup), feed_(feed), in_(in), out_(std::move(out)) {
    in.set_consumer(*this);
    for (auto* f : out_) f->set_producer(*this);
  }

 protected:
  Next work(Cycle /*now*/) override {
    // The previous triangle's setup is done: hand its tiles to their raster units.
    for (std::size_t i = 0; i < todo_.size();) {
      Fifo<TileBatch>& f = *out_[todo_[i].unit];
      if (f.can_push()) {
        f.push(TileBatch{todo_[i].tiles});
        todo_.erase(todo_.begin() + static_cast<std::ptrdiff_t>(i));
      } else {
        ++i;
      }
    }
    if (!todo_.empty()) return blocked();
    if (!in_.can_pop()) return kernel::wait_for_input(*this, in_);
    const TriItem t = in_.pop();
    for (std::uint32_t s = 0; s < t.spans; ++s) {
      todo_.push_back(feed_.spans.front());
      feed_.spans.pop_front();
    }
    if (todo_.empty() && !in_.head_visible()) return busy_then(t.setup_cost, starved());
    return busy_for(t.setup_cost);
  }

 private:
  Feed& feed_;
  Fifo<TriItem>& in_;
  std::vector<Fifo<TileBatch>*> out_;
  std::vector<UnitSpan> todo_;
};

class Rasterizer final : public TimedUnit {
 public:
  Rasterizer(Engine& e, const kernel::ClockDomain& c, Timeline* t, std::uint32_t units,
             std::uint32_t unit, const TimingParams& p, Feed& feed, Fifo<TileBatch>& in,
             Fifo<DepthItem>& out)
      : TimedUnit(e, unit_name(Stage::rasterizer, unit, units), c, t, Stage::rasterizer),
        p_(p),
        tiles_(feed.tiles[unit]),
        in_(in),
        out_(out) {
    in.set_consumer(*this);
    out.set_producer(*this);
  }

 protected:
  Next work(Cycle now) override {
    if (remaining_ == 0) {
      if (!in_.can_pop()) return kernel::wait_for_input(*this, in_);
      remaining_ = in_.pop().tiles;
    }
    const TileRecord& t = tiles_.front();
    const Cycle cost = p_.raster_cost(t.tests);
    if (t.covered > 0) {
      if (!out_.can_push()) return kernel::wait_for_output(*this, out_);
      out_.push(DepthItem{t.covered, t.passed}, time_of(now + cost));
    }
    tiles_.pop_front();
    --remaining_;
    if (remaining_ == 0 && !in_.head_visible()) return busy_then(cost, starved());
    return busy_for(cost);
  }

 private:
  const TimingParams& p_;
  std::deque<TileRecord>& tiles_;
  Fifo<TileBatch>& in_;
  Fifo<DepthItem>& out_;
  std::uint32_t remaining_ = 0;
};

class DepthUnit final : public TimedUnit {
 public:
  DepthUnit(Engine& e, const kernel::ClockDomain& c, Timeline* t, std::uint32_t units,
            std::uint32_t unit, const TimingParams& p, Fifo<DepthItem>& in, Fifo<LookupBatch>& out)
      : TimedUnit(e, unit_name(Stage::depth, unit, units), c, t, Stage::depth),
        p_(p),
        in_(in),
        out_(out) {
    in.set_consumer(*this);
    out.set_producer(*this);
  }

 protected:
  Next work(Cycle now) override {
    if (!in_.can_pop()) return kernel::wait_for_input(*this, in_);
    const DepthItem& d = in_.front();
    const Cycle cost = p_.depth_cost(d.covered);
    if (d.passed > 0) {
      if (!out_.can_push()) return kernel::wait_for_output(*this, out_);
      out_.push(LookupBatch{d.passed}, time_of(now + cost));
    }
    in_.pop();
    return in_.head_visible() ? busy_for(cost) : busy_then(cost, starved());
  }

 private:
  const TimingParams& p_;
  Fifo<DepthItem>& in_;
  Fifo<LookupBatch>& out_;
};

class Mapper final : public TimedUnit {
 public:
  Mapper(Engine& e, const kernel::ClockDomain& c, Timeline* t, std::uint32_t units,
         std::uint32_t unit, const TimingParams& p, Feed& feed, Fifo<LookupBatch>& in,
         Fifo<Completion>& done, Fifo<QuadItem>& to_shader, Fifo<Samples>& to_rop)
      : TimedUnit(e, unit_name(Stage::mapper, unit, units), c, t, Stage::mapper),
        p_(p),
        unit_(unit),
        lookups_(feed.lookups[unit]),
        in_(in),
        done_(done),
        to_shader_(to_shader),
        to_rop_(to_rop) {
    in.set_consumer(*this);
    done.set_consumer(*this);
    to_shader.set_producer(*this);
    to_rop.set_producer(*this);
    if (timeline_)
      hit_rate_counter_ =
          timeline_->add_counter("cache " + name().substr(6) + " hit rate", "hit_rate");
  }
  std::uint64_t hits_on_pending() const { return hits_on_pending_; }
  std::uint64_t limit_stalls() const { return limit_stalls_; }

 protected:
  Next work(Cycle now) override {
    // One push to the ROP per cycle: hit samples, and the samples of each completed quad (its
    // miss and the hits that waited for it), hit_latency cycles later.
    const bool rop_ok = to_rop_.can_push();
    std::uint32_t samples = 0;
    while (rop_ok && done_.can_pop()) {
      const Completion c = done_.pop();
      ++samples;
      if (c.keyed) {
        auto it = in_flight_.find(c.key);
        if (it == in_flight_.end())
          throw InternalError("timed mapper: completion of a quad not in flight");
        samples += it->second.waiting;
        it->second.waiting = 0;
        if (--it->second.shadings == 0) in_flight_.erase(it);
      }
      --pending_;
    }
    while (in_.can_pop()) available_ += in_.pop().lookups;
    enum class Why { none, input, limit, output } why = Why::none;
    std::uint32_t moved = 0;
    while (moved < p_.mapper_rate) {
      if (available_ == 0) {
        why = Why::input;
        break;
      }
      const LookupRecord& l = lookups_.front();
      if (l.outcome == Outcome::hit) {
        if (!rop_ok) {
          why = Why::output;
          break;
        }
        // A hit on a quad still being shaded: its sample waits for the quad's completion.
        const auto it = l.keyed ? in_flight_.find(l.key) : in_flight_.end();
        if (it != in_flight_.end()) {
          ++it->second.waiting;
          ++hits_on_pending_;
        } else {
          ++samples;
        }
        ++window_hits_;
      } else {
        if (pending_ >= p_.pending_limit) {
          if (!limited_) ++limit_stalls_;
          limited_ = true;
          why = Why::limit;
          break;
        }
        if (!to_shader_.can_push()) {
          why = Why::output;
          break;
        }
        to_shader_.push(QuadItem{l.key, l.shader_cycles, unit_, l.keyed});
        if (l.keyed) ++in_flight_[l.key].shadings;
        ++pending_;
      }
      limited_ = false;
      lookups_.pop_front();
      --available_;
      ++moved;
      if (timeline_ && ++window_lookups_ == kHitRateWindow) {
        timeline_->counter(hit_rate_counter_, now,
                           static_cast<double>(window_hits_) / static_cast<double>(kHitRateWindow));
        window_lookups_ = window_hits_ = 0;
      }
    }
    if (samples > 0) to_rop_.push(Samples{samples}, time_of(now + p_.hit_latency));
    // Waiting for lookups or completions (inputs), for a pending entry to free (a completion,
    // an input), or for space in an output.
    Next wait = starved();
    if (why == Why::limit) wait = Next{State::blocked, kNoCycle, kernel::wake_on_input, 0};
    if (why == Why::output) wait = blocked();
    if (moved == 0 && samples == 0) return wait;
    if (why == Why::none) return busy_for(1);
    return busy_then(1, wait);
  }

 private:
  static constexpr std::uint32_t kHitRateWindow = 256;
  const TimingParams& p_;
  std::uint32_t unit_;
  std::deque<LookupRecord>& lookups_;
  Fifo<LookupBatch>& in_;
  Fifo<Completion>& done_;
  Fifo<QuadItem>& to_shader_;
  Fifo<Samples>& to_rop_;
  struct InFlight {
    std::uint32_t shadings = 0;  // more than one if the quad missed again while being shaded
    std::uint32_t waiting = 0;   // samples of hits waiting for it
  };
  std::unordered_map<QuadKey, InFlight, KeyHash> in_flight_;
  std::uint64_t available_ = 0;  // lookups whose tile has reached the mapper
  std::uint32_t pending_ = 0;
  bool limited_ = false;
  std::uint64_t hits_on_pending_ = 0, limit_stalls_ = 0;
  std::uint32_t hit_rate_counter_ = 0, window_lookups_ = 0, window_hits_ = 0;
};

class ShaderArray final : public TimedUnit {
 public:
  ShaderArray(Engine& e, const kernel::ClockDomain& c, Timeline* t, const TimingParams& p,
              std::vector<Fifo<QuadItem>*> in, std::vector<Fifo<Completion>*> done)
      : TimedUnit(e, "shader_array", c, t, Stage::shader_array),
        p_(p),
        in_(std::move(in)),
        done_(std::move(done)),
        core_free_(p.shader_cores, 0) {
    for (auto* f : in_) f->set_consumer(*this);
    for (auto* f : done_) f->set_producer(*this);
  }

  void record_stats(stats::Registry& registry) const override {
    Unit::record_stats(registry);
    const double total = static_cast<double>(total_cycles()) * static_cast<double>(p_.shader_cores);
    registry
        .value(name() + ".core_utilization", "1",
               "issue cycles of the quads shaded / (cores · cycles): the cores' mean occupancy "
               "(busy counts only cycles with every core occupied)")
        .set(total > 0 ? static_cast<double>(core_cycles_) / total : 0.0);
  }

 protected:
  Next work(Cycle now) override {
    while (!finishing_.empty() && finishing_.top() <= now) finishing_.pop();
    bool blocked_out = false, at_limit = false;
    for (Cycle& core : core_free_) {
      if (core > now) continue;
      if (finishing_.size() >= p_.quads_in_flight) {
        at_limit = true;
        break;
      }
      Fifo<QuadItem>* src = next_ready(in_, next_input_);
      if (src == nullptr) break;
      Fifo<Completion>& done = *done_[src->front().unit];
      if (!done.can_push()) {
        blocked_out = true;
        break;
      }
      const QuadItem q = src->pop();
      core = now + q.cycles;
      core_cycles_ += q.cycles;
      const Cycle finished = now + q.cycles + p_.shader_latency;
      done.push(Completion{q.key, q.keyed}, time_of(finished));
      finishing_.push(finished);
    }
    Cycle next_free = kNoCycle;
    bool any_free = false;
    for (const Cycle core : core_free_) {
      if (core <= now)
        any_free = true;
      else
        next_free = std::min(next_free, core);
    }
    if (!any_free) return Next{State::busy, next_free, kernel::wake_never, 0};
    if (at_limit) return wait_until(State::blocked, finishing_.top(), kernel::wake_never);
    return blocked_out ? blocked() : starved();
  }

 private:
  const TimingParams& p_;
  std::vector<Fifo<QuadItem>*> in_;
  std::vector<Fifo<Completion>*> done_;
  std::vector<Cycle> core_free_;  // per core: the first cycle it is free
  // The completion cycles of the quads in flight, earliest on top.
  std::priority_queue<Cycle, std::vector<Cycle>, std::greater<>> finishing_;
  std::size_t next_input_ = 0;
  std::uint64_t core_cycles_ = 0;
};

class Rop final : public TimedUnit {
 public:
  Rop(Engine& e, const kernel::ClockDomain& c, Timeline* t, std::uint32_t rate,
      std::vector<Fifo<Samples>*> in)
      : TimedUnit(e, "rop", c, t, Stage::rop), rate_(rate), in_(std::move(in)) {
    for (auto* f : in_) f->set_consumer(*this);
  }
  std::uint64_t samples() const { return samples_; }

 protected:
  Next work(Cycle /*now*/) override {
    std::uint32_t budget = rate_;
    while (budget > 0) {
      if (partial_ == 0) {
        Fifo<Samples>* src = next_ready(in_, next_input_);
        if (src == nullptr) break;
        partial_ = src->pop().n;
      }
      const std::uint32_t take = std::min(partial_, budget);
      partial_ -= take;
      budget -= take;
      samples_ += take;
    }
    if (budget == rate_) return starved();
    bool more = partial_ > 0;
    for (const auto* f : in_) more = more || f->head_visible();
    return more ? busy_for(1) : busy_then(1, starved());
  }

 private:
  std::uint32_t rate_;
  std::vector<Fifo<Samples>*> in_;
  std::uint32_t partial_ = 0;
  std::size_t next_input_ = 0;
  std::uint64_t samples_ = 0;
};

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
    setup = std::make_unique<Setup>(engine, clock, tl, feed, *ia_setup, setup_out);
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
    shader = std::make_unique<ShaderArray>(engine, clock, tl, p, shader_in, shader_out);
    rop = std::make_unique<Rop>(engine, clock, tl, p.rop_rate, rop_in);

    if (tl) {
      std::vector<std::pair<FifoBase*, std::vector<TimedUnit*>>> fifos;
      fifos.push_back({ia_setup.get(), {ia.get(), setup.get()}});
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
    feed.triangles.push_back(TriRecord{open_cost, spans});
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
      engine.run(clock.time_of(first + slice));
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
  std::vector<std::uint32_t> open_tiles;
  std::vector<std::uint32_t> touched;
  // Lookups reported since the last tile, the unit of the first, and whether any went to another
  // unit: a mapper must get exactly its own tiles' lookups.
  std::uint64_t tile_lookups = 0;
  std::uint32_t lookup_unit = 0;
  bool mixed_units = false;

  std::unique_ptr<Fifo<TriItem>> ia_setup;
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
  if (m.feed.queued() >= kRunAtQueued || m.feed.triangles.size() >= kRunAtTriangles) m.run_slices();
}

void TimedPipeline::lookup(const LookupWork& w) {
  Impl& m = *impl_;
  m.totals.lookup(w);
  if (m.tile_lookups++ == 0) m.lookup_unit = w.unit;
  m.mixed_units = m.mixed_units || w.unit != m.lookup_unit;
  m.feed.lookups[w.unit].push_back(
      LookupRecord{w.key, static_cast<std::uint32_t>(m.p.shader_cost(w.alu_ops_per_quad, w.lanes)),
                   w.outcome, w.lanes == 4});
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
  for (const auto& m : impl_->mappers) n += m->hits_on_pending();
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
  for (const auto& mapper : m.mappers) limit_stalls += mapper->limit_stalls();
  registry
      .counter("timing.hits_on_pending", "lookups",
               "cycle mode: cache hits on a quad whose shading was still in flight, which waited "
               "for it (a timing event: the functional cache counts them as hits)")
      .add(hits_on_pending());
  registry
      .counter("timing.pending_limit_stalls", "stalls",
               "cycle mode: times a mapper stalled with timing.mapper.pending_limit quads pending")
      .add(limit_stalls);
  registry
      .counter("timing.rop_samples", "samples",
               "cycle mode: samples written by the ROP (= shading.lookups)")
      .add(m.rop->samples());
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

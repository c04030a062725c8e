// Ready-made units for pipelines of rate-limited stages: a Source that emits a count of items, a
// Stage that transforms items from one FIFO into another, and a Sink that consumes them, each at a
// rate of `items` every `cycles` cycles of its clock. A Stage's latency delays its outputs'
// visibility (the output FIFO's latency counts from the end of the stage's own); the output slot
// is taken when the stage starts an item, as a credit would be, so a stage of rate r and latency
// l needs an output FIFO of depth about r · (l + fifo latency + 1) to run at full rate.
//
//   Engine engine;
//   ClockDomain core("core", 1000.0);
//   Fifo<int> link(engine, "fifo.link", core, {.depth = 4, .latency = 2, .bandwidth = 1});
//   Source source(engine, "unit.source", core, link, 1000, Rate{1, 1},
//                 [](std::uint64_t i) { return static_cast<int>(i); });
//   Sink sink(engine, "unit.sink", core, link, Rate{1, 3});
//   engine.run();  // engine.cycles(core) == 2 + 3 * 1000
//
// Units with other behaviour derive from Unit directly; these are the pattern to copy. Each says,
// after its work, whether it will have more to do when its busy cycles end (busy_for) or will be
// starved or blocked then unless a FIFO changes (busy_then), which saves a step per item in a
// unit that waits on its neighbours.
#pragma once

#include <cstdint>
#include <string>
#include <utility>

#include "sim/kernel/clock_domain.hpp"
#include "sim/kernel/engine.hpp"
#include "sim/kernel/fifo.hpp"
#include "sim/kernel/unit.hpp"

namespace blursim::kernel {

// `items` items every `cycles` cycles (both at least 1): {4, 1} is four per cycle, {1, 4} one
// every fourth cycle.
struct Rate {
  std::uint32_t items = 1;
  std::uint32_t cycles = 1;
};

// Throws UsageError naming the unit unless both parts of rate are at least 1.
void check_rate(const std::string& unit, Rate rate);

// The wait of a unit that moved nothing because of `fifo`: for its contents (starved on an input,
// blocked on an output), or for its port until the FIFO's next cycle when the contents allow a
// move but this cycle's bandwidth is used up.
inline Next wait_for_input(const Unit& unit, const FifoBase& fifo) {
  if (!fifo.head_visible()) return {State::starved, kNoCycle, wake_on_input, 0};
  return {State::starved, unit.clock().next_edge(fifo.next_cycle_time()), wake_on_input, 0};
}
inline Next wait_for_output(const Unit& unit, const FifoBase& fifo) {
  if (fifo.full()) return {State::blocked, kNoCycle, wake_on_output, 0};
  return {State::blocked, unit.clock().next_edge(fifo.next_cycle_time()), wake_on_output, 0};
}

// Emits generate(0), ..., generate(count - 1) into out as fast as rate and out allow.
template <class T, class Generate>
class Source : public Unit {
 public:
  Source(Engine& engine, std::string name, const ClockDomain& clock, Fifo<T>& out,
         std::uint64_t count, Rate rate, Generate generate, Priority priority = 0)
      : Unit(engine, std::move(name), clock, priority),
        out_(out),
        count_(count),
        rate_(rate),
        generate_(std::move(generate)) {
    check_rate(this->name(), rate);
    out.set_producer(*this);
  }

  std::uint64_t emitted() const { return emitted_; }

 protected:
  Next step(Cycle /*now*/) override {
    std::uint32_t moved = 0;
    while (moved < rate_.items && emitted_ < count_ && out_.can_push()) {
      out_.push(generate_(emitted_));
      ++emitted_;
      ++moved;
    }
    if (emitted_ == count_) return moved > 0 ? busy_then(rate_.cycles, done()) : done();
    if (moved == 0) return wait_for_output(*this, out_);
    return out_.full() ? busy_then(rate_.cycles, blocked()) : busy_for(rate_.cycles);
  }

 private:
  Fifo<T>& out_;
  std::uint64_t count_;
  Rate rate_;
  Generate generate_;
  std::uint64_t emitted_ = 0;
};

// Pops from in, pushes transform(item) to out, visible `latency` cycles later (plus out's latency).
template <class In, class Out, class Transform>
class Stage : public Unit {
 public:
  Stage(Engine& engine, std::string name, const ClockDomain& clock, Fifo<In>& in, Fifo<Out>& out,
        Rate rate, Cycle latency, Transform transform, Priority priority = 0)
      : Unit(engine, std::move(name), clock, priority),
        in_(in),
        out_(out),
        rate_(rate),
        latency_(latency),
        transform_(std::move(transform)) {
    check_rate(this->name(), rate);
    in.set_consumer(*this);
    out.set_producer(*this);
  }

  std::uint64_t processed() const { return processed_; }

 protected:
  Next step(Cycle now) override {
    const Time done_at = time_of(now + latency_);
    std::uint32_t moved = 0;
    while (moved < rate_.items) {
      if (!in_.can_pop()) {
        if (moved == 0) return wait_for_input(*this, in_);
        break;
      }
      if (!out_.can_push()) {
        if (moved == 0) return wait_for_output(*this, out_);
        break;
      }
      out_.push(transform_(in_.pop()), done_at);
      ++moved;
    }
    processed_ += moved;
    if (!in_.head_visible()) return busy_then(rate_.cycles, starved());
    if (out_.full()) return busy_then(rate_.cycles, blocked());
    return busy_for(rate_.cycles);
  }

 private:
  Fifo<In>& in_;
  Fifo<Out>& out_;
  Rate rate_;
  Cycle latency_;
  Transform transform_;
  std::uint64_t processed_ = 0;
};

// Accepts and ignores any item and cycle.
struct Discard {
  template <class T>
  void operator()(T&& /*item*/, Cycle /*now*/) const {}
};

// Pops from in at rate and hands each item to consume(item, cycle).
template <class T, class Consume = Discard>
class Sink : public Unit {
 public:
  Sink(Engine& engine, std::string name, const ClockDomain& clock, Fifo<T>& in, Rate rate,
       Consume consume = {}, Priority priority = 0)
      : Unit(engine, std::move(name), clock, priority),
        in_(in),
        rate_(rate),
        consume_(std::move(consume)) {
    check_rate(this->name(), rate);
    in.set_consumer(*this);
  }

  std::uint64_t consumed() const { return consumed_; }
  // The cycle of the last pop (kNoCycle before the first).
  Cycle last_pop_cycle() const { return last_pop_; }

 protected:
  Next step(Cycle now) override {
    std::uint32_t moved = 0;
    while (moved < rate_.items && in_.can_pop()) {
      consume_(in_.pop(), now);
      ++moved;
    }
    if (moved == 0) return wait_for_input(*this, in_);
    consumed_ += moved;
    last_pop_ = now;
    return in_.head_visible() ? busy_for(rate_.cycles) : busy_then(rate_.cycles, starved());
  }

 private:
  Fifo<T>& in_;
  Rate rate_;
  Consume consume_;
  std::uint64_t consumed_ = 0;
  Cycle last_pop_ = kNoCycle;
};

}  // namespace blursim::kernel

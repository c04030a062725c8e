#include "sim/pipeline/timed/setup_unit.hpp"

#include <cstddef>
#include <utility>

#include "sim/kernel/stages.hpp"

namespace blursim::pipeline::timed {

Setup::Setup(kernel::Engine& e, const kernel::ClockDomain& c, Timeline* t, Feed& feed,
             kernel::Fifo<TriItem>& in, std::vector<kernel::Fifo<TileBatch>*> out,
             kernel::Fifo<SetupJob>& jobs)
    : TimedUnit(e, "setup", c, t, Stage::setup),
      feed_(feed),
      in_(in),
      out_(std::move(out)),
      jobs_(jobs) {
  in.set_consumer(*this);
  for (auto* f : out_) f->set_producer(*this);
  jobs.set_producer(*this);
}

kernel::Next Setup::work(kernel::Cycle /*now*/) {
  // The previous triangle's setup is done: hand its AAS setup to the shader array and its tiles
  // to their raster units.
  if (job_ > 0 && jobs_.can_push()) {
    jobs_.push(SetupJob{job_});
    job_ = 0;
  }
  for (std::size_t i = 0; i < todo_.size();) {
    kernel::Fifo<TileBatch>& f = *out_[todo_[i].unit];
    if (f.can_push()) {
      f.push(TileBatch{todo_[i].tiles});
      todo_.erase(todo_.begin() + static_cast<std::ptrdiff_t>(i));
    } else {
      ++i;
    }
  }
  if (!todo_.empty() || job_ > 0) return blocked();
  if (!in_.can_pop()) return kernel::wait_for_input(*this, in_);
  const TriItem t = in_.pop();
  job_ = t.aas_job;
  for (std::uint32_t s = 0; s < t.spans; ++s) {
    todo_.push_back(feed_.spans.front());
    feed_.spans.pop_front();
  }
  if (todo_.empty() && job_ == 0 && !in_.head_visible()) return busy_then(t.setup_cost, starved());
  return busy_for(t.setup_cost);
}

}  // namespace blursim::pipeline::timed

// Drives a cache (the model or a reference) through a stream of keys the way the mappers do: the
// functional driver fills at once; the timed one keeps up to `in_flight` quads shading, fills the
// oldest when that many are pending, and on a stall fills the oldest and retries.
#pragma once

#include <cstdint>
#include <deque>
#include <vector>

#include "models/cache/memo_cache.hpp"

namespace blursim::test {

template <class Cache>
std::vector<Outcome> drive(Cache& cache, const std::vector<QuadKey>& stream, bool functional,
                           std::uint32_t in_flight) {
  std::vector<Outcome> outcomes;
  outcomes.reserve(stream.size());
  std::deque<QuadKey> shading;
  for (const QuadKey& key : stream) {
    for (;;) {
      const Outcome o = cache.lookup(key);
      outcomes.push_back(o);
      if (o == Outcome::miss && !functional) shading.push_back(key);
      if (o != Outcome::stall) break;
      cache.fill(shading.front());  // a stall needs something pending, so shading is not empty
      shading.pop_front();
    }
    while (shading.size() > in_flight) {
      cache.fill(shading.front());
      shading.pop_front();
    }
  }
  return outcomes;
}

}  // namespace blursim::test

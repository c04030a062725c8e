// Drives a cache (the model or a reference) through a stream of keys, as the functional pipeline
// does, and returns the outcome of every lookup.
#pragma once

#include <vector>

#include "models/cache/memo_cache.hpp"

namespace blursim::test {

template <class Cache>
std::vector<cache::Outcome> drive(Cache& cache, const std::vector<cache::QuadKey>& stream) {
  std::vector<cache::Outcome> outcomes;
  outcomes.reserve(stream.size());
  for (const cache::QuadKey& key : stream) outcomes.push_back(cache.lookup(key));
  return outcomes;
}

}  // namespace blursim::test

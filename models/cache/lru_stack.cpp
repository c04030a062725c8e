#include "models/cache/lru_stack.hpp"

#include <algorithm>
#include <string>

#include "models/common/errors.hpp"

namespace blursim::cache {
namespace {

std::vector<std::uint32_t> checked(std::vector<std::uint32_t> capacities) {
  if (capacities.empty()) throw InternalError("LruStack: no capacity");
  for (std::size_t k = 0; k < capacities.size(); ++k) {
    if (capacities[k] < 1 || capacities[k] > MemoCacheConfig::max_capacity ||
        (k > 0 && capacities[k] <= capacities[k - 1]))
      throw InternalError("LruStack: capacities must be ascending, distinct and 1.." +
                          std::to_string(MemoCacheConfig::max_capacity));
  }
  return capacities;
}

}  // namespace

LruStack::LruStack(std::vector<std::uint32_t> capacities)
    : capacities_(checked(std::move(capacities))),
      keys_(capacities_.back()),
      prev_(capacities_.back(), none),
      next_(capacities_.back(), none),
      level_(capacities_.back(), 0),
      boundary_(capacities_.size(), none),
      index_(capacities_.back()),
      at_level_(capacities_.size() + 1, 0) {}

void LruStack::unlink(std::uint32_t slot) {
  const std::uint32_t p = prev_[slot], n = next_[slot];
  (p == none ? head_ : next_[p]) = n;
  (n == none ? tail_ : prev_[n]) = p;
}

void LruStack::push_front(std::uint32_t slot) {
  prev_[slot] = none;
  next_[slot] = head_;
  (head_ == none ? tail_ : prev_[head_]) = slot;
  head_ = slot;
}

void LruStack::shift_boundaries(std::uint32_t levels, std::uint32_t front) {
  for (std::uint32_t k = 0; k < levels; ++k) {
    const std::uint32_t b = boundary_[k];
    level_[b] = k + 1;
    boundary_[k] = prev_[b] == none ? front : prev_[b];
  }
}

LruStack::Access LruStack::access(const QuadKey& key) {
  const std::uint64_t hash = quad_key_hash(key);
  const auto levels = static_cast<std::uint32_t>(capacities_.size());
  ++lookups_;

  const std::uint32_t found = index_.find(key, hash, keys_);
  if (found != KeyIndex::none) {
    const std::uint32_t level = level_[found];
    ++at_level_[level];
    if (found != head_) {
      // Every entry above the key moves one down: those at the boundaries of the smaller
      // capacities leave them; the key's own boundary, if it is there, passes to the entry above.
      shift_boundaries(level, found);
      // (A key in the stack is held by the largest capacity: level < levels.)
      if (boundary_[level] == found) boundary_[level] = prev_[found];
      unlink(found);
      push_front(found);
      level_[found] = 0;
    }
    return {level, found};
  }

  ++at_level_[levels];
  // The capacities the stack fills (at most its size), whose boundaries exist.
  const auto filled = static_cast<std::uint32_t>(
      std::upper_bound(capacities_.begin(), capacities_.end(), size_) - capacities_.begin());
  std::uint32_t slot;
  if (size_ == slots()) {
    // Full: the least recent key leaves the largest cache, its slot takes the new one.
    slot = tail_;
    shift_boundaries(filled, slot);
    unlink(slot);
    index_.erase(quad_key_hash(keys_[slot]), slot);
  } else {
    slot = size_++;
    shift_boundaries(filled, slot);
    // The capacity the stack now fills exactly: its last entry is the old least recent one.
    if (filled < levels && capacities_[filled] == size_)
      boundary_[filled] = tail_ == none ? slot : tail_;
  }
  keys_[slot] = key;
  index_.insert(hash, slot);
  push_front(slot);
  level_[slot] = 0;
  return {levels, slot};
}

MemoCacheCounters LruStack::counters(std::uint32_t level) const {
  MemoCacheCounters c;
  c.lookups = lookups_;
  for (std::uint32_t k = 0; k <= level; ++k) c.hits += at_level_[k];
  c.misses = c.lookups - c.hits;
  // A fully associative cache fills once per distinct key until full and then evicts at every
  // miss; it has seen min(capacity, distinct keys) of them, as the stack has (capped at its
  // largest capacity, which is at least this one).
  c.evictions = c.misses - std::min<std::uint64_t>(capacities_[level], size_);
  return c;
}

}  // namespace blursim::cache

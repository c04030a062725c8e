#include "models/cache/memo_cache.hpp"

#include <algorithm>
#include <bit>
#include <stdexcept>
#include <string>

namespace blursim {
namespace {

const MemoCacheConfig& validated(const MemoCacheConfig& c) {
  const std::string where = "memo cache (capacity " + std::to_string(c.capacity) + ", ways " +
                            std::to_string(c.ways) + "): ";
  if (c.capacity < 1 || c.capacity > MemoCacheConfig::max_capacity) {
    throw std::invalid_argument(where + "capacity must be between 1 and " +
                                std::to_string(MemoCacheConfig::max_capacity) + " quads");
  }
  if (c.ways > c.capacity) {
    throw std::invalid_argument(where + "ways must not exceed the capacity; use ways 0 for a "
                                        "fully associative cache");
  }
  if (c.ways != 0 && c.capacity % c.ways != 0) {
    throw std::invalid_argument(where + "capacity must be a multiple of ways (sets = capacity / "
                                        "ways); pick ways dividing the capacity, or 0");
  }
  if (c.policy == ReplacementPolicyKind::tree_plru && c.ways != 0 && !std::has_single_bit(c.ways)) {
    throw std::invalid_argument(where + "tree_plru needs a power-of-two number of ways");
  }
  to_string(c.policy);  // rejects a kind outside the enumeration
  return c;
}

}  // namespace

MemoCacheCounters& MemoCacheCounters::operator+=(const MemoCacheCounters& o) {
  lookups += o.lookups;
  hits += o.hits;
  misses += o.misses;
  evictions += o.evictions;
  return *this;
}

MemoCache::MemoCache(const MemoCacheConfig& config)
    : config_(validated(config)),
      sets_(config.ways == 0 ? 1 : config.capacity / config.ways),
      ways_(config.ways == 0 ? config.capacity : config.ways),
      pow2_sets_(std::has_single_bit(sets_)),
      keys_(config.capacity),
      used_(sets_, 0),
      index_(config.capacity),
      policy_(make_replacement_policy(config.policy, {sets_, ways_, config.seed})) {}

Outcome MemoCache::lookup(const QuadKey& key) {
  const std::uint64_t hash = quad_key_hash(key);
  const std::uint32_t set = set_of_hash(hash);
  const std::size_t base = std::size_t{set} * ways_;
  ++counters_.lookups;

  const std::uint32_t found = index_.find(key, hash, keys_);
  if (found != KeyIndex::none) {
    policy_->on_hit(set, static_cast<std::uint32_t>(found - base));
    ++counters_.hits;
    return Outcome::hit;
  }

  std::uint32_t way;
  if (used_[set] < ways_) {
    way = used_[set]++;
    ++occupied_;
  } else {
    way = policy_->victim(set);
    if (way >= ways_) {
      throw std::logic_error("memo cache: replacement policy " +
                             std::string(to_string(config_.policy)) + " chose way " +
                             std::to_string(way) + " of " + std::to_string(ways_));
    }
    const auto victim = static_cast<std::uint32_t>(base + way);
    index_.erase(quad_key_hash(keys_[victim]), victim);
    policy_->on_evict(set, way);
    ++counters_.evictions;
  }

  const auto entry = static_cast<std::uint32_t>(base + way);
  keys_[entry] = key;
  index_.insert(hash, entry);
  policy_->on_insert(set, way);
  ++counters_.misses;
  return Outcome::miss;
}

bool MemoCache::contains(const QuadKey& key) const {
  return index_.find(key, quad_key_hash(key), keys_) != KeyIndex::none;
}

void MemoCache::clear() {
  std::fill(used_.begin(), used_.end(), 0);
  index_.clear();
  policy_ = make_replacement_policy(config_.policy, {sets_, ways_, config_.seed});
  occupied_ = 0;
}

}  // namespace blursim

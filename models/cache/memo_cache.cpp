#include "models/cache/memo_cache.hpp"

#include <bit>
#include <string>

namespace blursim::cache {
namespace {

// A configuration error, prefixed with which cache.
[[noreturn]] void reject(const MemoCacheConfig& c, MemoCacheSetting setting,
                         const std::string& why) {
  throw MemoCacheConfigError(setting, "memo cache (capacity " + std::to_string(c.capacity) +
                                          ", ways " + std::to_string(c.ways) + "): " + why);
}

// The geometry: sets of ways, ways dividing the capacity.
const MemoCacheConfig& validated(const MemoCacheConfig& c) {
  if (c.capacity < 1 || c.capacity > MemoCacheConfig::max_capacity) {
    reject(c, MemoCacheSetting::capacity,
           "capacity must be between 1 and " + std::to_string(MemoCacheConfig::max_capacity) +
               " quads");
  }
  if (c.ways > c.capacity) {
    reject(c, MemoCacheSetting::ways,
           "ways must not exceed the capacity; use ways 0 for a fully associative cache");
  }
  if (c.ways != 0 && c.capacity % c.ways != 0) {
    reject(c, MemoCacheSetting::ways,
           "capacity must be a multiple of ways (sets = capacity / ways); pick ways dividing the "
           "capacity, or 0");
  }
  return c;
}

std::uint32_t sets_of(const MemoCacheConfig& c) {
  return c.ways == 0 ? 1 : c.capacity / c.ways;
}
std::uint32_t ways_of(const MemoCacheConfig& c) {
  return c.ways == 0 ? c.capacity : c.ways;
}

// The configured policy for a valid geometry.
std::unique_ptr<ReplacementPolicy> make_policy(const MemoCacheConfig& c) {
  const auto* entry = ReplacementPolicyRegistry::find(c.policy);
  if (!entry) {
    std::string accepted;
    for (const std::string& n : ReplacementPolicyRegistry::names())
      accepted += (accepted.empty() ? "" : ", ") + n;
    reject(c, MemoCacheSetting::policy,
           "unknown replacement policy '" + c.policy + "': use one of " + accepted);
  }
  try {
    return entry->factory({sets_of(c), ways_of(c), c.seed});
  } catch (const UsageError& e) {
    reject(c, MemoCacheSetting::policy, e.what());
  }
}

}  // namespace

void validate(const MemoCacheConfig& config) {
  make_policy(validated(config));
}

MemoCacheCounters& MemoCacheCounters::operator+=(const MemoCacheCounters& o) {
  lookups += o.lookups;
  hits += o.hits;
  misses += o.misses;
  evictions += o.evictions;
  return *this;
}

MemoCache::MemoCache(const MemoCacheConfig& config)
    : config_(validated(config)),
      sets_(sets_of(config)),
      ways_(ways_of(config)),
      pow2_sets_(std::has_single_bit(sets_)),
      keys_(config.capacity),
      used_(sets_, 0),
      index_(config.capacity),
      policy_(make_policy(config)) {}

MemoCache::Access MemoCache::access(const QuadKey& key) {
  ++counters_.lookups;
  // The key of the last lookup is still in the entry that lookup left it in (only a lookup
  // changes the contents), and most lookups repeat it (a quad's samples come one after another):
  // a hit that needs neither the hash nor the index. The policy sees the same hit.
  if (last_entry_ != KeyIndex::none && key == keys_[last_entry_]) {
    policy_->on_hit(last_set_, last_entry_ - last_set_ * ways_);
    ++counters_.hits;
    return {Outcome::hit, last_entry_};
  }
  const std::uint64_t hash = quad_key_hash(key);
  const std::uint32_t set = set_of_hash(hash);
  const std::size_t base = std::size_t{set} * ways_;
  last_set_ = set;

  const std::uint32_t found = index_.find(key, hash, keys_);
  if (found != KeyIndex::none) {
    policy_->on_hit(set, static_cast<std::uint32_t>(found - base));
    ++counters_.hits;
    last_entry_ = found;
    return {Outcome::hit, found};
  }

  std::uint32_t way;
  if (used_[set] < ways_) {
    way = used_[set]++;
  } else {
    way = policy_->victim(set);
    if (way >= ways_) {
      throw InternalError("memo cache: replacement policy " + config_.policy + " chose way " +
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
  last_entry_ = entry;
  return {Outcome::miss, entry};
}

bool MemoCache::contains(const QuadKey& key) const {
  return index_.find(key, quad_key_hash(key), keys_) != KeyIndex::none;
}

}  // namespace blursim::cache

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <string>
#include <vector>

#include "sim/config/suggest.hpp"

namespace blursim::config {
namespace {

TEST(EditDistance, MatchesHandComputedValues) {
  EXPECT_EQ(edit_distance("", ""), 0u);
  EXPECT_EQ(edit_distance("abc", ""), 3u);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(edit_distance("capacity_quads", "capacity_qauds"), 2u);
  EXPECT_EQ(edit_distance("lru", "lur"), 2u);
}

TEST(ClosestKey, PrefersTheSameLeafInAnotherGroup) {
  const std::vector<std::string> known = {"cache.capacity_quads", "cache.ways", "shading.mode"};
  EXPECT_EQ(closest_key("capacity_quads", known), "cache.capacity_quads");
  EXPECT_EQ(closest_key("cache.wyas", known), "cache.ways");
  EXPECT_EQ(closest_key("shading.mdoe", known), "shading.mode");
}

TEST(ClosestKey, NothingWhenFarAway) {
  EXPECT_FALSE(closest_key("banana", {"cache.capacity_quads", "seed"}).has_value());
}

// The definition, with every distance computed: the closest of the whole paths and of the last
// components, the first of equals, if within a third of the unknown leaf (at least 2).
std::optional<std::string> closest_key_by_definition(const std::string& unknown,
                                                     const std::vector<std::string>& known) {
  const auto leaf = [](const std::string& p) { return p.substr(p.rfind('.') + 1); };
  for (const auto& k : known)
    if (leaf(k) == leaf(unknown)) return k;
  std::optional<std::string> best;
  std::size_t best_distance = 0;
  for (const auto& k : known) {
    const std::size_t d =
        std::min(edit_distance(unknown, k), edit_distance(leaf(unknown), leaf(k)));
    if (!best || d < best_distance) {
      best = k;
      best_distance = d;
    }
  }
  if (best && best_distance <= std::max<std::size_t>(2, leaf(unknown).size() / 3)) return best;
  return std::nullopt;
}

TEST(ClosestKey, SkippingHopelessComparisonsGivesTheDefinitionsAnswer) {
  const std::vector<std::string> known = {
      "cache.capacity_quads", "cache.ways",   "cache.policy", "shading.mode", "seed",
      "frame.width",          "frame.height", "frame.spp",    "aas.epsilon",  "timing.mode"};
  std::mt19937 rng(7);
  const std::string letters = "abcdefghijklmnopqrstuvwxyz_.";
  for (int n = 0; n < 3000; ++n) {
    std::string unknown = known[rng() % known.size()];
    // a few edits, or a random key of any length up to 80
    if (rng() % 4 == 0) {
      unknown.assign(rng() % 80, 'a');
      for (char& c : unknown) c = letters[rng() % letters.size()];
    } else {
      for (auto e = rng() % 6; e > 0; --e) {
        const std::size_t at = rng() % (unknown.size() + 1);
        const char c = letters[rng() % letters.size()];
        switch (rng() % 3) {
          case 0:
            unknown.insert(at, 1, c);
            break;
          case 1:
            if (at < unknown.size()) unknown.erase(at, 1);
            break;
          default:
            if (at < unknown.size()) unknown[at] = c;
        }
      }
    }
    EXPECT_EQ(closest_key(unknown, known), closest_key_by_definition(unknown, known)) << unknown;
  }
}

TEST(ClosestKey, AHugeUnknownKeyGetsNoSuggestion) {
  // 64 KB, as a fuzzer writes: no key is within a third of it, and none is compared.
  EXPECT_FALSE(closest_key(std::string(65536, 'w'), {"cache.ways", "frame.width"}).has_value());
  EXPECT_FALSE(
      closest_key("frame." + std::string(65536, 'w'), {"frame.width", "frame.height"}).has_value());
}

}  // namespace
}  // namespace blursim::config

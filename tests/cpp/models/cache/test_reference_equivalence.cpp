// The model against the brute-force references: identical outcome sequences and counters for
// every policy, several associativities and capacities, and streams from uniform to raster order.
#include <gtest/gtest.h>

#include <bit>
#include <string>
#include <tuple>
#include <vector>

#include "models/cache/memo_cache.hpp"
#include "tests/cpp/models/cache/access_streams.hpp"
#include "tests/cpp/models/cache/cache_driver.hpp"
#include "tests/cpp/models/cache/reference_caches.hpp"

namespace blursim {
namespace {

// raster_sharp: no blur, so most lookups repeat the one before (MemoCache's shortcut for them).
enum class Stream { uniform_small, uniform_large, recency, raster, raster_sharp };

struct Geometry {
  std::uint32_t capacity;
  std::uint32_t ways;
};

std::vector<cache::QuadKey> make_stream(Stream s, std::uint32_t capacity) {
  switch (s) {
    case Stream::uniform_small:
      return test::uniform_stream(6000, capacity / 2 + 2, 11);
    case Stream::uniform_large:
      return test::uniform_stream(6000, 4ull * capacity + 5, 12);
    case Stream::recency:
      return test::recency_stream(6000, 16ull * capacity + 5, 2 * capacity + 1, 80, 13);
    case Stream::raster:
      return test::raster_stream(12, 64, 4, 2, 14);
    case Stream::raster_sharp:
      return test::raster_stream(12, 64, 4, 0, 15);
  }
  return {};
}

std::string stream_name(Stream s) {
  switch (s) {
    case Stream::uniform_small:
      return "UniformSmall";
    case Stream::uniform_large:
      return "UniformLarge";
    case Stream::recency:
      return "Recency";
    case Stream::raster:
      return "Raster";
    case Stream::raster_sharp:
      return "RasterSharp";
  }
  return "?";
}

using Param = std::tuple<std::string, Geometry, Stream>;

class ReferenceEquivalence : public ::testing::TestWithParam<Param> {};

TEST_P(ReferenceEquivalence, SameOutcomesAndCounters) {
  const auto [policy, geometry, stream_kind] = GetParam();
  cache::MemoCacheConfig config;
  config.capacity = geometry.capacity;
  config.ways = geometry.ways;
  config.policy = policy;
  config.seed = 0x5eed;
  const std::vector<cache::QuadKey> stream = make_stream(stream_kind, geometry.capacity);

  cache::MemoCache model(config);
  test::ReferenceCache reference(config);
  const std::vector<cache::Outcome> got = test::drive(model, stream);
  const std::vector<cache::Outcome> want = test::drive(reference, stream);

  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    ASSERT_EQ(static_cast<int>(got[i]), static_cast<int>(want[i])) << "at access " << i;
  }
  const cache::MemoCacheCounters& c = model.counters();
  EXPECT_EQ(c.lookups, reference.counters.lookups);
  EXPECT_EQ(c.hits, reference.counters.hits);
  EXPECT_EQ(c.misses, reference.counters.misses);
  EXPECT_EQ(c.evictions, reference.counters.evictions);
  EXPECT_EQ(c.lookups, c.hits + c.misses);
  EXPECT_EQ(c.lookups, stream.size());
  // These streams are chosen to exercise replacement, not just cold misses.
  if (stream_kind == Stream::uniform_large || stream_kind == Stream::recency ||
      ((stream_kind == Stream::raster || stream_kind == Stream::raster_sharp) &&
       geometry.capacity <= 64)) {
    EXPECT_GT(c.evictions, 0u);
  }
}

const Geometry geometries[] = {
    {1, 0},  {1, 1},   {7, 0},    {7, 1},    {64, 0},   {64, 1},   {64, 2},
    {64, 4}, {64, 16}, {1024, 0}, {1024, 1}, {1024, 2}, {1024, 4}, {1024, 16},
};

std::string param_name(const ::testing::TestParamInfo<Param>& param) {
  const auto& [policy, g, s] = param.param;
  return policy + "_C" + std::to_string(g.capacity) + "_W" + std::to_string(g.ways) + "_" +
         stream_name(s);
}

// Every policy with every geometry it accepts (plru: power-of-two ways, the capacity when fully
// associative), on every stream.
std::vector<Param> params() {
  std::vector<Param> out;
  for (const char* policy : {"lru", "fifo", "random", "plru"}) {
    for (const Geometry& g : geometries) {
      if (std::string(policy) == "plru" && !std::has_single_bit(g.ways == 0 ? g.capacity : g.ways))
        continue;
      for (const Stream s : {Stream::uniform_small, Stream::uniform_large, Stream::recency,
                             Stream::raster, Stream::raster_sharp})
        out.emplace_back(policy, g, s);
    }
  }
  return out;
}

INSTANTIATE_TEST_SUITE_P(AllPolicies, ReferenceEquivalence, ::testing::ValuesIn(params()),
                         param_name);

}  // namespace
}  // namespace blursim

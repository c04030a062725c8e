// The timed mapper's table of quads in flight against std::map: random inserts, finds and
// erases over few distinct keys (long probe runs, many backward shifts) and through growth.
#include <gtest/gtest.h>

#include <map>
#include <tuple>

#include "models/common/split_mix64.hpp"
#include "sim/pipeline/timed/pending_quads.hpp"

namespace blursim::pipeline::timed {
namespace {

TEST(PendingQuads, AgreesWithAnOrderedMap) {
  for (const std::uint32_t distinct : {3u, 40u, 3000u}) {
    SplitMix64 rng(distinct);
    PendingQuads table;
    std::map<std::tuple<std::uint32_t, std::int32_t>, Pending> reference;
    for (int n = 0; n < 200000; ++n) {
      const auto id = static_cast<std::uint32_t>(rng.next() % distinct);
      const cache::QuadKey key{id % 7, id / 7, static_cast<std::int32_t>(id), -1};
      const auto ref_key = std::make_tuple(id, static_cast<std::int32_t>(id));
      switch (rng.next() % 3) {
        case 0: {
          Pending& p = table[key];
          Pending& q = reference[ref_key];
          ++p.shadings, ++q.shadings;
          p.waiting += id, q.waiting += id;
          break;
        }
        case 1:
          table.erase(key);
          reference.erase(ref_key);
          break;
        default: {
          const Pending* p = table.find(key);
          const auto it = reference.find(ref_key);
          ASSERT_EQ(p != nullptr, it != reference.end()) << "key " << id << " step " << n;
          if (p) {
            ASSERT_EQ(p->shadings, it->second.shadings);
            ASSERT_EQ(p->waiting, it->second.waiting);
          }
        }
      }
      ASSERT_EQ(table.size(), reference.size()) << "step " << n;
    }
  }
}

}  // namespace
}  // namespace blursim::pipeline::timed

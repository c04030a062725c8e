#include "models/raster/traversal.hpp"

#include <algorithm>
#include <numeric>

namespace blursim::raster {
namespace {

std::uint64_t spread_bits(std::uint32_t v) {
  std::uint64_t x = v;
  x = (x | (x << 16)) & 0x0000FFFF0000FFFFull;
  x = (x | (x << 8)) & 0x00FF00FF00FF00FFull;
  x = (x | (x << 4)) & 0x0F0F0F0F0F0F0F0Full;
  x = (x | (x << 2)) & 0x3333333333333333ull;
  x = (x | (x << 1)) & 0x5555555555555555ull;
  return x;
}

}  // namespace

std::uint64_t morton_code(std::uint32_t x, std::uint32_t y) {
  return spread_bits(x) | (spread_bits(y) << 1);
}

void tiles_in_order(const PixelRect& bounds, int tile_size, TileOrder order,
                    std::vector<Tile>& out) {
  out.clear();
  if (bounds.empty()) return;
  const int tx0 = bounds.x0 / tile_size, ty0 = bounds.y0 / tile_size;
  const int tx1 = (bounds.x1 - 1) / tile_size, ty1 = (bounds.y1 - 1) / tile_size;
  for (int ty = ty0; ty <= ty1; ++ty)
    for (int tx = tx0; tx <= tx1; ++tx)
      out.push_back({std::max(tx * tile_size, bounds.x0), std::max(ty * tile_size, bounds.y0),
                     std::min((tx + 1) * tile_size, bounds.x1),
                     std::min((ty + 1) * tile_size, bounds.y1)});
  if (order == TileOrder::morton && out.size() > 1) {
    // Z-order of the tile coordinates relative to the bounds' first tile.
    std::stable_sort(out.begin(), out.end(), [&](const Tile& a, const Tile& b) {
      const auto ka = morton_code(static_cast<std::uint32_t>(a.x0 / tile_size - tx0),
                                  static_cast<std::uint32_t>(a.y0 / tile_size - ty0));
      const auto kb = morton_code(static_cast<std::uint32_t>(b.x0 / tile_size - tx0),
                                  static_cast<std::uint32_t>(b.y0 / tile_size - ty0));
      return ka < kb;
    });
  }
}

}  // namespace blursim::raster

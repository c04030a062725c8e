// The order in which the rasterizer walks the screen tiles of a triangle's bounds. The memoization
// cache sees shading requests in this order, so its hit rate depends on it.
#pragma once

#include <array>
#include <cstdint>
#include <string_view>
#include <utility>
#include <vector>

#include "models/raster/bounds.hpp"

namespace blursim::raster {

enum class TileOrder { row_major, morton };
inline constexpr std::array<std::pair<std::string_view, TileOrder>, 2> tile_order_names{
    {{"row_major", TileOrder::row_major}, {"morton", TileOrder::morton}}};

struct Tile {
  int x0, y0, x1, y1;  // pixels [x0, x1) × [y0, y1), clipped to the bounds
};

// The tiles of `tile_size` px (aligned to the screen origin) that overlap `bounds`, in `order`.
// Appends to `out` (cleared first) to reuse its storage across triangles.
void tiles_in_order(const PixelRect& bounds, int tile_size, TileOrder order,
                    std::vector<Tile>& out);

// Interleaves the bits of x and y (x in the even bits): the Z-order index.
std::uint64_t morton_code(std::uint32_t x, std::uint32_t y);

}  // namespace blursim::raster

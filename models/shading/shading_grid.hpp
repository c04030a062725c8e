// Maps a point of a primitive's shading space to a cell of its shading grid, and a cell to its
// centre (MODEL.md §4). Quads are 2×2 cells; QuadKey names a quad of one primitive. One
// interface, one implementation per grid (DS here, AAS and others beside it).
#pragma once

#include <cmath>
#include <cstdint>
#include <memory>

#include <glm/vec2.hpp>

#include "models/cache/quad_key.hpp"

namespace blursim::shading {

struct Cell {
  std::int32_t x = 0;
  std::int32_t y = 0;
};

// floor(v / 2) for negative v too.
inline std::int32_t floor_half(std::int32_t v) {
  return v >= 0 ? v / 2 : -((1 - v) / 2);
}

// Lane 0..3 of a cell inside its quad: (x & 1) + 2·(y & 1).
inline int lane_of(Cell c) {
  return (c.x & 1) + 2 * (c.y & 1);
}

inline cache::QuadKey quad_key(std::uint32_t draw, std::uint32_t triangle, Cell c) {
  return cache::QuadKey{draw, triangle, floor_half(c.x), floor_half(c.y)};
}

// The cell of lane `lane` of the quad (qx, qy).
inline Cell lane_cell(std::int32_t qx, std::int32_t qy, int lane) {
  return Cell{2 * qx + (lane & 1), 2 * qy + (lane >> 1)};
}

// The screen footprint a primitive's shading prefilters over when it is not its cells': two
// screen vectors (px) that span it, the same at every cell.
struct Footprint {
  glm::vec2 a{1.0f, 0.0f}, b{0.0f, 1.0f};
};

class ShadingGrid {
 public:
  virtual ~ShadingGrid() = default;
  virtual Cell cell_of(glm::vec2 x0) const = 0;
  virtual glm::vec2 cell_center(Cell c) const = 0;
  // Null: the shader's footprint is the quad's cells (its lanes' differences, MODEL.md §4.1).
  virtual const Footprint* prefilter() const { return nullptr; }
  // A copy that outlives the builder's next grid (GridBuilder::grid_for).
  virtual std::unique_ptr<ShadingGrid> clone() const = 0;
};

// Decoupled sampling (Ragan-Kelley et al. 2011): axis-aligned square cells of `spacing` px,
// aligned to the pixel grid; coarse pixel shading's rates are its w × h px cells (MODEL.md §5.7).
class DsGrid final : public ShadingGrid {
 public:
  explicit DsGrid(float spacing) : DsGrid(spacing, spacing) {}
  DsGrid(float spacing_x, float spacing_y)
      : spacing_{spacing_x, spacing_y}, inv_{1.0f / spacing_x, 1.0f / spacing_y} {}
  Cell cell_of(glm::vec2 x0) const override {
    return Cell{to_cell(x0.x * inv_.x), to_cell(x0.y * inv_.y)};
  }
  glm::vec2 cell_center(Cell c) const override {
    return {(static_cast<float>(c.x) + 0.5f) * spacing_.x,
            (static_cast<float>(c.y) + 0.5f) * spacing_.y};
  }
  std::unique_ptr<ShadingGrid> clone() const override { return std::make_unique<DsGrid>(*this); }

 private:
  // Clamped so that far-off shading positions (huge motion, extrapolation) stay representable.
  static std::int32_t to_cell(float v) {
    const float f = std::floor(v);
    if (!(f > -1.0e9f)) return -1000000000;
    if (!(f < 1.0e9f)) return 1000000000;
    return static_cast<std::int32_t>(f);
  }
  glm::vec2 spacing_;
  glm::vec2 inv_;
};

}  // namespace blursim::shading

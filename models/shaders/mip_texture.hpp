// A texture prepared for sampling (MODEL.md §4): decoded once to linear RGBA float and given a
// full mip chain, then sampled with a level of detail chosen from the footprint of the shading
// quad's derivatives, so that a coarser shading grid reads a blurrier, band-limited signal.
//
// Conventions.
// - Texel (x, y) of a level of size w×h covers [x/w, (x+1)/w] × [y/h, (y+1)/h] in uv, row y = 0
//   being the first (top) row of traces::Texture::texels; its centre is at ((x+0.5)/w, (y+0.5)/h).
// - Decode: rgba8_srgb colour through the exact sRGB EOTF (srgb.hpp), alpha = byte/255 (linear);
//   rgba32f is taken as it is (host byte order, as the trace reader delivers it).
// - Mip chain: level k+1 has size max(1, w_k/2) × max(1, h_k/2) (integer halving, as in OpenGL),
//   down to 1×1. Each texel of level k+1 is the exact area (box) average of level k seen as
//   piecewise constant over the uv rectangle the new texel covers. For an even size this is the
//   2×2 box; for an odd size 2n+1 -> n the rectangle spans 2 + 1/n old texels and the weights of
//   the three old texels it touches are (n−i, n, i+1)/(2n+1) (a polyphase box, not a dropped
//   row/column), so every level keeps the mean of level 0 exactly (up to float rounding) and
//   non-power-of-two textures are filtered without shifting. Separable, computed in double.
// - Level of detail: with the derivatives scaled to texels of level 0, p_x = |duv_dx·(w,h)| and
//   p_y = |duv_dy·(w,h)|, the isotropic LOD is λ = log2(max(p_x, p_y)) (the OpenGL scale factor).
//   λ <= 0 magnifies: level 0 with the sampler's mag_filter. λ > 0 minifies: the two levels around
//   λ (clamped to the last level) each read with the sampler's min_filter (nearest or bilinear
//   inside the level), blended linearly by the fraction of λ: mip blending is always on, since
//   "mipmapping is the pipeline's choice, not the trace's".
// - Anisotropic (after EXT_texture_filter_anisotropic): p_max = max(p_x, p_y), p_min = min;
//   N = min(ceil(p_max/p_min), max_anisotropy) probes, λ = log2(p_max/N), the probes spaced
//   evenly along the major derivative vector over the footprint, at offsets (i + 0.5)/N − 0.5 of
//   it, each read as above at λ, and averaged with equal weights.
// - Wrap modes apply to texel indices of each level: repeat, clamp_to_edge, mirrored_repeat
//   (period 2n: 0..n−1 then n−1..0). Coordinates are reduced to one period first, so huge uv
//   never overflow an index.
// - Degenerate input: a non-finite uv reads as 0; a NaN derivative component as 0, an infinite
//   or huge one is clamped to ±max_derivative_uv. No input gives NaN unless the texels hold NaN.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include "traces/format/trace.hpp"

namespace blursim::shaders {

enum class FilterQuality : std::uint8_t {
  bilinear_mip,  // trilinear: bilinear in the two nearest levels, blended
  anisotropic,   // up to MipTexture::max_anisotropy trilinear probes along the major axis
};

struct MipLevel {
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  std::vector<glm::vec4> texels;  // linear RGBA, row-major, top row first
};

// How an anisotropic read is taken (exposed for tests).
struct AnisotropicFootprint {
  std::uint32_t probes = 1;  // N, 1 .. max_anisotropy
  float lod = 0.0f;          // λ of every probe (not clamped to the chain)
  glm::vec2 major_uv{0.0f};  // the major derivative vector (uv units); probes span it
};

class MipTexture {
 public:
  static constexpr std::uint32_t max_anisotropy = 16;
  static constexpr float max_derivative_uv = 1.0e6f;  // larger (or infinite) derivatives clamp
  static constexpr float min_lod = -64.0f;            // the LOD of a zero footprint

  // Throws InternalError for an empty texture or a texel array of the wrong size.
  explicit MipTexture(const traces::Texture& texture);

  // The filtered colour at uv for a footprint given by the derivatives of uv across one shading
  // cell in x and y (the lane differences of the shading quad).
  glm::vec4 sample(glm::vec2 uv, glm::vec2 duv_dx, glm::vec2 duv_dy, const traces::Sampler& sampler,
                   FilterQuality quality) const;

  // The pieces of sample(), for tests and for the timing model's texel counts.
  float lod(glm::vec2 duv_dx, glm::vec2 duv_dy) const;  // isotropic λ, >= min_lod, unclamped above
  AnisotropicFootprint anisotropic_footprint(glm::vec2 duv_dx, glm::vec2 duv_dy) const;
  // One read at LOD λ (magnify or trilinear, as described above).
  glm::vec4 sample_lod(glm::vec2 uv, float lod, const traces::Sampler& sampler) const;
  // One level, nearest or bilinear, with the sampler's wrap modes.
  glm::vec4 sample_level(glm::vec2 uv, std::size_t level, const traces::Sampler& sampler,
                         traces::FilterMode filter) const;

  std::size_t level_count() const { return levels_.size(); }
  const MipLevel& level(std::size_t index) const { return levels_.at(index); }
  std::uint32_t width() const { return levels_.front().width; }
  std::uint32_t height() const { return levels_.front().height; }

 private:
  std::vector<MipLevel> levels_;
};

// Index i wrapped into [0, n) by the mode (n > 0).
std::int64_t wrap_texel_index(std::int64_t i, std::int64_t n, traces::WrapMode mode);

}  // namespace blursim::shaders

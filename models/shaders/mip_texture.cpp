#include "models/shaders/mip_texture.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#include <glm/geometric.hpp>
#include <glm/vec4.hpp>

#include "models/common/errors.hpp"
#include "models/shaders/srgb.hpp"

namespace blursim::shaders {
namespace {

using traces::FilterMode;
using traces::WrapMode;

std::size_t bytes_per_texel(traces::TexelFormat format) {
  return format == traces::TexelFormat::rgba32f ? 16u : 4u;
}

MipLevel decode_level0(const traces::Texture& texture) {
  if (texture.width == 0 || texture.height == 0) {
    throw InternalError("texture '" + texture.name + "': size " + std::to_string(texture.width) +
                        "x" + std::to_string(texture.height) + " is empty; give it texels");
  }
  if (texture.format != traces::TexelFormat::rgba8_srgb &&
      texture.format != traces::TexelFormat::rgba32f) {
    throw InternalError("texture '" + texture.name + "': unknown texel format");
  }
  const std::size_t count = std::size_t{texture.width} * texture.height;
  const std::size_t expected = count * bytes_per_texel(texture.format);
  if (texture.texels.size() != expected) {
    throw InternalError("texture '" + texture.name + "': " + std::to_string(texture.texels.size()) +
                        " texel bytes, expected " + std::to_string(expected) + " for " +
                        std::to_string(texture.width) + "x" + std::to_string(texture.height));
  }
  MipLevel level{texture.width, texture.height, std::vector<glm::vec4>(count)};
  const std::uint8_t* bytes = texture.texels.data();
  if (texture.format == traces::TexelFormat::rgba8_srgb) {
    for (std::size_t i = 0; i < count; ++i) {
      const std::uint8_t* t = bytes + 4 * i;
      level.texels[i] = glm::vec4(srgb8_to_linear(t[0]), srgb8_to_linear(t[1]),
                                  srgb8_to_linear(t[2]), static_cast<float>(t[3]) / 255.0f);
    }
  } else {
    for (std::size_t i = 0; i < count; ++i) {
      float rgba[4];
      std::memcpy(rgba, bytes + 16 * i, sizeof rgba);
      level.texels[i] = glm::vec4(rgba[0], rgba[1], rgba[2], rgba[3]);
    }
  }
  return level;
}

// The exact area weights of a box downsampling from src to dst texels along one axis: new texel
// i covers old texels [i·src/dst, (i+1)·src/dst]; in units of 1/dst the overlap with old texel k
// is an integer, and its weight is that overlap / src.
struct Tap {
  std::uint32_t source;
  double weight;
};

std::vector<std::vector<Tap>> box_taps(std::uint32_t src, std::uint32_t dst) {
  std::vector<std::vector<Tap>> taps(dst);
  const std::uint64_t s = src;
  const std::uint64_t d = dst;
  for (std::uint64_t i = 0; i < d; ++i) {
    const std::uint64_t lo = i * s;  // in units of 1/dst
    const std::uint64_t hi = (i + 1) * s;
    for (std::uint64_t k = lo / d; k * d < hi; ++k) {
      const std::uint64_t overlap = std::min(hi, (k + 1) * d) - std::max(lo, k * d);
      if (overlap > 0) {
        taps[i].push_back(
            {static_cast<std::uint32_t>(k), static_cast<double>(overlap) / static_cast<double>(s)});
      }
    }
  }
  return taps;
}

MipLevel downsample(const MipLevel& src) {
  const std::uint32_t w = std::max(1u, src.width / 2);
  const std::uint32_t h = std::max(1u, src.height / 2);
  const auto taps_x = box_taps(src.width, w);
  const auto taps_y = box_taps(src.height, h);
  // Horizontal pass into a w × src.height double image, then the vertical pass.
  std::vector<glm::dvec4> rows(std::size_t{w} * src.height);
  for (std::uint32_t y = 0; y < src.height; ++y) {
    const glm::vec4* in = src.texels.data() + std::size_t{y} * src.width;
    for (std::uint32_t x = 0; x < w; ++x) {
      glm::dvec4 sum(0.0);
      for (const Tap& t : taps_x[x]) sum += t.weight * glm::dvec4(in[t.source]);
      rows[std::size_t{y} * w + x] = sum;
    }
  }
  MipLevel out{w, h, std::vector<glm::vec4>(std::size_t{w} * h)};
  for (std::uint32_t y = 0; y < h; ++y) {
    for (std::uint32_t x = 0; x < w; ++x) {
      glm::dvec4 sum(0.0);
      for (const Tap& t : taps_y[y]) sum += t.weight * rows[std::size_t{t.source} * w + x];
      out.texels[std::size_t{y} * w + x] = glm::vec4(sum);
    }
  }
  return out;
}

float finite_or_zero(float v) {
  return std::isfinite(v) ? v : 0.0f;
}

glm::vec2 sanitize_uv(glm::vec2 uv) {
  return {finite_or_zero(uv.x), finite_or_zero(uv.y)};
}

float sanitize_derivative(float d) {
  if (std::isnan(d)) return 0.0f;
  return std::clamp(d, -MipTexture::max_derivative_uv, MipTexture::max_derivative_uv);
}

glm::vec2 sanitize_derivative(glm::vec2 d) {
  return {sanitize_derivative(d.x), sanitize_derivative(d.y)};
}

// One period of the coordinate (clamp: a range that reads the same edge texels), so that the
// texel index computed from it is small.
float reduce_coordinate(float c, WrapMode mode) {
  switch (mode) {
    case WrapMode::repeat:
      return c - std::floor(c);
    case WrapMode::mirrored_repeat:
      return c - 2.0f * std::floor(0.5f * c);
    case WrapMode::clamp_to_edge:
      return std::clamp(c, -1.0f, 2.0f);
  }
  return c - std::floor(c);
}

float log2_footprint(float texels) {
  // A zero footprint gives min_lod (no log of zero).
  return std::max(MipTexture::min_lod, std::log2(std::max(texels, 1.0e-30f)));
}

}  // namespace

std::int64_t wrap_texel_index(std::int64_t i, std::int64_t n, WrapMode mode) {
  switch (mode) {
    case WrapMode::repeat: {
      const std::int64_t m = i % n;
      return m < 0 ? m + n : m;
    }
    case WrapMode::clamp_to_edge:
      return std::clamp<std::int64_t>(i, 0, n - 1);
    case WrapMode::mirrored_repeat: {
      std::int64_t m = i % (2 * n);
      if (m < 0) m += 2 * n;
      return m < n ? m : 2 * n - 1 - m;
    }
  }
  return std::clamp<std::int64_t>(i, 0, n - 1);
}

MipTexture::MipTexture(const traces::Texture& texture) {
  levels_.push_back(decode_level0(texture));
  while (levels_.back().width > 1 || levels_.back().height > 1) {
    levels_.push_back(downsample(levels_.back()));
  }
}

float MipTexture::lod(glm::vec2 duv_dx, glm::vec2 duv_dy) const {
  const glm::vec2 size(static_cast<float>(width()), static_cast<float>(height()));
  const float px = glm::length(sanitize_derivative(duv_dx) * size);
  const float py = glm::length(sanitize_derivative(duv_dy) * size);
  return log2_footprint(std::max(px, py));
}

AnisotropicFootprint MipTexture::anisotropic_footprint(glm::vec2 duv_dx, glm::vec2 duv_dy) const {
  const glm::vec2 size(static_cast<float>(width()), static_cast<float>(height()));
  const glm::vec2 dx = sanitize_derivative(duv_dx);
  const glm::vec2 dy = sanitize_derivative(duv_dy);
  const float px = glm::length(dx * size);
  const float py = glm::length(dy * size);
  const float p_max = std::max(px, py);
  const float p_min = std::min(px, py);
  AnisotropicFootprint fp;
  fp.major_uv = px >= py ? dx : dy;
  // ceil(p_max / p_min) without dividing by zero: compare against the cap first.
  if (p_max <= 0.0f) {
    fp.probes = 1;
  } else if (p_min * static_cast<float>(max_anisotropy) <= p_max) {
    fp.probes = max_anisotropy;
  } else {
    fp.probes =
        std::clamp(static_cast<std::uint32_t>(std::ceil(p_max / p_min)), 1u, max_anisotropy);
  }
  fp.lod = log2_footprint(p_max / static_cast<float>(fp.probes));
  return fp;
}

glm::vec4 MipTexture::sample_level(glm::vec2 uv, std::size_t level_index,
                                   const traces::Sampler& sampler, FilterMode filter) const {
  const MipLevel& lv = levels_[std::min(level_index, levels_.size() - 1)];
  const std::int64_t w = lv.width;
  const std::int64_t h = lv.height;
  const float u = reduce_coordinate(uv.x, sampler.wrap_s) * static_cast<float>(w);
  const float v = reduce_coordinate(uv.y, sampler.wrap_t) * static_cast<float>(h);
  // The reduced coordinates keep indices within a couple of periods: wrap only when outside.
  const auto wrap = [](std::int64_t i, std::int64_t n, WrapMode mode) {
    return (i >= 0 && i < n) ? i : wrap_texel_index(i, n, mode);
  };
  const auto at = [&](std::int64_t x, std::int64_t y) {
    return lv.texels[static_cast<std::size_t>(y * w + x)];
  };
  if (filter == FilterMode::nearest) {
    return at(wrap(static_cast<std::int64_t>(std::floor(u)), w, sampler.wrap_s),
              wrap(static_cast<std::int64_t>(std::floor(v)), h, sampler.wrap_t));
  }
  const float x = u - 0.5f;
  const float y = v - 0.5f;
  const float x0 = std::floor(x);
  const float y0 = std::floor(y);
  const float fx = x - x0;
  const float fy = y - y0;
  const auto ix = static_cast<std::int64_t>(x0);
  const auto iy = static_cast<std::int64_t>(y0);
  const std::int64_t xa = wrap(ix, w, sampler.wrap_s);
  const std::int64_t xb = wrap(ix + 1, w, sampler.wrap_s);
  const std::int64_t ya = wrap(iy, h, sampler.wrap_t);
  const std::int64_t yb = wrap(iy + 1, h, sampler.wrap_t);
  const glm::vec4 top = at(xa, ya) * (1.0f - fx) + at(xb, ya) * fx;
  const glm::vec4 bottom = at(xa, yb) * (1.0f - fx) + at(xb, yb) * fx;
  return top * (1.0f - fy) + bottom * fy;
}

glm::vec4 MipTexture::sample_lod(glm::vec2 uv, float lod_value,
                                 const traces::Sampler& sampler) const {
  uv = sanitize_uv(uv);
  if (!(lod_value > 0.0f)) return sample_level(uv, 0, sampler, sampler.mag_filter);
  const float last = static_cast<float>(levels_.size() - 1);
  const float l = std::min(lod_value, last);
  const float base = std::floor(l);
  const float frac = l - base;
  const auto k = static_cast<std::size_t>(base);
  const glm::vec4 a = sample_level(uv, k, sampler, sampler.min_filter);
  if (frac <= 0.0f) return a;
  const glm::vec4 b = sample_level(uv, k + 1, sampler, sampler.min_filter);
  return a * (1.0f - frac) + b * frac;
}

glm::vec4 MipTexture::sample(glm::vec2 uv, glm::vec2 duv_dx, glm::vec2 duv_dy,
                             const traces::Sampler& sampler, FilterQuality quality) const {
  uv = sanitize_uv(uv);
  if (quality == FilterQuality::bilinear_mip) {
    return sample_lod(uv, lod(duv_dx, duv_dy), sampler);
  }
  const AnisotropicFootprint fp = anisotropic_footprint(duv_dx, duv_dy);
  if (fp.probes == 1) return sample_lod(uv, fp.lod, sampler);
  glm::vec4 sum(0.0f);
  const float n = static_cast<float>(fp.probes);
  for (std::uint32_t i = 0; i < fp.probes; ++i) {
    const float t = (static_cast<float>(i) + 0.5f) / n - 0.5f;
    sum += sample_lod(uv + fp.major_uv * t, fp.lod, sampler);
  }
  return sum / n;
}

}  // namespace blursim::shaders

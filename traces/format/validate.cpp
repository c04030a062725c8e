#include "traces/format/validate.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <string>
#include <string_view>
#include <utility>

#include "traces/format/format_spec.hpp"

namespace blursim::traces {
namespace {

constexpr std::string_view kRebuild = "rebuild the trace with `blursim trace build`";

void check(bool ok, const Location& where, std::uint64_t offset, std::string_view field,
           const std::string& problem, std::string_view fix = kRebuild) {
  if (!ok) fail(where, offset, field, problem, fix);
}

std::string show(float value) {
  if (std::isnan(value)) return "NaN";
  if (std::isinf(value)) return value > 0 ? "+inf" : "-inf";
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", static_cast<double>(value));
  return text;
}

void check_finite(float value, const Location& where, std::uint64_t offset,
                  std::string_view field) {
  check(std::isfinite(value), where, offset, field, "is " + show(value) + ", must be finite",
        "fix the scene or the importer that produced the non-finite value, then rebuild the trace");
}

template <int N>
void check_finite(const glm::vec<N, float>& value, const Location& where, std::uint64_t offset,
                  const std::string& field) {
  static constexpr const char* kAxes[] = {".x", ".y", ".z", ".w"};
  for (int k = 0; k < N; ++k) {
    check_finite(value[k], where, offset + 4u * static_cast<std::uint64_t>(k), field + kAxes[k]);
  }
}

template <typename Enum>
void check_enum(Enum value, std::uint32_t count, const Location& where, std::uint64_t offset,
                std::string_view field, std::string_view known) {
  const auto raw = static_cast<std::uint32_t>(value);
  check(raw < count, where, offset, field,
        "unknown value " + std::to_string(raw) + " (known: " + std::string(known) + ")",
        "the trace is damaged or comes from a newer blursim; upgrade blursim or rebuild the trace");
}

// An enumeration with a names table (trace.hpp): the count and the known values come from it.
template <class Enum, std::size_t N>
void check_enum(Enum value, const std::array<std::pair<std::string_view, Enum>, N>& names,
                const Location& where, std::uint64_t offset, std::string_view field) {
  std::string known;
  for (const auto& [name, e] : names)
    known += (known.empty() ? "" : ", ") + std::to_string(static_cast<std::uint32_t>(e)) + " " +
             std::string(name);
  check_enum(value, static_cast<std::uint32_t>(N), where, offset, field, known);
}

void check_range(float value, float low, float high, const Location& where, std::uint64_t offset,
                 std::string_view field) {
  check_finite(value, where, offset, field);
  check(value >= low && value <= high, where, offset, field,
        "is " + show(value) + ", must be in [" + show(low) + ", " + show(high) + "]");
}

void check_positive(float value, const Location& where, std::uint64_t offset,
                    std::string_view field) {
  check_finite(value, where, offset, field);
  check(value > 0.0f, where, offset, field, "is " + show(value) + ", must be > 0");
}

void check_count(std::size_t count, const Location& where, std::string_view field) {
  check(count <= std::numeric_limits<std::uint32_t>::max(), where, 0, field,
        "has " + std::to_string(count) + " elements, the format allows at most 2^32 - 1",
        "split the draw or frame");
}

std::uint64_t texel_size(TexelFormat format) {
  return format == TexelFormat::rgba32f ? 16 : 4;
}

}  // namespace

std::string object_name(std::size_t frame, std::string_view kind, std::size_t index,
                        std::string_view name) {
  std::string text = "frame " + std::to_string(frame);
  if (!kind.empty()) text += ", " + std::string(kind) + " " + std::to_string(index);
  if (!name.empty()) text += " '" + std::string(name) + "'";
  return text;
}

void validate_frame_count(std::size_t frame_count, const Location& where) {
  check(frame_count >= 1, where, 0, "frame_count", "is 0, a trace holds at least one frame");
  check_count(frame_count, where, "frame_count");
}

void validate_frame_parameters(const Frame& frame, const Location& where) {
  const std::string viewport_limit =
      "must be in [1, " + std::to_string(spec::kMaxViewportSide) + "]";
  check(frame.width >= 1 && frame.width <= spec::kMaxViewportSide, where, 0, "width",
        "is " + std::to_string(frame.width) + ", " + viewport_limit);
  check(frame.height >= 1 && frame.height <= spec::kMaxViewportSide, where, 4, "height",
        "is " + std::to_string(frame.height) + ", " + viewport_limit);
  check(frame.spp >= 1 && frame.spp <= spec::kMaxSpp, where, 8, "spp",
        "is " + std::to_string(frame.spp) + ", must be in [1, " + std::to_string(spec::kMaxSpp) +
            "]");

  const Camera& camera = frame.camera;
  check_positive(camera.proj_x, where, 16, "camera.proj_x");
  check_positive(camera.proj_y, where, 20, "camera.proj_y");
  check_positive(camera.near, where, 24, "camera.near");
  check_finite(camera.lens_radius, where, 28, "camera.lens_radius");
  check(camera.lens_radius >= 0.0f, where, 28, "camera.lens_radius",
        "is " + show(camera.lens_radius) + ", must be >= 0 (0 is a pinhole)");
  check_positive(camera.focus_distance, where, 32, "camera.focus_distance");

  const Shutter& shutter = frame.shutter;
  check_finite(shutter.open_time, where, 36, "shutter.open_time");
  check_finite(shutter.close_time, where, 40, "shutter.close_time");
  check(shutter.close_time >= shutter.open_time, where, 40, "shutter.close_time",
        "is " + show(shutter.close_time) + ", before open_time " + show(shutter.open_time));
  check_enum(shutter.shape, shutter_shape_names, where, 44, "shutter.shape");
  check_range(shutter.taper, 0.0f, static_cast<float>(max_shutter_taper), where, 48,
              "shutter.taper");
  check_enum(shutter.aperture_shape, aperture_shape_names, where, 52, "shutter.aperture_shape");
  check_range(shutter.aperture_taper, 0.0f, static_cast<float>(max_aperture_taper), where, 56,
              "shutter.aperture_taper");

  check_finite(frame.light.direction_to_light, where, 60, "light.direction_to_light");
  check_finite(frame.light.color, where, 72, "light.color");
  check_finite(frame.light.ambient, where, 84, "light.ambient");
  check_finite(frame.background, where, 96, "background");

  check_count(frame.textures.size(), where, "texture_count");
  check_count(frame.materials.size(), where, "material_count");
  check_count(frame.draws.size(), where, "draw_count");
}

void validate_texture(const Texture& texture, const Location& where) {
  const std::string side_limit = "must be in [1, " + std::to_string(spec::kMaxTextureSide) + "]";
  check(texture.width >= 1 && texture.width <= spec::kMaxTextureSide, where, 8, "width",
        "is " + std::to_string(texture.width) + ", " + side_limit,
        "resize the image in the scene (or fix the importer) and rebuild the trace");
  check(texture.height >= 1 && texture.height <= spec::kMaxTextureSide, where, 12, "height",
        "is " + std::to_string(texture.height) + ", " + side_limit,
        "resize the image in the scene (or fix the importer) and rebuild the trace");
  check_enum(texture.format, 2, where, 16, "format", "0 rgba8_srgb, 1 rgba32f");
  const std::uint64_t expected =
      std::uint64_t{texture.width} * texture.height * texel_size(texture.format);
  check(texture.texels.size() == expected, where, 0, "texel_bytes",
        "is " + std::to_string(texture.texels.size()) + " bytes, but " +
            std::to_string(texture.width) + "x" + std::to_string(texture.height) + " texels need " +
            std::to_string(expected));
  if (texture.format == TexelFormat::rgba32f) {
    const std::uint64_t texels_offset =
        spec::kTextureFixedSize + spec::string_size(texture.name.size());
    for (std::uint64_t i = 0; i < texture.texels.size(); i += 4) {
      float value;
      std::memcpy(&value, texture.texels.data() + i, 4);
      if (!std::isfinite(value)) {
        const std::uint64_t texel = i / 16;
        check_finite(value, where, texels_offset + i,
                     "texels[" + std::to_string(texel) + "] (x " +
                         std::to_string(texel % texture.width) + ", y " +
                         std::to_string(texel / texture.width) + ")");
      }
    }
  }
}

void validate_materials(const std::vector<Material>& materials, std::size_t texture_count,
                        const Location& where) {
  std::uint64_t record = 4;  // after the count
  for (std::size_t m = 0; m < materials.size(); ++m) {
    const Material& material = materials[m];
    const std::string prefix = "materials[" + std::to_string(m) + "]";
    check_enum(material.shader, shader_kind_names, where, record, prefix + ".shader");
    check_finite(material.base_color, where, record + 4, prefix + ".base_color");
    const std::int32_t texture = material.base_color_texture;
    check(texture == -1 || (texture >= 0 && static_cast<std::size_t>(texture) < texture_count),
          where, record + 20, prefix + ".base_color_texture",
          "is " + std::to_string(texture) + ", must be -1 (none) or a texture index below " +
              std::to_string(texture_count));
    check_enum(material.sampler.wrap_s, 3, where, record + 24, prefix + ".sampler.wrap_s",
               "0 repeat, 1 clamp_to_edge, 2 mirrored_repeat");
    check_enum(material.sampler.wrap_t, 3, where, record + 28, prefix + ".sampler.wrap_t",
               "0 repeat, 1 clamp_to_edge, 2 mirrored_repeat");
    check_enum(material.sampler.mag_filter, 2, where, record + 32, prefix + ".sampler.mag_filter",
               "0 nearest, 1 linear");
    check_enum(material.sampler.min_filter, 2, where, record + 36, prefix + ".sampler.min_filter",
               "0 nearest, 1 linear");
    check_finite(material.pattern_frequency, where, record + 40, prefix + ".pattern_frequency");
    check(material.pattern_frequency >= 0.0f, where, record + 40, prefix + ".pattern_frequency",
          "is " + show(material.pattern_frequency) + ", must be >= 0");
    record += spec::kMaterialFixedSize + spec::string_size(material.name.size());
  }
}

void validate_draw(const Draw& draw, std::size_t material_count, const Location& where) {
  check(draw.material < material_count, where, 0, "material",
        "is " + std::to_string(draw.material) + ", but the frame has " +
            std::to_string(material_count) + " materials",
        "give the draw an existing material index (0.." +
            (material_count == 0 ? std::string("none") : std::to_string(material_count - 1)) +
            ") and rebuild the trace");
  check_count(draw.vertices.size(), where, "vertex_count");
  check_count(draw.indices.size(), where, "index_count");
  check(draw.indices.size() % 3 == 0, where, 8, "index_count",
        "is " + std::to_string(draw.indices.size()) + ", not a multiple of 3 (a triangle list)");

  const std::uint64_t vertices_offset = spec::kDrawFixedSize + spec::string_size(draw.name.size());
  for (std::size_t i = 0; i < draw.vertices.size(); ++i) {
    const Vertex& v = draw.vertices[i];
    // The common case is all finite: test it cheaply, and name the component only on failure.
    const bool finite =
        std::isfinite(v.clip_open.x) && std::isfinite(v.clip_open.y) &&
        std::isfinite(v.clip_open.z) && std::isfinite(v.clip_open.w) &&
        std::isfinite(v.clip_close.x) && std::isfinite(v.clip_close.y) &&
        std::isfinite(v.clip_close.z) && std::isfinite(v.clip_close.w) &&
        std::isfinite(v.normal.x) && std::isfinite(v.normal.y) && std::isfinite(v.normal.z) &&
        std::isfinite(v.uv.x) && std::isfinite(v.uv.y) && std::isfinite(v.color.r) &&
        std::isfinite(v.color.g) && std::isfinite(v.color.b) && std::isfinite(v.color.a);
    if (finite) continue;
    const std::uint64_t at = vertices_offset + i * spec::kVertexSize;
    const std::string prefix = "vertices[" + std::to_string(i) + "]";
    check_finite(v.clip_open, where, at + spec::kVertexClipOpen, prefix + ".clip_open");
    check_finite(v.clip_close, where, at + spec::kVertexClipClose, prefix + ".clip_close");
    check_finite(v.normal, where, at + spec::kVertexNormal, prefix + ".normal");
    check_finite(v.uv, where, at + spec::kVertexUv, prefix + ".uv");
    check_finite(v.color, where, at + spec::kVertexColor, prefix + ".color");
  }

  const std::uint64_t indices_offset = vertices_offset + draw.vertices.size() * spec::kVertexSize;
  const std::size_t vertex_count = draw.vertices.size();
  for (std::size_t j = 0; j < draw.indices.size(); ++j) {
    if (draw.indices[j] < vertex_count) continue;
    fail(where, indices_offset + j * spec::kIndexSize, "indices[" + std::to_string(j) + "]",
         "is " + std::to_string(draw.indices[j]) + ", out of range: the draw has " +
             std::to_string(vertex_count) + " vertices",
         "fix the index buffer in the scene or the importer, then rebuild the trace");
  }
}

void validate(const Trace& trace, std::string_view name) {
  Location where{std::string(name), std::nullopt, "trace"};
  validate_frame_count(trace.frames.size(), where);
  for (std::size_t f = 0; f < trace.frames.size(); ++f) {
    const Frame& frame = trace.frames[f];
    where.object = object_name(f, "", 0, "");
    validate_frame_parameters(frame, where);
    for (std::size_t t = 0; t < frame.textures.size(); ++t) {
      where.object = object_name(f, "texture", t, frame.textures[t].name);
      validate_texture(frame.textures[t], where);
    }
    where.object = object_name(f, "", 0, "");
    validate_materials(frame.materials, frame.textures.size(), where);
    for (std::size_t d = 0; d < frame.draws.size(); ++d) {
      where.object = object_name(f, "draw", d, frame.draws[d].name);
      validate_draw(frame.draws[d], frame.materials.size(), where);
    }
  }
}

}  // namespace blursim::traces

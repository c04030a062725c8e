#include "traces/format/writer.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>

#include "traces/format/chunk_codec.hpp"
#include "traces/format/format_spec.hpp"
#include "traces/format/validate.hpp"

namespace blursim::traces {
namespace {

// Builds the file in memory: chunks are appended in place, and compressed only at their end.
class FileBuilder {
 public:
  explicit FileBuilder(const WriteOptions& options) {
    if (options.compress) compressor_.emplace(options.zstd_level);
    bytes_.resize(spec::kFileHeaderSize);
  }

  template <typename T>
  void put(T value) {
    static_assert(std::is_trivially_copyable_v<T>);
    append(&value, sizeof(T));
  }
  void put_string(std::string_view text) {
    put(static_cast<std::uint32_t>(text.size()));
    append(text.data(), text.size());
    bytes_.resize(bytes_.size() + (spec::padded4(text.size()) - text.size()), 0);
  }
  void append(const void* data, std::size_t n) {
    const auto* begin = static_cast<const std::uint8_t*>(data);
    bytes_.insert(bytes_.end(), begin, begin + n);
  }
  void reserve(std::size_t n) { bytes_.reserve(n); }

  void begin_chunk(std::uint32_t type) {
    chunk_type_ = type;
    chunk_start_ = bytes_.size();
    bytes_.resize(chunk_start_ + spec::kChunkHeaderSize);
  }

  void end_chunk() {
    const std::size_t payload_start = chunk_start_ + spec::kChunkHeaderSize;
    const std::size_t payload_size = bytes_.size() - payload_start;
    ChunkHeader header{chunk_type_, 0, payload_size, payload_size, 0, 0};
    if (compressor_ && payload_size >= spec::kMinCompressedPayload) {
      scratch_.clear();
      compressor_->compress({bytes_.data() + payload_start, payload_size}, scratch_);
      if (scratch_.size() < payload_size) {
        bytes_.resize(payload_start);
        bytes_.insert(bytes_.end(), scratch_.begin(), scratch_.end());
        header.flags |= spec::kChunkFlagZstd;
        header.stored_size = scratch_.size();
        any_compressed_ = true;
      }
    }
    header.payload_crc32 = crc32_of({bytes_.data() + payload_start, header.stored_size});
    encode_chunk_header(header, bytes_.data() + chunk_start_);
    bytes_.resize(spec::padded8(bytes_.size()), 0);
    ++chunk_count_;
  }

  std::vector<std::uint8_t> finish() {
    std::uint8_t* header = bytes_.data();
    std::memcpy(header, spec::kMagic.data(), spec::kMagic.size());
    const std::uint16_t major = spec::kVersionMajor;
    const std::uint16_t minor = spec::kVersionMinor;
    const std::uint32_t flags = any_compressed_ ? spec::kFileFlagCompressed : 0;
    const std::uint64_t file_size = bytes_.size();
    std::memcpy(header + 8, &major, 2);
    std::memcpy(header + 10, &minor, 2);
    std::memcpy(header + 12, &flags, 4);
    std::memcpy(header + 16, &file_size, 8);
    std::memcpy(header + 24, &chunk_count_, 4);
    const std::uint32_t crc = crc32_of({header, 28});
    std::memcpy(header + 28, &crc, 4);
    return std::move(bytes_);
  }

 private:
  std::vector<std::uint8_t> bytes_;
  std::vector<std::uint8_t> scratch_;
  std::optional<ZstdCompressor> compressor_;
  std::uint32_t chunk_type_ = 0;
  std::size_t chunk_start_ = 0;
  std::uint32_t chunk_count_ = 0;
  bool any_compressed_ = false;
};

std::uint32_t count32(std::size_t n) {
  return static_cast<std::uint32_t>(n);
}  // validated

void write_frame(FileBuilder& out, const Frame& frame) {
  out.begin_chunk(spec::kChunkFrame);
  out.put(frame.width);
  out.put(frame.height);
  out.put(frame.spp);
  out.put((frame.effects.motion ? spec::kEffectMotion : 0u) |
          (frame.effects.defocus ? spec::kEffectDefocus : 0u));
  out.put(frame.camera.proj_x);
  out.put(frame.camera.proj_y);
  out.put(frame.camera.near);
  out.put(frame.camera.lens_radius);
  out.put(frame.camera.focus_distance);
  out.put(frame.shutter.open_time);
  out.put(frame.shutter.close_time);
  out.put(frame.shutter.shape);
  out.put(frame.shutter.taper);
  out.put(frame.shutter.aperture_shape);
  out.put(frame.shutter.aperture_taper);
  out.put(frame.light.direction_to_light);
  out.put(frame.light.color);
  out.put(frame.light.ambient);
  out.put(frame.background);
  out.put(count32(frame.textures.size()));
  out.put(count32(frame.materials.size()));
  out.put(count32(frame.draws.size()));
  out.end_chunk();
}

void write_texture(FileBuilder& out, const Texture& texture) {
  out.begin_chunk(spec::kChunkTexture);
  out.put(static_cast<std::uint64_t>(texture.texels.size()));
  out.put(texture.width);
  out.put(texture.height);
  out.put(texture.format);
  out.put_string(texture.name);
  out.append(texture.texels.data(), texture.texels.size());
  out.end_chunk();
}

void write_materials(FileBuilder& out, const std::vector<Material>& materials) {
  out.begin_chunk(spec::kChunkMaterials);
  out.put(count32(materials.size()));
  for (const Material& material : materials) {
    out.put(material.shader);
    out.put(material.base_color);
    out.put(material.base_color_texture);
    out.put(material.sampler.wrap_s);
    out.put(material.sampler.wrap_t);
    out.put(material.sampler.mag_filter);
    out.put(material.sampler.min_filter);
    out.put(material.pattern_frequency);
    out.put(material.alu_ops_per_quad);
    out.put_string(material.name);
  }
  out.end_chunk();
}

void write_draw(FileBuilder& out, const Draw& draw) {
  out.begin_chunk(spec::kChunkDraw);
  const std::size_t vertex_bytes = draw.vertices.size() * spec::kVertexSize;
  const std::size_t index_bytes = draw.indices.size() * spec::kIndexSize;
  out.put(draw.material);
  out.put(count32(draw.vertices.size()));
  out.put(count32(draw.indices.size()));
  out.put_string(draw.name);
  // Vertex is the 68-byte file record without padding (format_spec.hpp): one bulk copy.
  out.append(draw.vertices.data(), vertex_bytes);
  out.append(draw.indices.data(), index_bytes);
  out.end_chunk();
}

// An upper bound of the uncompressed file size, so the buffer is allocated once: growing it chunk
// by chunk would copy everything written so far each time.
std::size_t raw_size_bound(const Trace& trace) {
  constexpr std::size_t kFraming = spec::kChunkHeaderSize + spec::kChunkAlignment;
  std::size_t size = spec::kFileHeaderSize + kFraming + 8 + trace.source.size();
  for (const Frame& frame : trace.frames) {
    size += 2 * kFraming + spec::kFrameRecordSize + 4;
    for (const Texture& texture : frame.textures) {
      size += kFraming + spec::kTextureFixedSize + 8 + texture.name.size() + texture.texels.size();
    }
    for (const Material& material : frame.materials) {
      size += spec::kMaterialFixedSize + 8 + material.name.size();
    }
    for (const Draw& draw : frame.draws) {
      size += kFraming + spec::kDrawFixedSize + 8 + draw.name.size() +
              draw.vertices.size() * spec::kVertexSize + draw.indices.size() * spec::kIndexSize;
    }
  }
  return size;
}

}  // namespace

std::vector<std::uint8_t> encode_trace(const Trace& trace, const WriteOptions& options) {
  validate(trace, "<trace being written>");
  FileBuilder out(options);
  out.reserve(raw_size_bound(trace));
  out.begin_chunk(spec::kChunkTrace);
  out.put(count32(trace.frames.size()));
  out.put_string(trace.source);
  out.end_chunk();
  for (const Frame& frame : trace.frames) {
    write_frame(out, frame);
    for (const Texture& texture : frame.textures) write_texture(out, texture);
    write_materials(out, frame.materials);
    for (const Draw& draw : frame.draws) write_draw(out, draw);
  }
  return out.finish();
}

void write_trace(const Trace& trace, const std::filesystem::path& path,
                 const WriteOptions& options) {
  const std::vector<std::uint8_t> bytes = encode_trace(trace, options);
  const std::filesystem::path partial = path.string() + ".partial";
  auto cannot = [&](const std::string& why) {
    return std::runtime_error("cannot write the trace file '" + path.string() + "': " + why);
  };
  {
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(partial.c_str(), "wb"),
                                                         &std::fclose);
    if (!file) throw cannot(std::strerror(errno));
    if (std::fwrite(bytes.data(), 1, bytes.size(), file.get()) != bytes.size() ||
        std::fflush(file.get()) != 0) {
      const std::string why = std::strerror(errno);
      file.reset();
      std::filesystem::remove(partial);
      throw cannot(why);
    }
  }
  std::error_code error;
  std::filesystem::rename(partial, path, error);
  if (error) {
    std::filesystem::remove(partial);
    throw cannot(error.message());
  }
}

}  // namespace blursim::traces

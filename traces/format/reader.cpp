#include "traces/format/reader.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>

#include "traces/format/chunk_codec.hpp"
#include "traces/format/format_spec.hpp"
#include "traces/format/payload_reader.hpp"
#include "traces/format/validate.hpp"

namespace blursim::traces {
namespace {

std::string hex32(std::uint32_t value) {
  char text[16];
  std::snprintf(text, sizeof text, "0x%08X", value);
  return text;
}

std::string hex_bytes(std::span<const std::uint8_t> bytes) {
  std::string text;
  for (std::uint8_t b : bytes) {
    char part[4];
    std::snprintf(part, sizeof part, "%02X", b);
    if (!text.empty()) text += ' ';
    text += part;
  }
  return text;
}

template <typename T>
T get(std::span<const std::uint8_t> bytes, std::size_t offset) {
  T value;
  std::memcpy(&value, bytes.data() + offset, sizeof(T));
  return value;
}

struct Chunk {
  ChunkRef ref;
  std::span<const std::uint8_t> payload;
  PayloadBuffer owned;  // set when the payload was decompressed
};

constexpr std::string_view kCopyAgain =
    "copy or write the file again in full (was a copy or a write interrupted?)";
constexpr std::string_view kRebuild = "rebuild the trace with `blursim trace build`";

// Walks the chunks of one file in the order FORMAT.md prescribes.
class TraceDecoder {
 public:
  TraceDecoder(std::span<const std::uint8_t> bytes, std::string_view name, TraceFileInfo& info)
      : bytes_(bytes), name_(name), info_(info) {}

  Trace decode() {
    read_file_header();
    Trace trace;
    Chunk trace_chunk = next_chunk(spec::kChunkTrace, "the trace chunk (first)");
    const auto frame_count = parse_trace_chunk(trace_chunk, trace);
    for (std::uint32_t f = 0; f < frame_count; ++f) trace.frames.push_back(read_frame(f));
    finish_file();
    return trace;
  }

 private:
  void read_file_header() {
    info_.file_size = bytes_.size();
    if (bytes_.empty()) {
      fail_in_file(name_, 0, "file header", "the file is empty",
                   "pass a .btrace file written by `blursim trace build`");
    }
    const std::size_t seen = std::min(bytes_.size(), spec::kMagic.size());
    if (std::memcmp(bytes_.data(), spec::kMagic.data(), seen) != 0) {
      fail_in_file(name_, 0, "file header",
                   "bad magic: expected " + hex_bytes(spec::kMagic) + ", found " +
                       hex_bytes(bytes_.first(seen)) + ": this is not a blursim trace" +
                       " (or it was damaged by a text-mode transfer)",
                   "pass a .btrace file written by `blursim trace build`");
    }
    if (bytes_.size() < spec::kFileHeaderSize) {
      fail_in_file(name_, bytes_.size(), "file header",
                   "the file is " + std::to_string(bytes_.size()) + " bytes, shorter than the " +
                       std::to_string(spec::kFileHeaderSize) + "-byte header: it is truncated",
                   kCopyAgain);
    }
    const auto major = get<std::uint16_t>(bytes_, 8);
    const auto minor = get<std::uint16_t>(bytes_, 10);
    const auto flags = get<std::uint32_t>(bytes_, 12);
    declared_size_ = get<std::uint64_t>(bytes_, 16);
    chunk_count_ = get<std::uint32_t>(bytes_, 24);
    const auto stored_crc = get<std::uint32_t>(bytes_, 28);
    const auto crc = crc32_of(bytes_.first(28));
    if (crc != stored_crc) {
      fail_in_file(name_, 28, "file header",
                   "header CRC32 mismatch (stored " + hex32(stored_crc) + ", computed " +
                       hex32(crc) + "): the header is damaged",
                   kCopyAgain);
    }
    const std::string version = std::to_string(major) + "." + std::to_string(minor);
    const std::string ours = std::to_string(spec::kVersionMajor) + ".x";
    if (major > spec::kVersionMajor) {
      fail_in_file(
          name_, 8, "version_major",
          "format version " + version + " is newer than this blursim reads (" + ours + ")",
          "upgrade blursim, or rebuild the trace with this blursim's `blursim trace build`");
    }
    if (major < spec::kVersionMajor) {
      fail_in_file(name_, 8, "version_major",
                   "format version " + version + " is older than this blursim reads (" + ours + ")",
                   "rebuild the trace from its scene with `blursim trace build`");
    }
    tail_allowed_ = minor > spec::kVersionMinor;
    if ((flags & ~spec::kKnownFileFlags) != 0 && !tail_allowed_) {
      fail_in_file(name_, 12, "flags",
                   "unknown file flag bits " + hex32(flags & ~spec::kKnownFileFlags) +
                       " in a version " + version + " file",
                   "the header is damaged; rebuild the trace");
    }
    if (declared_size_ < spec::kFileHeaderSize ||
        chunk_count_ > (declared_size_ - spec::kFileHeaderSize) / spec::kChunkHeaderSize) {
      fail_in_file(name_, 24, "chunk_count",
                   std::to_string(chunk_count_) +
                       " chunks cannot fit in the declared file size of " +
                       std::to_string(declared_size_) + " bytes",
                   "the header is damaged; rebuild the trace");
    }
    info_.version_major = major;
    info_.version_minor = minor;
    info_.file_flags = flags;
    info_.chunk_count = chunk_count_;
    offset_ = spec::kFileHeaderSize;
  }

  [[noreturn]] void truncated(std::uint64_t at, const std::string& what) const {
    fail_in_file(name_, at, what,
                 "the file ends at byte " + std::to_string(bytes_.size()) +
                     " but its header says " + std::to_string(declared_size_) +
                     " bytes: the file is truncated",
                 kCopyAgain);
  }

  static bool known_type(std::uint32_t type) {
    return type == spec::kChunkTrace || type == spec::kChunkFrame || type == spec::kChunkTexture ||
           type == spec::kChunkMaterials || type == spec::kChunkDraw;
  }

  std::uint32_t chunks_left() const { return chunk_count_ - next_index_; }

  // Reads the framing of the chunk at offset_ and checks its CRCs; decompresses it unless it is
  // an unknown optional chunk, which the caller skips.
  Chunk read_chunk(bool& skipped) {
    const std::uint32_t index = next_index_;
    const std::string label = "chunk #" + std::to_string(index);
    if (index >= chunk_count_) {
      fail_in_file(name_, offset_, label,
                   "the file header declares only " + std::to_string(chunk_count_) +
                       " chunks but more are needed",
                   kRebuild);
    }
    if (bytes_.size() - offset_ < spec::kChunkHeaderSize) truncated(offset_, label + " header");
    const ChunkHeader header = decode_chunk_header(bytes_.data() + offset_);
    const std::uint32_t crc = crc32_of(bytes_.subspan(offset_, 28));
    if (crc != header.header_crc32) {
      fail_in_file(name_, offset_,
                   label + " header (type as read: " + spec::fourcc_name(header.type) + ")",
                   "chunk header CRC32 mismatch (stored " + hex32(header.header_crc32) +
                       ", computed " + hex32(crc) + "): the header is damaged",
                   kCopyAgain);
    }
    Chunk chunk;
    chunk.ref = ChunkRef{header.type, index, offset_, offset_ + spec::kChunkHeaderSize,
                         (header.flags & spec::kChunkFlagZstd) != 0};
    const Location where{std::string(name_), chunk.ref, ""};
    const std::uint64_t payload_at = chunk.ref.payload_offset;
    if (header.stored_size > bytes_.size() - payload_at) {
      truncated(payload_at, label + " (" + spec::fourcc_name(header.type) + ") stored bytes");
    }
    const std::uint64_t end = payload_at + header.stored_size;
    const std::uint64_t padded_end = spec::padded8(end);
    if (padded_end > bytes_.size()) truncated(end, label + " padding");
    for (std::uint64_t i = end; i < padded_end; ++i) {
      if (bytes_[i] != 0) {
        fail_in_file(name_, i, label + " padding", "padding byte is not zero: the file is damaged",
                     kCopyAgain);
      }
    }
    const auto stored = bytes_.subspan(payload_at, header.stored_size);
    const std::uint32_t payload_crc = crc32_of(stored);
    if (payload_crc != header.payload_crc32) {
      fail(where, std::nullopt, "payload_crc32",
           "payload CRC32 mismatch (stored " + hex32(header.payload_crc32) + ", computed " +
               hex32(payload_crc) + " over " + std::to_string(header.stored_size) +
               " stored bytes): the chunk is damaged",
           kCopyAgain);
    }
    offset_ = padded_end;
    ++next_index_;
    info_.stored_bytes += header.stored_size;

    skipped = !known_type(header.type);
    if (skipped) {
      if ((header.flags & spec::kChunkFlagOptional) == 0) {
        fail(where, std::nullopt, "type",
             "unknown chunk type '" + spec::fourcc_name(header.type) +
                 "' that is not marked optional",
             "the trace needs a newer blursim (upgrade), or it is damaged (rebuild it)");
      }
      ++info_.skipped_chunks;
      return chunk;
    }
    if ((header.flags & ~spec::kKnownChunkFlags) != 0) {
      fail(where, std::nullopt, "flags",
           "unknown chunk flag bits " + hex32(header.flags & ~spec::kKnownChunkFlags) +
               " (perhaps an encoding this reader cannot decode)",
           "upgrade blursim, or rebuild the trace");
    }
    if (header.payload_size > spec::kMaxPayloadSize) {
      fail(where, std::nullopt, "payload_size",
           std::to_string(header.payload_size) + " bytes is above the format's limit of " +
               std::to_string(spec::kMaxPayloadSize),
           "split the scene into smaller draws or textures, or rebuild a damaged trace");
    }
    if (chunk.ref.compressed) {
      ++info_.compressed_chunks;
      chunk.owned = decompress_payload(stored, header.payload_size, where);
      chunk.payload = {chunk.owned.data.get(), chunk.owned.size};
    } else {
      if (header.payload_size != header.stored_size) {
        fail(where, std::nullopt, "payload_size",
             "is " + std::to_string(header.payload_size) + " but an uncompressed chunk stores " +
                 std::to_string(header.stored_size) + " bytes",
             kRebuild);
      }
      chunk.payload = stored;
    }
    info_.payload_bytes += chunk.payload.size();
    return chunk;
  }

  // The next chunk the reader must read, which must be of type `expected`.
  Chunk next_chunk(std::uint32_t expected, std::string_view expectation) {
    for (;;) {
      bool skipped = false;
      Chunk chunk = read_chunk(skipped);
      if (skipped) continue;
      if (chunk.ref.type != expected || (expected == spec::kChunkTrace) != (chunk.ref.index == 0)) {
        fail(Location{std::string(name_), chunk.ref, ""}, std::nullopt, "type",
             "chunk out of order: expected " + spec::fourcc_name(expected) + " (" +
                 std::string(expectation) + ")",
             kRebuild);
      }
      return chunk;
    }
  }

  void require_chunks(std::uint64_t needed, const Location& where, std::uint64_t offset,
                      std::string_view field) const {
    if (needed > chunks_left()) {
      fail(where, offset, field,
           "needs " + std::to_string(needed) + " more chunks but the file declares only " +
               std::to_string(chunks_left()) + " more",
           "the count is damaged; rebuild the trace");
    }
  }

  std::uint32_t parse_trace_chunk(const Chunk& chunk, Trace& trace) {
    PayloadReader in(chunk.payload, Location{std::string(name_), chunk.ref, "trace"});
    const auto frame_count = in.read<std::uint32_t>("frame_count");
    trace.source = in.read_string("source");
    in.finish(tail_allowed_);
    validate_frame_count(frame_count, in.where());
    // Each frame takes at least a FRAM and a MATL chunk.
    require_chunks(std::uint64_t{frame_count} * 2, in.where(), 0, "frame_count");
    return frame_count;
  }

  Frame read_frame(std::uint32_t f) {
    Frame frame;
    const std::string frame_label = "frame " + std::to_string(f);
    Chunk chunk = next_chunk(spec::kChunkFrame, frame_label);
    PayloadReader in(chunk.payload, Location{std::string(name_), chunk.ref, frame_label});
    frame.width = in.read<std::uint32_t>("width");
    frame.height = in.read<std::uint32_t>("height");
    frame.spp = in.read<std::uint32_t>("spp");
    const auto effects = in.read<std::uint32_t>("effects");
    if ((effects & ~spec::kKnownEffects) != 0) {
      fail(in.where(), 12, "effects",
           "unknown effect bits " + hex32(effects & ~spec::kKnownEffects),
           "upgrade blursim, or rebuild a damaged trace");
    }
    frame.effects.motion = (effects & spec::kEffectMotion) != 0;
    frame.effects.defocus = (effects & spec::kEffectDefocus) != 0;
    frame.camera.proj_x = in.read<float>("camera.proj_x");
    frame.camera.proj_y = in.read<float>("camera.proj_y");
    frame.camera.near = in.read<float>("camera.near");
    frame.camera.lens_radius = in.read<float>("camera.lens_radius");
    frame.camera.focus_distance = in.read<float>("camera.focus_distance");
    frame.shutter.open_time = in.read<float>("shutter.open_time");
    frame.shutter.close_time = in.read<float>("shutter.close_time");
    frame.shutter.shape = in.read<ShutterShape>("shutter.shape");
    frame.shutter.taper = in.read<float>("shutter.taper");
    frame.shutter.aperture_shape = in.read<ApertureShape>("shutter.aperture_shape");
    frame.shutter.aperture_taper = in.read<float>("shutter.aperture_taper");
    frame.light.direction_to_light = in.read_vec3("light.direction_to_light");
    frame.light.color = in.read_vec3("light.color");
    frame.light.ambient = in.read_vec3("light.ambient");
    frame.background = in.read_vec3("background");
    const auto texture_count = in.read<std::uint32_t>("texture_count");
    const auto material_count = in.read<std::uint32_t>("material_count");
    const auto draw_count = in.read<std::uint32_t>("draw_count");
    in.finish(tail_allowed_);
    validate_frame_parameters(frame, in.where());
    require_chunks(std::uint64_t{texture_count} + 1, in.where(), 108, "texture_count");
    require_chunks(std::uint64_t{texture_count} + 1 + draw_count, in.where(), 116, "draw_count");
    if (draw_count > 0 && material_count == 0) {
      fail(in.where(), 112, "material_count", "is 0 but the frame has draws",
           "give every draw a material and rebuild the trace");
    }

    for (std::uint32_t t = 0; t < texture_count; ++t) frame.textures.push_back(read_texture(f, t));
    read_materials(f, material_count, frame);
    for (std::uint32_t d = 0; d < draw_count; ++d) frame.draws.push_back(read_draw(f, d, frame));
    return frame;
  }

  Texture read_texture(std::uint32_t f, std::uint32_t t) {
    Texture texture;
    Chunk chunk = next_chunk(spec::kChunkTexture, object_name(f, "texture", t, ""));
    PayloadReader in(chunk.payload,
                     Location{std::string(name_), chunk.ref, object_name(f, "texture", t, "")});
    const auto texel_bytes = in.read<std::uint64_t>("texel_bytes");
    texture.width = in.read<std::uint32_t>("width");
    texture.height = in.read<std::uint32_t>("height");
    texture.format = in.read<TexelFormat>("format");
    texture.name = in.read_string("name");
    in.where().object = object_name(f, "texture", t, texture.name);
    in.require_array(texel_bytes, 1, "texel_bytes", 0);
    texture.texels.resize(texel_bytes);
    in.read_bytes(texture.texels.data(), texel_bytes, "texels");
    in.finish(tail_allowed_);
    validate_texture(texture, in.where());
    return texture;
  }

  void read_materials(std::uint32_t f, std::uint32_t material_count, Frame& frame) {
    Chunk chunk =
        next_chunk(spec::kChunkMaterials, "the materials of " + object_name(f, "", 0, ""));
    PayloadReader in(chunk.payload, Location{std::string(name_), chunk.ref,
                                             object_name(f, "", 0, "") + " materials"});
    const auto count = in.read<std::uint32_t>("count");
    if (count != material_count) {
      fail(in.where(), 0, "count",
           "is " + std::to_string(count) + " but the frame's material_count is " +
               std::to_string(material_count),
           kRebuild);
    }
    in.require_array(count, spec::kMaterialFixedSize + spec::kStringMinSize, "count", 0);
    frame.materials.resize(count);
    for (std::uint32_t m = 0; m < count; ++m) {
      Material& material = frame.materials[m];
      const std::string prefix = "materials[" + std::to_string(m) + "].";
      material.shader = in.read<ShaderKind>(prefix + "shader");
      material.base_color = in.read_vec4(prefix + "base_color");
      material.base_color_texture = in.read<std::int32_t>(prefix + "base_color_texture");
      material.sampler.wrap_s = in.read<WrapMode>(prefix + "sampler.wrap_s");
      material.sampler.wrap_t = in.read<WrapMode>(prefix + "sampler.wrap_t");
      material.sampler.mag_filter = in.read<FilterMode>(prefix + "sampler.mag_filter");
      material.sampler.min_filter = in.read<FilterMode>(prefix + "sampler.min_filter");
      material.pattern_frequency = in.read<float>(prefix + "pattern_frequency");
      material.alu_ops_per_quad = in.read<std::uint32_t>(prefix + "alu_ops_per_quad");
      material.name = in.read_string(prefix + "name");
    }
    in.finish(tail_allowed_);
    validate_materials(frame.materials, frame.textures.size(), in.where());
  }

  Draw read_draw(std::uint32_t f, std::uint32_t d, const Frame& frame) {
    Draw draw;
    Chunk chunk = next_chunk(spec::kChunkDraw, object_name(f, "draw", d, ""));
    PayloadReader in(chunk.payload,
                     Location{std::string(name_), chunk.ref, object_name(f, "draw", d, "")});
    draw.material = in.read<std::uint32_t>("material");
    const auto vertex_count = in.read<std::uint32_t>("vertex_count");
    const auto index_count = in.read<std::uint32_t>("index_count");
    draw.name = in.read_string("name");
    in.where().object = object_name(f, "draw", d, draw.name);
    in.require_array(vertex_count, spec::kVertexSize, "vertex_count", 4);
    // Vertex is the file record (format_spec.hpp), so the array is one copy.
    draw.vertices.resize(vertex_count);
    in.read_bytes(draw.vertices.data(), std::uint64_t{vertex_count} * spec::kVertexSize,
                  "vertices");
    in.require_array(index_count, spec::kIndexSize, "index_count", 8);
    draw.indices.resize(index_count);
    in.read_bytes(draw.indices.data(), std::uint64_t{index_count} * spec::kIndexSize, "indices");
    in.finish(tail_allowed_);
    validate_draw(draw, frame.materials.size(), in.where());
    return draw;
  }

  void finish_file() {
    // Only unknown optional chunks may follow the last frame.
    while (next_index_ < chunk_count_) {
      bool skipped = false;
      Chunk chunk = read_chunk(skipped);
      if (!skipped) {
        fail(Location{std::string(name_), chunk.ref, ""}, std::nullopt, "type",
             "unexpected chunk after the last frame", kRebuild);
      }
    }
    if (offset_ != bytes_.size() || bytes_.size() != declared_size_) {
      if (bytes_.size() < declared_size_) truncated(offset_, "end of the last chunk");
      fail_in_file(name_, offset_, "end of the last chunk",
                   std::to_string(bytes_.size() - offset_) +
                       " trailing bytes after the last chunk (the header declares " +
                       std::to_string(declared_size_) + " bytes, the file has " +
                       std::to_string(bytes_.size()) + ")",
                   "the file was appended to or damaged; rebuild the trace");
    }
    const bool flagged = (info_.file_flags & spec::kFileFlagCompressed) != 0;
    if (flagged != info_.compressed()) {
      fail_in_file(name_, 12, "flags",
                   std::string("the 'compressed' flag is ") + (flagged ? "set" : "clear") +
                       " but " + std::to_string(info_.compressed_chunks) + " chunks are compressed",
                   kRebuild);
    }
  }

  std::span<const std::uint8_t> bytes_;
  std::string_view name_;
  TraceFileInfo& info_;
  std::uint64_t declared_size_ = 0;
  std::uint32_t chunk_count_ = 0;
  std::uint32_t next_index_ = 0;
  std::uint64_t offset_ = 0;
  bool tail_allowed_ = false;
};

}  // namespace

Trace decode_trace(std::span<const std::uint8_t> bytes, std::string_view name,
                   TraceFileInfo* info) {
  TraceFileInfo local;
  TraceFileInfo& out = info != nullptr ? *info : local;
  out = TraceFileInfo{};
  return TraceDecoder(bytes, name, out).decode();
}

Trace read_trace(const std::filesystem::path& path, TraceFileInfo* info) {
  const std::string name = path.string();
  auto cannot = [&](const std::string& why) -> TraceError {
    return TraceError(name + ": cannot read the trace file: " + why +
                      "; to fix: check the path (traces are written by `blursim trace build`)");
  };
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) throw cannot("it is a directory");
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(name.c_str(), "rb"),
                                                       &std::fclose);
  if (!file) throw cannot(std::strerror(errno));
  const auto size = std::filesystem::file_size(path, error);
  if (error) throw cannot(error.message());
  // The whole file in one read; its size bounds this allocation.
  auto bytes = std::make_unique_for_overwrite<std::uint8_t[]>(size);
  if (size > 0 && std::fread(bytes.get(), 1, size, file.get()) != size) {
    throw cannot("short read (was the file changed while reading?)");
  }
  return decode_trace({bytes.get(), size}, name, info);
}

}  // namespace blursim::traces

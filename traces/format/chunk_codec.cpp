#include "traces/format/chunk_codec.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>

#include <zlib.h>
#include <zstd.h>

#include "traces/format/format_spec.hpp"
#include "traces/format/trace_error.hpp"

namespace blursim::traces {
namespace {

template <typename T>
void put(std::uint8_t* out, std::size_t offset, T value) {
  std::memcpy(out + offset, &value, sizeof(T));
}
template <typename T>
T get(const std::uint8_t* in, std::size_t offset) {
  T value;
  std::memcpy(&value, in + offset, sizeof(T));
  return value;
}

struct DecompressionContext {
  ZSTD_DCtx* context = ZSTD_createDCtx();
  ~DecompressionContext() { ZSTD_freeDCtx(context); }
  DecompressionContext() = default;
  DecompressionContext(const DecompressionContext&) = delete;
  DecompressionContext& operator=(const DecompressionContext&) = delete;
};

constexpr std::string_view kRebuild =
    "the chunk is damaged; rebuild the trace with `blursim trace build`";

}  // namespace

std::uint32_t crc32_of(std::span<const std::uint8_t> bytes) {
  return static_cast<std::uint32_t>(crc32_z(0, bytes.data(), bytes.size()));
}

void encode_chunk_header(const ChunkHeader& header, std::uint8_t* out) {
  put(out, 0, header.type);
  put(out, 4, header.flags);
  put(out, 8, header.stored_size);
  put(out, 16, header.payload_size);
  put(out, 24, header.payload_crc32);
  put(out, 28, crc32_of({out, 28}));
}

ChunkHeader decode_chunk_header(const std::uint8_t* in) {
  return ChunkHeader{get<std::uint32_t>(in, 0),  get<std::uint32_t>(in, 4),
                     get<std::uint64_t>(in, 8),  get<std::uint64_t>(in, 16),
                     get<std::uint32_t>(in, 24), get<std::uint32_t>(in, 28)};
}

ZstdCompressor::ZstdCompressor(int level) : context_(ZSTD_createCCtx()), level_(level) {
  if (context_ == nullptr) throw std::bad_alloc();
  if (level < ZSTD_minCLevel() || level > ZSTD_maxCLevel()) {
    ZSTD_freeCCtx(static_cast<ZSTD_CCtx*>(context_));
    // A TraceError like every other refusal of the trace code, so it is never reported as a bug.
    throw TraceError("zstd compression level " + std::to_string(level) + " is outside [" +
                     std::to_string(ZSTD_minCLevel()) + ", " + std::to_string(ZSTD_maxCLevel()) +
                     "]; choose a level in that range (3 is zstd's default)");
  }
}

ZstdCompressor::~ZstdCompressor() {
  ZSTD_freeCCtx(static_cast<ZSTD_CCtx*>(context_));
}

void ZstdCompressor::compress(std::span<const std::uint8_t> payload,
                              std::vector<std::uint8_t>& out) {
  const std::size_t start = out.size();
  const std::size_t bound = ZSTD_compressBound(payload.size());
  out.resize(start + bound);
  // One-shot compression records the content size in the frame header, which the reader checks.
  const std::size_t written =
      ZSTD_compressCCtx(static_cast<ZSTD_CCtx*>(context_), out.data() + start, bound,
                        payload.data(), payload.size(), level_);
  if (ZSTD_isError(written)) {
    throw std::runtime_error(std::string("zstd compression failed: ") + ZSTD_getErrorName(written));
  }
  out.resize(start + written);
}

PayloadBuffer decompress_payload(std::span<const std::uint8_t> stored, std::uint64_t payload_size,
                                 const Location& where) {
  const unsigned long long content = ZSTD_getFrameContentSize(stored.data(), stored.size());
  if (content == ZSTD_CONTENTSIZE_ERROR) {
    fail(where, std::nullopt, "",
         "the chunk is flagged zstd but its stored bytes are not a zstd frame", kRebuild);
  }
  if (content == ZSTD_CONTENTSIZE_UNKNOWN) {
    fail(where, std::nullopt, "",
         "the zstd frame does not record its content size (FORMAT.md requires it)", kRebuild);
  }
  if (content != payload_size) {
    fail(where, std::nullopt, "payload_size",
         "the chunk header says " + std::to_string(payload_size) +
             " bytes but the zstd frame holds " + std::to_string(content),
         kRebuild);
  }
  const std::size_t frame_size = ZSTD_findFrameCompressedSize(stored.data(), stored.size());
  if (ZSTD_isError(frame_size) || frame_size != stored.size()) {
    fail(where, std::nullopt, "stored_size",
         ZSTD_isError(frame_size)
             ? std::string("the zstd frame is incomplete: ") + ZSTD_getErrorName(frame_size)
             : "the stored bytes hold " + std::to_string(stored.size() - frame_size) +
                   " bytes after the zstd frame",
         kRebuild);
  }

  PayloadBuffer buffer;
  if (payload_size == 0) return buffer;
  DecompressionContext zstd;
  if (zstd.context == nullptr) throw std::bad_alloc();
  const std::uint64_t trusted = stored.size() * spec::kTrustedExpansion + spec::kTrustedSlack;
  std::uint64_t capacity = std::min(payload_size, trusted);
  buffer.data = std::make_unique_for_overwrite<std::uint8_t[]>(capacity);

  if (capacity == payload_size) {
    const std::size_t produced = ZSTD_decompressDCtx(zstd.context, buffer.data.get(), capacity,
                                                     stored.data(), stored.size());
    if (ZSTD_isError(produced) || produced != payload_size) {
      fail(where, std::nullopt, "",
           ZSTD_isError(produced)
               ? std::string("zstd decompression failed: ") + ZSTD_getErrorName(produced)
               : "decompressed to " + std::to_string(produced) + " bytes, expected " +
                     std::to_string(payload_size),
           kRebuild);
    }
    buffer.size = payload_size;
    return buffer;
  }

  // A payload far larger than its stored bytes: grow only as output really appears.
  ZSTD_inBuffer input{stored.data(), stored.size(), 0};
  std::uint64_t produced = 0;
  for (;;) {
    ZSTD_outBuffer output{buffer.data.get() + produced, capacity - produced, 0};
    const std::size_t status = ZSTD_decompressStream(zstd.context, &output, &input);
    if (ZSTD_isError(status)) {
      fail(where, std::nullopt, "",
           std::string("zstd decompression failed: ") + ZSTD_getErrorName(status), kRebuild);
    }
    produced += output.pos;
    if (status == 0) break;  // the frame is complete
    if (produced == capacity) {
      if (capacity == payload_size) {
        fail(where, std::nullopt, "payload_size",
             "the zstd frame decompresses to more than the declared " +
                 std::to_string(payload_size) + " bytes",
             kRebuild);
      }
      const std::uint64_t grown = std::min(payload_size, capacity * 2);
      auto larger = std::make_unique_for_overwrite<std::uint8_t[]>(grown);
      std::memcpy(larger.get(), buffer.data.get(), produced);
      buffer.data = std::move(larger);
      capacity = grown;
    } else if (input.pos == input.size) {
      fail(where, std::nullopt, "", "the zstd frame ends before its content is complete", kRebuild);
    }
  }
  if (produced != payload_size) {
    fail(where, std::nullopt, "payload_size",
         "decompressed to " + std::to_string(produced) + " bytes, expected " +
             std::to_string(payload_size),
         kRebuild);
  }
  buffer.size = produced;
  return buffer;
}

}  // namespace blursim::traces

// The checks an encoded glTF image passes before it is decoded (traces/import/image_check.hpp):
// each rule on a few crafted bytes, and a real PNG that passes them all.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "traces/import/image_check.hpp"

namespace blursim::traces::gltf {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

using Bytes = std::vector<unsigned char>;

void append_be32(Bytes& out, const std::uint32_t v) {
  for (const int shift : {24, 16, 8, 0}) out.push_back(static_cast<unsigned char>(v >> shift));
}

// A PNG chunk with a made-up CRC (stb_image does not check it), claiming `length` bytes.
void append_chunk(Bytes& out, const char* type, const Bytes& data, std::uint32_t length) {
  append_be32(out, length);
  out.insert(out.end(), type, type + 4);
  out.insert(out.end(), data.begin(), data.end());
  append_be32(out, 0);
}

Bytes png(const std::uint32_t width, const std::uint32_t height, const Bytes& idat,
          const std::uint32_t idat_length, const bool iend = true) {
  Bytes out = {0x89, 'P', 'N', 'G', 0x0D, 0x0A, 0x1A, 0x0A};
  Bytes ihdr;
  append_be32(ihdr, width);
  append_be32(ihdr, height);
  ihdr.insert(ihdr.end(), {8, 6, 0, 0, 0});  // 8-bit RGBA
  append_chunk(out, "IHDR", ihdr, 13);
  append_chunk(out, "IDAT", idat, idat_length);
  if (iend) append_chunk(out, "IEND", {}, 0);
  return out;
}

// A 2 x 2 RGBA PNG made by a real encoder (zlib-compressed rows).
const Bytes kTwoByTwo = {
    0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x48, 0x44, 0x52,
    0x00, 0x00, 0x00, 0x02, 0x00, 0x00, 0x00, 0x02, 0x08, 0x06, 0x00, 0x00, 0x00, 0x72, 0xb6, 0x0d,
    0x24, 0x00, 0x00, 0x00, 0x13, 0x49, 0x44, 0x41, 0x54, 0x78, 0x9c, 0x63, 0xf8, 0xcf, 0xc0, 0xf0,
    0x1f, 0x0c, 0x81, 0x34, 0x08, 0x34, 0x00, 0x00, 0x49, 0x49, 0x09, 0x78, 0x28, 0xa0, 0xdb, 0x77,
    0x00, 0x00, 0x00, 0x00, 0x49, 0x45, 0x4e, 0x44, 0xae, 0x42, 0x60, 0x82};

TEST(ImageCheck, ARealPngPasses) {
  EXPECT_EQ(image_problem(kTwoByTwo), "");
}

TEST(ImageCheck, OnlyPngAndJpegReachTheDecoder) {
  EXPECT_THAT(image_problem(Bytes{'B', 'M', 0x3a, 0, 0, 0, 0, 0}),
              AllOf(HasSubstr("neither a PNG nor a JPEG"), HasSubstr("decoded")));
  EXPECT_THAT(image_problem(Bytes{'G', 'I', 'F', '8', '9', 'a', 2, 0, 2, 0}),
              HasSubstr("neither a PNG nor a JPEG"));
  EXPECT_THAT(image_problem(Bytes{}), HasSubstr("neither a PNG nor a JPEG"));
  EXPECT_THAT(image_problem(Bytes{0xAB, 0x4B, 0x54, 0x58, 0x20, 0x32, 0x30, 0xBB, 0x0D, 0x0A, 0x1A,
                                  0x0A, 0, 0}),
              HasSubstr("KTX2"));
}

TEST(ImageCheck, PngChunksMustFitTheBytes) {
  // the fuzzer's find: a 2 x 2 image whose IDAT claims 1.28 GB
  const Bytes overrun = png(2, 2, {0x78, 0x9c, 0x63, 0xf8}, 1283689747);
  EXPECT_THAT(image_problem(overrun),
              AllOf(HasSubstr("chunk at byte 33"), HasSubstr("claims 1283689747 bytes"),
                    HasSubstr("corrupt or truncated")));
  const Bytes no_end = png(2, 2, {}, 0, false);
  EXPECT_THAT(image_problem(no_end), HasSubstr("before its IEND"));
  Bytes cut = kTwoByTwo;
  cut.resize(cut.size() - 6);
  EXPECT_THAT(image_problem(cut), HasSubstr("cut off"));
}

TEST(ImageCheck, HeadersClaimingTooManyPixelsAreRefused) {
  // 8192 x 8192 RGBA is the most; one row more is refused for its size
  EXPECT_THAT(image_problem(png(8192, 8193, {}, 0)),
              AllOf(HasSubstr("8192 x 8193 pixels of 4 channels"), HasSubstr("256 MiB")));
  // within the size, but more than any PNG expands its bytes to
  EXPECT_THAT(image_problem(png(512, 512, {}, 0)),
              AllOf(HasSubstr("512 x 512"), HasSubstr("from 57 bytes")));
  // a baseline JPEG's frame header (SOF0): 16000 x 16000, three components
  const Bytes jpeg = {0xFF, 0xD8, 0xFF, 0xC0, 0x00, 0x11, 0x08, 0x3E, 0x80, 0x3E, 0x80, 0x03,
                      0x01, 0x22, 0x00, 0x02, 0x11, 0x01, 0x03, 0x11, 0x01, 0xFF, 0xD9};
  EXPECT_THAT(image_problem(jpeg), AllOf(HasSubstr("16000 x 16000 pixels of 3 channels"),
                                         HasSubstr("more than the importer decodes")));
}

}  // namespace
}  // namespace blursim::traces::gltf

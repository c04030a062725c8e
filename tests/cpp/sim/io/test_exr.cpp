#include <gmock/gmock.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include "models/common/errors.hpp"
#include "sim/io/image.hpp"
#include "tests/cpp/support/command.hpp"

namespace blursim::io {
namespace {

using ::testing::HasSubstr;

Image gradient(std::uint32_t w, std::uint32_t h, bool alpha) {
  Image img(w, h);
  auto& r = img.add_channel("R");
  auto& g = img.add_channel("G");
  auto& b = img.add_channel("B");
  for (std::size_t i = 0; i < img.pixel_count(); ++i) {
    r[i] = static_cast<float>(i) * 0.001f;
    g[i] = -static_cast<float>(i) * 1e-20f;  // negative and tiny values must survive
    b[i] = i % 7 == 0 ? 1e30f : 0.5f;
  }
  if (alpha) img.add_channel("A", 1.0f);
  return img;
}

TEST(Exr, RoundTripIsExactForRgbAndRgbaAndExtraChannelsCompressedOrNot) {
  test::TempDir dir;
  for (const ExrCompression compression : {ExrCompression::zip, ExrCompression::none})
    for (bool alpha : {false, true}) {
      Image img = gradient(37, 11, alpha);
      auto& count = img.add_channel("shading_count");
      for (std::size_t i = 0; i < count.size(); ++i) count[i] = static_cast<float>(i % 64);
      write_exr(dir / "a.exr", img, compression);
      const Image back = read_exr(dir / "a.exr");
      ASSERT_EQ(back.width(), 37u);
      ASSERT_EQ(back.height(), 11u);
      for (const auto& name : img.channel_names()) {
        ASSERT_TRUE(back.has_channel(name)) << name;
        EXPECT_EQ(back.channel(name), img.channel(name)) << name;  // bitwise-equal floats
      }
      EXPECT_EQ(back.channel_names().size(), img.channel_names().size());
    }
}

// Stored as asked: the image's floats take their full size, 4 bytes each, only without
// compression (this one compresses well).
TEST(Exr, UncompressedFilesHoldEveryFloat) {
  test::TempDir dir;
  Image img(64, 64);
  img.add_channel("invocations", 4.0f);
  write_exr(dir / "zip.exr", img);
  write_exr(dir / "none.exr", img, ExrCompression::none);
  EXPECT_LT(std::filesystem::file_size(dir / "zip.exr"), 64u * 64u);
  EXPECT_GT(std::filesystem::file_size(dir / "none.exr"), 64u * 64u * 4u);
  EXPECT_EQ(read_exr(dir / "none.exr").channel("invocations"), img.channel("invocations"));
}

TEST(Exr, SameImageGivesTheSameBytes) {
  test::TempDir dir;
  write_exr(dir / "a.exr", gradient(16, 16, false));
  write_exr(dir / "b.exr", gradient(16, 16, false));
  EXPECT_EQ(test::read_text(dir / "a.exr"), test::read_text(dir / "b.exr"));
}

TEST(Exr, MissingFileIsBadInput) {
  try {
    read_exr("/nonexistent/x.exr");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent/x.exr"));
    EXPECT_EQ(e.code(), ExitCode::bad_input);
  }
}

TEST(Exr, TruncatedAndGarbageFilesAreBadInputNotCrashes) {
  test::TempDir dir;
  write_exr(dir / "good.exr", gradient(64, 64, true));
  const std::string bytes = test::read_text(dir / "good.exr");
  for (std::size_t keep :
       {std::size_t{0}, std::size_t{3}, std::size_t{40}, bytes.size() / 2, bytes.size() - 1}) {
    test::write_text(dir / "cut.exr", bytes.substr(0, keep));
    EXPECT_THROW(read_exr(dir / "cut.exr"), InputError) << "kept " << keep << " bytes";
  }
  test::write_text(dir / "text.exr", "this is not an image at all, just some text\n");
  try {
    read_exr(dir / "text.exr");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("text.exr"));
    EXPECT_THAT(e.what(), HasSubstr("not a readable OpenEXR image"));
  }
}

TEST(Exr, FlippedBytesInTheHeaderNeverCrash) {
  test::TempDir dir;
  write_exr(dir / "good.exr", gradient(8, 8, false));
  const std::string bytes = test::read_text(dir / "good.exr");
  for (std::size_t i = 0; i < std::min<std::size_t>(bytes.size(), 400); i += 3) {
    std::string damaged = bytes;
    damaged[i] = static_cast<char>(damaged[i] ^ 0x5a);
    test::write_text(dir / "d.exr", damaged);
    try {
      const Image img = read_exr(dir / "d.exr");  // a harmless flip may still read
      EXPECT_LE(img.pixel_count(), std::size_t{65536} * 65536);
    } catch (const InputError&) {
    }
  }
}

// Every compression OpenEXR writes, tiled files and an offset data window read (the fuzzer's seed
// images, tests/fuzz/corpus/fuzz_exr): the header checks refuse none of them.
TEST(Exr, SeedImagesOfEveryCompressionRead) {
  const std::filesystem::path folder = BLURSIM_SOURCE_DIR "/tests/fuzz/corpus/fuzz_exr";
  std::size_t read = 0;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    const Image img = read_exr(entry.path());
    EXPECT_EQ(img.width(), 6u) << entry.path();
    EXPECT_EQ(img.height(), 4u) << entry.path();
    ++read;
  }
  EXPECT_EQ(read, 10u);
}

// Inputs the fuzzer found (tests/fuzz/regressions/fuzz_exr): header attributes whose sizes
// disagree with their contents or the file made OpenEXR allocate gigabytes. Each is bad input now,
// named in the message.
TEST(Exr, FuzzerFindingsAreBadInputNamingTheFile) {
  const std::filesystem::path folder = BLURSIM_SOURCE_DIR "/tests/fuzz/regressions/fuzz_exr";
  std::size_t seen = 0;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    try {
      read_exr(entry.path());
      ADD_FAILURE() << entry.path() << " was read";
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(), HasSubstr(entry.path().filename().string()));
      EXPECT_THAT(e.what(), HasSubstr("corrupt or truncated"));
    }
    ++seen;
  }
  EXPECT_GE(seen, 5u);
}

// The C core checks the first of two attributes of one name, the C++ reader uses the last: the
// fuzzer's second dataWindow made it allocate 1.5 GiB of line buffers. Two of a name are refused.
TEST(Exr, AnAttributeGivenTwiceIsRefused) {
  const std::filesystem::path file =
      BLURSIM_SOURCE_DIR "/tests/fuzz/regressions/fuzz_exr/data_window_given_twice.exr";
  try {
    read_exr(file);
    ADD_FAILURE() << file << " was read";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("header attribute 'dataWindow' is given twice"));
  }
}

}  // namespace
}  // namespace blursim::io

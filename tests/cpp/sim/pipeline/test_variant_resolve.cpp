// VariantResolve: a cache variant's resolve that takes every row its changed samples do not reach
// from the main run's gives exactly the image of a resolve of all its colours, band by band,
// with samples that round up into the row below (also across a band's last row).
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <vector>

#include "sim/config/run_config.hpp"
#include "sim/pipeline/sample_buffers.hpp"
#include "sim/pipeline/streamed_resolve.hpp"
#include "sim/pipeline/variant_resolve.hpp"
#include "traces/format/trace.hpp"

namespace blursim::pipeline {
namespace {

constexpr std::uint32_t kWidth = 7, kHeight = 9, kSpp = 3, kBandRows = 2;

glm::vec4 main_colour(std::size_t row, std::size_t i) {
  return {0.1f * static_cast<float>(row % 5), 0.01f * static_cast<float>(i % 17), 0.3f, 1.0f};
}

// The variant's colours differ from the main run's in these (row, sample of the row) pairs: in a
// band's first and last rows (a first row also after the variant began, when the row above has
// rounded samples into it), and in samples that round up into the next row.
bool changed(std::uint32_t row, std::size_t i) {
  return (row == 2 && i == 4) || (row == 3 && i == 20) || (row == 6 && i == 5) ||
         (row == 7 && i == 11);
}

void expect_variant_matches_full_resolve(const config::RunConfig& config) {
  traces::Frame frame;
  frame.background = {0.2f, 0.4f, 0.6f};
  raster::PatternSettings pattern;
  pattern.spp = kSpp;
  SampleBuffers buffers({kWidth, kHeight, kSpp, pattern, false, false}, kBandRows);
  StreamedResolve main(config, frame, kWidth, kHeight), reference(main);
  std::optional<VariantResolve> variant;
  std::size_t rounded_up = 0;
  for (std::uint32_t first = 0; first < kHeight; first += kBandRows) {
    buffers.hold_rows(first, glm::vec4(frame.background, 1.0f));
    std::vector<std::size_t> differ;
    for (std::uint32_t y = first; y < first + buffers.rows; ++y)
      for (std::size_t i = 0; i < std::size_t{kWidth} * kSpp; ++i) {
        const std::size_t s = buffers.first_sample(0, y) + i;
        if (i % 4 == 0) buffers.sy[s] = std::nextafter(1.0f, 0.0f);  // rounds to y + 1
        rounded_up += y >= 1 && static_cast<float>(y) + buffers.sy[s] == static_cast<float>(y + 1);
        buffers.colour[s] = main_colour(y, i);
        if (changed(y, i)) {
          differ.push_back(s);
          buffers.colour[s] = {0.9f, 0.0f, 0.9f, 1.0f};
        }
      }
    reference.add_rows(buffers);  // every colour the variant's
    if (!variant && !differ.empty()) variant.emplace(main);
    if (variant) variant->add_rows(buffers, main, differ);
    for (std::uint32_t y = first; y < first + buffers.rows; ++y)
      for (std::size_t i = 0; i < std::size_t{kWidth} * kSpp; ++i)
        buffers.colour[buffers.first_sample(0, y) + i] = main_colour(y, i);
    main.add_rows(buffers);
  }
  ASSERT_GT(rounded_up, 0u) << "no sample rounds into the row below: the test tests less";
  ASSERT_TRUE(variant.has_value());
  const io::Image got = variant->image(main), want = reference.image(), theirs = main.image();
  for (const char* channel : {"R", "G", "B"}) {
    EXPECT_EQ(got.channel(channel), want.channel(channel)) << channel;
    EXPECT_NE(got.channel(channel), theirs.channel(channel)) << channel;
  }
}

TEST(VariantResolve, TakesTheRowsItsChangesDoNotReachFromTheMainRun) {
  expect_variant_matches_full_resolve(config::default_run_config());
}

TEST(VariantResolve, ResolvesEveryRowWithAWiderFilter) {
  config::RunConfig config = config::default_run_config();
  config.resolve.radius = 1.5;
  expect_variant_matches_full_resolve(config);
}

}  // namespace
}  // namespace blursim::pipeline

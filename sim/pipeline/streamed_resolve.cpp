#include "sim/pipeline/streamed_resolve.hpp"

#include <algorithm>

#include "sim/kernel/threads.hpp"
#include "sim/pipeline/model_settings.hpp"

namespace blursim::pipeline {

StreamedResolve::StreamedResolve(const config::RunConfig& config, const traces::Frame& frame,
                                 std::uint32_t width, std::uint32_t height)
    : resolver_(width, height, filter_spec(config), glm::vec4(frame.background, 1.0f)) {}

namespace {

// Held row y's samples, pixel by pixel, each in order.
template <typename Add>
void add_row(const SampleBuffers& b, std::uint32_t y, const Add& add) {
  for (std::uint32_t x = 0; x < b.width; ++x) {
    const std::size_t first = b.first_sample(x, y);
    for (std::size_t i = first; i < first + b.spp; ++i)
      add(static_cast<float>(x) + b.sx[i], static_cast<float>(y) + b.sy[i], b.colour[i]);
  }
}

}  // namespace

void StreamedResolve::add_rows_into(const SampleBuffers& b, std::uint32_t row_begin,
                                    std::uint32_t row_end) {
  // As one output band of add_rows' fast path: the source rows from the one above, but not
  // above the held rows (their samples were added with the band before).
  const std::uint32_t rows_end = b.row0 + b.rows;
  const auto add = [&](float x_px, float y_px, glm::vec4 rgba) {
    resolver_.add_box_sample_to_rows(x_px, y_px, rgba, row_begin, row_end);
  };
  for (std::uint32_t y = row_begin > b.row0 ? row_begin - 1 : b.row0;
       y < std::min(row_end, rows_end); ++y)
    add_row(b, y, add);
}

void StreamedResolve::add_rows(const SampleBuffers& b) {
  const auto add_row = [&](std::uint32_t y, const auto& add) { pipeline::add_row(b, y, add); };
  const std::uint32_t rows_end = b.row0 + b.rows;
  if (resolver_.uses_box_fast_path()) {
    // Bands of output rows on any thread. A sample can round into the row below its own, so the
    // held rows reach output rows [row0, rows_end] (the last one also gets the next band's
    // samples, later); an output band takes its samples from its rows and the one above, which
    // is the only row read twice.
    constexpr std::uint32_t kBandRows = 16;
    const std::uint32_t out_end = std::min(b.height, rows_end + 1);
    const std::uint32_t out_rows = out_end - b.row0;
    kernel::parallel_for((out_rows + kBandRows - 1) / kBandRows, [&](std::size_t band) {
      const std::uint32_t first = b.row0 + static_cast<std::uint32_t>(band) * kBandRows;
      const std::uint32_t last = std::min(out_end, first + kBandRows);
      const auto add = [&](float x_px, float y_px, glm::vec4 rgba) {
        resolver_.add_box_sample_to_rows(x_px, y_px, rgba, first, last);
      };
      for (std::uint32_t y = first > b.row0 ? first - 1 : b.row0; y < std::min(last, rows_end); ++y)
        add_row(y, add);
    });
  } else {
    for (std::uint32_t y = b.row0; y < rows_end; ++y)
      add_row(y, [&](float x_px, float y_px, glm::vec4 rgba) {
        resolver_.add_sample(x_px, y_px, rgba);
      });
  }
}

io::Image StreamedResolve::image() const {
  io::Image image(resolver_.width(), resolver_.height());
  auto& r = image.add_channel("R");
  auto& g = image.add_channel("G");
  auto& bl = image.add_channel("B");
  const auto pixels = resolver_.resolve();
  for (std::size_t p = 0; p < pixels.size(); ++p) {
    r[p] = pixels[p].r;
    g[p] = pixels[p].g;
    bl[p] = pixels[p].b;
  }
  return image;
}

}  // namespace blursim::pipeline

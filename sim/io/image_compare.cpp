#include "sim/io/image_compare.hpp"

#include <cmath>
#include <limits>
#include <vector>

#include "models/common/errors.hpp"

namespace blursim::io {

namespace {
void check_comparable(const Image& image, const Image& reference, const std::string& name) {
  if (image.width() != reference.width() || image.height() != reference.height())
    throw InputError(name + ": reference image is " + std::to_string(reference.width()) + "x" +
                     std::to_string(reference.height()) + ", the run renders " +
                     std::to_string(image.width()) + "x" + std::to_string(image.height()) +
                     "; render the reference at the same frame.width and frame.height");
  for (const char* ch : {"R", "G", "B"}) {
    if (!reference.has_channel(ch))
      throw InputError(name + ": reference image has no channel " + std::string(ch));
    if (!image.has_channel(ch))
      throw InputError(name + ": compared image has no channel " + std::string(ch));
  }
}
}  // namespace

ImageError compare_rgb(const Image& image, const Image& reference, const std::string& name) {
  check_comparable(image, reference, name);
  double sum = 0.0;
  std::size_t n = 0;
  for (const char* ch : {"R", "G", "B"}) {
    const auto& a = image.channel(ch);
    const auto& b = reference.channel(ch);
    for (std::size_t i = 0; i < a.size(); ++i) {
      const double d = static_cast<double>(a[i]) - static_cast<double>(b[i]);
      sum += d * d;
    }
    n += a.size();
  }
  ImageError e;
  const double mse = n ? sum / static_cast<double>(n) : 0.0;
  e.rmse = std::sqrt(mse);
  e.psnr = mse > 0.0 ? 10.0 * std::log10(1.0 / mse) : std::numeric_limits<double>::infinity();
  return e;
}

Image error_map(const Image& image, const Image& reference, const std::string& name) {
  check_comparable(image, reference, name);
  Image out(image.width(), image.height());
  auto& err = out.add_channel("error");
  std::vector<double> sum(err.size(), 0.0);
  for (const char* ch : {"R", "G", "B"}) {
    const auto& a = image.channel(ch);
    const auto& b = reference.channel(ch);
    for (std::size_t i = 0; i < a.size(); ++i) {
      const double d = static_cast<double>(a[i]) - static_cast<double>(b[i]);
      sum[i] += d * d;
    }
  }
  for (std::size_t i = 0; i < err.size(); ++i) err[i] = static_cast<float>(std::sqrt(sum[i] / 3.0));
  return out;
}

}  // namespace blursim::io

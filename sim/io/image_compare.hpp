// Image error against a reference (MODEL.md §8 image.rmse, image.psnr).
#pragma once

#include <string>

#include "sim/io/image.hpp"

namespace blursim::io {

struct ImageError {
  double rmse = 0.0;  // over R, G, B of every pixel
  double psnr = 0.0;  // 10·log10(1 / MSE), peak 1.0 (linear); +inf for identical images
};

// Throws InputError (naming `reference_name`) when the sizes differ or a channel is missing.
ImageError compare_rgb(const Image& image, const Image& reference,
                       const std::string& reference_name);

// Per-pixel error: one channel "error" = √(mean over R, G, B of the squared difference), so the
// mean of its squares is the MSE of compare_rgb. Same checks and errors as compare_rgb.
Image error_map(const Image& image, const Image& reference, const std::string& reference_name);

}  // namespace blursim::io

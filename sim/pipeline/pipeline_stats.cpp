#include "sim/pipeline/pipeline_stats.hpp"

namespace blursim::pipeline {

ImageStats::ImageStats(stats::Registry& r)
    : rmse(r.value("image.rmse", "linear RGB",
                   "root-mean-square error against output.reference_image (RGB, all pixels); "
                   "null without a reference")),
      psnr(r.value("image.psnr", "dB",
                   "10·log10(1 / MSE) against output.reference_image (peak 1.0 linear); null "
                   "without a reference or for identical images")) {}

}  // namespace blursim::pipeline

// `blursim image compare IMAGE REFERENCE [--json] [--error-map OUT.exr]`: the image error of
// MODEL.md §8 (image.rmse, image.psnr) between two EXR files, computed by the same code as a
// run's output.reference_image, so studies can compare runs after the fact.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "sim/cli/command_registry.hpp"
#include "sim/io/image.hpp"
#include "sim/io/image_compare.hpp"

namespace {

struct CompareArgs {
  std::string image;
  std::string reference;
  std::string error_map;
  bool json = false;
};

void compare(const CompareArgs& a) {
  const auto image = blursim::io::read_exr(a.image);
  const auto reference = blursim::io::read_exr(a.reference);
  const auto e = blursim::io::compare_rgb(image, reference, a.reference);
  if (!a.error_map.empty())
    blursim::io::write_exr(a.error_map, blursim::io::error_map(image, reference, a.reference));
  if (a.json) {
    // JSON has no infinity: identical images give "psnr": null and "identical": true.
    nlohmann::json j = {{"image", a.image},
                        {"reference", a.reference},
                        {"rmse", e.rmse},
                        {"psnr", std::isfinite(e.psnr) ? nlohmann::json(e.psnr) : nullptr},
                        {"identical", e.rmse == 0.0}};
    std::cout << j.dump(2) << '\n';
  } else {
    std::printf("rmse %.9g\npsnr %s\n", e.rmse,
                std::isfinite(e.psnr) ? std::to_string(e.psnr).c_str() : "inf (identical)");
  }
}

void install(CLI::App& app) {
  auto* image = app.add_subcommand("image", "Work with EXR images written by runs");
  image->require_subcommand(1);
  auto args = std::make_shared<CompareArgs>();
  auto* cmp = image->add_subcommand(
      "compare", "Image error of IMAGE against REFERENCE: RMSE and PSNR over linear RGB");
  cmp->add_option("image", args->image, "the image (EXR)")->required()->check(CLI::ExistingFile);
  cmp->add_option("reference", args->reference, "the reference (EXR)")
      ->required()
      ->check(CLI::ExistingFile);
  cmp->add_flag("--json", args->json, "print JSON");
  cmp->add_option("--error-map", args->error_map,
                  "write the per-pixel RMS error over R, G, B to this EXR (channel 'error')");
  cmp->callback([args] { compare(*args); });
}

}  // namespace

BLURSIM_REGISTER_COMMAND("image", 60, install);

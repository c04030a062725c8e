#include "models/shaders/srgb.hpp"

#include <array>
#include <cmath>

namespace blursim::shaders {

double srgb_to_linear(double encoded) {
  if (encoded <= 0.04045) return encoded / 12.92;
  return std::pow((encoded + 0.055) / 1.055, 2.4);
}

double linear_to_srgb(double linear) {
  if (linear <= 0.0031308) return 12.92 * linear;
  return 1.055 * std::pow(linear, 1.0 / 2.4) - 0.055;
}

namespace {

std::array<float, 256> make_srgb8_table() {
  std::array<float, 256> table{};
  for (std::size_t i = 0; i < table.size(); ++i) {
    table[i] = static_cast<float>(srgb_to_linear(static_cast<double>(i) / 255.0));
  }
  return table;
}

}  // namespace

float srgb8_to_linear(std::uint8_t byte) {
  static const std::array<float, 256> table = make_srgb8_table();
  return table[byte];
}

}  // namespace blursim::shaders

// The sRGB transfer functions (IEC 61966-2-1): the exact piecewise EOTF that turns an encoded
// sRGB value into linear light, and its inverse. Texture colour is stored sRGB-encoded and shaded
// in linear light; alpha is always linear.
#pragma once

#include <cstdint>

namespace blursim::shaders {

// Encoded c in [0,1] -> linear: c/12.92 for c <= 0.04045, else ((c + 0.055)/1.055)^2.4.
double srgb_to_linear(double encoded);
// Linear l in [0,1] -> encoded: 12.92·l for l <= 0.0031308, else 1.055·l^(1/2.4) − 0.055.
double linear_to_srgb(double linear);

// srgb_to_linear(byte / 255), from a table built once in double precision.
float srgb8_to_linear(std::uint8_t byte);

}  // namespace blursim::shaders

// The sRGB transfer function (IEC 61966-2-1): linear light in [0, 1] to the encoded value in
// [0, 1] and back, as cameras' images and PNG textures are encoded.
#pragma once

#include <algorithm>
#include <cmath>

namespace ode_humanoid_sim {

inline double srgbEncode(double linear) {
  linear = std::clamp(linear, 0.0, 1.0);
  return linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(linear, 1.0 / 2.4) - 0.055;
}

inline double srgbDecode(double encoded) {
  return encoded <= 0.04045 ? encoded / 12.92 : std::pow((encoded + 0.055) / 1.055, 2.4);
}

}  // namespace ode_humanoid_sim

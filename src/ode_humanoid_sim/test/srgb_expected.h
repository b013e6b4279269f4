// The tests' own sRGB formula for expected pixel values (IEC 61966-2-1, written out here so
// that the renderer's and the camera effects' conversions are checked against it).
#pragma once

#include <algorithm>
#include <cmath>

namespace ode_humanoid_sim::testing {

inline double srgb(double linear) {  // 8-bit level of a linear value
  linear = std::clamp(linear, 0.0, 1.0);
  return 255.0 * (linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(linear, 1 / 2.4) - 0.055);
}
inline double linearOf(double srgb8) {  // linear value of an 8-bit level
  const double c = srgb8 / 255.0;
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

}  // namespace ode_humanoid_sim::testing

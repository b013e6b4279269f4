#include "ode_humanoid_sim/camera_effects.h"

#include "ode_humanoid_sim/srgb.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ode_humanoid_sim {
namespace {

void requireRange(const char* name, double lo, double hi) {
  if (!(lo >= 0 && hi >= lo && std::isfinite(hi)))
    throw std::invalid_argument(std::string(name) + ": the range must satisfy 0 <= min <= max (got " + std::to_string(lo) +
                                ", " + std::to_string(hi) + ")");
}

void requireNonNegative(const char* what, double value) {
  if (!(value >= 0 && std::isfinite(value)))
    throw std::invalid_argument(std::string(what) + " must be >= 0 (got " + std::to_string(value) + ")");
}

}  // namespace

void checkOptions(const LightOptions& o) {
  requireRange("sun_elevation", o.sun_elevation_min, o.sun_elevation_max);
  if (!(o.sun_elevation_min > 0 && o.sun_elevation_max <= 90))
    throw std::invalid_argument("sun_elevation: min and max must be within (0, 90] degrees");
  requireRange("sun_scale", o.sun_scale_min, o.sun_scale_max);
  requireRange("ambient_scale", o.ambient_scale_min, o.ambient_scale_max);
}

void checkOptions(const ImageEffectOptions& o) {
  requireNonNegative("pixel_noise", o.pixel_noise);
  requireRange("exposure", o.exposure_min, o.exposure_max);
  if (!(o.exposure_min > 0)) throw std::invalid_argument("exposure: min must be > 0");
}

void checkOptions(const StereoRigErrorOptions& o) {
  requireNonNegative("stereo rotation error (rad)", o.rotation_sigma);
  requireNonNegative("stereo baseline error (m)", o.baseline_sigma);
}

Eigen::Isometry3d stereoRigError(const StereoRigErrorOptions& o, unsigned seed) {
  checkOptions(o);
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  const Eigen::Vector3d rotation(o.rotation_sigma * normal(rng), o.rotation_sigma * normal(rng), o.rotation_sigma * normal(rng));
  Eigen::Isometry3d error = Eigen::Isometry3d::Identity();
  if (rotation.norm() > 0) error.linear() = Eigen::AngleAxisd(rotation.norm(), rotation.normalized()).toRotationMatrix();
  error.translation().x() = o.baseline_sigma * normal(rng);
  return error;
}

Scene withRunLight(const Scene& world, const LightOptions& o, unsigned seed) {
  checkOptions(o);
  if (!o.enabled) return world;
  std::mt19937 rng(seed);
  const auto uniform = [&rng](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  Scene s = world;
  const double azimuth = uniform(-M_PI, M_PI), elevation = uniform(o.sun_elevation_min, o.sun_elevation_max) * M_PI / 180;
  // Towards the ground, from the sun.
  s.sun_direction = -Eigen::Vector3d(std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth),
                                     std::sin(elevation));
  s.sun_color = world.sun_color * static_cast<float>(uniform(o.sun_scale_min, o.sun_scale_max));
  s.ambient = world.ambient * static_cast<float>(uniform(o.ambient_scale_min, o.ambient_scale_max));
  return s;
}


namespace {

// Phi^-1(p) for the standard normal, by bisection of std::erfc (exact to 1e-12, made once).
double inverseNormalCdf(double p) {
  double lo = -10, hi = 10;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (0.5 * std::erfc(-mid / std::sqrt(2.0)) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

ImageEffects::ImageEffects(const ImageEffectOptions& options, unsigned seed) : options_(options), seed_(seed) {
  checkOptions(options_);
  noise_levels_.assign(1 << 16, 0);  // the options', once: a reset draws again from the same levels
  for (size_t i = 0; options_.pixel_noise > 0 && i < noise_levels_.size(); ++i) {
    const double z = inverseNormalCdf((i + 0.5) / noise_levels_.size());
    noise_levels_[i] = static_cast<int8_t>(std::clamp(std::lround(options_.pixel_noise * z), -127L, 127L));
  }
  restart();
}

void ImageEffects::restart() {
  rng_.seed(seed_);
  exposure_ = options_.exposure_min == options_.exposure_max
                  ? options_.exposure_min
                  : std::uniform_real_distribution<double>(options_.exposure_min, options_.exposure_max)(rng_);
  for (int v = 0; v < 256; ++v)
    exposed_[v] = static_cast<uint8_t>(std::lround(255 * srgbEncode(exposure_ * srgbDecode(v / 255.0))));
}

void ImageEffects::apply(uint8_t* pixels, size_t size) {
  if (identity()) return;
  if (options_.pixel_noise == 0) {
    for (size_t i = 0; i < size; ++i) pixels[i] = exposed_[pixels[i]];
    return;
  }
  uint64_t bits = 0;
  for (size_t i = 0; i < size; ++i, bits >>= 16) {
    if (i % 4 == 0) bits = rng_();
    const int v = exposed_[pixels[i]] + noise_levels_[bits & 0xffff];
    pixels[i] = static_cast<uint8_t>(std::clamp(v, 0, 255));
  }
}

}  // namespace ode_humanoid_sim

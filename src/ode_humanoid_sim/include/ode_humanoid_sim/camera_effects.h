// What a real camera adds to the renderer's clean picture (ROS-free): a light that differs from
// run to run (the sun's direction and strength, the ambient level: the world file's light is one
// afternoon), the exposure the camera settled on, per-pixel noise, and a stereo rig a little off
// its calibration. Each run draws its light, exposure and rig error once from its seed; the
// noise is drawn anew for every pixel of every frame.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <random>
#include <vector>

#include "ode_humanoid_sim/scene.h"

namespace ode_humanoid_sim {

// The ranges a run's light is drawn from (uniformly). Defaults: a day's light outdoors, the sun
// at any azimuth from 20 to 70 degrees up, direct light 0.5-1.4 times the world file's, ambient
// (the sky's) 0.6-1.4 times; enabled false keeps the world file's light.
struct LightOptions {
  bool enabled = false;
  double sun_elevation_min = 20.0, sun_elevation_max = 70.0;  // degrees above the horizon
  double sun_scale_min = 0.5, sun_scale_max = 1.4;            // times the world's sun colour
  double ambient_scale_min = 0.6, ambient_scale_max = 1.4;    // times the world's ambient
};

// Defaults: off (0 noise, exposure 1). A realistic small camera gives 1-3 grey levels of noise
// (sigma) in daylight and its auto exposure leaves the image within about 0.8-1.25 of the
// nominal brightness.
struct ImageEffectOptions {
  double pixel_noise = 0.0;                        // grey levels (of 255), 1 sigma per pixel and channel
  double exposure_min = 1.0, exposure_max = 1.0;   // gain on the linear image, drawn per run
};

// The right camera's true pose off the calibrated one (what its camera_info says): a small
// rotation and a change of the baseline, drawn once per run. Defaults: none. A rig whose
// calibration has aged a little: 1e-3 rad, 1e-3 m.
struct StereoRigErrorOptions {
  double rotation_sigma = 0.0;  // rad, 1 sigma about each axis of the right camera's frame
  double baseline_sigma = 0.0;  // m, 1 sigma along the baseline
};

// Throws std::invalid_argument naming the option unless each range is ordered, the elevations
// within (0, 90], the scales, the noise and the sigmas >= 0.
void checkOptions(const LightOptions& options);
void checkOptions(const ImageEffectOptions& options);
void checkOptions(const StereoRigErrorOptions& options);

// The right camera's error drawn from `seed`: its true pose is the calibrated one times this
// (in its own optical frame, x along the baseline).
Eigen::Isometry3d stereoRigError(const StereoRigErrorOptions& options, unsigned seed);

// The world's scene with a run's light drawn from `seed` (the same seed, the same light).
Scene withRunLight(const Scene& world, const LightOptions& options, unsigned seed);

class ImageEffects {
 public:
  // The exposure is drawn from `seed`, and the noise's stream starts there.
  explicit ImageEffects(const ImageEffectOptions& options = {}, unsigned seed = 1);

  // An sRGB8 image (rows of width * channels bytes, `size` bytes), in place: exposure, then noise.
  void apply(uint8_t* pixels, size_t size);
  // From the seed again: the same exposure, the noise's stream from its start (a simulation
  // reset: the same frames again).
  void restart();
  double exposure() const { return exposure_; }
  bool identity() const { return exposure_ == 1.0 && options_.pixel_noise == 0.0; }

 private:
  ImageEffectOptions options_;
  double exposure_ = 1.0;
  std::array<uint8_t, 256> exposed_;  // sRGB level -> the level at the exposure
  unsigned seed_;
  std::mt19937_64 rng_;
  // The noise in whole grey levels, round(pixel_noise * z) for z standard normal, by inverse
  // CDF at 2^16 equally likely quantiles: a 16-bit draw per byte (four from one 64-bit
  // number) instead of a normal deviate, a quarter of the simulator's time at 320 x 240.
  std::vector<int8_t> noise_levels_;
};

}  // namespace ode_humanoid_sim

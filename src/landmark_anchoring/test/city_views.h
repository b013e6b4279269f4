// Test support: the miniature city rendered as the simulator's stereo cameras see it
// (ode_humanoid_sim's Renderer + WorldModel, the sim_node defaults: 320x240, 60 deg hfov,
// baseline 0.07 m, eyes about 0.53 m above the ground), viewpoints on the streets, and the
// judge: what the world's ground truth says is under a pixel. Only tests use this; the
// anchoring library never reads the world.
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <map>
#include <memory>
#include <opencv2/core.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "landmark_anchoring/stereo.h"
#include "ode_humanoid_sim/camera_effects.h"
#include "ode_humanoid_sim/renderer.h"
#include "ode_humanoid_sim/world_model.h"

namespace landmark_anchoring::testing {

namespace sim = ode_humanoid_sim;

constexpr double kEyeHeight = 0.534;   // m: the humanoid's cameras above the ground
constexpr double kBaseline = 0.07;     // m
constexpr double kHfov = 60.0 * M_PI / 180.0;

inline const sim::WorldModel& city() {
  static const sim::WorldModel world = sim::WorldModel::fromSdfFile(CITY_WORLD);
  return world;
}

// The left optical frame (REP-103: z forward, x right, y down) of eyes at `eye` looking at
// `target` (world frame, z up).
inline Eigen::Isometry3d lookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target) {
  const Eigen::Vector3d f = (target - eye).normalized();
  const Eigen::Vector3d r = f.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d d = f.cross(r);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear().col(0) = r;
  pose.linear().col(1) = d;
  pose.linear().col(2) = f;
  pose.translation() = eye;
  return pose;
}

// Eyes at (x, y, kEyeHeight) with heading yaw (rad, from +x towards +y) and pitch (rad, down
// positive).
inline Eigen::Isometry3d heading(double x, double y, double yaw, double pitch = 0.0) {
  const Eigen::Vector3d eye(x, y, kEyeHeight);
  const Eigen::Vector3d f(std::cos(yaw) * std::cos(pitch), std::sin(yaw) * std::cos(pitch), -std::sin(pitch));
  return lookAt(eye, eye + f);
}

// Renders stereo pairs of the city (or of another scene).
class CityCamera {
 public:
  explicit CityCamera(int width = 320, int height = 240, const sim::Scene& scene = city().scene())
      : camera_(sim::PinholeCamera::fromHorizontalFov(width, height, kHfov)), renderer_(width, height) {
    renderer_.setScene(scene);
  }
  void setScene(const sim::Scene& scene) { renderer_.setScene(scene); }
  // The right camera's true pose off its calibrated one (in its optical frame), as sim_node's
  // ~stereo_rotation_error draws it; the frames' camera stays the calibrated one.
  void setRightError(const Eigen::Isometry3d& error) { right_error_ = error; }
  // What the camera adds to each image pair from now on (exposure, noise; sim::ImageEffects).
  void setEffects(const sim::ImageEffectOptions& options, unsigned seed) {
    effects_ = std::make_unique<sim::ImageEffects>(options, seed);
  }

  StereoCamera stereo() const {
    StereoCamera s;
    s.width = camera_.width;
    s.height = camera_.height;
    s.fx = camera_.fx;
    s.fy = camera_.fy;
    s.cx = camera_.cx;
    s.cy = camera_.cy;
    s.baseline = kBaseline;
    return s;
  }
  const sim::PinholeCamera& pinhole() const { return camera_; }

  // The stereo frame seen from `left_in_world`; odom is the world here.
  StereoFrame shoot(const Eigen::Isometry3d& left_in_world, double time = 0.0) {
    StereoFrame frame;
    frame.camera = stereo();
    frame.left = cv::Mat(camera_.height, camera_.width, CV_8UC3);
    frame.right = cv::Mat(camera_.height, camera_.width, CV_8UC3);
    renderer_.render(left_in_world, camera_, frame.left.data);
    Eigen::Isometry3d right = left_in_world;
    right.translation() += left_in_world.linear().col(0) * kBaseline;
    right = right * right_error_;
    renderer_.render(right, camera_, frame.right.data);
    if (effects_) {
      effects_->apply(frame.left.data, frame.left.total() * frame.left.elemSize());
      effects_->apply(frame.right.data, frame.right.total() * frame.right.elemSize());
    }
    frame.left_in_odom = left_in_world;
    frame.time = time;
    return frame;
  }

 private:
  sim::PinholeCamera camera_;
  sim::Renderer renderer_;
  std::unique_ptr<sim::ImageEffects> effects_;  // none: the images as rendered
  Eigen::Isometry3d right_error_ = Eigen::Isometry3d::Identity();
};

// What the world shows under a pixel: the first scene box the left camera's ray meets.
struct Hit {
  std::string box;       // "model/link/visual", "" for the ground plane or the sky
  std::string model;
  std::string landmark;  // lexicon name of the landmark the model carries ("" if none)
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  double range = std::numeric_limits<double>::infinity();  // m from the camera centre
  bool valid() const { return std::isfinite(range); }
};

class Judge {
 public:
  explicit Judge(const sim::WorldModel& world = city()) : world_(world) {
    for (const sim::Landmark& l : world.landmarks()) landmark_of_model_[l.model] = l.name;
  }

  Hit cast(const Eigen::Isometry3d& left_in_world, const StereoCamera& cam, double u, double v) const {
    const Eigen::Vector3d o = left_in_world.translation();
    const Eigen::Vector3d d =
        (left_in_world.linear() * Eigen::Vector3d((u - cam.cx) / cam.fx, (v - cam.cy) / cam.fy, 1.0)).normalized();
    Hit best;
    for (const sim::SceneBox& b : world_.scene().boxes) {
      const Eigen::Vector3d ol = b.pose.inverse() * o;
      const Eigen::Vector3d dl = b.pose.linear().transpose() * d;
      double t0 = 0.0, t1 = std::numeric_limits<double>::infinity();
      bool hit = true;
      for (int k = 0; k < 3 && hit; ++k) {
        const double h = b.size[k] / 2;
        if (std::abs(dl[k]) < 1e-12) {
          if (std::abs(ol[k]) > h) hit = false;
          continue;
        }
        double a = (-h - ol[k]) / dl[k], c = (h - ol[k]) / dl[k];
        if (a > c) std::swap(a, c);
        t0 = std::max(t0, a);
        t1 = std::min(t1, c);
        if (t0 > t1) hit = false;
      }
      if (hit && t0 > 1e-6 && t0 < best.range) {
        best.range = t0;
        best.box = b.name;
      }
    }
    if (d.z() < -1e-9) {  // the ground plane z = 0 (boxes at most 1 cm below it are on it)
      const double t = -o.z() / d.z();
      if (t < best.range - 0.01 / -d.z()) {
        best.range = t;
        best.box.clear();
      }
    }
    if (!best.valid()) return best;
    best.point = o + best.range * d;
    best.model = best.box.substr(0, best.box.find('/'));
    const auto it = landmark_of_model_.find(best.model);
    if (it != landmark_of_model_.end()) best.landmark = it->second;
    return best;
  }

 private:
  const sim::WorldModel& world_;
  std::map<std::string, std::string> landmark_of_model_;
};

// A viewpoint of the recognition test: eyes on a street looking at one landmark.
struct View {
  std::string target;        // lexicon name
  std::string target_model;  // the SDF model it is
  Eigen::Vector3d target_point = Eigen::Vector3d::Zero();  // what the eyes look at
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // left optical frame in world
  std::string label;         // "KarStadt from y=1, along -0.75 m, lateral 0.00 m"
};

inline const sim::SceneBox* sceneBox(const sim::WorldModel& w, const std::string& name) {
  for (const sim::SceneBox& b : w.scene().boxes)
    if (b.name == name) return &b;
  return nullptr;
}

inline Eigen::AlignedBox3d modelBounds(const sim::WorldModel& w, const std::string& model) {
  Eigen::AlignedBox3d out;
  for (const sim::SceneBox& b : w.scene().boxes) {
    if (b.name.compare(0, model.size() + 1, model + "/") != 0) continue;
    for (int k = 0; k < 8; ++k) {
      const Eigen::Vector3d c((k & 1 ? 0.5 : -0.5) * b.size.x(), (k & 2 ? 0.5 : -0.5) * b.size.y(),
                              (k & 4 ? 0.5 : -0.5) * b.size.z());
      out.extend(b.pose * c);
    }
  }
  return out;
}

// Every landmark of CITY.md seen from its street at distances along the block:
// - each definite landmark from its street at 5 places along the block (-0.375 P .. 0.375 P
//   from its facade centre), on the street's centre line and 0.1 P further away;
// - each ordinary building's every face on a street of the grid, at 3 places along it;
// - each crossroads from every street that reaches it, 0.65 P and 0.9 P away.
// The eyes (kEyeHeight) look at the landmark's centre: facade centre, lot or patch centre.
inline std::vector<View> cityViews(const sim::WorldModel& w = city()) {
  std::vector<View> views;
  const double P = w.pitch();
  auto streetPoint = [&](const sim::StreetRef& st, double along) -> Eigen::Vector3d {
    return st.axis == 'x' ? Eigen::Vector3d(st.index * P, along, kEyeHeight) : Eigen::Vector3d(along, st.index * P, kEyeHeight);
  };
  auto add = [&](const std::string& target, const std::string& model, const Eigen::Vector3d& eye, const Eigen::Vector3d& at,
                 const std::string& label) {
    View v;
    v.target = target;
    v.target_model = model;
    v.target_point = at;
    v.pose = lookAt(eye, at);
    v.label = label;
    views.push_back(v);
  };
  char buf[200];
  for (const sim::Landmark& l : w.landmarks()) {
    if (l.definite && l.has_street) {
      Eigen::Vector3d at = l.facade_centre;
      if (l.facade_size.y() < 0.01) at.z() = 0.0;  // a lot on the ground: its centre
      const double along0 = l.street.axis == 'x' ? at.y() : at.x();
      const double across = l.street.axis == 'x' ? at.x() - l.street.index * P : at.y() - l.street.index * P;
      for (double f : {-0.375, -0.1875, 0.0, 0.1875, 0.375})
        for (double lateral : {0.0, 0.1 * P}) {
          Eigen::Vector3d eye = streetPoint(l.street, along0 + f * P);
          const double away = across > 0 ? -lateral : lateral;
          (l.street.axis == 'x' ? eye.x() : eye.y()) += away;
          std::snprintf(buf, sizeof buf, "%s from %c=%d, along %+.2f m, lateral %.2f m", l.name.c_str(), l.street.axis,
                        l.street.index, f * P, lateral);
          add(l.name, l.model, eye, at, buf);
        }
    } else if (l.name == "Building" && l.has_block) {
      const Eigen::AlignedBox3d b = modelBounds(w, l.model);
      const int bx = l.block.x(), by = l.block.y();
      const double zc = std::min(0.45, 0.5 * b.max().z());
      struct Side {
        sim::StreetRef street;
        Eigen::Vector3d centre;
        bool exists;
      };
      const Eigen::Vector3d c = b.center();
      const std::vector<Side> sides = {
          {{'x', bx}, {b.min().x(), c.y(), zc}, bx >= 0 && bx <= 3 && by >= 0 && by <= 2},
          {{'x', bx + 1}, {b.max().x(), c.y(), zc}, bx + 1 >= 0 && bx + 1 <= 3 && by >= 0 && by <= 2},
          {{'y', by}, {c.x(), b.min().y(), zc}, by >= 0 && by <= 3 && bx >= 0 && bx <= 2},
          {{'y', by + 1}, {c.x(), b.max().y(), zc}, by + 1 >= 0 && by + 1 <= 3 && bx >= 0 && bx <= 2}};
      for (const Side& s : sides) {
        if (!s.exists) continue;
        const double along0 = s.street.axis == 'x' ? s.centre.y() : s.centre.x();
        for (double f : {-0.1875, 0.0, 0.1875}) {
          std::snprintf(buf, sizeof buf, "Building %s from %c=%d, along %+.2f m", l.model.c_str(), s.street.axis,
                        s.street.index, f * P);
          add(l.name, l.model, streetPoint(s.street, along0 + f * P), s.centre, buf);
        }
      }
    } else if (l.name == "CrossRoads" && l.has_at) {
      const int i = l.at.x(), j = l.at.y();
      const Eigen::Vector3d at(i * P, j * P, 0.0);
      const std::vector<std::pair<Eigen::Vector2d, bool>> dirs = {
          {{1, 0}, i < 3}, {{-1, 0}, i > 0}, {{0, 1}, j < 3}, {{0, -1}, j > 0}};
      for (const auto& [d, ok] : dirs) {
        if (!ok) continue;
        for (double f : {0.65, 0.9}) {
          const Eigen::Vector3d eye(at.x() + d.x() * f * P, at.y() + d.y() * f * P, kEyeHeight);
          std::snprintf(buf, sizeof buf, "CrossRoads I(%d,%d) from %+.0f,%+.0f at %.2f m", i, j, d.x(), d.y(), f * P);
          add(l.name, l.model, eye, at, buf);
        }
      }
    }
  }
  return views;
}

// The camera's light, exposure and noise from the environment ($ANCHORING_LIGHT_SEED: a run's
// light drawn from it; $ANCHORING_PIXEL_NOISE: grey levels; $ANCHORING_EXPOSURE: a gain); what
// they are.
inline std::string setConditionsFromEnvironment(CityCamera* camera) {
  std::ostringstream what;
  if (const char* seed = std::getenv("ANCHORING_LIGHT_SEED")) {
    ode_humanoid_sim::LightOptions light;
    light.enabled = true;
    const ode_humanoid_sim::Scene s = ode_humanoid_sim::withRunLight(city().scene(), light, unsigned(std::atoi(seed)));
    camera->setScene(s);
    what << "light of seed " << seed << " (sun towards " << s.sun_direction.normalized().transpose() << ", sun "
         << s.sun_color.y() << ", ambient " << s.ambient.y() << "); ";
  }
  ode_humanoid_sim::ImageEffectOptions effects;
  if (const char* noise = std::getenv("ANCHORING_PIXEL_NOISE")) effects.pixel_noise = std::atof(noise);
  if (const char* gain = std::getenv("ANCHORING_EXPOSURE")) effects.exposure_min = effects.exposure_max = std::atof(gain);
  camera->setEffects(effects, 1);
  what << "pixel noise " << effects.pixel_noise << ", exposure " << effects.exposure_min;
  return what.str();
}

}  // namespace landmark_anchoring::testing

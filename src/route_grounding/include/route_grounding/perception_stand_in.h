// A stand-in for landmark recognition, for the grounding harness (issue 16): from the world's
// ground truth, what the recogniser (landmark_anchoring::Recognizer) would report in one
// stereo frame, without rendering. A TEST DOUBLE FOR THE ROUTE FOLLOWER ONLY: it reads the
// world's layout, which the robot never knows (shared/CITY.md), so nothing that runs on the
// robot may use it.
//
// Every landmark of the WorldModel stands for one identifying point: a definite landmark's
// facade centre; for a ground patch (CrossRoads, Parking: Color) and each face of a Building
// turned to the camera, the centroid of its points (a 0.1 m grid over it) that the camera sees:
// inside the stereo camera's field (hfov x vfov), not hidden by a static box of the world
// (buildings, obstacles: a ray to each). A landmark is reported when its point is seen, within
// the class's range, and recognised: with the class's measured
// recall, its position off by the measured error (docs/benchmarks.md, "Recognition figures"),
// drawn from the caller's seeded engine.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <random>
#include <string>
#include <vector>

#include "landmark_anchoring/appearance.h"
#include "landmark_anchoring/conceptual_space.h"
#include "landmark_anchoring/recognition.h"
#include "ode_humanoid_sim/world_model.h"
#include "route_grounding/route_generator.h"

namespace route_grounding {

// What the recogniser reaches for one feature class: its range, its recall per view and its
// position error as a fraction of the distance (median, 95th percentile, largest measured).
struct ClassFigures {
  double range = 0;   // m from the left camera
  double recall = 1;  // of a landmark in view, per frame
  double error_median = 0, error_p95 = 0, error_max = 0;  // of the distance
};

struct StandInOptions {
  double hfov = 60.0 * M_PI / 180.0;  // the simulator's cameras (320x240, CITY.md)
  double vfov = 45.0 * M_PI / 180.0;
  // The recognition figures (llvmpipe, commit fb5e96a), indexed by FeatureClass:
  // Shape, Color, Symbol, Texture. The ranges are the farthest views the figures hold.
  std::array<ClassFigures, 4> figures{{
      {5.0, 1.000, 0.0005, 0.0086, 0.0220},   // Shape
      {4.0, 1.000, 0.0005, 0.0078, 0.0344},   // Color
      {2.6, 1.000, 0.0002, 0.0033, 0.0117},   // Symbol
      {2.6, 0.985, 0.0004, 0.0048, 0.0139}}};  // Texture
  // Of a ground patch or a building's face, the visible share it takes to be recognised (a
  // sliver at the image's edge gives too few pixels, or too few windows).
  double min_patch_share = 0.02;
  double min_face_share = 0.3;
};

// One landmark the camera sees, before recognition (geometry only), world frame.
struct Sighting {
  const ode_humanoid_sim::Landmark* landmark = nullptr;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();   // the identifying point
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // of its surface, outward
  // A ground patch's visible part (x y): a small square round each point of it seen.
  std::vector<std::vector<Eigen::Vector2d>> footprint;
  double share = 1;        // of the patch's or face's area seen
  bool truncated = false;  // part of it is out of the field (or, patch or face, hidden)
  double distance = 0;     // m from the camera
};

class PerceptionStandIn {
 public:
  // `models`: the lexicon's appearance models (knoxels and gates as the recogniser's); every
  // landmark of the world must have one. Throws std::invalid_argument naming the one missing.
  // Keeps pointers into both: they must outlive it.
  PerceptionStandIn(const ode_humanoid_sim::WorldModel& world, const landmark_anchoring::ModelLibrary& models,
                    StandInOptions options = {});

  // What is in view of the left camera (REP-103 optical frame in the world: z forward, x
  // right, y down), in range and not occluded.
  std::vector<Sighting> inView(const Eigen::Isometry3d& camera_in_world) const;

  // The percepts of one frame, as Recognizer::recognise gives them and AnchorManager::update
  // takes them: recognised with the class's recall, located with its error, in odom
  // (`odom_from_world`).
  std::vector<landmark_anchoring::Percept> perceive(const Eigen::Isometry3d& camera_in_world,
                                                    const Eigen::Isometry3d& odom_from_world, std::mt19937& rng) const;

  const StandInOptions& options() const { return options_; }

 private:
  // A surface that stands for a landmark: a facade, a ground patch or a building's face.
  struct Target {
    enum class Kind { kFacade, kPatch, kFace };
    Kind kind = Kind::kFacade;
    const ode_humanoid_sim::Landmark* landmark = nullptr;
    const landmark_anchoring::AppearanceModel* model = nullptr;
    std::vector<Eigen::Vector3d> corners;  // of the surface, in order round it
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
    std::vector<Eigen::Vector3d> samples;  // patches and faces: points over it, one per cell
    Eigen::Vector3d cell_a = Eigen::Vector3d::Zero(), cell_b = Eigen::Vector3d::Zero();  // a cell's half-axes
  };
  struct Occluder {
    Eigen::Isometry3d box_from_world;
    Eigen::Vector3d half;
    std::string model;
    Eigen::Vector3d centre;  // world: a ray farther than `radius` from it misses the box
    double radius = 0;
  };

  void addLandmark(const ode_humanoid_sim::WorldModel& world, const ode_humanoid_sim::Landmark& l,
                   const landmark_anchoring::AppearanceModel* model);
  static void sample(Target* t, const Eigen::Vector3d& a, const Eigen::Vector3d& b);
  bool sight(const Target& t, const Eigen::Isometry3d& camera, Sighting* out) const;
  bool occluded(const Eigen::Vector3d& from, const Eigen::Vector3d& to, const std::string& own_model) const;
  landmark_anchoring::Percept percept(const Target& t, const Sighting& s, const Eigen::Isometry3d& camera,
                                      const Eigen::Isometry3d& odom_from_world, std::mt19937& rng) const;

  StandInOptions options_;
  std::vector<Target> targets_;
  std::vector<Occluder> occluders_;
};

}  // namespace route_grounding

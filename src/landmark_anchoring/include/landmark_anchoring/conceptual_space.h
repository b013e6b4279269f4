// The conceptual space of perceptual anchoring (paper, "Symbol grounding"; Gärdenfors 2000,
// Chella et al. 2004), ROS-free.
//
// - Quality dimensions: the quantities the sensors give about a landmark: the correlation of
//   its hue histogram with the stored one, the number of SIFT points matched to the stored
//   logo, its size (m), how well its contours match the stored silhouette / openings, how
//   well its texture matches the stored facade family.
// - A knoxel is a point of the space: one value per dimension (NaN where a percept says
//   nothing about that quality).
// - The sensor model h turns the measurements of a percept (a region of the image compared
//   with one appearance model) into its knoxel.
// - The predicate grounding function g gives a symbolic predicate ("KarStadt", "CrossRoads")
//   its meaning: a region of the space, an interval per quality dimension with soft edges.
//   A knoxel's membership in g(P) (in [0, 1]) is how well the percept fits P: the percept's
//   confidence.
#pragma once

#include <array>
#include <cmath>
#include <limits>
#include <string>

#include "landmark_anchoring/appearance.h"

namespace landmark_anchoring {

enum Quality : int {
  kHueCorrelation = 0,  // correlation with the stored hue histogram, [-1, 1]
  kSiftMatches,         // SIFT points matched to the stored logo (homography inliers)
  kSize,                // m: logo side, patch extent, facade width (visible)
  kShapeMatch,          // [0, 1]: contours against the stored silhouette and openings
  kTextureMatch,        // [0, 1]: texture against the stored facade family
  kQualityCount
};
const char* qualityName(int q);  // "hue_correlation", ...

struct Knoxel {
  std::array<double, kQualityCount> q;
  Knoxel() { q.fill(std::numeric_limits<double>::quiet_NaN()); }
  double operator[](int i) const { return q[i]; }
  double& operator[](int i) { return q[i]; }
  bool has(int i) const { return std::isfinite(q[i]); }
};

// What a recogniser measured about one image region against one appearance model.
struct Measurement {
  const AppearanceModel* model = nullptr;
  double hue_correlation = std::numeric_limits<double>::quiet_NaN();
  int sift_inliers = -1;                                  // -1: not measured
  double size_m = std::numeric_limits<double>::quiet_NaN();
  bool size_truncated = false;                            // the region leaves the image: size is a lower bound
  double shape_match = std::numeric_limits<double>::quiet_NaN();
  double texture_match = std::numeric_limits<double>::quiet_NaN();
};

// The sensor model h: measurement -> knoxel.
Knoxel sensorModel(const Measurement& m);

// An interval of one quality dimension; membership 1 inside, exp(-d^2 / 2 s^2) at a distance
// d outside.
struct Interval {
  bool used = false;
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  double softness = 1.0;
  double membership(double x) const;
};

// g(P): the region of the space that predicate P denotes.
struct ConceptRegion {
  std::string predicate;
  std::array<Interval, kQualityCount> dims;
  // Product of the memberships of the dimensions the region uses and the knoxel has; a
  // dimension the region uses but the knoxel lacks counts `missing` (0.5: unknown).
  double membership(const Knoxel& k, bool size_is_lower_bound = false, double missing = 0.5) const;
};

// The predicate grounding function g, from the landmark's appearance model.
ConceptRegion groundPredicate(const AppearanceModel& model);

// Distance between two knoxels (signature matching), each dimension scaled by its typical
// spread; dimensions missing in either are left out. 0: the same point.
double knoxelDistance(const Knoxel& a, const Knoxel& b);

}  // namespace landmark_anchoring

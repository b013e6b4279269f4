#include "landmark_anchoring/conceptual_space.h"

#include <algorithm>

namespace landmark_anchoring {

const char* qualityName(int q) {
  switch (q) {
    case kHueCorrelation: return "hue_correlation";
    case kSiftMatches: return "sift_matches";
    case kSize: return "size_m";
    case kShapeMatch: return "shape_match";
    case kTextureMatch: return "texture_match";
  }
  return "?";
}

Knoxel sensorModel(const Measurement& m) {
  Knoxel k;
  k[kHueCorrelation] = m.hue_correlation;
  if (m.sift_inliers >= 0) k[kSiftMatches] = m.sift_inliers;
  k[kSize] = m.size_m;
  k[kShapeMatch] = m.shape_match;
  k[kTextureMatch] = m.texture_match;
  return k;
}

double Interval::membership(double x) const {
  if (!used) return 1.0;
  double d = 0;
  if (x < lo) d = lo - x;
  else if (x > hi) d = x - hi;
  return std::exp(-0.5 * d * d / (softness * softness));
}

double ConceptRegion::membership(const Knoxel& k, bool size_is_lower_bound, double missing) const {
  double mu = 1.0;
  for (int i = 0; i < kQualityCount; ++i) {
    if (!dims[i].used) continue;
    if (!k.has(i)) {
      mu *= missing;
      continue;
    }
    if (i == kSize && size_is_lower_bound && k[i] < dims[i].hi) continue;  // only too big says no
    mu *= dims[i].membership(k[i]);
  }
  return mu;
}

namespace {
Interval interval(double lo, double hi, double softness) {
  Interval i;
  i.used = true;
  i.lo = lo;
  i.hi = hi;
  i.softness = softness;
  return i;
}
}  // namespace

ConceptRegion groundPredicate(const AppearanceModel& m) {
  ConceptRegion g;
  g.predicate = m.name;
  const double inf = std::numeric_limits<double>::infinity();
  const double side = std::sqrt(std::max(1e-6, m.size_m[0] * m.size_m[1]));
  switch (m.feature_class) {
    case FeatureClass::kSymbol:  // the paper's three qualities of a logo
      g.dims[kHueCorrelation] = interval(0.5, 1.0, 0.15);
      g.dims[kSiftMatches] = interval(12, inf, 3.0);
      g.dims[kSize] = interval(0.7 * side, 1.4 * side, 0.08 * side);
      break;
    case FeatureClass::kColor:
      g.dims[kHueCorrelation] = interval(0.6, 1.0, 0.15);
      g.dims[kSize] = interval(0.25 * side, 1.5 * side, 0.1 * side);
      break;
    case FeatureClass::kShape:
      g.dims[kHueCorrelation] = interval(0.5, 1.0, 0.15);
      g.dims[kShapeMatch] = interval(0.6, 1.0, 0.15);
      // The visible width: at least enough of the facade to judge, an edge of evidence, not
      // of likeness (2 cm: stereo's precision at a few metres). With 5 cm, a 0.245 m box of a
      // brick-like brown with dark arrows on it was a railway station (0.51) under a dim light.
      g.dims[kSize] = interval(0.3, 1.3 * m.size_m[0], 0.02);
      break;
    case FeatureClass::kTexture:
      g.dims[kTextureMatch] = interval(0.6, 1.0, 0.15);
      g.dims[kSize] = interval(0.2, 1.5 * m.size_m[0], 0.1);
      break;
  }
  return g;
}

double knoxelDistance(const Knoxel& a, const Knoxel& b) {
  // Typical spreads of the dimensions between two sightings of the same landmark.
  static const double scale[kQualityCount] = {0.2, 15.0, 0.15, 0.2, 0.2};
  double s = 0;
  int n = 0;
  for (int i = 0; i < kQualityCount; ++i) {
    if (!a.has(i) || !b.has(i)) continue;
    double d = (a[i] - b[i]) / scale[i];
    if (i == kSiftMatches) d = (std::log1p(std::max(0.0, a[i])) - std::log1p(std::max(0.0, b[i]))) / 0.7;
    if (i == kSize) d = std::log(std::max(1e-3, a[i]) / std::max(1e-3, b[i])) / 0.5;  // relative
    s += d * d;
    ++n;
  }
  return n ? std::sqrt(s / n) : 0.0;
}

}  // namespace landmark_anchoring

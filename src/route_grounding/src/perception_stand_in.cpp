#include "route_grounding/perception_stand_in.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace route_grounding {

namespace la = landmark_anchoring;
using ode_humanoid_sim::Landmark;
using ode_humanoid_sim::WorldModel;

namespace {

// Extended surfaces (patches, building faces) are seen point by point at most this far apart.
constexpr double kSampleCell = 0.1;  // m
// The ray to a point stops this short of it, so that the surface it lies on does not hide it.
constexpr double kRayMargin = 0.01;  // m

// A uniform number in (0, 1) from the engine's raw output: the same with any standard library.
double uniform(std::mt19937& rng) { return (double(rng()) + 0.5) / 4294967296.0; }

// The position error (a fraction of the distance) at quantile u, linear between the measured
// median, 95th percentile and largest error.
double errorAt(const ClassFigures& f, double u) {
  if (u < 0.5) return f.error_median * u / 0.5;
  if (u < 0.95) return f.error_median + (f.error_p95 - f.error_median) * (u - 0.5) / 0.45;
  return f.error_p95 + (f.error_max - f.error_p95) * (u - 0.95) / 0.05;
}

using Polygon = std::vector<Eigen::Vector3d>;

// The corners of a rectangle centred at c spanned by the half-axes a and b.
Polygon rectangle(const Eigen::Vector3d& c, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return {c - a - b, c + a - b, c + a + b, c - a + b};
}

// Whether q (world) lies in the field whose half-angles have these tangents.
bool pointInField(const Eigen::Vector3d& q, const Eigen::Isometry3d& camera_from_world, double tan_h, double tan_v) {
  const Eigen::Vector3d c = camera_from_world * q;
  return c.z() > 0 && std::abs(c.x()) <= c.z() * tan_h && std::abs(c.y()) <= c.z() * tan_v;
}

// The knoxel the recogniser measures on a clear view of a landmark of `model`, of which `share`
// is in view: inside the model's concept region (docs: conceptual_space.h), so that the percept
// is named as the recogniser names it and matches its anchor's signature.
la::Measurement clearView(const la::AppearanceModel& model, double share, bool truncated) {
  la::Measurement m;
  m.model = &model;
  const double side = std::sqrt(model.size_m[0] * model.size_m[1]);
  const double part = std::sqrt(share);  // a part's extent, roughly
  m.size_truncated = truncated;
  switch (model.feature_class) {
    case la::FeatureClass::kSymbol:
      m.hue_correlation = 0.9;
      m.sift_inliers = 30;  // the lowest of any view's logo is 25 (the figures)
      m.size_m = side;
      break;
    case la::FeatureClass::kColor:
      m.hue_correlation = 0.9;
      m.size_m = side * part;
      break;
    case la::FeatureClass::kShape:
      m.hue_correlation = 0.9;
      m.shape_match = 0.85;
      m.size_m = model.size_m[0] * part;
      break;
    case la::FeatureClass::kTexture:
      m.texture_match = 0.85;
      m.size_m = model.size_m[0] * part;
      break;
  }
  return m;
}

// The world box of `model` with the largest volume (a building's body), or null.
const ode_humanoid_sim::WorldBox* bodyOf(const WorldModel& world, const std::string& model) {
  const ode_humanoid_sim::WorldBox* best = nullptr;
  for (const ode_humanoid_sim::WorldBox& b : world.staticBoxes())
    if (b.model == model && (!best || b.size.prod() > best->size.prod())) best = &b;
  return best;
}

// The scene box of a ground patch: the facade visual if it names one, else the model's largest.
const ode_humanoid_sim::SceneBox* patchOf(const WorldModel& world, const Landmark& l) {
  const ode_humanoid_sim::SceneBox* best = nullptr;
  for (const ode_humanoid_sim::SceneBox& b : world.scene().boxes) {
    if (l.has_facade && b.name == l.facade_visual) return &b;
    const bool own = b.name.compare(0, l.model.size() + 1, l.model + "/") == 0;
    if (own && (!best || b.size.x() * b.size.y() > best->size.x() * best->size.y())) best = &b;
  }
  return best;
}

// Whether a face with outward normal n (from a body centred at c) looks onto the street the
// landmark names, when it names one.
bool facesItsStreet(const Landmark& l, const Eigen::Vector3d& c, const Eigen::Vector3d& n, double pitch) {
  if (!l.has_street) return true;
  const int axis = l.street.axis == 'x' ? 0 : 1;
  return std::abs(n[axis]) > 0.9 && (l.street.index * pitch - c[axis]) * n[axis] > 0;
}

}  // namespace

PerceptionStandIn::PerceptionStandIn(const WorldModel& world, const la::ModelLibrary& models, StandInOptions options)
    : options_(options) {
  for (const ode_humanoid_sim::WorldBox& b : world.staticBoxes())
    if (b.bounds().max().z() > kGroundTop) occluders_.push_back({b.pose.inverse(), b.size / 2, b.model, b.pose.translation(), b.size.norm() / 2});
  for (const Landmark& l : world.landmarks()) {
    const la::AppearanceModel* model = models.find(l.name);
    if (!model) throw std::invalid_argument("no appearance model of landmark " + l.name + " (model " + l.model + ")");
    addLandmark(world, l, model);
  }
}

void PerceptionStandIn::addLandmark(const WorldModel& world, const Landmark& l, const la::AppearanceModel* model) {
  Target t;
  t.landmark = &l;
  t.model = model;
  if (model->feature_class == la::FeatureClass::kColor) {  // a patch on the ground
    const ode_humanoid_sim::SceneBox* box = patchOf(world, l);
    if (!box) throw std::invalid_argument("landmark " + l.name + " (model " + l.model + ") has no patch");
    t.kind = Target::Kind::kPatch;
    const Eigen::Matrix3d& R = box->pose.linear();
    t.centre = box->pose.translation() + R.col(2) * box->size.z() / 2;
    sample(&t, R.col(0) * box->size.x() / 2, R.col(1) * box->size.y() / 2);
    targets_.push_back(t);
  } else if (l.has_facade) {
    t.kind = Target::Kind::kFacade;
    t.centre = l.facade_centre;
    t.normal = l.facade_normal;
    const Eigen::Vector3d across = Eigen::Vector3d::UnitZ().cross(t.normal).normalized();
    t.corners = rectangle(t.centre, across * l.facade_size.x() / 2, Eigen::Vector3d::UnitZ() * l.facade_size.y() / 2);
    targets_.push_back(t);
  } else {  // a Building: each vertical face of its body
    const ode_humanoid_sim::WorldBox* body = bodyOf(world, l.model);
    if (!body) throw std::invalid_argument("landmark " + l.name + " (model " + l.model + ") has no body");
    const Eigen::Matrix3d& R = body->pose.linear();
    const Eigen::Vector3d c = body->pose.translation(), h = body->size / 2;
    for (int axis = 0; axis < 2; ++axis)
      for (const double sign : {1.0, -1.0}) {
        t.kind = Target::Kind::kFace;
        t.normal = sign * R.col(axis);
        if (!facesItsStreet(l, c, t.normal, world.pitch())) continue;
        t.centre = c + t.normal * h[axis];
        sample(&t, R.col(1 - axis) * h[1 - axis], R.col(2) * h.z());
        targets_.push_back(t);
      }
  }
}

bool PerceptionStandIn::occluded(const Eigen::Vector3d& from, const Eigen::Vector3d& to, const std::string& own) const {
  const double length = (to - from).norm();
  if (length <= kRayMargin) return false;
  const double t_end = 1.0 - kRayMargin / length;
  const Eigen::Vector3d ray = (to - from) / length;
  for (const Occluder& o : occluders_) {
    const double t = std::clamp((o.centre - from).dot(ray), 0.0, length);
    if ((from + t * ray - o.centre).squaredNorm() > o.radius * o.radius || o.model == own) continue;
    const Eigen::Vector3d a = o.box_from_world * from, b = o.box_from_world * to;
    const Eigen::Vector3d d = b - a;
    double lo = 0, hi = t_end;  // slab test of the segment a + t d, t in [0, t_end]
    for (int i = 0; i < 3 && lo <= hi; ++i) {
      if (std::abs(d[i]) < 1e-12) {
        if (std::abs(a[i]) > o.half[i]) hi = -1;
        continue;
      }
      double t0 = (-o.half[i] - a[i]) / d[i], t1 = (o.half[i] - a[i]) / d[i];
      if (t0 > t1) std::swap(t0, t1);
      lo = std::max(lo, t0);
      hi = std::min(hi, t1);
    }
    if (lo <= hi) return true;
  }
  return false;
}

// Points over the surface spanned by the half-axes a and b round its centre, one a cell of at
// most kSampleCell a side: what a view shows of an extended surface is those it sees.
void PerceptionStandIn::sample(Target* t, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  t->corners = rectangle(t->centre, a, b);
  const int na = std::max(1, int(std::ceil(2 * a.norm() / kSampleCell)));
  const int nb = std::max(1, int(std::ceil(2 * b.norm() / kSampleCell)));
  t->cell_a = a / na, t->cell_b = b / nb;
  for (int i = 0; i < na; ++i)
    for (int j = 0; j < nb; ++j)
      t->samples.push_back(t->centre + a * ((2 * i + 1.0) / na - 1) + b * ((2 * j + 1.0) / nb - 1));
}

bool PerceptionStandIn::sight(const Target& t, const Eigen::Isometry3d& camera, Sighting* out) const {
  const Eigen::Vector3d eye = camera.translation();
  if ((eye - t.centre).dot(t.normal) <= 0) return false;  // its back, or under it
  const double range = options_.figures[size_t(t.model->feature_class)].range;
  if ((eye - t.centre).norm() - (t.corners[0] - t.centre).norm() > range) return false;  // all of it too far
  const Eigen::Isometry3d camera_from_world = camera.inverse();
  const double tan_h = std::tan(options_.hfov / 2), tan_v = std::tan(options_.vfov / 2);
  const auto seen = [&](const Eigen::Vector3d& q) {
    return pointInField(q, camera_from_world, tan_h, tan_v) && !occluded(eye, q, t.landmark->model);
  };
  Sighting s;
  s.landmark = t.landmark;
  s.normal = t.normal;
  s.truncated = false;
  for (const Eigen::Vector3d& q : t.corners) s.truncated |= !pointInField(q, camera_from_world, tan_h, tan_v);
  if (t.kind == Target::Kind::kFacade) {
    s.point = t.centre;  // the logo's or the silhouette's centre: it must be in view
    if (!seen(s.point)) return false;
  } else {  // the centroid of the part in view and not hidden
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    int visible = 0;
    for (const Eigen::Vector3d& q : t.samples) {
      if (!seen(q)) continue;
      sum += q;
      ++visible;
      if (t.kind == Target::Kind::kPatch) {
        std::vector<Eigen::Vector2d> cell;
        for (const Eigen::Vector3d& c : rectangle(q, t.cell_a, t.cell_b)) cell.push_back(c.head<2>());
        s.footprint.push_back(cell);
      }
    }
    s.share = double(visible) / t.samples.size();
    if (s.share < (t.kind == Target::Kind::kPatch ? options_.min_patch_share : options_.min_face_share)) return false;
    s.truncated |= visible < int(t.samples.size());  // (cut by something in front of it, too)
    s.point = sum / visible;
  }
  s.distance = (s.point - eye).norm();
  if (s.distance > range) return false;
  *out = s;
  return true;
}

std::vector<Sighting> PerceptionStandIn::inView(const Eigen::Isometry3d& camera_in_world) const {
  std::vector<Sighting> out;
  Sighting s;
  for (const Target& t : targets_)
    if (sight(t, camera_in_world, &s)) out.push_back(s);
  return out;
}

la::Percept PerceptionStandIn::percept(const Target& t, const Sighting& s, const Eigen::Isometry3d& camera,
                                       const Eigen::Isometry3d& odom_from_world, std::mt19937& rng) const {
  const ClassFigures& f = options_.figures[size_t(t.model->feature_class)];
  // Stereo errs along the line of sight (depth) far more than across it.
  const Eigen::Vector3d ray = (s.point - camera.translation()).normalized();
  const double error = errorAt(f, uniform(rng)) * s.distance * (uniform(rng) < 0.5 ? -1 : 1);
  const Eigen::Vector3d offset = error * ray;
  const Eigen::Vector3d seen = s.point + offset;

  la::Percept p;
  p.name = t.landmark->name;
  p.feature_class = t.model->feature_class;
  p.definite = t.landmark->definite;
  p.truncated = s.truncated;
  p.measurement = clearView(*t.model, s.share, s.truncated);
  p.knoxel = la::sensorModel(p.measurement);
  p.hue = t.model->hue_histogram;
  p.confidence = la::groundPredicate(*t.model).membership(p.knoxel, s.truncated);
  p.localised = true;
  // Covariance: the measured 95th percentile as 2 sigma along the ray, a quarter of it across.
  const double along = std::max(0.005, f.error_p95 * s.distance / 2), across = std::max(0.003, along / 4);
  Eigen::Matrix3d basis;
  basis.col(0) = ray;
  basis.col(1) = ray.unitOrthogonal();
  basis.col(2) = ray.cross(basis.col(1));
  const Eigen::Matrix3d cov_world =
      basis * Eigen::Vector3d(along * along, across * across, across * across).asDiagonal() * basis.transpose();
  const Eigen::Isometry3d camera_from_world = camera.inverse();
  p.position_camera = camera_from_world * seen;
  p.covariance_camera = camera_from_world.linear() * cov_world * camera_from_world.linear().transpose();
  p.position = odom_from_world * seen;
  p.covariance = odom_from_world.linear() * cov_world * odom_from_world.linear().transpose();
  p.normal = odom_from_world.linear() * s.normal;
  p.stereo_points = 50;
  for (const std::vector<Eigen::Vector2d>& cell : s.footprint) {
    std::vector<Eigen::Vector2d> outline;
    for (const Eigen::Vector2d& q : cell)
      outline.push_back((odom_from_world * Eigen::Vector3d(q.x() + offset.x(), q.y() + offset.y(), 0)).head<2>());
    p.footprint.push_back(outline);
  }
  p.distance = (seen - camera.translation()).norm();
  const Eigen::Vector3d heading = odom_from_world.linear() * camera.linear().col(2);
  const Eigen::Vector3d to = p.position - odom_from_world * camera.translation();
  p.bearing = std::atan2(heading.x() * to.y() - heading.y() * to.x(), heading.x() * to.x() + heading.y() * to.y());
  return p;
}

std::vector<la::Percept> PerceptionStandIn::perceive(const Eigen::Isometry3d& camera_in_world,
                                                     const Eigen::Isometry3d& odom_from_world, std::mt19937& rng) const {
  std::vector<la::Percept> out;
  Sighting s;
  for (const Target& t : targets_) {
    if (!sight(t, camera_in_world, &s)) continue;
    const double recall = options_.figures[size_t(t.model->feature_class)].recall;
    if (uniform(rng) >= recall) continue;  // missed in this frame
    out.push_back(percept(t, s, camera_in_world, odom_from_world, rng));
  }
  return out;
}

}  // namespace route_grounding

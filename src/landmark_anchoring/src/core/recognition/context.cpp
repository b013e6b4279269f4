#include "context.h"

namespace landmark_anchoring::recognition {

std::vector<cv::Point2f> Surface::planarOutline(const StereoCamera& cam, const std::vector<cv::Point2f>& outline) const {
  std::vector<cv::Point2f> out;
  Eigen::Vector3d x;
  for (const cv::Point2f& q : outline)
    if (point(cam, q.x, q.y, &x)) out.push_back(planar(x));
  return out;
}

cv::Matx33d Surface::frontViewToImage(const StereoCamera& cam, double k, double x0, double z1) const {
  // Front view pixel (i, j) -> plane point: o + (x0 + i / k) e1 + (z1 - j / k) e2 (offset along n).
  const Eigen::Vector3d o = offset * n_away;
  Eigen::Matrix3d a;  // columns: d/di, d/dj, constant (camera frame)
  a.col(0) = e1 / k;
  a.col(1) = -e2 / k;
  a.col(2) = o + (x0 - e1.dot(o)) * e1 + (z1 - e2.dot(o)) * e2;
  Eigen::Matrix3d kmat;
  kmat << cam.fx, 0, cam.cx, 0, cam.fy, cam.cy, 0, 0, 1;
  const Eigen::Matrix3d hm = kmat * a;
  cv::Matx33d h;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) h(r, c) = hm(r, c);
  return h;
}

Surface makeSurface(const DisparityPlane& d, const StereoCamera& cam, const Eigen::Vector3d& up) {
  Surface s;
  s.disparity = d;
  if (!d.valid) return s;
  const Eigen::Vector3d raw(d.a * cam.fx, d.b * cam.fy, d.a * cam.cx + d.b * cam.cy + d.c);
  const double norm = raw.norm();
  if (norm < 1e-12) return s;
  s.n_away = raw / norm;
  s.offset = cam.fx * cam.baseline / norm;
  // e2: "up" within the plane (for a horizontal plane: the camera's forward direction).
  Eigen::Vector3d e2 = up - up.dot(s.n_away) * s.n_away;
  if (e2.norm() < 0.3) {
    const Eigen::Vector3d f(0, 0, 1);
    e2 = f - f.dot(s.n_away) * s.n_away;
  }
  s.e2 = e2.normalized();
  s.e1 = s.n_away.cross(s.e2).normalized();  // to the right, seen from the camera
  s.valid = true;
  return s;
}

bool touchesBorder(const cv::Rect& r, const cv::Size& size, int margin) {
  return r.x <= margin || r.y <= margin || r.x + r.width >= size.width - margin || r.y + r.height >= size.height - margin;
}

cv::Point2d nearestInMask(const cv::Mat& mask, const cv::Rect& roi, double cx, double cy) {
  const int x = static_cast<int>(std::lround(cx)) - roi.x, y = static_cast<int>(std::lround(cy)) - roi.y;
  if (x >= 0 && y >= 0 && x < mask.cols && y < mask.rows && mask.at<uint8_t>(y, x)) return {cx, cy};
  double best = 1e18;
  cv::Point2d out(cx, cy);
  for (int j = 0; j < mask.rows; ++j) {
    const uint8_t* m = mask.ptr<uint8_t>(j);
    for (int i = 0; i < mask.cols; ++i) {
      if (!m[i]) continue;
      const double d = (i + roi.x - cx) * (i + roi.x - cx) + (j + roi.y - cy) * (j + roi.y - cy);
      if (d < best) best = d, out = cv::Point2d(i + roi.x, j + roi.y);
    }
  }
  return out;
}

int connectedComponentsWithStats(const cv::Mat& mask, cv::Mat* labels, cv::Mat* stats, cv::Mat* centroids) {
  const int n = cv::connectedComponents(mask, *labels, 8, CV_32S);
  *stats = cv::Mat::zeros(n, cv::CC_STAT_MAX, CV_32S);
  std::vector<double> sum_x(n, 0.0), sum_y(n, 0.0);
  std::vector<int> x0(n, labels->cols), y0(n, labels->rows), x1(n, -1), y1(n, -1), area(n, 0);
  for (int y = 0; y < labels->rows; ++y) {
    const int* l = labels->ptr<int>(y);
    for (int x = 0; x < labels->cols; ++x) {
      const int c = l[x];
      if (c == 0) continue;
      ++area[c];
      sum_x[c] += x, sum_y[c] += y;
      x0[c] = std::min(x0[c], x), x1[c] = std::max(x1[c], x);
      y0[c] = std::min(y0[c], y), y1[c] = std::max(y1[c], y);
    }
  }
  *centroids = cv::Mat::zeros(n, 2, CV_64F);
  for (int c = 1; c < n; ++c) {
    int* st = stats->ptr<int>(c);
    st[cv::CC_STAT_LEFT] = x0[c], st[cv::CC_STAT_TOP] = y0[c];
    st[cv::CC_STAT_WIDTH] = x1[c] - x0[c] + 1, st[cv::CC_STAT_HEIGHT] = y1[c] - y0[c] + 1;
    st[cv::CC_STAT_AREA] = area[c];
    centroids->at<double>(c, 0) = sum_x[c] / area[c];
    centroids->at<double>(c, 1) = sum_y[c] / area[c];
  }
  return n;
}

cv::Mat inHsvRange(const cv::Mat& hsv, const cv::Vec3i& lo, const cv::Vec3i& hi) {
  cv::Mat mask;
  cv::inRange(hsv, cv::Scalar(std::max(0, lo[0]), lo[1], lo[2]), cv::Scalar(std::min(179, hi[0]), hi[1], hi[2]), mask);
  if (lo[0] < 0 || hi[0] > 179) {
    cv::Mat wrap;
    if (lo[0] < 0) cv::inRange(hsv, cv::Scalar(180 + lo[0], lo[1], lo[2]), cv::Scalar(179, hi[1], hi[2]), wrap);
    else cv::inRange(hsv, cv::Scalar(0, lo[1], lo[2]), cv::Scalar(hi[0] - 180, hi[1], hi[2]), wrap);
    mask |= wrap;
  }
  return mask;
}

std::vector<cv::Point2f> outlineOf(const std::vector<std::vector<cv::Point>>& contours, const cv::Rect& box) {
  std::vector<cv::Point2f> outline;
  if (contours.empty()) return outline;
  size_t big = 0;
  for (size_t i = 1; i < contours.size(); ++i)
    if (contours[i].size() > contours[big].size()) big = i;
  for (const cv::Point& q : contours[big]) outline.emplace_back(static_cast<float>(q.x + box.x), static_cast<float>(q.y + box.y));
  return outline;
}

Context::Context(const ModelLibrary& m, const RecognizerOptions& o) : models(m), opt(o), stereo(o.stereo) {
  for (const AppearanceModel& model : models.models()) regions.push_back(groundPredicate(model));
}

void Context::prepare(const StereoFrame& f) {
  CV_Assert(f.left.type() == CV_8UC3 && f.right.type() == CV_8UC3 && f.left.size() == f.right.size());
  frame = &f;
  scale = f.left.cols / 320.0;
  sift_searches = 0;
  cv::cvtColor(f.left, hsv, cv::COLOR_RGB2HSV);
  cv::cvtColor(f.left, gray_l, cv::COLOR_RGB2GRAY);
  cv::cvtColor(f.right, gray_r, cv::COLOR_RGB2GRAY);
  stereo.setImages(gray_l, gray_r, f.camera);
  up_cam = f.has_pose ? Eigen::Vector3d(f.left_in_odom.linear().transpose() * Eigen::Vector3d::UnitZ())
                      : Eigen::Vector3d(0, -1, 0);
}

Surface Context::localise(Percept* p, const cv::Mat& mask, const cv::Rect& roi, PlaneSearch search) const {
  const DisparityPlane plane = stereo.fitPlane(mask, roi, search);
  Surface s = makeSurface(plane, frame->camera, up_cam);
  if (!s.valid) return s;
  p->stereo_points = plane.points;
  p->stereo_residual = plane.residual;
  const StereoPoint sp = stereo.locate(plane, p->pixel.x, p->pixel.y);
  if (sp.valid && sp.position.z() > 0) {
    p->localised = true;
    p->position_camera = sp.position;
    p->covariance_camera = sp.covariance;
    p->normal = -s.n_away;
    placeInOdom(*frame, p);
    if (frame->has_pose) p->normal = frame->left_in_odom.linear() * (-s.n_away);
  }
  return s;
}

void Context::relocate(Percept* p, const Surface& s, double u, double v) const {
  p->pixel = cv::Point2d(u, v);
  p->localised = false;
  const StereoPoint sp = stereo.locate(s.disparity, u, v);
  if (!sp.valid) return;
  p->localised = true;
  p->position_camera = sp.position;
  p->covariance_camera = sp.covariance;
  placeInOdom(*frame, p);
}

bool Context::decide(Percept* p, const std::vector<Measurement>& ms) const {
  double best = -1, second = -1;
  const Measurement* bm = nullptr;
  const Measurement* sm = nullptr;
  for (const Measurement& m : ms) {
    const ConceptRegion& region = regions[static_cast<size_t>(m.model - models.models().data())];
    const double mu = region.membership(sensorModel(m), m.size_truncated);
    if (mu > best) {
      second = best, sm = bm;
      best = mu, bm = &m;
    } else if (mu > second) {
      second = mu, sm = &m;
    }
  }
  if (!bm || best < opt.candidate) return false;
  p->measurement = *bm;
  p->knoxel = sensorModel(*bm);
  p->name = bm->model->name;
  p->feature_class = bm->model->feature_class;
  p->definite = bm->model->definite;
  p->confidence = best;
  p->weak = best < opt.accept;
  if (sm) {
    p->runner_up = sm->model->name;
    p->runner_up_confidence = std::max(0.0, second);
  }
  return true;
}

}  // namespace landmark_anchoring::recognition

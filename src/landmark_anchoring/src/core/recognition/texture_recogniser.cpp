// Texture (ordinary buildings): a facade family's windows. A window is a dark, nearly
// rectangular region framed by pale, unsaturated wall; neighbouring windows of similar size on
// a vertical plane make a facade, their sizes in metres measured against the family's.
#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>
#include <opencv2/imgproc.hpp>

#include "context.h"

namespace landmark_anchoring::recognition {
namespace {

struct Window {
  cv::Rect box;
  cv::Point2d centre;
  int label;
  bool partial;  // cut by the image border
};

// The frame's saturation and brightness as windows are found from them, the same for every
// texture model: made once a frame.
struct Shading {
  cv::Mat S;       // saturation
  cv::Mat vf, mf;  // brightness and its maximum over wider than a window seen from close, CV_32F
  cv::Mat dim;     // where a window may be: unsaturated, in a lit neighbourhood
  cv::Mat pale;    // as bright as the wall around
};

// Neighbouring windows of similar size, in groups of at least min_windows.
std::vector<std::vector<int>> windowGroups(const std::vector<Window>& wins, int min_windows) {
  std::vector<int> parent(wins.size());
  std::iota(parent.begin(), parent.end(), 0);
  std::function<int(int)> root = [&](int i) { return parent[i] == i ? i : parent[i] = root(parent[i]); };
  for (size_t i = 0; i < wins.size(); ++i)
    for (size_t j = i + 1; j < wins.size(); ++j) {
      const Window &a = wins[i], &b = wins[j];
      const double sa = std::max(a.box.width, a.box.height), sb = std::max(b.box.width, b.box.height);
      if (std::max(sa, sb) > 3 * std::min(sa, sb)) continue;
      if (cv::norm(a.centre - b.centre) > 2.6 * std::max(sa, sb)) continue;
      parent[root(static_cast<int>(i))] = root(static_cast<int>(j));
    }
  std::vector<std::vector<int>> groups(wins.size());
  for (size_t i = 0; i < wins.size(); ++i) groups[root(static_cast<int>(i))].push_back(static_cast<int>(i));
  std::vector<std::vector<int>> out;
  for (std::vector<int>& g : groups)
    if (static_cast<int>(g.size()) >= min_windows) out.push_back(std::move(g));
  return out;
}

class TextureRecogniser : public Recogniser {
 public:
  explicit TextureRecogniser(const Context& c) : c_(c), opt_(c.opt), textures_(c.models.ofClass(FeatureClass::kTexture)) {}

  void recognise(std::vector<Percept>* out) override {
    if (textures_.empty()) return;
    const Shading sh = shading();
    for (const AppearanceModel* m : textures_) {
      cv::Mat wallish;
      const std::vector<Window> wins = windowsOf(sh, *m, &wallish);
      std::vector<std::vector<int>> queue = windowGroups(wins, opt_.min_windows);
      for (size_t qi = 0; qi < queue.size() && qi < 64; ++qi) {
        const std::vector<int> g = queue[qi];  // a copy: the queue may grow
        Percept p;
        if (facadePercept(*m, wins, g, wallish, &queue, &p)) out->push_back(std::move(p));
      }
    }
  }

 private:
  int windowRing() const { return std::max(2, static_cast<int>(std::lround(2 * c_.scale))); }

  Shading shading() const {
    Shading sh;
    std::vector<cv::Mat> ch;
    cv::split(c_.hsv, ch);
    sh.S = ch[1];
    const cv::Mat& V = ch[2];
    cv::Mat vmax;
    const int r = std::max(5, static_cast<int>(std::lround(40 * c_.scale)));
    cv::dilate(V, vmax, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(2 * r + 1, 2 * r + 1)));
    V.convertTo(sh.vf, CV_32F);
    vmax.convertTo(sh.mf, CV_32F);
    sh.dim = (sh.S <= 120) & (vmax >= 60);
    sh.pale = sh.vf >= 0.75 * sh.mf;
    return sh;
  }

  // The windows of the frame for model `m`; `wallish` gets the pale, unsaturated wall.
  std::vector<Window> windowsOf(const Shading& sh, const AppearanceModel& m, cv::Mat* wallish) const {
    const double thr = m.dark_ratio + 0.16;
    const cv::Mat dark = (sh.vf < thr * sh.mf) & sh.dim;
    *wallish = sh.pale & (sh.S <= m.wall_sat_max);
    cv::Mat labels, stats, centroids;
    const int n = connectedComponentsWithStats(dark, &labels, &stats, &centroids);
    std::vector<Window> wins;
    for (int c = 1; c < n; ++c) {
      const int a = stats.at<int>(c, cv::CC_STAT_AREA);
      if (a < c_.area(10) || a > c_.area(4000)) continue;
      const cv::Rect box(stats.at<int>(c, 0), stats.at<int>(c, 1), stats.at<int>(c, 2), stats.at<int>(c, 3));
      if (a < 0.6 * box.area()) continue;  // a window is (nearly) a rectangle
      const double aspect = box.height / static_cast<double>(box.width);
      if (aspect < 0.3 || aspect > 5) continue;
      if (!framedByWall(labels, c, box, *wallish)) continue;
      wins.push_back({box, {centroids.at<double>(c, 0), centroids.at<double>(c, 1)}, c, touchesBorder(box, c_.hsv.size())});
    }
    return wins;
  }

  // Whether component c (labels) is framed by a pale, unsaturated wall: most of the ring
  // around its box.
  bool framedByWall(const cv::Mat& labels, int c, const cv::Rect& box, const cv::Mat& wallish) const {
    const cv::Rect outer = grown(box, windowRing()) & c_.imageRect();
    const cv::Mat lab = labels(outer);
    const cv::Mat wl = wallish(outer);
    int ring_n = 0, ring_wall = 0;
    for (int y = 0; y < outer.height; ++y)
      for (int x = 0; x < outer.width; ++x) {
        if (lab.at<int>(y, x) == c) continue;
        const int gx = x + outer.x, gy = y + outer.y;
        if (gx >= box.x && gx < box.x + box.width && gy >= box.y && gy < box.y + box.height) continue;
        ++ring_n;
        ring_wall += wl.at<uint8_t>(y, x) ? 1 : 0;
      }
    return ring_n > 0 && ring_wall >= 0.6 * ring_n;
  }

  // A window's own disparity: matches on its glass edges.
  bool windowDisparity(const cv::Rect& b, double prior, double* d) const {
    std::vector<double> ds;
    const double margin = std::max(3.0 * c_.scale, 0.35 * prior);
    for (double f : {0.25, 0.5, 0.75})
      for (int u : {b.x, b.x + b.width - 1}) {
        double di;
        if (c_.stereo.match(u, static_cast<int>(b.y + f * b.height), &di, nullptr, prior - margin, prior + margin))
          ds.push_back(di);
      }
    if (ds.size() < 2) return false;
    std::nth_element(ds.begin(), ds.begin() + ds.size() / 2, ds.end());
    *d = ds[ds.size() / 2];
    return true;
  }

  // The windows of `g` not on the plane `s` stereo found for the group (a corner in view: they
  // belong to another face).
  std::vector<int> offPlane(const std::vector<Window>& wins, const std::vector<int>& g, const Surface& s) const {
    std::vector<int> off;
    for (int i : g) {
      double d;
      const cv::Rect b = wins[i].box;
      const double at = s.disparity.at(b.x + 0.5 * b.width, b.y + 0.5 * b.height);
      if (windowDisparity(b, at, &d) && std::abs(d - at) > std::max(0.5, 0.06 * d)) off.push_back(i);
    }
    return off;
  }

  // The share of the group's whole windows whose size on the wall fits the family's, and the
  // width (m) they span along it; false if none could be measured.
  bool windowFit(const AppearanceModel& m, const std::vector<Window>& wins, const std::vector<int>& g, const Surface& s,
                 double* fit_share, double* span) const {
    const StereoCamera& cam = c_.frame->camera;
    int fit = 0, counted = 0;
    float x0 = 1e9f, x1 = -1e9f;
    for (int i : g) {
      if (wins[i].partial) continue;  // a cut window has no size
      const cv::Rect b = wins[i].box;
      Eigen::Vector3d c00, c10, c01, c11;
      if (!s.point(cam, b.x, b.y + b.height * 0.5, &c00) || !s.point(cam, b.x + b.width, b.y + b.height * 0.5, &c10) ||
          !s.point(cam, b.x + b.width * 0.5, b.y, &c01) || !s.point(cam, b.x + b.width * 0.5, b.y + b.height, &c11))
        continue;
      const double w = (c10 - c00).norm(), h = (c11 - c01).norm();
      ++counted;
      if (w >= 0.7 * m.window_width_m[0] && w <= 1.3 * m.window_width_m[1] && h >= 0.7 * m.window_height_m[0] &&
          h <= 1.3 * m.window_height_m[1])
        ++fit;
      x0 = std::min(x0, s.planar(c00).x);
      x1 = std::max(x1, s.planar(c10).x);
      x0 = std::min(x0, s.planar(c10).x);
      x1 = std::max(x1, s.planar(c00).x);
    }
    if (counted < 1) return false;
    *fit_share = fit / static_cast<double>(counted);
    *span = x1 - x0;
    return true;
  }

  // The percept of window group `g` for model `m`, if it is a facade of the family; a group
  // spanning two faces is split into `queue` instead.
  bool facadePercept(const AppearanceModel& m, const std::vector<Window>& wins, const std::vector<int>& g,
                     const cv::Mat& wallish, std::vector<std::vector<int>>* queue, Percept* p) const {
    cv::Mat wmask;
    if (!facadeRegion(wins, g, wallish, &wmask, p)) return false;
    const Surface s = c_.localise(p, wmask, p->roi, kNearRegionDisparity);
    if (!s.valid || std::abs(s.n_away.dot(c_.up_cam)) > 0.35) return false;  // windows are in a wall
    // Windows of another face (a corner in view) do not sit on this plane: they make a group
    // of their own.
    const std::vector<int> off = offPlane(wins, g, s);
    if (!off.empty()) {
      std::vector<int> on;
      for (int i : g)
        if (std::find(off.begin(), off.end(), i) == off.end()) on.push_back(i);
      if (static_cast<int>(off.size()) >= opt_.min_windows) queue->push_back(off);
      if (static_cast<int>(on.size()) >= opt_.min_windows) queue->push_back(on);
      return false;
    }
    // Windows of two faces may be grouped: the percept stands for the face stereo found,
    // where its matched points are.
    c_.relocate(p, s, s.disparity.inlier_u, s.disparity.inlier_v);
    // Texture descriptor: the windows' sizes on the wall against the facade family's.
    Measurement me;
    me.model = &m;
    if (!windowFit(m, wins, g, s, &me.texture_match, &me.size_m)) return false;
    return c_.decide(p, {me});
  }

  // The region of window group `g`: the box of its windows and their rings (`wmask`, in the
  // box: the windows with their rings), the windows' hull as outline, the pixel nearest their
  // mean centre, the hue. False if the wall between the windows is not the family's plaster
  // (pale, unsaturated).
  bool facadeRegion(const std::vector<Window>& wins, const std::vector<int>& g, const cv::Mat& wallish, cv::Mat* wmask,
                    Percept* p) const {
    const int ring = windowRing();
    cv::Rect box = wins[g[0]].box;
    for (int i : g) box |= wins[i].box;
    box = grown(box, ring + 1) & c_.imageRect();
    *wmask = cv::Mat::zeros(box.size(), CV_8UC1);
    for (int i : g) {
      const cv::Rect b = wins[i].box;
      cv::rectangle(*wmask, cv::Rect(b.x - box.x - ring, b.y - box.y - ring, b.width + 2 * ring, b.height + 2 * ring), 255, cv::FILLED);
    }
    const cv::Mat wl = wallish(box);
    int between = 0, plaster = 0;
    for (int y = 0; y < box.height; ++y)
      for (int x = 0; x < box.width; ++x) {
        if (wmask->at<uint8_t>(y, x)) continue;
        ++between;
        plaster += wl.at<uint8_t>(y, x) ? 1 : 0;
      }
    if (between > 0 && plaster < 0.5 * between) return false;
    p->roi = box;
    p->truncated = false;
    cv::Point2d mean(0, 0);
    for (int i : g) mean += wins[i].centre;
    mean *= 1.0 / g.size();
    p->pixel = nearestInMask(*wmask, box, mean.x, mean.y);
    std::vector<cv::Point> pts;
    for (int i : g) {
      const cv::Rect b = wins[i].box;
      pts.push_back(b.tl());
      pts.push_back(b.br());
      pts.emplace_back(b.x + b.width, b.y);
      pts.emplace_back(b.x, b.y + b.height);
    }
    std::vector<cv::Point> hull;
    cv::convexHull(pts, hull);
    for (const cv::Point& q : hull) p->outline.emplace_back(static_cast<float>(q.x), static_cast<float>(q.y));
    p->hue = roiHistogram(c_.hsv, box, *wmask);
    return true;
  }

  const Context& c_;
  const RecognizerOptions& opt_;
  const std::vector<const AppearanceModel*> textures_;
};

}  // namespace

std::unique_ptr<Recogniser> textureRecogniser(const Context& c) { return std::make_unique<TextureRecogniser>(c); }

}  // namespace landmark_anchoring::recognition

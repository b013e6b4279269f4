// The public entry of recognition: prepares the frame once and runs the recogniser of each
// feature class on it (src/recognition/), timing each.
#include "landmark_anchoring/recognition.h"

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "recognition/context.h"

namespace landmark_anchoring {
namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

const RecognizerOptions& checked(const RecognizerOptions& o) {
  checkOptions(o);
  return o;
}

}  // namespace

void placeInOdom(const StereoFrame& frame, Percept* p) {
  p->distance = p->position_camera.norm();
  const Eigen::Isometry3d& t = frame.left_in_odom;
  if (frame.has_pose) {
    p->position = t * p->position_camera;
    p->covariance = t.linear() * p->covariance_camera * t.linear().transpose();
    const Eigen::Vector3d f = t.linear().col(2);
    const Eigen::Vector3d d = p->position - t.translation();
    p->bearing = std::atan2(f.x() * d.y() - f.y() * d.x(), f.x() * d.x() + f.y() * d.y());
  } else {
    p->position = p->position_camera;
    p->covariance = p->covariance_camera;
    p->bearing = std::atan2(-p->position_camera.x(), p->position_camera.z());
  }
}

struct Recognizer::Impl {
  recognition::Context context;
  std::unique_ptr<recognition::Recogniser> symbols, colors, shapes, textures;

  Impl(const ModelLibrary& m, const RecognizerOptions& o)
      : context(m, o),
        symbols(recognition::symbolRecogniser(context)),
        colors(recognition::colorRecogniser(context)),
        shapes(recognition::shapeRecogniser(context)),
        textures(recognition::textureRecogniser(context)) {}
};

void checkOptions(const RecognizerOptions& o) {
  if (!(o.accept > 0 && o.accept <= 1) || !(o.candidate >= 0 && o.candidate <= o.accept))
    throw std::invalid_argument("accept must be in (0, 1] and candidate in [0, accept]");
}

Recognizer::Recognizer(const ModelLibrary& models, RecognizerOptions options)
    : models_(models), options_(checked(options)), impl_(std::make_unique<Impl>(models_, options_)) {}

Recognizer::~Recognizer() = default;

std::vector<Percept> Recognizer::recognise(const StereoFrame& frame) {
  const auto t0 = Clock::now();
  Impl& im = *impl_;
  im.context.prepare(frame);
  timing_ = {};
  timing_.prepare_ms = msSince(t0);
  std::vector<Percept> out;
  // Class by class, in this order, each timed (RecognitionTiming).
  const auto run = [&](bool on, recognition::Recogniser& r, double* ms) {
    const auto t = Clock::now();
    if (on) r.recognise(&out);
    *ms = msSince(t);
  };
  run(options_.symbols, *im.symbols, &timing_.symbol_ms);
  run(options_.colors, *im.colors, &timing_.color_ms);
  run(options_.shapes, *im.shapes, &timing_.shape_ms);
  run(options_.textures, *im.textures, &timing_.texture_ms);
  timing_.sift_searches = im.context.sift_searches;
  timing_.total_ms = msSince(t0);
  im.context.frame = nullptr;
  return out;
}

}  // namespace landmark_anchoring

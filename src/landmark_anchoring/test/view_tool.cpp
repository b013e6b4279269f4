// anchoring_view_tool: renders the city from a viewpoint, recognises its landmarks and prints
// every percept next to what the world's ground truth says is under its pixel; writes the left
// image with the percepts drawn (debugging aid, not a test).
//   anchoring_view_tool EX EY EZ TX TY TZ [OUT.png] [WIDTH HEIGHT]   eyes at E looking at T
// (the light and camera effects from the environment as anchoring_recognition_test takes them).
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "city_views.h"
#include "landmark_anchoring/recognition.h"

using namespace landmark_anchoring;
using namespace landmark_anchoring::testing;

int main(int argc, char** argv) {
  if (argc < 7) {
    std::fprintf(stderr, "usage: %s EX EY EZ TX TY TZ [OUT.png] [WIDTH HEIGHT]\n", argv[0]);
    return 2;
  }
  const Eigen::Vector3d eye(std::atof(argv[1]), std::atof(argv[2]), std::atof(argv[3]));
  const Eigen::Vector3d target(std::atof(argv[4]), std::atof(argv[5]), std::atof(argv[6]));
  const std::string out = argc > 7 ? argv[7] : "/tmp/anchoring_view.png";
  const int w = argc > 9 ? std::atoi(argv[8]) : 320, h = argc > 9 ? std::atoi(argv[9]) : 240;
  const ModelLibrary lib = ModelLibrary::load(ANCHORING_MODELS, {{"TownHall", FeatureClass::kShape, "townhall"},
                                                                 {"KarStadt", FeatureClass::kSymbol, "karstadt"},
                                                                 {"Lidl", FeatureClass::kSymbol, "lidl"},
                                                                 {"BurgerKing", FeatureClass::kSymbol, "burgerking"},
                                                                 {"Parking", FeatureClass::kColor, "parking"},
                                                                 {"RailwayStation", FeatureClass::kShape, "railwaystation"},
                                                                 {"McDonalds", FeatureClass::kSymbol, "mcdonalds"},
                                                                 {"Saturn", FeatureClass::kSymbol, "saturn"},
                                                                 {"Building", FeatureClass::kTexture, "building"},
                                                                 {"CrossRoads", FeatureClass::kColor, "crossroads"}});
  CityCamera cam(w, h);
  std::printf("%s\n", setConditionsFromEnvironment(&cam).c_str());
  const Eigen::Isometry3d pose = lookAt(eye, target);
  const StereoFrame frame = cam.shoot(pose);
  RecognizerOptions ro;
  ro.debug = std::getenv("VIEW_DEBUG") != nullptr;
  Recognizer rec(lib, ro);
  const std::vector<Percept> ps = rec.recognise(frame);
  const Judge judge;
  cv::Mat img;
  cv::cvtColor(frame.left, img, cv::COLOR_RGB2BGR);
  cv::imwrite(out.substr(0, out.size() - 4) + "_right.png", [&] {
    cv::Mat r;
    cv::cvtColor(frame.right, r, cv::COLOR_RGB2BGR);
    return r;
  }());
  cv::Mat raw = img.clone();
  for (const Percept& p : ps) {
    const Hit hit = judge.cast(pose, frame.camera, p.pixel.x, p.pixel.y);
    const double err = p.localised && hit.valid() ? (p.position - hit.point).norm() : -1;
    std::printf("%-14s %-7s conf %.2f%s px (%.0f,%.0f) roi %dx%d hue %.2f sift %.0f size %.3f shape %.2f tex %.2f | "
                "pos %s (%.2f %.2f %.2f) d %.2f bearing %+.2f st %d/%.2f | truth %s %s d %.2f err %.3f (%.1f %%)  runner-up %s %.2f\n",
                p.name.c_str(), toString(p.feature_class), p.confidence, p.weak ? " weak" : "", p.pixel.x, p.pixel.y,
                p.roi.width, p.roi.height, p.knoxel[kHueCorrelation], p.knoxel[kSiftMatches], p.knoxel[kSize],
                p.knoxel[kShapeMatch], p.knoxel[kTextureMatch], p.localised ? "ok" : "none", p.position.x(), p.position.y(),
                p.position.z(), p.distance, p.bearing, p.stereo_points, p.stereo_residual, hit.landmark.c_str(), hit.model.c_str(), hit.range, err,
                hit.valid() ? 100 * err / hit.range : -1.0, p.runner_up.c_str(), p.runner_up_confidence);
    const cv::Scalar col = p.weak ? cv::Scalar(0, 200, 255) : cv::Scalar(0, 0, 255);
    std::vector<cv::Point> poly;
    for (const cv::Point2f& q : p.outline) poly.emplace_back(cvRound(q.x), cvRound(q.y));
    if (!poly.empty()) cv::polylines(img, std::vector<std::vector<cv::Point>>{poly}, true, col, 1);
    cv::circle(img, cv::Point(cvRound(p.pixel.x), cvRound(p.pixel.y)), 2, col, -1);
    cv::putText(img, p.name, p.roi.tl() + cv::Point(0, 10), cv::FONT_HERSHEY_PLAIN, 0.8, col, 1);
  }
  if (std::getenv("VIEW_DEBUG")) {  // raw matches against the truth, inside each percept's box
    cv::Mat gl, gr;
    cv::cvtColor(frame.left, gl, cv::COLOR_RGB2GRAY);
    cv::cvtColor(frame.right, gr, cv::COLOR_RGB2GRAY);
    StereoMatcher sm;
    sm.setImages(gl, gr, frame.camera);
    for (const Percept& p : ps) {
      std::printf("-- %s\n", p.name.c_str());
      for (int v = p.roi.y; v < p.roi.y + p.roi.height; v += 6)
        for (int u = p.roi.x; u < p.roi.x + p.roi.width; u += 3) {
          double d, sc;
          if (!sm.match(u, v, &d, &sc)) continue;
          const Hit hit = judge.cast(pose, frame.camera, u, v);
          if (!hit.valid()) continue;
          const double z = (pose.inverse() * hit.point).z();
          const double dt = frame.camera.fx * frame.camera.baseline / z;
          if (std::abs(d - dt) > 0.3) std::printf("   (%d,%d) d %.2f true %.2f score %.3f %s\n", u, v, d, dt, sc, hit.model.c_str());
        }
    }
  }
  const RecognitionTiming& t = rec.timing();
  std::printf("time %.2f ms (prepare %.2f symbol %.2f color %.2f shape %.2f texture %.2f)\n", t.total_ms, t.prepare_ms,
              t.symbol_ms, t.color_ms, t.shape_ms, t.texture_ms);
  cv::Mat both;
  cv::hconcat(raw, img, both);
  cv::imwrite(out, both);
  return 0;
}

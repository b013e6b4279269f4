// sim_snapshot: headless pictures of the world, without ROS.
//   sim_snapshot --world FILE [--urdf FILE] [--x X] [--y Y] [--yaw YAW] [--width W]
//                [--height H] [--hfov RAD] [--top-size PIXELS] [--out-dir DIR]
// Writes DIR/left.png and DIR/right.png (the stereo pair of the robot standing at x, y, yaw
// in its zero posture) and DIR/top_down.png (the whole world from above, landmarks labelled,
// the robot marked). Exit code 0, or 2 with the reason on a bad argument or input.
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>

#include "ode_humanoid_sim/renderer.h"
#include "ode_humanoid_sim/robot_model.h"
#include "ode_humanoid_sim/world_model.h"

using namespace ode_humanoid_sim;

namespace {

bool writeRgb(const std::string& path, const cv::Mat& rgb) {
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  return cv::imwrite(path, bgr);
}

// A camera high above the middle of the world, looking straight down, north up.
Eigen::Isometry3d topDownCamera(const Scene& scene, const PinholeCamera& camera, double* ground_scale) {
  Eigen::AlignedBox3d bounds;
  for (const SceneBox& b : scene.boxes) bounds.extend(b.pose.translation());
  const Eigen::Vector3d centre = bounds.isEmpty() ? Eigen::Vector3d(0, 0, 0) : Eigen::Vector3d(bounds.center());
  const double extent = bounds.isEmpty() ? 10.0 : 1.1 * bounds.sizes().head<2>().maxCoeff();
  const double height = extent * camera.fx / camera.width + 5.0;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() << 1, 0, 0, 0, -1, 0, 0, 0, -1;  // optical x east, y south, z down
  pose.translation() = Eigen::Vector3d(centre.x(), centre.y(), height);
  *ground_scale = camera.fx / height;
  return pose;
}

}  // namespace

int main(int argc, char** argv) {
  std::string world_file, out_dir = ".";
  std::string urdf_file = std::string(ODE_HUMANOID_SIM_DIR) + "/urdf/humanoid.urdf";
  double x = 0, y = 0, yaw = 0, hfov = 1.0472;
  int width = 320, height = 240, top_size = 1024;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (i + 1 >= argc) {
      std::cerr << "sim_snapshot: " << arg << " needs a value\n";
      return 2;
    }
    const std::string value = argv[++i];
    if (arg == "--world") world_file = value;
    else if (arg == "--urdf") urdf_file = value;
    else if (arg == "--out-dir") out_dir = value;
    else if (arg == "--x") x = std::atof(value.c_str());
    else if (arg == "--y") y = std::atof(value.c_str());
    else if (arg == "--yaw") yaw = std::atof(value.c_str());
    else if (arg == "--hfov") hfov = std::atof(value.c_str());
    else if (arg == "--width") width = std::atoi(value.c_str());
    else if (arg == "--height") height = std::atoi(value.c_str());
    else if (arg == "--top-size") top_size = std::atoi(value.c_str());
    else {
      std::cerr << "sim_snapshot: unknown option " << arg << "\n";
      return 2;
    }
  }
  if (world_file.empty() || width <= 0 || height <= 0 || top_size <= 0 || !(hfov > 0 && hfov < 3)) {
    std::cerr << "usage: sim_snapshot --world FILE [--urdf FILE] [--x X] [--y Y] [--yaw YAW]\n"
                 "       [--width W] [--height H] [--hfov RAD] [--top-size PIXELS] [--out-dir DIR]\n";
    return 2;
  }
  try {
    const WorldModel world = WorldModel::fromSdfFile(world_file);
    const RobotModel robot = RobotModel::fromUrdfFile(urdf_file);
    std::filesystem::create_directories(out_dir);

    // The robot standing at (x, y, yaw): its soles on the ground.
    const auto links = robot.forwardKinematics({});
    Eigen::Isometry3d root = Eigen::Isometry3d::Identity();
    root.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    root.translation() = Eigen::Vector3d(x, y, -links[robot.linkIndex("l_sole")].translation().z());
    const PinholeCamera camera = PinholeCamera::fromHorizontalFov(width, height, hfov);
    Renderer eyes(width, height);
    eyes.setScene(world.scene());
    for (const char* side : {"left", "right"}) {
      const int link = robot.linkIndex(std::string("stereo_") + side + "_optical_frame");
      if (link < 0) throw ModelError(urdf_file, std::string("no link stereo_") + side + "_optical_frame");
      cv::Mat image(height, width, CV_8UC3);
      eyes.render(root * links[link], camera, image.data);
      writeRgb(out_dir + "/" + side + ".png", image);
    }

    const PinholeCamera top = PinholeCamera::fromHorizontalFov(top_size, top_size, 0.6);
    double scale = 0;
    const Eigen::Isometry3d above = topDownCamera(world.scene(), top, &scale);
    Renderer map(top_size, top_size);
    map.setScene(world.scene());
    cv::Mat image(top_size, top_size, CV_8UC3);
    map.render(above, top, image.data);
    const auto pixel = [&](const Eigen::Vector3d& p) {
      const Eigen::Vector2d uv = top.project(above.inverse() * p);
      return cv::Point(static_cast<int>(std::lround(uv.x())), static_cast<int>(std::lround(uv.y())));
    };
    for (const Landmark& l : world.landmarks()) {
      if (!l.has_facade) continue;
      const cv::Point at = pixel(l.facade_centre);
      cv::circle(image, at, 4, cv::Scalar(255, 0, 0), cv::FILLED);
      cv::putText(image, l.name, at + cv::Point(6, -6), cv::FONT_HERSHEY_SIMPLEX, 0.5,
                  cv::Scalar(0, 0, 0), 3, cv::LINE_AA);
      cv::putText(image, l.name, at + cv::Point(6, -6), cv::FONT_HERSHEY_SIMPLEX, 0.5,
                  cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
    }
    const cv::Point robot_at = pixel(root.translation());
    const Eigen::Vector3d ahead = root * Eigen::Vector3d(0.4, 0, 0);
    cv::arrowedLine(image, robot_at, pixel(ahead), cv::Scalar(255, 0, 255), 3, cv::LINE_AA, 0, 0.4);
    writeRgb(out_dir + "/top_down.png", image);
    std::cout << "sim_snapshot: wrote " << out_dir << "/{left,right,top_down}.png ("
              << scale << " px/m from above)\n";
  } catch (const std::exception& e) {
    std::cerr << "sim_snapshot: " << e.what() << "\n";
    return 2;
  }
  return 0;
}

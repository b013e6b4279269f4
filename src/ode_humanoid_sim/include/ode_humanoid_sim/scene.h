// What the world looks like: the boxes the renderer draws, as the world file describes them.
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace ode_humanoid_sim {

// A visual box. Every face shows `texture` (a PNG file) if set, else the plain `color`.
struct SceneBox {
  std::string name;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // centre and axes, world frame
  Eigen::Vector3d size = Eigen::Vector3d::Ones();          // m, along the box axes
  Eigen::Vector3f color = Eigen::Vector3f(0.7f, 0.7f, 0.7f);  // linear RGB in [0, 1]
  std::string texture;    // path of an RGB(A) PNG; "" for none
  double texture_tile = 0.0;  // m covered by one repeat of the texture; 0: one copy per face
};

struct Scene {
  std::vector<SceneBox> boxes;
  Eigen::Vector3f ambient = Eigen::Vector3f(0.45f, 0.45f, 0.45f);
  Eigen::Vector3d sun_direction = Eigen::Vector3d(-0.4, -0.3, -1.0);  // towards the ground
  Eigen::Vector3f sun_color = Eigen::Vector3f(0.6f, 0.6f, 0.6f);
  Eigen::Vector3f sky_color = Eigen::Vector3f(0.62f, 0.75f, 0.9f);
};

}  // namespace ode_humanoid_sim

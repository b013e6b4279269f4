// The simulated world from an SDF file (libsdformat 12, ROS-free): what the renderer draws,
// what the physics collides with, and the miniature city's metadata (shared/CITY.md) that the
// world file carries in its own XML namespace: <ril:city>, <ril:landmark>, <ril:obstacle>.
//
// What a world file must look like (worlds/generate_city.py writes one):
//   - geometry is boxes only, every model static, no nested models;
//   - <world> holds <ril:city pitch="P" street_width="W"/> (m);
//   - a landmark model holds <ril:landmark name class definite .../>:
//       definite="true":  block="bx by" faces="x=i|y=j" between="I(a,b) I(c,d)" facade="visual"
//       definite="false": block="bx by" (a Building; faces="all" or a street, optional) or
//                         at="I(i,j)" (a CrossRoads patch)
//     class is Shape, Color, Symbol or Texture. The facade visual is a box whose local -y axis
//     is the outward normal of the identifying face (local x to the right of a viewer facing
//     it, z up);
//   - an obstacle model holds <ril:obstacle name street="x=i|y=j" between="I(a,b) I(c,d)"/>;
//   - a texture is <material><pbr><metal|specular><albedo_map>, a file path relative to the
//     file that names it (or absolute, or file://); <ril:texture tile="m"/> in a visual sets
//     SceneBox::texture_tile; <diffuse> is the linear RGB colour;
//   - <scene><ambient>/<background> and the first directional <light> set the Scene's light.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <stdexcept>
#include <string>
#include <vector>

#include "ril_common/input_error.h"
#include "ode_humanoid_sim/scene.h"

namespace ode_humanoid_sim {

class PhysicsWorld;

using WorldError = ril_common::InputError;  // a bad world file

// The paper's feature classes of landmarks (lexicon, Fig. 4).
enum class FeatureClass { kShape, kColor, kSymbol, kTexture };
const char* featureClassName(FeatureClass c);  // "Shape", ...

// A street of the grid: axis 'x' is the street x = index * P (it runs south-north), 'y' the
// street y = index * P (west-east).
struct StreetRef {
  char axis = 'x';
  int index = 0;
  bool operator==(const StreetRef& o) const { return axis == o.axis && index == o.index; }
};

// A static box of the world, in the world frame.
struct WorldBox {
  std::string name;   // "model/link/collision"
  std::string model;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  Eigen::AlignedBox3d bounds() const;  // axis-aligned, world frame
};

struct Landmark {
  std::string name;   // the lexicon's name: TownHall, ..., Building, CrossRoads
  std::string model;  // the SDF model carrying it
  FeatureClass feature_class = FeatureClass::kShape;
  bool definite = false;
  bool has_block = false;
  Eigen::Vector2i block = Eigen::Vector2i::Zero();  // B(bx, by)
  bool has_street = false;                           // faces a named street (definite ones)
  StreetRef street;
  std::array<Eigen::Vector2i, 2> between{{Eigen::Vector2i::Zero(), Eigen::Vector2i::Zero()}};
  bool has_at = false;
  Eigen::Vector2i at = Eigen::Vector2i::Zero();  // the intersection I(i, j) of a crossroads
  // The identifying face (definite landmarks): centre of the outward face of the facade box,
  // its outward unit normal, its size (width along the face, height), its texture.
  bool has_facade = false;
  std::string facade_visual;  // "model/link/visual", a box of WorldModel::scene()
  Eigen::Vector3d facade_centre = Eigen::Vector3d::Zero();
  Eigen::Vector3d facade_normal = Eigen::Vector3d::Zero();
  Eigen::Vector2d facade_size = Eigen::Vector2d::Zero();
  std::string facade_texture;  // absolute path, "" if untextured
};

// An obstacle the robot does not know about (CITY.md O1-O3).
struct Obstacle {
  std::string name;   // O1, O2, O3
  std::string model;
  StreetRef street;
  std::array<Eigen::Vector2i, 2> between{{Eigen::Vector2i::Zero(), Eigen::Vector2i::Zero()}};
  std::vector<WorldBox> boxes;  // its collision boxes
  Eigen::AlignedBox3d bounds;   // of all of them
};

class WorldModel {
 public:
  // Throw WorldError naming the file, the element and what is wrong: malformed XML or
  // anything libsdformat rejects (with its line when it gives one), a geometry other than
  // <box>, a model that is not static or nests models, a <ril:landmark> or <ril:obstacle>
  // missing an attribute or with a bad value (unknown class, ...), a facade that is not a
  // visual of its model, a texture file that does not exist, no <ril:city> element.
  static WorldModel fromSdfFile(const std::string& path);
  // `source` names the text in errors; relative textures resolve against base_dir.
  static WorldModel fromSdfString(const std::string& xml, const std::string& source,
                                  const std::string& base_dir = ".");

  const std::string& name() const { return name_; }
  const std::string& source() const { return source_; }
  double pitch() const { return pitch_; }               // m between intersections
  double streetWidth() const { return street_width_; }  // m
  Eigen::Vector3d intersection(int i, int j) const { return {i * pitch_, j * pitch_, 0.0}; }

  const Scene& scene() const { return scene_; }                  // every visual box
  const std::vector<WorldBox>& staticBoxes() const { return static_boxes_; }  // every collision
  const std::vector<Landmark>& landmarks() const { return landmarks_; }
  const std::vector<Obstacle>& obstacles() const { return obstacles_; }
  const Landmark* landmark(const std::string& name) const;  // the first of that name, or null
  const Obstacle* obstacle(const std::string& name) const;

  // Adds every static collision box to the physics.
  void addTo(PhysicsWorld& physics) const;

 private:
  static WorldModel load(const std::string& xml_or_path, bool is_file, const std::string& source,
                         const std::string& base_dir);
  struct Loader;  // reads one world file into a WorldModel (world_model.cpp)

  std::string name_, source_;
  double pitch_ = 0.0, street_width_ = 0.0;
  Scene scene_;
  std::vector<WorldBox> static_boxes_;
  std::vector<Landmark> landmarks_;
  std::vector<Obstacle> obstacles_;
};

}  // namespace ode_humanoid_sim

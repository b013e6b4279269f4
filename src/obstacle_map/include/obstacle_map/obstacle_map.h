// The obstacle model (ROS-free): an octomap::OcTree in odom that stereo points are inserted
// into from the sensor origin (ray casting clears the space in front of every point), ground
// points told apart from obstacles by their height, the tree projected into a 2-D
// OccupancyGrid of the obstacles between two heights, and the tree written as a .bt file or
// as the bytes of an octomap_msgs/Octomap binary message.
//
// Ground: the city's streets, kerb lines and pavements are flat (worlds/generate_city.py: at
// most 4 mm below z = 0, no kerb step), so a point at or below `ground_height` is ground. As
// octomap_server does with its ground points, the ray to a ground point and its end voxel are
// free: the ground observed is what tells a free grid cell from an unknown one. Every other
// point marks its end voxel occupied.
#pragma once

#include <octomap/OcTree.h>
#include <octomap/Pointcloud.h>

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "ril_common/grid_map.h"
#include "obstacle_map/voxel_key_set.h"

namespace obstacle_map {

// Projection of the tree into the ground plane.
struct ProjectionOptions {
  double min_height = 0.05;  // m in odom: an occupied voxel reaching above this ...
  double max_height = 0.7;   // m: ... and starting below this makes its cells occupied (robot 0.57 m tall)
};

struct ObstacleMapOptions {
  double resolution = 0.02;    // m, voxel edge
  double max_range = 3.0;      // m from the sensor; farther points only clear their ray up to it (<= 0: unlimited)
  double ground_height = 0.05;  // m in odom: points at or below are ground
  // One ray per voxel holding points instead of one per point (octomap's discretize; the
  // same voxels end up occupied, free space may differ at the rays' edges).
  bool discretize = true;
  // octomap's sensor model (its defaults): probability of a hit / a miss, clamping bounds.
  double prob_hit = 0.7, prob_miss = 0.4;
  double clamping_min = 0.1192, clamping_max = 0.971;
  // A voxel is occupied above this probability (octomap's default 0.5: one hit). 0.8 takes
  // two hits more than misses: the single false matches of stereo do not make obstacles.
  double occupancy_threshold = 0.5;
  ProjectionOptions projection;
};

// Throws std::invalid_argument naming the option at fault.
void validate(const ObstacleMapOptions& options);

struct InsertStats {
  std::size_t ground_points = 0, obstacle_points = 0;
  std::size_t free_voxels = 0, occupied_voxels = 0;  // updated by this insertion
};

class ObstacleMap {
 public:
  explicit ObstacleMap(const ObstacleMapOptions& options = {});

  // Inserts points (odom) seen from `sensor_origin` (odom): ground points free, others
  // occupied, the rays to both free; occupied wins where a voxel is both (octomap's rule).
  InsertStats insert(const octomap::Pointcloud& points, const octomap::point3d& sensor_origin);

  // The cells (resolution: the tree's, aligned with its voxels, covering every known voxel)
  // holding an occupied voxel of the projection band kOccupied; else kFree where a free voxel
  // lies in the cell's column at or below its max_height; else kUnknown. An empty tree: a
  // 0 x 0 grid. Kept up to date voxel by voxel (the cost of a frame's insertion, not of the
  // map's size).
  ril_common::OccupancyGrid project() const;

  // A .bt file (OcTree::writeBinaryConst: maximum-likelihood, as octovis and octomap-tools
  // read it; the tree in memory keeps its probabilities). False with `error` set on failure.
  bool save(const std::string& path, std::string* error = nullptr) const;
  // Replaces the tree by a .bt file (a prior map); its resolution replaces the option's.
  // Throws ril_common::InputError naming the file.
  void load(const std::string& path);

  // The payload of an octomap_msgs/Octomap binary message: OcTree::writeBinaryData, the bytes
  // octomap_msgs::binaryMapToMsg puts in `data` (id "OcTree", binary true).
  std::vector<int8_t> binaryData() const;
  // The tree of such a payload; null if the bytes are not one.
  static std::unique_ptr<octomap::OcTree> fromBinaryData(const std::vector<int8_t>& data, double resolution);

  const octomap::OcTree& tree() const { return *tree_; }
  const ObstacleMapOptions& options() const { return options_; }
  void clear();

 private:
  enum class Voxel { kUnknown, kFree, kOccupied };
  // Per column of voxels (keys x, y): how many are occupied within the projection band, and
  // how many free at or below its top.
  struct Column {
    int occupied = 0, free = 0;
  };
  // The columns and their projected cells, dense over keys [x0, x0 + width) x [y0, y0 +
  // height), grown by a margin when a key falls outside: the projection is kept as voxels
  // change (a pass over a hash map of every column at each frame was the node's largest cost).
  struct Columns {
    int x0 = 0, y0 = 0, width = 0, height = 0;
    std::vector<Column> counts;
    std::vector<int8_t> cells;  // ril_common::OccupancyGrid values, row-major from the lowest y
    void clear() { *this = Columns(); }
    size_t index(const octomap::OcTreeKey& key);  // of the key's column, growing to hold it
  };

  void applySensorModel();
  Voxel stateOf(const octomap::OcTreeNode* node) const;
  void update(const octomap::OcTreeKey& key, bool hit);
  // The ray from `origin` to `end` (up to max_range) into the free set, its end into the
  // free (ground) or the occupied set if within range.
  void castRay(const octomap::point3d& origin, const octomap::point3d& end, bool ground);
  // Voxel `key` went from `from` to `to`: its column's counts and the keys' bounds follow.
  void account(const octomap::OcTreeKey& key, Voxel from, Voxel to);
  void countTree();  // the columns of every voxel of the tree, counted anew

  ObstacleMapOptions options_;
  std::unique_ptr<octomap::OcTree> tree_;
  // One insertion's voxels (members: their memory kept from frame to frame).
  VoxelKeySet free_, occupied_, ground_ends_, obstacle_ends_;
  octomap::KeyRay ray_;
  Columns columns_;
  octomap::OcTreeKey key_min_, key_max_;           // of every voxel in the tree (x, y)
  bool has_keys_ = false;
};

}  // namespace obstacle_map

#include "footstep_planner/obstacle_map.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "ode_humanoid_sim/input_error.h"

namespace footstep_planner {

void validate(const ObstacleMapOptions& o) {
  if (!(o.resolution > 0)) throw std::invalid_argument("resolution must be > 0");
  if (!(o.prob_hit > 0.5 && o.prob_hit < 1) || !(o.prob_miss > 0 && o.prob_miss < 0.5))
    throw std::invalid_argument("prob_hit must be in (0.5, 1) and prob_miss in (0, 0.5)");
  if (!(o.clamping_min > 0 && o.clamping_min < 0.5 && o.clamping_max > 0.5 && o.clamping_max < 1))
    throw std::invalid_argument("clamping_min must be in (0, 0.5) and clamping_max in (0.5, 1)");
  if (!(o.occupancy_threshold > 0 && o.occupancy_threshold < 1))
    throw std::invalid_argument("occupancy_threshold must be in (0, 1)");
  if (!std::isfinite(o.ground_height) || !std::isfinite(o.max_range))
    throw std::invalid_argument("ground_height and max_range must be finite");
}

ObstacleMap::ObstacleMap(const ObstacleMapOptions& options)
    : options_(options), tree_(std::make_unique<octomap::OcTree>(options.resolution)) {
  validate(options_);
  applySensorModel();
}

void ObstacleMap::applySensorModel() {
  tree_->setProbHit(options_.prob_hit);
  tree_->setProbMiss(options_.prob_miss);
  tree_->setClampingThresMin(options_.clamping_min);
  tree_->setClampingThresMax(options_.clamping_max);
  tree_->setOccupancyThres(options_.occupancy_threshold);
}

InsertStats ObstacleMap::insert(const octomap::Pointcloud& points, const octomap::point3d& origin) {
  InsertStats stats;
  octomap::Pointcloud ground, obstacles;
  for (const octomap::point3d& p : points) {
    if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z())) continue;
    (p.z() <= options_.ground_height ? ground : obstacles).push_back(p);
  }
  stats.ground_points = ground.size();
  stats.obstacle_points = obstacles.size();
  // octomap's own ray casting for both sets (insertPointCloud's computeUpdate), then the
  // ground's end voxels moved to the free set before occupied ones are taken out of it.
  const double range = options_.max_range > 0 ? options_.max_range : -1.0;
  octomap::KeySet free_cells, occupied_cells, ground_free, ground_ends;
  if (options_.discretize) {
    tree_->computeDiscreteUpdate(obstacles, origin, free_cells, occupied_cells, range);
    tree_->computeDiscreteUpdate(ground, origin, ground_free, ground_ends, range);
  } else {
    tree_->computeUpdate(obstacles, origin, free_cells, occupied_cells, range);
    tree_->computeUpdate(ground, origin, ground_free, ground_ends, range);
  }
  free_cells.insert(ground_free.begin(), ground_free.end());
  free_cells.insert(ground_ends.begin(), ground_ends.end());
  for (const octomap::OcTreeKey& k : occupied_cells) free_cells.erase(k);
  for (const octomap::OcTreeKey& k : free_cells) tree_->updateNode(k, false);
  for (const octomap::OcTreeKey& k : occupied_cells) tree_->updateNode(k, true);
  stats.free_voxels = free_cells.size();
  stats.occupied_voxels = occupied_cells.size();
  return stats;
}

OccupancyGrid ObstacleMap::project(const ProjectionOptions& o) const {
  if (tree_->size() == 0) return OccupancyGrid();
  double x0, y0, z0, x1, y1, z1;
  tree_->getMetricMin(x0, y0, z0);
  tree_->getMetricMax(x1, y1, z1);
  const double r = tree_->getResolution();
  // Voxel faces lie on multiples of r (octomap keys); rounding removes float noise.
  const double ox = std::round(x0 / r) * r, oy = std::round(y0 / r) * r;
  OccupancyGrid grid(static_cast<int>(std::lround((x1 - ox) / r)), static_cast<int>(std::lround((y1 - oy) / r)), r, ox, oy,
                     OccupancyGrid::kUnknown);
  // Two passes: free first, occupied over it.
  for (int pass = 0; pass < 2; ++pass) {
    for (auto it = tree_->begin_leafs(), end = tree_->end_leafs(); it != end; ++it) {
      const bool occupied = tree_->isNodeOccupied(*it);
      if (occupied != (pass == 1)) continue;
      const double half = it.getSize() / 2;
      const double bottom = it.getZ() - half, top = it.getZ() + half;
      if (occupied ? (top <= o.min_height || bottom >= o.max_height) : bottom > o.max_height) continue;
      const int ix0 = static_cast<int>(std::lround((it.getX() - half - ox) / r));
      const int iy0 = static_cast<int>(std::lround((it.getY() - half - oy) / r));
      const int n = static_cast<int>(std::lround(it.getSize() / r));
      for (int iy = std::max(0, iy0); iy < std::min(grid.height, iy0 + n); ++iy)
        for (int ix = std::max(0, ix0); ix < std::min(grid.width, ix0 + n); ++ix)
          grid.at(ix, iy) = occupied ? OccupancyGrid::kOccupied : OccupancyGrid::kFree;
    }
  }
  return grid;
}

bool ObstacleMap::save(const std::string& path, std::string* error) const {
  if (tree_->writeBinaryConst(path)) return true;
  if (error) *error = "cannot write '" + path + "'";
  return false;
}

void ObstacleMap::load(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ode_humanoid_sim::InputError(path, "cannot open the file");
  auto tree = std::make_unique<octomap::OcTree>(options_.resolution);
  // readBinary reads the header's resolution into the tree (and reports a bad header on stderr).
  if (!tree->readBinary(in))
    throw ode_humanoid_sim::InputError(path, "not a binary OcTree (.bt) file");
  tree_ = std::move(tree);
  options_.resolution = tree_->getResolution();
  applySensorModel();
}

std::vector<int8_t> ObstacleMap::binaryData() const {
  std::stringstream s;
  tree_->writeBinaryData(s);
  const std::string bytes = s.str();
  return std::vector<int8_t>(bytes.begin(), bytes.end());
}

std::unique_ptr<octomap::OcTree> ObstacleMap::fromBinaryData(const std::vector<int8_t>& data, double resolution) {
  if (!(resolution > 0)) return nullptr;
  auto tree = std::make_unique<octomap::OcTree>(resolution);
  std::stringstream s(std::string(data.begin(), data.end()));
  tree->readBinaryData(s);
  if (s.fail()) return nullptr;
  return tree;
}

}  // namespace footstep_planner

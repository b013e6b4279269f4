#include "obstacle_map/obstacle_map.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "ril_common/input_error.h"

namespace obstacle_map {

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
  if (!(o.projection.max_height > o.projection.min_height))
    throw std::invalid_argument("projection max_height (max_obstacle_height) must be above min_height (min_obstacle_height)");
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
  for (VoxelKeySet* set : {&free_, &occupied_, &ground_ends_, &obstacle_ends_}) set->clear();
  // What octomap's computeUpdate (computeDiscreteUpdate with `discretize`: one ray per end
  // voxel, to its centre) gives for the obstacles and for the ground, with the keys in flat
  // sets: the rays free, an obstacle's end voxel occupied, a ground point's free.
  for (const octomap::point3d& p : points) {
    if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z())) continue;
    const bool ground = p.z() <= options_.ground_height;
    ++(ground ? stats.ground_points : stats.obstacle_points);
    if (!options_.discretize) {
      castRay(origin, p, ground);
      continue;
    }
    // One ray per end voxel of each kind (octomap's two calls): a voxel holding both casts twice.
    octomap::OcTreeKey key;
    if (tree_->coordToKeyChecked(p, key) && (ground ? ground_ends_ : obstacle_ends_).insert(key))
      castRay(origin, tree_->keyToCoord(key), ground);
  }
  // Occupied wins where a voxel is both (octomap's rule).
  for (const octomap::OcTreeKey& k : free_.keys())
    if (!occupied_.contains(k)) {
      update(k, false);
      ++stats.free_voxels;
    }
  for (const octomap::OcTreeKey& k : occupied_.keys()) update(k, true);
  stats.occupied_voxels = occupied_.size();
  return stats;
}

void ObstacleMap::castRay(const octomap::point3d& origin, const octomap::point3d& end, bool ground) {
  const double range = options_.max_range;
  const bool beyond = range > 0 && (end - origin).norm() > range;
  // Beyond the range only the ray up to it is free (octomap's maxrange).
  const octomap::point3d to = beyond ? origin + (end - origin).normalized() * static_cast<float>(range) : end;
  if (tree_->computeRayKeys(origin, to, ray_))
    for (const octomap::OcTreeKey& k : ray_) free_.insert(k);
  octomap::OcTreeKey key;
  if (!beyond && tree_->coordToKeyChecked(end, key)) (ground ? free_ : occupied_).insert(key);
}

ObstacleMap::Voxel ObstacleMap::stateOf(const octomap::OcTreeNode* node) const {
  if (!node) return Voxel::kUnknown;
  return tree_->isNodeOccupied(node) ? Voxel::kOccupied : Voxel::kFree;
}

void ObstacleMap::update(const octomap::OcTreeKey& key, bool hit) {
  const Voxel before = stateOf(tree_->search(key));
  // updateNode returns the updated leaf or, when that pruned it away, its pruned parent: the
  // state is the voxel's either way.
  const Voxel after = stateOf(tree_->updateNode(key, hit));
  if (after != before) account(key, before, after);
}

void ObstacleMap::account(const octomap::OcTreeKey& key, Voxel from, Voxel to) {
  const double r = tree_->getResolution();
  const double bottom = tree_->keyToCoord(key[2]) - r / 2, top = bottom + r;
  const ProjectionOptions& band = options_.projection;
  const bool in_band = top > band.min_height && bottom < band.max_height;
  const bool below_top = bottom <= band.max_height;
  const size_t i = columns_.index(key);
  Column& c = columns_.counts[i];
  c.occupied += (to == Voxel::kOccupied && in_band) - (from == Voxel::kOccupied && in_band);
  c.free += (to == Voxel::kFree && below_top) - (from == Voxel::kFree && below_top);
  using Grid = ril_common::OccupancyGrid;
  columns_.cells[i] = c.occupied > 0 ? Grid::kOccupied : c.free > 0 ? Grid::kFree : Grid::kUnknown;
  if (from != Voxel::kUnknown) return;
  if (!has_keys_) key_min_ = key_max_ = key;
  for (int a = 0; a < 2; ++a) {
    key_min_[a] = std::min(key_min_[a], key[a]);
    key_max_[a] = std::max(key_max_[a], key[a]);
  }
  has_keys_ = true;
}

size_t ObstacleMap::Columns::index(const octomap::OcTreeKey& key) {
  const int x = key[0], y = key[1];
  if (width == 0 || x < x0 || y < y0 || x >= x0 + width || y >= y0 + height) {
    constexpr int kMargin = 64;  // cells added beyond the key on the side it fell out
    const int nx0 = std::max(0, width ? std::min(x0, x - kMargin) : x - kMargin);
    const int ny0 = std::max(0, height ? std::min(y0, y - kMargin) : y - kMargin);
    const int nx1 = std::min(1 << 16, width ? std::max(x0 + width, x + kMargin + 1) : x + kMargin + 1);
    const int ny1 = std::min(1 << 16, height ? std::max(y0 + height, y + kMargin + 1) : y + kMargin + 1);
    Columns grown;
    grown.x0 = nx0, grown.y0 = ny0, grown.width = nx1 - nx0, grown.height = ny1 - ny0;
    grown.counts.resize(size_t(grown.width) * grown.height);
    grown.cells.assign(grown.counts.size(), ril_common::OccupancyGrid::kUnknown);
    for (int row = 0; row < height; ++row) {
      const size_t from = size_t(row) * width, to = size_t(row + y0 - ny0) * grown.width + (x0 - nx0);
      std::copy_n(counts.begin() + from, width, grown.counts.begin() + to);
      std::copy_n(cells.begin() + from, width, grown.cells.begin() + to);
    }
    *this = std::move(grown);
  }
  return size_t(y - y0) * width + (x - x0);
}

void ObstacleMap::countTree() {
  columns_.clear();
  has_keys_ = false;
  const double r = tree_->getResolution();
  for (auto it = tree_->begin_leafs(), end = tree_->end_leafs(); it != end; ++it) {
    // A pruned leaf stands for every voxel inside it.
    const int n = static_cast<int>(std::lround(it.getSize() / r));
    const double x0 = it.getX() - it.getSize() / 2 + r / 2, y0 = it.getY() - it.getSize() / 2 + r / 2,
                 z0 = it.getZ() - it.getSize() / 2 + r / 2;
    const Voxel state = stateOf(&*it);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        for (int k = 0; k < n; ++k)
          account(tree_->coordToKey(x0 + i * r, y0 + j * r, z0 + k * r), Voxel::kUnknown, state);
  }
}

void ObstacleMap::clear() {
  tree_->clear();
  countTree();
}

ril_common::OccupancyGrid ObstacleMap::project() const {
  if (!has_keys_) return ril_common::OccupancyGrid();
  const double r = tree_->getResolution();
  // Voxel faces lie on multiples of r (octomap keys).
  const double ox = tree_->keyToCoord(key_min_[0]) - r / 2, oy = tree_->keyToCoord(key_min_[1]) - r / 2;
  ril_common::OccupancyGrid grid(key_max_[0] - key_min_[0] + 1, key_max_[1] - key_min_[1] + 1, r, std::round(ox / r) * r,
                     std::round(oy / r) * r, ril_common::OccupancyGrid::kUnknown);
  // The kept cells over the keys' bounds, row by row.
  for (int iy = 0; iy < grid.height; ++iy)
    std::copy_n(columns_.cells.begin() + (size_t(key_min_[1] + iy - columns_.y0) * columns_.width + (key_min_[0] - columns_.x0)),
                grid.width, grid.cells.begin() + size_t(iy) * grid.width);
  return grid;
}

bool ObstacleMap::save(const std::string& path, std::string* error) const {
  if (tree_->writeBinaryConst(path)) return true;
  if (error) *error = "cannot write '" + path + "'";
  return false;
}

void ObstacleMap::load(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ril_common::InputError(path, "cannot open the file");
  auto tree = std::make_unique<octomap::OcTree>(options_.resolution);
  // readBinary reads the header's resolution into the tree (and reports a bad header on stderr).
  if (!tree->readBinary(in))
    throw ril_common::InputError(path, "not a binary OcTree (.bt) file");
  tree_ = std::move(tree);
  options_.resolution = tree_->getResolution();
  applySensorModel();
  countTree();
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

}  // namespace obstacle_map

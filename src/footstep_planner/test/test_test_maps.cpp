// The planner's procedural test maps (test_maps.h): size, determinism and the features each
// benchmark query relies on.
#include "footstep_planner/test_maps.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include <array>
#include <cmath>
#include <map>
#include <string>

namespace footstep_planner {
namespace {

using ril_common::OccupancyGrid;

bool obstacleAt(const OccupancyGrid& g, double x, double y) {
  int ix, iy;
  return !g.cellOf(x, y, &ix, &iy) || OccupancyGrid::isObstacle(g.at(ix, iy));
}

// Whether free space connects two points (4-connected flood fill of the free cells).
bool connected(const OccupancyGrid& g, double x0, double y0, double x1, double y1) {
  cv::Mat free_space(g.height, g.width, CV_8UC1);
  for (int iy = 0; iy < g.height; ++iy)
    for (int ix = 0; ix < g.width; ++ix) free_space.at<uint8_t>(iy, ix) = OccupancyGrid::isObstacle(g.at(ix, iy)) ? 0 : 1;
  int ix0, iy0, ix1, iy1;
  EXPECT_TRUE(g.cellOf(x0, y0, &ix0, &iy0) && g.cellOf(x1, y1, &ix1, &iy1));
  cv::floodFill(free_space, cv::Point(ix0, iy0), cv::Scalar(2), nullptr, cv::Scalar(0), cv::Scalar(0), 4);
  return free_space.at<uint8_t>(iy1, ix1) == 2;
}

TEST(TestMaps, HaveTheirSizesAndResolutionsAndAreDeterministic) {
  const std::map<std::string, std::array<double, 3>> sizes = {  // width, height (m), resolution
      {"s_walls", {10, 6, 0.05}}, {"large_rooms", {20, 20, 0.05}}, {"fine_rooms", {10, 10, 0.02}}};
  for (const std::string& name : test_maps::names()) {
    const OccupancyGrid g = test_maps::make(name);
    const auto it = sizes.find(name);
    const std::array<double, 3> want = it == sizes.end() ? std::array<double, 3>{4, 4, 0.01} : it->second;
    EXPECT_EQ(g.width, std::lround(want[0] / want[2])) << name;
    EXPECT_EQ(g.height, std::lround(want[1] / want[2])) << name;
    EXPECT_DOUBLE_EQ(g.resolution, want[2]) << name;
    EXPECT_DOUBLE_EQ(test_maps::nativeResolution(name), want[2]) << name;
    EXPECT_EQ(g.cells, test_maps::make(name).cells) << name;
  }
  EXPECT_EQ(test_maps::make("corridor", 0.02).width, 200);
  EXPECT_NE(test_maps::clutter(0.01, 2).cells, test_maps::clutter(0.01, 1).cells);
  EXPECT_THROW(test_maps::make("maze"), std::invalid_argument);
}

TEST(TestMaps, CorridorIsEightyCentimetresWideAndConnectsItsEnds) {
  const OccupancyGrid g = test_maps::corridor();
  const ril_common::DistanceMap map(g);
  for (const auto& [x, y] : {std::pair{0.5, 1.5}, {2.0, 3.5}, {3.5, 2.0}}) {
    EXPECT_NEAR(map.distance(x, y), 0.4, 0.011) << x << ", " << y;
  }
  EXPECT_TRUE(obstacleAt(g, 2.0, 1.5));
  EXPECT_TRUE(connected(g, 0.5, 0.5, 3.5, 0.5));
}

TEST(TestMaps, NarrowGapIsTheOnlyWayThroughTheWall) {
  OccupancyGrid g = test_maps::narrowGap();
  EXPECT_NEAR(ril_common::DistanceMap(g).distance(3.0, 2.0), 0.25, 0.011);
  EXPECT_TRUE(obstacleAt(g, 1.0, 2.0));
  EXPECT_TRUE(connected(g, 1.0, 1.0, 1.0, 3.0));
  for (int ix = 0; ix < g.width; ++ix) g.at(ix, 200) = OccupancyGrid::kOccupied;  // close the gap
  EXPECT_FALSE(connected(g, 1.0, 1.0, 1.0, 3.0));
}

TEST(TestMaps, ClutterLeavesItsSpotsClearAndHoldsItsBoxes) {
  const OccupancyGrid g = test_maps::clutter();
  const OccupancyGrid walls = test_maps::clutter(0.01, 1, 0);
  long box_cells = 0;
  double nearest = 1e9;  // from a keep-clear spot to a box cell's centre
  for (int iy = 0; iy < g.height; ++iy) {
    for (int ix = 0; ix < g.width; ++ix) {
      if (!OccupancyGrid::isObstacle(g.at(ix, iy)) || OccupancyGrid::isObstacle(walls.at(ix, iy))) continue;
      ++box_cells;
      for (const auto& [x, y] : test_maps::clutterKeepClear())
        nearest = std::min(nearest, std::hypot(g.cellCentreX(ix) - x, g.cellCentreY(iy) - y));
    }
  }
  EXPECT_GE(nearest, 0.45);
  // 30 boxes of 0.1-0.4 m sides (mean area 0.0625 m^2 = 625 cells), a few overlapping.
  EXPECT_GT(box_cells, 0.5 * 30 * 625);
  EXPECT_LT(box_cells, 30 * 1600);
}

TEST(TestMaps, CityBlocksMatchCityMd) {
  const OccupancyGrid g = test_maps::cityBlocks();
  EXPECT_DOUBLE_EQ(g.origin_x, 2.5);
  EXPECT_DOUBLE_EQ(g.origin_y, 0.5);
  // Obstacles O1 (barrier, northern half of y = 2 m street), O2 (cones), O3 (box); buildings.
  for (const auto& [x, y] : {std::pair{3.0, 2.2}, {2.75, 2.35}, {6.2, 2.6}, {6.2, 3.0}, {6.2, 3.4},
                             {5.0, 4.0}, {3.0, 1.0}, {5.0, 1.0}, {3.0, 3.0}, {2.6, 2.6}})
    EXPECT_TRUE(obstacleAt(g, x, y)) << x << ", " << y;
  // Intersections, the street south of O1, around O3, beside the cones, the open Parking lot.
  for (const auto& [x, y] : {std::pair{4.0, 2.0}, {6.0, 2.0}, {4.0, 4.0}, {6.0, 4.0}, {3.0, 1.8},
                             {5.0, 4.3}, {5.0, 3.7}, {5.9, 3.0}, {5.0, 3.0}, {3.5, 2.5}})
    EXPECT_FALSE(obstacleAt(g, x, y)) << x << ", " << y;
  EXPECT_TRUE(connected(g, 4.4, 2.0, 2.6, 2.0));
}

TEST(TestMaps, IssueNineteenMapsHaveTheirWallsAndWays) {
  const OccupancyGrid room = test_maps::roomWalls();
  for (const auto& [x, y] : {std::pair{1.35, 3.0}, {2.45, 1.0}, {3.5, 3.05}}) EXPECT_TRUE(obstacleAt(room, x, y)) << x << ", " << y;
  for (const auto& [x, y] : {std::pair{1.35, 2.0}, {2.45, 2.0}, {2.7, 3.05}}) EXPECT_FALSE(obstacleAt(room, x, y)) << x << ", " << y;
  EXPECT_TRUE(connected(room, 0.3, 1.5, 3.6, 2.0));
  const OccupancyGrid empty = test_maps::empty();
  EXPECT_DOUBLE_EQ(empty.origin_x, -2.0);
  for (const int8_t v : empty.cells) EXPECT_FALSE(OccupancyGrid::isObstacle(v));
  // The S: the first wall open only at its northern end, the second only at its southern end.
  const OccupancyGrid s = test_maps::sWalls();
  EXPECT_TRUE(obstacleAt(s, 3.3, 1.0) && obstacleAt(s, 3.3, 4.4) && obstacleAt(s, 6.7, 1.6) && obstacleAt(s, 6.7, 5.0));
  EXPECT_FALSE(obstacleAt(s, 3.3, 5.2) || obstacleAt(s, 6.7, 0.8));
  EXPECT_TRUE(connected(s, 0.5, 0.5, 9.5, 5.5));
  for (double y = 0.05; y < 6.0; y += 0.05) EXPECT_TRUE(obstacleAt(s, 3.3, y) || y > 4.5) << y;
  // The rooms: every wall has its gap, the corners are free and connected, the seed matters.
  for (const std::string& name : {"large_rooms", "fine_rooms"}) {
    const OccupancyGrid g = test_maps::make(name);
    const double w = g.width * g.resolution;
    EXPECT_FALSE(obstacleAt(g, 1.0, 1.0)) << name;
    EXPECT_FALSE(obstacleAt(g, w - 1.0, w - 1.0)) << name;
    EXPECT_TRUE(connected(g, 1.0, 1.0, w - 1.0, w - 1.0)) << name;
    EXPECT_TRUE(connected(g, 1.0, w - 1.0, w - 1.0, 1.0)) << name;
  }
}

}  // namespace
}  // namespace footstep_planner

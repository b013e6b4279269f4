// The planner's procedural test maps (test_maps.h): size, determinism and the features each
// benchmark query relies on.
#include "footstep_planner/test_maps.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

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

TEST(TestMaps, AreFourMetresSquareAtOneCentimetreAndDeterministic) {
  for (const std::string& name : test_maps::names()) {
    const OccupancyGrid g = test_maps::make(name);
    EXPECT_EQ(g.width, 400) << name;
    EXPECT_EQ(g.height, 400) << name;
    EXPECT_DOUBLE_EQ(g.resolution, 0.01);
    EXPECT_EQ(g.cells, test_maps::make(name).cells) << name;
  }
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

}  // namespace
}  // namespace footstep_planner

// The 2-D maps: map_server files (written by hand here, byte for byte, or by saveMapServerMap),
// and the distance map against a brute-force nearest-obstacle search.
#include "ril_common/grid_map.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "ril_common/input_error.h"
#include "temp_files.h"

namespace ril_common {
namespace {

namespace fs = std::filesystem;
using ril_common::InputError;

class MapFiles : public testing::TempFiles {
 protected:
  // A binary PGM (P5) of 8-bit pixels, row 0 first (the top of the map).
  std::string writePgm(const std::string& name, int w, int h, const std::vector<uint8_t>& px) const {
    return write(name, "P5\n" + std::to_string(w) + " " + std::to_string(h) + "\n255\n" +
                           std::string(px.begin(), px.end()));
  }
};

// The message of an InputError thrown by loading `yaml`, with its source checked.
std::string loadError(const std::string& yaml) {
  try {
    loadMapServerMap(yaml);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError for " << yaml;
  return "";
}

TEST(OccupancyGrid, CellOfFloorsAndRejectsPointsOutside) {
  const OccupancyGrid grid(4, 3, 0.5, -1.0, 2.0);
  int ix, iy;
  EXPECT_TRUE(grid.cellOf(-1.0, 2.0, &ix, &iy));  // the outer corner of cell (0, 0)
  EXPECT_EQ(ix, 0);
  EXPECT_EQ(iy, 0);
  EXPECT_TRUE(grid.cellOf(0.99, 3.49, &ix, &iy));
  EXPECT_EQ(ix, 3);
  EXPECT_EQ(iy, 2);
  EXPECT_FALSE(grid.cellOf(1.0, 2.1, &ix, &iy));  // x = origin + width r: the next cell
  EXPECT_EQ(ix, 4);
  EXPECT_FALSE(grid.cellOf(-1.01, 2.0, &ix, &iy));  // floor, not truncation towards 0
  EXPECT_EQ(ix, -1);
  EXPECT_FALSE(grid.cellOf(1e300, -1e300, &ix, &iy));
  EXPECT_FALSE(grid.cellOf(std::nan(""), 2.5, &ix, &iy));
  EXPECT_DOUBLE_EQ(grid.cellCentreX(1), -0.25);
  EXPECT_DOUBLE_EQ(grid.cellCentreY(2), 3.25);
}

TEST_F(MapFiles, HandWrittenMapServerFileIsFlippedAndThresholded) {
  // 3 x 2 image, top row first. With negate 0, occupancy = (255 - p) / 255.
  //   top:    0 (occ 1.0)   100 (0.61)  180 (0.29)
  //   bottom: 254 (0.004)   230 (0.098) 200 (0.216)
  writePgm("maps/m.pgm", 3, 2, {0, 100, 180, 254, 230, 200});
  const std::string yaml = write("maps/m.yaml",
                                 "image: m.pgm\nresolution: 0.05\norigin: [1.5, -2.0, 0.0]\n"
                                 "negate: 0\noccupied_thresh: 0.6\nfree_thresh: 0.2\n");
  const OccupancyGrid g = loadMapServerMap(yaml);
  EXPECT_EQ(g.width, 3);
  EXPECT_EQ(g.height, 2);
  EXPECT_DOUBLE_EQ(g.resolution, 0.05);
  EXPECT_DOUBLE_EQ(g.origin_x, 1.5);
  EXPECT_DOUBLE_EQ(g.origin_y, -2.0);
  // Row iy = 1 (highest y) is the image's top row.
  EXPECT_EQ(g.at(0, 1), OccupancyGrid::kOccupied);
  EXPECT_EQ(g.at(1, 1), OccupancyGrid::kOccupied);  // 0.608 > 0.6
  EXPECT_EQ(g.at(2, 1), OccupancyGrid::kUnknown);
  EXPECT_EQ(g.at(0, 0), OccupancyGrid::kFree);
  EXPECT_EQ(g.at(1, 0), OccupancyGrid::kFree);
  EXPECT_EQ(g.at(2, 0), OccupancyGrid::kUnknown);  // 0.216 between the thresholds

  // negate: occupancy = p / 255; scale mode: the partial values 1 + 98 (occ - free) / (occ - free).
  write("maps/n.yaml",
        "image: m.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 1\n"
        "occupied_thresh: 0.6\nfree_thresh: 0.2\nmode: scale\n");
  const OccupancyGrid n = loadMapServerMap((dir_ / "maps/n.yaml").string());
  EXPECT_EQ(n.at(0, 1), OccupancyGrid::kFree);      // 0
  EXPECT_EQ(n.at(1, 1), int8_t(1 + 98 * (100 / 255.0 - 0.2) / 0.4));  // 0.392: partial
  EXPECT_EQ(n.at(2, 1), OccupancyGrid::kOccupied);  // 0.706
  EXPECT_EQ(n.at(0, 0), OccupancyGrid::kOccupied);  // 0.996
  EXPECT_EQ(n.at(1, 0), OccupancyGrid::kOccupied);  // 0.902
  EXPECT_EQ(n.at(2, 0), OccupancyGrid::kOccupied);  // 0.784

  write("maps/r.yaml",
        "image: m.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\n"
        "occupied_thresh: 0.6\nfree_thresh: 0.2\nmode: raw\n");
  const OccupancyGrid r = loadMapServerMap((dir_ / "maps/r.yaml").string());
  EXPECT_EQ(r.at(1, 1), 100);  // the pixel itself
  EXPECT_EQ(r.at(0, 1), 0);
}

TEST_F(MapFiles, ImagePathIsRelativeToTheYamlFolderOrAbsolute) {
  const std::string pgm = writePgm("img/a.pgm", 2, 1, {0, 254});
  const std::string yaml = write("yaml/a.yaml",
                                 "image: ../img/a.pgm\nresolution: 0.1\norigin: [0, 0, 0]\n"
                                 "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n");
  EXPECT_EQ(loadMapServerMap(yaml).at(0, 0), OccupancyGrid::kOccupied);
  const std::string abs = write("other/b.yaml",
                                "image: " + pgm + "\nresolution: 0.1\norigin: [0, 0, 0]\n"
                                "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n");
  EXPECT_EQ(loadMapServerMap(abs).at(1, 0), OccupancyGrid::kFree);
}

TEST_F(MapFiles, SaveAndLoadRoundTripCellForCell) {
  std::mt19937 rng(5);
  OccupancyGrid grid(37, 23, 0.01, -0.37, 1.25);
  const int8_t values[] = {OccupancyGrid::kFree, OccupancyGrid::kOccupied, OccupancyGrid::kUnknown};
  for (int8_t& c : grid.cells) c = values[rng() % 3];
  const std::string yaml = (dir_ / "round.yaml").string();
  saveMapServerMap(grid, yaml);
  EXPECT_TRUE(fs::exists(dir_ / "round.pgm"));
  const OccupancyGrid back = loadMapServerMap(yaml);
  EXPECT_EQ(back.width, grid.width);
  EXPECT_EQ(back.height, grid.height);
  EXPECT_DOUBLE_EQ(back.resolution, grid.resolution);
  EXPECT_DOUBLE_EQ(back.origin_x, grid.origin_x);
  EXPECT_DOUBLE_EQ(back.origin_y, grid.origin_y);
  EXPECT_EQ(back.cells, grid.cells);

  // map_saver's classes for the values between: <= 25 free, >= 65 occupied, else unknown.
  OccupancyGrid partial(4, 1, 0.05, 0, 0);
  partial.cells = {25, 26, 64, 65};
  saveMapServerMap(partial, (dir_ / "partial.yaml").string());
  EXPECT_EQ(loadMapServerMap((dir_ / "partial.yaml").string()).cells,
            (std::vector<int8_t>{0, -1, -1, 100}));
}

TEST(DistanceMap, MatchesBruteForceOnARandomGrid) {
  std::mt19937 rng(11);
  OccupancyGrid grid(61, 47, 0.02, 0.3, -0.4);
  for (int8_t& c : grid.cells) {
    const unsigned r = rng() % 100;
    c = r < 2 ? OccupancyGrid::kOccupied : r < 10 ? OccupancyGrid::kUnknown : OccupancyGrid::kFree;
  }
  const DistanceMap map(grid);
  double largest = 0;
  for (int iy = 0; iy < grid.height; ++iy) {
    for (int ix = 0; ix < grid.width; ++ix) {
      // Nearest obstacle cell, or the cell just outside the grid (the outside is occupied).
      double best2 = std::pow(std::min({ix + 1, iy + 1, grid.width - ix, grid.height - iy}), 2);
      for (int jy = 0; jy < grid.height; ++jy)
        for (int jx = 0; jx < grid.width; ++jx)
          if (grid.at(jx, jy) == OccupancyGrid::kOccupied)
            best2 = std::min(best2, double((jx - ix) * (jx - ix) + (jy - iy) * (jy - iy)));
      const double expected = std::sqrt(best2) * grid.resolution;
      ASSERT_NEAR(map.distanceAtCell(ix, iy), expected, 1e-5) << "cell " << ix << ", " << iy;
      ASSERT_NEAR(map.distance(grid.cellCentreX(ix), grid.cellCentreY(iy)), expected, 1e-5);
      largest = std::max(largest, expected);
    }
  }
  EXPECT_GT(largest, 5 * grid.resolution);  // the grid is not all obstacles and edge
  EXPECT_EQ(map.distance(0.29, 0.0), 0.0);   // outside
  EXPECT_EQ(map.distance(0.5, 0.55), 0.0);   // beyond the top edge (y = 0.54)
}

TEST(DistanceMap, FreeGridMeasuresToTheEdge) {
  const DistanceMap map(OccupancyGrid(9, 5, 0.1, 0, 0));
  EXPECT_NEAR(map.distanceAtCell(4, 2), 0.3, 1e-6);
  EXPECT_NEAR(map.distanceAtCell(0, 0), 0.1, 1e-6);
  EXPECT_TRUE(DistanceMap().empty());
}

TEST_F(MapFiles, ErrorsNameTheFileAndTheField) {
  const std::string good = "image: m.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\n"
                           "occupied_thresh: 0.65\nfree_thresh: 0.196\n";
  writePgm("m.pgm", 1, 1, {0});
  ASSERT_NO_THROW(loadMapServerMap(write("good.yaml", good)));

  const std::string missing = (dir_ / "nope.yaml").string();
  EXPECT_NE(loadError(missing).find(missing + ": cannot open"), std::string::npos);

  struct Case {
    std::string text, expected;
  };
  const std::vector<Case> cases = {
      {"image: m.pgm\nresolution: abc\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n",
       "line 2: field 'resolution': expected a positive number of metres per cell, got 'abc'"},
      {"image: m.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\n",
       "field 'free_thresh': missing"},
      {"image: m.pgm\nresolution: 0.05\norigin: [0, 0, 0.3]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n",
       "field 'origin': yaw 0.3"},
      {"image: m.pgm\nresolution: 0.05\norigin: [0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n",
       "field 'origin': expected [x, y, yaw]"},
      {"image: m.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 2\noccupied_thresh: 0.65\nfree_thresh: 0.196\n",
       "field 'negate': expected 0 or 1, got '2'"},
      {"image: m.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.1\nfree_thresh: 0.196\n",
       "field 'free_thresh': expected below occupied_thresh"},
      {good + "mode: fancy\n", "field 'mode': expected trinary, scale or raw, got 'fancy'"},
      {"image: gone.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n",
       "field 'image': cannot open '" + (dir_ / "gone.pgm").string() + "'"},
      {"image: good.yaml\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n",
       "field 'image': cannot read '" + (dir_ / "good.yaml").string() + "' as an image"},
      {"image: [m.pgm\n", "line "},
  };
  for (const Case& c : cases) {
    const std::string yaml = write("bad.yaml", c.text);
    const std::string message = loadError(yaml);
    EXPECT_EQ(message.rfind(yaml + ": ", 0), 0u) << message;
    EXPECT_NE(message.find(c.expected), std::string::npos) << message << "\nexpected: " << c.expected;
  }
}

}  // namespace
}  // namespace ril_common

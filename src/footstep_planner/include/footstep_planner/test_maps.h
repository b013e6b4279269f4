// Generated 2-D maps for the planner's tests and benchmark (bench/queries.yaml): about 4 m x
// 4 m, deterministic (the clutter's boxes come from a seeded std::mt19937, whose output the
// C++ standard fixes). Free space 0, walls and obstacles kOccupied; nothing unknown.
#pragma once

#include <string>
#include <vector>

#include "ril_common/grid_map.h"

namespace footstep_planner {
namespace test_maps {

// An 0.8 m wide U-shaped corridor in a 4 m x 4 m block (origin (0, 0)): up along x = 0.5,
// across along y = 3.5, down along x = 3.5; everything else is wall.
ril_common::OccupancyGrid corridor(double resolution = 0.01);

// A 4 m x 4 m room (origin (0, 0), walls 5 cm thick) cut in two by a 0.1 m wall along
// y = 2 with one 0.5 m wide gap, x in [2.75, 3.25].
ril_common::OccupancyGrid narrowGap(double resolution = 0.01);

// A 4 m x 4 m room (origin (0, 0), walls 5 cm thick) with `boxes` boxes of 0.1-0.4 m sides at
// random headings; none comes within 0.45 m of the start/goal spots clutterKeepClear().
ril_common::OccupancyGrid clutter(double resolution = 0.01, unsigned seed = 1, int boxes = 30);
std::vector<std::pair<double, double>> clutterKeepClear();

// A 4 m x 4 m patch of the miniature city (shared/CITY.md, as worlds/generate_city.py builds
// it: pitch 2 m, streets 0.8 m, pavements 0.15 m, building footprints 0.9 m square) in world
// coordinates: x in [2.5, 6.5], y in [0.5, 4.5], holding the intersections I(2,1), I(3,1),
// I(2,2), I(3,2); buildings of blocks B(1,0), B(2,0), B(1,1) (B(2,1) is the open Parking lot);
// obstacles O1 (barrier 0.6 x 0.38 m on the northern half of street y = 1), O2 (three cones,
// 0.14 m bases, on street x = 3) and O3 (box 0.3 x 0.2 m mid-street on y = 2).
ril_common::OccupancyGrid cityBlocks(double resolution = 0.01);

// By name: "corridor", "narrow_gap", "clutter" (seed 1), "city_blocks".
const std::vector<std::string>& names();
// Throws std::invalid_argument naming the known maps for an unknown name.
ril_common::OccupancyGrid make(const std::string& name, double resolution = 0.01);

}  // namespace test_maps
}  // namespace footstep_planner

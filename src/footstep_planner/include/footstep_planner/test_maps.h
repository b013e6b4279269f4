// Generated 2-D maps for the planner's tests and benchmark (bench/queries.yaml,
// bench/queries_large.yaml): 4 m x 4 m at 1 cm, and three larger ones (10 m x 6 m and 20 m x 20 m
// at 5 cm, 10 m x 10 m at 2 cm); deterministic (the clutter's boxes come from a seeded std::mt19937, whose output the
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

// Issue 19's maps, after the SBPL footstep planner's example maps and a user's map_server maps:
// A 4 m x 4 m room (origin (0, 0), walls 5 cm thick) with three walls 0.1 m thick: x in
// [1.3, 1.4] from the north wall down to y = 2.3, x in [2.4, 2.5] from the south wall up to
// y = 1.6, y in [3.0, 3.1] from the east wall west to x = 2.9.
ril_common::OccupancyGrid roomWalls(double resolution = 0.01);
// 4 m x 4 m of free space centred on the origin (x, y in [-2, 2]), no walls.
ril_common::OccupancyGrid empty(double resolution = 0.01);
// 10 m x 6 m (origin (0, 0), border walls 0.1 m) with two staggered walls 0.1 m thick: x in
// [3.25, 3.35] from the south wall up to y = 4.5, x in [6.65, 6.75] from y = 1.5 up to the north
// wall: an S-shaped way of about 20 m from (0.5, 0.5) to (9.5, 5.5).
ril_common::OccupancyGrid sWalls(double resolution = 0.05);
// 20 m x 20 m (origin (0, 0), border 0.1 m): five walls across at x = 3.33 k m, each with one
// 1.2 m gap (alternately in the southern and the northern half, its place seeded), and 40
// seeded boxes of 0.2-0.6 m sides, none within 1 m of a gap or a corner spot (1, 1), (19, 19),
// (1, 19), (19, 1), nor within 0.7 m of a wall.
ril_common::OccupancyGrid largeRooms(double resolution = 0.05);
// The same on 10 m x 10 m: three walls at x = 2.5 k m with 1.0 m gaps, 15 boxes (seed 7); corner
// spots (1, 1), (9, 9), (1, 9), (9, 1).
ril_common::OccupancyGrid fineRooms(double resolution = 0.02);

// By name: "corridor", "narrow_gap", "clutter" (seed 1), "city_blocks", "room_walls", "empty",
// "s_walls", "large_rooms" (seed 19), "fine_rooms" (seed 7).
const std::vector<std::string>& names();
// A map's own resolution: 0.05 m for s_walls and large_rooms, 0.02 m for fine_rooms, else 0.01 m.
double nativeResolution(const std::string& name);
// Throws std::invalid_argument naming the known maps for an unknown name. resolution <= 0: the
// map's own (nativeResolution()).
ril_common::OccupancyGrid make(const std::string& name, double resolution = 0);

}  // namespace test_maps
}  // namespace footstep_planner

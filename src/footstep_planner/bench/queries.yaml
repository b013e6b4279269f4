# The planner benchmark's fixed queries (scripts/plan_bench.sh, docs/benchmarks.md) on the
# generated maps of include/footstep_planner/test_maps.h (make_test_maps writes them as
# map_server maps, 1 cm cells, 4 m x 4 m; the larger maps' queries, planned with the footstep sets
# as shipped, are in queries_large.yaml). start and goal are body poses [x, y, yaw]: the
# mid-point of the soles and their heading (m, m, rad) in the map's frame (the city patch is in
# CITY.md's world frame).
#
# options: planner options that the benchmark sets over the footstep set's file (plan_bench.py
# writes the combined file to its --out directory and plans with it; --set-options plans with
# the file as it is). The state lattice is 3 cm / 32 heading bins instead of the ASIMO file's
# 1 cm / 64 (humanoid_navigation's values), and the plan is refined off the lattice
# (search/refine): the feet are still checked on the 1 cm map, the search's steps are snapped to
# the coarser grid (within the step bounds), states closer than a cell and a bin are one, and the
# refinement then moves the soles by down to 1 mm. On it ARA* reaches epsilon 1 on every query in
# <= 185 k expansions, and the refined plans cost less than the 1 cm lattice's optima
# (docs/benchmarks.md, "Footstep planner", which also gives 2 cm / 32 and others).
#
# optimum_1cm: the optimal cost of the query on the 1 cm / 64-bin lattice (A* at epsilon 1, no
# state limit, the lattice refinement off; docs/benchmarks.md): the best any search on the
# reference planner's lattice can return, the yardstick of "equal or lower cost".
#
# search/epsilon_decrease 7: ARA* goes from its first plan (epsilon 8) straight to epsilon 1
# (issue 19, 2026-12-25 later): the iterations between re-expanded what the last one expands
# again (empty_behind 311 920 expansions in all, 279 996 this way; the same plans and costs on all
# 15 queries, fewer or as many expansions on each; docs/benchmarks.md).
options:
  accuracy: {cell_size: 0.03, num_angle_bins: 32}
  search: {max_states: 650000, refine: true, epsilon_decrease: 7.0}
queries:
  # the U-shaped 0.8 m corridor: one leg, and all three legs (two 90-degree bends)
  - {name: corridor_leg, map: corridor, start: [0.5, 0.5, 1.5708], goal: [0.5, 3.3, 1.5708], optimum_1cm: 4.881}
  - {name: corridor_u, map: corridor, start: [0.5, 0.5, 1.5708], goal: [3.5, 0.5, -1.5708], optimum_1cm: 13.986}
  # a wall across the room with one 0.5 m gap at x = 3
  - {name: gap_across, map: narrow_gap, start: [1.0, 1.0, 0.0], goal: [1.0, 3.0, 3.1416], optimum_1cm: 8.174}
  - {name: gap_diagonal, map: narrow_gap, start: [3.5, 0.5, 1.5708], goal: [0.5, 3.5, 1.5708], optimum_1cm: 8.017}
  # 30 seeded boxes; start and goal spots kept clear (test_maps::clutterKeepClear)
  - {name: clutter_diagonal, map: clutter, start: [0.4, 0.4, 0.7854], goal: [3.6, 3.6, 0.7854], optimum_1cm: 9.384}
  - {name: clutter_antidiagonal, map: clutter, start: [0.4, 3.6, 0.0], goal: [3.6, 0.4, -1.5708], optimum_1cm: 8.357}
  - {name: clutter_across, map: clutter, start: [2.0, 0.4, 1.5708], goal: [2.0, 3.6, 1.5708], optimum_1cm: 6.036}
  # the city patch: past barrier O1 on its free southern half, past O3 mid-street, past the
  # cones O2, and north along street x = 4 then west along y = 4
  - {name: city_o1, map: city_blocks, start: [4.4, 2.0, 3.1416], goal: [2.65, 1.85, 3.1416], optimum_1cm: 3.356}
  - {name: city_o3, map: city_blocks, start: [4.2, 4.0, 0.0], goal: [5.8, 4.0, 0.0], optimum_1cm: 3.333}
  - {name: city_o2, map: city_blocks, start: [6.0, 2.1, 1.5708], goal: [6.0, 3.9, 1.5708], optimum_1cm: 3.320}
  - {name: city_turn, map: city_blocks, start: [4.0, 0.8, 1.5708], goal: [3.0, 4.0, 3.1416], optimum_1cm: 6.364}
  # issue 19: goals behind the start (turn about, then walk), after the SBPL footstep planner's
  # example maps (4 m x 4 m at 1 cm): a room with three walls, and an empty map centred on (0, 0)
  - {name: room_turnabout, map: room_walls, start: [0.3, 1.5, 0.0], goal: [3.6, 2.0, 3.1416]}
  - {name: room_back, map: room_walls, start: [2.0, 2.0, 0.0], goal: [0.6, 1.2, 0.0]}
  - {name: empty_behind, map: empty, start: [1.0, 0.0, 0.0], goal: [-1.0, 0.0, 0.0]}
  - {name: empty_turned, map: empty, start: [1.0, 0.0, 0.0], goal: [-1.0, 0.0, 3.1416]}

# The planner benchmark's fixed queries (scripts/plan_bench.sh, docs/benchmarks.md) on the
# generated maps of include/footstep_planner/test_maps.h (make_test_maps writes them as
# map_server maps, 1 cm cells, 4 m x 4 m). start and goal are body poses [x, y, yaw]: the
# mid-point of the soles and their heading (m, m, rad) in the map's frame (the city patch is in
# CITY.md's world frame).
#
# options: planner options that the benchmark sets over the footstep set's file (plan_bench.py
# writes the combined file to its --out directory and plans with it; --set-options plans with
# the file as it is). The state lattice is 2 cm / 32 heading bins instead of the ASIMO file's
# 1 cm / 64 (humanoid_navigation's values): the feet are still checked on the 1 cm map, the
# steps are snapped to the coarser grid (within the step bounds) and states closer than a cell
# and a bin are one. On it ARA* reaches epsilon 1 on every query (docs/benchmarks.md, "Footstep
# planner"). 650000 states let the longest query, corridor_u, converge (it needs 600000-650000);
# a search that uses them all peaks at 48-54 MB (the process), one that converges before at <= 47.
options:
  accuracy: {cell_size: 0.02, num_angle_bins: 32}
  search: {max_states: 650000, refine: true}
queries:
  # the U-shaped 0.8 m corridor: one leg, and all three legs (two 90-degree bends)
  - {name: corridor_leg, map: corridor, start: [0.5, 0.5, 1.5708], goal: [0.5, 3.3, 1.5708]}
  - {name: corridor_u, map: corridor, start: [0.5, 0.5, 1.5708], goal: [3.5, 0.5, -1.5708]}
  # a wall across the room with one 0.5 m gap at x = 3
  - {name: gap_across, map: narrow_gap, start: [1.0, 1.0, 0.0], goal: [1.0, 3.0, 3.1416]}
  - {name: gap_diagonal, map: narrow_gap, start: [3.5, 0.5, 1.5708], goal: [0.5, 3.5, 1.5708]}
  # 30 seeded boxes; start and goal spots kept clear (test_maps::clutterKeepClear)
  - {name: clutter_diagonal, map: clutter, start: [0.4, 0.4, 0.7854], goal: [3.6, 3.6, 0.7854]}
  - {name: clutter_antidiagonal, map: clutter, start: [0.4, 3.6, 0.0], goal: [3.6, 0.4, -1.5708]}
  - {name: clutter_across, map: clutter, start: [2.0, 0.4, 1.5708], goal: [2.0, 3.6, 1.5708]}
  # the city patch: past barrier O1 on its free southern half, past O3 mid-street, past the
  # cones O2, and north along street x = 4 then west along y = 4
  - {name: city_o1, map: city_blocks, start: [4.4, 2.0, 3.1416], goal: [2.65, 1.85, 3.1416]}
  - {name: city_o3, map: city_blocks, start: [4.2, 4.0, 0.0], goal: [5.8, 4.0, 0.0]}
  - {name: city_o2, map: city_blocks, start: [6.0, 2.1, 1.5708], goal: [6.0, 3.9, 1.5708]}
  - {name: city_turn, map: city_blocks, start: [4.0, 0.8, 1.5708], goal: [3.0, 4.0, 3.1416]}

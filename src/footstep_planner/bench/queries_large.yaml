# The footstep planner benchmark's larger maps (issue 19: "maps as users have them"), planned with
# the footstep sets as shipped (no options of the benchmark set over them: plan_bench.py
# --queries bench/queries_large.yaml [--footsteps config/footsteps_humanoid.yaml]). Maps of
# include/footstep_planner/test_maps.h at their own resolution (make_test_maps): s_walls 10 m x
# 6 m at 5 cm (two staggered walls: an S-shaped way of about 20 m), large_rooms 20 m x 20 m at
# 5 cm (five staggered walls with seeded gaps, 40 seeded boxes), fine_rooms 10 m x 10 m at 2 cm
# (three walls, 15 boxes).
#
# peer: the SBPL footstep planner's figures on s_walls' query as the issue gives them (first
# plan 44 ms at cost 46.0, 25.0 after 7 s; SBPL is not installed here): the targets are a first
# plan sooner than its first and a converged cost below its anytime cost.
queries:
  - {name: s_walls, map: s_walls, start: [0.5, 0.5, 0.0], goal: [9.5, 5.5, 0.0], peer: {first_ms: 44.0, first_cost: 46.0, cost: 25.0}}
  - {name: s_walls_back, map: s_walls, start: [9.5, 5.5, 0.0], goal: [0.5, 0.5, 0.0]}
  - {name: large_rooms, map: large_rooms, start: [1.0, 1.0, 0.0], goal: [19.0, 19.0, 0.0]}
  - {name: large_rooms_across, map: large_rooms, start: [1.0, 19.0, 0.0], goal: [19.0, 1.0, 3.1416]}
  - {name: fine_rooms, map: fine_rooms, start: [1.0, 1.0, 0.0], goal: [9.0, 9.0, 0.0]}
  - {name: fine_rooms_across, map: fine_rooms, start: [1.0, 9.0, 0.0], goal: [9.0, 1.0, 3.1416]}

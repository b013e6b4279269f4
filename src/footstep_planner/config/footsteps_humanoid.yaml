# Footstep set and planner options of our humanoid (ode_humanoid_sim), in the shape of
# humanoid_navigation's footstep_planner configuration (footsteps_asimo.yaml, footsteps_nao.yaml
# are its published sets). Every key the planner reads is here, with its meaning and unit
# (metres, radians, seconds); a key left out keeps the default written after "default:".
# Every step of the set lies inside the walking controller's limits,
# ../../ode_humanoid_sim/config/step_limits.yaml (a gtest checks it with checkSteps).

# --- cost: each step costs its length (stance sole to swing sole, m) + step_cost
#     + diff_angle_cost * |heading change| (rad); the heuristic uses the same units. ---
step_cost: 0.05        # default: 0.1
diff_angle_cost: 0.02  # default: 0.0

# --- footstep set: the left swing sole (x forward, y left, theta) in the frame of the right
#     stance sole; the right foot uses it mirrored (x, -y, -theta). step_limits.yaml: forward
#     <= 0.08, backward <= 0.04, outward <= standing 0.10 + 0.05, |yaw| <= 0.35, the feet 5 mm
#     apart or more. Headings are multiples of the angle bin (5 degrees), lengths of the state
#     cell (5 mm), so that a step from a stance on the grid stays exact. ---
footsteps:
  # Turns are made standing (turn out, then in), by 15 and 10 degrees: the walking controller
  # sets a foot that turns while the body walks on down turned further still (0.1-0.4 rad in
  # the route demo, where plans with such steps weaved along the streets and the robot fell),
  # and after turning steps of 20 degrees the closing step landed 0.12 rad off and the robot
  # fell in the next turn.
  #       long  mid   short place back  side  diag  turn out turn in
  x:     [0.075,0.05, 0.02, 0.00,-0.035,0.00, 0.05, 0.00,    0.00]
  y:     [0.10, 0.10, 0.10, 0.10, 0.10, 0.145,0.13, 0.12,    0.13]
  theta: [0.00, 0.00, 0.00, 0.00, 0.00, 0.00, 0.00, 0.2618, -0.1745]

foot:
  size: {x: 0.16, y: 0.09}   # sole rectangle (step_limits foot_length x foot_width), m
  separation: 0.10           # soles standing side by side (standing_separation), m
  origin_shift: {x: 0.02, y: 0.0}  # rectangle centre in the sole frame (foot_front_offset), m
  # Bounds of every step, in the stance sole's frame for a left swing foot: step_limits.yaml,
  # 1 mm and 1 mrad inside it (2 mm for the inward y). A plan from standing starts at the soles
  # measured in tf (the joints' kinematics), the controller checks its first step against its
  # own measure of the feet (the links' poses): they differ by a fraction of a millimetre, and
  # a first step that the state grid's rounding brought to a bound was refused ("gap between
  # the feet 0.005 m breaks min_separation 0.005 m", route mcdonalds_to_station). The set sits
  # further inside: its steps are rounded to the state grid, staying within these bounds.
  max:
    step: {x: 0.079, y: 0.149, theta: 0.349}
    inverse:
      step: {x: -0.039, y: 0.097, theta: -0.349}
  min_separation: 0.006      # least gap between the feet (min_separation); default: unchecked

# step_range: {x: [...], y: [...]}  # optional polygon of (x, y) a step may reach; default: none

accuracy:
  collision_check: 2     # 0 circumcircle, 1 incircle, 2 exact near obstacles; default: 2
  cell_size: 0.005       # state grid, m; default: 0.01
  num_angle_bins: 72     # heading bins (5 degrees); default: 64

# --- search: ARA* (weighted A* with decreasing inflation, reusing its search) ---
initial_epsilon: 3.0               # inflation of the first search; default: 3.0
allocated_time: 1.0                # default time budget of a plan, s; default: 1.0
search_until_first_solution: false # stop at the first solution; default: false
search:
  epsilon_decrease: 0.5            # subtracted from the inflation after each solution; default: 0.5
  max_states: 400000               # states one search may create (memory ~55 B each); default: 400000
  # expansions one call may make, over all its iterations; 0: unlimited. A deterministic budget
  # (same inputs, same plan on any machine) for callers in lock-step with a simulation: it ends
  # the search like the time budget, whichever binds first (footstep_planner_node's
  # ~time_budget 0: no time budget, this alone); default: 0
  max_expansions: 0
  # a search that max_expansions ended before any plan goes on, once, to this many times the
  # limit (fine turns around an obstacle may need more; the expansions are the same as those of a
  # search begun with the larger limit); 1: no retry; default: 1
  max_expansions_retry: 4
  heuristic_cell_size: 0.04        # grid of the 2-D Dijkstra heuristic, m; default: 0.04
  # false: search without a heuristic (Dijkstra; exact, slow: for tests and for measuring the
  # heuristic); default: true
  heuristic: true
  # refine the plan off the lattice (include/footstep_planner/plan_refinement.h): the same start
  # and closing stance, each sole moved (and pairs of steps dropped) while the plan gets cheaper,
  # every changed step checked against the bounds; false: the lattice's steps as searched.
  # Off for this robot: its walking controller needs the set's kinds of steps (turns made
  # standing, see footsteps:), and refined steps turn while walking on, within the bounds: the
  # robot fell in the re-planning rostest and a route run with them; default: false
  refine: false

# --- coarse maps (issue 19): on a map whose cells are coarse_maps/resolution or larger, the
#     search plans on this lattice instead (the keys left out, or 0: the set's own value above;
#     cell_size 0: the map's own cell). Maps of finer cells keep the lattice above unchanged:
#     the route demo's obstacle grids are 2 cm, so its plans are untouched. On 5 cm maps the
#     0.5 cm lattice (100 states a map cell and bin) stopped at the state limit before any plan
#     on every generated 10 m x 6 m and 20 m x 20 m query (docs/benchmarks.md). The set's steps
#     are snapped to the coarser grid within the bounds, turns still made standing (the
#     refinement stays off); default: no coarse_maps (resolution 0). ---
coarse_maps:
  resolution: 0.04       # m: maps of 4 cm cells or coarser; default: 0 (none)
  cell_size: 0.025       # state grid on them, m; default: 0 (the map's cell)
  num_angle_bins: 72     # default: 0 (accuracy/num_angle_bins)
  max_states: 1000000    # default: 0 (search/max_states)
  refine: false          # default: search/refine

# --- goal: the body pose (mid-point of the soles, heading); if its stance is not free, the
#     nearest free stance within the tolerance stands in. ---
goal:
  tolerance: {xy: 0.05, yaw: 0.2}  # m, rad; default: 0.05, 0.2

# --- body path: OMPL's RRT-Connect in SE(2), the standing footprint against the distance map,
#     then shortcut and smoothed (a fixed number of simplifier steps: deterministic) ---
body_path:
  # RRT-Connect's iterations (OMPL's IterationTerminationCondition), a bound the same on any
  # machine, not wall time (body_path/time, 0.05 s, is no longer read): the benchmark's queries
  # and the gtests' need 1-382 (clutter_diagonal with the ASIMO footprint; 149 with this one),
  # a query with no path spends all 5000 (~45 ms on the shared 2-core machine); default: 5000
  iterations: 5000
  seed: 1              # OMPL RNG seed: the same inputs give the same path; default: 1
  clearance: 0.0       # margin around the footprint, m; default: 0.0

# --- step durations (step_limits.yaml: min_duration, max_foot_speed): each step lasts
#     max(nominal, min, swing travel / max_foot_speed). ---
duration:
  nominal: 0.5         # s; default: 0.5
  min: 0.3             # s; default: 0.3
  max_foot_speed: 0.28 # m/s; default: 0.28

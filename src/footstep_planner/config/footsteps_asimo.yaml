# Footstep set of a large humanoid, similar to ASIMO or HRP-2: the values of humanoid_navigation's
# footstep_planner (Hornung et al., University of Freiburg, https://github.com/ahornung/humanoid_navigation,
# footstep_planner/config/footsteps_asimo.yaml, planning_params_asimo.yaml and planning_params.yaml),
# in one file. Keys and units as there (metres, radians); see footsteps_humanoid.yaml for every
# key this planner reads and its default.

# cost of one footstep, added to its length (cost units are metres)
step_cost: 0.1
# cost per radian between the heading and the goal's (0: none)
diff_angle_cost: 0.0

# Footstep displacements: the left swing sole in the right stance sole's frame (mirrored for the
# right foot).
footsteps:
  x:     [0.00, 0.22, 0.00,-0.08, 0.12, 0.15, 0.08,-0.04,-0.10, 0.00, 0.15, 0.12, 0.12, 0.06]
  y:     [0.14, 0.14, 0.26, 0.12, 0.22, 0.11, 0.22, 0.22, 0.14, 0.12, 0.14, 0.12, 0.18, 0.14]
  theta: [0.00, 0.00, 0.00, 0.70, 0.30,-0.40, 0.00, 0.30, 0.00, 0.00, 0.00, 0.00, 0.00,-0.25]

foot:
  size: {x: 0.16, y: 0.10, z: 0.015}
  separation: 0.14
  origin_shift: {x: 0.02, y: 0.0}
  max:
    step: {x: 0.22, y: 0.28, theta: 0.7}
    inverse:
      step: {x: -0.1, y: 0.12, theta: -0.4}

# more accurate than the bounding box defined by the max/max inverse step
step_range:
  x: [0.22, 0.22,-0.10,-0.10]
  y: [0.28, 0.12, 0.12, 0.28]

accuracy:
  # footstep collision check: 0 circumcircle only, 1 incircle only, 2 exact (circles first)
  collision_check: 2
  cell_size: 0.01
  num_angle_bins: 64

# planning_params.yaml
search_until_first_solution: false
allocated_time: 7.0
initial_epsilon: 8.0

# This planner's own (not humanoid_navigation's): on maps of 4 cm cells or coarser (issue 19:
# 10 m x 6 m and 20 m x 20 m at 5 cm), the state grid is the map's own cell with 32 heading bins,
# one search may create 1000000 states, and the plan is refined off the lattice
# (plan_refinement.h): the 1 cm / 64-bin lattice above has 25 times the states per square metre of
# a 5 cm map, the search stopped at the state limit at epsilon 1.5 there (s_walls: cost 29.7),
# while on this one it converges (24.4). Maps of finer cells keep the lattice above unchanged.
coarse_maps:
  resolution: 0.04
  cell_size: 0.0
  num_angle_bins: 32
  max_states: 1000000
  refine: true

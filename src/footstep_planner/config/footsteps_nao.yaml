# Footstep set of the Aldebaran Nao humanoid: the values of humanoid_navigation's footstep_planner
# (Hornung et al., University of Freiburg, https://github.com/ahornung/humanoid_navigation,
# footstep_planner/config/footsteps_nao.yaml, planning_params_nao.yaml and planning_params.yaml),
# in one file. Keys and units as there (metres, radians); see footsteps_humanoid.yaml for every
# key this planner reads and its default.

# cost of one footstep, added to its length (cost units are metres)
step_cost: 0.01
# cost per radian between the heading and the goal's (0: none)
diff_angle_cost: 0.0

# Footstep displacements: the left swing sole in the right stance sole's frame (mirrored for the
# right foot).
footsteps:
  x:     [0.00, 0.08,-0.04, 0.00, 0.05, 0.01, 0.015, 0.04,-0.03, 0.06, 0.04,-0.02]
  y:     [0.16, 0.09, 0.09, 0.12, 0.14, 0.13, 0.100, 0.12, 0.12, 0.12, 0.10, 0.12]
  theta: [0.00, 0.00, 0.00, 0.00, 0.00,-0.50, 0.500, 0.30, 0.50, 0.00, 0.00, 0.00]

foot:
  size: {x: 0.16, y: 0.088, z: 0.015}
  separation: 0.095
  origin_shift: {x: 0.02, y: 0.006}
  max:
    step: {x: 0.08, y: 0.16, theta: 0.3}
    inverse:
      step: {x: -0.04, y: 0.09, theta: -0.3}

# more accurate than the bounding box defined by the max/max inverse step
step_range:
  x: [0.00, 0.01, 0.02, 0.03, 0.05, 0.06, 0.07, 0.07,-0.03,-0.03,-0.02,-0.01]
  y: [0.15, 0.15, 0.15, 0.14, 0.13, 0.13, 0.12, 0.09, 0.09, 0.13, 0.14, 0.15]

accuracy:
  # footstep collision check: 0 circumcircle only, 1 incircle only, 2 exact (circles first)
  collision_check: 2
  cell_size: 0.005
  num_angle_bins: 128

# planning_params.yaml
search_until_first_solution: false
allocated_time: 7.0
initial_epsilon: 8.0

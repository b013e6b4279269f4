# sim_node's cameras with the optional stereo rig error on top of their default light, exposure
# and noise (camera_effects.h): the right camera off its calibration by a rotation and a
# baseline change drawn from the seed, camera_info unchanged. obstacle_map aligns the rows
# online (its ~row_alignment); anchoring matches as it comes (docs/benchmarks.md):
# sim.launch sensors:=$(find ode_humanoid_sim)/config/sensors_stereo_rig_error.yaml
stereo_rotation_error: 1.0e-3   # rad, 1 sigma per axis
stereo_baseline_error: 1.0e-3   # m

# sim_node's cameras as a real pair would see the city (camera_effects.h): each run's light,
# exposure and rig error drawn from the seed, 2 grey levels of pixel noise. Off by default while
# recognition misses issue 18's targets under them (docs/benchmarks.md):
# sim.launch sensors:=$(find ode_humanoid_sim)/config/sensors_camera_effects.yaml
vary_light: true
pixel_noise: 2.0      # grey levels of 255, 1 sigma
exposure_min: 0.8
exposure_max: 1.25
stereo_rotation_error: 1.0e-3   # rad, 1 sigma per axis
stereo_baseline_error: 1.0e-3   # m

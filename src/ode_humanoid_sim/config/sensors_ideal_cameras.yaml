# sim_node's cameras without their effects (a debugging aid: the world file's light, exposure 1,
# no pixel noise; what every run saw before issue 18):
# sim.launch sensors:=$(find ode_humanoid_sim)/config/sensors_ideal_cameras.yaml
vary_light: false
pixel_noise: 0.0
exposure_min: 1.0
exposure_max: 1.0

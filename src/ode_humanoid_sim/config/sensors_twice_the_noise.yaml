# sim_node's sensor noise at twice its defaults (the package README's table; issue 18's "what
# breaks at twice the noise"): sim.launch sensors:=$(find ode_humanoid_sim)/config/sensors_twice_the_noise.yaml
imu_gyro_noise_density: 4.712e-4      # rad/s/sqrt(Hz)
imu_gyro_bias_random_walk: 3.8786e-5  # rad/s^2/sqrt(Hz)
imu_gyro_turn_on_bias: 2.0e-3         # rad/s
imu_accel_noise_density: 4.512e-3     # m/s^2/sqrt(Hz)
imu_accel_bias_random_walk: 6.0e-3    # m/s^3/sqrt(Hz)
imu_accel_turn_on_bias: 4.0e-2        # m/s^2
encoder_noise: 1.0                    # counts
foot_force_noise: 1.0                 # N
foot_torque_noise: 0.02               # N m
pixel_noise: 4.0                      # grey levels

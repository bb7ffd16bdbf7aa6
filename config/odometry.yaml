# romeo/Odometry parameters (private namespace of the nodelet). Error growth figures are assumptions.
distance_noise: 0.01        # sigma of path length per metre travelled (fraction)
heading_noise: 0.005        # rad/sqrt(m): heading random walk when heading comes from curvature
gyro_noise_density: 2.0e-5  # rad/sqrt(s): heading random walk when heading comes from the gyro
speed_sigma: 0.02           # m/s, twist covariance of the forward speed
yaw_rate_sigma: 0.01        # rad/s, twist covariance of the yaw rate
gyro_timeout: 0.2           # s; older gyro data is not used and heading falls back to curvature
gyro_wait: 1.0              # s (of dcx stamps) a dcx sample waits for the gyro before the gyro counts as silent
publish_tf: true            # broadcast <ns>/odom -> <ns>/base_link

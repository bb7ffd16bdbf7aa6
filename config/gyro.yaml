# romeo/GyroSimulator parameters (private namespace of the nodelet): a KVH DSP-3000-class fibre-optic
# yaw gyro (docs/reference.md, "Gyroscope"). Model: rate = sat((1 + s) w + b_turnon + b_GM(t) + w_earth sin(lat) + white).
# `seed` and `robot_id` come from the launch file: noise streams from deriveSeed(deriveSeed(seed, robot_id), 2).
link: gyro_link                  # URDF link of the gyro (its z is the sensing axis); frame id <ns>/gyro_link
rate_hz: 50.0                    # Hz, output rate (the DSP-3000 gives up to ~100 Hz; 100 is supported)
arw_deg_rt_h: 0.0667             # deg/sqrt(h), angle random walk (white rate noise); 0 = off
bias_instability_deg_h: 1.0      # deg/h, Allan-deviation floor of the Gauss-Markov bias; 0 = off
bias_tau_s: 100.0                # s, correlation time of the bias instability (the floor sits at 1.89 tau)
turn_on_bias_sigma_deg_h: 6.6667 # deg/h, 1 sigma of the bias drawn once per run (the +-20 deg/h spec as 3 sigma)
# turn_on_bias_deg_h: 0.0        # deg/h, a fixed turn-on bias instead of the draw
scale_factor_ppm: 500.0          # ppm, scale-factor error s
earth_rate: true                 # add the Earth's rotation seen by a vertical axis: 15.04 deg/h * sin(lat)
latitude_deg: 37.41              # deg, latitude for the Earth rate (keep it with gps.yaml's datum_lat)
range_dps: 375.0                 # deg/s, input range: the output saturates at +-range_dps

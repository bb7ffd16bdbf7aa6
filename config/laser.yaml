# romeo/LaserSimulator parameters (private namespace). Defaults: a SICK LMS 200 (docs/reference.md, "Laser").
angle_min: -1.5707963267948966   # rad, first beam (right), counter-clockwise to angle_max
angle_max: 1.5707963267948966    # rad, last beam (left): 180 deg field
beams: 361                       # 0.5 deg resolution (181 for 1 deg)
range_min: 0.1                   # m; closer returns are reported as -Inf (REP-117)
range_max: 30.0                  # m; no return within it is +Inf
rate: 10.0                       # Hz, scans per second (timed by the ground_truth stamps)
range_noise: 0.01                # m, sigma of Gaussian range noise
link: laser_link                 # URDF link of the sensor (mount and frame id <ns>/laser_link)
unknown_space: free              # free | occupied: how voxels the OctoMap does not store are treated

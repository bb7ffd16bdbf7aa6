# A fleet for `roslaunch romeo fleet.launch fleet:=<this file>`: every vehicle in one nodelet manager,
# each in namespace romeo<id> with frames romeo<id>/...
# id: robot id (0..9999, unique); x, y: start position (m, world frame `map`); orientation: start heading
# in the original HAM's convention (degrees from +Y, counter-clockwise; REP-103 yaw = orientation + 90).
# Optional per vehicle:
#   overrides: {<nodelet>: {<parameter>: value}}  nodelets: motion, odometry, laser, sonar, gps_simulator,
#              gyro_simulator, ground_truth_tf (parameters as in config/*.yaml)
#   commands:  [[t, speed, curvature], ...]        a script for romeo/CommandPlayer (see scenario_demo.yaml)
vehicles:
  - {id: 1, x: 0.0, y: 0.0, orientation: 0}
  - {id: 2, x: 0.0, y: 12.0, orientation: 180}       # facing robot 1
  - {id: 3, x: -8.0, y: -10.0, orientation: -90, overrides: {motion: {max_speed: 3.0}}}

# pedestrian_crossing.yaml with the safety stop off: the vehicle drives into the crossing person. Expected to
# fail no_collision, and with it reach_goal: the runner ends a seed at its first collision (its verdict is
# final then), so the goal is not reached in it. (With `--run-on-after-collision` the person walks on and the
# vehicle reaches the goal: only no_collision fails; run it so with `--expect no_collision`.)
name: pedestrian_crossing_no_stop
world: $(find romeo)/maps/campus.bt
actors: $(find romeo)/config/scenarios/actors/pedestrian_crossing.yaml
vehicles:
  - {robot_id: 1, x: 0.0, y: 0.0, orientation_deg: 0.0}
system_under_test:
  launch: $(find romeo)/launch/path_follower.launch
  args: {robot: romeo1, safety_stop: "false"}
path: [[0.0, 0.0], [0.0, 15.0]]
goal: {x: 0.0, y: 15.0, radius: 1.0}
time_limit: 60.0
seeds: 10
criteria:
  reach_goal: 30.0
  no_collision: true
  max_cross_track_error: 0.3
  max_speed: 2.2
expect: [no_collision, reach_goal]

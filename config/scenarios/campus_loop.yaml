# The example guidance (path_follower) on a loop of the campus (maps/campus.yaml): from the start up the
# avenue's centre line, round the plaza anticlockwise (radius about 4 m, 2 m clear of the bollards at
# x = +-6, y = 11, and 3 m short of the library's facade at y = 20), and back down the avenue's west lane
# (x = -2.5, 2.5 m clear of the street light at (-5, 4)) to a goal beside the start. Expected to pass.
name: campus_loop
world: $(find romeo)/maps/campus.bt
actors: none
vehicles:
  - {robot_id: 1, x: 0.0, y: 0.0, orientation_deg: 0.0}
system_under_test:
  launch: $(find romeo)/launch/path_follower.launch
  args: {robot: romeo1, safety_stop: "true"}
path: [[0.0, 0.0], [0.0, 6.0], [1.5, 9.0], [3.5, 11.5], [4.0, 13.5], [3.0, 15.8], [1.0, 17.0], [-1.0, 17.0],
       [-3.0, 15.8], [-4.0, 13.5], [-3.5, 11.5], [-2.5, 9.0], [-2.5, 5.0], [-2.5, -3.0]]
goal: {x: -2.5, y: -3.0, radius: 1.0}
time_limit: 60.0
seeds: 10
criteria:
  reach_goal: 45.0
  no_collision: true
  min_clearance: 0.8
  max_cross_track_error: 0.6
  max_lateral_acceleration: 1.5
  max_speed: 2.2
  stay_inside: [[-6.0, -5.0], [6.0, -5.0], [6.0, 19.0], [-6.0, 19.0]]
expect: pass

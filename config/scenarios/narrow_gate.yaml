# The example guidance through a narrow passage of the campus (maps/campus.yaml): from the start facing
# south down the avenue, east along the east-west road (y = -11), diagonally past the road's street light at
# (30, -15.5) and the canopy post at (27, -19.3) into the car park, and south through the gap of two empty
# bays in row 1 (cars at x = 27 and 33, 1.8 m wide: 4.2 m between them for the 1.3 m wide body), to the aisle
# before row 2. The criterion is the clearance in the gap: the body keeps 1.0 m from every car.
name: narrow_gate
world: $(find romeo)/maps/campus.bt
actors: none
vehicles:
  - {robot_id: 1, x: 0.0, y: 0.0, orientation_deg: 180.0}
system_under_test:
  launch: $(find romeo)/launch/path_follower.launch
  args: {robot: romeo1, safety_stop: "true"}
path: [[0.0, 0.0], [0.0, -7.0], [4.0, -11.0], [22.0, -11.0], [28.0, -16.0], [30.0, -19.5], [30.0, -25.0]]
goal: {x: 30.0, y: -25.0, radius: 1.0}
time_limit: 60.0
seeds: 10
criteria:
  reach_goal: 50.0
  no_collision: true
  min_clearance: 1.0
  max_cross_track_error: 0.6
  max_lateral_acceleration: 1.5
  max_speed: 2.2
expect: pass

# The example guidance drives up the avenue's centre line while a person crosses it (actors/pedestrian_crossing.yaml):
# its laser safety stop brakes before the person, waits until the path is clear, and goes on to the goal.
# Expected to pass.
name: pedestrian_crossing
world: $(find romeo)/maps/campus.bt
actors: $(find romeo)/config/scenarios/actors/pedestrian_crossing.yaml
vehicles:
  - {robot_id: 1, x: 0.0, y: 0.0, orientation_deg: 0.0}
system_under_test:
  launch: $(find romeo)/launch/path_follower.launch
  args: {robot: romeo1, safety_stop: "true"}
path: [[0.0, 0.0], [0.0, 15.0]]
goal: {x: 0.0, y: 15.0, radius: 1.0}
time_limit: 60.0
seeds: 10
criteria:
  reach_goal: 30.0
  no_collision: true
  max_cross_track_error: 0.3
  max_speed: 2.2
expect: pass

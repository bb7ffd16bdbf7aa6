# The actor of pedestrian_crossing.yaml and pedestrian_crossing_no_stop.yaml (format: docs/world.md): a
# person crossing the avenue from west to east at y = 12, 0.6 m/s from the start: inside the follower's
# corridor (|x| <= 1.2 m with its 0.25 m radius) from 3.8 s to 7.8 s, and on the centre line at 5.8 s, when
# a vehicle driving up it at 2 m/s reaches y = 11.75 with its front (base_link at y = 9.55).
actors:
  - name: crossing_walker
    shape: cylinder
    radius: 0.25
    height: 1.75
    path: [[-3.5, 12.0], [3.5, 12.0]]
    speed: 0.6
    mode: once

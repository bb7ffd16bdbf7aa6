# A box parked on the avenue's centre line for path_follower_stop.test (actors format: docs/world.md): it
# creeps 1 cm in its first second and then stands, 1 m x 1 m x 1.2 m, its south face at y = 9.5.
actors:
  - name: parked_box
    shape: box
    size: [1.0, 1.0, 1.2]
    path: [[-0.005, 10.0], [0.005, 10.0]]
    speed: 0.01
    mode: once

# Four vehicles for the split-fleet identity check over four managers (scripts/scale_benchmark
# --identity 4): the determinism scenario's two, and two more driving near them (they all see each other).
vehicles:
  - {id: 31, x: 0.0, y: -5.0, orientation: 0,
     commands: [[0.5, 2.0, 0.0], [2.0, 2.5, 0.2], [4.0, 1.0, -0.3], [6.0, 0.0, 0.0], [9.0, 0.0, 0.0]]}
  - {id: 32, x: 2.0, y: 12.0, orientation: 180,
     commands: [[0.3, 1.5, -0.1], [3.0, 3.0, 0.3], [5.5, 0.5, 0.0], [9.0, 0.0, 0.0]]}
  - {id: 33, x: -6.0, y: 3.0, orientation: -90,
     commands: [[0.4, 1.5, 0.1], [3.5, 2.0, -0.2], [7.0, 0.0, 0.0], [9.0, 0.0, 0.0]]}
  - {id: 34, x: 7.0, y: 2.0, orientation: 90,
     commands: [[0.6, 1.0, 0.0], [2.5, 2.0, 0.25], [6.5, 0.5, 0.0], [9.0, 0.0, 0.0]]}

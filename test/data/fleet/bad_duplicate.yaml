vehicles:
  - {id: 21, x: 0.0, y: 0.0, orientation: 0}
  - {id: 22, x: 5.0, y: 0.0, orientation: 0}
  - {id: 21, x: 9.0, y: 0.0, orientation: 0}

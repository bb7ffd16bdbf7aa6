# Two vehicles facing each other 15 m apart on the avenue (nothing between them below 4 m), and a third.
vehicles:
  - {id: 11, x: 0.0, y: -5.0, orientation: 0}     # faces north (+y)
  - {id: 12, x: 0.0, y: 10.0, orientation: 180}   # faces south (-y)
  - {id: 13, x: -20.0, y: -9.0, orientation: 90}

vehicles:
  - {id: 21, x: 0.0, y: 0.0, orientation: 0, overrides: {laser: {range_nois: 0.02}}}

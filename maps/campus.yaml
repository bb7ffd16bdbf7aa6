# ROMEO default world: an outdoor campus of 100 m x 100 m at 0.1 m (world frame ENU, metres,
# yaw in radians counter-clockwise from +X). Rebuild the OctoMap with (from the package root):
#
#   rosrun romeo scene_to_bt maps/campus.yaml maps/campus.bt
#
# Landmarks that tests rely on (keep them when editing):
#   * The vehicle starts at (0, 0) facing +Y (north). Nothing but ground occupies
#     x in [-3.5, 3.5], y in [-7, 20), z >= 0: the avenue and the plaza ahead are clear (the
#     avenue's 0.2 m kerbs run along |x| in [3.5, 3.8] up to y = 10; street lights at x = +-5).
#   * Main building (library): its south facade is a flat wall whose near face is at y = 20.0 m
#     exactly, spanning x in [-10, 10] and z in [0, 8]. A horizontal beam from (x0, y0) towards
#     +Y with |x0| < 10 hits it at range 20.0 - y0.
#   * Ground: top surface at z = 0 (occupied voxels z in [-0.8, 0)); horizontal rays at
#     z = 0.3 .. 0.6 m only hit obstacles, never the ground. Kerbs are 0.2 m high.
#   * Overhangs: a footbridge over the avenue (underside z = 4.5 m, y in [-30, -27]) and a
#     solar canopy over the first car-park row (underside z = 2.6 m).
resolution: 0.1
bounds: {min: [-50, -50, -0.8], max: [50, 50, 20]}
ground: {top: 0.0, thickness: 0.8}

boxes:
  # Buildings.
  - {name: library, center: [0, 27.5], size: [20, 15, 8]}             # facade at y = 20.0
  - {name: engineering, center: [-32, 25], size: [24, 16, 12]}
  - {name: labs_east, center: [30, 26], size: [22, 14, 10], yaw: 0.26}
  - {name: workshop, center: [-30, 42], size: [16, 6, 4]}
  - {name: warehouse, center: [-30, -32], size: [20, 14, 6]}
  - {name: loading_dock, center: [-30, -22.5], size: [8, 5, 1.0]}
  - {name: kiosk, center: [18, 6], size: [4, 3, 3], yaw: -0.4}
  # Footbridge deck across the avenue, on the pillars below.
  - {name: footbridge, center: [0, -28.5], base: 4.5, size: [14, 3, 0.6]}
  # Solar canopy over car-park row 1 (posts in `cylinders`).
  - {name: solar_canopy, center: [27, -22], base: 2.6, size: [34, 6, 0.2]}
  # Parked cars (1.8 m x 4.4 m x 1.5 m), three rows with a few empty bays.
  - {name: cars_row1, center: [12, -22], size: [1.8, 4.4, 1.5], repeat: {count: 6, step: [3, 0]}}
  - {name: cars_row1b, center: [33, -22], size: [1.8, 4.4, 1.5], repeat: {count: 4, step: [3, 0]}}
  - {name: cars_row2, center: [12, -32], size: [1.8, 4.4, 1.5], repeat: {count: 11, step: [3, 0]}}
  - {name: cars_row3, center: [15, -42], size: [1.8, 4.4, 1.5], repeat: {count: 5, step: [3, 0]}}
  - {name: cars_row3b, center: [33, -42], size: [1.8, 4.4, 1.5], repeat: {count: 4, step: [3, 0]}}
  # A car parked on the east-west road, and a van in the plaza's service bay.
  - {name: parked_car, center: [-20, -9.2], size: [4.4, 1.8, 1.5]}
  - {name: van, center: [13, 15], size: [2.0, 5.2, 2.4], yaw: 0.1}
  # Speed bump on the avenue (0.1 m high).
  - {name: speed_bump, center: [0, -40], size: [7, 0.5, 0.1]}
  # Bus shelter roof (underside 2.4 m) west of the avenue.
  - {name: bus_shelter_roof, center: [-6.5, -3], base: 2.4, size: [2, 5, 0.15]}

cylinders:
  # Footbridge pillars (outside the avenue's kerbs).
  - {name: bridge_pillars_w, center: [-6, -28.5], radius: 0.3, height: 4.5}
  - {name: bridge_pillars_e, center: [6, -28.5], radius: 0.3, height: 4.5}
  # Solar canopy posts.
  - {name: canopy_posts, center: [11, -19.3], radius: 0.15, height: 2.6, repeat: {count: 3, step: [16, 0]}}
  # Bus shelter posts.
  - {name: shelter_posts, center: [-7.3, -5.3], radius: 0.05, height: 2.4, repeat: {count: 2, step: [0, 4.6]}}
  # Street lights along the avenue and the east-west road.
  - {name: lights_avenue_e, center: [5, -45], radius: 0.1, height: 6, repeat: {count: 3, step: [0, 12]}}
  - {name: lights_avenue_w, center: [-5, -45], radius: 0.1, height: 6, repeat: {count: 3, step: [0, 12]}}
  - {name: lights_north_e, center: [5, 4], radius: 0.1, height: 6}
  - {name: lights_north_w, center: [-5, 4], radius: 0.1, height: 6}
  - {name: lights_road_s_w, center: [-45, -15.5], radius: 0.1, height: 6, repeat: {count: 3, step: [15, 0]}}
  - {name: lights_road_s_e, center: [15, -15.5], radius: 0.1, height: 6, repeat: {count: 3, step: [15, 0]}}
  # Car-park lights.
  - {name: carpark_lights, center: [10, -27], radius: 0.12, height: 7, repeat: {count: 3, step: [15, 0]}}
  - {name: carpark_lights2, center: [10, -37], radius: 0.12, height: 7, repeat: {count: 3, step: [15, 0]}}
  # Bollards at the plaza's corners (the centre line x = 0 stays clear).
  - {name: bollards_w, center: [-9, 11], radius: 0.1, height: 0.9, repeat: {count: 3, step: [1.5, 0]}}
  - {name: bollards_e, center: [6, 11], radius: 0.1, height: 0.9, repeat: {count: 3, step: [1.5, 0]}}

walls:
  # Kerbs of the avenue (x = +-3.5 .. +-3.8), interrupted by the east-west road.
  - {name: kerb_avenue_e_s, start: [3.65, -48], end: [3.65, -14.3], thickness: 0.3, height: 0.2}
  - {name: kerb_avenue_e_n, start: [3.65, -7.7], end: [3.65, 10], thickness: 0.3, height: 0.2}
  - {name: kerb_avenue_w_s, start: [-3.65, -48], end: [-3.65, -14.3], thickness: 0.3, height: 0.2}
  - {name: kerb_avenue_w_n, start: [-3.65, -7.7], end: [-3.65, 10], thickness: 0.3, height: 0.2}
  # Kerbs of the east-west road (y in [-14, -8]).
  - {name: kerb_road_s_w, start: [-48, -14.15], end: [-3.8, -14.15], thickness: 0.3, height: 0.2}
  - {name: kerb_road_s_e, start: [3.8, -14.15], end: [48, -14.15], thickness: 0.3, height: 0.2}
  - {name: kerb_road_n_w, start: [-48, -7.85], end: [-3.8, -7.85], thickness: 0.3, height: 0.2}
  - {name: kerb_road_n_e, start: [3.8, -7.85], end: [48, -7.85], thickness: 0.3, height: 0.2}
  # Car-park kerb.
  - {name: carpark_kerb_n, start: [8, -18], end: [45, -18], thickness: 0.3, height: 0.15}
  - {name: carpark_kerb_w, start: [8, -18], end: [8, -45], thickness: 0.3, height: 0.15}
  # Perimeter walls (the south one leaves a gate for the avenue).
  - {name: perimeter_n, start: [-48, 48], end: [48, 48], thickness: 0.3, height: 2.5}
  - {name: perimeter_w, start: [-48.5, -48], end: [-48.5, 48], thickness: 0.3, height: 2.0}
  - {name: perimeter_s_w, start: [-48, -48.5], end: [-4.5, -48.5], thickness: 0.3, height: 2.0}
  - {name: perimeter_s_e, start: [4.5, -48.5], end: [48, -48.5], thickness: 0.3, height: 2.0}
  # Low walls framing the plaza (benches), clear of the avenue's centre line.
  - {name: plaza_wall_w, start: [-15, 12], end: [-15, 19], thickness: 0.4, height: 0.5}
  - {name: plaza_wall_e, start: [15, 12], end: [15, 19], thickness: 0.4, height: 0.5}
  # A diagonal garden wall in the park.
  - {name: garden_wall, start: [-40, -2], end: [-28, 6], thickness: 0.25, height: 1.2}

ramps:
  # Loading ramp up to the dock (top surface from z = 0 at x = -18 to z = 1.0 at x = -26).
  - {name: dock_ramp, start: [-18, -22.5, 0.0], end: [-26, -22.5, 1.0], width: 3, thickness: 0.3}
  # Wheelchair ramp to the library's side entrance.
  - {name: library_ramp, start: [16, 30, 0.0], end: [11, 30, 0.6], width: 1.5, thickness: 0.2}

trees:
  # Avenue of trees along the east-west road.
  - {name: road_trees_s_w, position: [-44, -18], trunk_radius: 0.2, trunk_height: 2.5, crown_radius: 2.0,
     repeat: {count: 5, step: [7, 0]}}
  - {name: road_trees_n_w, position: [-44, -5], trunk_radius: 0.2, trunk_height: 2.5, crown_radius: 2.0,
     repeat: {count: 5, step: [7, 0]}}
  - {name: road_trees_n_e, position: [10, -5], trunk_radius: 0.2, trunk_height: 2.5, crown_radius: 2.0,
     repeat: {count: 5, step: [8, 0]}}
  # Park north-west of the start.
  - {name: park_row1, position: [-38, 3], trunk_radius: 0.25, trunk_height: 3.0, crown_radius: 2.5,
     repeat: {count: 4, step: [7, 0]}}
  - {name: park_row2, position: [-34, 10], trunk_radius: 0.15, trunk_height: 2.2, crown_radius: 1.6,
     repeat: {count: 4, step: [6, 0]}}
  # Trees in front of the east labs and the workshop.
  - {name: labs_trees, position: [22, 13], trunk_radius: 0.2, trunk_height: 2.8, crown_radius: 1.8,
     repeat: {count: 3, step: [7, 0]}}
  - {name: workshop_trees, position: [-12, 40], trunk_radius: 0.2, trunk_height: 3.0, crown_radius: 2.2,
     repeat: {count: 3, step: [8, 0]}}

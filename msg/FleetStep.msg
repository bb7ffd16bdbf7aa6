# One manager's vehicles once it has completed a lockstep step, on /fleet_clock/done (a fleet split over
# several managers: docs/fleets.md). Per vehicle i: ids[i], boxes[6i..6i+5], poses[12i..12i+11], ...
string manager          # the manager's node name
float64 t               # s of simulated time: every vehicle stepped to t, every consumer within the lag
uint32 run              # the run t belongs to (FleetAdvance.run)
string reset_problems   # what this manager could not rebuild when the run started over ("": everything)
int32[] ids             # robot ids
float64[] times         # s, the time of each vehicle's state (its latest at or before t)
float64[] boxes         # m, base_link: min x, y, z, max x, y, z
float64[] poses         # world_from_base (map): rotation row by row (9), then translation (3)
float64[] speeds        # m/s along base_link x
float64[] yaw_rates     # rad/s about z
float64[] paddings      # m, added on every side of the box for collisions (collision_padding)
string[] triggers       # actors whose topic said true in this manager since its last report: every manager
                        # triggers them at t (docs/world.md)

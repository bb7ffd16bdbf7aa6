# What benchmark consumers received with stamps in one second of simulated time, [second, second + 1),
# on /benchmark/vehicle_counts (one vehicle) and /benchmark/consumed (the fleet): see sensor_consumer.h.
uint32 second            # s of simulated time
uint32 vehicles          # vehicles counted in this sum
float64 wall_time        # s (system clock) when the second was complete
uint64 scans             # sensor_msgs/LaserScan messages
uint64 scan_ranges       # range values in them
uint64 sonar_ranges      # sensor_msgs/Range messages
uint64 fixes             # sensor_msgs/NavSatFix
uint64 gyros             # sensor_msgs/Imu
uint64 odoms             # nav_msgs/Odometry
uint64 dcxs              # romeo/DcxState
float64 checksum         # sum of every finite value read

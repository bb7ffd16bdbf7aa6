# The seed's timing: every sensor at its T_CONTROL of 50 ms (20 Hz), the control thread's period.
#   roslaunch romeo sim.launch overrides:=$(rospack find romeo)/config/seed_timing.yaml
# Loaded over config/*.yaml in the robot's namespace, as {<nodelet>: {<parameter>: value}} (the same form
# as a fleet entry's overrides, so it can be pasted there). Timing only; the seed's other behaviours are
# motion parameters of their own: cmd_timeout: 0 (no watchdog, the last reference stands) and
# dcx_speed_at: rear_left or rear_right (the speed measured at one rear wheel).
# For sim.launch: hil.launch's serial lines cannot carry a 361-beam scan every 50 ms at 38400 baud.
motion:
  control_period: 0.05    # s: dcx, joint_states (and so odom) every 50 ms; step_period 0.01 divides it
laser:
  rate: 20.0              # Hz
sonar:
  rate: 20.0              # Hz, the whole ring each time
gps_simulator:
  rate_hz: 20.0           # Hz; fixes valid at whole multiples of 50 ms, still published latency_s later
gyro_simulator:
  rate_hz: 20.0           # Hz

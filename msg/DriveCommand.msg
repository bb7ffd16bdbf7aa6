# Speed and curvature references for one ROMEO-4R vehicle, on topic `cmd`.
# The vehicle limits them (speed range, |curvature| <= tan(max_steering_angle) / wheelbase) and stops
# (speed -> 0, steering held) when no command arrives for cmd_timeout seconds. NaN or Inf is rejected.
std_msgs/Header header
float64 speed      # m/s, + forward
float64 curvature  # 1/m, + left; gamma = tan(alpha) / wheelbase

# The DCX motion controller's measurements, on topic `dcx`, once per control period.
std_msgs/Header header   # stamp: time of the measurement; frame_id: <ns>/base_link
float64 speed            # m/s, + forward: mean over the last period, from the traction encoder
float64 curvature        # 1/m, + left: tan(steering_angle) / wheelbase
float64 steering_angle   # rad, + left: angle of the equivalent central front wheel
int64 traction_ticks     # traction encoder count, cumulative since start (+ forward)
int32 steering_ticks     # steering encoder count, 0 = straight ahead (+ left)

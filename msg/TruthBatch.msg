# One vehicle's ground truth over one control period, every physics step of it in one message (simulation
# only; docs/topics.md): ground_truth_batch, published with dcx every control period, holds the steps since
# the batch before. Sample i carries what ground_truth stamped stamps[i] carries, for a recorder that wants
# every step without a message per step (the scenario runner). A reset drops the steps not yet batched.
std_msgs/Header header    # stamp: the last sample's; frame_id: the world frame (map); seq counts on across a reset
string child_frame_id     # the base frame (<ns>/base_link)
time[] stamps             # simulated time of each step, ascending
float64[] x               # m, the base frame's origin in frame_id
float64[] y               # m
float64[] yaw             # rad, REP-103 (from +X, counter-clockwise), as ground_truth's orientation
float64[] speed           # m/s, forward (ground_truth's twist.linear.x)
float64[] yaw_rate        # rad/s (ground_truth's twist.angular.z)

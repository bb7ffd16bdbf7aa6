<class_libraries>
  <library path="lib/libromeo_nodelets">
    <class name="romeo/MotionSimulator" type="romeo::MotionSimulatorNodelet" base_class_type="nodelet::Nodelet">
      <description>The seed's vehicle model stepped every control_period: cmd in; dcx, ground_truth, joint_states out.</description>
    </class>
    <class name="romeo/Odometry" type="romeo::OdometryNodelet" base_class_type="nodelet::Nodelet">
      <description>Dead reckoning from dcx (and gyro): odom and the odom -> base_link transform.</description>
    </class>
    <class name="romeo/GroundTruthTf" type="romeo::GroundTruthTfNodelet" base_class_type="nodelet::Nodelet">
      <description>Simulation only: map -> odom from ground_truth and odom, so rviz shows the true pose.</description>
    </class>
    <class name="romeo/GpsSimulator" type="romeo::GpsSimulatorNodelet" base_class_type="nodelet::Nodelet">
      <description>Simulated GNSS receiver driven by ground_truth: gps/fix (NavSatFix) and gps/vel.</description>
    </class>
    <class name="romeo/GyroSimulator" type="romeo::GyroSimulatorNodelet" base_class_type="nodelet::Nodelet">
      <description>Simulated fibre-optic yaw gyro (DSP-3000 class) driven by ground_truth: gyro (Imu).</description>
    </class>
  </library>
</class_libraries>

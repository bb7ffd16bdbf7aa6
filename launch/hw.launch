<!-- The real ROMEO-4R: `roslaunch romeo hw.launch robot_id:=3 gps_port:=/dev/ttyS1 ...` starts one nodelet
     manager (romeo<id>/manager) with the hardware drivers, the odometry and robot_state_publisher, under
     the same namespace, topics and frames as sim.launch, so guidance code runs unchanged. A missing or
     unplugged port is logged and retried with back-off; the rest of the vehicle keeps running. -->
<launch>
  <arg name="robot_id" default="1"/>
  <arg name="ns" default="romeo$(arg robot_id)"/>
  <arg name="use_gyro" default="true"/>
  <arg name="open_grace" default="0.0"/>     <!-- s during which a missing port is only INFO -->
  <arg name="error_repeat" default="30.0"/>  <!-- s between log lines about the same failure repeating -->
  <arg name="gps" default="true"/>
  <arg name="gyro" default="true"/>
  <arg name="laser" default="true"/>
  <arg name="sonar" default="true"/>
  <arg name="dcx_port" default="/dev/ttyUSB0"/>
  <arg name="dcx_baud" default="115200"/>
  <arg name="gps_port" default="/dev/ttyUSB1"/>
  <arg name="gps_baud" default="38400"/>
  <arg name="gyro_port" default="/dev/ttyUSB2"/>
  <arg name="gyro_baud" default="38400"/>
  <arg name="laser_port" default="/dev/ttyUSB3"/>
  <arg name="laser_baud" default="38400"/>
  <arg name="sonar_port" default="/dev/ttyUSB4"/>
  <arg name="sonar_baud" default="38400"/>
  <arg name="diagnostic_period" default="1.0"/>  <!-- s between reports on /diagnostics; 0: none -->
  <!-- Record every line into this folder (<ns>_<device>-<date>-<time>.rlc) for replay.launch; empty: none. -->
  <arg name="capture_dir" default=""/>

  <node ns="$(arg ns)" pkg="nodelet" type="nodelet" name="manager" args="manager" output="screen">
    <param name="num_worker_threads" value="2"/>
  </node>

  <include file="$(find romeo)/launch/drivers.launch" pass_all_args="true">
    <arg name="manager" value="manager"/>
  </include>
</launch>

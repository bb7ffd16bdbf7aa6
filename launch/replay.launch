<!-- Recorded lines replayed through the same drivers (docs/protocols.md, "Replaying a capture"):
     `roslaunch romeo replay.launch robot_id:=1 gps:=/data/romeo1_gps-20240101-120000.rlc laser:=...`
     One nodelet manager with drivers.launch, each driver given a capture file reading it instead of its
     port (a driver without one does not run), then odometry and robot_state_publisher as on the vehicle.
     Messages are stamped at replay time (rate 1 keeps the captured spacing); the drivers' writes go
     nowhere. Captures come from hw.launch or hil.launch with capture_dir:=<folder>. -->
<launch>
  <arg name="robot_id" default="1"/>
  <arg name="ns" default="romeo$(arg robot_id)"/>
  <arg name="dcx" default=""/>     <!-- capture files, one per line; empty: that driver does not run -->
  <arg name="gps" default=""/>
  <arg name="gyro" default=""/>
  <arg name="laser" default=""/>
  <arg name="sonar" default=""/>
  <arg name="rate" default="1.0"/>  <!-- 1: the captured pace, 2: twice as fast, 0: as fast as possible -->
  <arg name="wait_for_subscribers" default="false"/>  <!-- true: each driver starts its replay once every topic it publishes has a subscriber (rosbag play's wait-for-subscribers) -->
  <arg name="use_gyro" default="true"/>
  <arg name="odometry" default="true"/>
  <arg name="diagnostic_period" default="1.0"/>

  <node ns="$(arg ns)" pkg="nodelet" type="nodelet" name="manager" args="manager" output="screen">
    <param name="num_worker_threads" value="2"/>
  </node>

  <include file="$(find romeo)/launch/drivers.launch">
    <arg name="robot_id" value="$(arg robot_id)"/>
    <arg name="ns" value="$(arg ns)"/>
    <arg name="use_gyro" value="$(arg use_gyro)"/>
    <arg name="odometry" value="$(arg odometry)"/>
    <arg name="diagnostic_period" value="$(arg diagnostic_period)"/>
    <arg name="dcx" value="$(eval dcx != '')"/>
    <arg name="gps" value="$(eval gps != '')"/>
    <arg name="gyro" value="$(eval gyro != '')"/>
    <arg name="laser" value="$(eval laser != '')"/>
    <arg name="sonar" value="$(eval sonar != '')"/>
    <arg name="dcx_replay" value="$(arg dcx)"/>
    <arg name="gps_replay" value="$(arg gps)"/>
    <arg name="gyro_replay" value="$(arg gyro)"/>
    <arg name="laser_replay" value="$(arg laser)"/>
    <arg name="sonar_replay" value="$(arg sonar)"/>
    <arg name="replay_rate" value="$(arg rate)"/>
    <arg name="wait_for_subscribers" value="$(arg wait_for_subscribers)"/>
  </include>
</launch>

<!-- One run of the example guidance for test_path_follower.py: the simulation on simulated time, flat out,
     held at start (the test publishes the path, subscribes, then calls /sim_clock/start), and path_follower in
     the lockstep (listed in participants). -->
<launch>
  <arg name="safety_stop" default="true"/>
  <arg name="actors" default="none"/>
  <arg name="seed" default="0"/>
  <arg name="x" default="0.0"/>
  <arg name="y" default="0.0"/>
  <arg name="orientation_deg" default="0.0"/>

  <include file="$(find romeo)/launch/sim.launch">
    <arg name="use_sim_time" value="true"/>
    <arg name="real_time_factor" value="0"/>
    <arg name="autostart" value="false"/>
    <arg name="world_markers" value="false"/>
    <arg name="actors" value="$(arg actors)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="x" value="$(arg x)"/>
    <arg name="y" value="$(arg y)"/>
    <arg name="orientation_deg" value="$(arg orientation_deg)"/>
    <arg name="diagnostic_period" value="0"/>
    <arg name="participants" value="[/romeo1/path_follower]"/>
  </include>

  <include file="$(find romeo)/launch/path_follower.launch">
    <arg name="robot" value="romeo1"/>
    <arg name="safety_stop" value="$(arg safety_stop)"/>
  </include>
</launch>

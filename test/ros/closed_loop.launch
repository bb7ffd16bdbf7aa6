<!-- The closed loop of the lockstep tests (test_participant_exact.py, test_participant_messages.py): one
     simulated vehicle on simulated time, flat out, held at start (the test subscribes, then calls
     /sim_clock/start), and scripts/lockstep_guidance commanding it, in the loop exactly (mode exact, listed in
     participants), as a topic participant (mode plain with wait_for_topics), or not at all (mode plain). -->
<launch>
  <arg name="mode" default="exact"/>
  <arg name="participants" default="[/guidance]"/>
  <arg name="wait_for_topics" default="[]"/>
  <arg name="real_time_factor" default="0"/>
  <arg name="delay_min" default="0.0"/>      <!-- wall s of compute per answer, uniform -->
  <arg name="delay_max" default="0.0"/>
  <arg name="delay_seed" default="0"/>
  <arg name="stats_at" default="0"/>         <!-- s of simulated time: the guidance writes its stats -->
  <arg name="lag" default="0.05"/>
  <arg name="all_sensors" default="false"/>
  <arg name="stats" default=""/>
  <arg name="stall_report" default="1.0"/>
  <arg name="seed" default="3"/>              <!-- base seed of the simulation -->

  <include file="$(find romeo)/launch/sim.launch">
    <arg name="use_sim_time" value="true"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
    <arg name="autostart" value="false"/>
    <arg name="world_markers" value="false"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="diagnostic_period" value="0"/>
    <arg name="participants" value="$(arg participants)"/>
    <arg name="wait_for_topics" value="$(arg wait_for_topics)"/>
    <arg name="stall_report" value="$(arg stall_report)"/>
  </include>

  <node pkg="romeo" type="lockstep_guidance" name="guidance" output="screen">
    <param name="mode" value="$(arg mode)"/>
    <param name="lag" type="double" value="$(arg lag)"/>
    <param name="delay_min" type="double" value="$(arg delay_min)"/>
    <param name="delay_max" type="double" value="$(arg delay_max)"/>
    <param name="seed" type="int" value="$(arg delay_seed)"/>
    <param name="stats_at" type="double" value="$(arg stats_at)"/>
    <param name="all_sensors" value="$(arg all_sensors)"/>
    <param name="stats" value="$(arg stats)"/>
  </node>
</launch>

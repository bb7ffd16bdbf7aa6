<!-- Simulated ROMEO-4R: `roslaunch romeo sim.launch robot_id:=3 x:=10 y:=-5 orientation_deg:=90`
     is the original HAM's `ROMEO_HAM_SIMULATOR 3 10 -5 90` (also `rosrun romeo ham_simulator 3 10 -5 90`).
     One nodelet manager (romeo<id>/manager) runs the vehicle's nodelets. -->
<launch>
  <arg name="robot_id" default="1"/>
  <arg name="x" default="0.0"/>                 <!-- m, world frame `map` (ENU) -->
  <arg name="y" default="0.0"/>                 <!-- m -->
  <arg name="orientation_deg" default="0.0"/>   <!-- degrees from +Y, CCW (seed); REP-103 yaw = this + 90 -->
  <arg name="seed" default="0"/>                <!-- base seed of every noise stream -->
  <arg name="gps" default="true"/>              <!-- simulated GPS: gps/fix, gps/vel -->
  <arg name="gyro" default="true"/>             <!-- simulated gyro: gyro -->
  <arg name="use_gyro" default="true"/>         <!-- odometry heading from the gyro -->
  <arg name="truth_tf" default="true"/>
  <arg name="world" default="$(find romeo)/maps/campus.bt"/>  <!-- OctoMap world (.bt or .ot) -->
  <arg name="world_markers" default="true"/>    <!-- latched world_markers for rviz (simulation only) -->
  <arg name="laser" default="true"/>
  <arg name="sonar" default="true"/>
  <arg name="scenario" default=""/>             <!-- scripted commands (romeo/CommandPlayer), e.g. config/scenario_demo.yaml -->
  <arg name="use_sim_time" default="false"/>    <!-- true: simulated time from romeo/SimClock on /clock -->
  <arg name="real_time_factor" default="1.0"/>  <!-- with use_sim_time: 1 real time, 10 ten times faster, 0 flat out -->
  <arg name="autostart" default="true"/>        <!-- with use_sim_time: false holds time until sim_clock/start is called -->
  <arg name="clock_period" default="0.0"/>      <!-- with use_sim_time: s of simulated time between /clock messages (0: every step) -->
  <arg name="paths" default="true"/>            <!-- path/ground_truth, path/odom, path/gps for rviz (display only) -->
  <arg name="rviz" default="false"/>            <!-- open rviz on this vehicle (sim.launch is headless by default) -->
  <arg name="rviz_config" default="$(find romeo)/rviz/romeo.rviz"/>  <!-- written for romeo1; see robot_rviz -->
  <arg name="overrides" default=""/>            <!-- {<nodelet>: {<parameter>: value}} YAML over config/*.yaml, e.g. config/seed_timing.yaml -->
  <arg name="ns" default="romeo$(arg robot_id)"/>
  <arg name="diagnostic_period" default="1.0"/>  <!-- s between reports on /diagnostics (docs/diagnostics.md); 0: none -->
  <arg name="robot_state_publisher" default="false"/>  <!-- true: the link frames from a robot_state_publisher process
                                                            instead of romeo/JointTf in the manager -->
  <!-- with use_sim_time, nodes outside the simulation in its lockstep (docs/fleets.md, "Guidance in the loop"):
       topics the clock waits for, e.g. "[{topic: /romeo1/cmd, period: 0.05, lag: 0.05}]", and exact
       participants (node names) it waits for before time starts, e.g. "[/guidance]" -->
  <arg name="wait_for_topics" default="[]"/>
  <arg name="participants" default="[]"/>
  <arg name="join_timeout" default="60.0"/>     <!-- s the clock waits for participants' joins and first answers -->
  <arg name="stall_report" default="3.0"/>      <!-- s of a hold before the clock names who holds it (again) -->
  <!-- scripted actors (docs/world.md): two people and a cart on the campus; none: a world without them -->
  <arg name="actors" default="$(find romeo)/config/actors.yaml"/>
  <!-- Hz of /actors/states over the actors file's states_rate; empty: the file's (its default: every step) -->
  <arg name="actors_states_rate" default=""/>

  <!-- Before any node starts, so that every node picks it up. -->
  <param name="/use_sim_time" value="$(arg use_sim_time)"/>

  <node ns="$(arg ns)" pkg="nodelet" type="nodelet" name="manager" args="manager" output="screen">
    <param name="num_worker_threads" value="2"/>
  </node>

  <include file="$(find romeo)/launch/vehicle.launch">
    <arg name="robot_id" value="$(arg robot_id)"/>
    <arg name="manager" value="manager"/>
    <arg name="x" value="$(arg x)"/>
    <arg name="y" value="$(arg y)"/>
    <arg name="orientation_deg" value="$(arg orientation_deg)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="gps" value="$(arg gps)"/>
    <arg name="gyro" value="$(arg gyro)"/>
    <arg name="use_gyro" value="$(arg use_gyro)"/>
    <arg name="truth_tf" value="$(arg truth_tf)"/>
    <arg name="world" value="$(arg world)"/>
    <arg name="laser" value="$(arg laser)"/>
    <arg name="sonar" value="$(arg sonar)"/>
    <arg name="scenario" value="$(arg scenario)"/>
    <arg name="paths" value="$(arg paths)"/>
    <arg name="overrides" value="$(arg overrides)"/>
    <arg name="ns" value="$(arg ns)"/>
    <arg name="diagnostic_period" value="$(arg diagnostic_period)"/>
    <arg name="robot_state_publisher" value="$(arg robot_state_publisher)"/>
  </include>

  <!-- Time starts once every nodelet of the vehicle is in the lockstep barrier (so that runs replay):
       wait_for counts the barrier members vehicle.launch loads, motion and odometry always, then
       ground_truth_tf, laser, sonar, gps_simulator, gyro_simulator, command_player, path_recorder and
       actors as their arguments say. A member that joins after time started is reported by name (a WARN from
       sim_clock): count it here. -->
  <node if="$(arg use_sim_time)" pkg="nodelet" type="nodelet" name="sim_clock"
        args="load romeo/SimClock $(arg ns)/manager" output="screen">
    <param name="real_time_factor" type="double" value="$(arg real_time_factor)"/>
    <param name="autostart" value="$(arg autostart)"/>
    <param name="clock_period" type="double" value="$(arg clock_period)"/>
    <param name="wait_for" type="int" value="$(eval 2 + int(truth_tf) + int(laser) + int(sonar) + int(gps) + int(gyro)
                                                + int(scenario != '') + int(paths) + int(actors != 'none'))"/>
    <param name="join_timeout" type="double" value="$(arg join_timeout)"/>
    <param name="stall_report" type="double" value="$(arg stall_report)"/>
    <rosparam param="wait_for_topics" subst_value="true">$(arg wait_for_topics)</rosparam>
    <rosparam param="participants" subst_value="true">$(arg participants)</rosparam>
  </node>

  <!-- The actors of this manager (/actors/states, /actors/markers, /actors/<name>/trigger), counted in
       wait_for above. Required: a bad actors file (an error naming the actor and the field) ends the launch. -->
  <node if="$(eval actors != 'none')" pkg="nodelet" type="nodelet" name="actors"
        args="load romeo/Actors $(arg ns)/manager" output="screen" required="true">
    <remap from="/clock" to="/clock_unheard_by_loaders"/>  <!-- as vehicle.launch's loaders -->
    <rosparam file="$(arg actors)" command="load" subst_value="false"/>
    <param if="$(eval actors_states_rate != '')" name="states_rate" type="double" value="$(arg actors_states_rate)"/>
  </node>

  <!-- In the vehicle's namespace, like everything of this launch: a nodelet publishes in its manager's
       namespace anyway (/romeo<id>/world_markers), and a second sim.launch for another robot_id must
       not replace this loader by name. -->
  <node if="$(arg world_markers)" ns="$(arg ns)" pkg="nodelet" type="nodelet" name="world_markers"
        args="load romeo/WorldMarkers manager" output="screen">
    <remap from="/clock" to="/clock_unheard_by_loaders"/>
    <param name="world" value="$(arg world)"/>
  </node>

  <!-- rviz cannot template a namespace: robot_rviz rewrites the config's romeo1 names to romeo<id>. -->
  <node if="$(arg rviz)" ns="$(arg ns)" pkg="romeo" type="robot_rviz" name="rviz"
        args="$(arg robot_id) $(arg rviz_config)"/>
</launch>

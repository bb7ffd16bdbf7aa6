<!-- The example guidance (docs/how-to.md, "Follow a path"): `path_follower` in the robot's namespace, in its
     own process, in the lockstep through the exact-participation helper. It follows the nav_msgs/Path
     latched on /<robot>/reference_path (frame map; it joins the lockstep once it has one, waiting up to
     join_timeout), reads scan and odom and map -> odom from tf, and commands cmd every period. Start the
     simulation with use_sim_time and participants:="[/<robot>/path_follower]", e.g.
       roslaunch romeo sim.launch use_sim_time:=true real_time_factor:=0 participants:="[/romeo1/path_follower]"
       roslaunch romeo path_follower.launch robot:=romeo1 safety_stop:=true
     Parameters (units, defaults): docs/parameters.md, "path_follower". -->
<launch>
  <arg name="robot" default="romeo1"/>
  <arg name="safety_stop" default="true"/>            <!-- brake for laser returns on the path ahead -->
  <arg name="max_speed" default="2.0"/>               <!-- m/s -->
  <arg name="max_lateral_acceleration" default="1.0"/> <!-- m/s^2: v^2 |curvature| on the path's curves -->
  <arg name="braking_deceleration" default="0.8"/>    <!-- m/s^2: before curves, the path's end, obstacles -->
  <arg name="lookahead_min" default="2.5"/>           <!-- m at standstill -->
  <arg name="lookahead_gain" default="1.0"/>          <!-- s: m of lookahead per m/s -->
  <arg name="lookahead_max" default="8.0"/>           <!-- m -->
  <arg name="goal_tolerance" default="0.2"/>          <!-- m of path left at which it stops -->
  <arg name="stop_margin" default="1.5"/>             <!-- m beyond v^2 / (2 braking_deceleration) -->
  <arg name="corridor_margin" default="0.3"/>         <!-- m beside the body's half width -->
  <arg name="period" default="0.05"/>                 <!-- s between commands -->
  <arg name="lag" default="0.05"/>                    <!-- s the clock may run ahead of it -->
  <arg name="tf_timeout" default="2.0"/>              <!-- wall s to wait for map -> odom at an odom stamp -->
  <arg name="join_timeout" default="60.0"/>           <!-- wall s to wait for the path and the lockstep -->

  <node ns="$(arg robot)" pkg="romeo" type="path_follower" name="path_follower" output="screen" required="true">
    <param name="safety_stop" value="$(arg safety_stop)"/>
    <param name="max_speed" type="double" value="$(arg max_speed)"/>
    <param name="max_lateral_acceleration" type="double" value="$(arg max_lateral_acceleration)"/>
    <param name="braking_deceleration" type="double" value="$(arg braking_deceleration)"/>
    <param name="lookahead_min" type="double" value="$(arg lookahead_min)"/>
    <param name="lookahead_gain" type="double" value="$(arg lookahead_gain)"/>
    <param name="lookahead_max" type="double" value="$(arg lookahead_max)"/>
    <param name="goal_tolerance" type="double" value="$(arg goal_tolerance)"/>
    <param name="stop_margin" type="double" value="$(arg stop_margin)"/>
    <param name="corridor_margin" type="double" value="$(arg corridor_margin)"/>
    <param name="period" type="double" value="$(arg period)"/>
    <param name="lag" type="double" value="$(arg lag)"/>
    <param name="tf_timeout" type="double" value="$(arg tf_timeout)"/>
    <param name="join_timeout" type="double" value="$(arg join_timeout)"/>
  </node>
</launch>

<!-- A fleet of simulated ROMEO-4R vehicles in one nodelet manager (/fleet_manager), sharing one world:
     `roslaunch romeo fleet.launch fleet:=$(rospack find romeo)/config/fleet.yaml`.
     The fleet file lists {id, x, y, orientation[, overrides][, commands]}; a bad entry stops everything
     before anything starts, with the entry named. Vehicles see each other in their lasers and sonars. -->
<launch>
  <arg name="fleet" default="$(find romeo)/config/fleet.yaml"/>
  <arg name="world" default="$(find romeo)/maps/campus.bt"/>
  <arg name="seed" default="0"/>
  <arg name="use_gyro" default="true"/>
  <arg name="laser" default="true"/>
  <arg name="sonar" default="true"/>
  <arg name="gps" default="true"/>
  <arg name="gyro" default="true"/>
  <arg name="truth_tf" default="true"/>
  <arg name="world_markers" default="true"/>
  <arg name="robot_state_publisher" default="false"/>  <!-- true: a robot_state_publisher process per vehicle
                                                        instead of romeo/JointTf in the manager -->
  <arg name="use_sim_time" default="false"/>
  <arg name="real_time_factor" default="1.0"/>
  <arg name="autostart" default="true"/>
  <arg name="clock_period" default="0.05"/>      <!-- s of simulated time between /clock messages: many nodes listen -->
  <arg name="ids" default="[]"/>                 <!-- only these robot ids (a YAML list), to split a fleet -->
  <!-- the managers of a split fleet (node names, the clock's first): with use_sim_time stepped in one
       lockstep, on wall time sharing their vehicles' states; see fleet_two_hosts.launch; [] this manager alone -->
  <arg name="managers" default="[]"/>
  <arg name="join_timeout" default="60.0"/>      <!-- s the clock of a split fleet waits for every manager,
                                                     and the clock for its participants' first answers -->
  <!-- with use_sim_time, nodes outside the simulation in its lockstep (docs/fleets.md, "Guidance in the loop"):
       topics the clock waits for ("[{topic: /romeo1/cmd, period: 0.05, lag: 0.05}]") and exact participants
       (node names) it waits for before time starts ("[/guidance]") -->
  <arg name="wait_for_topics" default="[]"/>
  <arg name="participants" default="[]"/>
  <arg name="manager" default="fleet_manager"/>  <!-- node name: a second manager needs another one -->
  <arg name="machine" default=""/>               <!-- run the manager on this <machine> (see fleet_two_hosts.launch) -->
  <arg name="threads" default="2"/>
  <!-- s between reports on /diagnostics per nodelet (docs/diagnostics.md); 0: none. While nobody subscribes
       to /diagnostics nothing is computed, so the default costs a fleet almost nothing. -->
  <arg name="diagnostic_period" default="1.0"/>
  <arg name="params" default="true"/>            <!-- false: the fleet parameters are already loaded (second manager) -->
  <arg name="consumers" default="false"/>        <!-- benchmark: a romeo/SensorConsumer per vehicle in the manager -->
  <arg name="tally" default="false"/>            <!-- benchmark: /benchmark/consumed per simulated second -->
  <arg name="rviz" default="false"/>             <!-- open rviz on the whole fleet (fleet_rviz builds its config) -->
  <!-- scripted actors (docs/world.md), in every manager of the fleet; none (the default): a world without them -->
  <arg name="actors" default="none"/>
  <!-- Hz of /actors/states over the actors file's states_rate; empty: the file's (its default: every step) -->
  <arg name="actors_states_rate" default=""/>

  <param if="$(arg params)" name="/use_sim_time" value="$(arg use_sim_time)"/>
  <!-- /actors/actors: checked by fleet_manager before anything starts, then read by its romeo/Actors. -->
  <rosparam if="$(eval params and actors != 'none')" ns="actors" file="$(arg actors)" command="load"/>
  <param if="$(eval params and actors != 'none' and actors_states_rate != '')" name="actors/states_rate" type="double"
         value="$(arg actors_states_rate)"/>

  <group if="$(arg params)" ns="fleet">
    <rosparam file="$(arg fleet)" command="load"/>
    <param name="robot_description" textfile="$(find romeo)/urdf/romeo.urdf"/>
    <group ns="defaults">
      <rosparam ns="motion" file="$(find romeo)/config/vehicle.yaml" command="load"/>
      <rosparam ns="odometry" file="$(find romeo)/config/odometry.yaml" command="load"/>
      <rosparam ns="laser" file="$(find romeo)/config/laser.yaml" command="load"/>
      <rosparam ns="sonar" file="$(find romeo)/config/sonar.yaml" command="load"/>
      <rosparam ns="gps_simulator" file="$(find romeo)/config/gps.yaml" command="load"/>
      <rosparam ns="gyro_simulator" file="$(find romeo)/config/gyro.yaml" command="load"/>
      <rosparam ns="ground_truth_tf">{}</rosparam>
      <rosparam ns="command_player">{rate: 10.0, lead: 0.5}</rosparam>
      <rosparam ns="joint_tf">{}</rosparam>
    </group>
  </group>

  <node pkg="romeo" type="fleet_manager" name="$(arg manager)" machine="$(arg machine)" output="screen" required="true">
    <param name="world" value="$(arg world)"/>
    <param name="seed" type="int" value="$(arg seed)"/>
    <param name="use_gyro" value="$(arg use_gyro)"/>
    <param name="laser" value="$(arg laser)"/>
    <param name="sonar" value="$(arg sonar)"/>
    <param name="gps" value="$(arg gps)"/>
    <param name="gyro" value="$(arg gyro)"/>
    <param name="truth_tf" value="$(arg truth_tf)"/>
    <param name="world_markers" value="$(arg world_markers)"/>
    <param name="robot_state_publisher" value="$(arg robot_state_publisher)"/>
    <param name="num_worker_threads" type="int" value="$(arg threads)"/>
    <param name="consumers" value="$(arg consumers)"/>
    <param name="tally" value="$(arg tally)"/>
    <param name="diagnostic_period" type="double" value="$(arg diagnostic_period)"/>
    <param name="actors" value="$(eval actors != 'none')"/>
    <rosparam param="ids" subst_value="true">$(arg ids)</rosparam>
    <param if="$(arg use_sim_time)" name="sim_clock/real_time_factor" type="double" value="$(arg real_time_factor)"/>
    <param if="$(arg use_sim_time)" name="sim_clock/autostart" value="$(arg autostart)"/>
    <param if="$(arg use_sim_time)" name="sim_clock/clock_period" type="double" value="$(arg clock_period)"/>
    <rosparam if="$(arg use_sim_time)" param="sim_clock/managers" subst_value="true">$(arg managers)</rosparam>
    <param if="$(arg use_sim_time)" name="sim_clock/join_timeout" type="double" value="$(arg join_timeout)"/>
    <rosparam if="$(arg use_sim_time)" param="sim_clock/wait_for_topics" subst_value="true">$(arg wait_for_topics)</rosparam>
    <rosparam if="$(arg use_sim_time)" param="sim_clock/participants" subst_value="true">$(arg participants)</rosparam>
    <!-- On wall time the same managers share their vehicles' states instead (romeo/FleetShare). -->
    <rosparam unless="$(arg use_sim_time)" param="fleet_share/managers" subst_value="true">$(arg managers)</rosparam>
  </node>

  <node if="$(arg rviz)" pkg="romeo" type="fleet_rviz" name="rviz" args="$(arg fleet)"/>
</launch>

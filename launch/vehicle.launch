<!-- One ROMEO-4R vehicle's simulation nodelets, loaded into an existing nodelet manager.
     Included by sim.launch (one vehicle, its own manager) and later by fleet launches (one shared manager).
     Everything lives in namespace romeo<robot_id>; frames are romeo<robot_id>/... -->
<launch>
  <arg name="robot_id" default="1"/>
  <arg name="manager" default="manager"/>       <!-- nodelet manager, resolved inside the robot namespace -->
  <arg name="x" default="0.0"/>                 <!-- m, world frame `map` -->
  <arg name="y" default="0.0"/>                 <!-- m -->
  <arg name="orientation_deg" default="0.0"/>   <!-- degrees from +Y, CCW (seed); REP-103 yaw = this + 90 -->
  <arg name="seed" default="0"/>                <!-- base seed; every sensor of every robot derives its own stream -->
  <arg name="gps" default="true"/>              <!-- load romeo/GpsSimulator: gps/fix, gps/vel -->
  <arg name="gyro" default="true"/>             <!-- load romeo/GyroSimulator: gyro -->
  <arg name="use_gyro" default="true"/>         <!-- odometry heading from the gyro topic -->
  <arg name="truth_tf" default="true"/>         <!-- simulation-only map -> odom so rviz shows the true pose -->
  <arg name="world" default="$(find romeo)/maps/campus.bt"/>  <!-- OctoMap .bt/.ot, shared per manager -->
  <arg name="laser" default="true"/>
  <arg name="sonar" default="true"/>
  <arg name="scenario" default=""/>             <!-- YAML with `commands: [[t, speed, curvature], ...]` to play onto cmd -->
  <arg name="paths" default="true"/>            <!-- display support: path/ground_truth, path/odom, path/gps for rviz -->
  <!-- A YAML of {<nodelet>: {<parameter>: value}} (as a fleet entry's overrides) loaded over config/*.yaml,
       e.g. $(find romeo)/config/seed_timing.yaml -->
  <arg name="overrides" default=""/>
  <arg name="ns" default="romeo$(arg robot_id)"/>
  <arg name="diagnostic_period" default="1.0"/>  <!-- s between reports on /diagnostics; 0: none -->
  <!-- The link frames (fixed joints on /tf_static, steering and wheels on /tf from joint_states): romeo/JointTf
       in the manager, or with true a robot_state_publisher process. Debian's robot_state_publisher asks the
       master for tf_prefix three times per joint_states message, which flat out keeps rosmaster busy. -->
  <arg name="robot_state_publisher" default="false"/>

  <group ns="$(arg ns)">
    <param name="robot_description" textfile="$(find romeo)/urdf/romeo.urdf"/>
    <param name="frame_prefix" value="$(arg ns)"/>
    <param name="diagnostic_period" type="double" value="$(arg diagnostic_period)"/>

    <!-- A loader process only asks the manager to load its nodelet, then waits to unload it: it has no use
         for simulated time, and hearing /clock cost each one some 2.5 % of a core flat out (and the manager a
         send per loader per clock message). Its remaps are its nodelet's too: none of these uses /clock. -->
    <group>
    <remap from="/clock" to="/clock_unheard_by_loaders"/>
    <node pkg="nodelet" type="nodelet" name="motion" args="load romeo/MotionSimulator $(arg manager)" output="screen">
      <rosparam file="$(find romeo)/config/vehicle.yaml" command="load"/>
      <param name="x" type="double" value="$(arg x)"/>
      <param name="y" type="double" value="$(arg y)"/>
      <param name="orientation_deg" type="double" value="$(arg orientation_deg)"/>
      <param name="seed" type="int" value="$(arg seed)"/>
      <param name="robot_id" type="int" value="$(arg robot_id)"/>
      <param name="world" value="$(arg world)"/>  <!-- what the collision check hits -->
    </node>

    <node pkg="nodelet" type="nodelet" name="odometry" args="load romeo/Odometry $(arg manager)" output="screen">
      <rosparam file="$(find romeo)/config/odometry.yaml" command="load"/>
      <!-- The sensors' error model, from the files that describe them: the covariance is stated from it. -->
      <rosparam ns="dcx" file="$(find romeo)/config/vehicle.yaml" command="load"/>
      <rosparam ns="gyro" file="$(find romeo)/config/gyro.yaml" command="load"/>
      <param name="use_gyro" value="$(arg use_gyro)"/>
    </node>

    <node if="$(arg laser)" pkg="nodelet" type="nodelet" name="laser" args="load romeo/LaserSimulator $(arg manager)"
          output="screen">
      <rosparam file="$(find romeo)/config/laser.yaml" command="load"/>
      <param name="world" value="$(arg world)"/>
      <param name="seed" type="int" value="$(arg seed)"/>
      <param name="robot_id" type="int" value="$(arg robot_id)"/>
    </node>

    <node if="$(arg sonar)" pkg="nodelet" type="nodelet" name="sonar" args="load romeo/SonarSimulator $(arg manager)"
          output="screen">
      <rosparam file="$(find romeo)/config/sonar.yaml" command="load"/>
      <param name="world" value="$(arg world)"/>
      <param name="seed" type="int" value="$(arg seed)"/>
      <param name="robot_id" type="int" value="$(arg robot_id)"/>
    </node>

    <node if="$(arg gps)" pkg="nodelet" type="nodelet" name="gps_simulator" args="load romeo/GpsSimulator $(arg manager)" output="screen">
      <rosparam file="$(find romeo)/config/gps.yaml" command="load"/>
      <param name="seed" type="int" value="$(arg seed)"/>
      <param name="robot_id" type="int" value="$(arg robot_id)"/>
    </node>

    <node if="$(arg gyro)" pkg="nodelet" type="nodelet" name="gyro_simulator" args="load romeo/GyroSimulator $(arg manager)" output="screen">
      <rosparam file="$(find romeo)/config/gyro.yaml" command="load"/>
      <param name="seed" type="int" value="$(arg seed)"/>
      <param name="robot_id" type="int" value="$(arg robot_id)"/>
    </node>

    <node if="$(arg truth_tf)" pkg="nodelet" type="nodelet" name="ground_truth_tf"
          args="load romeo/GroundTruthTf $(arg manager)" output="screen">
      <param name="robot_id" type="int" value="$(arg robot_id)"/>
    </node>

    <node if="$(eval scenario != '')" pkg="nodelet" type="nodelet" name="command_player"
          args="load romeo/CommandPlayer $(arg manager)" output="screen">
      <rosparam file="$(arg scenario)" command="load"/>
      <param name="robot_id" type="int" value="$(arg robot_id)"/>
    </node>

    <!-- Display support (simulation and display only): the datum of the GPS path is the GPS's own,
         so config/gps.yaml is loaded here too (the recorder reads only its datum_* keys). -->
    <node if="$(arg paths)" pkg="nodelet" type="nodelet" name="path_recorder"
          args="load romeo/PathRecorder $(arg manager)" output="screen">
      <rosparam file="$(find romeo)/config/gps.yaml" command="load"/>
      <rosparam file="$(find romeo)/config/paths.yaml" command="load"/>
      <param name="robot_id" type="int" value="$(arg robot_id)"/>
    </node>

    <node unless="$(arg robot_state_publisher)" pkg="nodelet" type="nodelet" name="joint_tf"
          args="load romeo/JointTf $(arg manager)" output="screen"/>
    </group>
    <node if="$(arg robot_state_publisher)" pkg="robot_state_publisher" type="robot_state_publisher"
          name="robot_state_publisher">
      <param name="tf_prefix" value="$(arg ns)"/>
      <!-- Above the joint_states rate, so that it never drops one (it throttles by ROS time). -->
      <param name="publish_frequency" value="100.0"/>
    </node>

    <!-- Last, so that it wins over the nodelets' own files above (roslaunch keeps the last value set). -->
    <rosparam if="$(eval overrides != '')" file="$(arg overrides)" command="load"/>
  </group>
</launch>

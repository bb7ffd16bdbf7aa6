<!-- One vehicle's device emulators, loaded into an existing nodelet manager next to the simulator's
     MotionSimulator: each is the device end of a pseudo-terminal whose slave is linked at
     <port_dir>/romeo<id>_<device> (e.g. /tmp/romeo1_gps), fed by ground_truth and the same noise and
     caster models and config files as the simulators. The DCX emulator drives the physics: it publishes
     set-points on hil/cmd and reads the simulated DCX measurements from hil/dcx (see hil.launch). -->
<launch>
  <arg name="robot_id" default="1"/>
  <arg name="manager" default="manager"/>
  <arg name="ns" default="romeo$(arg robot_id)"/>
  <arg name="seed" default="0"/>
  <arg name="world" default="$(find romeo)/maps/campus.bt"/>
  <arg name="port_dir" default="/tmp"/>
  <arg name="gps" default="true"/>
  <arg name="gyro" default="true"/>
  <arg name="laser" default="true"/>
  <arg name="sonar" default="true"/>
  <arg name="dcx_baud" default="115200"/>
  <arg name="gps_baud" default="38400"/>
  <arg name="gyro_baud" default="38400"/>
  <arg name="sonar_baud" default="38400"/>

  <group ns="$(arg ns)">
    <node pkg="nodelet" type="nodelet" name="dcx_emulator" args="load romeo/DcxEmulator $(arg manager)" output="screen">
      <rosparam file="$(find romeo)/config/vehicle.yaml" command="load"/>
      <param name="port" value="$(arg port_dir)/$(arg ns)_dcx"/>
      <param name="baud" type="int" value="$(arg dcx_baud)"/>
    </node>

    <node if="$(arg gps)" pkg="nodelet" type="nodelet" name="gps_emulator" args="load romeo/NmeaGpsEmulator $(arg manager)"
          output="screen">
      <rosparam file="$(find romeo)/config/gps.yaml" command="load"/>
      <param name="seed" type="int" value="$(arg seed)"/>
      <param name="robot_id" type="int" value="$(arg robot_id)"/>
      <param name="port" value="$(arg port_dir)/$(arg ns)_gps"/>
      <param name="baud" type="int" value="$(arg gps_baud)"/>
    </node>

    <node if="$(arg gyro)" pkg="nodelet" type="nodelet" name="gyro_emulator" args="load romeo/Dsp3000Emulator $(arg manager)"
          output="screen">
      <rosparam file="$(find romeo)/config/gyro.yaml" command="load"/>
      <param name="seed" type="int" value="$(arg seed)"/>
      <param name="robot_id" type="int" value="$(arg robot_id)"/>
      <param name="port" value="$(arg port_dir)/$(arg ns)_gyro"/>
      <param name="baud" type="int" value="$(arg gyro_baud)"/>
    </node>

    <!-- The LMS powers up at 9600; the driver switches it to its working rate. -->
    <node if="$(arg laser)" pkg="nodelet" type="nodelet" name="laser_emulator" args="load romeo/SickLmsEmulator $(arg manager)"
          output="screen">
      <rosparam file="$(find romeo)/config/laser.yaml" command="load"/>
      <param name="world" value="$(arg world)"/>
      <param name="seed" type="int" value="$(arg seed)"/>
      <param name="robot_id" type="int" value="$(arg robot_id)"/>
      <param name="port" value="$(arg port_dir)/$(arg ns)_laser"/>
    </node>

    <node if="$(arg sonar)" pkg="nodelet" type="nodelet" name="sonar_emulator" args="load romeo/SonarEmulator $(arg manager)"
          output="screen">
      <rosparam file="$(find romeo)/config/sonar.yaml" command="load"/>
      <param name="world" value="$(arg world)"/>
      <param name="seed" type="int" value="$(arg seed)"/>
      <param name="robot_id" type="int" value="$(arg robot_id)"/>
      <param name="port" value="$(arg port_dir)/$(arg ns)_sonar"/>
      <param name="baud" type="int" value="$(arg sonar_baud)"/>
    </node>
  </group>
</launch>

<?xml version="1.0"?>
<package format="3">
  <name>romeo</name>
  <version>0.1.0</version>
  <description>
    Simulator of the Hardware Abstraction Module (HAM) of ROMEO-4R, an Ackermann-steered electric
    vehicle: the original HAM's kinematic and dynamic model, motor-controller, GPS and gyro data, and laser
    and sonar casters against a 3-D OctoMap world, as nodelets with the same topics as the hardware.
  </description>
  <maintainer email="romeo@example.org">romeo developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>

  <build_depend>message_generation</build_depend>
  <exec_depend>message_runtime</exec_depend>

  <depend>roscpp</depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <depend>std_msgs</depend>
  <depend>std_srvs</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>urdf</depend>
  <depend>rosgraph_msgs</depend>
  <depend>tf2_msgs</depend>
  <depend>topic_tools</depend>
  <depend>diagnostic_updater</depend>         <!-- every driver, emulator and simulator on /diagnostics -->
  <depend>diagnostic_msgs</depend>
  <depend>eigen</depend>
  <depend>octomap</depend>
  <depend>geographiclib</depend>
  <build_depend>yaml-cpp</build_depend>
  <build_depend>libpng-dev</build_depend>
  <build_depend>librandom123-dev</build_depend>   <!-- Philox, header-only: src/core/random.cpp -->

  <exec_depend>robot_state_publisher</exec_depend>
  <exec_depend>rviz</exec_depend>              <!-- sim.launch rviz:=true, robot_rviz -->
  <depend>roslaunch</depend>
  <!-- the scenario runner (src/romeo/scenario, scripts/scenario; also scripts/screenshot_check) -->
  <exec_depend>rospy</exec_depend>
  <exec_depend>rospkg</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>

  <test_depend>rostest</test_depend>
  <test_depend>rosunit</test_depend>
  <test_depend>gtest</test_depend>

  <export>
    <nodelet plugin="${prefix}/nodelets.xml"/>
  </export>
</package>

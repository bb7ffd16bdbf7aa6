cmake_minimum_required(VERSION 3.16)
project(romeo)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(catkin REQUIRED COMPONENTS
  roscpp nodelet pluginlib message_generation
  std_msgs std_srvs geometry_msgs nav_msgs sensor_msgs visualization_msgs
  tf2 tf2_ros urdf rosgraph_msgs tf2_msgs topic_tools diagnostic_updater diagnostic_msgs)
find_package(Eigen3 REQUIRED)
find_package(octomap REQUIRED)
find_package(Threads REQUIRED)
find_package(yaml-cpp REQUIRED)  # map tools only
find_package(PNG REQUIRED)       # map tools only
# Debian ships GeographicLib's find module outside CMake's default path.
list(APPEND CMAKE_MODULE_PATH /usr/share/cmake/geographiclib)
find_package(GeographicLib REQUIRED)

add_message_files(FILES ConsumedSecond.msg DriveCommand.msg DcxState.msg)
generate_messages(DEPENDENCIES std_msgs)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES romeo_core romeo_ros
  CATKIN_DEPENDS roscpp nodelet message_runtime std_msgs std_srvs geometry_msgs nav_msgs sensor_msgs
                 visualization_msgs tf2 tf2_ros urdf diagnostic_updater diagnostic_msgs
  DEPENDS EIGEN3 OCTOMAP GeographicLib)

set(ROMEO_WARNINGS -Wall -Wextra)

# --- romeo_core: the ROS-free model, noise, casting and protocol code (std, Eigen, OctoMap) ---
add_library(romeo_core
  # vehicle model (the seed)
  src/core/ackermann.cpp
  src/core/command_guard.cpp
  src/core/command_script.cpp
  src/core/config_check.cpp
  src/core/consumer_tally.cpp
  src/core/dcx_sensor.cpp
  src/core/fleet_config.cpp
  src/core/fleet_registry.cpp
  src/core/ham_args.cpp
  src/core/kinematics.cpp
  src/core/motion_config.cpp
  src/core/odometry_integrator.cpp
  src/core/twist_command.cpp
  src/core/vehicle_config.cpp
  src/core/vehicle_model.cpp
  # world and casting
  src/core/cast_scene.cpp
  src/core/castray_reference.cpp
  src/core/laser_scanner.cpp
  src/core/occupancy_map.cpp
  src/core/octree_builder.cpp
  src/core/ray_caster.cpp
  src/core/ray_caster_build.cpp
  src/core/ray_caster_march.cpp
  src/core/scene.cpp
  src/core/sonar_ring.cpp
  src/core/step_barrier.cpp
  src/core/world.cpp
  src/core/world_cache.cpp
  src/core/world_voxels.cpp
  # sensor error models
  src/core/allan.cpp
  src/core/gauss_markov.cpp
  src/core/geodesy.cpp
  src/core/gnss_model.cpp
  src/core/gnss_profile.cpp
  src/core/gyro_model.cpp
  src/core/random.cpp
  src/core/sample_clock.cpp
  src/core/step_grid.cpp
  # display and teleop support
  src/core/path_buffer.cpp
  src/core/teleop_keys.cpp
  # device protocols
  src/core/dcx_controller.cpp
  src/core/dcx_link.cpp
  src/core/dcx_protocol.cpp
  src/core/dsp3000.cpp
  src/core/dsp3000_device.cpp
  src/core/nmea_encode.cpp
  src/core/nmea_fields.cpp
  src/core/nmea_fix.cpp
  src/core/nmea_gnss.cpp
  src/core/nmea_parse.cpp
  src/core/nmea_splitter.cpp
  src/core/sick_lms.cpp
  src/core/sick_lms_commands.cpp
  src/core/sick_lms_device.cpp
  src/core/sick_lms_startup.cpp
  src/core/sick_lms_status.cpp
  src/core/sonar_line.cpp
  # serial lines: ports, pseudo-terminals, pacing, reconnection (POSIX)
  src/core/backoff.cpp
  src/core/device_clock.cpp
  src/core/emulated_port.cpp
  src/core/line_capture.cpp
  src/core/paced_writer.cpp
  src/core/pseudo_terminal.cpp
  src/core/replay_line.cpp
  src/core/serial_line.cpp
  src/core/serial_port.cpp
  src/core/serial_session.cpp)
target_include_directories(romeo_core PUBLIC include ${EIGEN3_INCLUDE_DIRS} ${OCTOMAP_INCLUDE_DIRS}
                                              ${GeographicLib_INCLUDE_DIRS})
# Counter-based noise (src/core/random.cpp): Random123's Philox, header-only (Debian librandom123-dev).
find_path(RANDOM123_INCLUDE_DIR Random123/philox.h)
if(NOT RANDOM123_INCLUDE_DIR)
  message(FATAL_ERROR "Random123/philox.h not found: install the Debian package librandom123-dev")
endif()
target_include_directories(romeo_core PRIVATE ${RANDOM123_INCLUDE_DIR})
target_link_libraries(romeo_core PUBLIC ${OCTOMAP_LIBRARIES} ${GeographicLib_LIBRARIES} Threads::Threads)
target_compile_options(romeo_core PRIVATE ${ROMEO_WARNINGS})

# --- romeo_ros: node handles, parameters, publishers, tf ---
add_library(romeo_ros
  src/ros/command_input.cpp
  src/ros/command_player.cpp
  src/ros/consumer_tally_node.cpp
  src/ros/dcx_driver.cpp
  src/ros/dcx_emulator.cpp
  src/ros/dcx_publisher.cpp
  src/ros/dead_reckoning.cpp
  src/ros/diagnostics.cpp
  src/ros/dsp3000_driver.cpp
  src/ros/dsp3000_emulator.cpp
  src/ros/emulated_line.cpp
  src/ros/fleet_spawner.cpp
  src/ros/gps_publisher.cpp
  src/ros/gps_simulator.cpp
  src/ros/gps_truth_model.cpp
  src/ros/ground_truth_tf.cpp
  src/ros/gyro_publisher.cpp
  src/ros/gyro_simulator.cpp
  src/ros/gyro_truth_model.cpp
  src/ros/joint_states_publisher.cpp
  src/ros/joint_tf.cpp
  src/ros/laser_publisher.cpp
  src/ros/laser_simulator.cpp
  src/ros/laser_truth_model.cpp
  src/ros/motion_simulator.cpp
  src/ros/nodelet_host.cpp
  src/ros/nmea_gps_driver.cpp
  src/ros/nmea_gps_emulator.cpp
  src/ros/numbered_publisher.cpp
  src/ros/params.cpp
  src/ros/path_recorder.cpp
  src/ros/sensor_consumer.cpp
  src/ros/sensor_seed.cpp
  src/ros/serial_params.cpp
  src/ros/sick_lms_driver.cpp
  src/ros/sick_lms_emulator.cpp
  src/ros/sim_clock.cpp
  src/ros/sonar_driver.cpp
  src/ros/sonar_emulator.cpp
  src/ros/sonar_publisher.cpp
  src/ros/sonar_simulator.cpp
  src/ros/sonar_truth_model.cpp
  src/ros/teleop.cpp
  src/ros/truth_feed.cpp
  src/ros/truth_state.cpp
  src/ros/urdf_mount.cpp
  src/ros/world_markers.cpp
  src/ros/world_params.cpp
  src/ros/worker_pool.cpp)
target_include_directories(romeo_ros PUBLIC include ${catkin_INCLUDE_DIRS})
target_link_libraries(romeo_ros PUBLIC romeo_core ${catkin_LIBRARIES})
target_compile_options(romeo_ros PRIVATE ${ROMEO_WARNINGS})
add_dependencies(romeo_ros ${PROJECT_NAME}_generate_messages_cpp ${catkin_EXPORTED_TARGETS})

# --- nodelets: a few lines each on top of romeo_ros ---
add_library(romeo_nodelets
  # simulation
  src/nodelets/command_player_nodelet.cpp
  src/nodelets/gps_simulator_nodelet.cpp
  src/nodelets/ground_truth_tf_nodelet.cpp
  src/nodelets/gyro_simulator_nodelet.cpp
  src/nodelets/joint_tf_nodelet.cpp
  src/nodelets/laser_simulator_nodelet.cpp
  src/nodelets/motion_simulator_nodelet.cpp
  src/nodelets/sim_clock_nodelet.cpp
  src/nodelets/odometry_nodelet.cpp
  src/nodelets/path_recorder_nodelet.cpp
  src/nodelets/sonar_simulator_nodelet.cpp
  src/nodelets/world_markers_nodelet.cpp
  # benchmark consumers (scripts/scale_benchmark)
  src/nodelets/consumer_tally_nodelet.cpp
  src/nodelets/sensor_consumer_nodelet.cpp
  # hardware drivers (serial ports)
  src/nodelets/dcx_driver_nodelet.cpp
  src/nodelets/dsp3000_driver_nodelet.cpp
  src/nodelets/nmea_gps_driver_nodelet.cpp
  src/nodelets/sick_lms_driver_nodelet.cpp
  src/nodelets/sonar_driver_nodelet.cpp
  # device emulators (pseudo-terminals), for hil.launch
  src/nodelets/dcx_emulator_nodelet.cpp
  src/nodelets/dsp3000_emulator_nodelet.cpp
  src/nodelets/nmea_gps_emulator_nodelet.cpp
  src/nodelets/sick_lms_emulator_nodelet.cpp
  src/nodelets/sonar_emulator_nodelet.cpp)
target_link_libraries(romeo_nodelets romeo_ros)
target_compile_options(romeo_nodelets PRIVATE ${ROMEO_WARNINGS})

# --- executables ---
add_executable(ham_simulator src/ham_simulator.cpp)
target_link_libraries(ham_simulator romeo_core)
target_compile_options(ham_simulator PRIVATE ${ROMEO_WARNINGS})

add_executable(fleet_manager src/fleet_manager.cpp)
target_link_libraries(fleet_manager romeo_ros)
target_compile_options(fleet_manager PRIVATE ${ROMEO_WARNINGS})

# The scale benchmark's external consumer (`rosrun romeo sensor_consumer`).
add_executable(sensor_consumer src/sensor_consumer.cpp)
target_link_libraries(sensor_consumer romeo_ros)
target_compile_options(sensor_consumer PRIVATE ${ROMEO_WARNINGS})

# Keyboard teleop (`rosrun romeo teleop`): the terminal handling lives with the program, not in a library.
add_executable(teleop src/teleop/teleop.cpp src/teleop/raw_terminal.cpp)
target_link_libraries(teleop romeo_ros)
target_compile_options(teleop PRIVATE ${ROMEO_WARNINGS})

# Map tools (`rosrun romeo scene_to_bt|occupancy_to_bt`) and the caster benchmark: YAML and images are
# read here, never in romeo_core.
add_library(romeo_map_input STATIC
  src/tools/image_io.cpp
  src/tools/occupancy_yaml.cpp
  src/tools/scene_yaml.cpp
  src/tools/tree_output.cpp
  src/tools/yaml_reader.cpp)
target_include_directories(romeo_map_input PUBLIC src/tools ${PNG_INCLUDE_DIRS})
target_link_libraries(romeo_map_input PUBLIC romeo_core yaml-cpp ${PNG_LIBRARIES})
target_compile_options(romeo_map_input PRIVATE ${ROMEO_WARNINGS})
foreach(tool scene_to_bt occupancy_to_bt)
  add_executable(${tool} src/tools/${tool}.cpp)
  target_link_libraries(${tool} romeo_map_input)
  target_compile_options(${tool} PRIVATE ${ROMEO_WARNINGS})
endforeach()
# `rosrun romeo capture_info FILE [--records]`: checks a line capture and prints what it holds.
add_executable(capture_info src/tools/capture_info.cpp)
target_link_libraries(capture_info romeo_core)
target_compile_options(capture_info PRIVATE ${ROMEO_WARNINGS})
# What the NMEA driver makes of a receiver's capture (`rosrun romeo nmea_fix_dump capture.log`); the
# corpus check (test/nmea_corpus_check) compares its output with pynmea2's reading of the same logs.
add_executable(nmea_fix_dump src/tools/nmea_fix_dump.cpp)
target_link_libraries(nmea_fix_dump romeo_core)
target_compile_options(nmea_fix_dump PRIVATE ${ROMEO_WARNINGS})
add_executable(caster_benchmark src/tools/caster_benchmark.cpp)
target_link_libraries(caster_benchmark romeo_core Threads::Threads)
target_compile_options(caster_benchmark PRIVATE ${ROMEO_WARNINGS})
target_compile_definitions(caster_benchmark PRIVATE ROMEO_DEFAULT_WORLD="${PROJECT_SOURCE_DIR}/maps/campus.bt")

install(TARGETS romeo_core romeo_ros romeo_nodelets
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION})
install(TARGETS ham_simulator fleet_manager sensor_consumer teleop scene_to_bt occupancy_to_bt caster_benchmark
  nmea_fix_dump capture_info
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/romeo/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY launch urdf maps config rviz DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(PROGRAMS scripts/robot_rviz scripts/fleet_rviz DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(FILES nodelets.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  find_package(roslaunch REQUIRED)
  include(test/tests.cmake)
endif()

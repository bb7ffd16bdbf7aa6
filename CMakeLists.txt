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

# The Python package romeo (src/romeo: romeo.lockstep, the client helper of the lockstep) next to the
# generated romeo.msg and romeo.srv, in devel and in install.
catkin_python_setup()

add_message_files(FILES ActorState.msg ActorStates.msg ActorSync.msg Clearance.msg Collision.msg ConsumedSecond.msg DriveCommand.msg DcxState.msg FleetStep.msg
  FleetAdvance.msg LockstepInputs.msg LockstepAnswer.msg TruthBatch.msg)
add_service_files(FILES JoinLockstep.srv ResetSimulation.srv SetPose.srv StepSimulation.srv)
generate_messages(DEPENDENCIES std_msgs geometry_msgs)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES romeo_core romeo_ros
  CATKIN_DEPENDS roscpp nodelet message_runtime std_msgs std_srvs geometry_msgs nav_msgs sensor_msgs
                 visualization_msgs tf2 tf2_ros urdf diagnostic_updater diagnostic_msgs
  DEPENDS EIGEN3 OCTOMAP GeographicLib)

set(ROMEO_WARNINGS -Wall -Wextra)

# --- romeo_core: the ROS-free model, noise, casting and protocol code (std, Eigen, OctoMap) ---
add_library(romeo_core
  # shared: configuration checks, throttled logging, counter-based random numbers
  src/core/common/config_check.cpp
  src/core/common/random.cpp
  # vehicle model: kinematics, first-order lags, limits, command guard (the original HAM)
  src/core/vehicle/command_guard.cpp
  src/core/vehicle/command_script.cpp
  src/core/vehicle/dcx_errors.cpp
  src/core/vehicle/dcx_measurement.cpp
  src/core/vehicle/ham_args.cpp
  src/core/vehicle/kinematics.cpp
  src/core/vehicle/motion_config.cpp
  src/core/vehicle/twist_command.cpp
  src/core/vehicle/vehicle_config.cpp
  src/core/vehicle/vehicle_model.cpp
  src/core/vehicle/wheel_geometry.cpp
  # odometry from dcx and gyro
  src/core/odometry/dead_reckoning_covariance.cpp
  src/core/odometry/odometry_integrator.cpp
  # world and casting: OctoMap world, grid caster, scene, geodesy
  src/core/world/cast_scene.cpp
  src/core/world/view_index.cpp
  src/core/world/castray_reference.cpp
  src/core/world/geodesy.cpp
  src/core/world/occupancy_map.cpp
  src/core/world/octree_builder.cpp
  src/core/world/ray_caster.cpp
  src/core/world/ray_caster_build.cpp
  src/core/world/ray_caster_march.cpp
  src/core/world/scene.cpp
  src/core/world/world.cpp
  src/core/world/world_cache.cpp
  src/core/world/world_voxels.cpp
  # sensor geometry: laser scanner, sonar ring
  src/core/sensors/laser_scanner.cpp
  src/core/sensors/sonar_ring.cpp
  # sensor error models: Gauss-Markov, GPS, gyro, Allan deviation
  src/core/noise/allan.cpp
  src/core/noise/gauss_markov.cpp
  src/core/noise/gps_model.cpp
  src/core/noise/gps_profile.cpp
  src/core/noise/gyro_model.cpp
  # collisions: the vehicle's shape swept against the world's columns and the other bodies
  src/core/collision/body_motion.cpp
  src/core/collision/collider.cpp
  src/core/collision/collision_config.cpp
  src/core/collision/footprint.cpp
  src/core/collision/obstacle_grid.cpp
  src/core/collision/sweep.cpp
  # actors: scripted people, carts and gates (paths, triggers), bodies of the registry
  src/core/actors/actor_config.cpp
  src/core/actors/actor_path.cpp
  src/core/actors/actor_set.cpp
  src/core/actors/trigger_requests.cpp
  # fleet: configuration, registry of vehicles, consumer tally
  src/core/fleet/consumer_tally.cpp
  src/core/fleet/fleet_config.cpp
  src/core/fleet/fleet_registry.cpp
  src/core/fleet/registry_snapshot.cpp
  src/core/fleet/remote_bodies.cpp
  src/core/fleet/scene_at.cpp
  # time: lockstep barrier, step grid, sample and device clocks
  src/core/time/device_clock.cpp
  src/core/time/sample_clock.cpp
  src/core/time/lockstep_rounds.cpp
  src/core/time/step_barrier.cpp
  src/core/time/step_barrier_status.cpp
  src/core/time/hold_report.cpp
  src/core/time/step_grid.cpp
  src/core/control/reset_hooks.cpp
  src/core/control/teleport.cpp
  src/core/control/run_control.cpp
  # participation: nodes outside the simulation in its lockstep (configuration, command delays)
  src/core/participation/command_delays.cpp
  src/core/participation/participation_config.cpp
  # guidance: the example path follower's pure pursuit and laser safety stop (path_follower)
  src/core/guidance/path.cpp
  src/core/guidance/path_follower_config.cpp
  src/core/guidance/pure_pursuit.cpp
  src/core/guidance/safety_stop.cpp
  # serial lines: ports, pseudo-terminals, pacing, reconnection, capture and replay (POSIX)
  src/core/serial/backoff.cpp
  src/core/serial/emulated_port.cpp
  src/core/serial/line_capture.cpp
  src/core/serial/paced_writer.cpp
  src/core/serial/pseudo_terminal.cpp
  src/core/serial/replay_line.cpp
  src/core/serial/serial_line.cpp
  src/core/serial/serial_port.cpp
  src/core/serial/serial_session.cpp
  # device protocols: shared line framing
  src/core/devices/line_framing.cpp
  # device protocols: NMEA 0183 GPS
  src/core/devices/nmea/nmea_encode.cpp
  src/core/devices/ascii_fields.cpp
  src/core/devices/nmea/nmea_fix.cpp
  src/core/devices/nmea/nmea_gps.cpp
  src/core/devices/nmea/nmea_parse.cpp
  # device protocols: SICK LMS 2xx
  src/core/devices/sick_lms/sick_lms.cpp
  src/core/devices/sick_lms/sick_lms_commands.cpp
  src/core/devices/sick_lms/sick_lms_device.cpp
  src/core/devices/sick_lms/sick_lms_startup.cpp
  src/core/devices/sick_lms/sick_lms_status.cpp
  # device protocols: KVH DSP-3000 gyro
  src/core/devices/dsp3000/dsp3000.cpp
  src/core/devices/dsp3000/dsp3000_device.cpp
  # device protocols: sonar ring line
  src/core/devices/sonar_line/sonar_line.cpp
  # device protocols: DCX motor controller
  src/core/devices/dcx/dcx_controller.cpp
  src/core/devices/dcx/dcx_link.cpp
  src/core/devices/dcx/dcx_protocol.cpp
  # display and teleop support
  src/core/display/path_buffer.cpp
  src/core/display/teleop_keys.cpp)
target_include_directories(romeo_core PUBLIC include ${EIGEN3_INCLUDE_DIRS} ${OCTOMAP_INCLUDE_DIRS}
                                              ${GeographicLib_INCLUDE_DIRS})
# Counter-based noise (src/core/common/random.cpp): Random123's Philox, header-only (Debian librandom123-dev).
find_path(RANDOM123_INCLUDE_DIR Random123/philox.h)
if(NOT RANDOM123_INCLUDE_DIR)
  message(FATAL_ERROR "Random123/philox.h not found: install the Debian package librandom123-dev")
endif()
target_include_directories(romeo_core PRIVATE ${RANDOM123_INCLUDE_DIR})
target_link_libraries(romeo_core PUBLIC ${OCTOMAP_LIBRARIES} ${GeographicLib_LIBRARIES} Threads::Threads)
target_compile_options(romeo_core PRIVATE ${ROMEO_WARNINGS})

# --- romeo_ros: node handles, parameters, publishers, tf ---
add_library(romeo_ros
  # shared by simulation and hardware: parameters, publishers, command input, odometry, diagnostics
  src/ros/common/command_input.cpp
  src/ros/common/counted_queue.cpp
  src/ros/common/dcx_publisher.cpp
  src/ros/common/diagnostics.cpp
  src/ros/common/gps_publisher.cpp
  src/ros/common/gyro_publisher.cpp
  src/ros/common/joint_states_publisher.cpp
  src/ros/common/joint_tf.cpp
  src/ros/common/laser_publisher.cpp
  src/ros/common/manager_context.cpp
  src/ros/common/model_params.cpp
  src/ros/common/node_ping.cpp
  src/ros/common/numbered_publisher.cpp
  src/ros/common/taken_over_service.cpp
  src/ros/common/odometry_publisher.cpp
  src/ros/common/params.cpp
  src/ros/common/sensor_seed.cpp
  src/ros/common/serial_params.cpp
  src/ros/common/sonar_publisher.cpp
  src/ros/common/urdf_mount.cpp
  # simulation: motion, sensor simulators and samplers, clock, fleets
  src/ros/sim/collision_monitor.cpp
  src/ros/sim/command_player.cpp
  src/ros/sim/consumer_tally_node.cpp
  src/ros/sim/fleet_spawner.cpp
  src/ros/sim/gps_sampler.cpp
  src/ros/sim/gps_simulator.cpp
  src/ros/sim/ground_truth_tf.cpp
  src/ros/sim/gyro_sampler.cpp
  src/ros/sim/gyro_simulator.cpp
  src/ros/sim/laser_sampler.cpp
  src/ros/sim/laser_simulator.cpp
  src/ros/sim/motion_simulator.cpp
  src/ros/sim/nodelet_host.cpp
  src/ros/sim/sensor_consumer.cpp
  src/ros/sim/fleet_lockstep.cpp
  src/ros/sim/fleet_share.cpp
  src/ros/sim/fleet_step.cpp
  src/ros/sim/sample_schedule.cpp
  src/ros/sim/sim_clock.cpp
  src/ros/control/run_control_services.cpp
  src/ros/control/set_pose_service.cpp
  src/ros/sim/sonar_sampler.cpp
  src/ros/sim/sonar_simulator.cpp
  src/ros/sim/truth_batch_publisher.cpp
  src/ros/sim/truth_feed.cpp
  src/ros/sim/truth_state.cpp
  src/ros/sim/worker_pool.cpp
  src/ros/sim/world_params.cpp
  # participation: topic and exact participants of the lockstep (the clock's side)
  src/ros/participation/exact_participants.cpp
  src/ros/participation/exact_participant_taps.cpp
  src/ros/participation/message_header.cpp
  src/ros/participation/participation.cpp
  src/ros/participation/participation_params.cpp
  src/ros/participation/topic_participants.cpp
  # hardware drivers (serial ports)
  src/ros/hw/dcx_driver.cpp
  src/ros/hw/dsp3000_driver.cpp
  src/ros/hw/nmea_gps_driver.cpp
  src/ros/hw/sick_lms_driver.cpp
  src/ros/hw/sonar_driver.cpp
  # device emulators (pseudo-terminals, hil.launch)
  src/ros/emu/dcx_emulator.cpp
  src/ros/emu/dsp3000_emulator.cpp
  src/ros/emu/emulated_line.cpp
  src/ros/emu/nmea_gps_emulator.cpp
  src/ros/emu/sick_lms_emulator.cpp
  src/ros/emu/sonar_emulator.cpp
  # actors: scripted bodies, their triggers and messages (simulation only)
  src/ros/actors/actor_messages.cpp
  src/ros/actors/actor_params.cpp
  src/ros/actors/actors.cpp
  # display: paths, world markers, teleop
  src/ros/display/path_recorder.cpp
  src/ros/display/teleop.cpp
  src/ros/display/world_markers.cpp)
target_include_directories(romeo_ros PUBLIC include ${catkin_INCLUDE_DIRS})
target_link_libraries(romeo_ros PUBLIC romeo_core ${catkin_LIBRARIES})
target_compile_options(romeo_ros PRIVATE ${ROMEO_WARNINGS})
# Built in batches of files (a unity build): each file parses roscpp's headers, which cost more than the
# file itself; batches of 8 halve the library's build time. A file's file-local names must stay unique
# within the library (the build fails, naming both, if they do not).
set_target_properties(romeo_ros PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
add_dependencies(romeo_ros ${PROJECT_NAME}_generate_messages_cpp ${catkin_EXPORTED_TARGETS})

# --- nodelets: a few lines each on top of romeo_ros ---
add_library(romeo_nodelets
  # simulation
  src/nodelets/actors/actors_nodelet.cpp
  src/nodelets/sim/command_player_nodelet.cpp
  src/nodelets/sim/consumer_tally_nodelet.cpp
  src/nodelets/sim/fleet_share_nodelet.cpp
  src/nodelets/sim/gps_simulator_nodelet.cpp
  src/nodelets/sim/ground_truth_tf_nodelet.cpp
  src/nodelets/sim/gyro_simulator_nodelet.cpp
  src/nodelets/sim/laser_simulator_nodelet.cpp
  src/nodelets/sim/motion_simulator_nodelet.cpp
  src/nodelets/sim/sensor_consumer_nodelet.cpp
  src/nodelets/sim/sim_clock_nodelet.cpp
  src/nodelets/sim/sonar_simulator_nodelet.cpp
  # shared by simulation and hardware
  src/nodelets/common/joint_tf_nodelet.cpp
  src/nodelets/common/odometry_nodelet.cpp
  # hardware drivers
  src/nodelets/hw/dcx_driver_nodelet.cpp
  src/nodelets/hw/dsp3000_driver_nodelet.cpp
  src/nodelets/hw/nmea_gps_driver_nodelet.cpp
  src/nodelets/hw/sick_lms_driver_nodelet.cpp
  src/nodelets/hw/sonar_driver_nodelet.cpp
  # device emulators
  src/nodelets/emu/dcx_emulator_nodelet.cpp
  src/nodelets/emu/dsp3000_emulator_nodelet.cpp
  src/nodelets/emu/nmea_gps_emulator_nodelet.cpp
  src/nodelets/emu/sick_lms_emulator_nodelet.cpp
  src/nodelets/emu/sonar_emulator_nodelet.cpp
  # display
  src/nodelets/display/path_recorder_nodelet.cpp
  src/nodelets/display/world_markers_nodelet.cpp)
target_link_libraries(romeo_nodelets romeo_ros)
target_compile_options(romeo_nodelets PRIVATE ${ROMEO_WARNINGS})
# A few lines each over the same heavy headers: two batches build in a sixth of the time.
set_target_properties(romeo_nodelets PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 12)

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

# The lockstep's example participant in C++ (`rosrun romeo lockstep_guidance_cpp`; scripts/lockstep_guidance
# is the Python one): the participant benchmark's, and docs/fleets.md's example.
add_executable(lockstep_guidance_cpp src/lockstep_guidance_cpp.cpp)
target_link_libraries(lockstep_guidance_cpp ${catkin_LIBRARIES})
target_include_directories(lockstep_guidance_cpp PRIVATE include ${catkin_INCLUDE_DIRS})
add_dependencies(lockstep_guidance_cpp ${PROJECT_NAME}_generate_messages_cpp)
target_compile_options(lockstep_guidance_cpp PRIVATE ${ROMEO_WARNINGS})

# The example guidance (`rosrun romeo path_follower`, launch/path_follower.launch): its own process in the
# lockstep, as a user's guidance is; built from the core and the header-only participation helper, not from
# the simulator's romeo_ros.
add_executable(path_follower src/path_follower.cpp src/ros/guidance/path_follower.cpp src/ros/guidance/stamped_tf.cpp)
target_link_libraries(path_follower romeo_core ${catkin_LIBRARIES})
target_include_directories(path_follower PRIVATE include ${catkin_INCLUDE_DIRS})
add_dependencies(path_follower ${PROJECT_NAME}_generate_messages_cpp)
target_compile_options(path_follower PRIVATE ${ROMEO_WARNINGS})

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
add_executable(collision_benchmark src/tools/collision_benchmark.cpp)
target_link_libraries(collision_benchmark romeo_core)
target_compile_options(collision_benchmark PRIVATE ${ROMEO_WARNINGS})
target_compile_definitions(collision_benchmark PRIVATE ROMEO_DEFAULT_WORLD="${PROJECT_SOURCE_DIR}/maps/campus.bt")

install(TARGETS romeo_core romeo_ros romeo_nodelets
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION})
install(TARGETS ham_simulator fleet_manager sensor_consumer lockstep_guidance_cpp path_follower teleop scene_to_bt occupancy_to_bt
  caster_benchmark collision_benchmark
  nmea_fix_dump capture_info
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/romeo/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY launch urdf maps config rviz DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
# Plain install (not catkin_install_python): that leaves a copy under .ws/build, inside this package, which
# rosrun would find too.
install(PROGRAMS scripts/robot_rviz scripts/fleet_rviz scripts/lockstep_guidance scripts/scenario
        DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(FILES nodelets.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  find_package(roslaunch REQUIRED)
  include(test/tests.cmake)
endif()

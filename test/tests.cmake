# Test tiers (STYLE.md 9): gtest on the core without a master, rostest on the nodelets.
# Included from CMakeLists.txt inside if(CATKIN_ENABLE_TESTING).

# --- core gtests, no master ---
catkin_add_gtest(romeo_core_tests
  test/core/test_command_guard.cpp
  test/core/test_config.cpp
  test/core/test_consumer_tally.cpp
  test/core/test_dcx_sensor.cpp
  test/core/test_fleet_time.cpp
  test/core/test_guidance_path.cpp
  test/core/test_pure_pursuit.cpp
  test/core/test_safety_stop.cpp
  test/core/test_ham_args.cpp
  test/core/test_kinematics.cpp
  test/core/test_log_throttle.cpp
  test/core/test_odometry_heading.cpp
  test/core/test_odometry_consistency.cpp
  test/core/test_odometry_integrator.cpp
  test/core/test_participation_config.cpp
  test/core/test_reset.cpp
  test/core/test_run_control.cpp
  test/core/test_teleport.cpp
  test/core/test_registry_index.cpp
  test/core/test_step_barrier.cpp
  test/core/test_step_barrier_external.cpp
  test/core/test_step_barrier_start.cpp
  test/core/test_step_grid.cpp
  test/core/test_twist_command.cpp
  test/core/test_vehicle_model.cpp)
target_link_libraries(romeo_core_tests romeo_core gtest_main Threads::Threads)
target_compile_options(romeo_core_tests PRIVATE ${ROMEO_WARNINGS})

catkin_add_gtest(romeo_sensor_model_tests
  test/core/test_gauss_markov.cpp
  test/core/test_geodesy.cpp
  test/core/test_gps_model.cpp
  test/core/test_gyro_model.cpp
  test/core/test_random.cpp)
target_link_libraries(romeo_sensor_model_tests romeo_core gtest_main)
target_compile_options(romeo_sensor_model_tests PRIVATE ${ROMEO_WARNINGS})

catkin_add_gtest(romeo_codec_tests
  test/core/test_dcx_protocol.cpp
  test/core/test_device_emulation.cpp
  test/core/test_dsp3000.cpp
  test/core/test_line_framing.cpp
  test/core/test_nmea.cpp
  test/core/test_nmea_encode.cpp
  test/core/test_nmea_fix.cpp
  test/core/test_nmea_gps.cpp
  test/core/test_sick_lms.cpp
  test/core/test_sick_lms_clients.cpp
  test/core/test_sonar_line.cpp)
target_link_libraries(romeo_codec_tests romeo_core gtest_main)
target_compile_options(romeo_codec_tests PRIVATE ${ROMEO_WARNINGS})
# A real receiver's output (GPSD regression logs, BSD terms): see test/data/nmea/README.md.
target_compile_definitions(romeo_codec_tests PRIVATE
  ROMEO_GARMIN_LOG="${PROJECT_SOURCE_DIR}/test/data/nmea/garmin17n.log")

# Real receivers' logs (GPSD regression logs, test/data/nmea/README.md): nmea_fix_dump's fixes against
# pynmea2's reading of the same bytes (python3-nmea2), epoch by epoch; JUnit result for catkin_test_results.
catkin_run_tests_target(nmea corpus nmea-corpus.xml
  COMMAND "/usr/bin/python3 ${PROJECT_SOURCE_DIR}/test/nmea_corpus_check --dump $<TARGET_FILE:nmea_fix_dump> --junit ${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/nmea-corpus.xml"
  DEPENDENCIES nmea_fix_dump)

# The scale benchmark as shipped, small (test/benchmark_check): two vehicles at real time, consumed in the
# manager and by the external consumer, every second's messages as configured, the pace as asked.
catkin_run_tests_target(benchmark two_vehicles benchmark-two_vehicles.xml
  COMMAND "/usr/bin/python3 ${PROJECT_SOURCE_DIR}/test/benchmark_check --junit ${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/benchmark-two_vehicles.xml"
  DEPENDENCIES fleet_manager sensor_consumer romeo_nodelets)

# The Python client helper's input gate (romeo.lockstep.InputGate), without a master; the C++ helper's is
# test_input_gate.cpp in romeo_ros_unit_tests.
catkin_run_tests_target(python lockstep_gate python-lockstep_gate.xml
  COMMAND "/usr/bin/python3 ${PROJECT_SOURCE_DIR}/test/ros/test_lockstep_gate.py --junit ${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/python-lockstep_gate.xml"
  DEPENDENCIES ${PROJECT_NAME}_generate_messages_py)

# The scenario runner's ROS-free parts (romeo.scenario, docs/scenarios.md), without a master: the schema's
# errors (file, line, field), each criterion on constructed tracks and the recorder's seeds, its JUnit as
# catkin_test_results and rostest's reader count it, the launch arguments it passes, its verdict and pictures.
foreach(part schema criteria junit runner)
  catkin_run_tests_target(python scenario_${part} python-scenario_${part}.xml
    COMMAND "/usr/bin/python3 ${PROJECT_SOURCE_DIR}/test/scenario/test_scenario_${part}.py --junit ${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/python-scenario_${part}.xml")
endforeach()

# Rules of the tree a compiler does not check (test/lint/check_tree.py): the core includes no ROS header,
# the ROS layer no nodelet, the drivers reach no simulator, emulator, lockstep or fleet header (directly
# or through others), and no file cites a document outside the repository.
catkin_run_tests_target(lint tree lint-tree.xml
  COMMAND "/usr/bin/python3 ${PROJECT_SOURCE_DIR}/test/lint/check_tree.py --root ${PROJECT_SOURCE_DIR} --junit ${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/lint-tree.xml")

# --- serial lines without hardware: ports, pseudo-terminals, pacing, reconnection, captures and replay
# (no master) ---
catkin_add_gtest(romeo_serial_tests
  test/core/test_emulated_port.cpp
  test/core/test_line_capture.cpp
  test/core/test_replay_line.cpp
  test/core/test_replay_session.cpp
  test/core/test_replay_sick.cpp
  test/core/test_line_timing.cpp
  test/core/test_paced_writer.cpp)
target_link_libraries(romeo_serial_tests romeo_core gtest_main)
target_compile_options(romeo_serial_tests PRIVATE ${ROMEO_WARNINGS})

# --- every launch file parses ---
roslaunch_add_file_check(launch)

catkin_add_gtest(romeo_world_tests
  test/core/test_cast_index.cpp
  test/core/test_occupancy.cpp
  test/core/test_ray_caster.cpp
  test/core/test_ray_caster_edges.cpp
  test/core/test_scene.cpp
  test/core/test_laser_sweep.cpp
  test/core/test_sensors_casting.cpp
  test/core/test_world.cpp
  test/core/test_world_sharing.cpp)
target_link_libraries(romeo_world_tests romeo_core gtest_main Threads::Threads)
target_compile_options(romeo_world_tests PRIVATE ${ROMEO_WARNINGS})
target_compile_definitions(romeo_world_tests PRIVATE ROMEO_DEFAULT_WORLD="${PROJECT_SOURCE_DIR}/maps/campus.bt")

# Display and teleop support: the path buffer behind nav_msgs/Path, the teleop's keys and limits.
# Collisions: closed forms (the facade, a one-voxel wall, grazing, vehicles head-on and side by side) and
# 1 000 random drives against an independent box-against-leaves test at 0.1 ms sub-steps.
catkin_add_gtest(romeo_collision_tests
  test/core/test_body_motion.cpp
  test/core/test_collision.cpp
  test/core/test_collision_brute.cpp)
target_link_libraries(romeo_collision_tests romeo_core gtest_main)
target_compile_options(romeo_collision_tests PRIVATE ${ROMEO_WARNINGS})
target_compile_definitions(romeo_collision_tests PRIVATE ROMEO_DEFAULT_WORLD="${PROJECT_SOURCE_DIR}/maps/campus.bt"
  ROMEO_DEMO_SCENARIO="${PROJECT_SOURCE_DIR}/config/scenario_demo.yaml")

# Scripted actors: configuration, paths and triggers against closed forms; as bodies of the registry, cast
# as cylinders, seen by a sonar and hit by a vehicle.
catkin_add_gtest(romeo_actor_tests
  test/core/test_actors.cpp
  test/core/test_actor_bodies.cpp)
target_link_libraries(romeo_actor_tests romeo_core gtest_main)
target_compile_options(romeo_actor_tests PRIVATE ${ROMEO_WARNINGS})

catkin_add_gtest(romeo_display_tests
  test/core/test_path_buffer.cpp
  test/core/test_teleop_keys.cpp)
target_link_libraries(romeo_display_tests romeo_core gtest_main)
target_compile_options(romeo_display_tests PRIVATE ${ROMEO_WARNINGS})

catkin_add_gtest(romeo_map_tool_tests
  test/core/test_occupancy_io.cpp
  test/core/test_scene_yaml.cpp)
target_link_libraries(romeo_map_tool_tests romeo_map_input gtest_main)
target_compile_options(romeo_map_tool_tests PRIVATE ${ROMEO_WARNINGS})
target_compile_definitions(romeo_map_tool_tests PRIVATE ROMEO_DEFAULT_WORLD="${PROJECT_SOURCE_DIR}/maps/campus.bt")

# --- the original HAM's command line, without a master ---
catkin_add_gtest(romeo_ham_cli_test test/test_ham_cli.cpp)
target_link_libraries(romeo_ham_cli_test gtest_main)
target_compile_definitions(romeo_ham_cli_test PRIVATE HAM_SIMULATOR_PATH="$<TARGET_FILE:ham_simulator>")
add_dependencies(romeo_ham_cli_test ham_simulator)

# The rostest programs wait on ROS and do little work of their own: built without optimisation, which
# takes a third less compile time (the libraries they test stay optimised).
function(romeo_quick_test_build target)
  target_compile_options(${target} PRIVATE -O0)
endfunction()

# --- rostest integration: one <test> per .test file ---
foreach(t arc watchdog nan_command ham_simulator wall_ranges bad_world
          sensor_config sensors_noise_off gps_gyro_drive sensor_restart path_recorder teleop
          fleet_see_each_other bad_fleet determinism sim_time two_managers benchmark_consumers numbered_publisher param_batch
          hil_drive hil_reconnect hw_missing_port cmd_vel seed_timing odometry_without_gyro
          hil_diagnostics sim_diagnostics hil_replay command_schedule fleet_lockstep late_join fleet_share_wall
          collision_wall collision_vehicles actors_sensors actors_collision bad_actors)
  add_rostest_gtest(test_${t} test/ros/${t}.test test/ros/test_${t}.cpp)
  target_link_libraries(test_${t} romeo_ros)
  add_dependencies(test_${t} romeo_nodelets ham_simulator ${PROJECT_NAME}_generate_messages_cpp)
  romeo_quick_test_build(test_${t})
endforeach()
target_compile_definitions(test_ham_simulator PRIVATE HAM_SIMULATOR_PATH="$<TARGET_FILE:ham_simulator>")
target_compile_definitions(test_bad_fleet PRIVATE ROMEO_TEST_DATA="${PROJECT_SOURCE_DIR}/test/data")
target_compile_definitions(test_hil_replay PRIVATE ROMEO_TEST_DATA="${PROJECT_SOURCE_DIR}/test/data")
target_compile_definitions(test_determinism PRIVATE ROMEO_TEST_DATA="${PROJECT_SOURCE_DIR}/test/data")
add_dependencies(test_determinism fleet_manager)
target_compile_definitions(test_two_managers PRIVATE ROMEO_TEST_DATA="${PROJECT_SOURCE_DIR}/test/data")
add_dependencies(test_two_managers fleet_manager)
add_dependencies(test_fleet_see_each_other fleet_manager)
add_dependencies(test_fleet_share_wall fleet_manager)
target_compile_definitions(test_fleet_lockstep PRIVATE ROMEO_TEST_DATA="${PROJECT_SOURCE_DIR}/test/data")
add_dependencies(test_fleet_lockstep fleet_manager)
add_rostest(test/ros/fleet_see_each_other_split.test DEPENDENCIES test_fleet_see_each_other)
add_dependencies(test_collision_vehicles fleet_manager)
add_rostest(test/ros/collision_vehicles_split.test DEPENDENCIES test_collision_vehicles)
# Run-time control (sim_clock/pause, resume, step): flat out, at real time, and over a split fleet.
add_rostest_gtest(test_run_control test/ros/run_control.test test/ros/test_run_control.cpp)
target_link_libraries(test_run_control romeo_ros)
add_dependencies(test_run_control romeo_nodelets ${PROJECT_NAME}_generate_messages_cpp)
romeo_quick_test_build(test_run_control)
add_rostest(test/ros/run_control_rtf.test DEPENDENCIES test_run_control)
add_rostest(test/ros/run_control_split.test DEPENDENCIES test_run_control fleet_manager)
# Reset over a split fleet: both managers' streams replay the launch's, their head-on contact included.
add_rostest(test/ros/reset_split.test DEPENDENCIES fleet_manager romeo_nodelets ${PROJECT_NAME}_generate_messages_py)
# Guidance in the loop (rospy test nodes, test/ros/test_participant_*.py): exact participation (three
# closed-loop runs the same bytes, the control differs, a killed participant stops time), topic
# participation (commands applied at k + lag at factors 1, 10 and flat out, and an exact participant's late on
# their link; a silent topic is a FATAL), no
# dropped messages flat out.
foreach(t participant_exact participant_topic participant_messages reset_replay)
  add_rostest(test/ros/${t}.test DEPENDENCIES romeo_nodelets ${PROJECT_NAME}_generate_messages_py)
endforeach()
add_dependencies(test_bad_fleet fleet_manager)
# The example guidance (path_follower) in the loop on the campus: it reaches a path's end on ground truth and
# two runs give the same cmd bytes; it stops before a parked obstacle on its path, and hits it with the
# safety stop off.
foreach(t path_follower_reach path_follower_stop)
  add_rostest(test/ros/${t}.test DEPENDENCIES romeo_nodelets path_follower ${PROJECT_NAME}_generate_messages_py)
endforeach()
# The example scenarios through the runner, each with its expected verdict (config/scenarios/, docs/scenarios.md).
add_rostest(test/ros/scenarios.test DEPENDENCIES romeo_nodelets path_follower ${PROJECT_NAME}_generate_messages_py)
target_compile_definitions(test_bad_actors PRIVATE ROMEO_TEST_DATA="${PROJECT_SOURCE_DIR}/test/data")
add_dependencies(test_bad_actors fleet_manager)
add_dependencies(test_benchmark_consumers fleet_manager sensor_consumer)
# The teleop runs on the slave side of a pseudo-terminal (forkpty: libutil).
target_compile_definitions(test_teleop PRIVATE TELEOP_PATH="$<TARGET_FILE:teleop>")
target_link_libraries(test_teleop util)
add_dependencies(test_teleop teleop)

# --- clients not written here on the emulated lines (hil.launch <line>_driver:=false): MRPT's own
# SICK, DSP-3000 and GPS drivers (Debian's libmrpt-hwdrivers-dev, MRPT 2.5.8) in place of ours, and gpsd,
# started by the test on its own port (packages gpsd, gpsd-clients) ---
find_package(mrpt-hwdrivers REQUIRED)
foreach(t mrpt_sick mrpt_gyro gps_gpsd gps_mrpt)
  add_rostest_gtest(test_${t} test/ros/${t}.test test/ros/test_${t}.cpp)
  target_link_libraries(test_${t} romeo_ros)
  add_dependencies(test_${t} romeo_nodelets ${PROJECT_NAME}_generate_messages_cpp)
  romeo_quick_test_build(test_${t})
endforeach()
foreach(t mrpt_sick mrpt_gyro gps_mrpt)
  target_link_libraries(test_${t} mrpt::hwdrivers)
endforeach()

# The topic contract: sim.launch and hil.launch in turn, compared (one test node starts both).
add_rostest_gtest(test_contract test/ros/contract.test test/ros/test_contract.cpp test/ros/contract_probe.cpp)
target_link_libraries(test_contract romeo_ros)
add_dependencies(test_contract romeo_nodelets ${PROJECT_NAME}_generate_messages_cpp)
romeo_quick_test_build(test_contract)

# Every sim.launch publisher at its configured rate, all in one window against one simulator
add_rostest_gtest(test_rates test/ros/rates.test test/ros/test_rates.cpp)
target_link_libraries(test_rates romeo_ros)
add_dependencies(test_rates romeo_nodelets ${PROJECT_NAME}_generate_messages_cpp)
romeo_quick_test_build(test_rates)

# --- ROS-layer helpers that need no master ---
catkin_add_gtest(romeo_ros_unit_tests test/ros/test_device_messages.cpp test/ros/test_path_messages.cpp
                 test/ros/test_sensor_messages.cpp test/ros/test_urdf_mount.cpp test/ros/test_fleet_sonar.cpp test/ros/test_worker_pool.cpp
                 test/ros/test_session_logger.cpp test/ros/test_fleet_step.cpp test/ros/test_message_header.cpp
                 test/ros/test_input_gate.cpp)
target_link_libraries(romeo_ros_unit_tests romeo_ros gtest_main)
target_compile_definitions(romeo_ros_unit_tests PRIVATE ROMEO_URDF="${PROJECT_SOURCE_DIR}/urdf/romeo.urdf")

# --- the rviz view, screenshot-checked under Xvfb (scripts/screenshot_check; the suite installs xvfb,
# imagemagick and rviz, and the check fails loudly without them rather than being skipped) ---
set(_shots ${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME})
catkin_run_tests_target(screenshot rviz_view screenshot-rviz_view.xml
  COMMAND "/usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/screenshot_check --output ${_shots}/rviz.png --junit ${_shots}/screenshot-rviz_view.xml"
  DEPENDENCIES romeo_nodelets)
# The same check against the config without its LaserScan display must fail on the laser, and only on
# it; robot 3, so that the world and the car also prove robot_rviz's romeo1 -> romeo3 rewrite.
catkin_run_tests_target(screenshot rviz_without_laser screenshot-rviz_without_laser.xml
  COMMAND "/usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/screenshot_check --robot-id 3 --without-display rviz/LaserScan --expect-missing laser --output ${_shots}/rviz_without_laser.png --junit ${_shots}/screenshot-rviz_without_laser.xml"
  DEPENDENCIES romeo_nodelets)

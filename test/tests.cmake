# Test tiers (STYLE.md 9): gtest on the core without a master, rostest on the nodelets.
# Included from CMakeLists.txt inside if(CATKIN_ENABLE_TESTING).

# --- core gtests, no master ---
catkin_add_gtest(romeo_core_tests
  test/core/test_command_guard.cpp
  test/core/test_config.cpp
  test/core/test_dcx_sensor.cpp
  test/core/test_ham_args.cpp
  test/core/test_kinematics.cpp
  test/core/test_odometry_integrator.cpp
  test/core/test_vehicle_model.cpp)
target_link_libraries(romeo_core_tests romeo_core gtest_main)
target_compile_options(romeo_core_tests PRIVATE ${ROMEO_WARNINGS})

# --- every launch file parses ---
roslaunch_add_file_check(launch)

# --- the seed's command line, without a master ---
catkin_add_gtest(romeo_ham_cli_test test/test_ham_cli.cpp)
target_link_libraries(romeo_ham_cli_test gtest_main)
target_compile_definitions(romeo_ham_cli_test PRIVATE HAM_SIMULATOR_PATH="$<TARGET_FILE:ham_simulator>")
add_dependencies(romeo_ham_cli_test ham_simulator)

# --- rostest integration: one <test> per .test file ---
foreach(t arc watchdog nan_command ham_simulator)
  add_rostest_gtest(test_${t} test/ros/${t}.test test/ros/test_${t}.cpp)
  target_link_libraries(test_${t} romeo_ros)
  add_dependencies(test_${t} romeo_nodelets ham_simulator ${PROJECT_NAME}_generate_messages_cpp)
endforeach()
target_compile_definitions(test_ham_simulator PRIVATE HAM_SIMULATOR_PATH="$<TARGET_FILE:ham_simulator>")

# hztest on every sim.launch publisher at its configured rate
foreach(topic_hz dcx:20 odom:20 ground_truth:20 joint_states:20)
  string(REPLACE ":" ";" pair ${topic_hz})
  list(GET pair 0 topic)
  list(GET pair 1 hz)
  add_rostest(test/ros/hz.test ARGS topic:=${topic} hz:=${hz} DEPENDENCIES romeo_nodelets)
endforeach()

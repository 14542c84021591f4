# Included from CMakeLists.txt when CATKIN_ENABLE_TESTING. Unit tests link the cores only.
function(fm_unit_test name)
  catkin_add_gtest(${name} test/unit/${name}.cpp ${ARGN})
  target_link_libraries(${name} fleet_mapping_sim fleet_mapping_mapping fleet_mapping_planning ${FM_GTEST_MAIN})
  target_include_directories(${name} PRIVATE test)
endfunction()

fm_unit_test(test_prism)
fm_unit_test(test_depth_camera)
fm_unit_test(test_tracked_base)
fm_unit_test(test_world_loader)
fm_unit_test(test_robot_model)
fm_unit_test(test_track_command)
fm_unit_test(test_config_files)
target_link_libraries(test_config_files fleet_mapping_pose_graph fleet_mapping_merging fleet_mapping_recognition fleet_mapping_costmap
  fleet_mapping_infrastructure fleet_mapping_exploration)
fm_unit_test(test_simulation)
fm_unit_test(test_path_follower)

catkin_add_gtest(test_map_file test/unit/test_map_file.cpp)
target_link_libraries(test_map_file fleet_mapping_common ${FM_GTEST_MAIN})
target_include_directories(test_map_file PRIVATE test)

catkin_add_gtest(test_planning test/unit/test_planning.cpp)
target_link_libraries(test_planning fleet_mapping_planning fleet_mapping_planning_ompl ${FM_GTEST_MAIN})

# The mapping core on its own.
catkin_add_gtest(test_mapper_state_file test/unit/test_mapper_state_file.cpp)
target_link_libraries(test_mapper_state_file fleet_mapping_mapping ${FM_GTEST_MAIN})
catkin_add_gtest(test_mapping_grid test/unit/test_mapping_grid.cpp)
target_link_libraries(test_mapping_grid fleet_mapping_mapping ${FM_GTEST_MAIN})
catkin_add_gtest(test_scan_matcher test/unit/test_scan_matcher.cpp)
target_link_libraries(test_scan_matcher fleet_mapping_mapping ${FM_GTEST_MAIN})
catkin_add_gtest(test_pose_graph test/unit/test_pose_graph.cpp)
target_link_libraries(test_pose_graph fleet_mapping_pose_graph ${FM_GTEST_MAIN})
catkin_add_gtest(test_mapping_real_data test/unit/test_mapping_real_data.cpp)
target_link_libraries(test_mapping_real_data fleet_mapping_mapping fleet_mapping_pcd_io ${FM_GTEST_MAIN})
catkin_add_gtest(test_depth_odometry test/unit/test_depth_odometry.cpp)
target_link_libraries(test_depth_odometry fleet_mapping_eval ${FM_GTEST_MAIN})
target_include_directories(test_depth_odometry PRIVATE test)
catkin_add_gtest(test_loop_closure test/unit/test_loop_closure.cpp)
target_link_libraries(test_loop_closure fleet_mapping_eval ${FM_GTEST_MAIN})
target_include_directories(test_loop_closure PRIVATE test)
catkin_add_gtest(test_mapping_sim test/unit/test_mapping_sim.cpp)
target_link_libraries(test_mapping_sim fleet_mapping_eval ${FM_GTEST_MAIN})
target_include_directories(test_mapping_sim PRIVATE test)

# Map merging: real maps from ../shared/data (skipped when absent) and hand-made grids.
catkin_add_gtest(test_merging test/unit/test_merging.cpp)
target_link_libraries(test_merging fleet_mapping_merge_eval ${FM_GTEST_MAIN})

# Recognition: real clouds from ../shared/data (skipped when absent) and hand-made input.
catkin_add_gtest(test_recognition test/unit/test_recognition.cpp)
target_link_libraries(test_recognition fleet_mapping_recognition fleet_mapping_pcd_io ${FM_GTEST_MAIN})

catkin_add_gtest(test_pcd_header test/unit/test_pcd_header.cpp)
target_link_libraries(test_pcd_header fleet_mapping_pcd_io ${PCL_LIBRARIES} ${FM_GTEST_MAIN})  # PCL: the reference reader
target_include_directories(test_pcd_header PRIVATE ${PCL_INCLUDE_DIRS} test)
target_compile_definitions(test_pcd_header PRIVATE ${PCL_DEFINITIONS})

catkin_add_gtest(test_recognition_sim test/unit/test_recognition_sim.cpp)
target_link_libraries(test_recognition_sim fleet_mapping_recognition fleet_mapping_sim ${FM_GTEST_MAIN})
target_include_directories(test_recognition_sim PRIVATE test)

# Conversions and params: the ROS layer without a roscore.
catkin_add_gtest(test_conversions test/unit/test_conversions.cpp)
target_link_libraries(test_conversions fleet_mapping_ros ${FM_GTEST_MAIN})
catkin_add_gtest(test_tf_policy test/unit/test_tf_policy.cpp)
target_link_libraries(test_tf_policy fleet_mapping_ros ${FM_GTEST_MAIN})

# rostests: few, short, each launching the real launch files.
function(fm_rostest name)
  add_rostest_gtest(${name}_test test/rostest/${name}.test test/rostest/${name}_test.cpp)
  target_link_libraries(${name}_test ${catkin_LIBRARIES} GTest::gtest)
  target_include_directories(${name}_test PRIVATE ${catkin_INCLUDE_DIRS} ${CATKIN_DEVEL_PREFIX}/include include)
endfunction()

fm_rostest(sim)
fm_rostest(bag_replay)
fm_rostest(mapper)
fm_rostest(costmap)
target_link_libraries(costmap_test fleet_mapping_costmap ${FM_PLUGINLIB})
target_link_libraries(mapper_test fleet_mapping_ros fleet_mapping_eval)
add_dependencies(mapper_test ${PROJECT_NAME}_generate_messages_cpp)
fm_rostest(mapper_jsk)
fm_rostest(mission)
target_link_libraries(mission_test fleet_mapping_ros fleet_mapping_sim)
add_rostest(test/rostest/mission_depth_odometry.test DEPENDENCIES mission_test depth_odometry_node)
fm_rostest(merge)
target_link_libraries(merge_test fleet_mapping_ros)
fm_rostest(merge_unknown)
target_link_libraries(merge_unknown_test fleet_mapping_ros)
add_dependencies(merge_unknown_test sim_node mapper_node map_merge_node scripted_drive_node)
fm_rostest(exploration)
target_link_libraries(exploration_test fleet_mapping_ros fleet_mapping_eval)
add_dependencies(exploration_test ${PROJECT_NAME}_generate_messages_cpp exploration_node)
fm_rostest(exploration_faults)
add_dependencies(exploration_faults_test ${PROJECT_NAME}_generate_messages_cpp exploration_node)
fm_rostest(robot_faults)
add_dependencies(robot_faults_test ${PROJECT_NAME}_generate_messages_cpp sim_node mapper_node costmap_node planner_node
  mission_node map_merge_node exploration_node)
fm_rostest(stock_client)
target_include_directories(stock_client_test PRIVATE test firmware/protocol)
add_dependencies(stock_client_test serial_bridge_node)
if(TARGET firmware_sim_node)
  fm_rostest(firmware)
  add_dependencies(firmware_test firmware_sim_node serial_bridge_node firmware_monitor_node)
  # The quick fleet demo (scripts/demo --quick) as the smoke test: robot1 drives through its firmware in simavr.
  fm_rostest(fleet_quick)
  target_link_libraries(fleet_quick_test fleet_mapping_fleet_run)
  target_compile_definitions(fleet_quick_test PRIVATE FM_BUILD_DEVEL="${CATKIN_DEVEL_PREFIX}")
  add_dependencies(fleet_quick_test fleet_report fleet_monitor_node firmware_sim_node serial_bridge_node exploration_node)
endif()
fm_rostest(infrastructure)
target_link_libraries(infrastructure_test fleet_mapping_ros fleet_mapping_sim)
add_dependencies(infrastructure_test ${PROJECT_NAME}_generate_messages_cpp)
fm_rostest(infrastructure_bad_input)
target_link_libraries(infrastructure_bad_input_test fleet_mapping_ros)
fm_rostest(recognition)
target_link_libraries(recognition_test fleet_mapping_sim)
add_dependencies(recognition_test ${PROJECT_NAME}_generate_messages_cpp)

find_package(roslaunch REQUIRED)
roslaunch_add_file_check(launch)

# The rosserial wire header shared with the firmware (firmware/protocol), checked against roscpp.
catkin_add_gtest(test_rosserial_wire test/unit/test_rosserial_wire.cpp)
target_include_directories(test_rosserial_wire PRIVATE firmware/protocol test ${catkin_INCLUDE_DIRS})
target_link_libraries(test_rosserial_wire ${catkin_LIBRARIES} ${FM_GTEST_MAIN})

# The firmware's behaviour (firmware/logic), compiled for the laptop.
catkin_add_gtest(test_firmware_logic test/unit/test_firmware_logic.cpp firmware/logic/robot_logic.cpp
  firmware/logic/serial_node.cpp)
target_include_directories(test_firmware_logic PRIVATE firmware/logic firmware/protocol test)
target_link_libraries(test_firmware_logic ${FM_GTEST_MAIN})

# The real firmware in simavr (needs avr-gcc for the ELF and libsimavr for the rig).
if(TARGET fleet_mapping_firmware_sim AND FM_FIRMWARE_ELF)
  catkin_add_gtest(test_firmware_in_simavr test/unit/test_firmware_in_simavr.cpp)
  target_include_directories(test_firmware_in_simavr PRIVATE firmware/protocol test)
  target_compile_definitions(test_firmware_in_simavr PRIVATE FM_FIRMWARE_ELF="${FM_FIRMWARE_ELF}"
    FM_FIRMWARE_TEST_ELF="${CMAKE_BINARY_DIR}/firmware/tracked_robot_test_hooks.elf")
  target_link_libraries(test_firmware_in_simavr fleet_mapping_firmware_sim fleet_mapping_serial_bridge ${FM_GTEST_MAIN})
  add_dependencies(test_firmware_in_simavr firmware)
endif()

# The bridge's rosserial session against the firmware's end, in memory.
catkin_add_gtest(test_firmware_health test/unit/test_firmware_health.cpp)
target_link_libraries(test_firmware_health fleet_mapping_serial_bridge ${FM_GTEST_MAIN})
catkin_add_gtest(test_serial_bridge test/unit/test_serial_bridge.cpp firmware/logic/robot_logic.cpp firmware/logic/serial_node.cpp)
target_include_directories(test_serial_bridge PRIVATE firmware/logic test)
target_link_libraries(test_serial_bridge fleet_mapping_serial_bridge ${FM_GTEST_MAIN})

# The layered costmap core (costmap_2d's contract) on hand-made grids.
catkin_add_gtest(test_costmap test/unit/test_costmap.cpp)
target_link_libraries(test_costmap fleet_mapping_costmap ${FM_GTEST_MAIN})

catkin_add_gtest(test_map_changes test/unit/test_map_changes.cpp)
target_link_libraries(test_map_changes fleet_mapping_common ${FM_GTEST_MAIN})

catkin_add_gtest(test_infrastructure test/unit/test_infrastructure.cpp)
target_link_libraries(test_infrastructure fleet_mapping_infrastructure ${FM_GTEST_MAIN})

catkin_add_gtest(test_block_corridor test/unit/test_block_corridor.cpp)
target_link_libraries(test_block_corridor fleet_mapping_planning ${FM_GTEST_MAIN})

# A third party's layer from its own package, built against this one and loaded by name (fleet_mapping unchanged).
add_test(NAME third_party_layer COMMAND bash ${PROJECT_SOURCE_DIR}/test/third_party_layer.sh ${CMAKE_BINARY_DIR})

# The costmap_2d adapter, in costmap_2d's own node: only where costmap_2d is installed (not Debian 12: skipped,
# and counted as skipped in ctest's summary).
if(costmap_2d_FOUND)
  add_rostest(test/rostest/costmap_2d_adapter.test)
else()
  add_test(NAME costmap_2d_adapter_skipped
    COMMAND sh -c "echo 'SKIPPED: costmap_2d is not installed, so its adapter layer was not built or tested'; exit 77")
  set_tests_properties(costmap_2d_adapter_skipped PROPERTIES SKIP_RETURN_CODE 77)
endif()

# costmap_node refuses an unknown plugin type (naming the layers there are) and a malformed footprint at start.
add_test(NAME costmap_node_refuses COMMAND bash ${PROJECT_SOURCE_DIR}/test/costmap_node_refuses.sh ${CMAKE_BINARY_DIR})
# The Objectron detector (Python): Objectron's result form on MediaPipe's recorded results, and its refusal.
add_test(NAME objectron_conversion COMMAND /usr/bin/python3 -m unittest discover -s ${PROJECT_SOURCE_DIR}/test/python)
add_test(NAME objectron_detector_refuses
  COMMAND bash ${PROJECT_SOURCE_DIR}/test/objectron_detector_refuses.sh ${CMAKE_BINARY_DIR})

catkin_add_gtest(test_infrastructure_tracking test/unit/test_infrastructure_tracking.cpp)
target_link_libraries(test_infrastructure_tracking fleet_mapping_infrastructure ${FM_GTEST_MAIN})

catkin_add_gtest(test_sim_box_detector test/unit/test_sim_box_detector.cpp)
target_link_libraries(test_sim_box_detector fleet_mapping_sim_detectors ${FM_GTEST_MAIN})

catkin_add_gtest(test_infrastructure_map test/unit/test_infrastructure_map.cpp)
target_link_libraries(test_infrastructure_map fleet_mapping_infrastructure ${FM_GTEST_MAIN})

catkin_add_gtest(test_explorer test/unit/test_explorer.cpp)
target_link_libraries(test_explorer fleet_mapping_exploration ${FM_GTEST_MAIN})
catkin_add_gtest(test_exploration test/unit/test_exploration.cpp)
target_link_libraries(test_exploration fleet_mapping_exploration ${FM_GTEST_MAIN})
# The demo's run log, scoring against the world and report (fleet_run).
fm_unit_test(test_fleet_run)
target_link_libraries(test_fleet_run fleet_mapping_fleet_run)

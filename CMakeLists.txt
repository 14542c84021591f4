cmake_minimum_required(VERSION 3.16)
project(fleet_mapping C CXX)

# Release by default: a -O0 build measured 2x slower and the simulator must keep up with real time.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
add_compile_options(-Wall -Wextra)
# scripts/fuzz: a clang build of the cores with AddressSanitizer + UBSan and libFuzzer's coverage (build-fuzz/)
option(FM_FUZZ "instrument everything for the libFuzzer targets (scripts/fuzz; clang only)" OFF)
if(FM_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(catkin REQUIRED COMPONENTS
  roscpp rosgraph_msgs std_msgs geometry_msgs sensor_msgs nav_msgs visualization_msgs
  tf2 tf2_ros tf2_geometry_msgs tf2_eigen rosbag message_generation std_srvs diagnostic_msgs diagnostic_updater
  topic_tools map_msgs)
find_package(Eigen3 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(urdfdom REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(TINYXML REQUIRED IMPORTED_TARGET tinyxml)  # robot descriptions checked before urdfdom
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs features2d calib3d)
find_package(Boost REQUIRED)  # Boost.Graph, header-only
find_package(PCL REQUIRED COMPONENTS common io filters segmentation features search kdtree sample_consensus)
find_package(ompl REQUIRED)
find_package(Ceres REQUIRED)  # the pose graph (loop closure)
find_package(octomap QUIET)  # optional: bench_mapper compares against it when present

add_message_files(FILES MapObject.msg BoxDetection.msg BoxDetectionArray.msg Obstacle.msg ObstacleArray.msg
  RobotExploration.msg ExplorationStatus.msg)
add_service_files(FILES SaveMap.srv ObjectName.srv MoveObject.srv)
generate_messages(DEPENDENCIES std_msgs geometry_msgs)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES fleet_mapping_common fleet_mapping_costmap fleet_mapping_infrastructure fleet_mapping_robot fleet_mapping_sim fleet_mapping_mapping fleet_mapping_planning fleet_mapping_ros
  CATKIN_DEPENDS roscpp std_msgs geometry_msgs sensor_msgs nav_msgs map_msgs tf2_ros message_runtime
  DEPENDS EIGEN3)  # its headers include Eigen

# ---- ROS-free core libraries (one per subsystem) ----
add_library(fleet_mapping_common
  src/common/depth_colormap.cpp
  src/common/depth_image.cpp
  src/common/grid_patch.cpp
  src/common/map_changes.cpp
  src/common/param_source.cpp
  src/common/pinhole.cpp
  src/common/map_file.cpp
  src/common/stage_stats.cpp)
target_include_directories(fleet_mapping_common PUBLIC include ${EIGEN3_INCLUDE_DIR} ${OpenCV_INCLUDE_DIRS})
target_link_libraries(fleet_mapping_common PUBLIC ${OpenCV_LIBS} yaml-cpp)

add_library(fleet_mapping_robot
  src/robot/description_check.cpp
  src/robot/robot_model.cpp
  src/robot/track_command.cpp)
target_include_directories(fleet_mapping_robot PUBLIC include ${EIGEN3_INCLUDE_DIR} ${urdfdom_INCLUDE_DIRS})
target_link_libraries(fleet_mapping_robot PUBLIC ${urdfdom_LIBRARIES} PRIVATE PkgConfig::TINYXML)

add_library(fleet_mapping_sim
  src/sim/prism.cpp
  src/sim/grid_walls.cpp
  src/sim/world.cpp
  src/sim/world_loader.cpp
  src/sim/ray_caster.cpp
  src/sim/depth_camera.cpp
  src/sim/tracked_base.cpp
  src/sim/wheel_odometry.cpp
  src/sim/collision.cpp
  src/sim/route.cpp
  src/sim/world_raster.cpp
  src/sim/simulation.cpp
  src/sim/sim_params.cpp
  src/sim/trajectory_log.cpp)
target_link_libraries(fleet_mapping_sim PUBLIC fleet_mapping_common fleet_mapping_robot)

add_library(fleet_mapping_mapping
  src/mapping/mapper_settings.cpp
  src/mapping/tiled_grid.cpp
  src/mapping/map_canvas.cpp
  src/mapping/band_scan.cpp
  src/mapping/grid_inserter.cpp
  src/mapping/scan_matcher.cpp
  src/mapping/depth_odometry.cpp
  src/mapping/mapper.cpp
  src/mapping/map_accuracy.cpp
  src/mapping/mapper_params.cpp
  src/mapping/voxel_point_map.cpp
  src/mapping/map_objects_file.cpp
  src/mapping/mapper_state_file.cpp)
target_link_libraries(fleet_mapping_mapping PUBLIC fleet_mapping_common)

# Loop closure's pose graph: Ceres kept out of the mapping library's users until the mapper needs it.
add_library(fleet_mapping_pose_graph src/mapping/pose_graph.cpp src/mapping/loop_closure.cpp)
target_link_libraries(fleet_mapping_pose_graph PUBLIC fleet_mapping_mapping ${CERES_LIBRARIES})  # Ceres::ceres on 2.x, ceres on 1.14

# Layered costmap (costmap_2d's contract and cost values): costmap, layers, static and inflation layers.
add_library(fleet_mapping_costmap
  src/costmap/cost_values.cpp
  src/costmap/costmap.cpp
  src/costmap/costmap_params.cpp
  src/costmap/distance_field.cpp
  src/costmap/footprint.cpp
  src/costmap/layer.cpp
  src/costmap/layered_costmap.cpp
  src/costmap/static_layer.cpp
  src/costmap/inflation_layer.cpp
  src/costmap/camera_obstacle_layer.cpp)
target_link_libraries(fleet_mapping_costmap PUBLIC fleet_mapping_common)

add_library(fleet_mapping_planning
  src/planning/planner_settings.cpp
  src/planning/plan.cpp
  src/planning/search_grid.cpp
  src/planning/block_corridor.cpp
  src/planning/map_inflater.cpp
  src/planning/wavefront_planner.cpp
  src/planning/grid_search.cpp
  src/planning/planner_params.cpp
  src/planning/path_follower.cpp
  src/planning/stall_monitor.cpp)
target_link_libraries(fleet_mapping_planning PUBLIC fleet_mapping_costmap fleet_mapping_robot)

# The OMPL backend, in a library of its own (OMPL headers stay out of the rest).
add_library(fleet_mapping_planning_ompl src/planning/ompl_planner.cpp)
target_include_directories(fleet_mapping_planning_ompl PRIVATE ${OMPL_INCLUDE_DIRS})
target_link_libraries(fleet_mapping_planning_ompl PUBLIC fleet_mapping_planning PRIVATE ${OMPL_LIBRARIES})

# Map merging: ORB features, RANSAC, Boost.Graph spanning tree, composition.
add_library(fleet_mapping_merging
  src/merging/merge_settings.cpp
  src/merging/grid_image.cpp
  src/merging/pair_estimator.cpp
  src/merging/correlative_search.cpp
  src/merging/wall_agreement.cpp
  src/merging/search_estimate.cpp
  src/merging/placement_memory.cpp
  src/merging/first_placement.cpp
  src/merging/transform_graph.cpp
  src/merging/grid_composer.cpp
  src/merging/merging_pipeline.cpp
  src/merging/merge_params.cpp)
target_include_directories(fleet_mapping_merging PRIVATE ${Boost_INCLUDE_DIRS})
target_link_libraries(fleet_mapping_merging PUBLIC fleet_mapping_common)
# Merging cases with ground truth (crops of real maps) and the real pairs: eval, bench, tests.
add_library(fleet_mapping_merge_eval src/eval/merge_cases.cpp)
target_link_libraries(fleet_mapping_merge_eval PUBLIC fleet_mapping_merging)


# Offline evaluation: the simulator driving the mapper, scored against ground truth (ROS-free).
add_library(fleet_mapping_eval src/eval/mapping_run.cpp src/eval/exploration_run.cpp src/eval/map_rotation.cpp)
target_link_libraries(fleet_mapping_eval PUBLIC fleet_mapping_sim fleet_mapping_mapping fleet_mapping_pose_graph
  fleet_mapping_exploration fleet_mapping_planning fleet_mapping_merging)

# Depth-only object recognition: PCL in its .cpp files only.
add_library(fleet_mapping_recognition
  src/recognition/recogniser_settings.cpp
  src/recognition/segmentation.cpp
  src/recognition/vfh_descriptor.cpp
  src/recognition/signature_library.cpp
  src/recognition/belief_filter.cpp
  src/recognition/recogniser.cpp
  src/recognition/recogniser_params.cpp)
target_include_directories(fleet_mapping_recognition PUBLIC include ${EIGEN3_INCLUDE_DIR} PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(fleet_mapping_recognition PRIVATE ${PCL_DEFINITIONS})
target_link_libraries(fleet_mapping_recognition PUBLIC fleet_mapping_common PRIVATE ${PCL_LIBRARIES})

# PCD reading, our own (header, ascii, binary, binary_compressed): no PCL (its reader crashed under fuzzing).
add_library(fleet_mapping_pcd_io src/io/pcd_file.cpp src/io/pcd_header.cpp src/io/lzf.cpp)
target_include_directories(fleet_mapping_pcd_io PUBLIC include ${EIGEN3_INCLUDE_DIR})

# The real VFH views described as the recogniser does: evaluation and benchmark.
add_library(fleet_mapping_recognition_eval src/eval/vfh_views.cpp)
target_link_libraries(fleet_mapping_recognition_eval PUBLIC fleet_mapping_recognition fleet_mapping_pcd_io)

# ---- ROS layer: conversions, params, node classes ----
add_library(fleet_mapping_ros
  src/ros/conversions.cpp
  src/ros/box_detection_conversions.cpp
  src/ros/params.cpp
  src/ros/tf_policy.cpp
  src/ros/mission_node.cpp
  src/ros/sim_node.cpp
  src/ros/sim_cameras.cpp
  src/ros/obstacle_node.cpp
  src/ros/static_map_update_node.cpp
  src/ros/mapper_node.cpp
  src/ros/depth_odometry_node.cpp
  src/ros/planner_node.cpp
  src/ros/merge_node.cpp
  src/ros/recogniser_node.cpp
  src/ros/stage_timings.cpp)
target_include_directories(fleet_mapping_ros PUBLIC ${catkin_INCLUDE_DIRS} ${CATKIN_DEVEL_PREFIX}/include)
target_link_libraries(fleet_mapping_ros PUBLIC fleet_mapping_sim fleet_mapping_mapping fleet_mapping_pose_graph fleet_mapping_planning
  fleet_mapping_planning_ompl fleet_mapping_merging fleet_mapping_recognition fleet_mapping_infrastructure
  fleet_mapping_sim_detectors ${catkin_LIBRARIES})
add_dependencies(fleet_mapping_ros ${catkin_EXPORTED_TARGETS} ${PROJECT_NAME}_generate_messages_cpp)

# The rosserial host for the robot's microcontroller: ROS-free core (protocol session, asio serial port).
add_library(fleet_mapping_serial_bridge src/serial_bridge/rosserial_host.cpp src/serial_bridge/serial_port_link.cpp
  src/serial_bridge/rosserial_port.cpp src/serial_bridge/firmware_health.cpp)
target_include_directories(fleet_mapping_serial_bridge PUBLIC include firmware/protocol)
target_link_libraries(fleet_mapping_serial_bridge PUBLIC fleet_mapping_common pthread)
add_executable(topic_bytes_node src/nodes/topic_bytes_main.cpp)
target_include_directories(topic_bytes_node PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(topic_bytes_node ${catkin_LIBRARIES})

add_executable(serial_bridge_node src/nodes/serial_bridge_main.cpp src/ros/device_services.cpp)
target_include_directories(serial_bridge_node PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(serial_bridge_node fleet_mapping_serial_bridge ${catkin_LIBRARIES})
add_executable(firmware_monitor_node src/nodes/firmware_monitor_main.cpp)
target_include_directories(firmware_monitor_node PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(firmware_monitor_node fleet_mapping_serial_bridge ${catkin_LIBRARIES})

# Infrastructure cameras: camera model, Objectron's box keypoints, box triangulation.
add_library(fleet_mapping_infrastructure
  src/infrastructure/box_keypoints.cpp
  src/infrastructure/camera_model.cpp
  src/infrastructure/box_triangulation.cpp
  src/infrastructure/association.cpp
  src/infrastructure/obstacle_tracker.cpp
  src/infrastructure/obstacle_locator.cpp
  src/infrastructure/map_obstacle_edits.cpp
  src/infrastructure/infrastructure_params.cpp)
target_link_libraries(fleet_mapping_infrastructure PUBLIC fleet_mapping_common)
# Exploration: frontier detectors (RRT, wavefront), filter, travel distance, assigner.
add_library(fleet_mapping_exploration
  src/exploration/frontier.cpp
  src/exploration/wavefront_frontier_detector.cpp
  src/exploration/rrt_frontier_detector.cpp
  src/exploration/frontier_filter.cpp
  src/exploration/travel_distance.cpp
  src/exploration/frontier_assigner.cpp
  src/exploration/explorer.cpp
  src/exploration/fleet_explorer.cpp
  src/exploration/explorer_params.cpp
  src/exploration/exploration_map.cpp)
target_link_libraries(fleet_mapping_exploration PUBLIC fleet_mapping_common)
# The simulator's infrastructure cameras: detections of Objectron's form from the world's true boxes.
add_library(fleet_mapping_sim_detectors src/sim/box_detector.cpp)
target_link_libraries(fleet_mapping_sim_detectors PUBLIC fleet_mapping_sim fleet_mapping_infrastructure)

# ---- costmap: the pluginlib layers and the node that loads them ----
# Debian's pluginlib is a CMake package of its own (pluginlib::pluginlib); Noetic's comes through catkin.
find_package(pluginlib QUIET)
if(TARGET pluginlib::pluginlib)
  set(FM_PLUGINLIB pluginlib::pluginlib)
else()
  find_package(catkin REQUIRED COMPONENTS pluginlib)
  set(FM_PLUGINLIB ${catkin_LIBRARIES})
endif()
add_library(fleet_mapping_costmap_plugins SHARED src/plugins/static_layer_plugin.cpp src/plugins/inflation_layer_plugin.cpp
  src/plugins/camera_obstacle_layer_plugin.cpp)
target_link_libraries(fleet_mapping_costmap_plugins fleet_mapping_ros fleet_mapping_costmap ${FM_PLUGINLIB})
add_executable(costmap_node src/nodes/costmap_main.cpp src/ros/costmap_node.cpp)
target_link_libraries(costmap_node fleet_mapping_ros fleet_mapping_costmap ${FM_PLUGINLIB})
add_dependencies(costmap_node fleet_mapping_costmap_plugins)
add_executable(exploration_node src/nodes/exploration_main.cpp src/ros/exploration_node.cpp src/ros/exploration_markers.cpp)
target_link_libraries(exploration_node fleet_mapping_ros fleet_mapping_exploration)
# A fleet run for the demo: its log (ROS-free, read back by the report) and the monitor node that writes it.
add_library(fleet_mapping_fleet_run src/fleet_run/run_log.cpp src/fleet_run/node_load.cpp src/fleet_run/run_figures.cpp src/fleet_run/report_pictures.cpp
  src/fleet_run/report_html.cpp src/fleet_run/stage_log.cpp)
target_link_libraries(fleet_mapping_fleet_run PUBLIC fleet_mapping_eval)
add_executable(fleet_report src/tools/fleet_report.cpp)
target_link_libraries(fleet_report fleet_mapping_fleet_run)
add_executable(fleet_monitor_node src/nodes/fleet_monitor_main.cpp src/ros/fleet_monitor_node.cpp)
target_link_libraries(fleet_monitor_node fleet_mapping_ros fleet_mapping_fleet_run)

# Where costmap_2d is installed (Noetic): one costmap_2d::Layer that runs any fleet_mapping layer in move_base's
# costmaps (costmap_2d_plugins.xml). Debian 12 has no costmap_2d: then it is not built.
find_package(costmap_2d QUIET)
if(costmap_2d_FOUND)
  message(STATUS "costmap_2d found: building the costmap_2d adapter layer (fleet_mapping::Costmap2DLayer)")
  add_library(fleet_mapping_costmap_2d_layer SHARED src/plugins/costmap_2d_adapter.cpp)
  target_include_directories(fleet_mapping_costmap_2d_layer SYSTEM PRIVATE ${costmap_2d_INCLUDE_DIRS})
  target_link_libraries(fleet_mapping_costmap_2d_layer fleet_mapping_costmap ${costmap_2d_LIBRARIES} ${FM_PLUGINLIB})
else()
  message(STATUS "costmap_2d not found: the costmap_2d adapter layer is not built (fine on Debian 12)")
endif()

# ---- nodes ----
foreach(node sim_node depth_view_node scripted_drive_node mapper_node depth_odometry_node planner_node mission_node cmd_vel_tracks_node map_merge_node
    recogniser_node obstacle_node static_map_update_node)
  string(REGEX REPLACE "_node$" "" base ${node})
  add_executable(${node} src/nodes/${base}_main.cpp)  # the node's main; its class (if any) is in src/ros/
  target_link_libraries(${node} fleet_mapping_ros)
endforeach()

# A benchmark or evaluation program: run with no arguments, it reads ../shared/data next to the source.
function(fm_data_program name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} ${ARGN})
  target_compile_definitions(${name} PRIVATE FM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()

# ---- benchmarks (run with no arguments) ----
fm_data_program(bench_sim_camera src/bench/bench_sim_camera.cpp fleet_mapping_sim)

fm_data_program(bench_mapper src/bench/bench_mapper.cpp fleet_mapping_eval fleet_mapping_pcd_io fleet_mapping_pose_graph)
if(octomap_FOUND)
  target_include_directories(bench_mapper PRIVATE ${OCTOMAP_INCLUDE_DIRS})
  target_link_libraries(bench_mapper ${OCTOMAP_LIBRARIES})
  target_compile_definitions(bench_mapper PRIVATE FM_HAVE_OCTOMAP)
endif()

fm_data_program(bench_planner src/bench/bench_planner.cpp fleet_mapping_planning fleet_mapping_planning_ompl)
fm_data_program(bench_costmap src/bench/bench_costmap.cpp fleet_mapping_costmap)
fm_data_program(bench_merging src/bench/bench_merging.cpp fleet_mapping_merge_eval)
fm_data_program(bench_recogniser src/bench/bench_recogniser.cpp fleet_mapping_recognition_eval)

# ---- evaluation programs ----
fm_data_program(eval_mapping src/eval/eval_mapping.cpp fleet_mapping_eval)
fm_data_program(bench_exploration src/bench/bench_exploration.cpp fleet_mapping_eval)
fm_data_program(eval_merging src/eval/eval_merging.cpp fleet_mapping_merge_eval fleet_mapping_eval)
fm_data_program(eval_recogniser src/eval/eval_recogniser.cpp fleet_mapping_recognition_eval)
fm_data_program(eval_triangulation src/eval/eval_triangulation.cpp fleet_mapping_infrastructure)

add_executable(world_map src/tools/world_map.cpp)
target_link_libraries(world_map fleet_mapping_sim)
# A screenshot of an X display (rviz under Xvfb for docs/: scripts/rviz_screenshot); built where Xlib is.
find_package(X11 QUIET)
if(X11_FOUND)
  add_executable(x_screenshot src/tools/x_screenshot.cpp)
  target_include_directories(x_screenshot PRIVATE ${X11_INCLUDE_DIR} ${OpenCV_INCLUDE_DIRS})
  target_link_libraries(x_screenshot ${X11_LIBRARIES} ${OpenCV_LIBS})
endif()
add_executable(merge_maps src/tools/merge_maps.cpp)
target_link_libraries(merge_maps fleet_mapping_merge_eval)
add_executable(replay_merging src/tools/replay_merging.cpp)
target_link_libraries(replay_merging fleet_mapping_ros fleet_mapping_merging ${catkin_LIBRARIES})

add_executable(map_accuracy src/eval/map_accuracy_tool.cpp)
target_link_libraries(map_accuracy fleet_mapping_eval)

# ---- firmware (firmware/, ATmega2560): its own project with the AVR toolchain, when avr-g++ is there ----
find_program(FM_AVR_GXX avr-g++)
if(FM_AVR_GXX)
  include(ExternalProject)
  ExternalProject_Add(firmware
    SOURCE_DIR ${PROJECT_SOURCE_DIR}/firmware
    BINARY_DIR ${CMAKE_BINARY_DIR}/firmware
    CMAKE_ARGS -DCMAKE_TOOLCHAIN_FILE=${PROJECT_SOURCE_DIR}/firmware/cmake/avr-gcc.cmake -DCMAKE_BUILD_TYPE=Release
    INSTALL_COMMAND ""
    BUILD_ALWAYS ON)
  set(FM_FIRMWARE_ELF ${CMAKE_BINARY_DIR}/firmware/tracked_robot.elf)
else()
  message(STATUS "avr-g++ not found: the firmware is not built (scripts/test installs gcc-avr)")
endif()

# The firmware in simavr (libsimavr-dev), for firmware-in-the-loop runs.
find_path(SIMAVR_INCLUDE_DIR sim_avr.h PATH_SUFFIXES simavr)
find_library(SIMAVR_LIBRARY simavr)
if(SIMAVR_INCLUDE_DIR AND SIMAVR_LIBRARY)
  add_library(fleet_mapping_firmware_sim src/firmware_sim/avr_rig.cpp)
  target_include_directories(fleet_mapping_firmware_sim PRIVATE ${SIMAVR_INCLUDE_DIR})
  target_link_libraries(fleet_mapping_firmware_sim PUBLIC fleet_mapping_common PRIVATE ${SIMAVR_LIBRARY} util pthread)
  add_executable(firmware_sim_node src/nodes/firmware_sim_main.cpp)
  target_include_directories(firmware_sim_node PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(firmware_sim_node fleet_mapping_firmware_sim ${catkin_LIBRARIES})
  target_compile_definitions(firmware_sim_node PRIVATE FM_FIRMWARE_ELF="${FM_FIRMWARE_ELF}"
    FM_FIRMWARE_INSTALLED_ELF="${CMAKE_INSTALL_PREFIX}/${CATKIN_PACKAGE_SHARE_DESTINATION}/firmware/tracked_robot.elf")
  add_executable(bench_serial src/bench/bench_serial.cpp)
  target_link_libraries(bench_serial fleet_mapping_firmware_sim fleet_mapping_serial_bridge)
  target_compile_definitions(bench_serial PRIVATE FM_FIRMWARE_DIR="${CMAKE_BINARY_DIR}/firmware")
  add_dependencies(bench_serial firmware)
else()
  message(STATUS "libsimavr not found: no firmware-in-the-loop (scripts/test installs libsimavr-dev)")
endif()

# ---- install (catkin_make install: a robot's own ROS) ----
# Every library and program defined above (the tests and fuzz targets come after), the headers, what launch
# files find under $(find fleet_mapping) and the plugin descriptions.
get_property(FM_TARGETS DIRECTORY PROPERTY BUILDSYSTEM_TARGETS)
foreach(target ${FM_TARGETS})
  get_target_property(type ${target} TYPE)
  if(type MATCHES "^(EXECUTABLE|SHARED_LIBRARY|STATIC_LIBRARY|MODULE_LIBRARY)$")
    list(APPEND FM_INSTALLED ${target})
  endif()
endforeach()
install(TARGETS ${FM_INSTALLED}
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/ DESTINATION ${CATKIN_GLOBAL_INCLUDE_DESTINATION})
install(DIRECTORY launch config urdf DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(FILES costmap_plugins.xml costmap_2d_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(PROGRAMS scripts/prefix_urdf DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/scripts)
catkin_install_python(PROGRAMS scripts/objectron_detector scripts/soak_patrol.py DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
if(FM_AVR_GXX)
  install(DIRECTORY ${CMAKE_BINARY_DIR}/firmware/ DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/firmware
    FILES_MATCHING PATTERN "*.elf" PATTERN "*.hex" PATTERN "CMakeFiles" EXCLUDE)
endif()

if(FM_FUZZ)
  include(test/fuzz/fuzz.cmake)
endif()

# ---- tests ----
if(CATKIN_ENABLE_TESTING)
  find_package(GTest REQUIRED)
  # gtest's main: GTest::gtest_main from CMake 3.20; before, GTest::Main (FindGTest) or gtest_main (Noetic's catkin
  # builds it from /usr/src/googletest). Debian's catkin looks only for GTest::gtest: with CMake < 3.20 it finds no
  # gtest although FindGTest did, so GTest::gtest is made here.
  if(TARGET GTest::gtest_main)
    set(FM_GTEST_MAIN GTest::gtest_main)
  elseif(TARGET gtest_main)
    set(FM_GTEST_MAIN gtest_main)
  else()
    set(FM_GTEST_MAIN GTest::Main)
  endif()
  if(NOT TARGET GTest::gtest AND TARGET GTest::GTest)
    add_library(GTest::gtest INTERFACE IMPORTED)
    set_target_properties(GTest::gtest PROPERTIES INTERFACE_LINK_LIBRARIES GTest::GTest)
    set(GTEST_FOUND TRUE)
    set(GTEST_INCLUDE_DIRS "")
    set(GTEST_LIBRARIES GTest::gtest)
  endif()
  find_package(rostest REQUIRED)
  add_compile_definitions(FM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  include(test/tests.cmake)
endif()

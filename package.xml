<?xml version="1.0"?>
<package format="3">
  <name>fleet_mapping</name>
  <version>0.1.0</version>
  <description>
    Mapping, recognition, planning and map merging for a small fleet of tracked RGB-D robots,
    with a deterministic simulator that stands in for the robots.
  </description>
  <maintainer email="fleet-mapping@example.org">fleet_mapping developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <exec_depend>message_runtime</exec_depend>

  <depend>roscpp</depend>
  <depend>rosgraph_msgs</depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>map_msgs</depend>
  <depend>pluginlib</depend>
  <depend>visualization_msgs</depend>
  <depend>std_srvs</depend>
  <depend>diagnostic_msgs</depend>
  <depend>diagnostic_updater</depend>
  <depend>topic_tools</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_geometry_msgs</depend>
  <depend>tf2_eigen</depend>
  <depend>rosbag</depend>
  <depend>urdfdom</depend>
  <depend>tinyxml</depend>
  <depend>yaml-cpp</depend>
  <depend>eigen</depend>
  <depend>libopencv-dev</depend>
  <depend>libpcl-all-dev</depend>
  <depend>ompl</depend>

  <!-- Noetic: fleet_mapping's layers in move_base's costmaps (the adapter is built where costmap_2d is found) -->
  <depend condition="$ROS_DISTRO == noetic">costmap_2d</depend>

  <exec_depend>robot_state_publisher</exec_depend>
  <exec_depend>rviz</exec_depend>

  <test_depend>rostest</test_depend>
  <test_depend>gtest</test_depend>

  <export>
    <fleet_mapping plugin="${prefix}/costmap_plugins.xml"/>
    <costmap_2d plugin="${prefix}/costmap_2d_plugins.xml"/>
  </export>
</package>

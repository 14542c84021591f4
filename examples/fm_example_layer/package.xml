<?xml version="1.0"?>
<package format="3">
  <name>fm_example_layer</name>
  <version>0.1.0</version>
  <description>
    A third party's costmap layer for fleet_mapping, built on its own against fleet_mapping's headers and library
    and loaded by costmap_node through pluginlib: keep-out zones, lethal wherever the yaml lists them.
    A template for your own layer; its test shows fleet_mapping loading it unchanged.
  </description>
  <maintainer email="fleet-mapping@example.org">fleet_mapping developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>fleet_mapping</depend>
  <depend>roscpp</depend>
  <depend>pluginlib</depend>
  <test_depend>rostest</test_depend>
  <test_depend>rospy</test_depend>

  <export>
    <fleet_mapping plugin="${prefix}/example_layer_plugins.xml"/>
  </export>
</package>

<!-- The office watched by four infrastructure cameras (config/worlds/office_cameras.yaml): the simulator (cameras
     publish /cameras/<name>/detections; /move_object moves a box), robot1 localised on the building map (frame
     map; the simulator's truth stands in for a localiser), planning on a costmap with the cameras' layer and driving (mission), and the
     infrastructure nodes keeping /map and /obstacles current. Send robot1/goal_pose in frame map. -->
<launch>
  <arg name="rviz" default="false"/>
  <arg name="time_threshold" default="60.0"/>
  <arg name="real_time_factor" default="1.0"/>
  <include file="$(find fleet_mapping)/launch/sim.launch">
    <arg name="world" value="$(find fleet_mapping)/config/worlds/office_cameras.yaml"/>
    <arg name="publish_world_tf" value="true"/>
    <arg name="world_tf_from_truth" value="true"/>  <!-- robot1 localised on the building map (no localiser here) -->
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
  </include>
  <param name="sim/world_frame" value="map"/>
  <include file="$(find fleet_mapping)/launch/robot.launch">
    <arg name="ns" value="robot1"/>
    <arg name="mapping" value="false"/>
    <arg name="map_frame" value="map"/>
    <arg name="costmap_config" value="$(find fleet_mapping)/config/costmap_cameras.yaml"/>
    <arg name="mission" value="true"/>
  </include>
  <include file="$(find fleet_mapping)/launch/infrastructure.launch">
    <arg name="time_threshold" value="$(arg time_threshold)"/>
  </include>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find fleet_mapping)/config/infrastructure.rviz"/>
</launch>

<!-- The infrastructure cameras' side of the fleet: obstacle_node (every camera's BoxDetectionArray -> boxes on the
     map -> /obstacles, latched) and static_map_update_node (the building map from map_file, or from map_in when
     map_file is empty, with the obstacles' moves applied -> /map). Settings in config (config/infrastructure.yaml);
     time_threshold: how long a moved object must stay before the map takes it. -->
<launch>
  <arg name="config" default="$(find fleet_mapping)/config/infrastructure.yaml"/>
  <arg name="map_file" default="$(find fleet_mapping)/config/maps/office.yaml"/>
  <arg name="map_in" default="map_in"/>
  <arg name="time_threshold" default="60.0"/>
  <node pkg="fleet_mapping" type="obstacle_node" name="obstacles" output="screen">
    <rosparam command="load" file="$(arg config)"/>
    <param name="time_threshold" value="$(arg time_threshold)"/>
  </node>
  <node pkg="fleet_mapping" type="static_map_update_node" name="static_map" output="screen">
    <rosparam command="load" file="$(arg config)"/>
    <param name="map_file" value="$(arg map_file)"/>
    <remap from="map_in" to="$(arg map_in)"/>
  </node>
</launch>

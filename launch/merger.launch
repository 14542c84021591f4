<!-- The map merger: finds every /<robot>/map at run time and publishes the merged /map, TF
     map -> <robot>/map per merged robot and map_merge/status. config/merger.yaml holds the settings; a
     second file (e.g. config/merger_office.yaml) can switch to known initial poses. -->
<launch>
  <arg name="config" default="$(find fleet_mapping)/config/merger.yaml"/>
  <arg name="poses" default=""/>
  <arg name="respawn" default="false"/>  <!-- true: started again 1 s after it dies -->
  <node pkg="fleet_mapping" type="map_merge_node" name="map_merge" output="screen"
        respawn="$(arg respawn)" respawn_delay="1">
    <rosparam command="load" file="$(arg config)"/>
    <rosparam if="$(eval poses != '')" command="load" file="$(arg poses)"/>
  </node>
</launch>

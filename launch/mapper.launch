<!-- The RGB-D band mapper on its own, for any robot: clouds on `cloud`, odometry from TF. robot.launch
     includes it for the tracked robot; other robots (or recorded bags) set the frames and height here. -->
<launch>
  <arg name="ns" default="robot1"/>
  <arg name="cloud" default="camera/depth/points"/>
  <arg name="config" default="$(find fleet_mapping)/config/mapper.yaml"/>
  <arg name="initial_pose" default="[0.0, 0.0, 0.0]"/>
  <arg name="drift_correction" default="true"/>
  <arg name="loop_closure" default="false"/>  <!-- submaps, loop search and a pose graph; the map redrawn after each loop -->
  <arg name="map_frame" default="$(arg ns)/map"/>
  <arg name="odom_frame" default="$(arg ns)/odom"/>
  <arg name="robot_height" default="0.40"/>
  <arg name="tf_fallback_latest" default="false"/>
  <arg name="tf_max_age" default="1.0"/>
  <arg name="respawn" default="false"/>
  <arg name="autosave_path" default=""/>  <!-- base path of the saved state ("": none) -->
  <arg name="resume" default="false"/>    <!-- start from the state saved at autosave_path -->
  <node pkg="fleet_mapping" type="mapper_node" name="mapper" ns="$(arg ns)" output="screen"
        respawn="$(arg respawn)" respawn_delay="1">
    <rosparam command="load" file="$(arg config)"/>
    <rosparam param="initial_pose" subst_value="true">$(arg initial_pose)</rosparam>
    <param name="matcher/enabled" value="$(arg drift_correction)"/>
    <param name="loop_closure/enabled" value="$(arg loop_closure)"/>
    <param name="map_frame" value="$(arg map_frame)"/>
    <param name="odom_frame" value="$(arg odom_frame)"/>
    <param name="robot_height" value="$(arg robot_height)"/>
    <param name="tf_fallback_latest" value="$(arg tf_fallback_latest)"/>
    <param name="tf_max_age" value="$(arg tf_max_age)"/>
    <param name="autosave_path" value="$(arg autosave_path)"/>
    <param name="resume" value="$(arg resume)"/>
    <remap from="cloud" to="$(arg cloud)"/>
  </node>
</launch>

<!-- The RGB-D band mapper on its own, for any robot: clouds on `cloud`, odometry from TF. robot.launch
     includes it for the tracked robot; other robots (or recorded bags) set the frames and height here. -->
<launch>
  <arg name="ns" default="robot1"/>
  <arg name="cloud" default="camera/depth/points"/>
  <arg name="config" default="$(find fleet_mapping)/config/mapper.yaml"/>
  <arg name="initial_pose" default="[0.0, 0.0, 0.0]"/>
  <arg name="drift_correction" default="true"/>
  <arg name="map_frame" default="$(arg ns)/map"/>
  <arg name="odom_frame" default="$(arg ns)/odom"/>
  <arg name="robot_height" default="0.40"/>
  <arg name="tf_fallback_latest" default="false"/>
  <arg name="max_cloud_age" default="1.0"/>
  <node pkg="fleet_mapping" type="mapper_node" name="mapper" ns="$(arg ns)" output="screen">
    <rosparam command="load" file="$(arg config)"/>
    <rosparam param="initial_pose" subst_value="true">$(arg initial_pose)</rosparam>
    <param name="matcher/enabled" value="$(arg drift_correction)"/>
    <param name="map_frame" value="$(arg map_frame)"/>
    <param name="odom_frame" value="$(arg odom_frame)"/>
    <param name="robot_height" value="$(arg robot_height)"/>
    <param name="tf_fallback_latest" value="$(arg tf_fallback_latest)"/>
    <param name="max_cloud_age" value="$(arg max_cloud_age)"/>
    <remap from="cloud" to="$(arg cloud)"/>
  </node>
</launch>

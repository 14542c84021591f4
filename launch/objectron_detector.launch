<!-- A real camera as an infrastructure camera: MediaPipe's Objectron on its image topic, publishing
     /cameras/<name>/detections (and its camera_info relayed there) for obstacle_node. The camera's pose must be on
     TF (map -> its optical frame). Needs `pip install mediapipe` and the model files in model_dir (MediaPipe would
     download them at run time): the node says which are missing. View with config/infrastructure.rviz. -->
<launch>
  <arg name="name" default="cam1"/>
  <arg name="image" default="/$(arg name)/image_raw"/>
  <arg name="camera_info" default="/$(arg name)/camera_info"/>
  <arg name="model_dir" default="$(env HOME)/.ros/fleet_mapping/objectron"/>
  <arg name="model_name" default="Chair"/>
  <group ns="cameras/$(arg name)">
    <node pkg="fleet_mapping" type="objectron_detector" name="objectron" output="screen">
      <param name="model_dir" value="$(arg model_dir)"/>
      <param name="model_name" value="$(arg model_name)"/>
      <remap from="image" to="$(arg image)"/>
      <remap from="camera_info" to="$(arg camera_info)"/>
    </node>
    <node pkg="topic_tools" type="relay" name="camera_info_relay" args="$(arg camera_info) camera_info"/>
  </group>
</launch>

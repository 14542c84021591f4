<!-- A colourised picture of what a robot's depth camera sees, on <ns>/camera/depth/view and on disk. -->
<launch>
  <arg name="ns" default="robot1"/>
  <arg name="save_path" default=""/>
  <node pkg="fleet_mapping" type="depth_view_node" name="depth_view" ns="$(arg ns)">
    <remap from="points" to="camera/depth/points"/>
    <remap from="image" to="camera/depth/view"/>
    <param name="save_path" value="$(arg save_path)"/>
  </node>
</launch>

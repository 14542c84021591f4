<!-- Two robots in one world and one TF tree (robot1/..., robot2/...). With no mapper yet, the simulator
     ties each robot's odom frame to the world frame so rviz can show both. -->
<launch>
  <arg name="world" default="$(find fleet_mapping)/config/worlds/office.yaml"/>
  <arg name="rviz" default="false"/>
  <include file="$(find fleet_mapping)/launch/sim.launch">
    <arg name="world" value="$(arg world)"/>
    <arg name="robots" value="[robot1, robot2]"/>
    <arg name="publish_world_tf" value="true"/>
  </include>
  <include file="$(find fleet_mapping)/launch/robot.launch"><arg name="ns" value="robot1"/></include>
  <include file="$(find fleet_mapping)/launch/robot.launch"><arg name="ns" value="robot2"/></include>
  <include file="$(find fleet_mapping)/launch/depth_view.launch"><arg name="ns" value="robot1"/></include>
  <include file="$(find fleet_mapping)/launch/depth_view.launch"><arg name="ns" value="robot2"/></include>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find fleet_mapping)/config/fleet.rviz"/>
</launch>

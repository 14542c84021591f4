<!-- Two robots in one world and one TF tree (robot1/..., robot2/...), each mapping on its own
     (robotN/map). With mapping:=false the simulator ties each odom frame to the world frame instead,
     so rviz (fixed frame world) shows both. -->
<launch>
  <arg name="world" default="$(find fleet_mapping)/config/worlds/office.yaml"/>
  <arg name="rviz" default="false"/>
  <arg name="mapping" default="true"/>
  <include file="$(find fleet_mapping)/launch/sim.launch">
    <arg name="world" value="$(arg world)"/>
    <arg name="robots" value="[robot1, robot2]"/>
    <arg name="publish_world_tf" value="$(eval not mapping)"/>
  </include>
  <include file="$(find fleet_mapping)/launch/robot.launch">
    <arg name="ns" value="robot1"/>
    <arg name="mapping" value="$(arg mapping)"/>
  </include>
  <include file="$(find fleet_mapping)/launch/robot.launch">
    <arg name="ns" value="robot2"/>
    <arg name="mapping" value="$(arg mapping)"/>
  </include>
  <include file="$(find fleet_mapping)/launch/depth_view.launch"><arg name="ns" value="robot1"/></include>
  <include file="$(find fleet_mapping)/launch/depth_view.launch"><arg name="ns" value="robot2"/></include>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find fleet_mapping)/config/fleet.rviz"/>
</launch>

<!-- Two robots in one world and one TF tree (robot1/..., robot2/...), each mapping on its own
     (robotN/map, starting at identity: a robot's map frame is where it was spawned), and the map merger
     joining them into /map (merging:=true; known_poses:=true places them by config/merger_office.yaml
     instead of estimating). With mapping:=false the simulator ties each odom frame to the world frame
     instead, so rviz (fixed frame world) shows both. -->
<launch>
  <arg name="world" default="$(find fleet_mapping)/config/worlds/office.yaml"/>
  <arg name="rviz" default="false"/>
  <arg name="mapping" default="true"/>
  <arg name="merging" default="$(arg mapping)"/>
  <arg name="known_poses" default="false"/>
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
  <include if="$(arg merging)" file="$(find fleet_mapping)/launch/merger.launch">
    <arg name="poses" value="$(eval find('fleet_mapping') + '/config/merger_office.yaml' if known_poses else '')"/>
  </include>
  <include file="$(find fleet_mapping)/launch/depth_view.launch"><arg name="ns" value="robot1"/></include>
  <include file="$(find fleet_mapping)/launch/depth_view.launch"><arg name="ns" value="robot2"/></include>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find fleet_mapping)/config/fleet.rviz"/>
</launch>

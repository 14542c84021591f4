<!-- The fleet's nodes for a base station (README "The fleet on several computers"): the map merger, which finds each
     robot's /<robot>/map at run time and places it without initial poses (poses:=config/merger_office.yaml places them
     by known poses), and exploration on the merged /map sending each robot in `robots` to its frontiers. Each robot
     runs robot.launch ns:=<robot> mission:=true align_at_goal:=true on its own computer, on the same ROS master. -->
<launch>
  <arg name="robots" default="[robot1, robot2, robot3]"/>
  <arg name="poses" default=""/>  <!-- "": unknown initial poses, estimated -->
  <arg name="explore" default="true"/>
  <arg name="detector" default="rrt"/>  <!-- rrt | wavefront -->
  <arg name="respawn" default="false"/>  <!-- true: a fleet node that dies is started again 1 s later -->
  <arg name="rviz" default="false"/>
  <include file="$(find fleet_mapping)/launch/merger.launch">
    <arg name="poses" value="$(arg poses)"/>
    <arg name="respawn" value="$(arg respawn)"/>
  </include>
  <include if="$(arg explore)" file="$(find fleet_mapping)/launch/exploration.launch">
    <arg name="robots" value="$(arg robots)"/>
    <arg name="detector" value="$(arg detector)"/>
    <arg name="respawn" value="$(arg respawn)"/>
  </include>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find fleet_mapping)/config/exploration.rviz"/>
</launch>

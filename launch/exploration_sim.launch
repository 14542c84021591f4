<!-- Two robots explore the simulated office by themselves: the simulator, each robot's mapper, costmap, planner
     and mission (facing its frontier at each goal), the merger with known initial poses (config/merger_office.yaml)
     and exploration on the merged /map. No clicks: it starts at once and says "explored" when done
     (/exploration/status). rviz:=true shows the merged map, frontiers, goals and trees. -->
<launch>
  <arg name="world" default="$(find fleet_mapping)/config/worlds/office.yaml"/>
  <arg name="rviz" default="false"/>
  <arg name="detector" default="rrt"/>
  <arg name="real_time_factor" default="1.0"/>
  <include file="$(find fleet_mapping)/launch/sim.launch">
    <arg name="world" value="$(arg world)"/>
    <arg name="robots" value="[robot1, robot2]"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
  </include>
  <include file="$(find fleet_mapping)/launch/robot.launch">
    <arg name="ns" value="robot1"/>
    <arg name="mission" value="true"/>
    <arg name="align_at_goal" value="true"/>
  </include>
  <include file="$(find fleet_mapping)/launch/robot.launch">
    <arg name="ns" value="robot2"/>
    <arg name="mission" value="true"/>
    <arg name="align_at_goal" value="true"/>
  </include>
  <include file="$(find fleet_mapping)/launch/merger.launch">
    <arg name="poses" value="$(find fleet_mapping)/config/merger_office.yaml"/>
  </include>
  <include file="$(find fleet_mapping)/launch/exploration.launch">
    <arg name="robots" value="[robot1, robot2]"/>
    <arg name="detector" value="$(arg detector)"/>
  </include>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find fleet_mapping)/config/exploration.rviz"/>
</launch>

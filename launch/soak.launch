<!-- scripts/soak: the exploration fleet (exploration_sim.launch: sim, two robots with mapper, costmap, planner
     and mission, the merger and exploration), then a patrol that keeps both robots driving between points of
     both rooms once the office is explored. -->
<launch>
  <arg name="rviz" default="false"/>
  <include file="$(find fleet_mapping)/launch/exploration_sim.launch">
    <arg name="rviz" value="$(arg rviz)"/>
  </include>
  <node pkg="fleet_mapping" type="soak_patrol.py" name="soak_patrol" output="screen">
    <rosparam param="goals">[[2.0, 2.5], [5.5, 4.0], [8.5, 4.0], [10.5, 3.5], [9.0, 6.5], [2.0, 6.0]]</rosparam>
    <param name="period" value="40.0"/>
  </node>
</launch>

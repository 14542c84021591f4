<!-- Exploration for a fleet: frontiers on the merged /map (or one robot's map), each robot sent to one by its
     <robot>/goal_pose (its planner and mission drive it there; run each robot's mission with align_at_goal so it
     faces its frontier). Status on /exploration/status, rviz markers on /exploration/markers. -->
<launch>
  <arg name="config" default="$(find fleet_mapping)/config/exploration.yaml"/>
  <arg name="robots" default="[robot1, robot2]"/>
  <arg name="map_topic" default="/map"/>
  <arg name="detector" default="rrt"/>  <!-- rrt | wavefront -->
  <arg name="respawn" default="false"/>  <!-- true: started again 1 s after it dies -->
  <node pkg="fleet_mapping" type="exploration_node" name="exploration" output="screen"
        respawn="$(arg respawn)" respawn_delay="1">
    <rosparam command="load" file="$(arg config)"/>
    <rosparam param="robots" subst_value="true">$(arg robots)</rosparam>
    <param name="map_topic" value="$(arg map_topic)"/>
    <param name="detector" value="$(arg detector)"/>
  </node>
</launch>

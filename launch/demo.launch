<!-- The demo: robot1 drives a scripted route through the office world while its band mapper builds a
     1 cm map, then the planner and mission take it to a goal behind obstacles (config/demo_route.yaml);
     the run and the map are written to results_dir. The mapper starts at robot1's spawn pose
     from the world file (initial_pose), so its map frame is the world frame. With rviz:=true it opens
     config/demo.rviz and keeps running after the route. -->
<launch>
  <arg name="rviz" default="false"/>
  <arg name="results_dir" default="$(find fleet_mapping)/results"/>
  <arg name="world" default="$(find fleet_mapping)/config/worlds/office.yaml"/>
  <arg name="real_time_factor" default="1.0"/>
  <arg name="mapper_updates" default="true"/>  <!-- false: robot1's mapper sends its whole map every time (as before map_updates) -->
  <include file="$(find fleet_mapping)/launch/sim.launch">
    <arg name="world" value="$(arg world)"/>
    <arg name="robots" value="[robot1, robot2]"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
  </include>
  <include file="$(find fleet_mapping)/launch/robot.launch">
    <arg name="ns" value="robot1"/>
    <arg name="initial_pose" value="[1.5, 3.0, 0.0]"/>
    <arg name="mission" value="true"/>
  </include>
  <param name="/robot1/mapper/publish_updates" value="$(arg mapper_updates)"/>
  <param unless="$(arg mapper_updates)" name="/robot1/mapper/map_growth_tiles" value="0"/>
  <param unless="$(arg mapper_updates)" name="/robot1/mapper/min_resize_period" value="0.0"/>
  <!-- what robot1's mapper sends, in results_dir/mapper_bytes.txt -->
  <node pkg="fleet_mapping" type="topic_bytes_node" name="mapper_bytes" output="log">
    <rosparam param="topics">[/robot1/map, /robot1/map_updates, /robot1/map_metadata]</rosparam>
    <param name="output" value="$(arg results_dir)/mapper_bytes.txt"/>
  </node>
  <!-- robot2 maps room 2 from its own frame (its mapper starts at identity: robot2/map is where it was
       spawned); the merger places it by its known spawn pose (config/merger_demo.yaml) -->
  <include file="$(find fleet_mapping)/launch/robot.launch">
    <arg name="ns" value="robot2"/>
    <arg name="planning" value="false"/>
  </include>
  <node pkg="fleet_mapping" type="scripted_drive_node" name="scripted_drive" ns="robot2" output="screen">
    <rosparam command="load" file="$(find fleet_mapping)/config/demo_route_robot2.yaml"/>
  </node>
  <include file="$(find fleet_mapping)/launch/merger.launch">
    <arg name="poses" value="$(find fleet_mapping)/config/merger_demo.yaml"/>
  </include>
  <include file="$(find fleet_mapping)/launch/depth_view.launch">
    <arg name="ns" value="robot1"/>
    <arg name="save_path" value="$(arg results_dir)/camera_depth.png"/>
  </include>
  <node pkg="fleet_mapping" type="scripted_drive_node" name="scripted_drive" ns="robot1" output="screen"
        required="$(eval not rviz)">
    <rosparam command="load" file="$(find fleet_mapping)/config/demo_route.yaml"/>
    <param name="results_dir" value="$(arg results_dir)"/>
    <param name="world" value="$(arg world)"/>
    <param name="save_map_service" value="/robot1/mapper/save_map"/>
    <param name="save_merged_map_service" value="/map_merge/save_map"/>
    <rosparam param="save_more_maps">[/robot2/mapper/save_map, robot2_map]</rosparam>
  </node>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find fleet_mapping)/config/demo.rviz"/>
</launch>

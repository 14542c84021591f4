<!-- One robot, in its own namespace with TF-prefixed links ("robot1/base_link") so several robots share
     one TF tree: description, state publisher, (odometry:=depth) odom -> base_link from the depth camera for a
     robot without wheel encoders (the wheels' odometry comes from the simulator or the robot otherwise), (mapping:=true) the RGB-D band mapper publishing
     <ns>/map and <ns>/map -> <ns>/odom, (costmap:=true) the layered costmap on it (<ns>/costmap and
     <ns>/costmap_updates, the layers in costmap_config), (planning:=true) the planner (on the costmap, or on the
     raw map when costmap:=false): <ns>/goal_pose -> <ns>/goal_path, (mission:=true) the path follower
     driving the tracks along it (map_frame: the frame they plan and drive in), and (recognition:=true) the depth-only object recogniser with its signature
     library in object_library. -->
<launch>
  <arg name="ns" default="robot1"/>
  <arg name="urdf" default="$(find fleet_mapping)/urdf/tracked_robot.urdf"/>
  <arg name="odometry" default="wheels"/>  <!-- depth: odom -> base_link from the depth camera and the track commands -->
  <arg name="mapping" default="true"/>
  <arg name="mapper_config" default="$(find fleet_mapping)/config/mapper.yaml"/>
  <arg name="initial_pose" default="[0.0, 0.0, 0.0]"/>
  <arg name="drift_correction" default="true"/>
  <arg name="loop_closure" default="false"/>
  <arg name="costmap" default="true"/>
  <arg name="costmap_config" default="$(find fleet_mapping)/config/costmap.yaml"/>
  <arg name="planning" default="true"/>
  <arg name="planner_config" default="$(find fleet_mapping)/config/planner.yaml"/>
  <arg name="mission" default="false"/>
  <arg name="align_at_goal" default="false"/>
  <arg name="mission_tracks" default="true"/>  <!-- false: the mission sends cmd_vel only (cmd_vel_tracks_node makes track speeds) -->  <!-- the mission turns to the goal pose's heading at the end -->
  <arg name="recognition" default="false"/>
  <arg name="map_frame" default="$(arg ns)/map"/>  <!-- "map": the robot localised on a building map (no mapper) -->
  <arg name="object_library" default="$(env HOME)/.ros/fleet_mapping/objects"/>
  <arg name="respawn" default="false"/>  <!-- true: a node that dies is started again (1 s later) -->
  <arg name="mapper_autosave" default=""/>  <!-- base path: the mapper saves its state there; with respawn it resumes from it -->
  <arg name="mapper_resume" default="$(eval arg('respawn') and arg('mapper_autosave') != '')"/>
  <group ns="$(arg ns)">
    <param name="robot_description" command="$(find fleet_mapping)/scripts/prefix_urdf $(arg urdf) $(arg ns)"/>
    <node pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher">
      <param name="publish_frequency" value="20.0"/>
    </node>
    <node if="$(eval arg('odometry') == 'depth')" pkg="fleet_mapping" type="depth_odometry_node" name="depth_odometry"
          output="screen" respawn="$(arg respawn)" respawn_delay="1">
      <rosparam command="load" file="$(find fleet_mapping)/config/depth_odometry.yaml"/>
    </node>
    <node if="$(arg costmap)" pkg="fleet_mapping" type="costmap_node" name="costmap" output="screen"
          respawn="$(arg respawn)" respawn_delay="1">
      <rosparam command="load" file="$(arg costmap_config)"/>
      <param name="global_frame" value="$(arg map_frame)"/>
    </node>
    <node if="$(arg planning)" pkg="fleet_mapping" type="planner_node" name="planner" output="screen"
          respawn="$(arg respawn)" respawn_delay="1">
      <rosparam command="load" file="$(arg planner_config)"/>
      <param name="use_costmap" value="$(arg costmap)"/>
      <param name="map_frame" value="$(arg map_frame)"/>
    </node>
    <node if="$(arg recognition)" pkg="fleet_mapping" type="recogniser_node" name="recogniser" output="screen"
          respawn="$(arg respawn)" respawn_delay="1">
      <rosparam command="load" file="$(find fleet_mapping)/config/recogniser.yaml"/>
      <param name="library_dir" value="$(arg object_library)"/>
    </node>
    <node if="$(arg mission)" pkg="fleet_mapping" type="mission_node" name="mission" output="screen"
          respawn="$(arg respawn)" respawn_delay="1">
      <rosparam command="load" file="$(find fleet_mapping)/config/mission.yaml"/>
      <param name="align_at_goal" value="$(arg align_at_goal)"/>
      <param name="publish_tracks" value="$(arg mission_tracks)"/>
      <param name="map_frame" value="$(arg map_frame)"/>
    </node>
  </group>
  <include if="$(arg mapping)" file="$(find fleet_mapping)/launch/mapper.launch">
    <arg name="ns" value="$(arg ns)"/>
    <arg name="config" value="$(arg mapper_config)"/>
    <arg name="initial_pose" value="$(arg initial_pose)"/>
    <arg name="drift_correction" value="$(arg drift_correction)"/>
    <arg name="loop_closure" value="$(arg loop_closure)"/>
    <arg name="respawn" value="$(arg respawn)"/>
    <arg name="autosave_path" value="$(arg mapper_autosave)"/>
    <arg name="resume" value="$(arg mapper_resume)"/>
  </include>
</launch>

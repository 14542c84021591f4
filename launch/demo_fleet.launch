<!-- The main job (scripts/demo): three robots map a building they do not know by themselves. robot1's tracks
     are driven by its firmware running in simavr, through the serial bridge (firmware:=false: directly). Each robot has
     odometry from its depth camera (no wheel encoders, as the thesis robot), its mapper, costmap, planner and
     mission; the fleet has the merger (the robots' spawn poses unknown to it unless known_poses:=true; robot1's
     map frame is the merged map's) and exploration on the merged /map. fleet_monitor_node prints a progress line
     every few seconds, ends the run when exploration says "explored" or at time_limit (s of sim time), saves the
     maps and writes the run's log to results_dir; then scripts/demo runs fleet_report on it. robots:=2 runs
     robot1 and robot2 only (the quick demo). -->
<launch>
  <arg name="world" default="$(find fleet_mapping)/config/worlds/willow_offices.yaml"/>
  <arg name="robots" default="3"/>  <!-- 2 or 3 -->
  <arg name="results_dir" default="$(find fleet_mapping)/results"/>
  <arg name="time_limit" default="780"/>
  <arg name="known_poses" default="false"/>  <!-- true: the merger places maps by the spawn poses in known_poses_file -->
  <arg name="known_poses_file" default="$(find fleet_mapping)/config/merger_willow.yaml"/>
  <arg name="odometry" default="depth"/>  <!-- wheels: the simulator's wheel odometry (with drift) and the mapper's matching -->
  <arg name="detector" default="rrt"/>
  <arg name="firmware" default="true"/>  <!-- robot1's tracks driven by its firmware in simavr through the serial bridge -->
  <arg name="rviz" default="false"/>
  <arg name="loop_closure" default="false"/>  <!-- each robot's mapper with submaps and a pose graph -->
  <arg name="monitor_required" default="true"/>  <!-- false: the rest keeps running when the monitor ends (fleet_quick.test) -->
  <arg name="record_maps" default="false"/>  <!-- true: the robots' maps into <results_dir>/maps.bag (replay_merging) -->
  <arg name="robot_names" value="$(eval '[robot1, robot2, robot3]' if int(robots) == 3 else '[robot1, robot2]')"/>
  <arg name="depth" value="$(eval odometry == 'depth')"/>
  <include file="$(find fleet_mapping)/launch/sim.launch">
    <arg name="world" value="$(arg world)"/>
    <arg name="robots" value="$(arg robot_names)"/>
    <arg name="wheel_odometry" value="$(eval not depth)"/>
    <arg name="firmware_robots" value="$(eval '[robot1]' if firmware else '[]')"/>
  </include>
  <include file="$(find fleet_mapping)/launch/robot.launch">
    <arg name="ns" value="robot1"/>
    <arg name="mission" value="true"/>
    <arg name="mission_tracks" value="$(eval not firmware)"/>  <!-- cmd_vel -> cmd_vel_tracks -> the bridge -> the firmware -->
    <arg name="align_at_goal" value="true"/>
    <arg name="odometry" value="$(arg odometry)"/>
    <arg name="drift_correction" value="$(eval not depth)"/>
    <arg name="loop_closure" value="$(arg loop_closure)"/>
  </include>
  <include file="$(find fleet_mapping)/launch/robot.launch">
    <arg name="ns" value="robot2"/>
    <arg name="mission" value="true"/>
    <arg name="align_at_goal" value="true"/>
    <arg name="odometry" value="$(arg odometry)"/>
    <arg name="drift_correction" value="$(eval not depth)"/>
    <arg name="loop_closure" value="$(arg loop_closure)"/>
  </include>
  <include if="$(eval int(robots) == 3)" file="$(find fleet_mapping)/launch/robot.launch">
    <arg name="ns" value="robot3"/>
    <arg name="mission" value="true"/>
    <arg name="align_at_goal" value="true"/>
    <arg name="odometry" value="$(arg odometry)"/>
    <arg name="drift_correction" value="$(eval not depth)"/>
    <arg name="loop_closure" value="$(arg loop_closure)"/>
  </include>
  <include if="$(arg firmware)" file="$(find fleet_mapping)/launch/firmware_sim.launch">
    <arg name="ns" value="robot1"/>
    <arg name="pty" value="/tmp/$(anon fleet_mapping_demo_tty)"/>
  </include>
  <include file="$(find fleet_mapping)/launch/merger.launch">
    <arg name="poses" value="$(eval known_poses_file if known_poses else '')"/>
  </include>
  <param name="/map_merge/reference_robot" value="robot1"/>
  <!-- the merged map at 5 cm, as exploration coarsens it anyway: the mappers' 1 cm maps max-pooled -->
  <param name="/map_merge/resolution" value="0.05"/>
  <include file="$(find fleet_mapping)/launch/exploration.launch">
    <arg name="robots" value="$(arg robot_names)"/>
    <arg name="detector" value="$(arg detector)"/>
  </include>
  <!-- the map exploration worked on when it said "explored", beside the run's other files -->
  <param name="/exploration/explored_map" value="$(arg results_dir)/exploration_map_explored"/>
  <node pkg="fleet_mapping" type="fleet_monitor_node" name="fleet_monitor" output="screen" required="$(arg monitor_required)">
    <rosparam param="robots" subst_value="true">$(arg robot_names)</rosparam>
    <param name="world" value="$(arg world)"/>
    <param name="results_dir" value="$(arg results_dir)"/>
    <param name="time_limit" value="$(arg time_limit)"/>
  </node>
  <node if="$(arg record_maps)" pkg="rosbag" type="record" name="record_maps"
        args="-q -O $(arg results_dir)/maps.bag -e '/robot[0-9]+/map(_updates)?'"/>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find fleet_mapping)/config/fleet.rviz"/>
</launch>

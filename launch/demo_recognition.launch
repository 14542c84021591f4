<!-- The recognition demo: robot3 in config/worlds/objects_room.yaml records the bin at its start (the drive
     clicks it as rviz's Publish Point would and calls ~record), drives round it and finds it from the other
     side; the mapper keeps the placed object (map_objects.yaml) and the run goes to results_dir
     (record.txt, objects_seen.csv, map.*, trajectory.csv). The mapper starts at robot3's spawn pose, so its
     map frame is the world frame. With rviz:=true it opens config/recognition.rviz. -->
<launch>
  <arg name="rviz" default="false"/>
  <arg name="results_dir" default="$(find fleet_mapping)/results/recognition"/>
  <arg name="world" default="$(find fleet_mapping)/config/worlds/objects_room.yaml"/>
  <include file="$(find fleet_mapping)/launch/sim.launch">
    <arg name="world" value="$(arg world)"/>
    <arg name="robots" value="[robot3]"/>
  </include>
  <include file="$(find fleet_mapping)/launch/robot.launch">
    <arg name="ns" value="robot3"/>
    <arg name="initial_pose" value="[2.4, 2.0, 0.322]"/>
    <arg name="planning" value="false"/>
    <arg name="recognition" value="true"/>
    <arg name="object_library" value="$(arg results_dir)/object_library"/>
  </include>
  <node pkg="fleet_mapping" type="scripted_drive_node" name="scripted_drive" ns="robot3" output="screen"
        required="$(eval not rviz)">
    <rosparam command="load" file="$(find fleet_mapping)/config/demo_recognition_route.yaml"/>
    <param name="results_dir" value="$(arg results_dir)"/>
    <param name="world" value="$(arg world)"/>
    <param name="save_map_service" value="/robot3/mapper/save_map"/>
  </node>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find fleet_mapping)/config/recognition.rviz"/>
</launch>

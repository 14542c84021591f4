<!-- Records a short sim run to a bag for the rostests: a 160x120 camera at 3 Hz (config/sim_bag.yaml),
     robot1 driving a few seconds, then everything stops. Run through scripts/record_bag. -->
<launch>
  <arg name="bag" default="$(find fleet_mapping)/test/data/sim_short.bag"/>
  <include file="$(find fleet_mapping)/launch/sim.launch">
    <arg name="config" value="$(find fleet_mapping)/config/sim_bag.yaml"/>
  </include>
  <include file="$(find fleet_mapping)/launch/robot.launch">
    <arg name="ns" value="robot1"/>
  </include>
  <node pkg="fleet_mapping" type="scripted_drive_node" name="scripted_drive" ns="robot1" required="true">
    <param name="start_delay" value="0.5"/>
    <rosparam param="route">[0.3, 0.3, 2.5, -0.2, 0.2, 1.5]</rosparam>
  </node>
  <node pkg="rosbag" type="record" name="record"
        args="--bz2 -O $(arg bag) /clock /tf /tf_static /robot1/camera/depth/points /robot1/odom /robot1/ground_truth/pose"/>
</launch>

<!-- Records a short sim run to a bag for the rostests: a 160x120 camera at 3 Hz (config/sim_bag.yaml),
     no /clock (rosbag play makes its own; two clocks would jump back and forth),
     robot1 driving a few seconds, then everything stops. Run through scripts/record_bag. -->
<launch>
  <arg name="bag" default="$(find fleet_mapping)/test/data/sim_short.bag"/>
  <arg name="route" default="[0.3, 0.3, 2.5, -0.2, 0.2, 1.5]"/>
  <include file="$(find fleet_mapping)/launch/sim.launch">
    <arg name="config" value="$(find fleet_mapping)/config/sim_bag.yaml"/>
  </include>
  <include file="$(find fleet_mapping)/launch/robot.launch">
    <arg name="ns" value="robot1"/>
    <arg name="mapping" value="false"/>
  </include>
  <node pkg="fleet_mapping" type="scripted_drive_node" name="scripted_drive" ns="robot1" required="true">
    <param name="start_delay" value="0.5"/>
    <rosparam param="route" subst_value="true">$(arg route)</rosparam>
  </node>
  <node pkg="rosbag" type="record" name="record"
        args="--bz2 -O $(arg bag) /tf /tf_static /robot1/camera/depth/points /robot1/odom /robot1/ground_truth/pose"/>
</launch>

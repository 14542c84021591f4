<!-- The simulator for a whole world: publishes /clock (use_sim_time), and per robot namespace the depth
     cloud, odometry, odom -> base_link TF and ground truth. Include robot.launch once per robot. -->
<launch>
  <arg name="world" default="$(find fleet_mapping)/config/worlds/office.yaml"/>
  <arg name="robots" default="[robot1]"/>
  <arg name="config" default="$(find fleet_mapping)/config/sim.yaml"/>
  <arg name="real_time_factor" default="1.0"/>
  <arg name="seed" default="1"/>
  <arg name="publish_world_tf" default="false"/>
  <arg name="world_tf_from_truth" default="false"/>  <!-- world -> odom follows the truth: a perfect localiser -->
  <arg name="wheel_odometry" default="true"/>  <!-- false: robots without encoders (robot.launch odometry:=depth) -->
  <arg name="motor_topic" default="robot/motor"/>  <!-- hardware/motor: the firmware in simavr drives the tracks -->
  <arg name="firmware_robots" default="[]"/>  <!-- these robots' tracks follow <robot>/hardware/motor only (firmware_sim.launch) -->
  <!-- cmd_vel drives the tracks too, unless the firmware does (then only its PWM moves them) -->
  <arg name="cmd_vel" default="$(eval arg('motor_topic') != 'hardware/motor')"/>
  <param name="/use_sim_time" value="true"/>
  <node pkg="fleet_mapping" type="sim_node" name="sim" output="screen" required="true">
    <rosparam command="load" file="$(arg config)"/>
    <param name="world" value="$(arg world)"/>
    <rosparam param="robots" subst_value="true">$(arg robots)</rosparam>
    <rosparam param="firmware_robots" subst_value="true">$(arg firmware_robots)</rosparam>
    <param name="real_time_factor" value="$(arg real_time_factor)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="publish_world_tf" value="$(arg publish_world_tf)"/>
    <param name="world_tf_from_truth" value="$(arg world_tf_from_truth)"/>
    <param name="motor_topic" value="$(arg motor_topic)"/>
    <param name="wheel_odometry" value="$(arg wheel_odometry)"/>
    <param name="cmd_vel" value="$(arg cmd_vel)"/>
  </node>
</launch>

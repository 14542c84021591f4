<!-- The robot's microcontroller in the loop: the real firmware ELF in simavr (firmware_sim_node) with its UART
     on a pty, and serial_bridge_node talking rosserial to it, in the robot's namespace. The firmware's PWM
     drives <ns>/hardware/motor/*/speed: start the simulator with motor_topic:=hardware/motor (sim.launch),
     then robot/motor/*/speed from ROS (the mission, a teleop) reaches the tracks only through the firmware.
     With cmd_vel_tracks (default) cmd_vel becomes those track speeds (cmd_vel_tracks_node): a teleop or the
     mission with mission_tracks:=false (robot.launch) drives through the firmware by cmd_vel. -->
<launch>
  <arg name="ns" default="robot1"/>
  <arg name="pty" default="/tmp/fleet_mapping_$(arg ns)_tty"/>
  <arg name="baud" default="115200"/>
  <arg name="corrupt_every" default="0"/>
  <arg name="speed_timeout_ms" default="200"/>
  <arg name="cmd_vel_tracks" default="true"/>  <!-- the firmware asks the bridge for it (rosserial parameter) -->
  <group ns="$(arg ns)">
    <node pkg="fleet_mapping" type="firmware_sim_node" name="firmware_sim" output="screen" required="true">
      <param name="pty" value="$(arg pty)"/>
      <param name="corrupt_every" value="$(arg corrupt_every)"/>
    </node>
    <node pkg="fleet_mapping" type="serial_bridge_node" name="serial_bridge" output="screen">
      <param name="port" value="$(arg pty)"/>
      <param name="baud" value="$(arg baud)"/>
      <param name="speed_timeout_ms" value="$(arg speed_timeout_ms)"/>
    </node>
    <node if="$(arg cmd_vel_tracks)" pkg="fleet_mapping" type="cmd_vel_tracks_node" name="cmd_vel_tracks">
      <rosparam command="load" file="$(find fleet_mapping)/config/cmd_vel_tracks.yaml"/>
    </node>
    <!-- the firmware's currents, mode, fail-safe status and last reset on /diagnostics -->
    <node pkg="fleet_mapping" type="firmware_monitor_node" name="firmware_monitor"/>
  </group>
</launch>

<!-- One robot's description and state publisher, in its own namespace with TF-prefixed links
     ("robot1/base_link"), so several robots share one TF tree. Later issues add the robot's nodes here. -->
<launch>
  <arg name="ns" default="robot1"/>
  <arg name="urdf" default="$(find fleet_mapping)/urdf/tracked_robot.urdf"/>
  <group ns="$(arg ns)">
    <param name="robot_description" command="$(find fleet_mapping)/scripts/prefix_urdf $(arg urdf) $(arg ns)"/>
    <node pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher">
      <param name="publish_frequency" value="20.0"/>
    </node>
  </group>
</launch>

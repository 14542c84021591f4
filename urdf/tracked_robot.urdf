<?xml version="1.0"?>
<!-- The thesis' tracked robot: chassis on two tracks, a laptop deck, and an RGB-D camera on a bracket
     at x 0.4 m, z 0.2 m from base_link. base_link sits on the ground midway between the tracks (REP 105).
     Nodes read footprint, height, track width and camera pose from here (fleet_mapping::robot). -->
<robot name="tracked_robot">
  <material name="dark"><color rgba="0.15 0.15 0.15 1"/></material>
  <material name="grey"><color rgba="0.55 0.55 0.6 1"/></material>
  <material name="blue"><color rgba="0.2 0.35 0.8 1"/></material>

  <link name="base_link">
    <visual>
      <origin xyz="0 0 0.10"/>
      <geometry><box size="0.60 0.30 0.12"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.10"/>
      <geometry><box size="0.60 0.30 0.12"/></geometry>
    </collision>
  </link>

  <link name="left_track_link">
    <visual><geometry><box size="0.62 0.10 0.15"/></geometry><material name="dark"/></visual>
    <collision><geometry><box size="0.62 0.10 0.15"/></geometry></collision>
  </link>
  <joint name="left_track_joint" type="fixed">
    <parent link="base_link"/>
    <child link="left_track_link"/>
    <origin xyz="0 0.20 0.075"/>
  </joint>

  <link name="right_track_link">
    <visual><geometry><box size="0.62 0.10 0.15"/></geometry><material name="dark"/></visual>
    <collision><geometry><box size="0.62 0.10 0.15"/></geometry></collision>
  </link>
  <joint name="right_track_joint" type="fixed">
    <parent link="base_link"/>
    <child link="right_track_link"/>
    <origin xyz="0 -0.20 0.075"/>
  </joint>

  <!-- deck carrying the laptop; its top is the robot's height (0.34 m) -->
  <link name="laptop_deck_link">
    <visual><geometry><box size="0.45 0.40 0.04"/></geometry><material name="blue"/></visual>
    <collision><geometry><box size="0.45 0.40 0.04"/></geometry></collision>
  </link>
  <joint name="laptop_deck_joint" type="fixed">
    <parent link="base_link"/>
    <child link="laptop_deck_link"/>
    <origin xyz="-0.05 0 0.32"/>
  </joint>

  <link name="camera_link">
    <visual><geometry><box size="0.05 0.28 0.05"/></geometry><material name="dark"/></visual>
    <collision><geometry><box size="0.05 0.28 0.05"/></geometry></collision>
  </link>
  <joint name="camera_joint" type="fixed">
    <parent link="base_link"/>
    <child link="camera_link"/>
    <origin xyz="0.40 0 0.20" rpy="0 0 0"/>
  </joint>

  <!-- REP 103 optical frame: z forward, x right, y down -->
  <link name="camera_depth_optical_frame"/>
  <joint name="camera_optical_joint" type="fixed">
    <parent link="camera_link"/>
    <child link="camera_depth_optical_frame"/>
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 -1.5707963267948966"/>
  </joint>
</robot>

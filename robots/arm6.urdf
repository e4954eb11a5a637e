<?xml version="1.0"?>
<!--
  arm6: a six-joint arm written for this project (not a model of a product).
  Inertias are those of uniform boxes of the dimensions given next to each link, about the box
  centre in the <inertial> frame: I = m (b^2 + c^2) / 12 etc. See robots/README.md.
-->
<robot name="arm6">
  <link name="world"/>

  <joint name="world_to_base" type="fixed">
    <parent link="world"/>
    <child link="base_link"/>
    <origin xyz="0 0 0.05" rpy="0 0 0"/>
  </joint>

  <!-- fixed pedestal: belongs to the world, ignored by the dynamics -->
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0.08" rpy="0 0 0"/>
      <mass value="8.0"/>
      <inertia ixx="0.05" ixy="0" ixz="0" iyy="0.05" iyz="0" izz="0.04"/>
    </inertial>
  </link>

  <joint name="joint1" type="revolute">
    <parent link="base_link"/>
    <child link="link1"/>
    <origin xyz="0 0 0.20" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0" upper="3.0" velocity="2.0" effort="150"/>
  </joint>

  <!-- shoulder housing: box 0.14 x 0.16 x 0.20 m, 4.0 kg, yawed by 0.4 rad -->
  <link name="link1">
    <inertial>
      <origin xyz="0 0.01 0.06" rpy="0 0 0.4"/>
      <mass value="4.0"/>
      <inertia ixx="0.0218667" ixy="0" ixz="0" iyy="0.0198667" iyz="0" izz="0.0150667"/>
    </inertial>
  </link>

  <joint name="joint2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0 0.10 0.12" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0" upper="2.0" velocity="2.0" effort="150"/>
    <dynamics damping="0.5" friction="1.0"/>
  </joint>

  <!-- upper arm: box 0.10 x 0.12 x 0.50 m, 6.5 kg, rolled by 0.1 rad -->
  <link name="link2">
    <inertial>
      <origin xyz="0 0 0.22" rpy="0.1 0 0"/>
      <mass value="6.5"/>
      <inertia ixx="0.143217" ixy="0" ixz="0" iyy="0.140833" iyz="0" izz="0.0132167"/>
    </inertial>
  </link>

  <joint name="joint3" type="revolute">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0 -0.08 0.45" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.6" upper="2.6" velocity="2.5" effort="80"/>
  </joint>

  <!-- forearm: box 0.42 x 0.08 x 0.09 m along its inertial x axis, 3.0 kg, pitched by pi/2
       so that its long side runs along z of the link frame -->
  <link name="link3">
    <inertial>
      <origin xyz="0 0 0.18" rpy="0 1.5707963267948966 0"/>
      <mass value="3.0"/>
      <inertia ixx="0.003625" ixy="0" ixz="0" iyy="0.046125" iyz="0" izz="0.0457"/>
    </inertial>
  </link>

  <!-- sensor branch on the forearm: camera, box 0.03 x 0.09 x 0.03 m, 0.15 kg -->
  <joint name="camera_mount" type="fixed">
    <parent link="link3"/>
    <child link="camera_link"/>
    <origin xyz="0.05 0 0.20" rpy="0 0 1.5707963267948966"/>
  </joint>

  <link name="camera_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.15"/>
      <inertia ixx="0.0001125" ixy="0" ixz="0" iyy="2.25e-05" iyz="0" izz="0.0001125"/>
    </inertial>
  </link>

  <!-- skewed wrist joint: axis (0, 0.6, 0.8) -->
  <joint name="joint4" type="revolute">
    <parent link="link3"/>
    <child link="link4"/>
    <origin xyz="0 0 0.42" rpy="0 0 0"/>
    <axis xyz="0 0.6 0.8"/>
    <limit lower="-3.0" upper="3.0" velocity="3.0" effort="30"/>
  </joint>

  <!-- wrist 1: box 0.07 x 0.07 x 0.12 m, 1.5 kg, rolled by 0.3 rad -->
  <link name="link4">
    <inertial>
      <origin xyz="0 0.02 0.05" rpy="0.3 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.0024125" ixy="0" ixz="0" iyy="0.0024125" iyz="0" izz="0.001225"/>
    </inertial>
  </link>

  <!-- no <axis>: the URDF default (1, 0, 0) -->
  <joint name="joint5" type="revolute">
    <parent link="link4"/>
    <child link="link5"/>
    <origin xyz="0 0 0.12" rpy="0 0 1.5707963267948966"/>
    <limit lower="-2.0" upper="2.0" velocity="3.0" effort="20"/>
  </joint>

  <!-- wrist 2: box 0.06 x 0.06 x 0.08 m, 0.9 kg -->
  <link name="link5">
    <inertial>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <mass value="0.9"/>
      <inertia ixx="0.00075" ixy="0" ixz="0" iyy="0.00075" iyz="0" izz="0.00054"/>
    </inertial>
  </link>

  <joint name="joint6" type="continuous">
    <parent link="link5"/>
    <child link="link6"/>
    <origin xyz="0 0 0.09" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit velocity="4.0" effort="10"/>
  </joint>

  <!-- wrist 3: box 0.08 x 0.07 x 0.03 m, 0.3 kg, yawed by 0.25 rad -->
  <link name="link6">
    <inertial>
      <origin xyz="0 0 0.01" rpy="0 0 0.25"/>
      <mass value="0.3"/>
      <inertia ixx="0.000145" ixy="0" ixz="0" iyy="0.0001825" iyz="0" izz="0.0002825"/>
    </inertial>
  </link>

  <!-- tool chain: massless flange, then tool0 (box 0.04 x 0.04 x 0.06 m, 0.2 kg) -->
  <joint name="flange_mount" type="fixed">
    <parent link="link6"/>
    <child link="flange"/>
    <origin xyz="0 0 0.02" rpy="0 0 0"/>
  </joint>

  <link name="flange"/>

  <joint name="tool_mount" type="fixed">
    <parent link="flange"/>
    <child link="tool0"/>
    <origin xyz="0 0 0.06" rpy="0 0 0"/>
  </joint>

  <link name="tool0">
    <inertial>
      <origin xyz="0 0 0.02" rpy="0 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="8.66667e-05" ixy="0" ixz="0" iyy="8.66667e-05" iyz="0" izz="5.33333e-05"/>
    </inertial>
  </link>

  <!-- sensor branch on the last link: massless force-torque sensor frame, flipped -->
  <joint name="ft_sensor_mount" type="fixed">
    <parent link="link6"/>
    <child link="ft_sensor_frame"/>
    <origin xyz="0 0 0.01" rpy="3.141592653589793 0 0"/>
  </joint>

  <link name="ft_sensor_frame"/>
</robot>

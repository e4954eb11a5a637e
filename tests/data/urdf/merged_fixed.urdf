<?xml version="1.0"?>
<!-- Two point masses: 2 kg at (0.1, 0, 0) in link1, and 1 kg at (0.2, 0, 0) in a link fixed to
     link1 at (0.5, 0, 0) yawed by pi/2, i.e. at (0.5, 0.2, 0) in link1. Merged:
     m = 3, m c = (0.7, 0.2, 0), I_o = [[0.04, -0.1, 0], [-0.1, 0.27, 0], [0, 0, 0.31]].
     The single fixed leaf after the last moving joint (tip_mass) is the tool frame. -->
<robot name="merged_fixed">
  <link name="base"/>
  <joint name="j1" type="revolute">
    <parent link="base"/>
    <child link="link1"/>
    <origin xyz="0 0 0.3" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" velocity="1" effort="10"/>
  </joint>
  <link name="link1">
    <inertial>
      <origin xyz="0.1 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
  <joint name="mount" type="fixed">
    <parent link="link1"/>
    <child link="tip_mass"/>
    <origin xyz="0.5 0 0" rpy="0 0 1.5707963267948966"/>
  </joint>
  <link name="tip_mass">
    <inertial>
      <origin xyz="0.2 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
</robot>

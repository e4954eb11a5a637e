<?xml version="1.0"?>
<!-- One revolute joint; the link inertia (1, 2, 3) is given in a frame yawed by pi/2, so in
     the link frame ixx and iyy swap: I = diag(2, 1, 3). -->
<robot name="rotated_inertial">
  <link name="base"/>
  <joint name="j1" type="revolute">
    <parent link="base"/>
    <child link="body"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" velocity="1" effort="1"/>
  </joint>
  <link name="body">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 1.5707963267948966"/>
      <mass value="1.0"/>
      <inertia ixx="1" ixy="0" ixz="0" iyy="2" iyz="0" izz="3"/>
    </inertial>
  </link>
</robot>

<?xml version="1.0"?>
<!-- A revolute joint about (0, 3, 4) (normalised: (0, 0.6, 0.8)) with a general origin, then a
     prismatic joint along (1, 1, 0). The robot name is not a C identifier on purpose. -->
<robot name="off-axis test">
  <link name="base"/>
  <joint name="j1" type="revolute">
    <parent link="base"/>
    <child link="l1"/>
    <origin xyz="0.1 -0.2 0.3" rpy="0.2 -0.3 0.4"/>
    <axis xyz="0 3 4"/>
    <limit lower="-2" upper="2" velocity="1" effort="5"/>
  </joint>
  <link name="l1">
    <inertial>
      <origin xyz="0 0.05 0.1" rpy="0.1 0.2 0.3"/>
      <mass value="1.2"/>
      <inertia ixx="0.01" ixy="0.001" ixz="0" iyy="0.012" iyz="0" izz="0.008"/>
    </inertial>
  </link>
  <joint name="j2" type="prismatic">
    <parent link="l1"/>
    <child link="l2"/>
    <origin xyz="0 0 0.2"/>
    <axis xyz="1 1 0"/>
    <limit lower="0" upper="0.4" velocity="0.5" effort="100"/>
  </joint>
  <link name="l2">
    <unknown_extension_tag/>
    <inertial>
      <mass value="0.5"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/>
    </inertial>
  </link>
</robot>

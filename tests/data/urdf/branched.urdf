<?xml version="1.0"?>
<!-- Two moving branches off link1: a bare load cannot choose; branched_tip.yaml names arm_a. -->
<robot name="branched">
  <link name="base"/>
  <joint name="j1" type="revolute">
    <parent link="base"/>
    <child link="link1"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="link1">
    <inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <joint name="ja" type="revolute">
    <parent link="link1"/>
    <child link="arm_a"/>
    <origin xyz="0 0 0.2"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="arm_a">
    <inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <joint name="jb" type="prismatic">
    <parent link="link1"/>
    <child link="arm_b"/>
    <origin xyz="0.3 0 0"/>
    <axis xyz="1 0 0"/>
  </joint>
  <link name="arm_b">
    <inertial>
      <origin xyz="0.1 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
</robot>

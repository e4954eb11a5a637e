<?xml version="1.0"?>
<robot name="bad">
  <link name="base"/>
  <joint name="j1" type="revolute">
    <parent link="base"/>
    <child link="link1"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="link1"><inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <joint name="left" type="revolute">
    <parent link="link1"/>
    <child link="left_finger"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="left_finger"><inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <joint name="right_mount" type="fixed">
    <parent link="link1"/>
    <child link="right_base"/>
  </joint>
  <link name="right_base"/>
  <joint name="right" type="revolute">
    <parent link="right_base"/>
    <child link="right_finger"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="right_finger"><inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
</robot>

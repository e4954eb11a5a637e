<?xml version="1.0"?>
<!-- A 2-DOF planar pendulum written for this project in the style of a ROS export: the robot
     name begins with a digit, joint and link names hold dashes and double underscores, the
     joints are continuous with <dynamics> and effort/velocity limits, the zero-mass Tip frame
     states a COM of its own, and a <ros2_control> block names the hardware. Uniform rods of
     1.0 kg / 0.5 m and 0.6 kg / 0.4 m, made up. -->
<robot name="2dof_planar">
  <link name="world"/>
  <joint name="fixed-base" type="fixed">
    <parent link="world"/>
    <child link="base__link"/>
    <origin xyz="0 0 1.2" rpy="1.57079632679 0 0"/>
  </joint>
  <link name="base__link"/>
  <joint name="joint-1" type="continuous">
    <parent link="base__link"/>
    <child link="link-1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit effort="30" velocity="6.0"/>
    <dynamics damping="0.05" friction="0.2"/>
  </joint>
  <link name="link-1">
    <inertial>
      <origin xyz="0.25 0 0" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.020883" iyz="0" izz="0.020883"/>
    </inertial>
  </link>
  <joint name="joint__2" type="continuous">
    <parent link="link-1"/>
    <child link="link__2"/>
    <origin xyz="0.5 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit effort="12" velocity="8.0"/>
    <dynamics damping="0.02"/>
  </joint>
  <link name="link__2">
    <inertial>
      <origin xyz="0.2 0 0" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.00005" ixy="0" ixz="0" iyy="0.008025" iyz="0" izz="0.008025"/>
    </inertial>
  </link>
  <joint name="tip-joint" type="fixed">
    <parent link="link__2"/>
    <child link="Tip"/>
    <origin xyz="0.4 0 0" rpy="0 0 0"/>
  </joint>
  <link name="Tip">
    <inertial>
      <origin xyz="0.01 0.02 0" rpy="0 0 0"/>
      <mass value="0"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
  <ros2_control name="pendulum" type="system">
    <hardware>
      <plugin>mock_components/GenericSystem</plugin>
    </hardware>
    <joint name="joint-1">
      <command_interface name="effort"/>
      <state_interface name="position"/>
    </joint>
  </ros2_control>
</robot>

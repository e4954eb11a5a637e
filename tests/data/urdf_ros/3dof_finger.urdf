<?xml version="1.0"?>
<!-- A 3-DOF finger written for this project (not a model of a product): a zero-mass frame with
     an offset mid-chain (stating a COM), a zero-mass sensor frame on a branch, rotated joint
     origins written with 11 digits, revolute limits and <transmission> blocks. Numbers are
     round values of a 20 cm finger, made up. -->
<robot name="3dof-finger">
  <link name="palm">
    <inertial>
      <mass value="0.3"/>
      <inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-4" iyz="0" izz="1e-4"/>
    </inertial>
  </link>
  <joint name="abduction" type="revolute">
    <parent link="palm"/>
    <child link="proximal"/>
    <origin xyz="0 0.02 0.05" rpy="-1.57079632679 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.5" upper="0.5" effort="2.0" velocity="4.0"/>
  </joint>
  <link name="proximal">
    <inertial>
      <origin xyz="0.03 0.001 0" rpy="0 0 0.1"/>
      <mass value="0.05"/>
      <inertia ixx="2e-6" ixy="1e-7" ixz="0" iyy="1.6e-5" iyz="0" izz="1.6e-5"/>
    </inertial>
  </link>
  <joint name="proximal_to_mount" type="fixed">
    <parent link="proximal"/>
    <child link="proximal_mount"/>
    <origin xyz="0.06 0 0" rpy="0 0 0"/>
  </joint>
  <link name="proximal_mount">
    <inertial>
      <origin xyz="0.005 0 0"/>
      <mass value="0.0"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
  <joint name="flexion" type="revolute">
    <parent link="proximal_mount"/>
    <child link="middle"/>
    <origin xyz="0 0 0" rpy="1.57079632679 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="1.6" effort="1.5" velocity="4.0"/>
  </joint>
  <link name="middle">
    <inertial>
      <origin xyz="0.025 0 0"/>
      <mass value="0.03"/>
      <inertia ixx="1e-6" ixy="0" ixz="0" iyy="7e-6" iyz="0" izz="7e-6"/>
    </inertial>
  </link>
  <joint name="sensor_joint" type="fixed">
    <parent link="middle"/>
    <child link="tactile_sensor"/>
    <origin xyz="0.02 0.008 0" rpy="0 0 1.57079632679"/>
  </joint>
  <link name="tactile_sensor">
    <inertial>
      <origin xyz="0 0 0.003"/>
      <mass value="0"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
  <joint name="distal_joint" type="revolute">
    <parent link="middle"/>
    <child link="distal"/>
    <origin xyz="0.05 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="1.6" effort="1.0" velocity="4.0"/>
  </joint>
  <link name="distal">
    <inertial>
      <origin xyz="0.015 0 0"/>
      <mass value="0.015"/>
      <inertia ixx="5e-7" ixy="0" ixz="0" iyy="1.5e-6" iyz="0" izz="1.5e-6"/>
    </inertial>
  </link>
  <joint name="fingertip_joint" type="fixed">
    <parent link="distal"/>
    <child link="fingertip"/>
    <origin xyz="0.03 0 0"/>
  </joint>
  <link name="fingertip"/>
  <transmission name="flexion_trans">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="flexion"><hardwareInterface>EffortJointInterface</hardwareInterface></joint>
    <actuator name="flexion_motor"><mechanicalReduction>50</mechanicalReduction></actuator>
  </transmission>
</robot>

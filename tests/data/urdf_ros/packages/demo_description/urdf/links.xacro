<?xml version="1.0"?>
<!-- Macros of the demo_description package (written for this project): a uniform rod link
     and a revolute joint with limits and dynamics. -->
<robot xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="PI" value="3.14159265359"/>
  <xacro:macro name="rod_link" params="name mass length radius">
    <link name="${name}">
      <inertial>
        <origin xyz="${length/2} 0 0" rpy="0 0 0"/>
        <mass value="${mass}"/>
        <inertia ixx="${mass*radius*radius/2}" ixy="0" ixz="0"
                 iyy="${mass*(3*radius*radius + length*length)/12}" iyz="0"
                 izz="${mass*(3*radius*radius + length*length)/12}"/>
      </inertial>
      <visual>
        <geometry><mesh filename="package://demo_description/meshes/${name}.stl"/></geometry>
      </visual>
    </link>
  </xacro:macro>
  <xacro:macro name="rev_joint" params="name parent child x rpy:='0 0 0' effort:=50">
    <joint name="${name}" type="revolute">
      <parent link="${parent}"/>
      <child link="${child}"/>
      <origin xyz="${x} 0 0" rpy="${rpy}"/>
      <axis xyz="0 0 1"/>
      <limit lower="${-PI}" upper="${PI}" effort="${effort}" velocity="3.0"/>
      <dynamics damping="0.1" friction="0.3"/>
    </joint>
  </xacro:macro>
</robot>

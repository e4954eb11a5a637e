<?xml version="1.0"?>
<!-- A 3-link arm written for this project as a xacro file: properties, macros from the
     demo_description package included through $(find ...), an argument, and mesh references
     (ignored). Round numbers, made up. -->
<robot name="demo-arm" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:arg name="prefix" default=""/>
  <xacro:include filename="$(find demo_description)/urdf/links.xacro"/>
  <xacro:property name="l1" value="0.4"/>
  <xacro:property name="l2" value="0.3"/>
  <link name="$(arg prefix)base_link"/>
  <xacro:rev_joint name="$(arg prefix)joint1" parent="$(arg prefix)base_link"
                   child="$(arg prefix)link1" x="0" rpy="${PI/2} 0 0" effort="60"/>
  <xacro:rod_link name="$(arg prefix)link1" mass="1.2" length="${l1}" radius="0.03"/>
  <xacro:rev_joint name="$(arg prefix)joint2" parent="$(arg prefix)link1"
                   child="$(arg prefix)link2" x="${l1}"/>
  <xacro:rod_link name="$(arg prefix)link2" mass="0.8" length="${l2}" radius="0.025"/>
  <xacro:rev_joint name="$(arg prefix)joint3" parent="$(arg prefix)link2"
                   child="$(arg prefix)link3" x="${l2}" effort="20"/>
  <xacro:rod_link name="$(arg prefix)link3" mass="0.3" length="0.15" radius="0.02"/>
  <joint name="$(arg prefix)tool_joint" type="fixed">
    <parent link="$(arg prefix)link3"/>
    <child link="$(arg prefix)tool0"/>
    <origin xyz="0.15 0 0" rpy="0 0 0"/>
  </joint>
  <link name="$(arg prefix)tool0">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
</robot>

<?xml version="1.0"?>
<robot name="warnings" xmlns:drake="http://drake.mit.edu" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <link name="base"/>
  <link name="a">
    <inertial><origin xyz="0.1 0 0"/><mass value="1"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.01"/></inertial>
  </link>
  <link name="b">
    <inertial><mass value="0.5"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial>
  </link>
  <link name="c"/>
  <joint name="ja" type="revolute">
    <parent link="base"/><child link="a"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="0" velocity="2"/>
    <dynamics damping="0.1" friction="0.2"/>
    <drake:gear_ratio value="160"/>
  </joint>
  <joint name="jb" type="continuous">
    <parent link="a"/><child link="b"/><axis xyz="0 1 0"/>
    <mimic joint="ja" multiplier="2"/>
  </joint>
  <joint name="jc" type="fixed"><parent link="b"/><child link="c"/></joint>
  <transmission name="ta">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="ja"/>
    <actuator name="ma">
      <mechanicalReduction>1</mechanicalReduction>
      <drake:gear_ratio value="160"/>
      <drake:rotor_inertia value="1e-4"/>
    </actuator>
  </transmission>
  <transmission name="tb">
    <type>transmission_interface/DifferentialTransmission</type>
    <joint name="ja"/><joint name="jb"/>
    <actuator name="m1"/><actuator name="m2"/>
  </transmission>
  <transmission name="tc"><joint name="jc"/><actuator name="mc"><mechanicalreduction>3</mechanicalreduction></actuator></transmission>
  <xacro:property name="p" value="1"/>
  <drake:gear_raito value="2"/>
</robot>

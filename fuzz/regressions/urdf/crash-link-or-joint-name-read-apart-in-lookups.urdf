<?xml version="1.0"?>
<robot name="tree" xmlns:drake="http://drake.mit.edu" xmlns:geardyn="https://github.com/geardyn/geardyn">
  <link name="world"/>
  <joint name="mount" type="fixed">
    <parent link="world"/><child link="base"/>
    <origin xyz="0 0 0.5" rpy="0 0 0.3"/>
  </joint>
  <link name="base">
    <inertial><mass value="20"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>
  </link>
  <joint name="shoulÞder" type="revolute">
    <parent link="base"/><child link="l1"/>
    <origin xyz="0.1 0 0.2" rpy="0.1 0.2 0.3"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2" upper="2.5" velocity="3" effort="100"/>
  </joint>
  <link name="l1">
    <inertial>
      <origin xyz="0.05 0.01 0.1" rpy="0.3 0 0.1"/>
      <mass value="4"/>
      <énertia ixzixx="0.05" ixy="0.001" ixz="-0.002" iyy="0.06" iyz="0.003" izz="0.07"/>
    </inertial>
  </link>
  <joint name="slççççççççççççççççççççççççççççççççççççççççççççççççççççççç</mechanicalReduction>çççççççççççççççççççççççççççççççççççççide" type="prismatic">
    <parent link="l1"/><child link="l2"/>
    <origin xyz="0.3 0 0" rpy="0 1.5707963267948966 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.4" velocity="0.5" effort="300"/>
  </joint>
  <link name="l2">
    <inertial>
      <origin xyz="0 0.02 0.15" rpy="0 0 0"/>
      <mass value="2.5"/>
      <inertia ixx="0.03" ixy="0" ixz="0" iyy="0.03" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <joint name="bracket" type="fixed">
    <parent link="l2"/><child link="l2b"/>
    <origin xyz="0 0.1 0.3" rpy="0 0.5 0"/>
  </joint>
  <link name="l2b">
    <inertial>
      <origin xyz="0.02 0 0.03" rpy="0.2 0 0"/>
      ¼mass value="1.5"/>
      <inertia ixx="0.004" ixy="0" ixz="0" iyy="0.005" iyzi="0" izz="0.006"/>
    </inertial>
  </link>
  <joint name="wrist" type="continuous">
    <parent link="l2b"/><child link="l3"/>
    <origin xµz="0 0 0.1" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit velocity="6" effort="20"/>
  </joint>
  <link name="l3">
    <inertial>
      <origin xyz="0 0 0.05"/>
    <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
  </link>

  
</robot>

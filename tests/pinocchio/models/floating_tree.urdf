<?xml version="1.0"?>
<!--
  A test-only floating tree for the Pinocchio cross-check (tests/pinocchio): its own
  `floating` joint from a bodiless `world`, which geardyn loads as the free-flyer (keeping
  the joint's name) and Pinocchio's buildModel as a JointModelFreeFlyer, with no root
  joint added by either. Besides, what the legged robots of example-robot-data do not have
  together:
  - children of the trunk in a document order (z_, m_, a_) that is not alphabetical
    (geardyn numbers them in document order, Pinocchio by name);
  - a continuous joint (nq = 2 in Pinocchio), an unaligned revolute and an unaligned
    prismatic axis, inertials with rotated origins;
  - fixed joints whose child links carry mass, one into the trunk (lumped into link 1,
    the free-flyer's body);
  - rotors on the trunk: with mass on the parent (default centre and axis), with mass on
    the trunk for a grandchild joint (a belt-driven knee), with mass on a link merged into
    the trunk, massless (already in the trunk's inertial) on a prismatic joint; a massless
    one on the continuous joint; negative gear ratios.
-->
<robot name="floating_tree" xmlns:geardyn="https://github.com/geardyn/geardyn"
       xmlns:drake="http://drake.mit.edu">
  <link name="world"/>
  <joint name="base_free" type="floating">
    <parent link="world"/>
    <child link="trunk"/>
  </joint>
  <link name="trunk">
    <inertial>
      <origin xyz="0.03 -0.01 0.02" rpy="0.1 -0.2 0.3"/>
      <mass value="9.0"/>
      <inertia ixx="0.09" ixy="0.004" ixz="-0.002" iyy="0.2" iyz="0.001" izz="0.22"/>
    </inertial>
  </link>
  <joint name="battery_mount" type="fixed">
    <parent link="trunk"/>
    <child link="battery"/>
    <origin xyz="-0.1 0 0.08" rpy="0 0.3 0.6"/>
  </joint>
  <link name="battery">
    <inertial>
      <origin xyz="0.01 0.02 0" rpy="0 0 0.4"/>
      <mass value="1.5"/>
      <inertia ixx="0.003" ixy="0" ixz="0" iyy="0.006" iyz="0" izz="0.007"/>
    </inertial>
  </link>

  <!-- Children of the trunk, in this document order: z_hip, m_slide, a_wheel. -->
  <joint name="z_hip" type="revolute">
    <parent link="trunk"/>
    <child link="thigh"/>
    <origin xyz="0.2 -0.1 -0.05" rpy="0.1 0 -0.2"/>
    <axis xyz="0 0.8 0.6"/>
    <limit lower="-2" upper="2" velocity="5" effort="40"/>
  </joint>
  <link name="thigh">
    <inertial>
      <origin xyz="0 0 -0.1" rpy="0 0.2 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.01" ixy="0.001" ixz="0" iyy="0.01" iyz="-0.0005" izz="0.003"/>
    </inertial>
  </link>
  <joint name="knee" type="revolute">
    <parent link="thigh"/>
    <child link="shank"/>
    <origin xyz="0 0 -0.22" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.1" upper="2.6" velocity="8" effort="40"/>
  </joint>
  <link name="shank">
    <inertial>
      <origin xyz="0 0 -0.1" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.004" ixy="0" ixz="0" iyy="0.004" iyz="0" izz="0.0004"/>
    </inertial>
  </link>
  <joint name="foot_mount" type="fixed">
    <parent link="shank"/>
    <child link="foot"/>
    <origin xyz="0 0.01 -0.21" rpy="0.5 0 0"/>
  </joint>
  <link name="foot">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="0.00005" ixy="0" ixz="0" iyy="0.00005" iyz="0" izz="0.00005"/>
    </inertial>
  </link>
  <joint name="ankle" type="revolute">
    <parent link="shank"/>
    <child link="toe"/>
    <origin xyz="0 0 -0.2" rpy="0 0 0.3"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1" upper="1" velocity="8" effort="10"/>
  </joint>
  <link name="toe">
    <inertial>
      <origin xyz="0.03 0 -0.01" rpy="0 0 0"/>
      <mass value="0.15"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0002" iyz="0" izz="0.0002"/>
    </inertial>
  </link>

  <joint name="m_slide" type="prismatic">
    <parent link="trunk"/>
    <child link="sensor_mast"/>
    <origin xyz="0.05 0.05 0.12" rpy="0 0.4 0"/>
    <axis xyz="1 0 1"/>
    <limit lower="-0.1" upper="0.15" velocity="0.5" effort="200"/>
  </joint>
  <link name="sensor_mast">
    <inertial>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.002" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.0005"/>
    </inertial>
  </link>

  <joint name="a_wheel" type="continuous">
    <parent link="trunk"/>
    <child link="wheel"/>
    <origin xyz="-0.2 0.15 -0.1" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="wheel">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.0008" ixy="0" ixz="0" iyy="0.0008" iyz="0" izz="0.0015"/>
    </inertial>
  </link>

  <!-- Rotor with mass on the trunk, the joint's parent: default centre and axis. -->
  <transmission name="hip_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="z_hip"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    <actuator name="hip_motor">
      <mechanicalReduction>-9</mechanicalReduction>
      <geardyn:rotor axial_inertia="1.2e-4" transverse_inertia="7e-5" mass="0.3"/>
    </actuator>
  </transmission>
  <!-- Rotor with mass on the trunk, two links above its joint (a belt-driven knee). -->
  <transmission name="knee_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="knee"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    <actuator name="knee_motor">
      <mechanicalReduction>12</mechanicalReduction>
      <geardyn:rotor axial_inertia="1e-4" transverse_inertia="6e-5" mass="0.25"
                     link="trunk" xyz="0.15 -0.05 0" axis="0 1 0.2"/>
    </actuator>
  </transmission>
  <!-- Rotor with mass on the battery, which the fixed joint merges into the trunk. -->
  <transmission name="ankle_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="ankle"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    <actuator name="ankle_motor">
      <mechanicalReduction>-20</mechanicalReduction>
      <geardyn:rotor axial_inertia="4e-5" transverse_inertia="3e-5" mass="0.1"
                     link="battery" xyz="0.02 -0.03 0.01" axis="1 0.5 0"/>
    </actuator>
  </transmission>
  <!-- Massless rotor (in the trunk's inertial already), Drake tags, on the prismatic joint. -->
  <transmission name="slide_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="m_slide"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    <actuator name="slide_motor">
      <drake:gear_ratio value="300"/>
      <drake:rotor_inertia value="3e-5"/>
    </actuator>
  </transmission>
  <!-- Massless rotor on the continuous joint. -->
  <transmission name="wheel_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="a_wheel"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    <actuator name="wheel_motor">
      <mechanicalReduction>-25</mechanicalReduction>
      <geardyn:rotor axial_inertia="8e-5"/>
    </actuator>
  </transmission>
</robot>

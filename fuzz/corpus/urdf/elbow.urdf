<?xml version="1.0"?>
<!--
  The three-joint elbow manipulator of Section 7 of
    L. Sciavicco, B. Siciliano, L. Villani, "On dynamic modelling of gear-driven rigid
    robot manipulators",
  with the numbers of examples/elbow/main.cpp: link masses of the PUMA 560's first three
  links (forearm inertia rounded to a physically consistent tensor), PUMA 560 motor data
  (rotor inertia 200e-6 kg m^2; gear ratios -62.61, 107.82, -53.71), rotor masses 1.0 kg,
  transverse rotor inertia 150e-6 kg m^2. It is the same robot as main.cpp's elbow():
  torques agree to 1e-12 in all three rotor models (docs/models.md).

  Source DH table (standard DH, A = Rz(theta) Tz(d) Tx(a) Rx(alpha), q added to theta):
    link 1: a = 0,      alpha = pi/2, d = 0
    link 2: a = 0.4318, alpha = 0,    d = 0
    link 3: a = 0.4318, alpha = 0,    d = 0
  Converted to URDF frames: the frame of link i sits on joint i's axis (it is DH frame
  i-1 turned by q_i); DH frame i is Tx(a_i) Rx(alpha_i) in it. Every inertial and rotor
  below is the DH-frame value of main.cpp re-expressed in the URDF link frame; the
  original DH-frame value is given in each comment.
  Rotor axes as in the paper: z_m1 = z_0, z_m2 = y_1, z_m3 = x_2. Gravity: -z of base.
  Joint limits, velocities and efforts are not in the paper or main.cpp: assumed values,
  see docs/models.md.
-->
<robot name="elbow"
       xmlns:geardyn="https://github.com/geardyn/geardyn">

  <!-- Fixed base = DH frame 0 (z_0 up). No inertial: it never moves. -->
  <link name="base"/>

  <!-- Joint 1: DH frame 0 -> link 1 frame, Rz(q1): identity placement, axis z_0. -->
  <joint name="shoulder_yaw" type="revolute">
    <parent link="base"/>
    <child link="column"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.792526803190927" upper="2.792526803190927" velocity="3.0" effort="100.0"/>
  </joint>

  <!-- Link 1 (column). DH frame 1 = Rx(pi/2) in this frame.
       DH frame 1: mass 15.0, COM (0, -0.1, 0), inertia diag(0.35, 0.35, 0.30).
       Here: COM Rx(pi/2) (0, -0.1, 0) = (0, 0, -0.1); inertia diag(0.35, 0.30, 0.35). -->
  <link name="column">
    <inertial>
      <origin xyz="0 0 -0.1" rpy="0 0 0"/>
      <mass value="15.0"/>
      <inertia ixx="0.35" ixy="0" ixz="0" iyy="0.30" iyz="0" izz="0.35"/>
    </inertial>
  </link>

  <!-- Joint 2: origin = DH frame 1 = Rx(pi/2) (theta_2 = d_2 = 0); axis z_1. -->
  <joint name="shoulder_pitch" type="revolute">
    <parent link="column"/>
    <child link="upper_arm"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.7853981633974483" upper="3.9269908169872414" velocity="3.0" effort="250.0"/>
  </joint>

  <!-- Link 2 (upper arm). DH frame 2 = Tx(0.4318) in this frame.
       DH frame 2: mass 17.4, COM (-0.22, 0, 0), inertia diag(0.13, 0.52, 0.54).
       Here: COM (0.4318 - 0.22, 0, 0) = (0.2118, 0, 0); same inertia. -->
  <link name="upper_arm">
    <inertial>
      <origin xyz="0.2118 0 0" rpy="0 0 0"/>
      <mass value="17.4"/>
      <inertia ixx="0.13" ixy="0" ixz="0" iyy="0.52" iyz="0" izz="0.54"/>
    </inertial>
  </link>

  <!-- Joint 3: origin = DH frame 2 = Tx(a_2); axis z_2. -->
  <joint name="elbow" type="revolute">
    <parent link="upper_arm"/>
    <child link="forearm"/>
    <origin xyz="0.4318 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6179938779914944" upper="2.6179938779914944" velocity="3.0" effort="100.0"/>
  </joint>

  <!-- Link 3 (forearm). DH frame 3 = Tx(0.4318) in this frame.
       DH frame 3: mass 4.8, COM (-0.24, 0, 0), inertia diag(0.0125, 0.086, 0.086).
       Here: COM (0.4318 - 0.24, 0, 0) = (0.1918, 0, 0); same inertia. -->
  <link name="forearm">
    <inertial>
      <origin xyz="0.1918 0 0" rpy="0 0 0"/>
      <mass value="4.8"/>
      <inertia ixx="0.0125" ixy="0" ixz="0" iyy="0.086" iyz="0" izz="0.086"/>
    </inertial>
  </link>

  <!-- Tool frame = DH frame 3 = Tx(a_3) in the forearm frame. Massless. -->
  <joint name="tool_joint" type="fixed">
    <parent link="forearm"/>
    <child link="tool"/>
    <origin xyz="0.4318 0 0" rpy="0 0 0"/>
  </joint>
  <link name="tool"/>

  <!-- Motor 1 on the base, centre (0, 0, -0.3) below the shoulder, spin axis z_0. -->
  <transmission name="shoulder_yaw_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="shoulder_yaw"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    <actuator name="motor1">
      <mechanicalReduction>-62.61</mechanicalReduction>
      <geardyn:rotor axial_inertia="200e-6" transverse_inertia="150e-6" mass="1.0"
                     link="base" xyz="0 0 -0.3" axis="0 0 1"/>
    </actuator>
  </transmission>

  <!-- Motor 2 on the column. DH frame 1: centre (0, 0.15, 0.1), axis y_1.
       Column frame (Rx(pi/2)): centre (0, -0.1, 0.15), axis (0, 0, 1) (y_1 = z_0, upright;
       not parallel to joint 2's axis). -->
  <transmission name="shoulder_pitch_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="shoulder_pitch"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    <actuator name="motor2">
      <mechanicalReduction>107.82</mechanicalReduction>
      <geardyn:rotor axial_inertia="200e-6" transverse_inertia="150e-6" mass="1.0"
                     link="column" xyz="0 -0.1 0.15" axis="0 0 1"/>
    </actuator>
  </transmission>

  <!-- Motor 3 on the upper arm. DH frame 2: centre (-0.1, 0, 0), axis x_2.
       Upper-arm frame (Tx(0.4318)): centre (0.3318, 0, 0), axis (1, 0, 0) (along the arm). -->
  <transmission name="elbow_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="elbow"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    <actuator name="motor3">
      <mechanicalReduction>-53.71</mechanicalReduction>
      <geardyn:rotor axial_inertia="200e-6" transverse_inertia="150e-6" mass="1.0"
                     link="upper_arm" xyz="0.3318 0 0" axis="1 0 0"/>
    </actuator>
  </transmission>
</robot>

<?xml version="1.0"?>
<!--
  Unimation PUMA 560: link and motor parameters of
    B. Armstrong, O. Khatib, J. Burdick, "The explicit dynamic model and inertial
    parameters of the PUMA 560 arm", IEEE ICRA 1986, pp. 510-518,
  as tabulated in standard DH form in P. Corke's Robotics Toolbox for MATLAB,
  models/mdl_puma560.m ("params of 8/95"; see also P. Corke, B. Armstrong-Helouvry,
  "A search for consensus among model parameters reported for the PUMA 560 robot",
  IEEE ICRA 1994, pp. 1608-1613). Joint ranges: the toolbox's qlim (Wang & Chen, IEEE
  Trans. RA 7(4), 1991). Velocity and effort limits: not in the source, assumed
  (docs/models.md).

  Source DH table (standard DH, A = Rz(theta) Tz(d) Tx(a) Rx(alpha), q added to theta,
  no offsets):
    i      1       2       3        4       5       6
    a      0       0.4318  0.0203   0       0       0
    d      0       0       0.15005  0.4318  0       0
    alpha  pi/2    0       -pi/2    pi/2    -pi/2   0
  The base frame is DH frame 0: on joint 1's axis at the height of the shoulder (joint 2's
  axis); the pedestal below it is not modelled. z_0 is up; gravity -z of base_link.
  Converted to URDF frames: the frame of link i sits on joint i's axis (DH frame i-1 turned
  by q_i); DH frame i is Tx(a_i) Rx(alpha_i) in it. Every inertial below is the tabulated
  DH-frame value re-expressed in the URDF link frame (the tabulated value is in each comment).

  DEVIATIONS from the tabulated data (both physically impossible as tabulated; the builder
  and loader reject them):
    link 1: tabulated I = diag(0, 0.35, 0) in DH frame 1 is not positive definite. Only the
            moment about joint 1's axis (y_1 = z_0) enters the dynamics; it is kept (0.35)
            and the two others are set to 0.18 (0.175 would be the flat-plate limit). The
            mass stays 0 as tabulated (unknown, and it enters no joint torque: its centre
            of mass is on joint 1's axis at the fixed origin).
    link 3: tabulated I = diag(0.066, 0.086, 0.0125) in DH frame 3 violates the triangle
            inequality (0.086 > 0.066 + 0.0125). The smallest moment, about the forearm
            axis z_3, is raised to 0.021; the moments about the pitch axis y_3 (parallel to
            joints 2 and 3) and about x_3 are kept.
  Motor placement (not in the source; an assumption, see docs/models.md): motor 1 on the
  base, spinning about joint 1's axis; motors 2 and 3 on link 1, spin axes parallel to
  joint 2's axis; motors 4, 5, 6 in the forearm (link 3), spin axes along the forearm
  (joint 4's axis), driving the wrist through gear trains. No rotor masses are tabulated:
  every rotor uses the massless form (its rigid body is taken to be in the mount link's
  inertial), so rotor centres do not affect the dynamics.
-->
<robot name="puma560"
       xmlns:drake="http://drake.mit.edu"
       xmlns:geardyn="https://github.com/geardyn/geardyn">

  <link name="base_link"/>

  <!-- Joint 1: identity placement (DH frame 0), axis z_0. -->
  <joint name="joint1" type="revolute">
    <parent link="base_link"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.792526803190927" upper="2.792526803190927" velocity="3.0" effort="100.0"/>
  </joint>

  <!-- Link 1. DH frame 1 = Rx(pi/2) here.
       Tabulated (DH frame 1): m = 0, r = (0, 0, 0), I = diag(0, 0.35, 0).
       Used (DH frame 1): I = diag(0.18, 0.35, 0.18)  [DEVIATION, see header];
       here: diag(0.18, 0.18, 0.35), izz about joint 1's axis. -->
  <link name="link1">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0"/>
      <inertia ixx="0.18" ixy="0" ixz="0" iyy="0.18" iyz="0" izz="0.35"/>
    </inertial>
  </link>

  <!-- Joint 2: origin = DH frame 1 = Rx(pi/2); axis z_1 (= -y of link1). -->
  <joint name="joint2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.7853981633974483" upper="3.9269908169872414" velocity="3.0" effort="200.0"/>
  </joint>

  <!-- Link 2 (upper arm). DH frame 2 = Tx(0.4318) here.
       Tabulated (DH frame 2): m = 17.4, r = (-0.3638, 0.006, 0.2275), I = diag(0.13, 0.524, 0.539).
       Here: r = (0.4318 - 0.3638, 0.006, 0.2275) = (0.068, 0.006, 0.2275); same I. -->
  <link name="link2">
    <inertial>
      <origin xyz="0.068 0.006 0.2275" rpy="0 0 0"/>
      <mass value="17.4"/>
      <inertia ixx="0.13" ixy="0" ixz="0" iyy="0.524" iyz="0" izz="0.539"/>
    </inertial>
  </link>

  <!-- Joint 3: origin = DH frame 2 then Tz(d_3) = (0.4318, 0, 0.15005); axis z_2. -->
  <joint name="joint3" type="revolute">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0.4318 0 0.15005" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.9269908169872414" upper="0.7853981633974483" velocity="3.0" effort="100.0"/>
  </joint>

  <!-- Link 3 (forearm). DH frame 3 = Tx(0.0203) Rx(-pi/2) here; the forearm axis z_3 is +y.
       Tabulated (DH frame 3): m = 4.8, r = (-0.0203, -0.0141, 0.070), I = diag(0.066, 0.086, 0.0125).
       Used (DH frame 3): I = diag(0.066, 0.086, 0.021)  [DEVIATION, see header].
       Here: r = Rx(-pi/2) r + (0.0203, 0, 0) = (0, 0.070, 0.0141); I = diag(0.066, 0.021, 0.086). -->
  <link name="link3">
    <inertial>
      <origin xyz="0 0.070 0.0141" rpy="0 0 0"/>
      <mass value="4.8"/>
      <inertia ixx="0.066" ixy="0" ixz="0" iyy="0.021" iyz="0" izz="0.086"/>
    </inertial>
  </link>

  <!-- Joint 4: origin = DH frame 3 then Tz(d_4): xyz (0.0203, 0.4318, 0), rpy (-pi/2, 0, 0); axis z_3. -->
  <joint name="joint4" type="revolute">
    <parent link="link3"/>
    <child link="link4"/>
    <origin xyz="0.0203 0.4318 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.9198621771937625" upper="2.9670597283903604" velocity="5.0" effort="20.0"/>
  </joint>

  <!-- Link 4. DH frame 4 = Rx(pi/2) here.
       Tabulated (DH frame 4): m = 0.82, r = (0, 0.019, 0), I = diag(1.8e-3, 1.3e-3, 1.8e-3).
       Here: r = (0, 0, 0.019); I = diag(1.8e-3, 1.8e-3, 1.3e-3). -->
  <link name="link4">
    <inertial>
      <origin xyz="0 0 0.019" rpy="0 0 0"/>
      <mass value="0.82"/>
      <inertia ixx="1.8e-3" ixy="0" ixz="0" iyy="1.8e-3" iyz="0" izz="1.3e-3"/>
    </inertial>
  </link>

  <!-- Joint 5: origin = DH frame 4 = Rx(pi/2); axis z_4. -->
  <joint name="joint5" type="revolute">
    <parent link="link4"/>
    <child link="link5"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.7453292519943295" upper="1.7453292519943295" velocity="5.0" effort="20.0"/>
  </joint>

  <!-- Link 5. DH frame 5 = Rx(-pi/2) here.
       Tabulated (DH frame 5): m = 0.34, r = (0, 0, 0), I = diag(0.3e-3, 0.4e-3, 0.3e-3).
       Here: I = diag(0.3e-3, 0.3e-3, 0.4e-3). -->
  <link name="link5">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.34"/>
      <inertia ixx="0.3e-3" ixy="0" ixz="0" iyy="0.3e-3" iyz="0" izz="0.4e-3"/>
    </inertial>
  </link>

  <!-- Joint 6: origin = DH frame 5 = Rx(-pi/2); axis z_5. -->
  <joint name="joint6" type="revolute">
    <parent link="link5"/>
    <child link="link6"/>
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-4.642575810304916" upper="4.642575810304916" velocity="5.0" effort="20.0"/>
  </joint>

  <!-- Link 6. DH frame 6 = this frame (a_6 = alpha_6 = 0).
       Tabulated (DH frame 6): m = 0.09, r = (0, 0, 0.032), I = diag(0.15e-3, 0.15e-3, 0.04e-3). -->
  <link name="link6">
    <inertial>
      <origin xyz="0 0 0.032" rpy="0 0 0"/>
      <mass value="0.09"/>
      <inertia ixx="0.15e-3" ixy="0" ixz="0" iyy="0.15e-3" iyz="0" izz="0.04e-3"/>
    </inertial>
  </link>

  <!-- Flange = DH frame 6 (d_6 = 0 in the source: at the wrist centre). Massless. -->
  <joint name="flange_joint" type="fixed">
    <parent link="link6"/>
    <child link="flange"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="flange"/>

  <!-- Motor 1: Drake form. Rotor on the base at joint 1's origin, spinning about joint 1's axis. -->
  <transmission name="joint1_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="joint1"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    <actuator name="motor1">
      <drake:gear_ratio value="-62.6111"/>
      <drake:rotor_inertia value="200e-6"/>
    </actuator>
  </transmission>

  <!-- Motor 2 on link 1 (joint 2's parent), at joint 2's origin, spin axis = joint 2's axis
       (z_1, which is -y of link1). -->
  <transmission name="joint2_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="joint2"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    <actuator name="motor2">
      <mechanicalReduction>107.815</mechanicalReduction>
      <geardyn:rotor axial_inertia="200e-6" link="link1" xyz="0 0 0" axis="0 -1 0"/>
    </actuator>
  </transmission>

  <!-- Motor 3 also on link 1 (not joint 3's parent), spin axis parallel to joints 2 and 3. -->
  <transmission name="joint3_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="joint3"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    <actuator name="motor3">
      <mechanicalReduction>-53.7063</mechanicalReduction>
      <geardyn:rotor axial_inertia="200e-6" link="link1" xyz="0 0 0" axis="0 -1 0"/>
    </actuator>
  </transmission>

  <!-- Wrist motors in the forearm near the elbow, spin axes along the forearm (+y of link3 =
       z_3 = joint 4's axis). Motor 4 drives its own joint; motors 5 and 6 drive joints
       5 and 6 through gear trains, so their axes are not parallel to their joints'. -->
  <transmission name="joint4_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="joint4"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    <actuator name="motor4">
      <mechanicalReduction>76.0364</mechanicalReduction>
      <geardyn:rotor axial_inertia="33e-6" link="link3" xyz="0.0203 0.08 0" axis="0 1 0"/>
    </actuator>
  </transmission>

  <transmission name="joint5_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="joint5"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    <actuator name="motor5">
      <mechanicalReduction>71.923</mechanicalReduction>
      <geardyn:rotor axial_inertia="33e-6" link="link3" xyz="0.0603 0.08 0" axis="0 1 0"/>
    </actuator>
  </transmission>

  <transmission name="joint6_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="joint6"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    <actuator name="motor6">
      <mechanicalReduction>76.686</mechanicalReduction>
      <geardyn:rotor axial_inertia="33e-6" link="link3" xyz="-0.0197 0.08 0" axis="0 1 0"/>
    </actuator>
  </transmission>
</robot>

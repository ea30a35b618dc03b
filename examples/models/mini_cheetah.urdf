<?xml version="1.0"?>
<!--
  MIT Mini Cheetah: floating base (the trunk), 12 revolute joints, 12 rotors.

  Source: mit-biomimetics/Cheetah-Software (MIT License, Copyright (c) 2019 MIT Biomimetic
  Robotics Lab), commit c71c5a138d3e418cc833e94e25357ceea8955daa (2019-11-21):
    common/include/Dynamics/MiniCheetah.h      buildMiniCheetah(): masses, centres of mass,
                                               rotational inertias, rotor inertia and mass,
                                               gear ratios, link lengths, joint and rotor locations
    common/include/Dynamics/Quadruped.h        leg order and side signs (getSideSign)
    common/src/Dynamics/Quadruped.cpp          buildModel(): how each leg is added, withLegSigns,
                                               flipAlongAxis(Y) for the right legs, rotor parents
    common/src/Dynamics/FloatingBaseModel.cpp  addBody(inertia, rotorInertia, gearRatio, parent,
                                               jointType, jointAxis, Xtree, Xrot)
    common/include/Dynamics/SpatialInertia.h   SpatialInertia(mass, com, I): I is about the com
    common/include/Dynamics/spatial.h          createSXform(E, r) = rot(E) xlt(r), r in the parent frame
    common/include/Math/orientation_tools.h    coordinateRotation (coordinate transforms)
  Every number below is the source's; docs/models.md ("MIT Mini Cheetah") has the table and
  the mapping of conventions.

  Frames. Cheetah-Software's Xtree = createSXform(E, r): the child frame sits at r (parent
  coordinates), turned so that E maps parent to child coordinates; URDF origin xyz = r,
  rpy from E^T. The joint axis is the child frame's X or Y axis, which is the URDF axis (URDF
  axes are in the joint frame). Only the hip joint turns its frame: E = Rz(pi), so the thigh
  and shank frames have x backward, y to the right, z up (q = 0: leg straight down); the hip
  and knee axes are -y of the trunk for every leg, the ab/ad axis +x. Legs are not mirrored:
  a positive angle turns every leg the same way about the same trunk axis. Left and right
  legs differ only in the sign of y of the locations (withLegSigns) and in the inertias of
  the right legs, reflected in y (flipAlongAxis(Y): com y, Ixy and Iyz negated).

  Order: Cheetah-Software's legs 0..3 = FR, FL, HR, HL (side signs -1, +1, -1, +1), each
  ab/ad, hip, knee: the joints below are in that order (depth first = document order).

  Names: links trunk, <leg>_abad, <leg>_thigh (the source's "hip" body), <leg>_shank (the
  source's "knee" body), <leg>_foot (massless, fixed: the source's foot contact point);
  joints <leg>_abad_joint, <leg>_hip_joint, <leg>_knee_joint, <leg>_foot_joint (fixed);
  transmissions <leg>_<abad|hip|knee>_transmission, actuators <leg>_<abad|hip|knee>_motor.

  Rotors: on the parent body of their joint, as in Cheetah-Software (addBody's parent "is
  also assumed to be the body the rotor is connected to"): ab/ad rotors on the trunk, hip
  rotors on the ab/ad links, knee rotors on the thighs (on the hip axis). Each: 0.055 kg,
  63e-6 kg m^2 about the spin axis, 33e-6 transverse; gear ratios 6, 6, 9.33. Rotor masses
  are separate bodies in the source (not in the link masses), hence `mass` here.
  Total mass: 3.3 + 4 (0.54 + 0.634 + 0.064) + 12 (0.055) = 8.252 + 0.66 = 8.912 kg
  (the source's test_mini_cheetah_model.cpp: totalNonRotorMass 8.2520, totalRotorMass 0.66).

  INERTIA NOT REALISABLE, KEPT AS PUBLISHED: the four thigh links (the source's hip inertia,
  about its com) have principal moments 0.000407893, 0.00179082, 0.00229528 kg m^2, which
  violate the triangle inequality (0.000407893 + 0.00179082 = 0.00219872 < 0.00229528).
  No frame change explains it (rotations keep the principal moments; reading the tensor as
  about the hip joint instead of about the com makes it worse). The numbers are kept exactly
  so that results compare with Cheetah-Software's own model; geardyn loads them with one
  warning per thigh link (4 warnings; strict mode refuses the file). All other inertias,
  including the rotors', are realisable.
  Open question (docs/models.md): the thigh com, taken literally in the Rz(pi)-turned hip
  frame as the source's dynamics take it, lies 16 mm inboard of the hip joint.

  Limits: effort 17, 17, 26 N m (ab/ad, hip, knee) = max_torque in robot/src/rt/rt_spi.cpp;
  velocity 40, 40, 25.7 rad/s = the no-load joint speed of common/include/Dynamics/
  ActuatorModel.h (back-emf = battery voltage: 24 V / (k_r 0.05 2)). Position limits are not
  in the source: ILLUSTRATIVE, chosen to contain the joint targets of Cheetah-Software's
  FSM_State_RecoveryStand.cpp (stand 0, -0.8, 1.6; fold 0, -1.4, 2.7; rolling up to 1.5,
  -3.1, 2.77): ab/ad -1.6..1.6, hip -3.5..1.6, knee -0.2..2.9 rad.
  Not modelled: joint damping 0.01 and dry friction 0.2 (_jointDamping, _jointDryFriction),
  the motor model, the ground contact points other than the feet.
-->
<robot name="mini_cheetah"
       xmlns:geardyn="https://github.com/geardyn/geardyn">

  <!-- Trunk (Cheetah-Software body 5, "Floating Base"): m = 3.3 (_bodyMass), com (0, 0, 0) = _bodyInertia's com,
       I = diag(11253, 36203, 42673)e-6 about the com (bodyRotationalInertia). No world link and no floating
       joint: load with a floating-base option, which adds the free-flyer root_joint. -->
  <link name="trunk">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="3.3"/>
      <inertia ixx="11253e-6" ixy="0" ixz="0" iyy="36203e-6" iyz="0" izz="42673e-6"/>
    </inertial>
  </link>

  <!-- ============ Leg 0: FR (front right), side sign -1 (flipAlongAxis(Y) of the inertias) ============ -->

  <!-- Ab/ad: Xtree = createSXform(I3, withLegSigns(_abadLocation = (0.19, 0.049, 0), 0)); axis X. -->
  <joint name="FR_abad_joint" type="revolute">
    <parent link="trunk"/>
    <child link="FR_abad"/>
    <origin xyz="0.19 -0.049 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.6" upper="1.6" effort="17" velocity="40"/>
  </joint>

  <!-- Ab/ad link (_abadInertia.flipAlongAxis(Y)): m = 0.54, com (0, -0.036, 0), I about the com as published, Ixy and Iyz negated. -->
  <link name="FR_abad">
    <inertial>
      <origin xyz="0 -0.036 0" rpy="0 0 0"/>
      <mass value="0.54"/>
      <inertia ixx="381e-6" ixy="-58e-6" ixz="0.45e-6" iyy="560e-6" iyz="-0.95e-6" izz="444e-6"/>
    </inertial>
  </link>

  <!-- Hip: Xtree = createSXform(Rz(pi), withLegSigns(_hipLocation = (0, 0.062, 0), 0)); axis Y of the
       rotated frame (= -y of the ab/ad link). -->
  <joint name="FR_hip_joint" type="revolute">
    <parent link="FR_abad"/>
    <child link="FR_thigh"/>
    <origin xyz="0 -0.062 0" rpy="0 0 3.141592653589793"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.5" upper="1.6" effort="17" velocity="40"/>
  </joint>

  <!-- Thigh (Cheetah-Software's "hip" body, _hipInertia.flipAlongAxis(Y)): m = 0.634, com (0, -0.016, -0.02) in this
       frame (turned by pi about z from the ab/ad link), I about the com as published, Ixy and Iyz negated.
       NOT REALISABLE as published: principal moments 0.000407893, 0.00179082, 0.00229528 kg m^2,
       0.000407893 + 0.00179082 < 0.00229528. Kept on purpose (see the header); geardyn warns. -->
  <link name="FR_thigh">
    <inertial>
      <origin xyz="0 -0.016 -0.02" rpy="0 0 0"/>
      <mass value="0.634"/>
      <inertia ixx="1983e-6" ixy="-245e-6" ixz="13e-6" iyy="2103e-6" iyz="-1.5e-6" izz="408e-6"/>
    </inertial>
  </link>

  <!-- Knee: Xtree = createSXform(I3, _kneeLocation = (0, 0, -0.209)) (no leg signs); axis Y. -->
  <joint name="FR_knee_joint" type="revolute">
    <parent link="FR_thigh"/>
    <child link="FR_shank"/>
    <origin xyz="0 0 -0.209" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.2" upper="2.9" effort="26" velocity="25.7"/>
  </joint>

  <!-- Shank (Cheetah-Software's "knee" body, _kneeInertia): m = 0.064, com (0, 0, -0.061),
       I = RY diag(6, 248, 245)e-6 RY^T = diag(245, 248, 6)e-6 about the com (RY = coordinateRotation(Y, pi/2));
       unchanged by flipAlongAxis(Y). -->
  <link name="FR_shank">
    <inertial>
      <origin xyz="0 0 -0.061" rpy="0 0 0"/>
      <mass value="0.064"/>
      <inertia ixx="245e-6" ixy="0" ixz="0" iyy="248e-6" iyz="0" izz="6e-6"/>
    </inertial>
  </link>

  <!-- Foot: massless frame at the source's foot contact point (0, +_kneeLinkY_offset, -_kneeLinkLength) = (0, 0.004, -0.195)
       of the shank (4 mm outboard); merged into FR_shank as frame "FR_foot". -->
  <joint name="FR_foot_joint" type="fixed">
    <parent link="FR_shank"/>
    <child link="FR_foot"/>
    <origin xyz="0 0.004 -0.195" rpy="0 0 0"/>
  </joint>
  <link name="FR_foot"/>

  <!-- ============ Leg 1: FL (front left), side sign +1 (inertias as published) ============ -->

  <!-- Ab/ad: Xtree = createSXform(I3, withLegSigns(_abadLocation = (0.19, 0.049, 0), 1)); axis X. -->
  <joint name="FL_abad_joint" type="revolute">
    <parent link="trunk"/>
    <child link="FL_abad"/>
    <origin xyz="0.19 0.049 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.6" upper="1.6" effort="17" velocity="40"/>
  </joint>

  <!-- Ab/ad link (_abadInertia): m = 0.54, com (0, 0.036, 0), I about the com as published. -->
  <link name="FL_abad">
    <inertial>
      <origin xyz="0 0.036 0" rpy="0 0 0"/>
      <mass value="0.54"/>
      <inertia ixx="381e-6" ixy="58e-6" ixz="0.45e-6" iyy="560e-6" iyz="0.95e-6" izz="444e-6"/>
    </inertial>
  </link>

  <!-- Hip: Xtree = createSXform(Rz(pi), withLegSigns(_hipLocation = (0, 0.062, 0), 1)); axis Y of the
       rotated frame (= -y of the ab/ad link). -->
  <joint name="FL_hip_joint" type="revolute">
    <parent link="FL_abad"/>
    <child link="FL_thigh"/>
    <origin xyz="0 0.062 0" rpy="0 0 3.141592653589793"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.5" upper="1.6" effort="17" velocity="40"/>
  </joint>

  <!-- Thigh (Cheetah-Software's "hip" body, _hipInertia): m = 0.634, com (0, 0.016, -0.02) in this
       frame (turned by pi about z from the ab/ad link), I about the com as published.
       NOT REALISABLE as published: principal moments 0.000407893, 0.00179082, 0.00229528 kg m^2,
       0.000407893 + 0.00179082 < 0.00229528. Kept on purpose (see the header); geardyn warns. -->
  <link name="FL_thigh">
    <inertial>
      <origin xyz="0 0.016 -0.02" rpy="0 0 0"/>
      <mass value="0.634"/>
      <inertia ixx="1983e-6" ixy="245e-6" ixz="13e-6" iyy="2103e-6" iyz="1.5e-6" izz="408e-6"/>
    </inertial>
  </link>

  <!-- Knee: Xtree = createSXform(I3, _kneeLocation = (0, 0, -0.209)) (no leg signs); axis Y. -->
  <joint name="FL_knee_joint" type="revolute">
    <parent link="FL_thigh"/>
    <child link="FL_shank"/>
    <origin xyz="0 0 -0.209" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.2" upper="2.9" effort="26" velocity="25.7"/>
  </joint>

  <!-- Shank (Cheetah-Software's "knee" body, _kneeInertia): m = 0.064, com (0, 0, -0.061),
       I = RY diag(6, 248, 245)e-6 RY^T = diag(245, 248, 6)e-6 about the com (RY = coordinateRotation(Y, pi/2));
       unchanged by flipAlongAxis(Y). -->
  <link name="FL_shank">
    <inertial>
      <origin xyz="0 0 -0.061" rpy="0 0 0"/>
      <mass value="0.064"/>
      <inertia ixx="245e-6" ixy="0" ixz="0" iyy="248e-6" iyz="0" izz="6e-6"/>
    </inertial>
  </link>

  <!-- Foot: massless frame at the source's foot contact point (0, -_kneeLinkY_offset, -_kneeLinkLength) = (0, -0.004, -0.195)
       of the shank (4 mm outboard); merged into FL_shank as frame "FL_foot". -->
  <joint name="FL_foot_joint" type="fixed">
    <parent link="FL_shank"/>
    <child link="FL_foot"/>
    <origin xyz="0 -0.004 -0.195" rpy="0 0 0"/>
  </joint>
  <link name="FL_foot"/>

  <!-- ============ Leg 2: HR (hind right), side sign -1 (flipAlongAxis(Y) of the inertias) ============ -->

  <!-- Ab/ad: Xtree = createSXform(I3, withLegSigns(_abadLocation = (0.19, 0.049, 0), 2)); axis X. -->
  <joint name="HR_abad_joint" type="revolute">
    <parent link="trunk"/>
    <child link="HR_abad"/>
    <origin xyz="-0.19 -0.049 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.6" upper="1.6" effort="17" velocity="40"/>
  </joint>

  <!-- Ab/ad link (_abadInertia.flipAlongAxis(Y)): m = 0.54, com (0, -0.036, 0), I about the com as published, Ixy and Iyz negated. -->
  <link name="HR_abad">
    <inertial>
      <origin xyz="0 -0.036 0" rpy="0 0 0"/>
      <mass value="0.54"/>
      <inertia ixx="381e-6" ixy="-58e-6" ixz="0.45e-6" iyy="560e-6" iyz="-0.95e-6" izz="444e-6"/>
    </inertial>
  </link>

  <!-- Hip: Xtree = createSXform(Rz(pi), withLegSigns(_hipLocation = (0, 0.062, 0), 2)); axis Y of the
       rotated frame (= -y of the ab/ad link). -->
  <joint name="HR_hip_joint" type="revolute">
    <parent link="HR_abad"/>
    <child link="HR_thigh"/>
    <origin xyz="0 -0.062 0" rpy="0 0 3.141592653589793"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.5" upper="1.6" effort="17" velocity="40"/>
  </joint>

  <!-- Thigh (Cheetah-Software's "hip" body, _hipInertia.flipAlongAxis(Y)): m = 0.634, com (0, -0.016, -0.02) in this
       frame (turned by pi about z from the ab/ad link), I about the com as published, Ixy and Iyz negated.
       NOT REALISABLE as published: principal moments 0.000407893, 0.00179082, 0.00229528 kg m^2,
       0.000407893 + 0.00179082 < 0.00229528. Kept on purpose (see the header); geardyn warns. -->
  <link name="HR_thigh">
    <inertial>
      <origin xyz="0 -0.016 -0.02" rpy="0 0 0"/>
      <mass value="0.634"/>
      <inertia ixx="1983e-6" ixy="-245e-6" ixz="13e-6" iyy="2103e-6" iyz="-1.5e-6" izz="408e-6"/>
    </inertial>
  </link>

  <!-- Knee: Xtree = createSXform(I3, _kneeLocation = (0, 0, -0.209)) (no leg signs); axis Y. -->
  <joint name="HR_knee_joint" type="revolute">
    <parent link="HR_thigh"/>
    <child link="HR_shank"/>
    <origin xyz="0 0 -0.209" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.2" upper="2.9" effort="26" velocity="25.7"/>
  </joint>

  <!-- Shank (Cheetah-Software's "knee" body, _kneeInertia): m = 0.064, com (0, 0, -0.061),
       I = RY diag(6, 248, 245)e-6 RY^T = diag(245, 248, 6)e-6 about the com (RY = coordinateRotation(Y, pi/2));
       unchanged by flipAlongAxis(Y). -->
  <link name="HR_shank">
    <inertial>
      <origin xyz="0 0 -0.061" rpy="0 0 0"/>
      <mass value="0.064"/>
      <inertia ixx="245e-6" ixy="0" ixz="0" iyy="248e-6" iyz="0" izz="6e-6"/>
    </inertial>
  </link>

  <!-- Foot: massless frame at the source's foot contact point (0, +_kneeLinkY_offset, -_kneeLinkLength) = (0, 0.004, -0.195)
       of the shank (4 mm outboard); merged into HR_shank as frame "HR_foot". -->
  <joint name="HR_foot_joint" type="fixed">
    <parent link="HR_shank"/>
    <child link="HR_foot"/>
    <origin xyz="0 0.004 -0.195" rpy="0 0 0"/>
  </joint>
  <link name="HR_foot"/>

  <!-- ============ Leg 3: HL (hind left), side sign +1 (inertias as published) ============ -->

  <!-- Ab/ad: Xtree = createSXform(I3, withLegSigns(_abadLocation = (0.19, 0.049, 0), 3)); axis X. -->
  <joint name="HL_abad_joint" type="revolute">
    <parent link="trunk"/>
    <child link="HL_abad"/>
    <origin xyz="-0.19 0.049 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.6" upper="1.6" effort="17" velocity="40"/>
  </joint>

  <!-- Ab/ad link (_abadInertia): m = 0.54, com (0, 0.036, 0), I about the com as published. -->
  <link name="HL_abad">
    <inertial>
      <origin xyz="0 0.036 0" rpy="0 0 0"/>
      <mass value="0.54"/>
      <inertia ixx="381e-6" ixy="58e-6" ixz="0.45e-6" iyy="560e-6" iyz="0.95e-6" izz="444e-6"/>
    </inertial>
  </link>

  <!-- Hip: Xtree = createSXform(Rz(pi), withLegSigns(_hipLocation = (0, 0.062, 0), 3)); axis Y of the
       rotated frame (= -y of the ab/ad link). -->
  <joint name="HL_hip_joint" type="revolute">
    <parent link="HL_abad"/>
    <child link="HL_thigh"/>
    <origin xyz="0 0.062 0" rpy="0 0 3.141592653589793"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.5" upper="1.6" effort="17" velocity="40"/>
  </joint>

  <!-- Thigh (Cheetah-Software's "hip" body, _hipInertia): m = 0.634, com (0, 0.016, -0.02) in this
       frame (turned by pi about z from the ab/ad link), I about the com as published.
       NOT REALISABLE as published: principal moments 0.000407893, 0.00179082, 0.00229528 kg m^2,
       0.000407893 + 0.00179082 < 0.00229528. Kept on purpose (see the header); geardyn warns. -->
  <link name="HL_thigh">
    <inertial>
      <origin xyz="0 0.016 -0.02" rpy="0 0 0"/>
      <mass value="0.634"/>
      <inertia ixx="1983e-6" ixy="245e-6" ixz="13e-6" iyy="2103e-6" iyz="1.5e-6" izz="408e-6"/>
    </inertial>
  </link>

  <!-- Knee: Xtree = createSXform(I3, _kneeLocation = (0, 0, -0.209)) (no leg signs); axis Y. -->
  <joint name="HL_knee_joint" type="revolute">
    <parent link="HL_thigh"/>
    <child link="HL_shank"/>
    <origin xyz="0 0 -0.209" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.2" upper="2.9" effort="26" velocity="25.7"/>
  </joint>

  <!-- Shank (Cheetah-Software's "knee" body, _kneeInertia): m = 0.064, com (0, 0, -0.061),
       I = RY diag(6, 248, 245)e-6 RY^T = diag(245, 248, 6)e-6 about the com (RY = coordinateRotation(Y, pi/2));
       unchanged by flipAlongAxis(Y). -->
  <link name="HL_shank">
    <inertial>
      <origin xyz="0 0 -0.061" rpy="0 0 0"/>
      <mass value="0.064"/>
      <inertia ixx="245e-6" ixy="0" ixz="0" iyy="248e-6" iyz="0" izz="6e-6"/>
    </inertial>
  </link>

  <!-- Foot: massless frame at the source's foot contact point (0, -_kneeLinkY_offset, -_kneeLinkLength) = (0, -0.004, -0.195)
       of the shank (4 mm outboard); merged into HL_shank as frame "HL_foot". -->
  <joint name="HL_foot_joint" type="fixed">
    <parent link="HL_shank"/>
    <child link="HL_foot"/>
    <origin xyz="0 -0.004 -0.195" rpy="0 0 0"/>
  </joint>
  <link name="HL_foot"/>

  <!-- ============ Transmissions: one per joint, rotor on the parent body of its joint ============
       Every rotor: m = 0.055 kg, axial 63e-6, transverse 33e-6 kg m^2 (rotorRotationalInertiaZ = diag(33, 33, 63)e-6
       turned onto the spin axis), centre = rotor frame origin (rotorCOM = 0). The rotor's mass is NOT in any
       link mass (Cheetah-Software keeps it in a separate rotor body), so `mass` is given: geardyn adds the
       rotor's rigid body to the mount link. Spin axis = the joint axis expressed in the mount link's frame,
       same sense (the rotor turns at k_r q_dot about it relative to the mount, as in the source). -->

  <!-- FR abad rotor on trunk: Xrot = createSXform(I3, withLegSigns(_abadRotorLocation = (0.125, 0.049, 0), 0)), axis X. -->
  <transmission name="FR_abad_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="FR_abad_joint"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    <actuator name="FR_abad_motor">
      <mechanicalReduction>6</mechanicalReduction>
      <geardyn:rotor axial_inertia="63e-6" transverse_inertia="33e-6" mass="0.055"
                     link="trunk" xyz="0.125 -0.049 0" axis="1 0 0"/>
    </actuator>
  </transmission>
  <!-- FR hip rotor on FR_abad: Xrot = createSXform(Rz(pi), withLegSigns(_hipRotorLocation = (0, 0.04, 0), 0)), axis Y of the rotated frame = -y here. -->
  <transmission name="FR_hip_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="FR_hip_joint"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    <actuator name="FR_hip_motor">
      <mechanicalReduction>6</mechanicalReduction>
      <geardyn:rotor axial_inertia="63e-6" transverse_inertia="33e-6" mass="0.055"
                     link="FR_abad" xyz="0 -0.04 0" axis="0 -1 0"/>
    </actuator>
  </transmission>
  <!-- FR knee rotor on FR_thigh: Xrot = createSXform(I3, _kneeRotorLocation = (0, 0, 0)): on the hip axis, axis Y. -->
  <transmission name="FR_knee_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="FR_knee_joint"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    <actuator name="FR_knee_motor">
      <mechanicalReduction>9.33</mechanicalReduction>
      <geardyn:rotor axial_inertia="63e-6" transverse_inertia="33e-6" mass="0.055"
                     link="FR_thigh" xyz="0 0 0" axis="0 1 0"/>
    </actuator>
  </transmission>

  <!-- FL abad rotor on trunk: Xrot = createSXform(I3, withLegSigns(_abadRotorLocation = (0.125, 0.049, 0), 1)), axis X. -->
  <transmission name="FL_abad_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="FL_abad_joint"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    <actuator name="FL_abad_motor">
      <mechanicalReduction>6</mechanicalReduction>
      <geardyn:rotor axial_inertia="63e-6" transverse_inertia="33e-6" mass="0.055"
                     link="trunk" xyz="0.125 0.049 0" axis="1 0 0"/>
    </actuator>
  </transmission>
  <!-- FL hip rotor on FL_abad: Xrot = createSXform(Rz(pi), withLegSigns(_hipRotorLocation = (0, 0.04, 0), 1)), axis Y of the rotated frame = -y here. -->
  <transmission name="FL_hip_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="FL_hip_joint"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    <actuator name="FL_hip_motor">
      <mechanicalReduction>6</mechanicalReduction>
      <geardyn:rotor axial_inertia="63e-6" transverse_inertia="33e-6" mass="0.055"
                     link="FL_abad" xyz="0 0.04 0" axis="0 -1 0"/>
    </actuator>
  </transmission>
  <!-- FL knee rotor on FL_thigh: Xrot = createSXform(I3, _kneeRotorLocation = (0, 0, 0)): on the hip axis, axis Y. -->
  <transmission name="FL_knee_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="FL_knee_joint"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    <actuator name="FL_knee_motor">
      <mechanicalReduction>9.33</mechanicalReduction>
      <geardyn:rotor axial_inertia="63e-6" transverse_inertia="33e-6" mass="0.055"
                     link="FL_thigh" xyz="0 0 0" axis="0 1 0"/>
    </actuator>
  </transmission>

  <!-- HR abad rotor on trunk: Xrot = createSXform(I3, withLegSigns(_abadRotorLocation = (0.125, 0.049, 0), 2)), axis X. -->
  <transmission name="HR_abad_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="HR_abad_joint"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    <actuator name="HR_abad_motor">
      <mechanicalReduction>6</mechanicalReduction>
      <geardyn:rotor axial_inertia="63e-6" transverse_inertia="33e-6" mass="0.055"
                     link="trunk" xyz="-0.125 -0.049 0" axis="1 0 0"/>
    </actuator>
  </transmission>
  <!-- HR hip rotor on HR_abad: Xrot = createSXform(Rz(pi), withLegSigns(_hipRotorLocation = (0, 0.04, 0), 2)), axis Y of the rotated frame = -y here. -->
  <transmission name="HR_hip_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="HR_hip_joint"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    <actuator name="HR_hip_motor">
      <mechanicalReduction>6</mechanicalReduction>
      <geardyn:rotor axial_inertia="63e-6" transverse_inertia="33e-6" mass="0.055"
                     link="HR_abad" xyz="0 -0.04 0" axis="0 -1 0"/>
    </actuator>
  </transmission>
  <!-- HR knee rotor on HR_thigh: Xrot = createSXform(I3, _kneeRotorLocation = (0, 0, 0)): on the hip axis, axis Y. -->
  <transmission name="HR_knee_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="HR_knee_joint"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    <actuator name="HR_knee_motor">
      <mechanicalReduction>9.33</mechanicalReduction>
      <geardyn:rotor axial_inertia="63e-6" transverse_inertia="33e-6" mass="0.055"
                     link="HR_thigh" xyz="0 0 0" axis="0 1 0"/>
    </actuator>
  </transmission>

  <!-- HL abad rotor on trunk: Xrot = createSXform(I3, withLegSigns(_abadRotorLocation = (0.125, 0.049, 0), 3)), axis X. -->
  <transmission name="HL_abad_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="HL_abad_joint"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    <actuator name="HL_abad_motor">
      <mechanicalReduction>6</mechanicalReduction>
      <geardyn:rotor axial_inertia="63e-6" transverse_inertia="33e-6" mass="0.055"
                     link="trunk" xyz="-0.125 0.049 0" axis="1 0 0"/>
    </actuator>
  </transmission>
  <!-- HL hip rotor on HL_abad: Xrot = createSXform(Rz(pi), withLegSigns(_hipRotorLocation = (0, 0.04, 0), 3)), axis Y of the rotated frame = -y here. -->
  <transmission name="HL_hip_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="HL_hip_joint"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    <actuator name="HL_hip_motor">
      <mechanicalReduction>6</mechanicalReduction>
      <geardyn:rotor axial_inertia="63e-6" transverse_inertia="33e-6" mass="0.055"
                     link="HL_abad" xyz="0 0.04 0" axis="0 -1 0"/>
    </actuator>
  </transmission>
  <!-- HL knee rotor on HL_thigh: Xrot = createSXform(I3, _kneeRotorLocation = (0, 0, 0)): on the hip axis, axis Y. -->
  <transmission name="HL_knee_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="HL_knee_joint"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    <actuator name="HL_knee_motor">
      <mechanicalReduction>9.33</mechanicalReduction>
      <geardyn:rotor axial_inertia="63e-6" transverse_inertia="33e-6" mass="0.055"
                     link="HL_thigh" xyz="0 0 0" axis="0 1 0"/>
    </actuator>
  </transmission>
</robot>

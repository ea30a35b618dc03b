// Neutral description of a gear-driven robot for the test oracle.
//
// This header is deliberately independent of the geardyn library: the oracle in
// lagrange.hpp and the random generator in random_robot.hpp speak only this
// description, so a test translates a RefRobot into a geardyn model and compares.
//
// Conventions (paper numbering, Sciavicco-Siciliano-Villani):
//  - link 0 is the fixed base; joint i (1..n) moves link i relative to its parent
//    link lambda(i) < i, so the links form a tree (a chain when lambda(i) = i-1);
//  - frame i is fixed to link i and its origin lies on the axis of joint i (this is
//    NOT the Denavit-Hartenberg placement of the paper, where z_{i-1} carries
//    joint i; the joint geometry is the same, only the frame labels move);
//  - motor i drives joint i through a rigid gear, eq (1): dtheta_m,i/dt = k_r,i dq_i/dt.
//    Its rotor is a rigid body fixed (apart from its spin) to a mount link, by
//    default the parent lambda(i) as in the paper, generalised to any link 0..n.
//
// Floating base (RefRobot::floating_base): link 0 is still the fixed world, but joint 1
// is a free-flyer moving link 1 (the trunk) freely relative to it, with Pinocchio's
// JointModelFreeFlyer conventions:
//  - configuration q, nq = 7 + (n - 1) entries: q[0..3) the position of link 1's origin
//    in the world, q[3..7) the unit quaternion (qx, qy, qz, qw) of the rotation R from
//    link 1's frame to the world, then one coordinate per joint 2..n in joint order;
//  - velocity v (and acceleration a, generalised force tau), nv = 6 + (n - 1) entries:
//    v[0..3) = R^T dp/dt the linear velocity of link 1's origin and v[3..6) the angular
//    velocity of link 1, both in link 1's frame, then the joint rates; a = dv/dt
//    componentwise (so R^T d2p/dt2 = a[0..3) + v[3..6) x v[0..3)); tau[0..6) is the
//    force and the moment about link 1's origin acting on link 1, in link 1's frame
//    (the generalised force dual to v: virtual power tau . v).
// Joint 1's R0, p0, axis and prismatic fields are ignored, it has no rotor, and every
// other joint has parent >= 1. Rotors of joints 2..n may be mounted on any link 0..n,
// the trunk (link 1) included: hip motors in a trunk.
#pragma once

#include <Eigen/Dense>

#include <vector>

namespace geardyn_test {

struct RefJoint {
  bool prismatic = false;
  // Parent link lambda(i), with 0 <= parent < i (0 is the base).
  int parent = 0;
  // Orientation of frame i in the parent's frame when q_i = 0.
  Eigen::Matrix3d R0 = Eigen::Matrix3d::Identity();
  // Origin of frame i in the parent's frame (for a prismatic joint: at q_i = 0).
  Eigen::Vector3d p0 = Eigen::Vector3d::Zero();
  // Unit joint axis in frame i. Motion of frame i in the parent's frame:
  //   revolute:  R(q) = R0 * Rot(axis, q),  origin p0;
  //   prismatic: R(q) = R0,                 origin p0 + R0 * axis * q.
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();

  // Link i: mass, centre of mass in frame i, inertia about the centre of mass in frame i.
  double link_mass = 0.0;
  Eigen::Vector3d link_com = Eigen::Vector3d::Zero();
  Eigen::Matrix3d link_inertia = Eigen::Matrix3d::Zero();

  // Rotor of motor i. Its inertia about its centre is diag(I_t, I_t, I_m) in axes
  // whose z is rotor_axis (eq 20); its centre lies on the spin axis.
  bool has_rotor = false;
  double gear_ratio = 1.0;       // k_r,i, any sign; rad/m for a prismatic joint
  double rotor_axial = 0.0;      // I_m,i
  double rotor_transverse = 0.0; // I_t,i
  double rotor_mass = 0.0;       // m_m,i
  // Link carrying the rotor, any of 0..n (0 = base); -1 means the parent.
  int rotor_mount = -1;
  // Rotor centre and unit spin axis z_m,i, both in the mount link's frame.
  Eigen::Vector3d rotor_center = Eigen::Vector3d::Zero();
  Eigen::Vector3d rotor_axis = Eigen::Vector3d::UnitZ();
};

struct RefRobot {
  // joints[i-1] is joint i, which moves link i.
  std::vector<RefJoint> joints;
  // Gravity acceleration g_0 in the base (world) frame.
  Eigen::Vector3d gravity = Eigen::Vector3d(0.0, 0.0, -9.81);
  // Joint 1 is a free-flyer (see the top of this file).
  bool floating_base = false;
};

// Sizes of q (nq) and of v, a, tau (nv): n and n for a fixed base, n + 6 and n + 5 for
// a floating one (n = joints.size()).
inline int configurationSize(const RefRobot& robot) {
  const int n = static_cast<int>(robot.joints.size());
  return robot.floating_base ? n + 6 : n;
}
inline int velocitySize(const RefRobot& robot) {
  const int n = static_cast<int>(robot.joints.size());
  return robot.floating_base ? n + 5 : n;
}

// Index in q, and in v (a, tau, the rows and columns of B and C), of the coordinate of
// joint i: i - 1 for a fixed base; for a floating one i + 5 and i + 4 (joint i >= 2; the
// free-flyer joint 1 occupies q[0..7) and v[0..6)).
inline int configurationIndex(const RefRobot& robot, int i) { return robot.floating_base ? i + 5 : i - 1; }
inline int velocityIndex(const RefRobot& robot, int i) { return robot.floating_base ? i + 4 : i - 1; }

// The link carrying the rotor of `joint`, with the default (-1) resolved to the parent.
inline int rotorMountLink(const RefJoint& joint) {
  return joint.rotor_mount < 0 ? joint.parent : joint.rotor_mount;
}

}  // namespace geardyn_test

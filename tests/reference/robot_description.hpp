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
//
// Coupled rotors (RefRobot::rotors, RefRotor): rotors beside the joints' own, each on a
// mount link M (0..n) and turning relative to it by theta_r = sum_j gamma_rj q_j over its
// coupling row (differentials, belts, several rotors per joint), so that
//   omega_r = omega_M + (sum_j gamma_rj dq_j/dt) z_r.
// A joint's own rotor (has_rotor) is the one-entry row gamma_ri = k_r,i (allRotors below).
// Coupling entries name joints 1..n, never a floating base's free-flyer; they may name a
// mimic joint (theta_r then uses that joint's q_j = m q_s + c).
//
// Mimic joints (RefJoint::mimic = s != 0): q_i = m q_s + c, dq_i/dt = m dq_s/dt, with m, c
// the joint's mimic_multiplier and mimic_offset; a mimic of a mimic resolves to its final
// source, the multipliers multiplying and the offsets composing (mimicSource). A mimic is
// revolute or prismatic, never the free-flyer, and the free-flyer is never a source. The
// generalised coordinates are the independent joints only: q, v, a and tau have no entry for
// a mimic joint, tau being the generalised force of the independent coordinates (virtual
// work: tau = M^T tau_all, M = d q_all / d q, as in Pinocchio's mimic joints).
// configurationIndex and velocityIndex of a mimic joint give its final source's index.
#pragma once

#include <Eigen/Dense>

#include <stdexcept>
#include <string>
#include <utility>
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

  // 0: an independent joint. Otherwise the source joint s (1..n, s != i):
  // q_i = mimic_multiplier * q_s + mimic_offset.
  int mimic = 0;
  double mimic_multiplier = 1.0;
  double mimic_offset = 0.0;
};

// A rotor with a coupling row: theta_r = sum over `coupling` of gamma_rj q_j relative to its
// mount. Its inertia about its centre is diag(I_t, I_t, I_m) in axes whose z is `axis`
// (eq 20); its centre lies on the spin axis.
struct RefRotor {
  int mount = 0;  // link 0..n carrying it (0 = base)
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  // in the mount's frame
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();   // unit, in the mount's frame
  double mass = 0.0;
  double axial = 0.0;       // I_m
  double transverse = 0.0;  // I_t
  std::vector<std::pair<int, double>> coupling;  // (joint j in 1..n, gamma_rj)
};

struct RefRobot {
  // joints[i-1] is joint i, which moves link i.
  std::vector<RefJoint> joints;
  // Gravity acceleration g_0 in the base (world) frame.
  Eigen::Vector3d gravity = Eigen::Vector3d(0.0, 0.0, -9.81);
  // Joint 1 is a free-flyer (see the top of this file).
  bool floating_base = false;
  // Coupled rotors beside the joints' own (see the top of this file).
  std::vector<RefRotor> rotors;
};

// Final source of joint i: q_i = multiplier * q_joint + offset ((i, 1, 0) for an
// independent joint). Throws std::invalid_argument on a mimic chain that leaves 1..n or
// does not end (checkRobot in lagrange_oracle.hpp names the faulty joint).
struct MimicSource {
  int joint = 0;
  double multiplier = 1.0;
  double offset = 0.0;
};

inline MimicSource mimicSource(const RefRobot& robot, int i) {
  const int n = static_cast<int>(robot.joints.size());
  MimicSource source{i, 1.0, 0.0};
  for (int steps = 0; robot.joints[source.joint - 1].mimic != 0; ++steps) {
    const RefJoint& joint = robot.joints[source.joint - 1];
    if (steps == n || joint.mimic < 1 || joint.mimic > n) {
      throw std::invalid_argument("geardyn_test reference: the mimic chain of joint " + std::to_string(i) +
                                  " leaves 1..n or does not end");
    }
    // q_i = m q_j + c and q_j = m' q_s + c' give q_i = (m m') q_s + (c + m c').
    source.offset += source.multiplier * joint.mimic_offset;
    source.multiplier *= joint.mimic_multiplier;
    source.joint = joint.mimic;
  }
  return source;
}

// Number of mimic joints among joints 1..i-1.
inline int mimicJointsBefore(const RefRobot& robot, int i) {
  int count = 0;
  for (int j = 1; j < i; ++j) count += robot.joints[j - 1].mimic != 0;
  return count;
}

// Sizes of q (nq) and of v, a, tau (nv): m and m for a fixed base, m + 6 and m + 5 for
// a floating one, m = joints.size() less the mimic joints.
inline int configurationSize(const RefRobot& robot) {
  const int n = static_cast<int>(robot.joints.size());
  const int m = n - mimicJointsBefore(robot, n + 1);
  return robot.floating_base ? m + 6 : m;
}
inline int velocitySize(const RefRobot& robot) {
  const int n = static_cast<int>(robot.joints.size());
  const int m = n - mimicJointsBefore(robot, n + 1);
  return robot.floating_base ? m + 5 : m;
}

// Index in q, and in v (a, tau, the rows and columns of B and C), of the coordinate of
// joint i: i - 1 for a fixed base; for a floating one i + 5 and i + 4 (joint i >= 2; the
// free-flyer joint 1 occupies q[0..7) and v[0..6)); less the mimic joints before i. For a
// mimic joint, the index of its final source (mimicSource): the coordinate that moves it,
// at rate multiplier * v[velocityIndex(robot, i)].
inline int configurationIndex(const RefRobot& robot, int i) {
  const int s = mimicSource(robot, i).joint;
  return (robot.floating_base ? s + 5 : s - 1) - mimicJointsBefore(robot, s);
}
inline int velocityIndex(const RefRobot& robot, int i) {
  const int s = mimicSource(robot, i).joint;
  return (robot.floating_base ? s + 4 : s - 1) - mimicJointsBefore(robot, s);
}

// The link carrying the rotor of `joint`, with the default (-1) resolved to the parent.
inline int rotorMountLink(const RefJoint& joint) {
  return joint.rotor_mount < 0 ? joint.parent : joint.rotor_mount;
}

// Joint i's own rotor (joint.has_rotor) as a RefRotor with the one-entry row {i, k_r,i}.
inline RefRotor ownRotor(const RefJoint& joint, int i) {
  RefRotor rotor;
  rotor.mount = rotorMountLink(joint);
  rotor.center = joint.rotor_center;
  rotor.axis = joint.rotor_axis;
  rotor.mass = joint.rotor_mass;
  rotor.axial = joint.rotor_axial;
  rotor.transverse = joint.rotor_transverse;
  rotor.coupling = {{i, joint.gear_ratio}};
  return rotor;
}

// Every rotor of the robot with its coupling row: first each joint's own rotor (has_rotor),
// in joint order, as the one-entry row gamma_ri = k_r,i on rotorMountLink, then
// robot.rotors.
inline std::vector<RefRotor> allRotors(const RefRobot& robot) {
  std::vector<RefRotor> result;
  const int n = static_cast<int>(robot.joints.size());
  for (int i = 1; i <= n; ++i) {
    if (robot.joints[i - 1].has_rotor) result.push_back(ownRotor(robot.joints[i - 1], i));
  }
  result.insert(result.end(), robot.rotors.begin(), robot.rotors.end());
  return result;
}

}  // namespace geardyn_test

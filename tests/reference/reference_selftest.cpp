// Self-test of the test oracle (lagrange.hpp, lagrange_oracle.hpp): closed forms derived by hand for small
// arms, and structural properties of the Lagrange model on random robots. Nothing
// here touches geardyn.
#include "reference/lagrange_oracle.hpp"
#include "reference/random_robot.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace geardyn_test {
namespace selftest {

constexpr double kGravity = 9.81;
constexpr RefMode kAllModes[] = {RefMode::Complete, RefMode::Approximate, RefMode::Rigid};

std::string modeName(RefMode mode) {
  switch (mode) {
    case RefMode::Complete: return "Complete";
    case RefMode::Approximate: return "Approximate";
    case RefMode::Rigid: return "Rigid";
  }
  return "?";
}

// |actual - expected| <= tolerance * max(1, max |expected|), entrywise.
::testing::AssertionResult near(const Eigen::MatrixXd& actual, const Eigen::MatrixXd& expected, double tolerance) {
  if (actual.rows() != expected.rows() || actual.cols() != expected.cols()) {
    return ::testing::AssertionFailure() << "size " << actual.rows() << "x" << actual.cols() << " vs "
                                         << expected.rows() << "x" << expected.cols();
  }
  const double scale = std::max(1.0, expected.cwiseAbs().maxCoeff());
  const double error = (actual - expected).cwiseAbs().maxCoeff();
  if (error <= tolerance * scale) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "max error " << error << " > " << tolerance << " * " << scale
                                       << "\nactual:\n" << actual << "\nexpected:\n" << expected;
}

Eigen::MatrixXd matrix2(double b11, double b12, double b21, double b22) {
  Eigen::MatrixXd M(2, 2);
  M << b11, b12, b21, b22;
  return M;
}

Eigen::VectorXd vector1(double a) { return Eigen::VectorXd::Constant(1, a); }
Eigen::VectorXd vector2(double a, double b) { return (Eigen::VectorXd(2) << a, b).finished(); }
Eigen::VectorXd vector3(double a, double b, double c) { return (Eigen::VectorXd(3) << a, b, c).finished(); }

Eigen::Matrix3d inertia(double xx, double yy, double zz, double xy, double xz, double yz) {
  Eigen::Matrix3d I;
  I << xx, xy, xz, xy, yy, yz, xz, yz, zz;
  return I;
}

RefJoint revoluteZ(int parent, const Eigen::Vector3d& p0) {
  RefJoint joint;
  joint.parent = parent;
  joint.p0 = p0;
  return joint;
}

void addRotor(RefJoint& joint, int mount, const Eigen::Vector3d& center, const Eigen::Vector3d& axis, double gear,
              double axial, double transverse, double mass) {
  joint.has_rotor = true;
  joint.rotor_mount = mount;
  joint.rotor_center = center;
  joint.rotor_axis = axis;
  joint.gear_ratio = gear;
  joint.rotor_axial = axial;
  joint.rotor_transverse = transverse;
  joint.rotor_mass = mass;
}

// ---------------------------------------------------------------------------
// 1-DoF pendulum swinging about z in a vertical plane, gravity along -y:
// B = I_zz + m l^2 (+ rotor terms), g = m g l cos q.

struct Pendulum {
  double m = 2.0, l = 0.4, Izz = 0.07;
  double k = -50.0, Im = 2e-4, It = 3e-4, mm = 1.5;
  RefRobot robot;

  Pendulum() {
    RefJoint joint = revoluteZ(0, Eigen::Vector3d(0.1, 0.2, 0.3));
    joint.link_mass = m;
    joint.link_com = Eigen::Vector3d(l, 0.0, 0.05);  // the offset along the axis does not matter
    joint.link_inertia = inertia(0.05, 0.06, Izz, 0.01, 0.02, 0.03);
    robot.joints = {joint};
    robot.gravity = Eigen::Vector3d(0.0, -kGravity, 0.0);
  }
};

TEST(ReferencePendulum, RotorOnBaseAnyAxis) {
  for (const Eigen::Vector3d& axis : {Eigen::Vector3d::UnitZ().eval(), Eigen::Vector3d::UnitX().eval()}) {
    Pendulum p;
    // The base does not move: the rotor mass is irrelevant and only its spin counts,
    // k^2 I_m whatever its axis; z_m^T omega_0 = 0, so Complete = Approximate (Section 4).
    addRotor(p.robot.joints[0], -1, Eigen::Vector3d(0.5, 0.5, 0.5), axis, p.k, p.Im, p.It, p.mm);
    const double q = 0.7, qd = -1.3, qdd = 2.1;
    const double b_link = p.Izz + p.m * p.l * p.l;
    const double b_spin = p.k * p.k * p.Im;
    const double gravity = p.m * kGravity * p.l * std::cos(q);
    const Eigen::VectorXd Q = vector1(q), QD = vector1(qd), QDD = vector1(qdd);
    for (RefMode mode : kAllModes) {
      SCOPED_TRACE(modeName(mode));
      const double b = mode == RefMode::Rigid ? b_link : b_link + b_spin;
      EXPECT_TRUE(near(massMatrix(p.robot, Q, mode), vector1(b), 1e-14));
      EXPECT_TRUE(near(coriolisMatrix(p.robot, Q, QD, mode), vector1(0.0), 1e-14));
      EXPECT_TRUE(near(inverseDynamics(p.robot, Q, QD, QDD, mode), vector1(b * qdd + gravity), 1e-14));
      EXPECT_NEAR(kineticEnergy(p.robot, Q, QD, mode), 0.5 * b * qd * qd, 1e-14);
      EXPECT_NEAR(kineticEnergyFromBodyVelocities(p.robot, Q, QD, mode), 0.5 * b * qd * qd, 1e-14);
    }
    EXPECT_TRUE(near(gravityVector(p.robot, Q), vector1(gravity), 1e-14));
    // Heights along -g: link centre 0.2 + l sin q, rotor centre 0.5 (constant).
    EXPECT_NEAR(potentialEnergy(p.robot, Q), kGravity * (p.m * (0.2 + p.l * std::sin(q)) + p.mm * 0.5), 1e-13);
  }
}

TEST(ReferencePendulum, RotorOnDrivenLink) {
  Pendulum p;
  // Rotor riding on link 1 itself, axis parallel to the joint axis, centre at radius e:
  // omega_m = (1 + k) qd z, so Complete has (1 + k)^2 I_m where Approximate has
  // I_m + k^2 I_m (locked rotor plus reflected inertia) and Rigid only I_m.
  const double e = 0.25;
  addRotor(p.robot.joints[0], 1, Eigen::Vector3d(e, 0.0, 0.1), Eigen::Vector3d::UnitZ(), p.k, p.Im, p.It, p.mm);
  const double q = -0.4;
  const double b_locked = p.Izz + p.m * p.l * p.l + p.mm * e * e;
  const Eigen::VectorXd Q = vector1(q);
  EXPECT_TRUE(near(massMatrix(p.robot, Q, RefMode::Complete), vector1(b_locked + (1 + p.k) * (1 + p.k) * p.Im), 1e-14));
  EXPECT_TRUE(near(massMatrix(p.robot, Q, RefMode::Approximate), vector1(b_locked + p.Im + p.k * p.k * p.Im), 1e-14));
  EXPECT_TRUE(near(massMatrix(p.robot, Q, RefMode::Rigid), vector1(b_locked + p.Im), 1e-14));
  EXPECT_TRUE(near(gravityVector(p.robot, Q), vector1(kGravity * (p.m * p.l + p.mm * e) * std::cos(q)), 1e-14));
}

// ---------------------------------------------------------------------------
// Two-link planar arm with motors at the joints (Siciliano, Sciavicco, Villani,
// Oriolo, "Robotics: Modelling, Planning and Control", Sec. 7.3.2): rotor i on link
// i-1 at joint i, axes parallel to the joint axes, so rotor 2 adds I_m2 to b11
// (locked to link 1) and its spin k2 I_m2 to b12 and k2^2 I_m2 to b22.

TEST(ReferencePlanarArm, TextbookClosedForm) {
  const double a1 = 0.6, l1 = 0.3, l2 = 0.25, m1 = 3.0, m2 = 2.0, I1 = 0.08, I2 = 0.05;
  const double k1 = 100.0, k2 = -60.0, Im1 = 3e-4, Im2 = 2e-4, mm2 = 1.2;
  RefRobot robot;
  robot.gravity = Eigen::Vector3d(0.0, -kGravity, 0.0);
  RefJoint joint1 = revoluteZ(0, Eigen::Vector3d::Zero());
  joint1.link_mass = m1;
  joint1.link_com = Eigen::Vector3d(l1, 0.0, 0.0);
  joint1.link_inertia = inertia(0.02, 0.09, I1, 0.0, 0.01, -0.01);
  addRotor(joint1, -1, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), k1, Im1, 2e-4, 0.8);
  RefJoint joint2 = revoluteZ(1, Eigen::Vector3d(a1, 0.0, 0.0));
  joint2.link_mass = m2;
  joint2.link_com = Eigen::Vector3d(l2, 0.0, 0.0);
  joint2.link_inertia = inertia(0.01, 0.06, I2, 0.0, -0.01, 0.01);
  addRotor(joint2, -1, Eigen::Vector3d(a1, 0.0, 0.0), Eigen::Vector3d::UnitZ(), k2, Im2, 1.5e-4, mm2);
  robot.joints = {joint1, joint2};

  const double q1 = 0.3, q2 = -1.1, qd1 = 0.8, qd2 = -1.7;
  const double c1 = std::cos(q1), c2 = std::cos(q2), s2 = std::sin(q2), c12 = std::cos(q1 + q2);
  const Eigen::VectorXd q = vector2(q1, q2), qd = vector2(qd1, qd2), qdd = vector2(-0.5, 1.9);

  const double b11 = I1 + m1 * l1 * l1 + k1 * k1 * Im1 + I2 + m2 * (a1 * a1 + l2 * l2 + 2 * a1 * l2 * c2) + Im2 +
                     mm2 * a1 * a1;
  const double b12 = I2 + m2 * (l2 * l2 + a1 * l2 * c2) + k2 * Im2;
  const double b22 = I2 + m2 * l2 * l2 + k2 * k2 * Im2;
  const Eigen::MatrixXd B = matrix2(b11, b12, b12, b22);
  const double h = -m2 * a1 * l2 * s2;
  const Eigen::MatrixXd C = matrix2(h * qd2, h * (qd1 + qd2), -h * qd1, 0.0);
  const Eigen::VectorXd g = kGravity * vector2((m1 * l1 + mm2 * a1 + m2 * a1) * c1 + m2 * l2 * c12, m2 * l2 * c12);

  EXPECT_TRUE(near(massMatrix(robot, q, RefMode::Complete), B, 1e-14));
  EXPECT_TRUE(near(coriolisMatrix(robot, q, qd, RefMode::Complete), C, 1e-13));
  EXPECT_TRUE(near(gravityVector(robot, q), g, 1e-14));
  EXPECT_TRUE(near(inverseDynamics(robot, q, qd, qdd, RefMode::Complete), B * qdd + C * qd + g, 1e-13));
  // The usual model drops only the spin coupling k2 I_m2 of b12 (the rotor spin axis
  // is parallel to omega_1); the Coriolis terms do not involve the rotors here.
  EXPECT_TRUE(near(massMatrix(robot, q, RefMode::Approximate), B - k2 * Im2 * matrix2(0, 1, 1, 0), 1e-14));
  EXPECT_TRUE(near(coriolisMatrix(robot, q, qd, RefMode::Approximate), C, 1e-13));
}

// ---------------------------------------------------------------------------
// Revolute joint about z followed by a radial prismatic joint; motor 2 (k2 in rad/m)
// on link 1 with its axis along z. rho = d0 + q2 + l2 is the radius of link 2's
// centre of mass.

TEST(ReferencePrismatic, RadialArmClosedForm) {
  const double m1 = 4.0, r1 = 0.15, I1 = 0.1, d0 = 0.2, m2 = 1.5, l2 = 0.3, I2 = 0.04;
  const double k1 = 80.0, Im1 = 1e-4, k2 = -300.0, Im2 = 5e-5, mm2 = 0.9, e = 0.1;
  RefRobot robot;
  robot.gravity = Eigen::Vector3d(0.0, -kGravity, 0.0);
  RefJoint joint1 = revoluteZ(0, Eigen::Vector3d::Zero());
  joint1.link_mass = m1;
  joint1.link_com = Eigen::Vector3d(r1, 0.0, 0.2);
  joint1.link_inertia = inertia(0.2, 0.3, I1, 0.01, 0.02, 0.0);
  addRotor(joint1, 0, Eigen::Vector3d(0.0, 0.0, -0.1), Eigen::Vector3d::UnitZ(), k1, Im1, 1e-4, 0.5);
  RefJoint joint2;
  joint2.prismatic = true;
  joint2.parent = 1;
  joint2.p0 = Eigen::Vector3d(d0, 0.0, 0.1);
  joint2.axis = Eigen::Vector3d::UnitX();
  joint2.link_mass = m2;
  joint2.link_com = Eigen::Vector3d(l2, 0.0, 0.0);
  joint2.link_inertia = inertia(0.01, 0.05, I2, 0.0, 0.005, 0.0);
  addRotor(joint2, 1, Eigen::Vector3d(e, 0.0, 0.0), Eigen::Vector3d::UnitZ(), k2, Im2, 8e-5, mm2);
  robot.joints = {joint1, joint2};

  const double q1 = 1.2, q2 = 0.35, qd1 = -0.6, qd2 = 0.9;
  const double rho = d0 + q2 + l2;
  const Eigen::VectorXd q = vector2(q1, q2), qd = vector2(qd1, qd2);
  const double b11 = I1 + m1 * r1 * r1 + k1 * k1 * Im1 + I2 + m2 * rho * rho + mm2 * e * e + Im2;
  const Eigen::MatrixXd B = matrix2(b11, k2 * Im2, k2 * Im2, m2 + k2 * k2 * Im2);
  const Eigen::MatrixXd C = m2 * rho * matrix2(qd2, qd1, -qd1, 0.0);
  const Eigen::VectorXd g =
      kGravity * vector2(std::cos(q1) * (m1 * r1 + m2 * rho + mm2 * e), m2 * std::sin(q1));

  EXPECT_TRUE(near(massMatrix(robot, q, RefMode::Complete), B, 1e-14));
  EXPECT_TRUE(near(massMatrix(robot, q, RefMode::Approximate), B - k2 * Im2 * matrix2(0, 1, 1, 0), 1e-14));
  EXPECT_TRUE(near(massMatrix(robot, q, RefMode::Rigid),
                   B - k2 * Im2 * matrix2(0, 1, 1, k2) - matrix2(k1 * k1 * Im1, 0, 0, 0), 1e-14));
  EXPECT_TRUE(near(coriolisMatrix(robot, q, qd, RefMode::Complete), C, 1e-14));
  EXPECT_TRUE(near(gravityVector(robot, q), g, 1e-14));
}

// ---------------------------------------------------------------------------
// A tree: joints 1 and 2 both on the base, about parallel z axes. The branches do not
// interact through the links, only through the rotors, each mounted on the OTHER
// branch: rotor 1 on link 2 (centre at radius f), rotor 2 on link 1 (radius e). A
// chain-minded "j <= i" Jacobian would couple link 2 to joint 1.

TEST(ReferenceTree, SiblingBranchesCoupledOnlyByRotors) {
  const double m1 = 2.0, l1 = 0.3, I1 = 0.03, m2 = 1.0, l2 = 0.5, I2 = 0.02;
  const double k1 = 40.0, Im1 = 2e-4, mm1 = 0.7, f = 0.2, k2 = -25.0, Im2 = 3e-4, mm2 = 0.4, e = 0.1;
  RefRobot robot;
  robot.gravity = Eigen::Vector3d(0.0, -kGravity, 0.0);
  RefJoint joint1 = revoluteZ(0, Eigen::Vector3d::Zero());
  joint1.link_mass = m1;
  joint1.link_com = Eigen::Vector3d(l1, 0.0, 0.0);
  joint1.link_inertia = inertia(0.01, 0.04, I1, 0.0, 0.0, 0.0);
  addRotor(joint1, 2, Eigen::Vector3d(f, 0.0, 0.0), Eigen::Vector3d::UnitZ(), k1, Im1, 1e-4, mm1);
  RefJoint joint2 = revoluteZ(0, Eigen::Vector3d(0.3, 0.0, 0.0));
  joint2.link_mass = m2;
  joint2.link_com = Eigen::Vector3d(l2, 0.0, 0.0);
  joint2.link_inertia = inertia(0.01, 0.03, I2, 0.0, 0.0, 0.0);
  addRotor(joint2, 1, Eigen::Vector3d(e, 0.0, 0.0), Eigen::Vector3d::UnitZ(), k2, Im2, 2e-4, mm2);
  robot.joints = {joint1, joint2};

  const double q1 = 0.9, q2 = -2.3;
  const Eigen::VectorXd q = vector2(q1, q2), qd = vector2(1.1, 0.4);
  const double b11 = I1 + m1 * l1 * l1 + mm2 * e * e + Im2 + k1 * k1 * Im1;
  const double b22 = I2 + m2 * l2 * l2 + mm1 * f * f + Im1 + k2 * k2 * Im2;
  const double b12 = k1 * Im1 + k2 * Im2;
  EXPECT_TRUE(near(massMatrix(robot, q, RefMode::Complete), matrix2(b11, b12, b12, b22), 1e-14));
  EXPECT_TRUE(near(massMatrix(robot, q, RefMode::Approximate), matrix2(b11, 0, 0, b22), 1e-14));
  EXPECT_TRUE(near(coriolisMatrix(robot, q, qd, RefMode::Complete), Eigen::MatrixXd::Zero(2, 2), 1e-14));
  const Eigen::VectorXd g =
      kGravity * vector2(std::cos(q1) * (m1 * l1 + mm2 * e), std::cos(q2) * (m2 * l2 + mm1 * f));
  EXPECT_TRUE(near(gravityVector(robot, q), g, 1e-14));
}

// ---------------------------------------------------------------------------
// The elbow manipulator of the paper's Section 7 (DH: a = (0, a2, a3),
// alpha = (pi/2, 0, 0)), rewritten in this oracle's frames (origin of frame i on
// joint i): joint 2 has R0 = Rx(pi/2), joint 3 has p0 = a2 x. Rotor axes as in the
// paper: z_m1 = z_0, z_m2 = y_1 (vertical, i.e. z of frame 1 here), z_m3 = x_2 (along
// link 2). Links 2 and 3 have diagonal inertias and centres on their x axes.
// Derived by hand (u = radial, w = horizontal normal to the arm plane):
//   omega_2 = qd1 z0 - qd2 w, in frame 2: (qd1 s2, qd1 c2, qd2);
//   v_C2 = l2 (qd2 y2 + qd1 c2 w), v_C3 = a2 (qd2 y2 + qd1 c2 w) + l3 ((qd2 + qd3) y3 + qd1 c23 w);
//   rotor 2: omega = (qd1 + k2 qd2) z0; rotor 3: omega = (qd1 s2 + k3 qd3) x2 + qd1 c2 y2 + qd2 z2.

struct Elbow {
  double m1 = 5.0, r1x = 0.05, r1y = -0.03, h1 = 0.2, I1zz = 0.12;
  double a2 = 0.5, m2 = 3.0, l2 = 0.22, I2xx = 0.01, I2yy = 0.08, I2zz = 0.09;
  double m3 = 2.0, l3 = 0.3, I3xx = 0.005, I3yy = 0.04, I3zz = 0.045;
  double k1 = 120.0, Im1 = 3e-4, It1 = 2e-4, mm1 = 1.0;
  double k2 = -90.0, Im2 = 2e-4, It2 = 1.5e-4, mm2 = 0.8, d2 = 0.07, h2 = 0.1;
  double k3 = 70.0, Im3 = 1e-4, It3 = 0.8e-4, mm3 = 0.5, e3 = 0.45;
  RefRobot robot;

  Elbow() {
    RefJoint joint1 = revoluteZ(0, Eigen::Vector3d::Zero());
    joint1.link_mass = m1;
    joint1.link_com = Eigen::Vector3d(r1x, r1y, h1);
    joint1.link_inertia = inertia(0.1, 0.11, I1zz, 0.01, 0.0, 0.02);
    addRotor(joint1, -1, Eigen::Vector3d(0.0, 0.0, 0.1), Eigen::Vector3d::UnitZ(), k1, Im1, It1, mm1);
    RefJoint joint2 = revoluteZ(1, Eigen::Vector3d::Zero());
    joint2.R0 = Eigen::AngleAxisd(std::acos(0.0), Eigen::Vector3d::UnitX()).toRotationMatrix();
    joint2.link_mass = m2;
    joint2.link_com = Eigen::Vector3d(l2, 0.0, 0.0);
    joint2.link_inertia = inertia(I2xx, I2yy, I2zz, 0.0, 0.0, 0.0);
    addRotor(joint2, -1, Eigen::Vector3d(d2, 0.0, h2), Eigen::Vector3d::UnitZ(), k2, Im2, It2, mm2);
    RefJoint joint3 = revoluteZ(2, Eigen::Vector3d(a2, 0.0, 0.0));
    joint3.link_mass = m3;
    joint3.link_com = Eigen::Vector3d(l3, 0.0, 0.0);
    joint3.link_inertia = inertia(I3xx, I3yy, I3zz, 0.0, 0.0, 0.0);
    addRotor(joint3, -1, Eigen::Vector3d(e3, 0.0, 0.0), Eigen::Vector3d::UnitX(), k3, Im3, It3, mm3);
    robot.joints = {joint1, joint2, joint3};
  }

  Eigen::MatrixXd completeMassMatrix(const Eigen::VectorXd& q) const {
    const double s2 = std::sin(q(1)), c2 = std::cos(q(1)), c3 = std::cos(q(2));
    const double s23 = std::sin(q(1) + q(2)), c23 = std::cos(q(1) + q(2));
    Eigen::Matrix3d B;
    B(0, 0) = I1zz + m1 * (r1x * r1x + r1y * r1y) + k1 * k1 * Im1                     // link 1, rotor 1
              + m2 * l2 * l2 * c2 * c2 + I2xx * s2 * s2 + I2yy * c2 * c2              // link 2
              + m3 * std::pow(a2 * c2 + l3 * c23, 2) + I3xx * s23 * s23 + I3yy * c23 * c23  // link 3
              + mm2 * d2 * d2 + Im2                                                   // rotor 2
              + mm3 * e3 * e3 * c2 * c2 + Im3 * s2 * s2 + It3 * c2 * c2;              // rotor 3
    B(1, 1) = m2 * l2 * l2 + I2zz + m3 * (a2 * a2 + l3 * l3 + 2 * a2 * l3 * c3) + I3zz + k2 * k2 * Im2 +
              mm3 * e3 * e3 + It3;
    B(2, 2) = m3 * l3 * l3 + I3zz + k3 * k3 * Im3;
    B(0, 1) = B(1, 0) = k2 * Im2;
    B(0, 2) = B(2, 0) = k3 * Im3 * s2;
    B(1, 2) = B(2, 1) = m3 * (l3 * l3 + a2 * l3 * c3) + I3zz;
    return B;
  }
};

TEST(ReferenceElbow, MassMatrixAndGravityMatchHandDerivation) {
  Elbow elbow;
  const Eigen::VectorXd q = vector3(0.4, -0.8, 1.3);
  const Eigen::MatrixXd B = elbow.completeMassMatrix(q);
  EXPECT_TRUE(near(massMatrix(elbow.robot, q, RefMode::Complete), B, 1e-14));
  // Only the paper's b12 = k_r2 I_m2 and b13 = k_r3 s2 I_m3 separate the usual model.
  Eigen::MatrixXd coupling = Eigen::MatrixXd::Zero(3, 3);
  coupling(0, 1) = coupling(1, 0) = elbow.k2 * elbow.Im2;
  coupling(0, 2) = coupling(2, 0) = elbow.k3 * elbow.Im3 * std::sin(q(1));
  EXPECT_TRUE(near(massMatrix(elbow.robot, q, RefMode::Approximate), B - coupling, 1e-14));

  const double c2 = std::cos(q(1)), c23 = std::cos(q(1) + q(2));
  const Eigen::VectorXd g =
      kGravity * vector3(0.0, (elbow.m2 * elbow.l2 + elbow.m3 * elbow.a2 + elbow.mm3 * elbow.e3) * c2 +
                                  elbow.m3 * elbow.l3 * c23,
                         elbow.m3 * elbow.l3 * c23);
  EXPECT_TRUE(near(gravityVector(elbow.robot, q), g, 1e-14));
}

TEST(ReferenceElbow, RotorCouplingCoriolisTerms) {
  // From the Christoffel symbols of the coupling matrix above, with
  // D = d(b13)/dq2 = k_r3 I_m3 c2: the 0.5 k_r3 c2 pi_9 terms of the paper's h12, h13,
  // h31, h32, plus their counterparts -D/2 qd3 in h21 and -D/2 qd1 in h23.
  Elbow elbow;
  const Eigen::VectorXd q = vector3(-0.2, 0.6, 2.0), qd = vector3(1.5, -0.7, 2.2);
  const double D = elbow.k3 * elbow.Im3 * std::cos(q(1));
  Eigen::MatrixXd expected(3, 3);
  expected << 0.0, D / 2 * qd(2), D / 2 * qd(1),
              -D / 2 * qd(2), 0.0, -D / 2 * qd(0),
              D / 2 * qd(1), D / 2 * qd(0), 0.0;
  const Eigen::MatrixXd difference = coriolisMatrix(elbow.robot, q, qd, RefMode::Complete) -
                                     coriolisMatrix(elbow.robot, q, qd, RefMode::Approximate);
  EXPECT_TRUE(near(difference, expected, 1e-15));
}

// ---------------------------------------------------------------------------
// Random robots.

RandomRobotOptions optionsFor(int seed) {
  RandomRobotOptions opt;
  opt.dof = 1 + seed % 12;
  opt.tree = seed % 2 == 1;
  opt.prismatic_probability = seed % 3 == 0 ? 0.0 : 0.3;
  opt.random_gravity = seed % 4 == 0;
  return opt;
}

constexpr int kRandomRobots = 48;

template <class Check>
void forRandomRobots(Check check) {
  for (int seed = 0; seed < kRandomRobots; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    std::mt19937 rng(static_cast<unsigned>(seed));
    const RandomRobotOptions opt = optionsFor(seed);
    const RefRobot robot = randomRobot(rng, opt);
    check(robot, rng, opt.dof);
  }
}

TEST(ReferenceRandom, DirectKineticEnergyEqualsQuadraticForm) {
  forRandomRobots([](const RefRobot& robot, std::mt19937& rng, int n) {
    const Eigen::VectorXd q = randomVector(rng, n, 3.0), qd = randomVector(rng, n, 2.0);
    for (RefMode mode : kAllModes) {
      SCOPED_TRACE(modeName(mode));
      const double quadratic = kineticEnergy(robot, q, qd, mode);
      EXPECT_NEAR(kineticEnergyFromBodyVelocities(robot, q, qd, mode), quadratic, 1e-12 * std::max(1.0, quadratic));
    }
  });
}

TEST(ReferenceRandom, MassMatrixSymmetricPositiveDefinite) {
  forRandomRobots([](const RefRobot& robot, std::mt19937& rng, int n) {
    const Eigen::VectorXd q = randomVector(rng, n, 3.0);
    for (RefMode mode : kAllModes) {
      SCOPED_TRACE(modeName(mode));
      const Eigen::MatrixXd B = massMatrix(robot, q, mode);
      EXPECT_TRUE(B == B.transpose());
      const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(B);
      const double smallest = eigen.eigenvalues().minCoeff(), largest = eigen.eigenvalues().maxCoeff();
      EXPECT_GT(smallest, 0.0);
      EXPECT_LT(largest / smallest, 1e8) << "badly conditioned random robot";
    }
  });
}

TEST(ReferenceRandom, GravityIsGradientOfPotentialEnergy) {
  using ADScalar = Eigen::AutoDiffScalar<Eigen::VectorXd>;
  forRandomRobots([](const RefRobot& robot, std::mt19937& rng, int n) {
    const Eigen::VectorXd q = randomVector(rng, n, 3.0);
    Eigen::Matrix<ADScalar, Eigen::Dynamic, 1> q_ad(n);
    for (int k = 0; k < n; ++k) q_ad(k) = ADScalar(q(k), n, k);
    const ADScalar U = potentialEnergy(robot, q_ad);
    EXPECT_NEAR(U.value(), potentialEnergy(robot, q), 1e-13 * std::max(1.0, std::abs(U.value())));
    Eigen::VectorXd gradient = Eigen::VectorXd::Zero(n);
    if (U.derivatives().size() == n) gradient = U.derivatives();
    EXPECT_TRUE(near(gravityVector(robot, q), gradient, 1e-13));
  });
}

// Central difference of B along qd: dB/dt = sum_k dB/dq_k qd_k.
Eigen::MatrixXd massMatrixRateByDifferences(const RefRobot& robot, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                            RefMode mode) {
  const double step = 1e-5;
  const Eigen::VectorXd forward = q + step * qd, backward = q - step * qd;
  return (massMatrix(robot, forward, mode) - massMatrix(robot, backward, mode)) / (2 * step);
}

TEST(ReferenceRandom, MassMatrixRateMinusTwiceCoriolisIsSkewSymmetric) {
  forRandomRobots([](const RefRobot& robot, std::mt19937& rng, int n) {
    const Eigen::VectorXd q = randomVector(rng, n, 3.0), qd = randomVector(rng, n, 2.0);
    for (RefMode mode : kAllModes) {
      SCOPED_TRACE(modeName(mode));
      const std::vector<Eigen::MatrixXd> dB = massMatrixPartials(robot, q, mode);
      Eigen::MatrixXd rate = Eigen::MatrixXd::Zero(n, n);
      for (int k = 0; k < n; ++k) rate += dB[static_cast<std::size_t>(k)] * qd(k);
      EXPECT_TRUE(near(rate, massMatrixRateByDifferences(robot, q, qd, mode), 1e-7));
      const Eigen::MatrixXd N = rate - 2 * coriolisMatrix(robot, q, qd, mode);
      EXPECT_TRUE(near(N + N.transpose(), Eigen::MatrixXd::Zero(n, n), 1e-12));
    }
  });
}

// Lagrange's equation (4) with tau = 0, qdd = 0 and no gravity reads
// C qd = dB/dt qd - dT/dq. Here dT/dq is a central difference of the kinetic energy
// summed body by body (a route that never forms B), and dB/dt a difference of B.
TEST(ReferenceRandom, CoriolisForcesSatisfyLagrangeEquation) {
  forRandomRobots([](const RefRobot& robot, std::mt19937& rng, int n) {
    const Eigen::VectorXd q = randomVector(rng, n, 3.0), qd = randomVector(rng, n, 2.0);
    const double step = 1e-5;
    for (RefMode mode : kAllModes) {
      SCOPED_TRACE(modeName(mode));
      Eigen::VectorXd energy_gradient(n);
      for (int k = 0; k < n; ++k) {
        const Eigen::VectorXd forward = q + step * Eigen::VectorXd::Unit(n, k);
        const Eigen::VectorXd backward = q - step * Eigen::VectorXd::Unit(n, k);
        energy_gradient(k) = (kineticEnergyFromBodyVelocities(robot, forward, qd, mode) -
                              kineticEnergyFromBodyVelocities(robot, backward, qd, mode)) /
                             (2 * step);
      }
      const Eigen::VectorXd expected = massMatrixRateByDifferences(robot, q, qd, mode) * qd - energy_gradient;
      EXPECT_TRUE(near(coriolisVector(robot, q, qd, mode), expected, 1e-7));
    }
  });
}

// Power balance: d(T + U)/dt = qd^T tau along q(t) with acceleration qdd.
TEST(ReferenceRandom, InverseDynamicsBalancesPower) {
  forRandomRobots([](const RefRobot& robot, std::mt19937& rng, int n) {
    const Eigen::VectorXd q = randomVector(rng, n, 3.0), qd = randomVector(rng, n, 2.0),
                          qdd = randomVector(rng, n, 4.0);
    const double step = 1e-5;
    for (RefMode mode : kAllModes) {
      SCOPED_TRACE(modeName(mode));
      const auto energy = [&](double t) {
        const Eigen::VectorXd q_t = q + t * qd + 0.5 * t * t * qdd, qd_t = qd + t * qdd;
        return kineticEnergyFromBodyVelocities(robot, q_t, qd_t, mode) + potentialEnergy(robot, q_t);
      };
      const double power = (energy(step) - energy(-step)) / (2 * step);
      const Eigen::VectorXd tau = inverseDynamics(robot, q, qd, qdd, mode);
      EXPECT_NEAR(qd.dot(tau), power, 1e-7 * std::max(1.0, qd.cwiseAbs().dot(tau.cwiseAbs())));
    }
  });
}

// Without axial rotor inertia the spin carries no energy: the three modes coincide.
TEST(ReferenceRandom, ModesAgreeWithoutAxialRotorInertia) {
  forRandomRobots([](const RefRobot& random, std::mt19937& rng, int n) {
    RefRobot robot = random;
    for (RefJoint& joint : robot.joints) joint.rotor_axial = 0.0;
    const Eigen::VectorXd q = randomVector(rng, n, 3.0), qd = randomVector(rng, n, 2.0),
                          qdd = randomVector(rng, n, 4.0);
    const Eigen::VectorXd tau = inverseDynamics(robot, q, qd, qdd, RefMode::Complete);
    const Eigen::MatrixXd B = massMatrix(robot, q, RefMode::Complete);
    for (RefMode mode : {RefMode::Approximate, RefMode::Rigid}) {
      SCOPED_TRACE(modeName(mode));
      EXPECT_TRUE(near(massMatrix(robot, q, mode), B, 1e-14));
      EXPECT_TRUE(near(inverseDynamics(robot, q, qd, qdd, mode), tau, 1e-13));
    }
  });
}

// Approximate B = rigid B + diag(k_r,i^2 I_m,i).
TEST(ReferenceRandom, ApproximateIsRigidPlusReflectedInertia) {
  forRandomRobots([](const RefRobot& robot, std::mt19937& rng, int n) {
    const Eigen::VectorXd q = randomVector(rng, n, 3.0);
    Eigen::VectorXd reflected = Eigen::VectorXd::Zero(n);
    for (int i = 0; i < n; ++i) {
      const RefJoint& joint = robot.joints[static_cast<std::size_t>(i)];
      if (joint.has_rotor) reflected(i) = joint.gear_ratio * joint.gear_ratio * joint.rotor_axial;
    }
    const Eigen::MatrixXd expected = massMatrix(robot, q, RefMode::Rigid) + Eigen::MatrixXd(reflected.asDiagonal());
    EXPECT_TRUE(near(massMatrix(robot, q, RefMode::Approximate), expected, 1e-14));
  });
}

// Complete - Approximate is the last term of eq (23): for rotor i alone,
// k_r,i qd_i I_m,i z_m,i^T omega_M, so B gains k_r,i I_m,i z_m,i^T omega_M(e_j) in
// entries (i, j) and (j, i), and nothing outside row and column i. omega_M(e_j), the
// mount's angular velocity when only joint j moves at unit rate, is taken from
// differentiating the mount's pose, not from a Jacobian.
TEST(ReferenceRandom, CompleteMinusApproximateIsRotorLinkCoupling) {
  using TimeScalar = Eigen::AutoDiffScalar<Eigen::Matrix<double, 1, 1>>;
  forRandomRobots([](const RefRobot& random, std::mt19937& rng, int n) {
    const Eigen::VectorXd q = randomVector(rng, n, 3.0);
    for (int i = 0; i < n; ++i) {
      const RefJoint& driven = random.joints[static_cast<std::size_t>(i)];
      if (!driven.has_rotor) continue;
      SCOPED_TRACE("rotor " + std::to_string(i + 1));
      RefRobot robot = random;
      for (int r = 0; r < n; ++r) {
        if (r != i) robot.joints[static_cast<std::size_t>(r)].rotor_axial = 0.0;
      }
      const int mount = rotorMountLink(driven);
      Eigen::MatrixXd expected = Eigen::MatrixXd::Zero(n, n);
      for (int j = 0; j < n; ++j) {
        Eigen::Matrix<TimeScalar, Eigen::Dynamic, 1> q_t(n);
        for (int k = 0; k < n; ++k) q_t(k) = TimeScalar(q(k), Eigen::Matrix<double, 1, 1>(k == j ? 1.0 : 0.0));
        const auto T = linkTransforms(robot, q_t);
        const Eigen::Vector3d omega_mount = detail::angularVelocity(detail::rotationOf(T[mount]));
        const Eigen::Matrix3d R_mount = detail::rotationOf(T[mount]).unaryExpr([](const TimeScalar& x) {
          return x.value();
        });
        const double coupling = driven.gear_ratio * driven.rotor_axial * (R_mount * driven.rotor_axis).dot(omega_mount);
        expected(i, j) += coupling;
        expected(j, i) += coupling;
      }
      const Eigen::MatrixXd complete = massMatrix(robot, q, RefMode::Complete);
      const Eigen::MatrixXd difference = complete - massMatrix(robot, q, RefMode::Approximate);
      // The difference cancels entries as large as k_r^2 I_m: tolerance relative to B.
      EXPECT_TRUE(near(difference, expected, 1e-14 * complete.cwiseAbs().maxCoeff()));
    }
  });
}

TEST(ReferenceInput, RejectsInvalidRobotsAndSizes) {
  Pendulum p;
  EXPECT_THROW(massMatrix(p.robot, vector2(0.0, 0.0), RefMode::Complete), std::invalid_argument);
  RefRobot bad_parent = p.robot;
  bad_parent.joints[0].parent = 1;
  EXPECT_THROW(gravityVector(bad_parent, vector1(0.0)), std::invalid_argument);
  RefRobot bad_axis = p.robot;
  bad_axis.joints[0].axis = Eigen::Vector3d(0.0, 0.0, 2.0);
  EXPECT_THROW(potentialEnergy(bad_axis, vector1(0.0)), std::invalid_argument);
  RefRobot bad_mount = p.robot;
  addRotor(bad_mount.joints[0], 2, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 1.0, 1e-4, 1e-4, 0.1);
  EXPECT_THROW(massMatrix(bad_mount, vector1(0.0), RefMode::Complete), std::invalid_argument);
  std::mt19937 rng(1);
  RandomRobotOptions options;
  options.dof = 13;
  EXPECT_THROW(randomRobot(rng, options), std::invalid_argument);
}

// ---------------------------------------------------------------------------
// Floating base (robot_description.hpp): joint 1 a free-flyer, v the trunk's body twist.

Eigen::Matrix3d skewMatrix(const Eigen::Vector3d& w) {
  Eigen::Matrix3d W;
  W << 0.0, -w.z(), w.y(), w.z(), 0.0, -w.x(), -w.y(), w.x(), 0.0;
  return W;
}

// ad_v of the twist v = [linear; angular] (its first six entries): [[w x, v_lin x], [0, w x]].
Eigen::Matrix<double, 6, 6> twistCross(const Eigen::VectorXd& v) {
  Eigen::Matrix<double, 6, 6> ad = Eigen::Matrix<double, 6, 6>::Zero();
  ad.topLeftCorner<3, 3>() = skewMatrix(v.segment<3>(3));
  ad.topRightCorner<3, 3>() = skewMatrix(v.segment<3>(0));
  ad.bottomRightCorner<3, 3>() = skewMatrix(v.segment<3>(3));
  return ad;
}

// The trunk's rotation from q[3..7) by Eigen, not by the oracle's formula.
Eigen::Matrix3d trunkRotation(const Eigen::VectorXd& q) {
  return Eigen::Quaterniond(q(6), q(3), q(4), q(5)).toRotationMatrix();
}

RandomRobotOptions floatingOptionsFor(int seed) {
  RandomRobotOptions opt;
  opt.floating_base = true;
  opt.dof = 3 + seed % 6;  // 3..8 links, the trunk included
  opt.tree = seed % 2 == 1;
  opt.prismatic_probability = seed % 3 == 0 ? 0.0 : 0.3;
  opt.random_gravity = seed % 4 != 1;
  return opt;
}

constexpr int kFloatingRobots = 20;

template <class Check>
void forFloatingRobots(Check check) {
  for (int seed = 0; seed < kFloatingRobots; ++seed) {
    SCOPED_TRACE("floating seed " + std::to_string(seed));
    std::mt19937 rng(static_cast<unsigned>(1000 + seed));
    const RefRobot robot = randomRobot(rng, floatingOptionsFor(seed));
    check(robot, rng);
  }
}

// One free rigid body (n = 1): B = [[m I, -m [c]], [m [c], I_c - m [c]^2]] in the body frame,
// tau = B a + v x* (B v) + g, and Pinocchio's single-body C = 1/2 (B ad_v - ad_v^T B) + 1/2 H,
// H u = u x* (B v) = -ad_u^T B v, with c the centre of mass in the body frame.
TEST(ReferenceFloating, FreeBodyClosedForm) {
  RefRobot robot;
  robot.floating_base = true;
  robot.gravity = Eigen::Vector3d(0.3, -1.2, -9.7);
  RefJoint trunk;
  trunk.link_mass = 7.0;
  trunk.link_com = Eigen::Vector3d(0.1, -0.2, 0.15);
  trunk.link_inertia = inertia(0.3, 0.4, 0.5, 0.02, -0.03, 0.01);
  robot.joints = {trunk};
  ASSERT_EQ(configurationSize(robot), 7);
  ASSERT_EQ(velocitySize(robot), 6);
  const double m = trunk.link_mass;
  const Eigen::Vector3d c = trunk.link_com;
  Eigen::VectorXd q(7);
  q << 0.4, -1.1, 2.0, Eigen::Vector4d(0.3, -0.5, 0.6, 0.2).normalized();
  Eigen::VectorXd v(6), a(6);
  v << 0.7, -0.4, 1.3, -1.5, 0.8, 2.1;
  a << -0.6, 1.9, 0.2, 0.9, -2.4, 0.5;
  const Eigen::Matrix3d R = trunkRotation(q);
  const Eigen::Vector3d p = q.head<3>();

  Eigen::MatrixXd B(6, 6);
  B << m * Eigen::Matrix3d::Identity(), -m * skewMatrix(c), m * skewMatrix(c),
      trunk.link_inertia - m * skewMatrix(c) * skewMatrix(c);
  Eigen::VectorXd g(6);
  g << -m * R.transpose() * robot.gravity, -m * c.cross(R.transpose() * robot.gravity);
  const Eigen::VectorXd h = B * v;
  const Eigen::Matrix<double, 6, 6> ad = twistCross(v);
  Eigen::MatrixXd H(6, 6);
  for (int k = 0; k < 6; ++k) H.col(k) = -twistCross(Eigen::VectorXd::Unit(6, k)).transpose() * h;
  const Eigen::MatrixXd C = 0.5 * (B * ad - ad.transpose() * B) + 0.5 * H;
  const Eigen::VectorXd tau = B * a - ad.transpose() * h + g;

  for (RefMode mode : kAllModes) {
    SCOPED_TRACE(modeName(mode));
    EXPECT_TRUE(near(massMatrix(robot, q, mode), B, 1e-14));
    EXPECT_TRUE(near(coriolisMatrix(robot, q, v, mode), C, 1e-13));
    EXPECT_TRUE(near(inverseDynamics(robot, q, v, a, mode), tau, 1e-13));
    EXPECT_NEAR(kineticEnergy(robot, q, v, mode), 0.5 * v.dot(h), 1e-13);
    EXPECT_NEAR(kineticEnergyFromBodyVelocities(robot, q, v, mode), 0.5 * v.dot(h), 1e-13);
    const Eigen::Vector3d centre_velocity = v.head<3>() + v.tail<3>().cross(c);  // body frame
    const Eigen::Vector3d linear = R * (m * centre_velocity);
    const Eigen::Vector3d angular =
        p.cross(linear) + R * (m * c.cross(centre_velocity) + trunk.link_inertia * v.tail<3>());
    Eigen::VectorXd expected_momentum(6);
    expected_momentum << linear, angular;
    EXPECT_TRUE(near(momentum(robot, q, v, mode), expected_momentum, 1e-13));
  }
  EXPECT_TRUE(near(gravityVector(robot, q), g, 1e-14));
  EXPECT_NEAR(potentialEnergy(robot, q), -m * robot.gravity.dot(p + R * c), 1e-12);
  const auto T = linkTransforms(robot, q);
  EXPECT_TRUE(near(T[1].topLeftCorner<3, 3>(), R, 1e-15));
  EXPECT_TRUE(near(T[1].topRightCorner<3, 1>(), p, 1e-15));
}

// The local chart: integrate() against the poses of the oracle's chart
// (detail::localLinkTransformsAt, through detail::exponentialSE3), against Eigen's
// angle-axis rotation, and V against a quadrature of int_0^1 Exp(s w) ds; Pinocchio's
// quaternion sign; and the claim that along q(t) = q0 (+) (t v + t^2/2 a) the trunk's body
// twist is v at t = 0 and its rate a (second-order AD in time), and by differences.
TEST(ReferenceFloating, IntegrateAndLocalCoordinates) {
  forFloatingRobots([](const RefRobot& robot, std::mt19937& rng) {
    const int n = static_cast<int>(robot.joints.size()), nv = velocitySize(robot);
    const Eigen::VectorXd q0 = randomConfiguration(rng, robot, 2.0);
    for (double scale : {1.5, 1e-4}) {
      const Eigen::VectorXd delta = randomVector(rng, nv, scale);
      const Eigen::VectorXd q1 = integrate(robot, q0, delta);
      ASSERT_EQ(q1.size(), configurationSize(robot));
      EXPECT_NEAR(q1.segment<4>(3).norm(), 1.0, 1e-14);
      const Eigen::Vector3d w = delta.segment<3>(3);
      const Eigen::Matrix3d step = Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix();
      EXPECT_TRUE(near(trunkRotation(q1), trunkRotation(q0) * step, 1e-14));
      // V(w) rho = int_0^1 Exp(s w) rho ds, Simpson's rule on 400 intervals.
      Eigen::Vector3d integral = Eigen::Vector3d::Zero();
      const int intervals = 400;
      for (int k = 0; k <= intervals; ++k) {
        const double s = static_cast<double>(k) / intervals;
        const double weight = k == 0 || k == intervals ? 1.0 : (k % 2 == 1 ? 4.0 : 2.0);
        integral += weight * (Eigen::AngleAxisd(s * w.norm(), w.normalized()) * delta.head<3>());
      }
      integral /= 3.0 * intervals;
      EXPECT_TRUE(near(q1.head<3>(), q0.head<3>() + trunkRotation(q0) * integral, 1e-11));
      EXPECT_TRUE(near(q1.tail(n - 1), q0.tail(n - 1) + delta.tail(n - 1), 1e-15));
      const auto T_integrated = linkTransforms(robot, q1);
      const auto T_local = detail::localLinkTransformsAt(robot, q0, delta);
      for (int i = 0; i <= n; ++i) EXPECT_TRUE(near(T_integrated[i], T_local[i], 1e-13)) << "link " << i;
    }
    EXPECT_TRUE(integrate(robot, q0, Eigen::VectorXd::Zero(nv)) == q0);
    // A turn by more than pi: the quaternion keeps a non-negative dot product with q0's.
    Eigen::VectorXd turn = Eigen::VectorXd::Zero(nv);
    turn.segment<3>(3) = 4.0 * detail::randomUnitVector(rng);
    const Eigen::VectorXd turned = integrate(robot, q0, turn);
    EXPECT_GE(turned.segment<4>(3).dot(q0.segment<4>(3)), 0.0);
    EXPECT_TRUE(near(trunkRotation(turned),
                     trunkRotation(q0) * Eigen::AngleAxisd(4.0, turn.segment<3>(3) / 4.0).toRotationMatrix(), 1e-14));

    const Eigen::VectorXd v = randomVector(rng, nv, 2.0), a = randomVector(rng, nv, 4.0);
    const Eigen::Matrix<detail::TimeScalar, 6, 1> trunk_twist =
        detail::bodyMotionsAlongCurve(robot, q0, v, a, RefMode::Complete).trunk_twist;
    Eigen::VectorXd twist(6), twist_rate(6);
    for (int k = 0; k < 6; ++k) {
      twist(k) = trunk_twist(k).value();
      twist_rate(k) = trunk_twist(k).derivatives()(0);
    }
    EXPECT_TRUE(near(twist, v.head<6>(), 1e-14));
    EXPECT_TRUE(near(twist_rate, a.head<6>(), 1e-13));
    // The same by differences of integrate(): R^T dp/dt and vee(R^T dR/dt) at t = 0.
    const double step = 1e-6;
    const Eigen::VectorXd forward = integrate(robot, q0, step * v), backward = integrate(robot, q0, -step * v);
    const Eigen::Matrix3d R0 = trunkRotation(q0);
    EXPECT_TRUE(near(R0.transpose() * (forward.head<3>() - backward.head<3>()) / (2 * step), v.head<3>(), 1e-8));
    const Eigen::Matrix3d W = R0.transpose() * (trunkRotation(forward) - trunkRotation(backward)) / (2 * step);
    EXPECT_TRUE(near(Eigen::Vector3d(W(2, 1), W(0, 2), W(1, 0)), v.segment<3>(3), 1e-8));
  });
}

// B symmetric positive definite (condition below 1e9 on these random robots), and ½ vᵀ B v
// the kinetic energy, by the oracle's route and from the bodies' velocities, in every mode.
void expectMassMatrixIsKineticEnergy(const RefRobot& robot, std::mt19937& rng) {
  const int nv = velocitySize(robot);
  const Eigen::VectorXd q = randomConfiguration(rng, robot, 2.0), v = randomVector(rng, nv, 2.0);
  for (RefMode mode : kAllModes) {
    SCOPED_TRACE(modeName(mode));
    const Eigen::MatrixXd B = massMatrix(robot, q, mode);
    ASSERT_EQ(B.rows(), nv);
    EXPECT_TRUE(B == B.transpose());
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(B);
    const double smallest = eigen.eigenvalues().minCoeff(), largest = eigen.eigenvalues().maxCoeff();
    EXPECT_GT(smallest, 0.0);
    EXPECT_LT(largest / smallest, 1e9) << "badly conditioned random robot";
    const double quadratic = 0.5 * v.dot(B * v);
    EXPECT_NEAR(kineticEnergy(robot, q, v, mode), quadratic, 1e-13 * std::max(1.0, quadratic));
    EXPECT_NEAR(kineticEnergyFromBodyVelocities(robot, q, v, mode), quadratic, 1e-12 * std::max(1.0, quadratic));
  }
}

TEST(ReferenceFloating, MassMatrixSymmetricPositiveDefiniteEqualsBodyKineticEnergy) {
  forFloatingRobots(expectMassMatrixIsKineticEnergy);
}

// B and g from the free-flyer's geometric Jacobian columns (detail::pointJacobian: the body
// twist's definition, [R_1, -[c - p_1] R_1; 0, R_1], no exponential, no differentiation)
// against the oracle's local route.
TEST(ReferenceFloating, MassMatrixAndGravityMatchGeometricJacobians) {
  forFloatingRobots([](const RefRobot& robot, std::mt19937& rng) {
    const Eigen::VectorXd q = randomConfiguration(rng, robot, 2.0);
    EXPECT_TRUE(near(gravityVector(robot, q), detail::geometricGravityVectorAt(robot, q), 1e-12));
    for (RefMode mode : kAllModes) {
      SCOPED_TRACE(modeName(mode));
      EXPECT_TRUE(near(massMatrix(robot, q, mode), detail::geometricMassMatrixAt(robot, q, mode), 1e-12));
    }
  });
}

// B_phi(phi) from the chart's Jacobians (chain rule through the exponential's closed form)
// against Jacobians from automatic differentiation of the poses, away from phi = 0 (both
// branches of the exponential's coefficients) and at 0.
TEST(ReferenceFloating, ChartJacobiansMatchDifferentiatedPoses) {
  forFloatingRobots([](const RefRobot& robot, std::mt19937& rng) {
    const int nv = velocitySize(robot);
    const Eigen::VectorXd q = randomConfiguration(rng, robot, 2.0);
    for (double scale : {1.5, 0.1, 1e-3, 0.0}) {
      SCOPED_TRACE("phi scale " + std::to_string(scale));
      const Eigen::VectorXd phi = randomVector(rng, nv, scale);
      for (RefMode mode : kAllModes) {
        SCOPED_TRACE(modeName(mode));
        EXPECT_TRUE(near(detail::localMassMatrixAt(robot, q, phi, mode),
                         detail::localMassMatrixFromPoseDerivativesAt(robot, q, phi, mode), 1e-12));
      }
    }
  });
}

// The AD of massMatrixPartials against central differences of B_phi in the chart at q0.
TEST(ReferenceFloating, MassMatrixPartialsMatchDifferencesInLocalCoordinates) {
  forFloatingRobots([](const RefRobot& robot, std::mt19937& rng) {
    const int nv = velocitySize(robot);
    const Eigen::VectorXd q = randomConfiguration(rng, robot, 2.0);
    const RefMode mode = kAllModes[rng() % 3];
    SCOPED_TRACE(modeName(mode));
    const std::vector<Eigen::MatrixXd> dB = massMatrixPartials(robot, q, mode);
    ASSERT_EQ(static_cast<int>(dB.size()), nv);
    const double step = 1e-5;
    for (int k = 0; k < nv; ++k) {
      const Eigen::VectorXd e = step * Eigen::VectorXd::Unit(nv, k);
      const Eigen::MatrixXd difference =
          (detail::localMassMatrixAt(robot, q, e, mode) - detail::localMassMatrixAt(robot, q, -e, mode)) /
          (2 * step);
      EXPECT_TRUE(near(dB[static_cast<std::size_t>(k)], difference, 1e-7)) << "phi_" << k;
    }
  });
}

// dB/dt at q along v: d/dt B(q (+) t v) at t = 0, by central differences (step 1e-5).
Eigen::MatrixXd massMatrixRate(const RefRobot& robot, const Eigen::VectorXd& q, const Eigen::VectorXd& v, RefMode mode) {
  const double step = 1e-5;
  return (massMatrix(robot, integrate(robot, q, step * v), mode) - massMatrix(robot, integrate(robot, q, -step * v), mode)) /
         (2 * step);
}

// dB/dt - 2C skew-symmetric with dB/dt = d/dt B(q0 (+) t v) by central differences, for
// C = C_phi + 1/2 B Lambda; C v = C_phi v; and the other sign, C_phi - 1/2 B Lambda, fails.
TEST(ReferenceFloating, MassMatrixRateMinusTwiceCoriolisIsSkewSymmetric) {
  forFloatingRobots([](const RefRobot& robot, std::mt19937& rng) {
    const int nv = velocitySize(robot);
    const Eigen::VectorXd q = randomConfiguration(rng, robot, 2.0), v = randomVector(rng, nv, 2.0);
    for (RefMode mode : kAllModes) {
      SCOPED_TRACE(modeName(mode));
      const Eigen::MatrixXd rate = massMatrixRate(robot, q, v, mode);
      const Eigen::MatrixXd B = massMatrix(robot, q, mode), C = coriolisMatrix(robot, q, v, mode);
      const double scale = std::max(1.0, rate.cwiseAbs().maxCoeff() + 2 * C.cwiseAbs().maxCoeff());
      const Eigen::MatrixXd N = rate - 2 * C;
      EXPECT_TRUE(near(N + N.transpose(), Eigen::MatrixXd::Zero(nv, nv), 1e-8 * scale));
      // C_phi, the Christoffel matrix in phi.
      const std::vector<Eigen::MatrixXd> dB = massMatrixPartials(robot, q, mode);
      Eigen::MatrixXd C_phi = Eigen::MatrixXd::Zero(nv, nv);
      for (int i = 0; i < nv; ++i)
        for (int j = 0; j < nv; ++j)
          for (int k = 0; k < nv; ++k)
            C_phi(i, j) += 0.5 * (dB[k](i, j) + dB[j](i, k) - dB[i](j, k)) * v(k);
      Eigen::MatrixXd Lambda = Eigen::MatrixXd::Zero(nv, nv);
      Lambda.topLeftCorner<6, 6>() = twistCross(v);
      EXPECT_TRUE(near(C, C_phi + 0.5 * B * Lambda, 1e-13));
      EXPECT_TRUE(near(C * v, C_phi * v, 1e-12));
      const Eigen::MatrixXd N_wrong = rate - 2 * (C_phi - 0.5 * B * Lambda);
      EXPECT_GT((N_wrong + N_wrong.transpose()).cwiseAbs().maxCoeff(), 1e-3 * scale);
      // In phi itself the classical identity holds: dB_phi/dt - 2 C_phi skew.
      Eigen::MatrixXd rate_phi = Eigen::MatrixXd::Zero(nv, nv);
      for (int k = 0; k < nv; ++k) rate_phi += dB[static_cast<std::size_t>(k)] * v(k);
      const Eigen::MatrixXd N_phi = rate_phi - 2 * C_phi;
      EXPECT_TRUE(near(N_phi + N_phi.transpose(), Eigen::MatrixXd::Zero(nv, nv), 1e-12 * scale));
    }
  });
}

Eigen::Vector3d valueOf(const Eigen::Matrix<detail::TimeScalar, 3, 1>& x) {
  return x.unaryExpr([](const detail::TimeScalar& y) { return y.value(); });
}
Eigen::Vector3d rateOf(const Eigen::Matrix<detail::TimeScalar, 3, 1>& x) {
  return x.unaryExpr([](const detail::TimeScalar& y) { return y.derivatives()(0); });
}

// A second route to tau: the principle of virtual power with each body's momentum rates,
//   tau_k = sum_b (m_b c_b'' - m_b g_0) . dc_b/dv_k + d/dt(I_b omega_b) . domega_b/dv_k
//           (+ I_m k_r d(k_r qd_i)/dt for k = i in Approximate mode),
// the rates by AD in time along q0 (+) (t v + t^2/2 a), the virtual velocities by AD along
// q0 (+) t e_k. Then the free-flyer rows' meaning: the total linear momentum's rate is
// R tau_lin + m g_0, the angular momentum's about the world origin is
// R tau_ang + p x R tau_lin + sum_b c_b x m_b g_0, and momentum() is the momentum at t = 0:
// sums over the moving bodies, a rotor on link 0 (the world) being the world's.
TEST(ReferenceFloating, InverseDynamicsEqualsVirtualPowerOfMomentumRates) {
  forFloatingRobots([](const RefRobot& robot, std::mt19937& rng) {
    const int nv = velocitySize(robot);
    const Eigen::VectorXd q = randomConfiguration(rng, robot, 2.0), v = randomVector(rng, nv, 2.0),
                          a = randomVector(rng, nv, 4.0);
    const Eigen::Matrix3d R = trunkRotation(q);
    const Eigen::Vector3d p = q.head<3>(), g0 = robot.gravity;
    for (RefMode mode : kAllModes) {
      SCOPED_TRACE(modeName(mode));
      const auto motion = detail::bodyMotionsAlongCurve(robot, q, v, a, mode).bodies;
      std::vector<std::vector<detail::BodyMotion<double>>> virtual_motion;
      for (int k = 0; k < nv; ++k) {
        virtual_motion.push_back(detail::bodyMotionsAt(robot, q, Eigen::VectorXd::Unit(nv, k), mode));
      }
      Eigen::VectorXd tau = Eigen::VectorXd::Zero(nv);
      Eigen::Vector3d linear = Eigen::Vector3d::Zero(), angular = Eigen::Vector3d::Zero();
      Eigen::Vector3d linear_rate = Eigen::Vector3d::Zero(), angular_rate = Eigen::Vector3d::Zero();
      Eigen::Vector3d gravity_moment = Eigen::Vector3d::Zero();
      double total_mass = 0.0;
      for (std::size_t b = 0; b < motion.size(); ++b) {
        const auto& body = motion[b];
        const Eigen::Vector3d c = valueOf(body.center), c_dot = valueOf(body.velocity), c_ddot = rateOf(body.velocity);
        const Eigen::Matrix<detail::TimeScalar, 3, 1> spin_momentum = body.inertia * body.angular_velocity;
        const Eigen::Vector3d force = body.mass * (c_ddot - g0);
        const Eigen::Vector3d moment = rateOf(spin_momentum);  // d/dt (I omega), about the centre
        for (int k = 0; k < nv; ++k) {
          const auto& virtual_body = virtual_motion[static_cast<std::size_t>(k)][b];
          tau(k) += force.dot(virtual_body.velocity) + moment.dot(virtual_body.angular_velocity);
          if (!body.spin_row.empty() && mode == RefMode::Approximate) {
            tau(k) += body.axial_inertia * body.spin_rate.derivatives()(0) * virtual_body.spin_rate;
          }
        }
        if (body.link == 0) continue;
        total_mass += body.mass;
        linear += body.mass * c_dot;
        angular += c.cross(body.mass * c_dot) + valueOf(spin_momentum);
        linear_rate += body.mass * c_ddot;
        angular_rate += c.cross(body.mass * c_ddot) + moment;  // d/dt(c x m c') = c x m c''
        gravity_moment += c.cross(body.mass * g0);
      }
      const Eigen::VectorXd oracle = inverseDynamics(robot, q, v, a, mode);
      EXPECT_TRUE(near(tau, oracle, 1e-11));
      const Eigen::Vector3d force = R * oracle.head<3>(), moment = R * oracle.segment<3>(3);
      EXPECT_TRUE(near(linear_rate, force + total_mass * g0, 1e-11));
      EXPECT_TRUE(near(angular_rate, moment + p.cross(force) + gravity_moment, 1e-11));
      Eigen::VectorXd h(6);
      h << linear, angular;
      EXPECT_TRUE(near(momentum(robot, q, v, mode), h, 1e-13));
    }
  });
}

// The free-flyer rows of B v are the momentum in the trunk frame, about the trunk origin.
TEST(ReferenceFloating, MomentumMatchesMassMatrixRows) {
  forFloatingRobots([](const RefRobot& robot, std::mt19937& rng) {
    const int nv = velocitySize(robot);
    const Eigen::VectorXd q = randomConfiguration(rng, robot, 2.0), v = randomVector(rng, nv, 2.0);
    const Eigen::Matrix3d R = trunkRotation(q);
    for (RefMode mode : kAllModes) {
      SCOPED_TRACE(modeName(mode));
      const Eigen::VectorXd rows = (massMatrix(robot, q, mode) * v).head<6>();
      const Eigen::Matrix<double, 6, 1> h = momentum(robot, q, v, mode);
      EXPECT_TRUE(near(h.head<3>(), R * rows.head<3>(), 1e-12));
      EXPECT_TRUE(near(h.tail<3>(), R * rows.tail<3>() + q.head<3>().cross(h.head<3>()), 1e-12));
    }
  });
}

// Spin momentum: Complete - Rigid is sum over rotors of k_r,i qd_i I_m,i z_m,i (world; a
// rotor on link 0 is the world's); the locked modes agree. First a trunk with one hip motor
// on it, the trunk at rest.
TEST(ReferenceFloating, RotorSpinEntersAngularMomentum) {
  RefRobot robot;
  robot.floating_base = true;
  RefJoint trunk;
  trunk.link_mass = 12.0;
  trunk.link_com = Eigen::Vector3d(0.02, 0.0, 0.05);
  trunk.link_inertia = inertia(0.3, 0.5, 0.4, 0.0, 0.01, 0.0);
  RefJoint hip = revoluteZ(1, Eigen::Vector3d(0.2, 0.1, -0.1));
  hip.R0 = Eigen::AngleAxisd(0.4, Eigen::Vector3d(1.0, 2.0, -1.0).normalized()).toRotationMatrix();
  hip.link_mass = 2.0;
  hip.link_com = Eigen::Vector3d(0.0, 0.0, -0.2);
  hip.link_inertia = inertia(0.02, 0.02, 0.005, 0.0, 0.0, 0.0);
  const Eigen::Vector3d z_m = Eigen::Vector3d(0.2, -0.4, 1.0).normalized();
  const double k = -35.0, Im = 4e-4;
  addRotor(hip, 1, Eigen::Vector3d(0.15, 0.1, -0.05), z_m, k, Im, 3e-4, 0.6);
  robot.joints = {trunk, hip};
  Eigen::VectorXd q(8);
  q << 0.1, 0.2, 0.9, Eigen::Vector4d(-0.2, 0.4, 0.1, 0.85).normalized(), 0.7;
  Eigen::VectorXd v = Eigen::VectorXd::Zero(7);
  v(6) = 1.3;
  const Eigen::Vector3d spin = trunkRotation(q) * (k * v(6) * Im * z_m);
  const Eigen::Matrix<double, 6, 1> complete = momentum(robot, q, v, RefMode::Complete);
  const Eigen::Matrix<double, 6, 1> rigid = momentum(robot, q, v, RefMode::Rigid);
  EXPECT_TRUE(near(complete.head<3>(), rigid.head<3>(), 1e-15));
  EXPECT_TRUE(near(complete.tail<3>() - rigid.tail<3>(), spin, 1e-15));
  EXPECT_GT(spin.norm(), 1e-2);
  EXPECT_TRUE(near(momentum(robot, q, v, RefMode::Approximate), rigid, 1e-15));

  forFloatingRobots([](const RefRobot& random, std::mt19937& rng) {
    const int nv = velocitySize(random);
    const Eigen::VectorXd q = randomConfiguration(rng, random, 2.0), v = randomVector(rng, nv, 2.0);
    const auto T = linkTransforms(random, q);
    Eigen::Vector3d spin = Eigen::Vector3d::Zero();
    for (int i = 2; i <= static_cast<int>(random.joints.size()); ++i) {
      const RefJoint& joint = random.joints[static_cast<std::size_t>(i - 1)];
      if (!joint.has_rotor || rotorMountLink(joint) == 0) continue;
      const Eigen::Matrix3d R_mount = T[rotorMountLink(joint)].topLeftCorner<3, 3>();
      spin += joint.gear_ratio * v(velocityIndex(random, i)) * joint.rotor_axial * (R_mount * joint.rotor_axis);
    }
    const Eigen::Matrix<double, 6, 1> complete = momentum(random, q, v, RefMode::Complete);
    const Eigen::Matrix<double, 6, 1> rigid = momentum(random, q, v, RefMode::Rigid);
    EXPECT_TRUE(near(complete.head<3>(), rigid.head<3>(), 1e-13));
    EXPECT_TRUE(near(complete.tail<3>() - rigid.tail<3>(), spin, 1e-12));
    EXPECT_TRUE(near(momentum(random, q, v, RefMode::Approximate), rigid, 1e-15));
  });
}

// With the trunk at rest the joint block is the fixed-base model of the same robot with the
// trunk welded where it is (joint 1 a revolute joint at 0 whose R0, p0 are the trunk's
// pose): B, C, g, tau of joints 2..n from the original fixed-base functions.
TEST(ReferenceFloating, JointBlockMatchesWeldedTrunk) {
  forFloatingRobots([](const RefRobot& robot, std::mt19937& rng) {
    const int n = static_cast<int>(robot.joints.size()), nv = velocitySize(robot);
    const Eigen::VectorXd q = randomConfiguration(rng, robot, 2.0);
    Eigen::VectorXd v = randomVector(rng, nv, 2.0), a = randomVector(rng, nv, 4.0);
    v.head<6>().setZero();
    a.head<6>().setZero();
    RefRobot welded = robot;
    welded.floating_base = false;
    welded.joints[0].prismatic = false;
    welded.joints[0].parent = 0;
    welded.joints[0].axis = Eigen::Vector3d::UnitZ();
    welded.joints[0].R0 = trunkRotation(q);
    welded.joints[0].p0 = q.head<3>();
    Eigen::VectorXd q_w(n), v_w(n), a_w(n);
    q_w << 0.0, q.tail(n - 1);
    v_w << 0.0, v.tail(n - 1);
    a_w << 0.0, a.tail(n - 1);
    const int m = n - 1;
    for (RefMode mode : kAllModes) {
      SCOPED_TRACE(modeName(mode));
      EXPECT_TRUE(near(massMatrix(robot, q, mode).bottomRightCorner(m, m),
                       massMatrix(welded, q_w, mode).bottomRightCorner(m, m), 1e-12));
      EXPECT_TRUE(near(coriolisMatrix(robot, q, v, mode).bottomRightCorner(m, m),
                       coriolisMatrix(welded, q_w, v_w, mode).bottomRightCorner(m, m), 1e-11));
      EXPECT_TRUE(near(inverseDynamics(robot, q, v, a, mode).tail(m),
                       inverseDynamics(welded, q_w, v_w, a_w, mode).tail(m), 1e-11));
      EXPECT_NEAR(kineticEnergy(robot, q, v, mode), kineticEnergy(welded, q_w, v_w, mode),
                  1e-12 * std::max(1.0, kineticEnergy(welded, q_w, v_w, mode)));
    }
    EXPECT_TRUE(near(gravityVector(robot, q).tail(m), gravityVector(welded, q_w).tail(m), 1e-12));
    EXPECT_NEAR(potentialEnergy(robot, q), potentialEnergy(welded, q_w), 1e-11);
  });
}

// A fixed base keeps the original functions; the local-coordinate route they would take with
// q(phi) = q0 + phi gives the same numbers; integrate adds.
TEST(ReferenceFloating, FixedBaseLocalRouteMatchesOriginalFunctions) {
  for (int seed = 0; seed < 24; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    std::mt19937 rng(static_cast<unsigned>(seed));
    const RandomRobotOptions opt = optionsFor(seed);
    const RefRobot robot = randomRobot(rng, opt);
    const int n = opt.dof;
    ASSERT_EQ(configurationSize(robot), n);
    ASSERT_EQ(velocitySize(robot), n);
    const Eigen::VectorXd q = randomConfiguration(rng, robot, 3.0), qd = randomVector(rng, n, 2.0);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
    EXPECT_TRUE(integrate(robot, q, qd) == q + qd);
    EXPECT_TRUE(near(detail::localGravityVectorAt(robot, q, zero), gravityVector(robot, q), 1e-13));
    const auto T = linkTransforms(robot, q), T_local = detail::localLinkTransformsAt(robot, q, zero);
    for (int i = 0; i <= n; ++i) EXPECT_TRUE(T[i] == T_local[i]) << "link " << i;
    for (RefMode mode : kAllModes) {
      SCOPED_TRACE(modeName(mode));
      EXPECT_TRUE(near(detail::localMassMatrixAt(robot, q, zero, mode), massMatrix(robot, q, mode), 1e-13));
      EXPECT_TRUE(near(detail::localMassMatrixFromPoseDerivativesAt(robot, q, zero, mode), massMatrix(robot, q, mode),
                       1e-13));
      const std::vector<Eigen::MatrixXd> local = detail::localMassMatrixPartialsAt(robot, q, mode);
      const std::vector<Eigen::MatrixXd> dB = massMatrixPartials(robot, q, mode);
      for (int k = 0; k < n; ++k) {
        EXPECT_TRUE(near(local[static_cast<std::size_t>(k)], dB[static_cast<std::size_t>(k)], 1e-12)) << "q_" << k;
      }
      double energy = 0.0;
      for (const auto& body : detail::bodyMotionsAt(robot, q, qd, mode)) {
        energy += 0.5 * body.mass * body.velocity.squaredNorm() +
                  0.5 * body.angular_velocity.dot(body.inertia * body.angular_velocity);
        if (!body.spin_row.empty() && mode == RefMode::Approximate) {
          energy += 0.5 * body.axial_inertia * body.spin_rate * body.spin_rate;
        }
      }
      const double reference = kineticEnergyFromBodyVelocities(robot, q, qd, mode);
      EXPECT_NEAR(energy, reference, 1e-13 * std::max(1.0, reference));
    }
  }
}

TEST(ReferenceFloating, RejectsInvalidInput) {
  std::mt19937 rng(7);
  RandomRobotOptions options;
  options.floating_base = true;
  options.dof = 4;
  const RefRobot robot = randomRobot(rng, options);
  const int nv = velocitySize(robot);
  Eigen::VectorXd q = randomConfiguration(rng, robot, 1.0);
  const Eigen::VectorXd v = Eigen::VectorXd::Zero(nv);
  EXPECT_NO_THROW(linkTransforms(robot, q));
  Eigen::VectorXd scaled = q;
  scaled.segment<4>(3) *= 1.0 + 1e-8;
  EXPECT_THROW(linkTransforms(robot, scaled), std::invalid_argument);
  EXPECT_THROW(massMatrix(robot, scaled, RefMode::Complete), std::invalid_argument);
  EXPECT_THROW(integrate(robot, scaled, v), std::invalid_argument);
  scaled.segment<4>(3) = q.segment<4>(3) * (1.0 + 1e-10);
  EXPECT_NO_THROW(linkTransforms(robot, scaled));
  EXPECT_THROW(massMatrix(robot, q.head(nv), RefMode::Complete), std::invalid_argument);
  EXPECT_THROW(coriolisMatrix(robot, q, q, RefMode::Complete), std::invalid_argument);
  EXPECT_THROW(integrate(robot, q, q), std::invalid_argument);
  RefRobot rotor_on_free_flyer = robot;
  addRotor(rotor_on_free_flyer.joints[0], 1, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 1.0, 1e-4, 1e-4, 0.1);
  EXPECT_THROW(gravityVector(rotor_on_free_flyer, q), std::invalid_argument);
  RefRobot on_world = robot;
  on_world.joints[1].parent = 0;
  EXPECT_THROW(potentialEnergy(on_world, q), std::invalid_argument);
  options.dof = 13;
  EXPECT_THROW(randomRobot(rng, options), std::invalid_argument);
}

// ---------------------------------------------------------------------------
// Coupled rotors (RefRobot::rotors) and mimic joints (RefJoint::mimic).

// The test's own expansion of the mimic joints, from the joints' fields (each chain followed
// joint by joint, not through mimicSource): the robot with every joint independent, its
// configuration q_all(q), and M = d q_all / d q on velocities.
struct FullJointSpace {
  RefRobot all;
  Eigen::VectorXd q_all;
  Eigen::MatrixXd M;
};

// Row of joint i (first..n) in the velocities of the robot with every joint independent.
int fullVelocityRow(const RefRobot& robot, int i) { return robot.floating_base ? i + 4 : i - 1; }

FullJointSpace fullJointSpace(const RefRobot& robot, const Eigen::VectorXd& q) {
  const int n = static_cast<int>(robot.joints.size()), first = robot.floating_base ? 2 : 1;
  const int trunk_q = robot.floating_base ? 7 : 0, trunk_v = robot.floating_base ? 6 : 0;
  std::vector<int> column(static_cast<std::size_t>(n + 1), -1);
  int independent = 0;
  for (int i = first; i <= n; ++i) {
    if (robot.joints[static_cast<std::size_t>(i - 1)].mimic == 0) column[static_cast<std::size_t>(i)] = independent++;
  }
  const int nv = trunk_v + independent;
  FullJointSpace f;
  f.all = robot;
  for (RefJoint& joint : f.all.joints) joint.mimic = 0;
  f.q_all.resize(trunk_q + n - first + 1);
  f.M = Eigen::MatrixXd::Zero(trunk_v + n - first + 1, nv);
  if (robot.floating_base) {
    f.q_all.head<7>() = q.head<7>();
    f.M.topLeftCorner<6, 6>().setIdentity();
  }
  // q_i and dq_i/dv: an independent joint's own, or m (q_s, dq_s/dv) + (c, 0).
  const auto joint = [&](int i, auto& self) -> std::pair<double, Eigen::VectorXd> {
    const RefJoint& j = robot.joints[static_cast<std::size_t>(i - 1)];
    if (j.mimic == 0) {
      const int k = column[static_cast<std::size_t>(i)];
      return {q(trunk_q + k), Eigen::VectorXd::Unit(nv, trunk_v + k)};
    }
    const auto [value, rate] = self(j.mimic, self);
    return {j.mimic_multiplier * value + j.mimic_offset, j.mimic_multiplier * rate};
  };
  for (int i = first; i <= n; ++i) {
    const auto [value, rate] = joint(i, joint);
    f.q_all(trunk_q + i - first) = value;
    f.M.row(fullVelocityRow(robot, i)) = rate.transpose();
  }
  return f;
}

// Gamma in v's columns, the rotors in allRotors' order: rotor r's row is the sum over its
// entries (j, gamma) of gamma dq_j/dv (row j of M).
Eigen::MatrixXd spinRows(const RefRobot& robot, const Eigen::MatrixXd& M) {
  const std::vector<RefRotor> rotors = allRotors(robot);
  Eigen::MatrixXd Gamma = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(rotors.size()), M.cols());
  for (std::size_t r = 0; r < rotors.size(); ++r) {
    for (const auto& [j, gamma] : rotors[r].coupling) {
      Gamma.row(static_cast<Eigen::Index>(r)) += gamma * M.row(fullVelocityRow(robot, j));
    }
  }
  return Gamma;
}

RandomRobotOptions coupledOptionsFor(int seed) {
  RandomRobotOptions opt;
  opt.floating_base = seed % 3 == 2;
  opt.dof = opt.floating_base ? 3 + seed % 6 : 2 + seed % 11;
  opt.tree = seed % 2 == 1;
  opt.prismatic_probability = seed % 5 == 0 ? 0.0 : 0.3;
  opt.random_gravity = seed % 4 != 1;
  opt.rotors = seed % 6 != 5;
  opt.coupled_rotor_probability = seed % 7 == 3 ? 0.0 : 0.5;
  opt.mimic_probability = seed % 4 == 0 ? 0.0 : 0.3;
  return opt;
}

constexpr int kCoupledRobots = 108;  // 72 fixed-base chains and trees, 36 floating

// The first `count` of them (every kind occurs in the first half).
template <class Check>
void forCoupledRobots(Check check, int count = kCoupledRobots) {
  for (int seed = 0; seed < count; ++seed) {
    SCOPED_TRACE("coupled seed " + std::to_string(seed));
    std::mt19937 rng(static_cast<unsigned>(2000 + seed));
    const RefRobot robot = randomRobot(rng, coupledOptionsFor(seed));
    check(robot, rng);
  }
}

// dT/dt at t = 0 along q0 (+) (t v + t^2/2 a), exactly: the kinetic energy summed body by
// body over motions that carry their time derivatives (detail::bodyMotionsAlongCurve).
double kineticEnergyRate(const RefRobot& robot, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                         const Eigen::VectorXd& a, RefMode mode) {
  detail::TimeScalar energy(0.0);
  for (const auto& body : detail::bodyMotionsAlongCurve(robot, q, v, a, mode).bodies) {
    energy += 0.5 * body.mass * body.velocity.dot(body.velocity) +
              0.5 * body.angular_velocity.dot(body.inertia * body.angular_velocity);
    if (!body.spin_row.empty() && mode == RefMode::Approximate) {
      energy += 0.5 * body.axial_inertia * body.spin_rate * body.spin_rate;
    }
  }
  return energy.derivatives()(0);
}

TEST(ReferenceCoupled, MassMatrixSymmetricPositiveDefiniteEqualsBodyKineticEnergy) {
  forCoupledRobots(expectMassMatrixIsKineticEnergy);
}

// dB/dt by central differences along q (+) t v.
TEST(ReferenceCoupled, MassMatrixRateMinusTwiceCoriolisIsSkewSymmetric) {
  forCoupledRobots([](const RefRobot& robot, std::mt19937& rng) {
    const int nv = velocitySize(robot);
    const Eigen::VectorXd q = randomConfiguration(rng, robot, 2.0), v = randomVector(rng, nv, 2.0);
    for (RefMode mode : kAllModes) {
      SCOPED_TRACE(modeName(mode));
      const Eigen::MatrixXd rate = massMatrixRate(robot, q, v, mode);
      const Eigen::MatrixXd C = coriolisMatrix(robot, q, v, mode);
      const double scale = std::max(1.0, rate.cwiseAbs().maxCoeff() + 2 * C.cwiseAbs().maxCoeff());
      const Eigen::MatrixXd N = rate - 2 * C;
      EXPECT_TRUE(near(N + N.transpose(), Eigen::MatrixXd::Zero(nv, nv), 1e-8 * scale));
    }
  });
}

// Power balance: v^T (tau - g) = dT/dt along q0 (+) (t v + t^2/2 a), dT/dt from the bodies'
// motions (no B, no C).
TEST(ReferenceCoupled, InverseDynamicsBalancesPower) {
  forCoupledRobots([](const RefRobot& robot, std::mt19937& rng) {
    const int nv = velocitySize(robot);
    const Eigen::VectorXd q = randomConfiguration(rng, robot, 2.0), v = randomVector(rng, nv, 2.0),
                          a = randomVector(rng, nv, 4.0);
    const Eigen::VectorXd g = gravityVector(robot, q);
    for (RefMode mode : kAllModes) {
      SCOPED_TRACE(modeName(mode));
      const Eigen::VectorXd tau = inverseDynamics(robot, q, v, a, mode);
      const double power = v.dot(tau - g), scale = std::max(1.0, v.cwiseAbs().dot((tau - g).cwiseAbs()));
      EXPECT_NEAR(power, kineticEnergyRate(robot, q, v, a, mode), 1e-11 * scale);
    }
  });
}

// g = dU/dq: by automatic differentiation of U for a fixed base, by central differences of
// U(q (+) t e_k) for a floating one.
TEST(ReferenceCoupled, GravityIsGradientOfPotentialEnergy) {
  using ADScalar = Eigen::AutoDiffScalar<Eigen::VectorXd>;
  forCoupledRobots([](const RefRobot& robot, std::mt19937& rng) {
    const int nq = configurationSize(robot), nv = velocitySize(robot);
    const Eigen::VectorXd q = randomConfiguration(rng, robot, 2.0);
    Eigen::VectorXd gradient = Eigen::VectorXd::Zero(nv);
    if (robot.floating_base) {
      const double step = 1e-6;
      for (int k = 0; k < nv; ++k) {
        const Eigen::VectorXd e = step * Eigen::VectorXd::Unit(nv, k);
        gradient(k) =
            (potentialEnergy(robot, integrate(robot, q, e)) - potentialEnergy(robot, integrate(robot, q, -e))) /
            (2 * step);
      }
      EXPECT_TRUE(near(gravityVector(robot, q), gradient, 1e-7));
      return;
    }
    Eigen::Matrix<ADScalar, Eigen::Dynamic, 1> q_ad(nq);
    for (int k = 0; k < nq; ++k) q_ad(k) = ADScalar(q(k), nq, k);
    const ADScalar U = potentialEnergy(robot, q_ad);
    EXPECT_NEAR(U.value(), potentialEnergy(robot, q), 1e-13 * std::max(1.0, std::abs(U.value())));
    if (U.derivatives().size() == nq) gradient = U.derivatives();
    EXPECT_TRUE(near(gravityVector(robot, q), gradient, 1e-13));
  });
}

// Approximate B = rigid B + Gamma^T diag(I_m) Gamma, the full matrix (Gamma in v's columns).
TEST(ReferenceCoupled, ApproximateIsRigidPlusReflectedInertiaOfTheCouplingRows) {
  forCoupledRobots([](const RefRobot& robot, std::mt19937& rng) {
    const Eigen::VectorXd q = randomConfiguration(rng, robot, 2.0);
    const Eigen::MatrixXd Gamma = spinRows(robot, fullJointSpace(robot, q).M);
    Eigen::VectorXd axial(Gamma.rows());
    const std::vector<RefRotor> rotors = allRotors(robot);
    for (std::size_t r = 0; r < rotors.size(); ++r) axial(static_cast<Eigen::Index>(r)) = rotors[r].axial;
    const Eigen::MatrixXd expected =
        massMatrix(robot, q, RefMode::Rigid) + Gamma.transpose() * axial.asDiagonal() * Gamma;
    EXPECT_TRUE(near(massMatrix(robot, q, RefMode::Approximate), expected, 1e-13));
  });
}

// Complete - Approximate is the rotor-link interaction of eq (23) with coupling rows:
// sum_r I_m,r thetad_r z_r^T omega_M, i.e. I_m,r (gamma_r w_r^T + w_r gamma_r^T) with
// w_r,k = z_r^T omega_M(e_k). omega_M(e_k) is link M's angular velocity when v = e_k, from
// differentiating its pose (detail::bodyMotionsAt lists the links first, link M at M - 1).
TEST(ReferenceCoupled, CompleteMinusApproximateIsRotorLinkCoupling) {
  forCoupledRobots([](const RefRobot& robot, std::mt19937& rng) {
    const int nv = velocitySize(robot);
    const Eigen::VectorXd q = randomConfiguration(rng, robot, 2.0);
    const Eigen::MatrixXd Gamma = spinRows(robot, fullJointSpace(robot, q).M);
    const auto T = linkTransforms(robot, q);
    std::vector<std::vector<detail::BodyMotion<double>>> unit_motions;
    for (int k = 0; k < nv; ++k) {
      unit_motions.push_back(detail::bodyMotionsAt(robot, q, Eigen::VectorXd::Unit(nv, k), RefMode::Rigid));
    }
    const std::vector<RefRotor> rotors = allRotors(robot);
    Eigen::MatrixXd expected = Eigen::MatrixXd::Zero(nv, nv);
    for (std::size_t r = 0; r < rotors.size(); ++r) {
      const RefRotor& rotor = rotors[r];
      if (rotor.mount == 0) continue;  // the world does not turn
      const Eigen::Vector3d z = T[static_cast<std::size_t>(rotor.mount)].topLeftCorner<3, 3>() * rotor.axis;
      Eigen::VectorXd w(nv);
      for (int k = 0; k < nv; ++k) {
        const auto& mount = unit_motions[static_cast<std::size_t>(k)][static_cast<std::size_t>(rotor.mount - 1)];
        w(k) = z.dot(mount.angular_velocity);
      }
      const Eigen::VectorXd gamma = Gamma.row(static_cast<Eigen::Index>(r)).transpose();
      expected += rotor.axial * (gamma * w.transpose() + w * gamma.transpose());
    }
    const Eigen::MatrixXd complete = massMatrix(robot, q, RefMode::Complete);
    const Eigen::MatrixXd difference = complete - massMatrix(robot, q, RefMode::Approximate);
    EXPECT_TRUE(near(difference, expected, 1e-13 * complete.cwiseAbs().maxCoeff()));
  });
}

// A joint's own rotor and the same rotor written as a RefRotor with the one entry
// (i, k_r,i), after the coupled ones and in reverse joint order: only the order of the
// bodies' sums differs.
TEST(ReferenceCoupled, OneEntryRotorEqualsJointRotor) {
  forCoupledRobots([](const RefRobot& robot, std::mt19937& rng) {
    RefRobot moved = robot;
    for (int i = static_cast<int>(robot.joints.size()); i >= 1; --i) {
      RefJoint& joint = moved.joints[static_cast<std::size_t>(i - 1)];
      if (!joint.has_rotor) continue;
      moved.rotors.push_back(ownRotor(joint, i));
      joint.has_rotor = false;
    }
    const int nv = velocitySize(robot);
    const Eigen::VectorXd q = randomConfiguration(rng, robot, 2.0), v = randomVector(rng, nv, 2.0);
    EXPECT_TRUE(near(gravityVector(moved, q), gravityVector(robot, q), 1e-13));
    const double U = potentialEnergy(robot, q);
    EXPECT_NEAR(potentialEnergy(moved, q), U, 1e-13 * std::max(1.0, std::abs(U)));
    const RefMode drawn = kAllModes[rng() % 3];  // C, the costly one, in one mode per robot
    EXPECT_TRUE(near(coriolisMatrix(moved, q, v, drawn), coriolisMatrix(robot, q, v, drawn), 1e-13)) << modeName(drawn);
    for (RefMode mode : kAllModes) {
      SCOPED_TRACE(modeName(mode));
      EXPECT_TRUE(near(massMatrix(moved, q, mode), massMatrix(robot, q, mode), 1e-13));
      const double energy = kineticEnergyFromBodyVelocities(robot, q, v, mode);
      EXPECT_NEAR(kineticEnergyFromBodyVelocities(moved, q, v, mode), energy, 1e-13 * std::max(1.0, energy));
      EXPECT_TRUE(near(momentum(moved, q, v, mode), momentum(robot, q, v, mode), 1e-13));
    }
  });
}

// A differential on a planar two-link arm (revolute joints about parallel z axes, gravity
// along -y): rotors 1 and 2 with axes along z and the rows Gamma = [[a, b], [c, d]],
// theta_1 = a q1 + b q2, theta_2 = c q1 + d q2, mounted on the base or on link 1.
//   On the base: omega_r = thetad_r z, no rotor translates: B = B_arm + Gamma^T diag(I) Gamma in
//   Complete and Approximate (the locked rotor does not move), B_arm in Rigid; g is the arm's.
//   On link 1 at radius rho_r from joint 1's axis: v_r = qd1 z x r, omega_r = (qd1 + thetad_r) z,
//   T_r = 1/2 mm_r rho_r^2 qd1^2 + 1/2 I_r (qd1 + gamma_r . qd)^2, so with u_r = e1 + gamma_r,
//     Complete:    B = B_arm + sum_r (mm_r rho_r^2 e1 e1^T + I_r u_r u_r^T),
//     Approximate: B = B_arm + sum_r (mm_r rho_r^2 + I_r) e1 e1^T + Gamma^T diag(I) Gamma,
//     Rigid:       B = B_arm + sum_r (mm_r rho_r^2 + I_r) e1 e1^T,
//   and g_1 gains g mm_r (x_r c1 - y_r s1) (the centre (x_r, y_r) in frame 1 at height
//   x_r s1 + y_r c1). The transverse inertias never enter (omega_r is along z).
// Either way the rotor terms are constant: C is the arm's, h = -m2 a1 l2 s2,
// C = [[h qd2, h (qd1 + qd2)], [-h qd1, 0]].
TEST(ReferenceCoupledRotor, DifferentialClosedForm) {
  const double a1 = 0.6, l1 = 0.3, l2 = 0.25, m1 = 3.0, m2 = 2.0, I1 = 0.08, I2 = 0.05;
  const double a = 40.0, b = -25.0, c = 30.0, d = 35.0;
  const double Ir[2] = {3e-4, 2e-4}, mm[2] = {0.8, 1.1};
  const Eigen::Vector3d centre[2] = {Eigen::Vector3d(0.1, 0.05, 0.1), Eigen::Vector3d(-0.08, 0.12, -0.05)};
  for (int mount : {0, 1}) {
    SCOPED_TRACE("rotors on link " + std::to_string(mount));
    RefRobot robot;
    robot.gravity = Eigen::Vector3d(0.0, -kGravity, 0.0);
    RefJoint joint1 = revoluteZ(0, Eigen::Vector3d::Zero());
    joint1.link_mass = m1;
    joint1.link_com = Eigen::Vector3d(l1, 0.0, 0.0);
    joint1.link_inertia = inertia(0.02, 0.09, I1, 0.0, 0.01, -0.01);
    RefJoint joint2 = revoluteZ(1, Eigen::Vector3d(a1, 0.0, 0.0));
    joint2.link_mass = m2;
    joint2.link_com = Eigen::Vector3d(l2, 0.0, 0.0);
    joint2.link_inertia = inertia(0.01, 0.06, I2, 0.0, -0.01, 0.01);
    robot.joints = {joint1, joint2};
    const double rows[2][2] = {{a, b}, {c, d}};
    for (int r = 0; r < 2; ++r) {
      RefRotor rotor;
      rotor.mount = mount;
      rotor.center = centre[r];
      rotor.axis = Eigen::Vector3d::UnitZ();
      rotor.mass = mm[r];
      rotor.axial = Ir[r];
      rotor.transverse = 1.7 * Ir[r];
      rotor.coupling = {{1, rows[r][0]}, {2, rows[r][1]}};
      robot.rotors.push_back(rotor);
    }

    const double q1 = 0.3, q2 = -1.1, qd1 = 0.8, qd2 = -1.7;
    const double c1 = std::cos(q1), s1 = std::sin(q1), c2 = std::cos(q2), s2 = std::sin(q2), c12 = std::cos(q1 + q2);
    const Eigen::VectorXd q = vector2(q1, q2), qd = vector2(qd1, qd2), qdd = vector2(-0.5, 1.9);
    const double b11 = I1 + m1 * l1 * l1 + I2 + m2 * (a1 * a1 + l2 * l2 + 2 * a1 * l2 * c2);
    const double b12 = I2 + m2 * (l2 * l2 + a1 * l2 * c2);
    const Eigen::MatrixXd B_arm = matrix2(b11, b12, b12, I2 + m2 * l2 * l2);
    const Eigen::MatrixXd Gamma = matrix2(a, b, c, d);
    const Eigen::MatrixXd reflected = Gamma.transpose() * vector2(Ir[0], Ir[1]).asDiagonal() * Gamma;
    const Eigen::MatrixXd e1e1 = matrix2(1.0, 0.0, 0.0, 0.0);
    Eigen::MatrixXd complete = B_arm + reflected, approximate = B_arm + reflected, rigid = B_arm;
    Eigen::VectorXd g = kGravity * vector2((m1 * l1 + m2 * a1) * c1 + m2 * l2 * c12, m2 * l2 * c12);
    if (mount == 1) {
      complete = B_arm;
      for (int r = 0; r < 2; ++r) {
        const double rho2 = centre[r].head<2>().squaredNorm();
        const Eigen::Vector2d u(1.0 + rows[r][0], rows[r][1]);
        complete += mm[r] * rho2 * e1e1 + Ir[r] * u * u.transpose();
        rigid += (mm[r] * rho2 + Ir[r]) * e1e1;
        g(0) += kGravity * mm[r] * (centre[r].x() * c1 - centre[r].y() * s1);
      }
      approximate = rigid + reflected;
    }
    const double h = -m2 * a1 * l2 * s2;
    const Eigen::MatrixXd C = matrix2(h * qd2, h * (qd1 + qd2), -h * qd1, 0.0);
    const Eigen::MatrixXd expected[3] = {complete, approximate, rigid};
    for (int m = 0; m < 3; ++m) {
      const RefMode mode = kAllModes[m];
      SCOPED_TRACE(modeName(mode));
      const Eigen::MatrixXd& B = expected[m];
      EXPECT_TRUE(near(massMatrix(robot, q, mode), B, 1e-14));
      EXPECT_TRUE(near(coriolisMatrix(robot, q, qd, mode), C, 1e-13));
      EXPECT_TRUE(near(inverseDynamics(robot, q, qd, qdd, mode), B * qdd + C * qd + g, 1e-13));
      EXPECT_NEAR(kineticEnergyFromBodyVelocities(robot, q, qd, mode), 0.5 * qd.dot(B * qd), 1e-13);
    }
    EXPECT_TRUE(near(gravityVector(robot, q), g, 1e-14));
  }
}

// Two prismatic joints along x, joint 2 on link 1 and a mimic of joint 1: q2 = m q1 + c.
// Nothing turns; link 1 (and the rotor it carries) moves with qd1, link 2 with (1 + m) qd1.
// Rotor 2 (joint 2's own, on link 1, axis z, k rad/m) spins at k qd2 = k m qd1; a RefRotor
// on the base coupled to the mimic joint 2 with gamma spins at gamma m qd1. So
//   T = 1/2 [m1 + mr + m2 (1 + m)^2 + k^2 m^2 I_m + gamma^2 m^2 I_b] qd1^2   (Complete = Approximate),
//   Rigid drops the two spins; U = -g_0 . sum of mass times centre, g = -g_0x (m1 + mr + m2 (1 + m)),
//   C = 0, tau = B qdd + g; and the spin momentum k m qd1 I_m z (Complete) is the only angular
//   momentum Complete adds to Rigid (the rotor on the base is the world's).
TEST(ReferenceMimic, PrismaticPairClosedForm) {
  const double m1 = 2.5, m2 = 1.5, mr = 0.7, mb = 0.9, k = 300.0, Im = 5e-5, gamma = -120.0, Ib = 8e-5;
  const double mult = -1.6, offset = 0.35, d0 = 0.4;
  const Eigen::Vector3d com1(0.1, 0.2, -0.05), com2(0.3, -0.1, 0.02), e(0.05, 0.1, 0.0), base_centre(0.2, -0.3, 0.4);
  RefRobot robot;
  robot.gravity = Eigen::Vector3d(-3.0, -9.0, 1.5);
  RefJoint joint1;
  joint1.prismatic = true;
  joint1.axis = Eigen::Vector3d::UnitX();
  joint1.p0 = Eigen::Vector3d(0.0, 0.2, 0.0);
  joint1.link_mass = m1;
  joint1.link_com = com1;
  joint1.link_inertia = inertia(0.1, 0.2, 0.3, 0.01, 0.0, 0.02);
  RefJoint joint2 = joint1;
  joint2.parent = 1;
  joint2.p0 = Eigen::Vector3d(d0, 0.0, 0.1);
  joint2.link_mass = m2;
  joint2.link_com = com2;
  joint2.mimic = 1;
  joint2.mimic_multiplier = mult;
  joint2.mimic_offset = offset;
  addRotor(joint2, -1, e, Eigen::Vector3d::UnitZ(), k, Im, 7e-5, mr);
  robot.joints = {joint1, joint2};
  RefRotor base_rotor;
  base_rotor.center = base_centre;
  base_rotor.axis = Eigen::Vector3d(0.0, 0.6, 0.8);
  base_rotor.mass = mb;
  base_rotor.axial = Ib;
  base_rotor.transverse = 1e-4;
  base_rotor.coupling = {{2, gamma}};
  robot.rotors = {base_rotor};
  ASSERT_EQ(configurationSize(robot), 1);
  ASSERT_EQ(velocitySize(robot), 1);
  EXPECT_EQ(configurationIndex(robot, 2), 0);

  const double q1 = 0.45, qd1 = -1.3, qdd1 = 2.2;
  const double q2 = mult * q1 + offset;
  const Eigen::VectorXd q = vector1(q1), qd = vector1(qd1), qdd = vector1(qdd1);
  const double rigid = m1 + mr + m2 * (1 + mult) * (1 + mult);
  const double complete = rigid + k * k * mult * mult * Im + gamma * gamma * mult * mult * Ib;
  const Eigen::Vector3d origin1(q1, 0.2, 0.0), origin2 = origin1 + Eigen::Vector3d(d0 + q2, 0.0, 0.1);
  const double U =
      -robot.gravity.dot(m1 * (origin1 + com1) + mr * (origin1 + e) + m2 * (origin2 + com2) + mb * base_centre);
  const double g = -robot.gravity.x() * (m1 + mr + m2 * (1 + mult));
  EXPECT_NEAR(potentialEnergy(robot, q), U, 1e-14);
  EXPECT_TRUE(near(gravityVector(robot, q), vector1(g), 1e-14));
  const auto T = linkTransforms(robot, q);
  ASSERT_EQ(T.size(), 3u);
  EXPECT_TRUE(near(T[2].topRightCorner<3, 1>(), origin2, 1e-15));
  EXPECT_TRUE(near(T[2].topLeftCorner<3, 3>(), Eigen::Matrix3d::Identity(), 0.0));
  for (RefMode mode : kAllModes) {
    SCOPED_TRACE(modeName(mode));
    const double b = mode == RefMode::Rigid ? rigid : complete;
    EXPECT_TRUE(near(massMatrix(robot, q, mode), vector1(b), 1e-14));
    EXPECT_TRUE(near(coriolisMatrix(robot, q, qd, mode), vector1(0.0), 1e-14));
    EXPECT_TRUE(near(inverseDynamics(robot, q, qd, qdd, mode), vector1(b * qdd1 + g), 1e-14));
    EXPECT_NEAR(kineticEnergyFromBodyVelocities(robot, q, qd, mode), 0.5 * b * qd1 * qd1, 1e-14);
    const Eigen::Matrix<double, 6, 1> h = momentum(robot, q, qd, mode);
    EXPECT_TRUE(near(h.head<3>(), Eigen::Vector3d((m1 + mr + m2 * (1 + mult)) * qd1, 0.0, 0.0), 1e-14));
    const Eigen::Vector3d spin = mode == RefMode::Complete ? Eigen::Vector3d(0.0, 0.0, k * mult * qd1 * Im)
                                                           : Eigen::Vector3d::Zero();
    EXPECT_TRUE(near(h.tail<3>() - momentum(robot, q, qd, RefMode::Rigid).tail<3>(), spin, 1e-15));
  }
}

// Sizes, indices and final sources with a chain of mimics, fixed and floating.
TEST(ReferenceMimic, SizesIndicesAndChains) {
  RefRobot robot;
  robot.joints.resize(5);
  for (int i = 2; i <= 5; ++i) robot.joints[static_cast<std::size_t>(i - 1)].parent = i - 1;
  robot.joints[2].mimic = 1;  // q3 = 2 q1 + 0.5
  robot.joints[2].mimic_multiplier = 2.0;
  robot.joints[2].mimic_offset = 0.5;
  robot.joints[4].mimic = 3;  // q5 = -0.5 q3 + 0.1 = -q1 - 0.15
  robot.joints[4].mimic_multiplier = -0.5;
  robot.joints[4].mimic_offset = 0.1;
  EXPECT_EQ(configurationSize(robot), 3);
  EXPECT_EQ(velocitySize(robot), 3);
  const int fixed_indices[5] = {0, 1, 0, 2, 0};
  for (int i = 1; i <= 5; ++i) {
    EXPECT_EQ(configurationIndex(robot, i), fixed_indices[i - 1]) << "joint " << i;
    EXPECT_EQ(velocityIndex(robot, i), fixed_indices[i - 1]) << "joint " << i;
  }
  const MimicSource source = mimicSource(robot, 5);
  EXPECT_EQ(source.joint, 1);
  EXPECT_DOUBLE_EQ(source.multiplier, -1.0);
  EXPECT_DOUBLE_EQ(source.offset, 0.1 - 0.5 * 0.5);
  const Eigen::VectorXd q = vector3(0.7, -0.2, 1.1);
  const Eigen::VectorXd q_all = fullJointSpace(robot, q).q_all;
  EXPECT_TRUE(near(q_all, (Eigen::VectorXd(5) << 0.7, -0.2, 1.9, 1.1, -0.85).finished(), 1e-15));
  EXPECT_TRUE(near(detail::expandConfiguration(robot, detail::mimicExpansion(robot), q), q_all, 1e-15));

  robot.floating_base = true;
  robot.joints[2].mimic = 2;
  EXPECT_EQ(configurationSize(robot), 7 + 2);
  EXPECT_EQ(velocitySize(robot), 6 + 2);
  const int floating_q[4] = {7, 7, 8, 7}, floating_v[4] = {6, 6, 7, 6};  // joints 2..5
  for (int i = 2; i <= 5; ++i) {
    EXPECT_EQ(configurationIndex(robot, i), floating_q[i - 2]) << "joint " << i;
    EXPECT_EQ(velocityIndex(robot, i), floating_v[i - 2]) << "joint " << i;
  }
}

// On random robots: the oracle's mimic functions against the robot with every joint
// independent at the test's own expansion: B = M^T B_all M, g = M^T g_all, the Christoffel
// C = M^T C_all(M v) M (the oracle differentiates in the independent coordinates), tau =
// M^T tau_all, dB/dq_k = M^T (sum_l dB_all/dq_l M_lk) M for a fixed base, the energies,
// momentum and link poses, and integrate commuting with the expansion.
TEST(ReferenceMimic, ChainRuleThroughFullJointSpace) {
  int mimic_robots = 0;
  forCoupledRobots([&mimic_robots](const RefRobot& robot, std::mt19937& rng) {
    const int nv = velocitySize(robot);
    const Eigen::VectorXd q = randomConfiguration(rng, robot, 2.0), v = randomVector(rng, nv, 2.0),
                          a = randomVector(rng, nv, 4.0), delta = randomVector(rng, nv, 0.5);
    const FullJointSpace f = fullJointSpace(robot, q);
    const Eigen::MatrixXd& M = f.M;
    mimic_robots += M.rows() > M.cols();
    const Eigen::VectorXd v_all = M * v, a_all = M * a;
    EXPECT_TRUE(near(gravityVector(robot, q), M.transpose() * gravityVector(f.all, f.q_all), 1e-12));
    EXPECT_NEAR(potentialEnergy(robot, q), potentialEnergy(f.all, f.q_all), 1e-12);
    const auto T = linkTransforms(robot, q), T_all = linkTransforms(f.all, f.q_all);
    ASSERT_EQ(T.size(), robot.joints.size() + 1);
    for (std::size_t i = 0; i < T.size(); ++i) EXPECT_TRUE(near(T[i], T_all[i], 1e-14)) << "link " << i;
    EXPECT_TRUE(
        near(fullJointSpace(robot, integrate(robot, q, delta)).q_all, integrate(f.all, f.q_all, M * delta), 1e-14));
    for (RefMode mode : kAllModes) {
      SCOPED_TRACE(modeName(mode));
      EXPECT_TRUE(near(massMatrix(robot, q, mode), M.transpose() * massMatrix(f.all, f.q_all, mode) * M, 1e-12));
      const double energy = kineticEnergy(f.all, f.q_all, v_all, mode);
      EXPECT_NEAR(kineticEnergy(robot, q, v, mode), energy, 1e-12 * std::max(1.0, energy));
      EXPECT_NEAR(kineticEnergyFromBodyVelocities(robot, q, v, mode), energy, 1e-12 * std::max(1.0, energy));
      EXPECT_TRUE(near(momentum(robot, q, v, mode), momentum(f.all, f.q_all, v_all, mode), 1e-12));
    }
    // The costly ones, built on dB/dq, in one mode per robot.
    const RefMode mode = kAllModes[rng() % 3];
    SCOPED_TRACE(modeName(mode));
    EXPECT_TRUE(near(coriolisMatrix(robot, q, v, mode),
                     M.transpose() * coriolisMatrix(f.all, f.q_all, v_all, mode) * M, 1e-11));
    EXPECT_TRUE(near(inverseDynamics(robot, q, v, a, mode),
                     M.transpose() * inverseDynamics(f.all, f.q_all, v_all, a_all, mode), 1e-11));
    if (robot.floating_base) return;
    const std::vector<Eigen::MatrixXd> dB = massMatrixPartials(robot, q, mode);
    const std::vector<Eigen::MatrixXd> dB_all = massMatrixPartials(f.all, f.q_all, mode);
    for (int k = 0; k < nv; ++k) {
      Eigen::MatrixXd expected = Eigen::MatrixXd::Zero(M.rows(), M.rows());
      for (Eigen::Index l = 0; l < M.rows(); ++l) expected += dB_all[static_cast<std::size_t>(l)] * M(l, k);
      EXPECT_TRUE(near(dB[static_cast<std::size_t>(k)], M.transpose() * expected * M, 1e-11)) << "q_" << k;
    }
  }, kCoupledRobots / 2);
  EXPECT_GT(mimic_robots, kCoupledRobots / 6);
}

// A mimic with multiplier 1 and offset 0 of a welded-equivalent case: a new last joint n + 1
// copying joint i's placement and axis on i's parent, q_{n+1} = q_i, makes link n + 1 move
// as if welded to link i (`mimic`). `welded` is the same robot with joint n + 1 an
// independent joint on link i at the identity placement, to be held at q = 0 with no
// velocity. Link n + 1's own rotor (on i's parent, theta = k q_{n+1}) becomes there a
// RefRotor with the row (i, k), and a RefRotor on link n + 1 coupled to joint n + 1 one
// coupled to joint i.
struct WeldedPair {
  RefRobot mimic, welded;
};

WeldedPair unitMimicAndWeldedLink(const RefRobot& robot, int i, std::mt19937& rng) {
  const int n = static_cast<int>(robot.joints.size());
  const RefJoint& copied = robot.joints[static_cast<std::size_t>(i - 1)];
  RefJoint extra = copied;
  extra.has_rotor = false;
  extra.mimic = 0;
  extra.mimic_multiplier = 1.0;
  extra.mimic_offset = 0.0;
  detail::randomJointAndLink(rng, extra);  // a new link (its placement is overwritten below)
  RefRotor own;
  own.mount = copied.parent;
  own.center = detail::randomOffset(rng, 0.05, 0.3);
  own.axis = detail::randomUnitVector(rng);
  own.mass = 0.5;
  own.axial = 2e-4;
  own.transverse = 3e-4;
  const double k = -45.0, gamma = 30.0;
  RefRotor riding = own;
  riding.mount = n + 1;
  riding.axis = detail::randomUnitVector(rng);

  RefRobot mimic = robot, welded = robot;
  RefJoint& m = mimic.joints.emplace_back(extra);
  m.prismatic = copied.prismatic;
  m.parent = copied.parent;
  m.R0 = copied.R0;
  m.p0 = copied.p0;
  m.axis = copied.axis;
  m.mimic = i;
  addRotor(m, own.mount, own.center, own.axis, k, own.axial, own.transverse, own.mass);
  riding.coupling = {{n + 1, gamma}};
  mimic.rotors.push_back(riding);
  RefJoint& w = welded.joints.emplace_back(extra);
  w.prismatic = false;
  w.parent = i;
  w.R0 = Eigen::Matrix3d::Identity();
  w.p0 = Eigen::Vector3d::Zero();
  own.coupling = {{i, k}};
  riding.coupling = {{i, gamma}};
  welded.rotors.push_back(own);
  welded.rotors.push_back(riding);
  return {mimic, welded};
}

// The mimic robot of unitMimicAndWeldedLink gives the welded one's B, C, g, tau (their
// leading block), energies, momentum and poses.
TEST(ReferenceMimic, UnitMimicMatchesWeldedLink) {
  forCoupledRobots([](const RefRobot& robot, std::mt19937& rng) {
    const int n = static_cast<int>(robot.joints.size());
    const int i = std::uniform_int_distribution<int>(robot.floating_base ? 2 : 1, n)(rng);
    const WeldedPair pair = unitMimicAndWeldedLink(robot, i, rng);
    const RefRobot &mimic = pair.mimic, &welded = pair.welded;
    const int nv = velocitySize(mimic);
    ASSERT_EQ(velocitySize(welded), nv + 1);
    const Eigen::VectorXd q = randomConfiguration(rng, mimic, 2.0), v = randomVector(rng, nv, 2.0),
                          a = randomVector(rng, nv, 4.0);
    const auto held = [](const Eigen::VectorXd& x) { return (Eigen::VectorXd(x.size() + 1) << x, 0.0).finished(); };
    const Eigen::VectorXd q_w = held(q), v_w = held(v), a_w = held(a);
    EXPECT_TRUE(near(gravityVector(mimic, q), gravityVector(welded, q_w).head(nv), 1e-12));
    EXPECT_NEAR(potentialEnergy(mimic, q), potentialEnergy(welded, q_w), 1e-12);
    const auto T = linkTransforms(mimic, q), T_w = linkTransforms(welded, q_w);
    for (int link = 0; link <= n + 1; ++link) EXPECT_TRUE(near(T[link], T_w[link], 1e-14)) << "link " << link;
    for (RefMode mode : kAllModes) {
      SCOPED_TRACE(modeName(mode));
      EXPECT_TRUE(near(massMatrix(mimic, q, mode), massMatrix(welded, q_w, mode).topLeftCorner(nv, nv), 1e-12));
      const double energy = kineticEnergyFromBodyVelocities(welded, q_w, v_w, mode);
      EXPECT_NEAR(kineticEnergyFromBodyVelocities(mimic, q, v, mode), energy, 1e-12 * std::max(1.0, energy));
      EXPECT_TRUE(near(momentum(mimic, q, v, mode), momentum(welded, q_w, v_w, mode), 1e-12));
    }
    // The costly ones, built on dB/dq, in one mode per robot.
    const RefMode mode = kAllModes[rng() % 3];
    SCOPED_TRACE(modeName(mode));
    EXPECT_TRUE(near(coriolisMatrix(mimic, q, v, mode),
                     coriolisMatrix(welded, q_w, v_w, mode).topLeftCorner(nv, nv), 1e-11));
    EXPECT_TRUE(near(inverseDynamics(mimic, q, v, a, mode),
                     inverseDynamics(welded, q_w, v_w, a_w, mode).head(nv), 1e-11));
  }, kCoupledRobots / 2);
}

// std::invalid_argument whose message contains `expected`, from massMatrix.
::testing::AssertionResult rejected(const RefRobot& robot, const std::string& expected) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(configurationSize(robot));
  if (robot.floating_base) q(6) = 1.0;
  try {
    massMatrix(robot, q, RefMode::Complete);
  } catch (const std::invalid_argument& error) {
    if (std::string(error.what()).find(expected) != std::string::npos) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "message \"" << error.what() << "\" lacks \"" << expected << "\"";
  }
  return ::testing::AssertionFailure() << "accepted; expected \"" << expected << "\"";
}

TEST(ReferenceCoupledRotor, RejectsInvalidRotors) {
  for (bool floating : {false, true}) {
    SCOPED_TRACE(floating ? "floating" : "fixed");
    std::mt19937 rng(11);
    RandomRobotOptions options;
    options.dof = 4;
    options.floating_base = floating;
    RefRobot good = randomRobot(rng, options);
    RefRotor rotor;
    rotor.mount = 2;
    rotor.coupling = {{3, 10.0}, {4, -5.0}};
    good.rotors = {rotor};
    EXPECT_FALSE(rejected(good, ""));
    const auto with = [&good](auto change) {
      RefRobot bad = good;
      change(bad.rotors[0]);
      return bad;
    };
    EXPECT_TRUE(rejected(with([](RefRotor& r) { r.coupling[1].first = 0; }), "joint 0: the joint must be in 1..n"));
    EXPECT_TRUE(rejected(with([](RefRotor& r) { r.coupling[1].first = 5; }), "joint 5: the joint must be in 1..n"));
    EXPECT_TRUE(rejected(with([](RefRotor& r) { r.coupling.clear(); }), "rotors[0]: the coupling row is empty"));
    EXPECT_TRUE(
        rejected(with([](RefRotor& r) { r.axis = Eigen::Vector3d(0.0, 0.0, 1.1); }), "axis must be a unit vector"));
    EXPECT_TRUE(rejected(with([](RefRotor& r) { r.mount = -1; }), "mount must be a link in 0..n"));
    EXPECT_TRUE(rejected(with([](RefRotor& r) { r.mount = 5; }), "mount must be a link in 0..n"));
    EXPECT_TRUE(rejected(with([](RefRotor& r) { r.coupling[0].second = std::nan(""); }), "the ratio must be finite"));
    const bool free_flyer_rejected = static_cast<bool>(
        rejected(with([](RefRotor& r) { r.coupling[0].first = 1; }), "the free-flyer of a floating base cannot drive"));
    EXPECT_EQ(free_flyer_rejected, floating);
  }
}

TEST(ReferenceMimic, RejectsInvalidMimicJoints) {
  for (bool floating : {false, true}) {
    SCOPED_TRACE(floating ? "floating" : "fixed");
    std::mt19937 rng(12);
    RandomRobotOptions options;
    options.dof = 4;
    options.floating_base = floating;
    const RefRobot robot = randomRobot(rng, options);
    const auto with = [&robot](int joint, int source) {
      RefRobot changed = robot;
      changed.joints[static_cast<std::size_t>(joint - 1)].mimic = source;
      return changed;
    };
    EXPECT_FALSE(rejected(with(4, 3), ""));
    EXPECT_TRUE(rejected(with(3, 5), "joint 3: mimic source must be another joint, in 1..n"));
    EXPECT_TRUE(rejected(with(3, -1), "joint 3: mimic source must be another joint, in 1..n"));
    EXPECT_TRUE(rejected(with(3, 3), "joint 3: mimic source must be another joint, in 1..n"));
    RefRobot cycle = with(3, 4);
    cycle.joints[3].mimic = 3;
    EXPECT_TRUE(rejected(cycle, "a mimic cycle"));
    RefRobot infinite = with(4, 3);
    infinite.joints[3].mimic_multiplier = std::numeric_limits<double>::infinity();
    EXPECT_TRUE(rejected(infinite, "mimic_multiplier and mimic_offset must be finite"));
    const std::string free_flyer = "the free-flyer of a floating base cannot be a mimic ";
    EXPECT_EQ(static_cast<bool>(rejected(with(1, 2), "joint 1: " + free_flyer + "joint")), floating);
    EXPECT_EQ(static_cast<bool>(rejected(with(3, 1), "joint 3: " + free_flyer + "source")), floating);
    // The mimic joint has no coordinate: q with one entry per joint is refused.
    const RefRobot mimic = with(4, 3);
    Eigen::VectorXd q = Eigen::VectorXd::Zero(configurationSize(mimic) + 1);
    const Eigen::VectorXd v = Eigen::VectorXd::Zero(velocitySize(mimic));
    const Eigen::VectorXd too_long = Eigen::VectorXd::Zero(v.size() + 1);
    if (floating) q(6) = 1.0;
    EXPECT_THROW(massMatrix(mimic, q, RefMode::Complete), std::invalid_argument);
    EXPECT_THROW(linkTransforms(mimic, q), std::invalid_argument);
    q.conservativeResize(configurationSize(mimic));
    EXPECT_NO_THROW(coriolisMatrix(mimic, q, v, RefMode::Complete));
    EXPECT_THROW(coriolisMatrix(mimic, q, too_long, RefMode::Complete), std::invalid_argument);
    EXPECT_THROW(kineticEnergyFromBodyVelocities(mimic, q, too_long, RefMode::Complete), std::invalid_argument);
  }
}

// The options draw after all the others: the joints, links and joints' own rotors of a seed
// are those it draws with the options off (mimic fields aside); and every promised kind occurs:
// differentials (two entries over a joint and its child or sibling), belts (a mount above the
// first entry's parent), several rotors on one joint, mimic joints.
TEST(ReferenceGenerator, CoupledRotorsAndMimicJointsDrawnAfterEverythingElse) {
  int differentials = 0, belts = 0, several = 0, mimics = 0;
  for (int seed = 0; seed < kCoupledRobots; ++seed) {
    SCOPED_TRACE("coupled seed " + std::to_string(seed));
    const RandomRobotOptions opt = coupledOptionsFor(seed);
    RandomRobotOptions off = opt;
    off.coupled_rotor_probability = 0.0;
    off.mimic_probability = 0.0;
    std::mt19937 rng(static_cast<unsigned>(2000 + seed)), rng_off(static_cast<unsigned>(2000 + seed));
    const RefRobot robot = randomRobot(rng, opt), plain = randomRobot(rng_off, off);
    EXPECT_TRUE(plain.rotors.empty());
    ASSERT_EQ(robot.joints.size(), plain.joints.size());
    const int n = static_cast<int>(robot.joints.size());
    for (int i = 1; i <= n; ++i) {
      const RefJoint& a = robot.joints[static_cast<std::size_t>(i - 1)];
      const RefJoint& b = plain.joints[static_cast<std::size_t>(i - 1)];
      EXPECT_EQ(b.mimic, 0);
      mimics += a.mimic != 0;
      const bool same = a.prismatic == b.prismatic && a.parent == b.parent && a.R0 == b.R0 && a.p0 == b.p0 &&
                        a.axis == b.axis && a.link_mass == b.link_mass && a.link_com == b.link_com &&
                        a.link_inertia == b.link_inertia && a.has_rotor == b.has_rotor &&
                        a.gear_ratio == b.gear_ratio && a.rotor_axial == b.rotor_axial &&
                        a.rotor_transverse == b.rotor_transverse && a.rotor_mass == b.rotor_mass &&
                        a.rotor_mount == b.rotor_mount && a.rotor_center == b.rotor_center &&
                        a.rotor_axis == b.rotor_axis;
      EXPECT_TRUE(same) << "joint " << i;
    }
    const auto parent = [&robot](int link) { return robot.joints[static_cast<std::size_t>(link - 1)].parent; };
    std::vector<int> rotors_of_joint(static_cast<std::size_t>(n + 1), 0);
    for (const RefRotor& rotor : allRotors(robot)) {
      for (const auto& entry : rotor.coupling) ++rotors_of_joint[static_cast<std::size_t>(entry.first)];
    }
    for (int i = 1; i <= n; ++i) several += rotors_of_joint[static_cast<std::size_t>(i)] >= 2;
    for (const RefRotor& rotor : robot.rotors) {
      const int i = rotor.coupling[0].first;
      if (rotor.coupling.size() == 2) {
        const int j = rotor.coupling[1].first;
        differentials += parent(j) == i || parent(j) == parent(i);
      }
      for (int link = parent(i); link >= 1;) {
        link = parent(link);
        belts += link == rotor.mount;
      }
    }
  }
  EXPECT_GT(differentials, 10);
  EXPECT_GT(belts, 10);
  EXPECT_GT(several, 10);
  EXPECT_GT(mimics, 10);
}

}  // namespace selftest
}  // namespace geardyn_test

// Test oracle: the Lagrange model of a gear-driven robot, eqs (13)-(19) of
// Sciavicco, Siciliano, Villani, "On dynamic modelling of gear-driven rigid robot
// manipulators", generalised to trees and to rotors on any link.
//
// It shares no code with geardyn and uses no Newton-Euler recursion:
//  - link poses come from composing 4x4 homogeneous transforms from the base;
//  - velocities come from the geometric Jacobians of eqs (7)-(8) and (10)-(12),
//    built from the ancestor joints of each body (a tree, not "j <= i");
//  - B(q) is the sum of eq (14) over links and rotors, g(q) is eq (18);
//  - the Christoffel symbols of eq (17) use dB/dq computed exactly by forward-mode
//    automatic differentiation of B (Eigen::AutoDiffScalar), not by differences.
//
// Frame i has its origin on joint i's axis (robot_description.hpp), so the paper's
// z_{j-1}, p_{j-1} of eq (8) are written z_j, p_j here: the world axis of joint j
// and the world origin of frame j.
//
// This header holds the templated core (link poses, B, U, g for any scalar S: double
// and Eigen::AutoDiffScalar); tests include lagrange.hpp, whose double-precision
// functions lagrange.cpp compiles once, in the library geardyn_reference.
#pragma once

#include "lagrange.hpp"
#include "robot_description.hpp"

#include <Eigen/Dense>
#include <unsupported/Eigen/AutoDiff>

#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace geardyn_test {

namespace detail {

template <class S>
using Vector3 = Eigen::Matrix<S, 3, 1>;
template <class S>
using Matrix3 = Eigen::Matrix<S, 3, 3>;
template <class S>
using Transform = Eigen::Matrix<S, 4, 4>;
template <class S>
using VectorX = Eigen::Matrix<S, Eigen::Dynamic, 1>;
template <class S>
using MatrixX = Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>;
template <class S>
using Jacobian = Eigen::Matrix<S, 3, Eigen::Dynamic>;

// Derivatives of B with respect to q (eq 17).
using JointSpaceScalar = Eigen::AutoDiffScalar<Eigen::VectorXd>;
// Derivative along the motion q(t) = q + t qd, giving velocities at t = 0.
using TimeScalar = Eigen::AutoDiffScalar<Eigen::Matrix<double, 1, 1>>;

constexpr double kUnitTolerance = 1e-9;

inline void require(bool condition, const std::string& message) {
  if (!condition) throw std::invalid_argument("geardyn_test reference: " + message);
}

inline void checkRobot(const RefRobot& robot) {
  const int n = static_cast<int>(robot.joints.size());
  for (int i = 1; i <= n; ++i) {
    const RefJoint& joint = robot.joints[i - 1];
    const std::string name = "joint " + std::to_string(i);
    require(joint.parent >= 0 && joint.parent < i, name + ": parent must be in 0..i-1");
    require(std::abs(joint.axis.norm() - 1.0) < kUnitTolerance, name + ": axis must be a unit vector");
    require((joint.R0.transpose() * joint.R0 - Eigen::Matrix3d::Identity()).norm() < kUnitTolerance &&
                joint.R0.determinant() > 0.0,
            name + ": R0 must be a rotation matrix");
    if (joint.has_rotor) {
      require(joint.rotor_mount >= -1 && joint.rotor_mount <= n, name + ": rotor_mount must be -1 or in 0..n");
      require(std::abs(joint.rotor_axis.norm() - 1.0) < kUnitTolerance,
              name + ": rotor_axis must be a unit vector");
    }
  }
}

inline void checkSize(const char* what, Eigen::Index size, const RefRobot& robot) {
  require(size == static_cast<Eigen::Index>(robot.joints.size()),
          std::string(what) + " must have one entry per joint");
}

template <class S>
Matrix3<S> rotationOf(const Transform<S>& T) {
  return T.template block<3, 3>(0, 0);
}

template <class S>
Vector3<S> originOf(const Transform<S>& T) {
  return T.template block<3, 1>(0, 3);
}

// Rodrigues' formula: rotation by `angle` about the unit vector `axis`.
template <class S>
Matrix3<S> axisAngleRotation(const Eigen::Vector3d& axis, const S& angle) {
  using std::cos;
  using std::sin;
  const Vector3<S> a = axis.cast<S>();
  Matrix3<S> cross;
  cross << S(0), -a.z(), a.y(), a.z(), S(0), -a.x(), -a.y(), a.x(), S(0);
  const S c = cos(angle);
  const S s = sin(angle);
  return c * Matrix3<S>::Identity() + s * cross + (S(1) - c) * a * a.transpose();
}

// Homogeneous transform from the parent's frame to frame i at joint value q_i.
template <class S>
Transform<S> jointTransform(const RefJoint& joint, const S& q) {
  const Matrix3<S> R0 = joint.R0.cast<S>();
  const Vector3<S> p0 = joint.p0.cast<S>();
  Transform<S> T = Transform<S>::Identity();
  if (joint.prismatic) {
    T.template block<3, 3>(0, 0) = R0;
    T.template block<3, 1>(0, 3) = p0 + R0 * joint.axis.cast<S>() * q;
  } else {
    T.template block<3, 3>(0, 0) = R0 * axisAngleRotation(joint.axis, q);
    T.template block<3, 1>(0, 3) = p0;
  }
  return T;
}

// A rigid body of the model: link i, or the rotor of motor i riding on its mount.
// All quantities are in the world (base) frame.
template <class S>
struct Body {
  double mass = 0.0;
  int link = 0;                // link whose motion the body follows (a rotor: its mount)
  Vector3<S> center;           // centre of mass
  Matrix3<S> inertia;          // inertia about the centre of mass, R I R^T of eqs (5), (9)
  int spin_joint = -1;         // rotor of motor i: i-1 (column index); -1 for a link
  double gear_ratio = 0.0;     // k_r,i
  double axial_inertia = 0.0;  // I_m,i
  Vector3<S> spin_axis = Vector3<S>::Zero();  // z_m,i
};

template <class S>
std::vector<Body<S>> bodies(const RefRobot& robot, const std::vector<Transform<S>>& T) {
  std::vector<Body<S>> result;
  const int n = static_cast<int>(robot.joints.size());
  for (int i = 1; i <= n; ++i) {
    const RefJoint& joint = robot.joints[i - 1];
    const Matrix3<S> R = rotationOf(T[i]);
    Body<S> link;
    link.mass = joint.link_mass;
    link.link = i;
    link.center = originOf(T[i]) + R * joint.link_com.cast<S>();
    link.inertia = R * joint.link_inertia.cast<S>() * R.transpose();
    result.push_back(link);
  }
  for (int i = 1; i <= n; ++i) {
    const RefJoint& joint = robot.joints[i - 1];
    if (!joint.has_rotor) continue;
    const int mount = rotorMountLink(joint);
    const Matrix3<S> R = rotationOf(T[mount]);
    Body<S> rotor;
    rotor.mass = joint.rotor_mass;
    rotor.link = mount;
    rotor.center = originOf(T[mount]) + R * joint.rotor_center.cast<S>();
    rotor.spin_joint = i - 1;
    rotor.gear_ratio = joint.gear_ratio;
    rotor.axial_inertia = joint.rotor_axial;
    rotor.spin_axis = R * joint.rotor_axis.cast<S>();
    // diag(I_t, I_t, I_m) in axes whose z is z_m (eq 20), written without a rotor frame.
    rotor.inertia = S(joint.rotor_transverse) * Matrix3<S>::Identity() +
                    S(joint.rotor_axial - joint.rotor_transverse) * rotor.spin_axis * rotor.spin_axis.transpose();
    result.push_back(rotor);
  }
  return result;
}

template <class S>
struct PointJacobian {
  Jacobian<S> linear;   // J_P
  Jacobian<S> angular;  // J_O
};

// Eqs (7)-(8) and (11)-(12) for a point fixed to `link`: column j is non-zero only
// for the joints on the path from the base to `link` (its ancestors and itself).
// The rotor spin column k_r,i z_m,i of eq (12) is added by the caller.
template <class S>
PointJacobian<S> pointJacobian(const RefRobot& robot, const std::vector<Transform<S>>& T, int link,
                               const Vector3<S>& point) {
  const Eigen::Index n = static_cast<Eigen::Index>(robot.joints.size());
  PointJacobian<S> J{Jacobian<S>::Zero(3, n), Jacobian<S>::Zero(3, n)};
  for (int j = link; j != 0; j = robot.joints[j - 1].parent) {
    const RefJoint& joint = robot.joints[j - 1];
    const Vector3<S> z = rotationOf(T[j]) * joint.axis.cast<S>();
    if (joint.prismatic) {
      J.linear.col(j - 1) = z;
    } else {
      J.linear.col(j - 1) = z.cross(point - originOf(T[j]));
      J.angular.col(j - 1) = z;
    }
  }
  return J;
}

// Angular velocity of a frame from the time derivative of its rotation:
// S(omega) = dR/dt R^T.
inline Eigen::Vector3d angularVelocity(const Matrix3<TimeScalar>& R) {
  const Eigen::Matrix3d value = R.unaryExpr([](const TimeScalar& x) { return x.value(); });
  const Eigen::Matrix3d rate = R.unaryExpr([](const TimeScalar& x) { return x.derivatives()(0); });
  const Eigen::Matrix3d W = rate * value.transpose();
  return 0.5 * Eigen::Vector3d(W(2, 1) - W(1, 2), W(0, 2) - W(2, 0), W(1, 0) - W(0, 1));
}

}  // namespace detail

// World pose of every link: T[0] is the base (identity), T[i] = T[lambda(i)] * A_i(q_i),
// with A_i the homogeneous transform of joint i (robot_description.hpp).
template <class S>
std::vector<Eigen::Matrix<S, 4, 4>> linkTransforms(const RefRobot& robot, const Eigen::Matrix<S, Eigen::Dynamic, 1>& q) {
  detail::checkRobot(robot);
  detail::checkSize("q", q.size(), robot);
  const int n = static_cast<int>(robot.joints.size());
  std::vector<Eigen::Matrix<S, 4, 4>> T(n + 1, Eigen::Matrix<S, 4, 4>::Identity());
  for (int i = 1; i <= n; ++i) {
    const RefJoint& joint = robot.joints[i - 1];
    T[i] = T[joint.parent] * detail::jointTransform(joint, q(i - 1));
  }
  return T;
}

// Inertia matrix B(q), eq (14): the sum over links and rotors of
//   m J_P^T J_P + J_O^T (R I R^T) J_O,
// where a rotor's J_O is its mount's J_O plus, in Complete mode, k_r,i z_m,i in
// column i (eq 12). In Approximate mode the rotor is locked to its mount and
// k_r,i^2 I_m,i is added to b_ii; in Rigid mode it is only locked.
template <class S>
Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic> massMatrix(const RefRobot& robot,
                                                            const Eigen::Matrix<S, Eigen::Dynamic, 1>& q,
                                                            RefMode mode) {
  const auto T = linkTransforms(robot, q);
  const Eigen::Index n = q.size();
  detail::MatrixX<S> B = detail::MatrixX<S>::Zero(n, n);
  for (const detail::Body<S>& body : detail::bodies(robot, T)) {
    detail::PointJacobian<S> J = detail::pointJacobian(robot, T, body.link, body.center);
    const bool rotor = body.spin_joint >= 0;
    if (rotor && mode == RefMode::Complete) {
      J.angular.col(body.spin_joint) += S(body.gear_ratio) * body.spin_axis;
    }
    B += S(body.mass) * J.linear.transpose() * J.linear + J.angular.transpose() * body.inertia * J.angular;
    if (rotor && mode == RefMode::Approximate) {
      B(body.spin_joint, body.spin_joint) += S(body.gear_ratio * body.gear_ratio * body.axial_inertia);
    }
  }
  // Each term is symmetric; averaging removes the rounding asymmetry of the products.
  return ((B + B.transpose()) * S(0.5)).eval();
}

// Potential energy U(q), eq (15): -sum over links and rotors of m g_0^T p_C.
// Independent of the mode: a rotor's centre lies on its spin axis (eq 24).
template <class S>
S potentialEnergy(const RefRobot& robot, const Eigen::Matrix<S, Eigen::Dynamic, 1>& q) {
  const auto T = linkTransforms(robot, q);
  const detail::Vector3<S> g0 = robot.gravity.cast<S>();
  S U(0);
  for (const detail::Body<S>& body : detail::bodies(robot, T)) {
    U -= S(body.mass) * g0.dot(body.center);
  }
  return U;
}

// Gravity vector g(q) = dU/dq, eq (18): -sum over links and rotors of m J_P^T g_0.
// Independent of the mode.
template <class S>
Eigen::Matrix<S, Eigen::Dynamic, 1> gravityVector(const RefRobot& robot, const Eigen::Matrix<S, Eigen::Dynamic, 1>& q) {
  const auto T = linkTransforms(robot, q);
  const detail::Vector3<S> g0 = robot.gravity.cast<S>();
  detail::VectorX<S> g = detail::VectorX<S>::Zero(q.size());
  for (const detail::Body<S>& body : detail::bodies(robot, T)) {
    const detail::PointJacobian<S> J = detail::pointJacobian(robot, T, body.link, body.center);
    g -= S(body.mass) * J.linear.transpose() * g0;
  }
  return g;
}

}  // namespace geardyn_test

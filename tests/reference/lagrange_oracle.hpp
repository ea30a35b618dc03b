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
// Floating base (RefRobot::floating_base; conventions in robot_description.hpp). q lives
// on a manifold and v is not dq/dt, so Lagrange's equations are not written in q or v.
// At the configuration q0 of interest the oracle uses local exponential coordinates
// phi in R^nv, q(phi) = q0 (+) phi (integrate(): the trunk pose times the SE(3)
// exponential of phi[0..6) in body coordinates, the joint coordinates added), a true set
// of generalised coordinates near q0:
//  - the body poses are templated functions of phi (detail::localLinkTransforms), as
//    they are of q for a fixed base; so are the Jacobians with respect to phi, exact at
//    any phi (detail::chartPointJacobian): the joint columns are eq (8)'s, the joint
//    coordinates adding, and the free-flyer's six come from the derivative of
//    T_1(q0) exp6(phi[0..6)) by the chain rule through the exponential's closed form
//    (detail::chartTrunkTwists), not from the Lie-group Jacobian's expansion;
//  - B_phi(phi) is the sum of eq (14) with those Jacobians (detail::localMassMatrix);
//    B(q0) = B_phi(0); dB_phi/dphi at phi = 0 by forward-mode AD of B_phi, as for a fixed
//    base (massMatrixPartials); the self-test checks B_phi(phi) at phi != 0 against
//    Jacobians obtained by automatic differentiation of the poses
//    (detail::localMassMatrixFromPoseDerivatives) and B(q0) against the body-twist
//    Jacobian columns written from the definition of v (detail::pointJacobian);
//  - g(q0) = dU/dphi at phi = 0, by AD of U(q0 (+) phi);
//  - at phi = 0, dphi/dt = v and d2phi/dt2 = a exactly: the trunk's body twist is
//    J_r(phi) dphi/dt with J_r(0) = I and dJ_r/dt = -1/2 ad_v there, so
//    dv/dt = d2phi/dt2 - 1/2 ad_v v = d2phi/dt2 (ad_v v = 0); and tau is the same in both
//    (the virtual powers agree). So tau = B a + C_phi v + g, C_phi the Christoffel matrix
//    of eq (17) in phi.
//  - C itself is not a coordinate-free object: geardyn and Pinocchio use the body-twist
//    convention in which dB/dt - 2C is skew-symmetric, dB/dt the rate of B(q(t)) along
//    the motion. Since B(q(phi)) = J_r^-T B_phi J_r^-1 and d(J_r^-1)/dt = +1/2 Lambda at
//    phi = 0, dB/dt = dB_phi/dt + 1/2 (Lambda^T B + B Lambda), and
//       C = C_phi + 1/2 B Lambda,
//    Lambda (nv x nv) zero but for its top-left 6x6 block ad_v = [[w x, v_lin x], [0, w x]]
//    (w = v[3..6), v_lin = v[0..3)), makes dB/dt - 2C = (dB_phi/dt - 2C_phi) +
//    1/2 (Lambda^T B - B Lambda) skew-symmetric, while C v = C_phi v. For one free rigid
//    body of spatial inertia M this is Pinocchio's 1/2 (M ad_v - ad_v^T M) + 1/2 H with
//    H u = u x* (M v) = -ad_u^T M v. The self-test checks the skewness with dB/dt from
//    central differences of B along q0 (+) t v, and that the other sign fails it.
//  - kinetic energy and momentum body by body come from the poses differentiated in time
//    along q0 (+) t v (detail::bodyMotions), not from B.
// A fixed-base robot takes the original route above; the local one with
// q(phi) = q0 + phi gives the same numbers to rounding (the self-test checks it).
//
// Coupled rotors (RefRobot::rotors, robot_description.hpp). Every rotor, a joint's own
// included (allRotors: the one-entry row gamma_ri = k_r,i), is a body on its mount M with a
// spin row gamma_r: theta_r = sum_j gamma_rj q_j relative to M, so eq (2) becomes
//   omega_r = omega_M + (sum_j gamma_rj qd_j) z_r
// and its angular Jacobian, eq (12) generalised, is the mount's plus gamma_rj z_r in column j
// (detail::addSpinColumns): Complete mode sums eq (14) with it, which is the exact kinetic
// energy. Approximate mode locks every rotor to its mount and adds
// 1/2 thetad^T diag(I_m) thetad with thetad = Gamma qd (Gamma the rows gamma_r), so B gains
// Gamma^T diag(I_m) Gamma, the full matrix (detail::addReflectedInertia); with one-entry rows it
// is k_r,i^2 I_m,i on the diagonal, the usual model, with the same arithmetic as before. Rigid
// mode only locks them. Everything else (eq 17's C from dB/dq, g, the energies and momentum
// body by body) follows from the bodies and B as for one rotor per joint.
//
// Mimic joints (RefJoint::mimic), by expansion and the chain rule through a constant affine
// map. q_all = expand(q) (independent coordinates copied, q_i = m q_s + c for a mimic joint i,
// m and c composed along a chain by mimicSource) is a configuration of the same robot with
// every joint independent (detail::MimicExpansion::all), and v_all = M v with the constant
// M = d q_all / d q (nv_all x nv: joint i's row is m_i e_s, unit for an independent joint
// (m = 1, s = i), the identity on a free-flyer's six). The kinetic and potential energies are
// the expanded robot's, T(q, v) = T_all(expand(q), M v) and U(q) = U_all(expand(q)), so
//   B(q) = M^T B_all(expand(q)) M,   g(q) = dU/dq = M^T g_all(expand(q)),
// and the poses (linkTransforms takes q and returns every link), the body velocities and the
// momentum are the expanded robot's at (expand(q), M v). For a floating base the same holds in
// the local coordinates, since expand(q0 (+) phi) = expand(q0) (+) M phi (the joint coordinates
// add) and M is the identity on the free-flyer block, the only one Lambda touches. The
// Christoffel symbols of eq (17) are taken in the independent coordinates themselves: dB/dq
// is the forward-mode AD of q -> M^T B_all(expand(q)) M, the AD variables being q, not
// q_all. That C is not obtained by projecting C_all; the self-test checks that it equals
// M^T C_all(expand(q), M v) M (true for a constant M: the symbols transform as a tensor) and
// that tau = M^T tau_all(expand(q), M v, M a), the virtual work of the expanded robot's forces.
//
// This header holds the templated core (link poses, B, U, g for any scalar S: double
// and Eigen::AutoDiffScalar); tests include lagrange.hpp, whose double-precision
// functions lagrange.cpp compiles once, in the library geardyn_reference.
#pragma once

#include "lagrange.hpp"
#include "robot_description.hpp"

#include <Eigen/Dense>
#include <unsupported/Eigen/AutoDiff>

#include <array>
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
// A quantity X(t) with its time derivative (TimeOf<double> = TimeScalar; nested,
// TimeOf<TimeScalar> carries second derivatives).
template <class X>
using TimeOf = Eigen::AutoDiffScalar<Eigen::Matrix<X, 1, 1>>;

constexpr double kUnitTolerance = 1e-9;

// The double value of a scalar, through any nesting of AutoDiffScalar.
inline double scalarValue(double x) { return x; }
template <class D>
double scalarValue(const Eigen::AutoDiffScalar<D>& x) {
  return scalarValue(x.value());
}

inline void require(bool condition, const std::string& message) {
  if (!condition) throw std::invalid_argument("geardyn_test reference: " + message);
}

// Each mimic source in 1..n (not the joint itself, not a floating base's free-flyer), no
// mimic free-flyer, finite multiplier and offset, and every chain ending within n steps.
inline void checkMimicJoints(const RefRobot& robot) {
  const int n = static_cast<int>(robot.joints.size());
  for (int i = 1; i <= n; ++i) {
    const RefJoint& joint = robot.joints[i - 1];
    if (joint.mimic == 0) continue;
    const std::string name = "joint " + std::to_string(i);
    require(!(robot.floating_base && i == 1), name + ": the free-flyer of a floating base cannot be a mimic joint");
    require(joint.mimic >= 1 && joint.mimic <= n && joint.mimic != i,
            name + ": mimic source must be another joint, in 1..n");
    require(!(robot.floating_base && joint.mimic == 1),
            name + ": the free-flyer of a floating base cannot be a mimic source");
    require(std::isfinite(joint.mimic_multiplier) && std::isfinite(joint.mimic_offset),
            name + ": mimic_multiplier and mimic_offset must be finite");
  }
  for (int i = 1; i <= n; ++i) {
    int source = i;
    for (int steps = 0; robot.joints[source - 1].mimic != 0; ++steps) {
      require(steps < n, "joint " + std::to_string(i) + ": its mimic chain does not end (a mimic cycle)");
      source = robot.joints[source - 1].mimic;
    }
  }
}

// Each coupled rotor on a link 0..n, with a unit axis and a non-empty coupling row over
// joints 1..n (2..n for a floating base) with finite ratios.
inline void checkCoupledRotors(const RefRobot& robot) {
  const int n = static_cast<int>(robot.joints.size());
  for (std::size_t r = 0; r < robot.rotors.size(); ++r) {
    const RefRotor& rotor = robot.rotors[r];
    const std::string name = "rotors[" + std::to_string(r) + "]";
    require(rotor.mount >= 0 && rotor.mount <= n, name + ": mount must be a link in 0..n");
    require(std::abs(rotor.axis.norm() - 1.0) < kUnitTolerance, name + ": axis must be a unit vector");
    require(!rotor.coupling.empty(), name + ": the coupling row is empty");
    for (const auto& [joint, gamma] : rotor.coupling) {
      const std::string entry = name + ": coupling entry for joint " + std::to_string(joint);
      require(joint >= 1 && joint <= n, entry + ": the joint must be in 1..n");
      require(!(robot.floating_base && joint == 1), entry + ": the free-flyer of a floating base cannot drive a rotor");
      require(std::isfinite(gamma), entry + ": the ratio must be finite");
    }
  }
}

inline void checkRobot(const RefRobot& robot) {
  const int n = static_cast<int>(robot.joints.size());
  if (robot.floating_base) {
    require(n >= 1, "a floating base needs joint 1, its free-flyer");
    require(!robot.joints[0].has_rotor, "joint 1: the free-flyer of a floating base has no rotor");
  }
  for (int i = 1; i <= n; ++i) {
    const RefJoint& joint = robot.joints[i - 1];
    const std::string name = "joint " + std::to_string(i);
    // The free-flyer's parent, R0, p0, axis and prismatic fields are ignored.
    if (robot.floating_base && i == 1) continue;
    if (robot.floating_base) {
      require(joint.parent >= 1 && joint.parent < i, name + ": parent must be in 1..i-1 (floating base)");
    } else {
      require(joint.parent >= 0 && joint.parent < i, name + ": parent must be in 0..i-1");
    }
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
  checkMimicJoints(robot);
  checkCoupledRotors(robot);
}

inline void checkSize(const char* what, Eigen::Index size, const RefRobot& robot) {
  require(size == velocitySize(robot), std::string(what) + " must have one entry per joint, none for a mimic joint");
}

// q: nq entries; qd, qdd, a velocity or an increment: nv entries (robot_description.hpp).
inline void checkConfigurationSize(const char* what, Eigen::Index size, const RefRobot& robot) {
  if (!robot.floating_base) return checkSize(what, size, robot);
  require(size == configurationSize(robot),
          std::string(what) + " must have 7 + (n - 1) entries, mimic joints excluded (floating base: position, "
                              "quaternion, joints)");
}

inline void checkVelocitySize(const char* what, Eigen::Index size, const RefRobot& robot) {
  if (!robot.floating_base) return checkSize(what, size, robot);
  require(size == velocitySize(robot),
          std::string(what) + " must have 6 + (n - 1) entries, mimic joints excluded (floating base: body twist, "
                              "joints)");
}

// Mimic joints by expansion (see the top of this file): `all`, the robot with every joint
// independent, and map = M = d q_all / d q on velocities (nv_all x nv), constant.
struct MimicExpansion {
  RefRobot all;
  Eigen::MatrixXd map;
};

inline bool hasMimicJoints(const RefRobot& robot) {
  for (const RefJoint& joint : robot.joints) {
    if (joint.mimic != 0) return true;
  }
  return false;
}

inline MimicExpansion mimicExpansion(const RefRobot& robot) {
  checkRobot(robot);
  MimicExpansion e;
  e.all = robot;
  for (RefJoint& joint : e.all.joints) joint.mimic = 0;
  e.map = Eigen::MatrixXd::Zero(velocitySize(e.all), velocitySize(robot));
  if (robot.floating_base) e.map.topLeftCorner<6, 6>().setIdentity();
  const int n = static_cast<int>(robot.joints.size());
  for (int i = robot.floating_base ? 2 : 1; i <= n; ++i) {
    e.map(velocityIndex(e.all, i), velocityIndex(robot, i)) = mimicSource(robot, i).multiplier;
  }
  return e;
}

// q_all = expand(q): a free-flyer's seven and the independent joints copied, q_i = m q_s + c
// for a mimic joint i (m, c and s from mimicSource).
template <class S>
VectorX<S> expandConfiguration(const RefRobot& robot, const MimicExpansion& e, const VectorX<S>& q) {
  checkConfigurationSize("q", q.size(), robot);
  VectorX<S> q_all(configurationSize(e.all));
  if (robot.floating_base) q_all.template head<7>() = q.template head<7>();
  const int n = static_cast<int>(robot.joints.size());
  for (int i = robot.floating_base ? 2 : 1; i <= n; ++i) {
    const S& q_source = q(configurationIndex(robot, i));
    if (robot.joints[i - 1].mimic == 0) {
      q_all(configurationIndex(e.all, i)) = q_source;
    } else {
      const MimicSource source = mimicSource(robot, i);
      q_all(configurationIndex(e.all, i)) = S(source.multiplier) * q_source + S(source.offset);
    }
  }
  return q_all;
}

// v_all = M v (a velocity, acceleration or local coordinate increment).
template <class S>
VectorX<S> expandVelocity(const RefRobot& robot, const MimicExpansion& e, const char* what, const VectorX<S>& v) {
  checkVelocitySize(what, v.size(), robot);
  return (e.map.cast<S>() * v).eval();
}

// M^T B_all M for the inertia matrix of the expanded robot, symmetrised against rounding.
template <class S>
MatrixX<S> projectMatrix(const MimicExpansion& e, const MatrixX<S>& X_all) {
  const MatrixX<S> M = e.map.cast<S>();
  const MatrixX<S> X = M.transpose() * X_all * M;
  return ((X + X.transpose()) * S(0.5)).eval();
}

// M^T f for a generalised force of the expanded robot (virtual work).
template <class S>
VectorX<S> projectVector(const MimicExpansion& e, const VectorX<S>& f_all) {
  return (e.map.transpose().cast<S>() * f_all).eval();
}

template <class S>
Matrix3<S> rotationOf(const Transform<S>& T) {
  return T.template block<3, 3>(0, 0);
}

template <class S>
Vector3<S> originOf(const Transform<S>& T) {
  return T.template block<3, 1>(0, 3);
}

// The cross-product matrix: skew(w) x = w x x.
template <class S>
Matrix3<S> skew(const Vector3<S>& w) {
  Matrix3<S> W;
  W << S(0), -w.z(), w.y(), w.z(), S(0), -w.x(), -w.y(), w.x(), S(0);
  return W;
}

// w from the skew-symmetric part of W (W = skew(w) gives w).
template <class S>
Vector3<S> veeOfSkewPart(const Matrix3<S>& W) {
  return Vector3<S>(S(0.5) * (W(2, 1) - W(1, 2)), S(0.5) * (W(0, 2) - W(2, 0)), S(0.5) * (W(1, 0) - W(0, 1)));
}

// Rotation of the unit quaternion (x, y, z, w) (Eigen's and Pinocchio's convention).
template <class S>
Matrix3<S> quaternionRotation(const S& x, const S& y, const S& z, const S& w) {
  Matrix3<S> R;
  R << S(1) - S(2) * (y * y + z * z), S(2) * (x * y - z * w), S(2) * (x * z + y * w),  //
      S(2) * (x * y + z * w), S(1) - S(2) * (x * x + z * z), S(2) * (y * z - x * w),   //
      S(2) * (x * z - y * w), S(2) * (y * z + x * w), S(1) - S(2) * (x * x + y * y);
  return R;
}

// World pose of the trunk (link 1) from q[0..7) = (position, qx, qy, qz, qw); the
// quaternion must be unit to 1e-9 (nothing is normalised).
template <class S>
Transform<S> trunkTransform(const VectorX<S>& q) {
  double norm2 = 0.0;
  for (int k = 3; k < 7; ++k) norm2 += scalarValue(q(k)) * scalarValue(q(k));
  require(std::abs(std::sqrt(norm2) - 1.0) <= kUnitTolerance,
          "q[3..7) must be a unit quaternion (qx, qy, qz, qw), within 1e-9");
  Transform<S> T = Transform<S>::Identity();
  T.template block<3, 3>(0, 0) = quaternionRotation(q(3), q(4), q(5), q(6));
  T.template block<3, 1>(0, 3) = q.template head<3>();
  return T;
}

// Coefficients of the SO(3) exponential and of its left Jacobian V, functions of
// x = theta^2 = |w|^2: Exp(w) = I + a W + b W^2, V(w) = I + b W + c W^2 (W = skew(w)), with
// a = sin(theta)/theta, b = (1 - cos(theta))/theta^2, c = (theta - sin(theta))/theta^3,
// and their derivatives da/dx, db/dx, dc/dx (for the chart's Jacobian). For x < 0.1 their
// Taylor polynomials in x (exact to rounding there, free of the cancellations of the
// closed forms, and smooth for automatic differentiation at w = 0, where sqrt is not).
template <class S>
struct So3Coefficients {
  S a, b, c;     // the coefficients
  S da, db, dc;  // their derivatives with respect to x = theta^2
};

template <class S>
So3Coefficients<S> so3Coefficients(const S& x) {
  So3Coefficients<S> k;
  if (scalarValue(x) < 0.1) {
    // a = sum_j (-x)^j / (2j+1)!, b = sum_j (-x)^j / (2j+2)!, c = sum_j (-x)^j / (2j+3)!;
    // ten terms leave less than 1e-25 at x = 0.1. Horner, for the sums and their derivatives.
    constexpr int kTerms = 10;
    double series[3][kTerms];
    for (int which = 0; which < 3; ++which) {
      for (int j = 0; j < kTerms; ++j) {
        double factorial = 1.0;
        for (int f = 2; f <= 2 * j + 1 + which; ++f) factorial *= f;
        series[which][j] = (j % 2 == 0 ? 1.0 : -1.0) / factorial;
      }
    }
    S* const values[3] = {&k.a, &k.b, &k.c};
    S* const derivatives[3] = {&k.da, &k.db, &k.dc};
    for (int which = 0; which < 3; ++which) {
      S value(series[which][kTerms - 1]);
      for (int j = kTerms - 2; j >= 0; --j) value = value * x + S(series[which][j]);
      S derivative(series[which][kTerms - 1] * (kTerms - 1));
      for (int j = kTerms - 2; j >= 1; --j) derivative = derivative * x + S(series[which][j] * j);
      *values[which] = value;
      *derivatives[which] = derivative;
    }
  } else {
    using std::cos;
    using std::sin;
    using std::sqrt;
    const S theta = sqrt(x);
    const S sine = sin(theta), one_minus_cosine = S(1) - cos(theta);
    const S theta3 = x * theta;
    k.a = sine / theta;
    k.b = one_minus_cosine / x;
    k.c = (theta - sine) / theta3;
    // d/dx = 1/(2 theta) d/dtheta.
    k.da = (theta * cos(theta) - sine) / (S(2) * theta3);
    k.db = (theta * sine - S(2) * one_minus_cosine) / (S(2) * x * x);
    k.dc = (one_minus_cosine * theta - S(3) * (theta - sine)) / (S(2) * x * theta3);
  }
  return k;
}

// The SE(3) exponential of the body twist xi = (linear, angular) (Pinocchio's exp6):
// rotation Exp(angular), translation V(angular) linear.
template <class S>
Transform<S> exponentialSE3(const Vector3<S>& linear, const Vector3<S>& angular) {
  const So3Coefficients<S> k = so3Coefficients<S>(angular.squaredNorm());
  const Matrix3<S> W = skew(angular);
  const Matrix3<S> W2 = W * W;
  const Matrix3<S> I = Matrix3<S>::Identity();
  Transform<S> T = Transform<S>::Identity();
  T.template block<3, 3>(0, 0) = I + k.a * W + k.b * W2;
  T.template block<3, 1>(0, 3) = (I + k.b * W + k.c * W2) * linear;
  return T;
}

// A rigid motion's velocity field in the world frame: x' = angular x x + linear (linear is
// the velocity of the point at the world origin).
template <class S>
struct WorldTwist {
  Vector3<S> angular;
  Vector3<S> linear;
};

// The chart's free-flyer columns: for T_1(phi) = A exp6(rho, w) (A = T_1(q0), (rho, w) =
// phi[0..6)), the world twists dT_1/dphi_k T_1^-1, k = 0..5, at any phi, by the chain rule
// through the closed form of exponentialSE3:
//   d/drho_k: dR = 0, dt = V e_k;
//   d/dw_m:   dR = 2 w_m (a' W + b' W^2) + a W_m + b (W_m W + W W_m),
//             dt = [2 w_m (b' W + c' W^2) + b W_m + c (W_m W + W W_m)] rho,  W_m = skew(e_m);
// then dE E^-1 = [[dR R^T, dt - dR R^T t], [0, 0]], carried to the world by A.
template <class S>
std::array<WorldTwist<S>, 6> chartTrunkTwists(const Transform<S>& A, const Vector3<S>& rho, const Vector3<S>& w) {
  const So3Coefficients<S> k = so3Coefficients<S>(w.squaredNorm());
  const Matrix3<S> I = Matrix3<S>::Identity();
  const Matrix3<S> W = skew(w);
  const Matrix3<S> W2 = W * W;
  const Matrix3<S> R = I + k.a * W + k.b * W2;
  const Matrix3<S> V = I + k.b * W + k.c * W2;
  const Vector3<S> t = V * rho;
  const Matrix3<S> R_A = rotationOf(A);
  const Vector3<S> p_A = originOf(A);
  std::array<WorldTwist<S>, 6> twists;
  for (int j = 0; j < 6; ++j) {
    Matrix3<S> dR = Matrix3<S>::Zero();
    Vector3<S> dt;
    if (j < 3) {
      dt = V.col(j);
    } else {
      const int m = j - 3;
      Vector3<S> e = Vector3<S>::Zero();
      e(m) = S(1);
      const Matrix3<S> W_m = skew(e);
      const Matrix3<S> dW2 = W_m * W + W * W_m;
      const S s = S(2) * w(m);
      dR = s * (k.da * W + k.db * W2) + k.a * W_m + k.b * dW2;
      const Matrix3<S> dV = s * (k.db * W + k.dc * W2) + k.b * W_m + k.c * dW2;
      dt = dV * rho;
    }
    const Matrix3<S> Omega = dR * R.transpose();
    const Vector3<S> u = dt - Omega * t;
    twists[j].angular = R_A * veeOfSkewPart<S>(Omega);
    twists[j].linear = R_A * u - twists[j].angular.cross(p_A);
  }
  return twists;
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

// A rotor's spin row: (column k of v, gamma_rk) pairs, thetad_r = sum gamma_rk v_k.
using SpinRow = std::vector<std::pair<Eigen::Index, double>>;

// A rigid body of the model: link i, or a rotor riding on its mount.
// All quantities are in the world (base) frame.
template <class S>
struct Body {
  double mass = 0.0;
  int link = 0;                // link whose motion the body follows (a rotor: its mount)
  Vector3<S> center;           // centre of mass
  Matrix3<S> inertia;          // inertia about the centre of mass, R I R^T of eqs (5), (9)
  SpinRow spin_row;            // a rotor's coupling row in v's columns; empty for a link
  double axial_inertia = 0.0;  // I_m
  Vector3<S> spin_axis = Vector3<S>::Zero();  // z_m
};

// thetad_r = sum_k gamma_rk v_k of a rotor, with v_k = rate(k).
template <class X, class Rate>
X spinRate(const SpinRow& row, Rate rate) {
  X sum = X(row[0].second) * rate(row[0].first);
  for (std::size_t e = 1; e < row.size(); ++e) sum += X(row[e].second) * rate(row[e].first);
  return sum;
}

// Complete mode: eq (12) generalised, the rotor's angular Jacobian is its mount's plus
// gamma_rk z_m in column k.
template <class S>
void addSpinColumns(const Body<S>& body, Jacobian<S>& angular) {
  for (const auto& [column, gamma] : body.spin_row) angular.col(column) += S(gamma) * body.spin_axis;
}

// Approximate mode: 1/2 I_m thetad_r^2 with thetad_r = gamma_r . v adds I_m gamma_r gamma_r^T to B
// (k_r,i^2 I_m,i in b_ii for a joint's own rotor).
template <class S>
void addReflectedInertia(const Body<S>& body, MatrixX<S>& B) {
  for (const auto& [row, gamma_row] : body.spin_row) {
    for (const auto& [column, gamma_column] : body.spin_row) {
      B(row, column) += S(gamma_row * gamma_column * body.axial_inertia);
    }
  }
}

// The links 1..n in order, then the rotors of allRotors (the joints' own, then
// robot.rotors). The spin rows' columns are velocityIndex's: the robot has no mimic joints
// here (they are expanded first).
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
  for (const RefRotor& r : allRotors(robot)) {
    const Matrix3<S> R = rotationOf(T[r.mount]);
    Body<S> rotor;
    rotor.mass = r.mass;
    rotor.link = r.mount;
    rotor.center = originOf(T[r.mount]) + R * r.center.cast<S>();
    for (const auto& [joint, gamma] : r.coupling) rotor.spin_row.emplace_back(velocityIndex(robot, joint), gamma);
    rotor.axial_inertia = r.axial;
    rotor.spin_axis = R * r.axis.cast<S>();
    // diag(I_t, I_t, I_m) in axes whose z is z_m (eq 20), written without a rotor frame.
    rotor.inertia = S(r.transverse) * Matrix3<S>::Identity() +
                    S(r.axial - r.transverse) * rotor.spin_axis * rotor.spin_axis.transpose();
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
// Floating base: nv columns; the free-flyer's six, for the trunk's body twist, are
// [R_1, -skew(point - p_1) R_1] (linear) and [0, R_1] (angular). The oracle's floating
// route does not use them (it differentiates poses); the self-test compares the two.
template <class S>
PointJacobian<S> pointJacobian(const RefRobot& robot, const std::vector<Transform<S>>& T, int link,
                               const Vector3<S>& point) {
  const Eigen::Index n = velocitySize(robot);
  PointJacobian<S> J{Jacobian<S>::Zero(3, n), Jacobian<S>::Zero(3, n)};
  for (int j = link; j != 0; j = robot.joints[j - 1].parent) {
    if (robot.floating_base && j == 1) {
      const Matrix3<S> R = rotationOf(T[1]);
      J.linear.template leftCols<3>() = R;
      J.linear.template middleCols<3>(3) = -skew<S>(point - originOf(T[1])) * R;
      J.angular.template middleCols<3>(3) = R;
      break;
    }
    const RefJoint& joint = robot.joints[j - 1];
    const Eigen::Index column = velocityIndex(robot, j);
    const Vector3<S> z = rotationOf(T[j]) * joint.axis.cast<S>();
    if (joint.prismatic) {
      J.linear.col(column) = z;
    } else {
      J.linear.col(column) = z.cross(point - originOf(T[j]));
      J.angular.col(column) = z;
    }
  }
  return J;
}

// The Jacobians of a point fixed to `link` with respect to the local coordinates phi at
// poses T = localLinkTransforms(q0, phi): the joint columns are pointJacobian's (exact at
// any phi, the joint coordinates adding), the free-flyer's are the chart's (`trunk`, from
// chartTrunkTwists). A fixed base: pointJacobian.
template <class S>
PointJacobian<S> chartPointJacobian(const RefRobot& robot, const std::vector<Transform<S>>& T,
                                    const std::array<WorldTwist<S>, 6>& trunk, int link, const Vector3<S>& point) {
  PointJacobian<S> J = pointJacobian(robot, T, link, point);
  if (!robot.floating_base || link == 0) return J;  // every link but the world descends from the trunk
  for (int k = 0; k < 6; ++k) {
    J.linear.col(k) = trunk[k].linear + trunk[k].angular.cross(point);
    J.angular.col(k) = trunk[k].angular;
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
// with A_i the homogeneous transform of joint i (robot_description.hpp). Floating base:
// T[1] = (R(q[3..7)), q[0..3)), the quaternion unit to 1e-9 (else std::invalid_argument).
// Mimic joints: q holds the independent coordinates, a mimic joint moves with
// q_i = m q_s + c (the expanded robot's poses).
template <class S>
std::vector<Eigen::Matrix<S, 4, 4>> linkTransforms(const RefRobot& robot, const Eigen::Matrix<S, Eigen::Dynamic, 1>& q) {
  if (detail::hasMimicJoints(robot)) {
    const detail::MimicExpansion e = detail::mimicExpansion(robot);
    return linkTransforms<S>(e.all, detail::expandConfiguration<S>(robot, e, q));
  }
  detail::checkRobot(robot);
  detail::checkConfigurationSize("q", q.size(), robot);
  const int n = static_cast<int>(robot.joints.size());
  std::vector<Eigen::Matrix<S, 4, 4>> T(n + 1, Eigen::Matrix<S, 4, 4>::Identity());
  const int first = robot.floating_base ? 2 : 1;
  if (robot.floating_base) T[1] = detail::trunkTransform<S>(q);
  for (int i = first; i <= n; ++i) {
    const RefJoint& joint = robot.joints[i - 1];
    T[i] = T[joint.parent] * detail::jointTransform(joint, q(configurationIndex(robot, i)));
  }
  return T;
}

namespace detail {

// Link poses at q(phi) = q0 (+) phi, phi in local exponential coordinates (nv entries):
// floating, T[1] = T_1(q0) exp6(phi[0..6)) and joint i at q0_i + phi_i; fixed, at q0 + phi.
template <class S>
std::vector<Transform<S>> localLinkTransforms(const RefRobot& robot, const VectorX<S>& q0, const VectorX<S>& phi) {
  if (hasMimicJoints(robot)) {
    const MimicExpansion e = mimicExpansion(robot);
    return localLinkTransforms<S>(e.all, expandConfiguration<S>(robot, e, q0), expandVelocity<S>(robot, e, "phi", phi));
  }
  checkRobot(robot);
  checkConfigurationSize("q", q0.size(), robot);
  checkVelocitySize("phi", phi.size(), robot);
  const int n = static_cast<int>(robot.joints.size());
  std::vector<Transform<S>> T(n + 1, Transform<S>::Identity());
  if (robot.floating_base) {
    T[1] = trunkTransform<S>(q0) *
           exponentialSE3<S>(phi.template segment<3>(0).eval(), phi.template segment<3>(3).eval());
  }
  for (int i = robot.floating_base ? 2 : 1; i <= n; ++i) {
    const RefJoint& joint = robot.joints[i - 1];
    T[i] = T[joint.parent] *
           jointTransform(joint, S(q0(configurationIndex(robot, i)) + phi(velocityIndex(robot, i))));
  }
  return T;
}

// First-order AD in the local coordinates phi over the scalar S.
template <class S>
using LocalScalar = Eigen::AutoDiffScalar<VectorX<S>>;

// d x / d phi_k (0 for an entry that never met phi).
template <class S>
S localPartial(const LocalScalar<S>& x, Eigen::Index k) {
  return k < x.derivatives().size() ? S(x.derivatives()(k)) : S(0);
}

// q0 as constants and phi seeded as the AD variables.
template <class S>
void seedLocal(const RefRobot& robot, const VectorX<S>& q0, const VectorX<S>& phi, VectorX<LocalScalar<S>>& q0_ad,
               VectorX<LocalScalar<S>>& phi_ad) {
  checkVelocitySize("phi", phi.size(), robot);
  const Eigen::Index nv = phi.size();
  q0_ad.resize(q0.size());
  for (Eigen::Index k = 0; k < q0.size(); ++k) q0_ad(k) = LocalScalar<S>(q0(k));
  phi_ad.resize(nv);
  for (Eigen::Index k = 0; k < nv; ++k) phi_ad(k) = LocalScalar<S>(phi(k), VectorX<S>::Unit(nv, k));
}

// A body with its Jacobians with respect to phi (3 x nv, world frame): linear of its
// centre, angular of the frame it rides on (for a rotor, its mount: the spin column is
// added by the caller, as for pointJacobian).
template <class S>
struct LocalBodyJacobian {
  Body<S> body;
  Jacobian<S> linear;
  Jacobian<S> angular;
};

// Jacobians by differentiating the poses of localLinkTransforms (forward-mode AD): column
// k of the linear one is d c / d phi_k, of the angular one vee(dR/dphi_k R^T).
template <class S>
std::vector<LocalBodyJacobian<S>> localBodyJacobians(const RefRobot& robot, const VectorX<S>& q0,
                                                     const VectorX<S>& phi) {
  using D = LocalScalar<S>;
  VectorX<D> q0_ad, phi_ad;
  seedLocal(robot, q0, phi, q0_ad, phi_ad);
  const Eigen::Index nv = phi.size();
  const std::vector<Transform<D>> T = localLinkTransforms<D>(robot, q0_ad, phi_ad);
  const auto value = [](const D& x) { return x.value(); };
  std::vector<LocalBodyJacobian<S>> result;
  for (const Body<D>& b : bodies(robot, T)) {
    LocalBodyJacobian<S> J;
    J.body.mass = b.mass;
    J.body.link = b.link;
    J.body.center = b.center.unaryExpr(value);
    J.body.inertia = b.inertia.unaryExpr(value);
    J.body.spin_row = b.spin_row;
    J.body.axial_inertia = b.axial_inertia;
    J.body.spin_axis = b.spin_axis.unaryExpr(value);
    J.linear.resize(3, nv);
    J.angular.resize(3, nv);
    const Matrix3<D> R = rotationOf(T[b.link]);
    const Matrix3<S> R_value = R.unaryExpr(value);
    for (Eigen::Index k = 0; k < nv; ++k) {
      const auto partial = [k](const D& x) { return localPartial<S>(x, k); };
      J.linear.col(k) = b.center.unaryExpr(partial);
      const Matrix3<S> dR = R.unaryExpr(partial);
      J.angular.col(k) = veeOfSkewPart<S>((dR * R_value.transpose()).eval());
    }
    result.push_back(J);
  }
  return result;
}

// B_phi(phi), the inertia matrix in the local coordinates at any phi: eq (14) with the
// Jacobians of chartPointJacobian, the modes as in massMatrix. Its first-order automatic
// differentiation in phi gives dB_phi/dphi (massMatrixPartials).
template <class S>
MatrixX<S> localMassMatrix(const RefRobot& robot, const VectorX<S>& q0, const VectorX<S>& phi, RefMode mode) {
  if (hasMimicJoints(robot)) {
    const MimicExpansion e = mimicExpansion(robot);
    return projectMatrix<S>(e, localMassMatrix<S>(e.all, expandConfiguration<S>(robot, e, q0),
                                                  expandVelocity<S>(robot, e, "phi", phi), mode));
  }
  const std::vector<Transform<S>> T = localLinkTransforms<S>(robot, q0, phi);
  std::array<WorldTwist<S>, 6> trunk;
  if (robot.floating_base) {
    trunk = chartTrunkTwists<S>(trunkTransform<S>(q0), phi.template segment<3>(0).eval(),
                                phi.template segment<3>(3).eval());
  }
  const Eigen::Index nv = phi.size();
  MatrixX<S> B = MatrixX<S>::Zero(nv, nv);
  for (const Body<S>& body : bodies(robot, T)) {
    PointJacobian<S> J = chartPointJacobian(robot, T, trunk, body.link, body.center);
    if (mode == RefMode::Complete) addSpinColumns(body, J.angular);
    B += S(body.mass) * J.linear.transpose() * J.linear + J.angular.transpose() * body.inertia * J.angular;
    if (mode == RefMode::Approximate) addReflectedInertia(body, B);
  }
  return ((B + B.transpose()) * S(0.5)).eval();
}

// The same B_phi(phi) from Jacobians obtained by differentiating the poses
// (localBodyJacobians): a check on chartPointJacobian, for the self-test.
template <class S>
MatrixX<S> localMassMatrixFromPoseDerivatives(const RefRobot& robot, const VectorX<S>& q0, const VectorX<S>& phi,
                                              RefMode mode) {
  if (hasMimicJoints(robot)) {
    const MimicExpansion e = mimicExpansion(robot);
    return projectMatrix<S>(e, localMassMatrixFromPoseDerivatives<S>(e.all, expandConfiguration<S>(robot, e, q0),
                                                                     expandVelocity<S>(robot, e, "phi", phi), mode));
  }
  const Eigen::Index nv = phi.size();
  MatrixX<S> B = MatrixX<S>::Zero(nv, nv);
  for (const LocalBodyJacobian<S>& J : localBodyJacobians<S>(robot, q0, phi)) {
    const Body<S>& body = J.body;
    Jacobian<S> angular = J.angular;
    if (mode == RefMode::Complete) addSpinColumns(body, angular);
    B += S(body.mass) * J.linear.transpose() * J.linear + angular.transpose() * body.inertia * angular;
    if (mode == RefMode::Approximate) addReflectedInertia(body, B);
  }
  return ((B + B.transpose()) * S(0.5)).eval();
}

// dU/dphi at phi: the gravity vector in the local coordinates, by AD of eq (15).
template <class S>
VectorX<S> localGravityVector(const RefRobot& robot, const VectorX<S>& q0, const VectorX<S>& phi) {
  if (hasMimicJoints(robot)) {
    const MimicExpansion e = mimicExpansion(robot);
    return projectVector<S>(
        e, localGravityVector<S>(e.all, expandConfiguration<S>(robot, e, q0), expandVelocity<S>(robot, e, "phi", phi)));
  }
  using D = LocalScalar<S>;
  VectorX<D> q0_ad, phi_ad;
  seedLocal(robot, q0, phi, q0_ad, phi_ad);
  const std::vector<Transform<D>> T = localLinkTransforms<D>(robot, q0_ad, phi_ad);
  const Vector3<D> g0 = robot.gravity.cast<D>();
  D U(0);
  for (const Body<D>& body : bodies(robot, T)) U -= D(body.mass) * g0.dot(body.center);
  VectorX<S> g(phi.size());
  for (Eigen::Index k = 0; k < phi.size(); ++k) g(k) = localPartial<S>(U, k);
  return g;
}

// The motion of a body at time t, from poses T(t) and local coordinates phi(t) carrying
// their time derivative (scalar TimeOf<X>): all in the world frame. In Complete mode a
// rotor's angular velocity includes its spin thetad_r z_m (eq 2 with the coupling row,
// thetad_r = sum gamma_rk dphi_k/dt); otherwise it is its mount's.
template <class X>
struct BodyMotion {
  double mass = 0.0;
  int link = 0;                 // as Body::link: 0 for a rotor mounted on the world
  Vector3<X> center;            // c
  Matrix3<X> inertia;           // about the centre, world frame
  Vector3<X> velocity;          // dc/dt
  Vector3<X> angular_velocity;  // omega (a rotor in Complete mode: omega_M + spin)
  SpinRow spin_row;             // as Body::spin_row (empty for a link)
  double axial_inertia = 0.0;
  X spin_rate = X(0);           // thetad_r for a rotor, 0 for a link
};

template <class X>
X timeRate(const TimeOf<X>& x) {
  return x.derivatives().size() > 0 ? X(x.derivatives()(0)) : X(0);
}

template <class X>
std::vector<BodyMotion<X>> bodyMotions(const RefRobot& robot, const std::vector<Transform<TimeOf<X>>>& T,
                                       const VectorX<TimeOf<X>>& phi, RefMode mode) {
  using Tm = TimeOf<X>;
  const auto value = [](const Tm& x) { return x.value(); };
  const auto rate = [](const Tm& x) { return timeRate<X>(x); };
  std::vector<BodyMotion<X>> result;
  for (const Body<Tm>& body : bodies(robot, T)) {
    BodyMotion<X> m;
    m.mass = body.mass;
    m.link = body.link;
    m.center = body.center.unaryExpr(value);
    m.inertia = body.inertia.unaryExpr(value);
    m.velocity = body.center.unaryExpr(rate);
    const Matrix3<Tm> R = rotationOf(T[body.link]);
    const Matrix3<X> R_value = R.unaryExpr(value), R_rate = R.unaryExpr(rate);
    m.angular_velocity = veeOfSkewPart<X>((R_rate * R_value.transpose()).eval());
    m.spin_row = body.spin_row;
    if (!body.spin_row.empty()) {
      m.axial_inertia = body.axial_inertia;
      // phi's joint entries are the joint coordinates minus constants: their rates are dq_i/dt.
      m.spin_rate = spinRate<X>(body.spin_row, [&phi](Eigen::Index k) { return timeRate<X>(phi(k)); });
      if (mode == RefMode::Complete) m.angular_velocity += m.spin_rate * body.spin_axis.unaryExpr(value);
    }
    result.push_back(m);
  }
  return result;
}

// The local route in double precision, compiled once in lagrange.cpp (automatic
// differentiation, nested for bodyMotionsAlongCurve, is slow to compile): for the
// self-test and for tests.
//
// localLinkTransforms, localMassMatrix (B_phi(phi)) and localGravityVector (dU/dphi at
// phi) at q0 and phi; for a fixed base as well (q(phi) = q0 + phi).
std::vector<Eigen::Matrix4d> localLinkTransformsAt(const RefRobot& robot, const Eigen::VectorXd& q0,
                                                   const Eigen::VectorXd& phi);
Eigen::MatrixXd localMassMatrixAt(const RefRobot& robot, const Eigen::VectorXd& q0, const Eigen::VectorXd& phi,
                                  RefMode mode);
Eigen::MatrixXd localMassMatrixFromPoseDerivativesAt(const RefRobot& robot, const Eigen::VectorXd& q0,
                                                     const Eigen::VectorXd& phi, RefMode mode);
Eigen::VectorXd localGravityVectorAt(const RefRobot& robot, const Eigen::VectorXd& q0, const Eigen::VectorXd& phi);
// dB_phi/dphi_k at phi = 0, k = 0..nv-1: massMatrixPartials of a floating base.
std::vector<Eigen::MatrixXd> localMassMatrixPartialsAt(const RefRobot& robot, const Eigen::VectorXd& q0,
                                                       RefMode mode);
// bodyMotions at q with velocity v: along q (+) t v at t = 0.
std::vector<BodyMotion<double>> bodyMotionsAt(const RefRobot& robot, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                              RefMode mode);
// Along q(t) = q0 (+) (t v + t^2/2 a) at t = 0, with second time derivatives: each entry
// x of the bodies' motions carries x(0) and dx/dt(0) (a TimeScalar), so velocity carries
// the acceleration; trunk_twist (floating base) is [R^T dp/dt; vee(R^T dR/dt)] of link 1
// with its rate.
struct CurveMotion {
  std::vector<BodyMotion<TimeScalar>> bodies;
  Eigen::Matrix<TimeScalar, 6, 1> trunk_twist;
};
CurveMotion bodyMotionsAlongCurve(const RefRobot& robot, const Eigen::VectorXd& q0, const Eigen::VectorXd& v,
                                  const Eigen::VectorXd& a, RefMode mode);

}  // namespace detail

namespace detail {

// The original route, eq (14) with the Jacobians of pointJacobian; for a floating base
// with its body-twist columns (the definition of v), which the self-test compares with
// the local route that massMatrix takes.
template <class S>
MatrixX<S> geometricMassMatrix(const RefRobot& robot, const VectorX<S>& q, RefMode mode) {
  if (hasMimicJoints(robot)) {
    const MimicExpansion e = mimicExpansion(robot);
    return projectMatrix<S>(e, geometricMassMatrix<S>(e.all, expandConfiguration<S>(robot, e, q), mode));
  }
  const auto T = linkTransforms(robot, q);
  const Eigen::Index n = velocitySize(robot);
  MatrixX<S> B = MatrixX<S>::Zero(n, n);
  for (const Body<S>& body : bodies(robot, T)) {
    PointJacobian<S> J = pointJacobian(robot, T, body.link, body.center);
    if (mode == RefMode::Complete) addSpinColumns(body, J.angular);
    B += S(body.mass) * J.linear.transpose() * J.linear + J.angular.transpose() * body.inertia * J.angular;
    if (mode == RefMode::Approximate) addReflectedInertia(body, B);
  }
  // Each term is symmetric; averaging removes the rounding asymmetry of the products.
  return ((B + B.transpose()) * S(0.5)).eval();
}

// Likewise, eq (18): -sum over links and rotors of m J_P^T g_0.
template <class S>
VectorX<S> geometricGravityVector(const RefRobot& robot, const VectorX<S>& q) {
  if (hasMimicJoints(robot)) {
    const MimicExpansion e = mimicExpansion(robot);
    return projectVector<S>(e, geometricGravityVector<S>(e.all, expandConfiguration<S>(robot, e, q)));
  }
  const auto T = linkTransforms(robot, q);
  const Vector3<S> g0 = robot.gravity.cast<S>();
  VectorX<S> g = VectorX<S>::Zero(velocitySize(robot));
  for (const Body<S>& body : bodies(robot, T)) {
    const PointJacobian<S> J = pointJacobian(robot, T, body.link, body.center);
    g -= S(body.mass) * J.linear.transpose() * g0;
  }
  return g;
}

// Both compiled in lagrange.cpp, for the self-test.
Eigen::MatrixXd geometricMassMatrixAt(const RefRobot& robot, const Eigen::VectorXd& q, RefMode mode);
Eigen::VectorXd geometricGravityVectorAt(const RefRobot& robot, const Eigen::VectorXd& q);

}  // namespace detail

// Inertia matrix B(q), eq (14): the sum over links and rotors of
//   m J_P^T J_P + J_O^T (R I R^T) J_O,
// where a rotor's J_O is its mount's J_O plus, in Complete mode, gamma_rj z_m,r in
// column j (eq 12; k_r,i z_m,i in column i for a joint's own rotor). In Approximate mode the
// rotors are locked to their mounts and Gamma^T diag(I_m) Gamma is added (k_r,i^2 I_m,i to
// b_ii for one-entry rows); in Rigid mode they are only locked.
// Floating base: B_phi(0) of detail::localMassMatrix (see the top of this file), nv x nv.
// Mimic joints: M^T B_all M (the expansion at the top of this file), in the geometric and
// local routes alike.
template <class S>
Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic> massMatrix(const RefRobot& robot,
                                                            const Eigen::Matrix<S, Eigen::Dynamic, 1>& q,
                                                            RefMode mode) {
  if (robot.floating_base) {
    detail::checkRobot(robot);
    return detail::localMassMatrix<S>(robot, q, detail::VectorX<S>::Zero(velocitySize(robot)), mode);
  }
  return detail::geometricMassMatrix<S>(robot, q, mode);
}

// Potential energy U(q), eq (15): -sum over links and rotors of m g_0^T p_C.
// Independent of the mode: a rotor's centre lies on its spin axis (eq 24).
template <class S>
S potentialEnergy(const RefRobot& robot, const Eigen::Matrix<S, Eigen::Dynamic, 1>& q) {
  if (detail::hasMimicJoints(robot)) {
    const detail::MimicExpansion e = detail::mimicExpansion(robot);
    return potentialEnergy<S>(e.all, detail::expandConfiguration<S>(robot, e, q));
  }
  const auto T = linkTransforms(robot, q);
  const detail::Vector3<S> g0 = robot.gravity.cast<S>();
  S U(0);
  for (const detail::Body<S>& body : detail::bodies(robot, T)) {
    U -= S(body.mass) * g0.dot(body.center);
  }
  return U;
}

// Gravity vector g(q) = dU/dq, eq (18): -sum over links and rotors of m J_P^T g_0.
// Independent of the mode. Floating base: dU/dphi at phi = 0 (detail::localGravityVector).
template <class S>
Eigen::Matrix<S, Eigen::Dynamic, 1> gravityVector(const RefRobot& robot, const Eigen::Matrix<S, Eigen::Dynamic, 1>& q) {
  if (robot.floating_base) {
    detail::checkRobot(robot);
    return detail::localGravityVector<S>(robot, q, detail::VectorX<S>::Zero(velocitySize(robot)));
  }
  return detail::geometricGravityVector<S>(robot, q);
}

}  // namespace geardyn_test

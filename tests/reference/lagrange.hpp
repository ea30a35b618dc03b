// Test oracle: the Lagrange model of a gear-driven robot, eqs (13)-(19) of
// Sciavicco, Siciliano, Villani, "On dynamic modelling of gear-driven rigid robot
// manipulators", generalised to trees, to rotors on any link with coupling rows
// (differentials, belts, several rotors per joint), to mimic joints and to a floating base;
// in double precision.
// How it is computed (sharing no code with geardyn, no Newton-Euler recursion) is
// described in lagrange_oracle.hpp; lagrange.cpp compiles these functions once, into
// the library geardyn_reference that every test links.
#pragma once

#include "robot_description.hpp"

#include <Eigen/Dense>

#include <vector>

namespace geardyn_test {

// Which rotor kinetic energy enters the model. Rotor r (a joint's own, k_r,i on joint i,
// or a RefRotor) turns relative to its mount M by theta_r = sum_j gamma_rj q_j; Gamma is the
// matrix of the rows gamma_r (robot_description.hpp).
enum class RefMode {
  // Eq (9) with the rotor angular velocity of eq (2) generalised to any mount M and to
  // coupling rows: omega_r = omega_M + (sum_j gamma_rj qd_j) z_m,r (k_r,i qd_i z_m,i for a
  // joint's own rotor).
  Complete,
  // The usual "reflected inertia" model, generalised: every rotor is locked to its mount
  // (omega_r = omega_M) and 1/2 thetad^T diag(I_m) thetad is added with thetad = Gamma qd,
  // i.e. eq (23) without its last term; B gains Gamma^T diag(I_m) Gamma, which for a joint's
  // own rotors alone is k_r,i^2 I_m,i on the diagonal.
  Approximate,
  // Every rotor is locked to its mount and does not spin: its mass and inertia simply
  // ride with the mount link.
  Rigid,
};

// Floating base (RefRobot::floating_base, conventions in robot_description.hpp): every
// function below takes q with nq = configurationSize(robot) entries and qd, qdd (v, a)
// with nv = velocitySize(robot), and returns nv x nv matrices and nv-vectors, tau being
// the generalised force dual to v (tau[0..6): force and moment about the trunk origin on
// the trunk, in the trunk frame). They are computed in local exponential coordinates
// phi, q(phi) = integrate(q, phi), at phi = 0, where dphi/dt = v and d2phi/dt2 = a:
// B = B_phi(0), g = dU/dphi, and C = C_phi + 1/2 B Lambda converts the Christoffel
// matrix C_phi of eq (17) in phi to the body-twist convention of geardyn and Pinocchio
// (dB/dt - 2C skew-symmetric); lagrange_oracle.hpp derives it. For a fixed base
// (floating_base false) they are the original functions, unchanged.

// Mimic joints (RefJoint::mimic): q, qd, qdd and tau hold the independent coordinates
// only (configurationSize, velocitySize), B and C are theirs, tau is the generalised force of
// the independent coordinates (virtual work, tau = M^T tau_all with M = d q_all / d q).
// Every function computes on the robot with every joint independent at the expanded state
// (q_i = m q_s + c, qd_i = m qd_s) and applies the chain rule (lagrange_oracle.hpp).

// int configurationSize(const RefRobot&) and int velocitySize(const RefRobot&), nq and nv
// (n and n, or n + 6 and n + 5 for a floating base), are in robot_description.hpp, with
// configurationIndex and velocityIndex, the index of joint i's entry in q and in v.

// q (+) delta, Pinocchio's integrate: for a floating base the trunk pose times the SE(3)
// exponential of delta[0..6) in body coordinates, R' = R Exp(delta_ang),
// p' = p + R V(delta_ang) delta_lin (V the left Jacobian of SO(3)), the quaternion
// q' = +-q * quat(Exp(delta_ang)) (unit to rounding, not renormalised; the sign, as
// Pinocchio's, makes q' . q >= 0); every other (independent joint) coordinate adds. Fixed
// base: q + delta.
Eigen::VectorXd integrate(const RefRobot& robot, const Eigen::VectorXd& q, const Eigen::VectorXd& delta);

// World pose of every link: T[0] is the base (identity), T[i] = T[lambda(i)] * A_i(q_i).
// Floating base: T[1] from q[0..7); the quaternion must be unit within 1e-9, else
// std::invalid_argument (nothing is normalised). Mimic joints: q holds the independent
// coordinates, and every link 0..n is returned, a mimic joint at q_i = m q_s + c.
std::vector<Eigen::Matrix4d> linkTransforms(const RefRobot& robot, const Eigen::VectorXd& q);

// Inertia matrix B(q), eq (14), summed over links and rotors from their Jacobians.
Eigen::MatrixXd massMatrix(const RefRobot& robot, const Eigen::VectorXd& q, RefMode mode);

// Potential energy U(q), eq (15), and the gravity vector g(q) = dU/dq, eq (18).
double potentialEnergy(const RefRobot& robot, const Eigen::VectorXd& q);
Eigen::VectorXd gravityVector(const RefRobot& robot, const Eigen::VectorXd& q);

// dB/dq_k for k = 0..nv-1, exact to rounding (forward-mode automatic differentiation in the
// independent coordinates). Floating base: dB_phi/dphi_k at phi = 0, in the local coordinates.
std::vector<Eigen::MatrixXd> massMatrixPartials(const RefRobot& robot, const Eigen::VectorXd& q, RefMode mode);

// C(q, qd) from the Christoffel symbols of the first kind (eq 17), and C(q, qd) qd.
// Floating base: C = C_phi + 1/2 B Lambda, Lambda zero but for its top-left 6x6 block
// ad_v = [[w x, v_lin x], [0, w x]] (w = qd[3..6), v_lin = qd[0..3)); C qd = C_phi qd.
Eigen::MatrixXd coriolisMatrix(const RefRobot& robot, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                               RefMode mode);
Eigen::VectorXd coriolisVector(const RefRobot& robot, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                               RefMode mode);

// Inverse dynamics, eq (19): tau = B(q) qdd + C(q, qd) qd + g(q).
Eigen::VectorXd inverseDynamics(const RefRobot& robot, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                const Eigen::VectorXd& qdd, RefMode mode);

// Forward dynamics, eq (19) solved for qdd: B(q)^-1 (tau - C(q, qd) qd - g(q)), by Cholesky.
Eigen::VectorXd forwardDynamics(const RefRobot& robot, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                const Eigen::VectorXd& tau, RefMode mode);

// Kinetic energy 1/2 qd^T B(q) qd (eq 13), and summed body by body from velocities
// obtained by differentiating the link poses (eqs 5, 9), as a check on eq (14).
double kineticEnergy(const RefRobot& robot, const Eigen::VectorXd& q, const Eigen::VectorXd& qd, RefMode mode);
double kineticEnergyFromBodyVelocities(const RefRobot& robot, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                       RefMode mode);

// Momentum of the system, [linear; angular] in the world (base) frame, the angular one
// about the world origin: sum over links and rotors of m dc/dt and of c x m dc/dt + I omega,
// from velocities obtained by differentiating the poses along q (+) t qd (not from B). In
// Complete mode a rotor's omega includes its spin, omega_M + thetad_r z_m,r (thetad_r =
// gamma_r . qd, k_r,i qd_i for a joint's own rotor); in Approximate and Rigid modes the rotor
// is locked to its mount (Approximate's reflected inertia 1/2 I_m thetad_r^2 is joint-space
// only and carries no momentum). A rotor mounted on link 0 is part of the world and is left
// out: its spin energy 1/2 I_m thetad_r^2 is joint-space only too, its spin momentum is
// exchanged with the world. So, for a floating base, this is the momentum that free flight (tau = 0, no
// gravity) conserves in every mode, and R^T linear, R^T (angular - p x linear) are the
// free-flyer rows of B qd (R, p the trunk's pose).
Eigen::Matrix<double, 6, 1> momentum(const RefRobot& robot, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                     RefMode mode);

}  // namespace geardyn_test

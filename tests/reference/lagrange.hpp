// Test oracle: the Lagrange model of a gear-driven robot, eqs (13)-(19) of
// Sciavicco, Siciliano, Villani, "On dynamic modelling of gear-driven rigid robot
// manipulators", generalised to trees and to rotors on any link; in double precision.
// How it is computed (sharing no code with geardyn, no Newton-Euler recursion) is
// described in lagrange_oracle.hpp; lagrange.cpp compiles these functions once, into
// the library geardyn_reference that every test links.
#pragma once

#include "robot_description.hpp"

#include <Eigen/Dense>

#include <vector>

namespace geardyn_test {

// Which rotor kinetic energy enters the model.
enum class RefMode {
  // Eq (9) with the rotor angular velocity of eq (2) generalised to any mount M:
  // omega_m,i = omega_M + k_r,i qd_i z_m,i.
  Complete,
  // The usual "reflected inertia" model: the rotor is locked to its mount
  // (omega_m,i = omega_M) and 1/2 k_r,i^2 I_m,i qd_i^2 is added, i.e. eq (23)
  // without its last term; B gains k_r,i^2 I_m,i on the diagonal only.
  Approximate,
  // The rotor is locked to its mount and does not spin: its mass and inertia simply
  // ride with the mount link.
  Rigid,
};

// World pose of every link: T[0] is the base (identity), T[i] = T[lambda(i)] * A_i(q_i).
std::vector<Eigen::Matrix4d> linkTransforms(const RefRobot& robot, const Eigen::VectorXd& q);

// Inertia matrix B(q), eq (14), summed over links and rotors from their Jacobians.
Eigen::MatrixXd massMatrix(const RefRobot& robot, const Eigen::VectorXd& q, RefMode mode);

// Potential energy U(q), eq (15), and the gravity vector g(q) = dU/dq, eq (18).
double potentialEnergy(const RefRobot& robot, const Eigen::VectorXd& q);
Eigen::VectorXd gravityVector(const RefRobot& robot, const Eigen::VectorXd& q);

// dB/dq_k for k = 0..n-1, exact to rounding (forward-mode automatic differentiation).
std::vector<Eigen::MatrixXd> massMatrixPartials(const RefRobot& robot, const Eigen::VectorXd& q, RefMode mode);

// C(q, qd) from the Christoffel symbols of the first kind (eq 17), and C(q, qd) qd.
Eigen::MatrixXd coriolisMatrix(const RefRobot& robot, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                               RefMode mode);
Eigen::VectorXd coriolisVector(const RefRobot& robot, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                               RefMode mode);

// Inverse dynamics, eq (19): tau = B(q) qdd + C(q, qd) qd + g(q).
Eigen::VectorXd inverseDynamics(const RefRobot& robot, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                const Eigen::VectorXd& qdd, RefMode mode);

// Kinetic energy 1/2 qd^T B(q) qd (eq 13), and summed body by body from velocities
// obtained by differentiating the link poses (eqs 5, 9), as a check on eq (14).
double kineticEnergy(const RefRobot& robot, const Eigen::VectorXd& q, const Eigen::VectorXd& qd, RefMode mode);
double kineticEnergyFromBodyVelocities(const RefRobot& robot, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                       RefMode mode);

}  // namespace geardyn_test

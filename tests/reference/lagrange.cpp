// The double-precision functions of the Lagrange oracle (lagrange.hpp), compiled once
// for every test: the automatic differentiation behind them is the slowest code of the
// test suite to compile.
#include "lagrange.hpp"
#include "lagrange_oracle.hpp"

namespace geardyn_test {

std::vector<Eigen::Matrix4d> linkTransforms(const RefRobot& robot, const Eigen::VectorXd& q) {
  return linkTransforms<double>(robot, q);
}

Eigen::MatrixXd massMatrix(const RefRobot& robot, const Eigen::VectorXd& q, RefMode mode) {
  return massMatrix<double>(robot, q, mode);
}

double potentialEnergy(const RefRobot& robot, const Eigen::VectorXd& q) { return potentialEnergy<double>(robot, q); }

Eigen::VectorXd gravityVector(const RefRobot& robot, const Eigen::VectorXd& q) {
  return gravityVector<double>(robot, q);
}

// Partial derivatives dB/dq_k (k = 0..n-1) of the inertia matrix of eq (14), exact to
// rounding: B is evaluated with Eigen::AutoDiffScalar<Eigen::VectorXd> seeded on q.
std::vector<Eigen::MatrixXd> massMatrixPartials(const RefRobot& robot, const Eigen::VectorXd& q, RefMode mode) {
  using detail::JointSpaceScalar;
  const Eigen::Index n = q.size();
  detail::VectorX<JointSpaceScalar> q_ad(n);
  for (Eigen::Index k = 0; k < n; ++k) q_ad(k) = JointSpaceScalar(q(k), static_cast<int>(n), static_cast<int>(k));
  const detail::MatrixX<JointSpaceScalar> B = massMatrix<JointSpaceScalar>(robot, q_ad, mode);
  std::vector<Eigen::MatrixXd> dB(static_cast<std::size_t>(n), Eigen::MatrixXd::Zero(n, n));
  for (Eigen::Index a = 0; a < n; ++a) {
    for (Eigen::Index b = 0; b < n; ++b) {
      // An entry that never met q carries an empty derivative vector: its partials are 0.
      const Eigen::VectorXd& d = B(a, b).derivatives();
      for (Eigen::Index k = 0; k < d.size(); ++k) dB[static_cast<std::size_t>(k)](a, b) = d(k);
    }
  }
  return dB;
}

// Coriolis and centrifugal matrix C(q, qd) (the paper's H), eq (17):
//   C_ij = sum_k Gamma_ijk qd_k,  Gamma_ijk = 1/2 (db_ij/dq_k + db_ik/dq_j - db_jk/dq_i),
// the Christoffel symbols of the first kind, for which dB/dt - 2C is skew-symmetric.
Eigen::MatrixXd coriolisMatrix(const RefRobot& robot, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                               RefMode mode) {
  detail::checkSize("qd", qd.size(), robot);
  const std::vector<Eigen::MatrixXd> dB = massMatrixPartials(robot, q, mode);
  const Eigen::Index n = q.size();
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < n; ++j) {
      for (Eigen::Index k = 0; k < n; ++k) {
        const double christoffel = 0.5 * (dB[k](i, j) + dB[j](i, k) - dB[i](j, k));
        C(i, j) += christoffel * qd(k);
      }
    }
  }
  return C;
}

// Coriolis and centrifugal forces C(q, qd) qd, the second term of eq (16).
Eigen::VectorXd coriolisVector(const RefRobot& robot, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                               RefMode mode) {
  return coriolisMatrix(robot, q, qd, mode) * qd;
}

// Inverse dynamics, eq (19): tau = B(q) qdd + C(q, qd) qd + g(q), joint-side
// generalised forces without friction.
Eigen::VectorXd inverseDynamics(const RefRobot& robot, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                const Eigen::VectorXd& qdd, RefMode mode) {
  detail::checkSize("qdd", qdd.size(), robot);
  return massMatrix(robot, q, mode) * qdd + coriolisVector(robot, q, qd, mode) + gravityVector(robot, q);
}

// Kinetic energy as the quadratic form of eq (13): T = 1/2 qd^T B(q) qd.
double kineticEnergy(const RefRobot& robot, const Eigen::VectorXd& q, const Eigen::VectorXd& qd, RefMode mode) {
  detail::checkSize("qd", qd.size(), robot);
  return 0.5 * qd.dot(massMatrix(robot, q, mode) * qd);
}

// Kinetic energy summed body by body, eqs (5) and (9), as a check on the Jacobians
// and on eq (14). Velocities are not taken from the Jacobians: the linear velocity of
// each centre and the angular velocity of each link come from differentiating the
// link poses along q(t) = q + t qd (forward-mode automatic differentiation). A rotor
// spins with omega_M + k_r,i qd_i z_m,i (eq 2) in Complete mode, with omega_M
// otherwise; Approximate mode adds 1/2 k_r,i^2 I_m,i qd_i^2.
double kineticEnergyFromBodyVelocities(const RefRobot& robot, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                       RefMode mode) {
  using detail::TimeScalar;
  detail::checkSize("qd", qd.size(), robot);
  const Eigen::Index n = q.size();
  detail::VectorX<TimeScalar> q_t(n);
  for (Eigen::Index k = 0; k < n; ++k) q_t(k) = TimeScalar(q(k), Eigen::Matrix<double, 1, 1>(qd(k)));
  const auto T = linkTransforms<TimeScalar>(robot, q_t);
  double energy = 0.0;
  for (const detail::Body<TimeScalar>& body : detail::bodies(robot, T)) {
    const Eigen::Vector3d v = body.center.unaryExpr([](const TimeScalar& x) { return x.derivatives()(0); });
    const Eigen::Matrix3d inertia = body.inertia.unaryExpr([](const TimeScalar& x) { return x.value(); });
    Eigen::Vector3d omega = detail::angularVelocity(detail::rotationOf(T[body.link]));
    const bool rotor = body.spin_joint >= 0;
    const double spin_rate = rotor ? body.gear_ratio * qd(body.spin_joint) : 0.0;
    if (rotor && mode == RefMode::Complete) {
      omega += spin_rate * body.spin_axis.unaryExpr([](const TimeScalar& x) { return x.value(); });
    }
    energy += 0.5 * body.mass * v.squaredNorm() + 0.5 * omega.dot(inertia * omega);
    if (rotor && mode == RefMode::Approximate) {
      energy += 0.5 * body.axial_inertia * spin_rate * spin_rate;
    }
  }
  return energy;
}

}  // namespace geardyn_test

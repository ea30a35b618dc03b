// The double-precision functions of the Lagrange oracle (lagrange.hpp), compiled once
// for every test: the automatic differentiation behind them is the slowest code of the
// test suite to compile.
#include "lagrange.hpp"
#include "lagrange_oracle.hpp"

namespace geardyn_test {

namespace detail {

std::vector<Eigen::Matrix4d> localLinkTransformsAt(const RefRobot& robot, const Eigen::VectorXd& q0,
                                                   const Eigen::VectorXd& phi) {
  return localLinkTransforms<double>(robot, q0, phi);
}

Eigen::MatrixXd localMassMatrixAt(const RefRobot& robot, const Eigen::VectorXd& q0, const Eigen::VectorXd& phi,
                                  RefMode mode) {
  checkConfigurationSize("q", q0.size(), robot);
  return localMassMatrix<double>(robot, q0, phi, mode);
}

Eigen::MatrixXd localMassMatrixFromPoseDerivativesAt(const RefRobot& robot, const Eigen::VectorXd& q0,
                                                     const Eigen::VectorXd& phi, RefMode mode) {
  checkConfigurationSize("q", q0.size(), robot);
  return localMassMatrixFromPoseDerivatives<double>(robot, q0, phi, mode);
}

Eigen::MatrixXd geometricMassMatrixAt(const RefRobot& robot, const Eigen::VectorXd& q, RefMode mode) {
  return geometricMassMatrix<double>(robot, q, mode);
}

Eigen::VectorXd geometricGravityVectorAt(const RefRobot& robot, const Eigen::VectorXd& q) {
  return geometricGravityVector<double>(robot, q);
}

Eigen::VectorXd localGravityVectorAt(const RefRobot& robot, const Eigen::VectorXd& q0, const Eigen::VectorXd& phi) {
  checkConfigurationSize("q", q0.size(), robot);
  return localGravityVector<double>(robot, q0, phi);
}

// dB[k] = ∂B/∂x_k for the n seeded variables x of an AutoDiff n × n matrix B. An entry that
// never met x carries an empty derivative vector: its partials are 0.
std::vector<Eigen::MatrixXd> partialSlices(const MatrixX<JointSpaceScalar>& B, Eigen::Index n) {
  std::vector<Eigen::MatrixXd> dB(static_cast<std::size_t>(n), Eigen::MatrixXd::Zero(n, n));
  for (Eigen::Index a = 0; a < n; ++a) {
    for (Eigen::Index b = 0; b < n; ++b) {
      const Eigen::VectorXd& d = B(a, b).derivatives();
      for (Eigen::Index k = 0; k < d.size(); ++k) dB[static_cast<std::size_t>(k)](a, b) = d(k);
    }
  }
  return dB;
}

// B_phi(phi) (localMassMatrix) with phi seeded for Eigen::AutoDiffScalar<Eigen::VectorXd>,
// at phi = 0.
std::vector<Eigen::MatrixXd> localMassMatrixPartialsAt(const RefRobot& robot, const Eigen::VectorXd& q0,
                                                       RefMode mode) {
  checkRobot(robot);
  checkConfigurationSize("q", q0.size(), robot);
  const Eigen::Index n = velocitySize(robot);
  VectorX<JointSpaceScalar> q0_ad(q0.size()), phi(n);
  for (Eigen::Index k = 0; k < q0.size(); ++k) q0_ad(k) = JointSpaceScalar(q0(k));
  for (Eigen::Index k = 0; k < n; ++k) phi(k) = JointSpaceScalar(0.0, static_cast<int>(n), static_cast<int>(k));
  const MatrixX<JointSpaceScalar> B = localMassMatrix<JointSpaceScalar>(robot, q0_ad, phi, mode);
  return partialSlices(B, n);
}

std::vector<BodyMotion<double>> bodyMotionsAt(const RefRobot& robot, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                              RefMode mode) {
  if (hasMimicJoints(robot)) {
    const MimicExpansion e = mimicExpansion(robot);
    return bodyMotionsAt(e.all, expandConfiguration(robot, e, q), expandVelocity(robot, e, "qd", v), mode);
  }
  checkRobot(robot);
  checkConfigurationSize("q", q.size(), robot);
  checkVelocitySize("qd", v.size(), robot);
  VectorX<TimeScalar> q0_t(q.size()), phi_t(v.size());
  for (Eigen::Index k = 0; k < q.size(); ++k) q0_t(k) = TimeScalar(q(k));
  for (Eigen::Index k = 0; k < v.size(); ++k) phi_t(k) = TimeScalar(0.0, Eigen::Matrix<double, 1, 1>(v(k)));
  return bodyMotions<double>(robot, localLinkTransforms<TimeScalar>(robot, q0_t, phi_t), phi_t, mode);
}

// Nested forward AD in time: t is a TimeOf<TimeScalar> whose value is t (inner seed 1) and
// whose derivative is dt/dt = 1 (inner seed 0).
CurveMotion bodyMotionsAlongCurve(const RefRobot& robot, const Eigen::VectorXd& q0, const Eigen::VectorXd& v,
                                  const Eigen::VectorXd& a, RefMode mode) {
  using T2 = TimeOf<TimeScalar>;
  if (hasMimicJoints(robot)) {
    const MimicExpansion e = mimicExpansion(robot);
    return bodyMotionsAlongCurve(e.all, expandConfiguration(robot, e, q0), expandVelocity(robot, e, "v", v),
                                 expandVelocity(robot, e, "a", a), mode);
  }
  checkRobot(robot);
  checkConfigurationSize("q", q0.size(), robot);
  checkVelocitySize("v", v.size(), robot);
  checkVelocitySize("a", a.size(), robot);
  const Eigen::Matrix<double, 1, 1> one = Eigen::Matrix<double, 1, 1>::Ones();
  const Eigen::Matrix<double, 1, 1> zero = Eigen::Matrix<double, 1, 1>::Zero();
  Eigen::Matrix<TimeScalar, 1, 1> outer;
  outer(0) = TimeScalar(1.0, zero);
  const T2 t(TimeScalar(0.0, one), outer);
  VectorX<T2> q_t(q0.size()), phi(v.size());
  for (Eigen::Index k = 0; k < q0.size(); ++k) q_t(k) = T2(TimeScalar(q0(k)));
  for (Eigen::Index k = 0; k < v.size(); ++k) phi(k) = t * T2(v(k)) + T2(0.5) * t * t * T2(a(k));
  const std::vector<Transform<T2>> T = localLinkTransforms<T2>(robot, q_t, phi);
  CurveMotion result;
  result.bodies = bodyMotions<TimeScalar>(robot, T, phi, mode);
  result.trunk_twist.setZero();
  if (robot.floating_base) {
    const auto value = [](const T2& x) { return x.value(); };
    const auto rate = [](const T2& x) { return timeRate<TimeScalar>(x); };
    const Matrix3<TimeScalar> R = rotationOf(T[1]).unaryExpr(value), R_rate = rotationOf(T[1]).unaryExpr(rate);
    const Vector3<TimeScalar> p_rate = originOf(T[1]).unaryExpr(rate);
    result.trunk_twist << R.transpose() * p_rate, veeOfSkewPart<TimeScalar>((R.transpose() * R_rate).eval());
  }
  return result;
}

}  // namespace detail

Eigen::VectorXd integrate(const RefRobot& robot, const Eigen::VectorXd& q, const Eigen::VectorXd& delta) {
  detail::checkRobot(robot);
  detail::checkConfigurationSize("q", q.size(), robot);
  detail::checkVelocitySize("delta", delta.size(), robot);
  if (!robot.floating_base) return q + delta;
  const int n = static_cast<int>(robot.joints.size());
  Eigen::VectorXd result = q;
  for (int i = 2; i <= n; ++i) {
    if (robot.joints[i - 1].mimic == 0) result(configurationIndex(robot, i)) += delta(velocityIndex(robot, i));
  }
  // The trunk: T' = T exp6(delta[0..6)) (detail::exponentialSE3, which also checks the
  // quaternion through trunkTransform).
  const Eigen::Matrix4d T = detail::trunkTransform<double>(q) *
                            detail::exponentialSE3<double>(delta.segment<3>(0).eval(), delta.segment<3>(3).eval());
  result.head<3>() = T.block<3, 1>(0, 3);
  // The quaternion of Exp(w), (sin(theta/2) w/theta, cos(theta/2)), composed on the right.
  const Eigen::Vector3d w = delta.segment<3>(3);
  const double theta = w.norm();
  const double sinc_half = theta < 1e-8 ? 0.5 - theta * theta / 48.0 : std::sin(0.5 * theta) / theta;
  const Eigen::Quaterniond step(std::cos(0.5 * theta), sinc_half * w.x(), sinc_half * w.y(), sinc_half * w.z());
  const Eigen::Quaterniond current(q(6), q(3), q(4), q(5));
  result.segment<4>(3) = (current * step).coeffs();  // (x, y, z, w)
  // Pinocchio's sign: the quaternion nearer the input (|delta_ang| > pi would flip it).
  if (result.segment<4>(3).dot(q.segment<4>(3)) < 0.0) result.segment<4>(3) *= -1.0;
  return result;
}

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
// Floating base: dB_phi/dphi_k at phi = 0 (detail::localMassMatrixPartialsAt).
std::vector<Eigen::MatrixXd> massMatrixPartials(const RefRobot& robot, const Eigen::VectorXd& q, RefMode mode) {
  using detail::JointSpaceScalar;
  if (robot.floating_base) return detail::localMassMatrixPartialsAt(robot, q, mode);
  const Eigen::Index n = q.size();
  detail::VectorX<JointSpaceScalar> q_ad(n);
  for (Eigen::Index k = 0; k < n; ++k) q_ad(k) = JointSpaceScalar(q(k), static_cast<int>(n), static_cast<int>(k));
  const detail::MatrixX<JointSpaceScalar> B = massMatrix<JointSpaceScalar>(robot, q_ad, mode);
  return detail::partialSlices(B, n);
}

// Coriolis and centrifugal matrix C(q, qd) (the paper's H), eq (17):
//   C_ij = sum_k Gamma_ijk qd_k,  Gamma_ijk = 1/2 (db_ij/dq_k + db_ik/dq_j - db_jk/dq_i),
// the Christoffel symbols of the first kind, for which dB/dt - 2C is skew-symmetric.
// Floating base: these are C_phi's, in the local coordinates; the body-twist convention
// adds 1/2 B Lambda (lagrange_oracle.hpp), Lambda's only non-zero block being
// ad_v = [[w x, v_lin x], [0, w x]] in its first six rows and columns.
Eigen::MatrixXd coriolisMatrix(const RefRobot& robot, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                               RefMode mode) {
  detail::checkVelocitySize("qd", qd.size(), robot);
  const std::vector<Eigen::MatrixXd> dB = massMatrixPartials(robot, q, mode);
  const Eigen::Index n = static_cast<Eigen::Index>(dB.size());
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < n; ++j) {
      for (Eigen::Index k = 0; k < n; ++k) {
        const double christoffel = 0.5 * (dB[k](i, j) + dB[j](i, k) - dB[i](j, k));
        C(i, j) += christoffel * qd(k);
      }
    }
  }
  if (robot.floating_base) {
    const Eigen::Vector3d v_lin = qd.segment<3>(0), w = qd.segment<3>(3);
    Eigen::Matrix<double, 6, 6> ad = Eigen::Matrix<double, 6, 6>::Zero();
    ad.topLeftCorner<3, 3>() = detail::skew<double>(w);
    ad.topRightCorner<3, 3>() = detail::skew<double>(v_lin);
    ad.bottomRightCorner<3, 3>() = detail::skew<double>(w);
    C.leftCols<6>() += 0.5 * massMatrix(robot, q, mode).leftCols<6>() * ad;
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
  detail::checkVelocitySize("qdd", qdd.size(), robot);
  return massMatrix(robot, q, mode) * qdd + coriolisVector(robot, q, qd, mode) + gravityVector(robot, q);
}

Eigen::VectorXd forwardDynamics(const RefRobot& robot, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                const Eigen::VectorXd& tau, RefMode mode) {
  detail::checkVelocitySize("tau", tau.size(), robot);
  return massMatrix(robot, q, mode).llt().solve(tau - coriolisVector(robot, q, qd, mode) - gravityVector(robot, q));
}

// Kinetic energy as the quadratic form of eq (13): T = 1/2 qd^T B(q) qd.
double kineticEnergy(const RefRobot& robot, const Eigen::VectorXd& q, const Eigen::VectorXd& qd, RefMode mode) {
  detail::checkVelocitySize("qd", qd.size(), robot);
  return 0.5 * qd.dot(massMatrix(robot, q, mode) * qd);
}

// Kinetic energy summed body by body, eqs (5) and (9), as a check on the Jacobians
// and on eq (14). Velocities are not taken from the Jacobians: the linear velocity of
// each centre and the angular velocity of each link come from differentiating the
// link poses along q(t) = q + t qd (forward-mode automatic differentiation). A rotor
// spins with omega_M + thetad_r z_m (eq 2, thetad_r = sum_j gamma_rj qd_j) in Complete mode,
// with omega_M otherwise; Approximate mode adds 1/2 I_m thetad_r^2. Floating base: along
// q (+) t qd instead (detail::bodyMotionsAt). Mimic joints: the expanded robot's energy at
// (expand(q), M qd).
double kineticEnergyFromBodyVelocities(const RefRobot& robot, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                       RefMode mode) {
  using detail::TimeScalar;
  if (detail::hasMimicJoints(robot)) {
    const detail::MimicExpansion e = detail::mimicExpansion(robot);
    return kineticEnergyFromBodyVelocities(e.all, detail::expandConfiguration(robot, e, q),
                                           detail::expandVelocity(robot, e, "qd", qd), mode);
  }
  if (robot.floating_base) {
    double energy = 0.0;
    for (const detail::BodyMotion<double>& body : detail::bodyMotionsAt(robot, q, qd, mode)) {
      energy += 0.5 * body.mass * body.velocity.squaredNorm() +
                0.5 * body.angular_velocity.dot(body.inertia * body.angular_velocity);
      if (!body.spin_row.empty() && mode == RefMode::Approximate) {
        energy += 0.5 * body.axial_inertia * body.spin_rate * body.spin_rate;
      }
    }
    return energy;
  }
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
    const bool rotor = !body.spin_row.empty();
    const double spin_rate =
        rotor ? detail::spinRate<double>(body.spin_row, [&qd](Eigen::Index k) { return qd(k); }) : 0.0;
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

// Momentum body by body, from velocities by differentiating the poses along q (+) t qd.
// A rotor mounted on link 0 belongs to the world and is left out.
Eigen::Matrix<double, 6, 1> momentum(const RefRobot& robot, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                     RefMode mode) {
  Eigen::Vector3d linear = Eigen::Vector3d::Zero(), angular = Eigen::Vector3d::Zero();
  for (const detail::BodyMotion<double>& body : detail::bodyMotionsAt(robot, q, qd, mode)) {
    if (body.link == 0) continue;
    const Eigen::Vector3d p = body.mass * body.velocity;
    linear += p;
    angular += body.center.cross(p) + body.inertia * body.angular_velocity;
  }
  Eigen::Matrix<double, 6, 1> h;
  h << linear, angular;
  return h;
}

}  // namespace geardyn_test

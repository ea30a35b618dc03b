// Numerical limits: a 1000-link chain, extreme gear ratios and rotor inertias, huge joint
// rates, and non-finite inputs. Accuracy is judged against the same algorithms in long
// double (the physics itself is tested against the Lagrange model elsewhere) and against
// the power balance with dT/dt differentiated exactly.
#include "reference/random_robot.hpp"
#include "support/from_reference.hpp"

#include <geardyn/geardyn.hpp>
#include <gtest/gtest.h>
#include <unsupported/Eigen/AutoDiff>

#include <cmath>
#include <limits>
#include <random>

namespace limits_test {

using geardyn::JointType;
using geardyn::RotorModel;
using Eigen::VectorXd;
using LongModel = geardyn::Model<long double>;
using LongVector = geardyn::VectorX<long double>;

using geardyn_test::randomVector;
using geardyn_test::detail::uniform;  // reference/random_robot.hpp

Eigen::Vector3d unitVector(std::mt19937& rng) {
  return Eigen::Vector3d(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1)).normalized();
}

// A serial chain of n small links (5–10 cm, 0.1–1 kg), random axes, every tenth joint
// prismatic, every joint driven through a rotor on its parent with gear ratio of magnitude
// `gear_ratio` and axial inertia `rotor_inertia`.
geardyn::Model<double> chain(int n, std::mt19937& rng, double gear_ratio, double rotor_inertia) {
  geardyn::ModelBuilder<double> builder;
  for (int i = 1; i <= n; ++i) {
    const Eigen::Vector3d xyz = uniform(rng, 0.05, 0.1) * unitVector(rng);
    const Eigen::Vector3d rpy(uniform(rng, -3, 3), uniform(rng, -1.5, 1.5), uniform(rng, -3, 3));
    geardyn::Inertial<double> inertial;
    inertial.mass = uniform(rng, 0.1, 1.0);
    inertial.com = 0.05 * unitVector(rng);
    inertial.inertia = inertial.mass * 1e-3 * Eigen::Vector3d(uniform(rng, 1, 2), uniform(rng, 1, 2), uniform(rng, 1, 2)).asDiagonal();
    builder.addJoint(i % 10 == 0 ? JointType::Prismatic : JointType::Revolute, i - 1,
                     geardyn::Placement<double>::fromXyzRpy(xyz, rpy), unitVector(rng), inertial);
    geardyn::Rotor<double> rotor;
    rotor.gear_ratio = (i % 3 == 0 ? -1 : 1) * gear_ratio;
    rotor.axial_inertia = rotor_inertia;
    rotor.transverse_inertia = rotor_inertia;
    rotor.mass = 0.05;
    builder.setRotor(i, rotor);
  }
  return builder.build();
}

// max_i |a_i − b_i| / ‖b‖∞.
double relativeError(const VectorXd& a, const LongVector& b) {
  const VectorXd reference = b.cast<double>();
  return (a - reference).cwiseAbs().maxCoeff() / reference.cwiseAbs().maxCoeff();
}

TEST(Limits, ThousandLinkChainKeepsThePowerBalance) {
  using Time = Eigen::AutoDiffScalar<Eigen::Matrix<double, 1, 1>>;  // d/dt along the motion
  std::mt19937 rng(1000);
  const int n = 1000;
  const geardyn::Model<double> model = chain(n, rng, 100.0, 1e-4);
  geardyn::Data<double> data(model);
  const VectorXd q = randomVector(rng, n, 3.0), dq = randomVector(rng, n, 0.1), ddq = randomVector(rng, n, 1.0);
  const VectorXd tau = geardyn::rnea(model, data, q, dq, ddq);
  ASSERT_TRUE(tau.allFinite());
  const VectorXd g = geardyn::gravity(model, data, q);
  const double power = dq.dot(tau - g);

  // T(q(t), q̇(t)) with q̇ = dq/dt and q̈ = dq̇/dt, differentiated exactly.
  const geardyn::Model<Time> timed = model.cast<Time>();
  geardyn::Data<Time> timed_data(timed);
  geardyn::VectorX<Time> q_t(n), dq_t(n);
  for (int i = 0; i < n; ++i) {
    q_t[i] = Time(q[i], Eigen::Matrix<double, 1, 1>(dq[i]));
    dq_t[i] = Time(dq[i], Eigen::Matrix<double, 1, 1>(ddq[i]));
  }
  const double dT_dt = geardyn::kineticEnergy(timed, timed_data, q_t, dq_t).derivatives()[0];
  const double scale = dq.cwiseAbs().dot(tau.cwiseAbs() + g.cwiseAbs());
  EXPECT_LT(std::abs(power - dT_dt), 1e-9 * scale) << "power " << power << ", dT/dt " << dT_dt << ", scale " << scale;
  std::cout << "1000 links: |q̇ᵀ(τ − g) − dT/dt| = " << std::abs(power - dT_dt) << " of Σ|q̇||τ| + |q̇||g| = " << scale
            << "\n";
}

// Gear ratios 1e-3..1e4 and rotor inertias 1e-9..1 kg m²: the double results equal the long
// double ones to a few ε of the torques (no cancellation at these states), and the rotor
// coupling τ_complete − τ_approximate, linear in k_r I_m, keeps its shape over the whole
// range, up to the cancellation that taking the difference implies.
TEST(Limits, ExtremeGearRatiosAndRotorInertiasLoseNoAccuracy) {
  const auto coupling = [](double ratio, double inertia, VectorXd* complete) {
    std::mt19937 rng(7);  // the same kinematics and state for every pair
    const geardyn::Model<double> model = chain(8, rng, ratio, inertia);
    const VectorXd q = randomVector(rng, 8, 3.0), dq = randomVector(rng, 8, 2.0), ddq = randomVector(rng, 8, 2.0);
    geardyn::Data<double> data(model);
    *complete = geardyn::rnea(model, data, q, dq, ddq);  // a copy: rnea returns data.tau
    return VectorXd((*complete - geardyn::rnea(model, data, q, dq, ddq, RotorModel::Approximate)) / (ratio * inertia));
  };
  VectorXd tau;
  const VectorXd shape = coupling(1e2, 1e-3, &tau);
  ASSERT_GT(shape.cwiseAbs().maxCoeff(), 1e-3);
  for (const double ratio : {1e-3, 1e-1, 1.0, 1e2, 1e4}) {
    for (const double inertia : {1e-9, 1e-6, 1e-3, 1.0}) {
      std::mt19937 rng(7);
      const geardyn::Model<double> model = chain(8, rng, ratio, inertia);
      const VectorXd q = randomVector(rng, 8, 3.0), dq = randomVector(rng, 8, 2.0), ddq = randomVector(rng, 8, 2.0);
      geardyn::Data<double> data(model);
      const LongModel precise = model.cast<long double>();
      geardyn::Data<long double> precise_data(precise);
      const LongVector ql = q.cast<long double>(), dql = dq.cast<long double>(), ddql = ddq.cast<long double>();
      for (RotorModel mode : {RotorModel::Complete, RotorModel::Approximate}) {
        const VectorXd tau_mode = geardyn::rnea(model, data, q, dq, ddq, mode);
        EXPECT_LT(relativeError(tau_mode, geardyn::rnea(precise, precise_data, ql, dql, ddql, mode)), 1e-13)
            << "k_r " << ratio << ", I_m " << inertia;
        const Eigen::MatrixXd B = geardyn::massMatrix(model, data, q, mode);
        const Eigen::MatrixXd B_precise = geardyn::massMatrix(precise, precise_data, ql, mode).cast<double>();
        EXPECT_LT((B - B_precise).cwiseAbs().maxCoeff(), 1e-13 * B_precise.cwiseAbs().maxCoeff());
        EXPECT_LT(relativeError(geardyn::regressor(model, data, q, dq, ddq, mode) * geardyn::parameters(model),
                                geardyn::rnea(precise, precise_data, ql, dql, ddql, mode)),
                  1e-12);
      }
      // The difference of torques of size ‖τ‖ loses ε ‖τ‖ / (k_r I_m ‖shape‖) relative.
      const VectorXd scaled = coupling(ratio, inertia, &tau);
      const double cancellation = tau.cwiseAbs().maxCoeff() / (ratio * inertia * shape.cwiseAbs().maxCoeff());
      const double error = (scaled - shape).cwiseAbs().maxCoeff() / shape.cwiseAbs().maxCoeff();
      EXPECT_LT(error, 1e-12 + 100 * std::numeric_limits<double>::epsilon() * cancellation)
          << "k_r " << ratio << ", I_m " << inertia;
    }
  }
}

TEST(Limits, HugeJointRatesAndAccelerationsStayAccurate) {
  std::mt19937 rng(11);
  const geardyn::Model<double> model = chain(12, rng, 80.0, 1e-4);
  geardyn::Data<double> data(model);
  const LongModel precise = model.cast<long double>();
  geardyn::Data<long double> precise_data(precise);
  for (const double magnitude : {1e3, 1e6}) {
    const VectorXd q = randomVector(rng, 12, magnitude), dq = randomVector(rng, 12, magnitude),
                   ddq = randomVector(rng, 12, magnitude);
    const VectorXd tau = geardyn::rnea(model, data, q, dq, ddq);
    ASSERT_TRUE(tau.allFinite());
    // sin and cos of q ~ 1e6 are exact to an ulp of the angle; the products then lose
    // nothing beyond the rounding of terms of size |q̇|²: relative to ‖τ‖.
    const LongVector ql = q.cast<long double>(), dql = dq.cast<long double>(), ddql = ddq.cast<long double>();
    EXPECT_LT(relativeError(tau, geardyn::rnea(precise, precise_data, ql, dql, ddql)), 1e-12) << magnitude;
    EXPECT_LT(relativeError(geardyn::regressor(model, data, q, dq, ddq) * geardyn::parameters(model),
                            geardyn::rnea(precise, precise_data, ql, dql, ddql)),
              1e-12);
    // Forward dynamics recovers q̈ = B⁻¹ (τ − h): at |q̇| ~ 1e6, h dwarfs B q̈, so q̈ is only
    // as good as ε ‖B⁻¹‖ (‖τ‖ + ‖h‖) — the conditioning of the problem, not of the algorithm.
    const VectorXd h = geardyn::nonlinearEffects(model, data, q, dq);
    const Eigen::MatrixXd B = geardyn::massMatrix(model, data, q);
    const double inverse_norm = 1 / Eigen::JacobiSVD<Eigen::MatrixXd>(B).singularValues().minCoeff();
    const double bound = 1e-12 + 100 * std::numeric_limits<double>::epsilon() * inverse_norm *
                                     (tau.norm() + h.norm()) / ddq.cwiseAbs().maxCoeff();
    EXPECT_LT(relativeError(geardyn::aba(model, data, q, dq, tau), ddq.cast<long double>()), bound) << magnitude;
    EXPECT_LT(relativeError(geardyn::forwardDynamics(model, data, q, dq, tau), ddq.cast<long double>()), bound)
        << magnitude;
  }
}

// The documented behaviour for NaN and infinity (docs/reliability.md, "Non-finite input"): the dynamics
// functions check sizes, not values, and propagate non-finite inputs into their results;
// forwardDynamics refuses a non-finite B; identify refuses a non-finite sample. Never a
// crash.
TEST(Limits, NonFiniteInputsPropagateOrAreRefused) {
  std::mt19937 rng(13);
  const geardyn::Model<double> model = chain(6, rng, 50.0, 1e-4);
  geardyn::Data<double> data(model);
  const VectorXd finite = randomVector(rng, 6, 1.0);
  for (const double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    VectorXd q = finite;
    q[2] = bad;
    VectorXd dq = finite;
    dq[2] = bad;
    EXPECT_FALSE(geardyn::rnea(model, data, q, finite, finite).allFinite());
    EXPECT_FALSE(geardyn::rnea(model, data, finite, dq, finite).allFinite());
    EXPECT_FALSE(geardyn::rnea(model, data, finite, finite, dq).allFinite());
    EXPECT_FALSE(geardyn::gravity(model, data, q).allFinite());
    EXPECT_FALSE(geardyn::nonlinearEffects(model, data, finite, dq).allFinite());
    EXPECT_FALSE(geardyn::massMatrix(model, data, q).allFinite());
    EXPECT_FALSE(geardyn::coriolisMatrix(model, data, finite, dq).allFinite());
    EXPECT_FALSE(geardyn::regressor(model, data, finite, dq, finite).allFinite());
    EXPECT_FALSE(geardyn::aba(model, data, finite, dq, finite).allFinite());
    EXPECT_FALSE(std::isfinite(geardyn::kineticEnergy(model, data, finite, dq)));
    EXPECT_THROW(geardyn::forwardDynamics(model, data, q, finite, finite), std::invalid_argument);
    EXPECT_FALSE(geardyn::forwardDynamics(model, data, finite, dq, finite).allFinite());
    // The finite calls afterwards are unaffected: nothing non-finite stays in Data.
    EXPECT_TRUE(geardyn::rnea(model, data, finite, finite, finite).allFinite());
    EXPECT_TRUE(geardyn::forwardDynamics(model, data, finite, finite, finite).allFinite());

    const auto base = geardyn::baseParameters(model);
    std::vector<geardyn::Sample<double>> samples(20, {finite, finite, finite, finite});
    samples[4].tau[1] = bad;
    try {
      geardyn::identify(model, base, samples);
      ADD_FAILURE() << "identify accepted a non-finite torque";
    } catch (const std::invalid_argument& error) {
      EXPECT_NE(std::string(error.what()).find("sample 4: tau[1] is not finite"), std::string::npos) << error.what();
    }
  }
}

}  // namespace limits_test

// coriolisMatrix against the Lagrange model (tests/reference/lagrange.hpp: the Christoffel
// symbols of eq 17 from exact ∂B/∂q by automatic differentiation), against rnea's
// velocity terms, and Ḃ − 2C skew-symmetric, on random chains and trees in the three
// rotor models.
#include "elbow_closed_form.hpp"
#include "support/random_case.hpp"
#include "support/elbow_model.hpp"
#include "reference/lagrange.hpp"
#include "reference/random_robot.hpp"
#include "support/from_reference.hpp"
#include "support/rnea_columns.hpp"
#include "support/relative_error.hpp"

#include <geardyn/coriolis.hpp>
#include <geardyn/geardyn.hpp>
#include <gtest/gtest.h>
#include <unsupported/Eigen/AutoDiff>

#include <algorithm>
#include <cstdio>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace coriolis_test {

using Eigen::MatrixXd;
using Eigen::VectorXd;
using geardyn::RotorModel;
using geardyn_test::RefMode;
using geardyn_test::RefRobot;

const int kRandomModels = geardyn_test::randomModels(120);
constexpr double kRelativeTolerance = 1e-9;

using geardyn_test::relativeError;

using geardyn_test::RandomCase;

// Chains and trees alternate; up to 12 joints, prismatic joints, rotors on any link with
// random axes (random_robot.hpp).
RandomCase randomCase(int index) {
  geardyn_test::CaseOptions options;
  options.seed = 5000 + index;
  options.robot.dof = 0;
  options.robot.tree = index % 2 == 1;
  options.robot.random_gravity = index % 3 == 0;
  return geardyn_test::randomCase(options);
}

// Ḃ = Σ_k ∂B/∂q_k q̇_k, exact: the reference's automatic derivatives of eq 14.
MatrixXd massMatrixRate(const RefRobot& robot, const VectorXd& q, const VectorXd& dq, RefMode mode) {
  const std::vector<MatrixXd> partials = geardyn_test::massMatrixPartials(robot, q, mode);
  MatrixXd rate = MatrixXd::Zero(q.size(), q.size());
  for (Eigen::Index k = 0; k < q.size(); ++k) rate += partials[static_cast<std::size_t>(k)] * dq[k];
  return rate;
}

struct Worst {
  double christoffel = 0, velocity_terms = 0, skew = 0;
};

void expectMatchesReference(geardyn_test::RotorBodies bodies, RefMode mode, const char* label) {
  Worst worst;
  int rotors_off_parent = 0, rotors_below_joint = 0, prismatic = 0, trees = 0, coupled = 0;
  for (int index = 0; index < kRandomModels; ++index) {
    const RandomCase c = randomCase(index);
    const geardyn::Model<double> model = geardyn_test::toModel(c.robot, bodies);
    geardyn::Data<double> data(model);
    const RotorModel rotor_model = geardyn_test::toRotorModel(mode);
    const MatrixXd C = geardyn::coriolisMatrix(model, data, c.q, c.dq, rotor_model);
    const MatrixXd expected = geardyn_test::coriolisMatrix(c.robot, c.q, c.dq, mode);

    // The Christoffel-symbol C itself (eq 17), entry by entry.
    const double christoffel = relativeError(C, expected);
    EXPECT_LT(christoffel, kRelativeTolerance) << label << " model " << index << " (n = " << model.nv()
                                               << ")\n geardyn:\n" << C << "\n Lagrange:\n" << expected;
    // C q̇ = rnea(q, q̇, 0) − g(q): the velocity terms of Newton–Euler.
    const VectorXd rnea_terms = geardyn_test::velocityTermsByRnea(model, c.q, c.dq, rotor_model);
    const double velocity_terms = relativeError(C * c.dq, rnea_terms);
    EXPECT_LT(velocity_terms, kRelativeTolerance) << label << " model " << index;
    // Ḃ − 2C skew-symmetric, i.e. C + Cᵀ = Ḃ, with the exact Ḃ.
    const MatrixXd B_rate = massMatrixRate(c.robot, c.q, c.dq, mode);
    const double skew = relativeError(C + C.transpose(), B_rate);
    EXPECT_LT(skew, kRelativeTolerance) << label << " model " << index;
    worst.christoffel = std::max(worst.christoffel, christoffel);
    worst.velocity_terms = std::max(worst.velocity_terms, velocity_terms);
    worst.skew = std::max(worst.skew, skew);

    // The rotor coupling is far above the tolerance, so the comparison tells the modes apart.
    const RefMode other = mode == RefMode::Complete ? RefMode::Approximate : RefMode::Complete;
    coupled += relativeError(geardyn_test::coriolisMatrix(c.robot, c.q, c.dq, other), expected) > 1e-6;
    for (int i = 1; i <= model.jointCount(); ++i) {
      const auto& joint = c.robot.joints[i - 1];
      rotors_off_parent += joint.has_rotor && joint.rotor_mount >= 0 && joint.rotor_mount != joint.parent;
      // A rotor on link i or below it: joint i moves the rotor's own mount.
      if (joint.has_rotor && joint.rotor_mount >= i) {
        int link = joint.rotor_mount;
        while (link > i) link = c.robot.joints[link - 1].parent;
        rotors_below_joint += link == i;
      }
      prismatic += joint.prismatic;
      trees += joint.parent != i - 1;
    }
  }
  std::printf("[ worst    ] %s: C vs Christoffel %.2e, C dq vs rnea %.2e, C + C^T vs dB/dt %.2e\n", label,
              worst.christoffel, worst.velocity_terms, worst.skew);
  // The random models exercise what the test claims to cover.
  EXPECT_GT(rotors_off_parent, kRandomModels * 2 / 5);
  EXPECT_GT(rotors_below_joint, kRandomModels / 12);
  EXPECT_GT(prismatic, kRandomModels * 2 / 5);
  EXPECT_GT(trees, kRandomModels * 2 / 5);
  if (mode != RefMode::Rigid) {
    EXPECT_GT(coupled, kRandomModels / 3);
  }
}

TEST(Coriolis, CompleteModelEqualsChristoffelSymbols) {
  expectMatchesReference(geardyn_test::RotorBodies::Separate, RefMode::Complete, "complete");
}

TEST(Coriolis, ApproximateModelEqualsChristoffelSymbols) {
  expectMatchesReference(geardyn_test::RotorBodies::Separate, RefMode::Approximate, "approximate");
}

TEST(Coriolis, RigidModelEqualsChristoffelSymbols) {
  expectMatchesReference(geardyn_test::RotorBodies::Separate, RefMode::Rigid, "rigid");
}

TEST(Coriolis, RotorRigidBodyAlreadyInMountInertial) {
  expectMatchesReference(geardyn_test::RotorBodies::InMountInertial, RefMode::Complete, "in mount inertial");
}

TEST(Coriolis, ElbowEqualsSectionSevenClosedForm) {
  // The paper's H for the Section 7 elbow (tests/elbow_closed_form.hpp, docs/elbow.md),
  // with its rotor terms ½ k_r3 c_2 q̇ π_9. PUMA-like numbers, all three rotors coupled.
  namespace elbow = geardyn_test::elbow;
  elbow::ElbowBodies b;
  b.a2 = 0.4318;
  b.a3 = 0.4318;
  b.kr1 = -62.61;
  b.kr2 = 107.82;
  b.kr3 = -53.71;
  b.ml1 = 10;
  b.cl1 = Eigen::Vector3d(0.01, -0.1, 0.02);
  b.Il1 = Eigen::Vector3d(0.15, 0.2, 0.12).asDiagonal();
  b.ml2 = 17.4;
  b.xl2 = -0.25;
  b.Il2xx = 0.13;
  b.Il2yy = 0.52;
  b.Il2zz = 0.54;
  b.ml3 = 4.8;
  b.xl3 = -0.2;
  b.Il3xx = 0.066;
  b.Il3yy = 0.086;
  b.Il3zz = 0.03;
  b.mm1 = b.mm2 = b.mm3 = 1.0;
  b.It1 = b.It2 = b.It3 = 150e-6;
  b.Im1 = b.Im2 = b.Im3 = 200e-6;
  b.cm1 = Eigen::Vector3d(0, 0, 0.2);
  b.cm2 = Eigen::Vector3d(0.05, -0.03, 0.1);
  b.xm3 = -0.3;
  const geardyn::Model<double> model = elbow::elbowModel(b);
  geardyn::Data<double> data(model);
  const elbow::ElbowParams params = elbow::augment(b);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Vector3d q = M_PI * Eigen::Vector3d::Random(), dq = 3.0 * Eigen::Vector3d::Random();
    const Eigen::Matrix3d H = elbow::coriolisMatrix(params, q, dq);
    const Eigen::Matrix3d C = geardyn::coriolisMatrix(model, data, q, dq);
    EXPECT_LT(relativeError(C, H), kRelativeTolerance)
        << "trial " << trial << "\n geardyn:\n" << C << "\n closed form:\n" << H;
  }
}

TEST(Coriolis, ApproximateEqualsRigid) {
  // The usual model's k_r² I_m on B's diagonal is constant: no C of its own.
  for (int index = 0; index < geardyn_test::randomModels(20); ++index) {
    const RandomCase c = randomCase(index);
    const geardyn::Model<double> model = geardyn_test::toModel(c.robot);
    geardyn::Data<double> data(model);
    const MatrixXd approximate = geardyn::coriolisMatrix(model, data, c.q, c.dq, RotorModel::Approximate);
    const MatrixXd rigid = geardyn::coriolisMatrix(model, data, c.q, c.dq, RotorModel::Rigid);
    EXPECT_EQ(approximate, rigid) << "model " << index;
  }
}

TEST(Coriolis, SkewSymmetryWithFiniteDifferenceOfB) {
  // Ḃ by central differences of B(q) along q̇, B from n rnea columns: an independent path.
  const double h = 1e-5;
  double worst = 0;
  for (int index = 0; index < geardyn_test::randomModels(40); ++index) {
    const RandomCase c = randomCase(index);
    const geardyn::Model<double> model = geardyn_test::toModel(c.robot);
    geardyn::Data<double> data(model);
    for (const RotorModel rotor_model : {RotorModel::Complete, RotorModel::Approximate, RotorModel::Rigid}) {
      const MatrixXd C = geardyn::coriolisMatrix(model, data, c.q, c.dq, rotor_model);
      const VectorXd plus = c.q + h * c.dq, minus = c.q - h * c.dq;
      const MatrixXd B_rate = (geardyn_test::massMatrixByRnea(model, plus, rotor_model) -
                               geardyn_test::massMatrixByRnea(model, minus, rotor_model)) /
                              (2 * h);
      const MatrixXd N = B_rate - 2 * C;
      const double asymmetry = (N + N.transpose()).cwiseAbs().maxCoeff() / std::max(C.cwiseAbs().maxCoeff(), 1.0);
      EXPECT_LT(asymmetry, 1e-6) << "model " << index << " mode " << static_cast<int>(rotor_model);
      worst = std::max(worst, asymmetry);
    }
  }
  std::printf("[ worst    ] (dB/dt - 2C) + its transpose, dB/dt by central differences (h = 1e-5): %.2e\n", worst);
}

TEST(Coriolis, MatrixIsLinearInVelocityAndSymmetricInItsTwoArguments) {
  // C(q, u) w = C(q, w) u: the Christoffel symbols Γ_ijk are symmetric in j, k.
  for (int index = 0; index < geardyn_test::randomModels(20); ++index) {
    const RandomCase c = randomCase(index);
    const geardyn::Model<double> model = geardyn_test::toModel(c.robot);
    geardyn::Data<double> data(model);
    std::mt19937 rng(900 + index);
    const VectorXd u = geardyn_test::randomVector(rng, model.nv(), 2.0);
    const VectorXd w = geardyn_test::randomVector(rng, model.nv(), 2.0);
    const VectorXd Cu_w = geardyn::coriolisMatrix(model, data, c.q, u) * w;
    const VectorXd Cw_u = geardyn::coriolisMatrix(model, data, c.q, w) * u;
    EXPECT_LT(relativeError(Cu_w, Cw_u), 1e-12) << "model " << index;
    const MatrixXd C_sum = geardyn::coriolisMatrix(model, data, c.q, (u + 3 * w).eval());
    const MatrixXd C_u = geardyn::coriolisMatrix(model, data, c.q, u);
    const MatrixXd C_w = geardyn::coriolisMatrix(model, data, c.q, w);
    EXPECT_LT(relativeError(C_sum, C_u + 3 * C_w), 1e-12) << "model " << index;
  }
}

TEST(Coriolis, ReturnsDataCoriolis) {
  const RandomCase c = randomCase(3);
  const geardyn::Model<double> model = geardyn_test::toModel(c.robot);
  geardyn::Data<double> data(model);
  const Eigen::MatrixXd& C = geardyn::coriolisMatrix(model, data, c.q, c.dq);
  EXPECT_EQ(&C, &data.coriolis);
  EXPECT_EQ(C.rows(), model.nv());
  EXPECT_EQ(C.cols(), model.nv());
  // A second call overwrites, it does not accumulate.
  const MatrixXd first = C;
  geardyn::coriolisMatrix(model, data, c.q, c.dq);
  EXPECT_EQ(first, data.coriolis);
}

TEST(Coriolis, ZeroVelocityGivesZero) {
  const RandomCase c = randomCase(4);
  const geardyn::Model<double> model = geardyn_test::toModel(c.robot);
  geardyn::Data<double> data(model);
  const VectorXd zero = VectorXd::Zero(model.nv());
  EXPECT_EQ(geardyn::coriolisMatrix(model, data, c.q, zero).cwiseAbs().maxCoeff(), 0.0);
}

TEST(Coriolis, SizeErrorsNameTheArgument) {
  const RandomCase c = randomCase(6);
  const geardyn::Model<double> model = geardyn_test::toModel(c.robot);
  const int n = model.nv();
  geardyn::Data<double> data(model);
  const auto message = [&](auto&& call) {
    try {
      call();
    } catch (const std::invalid_argument& error) {
      return std::string(error.what());
    }
    return std::string("no exception");
  };
  const VectorXd good = VectorXd::Zero(n), bad = VectorXd::Zero(n + 1);
  const std::string q_error = message([&] { geardyn::coriolisMatrix(model, data, bad, good); });
  EXPECT_NE(q_error.find("coriolisMatrix: q has size"), std::string::npos) << q_error;
  const std::string dq_error = message([&] { geardyn::coriolisMatrix(model, data, good, bad); });
  EXPECT_NE(dq_error.find("coriolisMatrix: dq has size"), std::string::npos) << dq_error;
  int other_index = 0;
  while (static_cast<int>(randomCase(other_index).robot.joints.size()) == n) ++other_index;
  const geardyn::Model<double> other = geardyn_test::toModel(randomCase(other_index).robot);
  geardyn::Data<double> other_data(other);
  const std::string data_error = message([&] { geardyn::coriolisMatrix(model, other_data, good, good); });
  EXPECT_NE(data_error.find("coriolisMatrix: data was made for"), std::string::npos) << data_error;
}

TEST(Coriolis, FloatAgreesWithDouble) {
  for (int index = 0; index < geardyn_test::randomModels(30); ++index) {
    const RandomCase c = randomCase(index);
    const geardyn::Model<double> model = geardyn_test::toModel(c.robot);
    geardyn::Data<double> data(model);
    const geardyn::Model<float> model_float = model.cast<float>();
    geardyn::Data<float> data_float(model_float);
    const Eigen::MatrixXf C =
        geardyn::coriolisMatrix(model_float, data_float, c.q.cast<float>().eval(), c.dq.cast<float>().eval());
    EXPECT_LT(relativeError(C.cast<double>(), geardyn::coriolisMatrix(model, data, c.q, c.dq)), 1e-3)
        << "model " << index;
  }
}

TEST(Coriolis, AutoDiffDerivativesAgreeWithRnea) {
  // With fixed-size derivatives along q and q̇, C q̇ and rnea's velocity terms are the same
  // function: their values and derivatives agree.
  constexpr int n = 6;
  using AD = Eigen::AutoDiffScalar<Eigen::Matrix<double, 2 * n, 1>>;
  for (int index = 0; index < geardyn_test::randomModels(10); ++index) {
    std::mt19937 rng(300 + index);
    geardyn_test::RandomRobotOptions options;
    options.dof = n;
    options.tree = index % 2 == 1;
    const RefRobot robot = geardyn_test::randomRobot(rng, options);
    const VectorXd q0 = geardyn_test::randomVector(rng, n, 3.0), dq0 = geardyn_test::randomVector(rng, n, 2.0);
    const auto model_ad = geardyn_test::toModel(robot).withGravity(Eigen::Vector3d::Zero()).cast<AD>();
    geardyn::Data<AD> data(model_ad);
    geardyn::VectorX<AD> q(n), dq(n), zero(n);
    for (int k = 0; k < n; ++k) {
      q[k] = AD(q0[k], 2 * n, k);
      dq[k] = AD(dq0[k], 2 * n, n + k);
      zero[k] = AD(0.0);
    }
    const geardyn::VectorX<AD> from_c = geardyn::coriolisMatrix(model_ad, data, q, dq) * dq;
    const geardyn::VectorX<AD> from_rnea = geardyn::rnea(model_ad, data, q, dq, zero);
    for (int i = 0; i < n; ++i) {
      const double scale = 1 + from_rnea[i].derivatives().cwiseAbs().maxCoeff();
      EXPECT_NEAR(from_c[i].value(), from_rnea[i].value(), 1e-9 * scale) << "model " << index;
      EXPECT_LT((from_c[i].derivatives() - from_rnea[i].derivatives()).cwiseAbs().maxCoeff(), 1e-9 * scale)
          << "model " << index;
    }
  }
}

}  // namespace coriolis_test

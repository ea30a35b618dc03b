// B(q), g(q), h(q, q̇), forward dynamics and the energies against the Lagrange model of
// eqs 13–18 (tests/reference/lagrange.hpp), the mode identities, and energy conservation.
#include "reference/lagrange.hpp"
#include "reference/random_robot.hpp"
#include "support/random_case.hpp"
#include "support/from_reference.hpp"
#include "support/relative_error.hpp"

#include <geardyn/geardyn.hpp>
#include <gtest/gtest.h>

#include <random>

namespace dynamics_test {

using geardyn::RotorModel;
using geardyn_test::RefMode;
using Eigen::MatrixXd;
using Eigen::VectorXd;

const int kRandomModels = geardyn_test::randomModels(120);

using geardyn_test::RandomCase;

RandomCase randomCase(int index) {
  geardyn_test::CaseOptions options;
  options.seed = 9000 + index;
  options.robot.dof = 1 + index % 12;
  options.robot.tree = index % 2 == 1;
  options.robot.random_gravity = index % 3 == 0;
  options.third = geardyn_test::Third::Torque;
  options.third_scale = 20.0;
  return geardyn_test::randomCase(options);
}

using geardyn_test::relativeError;

const RefMode kModes[] = {RefMode::Complete, RefMode::Approximate, RefMode::Rigid};

TEST(Dynamics, MassMatrixEqualsLagrange) {
  for (int index = 0; index < kRandomModels; ++index) {
    const RandomCase c = randomCase(index);
    const auto model = geardyn_test::toModel(c.robot);
    geardyn::Data<double> data(model);
    for (const RefMode mode : kModes) {
      const MatrixXd expected = geardyn_test::massMatrix(c.robot, c.q, mode);
      EXPECT_LT(relativeError(geardyn::massMatrix(model, data, c.q, geardyn_test::toRotorModel(mode)), expected), 1e-9)
          << "model " << index << " mode " << int(mode);
    }
  }
}

TEST(Dynamics, MassMatrixIsSymmetricPositiveDefinite) {
  for (int index = 0; index < geardyn_test::randomModels(30); ++index) {
    const RandomCase c = randomCase(index);
    const auto model = geardyn_test::toModel(c.robot);
    geardyn::Data<double> data(model);
    const MatrixXd B = geardyn::massMatrix(model, data, c.q);
    EXPECT_EQ(B, B.transpose());
    EXPECT_EQ(Eigen::LLT<MatrixXd>(B).info(), Eigen::Success);
  }
}

TEST(Dynamics, GravityAndNonlinearEffectsEqualLagrange) {
  for (int index = 0; index < kRandomModels; ++index) {
    const RandomCase c = randomCase(index);
    const auto model = geardyn_test::toModel(c.robot);
    geardyn::Data<double> data(model);
    const VectorXd g = geardyn_test::gravityVector(c.robot, c.q);
    EXPECT_LT(relativeError(geardyn::gravity(model, data, c.q), g), 1e-9) << "model " << index;
    for (const RefMode mode : kModes) {
      const VectorXd h = geardyn_test::coriolisVector(c.robot, c.q, c.dq, mode) + g;
      EXPECT_LT(relativeError(geardyn::nonlinearEffects(model, data, c.q, c.dq, geardyn_test::toRotorModel(mode)), h),
                1e-9)
          << "model " << index << " mode " << int(mode);
    }
  }
}

TEST(Dynamics, ForwardDynamicsInvertsRnea) {
  for (int index = 0; index < kRandomModels; ++index) {
    const RandomCase c = randomCase(index);
    const auto model = geardyn_test::toModel(c.robot);
    geardyn::Data<double> data(model);
    for (const RefMode mode : kModes) {
      const RotorModel rotor_model = geardyn_test::toRotorModel(mode);
      const VectorXd ddq = geardyn::forwardDynamics(model, data, c.q, c.dq, c.tau, rotor_model);
      EXPECT_LT(relativeError(geardyn::rnea(model, data, c.q, c.dq, ddq, rotor_model), c.tau), 1e-9)
          << "model " << index << " mode " << int(mode);
      const VectorXd expected = geardyn_test::massMatrix(c.robot, c.q, mode)
                                    .llt()
                                    .solve(c.tau - geardyn_test::coriolisVector(c.robot, c.q, c.dq, mode) -
                                           geardyn_test::gravityVector(c.robot, c.q));
      EXPECT_LT(relativeError(ddq, expected), 1e-8) << "model " << index << " mode " << int(mode);
    }
  }
}

TEST(Dynamics, EnergiesEqualLagrange) {
  for (int index = 0; index < kRandomModels; ++index) {
    const RandomCase c = randomCase(index);
    const auto model = geardyn_test::toModel(c.robot);
    geardyn::Data<double> data(model);
    for (const RefMode mode : kModes) {
      const double expected = geardyn_test::kineticEnergy(c.robot, c.q, c.dq, mode);
      EXPECT_NEAR(geardyn::kineticEnergy(model, data, c.q, c.dq, geardyn_test::toRotorModel(mode)), expected,
                  1e-9 * std::max(1.0, std::abs(expected)))
          << "model " << index << " mode " << int(mode);
    }
    const double U = geardyn_test::potentialEnergy(c.robot, c.q);
    EXPECT_NEAR(geardyn::potentialEnergy(model, data, c.q), U, 1e-9 * std::max(1.0, std::abs(U))) << "model " << index;
  }
}

TEST(Dynamics, ApproximateDiffersFromCompleteByTheCouplingAndIsRigidPlusArmature) {
  for (int index = 0; index < geardyn_test::randomModels(40); ++index) {
    const RandomCase c = randomCase(index);
    const auto model = geardyn_test::toModel(c.robot);
    geardyn::Data<double> data(model);
    const MatrixXd complete = geardyn::massMatrix(model, data, c.q, RotorModel::Complete);
    const MatrixXd approximate = geardyn::massMatrix(model, data, c.q, RotorModel::Approximate);
    const MatrixXd rigid = geardyn::massMatrix(model, data, c.q, RotorModel::Rigid);
    VectorXd armature = VectorXd::Zero(model.nv());
    for (int i = 1; i <= model.jointCount(); ++i) {
      if (const auto& rotor = model.rotor(i)) armature[i - 1] = rotor->gear_ratio * rotor->gear_ratio * rotor->axial_inertia;
    }
    const double scale = complete.cwiseAbs().maxCoeff();
    EXPECT_LT((approximate - rigid - MatrixXd(armature.asDiagonal())).cwiseAbs().maxCoeff(), 1e-12 * scale);
    // The coupling: k_j I_m,j z_m,jᵀ ∂ω_M/∂q̇ in row and column j, from the reference's
    // rotor angular Jacobians (difference of the two reference models).
    const MatrixXd coupling = geardyn_test::massMatrix(c.robot, c.q, RefMode::Complete) -
                              geardyn_test::massMatrix(c.robot, c.q, RefMode::Approximate);
    EXPECT_LT((complete - approximate - coupling).cwiseAbs().maxCoeff(), 1e-12 * scale) << "model " << index;
  }
}

TEST(Dynamics, SizesAreChecked) {
  const auto model = geardyn_test::toModel(randomCase(3).robot);
  geardyn::Data<double> data(model);
  const VectorXd bad = VectorXd::Zero(model.nv() + 1), good = VectorXd::Zero(model.nv());
  EXPECT_THROW(geardyn::massMatrix(model, data, bad), std::invalid_argument);
  EXPECT_THROW(geardyn::forwardDynamics(model, data, good, good, bad), std::invalid_argument);
  EXPECT_THROW(geardyn::kineticEnergy(model, data, good, bad), std::invalid_argument);
  EXPECT_THROW(geardyn::potentialEnergy(model, data, bad), std::invalid_argument);
  EXPECT_THROW(geardyn::gravity(model, data, bad), std::invalid_argument);
  EXPECT_THROW(geardyn::nonlinearEffects(model, data, good, bad), std::invalid_argument);
}

// τ = 0 under gravity: T + U stays constant. RK4 at h = 1 ms over 2 s.
TEST(Energy, ConservedUnderGravityWithoutTorques) {
  for (int index = 0; index < geardyn_test::randomModels(6); ++index) {
    std::mt19937 rng(400 + index);
    geardyn_test::RandomRobotOptions options;
    options.dof = 3 + index;
    options.tree = index % 2 == 1;
    const auto model = geardyn_test::toModel(geardyn_test::randomRobot(rng, options));
    geardyn::Data<double> data(model);
    for (const RotorModel mode : {RotorModel::Complete, RotorModel::Approximate}) {
      VectorXd q = geardyn_test::randomVector(rng, options.dof, 1.0);
      VectorXd dq = geardyn_test::randomVector(rng, options.dof, 1.0);
      const VectorXd tau = VectorXd::Zero(options.dof);
      auto energy = [&] { return geardyn::kineticEnergy(model, data, q, dq, mode) + geardyn::potentialEnergy(model, data, q); };
      const double start = energy();
      const double scale = std::abs(start) + geardyn::kineticEnergy(model, data, q, dq, mode);
      double drift = 0;
      for (int step = 0; step < 2000; ++step) {
        geardyn::rungeKutta4Step(model, data, q, dq, tau, 1e-3, mode);
        drift = std::max(drift, std::abs(energy() - start));
      }
      EXPECT_LT(drift / scale, 1e-8) << "model " << index << " mode " << int(mode) << " start " << start;
    }
  }
}

}  // namespace dynamics_test

// rnea against the Lagrange model of eqs 13–18, computed by a different route
// (tests/reference/lagrange.hpp), on random chains and trees.
#include "reference/lagrange.hpp"
#include "reference/random_robot.hpp"
#include "support/random_case.hpp"
#include "support/from_reference.hpp"
#include "support/relative_error.hpp"

#include <geardyn/geardyn.hpp>
#include <gtest/gtest.h>

#include <random>
#include <string>

namespace rnea_reference_test {

using geardyn_test::RefMode;
using geardyn_test::RefRobot;

const int kRandomModels = geardyn_test::randomModels(120);
constexpr double kRelativeTolerance = 1e-9;

using geardyn_test::relativeError;

using geardyn_test::RandomCase;

RandomCase randomCase(int index) {
  geardyn_test::CaseOptions options;
  options.seed = 1000 + index;
  options.robot.dof = 0;
  options.robot.tree = index % 2 == 1;
  options.robot.random_gravity = index % 3 == 0;
  return geardyn_test::randomCase(options);
}

void expectMatchesReference(geardyn_test::RotorBodies bodies, RefMode mode) {
  int rotors_off_parent = 0, prismatic = 0, trees = 0, coupled = 0;
  for (int index = 0; index < kRandomModels; ++index) {
    const RandomCase c = randomCase(index);
    const geardyn::Model<double> model = geardyn_test::toModel(c.robot, bodies);
    geardyn::Data<double> data(model);
    const Eigen::VectorXd expected = geardyn_test::inverseDynamics(c.robot, c.q, c.dq, c.ddq, mode);
    const Eigen::VectorXd tau = geardyn::rnea(model, data, c.q, c.dq, c.ddq, geardyn_test::toRotorModel(mode));
    EXPECT_LT(relativeError(tau, expected), kRelativeTolerance)
        << "model " << index << " (n = " << model.nv() << ")\n geardyn: " << tau.transpose()
        << "\n Lagrange: " << expected.transpose();
    // The rotor coupling is far above the tolerance, so the comparison can tell the modes apart.
    const RefMode other = mode == RefMode::Complete ? RefMode::Approximate : RefMode::Complete;
    coupled += relativeError(geardyn_test::inverseDynamics(c.robot, c.q, c.dq, c.ddq, other), expected) > 1e-6;
    for (int i = 1; i <= model.jointCount(); ++i) {
      const auto& joint = c.robot.joints[i - 1];
      rotors_off_parent += joint.has_rotor && joint.rotor_mount >= 0 && joint.rotor_mount != joint.parent;
      prismatic += joint.prismatic;
      trees += joint.parent != i - 1;
    }
  }
  // The random models exercise what the test claims to cover.
  EXPECT_GT(rotors_off_parent, kRandomModels * 2 / 5);
  EXPECT_GT(prismatic, kRandomModels * 2 / 5);
  EXPECT_GT(trees, kRandomModels * 2 / 5);
  EXPECT_GT(coupled, kRandomModels * 3 / 4);
}

TEST(RneaReference, CompleteModelEqualsLagrange) {
  expectMatchesReference(geardyn_test::RotorBodies::Separate, RefMode::Complete);
}

TEST(RneaReference, ApproximateModelEqualsLagrange) {
  expectMatchesReference(geardyn_test::RotorBodies::Separate, RefMode::Approximate);
}

TEST(RneaReference, RigidModelEqualsLagrange) {
  expectMatchesReference(geardyn_test::RotorBodies::Separate, RefMode::Rigid);
}

TEST(RneaReference, RotorRigidBodyAlreadyInMountInertial) {
  expectMatchesReference(geardyn_test::RotorBodies::InMountInertial, RefMode::Complete);
}

TEST(RneaReference, GravityAloneEqualsReferenceGravityVector) {
  for (int index = 0; index < geardyn_test::randomModels(20); ++index) {
    const RandomCase c = randomCase(index);
    const geardyn::Model<double> model = geardyn_test::toModel(c.robot);
    geardyn::Data<double> data(model);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(model.nv());
    EXPECT_LT(relativeError(geardyn::rnea(model, data, c.q, zero, zero), geardyn_test::gravityVector(c.robot, c.q)),
              kRelativeTolerance);
  }
}

TEST(RneaReference, ExternalWrenchesEnterByVirtualWork) {
  // A wrench w on link k contributes −J_kᵀ w: check q̇ᵀ(τ(w) − τ(0)) = −(F·v_k + N·ω_k)
  // for each q̇ = e_j, with v_k, ω_k of the origin of frame k taken from central
  // differences of the reference model's link poses.
  for (int index = 0; index < geardyn_test::randomModels(20); ++index) {
    const RandomCase c = randomCase(index);
    const geardyn::Model<double> model = geardyn_test::toModel(c.robot);
    geardyn::Data<double> data(model);
    const int n = model.nv();
    std::mt19937 rng(77 + index);
    const geardyn::Wrenches<double> wrenches = Eigen::MatrixXd::NullaryExpr(
        6, n, [&] { return std::uniform_real_distribution<double>(-5.0, 5.0)(rng); });
    const Eigen::VectorXd free = geardyn::rnea(model, data, c.q, c.dq, c.ddq);
    const Eigen::VectorXd loaded = geardyn::rnea(model, data, c.q, c.dq, c.ddq, wrenches);
    const double h = 1e-6;
    for (int j = 0; j < n; ++j) {
      Eigen::VectorXd plus = c.q, minus = c.q;
      plus[j] += h;
      minus[j] -= h;
      const auto T = geardyn_test::linkTransforms(c.robot, c.q);
      const auto T_plus = geardyn_test::linkTransforms(c.robot, plus);
      const auto T_minus = geardyn_test::linkTransforms(c.robot, minus);
      double power = 0;
      for (int k = 1; k <= n; ++k) {
        const Eigen::Matrix3d R = T[k].topLeftCorner<3, 3>();
        const Eigen::Vector3d v = (T_plus[k].topRightCorner<3, 1>() - T_minus[k].topRightCorner<3, 1>()) / (2 * h);
        const Eigen::Matrix3d dR = (T_plus[k].topLeftCorner<3, 3>() - T_minus[k].topLeftCorner<3, 3>()) / (2 * h);
        const Eigen::Matrix3d omega_hat = dR * R.transpose();
        const Eigen::Vector3d omega(omega_hat(2, 1), omega_hat(0, 2), omega_hat(1, 0));
        power += (R * wrenches.col(k - 1).head<3>()).dot(v) + (R * wrenches.col(k - 1).tail<3>()).dot(omega);
      }
      EXPECT_NEAR(loaded[j] - free[j], -power, 1e-6 * (1 + std::abs(power))) << "model " << index << " joint " << j + 1;
    }
  }
}

}  // namespace rnea_reference_test

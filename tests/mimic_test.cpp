// Mimic joints: every algorithm against the Lagrange oracle (tests/reference), whose mimic
// joints follow their sources by its own route, on random models with mimic joints (with
// offsets, mimics of mimics, coupled rotors naming them), fixed and floating; the
// kinematics through the tree; the builder's refusals.
#include "reference/lagrange.hpp"
#include "support/from_reference.hpp"
#include "support/random_case.hpp"
#include "support/relative_error.hpp"

#include <geardyn/geardyn.hpp>
#include <gtest/gtest.h>

#include <random>
#include <string>

namespace mimic_test {

using Eigen::MatrixXd;
using Eigen::VectorXd;
using geardyn::RotorModel;
using geardyn_test::RandomCase;
using geardyn_test::RefMode;
using geardyn_test::relativeError;

const int kRandomModels = geardyn_test::randomModels(100);
constexpr double kTolerance = 1e-9;
const RefMode kModes[] = {RefMode::Complete, RefMode::Approximate, RefMode::Rigid};

// Model `index`: 2..12 joints (a floating base every other model), chains and trees, 40 %
// of the joints mimic an earlier one, coupled rotors on 40 % of the joints.
RandomCase randomCase(int index, geardyn_test::Third third = geardyn_test::Third::Acceleration) {
  geardyn_test::CaseOptions options;
  options.seed = 90000 + index;
  options.robot.floating_base = index % 2 == 1;
  options.robot.dof = (options.robot.floating_base ? 3 : 2) + index % 10;
  options.robot.tree = index % 4 >= 2;
  options.robot.mimic_probability = 0.4;
  options.robot.coupled_rotor_probability = 0.4;
  options.third = third;
  options.third_scale = third == geardyn_test::Third::Torque ? 20.0 : 5.0;
  return geardyn_test::randomCase(options);
}

std::string label(int index, RefMode mode) {
  return "model " + std::to_string(index) + " mode " + std::to_string(static_cast<int>(mode));
}

TEST(Mimic, CoordinatesAreTheIndependentJoints) {
  int mimic_joints = 0;
  for (int index = 0; index < kRandomModels; ++index) {
    const RandomCase c = randomCase(index);
    const auto model = geardyn_test::toModel(c.robot);
    EXPECT_EQ(model.nq(), geardyn_test::configurationSize(c.robot)) << index;
    EXPECT_EQ(model.nv(), geardyn_test::velocitySize(c.robot)) << index;
    EXPECT_EQ(model.tree().jointCount(), model.jointCount());
    for (int i = 1; i <= model.jointCount(); ++i) {
      const geardyn_test::RefJoint& joint = c.robot.joints[i - 1];
      if (joint.mimic == 0) {
        EXPECT_FALSE(model.mimic(i).has_value());
        continue;
      }
      ++mimic_joints;
      const geardyn_test::MimicSource source = geardyn_test::mimicSource(c.robot, i);
      ASSERT_TRUE(model.mimic(i).has_value());
      EXPECT_EQ(model.mimic(i)->source, source.joint);
      EXPECT_NEAR(model.mimic(i)->multiplier, source.multiplier, 1e-15);
      EXPECT_NEAR(model.mimic(i)->offset, source.offset, 1e-15);
      EXPECT_EQ(model.coordinates(i).nq, 0);
      EXPECT_EQ(model.coordinates(i).nv, 0);
      EXPECT_EQ(model.coordinates(i).idx_v, model.coordinates(source.joint).idx_v);
    }
  }
  EXPECT_GT(mimic_joints, kRandomModels);
}

TEST(Mimic, AMimicOfAMimicFollowsTheFinalSource) {
  geardyn_test::CaseOptions options;
  options.seed = 91000;
  options.robot.dof = 5;
  RandomCase c = geardyn_test::randomCase(options);
  // q3 = 2 q2 + 0.1 and q2 = -0.5 q1 + 0.3: q3 = -q1 + 0.7; q5 = 1.5 q3 + 0.2 = -1.5 q1 + 1.25.
  auto& joints = c.robot.joints;
  joints[1].mimic = 1, joints[1].mimic_multiplier = -0.5, joints[1].mimic_offset = 0.3;
  joints[2].mimic = 2, joints[2].mimic_multiplier = 2.0, joints[2].mimic_offset = 0.1;
  joints[4].mimic = 3, joints[4].mimic_multiplier = 1.5, joints[4].mimic_offset = 0.2;
  const int nv = geardyn_test::velocitySize(c.robot);
  ASSERT_EQ(nv, 2);
  const VectorXd q = c.q.head(nv), dq = c.dq.head(nv), ddq = c.ddq.head(nv);
  const auto model = geardyn_test::toModel(c.robot);
  EXPECT_EQ(model.mimic(3)->source, 1);
  EXPECT_DOUBLE_EQ(model.mimic(3)->multiplier, -1.0);
  EXPECT_DOUBLE_EQ(model.mimic(3)->offset, 0.7);
  EXPECT_EQ(model.mimic(5)->source, 1);
  EXPECT_DOUBLE_EQ(model.mimic(5)->multiplier, -1.5);
  EXPECT_DOUBLE_EQ(model.mimic(5)->offset, 1.25);
  geardyn::Data<double> data(model);
  for (const RefMode mode : kModes) {
    EXPECT_LT(relativeError(geardyn::rnea(model, data, q, dq, ddq, geardyn_test::toRotorModel(mode)),
                            geardyn_test::inverseDynamics(c.robot, q, dq, ddq, mode)),
              kTolerance);
  }
}

TEST(Mimic, InverseDynamicsEqualsLagrange) {
  for (int index = 0; index < kRandomModels; ++index) {
    const RandomCase c = randomCase(index);
    const auto model = geardyn_test::toModel(c.robot);
    geardyn::Data<double> data(model);
    const VectorXd g = geardyn_test::gravityVector(c.robot, c.q);
    EXPECT_LT(relativeError(geardyn::gravity(model, data, c.q), g), kTolerance) << index;
    for (const RefMode mode : kModes) {
      const auto rotor_model = geardyn_test::toRotorModel(mode);
      EXPECT_LT(relativeError(geardyn::rnea(model, data, c.q, c.dq, c.ddq, rotor_model),
                              geardyn_test::inverseDynamics(c.robot, c.q, c.dq, c.ddq, mode)),
                kTolerance)
          << label(index, mode);
      const VectorXd h = geardyn_test::coriolisVector(c.robot, c.q, c.dq, mode) + g;
      EXPECT_LT(relativeError(geardyn::nonlinearEffects(model, data, c.q, c.dq, rotor_model), h), kTolerance)
          << label(index, mode);
      EXPECT_LT(relativeError(geardyn::velocityTerms(model, data, c.q, c.dq, rotor_model), h - g), kTolerance)
          << label(index, mode);
    }
  }
}

TEST(Mimic, MassCoriolisAndForwardDynamicsEqualLagrange) {
  for (int index = 0; index < kRandomModels; ++index) {
    const RandomCase c = randomCase(index, geardyn_test::Third::Torque);
    const auto model = geardyn_test::toModel(c.robot);
    geardyn::Data<double> data(model);
    for (const RefMode mode : kModes) {
      const auto rotor_model = geardyn_test::toRotorModel(mode);
      const MatrixXd B = geardyn_test::massMatrix(c.robot, c.q, mode);
      EXPECT_LT(relativeError(geardyn::massMatrix(model, data, c.q, rotor_model), B), kTolerance) << label(index, mode);
      EXPECT_LT(relativeError(geardyn::coriolisMatrix(model, data, c.q, c.dq, rotor_model),
                              geardyn_test::coriolisMatrix(c.robot, c.q, c.dq, mode)),
                kTolerance)
          << label(index, mode);
      const VectorXd ddq = geardyn_test::forwardDynamics(c.robot, c.q, c.dq, c.tau, mode);
      EXPECT_LT(relativeError(geardyn::forwardDynamics(model, data, c.q, c.dq, c.tau, rotor_model), ddq), kTolerance)
          << label(index, mode);
      EXPECT_LT(relativeError(geardyn::aba(model, data, c.q, c.dq, c.tau, rotor_model), ddq), kTolerance)
          << label(index, mode);
    }
  }
}

TEST(Mimic, EnergyAndRegressorEqualLagrange) {
  for (int index = 0; index < kRandomModels; ++index) {
    const RandomCase c = randomCase(index);
    const auto model = geardyn_test::toModel(c.robot);
    geardyn::Data<double> data(model);
    const VectorXd pi = geardyn::parameters(model);
    EXPECT_EQ(pi, geardyn::parameters(model.tree())) << "the tree's parameters: mimic joints keep their links";
    for (const RefMode mode : kModes) {
      const auto rotor_model = geardyn_test::toRotorModel(mode);
      const double expected = geardyn_test::kineticEnergy(c.robot, c.q, c.dq, mode);
      EXPECT_NEAR(geardyn::kineticEnergy(model, data, c.q, c.dq, rotor_model), expected,
                  kTolerance * std::max(1.0, std::abs(expected)))
          << label(index, mode);
      EXPECT_LT(relativeError(VectorXd(geardyn::regressor(model, data, c.q, c.dq, c.ddq, rotor_model) * pi),
                              geardyn_test::inverseDynamics(c.robot, c.q, c.dq, c.ddq, mode)),
                kTolerance)
          << label(index, mode);
    }
    const double potential = geardyn_test::potentialEnergy(c.robot, c.q);
    EXPECT_NEAR(geardyn::potentialEnergy(model, data, c.q), potential, kTolerance * std::max(1.0, std::abs(potential)))
        << index;
    const auto rebuilt = geardyn::withParameters(model, pi);
    EXPECT_EQ(rebuilt.hasMimicJoints(), model.hasMimicJoints());
    geardyn::Data<double> rebuilt_data(rebuilt);
    EXPECT_LT(relativeError(geardyn::rnea(rebuilt, rebuilt_data, c.q, c.dq, c.ddq),
                            geardyn::rnea(model, data, c.q, c.dq, c.ddq)),
              kTolerance)
        << index;
  }
}

// q̇_tree by the oracle's map: each joint's velocities, a mimic joint's m q̇_s.
VectorXd treeVelocities(const geardyn_test::RefRobot& robot, const geardyn::Model<double>& model, const VectorXd& v) {
  VectorXd out(model.tree().nv());
  for (int i = 1; i <= model.jointCount(); ++i) {
    const auto& own = model.tree().coordinates(i);
    const geardyn_test::MimicSource source = geardyn_test::mimicSource(robot, i);
    const auto& from = model.coordinates(source.joint);
    for (int k = 0; k < own.nv; ++k) out[own.idx_v + k] = source.multiplier * v[from.idx_v + k];
  }
  return out;
}

// q_tree by the oracle's map: each joint's coordinates, a mimic joint's m q_s + c.
VectorXd treeConfiguration(const geardyn_test::RefRobot& robot, const geardyn::Model<double>& model, const VectorXd& q) {
  VectorXd out(model.tree().nq());
  for (int i = 1; i <= model.jointCount(); ++i) {
    const auto& own = model.tree().coordinates(i);
    const geardyn_test::MimicSource source = geardyn_test::mimicSource(robot, i);
    const auto& from = model.coordinates(source.joint);
    for (int k = 0; k < own.nq; ++k) out[own.idx_q + k] = source.multiplier * q[from.idx_q + k] + source.offset;
  }
  return out;
}

TEST(Mimic, KinematicsAreTheTreesAtTheMimickedState) {
  for (int index = 0; index < kRandomModels; ++index) {
    const RandomCase c = randomCase(index);
    const auto model = geardyn_test::toModel(c.robot);
    const auto& tree = model.tree();
    geardyn::Data<double> data(model), tree_data(tree);
    const std::vector<Eigen::Matrix4d> poses = geardyn_test::linkTransforms(c.robot, c.q);
    geardyn::forwardKinematics(model, data, c.q, c.dq, c.ddq);
    for (int i = 1; i <= model.jointCount(); ++i) {
      const geardyn::Placement<double> pose = geardyn::framePlacement(model, data, i);
      EXPECT_LT((pose.rotation - poses[i].topLeftCorner<3, 3>()).norm(), 1e-12) << index << " link " << i;
      EXPECT_LT((pose.translation - poses[i].topRightCorner<3, 1>()).norm(), 1e-12) << index << " link " << i;
    }
    // Jacobians: J v is the frame's velocity, and J = J_tree P.
    const VectorXd tree_v = treeVelocities(c.robot, model, c.dq);
    geardyn::Matrix6X<double> J(6, model.nv()), J_tree(6, tree.nv()), dJ(6, model.nv());
    const int link = model.jointCount();
    for (const auto rf : {geardyn::ReferenceFrame::Local, geardyn::ReferenceFrame::World}) {
      geardyn::frameJacobian(model, data, c.q, link, rf, J);
      geardyn::forwardKinematics(model, data, c.q, c.dq);
      EXPECT_LT(relativeError(geardyn::Vector6<double>(J * c.dq), geardyn::frameVelocity(model, data, link, rf)),
                kTolerance)
          << index;
      geardyn::frameJacobian(tree, tree_data, treeConfiguration(c.robot, model, c.q), link, rf, J_tree);
      EXPECT_LT(relativeError(geardyn::Vector6<double>(J_tree * tree_v), geardyn::Vector6<double>(J * c.dq)), kTolerance)
          << index;
      geardyn::frameJacobianTimeVariation(model, data, c.q, c.dq, link, rf, dJ);
      geardyn::forwardKinematics(model, data, c.q, c.dq, c.ddq);
      EXPECT_LT(relativeError(geardyn::Vector6<double>(J * c.ddq + dJ * c.dq),
                              geardyn::frameAcceleration(model, data, link, rf)),
                1e-8)
          << index;
    }
    // The centre of mass and the centroidal momentum.
    const Eigen::Vector3d com = geardyn::centerOfMass(tree, tree_data, treeConfiguration(c.robot, model, c.q));
    geardyn::centerOfMass(model, data, c.q, c.dq);
    const Eigen::Vector3d com_velocity = data.com_velocity;
    EXPECT_LT(relativeError(data.com, com), 1e-13) << index;
    const geardyn::Vector6<double> h = geardyn::centroidalMomentum(model, data, c.q, c.dq);
    EXPECT_LT(relativeError(geardyn::Vector6<double>(geardyn::centroidalMomentumMatrix(model, data, c.q) * c.dq), h),
              kTolerance)
        << index;
    EXPECT_LT(relativeError(Eigen::Vector3d(geardyn::centerOfMassJacobian(model, data, c.q) * c.dq), com_velocity),
              kTolerance)
        << index;
  }
}

TEST(Mimic, ConfigurationsHaveTheIndependentCoordinates) {
  const RandomCase c = randomCase(3);  // floating
  const auto model = geardyn_test::toModel(c.robot);
  ASSERT_TRUE(model.hasMimicJoints());
  std::mt19937 rng(7);
  const VectorXd q = geardyn::randomConfiguration(model, rng);
  ASSERT_EQ(q.size(), model.nq());
  const VectorXd moved = geardyn::integrate(model, q, c.dq);
  EXPECT_LT(relativeError(geardyn::difference(model, q, moved), c.dq), 1e-12);
}

TEST(Mimic, AbaInvertsRneaWithExternalWrenches) {
  int models_with_mimic = 0;
  for (int index = 0; index < kRandomModels; ++index) {
    const RandomCase c = randomCase(index, geardyn_test::Third::Torque);
    const auto model = geardyn_test::toModel(c.robot);
    geardyn::Data<double> data(model);
    std::mt19937 rng(95000 + index);
    const geardyn::Wrenches<double> wrenches = Eigen::MatrixXd::NullaryExpr(
        6, model.jointCount(), [&] { return std::uniform_real_distribution<double>(-5.0, 5.0)(rng); });
    for (const RefMode mode : kModes) {
      const auto rotor_model = geardyn_test::toRotorModel(mode);
      const VectorXd ddq = geardyn::aba(model, data, c.q, c.dq, c.tau, wrenches, rotor_model);
      EXPECT_LT(relativeError(geardyn::rnea(model, data, c.q, c.dq, ddq, wrenches, rotor_model), c.tau), kTolerance)
          << label(index, mode);
    }
    models_with_mimic += model.hasMimicJoints();
  }
  EXPECT_GT(models_with_mimic, kRandomModels / 2);
}

void expectBuildRefused(const std::function<void(geardyn::ModelBuilder<double>&)>& configure, const std::string& message) {
  geardyn::ModelBuilder<double> builder;
  geardyn::Inertial<double> link;
  link.mass = 1;
  link.inertia = Eigen::Matrix3d::Identity() * 0.01;
  builder.addJoint(geardyn::JointType::Revolute, 0, {}, Eigen::Vector3d::UnitZ(), link, "a");
  builder.addJoint(geardyn::JointType::Revolute, 1, {}, Eigen::Vector3d::UnitZ(), link, "b");
  builder.addJoint(geardyn::JointType::Prismatic, 2, {}, Eigen::Vector3d::UnitZ(), link, "c");
  try {
    configure(builder);
    builder.build();
    ADD_FAILURE() << "accepted; expected: " << message;
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find(message), std::string::npos) << error.what();
  }
}

TEST(Mimic, TheBuilderRefusesCyclesSelfMimicsAndNonFiniteMaps) {
  expectBuildRefused([](auto& b) { b.setMimic(1, 2); b.setMimic(2, 1); }, "joint 1 ('a'): mimic: the mimic joints form a cycle");
  expectBuildRefused([](auto& b) { b.setMimic(2, 2); }, "joint 2 ('b'): mimic: source joint 2 is not another joint of 1..3");
  expectBuildRefused([](auto& b) { b.setMimic(2, 1, std::nan("")); }, "joint 2 ('b'): mimic: multiplier or offset is not finite");
}

}  // namespace mimic_test

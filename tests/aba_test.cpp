// aba, the O(n) articulated-body forward dynamics with the rotor coupling (docs/aba.md):
// against rnea (round trip), against q̈ = B⁻¹(τ − h) of the Lagrange model of eqs 13–18
// (tests/reference/lagrange.hpp) and of the mass-matrix and Cholesky path, on random
// chains and trees; the rotor mounts it accepts and refuses; sizes, scalars, wrenches.
#include "reference/lagrange.hpp"
#include "reference/random_robot.hpp"
#include "support/random_case.hpp"
#include "support/from_reference.hpp"
#include "support/rnea_columns.hpp"
#include "support/relative_error.hpp"

#include <geardyn/aba.hpp>
#include <geardyn/geardyn.hpp>
#include <gtest/gtest.h>
#include <unsupported/Eigen/AutoDiff>

#include <algorithm>
#include <iostream>
#include <random>
#include <string>

namespace aba_test {

using Eigen::MatrixXd;
using Eigen::VectorXd;
using geardyn::RotorModel;
using geardyn_test::RefMode;
using geardyn_test::RefRobot;

const int kRandomModels = geardyn_test::randomModels(120);
constexpr double kTolerance = 1e-9;
const RefMode kModes[] = {RefMode::Complete, RefMode::Approximate, RefMode::Rigid};

using geardyn_test::relativeError;

using geardyn_test::RandomCase;

// Model `index`: 1..12 joints, chains and trees, some random gravity directions, random
// rotor axes (along, across and oblique to the joint), prismatic joints. Rotors on the
// parent (foreign_mount = 0) or, with the given probability, on any link. τ in ±20.
RandomCase randomCase(int index, double foreign_mount, double prismatic = 0.2) {
  geardyn_test::CaseOptions options;
  options.seed = 5000 + index;
  options.robot.dof = 0;
  options.robot.tree = index % 2 == 1;
  options.robot.random_gravity = index % 3 == 0;
  options.robot.foreign_mount_probability = foreign_mount;
  options.robot.prismatic_probability = prismatic;
  options.third = geardyn_test::Third::Torque;
  options.third_scale = 20.0;
  return geardyn_test::randomCase(options);
}

// Where rotor i's stator sits, relative to joint i (written from the description).
enum class Mount { None, Parent, Base, DrivenLink, AboveParent, Below, OtherBranch };

bool isAncestor(const RefRobot& robot, int ancestor, int link) {  // or equal
  for (; link != 0; link = robot.joints[link - 1].parent) {
    if (link == ancestor) return true;
  }
  return ancestor == 0;
}

Mount mountKind(const RefRobot& robot, int i) {
  const auto& joint = robot.joints[i - 1];
  if (!joint.has_rotor) return Mount::None;
  const int mount = geardyn_test::rotorMountLink(joint);
  if (mount == joint.parent) return Mount::Parent;
  if (mount == 0) return Mount::Base;
  if (mount == i) return Mount::DrivenLink;
  if (isAncestor(robot, mount, joint.parent)) return Mount::AboveParent;
  if (isAncestor(robot, i, mount)) return Mount::Below;
  return Mount::OtherBranch;
}

// rnea(q, q̇, aba(q, q̇, τ)) = τ on every model the generator draws with these options.
double expectRoundTrip(double foreign_mount, double prismatic, geardyn_test::RotorBodies bodies, RefMode mode,
                       int* checked = nullptr, int models = kRandomModels) {
  int count = 0;
  double worst = 0;
  for (int index = 0; index < models; ++index) {
    const RandomCase c = randomCase(index, foreign_mount, prismatic);
    const geardyn::Model<double> model = geardyn_test::toModel(c.robot, bodies);
    geardyn::Data<double> data(model);
    const RotorModel rotor_model = geardyn_test::toRotorModel(mode);
    const VectorXd ddq = geardyn::aba(model, data, c.q, c.dq, c.tau, rotor_model);
    EXPECT_EQ(&geardyn::aba(model, data, c.q, c.dq, c.tau, rotor_model), &data.ddq);
    const VectorXd tau = geardyn::rnea(model, data, c.q, c.dq, ddq, rotor_model);
    worst = std::max(worst, relativeError(tau, c.tau));
    EXPECT_LT(relativeError(tau, c.tau), kTolerance)
        << "model " << index << " (n = " << model.nv() << ", mode " << int(mode) << ")\n rnea(aba): "
        << tau.transpose() << "\n tau:       " << c.tau.transpose();
    ++count;
  }
  if (checked) *checked = count;
  return worst;
}

TEST(Aba, InvertsRneaInEveryRotorModel) {
  for (const RefMode mode : kModes) {
    int checked = 0;
    const double worst = expectRoundTrip(0.0, 0.2, geardyn_test::RotorBodies::Separate, mode, &checked);
    EXPECT_EQ(checked, kRandomModels);
    std::cout << "mode " << int(mode) << ": largest relative error of rnea(aba) " << worst << "\n";
  }
}

TEST(Aba, InvertsRneaWithTheRotorBodyInTheMountInertial) {
  expectRoundTrip(0.0, 0.2, geardyn_test::RotorBodies::InMountInertial, RefMode::Complete);
}

TEST(Aba, EqualsLagrangeForwardDynamics) {
  // q̈ = B⁻¹(τ − h), B and h = C q̇ + g of the Lagrange model (no Newton–Euler in them).
  int prismatic = 0, trees = 0, across = 0, coupled = 0;
  double worst = 0;
  for (int index = 0; index < kRandomModels; ++index) {
    const RandomCase c = randomCase(index, 0.0);
    const geardyn::Model<double> model = geardyn_test::toModel(c.robot);
    geardyn::Data<double> data(model);
    VectorXd by_mode[3];
    for (const RefMode mode : kModes) {
      const VectorXd expected = geardyn_test::forwardDynamics(c.robot, c.q, c.dq, c.tau, mode);
      const VectorXd ddq = geardyn::aba(model, data, c.q, c.dq, c.tau, geardyn_test::toRotorModel(mode));
      worst = std::max(worst, relativeError(ddq, expected));
      EXPECT_LT(relativeError(ddq, expected), kTolerance)
          << "model " << index << " (n = " << model.nv() << ", mode " << int(mode) << ")\n aba:      "
          << ddq.transpose() << "\n Lagrange: " << expected.transpose();
      by_mode[int(mode)] = ddq;
    }
    coupled += relativeError(by_mode[int(RefMode::Complete)], by_mode[int(RefMode::Approximate)]) > 1e-6;
    for (int i = 1; i <= model.jointCount(); ++i) {
      const auto& joint = c.robot.joints[i - 1];
      prismatic += joint.prismatic;
      trees += joint.parent != i - 1;
      across += joint.has_rotor && std::abs((joint.R0 * joint.axis).dot(joint.rotor_axis)) < 0.99;
    }
  }
  // The models exercise what the test claims, and the coupling is well above tolerance.
  EXPECT_GT(prismatic, kRandomModels * 2 / 5);
  EXPECT_GT(trees, kRandomModels * 2 / 5);
  EXPECT_GT(across, kRandomModels * 4 / 5);
  EXPECT_GT(coupled, kRandomModels / 2);
  std::cout << "largest relative error against the Lagrange model " << worst << "\n";
}

TEST(Aba, EqualsTheMassMatrixPaths) {
  // Against B from n rnea columns and against forwardDynamics (massMatrix + Cholesky);
  // rotors on any link.
  for (int index = 0; index < geardyn_test::randomModels(40); ++index) {
    const RandomCase c = randomCase(index, 0.5);
    const geardyn::Model<double> model = geardyn_test::toModel(c.robot);
    geardyn::Data<double> data(model);
    const VectorXd zero = VectorXd::Zero(model.nv());
    for (const RefMode mode : kModes) {
      const RotorModel rotor_model = geardyn_test::toRotorModel(mode);
      const MatrixXd B = geardyn_test::massMatrixByRnea(model, c.q, rotor_model);
      const VectorXd h = geardyn::rnea(model, data, c.q, c.dq, zero, rotor_model);
      const VectorXd by_columns = B.llt().solve(c.tau - h);
      const VectorXd cholesky = geardyn::forwardDynamics(model, data, c.q, c.dq, c.tau, rotor_model);
      const VectorXd ddq = geardyn::aba(model, data, c.q, c.dq, c.tau, rotor_model);
      EXPECT_LT(relativeError(ddq, by_columns), kTolerance) << "model " << index << " mode " << int(mode);
      EXPECT_LT(relativeError(ddq, cholesky), kTolerance) << "model " << index << " mode " << int(mode);
    }
  }
}

TEST(Aba, InvertsRneaWithExternalWrenches) {
  for (int index = 0; index < geardyn_test::randomModels(40); ++index) {
    const RandomCase c = randomCase(index, 0.5);
    const geardyn::Model<double> model = geardyn_test::toModel(c.robot);
    geardyn::Data<double> data(model);
    std::mt19937 rng(300 + index);
    const geardyn::Wrenches<double> wrenches = Eigen::MatrixXd::NullaryExpr(
        6, model.nv(), [&] { return std::uniform_real_distribution<double>(-5.0, 5.0)(rng); });
    for (const RefMode mode : kModes) {
      const RotorModel rotor_model = geardyn_test::toRotorModel(mode);
      const VectorXd ddq = geardyn::aba(model, data, c.q, c.dq, c.tau, wrenches, rotor_model);
      EXPECT_LT(relativeError(geardyn::rnea(model, data, c.q, c.dq, ddq, wrenches, rotor_model), c.tau), kTolerance)
          << "model " << index << " mode " << int(mode);
      // The wrenches matter.
      EXPECT_GT(relativeError(geardyn::aba(model, data, c.q, c.dq, c.tau, rotor_model), ddq), 1e-6);
    }
  }
}

TEST(Aba, RotorsOnAnyLink) {
  // Rotors on random links (foreign_mount_probability 0.7): above the parent, on the
  // driven link, below it, on another branch, on the base. Exact through the ports.
  const int kModels = 2 * kRandomModels;
  int kinds[7] = {}, meet_at_base = 0;
  double worst = 0;
  for (int index = 0; index < kModels; ++index) {
    const RandomCase c = randomCase(index, 0.7, index % 4 == 0 ? 0.6 : 0.2);
    for (int i = 1; i <= static_cast<int>(c.robot.joints.size()); ++i) {
      const Mount kind = mountKind(c.robot, i);
      ++kinds[int(kind)];
      if (kind == Mount::OtherBranch) {
        // Does the path from joint i to its mount pass through the base?
        int root_i = i, root_m = geardyn_test::rotorMountLink(c.robot.joints[i - 1]);
        while (c.robot.joints[root_i - 1].parent != 0) root_i = c.robot.joints[root_i - 1].parent;
        while (c.robot.joints[root_m - 1].parent != 0) root_m = c.robot.joints[root_m - 1].parent;
        meet_at_base += root_i != root_m;
      }
    }
    const geardyn::Model<double> model = geardyn_test::toModel(c.robot);
    geardyn::Data<double> data(model);
    for (const RefMode mode : kModes) {
      const RotorModel rotor_model = geardyn_test::toRotorModel(mode);
      const VectorXd ddq = geardyn::aba(model, data, c.q, c.dq, c.tau, rotor_model);
      EXPECT_LT(relativeError(geardyn::rnea(model, data, c.q, c.dq, ddq, rotor_model), c.tau), kTolerance)
          << "model " << index << " mode " << int(mode);
      const VectorXd expected = geardyn_test::forwardDynamics(c.robot, c.q, c.dq, c.tau, mode);
      worst = std::max(worst, relativeError(ddq, expected));
      EXPECT_LT(relativeError(ddq, expected), kTolerance)
          << "model " << index << " (n = " << model.nv() << ", mode " << int(mode) << ")\n aba:      "
          << ddq.transpose() << "\n Lagrange: " << expected.transpose();
    }
  }
  EXPECT_GT(kinds[int(Mount::Base)], kModels / 8);
  EXPECT_GT(kinds[int(Mount::DrivenLink)], kModels / 8);
  EXPECT_GT(kinds[int(Mount::AboveParent)], kModels / 8);
  EXPECT_GT(kinds[int(Mount::Below)], kModels / 8);
  EXPECT_GT(kinds[int(Mount::OtherBranch)], kModels / 8);
  EXPECT_GT(meet_at_base, kModels / 24);
  std::cout << "rotors on the parent " << kinds[int(Mount::Parent)] << ", the base " << kinds[int(Mount::Base)]
            << ", the driven link " << kinds[int(Mount::DrivenLink)] << ", above the parent "
            << kinds[int(Mount::AboveParent)] << ", below " << kinds[int(Mount::Below)] << ", another branch "
            << kinds[int(Mount::OtherBranch)] << " (" << meet_at_base << " meeting at the base); largest relative "
            << "error against the Lagrange model " << worst << "\n";
  for (const RefMode mode : kModes) {
    expectRoundTrip(0.7, 0.2, geardyn_test::RotorBodies::InMountInertial, mode);
  }
}

TEST(Aba, PumaLikeWristMotorsOnTheForearm) {
  // As in the bundled PUMA 560: motor 3 on link 1, motors 4, 5, 6 on link 3 (the wrist
  // motors drive their joints through shafts). Random geometry, three states each.
  for (int index = 0; index < geardyn_test::randomModels(20); ++index) {
    std::mt19937 rng(700 + index);
    geardyn_test::RandomRobotOptions options;
    options.dof = 6;
    options.prismatic_probability = 0.0;
    options.rotorless_probability = 0.0;
    options.foreign_mount_probability = 0.0;
    RefRobot robot = geardyn_test::randomRobot(rng, options);
    const int mounts[6] = {-1, -1, 1, 3, 3, 3};
    for (int i = 0; i < 6; ++i) {
      robot.joints[i].rotor_mount = mounts[i];
      if (mounts[i] >= 0) robot.joints[i].rotor_axis = geardyn_test::detail::randomUnitVector(rng);
    }
    const geardyn::Model<double> model = geardyn_test::toModel(robot);
    geardyn::Data<double> data(model);
    for (int state = 0; state < 3; ++state) {
      const VectorXd q = geardyn_test::randomVector(rng, 6, 3.0), dq = geardyn_test::randomVector(rng, 6, 2.0);
      const VectorXd tau = geardyn_test::randomVector(rng, 6, 20.0);
      EXPECT_LT(relativeError(geardyn::aba(model, data, q, dq, tau),
                              geardyn_test::forwardDynamics(robot, q, dq, tau, RefMode::Complete)),
                kTolerance)
          << "model " << index;
    }
  }
}

TEST(Aba, DataForAnotherModelIsRefused) {
  std::mt19937 rng(3);
  geardyn_test::RandomRobotOptions options;
  options.dof = 5;
  options.foreign_mount_probability = 0.0;
  options.rotorless_probability = 0.0;
  RefRobot robot = geardyn_test::randomRobot(rng, options);
  const geardyn::Model<double> on_parents = geardyn_test::toModel(robot);
  robot.joints[4].rotor_mount = 1;
  const geardyn::Model<double> foreign = geardyn_test::toModel(robot);
  geardyn::Data<double> data(on_parents);
  const VectorXd zero = VectorXd::Zero(5);
  try {
    geardyn::aba(foreign, data, zero, zero, zero);
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("aba: data was made for a model with another parent or rotor mount at "
                                             "joint 5"),
              std::string::npos)
        << error.what();
  }
}

TEST(Aba, RotorOnTheDrivenLinkBelowAndOnTheBase) {
  // Two joints about z, one arm; motor 2 carried by link 2 itself (it turns with the
  // link, then spins), then motor 1 carried by link 2 as well, then both on the base.
  geardyn::ModelBuilder<double> builder;
  geardyn::Inertial<double> link;
  link.mass = 2.0;
  link.com = Eigen::Vector3d(0.3, 0, 0);
  link.inertia = Eigen::Vector3d(0.01, 0.05, 0.05).asDiagonal();
  builder.addJoint(geardyn::JointType::Revolute, 0, geardyn::Placement<double>(), Eigen::Vector3d::UnitZ(), link);
  builder.addJoint(geardyn::JointType::Revolute, 1,
                   geardyn::Placement<double>::fromXyzRpy(Eigen::Vector3d(0.6, 0, 0), Eigen::Vector3d::Zero()),
                   Eigen::Vector3d::UnitZ(), link);
  geardyn::Rotor<double> rotor;
  rotor.gear_ratio = -50.0;
  rotor.axial_inertia = 3e-4;
  rotor.transverse_inertia = 2e-4;
  rotor.mass = 0.5;
  rotor.center = Eigen::Vector3d(0.1, 0, 0);
  rotor.axis = Eigen::Vector3d::UnitZ();
  rotor.mount = 2;
  builder.setRotor(2, rotor);
  const geardyn::Model<double> self_mounted = builder.build();
  const Eigen::Vector2d q(0.4, -1.1), dq(1.5, -2.0), tau(3.0, -1.0);
  geardyn::Data<double> data(self_mounted);
  const VectorXd ddq = geardyn::aba(self_mounted, data, q, dq, tau);
  EXPECT_LT(relativeError(geardyn::rnea(self_mounted, data, q, dq, ddq), tau), kTolerance);
  // b_22 of the complete model: the locked rotor's rigid body plus 2 k I_m + k² I_m.
  const MatrixXd B = geardyn_test::massMatrixByRnea(self_mounted, q);
  const MatrixXd B_rigid = geardyn_test::massMatrixByRnea(self_mounted, q, RotorModel::Rigid);
  const double k = rotor.gear_ratio, Im = rotor.axial_inertia;
  EXPECT_NEAR(B(1, 1) - B_rigid(1, 1), 2 * k * Im + k * k * Im, 1e-12);
  EXPECT_NEAR(B(0, 1) - B_rigid(0, 1), k * Im, 1e-12);

  builder.setRotor(1, rotor);  // motor 1 on link 2, below its joint: a port from link 2 up to link 1
  const geardyn::Model<double> below = builder.build();
  geardyn::Data<double> below_data(below);
  const VectorXd ddq_below = geardyn::aba(below, below_data, q, dq, tau);
  EXPECT_LT(relativeError(geardyn::rnea(below, below_data, q, dq, ddq_below), tau), kTolerance);
  EXPECT_LT(relativeError(ddq_below, geardyn_test::massMatrixByRnea(below, q).llt().solve(
                                         tau - geardyn::rnea(below, below_data, q, dq, Eigen::Vector2d::Zero()))),
            kTolerance);

  rotor.mount = 0;
  builder.setRotor(1, rotor);
  rotor.axis = Eigen::Vector3d(0.6, 0, 0.8);
  builder.setRotor(2, rotor);  // motor 2 on the base (its joint's parent is link 1)
  const geardyn::Model<double> on_base = builder.build();
  geardyn::Data<double> base_data(on_base);
  const VectorXd ddq_base = geardyn::aba(on_base, base_data, q, dq, tau);
  EXPECT_LT(relativeError(geardyn::rnea(on_base, base_data, q, dq, ddq_base), tau), kTolerance);
  // A rotor on the still base is exactly the usual model.
  EXPECT_LT(relativeError(geardyn::aba(on_base, base_data, q, dq, tau, RotorModel::Approximate), ddq_base), 1e-14);
}

TEST(Aba, SizesAreChecked) {
  std::mt19937 rng(1);
  geardyn_test::RandomRobotOptions options;
  options.dof = 4;
  const geardyn::Model<double> model = geardyn_test::toModel(geardyn_test::randomRobot(rng, options));
  geardyn::Data<double> data(model);
  const VectorXd ok = VectorXd::Zero(4), bad = VectorXd::Zero(3);
  const auto expectMessage = [](const auto& call, const std::string& expected) {
    try {
      call();
      ADD_FAILURE() << "no error, expected: " << expected;
    } catch (const std::invalid_argument& error) {
      EXPECT_NE(std::string(error.what()).find(expected), std::string::npos) << error.what();
    }
  };
  expectMessage([&] { geardyn::aba(model, data, bad, ok, ok); }, "aba: q has size 3x1, expected 4x1");
  expectMessage([&] { geardyn::aba(model, data, ok, bad, ok); }, "aba: dq has size 3x1, expected 4x1");
  expectMessage([&] { geardyn::aba(model, data, ok, ok, bad); }, "aba: tau has size 3x1, expected 4x1");
  const geardyn::Wrenches<double> wrenches = geardyn::Wrenches<double>::Zero(6, 3);
  expectMessage([&] { geardyn::aba(model, data, ok, ok, ok, wrenches); }, "aba: external wrenches have 3 columns");
  options.dof = 3;
  const geardyn::Model<double> other = geardyn_test::toModel(geardyn_test::randomRobot(rng, options));
  geardyn::Data<double> other_data(other);
  expectMessage([&] { geardyn::aba(model, other_data, ok, ok, ok); }, "aba: data was made for a model with 3 joints");
}

TEST(Aba, FloatAgreesWithDouble) {
  for (int index = 0; index < geardyn_test::randomModels(20); ++index) {
    const RandomCase c = randomCase(index, 0.0);
    const geardyn::Model<double> model = geardyn_test::toModel(c.robot);
    const geardyn::Model<float> model_f = model.cast<float>();
    geardyn::Data<double> data(model);
    geardyn::Data<float> data_f(model_f);
    const VectorXd ddq = geardyn::aba(model, data, c.q, c.dq, c.tau);
    const Eigen::VectorXf ddq_f =
        geardyn::aba(model_f, data_f, c.q.cast<float>().eval(), c.dq.cast<float>().eval(), c.tau.cast<float>().eval());
    EXPECT_LT(relativeError(ddq_f.cast<double>(), ddq), 2e-3) << "model " << index;
  }
}

TEST(Aba, AutoDiffGivesTheInverseMassMatrix) {
  // ∂q̈/∂τ = B⁻¹: differentiate aba with respect to τ on a three-joint model with two
  // rotors off their joints' parents.
  using Derivatives = Eigen::Matrix<double, 3, 1>;
  using AD = Eigen::AutoDiffScalar<Derivatives>;
  std::mt19937 rng(11);
  geardyn_test::RandomRobotOptions options;
  options.dof = 3;
  options.foreign_mount_probability = 0.0;
  options.rotorless_probability = 0.0;
  RefRobot robot = geardyn_test::randomRobot(rng, options);
  robot.joints[0].rotor_mount = 2;  // below joint 1: a port from link 2 to link 1
  robot.joints[2].rotor_mount = 1;  // above joint 3's parent: a port from link 2 to link 1
  const geardyn::Model<double> model = geardyn_test::toModel(robot);
  const geardyn::Model<AD> model_ad = model.cast<AD>();
  geardyn::Data<AD> data(model_ad);
  EXPECT_EQ(data.aba_workspace.port_joint.size(), 2u);
  const VectorXd q = geardyn_test::randomVector(rng, 3, 2.0), dq = geardyn_test::randomVector(rng, 3, 2.0);
  geardyn::VectorX<AD> q_ad(3), dq_ad(3), tau_ad(3);
  for (int k = 0; k < 3; ++k) {
    q_ad[k] = AD(q[k], Derivatives::Zero());
    dq_ad[k] = AD(dq[k], Derivatives::Zero());
    tau_ad[k] = AD(1.0 + k, Derivatives::Unit(k));
  }
  const geardyn::VectorX<AD>& ddq = geardyn::aba(model_ad, data, q_ad, dq_ad, tau_ad);
  MatrixXd inverse(3, 3);
  for (int k = 0; k < 3; ++k) inverse.row(k) = ddq[k].derivatives().transpose();
  const MatrixXd B = geardyn_test::massMatrix(robot, q, RefMode::Complete);
  EXPECT_LT((inverse * B - MatrixXd::Identity(3, 3)).lpNorm<Eigen::Infinity>(), 1e-9);
}

}  // namespace aba_test

// Coupled transmissions: every algorithm against the Lagrange oracle (tests/reference) on
// random models with coupling rows (differentials, belts to links far from the joint,
// several rotors per joint), fixed and floating, in all three rotor models; a one-entry
// row equals setRotor's rotor exactly; the regressor's layout with further rotors.
#include "reference/lagrange.hpp"
#include "support/from_reference.hpp"
#include "support/random_case.hpp"
#include "support/relative_error.hpp"
#include "support/wrist.hpp"

#include <geardyn/geardyn.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

namespace coupled_test {

using Eigen::MatrixXd;
using Eigen::VectorXd;
using geardyn::RotorModel;
using geardyn_test::RandomCase;
using geardyn_test::RefMode;
using geardyn_test::relativeError;
using geardyn_test::rowRotor;
using geardyn_test::wrist;

const int kRandomModels = geardyn_test::randomModels(100);
constexpr double kTolerance = 1e-9;
const RefMode kModes[] = {RefMode::Complete, RefMode::Approximate, RefMode::Rigid};

// Model `index`: 1..12 joints (2..12 with a floating base, every other model), chains and
// trees, prismatic joints, extra coupled rotors on 60 % of the joints.
RandomCase randomCase(int index, geardyn_test::Third third = geardyn_test::Third::Acceleration) {
  geardyn_test::CaseOptions options;
  options.seed = 70000 + index;
  options.robot.floating_base = index % 2 == 1;
  options.robot.dof = (options.robot.floating_base ? 2 : 1) + index % 11;
  options.robot.tree = index % 4 >= 2;
  options.robot.coupled_rotor_probability = 0.6;
  options.third = third;
  options.third_scale = third == geardyn_test::Third::Torque ? 20.0 : 5.0;
  return geardyn_test::randomCase(options);
}

std::string label(int index, RefMode mode) {
  return "model " + std::to_string(index) + " mode " + std::to_string(static_cast<int>(mode));
}

// Whether a rotor's row has several entries, or its mount is neither its joint's parent
// nor the base (a belt).
bool couplesJoints(const geardyn::Rotor<double>& rotor) { return rotor.coupling.size() > 1; }
bool drivesFromAfar(const geardyn::Model<double>& model, const geardyn::Rotor<double>& rotor) {
  return rotor.coupling.size() == 1 && rotor.mount != 0 && rotor.mount != model.parent(rotor.coupling[0].joint);
}

TEST(Coupled, RandomModelsHaveDifferentialsBeltsAndSharedJoints) {
  int differentials = 0, belts = 0, shared = 0;
  for (int index = 0; index < kRandomModels; ++index) {
    const auto model = geardyn_test::toModel(randomCase(index).robot);
    std::vector<int> rotors_per_joint(model.jointCount() + 1, 0);
    for (const auto& rotor : model.rotors()) {
      differentials += couplesJoints(rotor);
      belts += drivesFromAfar(model, rotor);
      for (const auto& term : rotor.coupling) ++rotors_per_joint[term.joint];
    }
    for (int count : rotors_per_joint) shared += count > 1;
  }
  EXPECT_GT(differentials, kRandomModels / 2);
  EXPECT_GT(belts, kRandomModels / 2);
  EXPECT_GT(shared, kRandomModels / 2);
}

TEST(Coupled, InverseDynamicsEqualsLagrange) {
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

TEST(Coupled, MassAndCoriolisMatricesEqualLagrange) {
  for (int index = 0; index < kRandomModels; ++index) {
    const RandomCase c = randomCase(index);
    const auto model = geardyn_test::toModel(c.robot);
    geardyn::Data<double> data(model);
    for (const RefMode mode : kModes) {
      const auto rotor_model = geardyn_test::toRotorModel(mode);
      EXPECT_LT(relativeError(geardyn::massMatrix(model, data, c.q, rotor_model),
                              geardyn_test::massMatrix(c.robot, c.q, mode)),
                kTolerance)
          << label(index, mode);
      EXPECT_LT(relativeError(geardyn::coriolisMatrix(model, data, c.q, c.dq, rotor_model),
                              geardyn_test::coriolisMatrix(c.robot, c.q, c.dq, mode)),
                kTolerance)
          << label(index, mode);
    }
  }
}

TEST(Coupled, ForwardDynamicsAndAbaEqualLagrange) {
  for (int index = 0; index < kRandomModels; ++index) {
    const RandomCase c = randomCase(index, geardyn_test::Third::Torque);
    const auto model = geardyn_test::toModel(c.robot);
    geardyn::Data<double> data(model);
    for (const RefMode mode : kModes) {
      const auto rotor_model = geardyn_test::toRotorModel(mode);
      const VectorXd expected = geardyn_test::forwardDynamics(c.robot, c.q, c.dq, c.tau, mode);
      EXPECT_LT(relativeError(geardyn::forwardDynamics(model, data, c.q, c.dq, c.tau, rotor_model), expected),
                kTolerance)
          << label(index, mode);
      // aba solves the coupled joints together (docs/aba.md A16).
      const VectorXd by_aba = geardyn::aba(model, data, c.q, c.dq, c.tau, rotor_model);
      EXPECT_LT(relativeError(by_aba, expected), kTolerance) << label(index, mode);
      EXPECT_LT(relativeError(geardyn::rnea(model, data, c.q, c.dq, by_aba, rotor_model), c.tau), kTolerance)
          << label(index, mode);
    }
  }
}

TEST(Coupled, EnergyEqualsLagrange) {
  for (int index = 0; index < kRandomModels; ++index) {
    const RandomCase c = randomCase(index);
    const auto model = geardyn_test::toModel(c.robot);
    geardyn::Data<double> data(model);
    for (const RefMode mode : kModes) {
      const double expected = geardyn_test::kineticEnergy(c.robot, c.q, c.dq, mode);
      EXPECT_NEAR(geardyn::kineticEnergy(model, data, c.q, c.dq, geardyn_test::toRotorModel(mode)), expected,
                  kTolerance * std::max(1.0, std::abs(expected)))
          << label(index, mode);
    }
    const double potential = geardyn_test::potentialEnergy(c.robot, c.q);
    EXPECT_NEAR(geardyn::potentialEnergy(model, data, c.q), potential, kTolerance * std::max(1.0, std::abs(potential)))
        << index;
  }
}

TEST(Coupled, CentroidalMomentumCountsEveryEntrysSpin) {
  for (int index = 1; index < kRandomModels; index += 2) {  // the floating models
    const RandomCase c = randomCase(index);
    const auto model = geardyn_test::toModel(c.robot);
    geardyn::Data<double> data(model);
    for (const RefMode mode : {RefMode::Complete, RefMode::Rigid}) {
      const auto rotor_model = geardyn_test::toRotorModel(mode);
      const geardyn::Vector6<double> h = geardyn::centroidalMomentum(model, data, c.q, c.dq, rotor_model);
      const geardyn::Vector6<double> by_matrix =
          geardyn::centroidalMomentumMatrix(model, data, c.q, rotor_model) * c.dq;
      EXPECT_LT(relativeError(by_matrix, h), kTolerance) << label(index, mode);
    }
    // The spin momenta add to the rigid one: the complete model's h_G is the rigid one
    // plus Σ I_m θ̇_r z_r over the rotors not on the world.
    geardyn::Data<double> rigid(model);
    Eigen::Vector3d spin = Eigen::Vector3d::Zero();
    geardyn::forwardKinematics(model, rigid, c.q);
    for (const auto& rotor : model.rotors()) {
      if (rotor.mount == 0) continue;
      double rate = 0;
      for (const auto& term : rotor.coupling) rate += term.ratio * c.dq[model.coordinates(term.joint).idx_v];
      spin += rotor.axial_inertia * rate * (geardyn::framePlacement(model, rigid, rotor.mount).rotation * *rotor.axis);
    }
    const geardyn::Vector6<double> rigid_h = geardyn::centroidalMomentum(model, rigid, c.q, c.dq, RotorModel::Rigid);
    EXPECT_LT(relativeError(geardyn::centroidalMomentum(model, data, c.q, c.dq).tail<3>() - rigid_h.tail<3>(), spin),
              kTolerance)
        << index;
  }
}

TEST(Coupled, ARowOfOneEntryIsSetRotorsRotor) {
  for (int index = 0; index < kRandomModels; ++index) {
    RandomCase c = randomCase(index);
    // The joints' own rotors once with setRotor, once as one-entry rows of addRotor.
    geardyn_test::RefRobot as_rows = c.robot;
    as_rows.rotors.clear();
    for (int i = 1; i <= static_cast<int>(as_rows.joints.size()); ++i) {
      geardyn_test::RefJoint& joint = as_rows.joints[i - 1];
      if (!joint.has_rotor) continue;
      as_rows.rotors.push_back(geardyn_test::ownRotor(joint, i));
      joint.has_rotor = false;
    }
    c.robot.rotors.clear();
    const auto by_set = geardyn_test::toModel(c.robot);
    const auto by_add = geardyn_test::toModel(as_rows);
    ASSERT_EQ(by_add.parameterCount(), by_set.parameterCount()) << "one-entry rotors are booked to their joints";
    geardyn::Data<double> set_data(by_set), add_data(by_add);
    for (const RotorModel rotor_model : {RotorModel::Complete, RotorModel::Approximate}) {
      const double tight = 1e-13;
      EXPECT_LT(relativeError(geardyn::rnea(by_add, add_data, c.q, c.dq, c.ddq, rotor_model),
                              geardyn::rnea(by_set, set_data, c.q, c.dq, c.ddq, rotor_model)),
                tight)
          << index;
      EXPECT_LT(relativeError(geardyn::massMatrix(by_add, add_data, c.q, rotor_model),
                              geardyn::massMatrix(by_set, set_data, c.q, rotor_model)),
                tight)
          << index;
      EXPECT_LT(relativeError(geardyn::coriolisMatrix(by_add, add_data, c.q, c.dq, rotor_model),
                              geardyn::coriolisMatrix(by_set, set_data, c.q, c.dq, rotor_model)),
                tight)
          << index;
      EXPECT_LT(relativeError(geardyn::aba(by_add, add_data, c.q, c.dq, c.ddq, rotor_model),
                              geardyn::aba(by_set, set_data, c.q, c.dq, c.ddq, rotor_model)),
                tight)
          << index;
      EXPECT_LT(relativeError(geardyn::regressor(by_add, add_data, c.q, c.dq, c.ddq, rotor_model),
                              geardyn::regressor(by_set, set_data, c.q, c.dq, c.ddq, rotor_model)),
                tight)
          << index;
    }
  }
}

TEST(Coupled, RegressorTimesParametersIsInverseDynamics) {
  int further_rotors = 0;
  for (int index = 0; index < kRandomModels; ++index) {
    const RandomCase c = randomCase(index);
    const auto model = geardyn_test::toModel(c.robot);
    geardyn::Data<double> data(model);
    const VectorXd pi = geardyn::parameters(model);
    ASSERT_EQ(pi.size(), model.parameterCount());
    const int n = model.jointCount();
    further_rotors += model.parameterCount() - geardyn::kParametersPerJoint * n;
    for (int i = 1; i <= n; ++i) {
      const int booked = model.bookedRotor(i);
      const double expected = booked < 0 ? 0.0 : model.rotors()[booked].axial_inertia;
      EXPECT_EQ(pi[geardyn::parameterIndex(i, geardyn::Parameter::RotorInertia)], expected) << index;
    }
    for (const RefMode mode : kModes) {
      const auto rotor_model = geardyn_test::toRotorModel(mode);
      const VectorXd by_regressor = geardyn::regressor(model, data, c.q, c.dq, c.ddq, rotor_model) * pi;
      EXPECT_LT(relativeError(by_regressor, geardyn_test::inverseDynamics(c.robot, c.q, c.dq, c.ddq, mode)),
                kTolerance)
          << label(index, mode);
    }
    // The parameters round-trip, each further rotor's I_m included.
    const auto rebuilt = geardyn::withParameters(model, pi);
    EXPECT_EQ(geardyn::parameters(rebuilt), pi) << index;
    geardyn::Data<double> rebuilt_data(rebuilt);
    EXPECT_LT(relativeError(geardyn::rnea(rebuilt, rebuilt_data, c.q, c.dq, c.ddq),
                            geardyn::rnea(model, data, c.q, c.dq, c.ddq)),
              kTolerance)
        << index;
  }
  EXPECT_GT(further_rotors, kRandomModels);
}

TEST(Coupled, FurtherRotorsAreNamedAndFollowTheJointsBlocks) {
  RandomCase c;
  int index = 0;
  for (;; ++index) {
    c = randomCase(index);
    if (!c.robot.rotors.empty()) break;
  }
  const auto model = geardyn_test::toModel(c.robot);
  const std::vector<std::string> names = geardyn::parameterNames(model);
  ASSERT_EQ(static_cast<int>(names.size()), model.parameterCount());
  const int n = model.jointCount();
  EXPECT_EQ(names[geardyn::parameterIndex(n, geardyn::Parameter::RotorInertia)], "Im" + std::to_string(n));
  int further = geardyn::kParametersPerJoint * n;
  for (int r = 0; r < static_cast<int>(model.rotors().size()); ++r) {
    bool booked = false;
    for (int i = 1; i <= n; ++i) booked = booked || model.bookedRotor(i) == r;
    if (booked) continue;
    EXPECT_EQ(names[further++], "Im_" + model.rotors()[r].name) << "in the order of Model::rotors()";
    EXPECT_EQ(model.rotors()[r].name, "rotor" + std::to_string(r + 1)) << "the default name";
  }
  EXPECT_EQ(further, model.parameterCount());
}

TEST(Coupled, MotorTorquesOfADifferentialAreWorkedByHand) {
  // θ_a = k (q1 + q2), θ_b = k (q1 − q2): Γᵀ τ_m = τ gives τ_a = (τ1 + τ2) / 2k and
  // τ_b = (τ1 − τ2) / 2k.
  const double k = 9.7;
  geardyn::ModelBuilder<double> builder = wrist();
  builder.addRotor(rowRotor({{1, k}, {2, k}}));
  builder.addRotor(rowRotor({{1, k}, {2, -k}}));
  const auto model = builder.build();
  const Eigen::Vector2d tau(3.0, -1.0);
  const VectorXd motor = geardyn::motorTorques(model, tau);
  EXPECT_NEAR(motor[0], (3.0 - 1.0) / (2 * k), 1e-15);
  EXPECT_NEAR(motor[1], (3.0 + 1.0) / (2 * k), 1e-15);
  const MatrixXd gamma = geardyn::couplingMatrix(model);
  EXPECT_EQ(gamma, (MatrixXd(2, 2) << k, k, k, -k).finished());
}

TEST(Coupled, ADifferentialsRotorsHaveTheirColumnsAndReadableBaseParameters) {
  // Both rotors on the base (it does not turn): their kinetic energy is
  // ½ I_a k² (q̇1 + q̇2)² + ½ I_b k² (q̇1 − q̇2)², so Y's columns for I_a and I_b are
  // k² (q̈1 + q̈2) [1; 1] and k² (q̈1 − q̈2) [1; −1], in the complete and the usual model.
  const double k = 9.7;
  geardyn::ModelBuilder<double> builder = wrist();
  builder.addRotor(rowRotor({{1, k}, {2, k}}));
  builder.addRotor(rowRotor({{1, k}, {2, -k}}));
  const auto model = builder.build();
  ASSERT_EQ(model.parameterCount(), 2 * geardyn::kParametersPerJoint + 2);
  const int a = 2 * geardyn::kParametersPerJoint, b = a + 1;
  EXPECT_EQ(geardyn::parameterNames(model)[a], "Im_rotor1");
  EXPECT_EQ(geardyn::parameterNames(model)[b], "Im_rotor2");
  geardyn::Data<double> data(model);
  const Eigen::Vector2d q(0.3, -1.1), dq(1.7, 0.4), ddq(-0.6, 2.3);
  for (const RotorModel mode : {RotorModel::Complete, RotorModel::Approximate}) {
    const MatrixXd& Y = geardyn::regressor(model, data, q, dq, ddq, mode);
    EXPECT_LT(relativeError(VectorXd(Y.col(a)), VectorXd(k * k * (ddq[0] + ddq[1]) * Eigen::Vector2d(1, 1))), 1e-14);
    EXPECT_LT(relativeError(VectorXd(Y.col(b)), VectorXd(k * k * (ddq[0] - ddq[1]) * Eigen::Vector2d(1, -1))), 1e-14);
    // Izz1's column is [q̈1; 0] and Iyy2's [0; q̈2] (link 2 turns about its y, which stays
    // normal to z_1), so I_b's column is 2k² (Izz1's + Iyy2's) − I_a's: I_a is a base
    // parameter of its own and I_b folds into three, readably.
    geardyn::BaseParameterOptions options;
    options.rotor_model = mode;
    const auto base = geardyn::baseParameters(model, options);
    const auto row = [&](int parameter) {
      const auto found = std::find(base.independent.begin(), base.independent.end(), parameter);
      return found == base.independent.end() ? -1 : static_cast<int>(found - base.independent.begin());
    };
    const int izz1 = row(geardyn::parameterIndex(1, geardyn::Parameter::InertiaZZ));
    const int iyy2 = row(geardyn::parameterIndex(2, geardyn::Parameter::InertiaYY));
    ASSERT_GE(izz1, 0);
    ASSERT_GE(iyy2, 0);
    ASSERT_GE(row(a), 0);
    EXPECT_EQ(row(b), -1);
    EXPECT_NEAR(base.K(izz1, b), 2 * k * k, 1e-9);
    EXPECT_NEAR(base.K(iyy2, b), 2 * k * k, 1e-9);
    EXPECT_NEAR(base.K(row(a), b), -1.0, 1e-12);
    EXPECT_EQ(base.combinations[row(a)], "Im_rotor1 - Im_rotor2");
  }
}

TEST(Coupled, MotorTorquesOfRedundantMotorsAreTheLeastNorm) {
  // Two motors in parallel on joint 1 (ratios 50 and 100), one on joint 2: τ_m on joint 1
  // is γ τ1 / |γ|², the least-norm split.
  geardyn::ModelBuilder<double> builder = wrist();
  builder.addRotor(rowRotor({{1, 50.0}}));
  builder.addRotor(rowRotor({{1, 100.0}}));
  builder.addRotor(rowRotor({{2, 20.0}}));
  const auto model = builder.build();
  const VectorXd motor = geardyn::motorTorques(model, Eigen::Vector2d(12.5, 4.0));
  EXPECT_NEAR(motor[0], 50.0 * 12.5 / (50.0 * 50.0 + 100.0 * 100.0), 1e-15);
  EXPECT_NEAR(motor[1], 100.0 * 12.5 / (50.0 * 50.0 + 100.0 * 100.0), 1e-15);
  EXPECT_NEAR(motor[2], 4.0 / 20.0, 1e-15);
}

TEST(Coupled, MotorTorquesNameAJointWithoutMotorAndASingularRow) {
  geardyn::ModelBuilder<double> builder = wrist();
  builder.addRotor(rowRotor({{1, 10.0}}));
  const auto one_motor = builder.build();
  try {
    geardyn::motorTorques(one_motor, Eigen::Vector2d(1, 1));
    ADD_FAILURE() << "accepted a joint without motor";
  } catch (const std::invalid_argument& error) {
    EXPECT_STREQ(error.what(), "motorTorques: joint 2 ('roll') has no motor: no rotor's coupling row reaches it");
  }
  geardyn::ModelBuilder<double> singular = wrist();
  singular.addRotor(rowRotor({{1, 20.0}, {2, 40.0}}));
  singular.addRotor(rowRotor({{1, -5.0}, {2, -10.0}}));
  try {
    geardyn::motorTorques(singular.build(), Eigen::Vector2d(1, 1));
    ADD_FAILURE() << "accepted a singular Γ";
  } catch (const std::invalid_argument& error) {
    EXPECT_STREQ(error.what(), "motorTorques: Γ is singular: the 2 rotors' rows have rank 1 over the 2 actuated "
                               "joints, and the motors cannot set the torques of joints 1 ('pitch'), 2 ('roll') "
                               "independently (some combination of them is 0 whatever the motor torques)");
  }
}

TEST(Coupled, MotorTorquesDoTheJointsVirtualWork) {
  int checked = 0;
  for (int index = 0; index < kRandomModels; ++index) {
    const RandomCase c = randomCase(index);
    const auto model = geardyn_test::toModel(c.robot);
    geardyn::Data<double> data(model);
    const VectorXd tau = geardyn::rnea(model, data, c.q, c.dq, c.ddq);
    VectorXd motor;
    try {
      motor = geardyn::motorTorques(model, tau);
    } catch (const std::invalid_argument& error) {
      EXPECT_NE(std::string(error.what()).find("has no motor"), std::string::npos) << error.what();
      continue;
    }
    const int first = model.hasFloatingBase() ? 6 : 0;
    const MatrixXd gamma = geardyn::couplingMatrix(model);
    EXPECT_LT(relativeError(VectorXd((gamma.transpose() * motor).tail(model.nv() - first)),
                            VectorXd(tau.tail(model.nv() - first))),
              1e-10)
        << index;
    // The map made once gives the same on another τ, and nothing of a free-flyer's wrench.
    geardyn::MotorTorqueMap<double> map(model);
    const VectorXd other = geardyn::rnea(model, data, c.q, c.dq, VectorXd(-c.ddq));
    EXPECT_EQ(map(other), geardyn::motorTorques(model, other)) << index;
    EXPECT_TRUE(map.matrix().leftCols(first).isZero()) << index;
    ++checked;
  }
  EXPECT_GT(checked, kRandomModels / 3);
}

}  // namespace coupled_test

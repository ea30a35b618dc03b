// The floating base: every algorithm against the Lagrange oracle (tests/reference) on random
// floating trees, with rotors on the trunk, on parents and on foreign links; the manifold
// operations; free flight under RK4.
#include "reference/lagrange.hpp"
#include "support/from_reference.hpp"
#include "support/random_case.hpp"
#include "support/relative_error.hpp"

#include <geardyn/geardyn.hpp>
#include <gtest/gtest.h>
#include <unsupported/Eigen/AutoDiff>

#include <algorithm>
#include <iostream>
#include <random>
#include <string>
#include <utility>

namespace floating_test {

using Eigen::MatrixXd;
using Eigen::VectorXd;
using geardyn::RotorModel;
using geardyn_test::RandomCase;
using geardyn_test::RefMode;
using geardyn_test::relativeError;

const int kRandomModels = geardyn_test::randomModels(100);
constexpr double kTolerance = 1e-9;
const RefMode kModes[] = {RefMode::Complete, RefMode::Approximate, RefMode::Rigid};

// Floating tree `index`: 2..12 joints (the free-flyer and up to 11 below the trunk), chains
// and trees, prismatic joints, rotors on the parent, the trunk (30 %) and any link (30 %).
RandomCase randomCase(int index, geardyn_test::Third third = geardyn_test::Third::Acceleration) {
  geardyn_test::CaseOptions options;
  options.seed = 40000 + index;
  options.robot.floating_base = true;
  options.robot.dof = 2 + index % 11;
  options.robot.tree = index % 2 == 1;
  options.robot.random_gravity = index % 3 == 0;
  options.third = third;
  options.third_scale = third == geardyn_test::Third::Torque ? 20.0 : 5.0;
  return geardyn_test::randomCase(options);
}

std::string label(int index, RefMode mode) {
  return "model " + std::to_string(index) + " mode " + std::to_string(static_cast<int>(mode));
}

TEST(Floating, ModelsHaveTheFreeFlyersSizes) {
  const RandomCase c = randomCase(5);
  const auto model = geardyn_test::toModel(c.robot);
  ASSERT_TRUE(model.hasFloatingBase());
  EXPECT_EQ(model.nq(), geardyn_test::configurationSize(c.robot));
  EXPECT_EQ(model.nv(), geardyn_test::velocitySize(c.robot));
  EXPECT_EQ(model.coordinates(1).nq, 7);
  EXPECT_EQ(model.coordinates(2).idx_q, 7);
  EXPECT_EQ(model.coordinates(2).idx_v, 6);
}

TEST(Floating, InverseDynamicsEqualsLagrange) {
  int trunk_rotors = 0, foreign_rotors = 0;
  for (int index = 0; index < kRandomModels; ++index) {
    const RandomCase c = randomCase(index);
    const auto model = geardyn_test::toModel(c.robot);
    geardyn::Data<double> data(model);
    for (const RefMode mode : kModes) {
      const VectorXd expected = geardyn_test::inverseDynamics(c.robot, c.q, c.dq, c.ddq, mode);
      const auto rotor_model = geardyn_test::toRotorModel(mode);
      EXPECT_LT(relativeError(geardyn::rnea(model, data, c.q, c.dq, c.ddq, rotor_model), expected), kTolerance)
          << label(index, mode);
      const VectorXd g = geardyn_test::gravityVector(c.robot, c.q);
      EXPECT_LT(relativeError(geardyn::gravity(model, data, c.q), g), kTolerance) << label(index, mode);
      const VectorXd h = geardyn_test::coriolisVector(c.robot, c.q, c.dq, mode) + g;
      EXPECT_LT(relativeError(geardyn::nonlinearEffects(model, data, c.q, c.dq, rotor_model), h), kTolerance)
          << label(index, mode);
      EXPECT_LT(relativeError(geardyn::velocityTerms(model, data, c.q, c.dq, rotor_model), h - g), kTolerance)
          << label(index, mode);
    }
    for (int i = 2; i <= model.jointCount(); ++i) {
      if (!model.rotor(i)) continue;
      trunk_rotors += model.rotor(i)->mount == 1;
      foreign_rotors += model.rotor(i)->mount != 1 && model.rotor(i)->mount != model.parent(i);
    }
  }
  EXPECT_GT(trunk_rotors, kRandomModels / 2) << "the interesting case: rotors in the trunk";
  EXPECT_GT(foreign_rotors, kRandomModels / 2);
}

TEST(Floating, MassAndCoriolisMatricesEqualLagrange) {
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

TEST(Floating, ForwardDynamicsInvertsInverseDynamics) {
  for (int index = 0; index < kRandomModels; ++index) {
    const RandomCase c = randomCase(index, geardyn_test::Third::Torque);
    const auto model = geardyn_test::toModel(c.robot);
    geardyn::Data<double> data(model);
    for (const RefMode mode : kModes) {
      const auto rotor_model = geardyn_test::toRotorModel(mode);
      const VectorXd expected = geardyn_test::forwardDynamics(c.robot, c.q, c.dq, c.tau, mode);
      const VectorXd by_aba = geardyn::aba(model, data, c.q, c.dq, c.tau, rotor_model);
      EXPECT_LT(relativeError(by_aba, expected), kTolerance) << label(index, mode);
      EXPECT_LT(relativeError(geardyn::forwardDynamics(model, data, c.q, c.dq, c.tau, rotor_model), expected),
                kTolerance)
          << label(index, mode);
      EXPECT_LT(relativeError(geardyn::rnea(model, data, c.q, c.dq, by_aba, rotor_model), c.tau), kTolerance)
          << label(index, mode);
    }
  }
}

TEST(Floating, ExternalWrenchesActOnTheTrunkAndTheLinks) {
  for (int index = 0; index < geardyn_test::randomModels(20); ++index) {
    const RandomCase c = randomCase(index, geardyn_test::Third::Torque);
    const auto model = geardyn_test::toModel(c.robot);
    geardyn::Data<double> data(model);
    const geardyn::Wrenches<double> wrenches = MatrixXd::Random(6, model.jointCount()) * 5.0;
    const VectorXd ddq = geardyn::aba(model, data, c.q, c.dq, c.tau, wrenches);
    EXPECT_LT(relativeError(geardyn::rnea(model, data, c.q, c.dq, ddq, wrenches), c.tau), kTolerance);
    EXPECT_GT(relativeError(geardyn::aba(model, data, c.q, c.dq, c.tau), ddq), 1e-6) << "the wrenches act";
  }
}

TEST(Floating, EnergiesEqualLagrange) {
  for (int index = 0; index < kRandomModels; ++index) {
    const RandomCase c = randomCase(index);
    const auto model = geardyn_test::toModel(c.robot);
    geardyn::Data<double> data(model);
    for (const RefMode mode : kModes) {
      const double expected = geardyn_test::kineticEnergyFromBodyVelocities(c.robot, c.q, c.dq, mode);
      EXPECT_NEAR(geardyn::kineticEnergy(model, data, c.q, c.dq, geardyn_test::toRotorModel(mode)), expected,
                  kTolerance * std::abs(expected))
          << label(index, mode);
    }
    const double potential = geardyn_test::potentialEnergy(c.robot, c.q);
    EXPECT_NEAR(geardyn::potentialEnergy(model, data, c.q), potential, kTolerance * (1 + std::abs(potential)))
        << "model " << index;
  }
}

TEST(Floating, RegressorTimesParametersIsRnea) {
  for (int index = 0; index < kRandomModels; ++index) {
    const RandomCase c = randomCase(index);
    const auto model = geardyn_test::toModel(c.robot);
    geardyn::Data<double> data(model);
    const VectorXd pi = geardyn::parameters(model);
    EXPECT_EQ(pi[geardyn::parameterIndex(1, geardyn::Parameter::RotorInertia)], 0.0);
    for (const RefMode mode : kModes) {
      const auto rotor_model = geardyn_test::toRotorModel(mode);
      const VectorXd expected = geardyn_test::inverseDynamics(c.robot, c.q, c.dq, c.ddq, mode);
      EXPECT_LT(relativeError(geardyn::regressor(model, data, c.q, c.dq, c.ddq, rotor_model) * pi, expected),
                kTolerance)
          << label(index, mode);
    }
  }
}

TEST(Floating, IntegrateAndDifferenceMatchTheOracle) {
  std::mt19937 rng(11);
  for (int index = 0; index < geardyn_test::randomModels(30); ++index) {
    const RandomCase c = randomCase(index);
    const auto model = geardyn_test::toModel(c.robot);
    const VectorXd delta = geardyn_test::randomVector(rng, model.nv(), 1.5);
    const VectorXd moved = geardyn::integrate(model, c.q, delta);
    EXPECT_LT((moved - geardyn_test::integrate(c.robot, c.q, delta)).lpNorm<Eigen::Infinity>(), 1e-12);
    EXPECT_NEAR(moved.segment<4>(3).norm(), 1.0, 1e-14);
    EXPECT_LT((geardyn::difference(model, c.q, moved) - delta).lpNorm<Eigen::Infinity>(), 1e-10);
    EXPECT_LT(geardyn::difference(model, c.q, c.q).norm(), 1e-14);
    VectorXd unnormalised = c.q;
    unnormalised.segment<4>(3) *= 3.0;
    geardyn::Data<double> data(model);
    const VectorXd tau = geardyn::rnea(model, data, c.q, c.dq, c.dq);
    EXPECT_LT(relativeError(geardyn::rnea(model, data, unnormalised, c.dq, c.dq), tau), 1e-14)
        << "a quaternion of any norm is the same rotation";
    geardyn::normalize(model, unnormalised);
    EXPECT_LT((unnormalised - c.q).norm(), 1e-15);
  }
  const auto model = geardyn_test::toModel(randomCase(0).robot);
  const VectorXd q0 = geardyn::neutral(model);
  EXPECT_EQ(q0.segment<4>(3), Eigen::Vector4d(0, 0, 0, 1));
  EXPECT_EQ(q0.head<3>(), Eigen::Vector3d::Zero());
}

// Free flight: no gravity, τ = 0. Two seconds of RK4 at 1 ms keep the momentum (the
// oracle's, rotor spin included) and the kinetic energy, each to 1e-7 of its size.
TEST(Floating, FreeFlightConservesMomentumAndEnergyUnderRungeKutta) {
  for (int index : {3, 8, 13}) {
    RandomCase c = randomCase(index);
    c.robot.gravity.setZero();
    const auto model = geardyn_test::toModel(c.robot);
    geardyn::Data<double> data(model);
    VectorXd q = c.q, v = c.dq;
    const VectorXd zero = VectorXd::Zero(model.nv());
    const Eigen::Matrix<double, 6, 1> momentum = geardyn_test::momentum(c.robot, q, v, RefMode::Complete);
    const double energy = geardyn::kineticEnergy(model, data, q, v);
    for (int step = 0; step < 2000; ++step) geardyn::rungeKutta4Step(model, data, q, v, zero, 1e-3);
    geardyn::normalize(model, q);
    EXPECT_LT(relativeError(geardyn_test::momentum(c.robot, q, v, RefMode::Complete), momentum), 1e-7)
        << "model " << index;
    EXPECT_NEAR(geardyn::kineticEnergy(model, data, q, v), energy, 1e-7 * energy) << "model " << index;
    EXPECT_GT(geardyn::difference(model, c.q, q).head<6>().norm(), 0.1) << "the trunk moved";
  }
}

// Free flight, exactly: with no gravity and τ = 0, the centroidal momentum h_G(q(t), v(t))
// along q̇ = v, v̇ = aba(q, v, 0) has a zero rate. The rate is the exact time derivative at
// t = 0 (Eigen::AutoDiffScalar in t through q ⊕ t v and v + t a), so it is zero to
// round-off, relative to ‖|A_G| |a|‖∞, the size of the rate that the acceleration alone
// would give. Each rotor model conserves its own momentum: the complete model the
// momentum with the rotors' spin; the approximate one the rigid momentum, since k_r² I_m
// acts on the joint coordinates only, which the trunk's motion leaves unchanged. A rotor
// on the world spins at k_r q̇_j whatever the trunk does, so its momentum is not the
// robot's (centroidalMomentum leaves it out) and the rest is conserved all the same.
TEST(Floating, FreeFlightMomentumRateFromAbaIsZero) {
  using Time = Eigen::AutoDiffScalar<Eigen::Matrix<double, 1, 1>>;
  const auto rate = [](double value, double derivative) { return Time(value, Eigen::Matrix<double, 1, 1>(derivative)); };
  const std::pair<RotorModel, RotorModel> modes[] = {{RotorModel::Complete, RotorModel::Complete},
                                                      {RotorModel::Approximate, RotorModel::Rigid},
                                                      {RotorModel::Rigid, RotorModel::Rigid}};
  int on_world = 0;
  double worst = 0;
  for (int index = 0; index < kRandomModels; ++index) {
    RandomCase c = randomCase(index);
    c.robot.gravity.setZero();
    const auto model = geardyn_test::toModel(c.robot);
    const auto& rotors = model.rotorRecords();
    on_world += static_cast<int>(std::count_if(rotors.begin(), rotors.end(), [](const auto& r) { return r.mount == 0; }));
    geardyn::Data<double> data(model);
    const geardyn::Model<Time> timed = model.cast<Time>();
    geardyn::Data<Time> timed_data(timed);
    const VectorXd zero = VectorXd::Zero(model.nv());
    for (const auto& [dynamics, momentum] : modes) {
      const VectorXd a = geardyn::aba(model, data, c.q, c.dq, zero, dynamics);
      geardyn::VectorX<Time> step(model.nv()), v(model.nv());
      for (int k = 0; k < model.nv(); ++k) {
        step[k] = rate(0.0, c.dq[k]);
        v[k] = rate(c.dq[k], a[k]);
      }
      const geardyn::VectorX<Time> q = geardyn::integrate(timed, c.q.cast<Time>().eval(), step);
      const geardyn::Vector6<Time> h = geardyn::centroidalMomentum(timed, timed_data, q, v, momentum);
      Eigen::Matrix<double, 6, 1> h_rate;
      for (int r = 0; r < 6; ++r) h_rate[r] = h[r].derivatives()[0];
      const double scale =
          (geardyn::centroidalMomentumMatrix(model, data, c.q, momentum).cwiseAbs() * a.cwiseAbs()).maxCoeff();
      ASSERT_GT(scale, 0.0) << "model " << index;
      worst = std::max(worst, h_rate.cwiseAbs().maxCoeff() / scale);
      EXPECT_LT(h_rate.cwiseAbs().maxCoeff(), 1e-12 * scale)
          << "model " << index << ", aba " << static_cast<int>(dynamics) << ": rate " << h_rate.transpose();
    }
  }
  EXPECT_GT(on_world, 0);
  std::cout << kRandomModels << " free floating trees (" << on_world
            << " rotors on the world): largest |dh_G/dt| / (|A_G| |a|) " << worst << "\n";
}

// The Lie-group RK4 is of fourth order on the free-flyer: halving the step divides the
// error of 0.4 s of free flight (against a step of 1/8 the size) by about 16.
TEST(Floating, RungeKuttaIsOfFourthOrderOnTheFreeFlyer) {
  RandomCase c = randomCase(6);
  c.robot.gravity.setZero();
  const auto model = geardyn_test::toModel(c.robot);
  geardyn::Data<double> data(model);
  const VectorXd zero = VectorXd::Zero(model.nv());
  const auto flight = [&](int steps) {
    VectorXd q = c.q, v = 4.0 * c.dq;
    for (int step = 0; step < steps; ++step) geardyn::rungeKutta4Step(model, data, q, v, zero, 0.4 / steps);
    return q;
  };
  const VectorXd reference = flight(800);
  const double coarse = geardyn::difference(model, reference, flight(100)).norm();
  const double fine = geardyn::difference(model, reference, flight(200)).norm();
  EXPECT_GT(coarse / fine, 12.0) << "errors " << coarse << " and " << fine;
  EXPECT_LT(coarse / fine, 20.0) << "errors " << coarse << " and " << fine;
}

TEST(Floating, WrongSizesAndJointsAreRefusedByName) {
  const auto model = geardyn_test::toModel(randomCase(4).robot);
  geardyn::Data<double> data(model);
  const VectorXd v = VectorXd::Zero(model.nv());
  try {
    geardyn::rnea(model, data, v, v, v);
    ADD_FAILURE() << "q of size nv was accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("q has size"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("nq"), std::string::npos) << error.what();
  }
  geardyn::ModelBuilder<double> builder;
  builder.addFloatingBase(geardyn::Inertial<double>());
  EXPECT_THROW(builder.addFloatingBase(geardyn::Inertial<double>()), std::invalid_argument);
  EXPECT_THROW(builder.addJoint(geardyn::JointType::Revolute, 0, {}, Eigen::Vector3d::UnitZ(), {}),
               std::invalid_argument);
  geardyn::Rotor<double> rotor;
  rotor.axial_inertia = 1e-4;
  builder.setRotor(1, rotor);
  EXPECT_THROW(builder.build(), std::invalid_argument);
}

}  // namespace floating_test

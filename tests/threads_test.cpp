// One Model shared read-only by several threads, each with its own Data: rnea, B, C, aba,
// the regressor and the centroidal momentum computed concurrently equal a single-threaded
// run bit for bit, with a fixed and with a floating base, and with coupling rows and mimic
// joints.
// The ThreadSanitizer build of this file (`./run tsan`) checks that nothing races.
#include "reference/random_robot.hpp"
#include "support/from_reference.hpp"

#include <geardyn/geardyn.hpp>
#include <geardyn/regressor.hpp>
#ifdef GEARDYN_PUMA_URDF
#include <geardyn/urdf.hpp>
#endif
#include <gtest/gtest.h>

#include <atomic>
#include <cstring>
#include <exception>
#include <random>
#include <string>
#include <thread>
#include <vector>

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;
using geardyn::RotorModel;

constexpr int kThreads = 4;
constexpr int kIterations = 200;  // per thread; each thread computes every state once

// Iteration k's state, fixed by its seed; the rotor model cycles through all three.
struct State {
  VectorXd q, dq, ddq, tau;
  RotorModel rotor_model = RotorModel::Complete;
};

struct Results {
  VectorXd tau;    // rnea
  MatrixXd B;      // massMatrix
  MatrixXd C;      // coriolisMatrix
  VectorXd ddq;    // aba
  MatrixXd Y;      // regressor
  VectorXd h_G;    // centroidalMomentum
};

// q within [-3, 3] (a fixed base, the draws of old) or geardyn::randomConfiguration.
std::vector<State> states(const geardyn::Model<double>& model) {
  const int dof = model.nv();
  const RotorModel rotor_models[] = {RotorModel::Complete, RotorModel::Approximate, RotorModel::Rigid};
  std::vector<State> result(kIterations);
  for (int k = 0; k < kIterations; ++k) {
    std::mt19937 rng(70000 + k);
    State& s = result[static_cast<std::size_t>(k)];
    s.q = model.hasFloatingBase() ? geardyn::randomConfiguration(model, rng) : geardyn_test::randomVector(rng, dof, 3.0);
    s.dq = geardyn_test::randomVector(rng, dof, 2.0);
    s.ddq = geardyn_test::randomVector(rng, dof, 5.0);
    s.tau = geardyn_test::randomVector(rng, dof, 20.0);
    s.rotor_model = rotor_models[k % 3];
  }
  return result;
}

Results compute(const geardyn::Model<double>& model, geardyn::Data<double>& data, const State& s) {
  Results r;
  r.tau = geardyn::rnea(model, data, s.q, s.dq, s.ddq, s.rotor_model);
  r.B = geardyn::massMatrix(model, data, s.q, s.rotor_model);
  r.C = geardyn::coriolisMatrix(model, data, s.q, s.dq, s.rotor_model);
  r.ddq = geardyn::aba(model, data, s.q, s.dq, s.tau, s.rotor_model);
  r.Y = geardyn::regressor(model, data, s.q, s.dq, s.ddq, s.rotor_model);
  r.h_G = geardyn::centroidalMomentum(model, data, s.q, s.dq, s.rotor_model);
  return r;
}

template <class Derived> bool bitIdentical(const Eigen::DenseBase<Derived>& a, const Eigen::DenseBase<Derived>& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() &&
         std::memcmp(a.derived().data(), b.derived().data(), sizeof(double) * static_cast<std::size_t>(a.size())) == 0;
}

// Runs every state on kThreads threads at once, each thread with its own Data and
// starting at another state (so that different states are in flight together and each
// Data has another history), and compares every result with the single-threaded one.
void expectSameAsSingleThreaded(const geardyn::Model<double>& model) {
  const std::vector<State> all = states(model);

  std::vector<Results> expected;
  {
    geardyn::Data<double> data(model);
    for (const State& s : all) expected.push_back(compute(model, data, s));
  }

  std::vector<std::vector<Results>> got(kThreads, std::vector<Results>(kIterations));
  std::vector<std::exception_ptr> errors(kThreads);
  std::atomic<int> ready{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&, t] {
      try {
        geardyn::Data<double> data(model);
        ++ready;
        while (ready.load() < kThreads) std::this_thread::yield();  // start together
        for (int iteration = 0; iteration < kIterations; ++iteration) {
          const int k = (iteration + t * kIterations / kThreads) % kIterations;
          got[static_cast<std::size_t>(t)][static_cast<std::size_t>(k)] =
              compute(model, data, all[static_cast<std::size_t>(k)]);
        }
      } catch (...) {
        errors[static_cast<std::size_t>(t)] = std::current_exception();
      }
    });
  }
  for (std::thread& thread : threads) thread.join();

  // Assertions only here, on the main thread.
  for (int t = 0; t < kThreads; ++t) {
    if (errors[static_cast<std::size_t>(t)]) std::rethrow_exception(errors[static_cast<std::size_t>(t)]);
    int mismatches = 0;
    for (int k = 0; k < kIterations; ++k) {
      const Results& a = got[static_cast<std::size_t>(t)][static_cast<std::size_t>(k)];
      const Results& b = expected[static_cast<std::size_t>(k)];
      const bool same = bitIdentical(a.tau, b.tau) && bitIdentical(a.B, b.B) && bitIdentical(a.C, b.C) &&
                        bitIdentical(a.ddq, b.ddq) && bitIdentical(a.Y, b.Y) && bitIdentical(a.h_G, b.h_G);
      if (!same && ++mismatches <= 3) ADD_FAILURE() << "thread " << t << ", state " << k << " differs";
    }
    EXPECT_EQ(mismatches, 0) << "thread " << t;
  }
}

TEST(Threads, RandomTreeWithRotorsSharedByFourThreads) {
  std::mt19937 rng(707);
  geardyn_test::RandomRobotOptions options;
  options.dof = 9;
  options.tree = true;
  options.foreign_mount_probability = 0.5;  // aba's ports as well as plain parents
  const geardyn::Model<double> model = geardyn_test::toModel(geardyn_test::randomRobot(rng, options));
  expectSameAsSingleThreaded(model);
}

TEST(Threads, FloatingTreeWithRotorsInTheTrunkSharedByFourThreads) {
  std::mt19937 rng(708);
  geardyn_test::RandomRobotOptions options;
  options.floating_base = true;
  options.dof = 10;
  options.tree = true;
  options.foreign_mount_probability = 0.3;
  const geardyn::Model<double> model = geardyn_test::toModel(geardyn_test::randomRobot(rng, options));
  ASSERT_TRUE(model.hasFloatingBase());
  expectSameAsSingleThreaded(model);
}

TEST(Threads, FloatingTreeWithCoupledRotorsAndMimicJointsSharedByFourThreads) {
  std::mt19937 rng(709);
  geardyn_test::RandomRobotOptions options;
  options.floating_base = true;
  options.dof = 10;
  options.tree = true;
  options.foreign_mount_probability = 0.3;
  options.coupled_rotor_probability = 0.4;
  options.mimic_probability = 0.3;
  const geardyn::Model<double> model = geardyn_test::toModel(geardyn_test::randomRobot(rng, options));
  ASSERT_TRUE(model.hasMimicJoints());
  ASSERT_GT(model.rotors().size(), model.nv() / 2);
  expectSameAsSingleThreaded(model);
}

#ifdef GEARDYN_PUMA_URDF
TEST(Threads, BundledPumaSharedByFourThreads) {
  const geardyn::Model<double> model = geardyn::urdf::loadFile(GEARDYN_PUMA_URDF);
  ASSERT_EQ(model.nv(), 6);
  expectSameAsSingleThreaded(model);
}
#endif

}  // namespace

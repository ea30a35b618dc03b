// The one random test case of the unit tests: a robot in the oracle's description
// (reference/random_robot.hpp) and a state for it, drawn from one seed in a fixed order
// (the robot, q, q̇, then q̈ or τ), so that each test keeps its models seed for seed.
#pragma once

#include "reference/random_robot.hpp"
#include "reference/robot_description.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <cstdlib>
#include <random>

namespace geardyn_test {

// What a random case draws after q and q̇.
enum class Third { Acceleration, Torque };

struct CaseOptions {
  unsigned seed = 0;
  // The robot; robot.dof = 0 draws it first from the seed's generator, 1 + rng() % 12.
  RandomRobotOptions robot;
  // q's coordinates (and a floating trunk's position) uniform in ±q_scale, q̇ in ±dq_scale,
  // the third vector in ±third_scale.
  double q_scale = 3.0, dq_scale = 2.0, third_scale = 5.0;
  Third third = Third::Acceleration;
};

struct RandomCase {
  RefRobot robot;
  // q has configurationSize(robot) entries, the others velocitySize(robot); ddq or tau is
  // left empty, as CaseOptions::third says.
  Eigen::VectorXd q, dq, ddq, tau;
};

// How many random models a test draws where it would draw `full`: all of them, unless the
// environment variable GEARDYN_RANDOM_MODELS_DIVISOR = d > 1 asks for about full / d (an even
// number, at least 2, so that the tests that alternate two kinds by index keep both).
// ./run sanitize sets d = 4: the sanitizers look for memory errors and undefined behaviour,
// which the first models' code paths show as well as all of them, at a fraction of the time
// under instrumentation. ./run test draws every model. A test's expectations on what its
// models exercise (e.g. "more than half are coupled") are stated relative to its count.
inline int randomModels(int full) {
  static const int divisor = [] {
    const char* value = std::getenv("GEARDYN_RANDOM_MODELS_DIVISOR");
    return value ? std::max(1, std::atoi(value)) : 1;
  }();
  return divisor == 1 ? full : std::max(2, full / divisor / 2 * 2);
}

inline RandomCase randomCase(const CaseOptions& options) {
  std::mt19937 rng(options.seed);
  RandomRobotOptions robot_options = options.robot;
  if (robot_options.dof == 0) robot_options.dof = 1 + static_cast<int>(rng() % 12);
  RandomCase c;
  c.robot = randomRobot(rng, robot_options);
  const int nv = velocitySize(c.robot);
  c.q = randomConfiguration(rng, c.robot, options.q_scale);
  c.dq = randomVector(rng, nv, options.dq_scale);
  (options.third == Third::Acceleration ? c.ddq : c.tau) = randomVector(rng, nv, options.third_scale);
  return c;
}

}  // namespace geardyn_test

// The one random test case of the unit tests: a robot in the oracle's description
// (reference/random_robot.hpp) and a state for it, drawn from one seed in a fixed order
// (the robot, q, q̇, then q̈ or τ), so that each test keeps its models seed for seed.
#pragma once

#include "reference/random_robot.hpp"
#include "reference/robot_description.hpp"

#include <Eigen/Core>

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

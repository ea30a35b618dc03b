// Random, physically valid, well-conditioned gear-driven robots for the test oracle.
//
// Magnitudes: frame offsets 0.05..1 m (a few are zero), link masses 0.1..10 kg with
// inertias of bodies a few centimetres to decimetres across, rotor masses 0.1..2 kg,
// rotor inertias 1e-5..1e-3 kg m^2, gear ratios of magnitude 1..200 with either sign.
// The draws use the standard distributions, so a seed reproduces a robot with a given
// standard library, not necessarily across standard libraries.
#pragma once

#include "robot_description.hpp"

#include <Eigen/Dense>

#include <cmath>
#include <cstddef>
#include <random>
#include <stdexcept>
#include <utility>
#include <vector>

namespace geardyn_test {

struct RandomRobotOptions {
  int dof = 6;                           // n, 1..12
  bool tree = false;                     // parent uniform in 0..i-1 instead of i-1
  double prismatic_probability = 0.2;    // per joint
  bool rotors = true;                    // false: no joint has a rotor
  double rotorless_probability = 0.1;    // with rotors on, chance that a joint has none
  double foreign_mount_probability = 0.3;// rotor on a random link 0..n (base, any
                                         // ancestor, the driven link, a descendant,
                                         // another branch) instead of the parent
  bool random_gravity = false;           // |g_0| = 9.81 in a random direction
  // Floating base (robot_description.hpp): joint 1 a free-flyer moving the trunk (link 1,
  // mass 1..20 kg), joints 2..dof a chain or (tree) a tree below it (parent uniform in
  // 1..i-1), revolute or prismatic; rotors on the parent, on the trunk or (foreign) on a
  // random link 0..n (0 the world). Drawn by a separate routine: with floating_base false
  // the robots, seed for seed, are those the generator always drew.
  bool floating_base = false;
  double trunk_mount_probability = 0.3;  // floating: rotor of joint i >= 2 on the trunk
  // The two below are off by default and drawn after everything above, only when positive:
  // with both 0 the robots, seed for seed, are those the generator always drew (and the
  // generator's state after them, for the configurations drawn next).
  //
  // Per joint (2..n for a floating base), the chance of extra rotors (RefRobot::rotors) of
  // one of three kinds, uniformly: a differential, two rotors each coupled to the joint and
  // to a child or a sibling joint; a belt, one rotor on a link two or more levels above the
  // joint, coupled to it and to each joint in between with chance 1/2 (never the
  // free-flyer); or one or two more rotors coupled to the joint alone (also where the drawn
  // kind has no partner joint or no such link). Ratios of magnitude 1..100, either sign;
  // mounts on the joint's parent or, with foreign_mount_probability, on a random link 0..n.
  // Drawn whether `rotors` is on or not.
  double coupled_rotor_probability = 0.0;
  // Per joint after the first independent one (joint 1, or 2 for a floating base), the
  // chance that it mimics an earlier independent joint (uniformly): multiplier of magnitude
  // 0.5..2, either sign, offset in [-1, 1]. Drawn after the coupled rotors, which may
  // therefore name joints that become mimic joints.
  double mimic_probability = 0.0;
};

namespace detail {

inline double uniform(std::mt19937& rng, double low, double high) {
  return std::uniform_real_distribution<double>(low, high)(rng);
}

inline bool chance(std::mt19937& rng, double probability) { return uniform(rng, 0.0, 1.0) < probability; }

inline double logUniform(std::mt19937& rng, double low, double high) {
  return std::exp(uniform(rng, std::log(low), std::log(high)));
}

inline Eigen::Vector3d randomUnitVector(std::mt19937& rng) {
  std::normal_distribution<double> normal;
  Eigen::Vector3d v;
  do {
    v = Eigen::Vector3d(normal(rng), normal(rng), normal(rng));
  } while (v.norm() < 1e-3);
  return v.normalized();
}

// Uniformly distributed rotation from a normalised Gaussian quaternion.
inline Eigen::Matrix3d randomRotation(std::mt19937& rng) {
  std::normal_distribution<double> normal;
  Eigen::Quaterniond quaternion;
  do {
    quaternion = Eigen::Quaterniond(normal(rng), normal(rng), normal(rng), normal(rng));
  } while (quaternion.norm() < 1e-3);
  return quaternion.normalized().toRotationMatrix();
}

// +-e_x, +-e_y or +-e_z.
inline Eigen::Vector3d randomCoordinateAxis(std::mt19937& rng) {
  const int index = std::uniform_int_distribution<int>(0, 2)(rng);
  return (chance(rng, 0.5) ? 1.0 : -1.0) * Eigen::Vector3d::Unit(index);
}

// A unit vector orthogonal to the unit vector `a` (exactly, when a is a coordinate axis).
inline Eigen::Vector3d randomPerpendicular(std::mt19937& rng, const Eigen::Vector3d& a) {
  Eigen::Vector3d v;
  do {
    const Eigen::Vector3d u = randomUnitVector(rng);
    v = u - u.dot(a) * a;
  } while (v.norm() < 1e-3);
  return v.normalized();
}

// Inertia about the centre of mass with principal moments diag(b+c, a+c, a+b) for
// random a, b, c > 0 (so the triangle inequalities hold), in random principal axes.
inline Eigen::Matrix3d randomInertia(std::mt19937& rng, double mass) {
  const double a = mass * uniform(rng, 1e-3, 5e-2);
  const double b = mass * uniform(rng, 1e-3, 5e-2);
  const double c = mass * uniform(rng, 1e-3, 5e-2);
  const Eigen::Matrix3d R = randomRotation(rng);
  return R * Eigen::Vector3d(b + c, a + c, a + b).asDiagonal() * R.transpose();
}

inline Eigen::Vector3d randomOffset(std::mt19937& rng, double min_length, double max_length) {
  return uniform(rng, min_length, max_length) * randomUnitVector(rng);
}

// Uniformly distributed unit quaternion, (x, y, z, w).
inline Eigen::Vector4d randomUnitQuaternion(std::mt19937& rng) {
  std::normal_distribution<double> normal;
  Eigen::Vector4d quaternion;
  do {
    quaternion = Eigen::Vector4d(normal(rng), normal(rng), normal(rng), normal(rng));
  } while (quaternion.norm() < 1e-3);
  return quaternion.normalized();
}

// Link i's geometry and inertia: the same draws, in the same order, as randomRobot's.
inline void randomJointAndLink(std::mt19937& rng, RefJoint& joint) {
  joint.R0 = chance(rng, 0.8) ? randomRotation(rng) : Eigen::Matrix3d::Identity();
  joint.p0 = chance(rng, 0.9) ? randomOffset(rng, 0.05, 1.0) : Eigen::Vector3d::Zero();
  const double axis_kind = uniform(rng, 0.0, 1.0);
  joint.axis = axis_kind < 0.4   ? Eigen::Vector3d::UnitZ()
               : axis_kind < 0.6 ? randomCoordinateAxis(rng)
                                 : randomUnitVector(rng);
  joint.link_mass = uniform(rng, 0.1, 10.0);
  joint.link_com = randomOffset(rng, 0.0, 0.5);
  joint.link_inertia = randomInertia(rng, joint.link_mass);
}

// Rotor of joint i, its mount (-1: the parent) from draw_mount() after its gear ratio,
// mass and inertias; then its centre and axis.
template <class DrawMount>
void randomRotor(std::mt19937& rng, RefJoint& joint, int i, DrawMount draw_mount) {
  joint.has_rotor = true;
  // Log-uniform magnitude: about 30% below 5, about 30% above 40.
  joint.gear_ratio = (chance(rng, 0.3) ? -1.0 : 1.0) * logUniform(rng, 1.0, 200.0);
  joint.rotor_mass = uniform(rng, 0.1, 2.0);
  joint.rotor_transverse = logUniform(rng, 1e-5, 1e-3);
  joint.rotor_axial = joint.rotor_transverse * uniform(rng, 0.2, 2.0);  // I_m <= 2 I_t
  joint.rotor_mount = draw_mount();
  const int mount = rotorMountLink(joint);
  joint.rotor_center = randomOffset(rng, 0.05, 0.5);
  // The joint axis has a fixed direction in the mount only on the parent and on link i.
  const bool axis_fixed_in_mount = mount == joint.parent || mount == i;
  const Eigen::Vector3d joint_axis_in_mount = mount == i ? joint.axis : Eigen::Vector3d(joint.R0 * joint.axis);
  const double rotor_kind = uniform(rng, 0.0, 1.0);
  if (axis_fixed_in_mount && rotor_kind < 1.0 / 3.0) {
    joint.rotor_axis = (chance(rng, 0.5) ? 1.0 : -1.0) * joint_axis_in_mount;
  } else if (axis_fixed_in_mount && rotor_kind < 2.0 / 3.0) {
    joint.rotor_axis = randomPerpendicular(rng, joint_axis_in_mount);
  } else {
    joint.rotor_axis = chance(rng, 0.3) ? randomCoordinateAxis(rng) : randomUnitVector(rng);
  }
}

// A coupling ratio gamma: magnitude log-uniform in 1..100, negative with chance 0.3.
inline double randomCouplingRatio(std::mt19937& rng) {
  return (chance(rng, 0.3) ? -1.0 : 1.0) * logUniform(rng, 1.0, 100.0);
}

// A coupled rotor on `mount` with the row `coupling`: mass and inertias drawn as a joint's own
// rotor's, then its centre and axis.
inline RefRotor randomCoupledRotor(std::mt19937& rng, int mount, std::vector<std::pair<int, double>> coupling) {
  RefRotor rotor;
  rotor.mount = mount;
  rotor.coupling = std::move(coupling);
  rotor.mass = uniform(rng, 0.1, 2.0);
  rotor.transverse = logUniform(rng, 1e-5, 1e-3);
  rotor.axial = rotor.transverse * uniform(rng, 0.2, 2.0);
  rotor.center = randomOffset(rng, 0.05, 0.5);
  rotor.axis = chance(rng, 0.3) ? randomCoordinateAxis(rng) : randomUnitVector(rng);
  return rotor;
}

// The extra rotors of RandomRobotOptions::coupled_rotor_probability for joint i.
inline void randomCoupledRotorsOfJoint(std::mt19937& rng, const RandomRobotOptions& opt, RefRobot& robot, int i) {
  const int n = static_cast<int>(robot.joints.size());
  const int first = robot.floating_base ? 2 : 1;
  const int parent = robot.joints[static_cast<std::size_t>(i - 1)].parent;
  const auto parentOf = [&robot](int link) { return robot.joints[static_cast<std::size_t>(link - 1)].parent; };
  const auto draw_mount = [&] {
    return chance(rng, opt.foreign_mount_probability) ? std::uniform_int_distribution<int>(0, n)(rng) : parent;
  };
  const auto pick = [&rng](const std::vector<int>& candidates) {
    return candidates[static_cast<std::size_t>(
        std::uniform_int_distribution<int>(0, static_cast<int>(candidates.size()) - 1)(rng))];
  };
  const int kind = std::uniform_int_distribution<int>(0, 2)(rng);
  std::vector<int> partners, belt_mounts;
  for (int j = first; j <= n; ++j) {
    if (j != i && (parentOf(j) == i || parentOf(j) == parent)) partners.push_back(j);
  }
  for (int link = parent; link >= 1;) {
    link = parentOf(link);
    belt_mounts.push_back(link);
  }
  if (kind == 0 && !partners.empty()) {
    const int j = pick(partners);
    const int mount = draw_mount();
    for (int r = 0; r < 2; ++r) {
      const double gamma_i = randomCouplingRatio(rng), gamma_j = randomCouplingRatio(rng);
      robot.rotors.push_back(randomCoupledRotor(rng, mount, {{i, gamma_i}, {j, gamma_j}}));
    }
  } else if (kind == 1 && !belt_mounts.empty()) {
    const int mount = pick(belt_mounts);
    std::vector<std::pair<int, double>> coupling = {{i, randomCouplingRatio(rng)}};
    for (int link = parent; link != mount; link = parentOf(link)) {
      if (link >= first && chance(rng, 0.5)) coupling.emplace_back(link, randomCouplingRatio(rng));
    }
    robot.rotors.push_back(randomCoupledRotor(rng, mount, std::move(coupling)));
  } else {
    const int count = std::uniform_int_distribution<int>(1, 2)(rng);
    for (int r = 0; r < count; ++r) {
      const int mount = draw_mount();
      const double gamma = randomCouplingRatio(rng);
      robot.rotors.push_back(randomCoupledRotor(rng, mount, {{i, gamma}}));
    }
  }
}

// RandomRobotOptions::mimic_probability for joints first+1..n.
inline void randomMimicJoints(std::mt19937& rng, const RandomRobotOptions& opt, RefRobot& robot) {
  const int n = static_cast<int>(robot.joints.size());
  const int first = robot.floating_base ? 2 : 1;
  for (int i = first + 1; i <= n; ++i) {
    if (!chance(rng, opt.mimic_probability)) continue;
    std::vector<int> sources;
    for (int j = first; j < i; ++j) {
      if (robot.joints[static_cast<std::size_t>(j - 1)].mimic == 0) sources.push_back(j);
    }
    RefJoint& joint = robot.joints[static_cast<std::size_t>(i - 1)];
    joint.mimic = sources[static_cast<std::size_t>(
        std::uniform_int_distribution<int>(0, static_cast<int>(sources.size()) - 1)(rng))];
    joint.mimic_multiplier = (chance(rng, 0.5) ? -1.0 : 1.0) * uniform(rng, 0.5, 2.0);
    joint.mimic_offset = uniform(rng, -1.0, 1.0);
  }
}

// The draws of the options that are off by default, after all the others; none when off.
inline void randomTransmissionsAndMimics(std::mt19937& rng, const RandomRobotOptions& opt, RefRobot& robot) {
  if (opt.coupled_rotor_probability > 0.0) {
    for (int i = robot.floating_base ? 2 : 1; i <= static_cast<int>(robot.joints.size()); ++i) {
      if (chance(rng, opt.coupled_rotor_probability)) randomCoupledRotorsOfJoint(rng, opt, robot, i);
    }
  }
  if (opt.mimic_probability > 0.0) randomMimicJoints(rng, opt, robot);
}

}  // namespace detail

// Vector of n entries uniform in [-scale, scale].
inline Eigen::VectorXd randomVector(std::mt19937& rng, int n, double scale) {
  Eigen::VectorXd v(n);
  for (int k = 0; k < n; ++k) v(k) = detail::uniform(rng, -scale, scale);
  return v;
}

namespace detail {

// randomRobot with opt.floating_base.
inline RefRobot randomFloatingRobot(std::mt19937& rng, const RandomRobotOptions& opt) {
  const int n = opt.dof;
  RefRobot robot;
  robot.floating_base = true;
  if (opt.random_gravity) robot.gravity = 9.81 * randomUnitVector(rng);
  robot.joints.resize(static_cast<std::size_t>(n));
  RefJoint& trunk = robot.joints[0];  // the free-flyer: only link 1's inertia matters
  trunk.link_mass = uniform(rng, 1.0, 20.0);
  trunk.link_com = randomOffset(rng, 0.0, 0.3);
  trunk.link_inertia = randomInertia(rng, trunk.link_mass);
  for (int i = 2; i <= n; ++i) {
    RefJoint& joint = robot.joints[static_cast<std::size_t>(i - 1)];
    joint.prismatic = chance(rng, opt.prismatic_probability);
    joint.parent = opt.tree ? std::uniform_int_distribution<int>(1, i - 1)(rng) : i - 1;
    randomJointAndLink(rng, joint);
  }
  for (int i = 2; opt.rotors && i <= n; ++i) {
    RefJoint& joint = robot.joints[static_cast<std::size_t>(i - 1)];
    if (chance(rng, opt.rotorless_probability)) continue;
    const double mount_kind = uniform(rng, 0.0, 1.0);
    const int mount = mount_kind < opt.trunk_mount_probability ? 1
                      : mount_kind < opt.trunk_mount_probability + opt.foreign_mount_probability
                          ? std::uniform_int_distribution<int>(0, n)(rng)
                          : -1;
    randomRotor(rng, joint, i, [mount] { return mount; });
  }
  randomTransmissionsAndMimics(rng, opt, robot);
  return robot;
}

}  // namespace detail

// A random configuration: for a fixed base randomVector(rng, nq, scale) (the same draws);
// for a floating one the trunk position uniform in [-scale, scale]^3, a uniformly
// distributed unit quaternion, then the joints uniform in [-scale, scale]. Mimic joints have
// no entry (nq = configurationSize(robot)).
inline Eigen::VectorXd randomConfiguration(std::mt19937& rng, const RefRobot& robot, double scale) {
  const int nq = configurationSize(robot);
  if (!robot.floating_base) return randomVector(rng, nq, scale);
  Eigen::VectorXd q(nq);
  q.head<3>() = randomVector(rng, 3, scale);
  q.segment<4>(3) = detail::randomUnitQuaternion(rng);
  q.tail(nq - 7) = randomVector(rng, nq - 7, scale);
  return q;
}

inline RefRobot randomRobot(std::mt19937& rng, const RandomRobotOptions& opt) {
  using namespace detail;
  if (opt.dof < 1 || opt.dof > 12) throw std::invalid_argument("randomRobot: dof must be in 1..12");
  if (opt.floating_base) return randomFloatingRobot(rng, opt);
  const int n = opt.dof;
  RefRobot robot;
  if (opt.random_gravity) robot.gravity = 9.81 * randomUnitVector(rng);
  robot.joints.resize(static_cast<std::size_t>(n));
  for (int i = 1; i <= n; ++i) {
    RefJoint& joint = robot.joints[static_cast<std::size_t>(i - 1)];
    joint.prismatic = chance(rng, opt.prismatic_probability);
    joint.parent = opt.tree ? std::uniform_int_distribution<int>(0, i - 1)(rng) : i - 1;
    randomJointAndLink(rng, joint);
  }
  for (int i = 1; opt.rotors && i <= n; ++i) {
    RefJoint& joint = robot.joints[static_cast<std::size_t>(i - 1)];
    if (chance(rng, opt.rotorless_probability)) continue;
    randomRotor(rng, joint, i, [&rng, &opt, n] {
      return chance(rng, opt.foreign_mount_probability) ? std::uniform_int_distribution<int>(0, n)(rng) : -1;
    });
  }
  randomTransmissionsAndMimics(rng, opt, robot);
  return robot;
}

}  // namespace geardyn_test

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
  if (!opt.rotors) return robot;
  for (int i = 2; i <= n; ++i) {
    RefJoint& joint = robot.joints[static_cast<std::size_t>(i - 1)];
    if (chance(rng, opt.rotorless_probability)) continue;
    const double mount_kind = uniform(rng, 0.0, 1.0);
    const int mount = mount_kind < opt.trunk_mount_probability ? 1
                      : mount_kind < opt.trunk_mount_probability + opt.foreign_mount_probability
                          ? std::uniform_int_distribution<int>(0, n)(rng)
                          : -1;
    randomRotor(rng, joint, i, [mount] { return mount; });
  }
  return robot;
}

}  // namespace detail

// A random configuration: for a fixed base randomVector(rng, n, scale) (the same draws);
// for a floating one the trunk position uniform in [-scale, scale]^3, a uniformly
// distributed unit quaternion, then the joints uniform in [-scale, scale].
inline Eigen::VectorXd randomConfiguration(std::mt19937& rng, const RefRobot& robot, double scale) {
  const int n = static_cast<int>(robot.joints.size());
  if (!robot.floating_base) return randomVector(rng, n, scale);
  Eigen::VectorXd q(configurationSize(robot));
  q.head<3>() = randomVector(rng, 3, scale);
  q.segment<4>(3) = detail::randomUnitQuaternion(rng);
  q.tail(n - 1) = randomVector(rng, n - 1, scale);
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
  if (!opt.rotors) return robot;
  for (int i = 1; i <= n; ++i) {
    RefJoint& joint = robot.joints[static_cast<std::size_t>(i - 1)];
    if (chance(rng, opt.rotorless_probability)) continue;
    randomRotor(rng, joint, i, [&rng, &opt, n] {
      return chance(rng, opt.foreign_mount_probability) ? std::uniform_int_distribution<int>(0, n)(rng) : -1;
    });
  }
  return robot;
}

}  // namespace geardyn_test

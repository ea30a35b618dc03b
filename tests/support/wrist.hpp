// A two-joint wrist for the coupled-transmission tests: joint 1 ('pitch') about z on the
// base, joint 2 ('roll') about y on link 1, unit links; and a rotor on the base with a
// given coupling row.
#pragma once

#include <geardyn/geardyn.hpp>

#include <utility>
#include <vector>

namespace geardyn_test {

inline geardyn::ModelBuilder<double> wrist() {
  geardyn::ModelBuilder<double> builder;
  geardyn::Inertial<double> link;
  link.mass = 1;
  link.inertia = Eigen::Matrix3d::Identity() * 0.01;
  builder.addJoint(geardyn::JointType::Revolute, 0, {}, Eigen::Vector3d::UnitZ(), link, "pitch");
  builder.addJoint(geardyn::JointType::Revolute, 1, {}, Eigen::Vector3d::UnitY(), link, "roll");
  return builder;
}

/// I_m = I_t = 1e-4 kg m², on the base at (0, 0, −0.1) m, spinning about z.
inline geardyn::Rotor<double> rowRotor(std::vector<geardyn::CouplingTerm<double>> row) {
  geardyn::Rotor<double> rotor;
  rotor.axial_inertia = 1e-4;
  rotor.transverse_inertia = 1e-4;
  rotor.mount = 0;
  rotor.center = Eigen::Vector3d(0, 0, -0.1);
  rotor.axis = Eigen::Vector3d::UnitZ();
  rotor.coupling = std::move(row);
  return rotor;
}

}  // namespace geardyn_test

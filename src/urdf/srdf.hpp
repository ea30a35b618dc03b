// The parts of an SRDF file that the loader reads: <rotor_params>, as Pinocchio's
// srdf::loadRotorParameters reads them, and the <group_state> configurations.
#pragma once

#include "diagnostics.hpp"

#include <string>
#include <vector>

namespace geardyn::urdf::detail {

/// A <rotor_params><joint name mass gear_ratio/>: `mass` is the rotor inertia I_m.
struct SrdfRotor {
  std::string joint;
  double inertia = 0;
  double gear_ratio = 0;
  int line = 0;
};

/// A <joint name value/> of a <group_state>; `value` may hold several numbers.
struct SrdfJointValue {
  std::string joint;
  std::vector<double> values;
  int line = 0;
};

struct SrdfGroupState {
  std::string name, group;
  std::vector<SrdfJointValue> joints;
};

struct Srdf {
  std::vector<SrdfRotor> rotors;
  std::vector<SrdfGroupState> group_states;
};

/// Reads the SRDF document `xml` (named diagnostics.source() in messages). Only the
/// first <rotor_params> is read, as Pinocchio does; a second one is a warning.
Srdf readSrdf(const std::string& xml, Diagnostics& diagnostics);

}  // namespace geardyn::urdf::detail

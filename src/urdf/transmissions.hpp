// The <transmission> elements of a URDF document: which joint each drives, its gear ratio
// and rotor, read as ROS, Drake and geardyn write them (docs/models.md).
#pragma once

#include "document_check.hpp"

#include <map>
#include <optional>
#include <string>

namespace geardyn::urdf::detail {

/// The rotor data of one joint, as written, before the mount link is placed.
struct RotorSpec {
  const tinyxml2::XMLElement* element = nullptr;  ///< where to point messages
  std::string source;                             ///< "transmission 'x'" or "SRDF <rotor_params>", for messages
  std::optional<double> gear_ratio;
  std::optional<double> axial_inertia;
  /// From <geardyn:rotor>: the rotor's own rigid body (both or neither), mount and geometry.
  std::optional<double> mass, transverse_inertia;
  const tinyxml2::XMLElement* rotor_element = nullptr;
  std::string mount_link;                       ///< empty: the joint's parent link
  std::optional<Eigen::Vector3d> center, axis;  ///< in the mount link's URDF frame
};

/// Reads every <transmission>. A transmission that carries no rotor inertia changes no
/// torque, so one that geardyn cannot model (on a fixed joint, over several joints, of a
/// type it does not know, or one Drake skips) is ignored with a warning; with rotor
/// inertia, an unsupported one is an error. Returns the rotor data by joint name.
std::map<std::string, RotorSpec> readTransmissions(const tinyxml2::XMLElement& robot, const DocumentIndex& index,
                                                   Diagnostics& diagnostics);

}  // namespace geardyn::urdf::detail

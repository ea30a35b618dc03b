#include "transmissions.hpp"

#include <algorithm>
#include <cctype>
#include <set>
#include <sstream>
#include <vector>

namespace geardyn::urdf::detail {
namespace {

bool endsWith(std::string text, const std::string& suffix) {
  std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return std::tolower(c); });
  return text.size() >= suffix.size() && text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string number(double value) {
  std::ostringstream text;
  text.precision(17);
  text << value;
  return text.str();
}

/// One <transmission> as written: the joints and actuators it names (ROS writes <joint>
/// and <actuator>; PR2's wrist and gripper <flexJoint>, <rightActuator>, <gap_joint> ...).
class Transmission {
 public:
  Transmission(const tinyxml2::XMLElement& element, Diagnostics& diagnostics)
      : element_(element), diagnostics_(diagnostics), label_("transmission '" + attribute(element, "name") + "'") {
    for (const auto* child = element.FirstChildElement(); child; child = child->NextSiblingElement()) {
      if (endsWith(child->Name(), "joint") && child->Attribute("name")) joints_.push_back(child);
      if (endsWith(child->Name(), "actuator")) actuators_.push_back(child);
    }
    const auto* type = element.FirstChildElement("type");
    type_ = type && type->GetText() ? type->GetText() : attribute(element, "type");
    actuator_ = element.FirstChildElement("actuator");
    rotor_ = actuator_ ? actuator_->FirstChildElement("geardyn:rotor") : nullptr;
    for (const auto* actuator : actuators_) {
      const auto* rotor = actuator->FirstChildElement("geardyn:rotor");
      carries_inertia_ = carries_inertia_ || actuator->FirstChildElement("drake:rotor_inertia") ||
                         (rotor && (rotor->Attribute("axial_inertia") || rotor->Attribute("mass")));
    }
  }

  const std::string& label() const { return label_; }

  /// The one joint it drives, or nothing (with a message) if it is not one geardyn reads.
  std::optional<std::string> drivenJoint(const DocumentIndex& index) const {
    if (joints_.size() != 1 || actuators_.size() > 1) {
      ignore(element_,
             "drives " + std::to_string(joints_.size()) + " joint" + (joints_.size() == 1 ? "" : "s") + " with " +
                 std::to_string(actuators_.size()) + " actuator" + (actuators_.size() == 1 ? "" : "s"),
             "rotors of transmissions over several joints or actuators are not supported yet");
      return std::nullopt;
    }
    const std::string joint = attribute(*joints_.front(), "name");
    const auto entry = index.joints.find(joint);
    if (entry == index.joints.end()) {
      ignore(*joints_.front(), "names joint '" + joint + "', which does not exist", "it would be lost");
      return std::nullopt;
    }
    if (entry->second.type == "fixed") {
      diagnostics_.warning(*joints_.front(), label_ + ": joint '" + joint + "' is fixed, so no motor turns it: ignored");
      return std::nullopt;
    }
    if (!type_.empty() && type_.find("SimpleTransmission") == std::string::npos && !rotor_) {
      ignore(element_,
             "is of type '" + type_ + "', which geardyn does not model (one joint, one actuator, one gear ratio is a "
             "SimpleTransmission)",
             "declare its rotor with <geardyn:rotor> to have it read as a simple transmission");
      return std::nullopt;
    }
    const bool drake_tags = actuator_ && (actuator_->FirstChildElement("drake:gear_ratio") ||
                                          actuator_->FirstChildElement("drake:rotor_inertia"));
    if (drake_tags && !rotor_ && entry->second.effort && *entry->second.effort == 0) {
      diagnostics_.warning(*joints_.front(), label_ + ": joint '" + joint + "' has a zero effort limit, so Drake " +
                                                 "gives it no actuator and skips this transmission: ignored, as Drake does");
      return std::nullopt;
    }
    return joint;
  }

  /// Its gear ratio and rotor, each value checked where it is written.
  RotorSpec rotor(const DocumentIndex& index) const {
    RotorSpec spec;
    spec.element = &element_;
    spec.source = label_;
    readGearRatio(spec);
    if (actuator_) {
      if (const auto* inertia = actuator_->FirstChildElement("drake:rotor_inertia")) {
        spec.axial_inertia = nonNegative(*inertia, "value");
      }
    }
    if (rotor_) readGeardynRotor(*rotor_, index, spec);
    if (spec.gear_ratio && *spec.gear_ratio == 0) {
      diagnostics_.error(element_, label_ + ": the gear ratio is zero: a gear ratio must be non-zero");
    }
    return spec;
  }

 private:
  // Ignored: a warning without rotor inertia (it changes no torque); with it, an error
  // that says `with_inertia`.
  void ignore(const tinyxml2::XMLElement& where, const std::string& why, const std::string& with_inertia) const {
    if (carries_inertia_) {
      diagnostics_.error(where, label_ + " " + why + ", and it carries rotor inertia: " + with_inertia);
    } else {
      diagnostics_.warning(where, label_ + " " + why + ": ignored (without rotor inertia a transmission changes no "
                                                       "torque)");
    }
  }

  // <drake:gear_ratio> wins, as Drake reads it; <mechanicalReduction> otherwise (in the
  // transmission or its actuator, which must then agree).
  void readGearRatio(RotorSpec& spec) const {
    std::optional<double> reduction;
    const tinyxml2::XMLElement* reduction_element = nullptr;
    for (const auto* holder : {&element_, actuator_}) {
      if (!holder) continue;
      for (const auto* child = holder->FirstChildElement("mechanicalReduction"); child;
           child = child->NextSiblingElement("mechanicalReduction")) {
        const auto value = parseNumber(child->GetText());
        if (!value) {
          diagnostics_.error(*child, label_ + ": <mechanicalReduction> '" + std::string(child->GetText() ? child->GetText() : "") +
                                         "' is not a number");
        } else if (reduction && *reduction != *value) {
          diagnostics_.error(*child, label_ + ": <mechanicalReduction> given twice with different values, " +
                                         number(*reduction) + " and " + number(*value));
        } else {
          reduction = value;
          reduction_element = child;
        }
      }
    }
    const auto* drake = actuator_ ? actuator_->FirstChildElement("drake:gear_ratio") : nullptr;
    if (!drake) {
      spec.gear_ratio = reduction;
      return;
    }
    spec.gear_ratio = value(*drake, "value");
    if (spec.gear_ratio && reduction && *reduction != *spec.gear_ratio && *reduction != 1) {
      diagnostics_.warning(*reduction_element, label_ + ": <mechanicalReduction> " + number(*reduction) +
                                                   " differs from <drake:gear_ratio> " + number(*spec.gear_ratio) +
                                                   ": the gear ratio is " + number(*spec.gear_ratio) +
                                                   " (Drake reads <drake:gear_ratio> only)");
    }
  }

  void readGeardynRotor(const tinyxml2::XMLElement& rotor, const DocumentIndex& index, RotorSpec& spec) const {
    static const std::vector<std::string> kAttributes = {"axial_inertia", "transverse_inertia", "mass",
                                                         "link",          "xyz",                "axis"};
    for (const auto* a = rotor.FirstAttribute(); a; a = a->Next()) {
      const std::string name = a->Name();
      if (name == "xmlns" || name.rfind("xmlns:", 0) == 0) continue;
      if (std::find(kAttributes.begin(), kAttributes.end(), name) == kAttributes.end()) {
        diagnostics_.error(rotor, label_ + ": <geardyn:rotor> has an unknown attribute " + name + "='" + a->Value() +
                                      "'" + didYouMean(name, kAttributes));
      }
    }
    spec.rotor_element = &rotor;
    if (rotor.Attribute("axial_inertia")) {
      const auto axial = nonNegative(rotor, "axial_inertia");
      if (axial && spec.axial_inertia && *axial != *spec.axial_inertia) {
        diagnostics_.error(rotor, label_ + ": rotor inertia given twice with different values: <drake:rotor_inertia> " +
                                      number(*spec.axial_inertia) + " and <geardyn:rotor axial_inertia> " +
                                      number(*axial));
      }
      if (axial) spec.axial_inertia = axial;
    }
    const bool has_mass = rotor.Attribute("mass"), has_transverse = rotor.Attribute("transverse_inertia");
    if (has_mass != has_transverse) {
      diagnostics_.error(rotor, label_ + (has_mass ? ": <geardyn:rotor> has a mass but no transverse_inertia"
                                                   : ": <geardyn:rotor> has a transverse_inertia but no mass (without "
                                                     "mass, the mount link's inertial is taken to contain the rotor)"));
    } else if (has_mass) {
      spec.mass = nonNegative(rotor, "mass");
      spec.transverse_inertia = nonNegative(rotor, "transverse_inertia");
    }
    if (const char* link = rotor.Attribute("link")) {
      if (!index.links.count(link)) {
        diagnostics_.error(rotor, label_ + ": <geardyn:rotor> attribute link='" + link + "' names a link that does not exist");
      }
      spec.mount_link = link;
    }
    spec.center = vector(rotor, "xyz");
    spec.axis = vector(rotor, "axis");
    if (spec.axis && spec.axis->norm() < 1e-12) {
      diagnostics_.error(rotor, label_ + ": <geardyn:rotor> attribute axis='" + attribute(rotor, "axis") + "' is zero");
      spec.axis.reset();
    }
  }

  std::string describe(const tinyxml2::XMLElement& element, const char* name) const {
    return label_ + ": " + tag(element) + " attribute " + name + "='" + attribute(element, name) + "'";
  }
  std::optional<double> value(const tinyxml2::XMLElement& element, const char* name) const {
    if (!element.Attribute(name)) {
      diagnostics_.error(element, label_ + ": " + tag(element) + " has no " + name + " attribute");
      return std::nullopt;
    }
    return attributeNumber(element, name, label_, diagnostics_);
  }
  std::optional<double> nonNegative(const tinyxml2::XMLElement& element, const char* name) const {
    const auto parsed = value(element, name);
    if (parsed && *parsed < 0) {
      diagnostics_.error(element, describe(element, name) + " is negative");
      return std::nullopt;
    }
    return parsed;
  }
  std::optional<Eigen::Vector3d> vector(const tinyxml2::XMLElement& element, const char* name) const {
    const auto parsed = attributeNumbers(element, name, 3, label_, diagnostics_);
    return parsed ? std::optional<Eigen::Vector3d>(Eigen::Vector3d(*parsed)) : std::nullopt;
  }

  const tinyxml2::XMLElement& element_;
  Diagnostics& diagnostics_;
  std::string label_;
  std::string type_;
  std::vector<const tinyxml2::XMLElement*> joints_, actuators_;
  const tinyxml2::XMLElement* actuator_ = nullptr;
  const tinyxml2::XMLElement* rotor_ = nullptr;
  bool carries_inertia_ = false;
};

}  // namespace

std::map<std::string, RotorSpec> readTransmissions(const tinyxml2::XMLElement& robot, const DocumentIndex& index,
                                                   Diagnostics& diagnostics) {
  std::map<std::string, RotorSpec> rotors;
  for (const auto* element = robot.FirstChildElement("transmission"); element;
       element = element->NextSiblingElement("transmission")) {
    const Transmission transmission(*element, diagnostics);
    const std::optional<std::string> joint = transmission.drivenJoint(index);
    if (!joint) continue;
    const auto previous = rotors.find(*joint);
    if (previous != rotors.end()) {
      diagnostics.error(*element, transmission.label() + ": joint '" + *joint + "' already has " + previous->second.source);
      continue;
    }
    rotors.emplace(*joint, transmission.rotor(index));
  }
  return rotors;
}

}  // namespace geardyn::urdf::detail

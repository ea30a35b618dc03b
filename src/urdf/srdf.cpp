#include "srdf.hpp"

#include <algorithm>
#include <sstream>

namespace geardyn::urdf::detail {
namespace {

std::optional<double> requiredNumber(const tinyxml2::XMLElement& element, const char* name, const std::string& owner,
                                     Diagnostics& diagnostics) {
  const char* text = element.Attribute(name);
  if (!text) {
    diagnostics.error(element, owner + " has no " + name + " attribute");
    return std::nullopt;
  }
  const auto value = parseNumber(text);
  if (!value) diagnostics.error(element, owner + ": " + name + "='" + text + "' is not a number");
  return value;
}

void readRotorParams(const tinyxml2::XMLElement& params, Srdf& srdf, Diagnostics& diagnostics) {
  for (const auto* joint = params.FirstChildElement("joint"); joint; joint = joint->NextSiblingElement("joint")) {
    if (!joint->Attribute("name")) {
      diagnostics.error(*joint, "a <rotor_params> <joint> has no name attribute");
      continue;
    }
    const std::string owner = "<rotor_params> joint '" + attribute(*joint, "name") + "'";
    const auto inertia = requiredNumber(*joint, "mass", owner, diagnostics);
    const auto gear_ratio = requiredNumber(*joint, "gear_ratio", owner, diagnostics);
    if (inertia && *inertia < 0) {
      diagnostics.error(*joint, owner + ": the rotor inertia mass='" + attribute(*joint, "mass") + "' is negative");
    }
    if (inertia && gear_ratio) srdf.rotors.push_back({attribute(*joint, "name"), *inertia, *gear_ratio, joint->GetLineNum()});
  }
}

void readGroupState(const tinyxml2::XMLElement& state, Srdf& srdf, Diagnostics& diagnostics) {
  SrdfGroupState out{attribute(state, "name"), attribute(state, "group"), {}};
  if (out.name.empty()) diagnostics.error(state, "a <group_state> has no name attribute");
  for (const auto* joint = state.FirstChildElement("joint"); joint; joint = joint->NextSiblingElement("joint")) {
    const std::string owner = "<group_state name='" + out.name + "'> joint '" + attribute(*joint, "name") + "'";
    SrdfJointValue value{attribute(*joint, "name"), {}, joint->GetLineNum()};
    std::istringstream words(attribute(*joint, "value"));
    std::string word;
    while (words >> word) {
      const auto number = parseNumber(word.c_str());
      if (!number) {
        diagnostics.error(*joint, owner + ": value='" + attribute(*joint, "value") + "' is not a list of numbers");
        break;
      }
      value.values.push_back(*number);
    }
    if (value.values.empty()) diagnostics.error(*joint, owner + " has no value");
    const bool again = std::any_of(out.joints.begin(), out.joints.end(),
                                   [&](const SrdfJointValue& earlier) { return earlier.joint == value.joint; });
    if (again) diagnostics.warning(*joint, owner + " is set twice: the last value is used");
    out.joints.push_back(value);
  }
  const bool again = std::any_of(srdf.group_states.begin(), srdf.group_states.end(),
                                 [&](const SrdfGroupState& earlier) { return earlier.name == out.name; });
  if (again) {
    diagnostics.warning(state, "<group_state name='" + out.name + "'> is defined twice: the last one is used, as in "
                               "Pinocchio");
    srdf.group_states.erase(std::remove_if(srdf.group_states.begin(), srdf.group_states.end(),
                                           [&](const SrdfGroupState& earlier) { return earlier.name == out.name; }),
                            srdf.group_states.end());
  }
  srdf.group_states.push_back(out);
}

}  // namespace

Srdf readSrdf(const std::string& xml, Diagnostics& diagnostics) {
  tinyxml2::XMLDocument document;
  if (document.Parse(xml.c_str(), xml.size()) != tinyxml2::XML_SUCCESS) {
    diagnostics.error(document.ErrorLineNum(), std::string("XML error ") + document.ErrorName());
    return {};
  }
  const tinyxml2::XMLElement* robot = document.RootElement();
  if (!robot || std::string(robot->Name()) != "robot") {
    diagnostics.error(robot ? robot->GetLineNum() : 0, "the root element is not <robot>: not an SRDF document");
    return {};
  }
  Srdf srdf;
  if (const auto* params = robot->FirstChildElement("rotor_params")) {
    readRotorParams(*params, srdf, diagnostics);
    if (const auto* second = params->NextSiblingElement("rotor_params")) {
      diagnostics.warning(*second, "a second <rotor_params> is not read (only the first is, as Pinocchio does)");
    }
  }
  for (const auto* state = robot->FirstChildElement("group_state"); state;
       state = state->NextSiblingElement("group_state")) {
    readGroupState(*state, srdf, diagnostics);
  }
  return srdf;
}

}  // namespace geardyn::urdf::detail

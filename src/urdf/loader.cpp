// The URDF loader: urdfdom for the kinematic tree, one TinyXML2 pass over the same
// document for line numbers, unsupported joints and the <transmission> elements.
#include "geardyn/urdf.hpp"

#include "geardyn/builder.hpp"

#include <console_bridge/console.h>
#include <tinyxml2.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace geardyn::urdf {
namespace {

using Vector3 = Eigen::Vector3d;
using Matrix3 = Eigen::Matrix3d;

// Where a message comes from: the document's name and, if known, an XML line.
std::string at(const std::string& source, int line = 0) {
  return line > 0 ? source + ":" + std::to_string(line) + ": " : source + ": ";
}

// A number written in an attribute or element text, parsed strictly: the whole text is one
// finite decimal number.
std::optional<double> parseNumber(const std::string& text) {
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(begin, &end);
  if (end == begin || errno == ERANGE || !std::isfinite(value)) return std::nullopt;
  while (*end == ' ' || *end == '\t' || *end == '\n' || *end == '\r') ++end;
  if (*end != '\0') return std::nullopt;
  return value;
}

// Three numbers separated by white space ("x y z").
std::optional<Vector3> parseVector(const std::string& text) {
  std::istringstream stream(text);
  std::string word;
  std::vector<double> values;
  while (stream >> word) {
    const auto value = parseNumber(word);
    if (!value) return std::nullopt;
    values.push_back(*value);
  }
  if (values.size() != 3) return std::nullopt;
  return Vector3(values[0], values[1], values[2]);
}

Placement<double> toPlacement(const ::urdf::Pose& pose) {
  Placement<double> placement;
  placement.rotation = Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
                           .normalized()
                           .toRotationMatrix();
  placement.translation = Vector3(pose.position.x, pose.position.y, pose.position.z);
  return placement;
}

// Mass, first moment and inertia about the origin of a link frame: what fixed joints
// lump together (Huygens–Steiner).
struct MassAccumulator {
  double mass = 0;
  Vector3 first_moment = Vector3::Zero();
  Matrix3 inertia_origin = Matrix3::Zero();

  static Matrix3 steiner(const Vector3& r) { return r.squaredNorm() * Matrix3::Identity() - r * r.transpose(); }

  // A body whose centre-of-mass frame is `com_frame` in this link's frame.
  void add(double body_mass, const Placement<double>& com_frame, const Matrix3& inertia_com) {
    mass += body_mass;
    first_moment += body_mass * com_frame.translation;
    inertia_origin += com_frame.rotation * inertia_com * com_frame.rotation.transpose() +
                      body_mass * steiner(com_frame.translation);
  }

  Inertial<double> inertial() const {
    Inertial<double> out;
    out.mass = mass;
    out.com = mass > 0 ? Vector3(first_moment / mass) : Vector3::Zero();
    out.inertia = inertia_origin - mass * steiner(out.com);
    return out;
  }
};

// Collects urdfdom's messages (it reports errors through console_bridge and returns
// null), so that they can go into the exception. console_bridge's handler is global:
// one load at a time holds it.
class CapturedMessages : public console_bridge::OutputHandler {
 public:
  CapturedMessages() : lock_(mutex()) { console_bridge::useOutputHandler(this); }
  ~CapturedMessages() override { console_bridge::restorePreviousOutputHandler(); }
  CapturedMessages(const CapturedMessages&) = delete;
  CapturedMessages& operator=(const CapturedMessages&) = delete;

  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) errors_.push_back(text);
  }
  std::string errors() const {
    std::string joined;
    for (const std::string& error : errors_) joined += (joined.empty() ? "" : "; ") + error;
    return joined.empty() ? "urdfdom could not parse the document" : joined;
  }

 private:
  static std::mutex& mutex() {
    static std::mutex instance;
    return instance;
  }
  std::lock_guard<std::mutex> lock_;
  std::vector<std::string> errors_;
};

// Where each URDF link ended up in the geardyn model.
struct LinkPlace {
  int link = 0;                   // geardyn link index (0 = base)
  Placement<double> placement;    // the URDF link's frame in that geardyn link's frame
};

// A moving URDF joint, in the order it becomes geardyn joint 1..n.
struct MovingJoint {
  std::shared_ptr<const ::urdf::Joint> joint;
  int parent = 0;
  Placement<double> placement;
};

// The document, the urdfdom model built from it, and where everything went.
class Loader {
 public:
  Loader(const std::string& xml, std::string source) : source_(std::move(source)) {
    parseXml(xml);
    rejectUnsupportedJoints();
    {
      CapturedMessages messages;
      model_ = ::urdf::parseURDF(asTinyXml2ReadIt());
      if (!model_) throw Error(at(source_) + messages.errors());
    }
    placeLinks();
  }

  Model<double> build() {
    try {
      return buildChecked();
    } catch (const std::invalid_argument& error) {
      throw Error(at(source_) + error.what());
    }
  }

 private:
  Model<double> buildChecked() const {
    ModelBuilder<double> builder(model_->getRoot()->name);
    for (int i = 1; i <= static_cast<int>(moving_.size()); ++i) {
      const MovingJoint& moving = moving_[i - 1];
      const ::urdf::Joint& joint = *moving.joint;
      const JointType type = joint.type == ::urdf::Joint::PRISMATIC ? JointType::Prismatic : JointType::Revolute;
      builder.addJoint(type, moving.parent, moving.placement, Vector3(joint.axis.x, joint.axis.y, joint.axis.z),
                       masses_[i].inertial(), joint.name, joint.child_link_name);
      if (joint.limits) {
        JointLimits<double> limits;
        if (joint.type != ::urdf::Joint::CONTINUOUS) {
          limits.lower = joint.limits->lower;
          limits.upper = joint.limits->upper;
        }
        limits.velocity = joint.limits->velocity;
        limits.effort = joint.limits->effort;
        builder.setLimits(i, limits);
      }
    }
    for (const auto& [name, place] : merged_links_) builder.addFrame(name, place.link, place.placement);
    readTransmissions(builder);
    return builder.build();
  }

  void parseXml(const std::string& xml) {
    if (document_.Parse(xml.c_str(), xml.size()) != tinyxml2::XML_SUCCESS) {
      // ErrorStr() reads "Error=NAME ErrorID=.. (..) Line number=N: detail"; keep the detail.
      const std::string text = document_.ErrorStr();
      const auto detail = text.find(": ", text.find("Line number="));
      throw Error(at(source_, document_.ErrorLineNum()) + "XML error " + document_.ErrorName() +
                  (detail == std::string::npos ? "" : text.substr(detail)));
    }
    robot_ = document_.RootElement();
    if (!robot_ || std::string(robot_->Name()) != "robot") {
      throw Error(at(source_, robot_ ? robot_->GetLineNum() : 0) + "the root element is not <robot>");
    }
    int order = 0;
    for (const auto* joint = robot_->FirstChildElement("joint"); joint; joint = joint->NextSiblingElement("joint")) {
      if (const char* name = joint->Attribute("name")) document_order_.emplace(name, order++);
    }
  }

  // The document as TinyXML2 read it, printed back as well-formed XML, for urdfdom. urdfdom
  // parses with TinyXML (1), which reads malformed XML differently: it drops a lone '&'
  // (name="sl&ide" is joint 'slide' to it, 'sl&ide' to TinyXML2, and the two halves of the
  // loader then disagree on the names), or an invalid character reference. Printed back,
  // '&' is "&amp;" and both read the same names and numbers.
  std::string asTinyXml2ReadIt() const {
    tinyxml2::XMLPrinter printer(nullptr, /*compact=*/true);
    document_.Print(&printer);
    return printer.CStr();
  }

  // Joints and structures geardyn cannot model are refused by name and line, before
  // urdfdom (which accepts a link with two parents and then loops).
  void rejectUnsupportedJoints() const {
    std::map<std::string, std::string> parent_joint_of;  // child link -> joint
    std::map<std::string, const tinyxml2::XMLElement*> joint_of;  // child link -> its <joint>
    for (const auto* joint = robot_->FirstChildElement("joint"); joint; joint = joint->NextSiblingElement("joint")) {
      const std::string name = joint->Attribute("name") ? joint->Attribute("name") : "";
      const auto* child = joint->FirstChildElement("child");
      if (child && child->Attribute("link")) {
        const auto [previous, inserted] = parent_joint_of.emplace(child->Attribute("link"), name);
        if (!inserted) {
          throw Error(at(source_, joint->GetLineNum()) + "link '" + previous->first + "' is the child of joints '" +
                      previous->second + "' and '" + name + "': closed loops are not supported");
        }
        joint_of.emplace(child->Attribute("link"), joint);
      }
      const std::string type = joint->Attribute("type") ? joint->Attribute("type") : "";
      const std::string where = at(source_, joint->GetLineNum()) + "joint '" + name + "'";
      if (type == "floating" || type == "planar") {
        throw Error(where + " is " + type + ": only revolute, continuous, prismatic and fixed joints are supported");
      }
      if (joint->FirstChildElement("mimic")) {
        throw Error(where + " mimics another joint: mimic joints are not supported");
      }
    }
    rejectLoopsOfLinks(joint_of);
  }

  // Links that lead back to themselves through their parent joints (p the parent of r and
  // r of p, or a joint whose parent is its child) are refused before urdfdom: urdfdom
  // links own their children, so such a loop is never freed (a leak), and with no or two
  // root links parseURDF fails and leaks it itself.
  void rejectLoopsOfLinks(const std::map<std::string, const tinyxml2::XMLElement*>& joint_of) const {
    auto parentOf = [&](const std::string& link) -> const char* {
      const auto joint = joint_of.find(link);
      if (joint == joint_of.end()) return nullptr;
      const auto* parent = joint->second->FirstChildElement("parent");
      return parent ? parent->Attribute("link") : nullptr;
    };
    std::set<std::string> reach_a_root;
    for (const auto& start : joint_of) {
      std::vector<std::string> path;  // from start towards the root
      std::set<std::string> on_path;
      const char* link = start.first.c_str();
      while (link && !reach_a_root.count(link) && on_path.insert(link).second) {
        path.emplace_back(link);
        link = parentOf(link);
      }
      if (link && on_path.count(link)) {
        // The loop is the part of the path from `link` on, each link the child of the next.
        const auto first = std::find(path.begin(), path.end(), std::string(link));
        std::string joints, links;
        for (auto it = first; it != path.end(); ++it) {
          const char* joint = joint_of.at(*it)->Attribute("name");
          joints += (it == first ? "'" : ", '") + std::string(joint ? joint : "") + "'";
          links += (it == first ? "link '" + *it + "' is the child of '" : ", '" + *it + "' of '") +
                   (it + 1 == path.end() ? *first : *(it + 1)) + "'";
        }
        std::vector<std::string> roots;  // links that are no joint's child
        for (const auto* element = robot_->FirstChildElement("link"); element;
             element = element->NextSiblingElement("link")) {
          const char* name = element->Attribute("name");
          if (name && !joint_of.count(name)) roots.emplace_back(name);
        }
        const std::string loop = (first + 1 == path.end() ? "joint " : "joints ") + joints +
                                 (first + 1 == path.end() ? " makes" : " make") + " a closed loop (" + links +
                                 "): closed loops are not supported";
        throw Error(at(source_, joint_of.at(*first)->GetLineNum()) +
                    (roots.size() == 1 ? "link '" + *first + "' is not connected to the root link '" + roots.front() +
                                             "' (a closed loop?): " + loop
                                       : loop));
      }
      reach_a_root.insert(path.begin(), path.end());
    }
  }

  // Depth first from the root, the children of a link in document order: each moving
  // joint becomes the next geardyn joint, each fixed joint merges its child into the
  // geardyn link of its parent.
  void placeLinks() {
    const auto root = model_->getRoot();
    places_[root->name] = LinkPlace();
    masses_.assign(1, MassAccumulator());
    visit(*root);
    std::vector<::urdf::LinkSharedPtr> links;
    model_->getLinks(links);
    for (const auto& link : links) {
      if (!places_.count(link->name)) {
        throw Error(at(source_) + "link '" + link->name + "' is not connected to the root link '" + root->name +
                    "' (a closed loop?)");
      }
    }
  }

  void visit(const ::urdf::Link& link) {
    const LinkPlace parent_place = places_.at(link.name);
    std::vector<std::shared_ptr<::urdf::Joint>> children = link.child_joints;
    std::sort(children.begin(), children.end(), [&](const auto& a, const auto& b) {
      return document_order_.at(a->name) < document_order_.at(b->name);
    });
    for (const auto& joint : children) {
      const Placement<double> placement = parent_place.placement * toPlacement(joint->parent_to_joint_origin_transform);
      LinkPlace child_place;
      if (joint->type == ::urdf::Joint::FIXED) {
        child_place.link = parent_place.link;
        child_place.placement = placement;
        merged_links_.emplace_back(joint->child_link_name, child_place);
      } else {
        MovingJoint moving;
        moving.joint = joint;
        moving.parent = parent_place.link;
        moving.placement = placement;
        moving_index_[joint->name] = static_cast<int>(moving_.size());
        moving_.push_back(moving);
        masses_.emplace_back();
        child_place.link = static_cast<int>(moving_.size());
      }
      places_[joint->child_link_name] = child_place;
      const auto child = model_->getLink(joint->child_link_name);
      if (child->inertial && child_place.link != 0) {
        const ::urdf::Inertial& in = *child->inertial;
        Inertial<double> body;
        body.mass = in.mass;
        body.inertia << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
        try {
          ModelBuilder<double>::checkInertial(body, "link '" + child->name + "': <inertial>");
        } catch (const std::invalid_argument& error) {
          throw Error(at(source_) + error.what());
        }
        masses_[child_place.link].add(in.mass, child_place.placement * toPlacement(in.origin), body.inertia);
      }
      visit(*child);
    }
  }

  void readTransmissions(ModelBuilder<double>& builder) const;

  std::string source_;
  tinyxml2::XMLDocument document_;
  const tinyxml2::XMLElement* robot_ = nullptr;
  std::map<std::string, int> document_order_;
  ::urdf::ModelInterfaceSharedPtr model_;
  std::map<std::string, LinkPlace> places_;
  std::vector<std::pair<std::string, LinkPlace>> merged_links_;  // in depth-first order
  std::vector<MovingJoint> moving_;
  std::map<std::string, int> moving_index_;
  std::vector<MassAccumulator> masses_;  // per geardyn link 0..n
};

// One <transmission>: its gear ratio and rotor, each value checked where it is written,
// so that errors name the transmission, the element or attribute and the value.
class TransmissionReader {
 public:
  TransmissionReader(const std::string& source, const tinyxml2::XMLElement& element)
      : source_(source), element_(element), name_(element.Attribute("name") ? element.Attribute("name") : "") {}

  std::string error(const tinyxml2::XMLElement& where, const std::string& what) const {
    return at(source_, where.GetLineNum()) + "transmission '" + name_ + "': " + what;
  }

  // The one driven joint's name.
  std::string jointName() const {
    std::vector<const tinyxml2::XMLElement*> joints;
    for (const auto* joint = element_.FirstChildElement("joint"); joint; joint = joint->NextSiblingElement("joint")) {
      joints.push_back(joint);
    }
    if (joints.size() != 1) {
      throw Error(error(element_, "drives " + std::to_string(joints.size()) +
                                      " joints: only simple transmissions (one joint, one actuator) are supported"));
    }
    const char* name = joints.front()->Attribute("name");
    if (!name) throw Error(error(*joints.front(), "<joint> has no name attribute"));
    return name;
  }

  const tinyxml2::XMLElement* actuator() const {
    const auto* actuator = element_.FirstChildElement("actuator");
    if (actuator && actuator->NextSiblingElement("actuator")) {
      throw Error(error(*actuator->NextSiblingElement("actuator"),
                        "has several actuators: only simple transmissions (one joint, one actuator) are supported"));
    }
    return actuator;
  }

  // A number in an element's text (<mechanicalReduction>) or in an attribute.
  double text(const tinyxml2::XMLElement& element) const {
    const std::string value = element.GetText() ? element.GetText() : "";
    const auto number = parseNumber(value);
    if (!number) throw Error(error(element, "<" + std::string(element.Name()) + "> '" + value + "' is not a number"));
    return *number;
  }
  double attribute(const tinyxml2::XMLElement& element, const char* attribute) const {
    const char* value = element.Attribute(attribute);
    if (!value) throw Error(error(element, "<" + std::string(element.Name()) + "> has no " + attribute + " attribute"));
    const auto number = parseNumber(value);
    if (!number) throw Error(error(element, describe(element, attribute, value) + " is not a number"));
    return *number;
  }
  double nonNegativeAttribute(const tinyxml2::XMLElement& element, const char* attribute) const {
    const double value = this->attribute(element, attribute);
    if (value < 0) throw Error(error(element, describe(element, attribute, element.Attribute(attribute)) + " is negative"));
    return value;
  }
  Vector3 vectorAttribute(const tinyxml2::XMLElement& element, const char* attribute) const {
    const char* value = element.Attribute(attribute);
    const auto vector = parseVector(value);
    if (!vector) throw Error(error(element, describe(element, attribute, value) + " is not three numbers"));
    return *vector;
  }

  static std::string describe(const tinyxml2::XMLElement& element, const char* attribute, const char* value) {
    return "<" + std::string(element.Name()) + "> attribute " + attribute + "='" + value + "'";
  }

 private:
  const std::string& source_;
  const tinyxml2::XMLElement& element_;
  std::string name_;
};

// A value that may be written in several places, which must then agree.
struct Agreed {
  std::optional<double> value;
  std::string where;

  void set(double candidate, const std::string& written, const TransmissionReader& reader,
           const tinyxml2::XMLElement& element, const char* what) {
    if (value && *value != candidate) {
      std::ostringstream message;
      message.precision(17);
      message << what << " given twice with different values: " << where << " " << *value << " and " << written
              << " " << candidate;
      throw Error(reader.error(element, message.str()));
    }
    value = candidate;
    where = written;
  }
};

void Loader::readTransmissions(ModelBuilder<double>& builder) const {
  static const std::set<std::string> rotor_attributes = {"axial_inertia", "transverse_inertia", "mass",
                                                         "link", "xyz", "axis"};
  std::map<std::string, std::string> transmission_of;  // joint name -> transmission name
  for (const auto* element = robot_->FirstChildElement("transmission"); element;
       element = element->NextSiblingElement("transmission")) {
    const TransmissionReader reader(source_, *element);
    const std::string joint_name = reader.jointName();
    const auto moving = moving_index_.find(joint_name);
    if (moving == moving_index_.end()) {
      throw Error(reader.error(*element, model_->getJoint(joint_name)
                                             ? "joint '" + joint_name + "' is fixed: it has no motor"
                                             : "names joint '" + joint_name + "', which does not exist"));
    }
    const std::string name = element->Attribute("name") ? element->Attribute("name") : "";
    if (const auto [previous, inserted] = transmission_of.emplace(joint_name, name); !inserted) {
      throw Error(reader.error(*element, "joint '" + joint_name + "' already has transmission '" + previous->second + "'"));
    }
    const int joint = moving->second + 1;
    const ::urdf::Joint& urdf_joint = *moving_[moving->second].joint;

    Agreed gear_ratio, axial_inertia;
    const tinyxml2::XMLElement* rotor_element = nullptr;
    std::vector<const tinyxml2::XMLElement*> holders = {element};
    if (const auto* actuator = reader.actuator()) holders.push_back(actuator);
    for (const auto* holder : holders) {
      const bool in_actuator = holder != element;
      for (const auto* child = holder->FirstChildElement(); child; child = child->NextSiblingElement()) {
        const std::string tag = child->Name();
        if (tag == "mechanicalReduction") {
          gear_ratio.set(reader.text(*child), "<mechanicalReduction>", reader, *child, "gear ratio");
          continue;
        }
        if (tag != "drake:gear_ratio" && tag != "drake:rotor_inertia" && tag != "geardyn:rotor") continue;
        if (!in_actuator) throw Error(reader.error(*child, "<" + tag + "> belongs inside <actuator>"));
        if (tag == "drake:gear_ratio") {
          gear_ratio.set(reader.attribute(*child, "value"), "<drake:gear_ratio>", reader, *child, "gear ratio");
        } else if (tag == "drake:rotor_inertia") {
          axial_inertia.set(reader.nonNegativeAttribute(*child, "value"), "<drake:rotor_inertia>", reader, *child,
                            "rotor inertia");
        } else {
          if (rotor_element) throw Error(reader.error(*child, "has two <geardyn:rotor> elements"));
          rotor_element = child;
        }
      }
    }

    Rotor<double> rotor;
    rotor.rigid_body_in_mount_inertial = true;
    std::string mount_link = urdf_joint.parent_link_name;
    if (rotor_element) {
      for (const auto* attribute = rotor_element->FirstAttribute(); attribute; attribute = attribute->Next()) {
        if (!rotor_attributes.count(attribute->Name())) {
          throw Error(reader.error(*rotor_element, "<geardyn:rotor> has an unknown attribute " +
                                                       std::string(attribute->Name()) + "='" + attribute->Value() + "'"));
        }
      }
      if (rotor_element->Attribute("axial_inertia")) {
        axial_inertia.set(reader.nonNegativeAttribute(*rotor_element, "axial_inertia"), "<geardyn:rotor axial_inertia>",
                          reader, *rotor_element, "rotor inertia");
      }
      const bool has_mass = rotor_element->Attribute("mass") != nullptr;
      const bool has_transverse = rotor_element->Attribute("transverse_inertia") != nullptr;
      if (has_mass != has_transverse) {
        throw Error(reader.error(*rotor_element, has_mass ? "<geardyn:rotor> has a mass but no transverse_inertia"
                                                          : "<geardyn:rotor> has a transverse_inertia but no mass (without "
                                                            "mass, the mount link's inertial is taken to contain the rotor)"));
      }
      if (has_mass) {
        rotor.mass = reader.nonNegativeAttribute(*rotor_element, "mass");
        rotor.transverse_inertia = reader.nonNegativeAttribute(*rotor_element, "transverse_inertia");
        rotor.rigid_body_in_mount_inertial = false;
      }
      if (const char* link = rotor_element->Attribute("link")) {
        if (!places_.count(link)) {
          throw Error(reader.error(*rotor_element, TransmissionReader::describe(*rotor_element, "link", link) +
                                                       " names a link that does not exist"));
        }
        mount_link = link;
      }
      const LinkPlace& mount = places_.at(mount_link);
      rotor.mount = mount.link;
      if (rotor_element->Attribute("xyz")) {
        rotor.center = Vector3(mount.placement.rotation * reader.vectorAttribute(*rotor_element, "xyz") +
                               mount.placement.translation);
      }
      if (rotor_element->Attribute("axis")) {
        const Vector3 axis = reader.vectorAttribute(*rotor_element, "axis");
        if (axis.norm() < 1e-12) {
          throw Error(reader.error(*rotor_element,
                                   TransmissionReader::describe(*rotor_element, "axis", rotor_element->Attribute("axis")) +
                                       " is zero"));
        }
        rotor.axis = Vector3(mount.placement.rotation * axis);
      }
      if (mount.link != moving_[moving->second].parent && (!rotor.center || !rotor.axis)) {
        throw Error(reader.error(*rotor_element, "<geardyn:rotor> is mounted on link '" + mount_link +
                                                     "', not on the joint's parent link, so it needs xyz and axis"));
      }
    }
    if (gear_ratio.value) {
      if (*gear_ratio.value == 0) throw Error(reader.error(*element, gear_ratio.where + " is zero: a gear ratio must be non-zero"));
      rotor.gear_ratio = *gear_ratio.value;
    }
    rotor.axial_inertia = axial_inertia.value.value_or(0.0);
    builder.setRotor(joint, rotor);
  }
}

}  // namespace

Model<double> loadString(const std::string& xml, const std::string& source) { return Loader(xml, source).build(); }

Model<double> loadFile(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw Error(path + ": cannot open the file");
  std::ostringstream contents;
  contents << file.rdbuf();
  if (file.bad()) throw Error(path + ": cannot read the file");
  return loadString(contents.str(), path);
}

}  // namespace geardyn::urdf

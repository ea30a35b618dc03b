// The Pinocchio side of the cross-check: loads a URDF with pinocchio::urdf::buildModel
// (with --floating-base: buildModel(path, JointModelFreeFlyer(), model), whose free-flyer is
// `root_joint`), runs the geardyn side (geardyn-pinocchio-dump, a separate process: it links
// geardyn::urdf with Debian's urdfdom, while the pin wheel brings urdfdom 6, TinyXML2 11
// and console_bridge of its own, which cannot share one process) on the same file, maps
// joints by name and compares sample by sample:
//
//   geardyn, rotors removed         vs  Pinocchio, the URDF as parsed, armature 0
//   geardyn RotorModel::Rigid       vs  Pinocchio with each rotor's rigid body added to its
//                                       mount link's inertia, armature 0
//   geardyn RotorModel::Approximate vs  the same with armature = the diagonal of Γᵀ diag(I_m) Γ
//                                       (k_r² I_m for one gear on a joint), from the rotors
//                                       geardyn read, and the rest of Γᵀ diag(I_m) Γ (coupling
//                                       rows of several joints) added to M and to rnea as
//                                       (Γᵀ diag(I_m) Γ)_off q̈, q̈ = M⁻¹ (τ − h) then; with an
//                                       SRDF, the armature pinocchio::srdf::loadRotorParameters
//                                       computes from it (and the two armature vectors must
//                                       agree)
//   geardyn RotorModel::Complete    vs  Pinocchio on the extended tree (extended_tree.hpp:
//                                       every rotor a body on a revolute joint of its own,
//                                       at θ_r = Σ_j γ_rj q_j, its coupling row), reduced by
//                                       P: τ = Pᵀ τ_ext, M = Pᵀ M_ext P, h = Pᵀ h_ext,
//                                       q̈ = M⁻¹ (τ − h)
//   geardyn RotorModel::Complete    vs  geardyn's approximate model (equal to Pinocchio's
//                                       armature model above): must differ with
//                                       --expect-coupling (the rotor checks are not vacuous)
//
// always rnea; with --full also nonlinearEffects (pinocchio::nonLinearEffects), massMatrix
// (pinocchio::crba, its strict lower triangle filled from the upper one, compared whole)
// and aba (pinocchio::aba, with the same random τ). With --frames N, for the first N
// samples, on the model without rotors: every geardyn frame (its links' and those of the
// links merged by fixed joints) against Pinocchio's frame of the same name (a BODY frame
// where there is one), on the same parent joint: framePlacement (data.oMf),
// frameVelocity, frameAcceleration, frameClassicalAcceleration, frameJacobian and
// frameJacobianTimeVariation in each ReferenceFrame (LOCAL, WORLD, LOCAL_WORLD_ALIGNED);
// centerOfMass with its velocity and acceleration, centerOfMassJacobian, centroidalMomentum
// (data.hg) and centroidalMomentumMatrix (data.Ag); and the complete model's centroidal
// momentum, matrix and centre of mass against those of the extended tree without the
// rotors on link 0 (Ag_ext P; geardyn leaves those out of the robot's momentum: they do not
// move with it).
//
// Random states come from geardyn (randomConfiguration, within the joint limits); Pinocchio
// gets the same configuration joint by joint (a free-flyer's seven coordinates as they are,
// a continuous joint's angle as cos, sin). Both load mimic joints as independent joints
// (Pinocchio's default, mimic = false), or with --mimic both follow them (geardyn's
// default; buildModel with mimic = true): q, v are then the independent joints', the mimic
// relations must be the same in both, and what Pinocchio's mimic joints do not support (aba,
// frameJacobianTimeVariation, and the extended tree) is computed on Pinocchio's model of the
// same file with every joint independent (the "tree", mimic = false), reduced by
// P = ∂v_tree/∂v from each JointModelMimic's scaling (common.hpp, TreeMap). With --full also
// gravity (pinocchio::computeGeneralizedGravity) and, on a model with mimic joints, geardyn's
// forwardDynamics; geardyn's aba where it takes the model. Each comparison is the largest
// over samples (and frames) of |Δ|∞ / max(|Pinocchio's|∞, 1).
//
// --coupled-rotors has the geardyn side add coupling rows with ModelBuilder::addRotor (a
// differential, belts, a second rotor on a joint: dump.cpp's coupledRotors), which it
// prints as rotor lines like any other; --expect-transmissions fails a case without two
// rotors of several joints, a belt (a one-entry row mounted two or more levels above its
// joint), one on the base (link 0, or a free-flyer's trunk) and a joint in two rows.
//
// Usage:
//   geardyn-pinocchio-compare --dump <geardyn-pinocchio-dump> --urdf <file> [--srdf <file>]
//       [options] [--expect-coupling] [--expect-armature N] [--expect-warnings N]
//       [--expect-trunk-rotors] [--expect-transmissions]
//     one file, which both must load; exit status 0 when every comparison holds.
//   geardyn-pinocchio-compare --dump <geardyn-pinocchio-dump> --corpus <list> [--root DIR]
//       [--label TEXT] [options]
//     every file of <list> (one a line: the URDF, optionally a tab and an SRDF whose
//     <rotor_params> both load): a file Pinocchio refuses is listed, not compared; every
//     other one geardyn must load and match. Prints one line a file and a summary; exit
//     status 0 when every file that Pinocchio loads passes.
//   options: [--floating-base] [--synthetic-rotors] [--coupled-rotors] [--mimic] [--full]
//       [--frames N] [--samples N] [--seed S] [--tolerance T] [--expect-mimic N] (the number
//       of mimic joints both must have); a corpus with --mimic fails if no file with mimic
//       joints passes.
#include "common.hpp"

#include <pinocchio/algorithm/aba.hpp>
#include <pinocchio/algorithm/crba.hpp>
#include <pinocchio/algorithm/joint-configuration.hpp>
#include <pinocchio/algorithm/rnea.hpp>
#include <pinocchio/multibody/data.hpp>
#include <pinocchio/multibody/model.hpp>
#include <pinocchio/parsers/srdf.hpp>
#include <pinocchio/parsers/urdf.hpp>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using namespace geardyn_pinocchio;

struct Joint {
  std::string name, type;  // type: revolute, prismatic or freeflyer
  int idx_q = 0, nq = 1, idx_v = 0, nv = 1;
  std::string mimic_source;  // a mimic joint's independent source; empty: none
  double multiplier = 1, offset = 0;
};

struct Rotor {
  std::vector<std::pair<int, double>> coupling;  // its row: (geardyn joint index 1..n, gamma)
  double axial_inertia = 0, transverse_inertia = 0, mass = 0;
  std::string mount;  // name of the joint moving the mount link; "-" for link 0
  Eigen::Vector3d center = Eigen::Vector3d::Zero(), axis = Eigen::Vector3d::UnitZ();
  bool in_mount_inertial = false;
};

struct FrameLine {
  std::string name;
  int link = 0;
};

struct Dump {
  std::string error;                 // geardyn's load error; empty: loaded
  std::vector<std::string> warnings;  // LoadReport::warnings
  Eigen::Vector3d gravity = Eigen::Vector3d::Zero();
  int nq = -1, nv = -1;
  std::vector<Joint> joints;  // geardyn joint i at joints[i-1]
  std::vector<Rotor> rotors;
  std::vector<FrameLine> frames;
  std::vector<Sample> samples;
  std::string aba_unsupported;  // why aba refused the model (mimic joints); empty: it did not
  int mimicJoints() const {
    return static_cast<int>(std::count_if(joints.begin(), joints.end(), [](const Joint& j) { return !j.mimic_source.empty(); }));
  }
};

struct Settings {
  std::string dump;
  int samples = 25;
  unsigned seed = 20240601;
  double tolerance = 1e-9;
  bool floating_base = false, synthetic_rotors = false, coupled_rotors = false, full = false;
  bool mimic = false;  // mimic joints followed in both (Pinocchio's buildModel with mimic = true)
  int frame_samples = 0;
  bool expect_coupling = false, expect_trunk_rotors = false, expect_transmissions = false;
  int expect_armature = -1;  // number of joints with k_r² I_m > 0 geardyn must read; -1: any
  int expect_warnings = -1;  // number of geardyn load warnings; -1: any
  int expect_mimic = -1;     // number of mimic joints both must have; -1: any
};

std::string shellQuote(const std::string& word) {
  std::string quoted = "'";
  for (char c : word) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

// The numbers left on a line; "nan" and "inf" too (strtod reads them, operator>> does not).
Eigen::VectorXd readNumbers(std::istringstream& line) {
  std::vector<double> numbers;
  for (std::string word; line >> word;) {
    char* end = nullptr;
    const double x = std::strtod(word.c_str(), &end);
    if (end == word.c_str() || *end != '\0') fail("geardyn-pinocchio-dump: '" + word + "' is no number");
    numbers.push_back(x);
  }
  return Eigen::Map<const Eigen::VectorXd>(numbers.data(), static_cast<Eigen::Index>(numbers.size()));
}

// Runs the geardyn side and parses what it prints (format: see dump.cpp). A load error
// is returned in Dump::error; anything else that goes wrong throws.
Dump runDump(const Settings& settings, const std::string& urdf, const std::string& srdf, int samples) {
  std::string command = shellQuote(settings.dump);
  if (settings.floating_base) command += " --floating-base";
  if (settings.synthetic_rotors) command += " --synthetic-rotors";
  if (settings.coupled_rotors) command += " --coupled-rotors";
  if (settings.mimic) command += " --mimic";
  if (settings.full) command += " --full";
  if (settings.frame_samples > 0) command += " --frames " + std::to_string(settings.frame_samples);
  command += " " + shellQuote(urdf) + " " + std::to_string(samples) + " " + std::to_string(settings.seed) +
             (srdf.empty() ? std::string() : " " + shellQuote(srdf)) + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) fail("cannot run " + command);
  std::string text;
  char buffer[1 << 16];
  for (size_t got; (got = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) text.append(buffer, got);
  const int status = pclose(pipe);

  Dump out;
  int joints = -1;
  std::istringstream lines(text);
  std::string raw;
  bool header = false;
  while (std::getline(lines, raw)) {
    std::istringstream line(raw);
    std::string key;
    line >> key;
    if (key == "geardyn-pinocchio-dump") {
      int version = 0;
      line >> version;
      if (version != 4) fail("geardyn-pinocchio-dump speaks format " + std::to_string(version) + ", not 4");
      header = true;
    } else if (key == "unsupported") {
      std::string what;
      line >> what;
      if (what != "aba") fail("geardyn-pinocchio-dump: bad line '" + raw + "'");
      std::getline(line >> std::ws, out.aba_unsupported);
      if (out.aba_unsupported.empty()) out.aba_unsupported = "(no message)";
    } else if (key == "warning") {
      out.warnings.push_back(raw.size() > 8 ? raw.substr(8) : std::string());
    } else if (key == "error") {
      out.error = raw.size() > 6 ? raw.substr(6) : std::string("(no message)");
      if (status == 0) fail("geardyn-pinocchio-dump printed an error but exited 0:\n" + text);
      return out;
    } else if (key == "gravity") {
      const Eigen::VectorXd g = readNumbers(line);
      if (g.size() != 3) fail("geardyn-pinocchio-dump: bad line '" + raw + "'");
      out.gravity = g;
    } else if (key == "sizes") {
      line >> out.nq >> out.nv >> joints;
    } else if (key == "joint") {
      int i;
      Joint j;
      line >> i >> j.name >> j.type >> j.idx_q >> j.nq >> j.idx_v >> j.nv;
      if (!line) fail("geardyn-pinocchio-dump: bad line '" + raw + "'");
      std::string mimic;
      if (line >> mimic) {
        line >> j.mimic_source >> j.multiplier >> j.offset;
        if (mimic != "mimic" || !line || j.mimic_source.empty()) fail("geardyn-pinocchio-dump: bad line '" + raw + "'");
      }
      out.joints.push_back(j);
    } else if (key == "rotor") {
      Rotor r;
      int index = 0, in_mount = 0;
      std::string entries;
      line >> index >> r.axial_inertia >> r.transverse_inertia >> r.mass >> r.mount >> r.center.x() >> r.center.y() >>
          r.center.z() >> r.axis.x() >> r.axis.y() >> r.axis.z() >> in_mount >> entries;
      if (!line || entries != "entries" || index != static_cast<int>(out.rotors.size()) + 1) {
        fail("geardyn-pinocchio-dump: bad line '" + raw + "'");
      }
      for (std::pair<int, double> term; line >> term.first >> term.second;) r.coupling.push_back(term);
      if (r.coupling.empty() || !line.eof()) fail("geardyn-pinocchio-dump: bad coupling row in '" + raw + "'");
      r.in_mount_inertial = in_mount != 0;
      out.rotors.push_back(r);
    } else if (key == "frame") {
      int k;
      FrameLine f;
      line >> k >> f.name >> f.link;
      if (!line || k != static_cast<int>(out.frames.size())) fail("geardyn-pinocchio-dump: bad line '" + raw + "'");
      out.frames.push_back(f);
    } else if (key == "sample") {
      out.samples.emplace_back();
    } else if (key == "end") {
    } else if (!key.empty()) {
      if (out.samples.empty()) fail("geardyn-pinocchio-dump: unexpected line '" + raw.substr(0, 80) + "'");
      if (key == "fp" || key == "fv" || key == "fa" || key == "fac" || key == "fJ" || key == "fdJ") {
        int k;
        line >> k;
        key += " " + std::to_string(k);
      }
      out.samples.back()[key] = readNumbers(line);
    }
  }
  if (status != 0 || !header) {
    // Its last lines say why (a long dump is cut in the middle).
    const std::string shown = text.size() <= 6000 ? text : text.substr(0, 2000) + "\n[...]\n" + text.substr(text.size() - 4000);
    fail("geardyn-pinocchio-dump failed (status " + std::to_string(status) + "):\n" + shown);
  }
  if (out.nv < 0) fail("geardyn-pinocchio-dump: no sizes");
  if (static_cast<int>(out.joints.size()) != joints) fail("geardyn-pinocchio-dump: joint count mismatch");
  if (static_cast<int>(out.samples.size()) != samples) fail("geardyn-pinocchio-dump: sample count mismatch");
  return out;
}

bool isPrismatic(const std::string& shortname) {
  return shortname.find("Prismatic") != std::string::npos ||
         (shortname.size() == 12 && shortname.rfind("JointModelP", 0) == 0);  // JointModelPX/PY/PZ
}

Mapping mapJoints(const pin::Model& model, const Dump& dump) {
  const int n = static_cast<int>(dump.joints.size());
  if (model.nv != dump.nv || static_cast<int>(model.njoints) - 1 != n) {
    std::ostringstream message;
    message << "pinocchio has nv = " << model.nv << " and " << model.njoints - 1 << " joints, geardyn nv = " << dump.nv
            << " and " << n << " joints; pinocchio joints:";
    for (pin::JointIndex j = 1; j < model.joints.size(); ++j) message << " " << model.names[j];
    fail(message.str());
  }
  Mapping out;
  out.v.assign(static_cast<size_t>(dump.nv), -1);
  for (int i = 1; i <= n; ++i) {
    const Joint& joint = dump.joints[i - 1];
    if (!model.existJointName(joint.name)) fail("pinocchio has no joint named '" + joint.name + "'");
    const pin::JointIndex j = model.getJointId(joint.name);
    // A mimic joint (buildModel with mimic = true) moves as the joint it wraps.
    const auto* mimic = boost::get<pin::JointModelMimic>(&model.joints[j].toVariant());
    const std::string shortname = mimic ? mimic->jmodel().shortname() : model.joints[j].shortname();
    if (static_cast<bool>(mimic) != !joint.mimic_source.empty()) {
      fail("joint '" + joint.name + "' is a mimic joint in " + (mimic ? "pinocchio" : "geardyn") + ", not in " +
           (mimic ? "geardyn" : "pinocchio"));
    }
    if (mimic) {
      const auto at = std::find(model.mimicking_joints.begin(), model.mimicking_joints.end(), j);
      if (at == model.mimicking_joints.end()) fail("joint '" + joint.name + "': not in pinocchio's mimicking_joints");
      const std::string& source = model.names[model.mimicked_joints[static_cast<size_t>(at - model.mimicking_joints.begin())]];
      const auto close = [](double a, double b) { return std::abs(a - b) <= 1e-12 * std::max(1.0, std::abs(b)); };
      if (source != joint.mimic_source || !close(joint.multiplier, mimic->scaling()) || !close(joint.offset, mimic->offset())) {
        std::ostringstream message;
        message << "mimic joint '" << joint.name << "': geardyn q = " << joint.multiplier << " q_" << joint.mimic_source
                << " + " << joint.offset << ", pinocchio q = " << mimic->scaling() << " q_" << source << " + "
                << mimic->offset();
        fail(message.str());
      }
    }
    const bool free = shortname == "JointModelFreeFlyer";
    if (free != (joint.type == "freeflyer") || (!free && isPrismatic(shortname) != (joint.type == "prismatic"))) {
      fail("joint '" + joint.name + "': geardyn " + joint.type + ", pinocchio " + shortname);
    }
    if (model.nvs[j] != joint.nv) fail("joint '" + joint.name + "': nv differs (" + shortname + ")");
    if (static_cast<int>(j) != i || model.idx_vs[j] != joint.idx_v) out.reordered = true;
    out.ids.push_back(j);
    for (int k = 0; k < joint.nv; ++k) out.v[joint.idx_v + k] = model.idx_vs[j] + k;
  }
  return out;
}

// Pinocchio's configuration for geardyn's q: a free-flyer's [x y z qx qy qz qw] and
// revolute and prismatic coordinates as they are; unbounded (continuous) joints have
// nq = 2 in Pinocchio and take (cos q, sin q).
Eigen::VectorXd toPinocchioConfiguration(const pin::Model& model, const Mapping& map, const Dump& dump,
                                         const Eigen::VectorXd& q) {
  Eigen::VectorXd out = pin::neutral(model);
  for (size_t k = 0; k < map.ids.size(); ++k) {
    const pin::JointIndex j = map.ids[k];
    const Joint& joint = dump.joints[k];
    const int iq = model.idx_qs[j];
    if (model.nqs[j] == joint.nq) {
      out.segment(iq, joint.nq) = q.segment(joint.idx_q, joint.nq);
    } else if (model.nqs[j] == 2 && joint.nq == 1) {
      out[iq] = std::cos(q[joint.idx_q]);
      out[iq + 1] = std::sin(q[joint.idx_q]);
    } else {
      fail("joint '" + model.names[j] + "' has nq = " + std::to_string(model.nqs[j]) + " in pinocchio, " +
           std::to_string(joint.nq) + " in geardyn");
    }
  }
  return out;
}

Eigen::VectorXd toPinocchioVelocity(const Mapping& map, const Eigen::VectorXd& v) {
  Eigen::VectorXd out(v.size());
  for (Eigen::Index k = 0; k < v.size(); ++k) out[map.v[k]] = v[k];
  return out;
}

struct Case {
  std::string urdf, srdf;
};

enum class Outcome { Pass, Fail, PinocchioRefuses };

struct Result {
  Outcome outcome = Outcome::Fail;
  bool geardyn_loaded = false;
  std::string message;  // why Pinocchio or geardyn refused, or what failed
  std::string details;  // the comparison table
  std::string summary;  // one line: joints, rotors, worst errors
  int mimic_joints = 0;  // compared as mimic joints (--mimic)
};

// x in the shortest %g form that reads back as x.
std::string number(double x) {
  char text[32];
  for (int digits = 6; digits <= 17; ++digits) {
    std::snprintf(text, sizeof text, "%.*g", digits, x);
    if (std::strtod(text, nullptr) == x) break;
  }
  return text;
}

std::string scientific(double x) {
  std::ostringstream s;
  s << std::scientific << std::setprecision(2) << x;
  return s.str();
}

pin::JointIndex mountJoint(const pin::Model& model, const std::string& mount) {
  if (mount == "-") return 0;
  if (!model.existJointName(mount)) fail("rotor mount '" + mount + "' is no pinocchio joint");
  return model.getJointId(mount);
}

// pinocchio::crba's upper triangle made whole.
Eigen::MatrixXd symmetricCrba(const pin::Model& model, pin::Data& data, const Eigen::VectorXd& q) {
  Eigen::MatrixXd M = pin::crba(model, data, q);
  M.triangularView<Eigen::StrictlyLower>() = M.transpose().triangularView<Eigen::StrictlyLower>();
  return M;
}

// Pinocchio's frame for each geardyn frame, by name (a BODY frame where there is one), on
// the joint that moves the same link.
std::vector<pin::FrameIndex> mapFrames(const pin::Model& model, const Dump& dump) {
  std::vector<pin::FrameIndex> ids;
  for (const FrameLine& f : dump.frames) {
    pin::FrameIndex id;
    if (model.existFrame(f.name, pin::BODY)) id = model.getFrameId(f.name, pin::BODY);
    else if (model.existFrame(f.name)) id = model.getFrameId(f.name);
    else fail("pinocchio has no frame named '" + f.name + "'");
    const std::string joint = f.link == 0 ? "universe" : dump.joints.at(static_cast<size_t>(f.link - 1)).name;
    const std::string pin_joint = model.names[model.frames[id].parentJoint];
    if (pin_joint != joint) {
      fail("frame '" + f.name + "' is on joint '" + joint + "' in geardyn, on '" + pin_joint + "' in pinocchio");
    }
    ids.push_back(id);
  }
  return ids;
}

// What coupling rows the rotors of a model have (docs/transmissions.md), in Pinocchio's tree.
struct Transmissions {
  int differentials = 0;  // rotors whose row has two or more entries
  int belts = 0;          // one-entry rows mounted two or more levels above their joint
  int base_belts = 0;     // those of them on link 0 or on a free-flyer's trunk
  int shared_joints = 0;  // joints in two or more rows
  // Rows that couple joints' accelerations through a rotor's spin (what aba eliminates
  // together, docs/aba.md).
  bool couple() const { return differentials > 0 || shared_joints > 0; }
};

Transmissions countTransmissions(const pin::Model& model, const std::vector<RotorBody>& bodies) {
  Transmissions out;
  std::vector<int> rows(model.joints.size(), 0);
  for (const RotorBody& body : bodies) {
    for (const CouplingEntry& entry : body.coupling) ++rows[entry.joint];
    if (body.coupling.size() > 1) {
      ++out.differentials;
      continue;
    }
    bool above = false;  // the mount is a strict ancestor of the joint's parent
    for (pin::JointIndex a = model.parents[body.coupling.front().joint]; a != 0 && !above;) {
      a = model.parents[a];
      above = a == body.mount;
    }
    if (!above) continue;
    ++out.belts;
    if (body.mount == 0 || model.joints[body.mount].shortname() == "JointModelFreeFlyer") ++out.base_belts;
  }
  for (int count : rows) out.shared_joints += count > 1;
  return out;
}

// Why Pinocchio's buildModel with mimic = true refused a file that geardyn loads with its
// mimic joints (`dump`), where the reason is the order: Pinocchio adds joints depth first, a
// link's children by name, and needs a mimicked joint added before its mimic joint. Empty
// if that is not it.
template <class Build>
std::string mimicOrder(const Case& c, const Build& build, const Dump& dump) {
  pin::Model tree;
  try {
    build(tree, false);
  } catch (const std::exception&) {
    return "";
  }
  std::string out;
  for (const Joint& joint : dump.joints) {
    if (joint.mimic_source.empty() || !tree.existJointName(joint.name) || !tree.existJointName(joint.mimic_source)) continue;
    const pin::JointIndex mimic = tree.getJointId(joint.name), source = tree.getJointId(joint.mimic_source);
    if (mimic < source) {
      out += (out.empty() ? "" : ", ") + joint.name + " (" + std::to_string(mimic) + ") before " + joint.mimic_source +
             " (" + std::to_string(source) + ")";
    }
  }
  if (out.empty()) return "";
  return " (in Pinocchio's depth-first order, a link's children by name, a mimic joint comes before the joint it "
         "mimics: " + out + "; geardyn loads " + c.urdf.substr(c.urdf.find_last_of('/') + 1) + " with " +
         std::to_string(dump.mimicJoints()) + " mimic joints)";
}

// Loads `c` with both libraries and compares; never throws.
Result compareCase(const Case& given, const Settings& settings) {
  // With --synthetic-rotors the SRDF's rotors would be replaced: it is not read.
  const Case c{given.urdf, settings.synthetic_rotors ? std::string() : given.srdf};
  Result result;
  Models m;
  // --mimic: Pinocchio's mimic joints (JointModelMimic), and the same file with every joint
  // independent, the tree.
  const auto build = [&](pin::Model& model, bool mimic) {
    if (settings.floating_base) {
      pin::urdf::buildModel(c.urdf, pin::JointModelFreeFlyer(), model, false, mimic);
    } else {
      pin::urdf::buildModel(c.urdf, model, false, mimic);
    }
  };
  try {
    build(m.plain, settings.mimic);
  } catch (const std::exception& e) {
    result.outcome = Outcome::PinocchioRefuses;
    result.message = e.what();
    // For the record: does geardyn load what Pinocchio refuses?
    try {
      const Dump dump = runDump(settings, c.urdf, c.srdf, 0);
      result.geardyn_loaded = dump.error.empty();
      if (!dump.error.empty()) result.message += " (geardyn: " + dump.error + ")";
      if (settings.mimic && dump.error.empty()) result.message += mimicOrder(c, build, dump);
    } catch (const std::exception&) {
    }
    return result;
  }

  try {
    const auto start = std::chrono::steady_clock::now();
    const Dump dump = runDump(settings, c.urdf, c.srdf, settings.samples);
    const double dump_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!dump.error.empty()) {
      result.message = "geardyn refuses what Pinocchio loads: " + dump.error;
      return result;
    }
    result.geardyn_loaded = true;

    pin::Model& plain = m.plain;
    plain.gravity.linear(dump.gravity);
    plain.armature.setZero();
    const Mapping map = mapJoints(plain, dump);
    const int nq = dump.nq, nv = dump.nv;
    m.mimic = !plain.mimicking_joints.empty();
    if (m.mimic) {
      build(m.tree, false);
      m.tree.gravity.linear(dump.gravity);
      m.tree.armature.setZero();
    } else {
      m.tree = plain;
    }
    m.tree_map = treeMap(plain, m.tree);
    const int mimic_joints = dump.mimicJoints();
    const auto treeJoint = [&](int geardyn_joint) {
      return m.tree.getJointId(dump.joints.at(static_cast<size_t>(geardyn_joint - 1)).name);
    };

    // Each rotor's rigid body on its mount link (unless the URDF's inertial holds it
    // already): mass at its centre, inertia I_t 1 + (I_m − I_t) z zᵀ, in the mount
    // link's frame, which is the frame of the pinocchio joint that moves that link.
    m.rotors = plain;
    bool any_rigid_body = false;
    int trunk_rotors = 0, base_rotors = 0;
    const bool floating = !dump.joints.empty() && dump.joints.front().type == "freeflyer";
    // The bodies' joints and mounts are the tree's (a row's entry on a mimic joint stays on
    // it there, and the tree map takes it to its source).
    for (const Rotor& r : dump.rotors) {
      RotorBody body;
      for (const auto& [joint, ratio] : r.coupling) body.coupling.push_back({treeJoint(joint), ratio});
      body.mount = mountJoint(m.tree, r.mount);
      const pin::JointIndex mount = mountJoint(plain, r.mount);
      body.center = r.center;
      body.axis = r.axis.normalized();
      body.mass = r.mass;
      body.axial_inertia = r.axial_inertia;
      body.transverse_inertia = r.transverse_inertia;
      body.in_mount_inertial = r.in_mount_inertial;
      m.bodies.push_back(body);
      if (floating && r.mount == dump.joints.front().name) ++trunk_rotors;
      if (mount == 0) ++base_rotors;
      if (r.in_mount_inertial || mount == 0) continue;
      const Eigen::Vector3d& z = body.axis;
      const Eigen::Matrix3d inertia = r.transverse_inertia * Eigen::Matrix3d::Identity() +
                                      (r.axial_inertia - r.transverse_inertia) * z * z.transpose();
      m.rotors.inertias[mount] += pin::Inertia(r.mass, r.center, inertia);
      any_rigid_body = true;
    }
    // On the tree, v_ext = P_ext v_tree = P_ext P_tree v.
    m.extended = geardyn_pinocchio::extendTree(m.tree, m.bodies);
    m.extended.P = m.extended.P * m.tree_map.P;
    for (const RotorBody& body : m.bodies) {
      if (body.mount != 0) m.moving_bodies.push_back(body);
    }
    m.moving = geardyn_pinocchio::extendTree(m.tree, m.moving_bodies);
    m.moving.P = m.moving.P * m.tree_map.P;

    const Transmissions transmissions = countTransmissions(m.tree, m.bodies);

    // geardyn's usual model adds Γᵀ diag(I_m) Γ to B (Γ: the rows, rotors × nv; built here
    // on the tree, Γ = Γ_tree P_tree, so that an entry on a mimic joint counts on its
    // source, times its scaling); its diagonal, Σ_r γ_rj² I_m,r (k_r² I_m for one gear on a
    // joint), is Pinocchio's armature, and what is off it (a differential's, or two
    // joints on one rotor's row) is added to the approximate reference by hand.
    Eigen::MatrixXd Gamma_tree = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(dump.rotors.size()), m.tree.nv);
    Eigen::VectorXd rotor_inertias(Gamma_tree.rows());
    for (size_t k = 0; k < dump.rotors.size(); ++k) {
      const Rotor& r = dump.rotors[k];
      rotor_inertias[static_cast<Eigen::Index>(k)] = r.axial_inertia;
      for (const auto& [joint, ratio] : r.coupling) {
        Gamma_tree(static_cast<Eigen::Index>(k), m.tree.idx_vs[treeJoint(joint)]) += ratio;
      }
    }
    const Eigen::MatrixXd Gamma = Gamma_tree * m.tree_map.P;  // in Pinocchio's velocity order
    const Eigen::MatrixXd reflected = Gamma.transpose() * rotor_inertias.asDiagonal() * Gamma;
    const Eigen::VectorXd geardyn_armature = toGeardynVelocity(map, reflected.diagonal());
    Eigen::MatrixXd off_armature = reflected;  // in Pinocchio's velocity order
    off_armature.diagonal().setZero();
    const int armature_count = static_cast<int>((geardyn_armature.array() != 0.0).count());
    const bool armature_is_diagonal = (off_armature.array() == 0.0).all();

    m.armature = m.rotors;
    double armature_error = 0;
    if (c.srdf.empty()) {
      m.armature.armature = toPinocchioVelocity(map, geardyn_armature);
    } else {
      // Pinocchio reads the SRDF itself: armature += k_r² I_m for every <rotor_params>
      // joint of the model.
      pin::srdf::loadRotorParameters(m.armature, c.srdf, false);
      const Eigen::VectorXd pinocchio_armature = toGeardynVelocity(map, m.armature.armature);
      armature_error = maxAbs(geardyn_armature - pinocchio_armature);
      const double scale = maxAbs(pinocchio_armature);
      if (armature_error > settings.tolerance * scale) {
        std::ostringstream message;
        message << "armature differs: max |geardyn k_r^2 I_m - pinocchio armature| = " << armature_error
                << " (pinocchio's up to " << scale << "):";
        for (const Joint& joint : dump.joints) {
          for (int k = joint.idx_v; k < joint.idx_v + joint.nv; ++k) {
            if (geardyn_armature[k] != pinocchio_armature[k]) {
              message << " " << joint.name << " " << geardyn_armature[k] << " vs " << pinocchio_armature[k];
            }
          }
        }
        fail(message.str());
      }
    }

    std::vector<pin::FrameIndex> frame_ids;
    if (settings.frame_samples > 0) {
      frame_ids = mapFrames(plain, dump);
      m.tree_frame_ids = mapFrames(m.tree, dump);
    }

    pin::Data plain_data(plain), rotors_data(m.rotors), armature_data(m.armature), ext_data(m.extended.model);
    // `off_diagonal`: an inertia added to Pinocchio's (its M and rnea's M q̈), the
    // usual model's Γᵀ diag(I_m) Γ off its diagonal.
    const struct {
      const char* key;
      const char* label;
      const pin::Model* model;
      pin::Data* data;
      const Eigen::MatrixXd* off_diagonal;
    } references[] = {{"norotor", "rotors removed vs pinocchio (URDF inertias)", &plain, &plain_data, nullptr},
                      {"rigid", "Rigid vs pinocchio (+ rotor bodies)", &m.rotors, &rotors_data, nullptr},
                      {"approximate",
                       !c.srdf.empty() ? "Approximate vs pinocchio (+ rotor bodies, loadRotorParameters)"
                       : armature_is_diagonal
                           ? "Approximate vs pinocchio (+ rotor bodies, armature k^2 I_m)"
                           : "Approximate vs pinocchio (+ rotor bodies, armature diag, + G^T I G off diag)",
                       &m.armature, &armature_data, armature_is_diagonal ? nullptr : &off_armature}};
    const std::string complete_label = "Complete vs pinocchio extended tree (P^T ext P)";
    Comparisons checks;
    Comparison coupling{"rnea: Complete vs Approximate (expected to differ)"};
    const Eigen::MatrixXd& P = m.extended.P;
    const pin::Model& ext = m.extended.model;
    // aba: geardyn's q̈ against Pinocchio's where M (Pinocchio's, in Pinocchio's order) is
    // well conditioned (cond(M) <= 1e6: round-off alone keeps both within 1e-10 of the
    // exact q̈); on worse conditioned states (icub's nearly massless links) the forward
    // error of any solver grows with cond(M), and the comparison is reported only. Always
    // required: the residual, Pinocchio's rnea at geardyn's q̈ against the τ it was given,
    // relative to max(|τ|∞, |M|∞ |q̈|∞, 1) (the normwise backward error, which
    // conditioning does not amplify). Not compared where M is singular (massless links
    // without armature: q̈ is undefined there).
    Eigen::VectorXd tau_in_current;  // the sample's τ, for compareAba
    double worst_condition = 0;
    int singular_states = 0;
    const auto compareAba = [&](const std::string& label, const Eigen::MatrixXd& M, const Eigen::VectorXd& geardyn_ddq,
                                const Eigen::VectorXd& pinocchio_ddq, const auto& pinocchioRnea) {
      if (M.size() == 0) return;  // no moving joints
      const Eigen::VectorXd eigenvalues = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(M, Eigen::EigenvaluesOnly).eigenvalues();
      const double largest = eigenvalues.size() ? eigenvalues.maxCoeff() : 1.0, smallest = eigenvalues.size() ? eigenvalues.minCoeff() : 1.0;
      if (!(smallest > 1e-13 * largest)) {
        ++singular_states;
        return;
      }
      const double condition = largest / smallest;
      worst_condition = std::max(worst_condition, condition);
      const bool conditioned = condition <= 1e6;
      checks.add(label + (conditioned ? "" : " [cond(M) > 1e6: reported only]"), geardyn_ddq, pinocchio_ddq, conditioned);
      // The normwise backward error |M q̈ + h − τ|∞ / max(|τ|∞, |M|∞ |q̈|∞, 1).
      const Eigen::VectorXd tau_in_geardyn = toGeardynVelocity(map, tau_in_current);
      const double norm_M = M.size() ? M.cwiseAbs().rowwise().sum().maxCoeff() : 0.0;
      checks.add(label + " residual: rnea at geardyn's ddq vs tau", pinocchioRnea(toPinocchioVelocity(map, geardyn_ddq)),
                 tau_in_geardyn, true, std::max(1.0, norm_M * maxAbs(geardyn_ddq)));
    };
    // geardyn's aba, where it takes the model (it may refuse mimic joints, and says so), and
    // its forwardDynamics, where the dump gives it (models with mimic joints).
    const auto compareForward = [&](const Sample& s, const std::string& key, const std::string& label,
                                    const Eigen::MatrixXd& M, const Eigen::VectorXd& pinocchio_ddq,
                                    const auto& pinocchioRnea) {
      if (dump.aba_unsupported.empty() || s.count("aba_" + key)) {
        compareAba("aba: " + label, M, entry(s, "aba_" + key, nv), pinocchio_ddq, pinocchioRnea);
      }
      if (s.count("fd_" + key)) {
        compareAba("forwardDynamics: " + label, M, entry(s, "fd_" + key, nv), pinocchio_ddq, pinocchioRnea);
      }
    };
    for (size_t index = 0; index < dump.samples.size(); ++index) {
      const Sample& s = dump.samples[index];
      const Eigen::VectorXd q = toPinocchioConfiguration(plain, map, dump, entry(s, "q", nq));
      const Eigen::VectorXd v = toPinocchioVelocity(map, entry(s, "dq", nv));
      const Eigen::VectorXd a = toPinocchioVelocity(map, entry(s, "ddq", nv));
      const Eigen::VectorXd tau_in = toPinocchioVelocity(map, entry(s, "tau_in", nv));
      tau_in_current = tau_in;
      for (const auto& ref : references) {
        const std::string key = ref.key;
        const pin::Model& model = *ref.model;
        pin::Data& data = *ref.data;
        const Eigen::MatrixXd* off = ref.off_diagonal;
        const auto rnea = [&](const Eigen::VectorXd& acceleration) {
          Eigen::VectorXd tau = pin::rnea(model, data, q, v, acceleration);
          if (off) tau += *off * acceleration;
          return tau;
        };
        checks.add("rnea: " + std::string(ref.label), entry(s, "tau_" + key, nv), toGeardynVelocity(map, rnea(a)));
        if (!settings.full) continue;
        const Eigen::VectorXd h = pin::nonLinearEffects(model, data, q, v);
        checks.add("nonlinearEffects: " + std::string(ref.label), entry(s, "nle_" + key, nv), toGeardynVelocity(map, h));
        Eigen::MatrixXd M = symmetricCrba(model, data, q);
        if (off) M += *off;
        checks.add("massMatrix: " + std::string(ref.label), matrixEntry(s, "M_" + key, nv, nv),
                   toGeardynColumns(map, M, true));
        // Pinocchio's aba knows its armature's diagonal only, and no mimic joint: M⁻¹ (τ − h)
        // where there is more.
        const bool solve = off || m.mimic;
        const Eigen::VectorXd ddq = solve ? Eigen::VectorXd(M.ldlt().solve(tau_in - h)) : pin::aba(model, data, q, v, tau_in);
        compareForward(s, key, std::string(ref.label) + (solve ? " M^-1 (tau - h)" : ""), M, toGeardynVelocity(map, ddq),
                       [&](const Eigen::VectorXd& ddq_pinocchio) { return toGeardynVelocity(map, rnea(ddq_pinocchio)); });
      }
      if (settings.full) {
        checks.add("gravity: rotors removed vs pinocchio computeGeneralizedGravity", entry(s, "g_norotor", nv),
                   toGeardynVelocity(map, pin::computeGeneralizedGravity(plain, plain_data, q)));
        checks.add("gravity: vs pinocchio computeGeneralizedGravity (+ rotor bodies)", entry(s, "g_rigid", nv),
                   toGeardynVelocity(map, pin::computeGeneralizedGravity(m.rotors, rotors_data, q)));
      }
      // The complete model: the extended tree reduced by P.
      // (Plain vectors, not expressions: Pinocchio's precompiled instances take VectorXd.)
      const Eigen::VectorXd q_ext = m.extended.configuration(m.tree, m.bodies, m.tree_map.configuration(q, m.tree.nq));
      const Eigen::VectorXd v_ext = P * v, a_ext = P * a;
      const Eigen::VectorXd tau_complete = P.transpose() * pin::rnea(ext, ext_data, q_ext, v_ext, a_ext);
      checks.add("rnea: " + complete_label, entry(s, "tau_complete", nv), toGeardynVelocity(map, tau_complete));
      {
        const Eigen::VectorXd& g = entry(s, "tau_complete", nv);
        const Eigen::VectorXd& r = entry(s, "tau_approximate", nv);
        const double d = maxAbs(g - r) / std::max(maxAbs(r), 1.0);
        coupling.max_relative = std::max(coupling.max_relative, d);
        coupling.max_absolute = std::max(coupling.max_absolute, maxAbs(g - r));
      }
      if (settings.full) {
        const Eigen::VectorXd h = P.transpose() * pin::nonLinearEffects(ext, ext_data, q_ext, v_ext);
        const Eigen::MatrixXd M = P.transpose() * symmetricCrba(ext, ext_data, q_ext) * P;
        checks.add("nonlinearEffects: " + complete_label, entry(s, "nle_complete", nv), toGeardynVelocity(map, h));
        checks.add("massMatrix: " + complete_label, matrixEntry(s, "M_complete", nv, nv), toGeardynColumns(map, M, true));
        const Eigen::VectorXd ddq = M.ldlt().solve(tau_in - h);
        compareForward(s, "complete", complete_label + " M^-1 (tau - h)", M, toGeardynVelocity(map, ddq),
                       [&](const Eigen::VectorXd& ddq_pinocchio) {
                         const Eigen::VectorXd a_ddq = P * ddq_pinocchio;
                         return toGeardynVelocity(map, P.transpose() * pin::rnea(ext, ext_data, q_ext, v_ext, a_ddq));
                       });
        checks.add("gravity: vs pinocchio extended tree (P^T g_ext)", entry(s, "g_rigid", nv),
                   toGeardynVelocity(map, P.transpose() * pin::computeGeneralizedGravity(ext, ext_data, q_ext)));
      }
      if (static_cast<int>(index) < settings.frame_samples) {
        compareKinematics(m, map, frame_ids, s, q, v, a, checks);
      }
    }

    std::ostringstream out;
    out << "  " << dump.joints.size() << " joints (nq " << nq << ", nv " << nv << "), " << dump.rotors.size()
        << " rotors (" << armature_count << " with k_r^2 I_m > 0";
    if (floating) out << ", " << trunk_rotors << " on the trunk";
    if (base_rotors) out << ", " << base_rotors << " on link 0";
    out << ")" << (any_rigid_body ? " (rigid bodies added to pinocchio's inertias)" : "") << ", "
        << dump.samples.size() << " samples";
    if (settings.frame_samples > 0) {
      out << " (" << std::min<size_t>(static_cast<size_t>(settings.frame_samples), dump.samples.size())
          << " with the kinematics of " << dump.frames.size() << " frames)";
    }
    out << ", tolerance " << settings.tolerance << " relative to max(|pinocchio's|inf, 1); geardyn's side "
        << std::fixed << std::setprecision(2) << dump_seconds << " s\n";
    out << "  extended tree: " << ext.njoints - 1 << " joints, nv " << ext.nv << "\n";
    if (mimic_joints > 0) {
      out << "  " << mimic_joints << " mimic joints followed in both (pinocchio: buildModel with mimic = true, nv "
          << plain.nv << "; its independent tree nv " << m.tree.nv << " for the extended tree and what its mimic "
          << "joints do not support: aba, frameJacobianTimeVariation):";
      for (const Joint& joint : dump.joints) {
        if (joint.mimic_source.empty()) continue;
        out << " " << joint.name << " = " << number(joint.multiplier) << " " << joint.mimic_source << " + "
            << number(joint.offset) << ";";
      }
      out << "\n";
    }
    if (!dump.aba_unsupported.empty()) {
      out << "  aba not compared: geardyn's aba refuses the model (" << dump.aba_unsupported
          << "); forwardDynamics compared instead\n";
    }
    if (transmissions.couple() || transmissions.belts) {
      out << "  coupling rows: " << transmissions.differentials << " rotors with several joints, " << transmissions.belts
          << " belts (a rotor two or more levels above its joint; " << transmissions.base_belts << " on the "
          << (floating ? "trunk or the world" : "base") << "), " << transmissions.shared_joints
          << " joints with several rotors\n";
    }
    if (!c.srdf.empty()) {
      out << "  rotor parameters from " << c.srdf << ": armature max |geardyn - pinocchio| " << scientific(armature_error)
          << "\n";
    }
    if (settings.full) {
      out << "  mass matrices: cond(M) up to " << scientific(worst_condition);
      if (singular_states) out << "; " << singular_states << " singular (a massless link without armature): aba not compared there";
      out << "\n";
    }
    if (map.reordered) {
      out << "  joint order differs (geardyn index -> pinocchio index):";
      for (size_t k = 0; k < map.ids.size(); ++k) out << " " << dump.joints[k].name << " " << k + 1 << "->" << map.ids[k];
      out << "\n";
    }
    bool ok = true;
    double worst = 0;
    std::string worst_label;
    out << std::scientific << std::setprecision(2);
    for (const Comparison& cmp : checks.list()) {
      const bool pass = cmp.max_relative <= settings.tolerance;
      if (!cmp.required) {
        out << "  info " << std::left << std::setw(92) << cmp.label << std::right << " max rel " << cmp.max_relative
            << "  abs " << cmp.max_absolute << "  (up to " << cmp.max_value << ")\n";
        continue;
      }
      ok = ok && pass;
      if (cmp.max_relative >= worst) {
        worst = cmp.max_relative;
        worst_label = cmp.label;
      }
      out << "  " << (pass ? "ok   " : "FAIL ") << std::left << std::setw(92) << cmp.label << std::right << " max rel "
          << cmp.max_relative << "  abs " << cmp.max_absolute << "  (up to " << cmp.max_value << ")\n";
    }
    const bool coupled = coupling.max_relative > 1e-6;
    out << "  " << (settings.expect_coupling ? (coupled ? "ok   " : "FAIL ") : "info ") << std::left << std::setw(92)
        << coupling.label << std::right << " max rel " << coupling.max_relative << "  abs " << coupling.max_absolute
        << "\n";
    if (settings.expect_coupling && !coupled) {
      out << "  the complete model should differ from the approximate one here (rotor coupling)\n";
      ok = false;
    }
    if (settings.expect_armature >= 0 && armature_count != settings.expect_armature) {
      out << "  FAIL geardyn read " << armature_count << " rotors with k_r^2 I_m > 0, expected "
          << settings.expect_armature << "\n";
      ok = false;
    }
    if (settings.expect_transmissions && (transmissions.differentials < 2 || transmissions.belts == 0 ||
                                          transmissions.base_belts == 0 || transmissions.shared_joints == 0)) {
      out << "  FAIL expected a differential (two rotors with several joints), a belt, a belt on the base and a joint "
             "with several rotors\n";
      ok = false;
    }
    if (settings.expect_trunk_rotors && trunk_rotors == 0) {
      out << "  FAIL no rotor is mounted on the trunk (expected some)\n";
      ok = false;
    }
    if (settings.expect_mimic >= 0 && mimic_joints != settings.expect_mimic) {
      out << "  FAIL " << mimic_joints << " mimic joints, expected " << settings.expect_mimic << "\n";
      ok = false;
    }
    if (settings.expect_warnings >= 0 && static_cast<int>(dump.warnings.size()) != settings.expect_warnings) {
      out << "  FAIL geardyn warned " << dump.warnings.size() << " times, expected " << settings.expect_warnings << "\n";
      ok = false;
    }
    for (const std::string& warning : dump.warnings) out << "  geardyn warning: " << warning << "\n";
    result.details = out.str();

    std::ostringstream line;
    line << dump.joints.size() << " joints, nv " << nv << ", " << armature_count << " rotors, ";
    if (mimic_joints > 0) line << mimic_joints << " mimic joints, ";
    line << dump.warnings.size() << " warnings, " << checks.list().size() << " checks; worst rel " << scientific(worst)
         << " (" << worst_label << ")";
    result.mimic_joints = mimic_joints;
    result.summary = line.str();
    result.outcome = ok ? Outcome::Pass : Outcome::Fail;
    if (!ok) result.message = "geardyn differs from Pinocchio beyond the tolerance";
  } catch (const std::exception& e) {
    result.outcome = Outcome::Fail;
    result.message = e.what();
  }
  return result;
}

std::string relativeTo(const std::string& path, const std::string& root) {
  if (!root.empty() && path.size() > root.size() && path.compare(0, root.size(), root) == 0 &&
      path[root.size()] == '/') {
    return path.substr(root.size() + 1);
  }
  return path;
}

std::vector<Case> readCorpus(const std::string& list) {
  std::ifstream in(list);
  if (!in) fail("cannot read " + list);
  std::vector<Case> cases;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    const size_t tab = line.find('\t');
    cases.push_back(tab == std::string::npos ? Case{line, ""} : Case{line.substr(0, tab), line.substr(tab + 1)});
  }
  return cases;
}

int runCorpus(const std::vector<Case>& cases, const std::string& root, const std::string& label,
              const Settings& settings) {
  const auto start = std::chrono::steady_clock::now();
  int pinocchio_loads = 0, geardyn_loads = 0, passes = 0, with_srdf = 0, geardyn_loads_refused = 0;
  int with_mimic = 0, mimic_joints = 0;
  std::vector<std::string> refused, failed;
  std::cout << std::left;
  for (const Case& c : cases) {
    const std::string name = relativeTo(c.urdf, root);
    const bool with_rotor_parameters = !c.srdf.empty() && !settings.synthetic_rotors;  // see compareCase
    const std::string srdf = with_rotor_parameters ? " + " + relativeTo(c.srdf, root) : "";
    const Result r = compareCase(c, settings);
    switch (r.outcome) {
      case Outcome::PinocchioRefuses:
        refused.push_back(name);
        if (r.geardyn_loaded) ++geardyn_loads_refused;
        std::cout << "  --    " << name << srdf << ": Pinocchio refuses it, not compared: " << r.message << "\n";
        break;
      case Outcome::Pass:
        ++pinocchio_loads;
        ++geardyn_loads;
        ++passes;
        if (with_rotor_parameters) ++with_srdf;
        if (r.mimic_joints > 0) ++with_mimic;
        mimic_joints += r.mimic_joints;
        std::cout << "  ok    " << name << srdf << ": " << r.summary << "\n";
        break;
      case Outcome::Fail:
        ++pinocchio_loads;
        if (r.geardyn_loaded) ++geardyn_loads;
        failed.push_back(name + srdf);
        std::cout << "  FAIL  " << name << srdf << ": " << r.message << "\n" << r.details;
        break;
    }
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "\n" << label << " (" << root << "): " << cases.size() << " URDF files"
            << (settings.floating_base ? ", each with a free-flyer root" : "")
            << (settings.synthetic_rotors ? ", random rotors on every joint" : "")
            << (settings.mimic ? ", mimic joints followed (Pinocchio: buildModel with mimic = true)" : "") << "\n"
            << "  Pinocchio " << PINOCCHIO_VERSION << " loads " << pinocchio_loads << ", refuses " << refused.size();
  for (const std::string& name : refused) std::cout << " " << name;
  std::cout << "\n  geardyn loads " << geardyn_loads << " of the " << pinocchio_loads << " that Pinocchio loads ("
            << geardyn_loads_refused << " of the " << refused.size() << " it refuses)\n"
            << "  " << passes << " of " << pinocchio_loads << " pass (" << with_srdf
            << " of them with the SRDF's rotor parameters";
  if (settings.mimic) std::cout << ", " << with_mimic << " with mimic joints, " << mimic_joints << " in all";
  std::cout << "), tolerance " << settings.tolerance << ", "
            << settings.samples << " random states each, " << std::fixed << std::setprecision(1) << seconds << " s\n";
  if (!failed.empty()) {
    std::cout << "  FAILED:";
    for (const std::string& name : failed) std::cout << " " << name;
    std::cout << "\n";
  }
  if (cases.empty() || pinocchio_loads == 0) {
    std::cout << "  FAIL: no file to compare\n";
    return 1;
  }
  if (settings.mimic && with_mimic == 0) {
    std::cout << "  FAIL: --mimic, but no file with mimic joints passed\n";
    return 1;
  }
  return failed.empty() ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  Settings settings;
  Case single;
  std::string corpus, root, label = "corpus";
  for (int a = 1; a < argc; ++a) {
    const std::string arg = argv[a];
    auto value = [&]() -> std::string {
      if (a + 1 >= argc) {
        std::cerr << arg << " needs a value\n";
        std::exit(2);
      }
      return argv[++a];
    };
    if (arg == "--dump") settings.dump = value();
    else if (arg == "--urdf") single.urdf = value();
    else if (arg == "--srdf") single.srdf = value();
    else if (arg == "--corpus") corpus = value();
    else if (arg == "--root") root = value();
    else if (arg == "--label") label = value();
    else if (arg == "--samples") settings.samples = std::stoi(value());
    else if (arg == "--seed") settings.seed = static_cast<unsigned>(std::stoul(value()));
    else if (arg == "--tolerance") settings.tolerance = std::stod(value());
    else if (arg == "--floating-base") settings.floating_base = true;
    else if (arg == "--synthetic-rotors") settings.synthetic_rotors = true;
    else if (arg == "--coupled-rotors") settings.coupled_rotors = true;
    else if (arg == "--mimic") settings.mimic = true;
    else if (arg == "--expect-mimic") settings.expect_mimic = std::stoi(value());
    else if (arg == "--full") settings.full = true;
    else if (arg == "--frames") settings.frame_samples = std::stoi(value());
    else if (arg == "--expect-coupling") settings.expect_coupling = true;
    else if (arg == "--expect-armature") settings.expect_armature = std::stoi(value());
    else if (arg == "--expect-warnings") settings.expect_warnings = std::stoi(value());
    else if (arg == "--expect-trunk-rotors") settings.expect_trunk_rotors = true;
    else if (arg == "--expect-transmissions") settings.expect_transmissions = true;
    else {
      std::cerr << "unknown argument " << arg << "\n";
      return 2;
    }
  }
  if (settings.dump.empty() || single.urdf.empty() == corpus.empty()) {
    std::cerr << "usage: geardyn-pinocchio-compare --dump <geardyn-pinocchio-dump> (--urdf <file> [--srdf <file>] | "
                 "--corpus <list> [--root DIR] [--label TEXT]) [--floating-base] [--synthetic-rotors] "
                 "[--coupled-rotors] [--mimic] [--full] [--frames N] [--samples N] [--seed S] [--tolerance T] "
                 "[--expect-coupling] [--expect-armature N] [--expect-warnings N] [--expect-trunk-rotors] "
                 "[--expect-transmissions] [--expect-mimic N]\n";
    return 2;
  }

  if (!corpus.empty()) {
    try {
      return runCorpus(readCorpus(corpus), root, label, settings);
    } catch (const std::exception& e) {
      std::cout << "FAIL " << e.what() << "\n";
      return 1;
    }
  }
  const Result r = compareCase(single, settings);
  std::cout << single.urdf << (single.srdf.empty() ? "" : " + " + single.srdf)
            << (settings.floating_base ? " (free-flyer root)" : "")
            << (settings.synthetic_rotors ? " (random rotors on every joint)" : "")
            << (settings.coupled_rotors ? " (coupling rows added)" : "")
            << (settings.mimic ? " (mimic joints followed)" : "") << "\n";
  if (r.outcome == Outcome::PinocchioRefuses) {
    std::cout << "  FAIL Pinocchio refuses it: " << r.message << "\n";
    return 1;
  }
  if (r.outcome == Outcome::Fail) std::cout << "  FAIL " << r.message << "\n";
  std::cout << r.details;
  return r.outcome == Outcome::Pass ? 0 : 1;
}

// The Pinocchio side of the cross-check: loads a URDF with pinocchio::urdf::buildModel,
// runs the geardyn side (geardyn-pinocchio-dump, a separate process: it links
// geardyn::urdf with Debian's urdfdom, while the pin wheel brings urdfdom 6, TinyXML2 11
// and console_bridge of its own, which cannot share one process) on the same file, maps
// joints by name and compares the torques sample by sample:
//
//   geardyn, rotors removed        vs  pinocchio::rnea, the URDF as parsed, armature 0
//   geardyn RotorModel::Rigid      vs  pinocchio::rnea, each rotor's rigid body added to
//                                      its mount link's inertia, armature 0
//   geardyn RotorModel::Approximate vs the same with armature[idx_v] = k_r² I_m, from the
//                                      rotors geardyn read; with an SRDF, the armature
//                                      pinocchio::srdf::loadRotorParameters computes from
//                                      it (and the two armature vectors must agree)
//   geardyn RotorModel::Complete   vs  the approximate one: must differ with
//                                      --expect-coupling (the check is not vacuous)
//
// Both load mimic joints as independent joints (Pinocchio's default, mimic = false).
//
// Usage:
//   geardyn-pinocchio-compare --dump <geardyn-pinocchio-dump> --urdf <file> [--srdf <file>]
//       [--samples N] [--seed S] [--tolerance T] [--expect-coupling] [--expect-armature N]
//     one file, which both must load; exit status 0 when every comparison holds.
//   geardyn-pinocchio-compare --dump <geardyn-pinocchio-dump> --corpus <list> [--root DIR]
//       [--label TEXT] [--samples N] [--seed S] [--tolerance T]
//     every file of <list> (one a line: the URDF, optionally a tab and an SRDF whose
//     <rotor_params> both load): a file Pinocchio refuses is listed, not compared; every
//     other one geardyn must load and match. Prints one line a file and a summary; exit
//     status 0 when every file that Pinocchio loads passes.
#include <pinocchio/algorithm/joint-configuration.hpp>
#include <pinocchio/algorithm/rnea.hpp>
#include <pinocchio/multibody/data.hpp>
#include <pinocchio/multibody/model.hpp>
#include <pinocchio/parsers/srdf.hpp>
#include <pinocchio/parsers/urdf.hpp>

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

struct Rotor {
  int joint = 0;  // geardyn index 1..n
  double gear_ratio = 0, axial_inertia = 0, transverse_inertia = 0, mass = 0;
  std::string mount;  // name of the joint moving the mount link; "-" for the base
  Eigen::Vector3d center = Eigen::Vector3d::Zero(), axis = Eigen::Vector3d::UnitZ();
  bool in_mount_inertial = false;
};

struct Sample {
  Eigen::VectorXd q, dq, ddq;
  std::map<std::string, Eigen::VectorXd> tau;  // by rotor model: norotor, rigid, approximate, complete
};

struct Dump {
  std::string error;                 // geardyn's load error; empty: loaded
  std::vector<std::string> warnings;  // LoadReport::warnings
  Eigen::Vector3d gravity = Eigen::Vector3d::Zero();
  std::vector<std::string> names;  // geardyn joint i at names[i-1]
  std::vector<std::string> types;  // "revolute" or "prismatic"
  std::vector<Rotor> rotors;
  std::vector<Sample> samples;
};

[[noreturn]] void fail(const std::string& message) { throw std::runtime_error(message); }

std::string shellQuote(const std::string& word) {
  std::string quoted = "'";
  for (char c : word) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

Eigen::VectorXd readVector(std::istringstream& line, int size, const std::string& what) {
  Eigen::VectorXd v(size);
  for (int k = 0; k < size; ++k) {
    if (!(line >> v[k])) fail("geardyn-pinocchio-dump: short line '" + what + "'");
  }
  return v;
}

// Runs the geardyn side and parses what it prints (format: see dump.cpp). A load error
// is returned in Dump::error; anything else that goes wrong throws.
Dump runDump(const std::string& dump, const std::string& urdf, const std::string& srdf, int samples, unsigned seed) {
  const std::string command = shellQuote(dump) + " " + shellQuote(urdf) + " " + std::to_string(samples) + " " +
                              std::to_string(seed) + (srdf.empty() ? std::string() : " " + shellQuote(srdf)) + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) fail("cannot run " + command);
  std::string text;
  char buffer[4096];
  for (size_t got; (got = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) text.append(buffer, got);
  const int status = pclose(pipe);

  Dump out;
  int dof = -1;
  std::istringstream lines(text);
  std::string raw;
  bool header = false;
  while (std::getline(lines, raw)) {
    std::istringstream line(raw);
    std::string key;
    line >> key;
    if (key == "geardyn-pinocchio-dump") {
      header = true;
    } else if (key == "warning") {
      out.warnings.push_back(raw.size() > 8 ? raw.substr(8) : std::string());
    } else if (key == "error") {
      out.error = raw.size() > 6 ? raw.substr(6) : std::string("(no message)");
      if (status == 0) fail("geardyn-pinocchio-dump printed an error but exited 0:\n" + text);
      return out;
    } else if (key == "gravity") {
      out.gravity = readVector(line, 3, key);
    } else if (key == "dof") {
      line >> dof;
    } else if (key == "joint") {
      int i;
      std::string name, type;
      line >> i >> name >> type;
      out.names.push_back(name);
      out.types.push_back(type);
    } else if (key == "rotor") {
      Rotor r;
      int in_mount = 0;
      line >> r.joint >> r.gear_ratio >> r.axial_inertia >> r.transverse_inertia >> r.mass >> r.mount;
      r.center = readVector(line, 3, key);
      r.axis = readVector(line, 3, key);
      line >> in_mount;
      if (!line) fail("geardyn-pinocchio-dump: bad line '" + raw + "'");
      r.in_mount_inertial = in_mount != 0;
      out.rotors.push_back(r);
    } else if (key == "sample") {
      out.samples.emplace_back();
    } else if (key == "q" || key == "dq" || key == "ddq" || key.rfind("tau_", 0) == 0) {
      if (out.samples.empty() || dof < 0) fail("geardyn-pinocchio-dump: '" + key + "' outside a sample");
      Sample& s = out.samples.back();
      Eigen::VectorXd v = readVector(line, dof, key);
      if (key == "q") s.q = v;
      else if (key == "dq") s.dq = v;
      else if (key == "ddq") s.ddq = v;
      else s.tau[key.substr(4)] = v;
    } else if (!key.empty() && key != "end") {
      fail("geardyn-pinocchio-dump: unexpected line '" + raw + "'");
    }
  }
  if (status != 0 || !header) fail("geardyn-pinocchio-dump failed (status " + std::to_string(status) + "):\n" + text);
  if (dof < 0 || static_cast<int>(out.names.size()) != dof) fail("geardyn-pinocchio-dump: joint count mismatch");
  if (static_cast<int>(out.samples.size()) != samples) fail("geardyn-pinocchio-dump: sample count mismatch");
  return out;
}

bool isPrismatic(const std::string& shortname) {
  return shortname.find("Prismatic") != std::string::npos ||
         (shortname.size() == 12 && shortname.rfind("JointModelP", 0) == 0);  // JointModelPX/PY/PZ
}

// The pinocchio joint for each geardyn joint, checked: same names, same count, one
// velocity each, same kind. Pinocchio numbers joints depth-first too, but orders a
// link's children by joint name (urdfdom keeps joints in a std::map), geardyn by
// document order: only names are compared, never indices.
std::vector<pinocchio::JointIndex> mapJoints(const pinocchio::Model& model, const Dump& dump, bool& reordered) {
  const int n = static_cast<int>(dump.names.size());
  if (model.nv != n) {
    std::ostringstream message;
    message << "pinocchio has nv = " << model.nv << " velocity coordinates, geardyn " << n << " joints; pinocchio joints:";
    for (pinocchio::JointIndex j = 1; j < model.joints.size(); ++j) message << " " << model.names[j];
    fail(message.str());
  }
  std::vector<pinocchio::JointIndex> ids;
  reordered = false;
  for (int i = 1; i <= n; ++i) {
    const std::string& name = dump.names[i - 1];
    if (!model.existJointName(name)) fail("pinocchio has no joint named '" + name + "'");
    const pinocchio::JointIndex j = model.getJointId(name);
    const std::string shortname = model.joints[j].shortname();
    if (model.nvs[j] != 1) fail("pinocchio joint '" + name + "' (" + shortname + ") has nv != 1");
    if (isPrismatic(shortname) != (dump.types[i - 1] == "prismatic")) {
      fail("joint '" + name + "': geardyn " + dump.types[i - 1] + ", pinocchio " + shortname);
    }
    if (static_cast<int>(j) != i) reordered = true;
    ids.push_back(j);
  }
  return ids;
}

// Pinocchio's configuration for geardyn's q: revolute and prismatic joints take q as is;
// unbounded (continuous) ones have nq = 2 and take (cos q, sin q).
Eigen::VectorXd pinocchioConfiguration(const pinocchio::Model& model, const std::vector<pinocchio::JointIndex>& ids,
                                       const Eigen::VectorXd& q) {
  Eigen::VectorXd out = pinocchio::neutral(model);
  for (size_t k = 0; k < ids.size(); ++k) {
    const pinocchio::JointIndex j = ids[k];
    const int iq = model.idx_qs[j];
    if (model.nqs[j] == 1) {
      out[iq] = q[k];
    } else if (model.nqs[j] == 2) {
      out[iq] = std::cos(q[k]);
      out[iq + 1] = std::sin(q[k]);
    } else {
      fail("joint '" + model.names[j] + "' has nq = " + std::to_string(model.nqs[j]));
    }
  }
  return out;
}

Eigen::VectorXd toPinocchioVelocity(const pinocchio::Model& model, const std::vector<pinocchio::JointIndex>& ids,
                                    const Eigen::VectorXd& v) {
  Eigen::VectorXd out = Eigen::VectorXd::Zero(model.nv);
  for (size_t k = 0; k < ids.size(); ++k) out[model.idx_vs[ids[k]]] = v[k];
  return out;
}

Eigen::VectorXd toGeardynOrder(const pinocchio::Model& model, const std::vector<pinocchio::JointIndex>& ids,
                               const Eigen::VectorXd& tau) {
  Eigen::VectorXd out(ids.size());
  for (size_t k = 0; k < ids.size(); ++k) out[k] = tau[model.idx_vs[ids[k]]];
  return out;
}

// |v|∞, 0 for an empty vector (a model without moving joints).
double maxAbs(const Eigen::VectorXd& v) { return v.size() == 0 ? 0.0 : v.lpNorm<Eigen::Infinity>(); }

struct Comparison {
  std::string label;
  double max_relative = 0;  // max over samples of |Δτ|∞ / max(|τ_pinocchio|∞, 1)
  double max_absolute = 0;
  double max_tau = 0;
};

void accumulate(Comparison& c, const Eigen::VectorXd& geardyn, const Eigen::VectorXd& reference) {
  const double absolute = maxAbs(geardyn - reference);
  const double scale = std::max(maxAbs(reference), 1.0);
  c.max_absolute = std::max(c.max_absolute, absolute);
  c.max_relative = std::max(c.max_relative, absolute / scale);
  c.max_tau = std::max(c.max_tau, maxAbs(reference));
}

struct Settings {
  std::string dump;
  int samples = 25;
  unsigned seed = 20240601;
  double tolerance = 1e-9;
  bool expect_coupling = false;
  int expect_armature = -1;  // number of joints with k_r² I_m > 0 geardyn must read; -1: any
};

struct Case {
  std::string urdf, srdf;
};

enum class Outcome { Pass, Fail, PinocchioRefuses };

struct Result {
  Outcome outcome = Outcome::Fail;
  bool geardyn_loaded = false;
  std::string message;   // why Pinocchio or geardyn refused, or what failed
  std::string details;   // the comparison table
  std::string summary;   // one line: joints, rotors, worst errors
};

std::string scientific(double x) {
  std::ostringstream s;
  s << std::scientific << std::setprecision(2) << x;
  return s.str();
}

// Loads `c` with both libraries and compares; never throws.
Result compareCase(const Case& c, const Settings& settings) {
  Result result;
  pinocchio::Model plain;
  try {
    pinocchio::urdf::buildModel(c.urdf, plain);
  } catch (const std::exception& e) {
    result.outcome = Outcome::PinocchioRefuses;
    result.message = e.what();
    // For the record: does geardyn load what Pinocchio refuses?
    try {
      const Dump dump = runDump(settings.dump, c.urdf, c.srdf, 0, settings.seed);
      result.geardyn_loaded = dump.error.empty();
      if (!dump.error.empty()) result.message += " (geardyn: " + dump.error + ")";
    } catch (const std::exception&) {
    }
    return result;
  }

  try {
    const Dump dump = runDump(settings.dump, c.urdf, c.srdf, settings.samples, settings.seed);
    if (!dump.error.empty()) {
      result.message = "geardyn refuses what Pinocchio loads: " + dump.error;
      return result;
    }
    result.geardyn_loaded = true;

    plain.gravity.linear(dump.gravity);
    plain.armature.setZero();
    bool reordered = false;
    const std::vector<pinocchio::JointIndex> ids = mapJoints(plain, dump, reordered);

    // Each rotor's rigid body on its mount link (unless the URDF's inertial holds it
    // already): mass at its centre, inertia I_t 1 + (I_m − I_t) z zᵀ, in the mount
    // link's frame, which is the frame of the pinocchio joint that moves that link.
    pinocchio::Model rotors = plain;
    bool any_rigid_body = false;
    for (const Rotor& r : dump.rotors) {
      if (r.in_mount_inertial || r.mount == "-") continue;
      if (!rotors.existJointName(r.mount)) fail("rotor mount '" + r.mount + "' is no pinocchio joint");
      const Eigen::Vector3d z = r.axis.normalized();
      const Eigen::Matrix3d inertia = r.transverse_inertia * Eigen::Matrix3d::Identity() +
                                      (r.axial_inertia - r.transverse_inertia) * z * z.transpose();
      rotors.inertias[rotors.getJointId(r.mount)] += pinocchio::Inertia(r.mass, r.center, inertia);
      any_rigid_body = true;
    }
    // geardyn's armature k_r² I_m, joint by joint.
    Eigen::VectorXd geardyn_armature = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(ids.size()));
    for (const Rotor& r : dump.rotors) geardyn_armature[r.joint - 1] = r.gear_ratio * r.gear_ratio * r.axial_inertia;
    const int armature_count = static_cast<int>((geardyn_armature.array() != 0.0).count());

    pinocchio::Model armature = rotors;
    double armature_error = 0;
    if (c.srdf.empty()) {
      for (size_t k = 0; k < ids.size(); ++k) armature.armature[armature.idx_vs[ids[k]]] = geardyn_armature[k];
    } else {
      // Pinocchio reads the SRDF itself: armature += k_r² I_m for every <rotor_params>
      // joint of the model.
      pinocchio::srdf::loadRotorParameters(armature, c.srdf, false);
      const Eigen::VectorXd pinocchio_armature = toGeardynOrder(armature, ids, armature.armature);
      armature_error = maxAbs(geardyn_armature - pinocchio_armature);
      const double scale = maxAbs(pinocchio_armature);
      if (armature_error > settings.tolerance * scale) {
        std::ostringstream message;
        message << "armature differs: max |geardyn k_r^2 I_m - pinocchio armature| = " << armature_error
                << " (pinocchio's up to " << scale << "):";
        for (size_t k = 0; k < ids.size(); ++k) {
          if (geardyn_armature[k] != pinocchio_armature[k]) {
            message << " " << dump.names[k] << " " << geardyn_armature[k] << " vs " << pinocchio_armature[k];
          }
        }
        fail(message.str());
      }
    }

    pinocchio::Data plain_data(plain), rotors_data(rotors), armature_data(armature);
    Comparison norotor{"rotors removed vs pinocchio (URDF inertias)"};
    Comparison rigid{"Rigid vs pinocchio (+ rotor bodies)"};
    Comparison approximate{c.srdf.empty() ? "Approximate vs pinocchio (+ rotor bodies, armature k^2 I_m)"
                                          : "Approximate vs pinocchio (+ rotor bodies, loadRotorParameters)"};
    Comparison complete{"Complete vs pinocchio armature (expected to differ)"};
    for (const Sample& s : dump.samples) {
      for (const char* key : {"norotor", "rigid", "approximate", "complete"}) {
        if (!s.tau.count(key)) fail(std::string("geardyn-pinocchio-dump: sample without tau_") + key);
      }
      const Eigen::VectorXd q = pinocchioConfiguration(plain, ids, s.q);
      const Eigen::VectorXd v = toPinocchioVelocity(plain, ids, s.dq);
      const Eigen::VectorXd a = toPinocchioVelocity(plain, ids, s.ddq);
      const Eigen::VectorXd tau_plain = toGeardynOrder(plain, ids, pinocchio::rnea(plain, plain_data, q, v, a));
      const Eigen::VectorXd tau_rotors = toGeardynOrder(rotors, ids, pinocchio::rnea(rotors, rotors_data, q, v, a));
      const Eigen::VectorXd tau_armature =
          toGeardynOrder(armature, ids, pinocchio::rnea(armature, armature_data, q, v, a));
      accumulate(norotor, s.tau.at("norotor"), tau_plain);
      accumulate(rigid, s.tau.at("rigid"), tau_rotors);
      accumulate(approximate, s.tau.at("approximate"), tau_armature);
      accumulate(complete, s.tau.at("complete"), tau_armature);
    }

    std::ostringstream out;
    out << "  " << dump.names.size() << " joints, " << dump.rotors.size() << " rotors (" << armature_count
        << " with k_r^2 I_m > 0)" << (any_rigid_body ? " (rigid bodies added to pinocchio's inertias)" : "") << ", "
        << dump.samples.size() << " samples, tolerance " << settings.tolerance << " relative to max(|tau|inf, 1)\n";
    if (!c.srdf.empty()) {
      out << "  rotor parameters from " << c.srdf << ": armature max |geardyn - pinocchio| " << scientific(armature_error)
          << "\n";
    }
    if (reordered) {
      out << "  joint order differs (geardyn index -> pinocchio index):";
      for (size_t k = 0; k < ids.size(); ++k) out << " " << dump.names[k] << " " << k + 1 << "->" << ids[k];
      out << "\n";
    }
    bool ok = true;
    out << std::scientific << std::setprecision(2);
    for (const Comparison* cmp : {&norotor, &rigid, &approximate}) {
      const bool pass = cmp->max_relative <= settings.tolerance;
      ok = ok && pass;
      out << "  " << (pass ? "ok   " : "FAIL ") << std::left << std::setw(64) << cmp->label << std::right
          << " max rel " << cmp->max_relative << "  abs " << cmp->max_absolute << "  (|tau| up to " << cmp->max_tau
          << ")\n";
    }
    const bool coupled = complete.max_relative > 1e-6;
    out << "  " << (settings.expect_coupling ? (coupled ? "ok   " : "FAIL ") : "info ") << std::left << std::setw(64)
        << complete.label << std::right << " max rel " << complete.max_relative << "  abs " << complete.max_absolute
        << "\n";
    if (settings.expect_coupling && !coupled) {
      out << "  the complete model should differ from pinocchio's armature model here (rotor coupling)\n";
      ok = false;
    }
    if (settings.expect_armature >= 0 && armature_count != settings.expect_armature) {
      out << "  FAIL geardyn read " << armature_count << " rotors with k_r^2 I_m > 0, expected "
          << settings.expect_armature << "\n";
      ok = false;
    }
    for (const std::string& warning : dump.warnings) out << "  geardyn warning: " << warning << "\n";
    result.details = out.str();

    std::ostringstream line;
    line << dump.names.size() << " joints, " << armature_count << " armature, " << dump.warnings.size()
         << " warnings; max rel " << scientific(norotor.max_relative) << " / " << scientific(rigid.max_relative)
         << " / " << scientific(approximate.max_relative);
    result.summary = line.str();
    result.outcome = ok ? Outcome::Pass : Outcome::Fail;
    if (!ok) result.message = "torques differ from Pinocchio's beyond the tolerance";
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
  std::vector<std::string> refused, failed;
  std::cout << std::left;
  for (const Case& c : cases) {
    const std::string name = relativeTo(c.urdf, root);
    const std::string srdf = c.srdf.empty() ? "" : " + " + relativeTo(c.srdf, root);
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
        if (!c.srdf.empty()) ++with_srdf;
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
  std::cout << "\n" << label << " (" << root << "): " << cases.size() << " URDF files\n"
            << "  Pinocchio " << PINOCCHIO_VERSION << " loads " << pinocchio_loads << ", refuses " << refused.size();
  for (const std::string& name : refused) std::cout << " " << name;
  std::cout << "\n  geardyn loads " << geardyn_loads << " of the " << pinocchio_loads << " that Pinocchio loads ("
            << geardyn_loads_refused << " of the " << refused.size() << " it refuses)\n"
            << "  " << passes << " of " << pinocchio_loads << " pass (" << with_srdf
            << " of them with the SRDF's rotor parameters), tolerance " << settings.tolerance << ", "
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
    else if (arg == "--expect-coupling") settings.expect_coupling = true;
    else if (arg == "--expect-armature") settings.expect_armature = std::stoi(value());
    else {
      std::cerr << "unknown argument " << arg << "\n";
      return 2;
    }
  }
  if (settings.dump.empty() || single.urdf.empty() == corpus.empty()) {
    std::cerr << "usage: geardyn-pinocchio-compare --dump <geardyn-pinocchio-dump> (--urdf <file> [--srdf <file>] | "
                 "--corpus <list> [--root DIR] [--label TEXT]) [--samples N] [--seed S] [--tolerance T] "
                 "[--expect-coupling] [--expect-armature N]\n";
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
  std::cout << single.urdf << (single.srdf.empty() ? "" : " + " + single.srdf) << "\n";
  if (r.outcome == Outcome::PinocchioRefuses) {
    std::cout << "  FAIL Pinocchio refuses it: " << r.message << "\n";
    return 1;
  }
  if (r.outcome == Outcome::Fail) std::cout << "  FAIL " << r.message << "\n";
  std::cout << r.details;
  return r.outcome == Outcome::Pass ? 0 : 1;
}

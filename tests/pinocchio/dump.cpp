// The geardyn side of the Pinocchio cross-check (see compare/compare.cpp): loads a URDF
// with geardyn::urdf::loadFile and prints, in a line format the comparator parses, the
// joints, the rotors and, for random states, the torques of every rotor model.
//
// Usage: geardyn-pinocchio-dump <file.urdf> <samples> <seed> [<file.srdf>]
//   (with an SRDF: loaded with LoadOptions::srdf, its <rotor_params> giving rotors)
//
//   geardyn-pinocchio-dump 1
//   warning <text>                                    (each LoadReport warning, one line)
//   gravity gx gy gz
//   dof n
//   joint i name revolute|prismatic                   (i = 1..n, geardyn's numbering)
//   rotor i k_r I_m I_t m mount cx cy cz zx zy zz in_mount_inertial
//                 (mount: name of the joint moving the mount link, "-" for the base;
//                  centre and axis in the mount link's frame)
//   sample                                            (then, n numbers each:)
//   q ... / dq ... / ddq ...
//   tau_norotor ...      the same model rebuilt without rotors (any mode)
//   tau_rigid ... / tau_approximate ... / tau_complete ...
//   end
//
// On a load error it prints "error <message>" (every problem, on one line) and exits 1.
// The loader writes nothing to stderr (its warnings go to a LoadReport), so compare, which
// reads stdout and stderr together, sees only lines of this format.
#include <geardyn/geardyn.hpp>
#include <geardyn/urdf.hpp>

#include <cstdio>
#include <exception>
#include <iostream>
#include <random>
#include <string>

namespace {

using geardyn::JointType;
using geardyn::Model;
using geardyn::RotorModel;

// One line: newlines of a multi-line message become spaces.
std::string oneLine(std::string text) {
  for (char& c : text) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  return text;
}

// The model with every rotor removed: same joints, placements, axes and link inertials
// (also those that no rigid body has, which the loader loads with a warning).
Model<double> withoutRotors(const Model<double>& model) {
  geardyn::ModelBuilder<double> builder(model.linkName(0));
  builder.acceptUnrealisableInertias();
  for (int i = 1; i <= model.jointCount(); ++i) {
    builder.addJoint(model.jointType(i), model.parent(i), model.placement(i), model.axis(i), model.linkInertial(i),
                     model.jointName(i), model.linkName(i));
  }
  builder.setGravity(model.gravity());
  return builder.build();
}

void print(const char* key, const Eigen::VectorXd& v) {
  std::printf("%s", key);
  for (Eigen::Index k = 0; k < v.size(); ++k) std::printf(" %.17g", v[k]);
  std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4 && argc != 5) {
    std::cerr << "usage: geardyn-pinocchio-dump <file.urdf> <samples> <seed> [<file.srdf>]\n";
    return 2;
  }
  const std::string path = argv[1];
  const int samples = std::stoi(argv[2]);
  std::mt19937 random(static_cast<unsigned>(std::stoul(argv[3])));

  std::printf("geardyn-pinocchio-dump 1\n");
  try {
    geardyn::urdf::LoadOptions options;
    if (argc == 5) options.srdf = argv[4];
    geardyn::urdf::LoadReport report;
    const Model<double> model = geardyn::urdf::loadFile(path, options, &report);
    for (const geardyn::urdf::Diagnostic& warning : report.warnings) {
      std::printf("warning %s\n", oneLine(warning.text()).c_str());
    }
    const Model<double> bare = withoutRotors(model);
    const int n = model.nv();
    const Eigen::Vector3d& g = model.gravity();
    std::printf("gravity %.17g %.17g %.17g\ndof %d\n", g.x(), g.y(), g.z(), n);
    for (int i = 1; i <= n; ++i) {
      std::printf("joint %d %s %s\n", i, model.jointName(i).c_str(),
                  model.jointType(i) == JointType::Revolute ? "revolute" : "prismatic");
    }
    for (int i = 1; i <= n; ++i) {
      const auto& rotor = model.rotor(i);
      if (!rotor) continue;
      const std::string mount = rotor->mount == 0 ? std::string("-") : model.jointName(rotor->mount);
      const Eigen::Vector3d& c = *rotor->center;
      const Eigen::Vector3d& z = *rotor->axis;
      std::printf("rotor %d %.17g %.17g %.17g %.17g %s %.17g %.17g %.17g %.17g %.17g %.17g %d\n", i, rotor->gear_ratio,
                  rotor->axial_inertia, rotor->transverse_inertia, rotor->mass, mount.c_str(), c.x(), c.y(), c.z(),
                  z.x(), z.y(), z.z(), rotor->rigid_body_in_mount_inertial ? 1 : 0);
    }

    geardyn::Data<double> data(model), bare_data(bare);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    for (int s = 0; s < samples; ++s) {
      Eigen::VectorXd q(n), dq(n), ddq(n);
      for (int k = 0; k < n; ++k) {
        const bool revolute = model.jointType(k + 1) == JointType::Revolute;
        q[k] = (revolute ? 3.14159 : 0.5) * unit(random);
        dq[k] = 3.0 * unit(random);
        ddq[k] = 5.0 * unit(random);
      }
      if (s == 0) {  // a static pose: gravity alone
        dq.setZero();
        ddq.setZero();
      }
      std::printf("sample\n");
      print("q", q);
      print("dq", dq);
      print("ddq", ddq);
      print("tau_norotor", geardyn::rnea(bare, bare_data, q, dq, ddq, RotorModel::Rigid));
      print("tau_rigid", geardyn::rnea(model, data, q, dq, ddq, RotorModel::Rigid));
      print("tau_approximate", geardyn::rnea(model, data, q, dq, ddq, RotorModel::Approximate));
      print("tau_complete", geardyn::rnea(model, data, q, dq, ddq, RotorModel::Complete));
    }
    std::printf("end\n");
    return 0;
  } catch (const std::exception& e) {
    std::printf("error %s\n", oneLine(e.what()).c_str());
    return 1;
  }
}

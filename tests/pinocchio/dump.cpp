// The geardyn side of the Pinocchio cross-check (see compare/compare.cpp): loads a URDF
// with geardyn::urdf::loadFile and prints, in a line format the comparator parses, the
// joints, the rotors, the frames and, for random states, what every rotor model computes.
//
// Usage: geardyn-pinocchio-dump [options] <file.urdf> <samples> <seed> [<file.srdf>]
//   (with an SRDF: loaded with LoadOptions::srdf, its <rotor_params> giving rotors)
//   --floating-base      LoadOptions::floating_base: a free-flyer `root_joint` above the root
//   --synthetic-rotors   the file's rotors replaced by random ones, one on every joint but the
//                        free-flyer (drawn from <seed>; see syntheticRotors)
//   --coupled-rotors     coupling rows added with ModelBuilder::addRotor, beside the file's
//                        (or the synthetic) rotors: a differential, belts, a second rotor on
//                        a joint (drawn from <seed>; see coupledRotors)
//   --mimic              LoadOptions::MimicJoints::Follow: <mimic> joints follow their source
//                        (without it they load as independent joints, as Pinocchio's
//                        buildModel without mimic loads them)
//   --full               besides rnea: nonlinearEffects, massMatrix and aba for every rotor
//                        model, and gravity; with mimic joints also forwardDynamics
//   --frames N           for the first N samples, the kinematics of every frame and the centre
//                        of mass and centroidal momentum, of the model without rotors; and the
//                        centroidal momentum of the complete model
//
//   geardyn-pinocchio-dump 4
//   warning <text>                                    (each LoadReport warning, one line)
//   gravity gx gy gz
//   sizes nq nv joints
//   joint i name revolute|prismatic|freeflyer idx_q nq idx_v nv [mimic source multiplier offset]
//                 (i = 1..joints, geardyn's numbering; a mimic joint: nq = nv = 0, its
//                  source's indices, and Model::mimic(i): q_i = multiplier q_source + offset,
//                  source the name of an independent joint)
//   unsupported aba <message>                         (--full, with mimic joints: aba refused
//                                                      them, and no aba_<m> follows)
//   rotor r I_m I_t m mount cx cy cz zx zy zz in_mount_inertial entries j_1 gamma_1 ... j_e gamma_e
//                 (r = 1..: Model::rotors(); mount: name of the joint moving the mount link,
//                  "-" for link 0; centre and axis in the mount link's frame; its coupling
//                  row theta_r = sum gamma_k q_{j_k}, e entries, j_k geardyn joint indices)
//   frame k name link                                 (--frames: model.frames(), k from 0)
//   sample                                            (then, each on one line:)
//   q (nq) / dq (nv) / ddq (nv) / tau_in (nv: the torque aba is given)
//   tau_<m> (nv)          rnea, m = norotor (the model rebuilt without rotors), rigid,
//                         approximate, complete
//   nle_<m> (nv) / M_<m> (nv x nv, row by row) / aba_<m> (nv)           (--full)
//   fd_<m> (nv)           forwardDynamics (--full, a model with mimic joints)
//   g_norotor (nv) / g_rigid (nv)   gravity, of the model without rotors and of the model
//                         (the same in every rotor model: rotors enter it as rigid bodies)
//   com (9: c, dc, ddc) / Jcom (3 x nv) / hg (6) / Ag (6 x nv)          (--frames, no rotors)
//   hg_complete (6) / Ag_complete (6 x nv) / com_complete (3)           (--frames)
//                 (these seven only when links 1..n have mass: geardyn's centre of mass
//                  is undefined otherwise, and centerOfMass throws)
//   fp k (12: R row by row, p)                                          (--frames, each frame:)
//   fv k / fa k / fac k (18: local, world, local-world-aligned)         velocity, acceleration,
//                                                                      classical acceleration
//   fJ k / fdJ k (3 x 6 x nv: local, world, local-world-aligned, each row by row)
//   end
//
// On a load error it prints "error <message>" (every problem, on one line) and exits 1.
// The loader writes nothing to stderr (its warnings go to a LoadReport), so compare, which
// reads stdout and stderr together, sees only lines of this format.
#include <geardyn/geardyn.hpp>
#include <geardyn/urdf.hpp>

#include <cmath>
#include <cstdio>
#include <exception>
#include <iostream>
#include <random>
#include <string>
#include <vector>

namespace {

using geardyn::JointType;
using geardyn::Model;
using geardyn::ReferenceFrame;
using geardyn::RotorModel;

// One line: newlines of a multi-line message become spaces.
std::string oneLine(std::string text) {
  for (char& c : text) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  return text;
}

enum class Rotors { None, Loaded, Synthetic };

// Random rotors on every joint but the free-flyer, from `random`: gear ratio ±[3, 30], I_m
// in [2e-5, 2e-4] kg m²; of every four, on average
//   two on the joint's parent at the joint's origin along its axis (the default centre and
//       axis), with mass in [0.05, 0.5] kg and I_t in [0.6, 1.5] I_m;
//   one on an ancestor link (the parent or any link above it, the trunk included; never
//       link 0 under a floating base), centre in a 0.2 m cube, axis random, with mass;
//   one on the parent, already in its inertial (rigid_body_in_mount_inertial: mass and
//       I_t zero).
void syntheticRotors(const Model<double>& model, geardyn::ModelBuilder<double>& builder, std::mt19937& random) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto uniform = [&](double low, double high) { return low + (high - low) * unit(random); };
  for (int i = 1; i <= model.jointCount(); ++i) {
    if (model.jointType(i) == JointType::FreeFlyer) continue;
    geardyn::Rotor<double> rotor;
    rotor.gear_ratio = (unit(random) < 0.5 ? -1.0 : 1.0) * uniform(3, 30);
    rotor.axial_inertia = uniform(2e-5, 2e-4);
    const double kind = unit(random);
    if (kind < 0.75) {
      rotor.mass = uniform(0.05, 0.5);
      rotor.transverse_inertia = uniform(0.6, 1.5) * rotor.axial_inertia;
    } else {
      rotor.rigid_body_in_mount_inertial = true;
    }
    if (kind >= 0.5 && kind < 0.75) {
      std::vector<int> ancestors;
      const int top = model.hasFloatingBase() ? 1 : 0;
      for (int a = model.parent(i);; a = model.parent(a)) {
        ancestors.push_back(a);
        if (a <= top) break;
      }
      rotor.mount = ancestors[std::uniform_int_distribution<size_t>(0, ancestors.size() - 1)(random)];
      rotor.center = Eigen::Vector3d(uniform(-0.1, 0.1), uniform(-0.1, 0.1), uniform(-0.1, 0.1));
      Eigen::Vector3d axis;
      do {
        axis = Eigen::Vector3d(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
      } while (axis.norm() < 0.1 || axis.norm() > 1);
      rotor.axis = axis.normalized();
    }
    builder.setRotor(i, rotor);
  }
}

// Coupling rows (docs/transmissions.md) added beside the model's rotors, from `random`,
// each where the tree has room for it; ratios of magnitude [3, 30] and either sign, I_m in
// [2e-5, 2e-4] kg m², I_t in [0.6, 1.5] I_m, mass in [0.05, 0.5] kg, centre in a 0.2 m
// cube and a random axis in the mount's frame (but for the second rotor on a joint):
//   a differential: two rotors with rows {i: a, j: b} and {i: c, j: d}, b and d of opposite
//       signs, on the deepest joint j whose parent joint i moves too (a wrist's last two
//       joints), mounted on i's parent; two sibling joints where no joint has a moving
//       parent joint;
//   a belt: a rotor with the row {i: k} on a link two or more levels above the deepest
//       joint i that has one (on a floating base, the trunk or below), any such link;
//   a belt on the base: {i: k} on link 0 (with a floating base on the trunk, link 1, and
//       one more on the world, link 0) for a joint i two or more levels below it;
//   a second rotor on a joint that some row has already: {i: k} on i's parent at the
//       joint's origin along its axis (the defaults), already in the parent's inertial.
void coupledRotors(const Model<double>& model, geardyn::ModelBuilder<double>& builder, std::mt19937& random) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto uniform = [&](double low, double high) { return low + (high - low) * unit(random); };
  const auto ratio = [&] { return (unit(random) < 0.5 ? -1.0 : 1.0) * uniform(3, 30); };
  const auto pick = [&](const std::vector<int>& candidates) {
    return candidates[std::uniform_int_distribution<size_t>(0, candidates.size() - 1)(random)];
  };
  const auto rotor = [&](int mount, std::vector<geardyn::CouplingTerm<double>> row) {
    geardyn::Rotor<double> r;
    r.coupling = std::move(row);
    r.mount = mount;
    r.axial_inertia = uniform(2e-5, 2e-4);
    r.transverse_inertia = uniform(0.6, 1.5) * r.axial_inertia;
    r.mass = uniform(0.05, 0.5);
    r.center = Eigen::Vector3d(uniform(-0.1, 0.1), uniform(-0.1, 0.1), uniform(-0.1, 0.1));
    Eigen::Vector3d axis;
    do {
      axis = Eigen::Vector3d(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
    } while (axis.norm() < 0.1 || axis.norm() > 1);
    r.axis = axis.normalized();
    return r;
  };
  const int n = model.jointCount();
  const int top = model.hasFloatingBase() ? 1 : 0;  // the base: link 0, or the trunk
  const auto driven = [&](int i) { return i >= 1 && model.jointType(i) != JointType::FreeFlyer; };
  const auto depth = [&](int link) {
    int d = 0;
    for (; link != 0; link = model.parent(link)) ++d;
    return d;
  };
  std::vector<bool> in_a_row(static_cast<size_t>(n) + 1, false);
  for (const auto& r : model.rotors()) {
    for (const auto& term : r.coupling) in_a_row[static_cast<size_t>(term.joint)] = true;
  }
  const auto add = [&](const geardyn::Rotor<double>& r) {
    for (const auto& term : r.coupling) in_a_row[static_cast<size_t>(term.joint)] = true;
    builder.addRotor(r);
  };

  int wrist = 0, hand = 0;
  for (int j = 1; j <= n; ++j) {
    if (driven(j) && driven(model.parent(j)) && (hand == 0 || depth(j) >= depth(hand))) {
      wrist = model.parent(j);
      hand = j;
    }
  }
  for (int i = 1; i <= n && hand == 0; ++i) {
    for (int j = i + 1; j <= n && hand == 0; ++j) {
      if (driven(i) && driven(j) && model.parent(i) == model.parent(j)) {
        wrist = i;
        hand = j;
      }
    }
  }
  if (hand != 0) {
    const double b = ratio(), d = -std::copysign(uniform(3, 30), b);
    const int mount = model.parent(wrist);
    add(rotor(mount, {{wrist, ratio()}, {hand, b}}));
    add(rotor(mount, {{wrist, ratio()}, {hand, d}}));
  }

  std::vector<int> far;  // joints two or more levels below the base
  int deepest = 0;
  for (int i = 1; i <= n; ++i) {
    if (!driven(i) || model.parent(i) <= top) continue;
    far.push_back(i);
    if (deepest == 0 || depth(i) >= depth(deepest)) deepest = i;
  }
  if (deepest != 0) {
    std::vector<int> above;  // the links two or more levels above it, down to the base
    for (int link = model.parent(model.parent(deepest));; link = model.parent(link)) {
      above.push_back(link);
      if (link <= top) break;
    }
    add(rotor(pick(above), {{deepest, ratio()}}));
    add(rotor(top, {{pick(far), ratio()}}));
    if (top == 1) add(rotor(0, {{pick(far), ratio()}}));
  }

  std::vector<int> shared;
  for (int i = 1; i <= n; ++i) {
    if (driven(i) && in_a_row[static_cast<size_t>(i)]) shared.push_back(i);
  }
  if (!shared.empty()) {
    geardyn::Rotor<double> second;
    second.coupling = {{pick(shared), ratio()}};
    second.axial_inertia = uniform(2e-5, 2e-4);
    second.rigid_body_in_mount_inertial = true;
    builder.addRotor(second);
  }
}

// The model again with the same joints, placements, axes, limits, mimic relations, frames
// and link inertials (also those that no rigid body has, which the loader loads with a
// warning), the rotors asked for, and with `coupled` the coupling rows of coupledRotors
// besides.
Model<double> rebuild(const Model<double>& model, Rotors rotors, std::mt19937& random, bool coupled = false,
                      std::mt19937* coupled_random = nullptr) {
  geardyn::ModelBuilder<double> builder(model.linkName(0));
  builder.acceptUnrealisableInertias();
  for (int i = 1; i <= model.jointCount(); ++i) {
    if (model.jointType(i) == JointType::FreeFlyer) {
      builder.addFloatingBase(model.linkInertial(i), model.jointName(i), model.linkName(i));
      continue;
    }
    builder.addJoint(model.jointType(i), model.parent(i), model.placement(i), model.axis(i), model.linkInertial(i),
                     model.jointName(i), model.linkName(i));
    if (model.limits(i)) builder.setLimits(i, *model.limits(i));
  }
  for (int i = 1; i <= model.jointCount(); ++i) {
    if (const auto& mimic = model.mimic(i)) builder.setMimic(i, mimic->source, mimic->multiplier, mimic->offset);
  }
  const auto& frames = model.frames();
  for (size_t k = static_cast<size_t>(model.jointCount()) + 1; k < frames.size(); ++k) {
    builder.addFrame(frames[k].name, frames[k].link, frames[k].placement);
  }
  builder.setGravity(model.gravity());
  if (rotors == Rotors::Loaded) {
    // Each joint's booked rotor as setRotor gave it, every other one as a row of addRotor.
    const auto& all = model.rotors();
    for (int r = 0; r < static_cast<int>(all.size()); ++r) {
      const int joint = all[r].coupling.size() == 1 ? all[r].coupling[0].joint : 0;
      if (joint != 0 && model.bookedRotor(joint) == r) builder.setRotor(joint, all[r]);
      else builder.addRotor(all[r]);
    }
  } else if (rotors == Rotors::Synthetic) {
    syntheticRotors(model, builder, random);
  }
  if (coupled) {
    // The rows go beside the rotors built so far: coupledRotors reads which joints have one.
    const Model<double> so_far = builder.build();
    coupledRotors(so_far, builder, *coupled_random);
  }
  return builder.build();
}

template <class Derived> void print(const char* key, const Eigen::MatrixBase<Derived>& m) {
  std::printf("%s", key);
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    for (Eigen::Index c = 0; c < m.cols(); ++c) std::printf(" %.17g", m(r, c));
  }
  std::printf("\n");
}

// The centre of mass, its Jacobian, the centroidal momentum and its matrix of `bare` (no
// rotors), and the centroidal momentum, its matrix and the centre of mass of `model` in the
// complete rotor model, at one state.
void printCentroidal(const Model<double>& bare, const Model<double>& model, const Eigen::VectorXd& q,
                     const Eigen::VectorXd& dq, const Eigen::VectorXd& ddq) {
  geardyn::Data<double> data(bare), model_data(model);
  geardyn::centerOfMass(bare, data, q, dq, ddq);
  Eigen::Matrix<double, 9, 1> com;
  com << data.com, data.com_velocity, data.com_acceleration;
  print("com", com.transpose());
  print("Jcom", geardyn::centerOfMassJacobian(bare, data, q));
  print("hg", geardyn::centroidalMomentum(bare, data, q, dq).transpose());
  print("Ag", geardyn::centroidalMomentumMatrix(bare, data, q));
  print("hg_complete", geardyn::centroidalMomentum(model, model_data, q, dq, RotorModel::Complete).transpose());
  print("Ag_complete", geardyn::centroidalMomentumMatrix(model, model_data, q, RotorModel::Complete));
  print("com_complete", geardyn::centerOfMass(model, model_data, q).transpose());
}

// The kinematics of every frame of `bare` at one state.
void printFrames(const Model<double>& bare, const Eigen::VectorXd& q, const Eigen::VectorXd& dq,
                 const Eigen::VectorXd& ddq) {
  geardyn::Data<double> data(bare);
  const int nv = bare.nv();
  const ReferenceFrame frames[] = {ReferenceFrame::Local, ReferenceFrame::World, ReferenceFrame::LocalWorldAligned};
  geardyn::Matrix6X<double> J(6, nv);
  Eigen::MatrixXd all(18, nv);
  geardyn::forwardKinematics(bare, data, q, dq, ddq);
  for (int k = 0; k < static_cast<int>(bare.frames().size()); ++k) {
    const geardyn::Placement<double> placement = geardyn::framePlacement(bare, data, k);
    Eigen::Matrix<double, 12, 1> pose;
    pose << Eigen::Map<const Eigen::Matrix<double, 9, 1>>(Eigen::Matrix3d(placement.rotation.transpose()).data()),
        placement.translation;
    Eigen::Matrix<double, 18, 1> v, a, ac;
    for (int r = 0; r < 3; ++r) {
      v.segment<6>(6 * r) = geardyn::frameVelocity(bare, data, k, frames[r]);
      a.segment<6>(6 * r) = geardyn::frameAcceleration(bare, data, k, frames[r]);
      ac.segment<6>(6 * r) = geardyn::frameClassicalAcceleration(bare, data, k, frames[r]);
    }
    const std::string index = " " + std::to_string(k);
    print(("fp" + index).c_str(), pose.transpose());
    print(("fv" + index).c_str(), v.transpose());
    print(("fa" + index).c_str(), a.transpose());
    print(("fac" + index).c_str(), ac.transpose());
  }
  // The Jacobians last: frameJacobian and frameJacobianTimeVariation overwrite what
  // forwardKinematics left in data.
  for (int k = 0; k < static_cast<int>(bare.frames().size()); ++k) {
    const std::string index = " " + std::to_string(k);
    for (int r = 0; r < 3; ++r) {
      geardyn::frameJacobian(bare, data, q, k, frames[r], J);
      all.middleRows<6>(6 * r) = J;
    }
    print(("fJ" + index).c_str(), all);
    for (int r = 0; r < 3; ++r) {
      geardyn::frameJacobianTimeVariation(bare, data, q, dq, k, frames[r], J);
      all.middleRows<6>(6 * r) = J;
    }
    print(("fdJ" + index).c_str(), all);
  }
}

// The kinematics of every frame and the centroidal quantities of `bare` (no rotors), and
// the centroidal momentum of `model` in the complete rotor model, at one state.
void printKinematics(const Model<double>& bare, const Model<double>& model, const Eigen::VectorXd& q,
                     const Eigen::VectorXd& dq, const Eigen::VectorXd& ddq) {
  double moving_mass = 0;
  for (int i = 1; i <= bare.jointCount(); ++i) moving_mass += bare.augmentedLink(i).mass;
  if (moving_mass > 0) printCentroidal(bare, model, q, dq, ddq);
  printFrames(bare, q, dq, ddq);
}

const char* typeName(JointType type) {
  switch (type) {
    case JointType::Revolute: return "revolute";
    case JointType::Prismatic: return "prismatic";
    case JointType::FreeFlyer: return "freeflyer";
  }
  return "?";
}

}  // namespace

int main(int argc, char** argv) {
  geardyn::urdf::LoadOptions options;
  // The peer is Pinocchio's buildModel without mimic joints: load them as it does.
  // --mimic: geardyn's default, against Pinocchio's buildModel with mimic = true.
  options.mimic_joints = geardyn::urdf::LoadOptions::MimicJoints::Independent;
  bool synthetic = false, coupled = false, full = false;
  int frame_samples = 0;
  std::vector<std::string> positional;
  for (int a = 1; a < argc; ++a) {
    const std::string arg = argv[a];
    if (arg == "--floating-base") options.floating_base = true;
    else if (arg == "--synthetic-rotors") synthetic = true;
    else if (arg == "--coupled-rotors") coupled = true;
    else if (arg == "--mimic") options.mimic_joints = geardyn::urdf::LoadOptions::MimicJoints::Follow;
    else if (arg == "--full") full = true;
    else if (arg == "--frames" && a + 1 < argc) frame_samples = std::stoi(argv[++a]);
    else positional.push_back(arg);
  }
  if (positional.size() != 3 && positional.size() != 4) {
    std::cerr << "usage: geardyn-pinocchio-dump [--floating-base] [--synthetic-rotors] [--coupled-rotors] [--mimic] [--full] "
                 "[--frames N] "
                 "<file.urdf> <samples> <seed> [<file.srdf>]\n";
    return 2;
  }
  const std::string path = positional[0];
  const int samples = std::stoi(positional[1]);
  const unsigned seed = static_cast<unsigned>(std::stoul(positional[2]));
  if (positional.size() == 4) options.srdf = positional[3];
  std::mt19937 random(seed), rotor_random(seed ^ 0x9e3779b9u), coupled_random(seed ^ 0x7f4a7c15u);

  std::printf("geardyn-pinocchio-dump 4\n");
  try {
    geardyn::urdf::LoadReport report;
    const Model<double> loaded = geardyn::urdf::loadFile(path, options, &report);
    for (const geardyn::urdf::Diagnostic& warning : report.warnings) {
      std::printf("warning %s\n", oneLine(warning.text()).c_str());
    }
    const Model<double> model =
        synthetic || coupled
            ? rebuild(loaded, synthetic ? Rotors::Synthetic : Rotors::Loaded, rotor_random, coupled, &coupled_random)
            : loaded;
    const Model<double> bare = rebuild(loaded, Rotors::None, rotor_random);
    const int n = model.jointCount(), nv = model.nv();
    const Eigen::Vector3d& g = model.gravity();
    std::printf("gravity %.17g %.17g %.17g\nsizes %d %d %d\n", g.x(), g.y(), g.z(), model.nq(), nv, n);
    for (int i = 1; i <= n; ++i) {
      const geardyn::JointCoordinates& c = model.coordinates(i);
      std::printf("joint %d %s %s %d %d %d %d", i, model.jointName(i).c_str(), typeName(model.jointType(i)), c.idx_q,
                  c.nq, c.idx_v, c.nv);
      if (const auto& mimic = model.mimic(i)) {
        std::printf(" mimic %s %.17g %.17g", model.jointName(mimic->source).c_str(), mimic->multiplier, mimic->offset);
      }
      std::printf("\n");
    }
    for (size_t r = 0; r < model.rotors().size(); ++r) {
      const geardyn::Rotor<double>& rotor = model.rotors()[r];
      const std::string mount = rotor.mount == 0 ? std::string("-") : model.jointName(rotor.mount);
      const Eigen::Vector3d& c = *rotor.center;
      const Eigen::Vector3d& z = *rotor.axis;
      std::printf("rotor %zu %.17g %.17g %.17g %s %.17g %.17g %.17g %.17g %.17g %.17g %d entries", r + 1,
                  rotor.axial_inertia, rotor.transverse_inertia, rotor.mass, mount.c_str(), c.x(), c.y(), c.z(), z.x(),
                  z.y(), z.z(), rotor.rigid_body_in_mount_inertial ? 1 : 0);
      for (const auto& term : rotor.coupling) std::printf(" %d %.17g", term.joint, term.ratio);
      std::printf("\n");
    }
    if (frame_samples > 0) {
      for (size_t k = 0; k < bare.frames().size(); ++k) {
        std::printf("frame %zu %s %d\n", k, bare.frames()[k].name.c_str(), bare.frames()[k].link);
      }
    }

    geardyn::Data<double> data(model), bare_data(bare);
    // aba may refuse mimic joints: then it is said once, and forwardDynamics stands in.
    bool aba_takes_model = true;
    if (full && model.hasMimicJoints()) {
      try {
        const Eigen::VectorXd zero = Eigen::VectorXd::Zero(nv);
        geardyn::aba(model, data, geardyn::neutral(model), zero, zero);
      } catch (const std::invalid_argument& e) {
        aba_takes_model = false;
        std::printf("unsupported aba %s\n", oneLine(e.what()).c_str());
      }
    }
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    const struct {
      const char* name;
      const Model<double>* model;
      geardyn::Data<double>* data;
      RotorModel rotor_model;
    } variants[] = {{"norotor", &bare, &bare_data, RotorModel::Rigid},
                    {"rigid", &model, &data, RotorModel::Rigid},
                    {"approximate", &model, &data, RotorModel::Approximate},
                    {"complete", &model, &data, RotorModel::Complete}};
    for (int s = 0; s < samples; ++s) {
      const Eigen::VectorXd q = geardyn::randomConfiguration(model, random);
      Eigen::VectorXd dq(nv), ddq(nv), tau_in(nv);
      for (int k = 0; k < nv; ++k) {
        dq[k] = 3.0 * unit(random);
        ddq[k] = 5.0 * unit(random);
        tau_in[k] = 10.0 * unit(random);
      }
      if (s == 0) {  // a static pose: gravity alone
        dq.setZero();
        ddq.setZero();
      }
      std::printf("sample\n");
      print("q", q.transpose());
      print("dq", dq.transpose());
      print("ddq", ddq.transpose());
      print("tau_in", tau_in.transpose());
      for (const auto& variant : variants) {
        const std::string name = variant.name;
        const Model<double>& m = *variant.model;
        geardyn::Data<double>& d = *variant.data;
        print(("tau_" + name).c_str(), geardyn::rnea(m, d, q, dq, ddq, variant.rotor_model).transpose());
        if (!full) continue;
        print(("nle_" + name).c_str(), geardyn::nonlinearEffects(m, d, q, dq, variant.rotor_model).transpose());
        print(("M_" + name).c_str(), geardyn::massMatrix(m, d, q, variant.rotor_model));
        if (aba_takes_model) {
          print(("aba_" + name).c_str(), geardyn::aba(m, d, q, dq, tau_in, variant.rotor_model).transpose());
        }
        if (m.hasMimicJoints()) {
          print(("fd_" + name).c_str(), geardyn::forwardDynamics(m, d, q, dq, tau_in, variant.rotor_model).transpose());
        }
      }
      if (full) {
        print("g_norotor", geardyn::gravity(bare, bare_data, q).transpose());
        print("g_rigid", geardyn::gravity(model, data, q).transpose());
      }
      if (s < frame_samples) printKinematics(bare, model, q, dq, ddq);
    }
    std::printf("end\n");
    return 0;
  } catch (const std::exception& e) {
    std::printf("error %s\n", oneLine(e.what()).c_str());
    return 1;
  }
}

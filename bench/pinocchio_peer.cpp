// Pinocchio, built programmatically from the RobotDescription (same placements, axes and
// inertias as geardyn's Model), header-only: this translation unit instantiates every
// template it calls with the benchmark's flags (pinocchio::pinocchio_headers; the
// precompiled pinocchio_default would run the wheel's code instead, see bench/README.md).
//
// Three models of one robot:
//   rigid      augmented links (each link with the rigid bodies of the rotors it carries),
//   armature   the same with model.armature = k_r² I_m: the usual model, geardyn's
//              RotorModel::Approximate,
//   extended   every rotor a revolute body of its own on its mount link, spinning about
//              z_m through its centre (RZ in a frame whose z is z_m), at angle k_r q_i:
//              τ = Pᵀ rnea_ext(P q, P q̇, P q̈), the complete model (RotorModel::Complete).
#include "description.hpp"
#include "timing.hpp"

#include <pinocchio/algorithm/aba.hpp>
#include <pinocchio/algorithm/crba.hpp>
#include <pinocchio/algorithm/rnea.hpp>
#include <pinocchio/multibody.hpp>

#include <unistd.h>

#include <iostream>
#include <memory>
#include <stdexcept>
#include <vector>

#ifdef PINOCCHIO_ENABLE_TEMPLATE_INSTANTIATION
#error "PINOCCHIO_ENABLE_TEMPLATE_INSTANTIATION is defined: link pinocchio::pinocchio_headers, not pinocchio::pinocchio"
#endif

namespace geardyn_bench::pinocchio_peer {
namespace {

namespace pin = pinocchio;

bool same(const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return (a - b).norm() < 1e-12; }

// The joint types Pinocchio's URDF parser picks: RX/RY/RZ (PX/PY/PZ) for an axis along a
// coordinate axis, the unaligned joint otherwise.
pin::JointModel jointModel(const Joint& joint) {
  const Eigen::Vector3d& a = joint.axis;
  if (joint.prismatic) {
    if (same(a, Eigen::Vector3d::UnitX())) return pin::JointModelPX();
    if (same(a, Eigen::Vector3d::UnitY())) return pin::JointModelPY();
    if (same(a, Eigen::Vector3d::UnitZ())) return pin::JointModelPZ();
    return pin::JointModelPrismaticUnaligned(a);
  }
  if (same(a, Eigen::Vector3d::UnitX())) return pin::JointModelRX();
  if (same(a, Eigen::Vector3d::UnitY())) return pin::JointModelRY();
  if (same(a, Eigen::Vector3d::UnitZ())) return pin::JointModelRZ();
  return pin::JointModelRevoluteUnaligned(a);
}

// pinocchio::Data's constructor allocates and zeroes four nv × nv × nv tensors (the
// second-order derivatives of rnea) and a 6 × nv × nv one (kinematic Hessians), that
// rnea, crba and computeCoriolisMatrix never touch: 4 GiB at nv = 512, 32 GiB at
// nv = 1024 (the extended tree of chain512). makeData releases them right away, so
// the benchmark's many Data objects stay small; a Data whose construction alone would
// need more than half of this machine's memory is not built at all.
double dataConstructionBytes(int nv) {
  const double v = nv;
  return 8.0 * (4.0 * v * v * v + 6.0 * v * v);
}

double physicalMemoryBytes() {
  const long pages = sysconf(_SC_PHYS_PAGES), page_size = sysconf(_SC_PAGE_SIZE);
  return pages > 0 && page_size > 0 ? double(pages) * double(page_size) : 8e9;
}

bool dataFits(int nv) { return dataConstructionBytes(nv) <= 0.5 * physicalMemoryBytes(); }

pin::Data makeData(const pin::Model& model) {
  pin::Data data(model);
  data.kinematic_hessians.resize(0, 0, 0);
  data.d2tau_dqdq.resize(0, 0, 0);
  data.d2tau_dvdv.resize(0, 0, 0);
  data.d2tau_dqdv.resize(0, 0, 0);
  data.d2tau_dadq.resize(0, 0, 0);
  return data;
}

int modelVelocities(const RobotDescription& robot, PeerModel kind) {
  return robot.nv() + (kind == PeerModel::ExtendedTree ? static_cast<int>(robot.rotors.size()) : 0);
}

void reportSkipped(const RobotDescription& robot, PeerModel kind) {
  const int nv = modelVelocities(robot, kind);
  std::cerr << "geardyn-bench: Pinocchio " << (kind == PeerModel::ExtendedTree ? "extended tree" : "model") << " of "
            << robot.name << " skipped: pinocchio::Data(model) with nv = " << nv << " allocates "
            << dataConstructionBytes(nv) / double(1u << 30) << " GiB of second-order tensors, more than half of "
            << physicalMemoryBytes() / double(1u << 30) << " GiB\n";
}

pin::Inertia inertia(const BodyInertia& body) { return pin::Inertia(body.mass, body.com, body.inertia_com); }

// Where each joint and each rotor of the description sits in Pinocchio's velocity vector.
struct Layout {
  std::vector<int> link_v;   // joint i at link_v[i-1]
  std::vector<int> rotor_v;  // robot.rotors[k] at rotor_v[k] (extended tree only)
  bool links_first = true;   // link_v[i-1] == i-1: the joints fill the head, in order
};

// Joints are added depth-first, as Pinocchio's parsers do: crba and aba (not rnea) need
// every subtree to be one contiguous range of velocity indices. In the extended tree a
// link's rotors come after its child links' subtrees; for a chain that puts the n joints
// first, in order, and the rotors after them, by decreasing mount link.
pin::Model buildModel(const RobotDescription& robot, PeerModel kind, Layout& layout) {
  pin::Model model;
  model.gravity = pin::Motion(robot.gravity, Eigen::Vector3d::Zero());
  const int n = robot.nv();
  const bool extended = kind == PeerModel::ExtendedTree;
  std::vector<std::vector<int>> child_links(n + 1), rotors_on(n + 1);
  for (int i = 1; i <= n; ++i) child_links[robot.joints[i - 1].parent].push_back(i);
  for (std::size_t k = 0; k < robot.rotors.size() && extended; ++k) rotors_on[robot.rotors[k].mount].push_back(int(k));
  std::vector<pin::JointIndex> ids(n + 1, 0), rotor_ids(robot.rotors.size(), 0);
  // Iterative depth-first walk: a link's child links (each with its whole subtree), then
  // its rotors. `pending` holds (link, next child position).
  std::vector<std::pair<int, std::size_t>> pending{{0, 0}};
  while (!pending.empty()) {
    auto& [link, next] = pending.back();
    if (next < child_links[link].size()) {
      const int i = child_links[link][next++];
      const Joint& joint = robot.joints[i - 1];
      ids[i] = model.addJoint(ids[link], jointModel(joint), pin::SE3(joint.rotation, joint.translation), joint.name);
      model.appendBodyToJoint(ids[i], inertia(extended ? joint.extended : joint.augmented));
      pending.emplace_back(i, 0);
      continue;
    }
    for (int k : rotors_on[link]) {
      const Rotor& rotor = robot.rotors[k];
      const Eigen::Matrix3d frame =
          Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), rotor.axis).toRotationMatrix();
      rotor_ids[k] = model.addJoint(ids[link], pin::JointModelRZ(), pin::SE3(frame, rotor.center),
                                    "rotor_" + robot.joints[rotor.joint - 1].name);
      BodyInertia body;
      body.mass = rotor.mass;
      body.inertia_com = Eigen::Vector3d(rotor.transverse_inertia, rotor.transverse_inertia, rotor.axial_inertia).asDiagonal();
      model.appendBodyToJoint(rotor_ids[k], inertia(body));
    }
    pending.pop_back();
  }
  layout = Layout();
  for (int i = 1; i <= n; ++i) {
    layout.link_v.push_back(model.idx_vs[ids[i]]);
    layout.links_first = layout.links_first && layout.link_v.back() == i - 1;
  }
  for (std::size_t k = 0; k < rotor_ids.size() && extended; ++k) layout.rotor_v.push_back(model.idx_vs[rotor_ids[k]]);
  if (!extended && !layout.links_first) {
    throw std::invalid_argument("pinocchio_peer: the joints of " + robot.name + " are not in depth-first order");
  }
  if (kind == PeerModel::Armature) model.armature = robot.armature();
  return model;
}

struct Context {
  Context(const RobotDescription& robot, PeerModel kind, const State& state)
      : model(buildModel(robot, kind, layout)),
        data(makeData(model)),
        q(state.q),
        dq(state.dq),
        ddq(state.ddq),
        tau_in(state.tau),
        tau(state.q.size()) {
    for (const Rotor& rotor : robot.rotors) {
      rotor_joint.push_back(rotor.joint - 1);
      gear_ratio.push_back(rotor.gear_ratio);
    }
    q_ext = Eigen::VectorXd::Zero(model.nv);
    dq_ext = q_ext;
    ddq_ext = q_ext;
  }

  // τ = Pᵀ rnea_ext(P q, P q̇, P q̈): P puts q_i at joint i's place and k_r,i q_i at rotor
  // i's (Layout).
  const Eigen::VectorXd& extendedTree() {
    const Eigen::Index n = q.size();
    if (layout.links_first) {
      q_ext.head(n) = q;
      dq_ext.head(n) = dq;
      ddq_ext.head(n) = ddq;
    } else {
      for (Eigen::Index i = 0; i < n; ++i) {
        const int v = layout.link_v[i];
        q_ext[v] = q[i];
        dq_ext[v] = dq[i];
        ddq_ext[v] = ddq[i];
      }
    }
    for (std::size_t k = 0; k < rotor_joint.size(); ++k) {
      const int j = rotor_joint[k], v = layout.rotor_v[k];
      q_ext[v] = gear_ratio[k] * q[j];
      dq_ext[v] = gear_ratio[k] * dq[j];
      ddq_ext[v] = gear_ratio[k] * ddq[j];
    }
    const Eigen::VectorXd& tau_ext = pin::rnea(model, data, q_ext, dq_ext, ddq_ext);
    if (layout.links_first) {
      tau = tau_ext.head(n);
    } else {
      for (Eigen::Index i = 0; i < n; ++i) tau[i] = tau_ext[layout.link_v[i]];
    }
    for (std::size_t k = 0; k < rotor_joint.size(); ++k) tau[rotor_joint[k]] += gear_ratio[k] * tau_ext[layout.rotor_v[k]];
    return tau;
  }

  Layout layout;  // filled by buildModel, so declared before model
  pin::Model model;
  pin::Data data;
  Eigen::VectorXd q, dq, ddq, tau_in, tau;
  Eigen::VectorXd q_ext, dq_ext, ddq_ext;
  std::vector<int> rotor_joint;
  std::vector<double> gear_ratio;
};

}  // namespace

std::string version() { return PINOCCHIO_VERSION; }

std::vector<Eigen::VectorXd> inverseDynamics(const RobotDescription& robot, PeerModel kind,
                                             const std::vector<State>& states) {
  std::vector<Eigen::VectorXd> out;
  if (states.empty() || !dataFits(modelVelocities(robot, kind))) return out;
  Context context(robot, kind, states.front());
  for (const State& state : states) {
    context.q = state.q;
    context.dq = state.dq;
    context.ddq = state.ddq;
    if (kind == PeerModel::ExtendedTree) {
      out.push_back(context.extendedTree());
    } else {
      out.push_back(pin::rnea(context.model, context.data, context.q, context.dq, context.ddq));
    }
  }
  return out;
}

std::vector<Eigen::MatrixXd> massMatrices(const RobotDescription& robot, PeerModel kind,
                                          const std::vector<State>& states) {
  std::vector<Eigen::MatrixXd> out;
  if (states.empty() || !dataFits(modelVelocities(robot, kind))) return out;
  Context context(robot, kind, states.front());
  const int n = robot.nv();
  const int nv = context.model.nv;
  // P maps q to the extended coordinates: identity on the joints, k_r on each rotor.
  Eigen::MatrixXd P = Eigen::MatrixXd::Zero(nv, n);
  for (int i = 0; i < n; ++i) P(context.layout.link_v[i], i) = 1;
  for (std::size_t k = 0; k < context.layout.rotor_v.size(); ++k) {
    P(context.layout.rotor_v[k], context.rotor_joint[k]) = context.gear_ratio[k];
  }
  for (const State& state : states) {
    const Eigen::VectorXd q = P * state.q;
    Eigen::MatrixXd M = pin::crba(context.model, context.data, q);
    M.triangularView<Eigen::StrictlyLower>() = M.transpose().triangularView<Eigen::StrictlyLower>();
    out.push_back(P.transpose() * M * P);
  }
  return out;
}

std::vector<Eigen::VectorXd> forwardDynamics(const RobotDescription& robot, const std::vector<State>& states) {
  std::vector<Eigen::VectorXd> out;
  if (states.empty() || !dataFits(modelVelocities(robot, PeerModel::Armature))) return out;
  Context context(robot, PeerModel::Armature, states.front());
  for (const State& state : states) out.push_back(pin::aba(context.model, context.data, state.q, state.dq, state.tau));
  return out;
}

void registerBenchmarks(const RobotDescription& robot) {
  const State state = benchState(robot);
  if (!dataFits(modelVelocities(robot, PeerModel::Armature))) {
    reportSkipped(robot, PeerModel::Armature);
    return;
  }
  auto armature = std::make_shared<Context>(robot, PeerModel::Armature, state);
  registerTimed("rnea", "pinocchio", "armature", robot, armature, [](Context& c) {
    const Eigen::VectorXd& tau = pin::rnea(c.model, c.data, c.q, c.dq, c.ddq);
    benchmark::DoNotOptimize(tau);
    benchmark::ClobberMemory();
  });
  if (dataFits(modelVelocities(robot, PeerModel::ExtendedTree))) {
    auto extended = std::make_shared<Context>(robot, PeerModel::ExtendedTree, state);
    registerTimed("rnea", "pinocchio", "extended_tree", robot, extended, [](Context& c) {
      const Eigen::VectorXd& tau = c.extendedTree();
      benchmark::DoNotOptimize(tau);
      benchmark::ClobberMemory();
    });
  } else {
    reportSkipped(robot, PeerModel::ExtendedTree);
  }
  // Each benchmark its own model and data, so none sees a workspace another one warmed.
  auto crba = std::make_shared<Context>(robot, PeerModel::Armature, state);
  registerTimed("crba", "pinocchio", "armature", robot, crba, [](Context& c) {
    const Eigen::MatrixXd& M = pin::crba(c.model, c.data, c.q);
    benchmark::DoNotOptimize(M);
    benchmark::ClobberMemory();
  });
  auto coriolis = std::make_shared<Context>(robot, PeerModel::Armature, state);
  registerTimed("coriolis", "pinocchio", "armature", robot, coriolis, [](Context& c) {
    const Eigen::MatrixXd& C = pin::computeCoriolisMatrix(c.model, c.data, c.q, c.dq);
    benchmark::DoNotOptimize(C);
    benchmark::ClobberMemory();
  });
  auto aba = std::make_shared<Context>(robot, PeerModel::Armature, state);
  registerTimed("fd", "pinocchio", "armature", robot, aba, [](Context& c) {
    const Eigen::VectorXd& ddq = pin::aba(c.model, c.data, c.q, c.dq, c.tau_in);
    benchmark::DoNotOptimize(ddq);
    benchmark::ClobberMemory();
  });
}

}  // namespace geardyn_bench::pinocchio_peer

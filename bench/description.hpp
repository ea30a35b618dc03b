// A robot as every library of the benchmark sees it, and the interface between the
// translation units of geardyn-bench.
//
// geardyn's Model is the source of truth (robots.cpp builds it); describe() flattens it
// into a RobotDescription of plain Eigen values, and each peer (pinocchio_peer.cpp,
// kdl_peer.cpp) builds its own model and workspace from that description in its own
// translation unit. The peers never include geardyn's headers (so the lead can change
// rnea.hpp without recompiling Pinocchio's templates), and no library ever touches
// another one's data.
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace geardyn_bench {

/// Mass, centre of mass and inertia about the centre of mass, in the body's frame.
struct BodyInertia {
  double mass = 0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia_com = Eigen::Matrix3d::Zero();
};

/// Joint i (1..n) of the description, numbered as in geardyn.
struct Joint {
  std::string name;
  int parent = 0;  // 0: the base
  bool prismatic = false;
  /// Placement of joint frame i in the frame of link parent at q_i = 0.
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  /// Unit axis in frame i.
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  /// geardyn's augmented link i: the link with the rigid bodies of the rotors it carries
  /// (what a library without rotor spin must be given: rigid and armature models).
  BodyInertia augmented;
  /// Link i for the extended tree, where each rotor is a body of its own: the link's own
  /// inertial, less the axial inertia I_m z zᵀ of every rotor whose rigid body the URDF
  /// already counted in this link (massless rotors, `rigid_body_in_mount_inertial`).
  BodyInertia extended;
};

/// The rotor driving joint `joint`, resolved (geardyn's Model::rotor).
struct Rotor {
  int joint = 0;
  double gear_ratio = 1, axial_inertia = 0, transverse_inertia = 0, mass = 0;
  int mount = 0;  // link 0..n carrying the stator
  /// Centre and unit spin axis in the mount link's frame.
  Eigen::Vector3d center = Eigen::Vector3d::Zero(), axis = Eigen::Vector3d::UnitZ();
  /// The rotor as a rigid body about its centre: mass, I_t (1 − z zᵀ) + I_m z zᵀ.
  Eigen::Matrix3d inertia() const {
    return transverse_inertia * Eigen::Matrix3d::Identity() + (axial_inertia - transverse_inertia) * axis * axis.transpose();
  }
};

struct RobotDescription {
  std::string name;
  std::vector<Joint> joints;  // joints[i-1] is joint i
  std::vector<Rotor> rotors;  // in joint order
  Eigen::Vector3d gravity = Eigen::Vector3d(0, 0, -9.81);
  int nv() const { return static_cast<int>(joints.size()); }
  /// A serial chain: joint i's parent is link i-1 (what KDL's Chain can hold).
  bool isChain() const {
    for (int i = 1; i <= nv(); ++i) {
      if (joints[i - 1].parent != i - 1) return false;
    }
    return true;
  }
  /// k_r² I_m per joint (0 without a rotor): the armature of the usual model.
  Eigen::VectorXd armature() const {
    Eigen::VectorXd out = Eigen::VectorXd::Zero(nv());
    for (const Rotor& r : rotors) out[r.joint - 1] = r.gear_ratio * r.gear_ratio * r.axial_inertia;
    return out;
  }
};

/// The state every library is timed at: drawn once per robot from a seed derived from
/// its name, so each library sees the same numbers.
struct State {
  Eigen::VectorXd q, dq, ddq;
  /// Joint torques, the input of forward dynamics.
  Eigen::VectorXd tau;
};

inline std::uint32_t seedOf(const std::string& name, std::uint32_t salt = 0) {
  std::uint32_t hash = 2166136261u ^ salt;  // FNV-1a
  for (unsigned char c : name) hash = (hash ^ c) * 16777619u;
  return hash;
}

/// q uniform in [-π, π], q̇ and q̈ uniform in [-1, 1], τ uniform in [-10, 10].
inline State randomState(int n, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  State s;
  s.q.resize(n);
  s.dq.resize(n);
  s.ddq.resize(n);
  for (int k = 0; k < n; ++k) s.q[k] = 3.141592653589793 * unit(rng);
  for (int k = 0; k < n; ++k) s.dq[k] = unit(rng);
  for (int k = 0; k < n; ++k) s.ddq[k] = unit(rng);
  s.tau.resize(n);
  for (int k = 0; k < n; ++k) s.tau[k] = 10.0 * unit(rng);
  return s;
}

/// The timed state of a robot.
inline State benchState(const RobotDescription& robot) { return randomState(robot.nv(), seedOf(robot.name)); }

/// Benchmark names are "<algorithm>/<library>/<variant>/<robot>", e.g.
/// "rnea/geardyn/complete/panda" or "crba/pinocchio/armature/chain64"; report.py
/// splits them on '/'.
inline std::string benchName(const std::string& algorithm, const std::string& library, const std::string& variant,
                             const std::string& robot) {
  return algorithm + "/" + library + "/" + variant + "/" + robot;
}

/// Which model a peer computes.
enum class PeerModel {
  Rigid,         // augmented links, no rotor spin: geardyn's RotorModel::Rigid
  Armature,      // augmented links + k_r² I_m on the diagonal: RotorModel::Approximate
  ExtendedTree,  // each rotor a body of its own, projected: RotorModel::Complete
};

// ---- Heap allocations (allocations.cpp) --------------------------------------------

/// Calls of malloc, calloc, realloc, aligned_alloc, posix_memalign and memalign made by
/// this process so far (every heap allocation: operator new and Eigen go through them).
long allocationCount();

// ---- Peers (compiled when found at configure time) -----------------------------------

#ifdef GEARDYN_BENCH_WITH_PINOCCHIO
namespace pinocchio_peer {
std::string version();
/// τ at each state of `model` by pinocchio::rnea (Rigid, Armature) or by rnea on the
/// extended tree, τ = Pᵀ rnea_ext(P q, P q̇, P q̈) (ExtendedTree). Empty when Pinocchio's
/// Data for it would not fit in memory (see pinocchio_peer.cpp).
std::vector<Eigen::VectorXd> inverseDynamics(const RobotDescription& robot, PeerModel model,
                                             const std::vector<State>& states);
/// B(q) at each state: crba (both triangles) for Rigid and Armature; for ExtendedTree
/// Pᵀ crba_ext(P q) P, the complete model's B. Empty when the Data would not fit.
std::vector<Eigen::MatrixXd> massMatrices(const RobotDescription& robot, PeerModel model,
                                          const std::vector<State>& states);
/// q̈ = pinocchio::aba(q, q̇, τ) of the armature model at each state (its τ).
std::vector<Eigen::VectorXd> forwardDynamics(const RobotDescription& robot, const std::vector<State>& states);
/// Registers rnea (armature, extended tree), crba, computeCoriolisMatrix and aba on `robot`.
void registerBenchmarks(const RobotDescription& robot);
}  // namespace pinocchio_peer
#endif

#ifdef GEARDYN_BENCH_WITH_KDL
namespace kdl_peer {
std::string version();
/// τ at each state by KDL::ChainIdSolver_RNE (chains only): Rigid, or Armature with each
/// KDL::Joint's inertia set to k_r² I_m.
std::vector<Eigen::VectorXd> inverseDynamics(const RobotDescription& robot, PeerModel model,
                                             const std::vector<State>& states);
void registerBenchmarks(const RobotDescription& robot);
}  // namespace kdl_peer
#endif

}  // namespace geardyn_bench

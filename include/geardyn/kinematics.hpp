/// @file
/// The one kinematics layer of every algorithm: each joint kind's motion (its placement
/// at q and its motion subspace S), and the forward pass that places every link in its
/// parent's frame and, when asked, in the world with its joint's motion subspace there.
#pragma once

#include "geardyn/data.hpp"
#include "geardyn/model.hpp"
#include "geardyn/spatial.hpp"

#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace geardyn {
namespace detail {

/// Keeps a parameter out of template argument deduction (std::type_identity of C++20).
template <class T> struct NonDeduced { using type = T; };

template <class Scalar, class Derived>
void checkVector(const Eigen::MatrixBase<Derived>& v, int n, const char* function, const char* name,
                 const char* meaning = "nv, the model's degrees of freedom") {
  static_assert(std::is_same<typename Derived::Scalar, Scalar>::value,
                "the vector's scalar type must be the model's scalar type");
  if (v.cols() != 1 || v.rows() != n) {
    throw std::invalid_argument(std::string(function) + ": " + name + " has size " + std::to_string(v.rows()) +
                                "x" + std::to_string(v.cols()) + ", expected " + std::to_string(n) + "x1 (" +
                                meaning + ")");
  }
}

template <class Scalar> void checkData(const Model<Scalar>& model, const Data<Scalar>& data, const char* function) {
  const auto rotors = static_cast<Eigen::Index>(model.rotorRecords().size());
  if (data.joint_count != model.jointCount() || data.nq != model.nq() || data.nv != model.nv() ||
      data.rotor_rate.size() != rotors) {
    throw std::invalid_argument(std::string(function) + ": data was made for a model with " +
                                std::to_string(data.joint_count) + " joints (nq " + std::to_string(data.nq) +
                                ", nv " + std::to_string(data.nv) + ", " + std::to_string(data.rotor_rate.size()) +
                                " rotors), this model has " + std::to_string(model.jointCount()) + " (nq " +
                                std::to_string(model.nq()) + ", nv " + std::to_string(model.nv()) + ", " +
                                std::to_string(rotors) + " rotors)");
  }
}

template <class Scalar, class Q>
void checkConfiguration(const Model<Scalar>& model, const Eigen::MatrixBase<Q>& q, const char* function) {
  checkVector<Scalar>(q, model.nq(), function, "q", "nq, the model's configuration size");
}

template <class Scalar, class Q, class V, class A>
void checkMotion(const Model<Scalar>& model, const Data<Scalar>& data, const Eigen::MatrixBase<Q>& q,
                 const Eigen::MatrixBase<V>& dq, const Eigen::MatrixBase<A>& ddq, const char* function) {
  checkData(model, data, function);
  checkConfiguration(model, q, function);
  checkVector<Scalar>(dq, model.nv(), function, "dq");
  checkVector<Scalar>(ddq, model.nv(), function, "ddq");
}

/// R^{λ(i)}_i(q_i) of a revolute joint: the joint's placement followed by a rotation q about
/// its axis (a few products for an axis along x, y or z; Rodrigues' formula otherwise).
template <class Scalar> Matrix3<Scalar> revoluteRotation(const JointRecord<Scalar>& joint, const Scalar& q) {
  using std::cos;
  using std::sin;
  const Scalar c = cos(q);
  const Scalar s = sin(q);
  const Matrix3<Scalar>& R0 = joint.rotation;
  Matrix3<Scalar> R;
  if (joint.axis_kind != AxisKind::General) {
    // Rotation about e_k: the column k stays, the two others turn in their plane.
    const int k = static_cast<int>(joint.axis_kind), a = (k + 1) % 3, b = (k + 2) % 3;
    const Scalar signed_s = joint.axis_sign * s;
    R.col(k) = R0.col(k);
    R.col(a) = c * R0.col(a) + signed_s * R0.col(b);
    R.col(b) = c * R0.col(b) - signed_s * R0.col(a);
    return R;
  }
  const Vector3<Scalar>& z = joint.axis;
  Matrix3<Scalar> motion = (Scalar(1) - c) * z * z.transpose();
  motion(0, 0) += c;
  motion(1, 1) += c;
  motion(2, 2) += c;
  motion(0, 1) -= s * z.z();
  motion(1, 0) += s * z.z();
  motion(0, 2) += s * z.y();
  motion(2, 0) -= s * z.y();
  motion(1, 2) -= s * z.x();
  motion(2, 1) += s * z.x();
  R.noalias() = R0 * motion;
  return R;
}

/// The quaternion (x y z w) of a free-flyer whose coordinates start at q[k], as an Eigen
/// quaternion.
template <class Scalar, class Q> Eigen::Quaternion<Scalar> freeFlyerRotation(const Eigen::MatrixBase<Q>& q, int k) {
  return Eigen::Quaternion<Scalar>(q[k + 6], q[k + 3], q[k + 4], q[k + 5]);
}

/// Joint i's placement at q: the orientation R and origin r of frame i in the frame of its
/// parent, for each joint kind. Revolute: R0 Rot(a, q), r0. Prismatic: R0, r0 + R0 a q. A
/// free-flyer: r = (x, y, z) and R the rotation of the quaternion (qx, qy, qz, qw),
/// normalised first (a quaternion of any non-zero norm stands for the same rotation).
template <class Scalar, class Q>
void placeJoint(const JointRecord<Scalar>& joint, const Eigen::MatrixBase<Q>& q, Matrix3<Scalar>& R,
                Vector3<Scalar>& r) {
  const int k = joint.idx_q;
  switch (joint.type) {
    case JointType::Revolute:
      R = revoluteRotation(joint, Scalar(q[k]));
      r = joint.translation;
      return;
    case JointType::Prismatic:
      R = joint.rotation;
      r = joint.translation + joint.rotation * (joint.axis * Scalar(q[k]));
      return;
    case JointType::FreeFlyer:
      R = freeFlyerRotation<Scalar>(q, k).normalized().toRotationMatrix();
      r = q.template segment<3>(k);
      return;
  }
}

/// M times joint i's axis: for an axis along e_k, ± column k of M.
template <class Scalar> Vector3<Scalar> timesAxis(const JointRecord<Scalar>& joint, const Matrix3<Scalar>& M) {
  if (joint.axis_kind == AxisKind::General) return M * joint.axis;
  return joint.axis_sign * M.col(static_cast<int>(joint.axis_kind));
}

/// Joint i's motion subspace in frame i: q̇-column c (0 ≤ c < nv) of S_i, the motion of
/// link i relative to its parent at unit rate, [0; a] revolute, [a; 0] prismatic, the unit
/// vector e_c for a free-flyer ([v; ω] in the trunk's frame). Constant in frame i.
template <class Scalar> Vector6<Scalar> localMotion(const JointRecord<Scalar>& joint, int c = 0) {
  Vector6<Scalar> S = Vector6<Scalar>::Zero();
  switch (joint.type) {
    case JointType::Revolute: S.template tail<3>() = joint.axis; break;
    case JointType::Prismatic: S.template head<3>() = joint.axis; break;
    case JointType::FreeFlyer: S[c] = Scalar(1); break;
  }
  return S;
}

/// I S_i for a joint of one velocity, the momentum of a body of inertia I (about the
/// origin of frame i) moving with joint i at unit rate: [a × h; Î a] revolute, [m a; h × a]
/// prismatic, with the axis's column picks of timesAxis.
template <class Scalar>
GEARDYN_INLINE Vector6<Scalar> unitMomentum(const JointRecord<Scalar>& joint, const spatial::Inertia<Scalar>& I) {
  Vector6<Scalar> out;
  if (joint.type == JointType::Prismatic) {
    out.template head<3>() = I.mass * joint.axis;
    out.template tail<3>() = I.first_moment.cross(joint.axis);
  } else {
    out.template head<3>() = joint.axis.cross(I.first_moment);
    out.template tail<3>() = timesAxis(joint, I.rotational);
  }
  return out;
}

/// Walks from link `link` to the base over runs of consecutive joints, each the parent of
/// the next (a chain is one run), calling visit(begin, length) with each run's velocity
/// columns [begin, begin + length): the ancestors' columns in a few contiguous blocks, for
/// block products instead of column loops.
template <class Scalar, class Visit>
void forEachAncestorRun(const std::vector<JointRecord<Scalar>>& joints, int link, Visit visit) {
  for (int last = link; last > 0;) {
    const int first = joints[last].run_first;
    const int begin = joints[first].idx_v;
    visit(begin, joints[last].idx_v + joints[last].nv - begin);
    last = joints[first].parent;
  }
}

/// θ̇ = Γ v (or θ̈ = Γ q̈): every rotor's rate relative to its mount from its coupling row,
/// θ̇_r = Σ_j γ_rj v_j, in the order of Model::rotorRecords() (docs/transmissions.md).
/// One pass over the rows, once per call (rnea and the regressor, which need θ̈ too, take
/// generalRotorRates instead).
template <class Scalar, class V>
GEARDYN_INLINE void rotorRates(const Model<Scalar>& model, const Eigen::MatrixBase<V>& v, VectorX<Scalar>& rates) {
  const auto& rotors = model.rotorRecords();
  const auto& entries = model.couplingEntries();
  for (int r = 0; r < static_cast<int>(rotors.size()); ++r) {
    const RotorRecord<Scalar>& rotor = rotors[r];
    Scalar rate = rotor.gear_ratio * v[rotor.idx_v];
    for (int e = rotor.entries_begin + 1; e < rotor.entries_end; ++e) rate += entries[e].ratio * v[entries[e].idx_v];
    rates[r] = rate;
  }
}

/// θ̇_r = γ_r · q̇ and θ̈_r = γ_r · q̈ of the rotors on the general path
/// (Model::generalRotors()), into data.rotor_rate and data.rotor_acceleration: one pass over
/// their rows (callers skip the call when there are none). The other rotors' rates are
/// k q̇_j, k q̈_j, which spinRates computes where they are needed.
template <class Scalar, class V, class A>
GEARDYN_NOINLINE void generalRotorRates(const Model<Scalar>& model, const Eigen::MatrixBase<V>& dq,
                                        const Eigen::MatrixBase<A>& ddq, Data<Scalar>& data) {
  const auto& rotors = model.rotorRecords();
  const auto& entries = model.couplingEntries();
  for (const int r : model.generalRotors()) {
    const RotorRecord<Scalar>& rotor = rotors[r];
    Scalar rate = rotor.gear_ratio * dq[rotor.idx_v], acceleration = rotor.gear_ratio * ddq[rotor.idx_v];
    for (int e = rotor.entries_begin + 1; e < rotor.entries_end; ++e) {
      rate += entries[e].ratio * dq[entries[e].idx_v];
      acceleration += entries[e].ratio * ddq[entries[e].idx_v];
    }
    data.rotor_rate[r] = rate;
    data.rotor_acceleration[r] = acceleration;
  }
}

/// A rotor's rate θ̇_r and acceleration θ̈_r relative to its mount.
template <class Scalar> struct SpinRates {
  Scalar rate, acceleration;
};

/// θ̇_r, θ̈_r of rotor r = rotorRecords()[r]: k q̇_j, k q̈_j of its one entry for the paper's
/// rotor (eq 1; RotorRecord::general false), else what generalRotorRates wrote.
template <class Scalar, class V, class A>
GEARDYN_INLINE SpinRates<Scalar> spinRates(const RotorRecord<Scalar>& rotor, int r, const Eigen::MatrixBase<V>& dq,
                                           const Eigen::MatrixBase<A>& ddq, const Data<Scalar>& data) {
  if (rotor.general) return {data.rotor_rate[r], data.rotor_acceleration[r]};
  return {rotor.gear_ratio * dq[rotor.idx_v], rotor.gear_ratio * ddq[rotor.idx_v]};
}

/// With mimic joints (Model::tree): q_tree = P q + c into data.tree_q.
template <class Scalar, class Q>
const VectorX<Scalar>& treeConfiguration(const Model<Scalar>& model, Data<Scalar>& data, const Eigen::MatrixBase<Q>& q) {
  const auto& map = model.treeConfigurationMap();
  for (int k = 0; k < static_cast<int>(map.size()); ++k) data.tree_q[k] = map[k].scale * q[map[k].index] + map[k].offset;
  return data.tree_q;
}

/// With mimic joints: v_tree = P v into `tree_v` (data.tree_v or data.tree_a).
template <class Scalar, class V>
const VectorX<Scalar>& treeVelocity(const Model<Scalar>& model, const Eigen::MatrixBase<V>& v, VectorX<Scalar>& tree_v) {
  const auto& map = model.treeVelocityMap();
  for (int k = 0; k < static_cast<int>(map.size()); ++k) tree_v[k] = map[k].scale * v[map[k].index];
  return tree_v;
}

/// With mimic joints, the generalised forces of the independent coordinates from the
/// tree's: τ = Pᵀ τ_tree (virtual work).
template <class Scalar>
const VectorX<Scalar>& reduceForces(const Model<Scalar>& model, const VectorX<Scalar>& tree_tau, VectorX<Scalar>& tau) {
  const auto& map = model.treeVelocityMap();
  tau.setZero();
  for (int k = 0; k < static_cast<int>(map.size()); ++k) tau[map[k].index] += map[k].scale * tree_tau[k];
  return tau;
}

/// With mimic joints: τ_tree with each independent joint's τ at its entries and zero at the
/// mimic joints' (Pᵀ τ_tree = τ; aba).
template <class Scalar, class T>
const VectorX<Scalar>& spreadForces(const Model<Scalar>& model, const Eigen::MatrixBase<T>& tau, VectorX<Scalar>& tree_tau) {
  tree_tau.setZero();
  for (int i = 1; i <= model.jointCount(); ++i) {
    if (model.mimic(i)) continue;
    const JointCoordinates& own = model.coordinates(i);
    tree_tau.segment(model.jointRecords()[i].idx_v, own.nv) = tau.segment(own.idx_v, own.nv);
  }
  return tree_tau;
}

/// With mimic joints: the independent joints' entries of a vector of the tree's velocities
/// (q̈ of aba).
template <class Scalar>
const VectorX<Scalar>& independentPart(const Model<Scalar>& model, const VectorX<Scalar>& tree_v, VectorX<Scalar>& v) {
  for (int i = 1; i <= model.jointCount(); ++i) {
    if (model.mimic(i)) continue;
    const JointCoordinates& own = model.coordinates(i);
    v.segment(own.idx_v, own.nv) = tree_v.segment(model.jointRecords()[i].idx_v, own.nv);
  }
  return v;
}

/// With mimic joints, a matrix of the tree's velocities on the independent ones: its rows
/// by Pᵀ (`rows`) and its columns by P (`columns`): B = Pᵀ B_tree P, J = J_tree P,
/// Y = Pᵀ Y_tree.
template <class Scalar, class In, class Out>
void reduceMatrix(const Model<Scalar>& model, const Eigen::MatrixBase<In>& tree_matrix, Eigen::MatrixBase<Out>& matrix,
                  bool rows, bool columns) {
  const auto& map = model.treeVelocityMap();
  matrix.setZero();
  for (Eigen::Index a = 0; a < tree_matrix.rows(); ++a) {
    const Eigen::Index row = rows ? map[a].index : a;
    const Scalar row_scale = rows ? map[a].scale : Scalar(1);
    for (Eigen::Index b = 0; b < tree_matrix.cols(); ++b) {
      const Eigen::Index column = columns ? map[b].index : b;
      matrix(row, column) += (columns ? row_scale * map[b].scale : row_scale) * tree_matrix(a, b);
    }
  }
}

/// With mimic joints: the link kinematics and centre of mass a function left in the tree's
/// workspace, copied to `data` (the links are the same; no allocation).
template <class Scalar> void copyTreeKinematics(Data<Scalar>& data) {
  const Data<Scalar>& tree = data.tree[0];
  data.rotation = tree.rotation;
  data.translation = tree.translation;
  data.world = tree.world;
  data.link_velocity = tree.link_velocity;
  data.link_acceleration = tree.link_acceleration;
  data.subtree_inertia = tree.subtree_inertia;
  data.total_mass = tree.total_mass;
  data.com = tree.com;
  data.com_velocity = tree.com_velocity;
  data.com_acceleration = tree.com_acceleration;
  data.centroidal_momentum = tree.centroidal_momentum;
}

/// What placeLinks fills besides data.rotation and data.translation.
enum Placements : unsigned {
  kLocal = 0,
  /// data.world: every frame in the world.
  kWorld = 1,
  /// data.motion_subspace: every joint's S in the world (needs kWorld).
  kSubspaces = 2 | kWorld,
};

/// The forward kinematics pass of every algorithm, i = 1..n: frame i placed in its
/// parent's frame (data.rotation[i], data.translation[i]) and, as `what` asks, in the world
/// (data.world[i]) with joint i's motion subspace there, data.motion_subspace's columns
/// idx_v..idx_v+nv: [p × a; a] for a revolute axis a through the origin p of frame i,
/// [a; 0] for a prismatic one, and for a free-flyer the trunk's six unit motions [R e_k; 0],
/// [p × R e_k; R e_k] (about the world's origin, in its axes).
template <class Scalar, class Q>
void placeLinks(const Model<Scalar>& model, Data<Scalar>& data, const Eigen::MatrixBase<Q>& q, unsigned what) {
  const auto& joints = model.jointRecords();
  data.world[0] = Placement<Scalar>();
  for (int i = 1; i <= model.jointCount(); ++i) {
    const JointRecord<Scalar>& joint = joints[i];
    placeJoint(joint, q, data.rotation[i], data.translation[i]);
    if (!(what & kWorld)) continue;
    const Placement<Scalar>& parent = data.world[joint.parent];
    Placement<Scalar>& pose = data.world[i];
    pose.rotation.noalias() = parent.rotation * data.rotation[i];
    pose.translation.noalias() = parent.rotation * data.translation[i];
    pose.translation += parent.translation;
    if ((what & kSubspaces) != kSubspaces) continue;
    auto S = data.motion_subspace.col(joint.idx_v);
    switch (joint.type) {
      case JointType::Revolute: {
        const Vector3<Scalar> axis = timesAxis(joint, pose.rotation);
        S.template head<3>() = pose.translation.cross(axis);
        S.template tail<3>() = axis;
        break;
      }
      case JointType::Prismatic:
        S.template head<3>() = timesAxis(joint, pose.rotation);
        S.template tail<3>().setZero();
        break;
      case JointType::FreeFlyer: {
        auto trunk = data.motion_subspace.template middleCols<6>(joint.idx_v);
        trunk.template topLeftCorner<3, 3>() = pose.rotation;
        trunk.template bottomLeftCorner<3, 3>().setZero();
        for (int k = 0; k < 3; ++k) trunk.col(3 + k).template head<3>() = pose.translation.cross(pose.rotation.col(k));
        trunk.template bottomRightCorner<3, 3>() = pose.rotation;
        break;
      }
    }
  }
}

}  // namespace detail
}  // namespace geardyn

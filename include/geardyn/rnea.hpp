/// @file
/// Inverse dynamics τ = ID(q, q̇, q̈) by the Newton–Euler recursion over augmented links
/// with the complete rotor coupling (Section 6, eqs 35–45), and its parts: the
/// nonlinear effects h(q, q̇), the velocity terms C(q, q̇) q̇ and gravity g(q).
#pragma once

#include "geardyn/data.hpp"
#include "geardyn/kinematics.hpp"
#include "geardyn/model.hpp"

#include <stdexcept>
#include <string>

namespace geardyn {
namespace detail {

/// The forward recursion of eqs 40–43 for link i: ω_i, ω̇_i and p̈_i − g_0 from its
/// parent's, in frame i, once data.rotation[i] and data.translation[i] are placed. A
/// free-flyer's parent is the world, at rest: ω_1 = ω, ω̇_1 = ω̇ and p̈_1 = a_v + ω × v (the
/// classical acceleration of the trunk's origin from the derivative a of its twist).
template <class Scalar, class V, class A>
void propagateMotion(const JointRecord<Scalar>& joint, Data<Scalar>& data, int i, const Eigen::MatrixBase<V>& dq,
                     const Eigen::MatrixBase<A>& ddq) {
  const Matrix3<Scalar>& R = data.rotation[i];
  const Vector3<Scalar>& r = data.translation[i];  // r_{i-1,i}, in the parent's frame
  const Vector3<Scalar>& z = joint.axis;           // z_{i-1} of the paper, seen in frame i
  const int k = joint.idx_v;
  Vector3<Scalar>& omega = data.omega[i];
  if (joint.type == JointType::FreeFlyer) {
    const Vector3<Scalar> v = dq.template segment<3>(k);
    omega = dq.template segment<3>(k + 3);
    data.domega[i] = ddq.template segment<3>(k + 3);
    data.ddp[i] = R.transpose() * data.ddp[joint.parent] + ddq.template segment<3>(k) + omega.cross(v);
    return;
  }
  const Scalar qd = dq[k], qdd = ddq[k];
  // The parent's motion, carried to the origin of frame i and seen in frame i.
  const Vector3<Scalar>& omega_parent_p = data.omega[joint.parent];
  const Vector3<Scalar> omega_parent = R.transpose() * omega_parent_p;
  const Vector3<Scalar> domega_parent = R.transpose() * data.domega[joint.parent];
  const Vector3<Scalar> ddp_carried = R.transpose() * (data.ddp[joint.parent] + data.domega[joint.parent].cross(r) +
                                                       omega_parent_p.cross(omega_parent_p.cross(r)));
  if (joint.type == JointType::Revolute) {
    omega = omega_parent + qd * z;                                          // (40)
    data.domega[i] = domega_parent + qdd * z + qd * omega_parent.cross(z);  // (42)
    data.ddp[i] = ddp_carried;                                              // (43)
  } else {
    omega = omega_parent;                                                   // (40)
    data.domega[i] = domega_parent;                                         // (42)
    data.ddp[i] = ddp_carried + qdd * z + Scalar(2) * qd * omega.cross(z);  // (43)
  }
}

/// The rotors on the general path (Model::generalRotors(): rows of several entries, and
/// rotors whose first entry does not ride), once the forward recursion has reached every
/// link: θ̇_r = γ_r · q̇ and θ̈_r = γ_r · q̈ into data.rotor_rate and data.rotor_acceleration,
/// and in the complete model each one's spin on its mount M, the last two terms of (38) with
/// θ̈_r, θ̇_r for k_r q̈, k_r q̇: μ_M += I_m,r θ̈_r z_m,r + I_m,r θ̇_r ω_M × z_m,r.
template <class Scalar, class V, class A>
GEARDYN_NOINLINE void addGeneralRotorSpins(const Model<Scalar>& model, Data<Scalar>& data,
                                           const Eigen::MatrixBase<V>& dq, const Eigen::MatrixBase<A>& ddq,
                                           RotorModel rotor_model) {
  generalRotorRates(model, dq, ddq, data);
  if (rotor_model != RotorModel::Complete) return;
  const auto& rotors = model.rotorRecords();
  for (const int r : model.generalRotors()) {
    const RotorRecord<Scalar>& rotor = rotors[r];
    data.mu[rotor.mount] += rotor.axial_inertia * (data.rotor_acceleration[r] * rotor.axis +
                                                   data.rotor_rate[r] * data.omega[rotor.mount].cross(rotor.axis));
  }
}

/// τ += Γᵀ t over the rotors on the general path, once the backward recursion is done: each
/// one's torque about its own axis, t_r = I_m,r ω̇_m,rᵀ z_m,r (the rotor term of eq 39),
/// reaches each joint j of its row as γ_rj t_r (docs/transmissions.md). By (45),
/// z_m,rᵀ ω̇_m,r = θ̈_r + z_m,rᵀ ω̇_M in the complete model (θ̇_r ω_M × z_m,r is orthogonal to
/// z_m,r), M the mount; the usual model keeps t_r = I_m,r θ̈_r.
template <class Scalar>
GEARDYN_NOINLINE void addGeneralRotorTorques(const Model<Scalar>& model, const Data<Scalar>& data,
                                             RotorModel rotor_model, VectorX<Scalar>& tau) {
  const auto& rotors = model.rotorRecords();
  const auto& entries = model.couplingEntries();
  for (const int r : model.generalRotors()) {
    const RotorRecord<Scalar>& rotor = rotors[r];
    Scalar spin_acceleration = data.rotor_acceleration[r];
    if (rotor_model == RotorModel::Complete) spin_acceleration += rotor.axis.dot(data.domega[rotor.mount]);
    const Scalar torque = rotor.axial_inertia * spin_acceleration;
    for (int e = rotor.entries_begin; e < rotor.entries_end; ++e) tau[entries[e].idx_v] += entries[e].ratio * torque;
  }
}

/// Which forces the Newton–Euler recursion includes.
enum class Forces {
  kAll,       ///< motion (q̇, q̈) and gravity: rnea, nonlinearEffects
  kMotion,    ///< motion without gravity: velocityTerms
  kGravity,   ///< gravity alone, q̇ and q̈ taken as zero and not read: gravity
};

/// The Newton–Euler recursion behind rnea, nonlinearEffects, velocityTerms and gravity,
/// writing into `tau`. Sizes are checked by the callers.
template <Forces kForces, class Scalar, class Q, class V, class A>
const VectorX<Scalar>& newtonEuler(const Model<Scalar>& model, Data<Scalar>& data, const Eigen::MatrixBase<Q>& q,
                                   const Eigen::MatrixBase<V>& dq, const Eigen::MatrixBase<A>& ddq,
                                   const Wrenches<Scalar>* external, RotorModel rotor_model, VectorX<Scalar>& tau) {
  constexpr bool kMoving = kForces != Forces::kGravity;
  const int n = model.jointCount();
  const auto& joints = model.jointRecords();
  const auto& rotors = model.rotorRecords();
  const bool spinning = kMoving && rotor_model != RotorModel::Rigid;
  const bool general = spinning && !model.generalRotors().empty();
  placeLinks(model, data, q, kLocal);

  // Initial conditions: the base at rest, gravity entering as its acceleration p̈_0 − g_0.
  data.omega[0].setZero();
  data.domega[0].setZero();
  if (kForces == Forces::kMotion) {
    data.ddp[0].setZero();
  } else {
    data.ddp[0] = -model.gravity();
  }

  // Forward recursion, i = 1..n: velocities and accelerations (eqs 40–44), and the
  // inertial wrench of augmented link i by itself.
  for (int i = 1; i <= n; ++i) {
    const JointRecord<Scalar>& joint = joints[i];
    const Vector3<Scalar>& h = joint.body.first_moment;
    const Matrix3<Scalar>& I = joint.body.rotational;
    Vector3<Scalar>& ddp = data.ddp[i];
    if constexpr (!kMoving) {
      ddp = data.rotation[i].transpose() * data.ddp[joint.parent];  // (43) at rest: gravity alone
      data.f[i] = joint.body.mass * ddp;                           // (35)
      data.mu[i] = h.cross(ddp);                                   // (38)
    } else {
      propagateMotion(joint, data, i, dq, ddq);
      const Vector3<Scalar>& omega = data.omega[i];
      const Vector3<Scalar>& domega = data.domega[i];

      // Newton (35) and Euler (38) for augmented link i alone, about the origin of frame i
      // rather than its centre of mass: with the first moment m r_C, eq 44 gives
      // m p̈_C = m p̈_i + ω̇ × m r_C + ω × (ω × m r_C), and the moment of the inertial
      // forces is Î ω̇ + ω × Î ω + m r_C × p̈_i with Î about the origin (eq 27).
      data.f[i] = joint.body.mass * ddp + domega.cross(h) + omega.cross(omega.cross(h));
      data.mu[i] = I * domega + omega.cross(I * omega) + h.cross(ddp);
      if (rotor_model == RotorModel::Complete) {
        // The spin of each of the paper's rotors j carried by link i, the last two terms of
        // (38): k_r,j q̈_j I_m,j z_m,j + k_r,j q̇_j I_m,j ω_i × z_m,j (addGeneralRotorSpins adds
        // the others').
        for (int r = joint.carried_begin; r < joint.carried_end; ++r) {
          const RotorRecord<Scalar>& rotor = rotors[r];
          if (rotor.general) continue;
          data.mu[i] +=
              rotor.spin_inertia * (ddq[rotor.idx_v] * rotor.axis + dq[rotor.idx_v] * omega.cross(rotor.axis));
        }
      }
    }
    if (external) {
      data.f[i] -= external->col(i - 1).template head<3>();
      data.mu[i] -= external->col(i - 1).template tail<3>();
    }
  }

  if (general) addGeneralRotorSpins(model, data, dq, ddq, rotor_model);

  // Backward recursion, i = n..1: children's wrenches have been added to f_i, μ_i (35, 38);
  // project on the joint's motion and add the inertial torque of the paper's rotor riding
  // on joint i (39).
  for (int i = n; i >= 1; --i) {
    const JointRecord<Scalar>& joint = joints[i];
    if (joint.type == JointType::FreeFlyer) {
      tau.template segment<3>(joint.idx_v) = data.f[i];      // the whole wrench on the trunk
      tau.template segment<3>(joint.idx_v + 3) = data.mu[i];
    } else {
      Scalar torque = joint.type == JointType::Revolute ? data.mu[i].dot(joint.axis) : data.f[i].dot(joint.axis);
      if (spinning && joint.rotor >= 0 && !rotors[joint.rotor].general) {
        // Section 4's usual model keeps only k_r,i² I_m,i q̈_i, on the diagonal of B. The
        // complete one has k_r,i I_m,i ω̇_m,iᵀ z_m,i, where by (45) z_m,iᵀ ω̇_m,i = z_m,iᵀ ω̇_M
        // + k_r,i q̈_i (the term k_r,i q̇_i ω_M × z_m,i is orthogonal to z_m,i); M is the mount.
        const RotorRecord<Scalar>& rotor = rotors[joint.rotor];
        torque += rotor.reflected_inertia * ddq[joint.idx_v];
        if (rotor_model == RotorModel::Complete) {
          torque += rotor.spin_inertia * rotor.axis.dot(data.domega[rotor.mount]);
        }
      }
      tau[joint.idx_v] = torque;
    }

    if (joint.parent > 0) {
      const Vector3<Scalar> f_in_parent = data.rotation[i] * data.f[i];
      data.f[joint.parent] += f_in_parent;
      data.mu[joint.parent] += data.rotation[i] * data.mu[i] + data.translation[i].cross(f_in_parent);
    }
  }
  if (general) addGeneralRotorTorques(model, data, rotor_model, tau);
  return tau;
}

/// With mimic joints: the recursion on Model::tree() from q_tree = P q + c, q̇_tree = P q̇ and
/// q̈_tree = P q̈, in the tree's workspace, projected as τ = Pᵀ τ_tree into data.*result
/// (docs/transmissions.md). Out of line: models without mimic joints do not pay for it.
template <Forces kForces, class Scalar, class Q, class V, class A>
GEARDYN_NOINLINE const VectorX<Scalar>& newtonEulerOnTree(const Model<Scalar>& model, Data<Scalar>& data,
                                                          const Eigen::MatrixBase<Q>& q, const Eigen::MatrixBase<V>& dq,
                                                          const Eigen::MatrixBase<A>& ddq,
                                                          const Wrenches<Scalar>* external, RotorModel rotor_model,
                                                          VectorX<Scalar> Data<Scalar>::*result) {
  Data<Scalar>& tree = data.tree[0];
  newtonEuler<kForces>(model.tree(), tree, treeConfiguration(model, data, q), treeVelocity(model, dq, data.tree_v),
                       treeVelocity(model, ddq, data.tree_a), external, rotor_model, tree.*result);
  return reduceForces(model, tree.*result, data.*result);
}

template <class Scalar> void checkWrenches(const Model<Scalar>& model, const Wrenches<Scalar>& external, const char* function) {
  if (external.cols() != model.jointCount()) {
    throw std::invalid_argument(std::string(function) + ": external wrenches have " + std::to_string(external.cols()) +
                                " columns, expected " + std::to_string(model.jointCount()) + " (one per link)");
  }
}

}  // namespace detail

/// Inverse dynamics: the joint-side generalised forces τ (friction excluded) for which
/// the manipulator moves with q̈ at (q, q̇), under model.gravity(). Newton–Euler over
/// augmented links (eqs 35–45), O(n), no heap allocation for float and double. With a
/// floating base, τ's first six entries are the wrench [f; n] the trunk needs, in its frame.
/// @param rotor_model which rotor dynamics to include (default: the complete model).
/// @return data.tau, valid until the next call with this data.
/// @throws std::invalid_argument if a size does not match the model, naming the argument.
template <class Scalar, class Q, class V, class A>
const VectorX<Scalar>& rnea(const Model<Scalar>& model, Data<Scalar>& data, const Eigen::MatrixBase<Q>& q,
                            const Eigen::MatrixBase<V>& dq, const Eigen::MatrixBase<A>& ddq,
                            RotorModel rotor_model = RotorModel::Complete) {
  detail::checkMotion(model, data, q, dq, ddq, "rnea");
  const Wrenches<Scalar>* none = nullptr;
  if (model.hasMimicJoints()) {
    return detail::newtonEulerOnTree<detail::Forces::kAll>(model, data, q, dq, ddq, none, rotor_model,
                                                           &Data<Scalar>::tau);
  }
  return detail::newtonEuler<detail::Forces::kAll>(model, data, q, dq, ddq, none, rotor_model, data.tau);
}

/// Inverse dynamics as above, with external wrenches acting on the links (column i-1:
/// force and moment on link i, about the origin of frame i, in frame i).
template <class Scalar, class Q, class V, class A>
const VectorX<Scalar>& rnea(const Model<Scalar>& model, Data<Scalar>& data, const Eigen::MatrixBase<Q>& q,
                            const Eigen::MatrixBase<V>& dq, const Eigen::MatrixBase<A>& ddq,
                            const Wrenches<typename detail::NonDeduced<Scalar>::type>& external,
                            RotorModel rotor_model = RotorModel::Complete) {
  detail::checkMotion(model, data, q, dq, ddq, "rnea");
  detail::checkWrenches(model, external, "rnea");
  if (model.hasMimicJoints()) {
    return detail::newtonEulerOnTree<detail::Forces::kAll>(model, data, q, dq, ddq, &external, rotor_model,
                                                           &Data<Scalar>::tau);
  }
  return detail::newtonEuler<detail::Forces::kAll>(model, data, q, dq, ddq, &external, rotor_model, data.tau);
}

/// h(q, q̇) = C(q, q̇) q̇ + g(q): the velocity and gravity terms of eq 19, i.e. rnea with
/// q̈ = 0. O(n), no heap allocation.
/// @return data.nle.
template <class Scalar, class Q, class V>
const VectorX<Scalar>& nonlinearEffects(const Model<Scalar>& model, Data<Scalar>& data, const Eigen::MatrixBase<Q>& q,
                                        const Eigen::MatrixBase<V>& dq, RotorModel rotor_model = RotorModel::Complete) {
  const auto zero = VectorX<Scalar>::Zero(model.nv());
  detail::checkMotion(model, data, q, dq, zero, "nonlinearEffects");
  const Wrenches<Scalar>* none = nullptr;
  if (model.hasMimicJoints()) {
    return detail::newtonEulerOnTree<detail::Forces::kAll>(model, data, q, dq, zero, none, rotor_model,
                                                           &Data<Scalar>::nle);
  }
  return detail::newtonEuler<detail::Forces::kAll>(model, data, q, dq, zero, none, rotor_model, data.nle);
}

/// C(q, q̇) q̇: the velocity terms of eq 19 alone (Coriolis, centrifugal and, in the
/// complete model, the rotors' gyroscopic terms), without gravity: rnea with q̈ = 0 and
/// g_0 = 0. O(n), no heap allocation.
/// @return data.velocity_terms.
template <class Scalar, class Q, class V>
const VectorX<Scalar>& velocityTerms(const Model<Scalar>& model, Data<Scalar>& data, const Eigen::MatrixBase<Q>& q,
                                     const Eigen::MatrixBase<V>& dq, RotorModel rotor_model = RotorModel::Complete) {
  const auto zero = VectorX<Scalar>::Zero(model.nv());
  detail::checkMotion(model, data, q, dq, zero, "velocityTerms");
  const Wrenches<Scalar>* none = nullptr;
  if (model.hasMimicJoints()) {
    return detail::newtonEulerOnTree<detail::Forces::kMotion>(model, data, q, dq, zero, none, rotor_model,
                                                              &Data<Scalar>::velocity_terms);
  }
  return detail::newtonEuler<detail::Forces::kMotion>(model, data, q, dq, zero, none, rotor_model, data.velocity_terms);
}

/// g(q) of eq 18: the generalised forces that hold the manipulator at rest at q. A
/// Newton–Euler pass without velocities (about a third of rnea's work); the rotors do
/// not enter it (eq 24). @return data.g.
template <class Scalar, class Q>
const VectorX<Scalar>& gravity(const Model<Scalar>& model, Data<Scalar>& data, const Eigen::MatrixBase<Q>& q) {
  detail::checkData(model, data, "gravity");
  detail::checkConfiguration(model, q, "gravity");
  const auto zero = VectorX<Scalar>::Zero(model.nv());
  const Wrenches<Scalar>* none = nullptr;
  if (model.hasMimicJoints()) {
    return detail::newtonEulerOnTree<detail::Forces::kGravity>(model, data, q, zero, zero, none, RotorModel::Rigid,
                                                               &Data<Scalar>::g);
  }
  return detail::newtonEuler<detail::Forces::kGravity>(model, data, q, zero, zero, none, RotorModel::Rigid, data.g);
}

}  // namespace geardyn

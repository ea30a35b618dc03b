/// @file
/// The Lagrange quantities of eqs 13–19 by recursions over augmented links: the inertia
/// matrix B(q) (composite rigid bodies plus rotor spin), forward dynamics by B and its
/// Cholesky factor, and the kinetic and potential energies.
#pragma once

#include "geardyn/data.hpp"
#include "geardyn/kinematics.hpp"
#include "geardyn/model.hpp"
#include "geardyn/rnea.hpp"

namespace geardyn {
namespace detail {

/// Solves B x = b in place of b, overwriting `factor` (holding B) with B's Cholesky factor
/// L (lower triangle; B = L Lᵀ). Written out rather than Eigen::LLT, whose blocked
/// algorithm allocates scratch above a few dozen rows. @throws std::invalid_argument if B
/// is not positive definite.
template <class Scalar> void solveByCholesky(MatrixX<Scalar>& factor, VectorX<Scalar>& b) {
  using std::sqrt;
  const Eigen::Index n = factor.rows();
  // Left-looking, column by column: L(j:n, j) = (B(j:n, j) − L(j:n, 0:j) L(j, 0:j)ᵀ) / L(j, j).
  for (Eigen::Index j = 0; j < n; ++j) {
    auto column = factor.col(j).tail(n - j);
    column.noalias() -= factor.block(j, 0, n - j, j) * factor.row(j).head(j).transpose();
    const Scalar pivot = column[0];
    if (!(detail::plainValue(pivot) > 0)) {
      throw std::invalid_argument("forwardDynamics: the mass matrix is not positive definite (pivot " +
                                  std::to_string(j + 1) + ")");
    }
    column /= sqrt(pivot);
  }
  factor.template triangularView<Eigen::Lower>().solveInPlace(b);
  factor.template triangularView<Eigen::Lower>().transpose().solveInPlace(b);
}

/// The spin terms of B that do not ride on a joint's column pass: for each rotor r, every
/// entry of its row but a riding first one, B += I_m,r (γ_r γ_rᵀ + γ_r a_rᵀ + a_r γ_rᵀ) over
/// those entries, a_r = J_ω,Mᵀ z_m,r (Complete only) over the columns of the mount M and its
/// ancestors (docs/transmissions.md). O(Σ_r |row_r| depth(M)); nothing for one-entry rows
/// on joints without a second rotor (the rotors off Model::generalRotors()).
template <class Scalar>
GEARDYN_NOINLINE void addUnriddenSpins(const Model<Scalar>& model, Data<Scalar>& data, RotorModel rotor_model) {
  const auto& joints = model.jointRecords();
  const auto& entries = model.couplingEntries();
  MatrixX<Scalar>& B = data.mass_matrix;
  const Matrix6X<Scalar>& S = data.motion_subspace;
  for (const int r : model.generalRotors()) {
    const RotorRecord<Scalar>& rotor = model.rotorRecords()[r];
    const int begin = rotor.entries_begin + (rotor.rides ? 1 : 0);
    for (int e = begin; e < rotor.entries_end; ++e) {
      const CouplingEntry<Scalar>& entry = entries[e];
      // γ_e γ_f I_m with every entry f, the riding first one both ways.
      for (int f = rotor.entries_begin; f < rotor.entries_end; ++f) {
        const Scalar product = rotor.axial_inertia * entry.ratio * entries[f].ratio;
        B(entry.idx_v, entries[f].idx_v) += product;
        if (f < begin) B(entries[f].idx_v, entry.idx_v) += product;
      }
    }
    if (rotor_model != RotorModel::Complete || rotor.mount == 0) continue;
    const Vector3<Scalar> spin_axis = rotor.axial_inertia * (data.world[rotor.mount].rotation * rotor.axis);
    forEachAncestorRun(joints, rotor.mount, [&](int run_begin, int length) {
      for (int c = run_begin; c < run_begin + length; ++c) {
        const Scalar along = spin_axis.dot(S.col(c).template tail<3>());
        for (int e = begin; e < rotor.entries_end; ++e) {
          B(entries[e].idx_v, c) += entries[e].ratio * along;
          B(c, entries[e].idx_v) += entries[e].ratio * along;
        }
      }
    });
  }
}

template <class Scalar, class Q>
const MatrixX<Scalar>& massMatrixOnTree(const Model<Scalar>& model, Data<Scalar>& data, const Eigen::MatrixBase<Q>& q,
                                        RotorModel rotor_model);

}  // namespace detail

/// B(q), the inertia matrix of eqs 13–14, of the chosen rotor model: the composite
/// rigid-body algorithm over augmented links (rotors locked to their carriers), plus the
/// rotor spin of eq 23, ½ I_m,r θ̇_r² + I_m,r θ̇_r z_m,rᵀ ω_M with θ̇_r = γ_r · q̇: I_m,r γ_r γ_rᵀ
/// (k_r² I_m on the diagonal for a one-entry row) and, in the complete model only,
/// I_m,r (γ_r a_rᵀ + a_r γ_rᵀ), a_r = J_Mᵀ z_m,r with J_M the angular Jacobian of the mount M
/// (eq 14's rotor angular Jacobian; docs/transmissions.md). O(n d) for a tree of depth d,
/// plus O(|row| d) per further coupling entry; no heap allocation.
/// @return data.mass_matrix (nv × nv, both triangles).
template <class Scalar, class Q>
const MatrixX<Scalar>& massMatrix(const Model<Scalar>& model, Data<Scalar>& data, const Eigen::MatrixBase<Q>& q,
                                  RotorModel rotor_model = RotorModel::Complete) {
  const int n = model.jointCount();
  detail::checkData(model, data, "massMatrix");
  detail::checkConfiguration(model, q, "massMatrix");
  if (model.hasMimicJoints()) return detail::massMatrixOnTree(model, data, q, rotor_model);
  const auto& joints = model.jointRecords();
  const auto& rotors = model.rotorRecords();
  MatrixX<Scalar>& B = data.mass_matrix;
  const Matrix6X<Scalar>& S = data.motion_subspace;
  detail::placeLinks(model, data, q, detail::kSubspaces);

  for (int i = 1; i <= n; ++i) data.composite[i] = joints[i].body;
  for (int i = n; i >= 1; --i) {
    const detail::JointRecord<Scalar>& joint = joints[i];
    const spatial::Inertia<Scalar>& composite = data.composite[i];
    const int column = joint.idx_v;
    if (joint.type == JointType::FreeFlyer) {
      // The root: its block is the whole robot's inertia in the trunk's frame.
      B.template block<6, 6>(column, column) = composite.matrix();
      continue;
    }
    // The momentum of the subtree of i moving with q̇_i = 1, in frame i about its origin,
    // then in the world about its origin: the same for every ancestor j, whose B_ij is
    // S_jᵀ times it.
    const Placement<Scalar>& pose = data.world[i];
    Vector6<Scalar> momentum =
        spatial::forceToParent(pose.rotation, pose.translation, detail::unitMomentum(joint, composite));
    // In the complete model the spin momentum k_r I_m z_m of the rotor riding on joint i
    // (first entry k_r = γ_ri) joins the moment from its mount M on: B_il = k_r I_m z_mᵀ
    // J_M,l for each column l that turns M (eq 23).
    const detail::RotorRecord<Scalar>* rotor = joint.rotor >= 0 ? &rotors[joint.rotor] : nullptr;
    const bool spin = rotor_model == RotorModel::Complete && rotor && rotor->mount > 0;
    bool spin_added = false;
    // The ancestors of i come in runs of consecutive joints, each the parent of the next
    // (a chain is one run): the entries of a run [first, last] are S_runᵀ momentum. A run
    // starts at the mount, where the spin joins.
    for (int last = i; last > 0;) {
      if (spin && last == rotor->mount) {
        momentum.template tail<3>() += rotor->spin_inertia * (data.world[last].rotation * rotor->axis);
        spin_added = true;
      }
      int first = joints[last].run_first;
      if (spin && first <= rotor->mount && rotor->mount < last) first = rotor->mount + 1;
      const int begin = joints[first].idx_v, length = joints[last].idx_v + joints[last].nv - begin;
      auto entries = B.col(column).segment(begin, length);
      entries.noalias() = S.middleCols(begin, length).transpose().lazyProduct(momentum);
      B.row(column).segment(begin, length) = entries.transpose();
      // The joints between λ(first) and first are on other branches than i: they share no
      // body with it.
      const int parent = joints[first].parent;
      const int gap_begin = parent > 0 ? joints[parent].idx_v + joints[parent].nv : 0;
      if (begin > gap_begin) {
        B.col(column).segment(gap_begin, begin - gap_begin).setZero();
        B.row(column).segment(gap_begin, begin - gap_begin).setZero();
      }
      last = parent;
    }
    if (rotor && rotor_model != RotorModel::Rigid) {
      B(column, column) += rotor->reflected_inertia;  // ½ k_r,i² I_m,i q̇_i² (eq 23)
      // A rotor on its own link: ω_M holds q̇_i z_i, so its self term counts twice.
      if (spin && rotor->mount == i && joint.type == JointType::Revolute) {
        B(column, column) += rotor->spin_inertia * rotor->axis.dot(joint.axis);
      }
    }
    // A mount off the path of i to the base (a descendant, another branch): z_m carried
    // from the mount towards the base, coupling each column l on the way (B_il, B_li).
    if (spin && !spin_added) {
      const Vector3<Scalar> spin_momentum = rotor->spin_inertia * (data.world[rotor->mount].rotation * rotor->axis);
      for (int l = rotor->mount; l > 0; l = joints[l].parent) {
        for (int c = joints[l].idx_v; c < joints[l].idx_v + joints[l].nv; ++c) {
          const Scalar coupling = spin_momentum.dot(S.col(c).template tail<3>());
          B(column, c) += coupling;
          B(c, column) += coupling;
        }
      }
    }
    // Add the subtree of i to its parent's composite body, about the parent's origin.
    if (joint.parent > 0) data.composite[joint.parent] += composite.toParent(data.rotation[i], data.translation[i]);
  }
  if (rotor_model != RotorModel::Rigid && !model.generalRotors().empty()) detail::addUnriddenSpins(model, data, rotor_model);
  return B;
}

namespace detail {
/// With mimic joints: B = Pᵀ B_tree P from the tree's workspace (docs/transmissions.md).
/// Out of line: models without mimic joints do not pay for it.
template <class Scalar, class Q>
GEARDYN_NOINLINE const MatrixX<Scalar>& massMatrixOnTree(const Model<Scalar>& model, Data<Scalar>& data,
                                                         const Eigen::MatrixBase<Q>& q, RotorModel rotor_model) {
  massMatrix(model.tree(), data.tree[0], treeConfiguration(model, data, q), rotor_model);
  reduceMatrix(model, data.tree[0].mass_matrix, data.mass_matrix, true, true);
  return data.mass_matrix;
}
}  // namespace detail

/// Forward dynamics q̈ = B(q)⁻¹ (τ − h(q, q̇)) of eq 19, with B from massMatrix, h from
/// nonlinearEffects and B's Cholesky factor (data.mass_matrix_factor). O(n³) for the
/// factorisation; no heap allocation for float and double.
/// @return data.ddq.
template <class Scalar, class Q, class V, class T>
const VectorX<Scalar>& forwardDynamics(const Model<Scalar>& model, Data<Scalar>& data, const Eigen::MatrixBase<Q>& q,
                                       const Eigen::MatrixBase<V>& dq, const Eigen::MatrixBase<T>& tau,
                                       RotorModel rotor_model = RotorModel::Complete) {
  detail::checkVector<Scalar>(tau, model.nv(), "forwardDynamics", "tau");
  data.ddq = tau - nonlinearEffects(model, data, q, dq, rotor_model);
  data.mass_matrix_factor = massMatrix(model, data, q, rotor_model);
  detail::solveByCholesky(data.mass_matrix_factor, data.ddq);
  return data.ddq;
}

/// T(q, q̇) = ½ q̇ᵀ B(q) q̇ (eq 13) by eq 23 link by link: the augmented links' rigid
/// motion plus, per rotor, the spin terms of the chosen model with θ̇_r = γ_r · q̇ (complete:
/// ½ I_m θ̇_r² + I_m θ̇_r z_mᵀ ω_M; approximate: ½ I_m θ̇_r²; rigid: none). O(n).
template <class Scalar, class Q, class V>
Scalar kineticEnergy(const Model<Scalar>& model, Data<Scalar>& data, const Eigen::MatrixBase<Q>& q,
                     const Eigen::MatrixBase<V>& dq, RotorModel rotor_model = RotorModel::Complete) {
  const int n = model.jointCount();
  detail::checkData(model, data, "kineticEnergy");
  detail::checkConfiguration(model, q, "kineticEnergy");
  detail::checkVector<Scalar>(dq, model.nv(), "kineticEnergy", "dq");
  if (model.hasMimicJoints()) {
    return kineticEnergy(model.tree(), data.tree[0], detail::treeConfiguration(model, data, q),
                         detail::treeVelocity(model, dq, data.tree_v), rotor_model);
  }
  detail::placeLinks(model, data, q, detail::kLocal);
  const auto& joints = model.jointRecords();
  data.omega[0].setZero();
  data.velocity[0].setZero();
  Scalar energy(0);
  for (int i = 1; i <= n; ++i) {
    const detail::JointRecord<Scalar>& joint = joints[i];
    const Matrix3<Scalar>& R = data.rotation[i];
    const Vector3<Scalar>& omega_parent = data.omega[joint.parent];
    data.omega[i] = R.transpose() * omega_parent;                                                    // (40)
    data.velocity[i] = R.transpose() * (data.velocity[joint.parent] + omega_parent.cross(data.translation[i]));  // (41)
    switch (joint.type) {
      case JointType::Revolute: data.omega[i] += dq[joint.idx_v] * joint.axis; break;
      case JointType::Prismatic: data.velocity[i] += dq[joint.idx_v] * joint.axis; break;
      case JointType::FreeFlyer:
        data.velocity[i] += dq.template segment<3>(joint.idx_v);
        data.omega[i] += dq.template segment<3>(joint.idx_v + 3);
        break;
    }
    const Vector3<Scalar>& omega = data.omega[i];
    const Vector3<Scalar>& v = data.velocity[i];
    // Eq 23's first two terms about the origin of frame i (eq 25).
    energy += Scalar(0.5) * joint.body.mass * v.squaredNorm() + v.dot(omega.cross(joint.body.first_moment)) +
              Scalar(0.5) * omega.dot(joint.body.rotational * omega);
  }
  if (rotor_model == RotorModel::Rigid) return energy;
  detail::rotorRates(model, dq, data.rotor_rate);
  const auto& rotors = model.rotorRecords();
  for (int r = 0; r < static_cast<int>(rotors.size()); ++r) {
    const Scalar spin = rotors[r].axial_inertia * data.rotor_rate[r];
    energy += Scalar(0.5) * spin * data.rotor_rate[r];                                           // (23), third term
    if (rotor_model == RotorModel::Complete) energy += spin * rotors[r].axis.dot(data.omega[rotors[r].mount]);  // fourth
  }
  return energy;
}

/// U(q) = −Σ m g_0ᵀ p_C over the augmented links and the rotor bodies on the base (eqs
/// 15, 24): zero with every centre of mass at the base origin. O(n).
template <class Scalar, class Q>
Scalar potentialEnergy(const Model<Scalar>& model, Data<Scalar>& data, const Eigen::MatrixBase<Q>& q) {
  detail::checkData(model, data, "potentialEnergy");
  detail::checkConfiguration(model, q, "potentialEnergy");
  if (model.hasMimicJoints()) return potentialEnergy(model.tree(), data.tree[0], detail::treeConfiguration(model, data, q));
  detail::placeLinks(model, data, q, detail::kWorld);
  const Vector3<Scalar>& g = model.gravity();
  Scalar energy(0);
  for (int r : model.rotorsCarriedBy(0)) {
    const Rotor<Scalar>& rotor = model.rotors()[r];
    if (!rotor.rigid_body_in_mount_inertial) energy -= rotor.mass * g.dot(*rotor.center);
  }
  const auto& joints = model.jointRecords();
  for (int i = 1; i <= model.jointCount(); ++i) {
    const Placement<Scalar>& pose = data.world[i];
    energy -= g.dot(joints[i].body.mass * pose.translation + pose.rotation * joints[i].body.first_moment);
  }
  return energy;
}

}  // namespace geardyn

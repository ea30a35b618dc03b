/// @file
/// The Lagrange quantities of eqs 13–19 by recursions over augmented links: the inertia
/// matrix B(q) (composite rigid bodies plus rotor spin), forward dynamics by B and its
/// Cholesky factor, and the kinetic and potential energies.
#pragma once

#include "geardyn/data.hpp"
#include "geardyn/model.hpp"
#include "geardyn/rnea.hpp"

namespace geardyn {
namespace detail {

/// Joint placements at q: data.rotation[i], data.translation[i] (as rnea computes them).
template <class Scalar, class Q> void placeJoints(const Model<Scalar>& model, Data<Scalar>& data, const Eigen::MatrixBase<Q>& q) {
  const auto& joints = model.jointRecords();
  for (int i = 1; i <= model.dof(); ++i) {
    const JointRecord<Scalar>& joint = joints[i];
    data.rotation[i] = jointRotation(joint, Scalar(q[i - 1]));
    data.translation[i] = jointTranslation(joint, Scalar(q[i - 1]));
  }
}

/// Solves B x = b in place of b, overwriting `factor` with B's Cholesky factor L (lower
/// triangle; B = L Lᵀ). Written out rather than Eigen::LLT, whose blocked algorithm
/// allocates scratch above a few dozen rows. @throws std::invalid_argument if B is not
/// positive definite.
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

/// R S Rᵀ for a symmetric S, from T = S Rᵀ: the six entries R_aᵀ T_b on and above the
/// diagonal (R_a row a of R, T_b column b of T), mirrored: 45 multiplications, not 54.
template <class Scalar> Matrix3<Scalar> rotateSymmetric(const Matrix3<Scalar>& R, const Matrix3<Scalar>& S) {
  Matrix3<Scalar> T;
  T.noalias() = S * R.transpose();
  Matrix3<Scalar> rotated;
  rotated(0, 0) = R.row(0).dot(T.col(0));
  rotated(1, 1) = R.row(1).dot(T.col(1));
  rotated(2, 2) = R.row(2).dot(T.col(2));
  rotated(0, 1) = rotated(1, 0) = R.row(0).dot(T.col(1));
  rotated(0, 2) = rotated(2, 0) = R.row(0).dot(T.col(2));
  rotated(1, 2) = rotated(2, 1) = R.row(1).dot(T.col(2));
  return rotated;
}

/// M times joint i's axis: for an axis along e_k, ± column k of M.
template <class Scalar> Vector3<Scalar> timesAxis(const JointRecord<Scalar>& joint, const Matrix3<Scalar>& M) {
  if (joint.axis_kind == AxisKind::General) return M * joint.axis;
  return joint.axis_sign * M.col(static_cast<int>(joint.axis_kind));
}

/// Frame i in the base frame, data.world[i], and joint i's motion at unit rate there,
/// data.motion_subspace.col(i) = S_i = [a_i; p_i × a_i] for a revolute axis a_i through the
/// origin p_i of frame i, [0; a_i] for a prismatic one (Plücker coordinates about the base
/// origin), once data.rotation[i], data.translation[i] and data.world[λ(i)] are placed.
template <class Scalar> void placeInBase(const JointRecord<Scalar>& joint, Data<Scalar>& data, int i) {
  const Placement<Scalar>& parent_pose = data.world[joint.parent];
  Placement<Scalar>& pose = data.world[i];
  pose.rotation.noalias() = parent_pose.rotation * data.rotation[i];
  pose.translation.noalias() = parent_pose.rotation * data.translation[i];
  pose.translation += parent_pose.translation;
  const Vector3<Scalar> axis = timesAxis(joint, pose.rotation);
  auto S = data.motion_subspace.col(i);
  if (joint.type == JointType::Revolute) {
    S.template head<3>() = axis;
    S.template tail<3>() = pose.translation.cross(axis);
  } else {
    S.template head<3>().setZero();
    S.template tail<3>() = axis;
  }
}

}  // namespace detail

/// B(q), the inertia matrix of eqs 13–14, of the chosen rotor model: the composite
/// rigid-body algorithm over augmented links (rotors locked to their carriers), plus the
/// rotor spin of eq 23, ½ k_r,j² I_m,j q̇_j² + k_r,j q̇_j I_m,j z_m,jᵀ ω_M: k_r,j² I_m,j on the
/// diagonal and, in the complete model only, k_r,j I_m,j z_m,jᵀ z_l in row j, column l for
/// every revolute joint l that turns the mount M (eq 14's rotor angular Jacobian). O(n d)
/// for a tree of depth d, no heap allocation.
/// @return data.mass_matrix (both triangles).
template <class Scalar, class Q>
const MatrixX<Scalar>& massMatrix(const Model<Scalar>& model, Data<Scalar>& data, const Eigen::MatrixBase<Q>& q,
                                  RotorModel rotor_model = RotorModel::Complete) {
  const int n = model.dof();
  detail::checkData(model, data, "massMatrix");
  detail::checkVector<Scalar>(q, n, "massMatrix", "q");
  const auto& joints = model.jointRecords();
  MatrixX<Scalar>& B = data.mass_matrix;
  data.world[0] = Placement<Scalar>();

  // Forward, i = 1..n: placement of frame i in its parent's frame and in the base frame,
  // and joint i's motion at unit rate in the base frame, S_i = [a_i; p_i × a_i] for a
  // revolute axis a_i through the origin p_i of frame i, [0; a_i] for a prismatic one
  // (Plücker coordinates about the base origin, as in coriolis.hpp).
  for (int i = 1; i <= n; ++i) {
    const detail::JointRecord<Scalar>& joint = joints[i];
    data.rotation[i] = detail::jointRotation(joint, Scalar(q[i - 1]));
    data.translation[i] = detail::jointTranslation(joint, Scalar(q[i - 1]));
    detail::placeInBase(joint, data, i);
  }

  for (int i = 1; i <= n; ++i) {
    data.composite_mass[i] = joints[i].mass;
    data.composite_first_moment[i] = joints[i].first_moment;
    data.composite_inertia[i] = joints[i].inertia_origin;
  }
  for (int i = n; i >= 1; --i) {
    const detail::JointRecord<Scalar>& joint = joints[i];
    const Placement<Scalar>& pose = data.world[i];
    const Scalar& m = data.composite_mass[i];
    const Vector3<Scalar>& h = data.composite_first_moment[i];
    const Matrix3<Scalar>& I = data.composite_inertia[i];
    // The momentum of the subtree of i moving with q̇_i = 1, in frame i about its origin
    // (f, n), then in the base frame about the base origin: the wrench [n_O; f_O], the same
    // for every ancestor j, whose B_ij is S_jᵀ [n_O; f_O].
    Vector3<Scalar> f, n_moment;
    if (joint.type == JointType::Revolute) {
      f = joint.axis.cross(h);
      n_moment = detail::timesAxis(joint, I);
    } else {
      f = m * joint.axis;
      n_moment = h.cross(joint.axis);
    }
    Eigen::Matrix<Scalar, 6, 1> momentum;
    momentum.template tail<3>().noalias() = pose.rotation * f;
    momentum.template head<3>().noalias() = pose.rotation * n_moment;
    momentum.template head<3>() += pose.translation.cross(momentum.template tail<3>());
    // In the complete model rotor i's spin momentum k_r,i I_m,i z_m joins the moment from
    // its mount M on: B_il = k_r,i I_m,i z_mᵀ z_l for each revolute l that turns M (eq 23).
    const bool spin = rotor_model == RotorModel::Complete && joint.rotor_mount > 0;
    bool spin_added = false;
    // The ancestors of i come in runs of consecutive joints, each the parent of the next
    // (a chain is one run): the entries of a run [first, last] are S_runᵀ [n_O; f_O]. A run
    // starts at the mount, where the spin joins.
    for (int last = i; last > 0;) {
      if (spin && last == joint.rotor_mount) {
        momentum.template head<3>() += joint.spin_inertia * (data.world[last].rotation * joint.rotor_axis);
        spin_added = true;
      }
      int first = last;
      while (first > 1 && joints[first].parent == first - 1 && !(spin && first - 1 == joint.rotor_mount)) --first;
      const int length = last - first + 1;
      auto column = B.col(i - 1).segment(first - 1, length);
      column.noalias() = data.motion_subspace.middleCols(first, length).transpose().lazyProduct(momentum);
      B.row(i - 1).segment(first - 1, length) = column.transpose();
      // Joints λ(first) + 1 .. first − 1 are on other branches than i: they share no body with it.
      const int parent = joints[first].parent;
      if (first - 1 > parent) {
        B.col(i - 1).segment(parent, first - 1 - parent).setZero();
        B.row(i - 1).segment(parent, first - 1 - parent).setZero();
      }
      last = parent;
    }
    if (rotor_model != RotorModel::Rigid && joint.rotor_mount >= 0) {
      B(i - 1, i - 1) += joint.reflected_inertia;  // ½ k_r,i² I_m,i q̇_i² (eq 23)
      // A rotor on its own link: ω_M holds q̇_i z_i, so its self term counts twice.
      if (spin && joint.rotor_mount == i && joint.type == JointType::Revolute) {
        B(i - 1, i - 1) += joint.spin_inertia * joint.rotor_axis.dot(joint.axis);
      }
    }
    // A mount off the path of i to the base (a descendant, another branch): z_m carried
    // from the mount towards the base, coupling each revolute l on the way (B_il, B_li).
    if (spin && !spin_added) {
      const Vector3<Scalar> spin_momentum =
          joint.spin_inertia * (data.world[joint.rotor_mount].rotation * joint.rotor_axis);
      for (int l = joint.rotor_mount; l > 0; l = joints[l].parent) {
        const Scalar coupling = spin_momentum.dot(data.motion_subspace.col(l).template head<3>());
        B(i - 1, l - 1) += coupling;
        B(l - 1, i - 1) += coupling;
      }
    }
    // Add the subtree of i to its parent's composite body, about the parent's origin, with
    // v = m r / 2 + R h: h' = m r + R h, I' = R I Rᵀ + 2 (rᵀv) 1 − r vᵀ − v rᵀ.
    if (joint.parent > 0) {
      const Matrix3<Scalar>& R = data.rotation[i];
      const Vector3<Scalar>& r = data.translation[i];
      const Vector3<Scalar> Rh = R * h;
      const Vector3<Scalar> v = (Scalar(0.5) * m) * r + Rh;
      data.composite_mass[joint.parent] += m;
      data.composite_first_moment[joint.parent] += m * r + Rh;
      Matrix3<Scalar> shifted = detail::rotateSymmetric(R, I);
      const Matrix3<Scalar> rv = r * v.transpose();
      shifted -= rv + rv.transpose();
      shifted.diagonal().array() += Scalar(2) * r.dot(v);
      data.composite_inertia[joint.parent] += shifted;
    }
  }
  return B;
}

/// Forward dynamics q̈ = B(q)⁻¹ (τ − h(q, q̇)) of eq 19, with B from massMatrix, h from
/// nonlinearEffects and B's Cholesky factor. O(n³) for the factorisation; no heap
/// allocation for float and double. data.mass_matrix holds the Cholesky factor L
/// (lower triangle) afterwards, not B.
/// @return data.ddq.
template <class Scalar, class Q, class V, class T>
const VectorX<Scalar>& forwardDynamics(const Model<Scalar>& model, Data<Scalar>& data, const Eigen::MatrixBase<Q>& q,
                                       const Eigen::MatrixBase<V>& dq, const Eigen::MatrixBase<T>& tau,
                                       RotorModel rotor_model = RotorModel::Complete) {
  detail::checkVector<Scalar>(tau, model.dof(), "forwardDynamics", "tau");
  data.ddq = tau - nonlinearEffects(model, data, q, dq, rotor_model);
  massMatrix(model, data, q, rotor_model);
  detail::solveByCholesky(data.mass_matrix, data.ddq);
  return data.ddq;
}

/// T(q, q̇) = ½ q̇ᵀ B(q) q̇ (eq 13) by eq 23 link by link: the augmented links' rigid
/// motion plus, per rotor, the spin terms of the chosen model (complete:
/// ½ k² I_m q̇² + k q̇ I_m z_mᵀ ω_M; approximate: ½ k² I_m q̇²; rigid: none). O(n).
template <class Scalar, class Q, class V>
Scalar kineticEnergy(const Model<Scalar>& model, Data<Scalar>& data, const Eigen::MatrixBase<Q>& q,
                     const Eigen::MatrixBase<V>& dq, RotorModel rotor_model = RotorModel::Complete) {
  const int n = model.dof();
  detail::checkData(model, data, "kineticEnergy");
  detail::checkVector<Scalar>(q, n, "kineticEnergy", "q");
  detail::checkVector<Scalar>(dq, n, "kineticEnergy", "dq");
  detail::placeJoints(model, data, q);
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
    if (joint.type == JointType::Revolute) {
      data.omega[i] += dq[i - 1] * joint.axis;
    } else {
      data.velocity[i] += dq[i - 1] * joint.axis;
    }
    const Vector3<Scalar>& omega = data.omega[i];
    const Vector3<Scalar>& v = data.velocity[i];
    // Eq 23's first two terms about the origin of frame i (eq 25).
    energy += Scalar(0.5) * joint.mass * v.squaredNorm() + v.dot(omega.cross(joint.first_moment)) +
              Scalar(0.5) * omega.dot(joint.inertia_origin * omega);
  }
  if (rotor_model == RotorModel::Rigid) return energy;
  for (int j = 1; j <= n; ++j) {
    const detail::JointRecord<Scalar>& joint = joints[j];
    if (joint.rotor_mount < 0) continue;
    energy += Scalar(0.5) * joint.reflected_inertia * dq[j - 1] * dq[j - 1];                       // (23), third term
    if (rotor_model == RotorModel::Complete) {
      energy += joint.spin_inertia * dq[j - 1] * joint.rotor_axis.dot(data.omega[joint.rotor_mount]);  // (23), fourth
    }
  }
  return energy;
}

/// U(q) = −Σ m g_0ᵀ p_C over the augmented links and the rotor bodies on the base (eqs
/// 15, 24): zero with every centre of mass at the base origin. O(n).
template <class Scalar, class Q>
Scalar potentialEnergy(const Model<Scalar>& model, Data<Scalar>& data, const Eigen::MatrixBase<Q>& q) {
  detail::checkData(model, data, "potentialEnergy");
  detail::checkVector<Scalar>(q, model.dof(), "potentialEnergy", "q");
  detail::placeJoints(model, data, q);
  const auto& joints = model.jointRecords();
  const Vector3<Scalar>& g = model.gravity();
  Scalar energy(0);
  for (int j : model.rotorsCarriedBy(0)) {
    const Rotor<Scalar>& rotor = *model.rotor(j);
    if (!rotor.rigid_body_in_mount_inertial) energy -= rotor.mass * g.dot(*rotor.center);
  }
  data.world[0] = Placement<Scalar>();
  for (int i = 1; i <= model.dof(); ++i) {
    const detail::JointRecord<Scalar>& joint = joints[i];
    Placement<Scalar> local;
    local.rotation = data.rotation[i];
    local.translation = data.translation[i];
    data.world[i] = data.world[joint.parent] * local;
    energy -= g.dot(joint.mass * data.world[i].translation + data.world[i].rotation * joint.first_moment);
  }
  return energy;
}

}  // namespace geardyn

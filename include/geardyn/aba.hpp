/// @file
/// Forward dynamics q̈ = FD(q, q̇, τ) in O(n) by the articulated-body algorithm over
/// augmented links, with the rotor coupling of the complete model handled exactly
/// (docs/aba.md derives it; equation numbers (A1)–(A17) below are that document's).
#pragma once

#include "geardyn/data.hpp"
#include "geardyn/model.hpp"
#include "geardyn/kinematics.hpp"
#include "geardyn/rnea.hpp"
#include "geardyn/spatial.hpp"

#include <Eigen/Cholesky>

#include <stdexcept>
#include <string>
#include <vector>

namespace geardyn {
namespace detail {
namespace articulated {

// docs/aba.md §1: every 6-vector is [linear; angular] (spatial.hpp); link i's quantities
// are in frame i.

/// I S_i: the columns of I along joint i's axis (angular ones for a revolute joint).
template <class Scalar>
Vector6<Scalar> inertiaTimesSubspace(const JointRecord<Scalar>& joint, const Matrix6<Scalar>& I) {
  const int offset = joint.type == JointType::Revolute ? 3 : 0;
  if (joint.axis_kind != AxisKind::General) {
    return joint.axis_sign * I.col(offset + static_cast<int>(joint.axis_kind));
  }
  return I.template middleCols<3>(offset) * joint.axis;
}

/// The ports of the articulated-body algorithm (docs/aba.md, A12–A17): for each rotor on a
/// link other than its joint's parent or the base, for each joint of a coupling row and
/// for each source of mimic joints, the joint's q̈ is an extra unknown carried along the
/// tree paths to what it couples to, with blocks K (6 × r), L (r × r) and b (r) for the r
/// ports open at each link, until the ends meet. Each step is one call here, a no-op when
/// the model has no port or the rotor model needs none; the three passes of
/// articulatedBodies call them at the places the plain algorithm would touch the link.
template <class Scalar> class Ports {
 public:
  Ports(const Model<Scalar>& model, typename Data<Scalar>::AbaWorkspace& workspace, VectorX<Scalar>& ddq,
        RotorModel rotor_model)
      : model_(model),
        joints_(model.jointRecords()),
        w_(workspace),
        ddq_(ddq),
        active_(!workspace.port_joint.empty() &&
                (rotor_model == RotorModel::Complete || model.hasMimicJoints() ||
                 (rotor_model == RotorModel::Approximate && !workspace.cross.empty()))),
        rotor_terms_(rotor_model != RotorModel::Rigid) {}

  bool active() const { return active_; }

  /// Link `link`'s port blocks set to zero (pass 1; the base before pass 2).
  void clear(int link) {
    if (active_) clearBlocks(link);
  }

  /// (A12) Rotor r carried by link i: its spin couples the q̈_j of each joint of its row
  /// that does not ride on its own reduction to link i's angular acceleration through
  /// port j, [0; γ_rj I_m,r z_r] in K.
  void addSpin(int link, const RotorRecord<Scalar>& rotor) {
    if (!active_) return;
    for (int e = rotor.entries_begin; e < rotor.entries_end; ++e) {
      const int slot = w_.entry_slot[e];
      if (slot >= 0) coupling(link).col(slot).template tail<3>() += w_.entry_spin[e] * rotor.axis;
    }
  }

  /// The rows' cross terms that meet at link i, I_m γ_j γ_k between the ports of joints j
  /// and k (docs/transmissions.md), before the link's ports close (pass 2).
  void addCrossTerms(int link) {
    if (!active_ || !rotor_terms_) return;
    auto L = inertia(link);
    for (int t = w_.cross_begin[link]; t < w_.cross_begin[link + 1]; ++t) {
      const auto& term = w_.cross[t];
      L(term.a, term.b) += term.value;
      L(term.b, term.a) += term.value;
    }
  }

  /// (A14) Rotor i's mount lies in i's subtree: its port is reduced with joint i, along the
  /// extended subspace [S; 1].
  void addOwnPort(int i, const Vector6<Scalar>& S, Vector6<Scalar>& U, Scalar& D, Scalar& u) {
    const int own = ownSlot(i);
    if (own < 0) return;
    const auto K = coupling(i);
    D += Scalar(2) * S.dot(K.col(own)) + inertia(i)(own, own);
    U += K.col(own);
    u -= bias(i)[own];
  }

  /// Joint i's row in each other port open at link i: U_h = K_hᵀ S (+ L_h,own).
  void setJointRows(int i, const Vector6<Scalar>& S) {
    if (!active_) return;
    const int own = ownSlot(i);
    const auto K = coupling(i);
    const auto L = inertia(i);
    for (int h = 0; h < count(i); ++h) {
      if (carried(i, h)) w_.port_U[first(i) + h] = K.col(h).dot(S) + (own >= 0 ? L(h, own) : Scalar(0));
    }
  }

  /// Whether joint i's q̈ becomes a port of its parent (A15) instead of being reduced.
  bool opens(int i) const { return active_ && w_.new_slot[i] >= 0; }

  /// Whether joint i is a mimic joint, whose q̈ its source's port carries (A17).
  bool follows(int i) const { return active_ && w_.mimic_slot[i] >= 0; }

  /// (A17) Mimic joint d, q̈_d = m q̈_s: its motion m S q̈_s enters port s at link d in place
  /// of an equation of its own, along the extended subspace [m S; e_s]:
  /// L_hs += m K_hᵀ S and L_sh likewise (L_ss twice), L_ss += m² Sᵀ I^A S,
  /// b_s += m Sᵀ p^A, K_s += m I^A S.
  void addMimicMotion(int d, const Scalar& m, const Vector6<Scalar>& S, const Vector6<Scalar>& IA_S,
                      const Vector6<Scalar>& pA) {
    const int s = w_.mimic_slot[d];
    auto K = coupling(d);
    auto L = inertia(d);
    for (int h = 0; h < count(d); ++h) {
      if (!carried(d, h)) continue;
      const Scalar x = m * S.dot(K.col(h));
      L(h, s) += x;
      L(s, h) += x;
    }
    L(s, s) += m * m * S.dot(IA_S);
    bias(d)[s] += m * S.dot(pA);
    K.col(s) += m * IA_S;
  }

  /// (A10) The ports' part of reducing joint i: K_h −= U D⁻¹ U_h, b_h += U_h D⁻¹ u,
  /// L_hg −= U_h D⁻¹ U_g.
  void reduce(int i, const Vector6<Scalar>& U_over_D, const Scalar& u, const Scalar& D_inverse) {
    if (!active_) return;
    auto K = coupling(i);
    auto L = inertia(i);
    auto b = bias(i);
    for (int h = 0; h < count(i); ++h) {
      if (!carried(i, h)) continue;
      const Scalar Uh = w_.port_U[first(i) + h];
      K.col(h) -= U_over_D * Uh;
      b[h] += Uh * u * D_inverse;
      for (int g = 0; g < count(i); ++g) {
        if (carried(i, g)) L(h, g) -= Uh * w_.port_U[first(i) + g] * D_inverse;
      }
    }
  }

  /// Folds link i's velocity-product acceleration c_i into the ports' bias: b_h += K_hᵀ c.
  void foldBias(int i, const Vector6<Scalar>& c) {
    if (!active_) return;
    const auto K = coupling(i);
    auto b = bias(i);
    for (int h = 0; h < count(i); ++h) {
      if (carried(i, h)) b[h] += K.col(h).dot(c);
    }
  }

  /// Carries link i's open ports to its parent's blocks (A10) and, when joint i opens a port
  /// (A15: rotor i's mount lies outside i's subtree), adds it there with the row of joint
  /// i's equation: [I^A S; U_h; D], −u + Uᵀc.
  void carryToParent(int i, int parent, const Matrix3<Scalar>& R, const Vector3<Scalar>& t, const Vector6<Scalar>& U,
                     const Vector6<Scalar>& c, const Scalar& u, const Scalar& D) {
    if (active_) carryBlocksToParent(i, parent, R, t, U, c, u, D);
  }

  /// (A13) At the link where a port's two ends meet, its equation holds in full: its q̈ is
  /// eliminated from the link's articulated inertia and bias force (pass 2) ...
  void close(int link, Matrix6<Scalar>& articulated_inertia, Vector6<Scalar>& bias_force) {
    if (active_) eliminateClosing(link, articulated_inertia, bias_force);
  }

  /// ... and solved, once the link's acceleration a is known (pass 3).
  void solve(int link, const Vector6<Scalar>& a) {
    if (active_) solveClosing(link, a);
  }

  /// Σ_h U_h q̈_h over the ports open at link i that go on to its parent (pass 3, A11).
  Scalar jointRowsTimesAccelerations(int i) const {
    Scalar sum(0);
    for (int h = 0; h < count(i); ++h) {
      if (carried(i, h)) sum += w_.port_U[first(i) + h] * acceleration(first(i) + h);
    }
    return sum;
  }

 private:
  // The bodies of clear, carryToParent, close and solve, out of the passes' way when no
  // port is active (the check stays inline).
  void clearBlocks(int link) {
    coupling(link).setZero();
    inertia(link).setZero();
    bias(link).setZero();
  }

  void carryBlocksToParent(int i, int parent, const Matrix3<Scalar>& R, const Vector3<Scalar>& t,
                           const Vector6<Scalar>& U, const Vector6<Scalar>& c, const Scalar& u, const Scalar& D) {
    const auto K = coupling(i);
    const auto L = inertia(i);
    const auto b = bias(i);
    auto Kp = coupling(parent);
    auto Lp = inertia(parent);
    auto bp = bias(parent);
    for (int h = 0; h < count(i); ++h) {
      const int ph = w_.slot_in_parent[first(i) + h];
      if (ph < 0) continue;
      Kp.col(ph) += spatial::forceToParent(R, t, K.col(h));
      bp[ph] += b[h];
      for (int g = 0; g < count(i); ++g) {
        const int pg = w_.slot_in_parent[first(i) + g];
        if (pg >= 0) Lp(ph, pg) += L(h, g);
      }
    }
    if (!opens(i)) return;
    const int ns = w_.new_slot[i];
    Kp.col(ns) += spatial::forceToParent(R, t, U);
    bp[ns] += U.dot(c) - u;
    Lp(ns, ns) += D;
    for (int h = 0; h < count(i); ++h) {
      const int ph = w_.slot_in_parent[first(i) + h];
      if (ph < 0) continue;
      Lp(ns, ph) += w_.port_U[first(i) + h];
      Lp(ph, ns) += w_.port_U[first(i) + h];
    }
  }

  void eliminateClosing(int link, Matrix6<Scalar>& articulated_inertia, Vector6<Scalar>& bias_force) {
    auto K = coupling(link);
    auto L = inertia(link);
    auto b = bias(link);
    const int r = count(link);
    for (int k = 0; k < r; ++k) {
      if (!closesHere(link, k)) continue;
      const Scalar pivot = L(k, k);
      for (int h = 0; h < r; ++h) {
        if (h == k || goneBefore(link, h, k)) continue;
        const Scalar ratio = L(h, k) / pivot;
        for (int g = 0; g < r; ++g) {
          if (g != k && !goneBefore(link, g, k)) L(h, g) -= ratio * L(k, g);
        }
        K.col(h) -= ratio * K.col(k);
        b[h] -= ratio * b[k];
      }
      articulated_inertia -= K.col(k) * (K.col(k).transpose() / pivot);
      bias_force -= K.col(k) * (b[k] / pivot);
    }
  }

  void solveClosing(int link, const Vector6<Scalar>& a) {
    const auto K = coupling(link);
    const auto L = inertia(link);
    const auto b = bias(link);
    for (int k = count(link) - 1; k >= 0; --k) {
      if (!closesHere(link, k)) continue;
      Scalar residual = b[k] + K.col(k).dot(a);
      for (int h = 0; h < count(link); ++h) {
        if (h != k && !goneBefore(link, h, k)) residual += L(k, h) * acceleration(first(link) + h);
      }
      ddq_[joints_[w_.port_joint[w_.ports[first(link) + k]]].idx_v] = -residual / L(k, k);
    }
  }

  int first(int link) const { return w_.ports_begin[link]; }
  int count(int link) const { return active_ ? w_.ports_begin[link + 1] - w_.ports_begin[link] : 0; }
  int ownSlot(int i) const { return active_ ? w_.own_slot[i] : -1; }
  bool carried(int link, int h) const { return w_.slot_in_parent[first(link) + h] >= 0; }
  bool closesHere(int link, int k) const { return w_.closes_here[first(link) + k]; }
  // While the ports closing at a link are eliminated in slot order, slot h is gone when k
  // comes if it closes there too and precedes k.
  bool goneBefore(int link, int h, int k) const { return h < k && closesHere(link, h); }
  Scalar acceleration(int slot) const { return ddq_[joints_[w_.port_joint[w_.ports[slot]]].idx_v]; }
  auto coupling(int link) { return w_.port_coupling.middleCols(first(link), count(link)); }
  auto inertia(int link) {
    return Eigen::Map<MatrixX<Scalar>>(w_.port_inertia.data() + w_.square_begin[link], count(link), count(link));
  }
  auto bias(int link) { return w_.port_bias.segment(first(link), count(link)); }

  const Model<Scalar>& model_;
  const std::vector<JointRecord<Scalar>>& joints_;
  typename Data<Scalar>::AbaWorkspace& w_;
  VectorX<Scalar>& ddq_;
  bool active_, rotor_terms_;
};

}  // namespace articulated

/// The three passes over the tree's coordinates (with mimic joints, Model::tree's: q, q̇, τ
/// and q̈ have an entry for every joint, a mimic joint's τ is zero, and its q̈ follows its
/// source's, A17), q̈ into `ddq`.
template <class Scalar, class Q, class V, class T>
void articulatedTree(const Model<Scalar>& model, Data<Scalar>& data, const Eigen::MatrixBase<Q>& q,
                     const Eigen::MatrixBase<V>& dq, const Eigen::MatrixBase<T>& tau, const Wrenches<Scalar>* external,
                     RotorModel rotor_model, VectorX<Scalar>& ddq) {
  const int n = model.jointCount();
  const auto& joints = model.jointRecords();
  const auto& rotors = model.rotorRecords();
  typename Data<Scalar>::AbaWorkspace& w = data.aba_workspace;
  for (int i = 1; i <= n; ++i) {
    const int mount = joints[i].rotor >= 0 ? rotors[joints[i].rotor].mount : -1;
    if (joints[i].parent != w.parents[i] || mount != w.mounts[i]) {
      throw std::invalid_argument("aba: data was made for a model with another parent or rotor mount at joint " +
                                  std::to_string(i) + "; make a Data for this model");
    }
  }
  const bool complete = rotor_model == RotorModel::Complete;
  // Ports exist for the spin coupling of rotors on a link other than their joint's parent
  // or the base (A12–A15), for the coupling rows of several joints (A16) and for the
  // sources of mimic joints (A17).
  articulated::Ports<Scalar> ports(model, w, ddq, rotor_model);
  if (complete) rotorRates(model, dq, data.rotor_rate);

  // The base (the world, with a floating base): at rest, gravity entering as its
  // acceleration a_0 = [−g_0; 0].
  w.velocity[0].setZero();
  w.acceleration[0].setZero();
  w.acceleration[0].template head<3>() = -model.gravity();
  w.inertia[0].setZero();
  w.bias_force[0].setZero();
  ports.clear(0);

  // ---- Pass 1, forward, i = 1..n: velocities v_i, velocity-product accelerations c_i,
  // each augmented link's rigid inertia I_i and bias force p_i (A6–A8).
  placeLinks(model, data, q, kLocal);
  for (int i = 1; i <= n; ++i) {
    const JointRecord<Scalar>& joint = joints[i];
    // The joint's own motion S q̇_i: the whole twist for a free-flyer (S = 1).
    const Vector6<Scalar> joint_motion = joint.type == JointType::FreeFlyer
                                             ? Vector6<Scalar>(dq.template segment<6>(joint.idx_v))
                                             : Vector6<Scalar>(localMotion(joint) * dq[joint.idx_v]);
    Vector6<Scalar>& v = w.velocity[i];
    v = spatial::motionToChild(data.rotation[i], data.translation[i], w.velocity[joint.parent]) + joint_motion;  // (A6)
    w.bias_acceleration[i] = spatial::crossMotion<Scalar>(v, joint_motion);

    joint.body.writeMatrix(w.inertia[i]);
    Vector6<Scalar>& p = w.bias_force[i];
    p = spatial::crossForce<Scalar>(v, joint.body * v);  // (A7)
    ports.clear(i);
    for (int r = joint.carried_begin; complete && r < joint.carried_end; ++r) {
      const RotorRecord<Scalar>& rotor = rotors[r];
      // The gyroscopic moment of rotor r spinning on link i: I_m,r θ̇_r ω_i × z_r (A8).
      p.template tail<3>() += (rotor.axial_inertia * data.rotor_rate[r]) * v.template tail<3>().cross(rotor.axis);
      ports.addSpin(i, rotor);
    }
    if (external) p -= external->col(i - 1);
  }

  // ---- Pass 2, backward, i = n..1: articulated inertias I^A_i and bias forces p^A_i,
  // with the port blocks of the ports open at link i. Ports meeting at i close (A13);
  // joint i is reduced (A9, A10), together with its rotor's spin and with its own port if
  // that came up from a mount below (A14), or its q̈ becomes a port (A15), or, for a mimic
  // joint, its motion enters its source's port (A17). What is left is carried to λ(i) (A10).
  for (int i = n; i >= 1; --i) {
    const JointRecord<Scalar>& joint = joints[i];
    const int parent = joint.parent;
    Matrix6<Scalar>& IA = w.inertia[i];
    Vector6<Scalar>& pA = w.bias_force[i];
    ports.addCrossTerms(i);
    ports.close(i, IA, pA);
    // A free-flyer, the root, is solved in pass 3 with the whole articulated body.
    if (joint.type == JointType::FreeFlyer) continue;
    const Vector6<Scalar>& c = w.bias_acceleration[i];
    const Vector6<Scalar> S = localMotion(joint);

    // (A9) U = I^A S, D = Sᵀ I^A S, u = τ − Sᵀ p^A, and the rotor's terms.
    Vector6<Scalar>& U = w.U[i];
    U = articulated::inertiaTimesSubspace(joint, IA);
    Scalar D = S.dot(U);
    Scalar u = Scalar(tau[joint.idx_v]) - S.dot(pA);
    if (ports.follows(i)) {
      // (A17) A mimic joint has no equation of its own: its motion enters its source's port.
      ports.addMimicMotion(i, model.mimic(i)->multiplier, S, U, pA);
    } else {
      ports.addOwnPort(i, S, U, D, u);
      if (rotor_model != RotorModel::Rigid) D += w.self_inertia[i];  // I_m γ² of the entries that do not ride
      if (joint.rotor >= 0 && rotor_model != RotorModel::Rigid) {
        const RotorRecord<Scalar>& rotor = rotors[joint.rotor];
        D += rotor.reflected_inertia;  // k_i² I_m,i: the spin's own inertia
        if (complete && rotor.mount == parent) {
          // The paper's case, stator on λ(i): the spin momentum couples q̈_i to λ(i)'s
          // angular acceleration, s = [0; z] in frame i, reached without c_i.
          const Vector3<Scalar> z = data.rotation[i].transpose() * rotor.axis;
          U.template tail<3>() += rotor.spin_inertia * z;
          u += rotor.spin_inertia * z.dot(c.template tail<3>());
        }
        // A stator on the base adds nothing more: the base never turns.
      }
      const Scalar D_inverse = Scalar(1) / D;
      w.D_inverse[i] = D_inverse;
      w.u[i] = u;
      ports.setJointRows(i, S);
      if (!ports.opens(i)) {
        // (A10) Reduce: I^a = I^A − U D⁻¹ Uᵀ, p^a = p^A + U D⁻¹ u, and likewise the ports.
        const Vector6<Scalar> U_over_D = U * D_inverse;
        IA -= U_over_D * U.transpose();
        pA += U_over_D * u;
        ports.reduce(i, U_over_D, u, D_inverse);
      }
    }
    // a_i = ⁱX_λ a_λ + c_i (+ S q̈_i): fold c_i into the bias terms.
    pA += IA * c;
    ports.foldBias(i, c);

    // Carry the articulated body to λ(i)'s frame (A3, A10).
    const Matrix3<Scalar>& R = data.rotation[i];
    const Vector3<Scalar>& t = data.translation[i];
    if (parent > 0) {
      spatial::addInertiaToParent(R, t, IA, w.inertia[parent]);
      w.bias_force[parent] += spatial::forceToParent(R, t, pA);
    }
    ports.carryToParent(i, parent, R, t, U, c, u, D);
  }
  ports.addCrossTerms(0);
  ports.close(0, w.inertia[0], w.bias_force[0]);  // ports whose ends lie on two branches from the base

  // ---- Pass 3, forward, i = 1..n: accelerations (A11): a'_i = ⁱX_λ a_λ + c_i,
  // q̈_i = D_i⁻¹ (u_i − U_iᵀ a'_i − Σ_h U_h q̈_h), a_i = a'_i + S_i q̈_i; then the ports
  // closing at i (A13).
  ports.solve(0, w.acceleration[0]);
  const int first_joint = model.hasFloatingBase() ? 2 : 1;
  if (model.hasFloatingBase()) {
    // The root, joint 1 (the only free-flyer): τ = I^A a_1 + p^A over the whole robot, and
    // q̈ = a_1 − a'_1 (S = 1) with a'_1 = ¹X₀ a_0 + c_1.
    const Eigen::LLT<Matrix6<Scalar>> articulated_inertia(w.inertia[1]);
    Vector6<Scalar>& a = w.acceleration[1];
    a = articulated_inertia.solve(Vector6<Scalar>(tau.template head<6>()) - w.bias_force[1]);
    ddq.template head<6>() = a - spatial::motionToChild(data.rotation[1], data.translation[1], w.acceleration[0]) -
                             w.bias_acceleration[1];
    ports.solve(1, a);
  }
  for (int i = first_joint; i <= n; ++i) {
    const JointRecord<Scalar>& joint = joints[i];
    Vector6<Scalar>& a = w.acceleration[i];
    a = spatial::motionToChild(data.rotation[i], data.translation[i], w.acceleration[joint.parent]) +
        w.bias_acceleration[i];
    // A joint that opened a port was solved where the port closed, above; a mimic joint
    // follows its source, solved above (A17).
    if (ports.follows(i)) {
      const Mimic<Scalar>& mimic = *model.mimic(i);
      ddq[joint.idx_v] = mimic.multiplier * ddq[joints[mimic.source].idx_v];
    } else if (!ports.opens(i)) {
      ddq[joint.idx_v] = (w.u[i] - w.U[i].dot(a) - ports.jointRowsTimesAccelerations(i)) * w.D_inverse[i];
    }
    // a_i += S_i q̈_i: along the axis, angular for a revolute joint, linear for a prismatic.
    auto along_axis = joint.type == JointType::Revolute ? a.template tail<3>() : a.template head<3>();
    along_axis += ddq[joint.idx_v] * joint.axis;
    ports.solve(i, a);
  }
}

template <class Scalar, class Q, class V, class T>
const VectorX<Scalar>& articulatedBodies(const Model<Scalar>& model, Data<Scalar>& data, const Eigen::MatrixBase<Q>& q,
                                         const Eigen::MatrixBase<V>& dq, const Eigen::MatrixBase<T>& tau,
                                         const Wrenches<Scalar>* external, RotorModel rotor_model) {
  checkData(model, data, "aba");
  checkConfiguration(model, q, "aba");
  checkVector<Scalar>(dq, model.nv(), "aba", "dq");
  checkVector<Scalar>(tau, model.nv(), "aba", "tau");
  if (external) checkWrenches(model, *external, "aba");
  if (!model.hasMimicJoints()) {
    articulatedTree(model, data, q, dq, tau, external, rotor_model, data.ddq);
    return data.ddq;
  }
  articulatedTree(model, data, treeConfiguration(model, data, q), treeVelocity(model, dq, data.tree_v),
                  spreadForces(model, tau, data.tree[0].tau), external, rotor_model, data.tree_a);
  return independentPart(model, data.tree_a, data.ddq);
}

}  // namespace detail

/// Forward dynamics: the joint accelerations q̈ produced by the joint-side generalised
/// forces τ at (q, q̇) under model.gravity(), i.e. the solution of rnea(q, q̇, q̈) = τ
/// (B(q) q̈ = τ − h(q, q̇), eq 19), by the articulated-body algorithm over augmented links
/// with the rotor coupling exact (docs/aba.md). Three passes: forward (A6–A8: velocities,
/// bias forces, rotor gyroscopic moments), backward (A9, A10: articulated inertias, each
/// joint reduced together with its rotor's spin, eq 23's coupling k_r q̇ I_m z_mᵀ ω_M
/// included), forward (A11: accelerations).
///
/// Every rotor mount is handled exactly. A rotor on its joint's parent (the paper's case,
/// the default) or on the base costs nothing beyond the plain ABA. A rotor on another
/// link M opens a "port", its q̈, carried along the tree path from the joint to M and
/// eliminated where the two meet (A12–A15): the cost is O(n) plus, per link, the square
/// of the number of ports crossing it. The joints of a coupling row are ports eliminated
/// together where they meet (A16); a mimic joint's source is a port that its mimic joints'
/// motion enters (A17), τ and q̈ being those of the independent joints.
///
/// No heap allocation for float and double: the workspace is data.aba_workspace (laid out
/// for the model's rotor mounts by Data's constructor); data.rotation and data.translation
/// receive the configuration, as rnea writes them.
///
/// @param rotor_model which rotor dynamics to include (default: the complete model).
/// @return data.ddq, valid until the next call with this data.
/// @throws std::invalid_argument if a size does not match the model, naming the argument,
///         or if data was made for a model with other parents or rotor mounts.
template <class Scalar, class Q, class V, class T>
const VectorX<Scalar>& aba(const Model<Scalar>& model, Data<Scalar>& data, const Eigen::MatrixBase<Q>& q,
                           const Eigen::MatrixBase<V>& dq, const Eigen::MatrixBase<T>& tau,
                           RotorModel rotor_model = RotorModel::Complete) {
  return detail::articulatedBodies(model, data, q, dq, tau, static_cast<const Wrenches<Scalar>*>(nullptr), rotor_model);
}

/// Forward dynamics as above, with external wrenches acting on the links (column i-1:
/// force and moment on link i, about the origin of frame i, in frame i; as for rnea).
template <class Scalar, class Q, class V, class T>
const VectorX<Scalar>& aba(const Model<Scalar>& model, Data<Scalar>& data, const Eigen::MatrixBase<Q>& q,
                           const Eigen::MatrixBase<V>& dq, const Eigen::MatrixBase<T>& tau,
                           const Wrenches<typename detail::NonDeduced<Scalar>::type>& external,
                           RotorModel rotor_model = RotorModel::Complete) {
  return detail::articulatedBodies(model, data, q, dq, tau, &external, rotor_model);
}

}  // namespace geardyn

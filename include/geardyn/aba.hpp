/// @file
/// Forward dynamics q̈ = FD(q, q̇, τ) in O(n) by the articulated-body algorithm over
/// augmented links, with the rotor coupling of the complete model handled exactly
/// (docs/aba.md derives it; equation numbers (A1)–(A15) below are that document's).
#pragma once

#include "geardyn/data.hpp"
#include "geardyn/model.hpp"
#include "geardyn/rnea.hpp"

#include <stdexcept>
#include <string>

namespace geardyn {
namespace detail {
namespace articulated {

// Spatial algebra, docs/aba.md §1. Every 6-vector is [linear; angular] (Pinocchio's
// order, the order of Wrenches): a motion [v; ω] with v the velocity of the frame's
// origin, a force [f; n] with n the moment about the frame's origin. Link i's
// quantities are in frame i.
template <class Scalar> using Vector6 = Eigen::Matrix<Scalar, 6, 1>;
template <class Scalar> using Matrix6 = Eigen::Matrix<Scalar, 6, 6>;

/// m × n, the spatial cross product of two motions (A2).
template <class Scalar> Vector6<Scalar> crossMotion(const Vector6<Scalar>& m, const Vector6<Scalar>& n) {
  Vector6<Scalar> out;
  out.template head<3>() = m.template tail<3>().cross(n.template head<3>()) + m.template head<3>().cross(n.template tail<3>());
  out.template tail<3>() = m.template tail<3>().cross(n.template tail<3>());
  return out;
}

/// m ×* f, the spatial cross product of a motion and a force (A2).
template <class Scalar> Vector6<Scalar> crossForce(const Vector6<Scalar>& m, const Vector6<Scalar>& f) {
  Vector6<Scalar> out;
  out.template head<3>() = m.template tail<3>().cross(f.template head<3>());
  out.template tail<3>() = m.template tail<3>().cross(f.template tail<3>()) + m.template head<3>().cross(f.template head<3>());
  return out;
}

/// ⁱX_λ m: a motion of the parent, in the parent's frame, seen at frame i (A3). R, r:
/// orientation and origin of frame i in the parent's frame.
template <class Scalar>
Vector6<Scalar> motionToChild(const Matrix3<Scalar>& R, const Vector3<Scalar>& r, const Vector6<Scalar>& m) {
  Vector6<Scalar> out;
  out.template head<3>().noalias() = R.transpose() * (m.template head<3>() - r.cross(m.template tail<3>()));
  out.template tail<3>().noalias() = R.transpose() * m.template tail<3>();
  return out;
}

/// λX*_i f: a force on link i, in frame i, seen at the parent's frame (A3).
template <class Scalar>
Vector6<Scalar> forceToParent(const Matrix3<Scalar>& R, const Vector3<Scalar>& r, const Vector6<Scalar>& f) {
  Vector6<Scalar> out;
  out.template head<3>().noalias() = R * f.template head<3>();
  out.template tail<3>() = R * f.template tail<3>() + r.cross(out.template head<3>());
  return out;
}

/// parent += λX*_i I ⁱX_λ: an inertia of frame i carried to the parent's frame (A3), by
/// 3×3 blocks [A B; Bᵀ C] rotated, then shifted by r (S = S(r)):
/// [A, B − A S; Bᵀ + S A, C + S B + (S B)ᵀ − S A S].
template <class Scalar>
void addInertiaToParent(const Matrix3<Scalar>& R, const Vector3<Scalar>& r, const Matrix6<Scalar>& I,
                        Matrix6<Scalar>& parent) {
  const Matrix3<Scalar> A = R * I.template topLeftCorner<3, 3>() * R.transpose();
  const Matrix3<Scalar> B = R * I.template topRightCorner<3, 3>() * R.transpose();
  const Matrix3<Scalar> C = R * I.template bottomRightCorner<3, 3>() * R.transpose();
  const Matrix3<Scalar> S = skew(r);
  const Matrix3<Scalar> AS = A * S;
  const Matrix3<Scalar> upper = B - AS;
  const Matrix3<Scalar> SB = S * B;
  parent.template topLeftCorner<3, 3>() += A;
  parent.template topRightCorner<3, 3>() += upper;
  parent.template bottomLeftCorner<3, 3>() += upper.transpose();
  parent.template bottomRightCorner<3, 3>() += C + SB + SB.transpose() + AS.transpose() * S;  // −SAS = (AS)ᵀS
}

/// The spatial inertia of augmented link i about the origin of frame i (A4):
/// [m 1, S(h)ᵀ; S(h), Î] with h = m p_C its first moment and Î its inertia about the origin.
template <class Scalar> void rigidInertia(const JointRecord<Scalar>& joint, Matrix6<Scalar>& I) {
  const Matrix3<Scalar> H = skew(joint.first_moment);
  I.template topLeftCorner<3, 3>() = joint.mass * Matrix3<Scalar>::Identity();
  I.template topRightCorner<3, 3>() = H.transpose();
  I.template bottomLeftCorner<3, 3>() = H;
  I.template bottomRightCorner<3, 3>() = joint.inertia_origin;
}

/// I v for the rigid inertia of (A4), without forming it: [m v − h × ω; h × v + Î ω].
template <class Scalar> Vector6<Scalar> rigidMomentum(const JointRecord<Scalar>& joint, const Vector6<Scalar>& v) {
  const Vector3<Scalar>& h = joint.first_moment;
  Vector6<Scalar> out;
  out.template head<3>() = joint.mass * v.template head<3>() - h.cross(v.template tail<3>());
  out.template tail<3>() = h.cross(v.template head<3>()) + joint.inertia_origin * v.template tail<3>();
  return out;
}

/// I S_i: the columns of I along joint i's axis (angular ones for a revolute joint).
template <class Scalar>
Vector6<Scalar> inertiaTimesSubspace(const JointRecord<Scalar>& joint, const Matrix6<Scalar>& I) {
  const int offset = joint.type == JointType::Revolute ? 3 : 0;
  if (joint.axis_kind != AxisKind::General) {
    return joint.axis_sign * I.col(offset + static_cast<int>(joint.axis_kind));
  }
  return I.template middleCols<3>(offset) * joint.axis;
}

/// Joint i's motion subspace S_i in frame i (A5): [0; a] revolute, [a; 0] prismatic.
template <class Scalar> Vector6<Scalar> motionSubspace(const JointRecord<Scalar>& joint) {
  Vector6<Scalar> S = Vector6<Scalar>::Zero();
  if (joint.type == JointType::Revolute) {
    S.template tail<3>() = joint.axis;
  } else {
    S.template head<3>() = joint.axis;
  }
  return S;
}

}  // namespace articulated

template <class Scalar, class Q, class V, class T>
const VectorX<Scalar>& aba(const Model<Scalar>& model, Data<Scalar>& data, const Eigen::MatrixBase<Q>& q,
                           const Eigen::MatrixBase<V>& dq, const Eigen::MatrixBase<T>& tau,
                           const Wrenches<Scalar>* external, RotorModel rotor_model) {
  using articulated::Matrix6;
  using articulated::Vector6;
  const int n = model.dof();
  checkData(model, data, "aba");
  checkVector<Scalar>(q, n, "aba", "q");
  checkVector<Scalar>(dq, n, "aba", "dq");
  checkVector<Scalar>(tau, n, "aba", "tau");
  if (external && external->cols() != n) {
    throw std::invalid_argument("aba: external wrenches have " + std::to_string(external->cols()) +
                                " columns, expected " + std::to_string(n) + " (one per link)");
  }
  const auto& joints = model.jointRecords();
  const auto& spins = model.carriedSpins();
  typename Data<Scalar>::AbaWorkspace& w = data.aba_workspace;
  for (int i = 1; i <= n; ++i) {
    if (joints[i].parent != w.parents[i] || joints[i].rotor_mount != w.mounts[i]) {
      throw std::invalid_argument("aba: data was made for a model with another parent or rotor mount at joint " +
                                  std::to_string(i) + "; make a Data for this model");
    }
  }
  const bool complete = rotor_model == RotorModel::Complete;
  // Ports (A12–A15) exist only for the spin coupling of rotors on a link other than
  // their joint's parent or the base; in the other modes every link has none.
  const bool ports = complete && !w.port_joint.empty();
  VectorX<Scalar>& ddq = data.ddq;

  // The port blocks of link i's articulated body: K (6 × r), L (r × r), b (r).
  const auto portCount = [&](int link) { return ports ? w.ports_begin[link + 1] - w.ports_begin[link] : 0; };
  const auto coupling = [&](int link) { return w.port_coupling.middleCols(w.ports_begin[link], portCount(link)); };
  const auto portInertia = [&](int link) {
    return Eigen::Map<MatrixX<Scalar>>(w.port_inertia.data() + w.square_begin[link], portCount(link), portCount(link));
  };
  const auto portBias = [&](int link) { return w.port_bias.segment(w.ports_begin[link], portCount(link)); };
  const auto portAcceleration = [&](int slot) -> Scalar { return ddq[w.port_joint[w.ports[slot]] - 1]; };
  // While the ports closing at a link are eliminated in slot order, slot h is gone
  // when k comes if it closes there too and precedes k.
  const auto goneBefore = [&](int link, int h, int k) { return h < k && w.closes_here[w.ports_begin[link] + h]; };

  // (A13) At the link where a port's two ends meet, its equation holds in full:
  // eliminate its q̈ from the articulated body (pass 2), and solve it (pass 3).
  const auto closePorts = [&](int link) {
    const int r = portCount(link);
    auto K = coupling(link);
    auto L = portInertia(link);
    auto b = portBias(link);
    for (int k = 0; k < r; ++k) {
      if (!w.closes_here[w.ports_begin[link] + k]) continue;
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
      w.inertia[link] -= K.col(k) * (K.col(k).transpose() / pivot);
      w.bias_force[link] -= K.col(k) * (b[k] / pivot);
    }
  };
  const auto solvePorts = [&](int link) {
    const int r = portCount(link);
    const auto K = coupling(link);
    const auto L = portInertia(link);
    const auto b = portBias(link);
    for (int k = r - 1; k >= 0; --k) {
      if (!w.closes_here[w.ports_begin[link] + k]) continue;
      Scalar residual = b[k] + K.col(k).dot(w.acceleration[link]);
      for (int h = 0; h < r; ++h) {
        if (h != k && !goneBefore(link, h, k)) residual += L(k, h) * portAcceleration(w.ports_begin[link] + h);
      }
      ddq[w.port_joint[w.ports[w.ports_begin[link] + k]] - 1] = -residual / L(k, k);
    }
  };

  // The fixed base: at rest, gravity entering as the base acceleration a_0 = [−g_0; 0].
  w.velocity[0].setZero();
  w.acceleration[0].setZero();
  w.acceleration[0].template head<3>() = -model.gravity();
  w.inertia[0].setZero();
  w.bias_force[0].setZero();
  if (ports) {
    coupling(0).setZero();
    portInertia(0).setZero();
    portBias(0).setZero();
  }

  // ---- Pass 1, forward, i = 1..n: velocities v_i, velocity-product accelerations c_i,
  // each augmented link's rigid inertia I_i and bias force p_i (A6–A8).
  for (int i = 1; i <= n; ++i) {
    const JointRecord<Scalar>& joint = joints[i];
    const Scalar qd = dq[i - 1];
    Matrix3<Scalar>& R = data.rotation[i];
    Vector3<Scalar>& r = data.translation[i];
    R = jointRotation(joint, Scalar(q[i - 1]));
    r = jointTranslation(joint, Scalar(q[i - 1]));

    const Vector6<Scalar> S = articulated::motionSubspace(joint);
    Vector6<Scalar>& v = w.velocity[i];
    v = articulated::motionToChild(R, r, w.velocity[joint.parent]) + S * qd;  // (A6)
    w.bias_acceleration[i] = articulated::crossMotion(v, Vector6<Scalar>(S * qd));

    Matrix6<Scalar>& I = w.inertia[i];
    articulated::rigidInertia(joint, I);
    Vector6<Scalar>& p = w.bias_force[i];
    p = articulated::crossForce(v, articulated::rigidMomentum(joint, v));  // (A7)
    if (ports) {
      coupling(i).setZero();
      portInertia(i).setZero();
      portBias(i).setZero();
    }
    if (complete) {
      for (int k = joint.carried_begin; k < joint.carried_end; ++k) {
        const CarriedSpin<Scalar>& spin = spins[k];
        // The gyroscopic moment of rotor j spinning on link i: k_j I_m,j q̇_j ω_i × z_j (A8).
        p.template tail<3>() += (spin.spin_inertia * dq[spin.joint - 1]) * v.template tail<3>().cross(spin.axis);
        // Rotor j off its joint's parent: its spin couples q̈_j to link i's angular
        // acceleration through port j, [0; k_j I_m,j z_j] in K (A12).
        if (ports && w.joint_port[spin.joint] >= 0) {
          coupling(i).col(w.mount_slot[spin.joint]).template tail<3>() += spin.spin_inertia * spin.axis;
        }
      }
    }
    if (external) p -= external->col(i - 1);
  }

  // ---- Pass 2, backward, i = n..1: articulated inertias I^A_i and bias forces p^A_i,
  // with the port blocks K, L, b of the ports open at link i. Ports meeting at i close
  // (A13); joint i is reduced (A9), together with its rotor's spin and with its own port
  // if that came up from a mount below (A14); or its q̈ becomes a port (A15). What is left
  // is carried to λ(i) (A10).
  for (int i = n; i >= 1; --i) {
    const JointRecord<Scalar>& joint = joints[i];
    const int parent = joint.parent;
    if (ports) closePorts(i);
    const int r = portCount(i);
    const int first = w.ports_begin[i];
    auto K = coupling(i);
    auto L = portInertia(i);
    auto b = portBias(i);
    Matrix6<Scalar>& IA = w.inertia[i];
    Vector6<Scalar>& pA = w.bias_force[i];
    const Vector6<Scalar>& c = w.bias_acceleration[i];
    const Vector6<Scalar> S = articulated::motionSubspace(joint);

    // (A9) U = I^A S, D = Sᵀ I^A S, u = τ − Sᵀ p^A, and the rotor's terms.
    Vector6<Scalar>& U = w.U[i];
    U = articulated::inertiaTimesSubspace(joint, IA);
    Scalar D = S.dot(U);
    Scalar u = Scalar(tau[i - 1]) - S.dot(pA);
    const int own = ports ? w.own_slot[i] : -1;
    if (own >= 0) {
      // (A14) Rotor i's mount lies in i's subtree: its port is reduced with joint i,
      // along the extended subspace [S; 1].
      D += Scalar(2) * S.dot(K.col(own)) + L(own, own);
      U += K.col(own);
      u -= b[own];
    }
    if (joint.rotor_mount >= 0 && rotor_model != RotorModel::Rigid) {
      D += joint.reflected_inertia;  // k_i² I_m,i: the spin's own inertia
      if (complete && joint.rotor_mount == parent) {
        // The paper's case, stator on λ(i): the spin momentum couples q̈_i to λ(i)'s
        // angular acceleration, s = [0; z] in frame i, reached without c_i.
        const Vector3<Scalar> z = data.rotation[i].transpose() * joint.rotor_axis;
        U.template tail<3>() += joint.spin_inertia * z;
        u += joint.spin_inertia * z.dot(c.template tail<3>());
      }
      // A stator on the base adds nothing more: the base never turns.
    }
    const Scalar D_inverse = Scalar(1) / D;
    w.D_inverse[i] = D_inverse;
    w.u[i] = u;
    // The other ports' rows of joint i: U_h = K_hᵀ S (+ L_h,own).
    for (int h = 0; h < r; ++h) {
      if (w.slot_in_parent[first + h] < 0) continue;
      w.port_U[first + h] = K.col(h).dot(S) + (own >= 0 ? L(h, own) : Scalar(0));
    }

    const bool opens = ports && w.new_slot[i] >= 0;
    if (!opens) {
      // (A10) Reduce: I^a = I^A − U D⁻¹ Uᵀ, p^a = p^A + U D⁻¹ u, and likewise the ports.
      const Vector6<Scalar> U_over_D = U * D_inverse;
      IA -= U_over_D * U.transpose();
      pA += U_over_D * u;
      for (int h = 0; h < r; ++h) {
        if (w.slot_in_parent[first + h] < 0) continue;
        const Scalar Uh = w.port_U[first + h];
        K.col(h) -= U_over_D * Uh;
        b[h] += Uh * u * D_inverse;
        for (int g = 0; g < r; ++g) {
          if (w.slot_in_parent[first + g] >= 0) L(h, g) -= Uh * w.port_U[first + g] * D_inverse;
        }
      }
    }
    // a_i = ⁱX_λ a_λ + c_i (+ S q̈_i): fold c_i into the bias terms.
    pA += IA * c;
    for (int h = 0; h < r; ++h) {
      if (w.slot_in_parent[first + h] >= 0) b[h] += K.col(h).dot(c);
    }

    // Carry the articulated body to λ(i)'s frame (A3, A10).
    const Matrix3<Scalar>& R = data.rotation[i];
    const Vector3<Scalar>& t = data.translation[i];
    if (parent > 0) {
      articulated::addInertiaToParent(R, t, IA, w.inertia[parent]);
      w.bias_force[parent] += articulated::forceToParent(R, t, pA);
    }
    if (ports) {
      auto Kp = coupling(parent);
      auto Lp = portInertia(parent);
      auto bp = portBias(parent);
      for (int h = 0; h < r; ++h) {
        const int ph = w.slot_in_parent[first + h];
        if (ph < 0) continue;
        Kp.col(ph) += articulated::forceToParent(R, t, Vector6<Scalar>(K.col(h)));
        bp[ph] += b[h];
        for (int g = 0; g < r; ++g) {
          const int pg = w.slot_in_parent[first + g];
          if (pg >= 0) Lp(ph, pg) += L(h, g);
        }
      }
      if (opens) {
        // (A15) Rotor i's mount lies outside i's subtree: q̈_i stays an unknown, a new
        // port of λ(i), with the row of joint i's equation: [I^A S; U_h; D], −u + Uᵀc.
        const int ns = w.new_slot[i];
        Kp.col(ns) += articulated::forceToParent(R, t, U);
        bp[ns] += U.dot(c) - u;
        Lp(ns, ns) += D;
        for (int h = 0; h < r; ++h) {
          const int ph = w.slot_in_parent[first + h];
          if (ph < 0) continue;
          Lp(ns, ph) += w.port_U[first + h];
          Lp(ph, ns) += w.port_U[first + h];
        }
      }
    }
  }
  if (ports) closePorts(0);  // ports whose ends lie on two branches from the base

  // ---- Pass 3, forward, i = 1..n: accelerations (A11): a'_i = ⁱX_λ a_λ + c_i,
  // q̈_i = D_i⁻¹ (u_i − U_iᵀ a'_i − Σ_h U_h q̈_h), a_i = a'_i + S_i q̈_i; then the ports
  // closing at i (A13).
  if (ports) solvePorts(0);
  for (int i = 1; i <= n; ++i) {
    const JointRecord<Scalar>& joint = joints[i];
    Vector6<Scalar>& a = w.acceleration[i];
    a = articulated::motionToChild(data.rotation[i], data.translation[i], w.acceleration[joint.parent]) +
        w.bias_acceleration[i];
    Scalar qdd;
    if (ports && w.new_slot[i] >= 0) {
      qdd = ddq[i - 1];  // solved where its port closed, above
    } else {
      Scalar rhs = w.u[i] - w.U[i].dot(a);
      for (int h = w.ports_begin[i]; ports && h < w.ports_begin[i + 1]; ++h) {
        if (w.slot_in_parent[h] >= 0) rhs -= w.port_U[h] * portAcceleration(h);
      }
      qdd = rhs * w.D_inverse[i];
      ddq[i - 1] = qdd;
    }
    if (joint.type == JointType::Revolute) {
      a.template tail<3>() += qdd * joint.axis;
    } else {
      a.template head<3>() += qdd * joint.axis;
    }
    if (ports) solvePorts(i);
  }
  return ddq;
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
/// of the number of ports crossing it.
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
  return detail::aba(model, data, q, dq, tau, static_cast<const Wrenches<Scalar>*>(nullptr), rotor_model);
}

/// Forward dynamics as above, with external wrenches acting on the links (column i-1:
/// force and moment on link i, about the origin of frame i, in frame i; as for rnea).
template <class Scalar, class Q, class V, class T>
const VectorX<Scalar>& aba(const Model<Scalar>& model, Data<Scalar>& data, const Eigen::MatrixBase<Q>& q,
                           const Eigen::MatrixBase<V>& dq, const Eigen::MatrixBase<T>& tau,
                           const Wrenches<typename detail::NonDeduced<Scalar>::type>& external,
                           RotorModel rotor_model = RotorModel::Complete) {
  return detail::aba(model, data, q, dq, tau, &external, rotor_model);
}

}  // namespace geardyn

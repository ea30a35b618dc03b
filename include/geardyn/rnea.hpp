/// @file
/// Inverse dynamics τ = ID(q, q̇, q̈) by the Newton–Euler recursion over augmented links
/// with the complete rotor coupling (Section 6, eqs 35–45).
#pragma once

#include "geardyn/data.hpp"
#include "geardyn/model.hpp"

#include <stdexcept>
#include <string>
#include <type_traits>

namespace geardyn {
namespace detail {

/// Keeps a parameter out of template argument deduction (std::type_identity of C++20).
template <class T> struct NonDeduced { using type = T; };

template <class Scalar, class Derived>
void checkVector(const Eigen::MatrixBase<Derived>& v, int n, const char* function, const char* name) {
  static_assert(std::is_same<typename Derived::Scalar, Scalar>::value,
                "the vector's scalar type must be the model's scalar type");
  if (v.cols() != 1 || v.rows() != n) {
    throw std::invalid_argument(std::string(function) + ": " + name + " has size " + std::to_string(v.rows()) +
                                "x" + std::to_string(v.cols()) + ", expected " + std::to_string(n) +
                                "x1 (the model's number of joints)");
  }
}

template <class Scalar> void checkData(const Model<Scalar>& model, const Data<Scalar>& data, const char* function) {
  if (data.dof != model.dof()) {
    throw std::invalid_argument(std::string(function) + ": data was made for a model with " +
                                std::to_string(data.dof) + " joints, this model has " + std::to_string(model.dof()));
  }
}

template <class Scalar, class Q, class V, class A>
void checkMotion(const Model<Scalar>& model, const Data<Scalar>& data, const Eigen::MatrixBase<Q>& q,
                 const Eigen::MatrixBase<V>& dq, const Eigen::MatrixBase<A>& ddq, const char* function) {
  checkData(model, data, function);
  checkVector<Scalar>(q, model.dof(), function, "q");
  checkVector<Scalar>(dq, model.dof(), function, "dq");
  checkVector<Scalar>(ddq, model.dof(), function, "ddq");
}

/// S(r), the matrix of the cross product: S(r) b = r × b.
template <class Scalar> Matrix3<Scalar> skew(const Vector3<Scalar>& r) {
  Matrix3<Scalar> S;
  S << Scalar(0), -r.z(), r.y(), r.z(), Scalar(0), -r.x(), -r.y(), r.x(), Scalar(0);
  return S;
}

/// r_{λ(i),i}(q_i): the origin of frame i in its parent's frame (moved along the axis by a
/// prismatic joint).
template <class Scalar> Vector3<Scalar> jointTranslation(const JointRecord<Scalar>& joint, const Scalar& q) {
  if (joint.type == JointType::Revolute) return joint.translation;
  return joint.translation + joint.rotation * (joint.axis * q);
}

/// R^{λ(i)}_i(q_i): the joint's placement followed by its motion, a rotation q about its
/// axis (a few products for an axis along x, y or z; Rodrigues' formula otherwise).
template <class Scalar> Matrix3<Scalar> jointRotation(const JointRecord<Scalar>& joint, const Scalar& q) {
  if (joint.type == JointType::Prismatic) return joint.rotation;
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

/// The forward recursion of eqs 40–43 for link i: ω_i, ω̇_i and p̈_i − g_0 from its
/// parent's, in frame i, once data.rotation[i] and data.translation[i] are placed.
template <class Scalar>
void propagateMotion(const JointRecord<Scalar>& joint, Data<Scalar>& data, int i, const Scalar& qd, const Scalar& qdd) {
  const Matrix3<Scalar>& R = data.rotation[i];
  const Vector3<Scalar>& r = data.translation[i];  // r_{i-1,i}, in the parent's frame
  const Vector3<Scalar>& z = joint.axis;           // z_{i-1} of the paper, seen in frame i
  // The parent's motion, carried to the origin of frame i and seen in frame i.
  const Vector3<Scalar>& omega_parent_p = data.omega[joint.parent];
  const Vector3<Scalar> omega_parent = R.transpose() * omega_parent_p;
  const Vector3<Scalar> domega_parent = R.transpose() * data.domega[joint.parent];
  const Vector3<Scalar> ddp_carried = R.transpose() * (data.ddp[joint.parent] + data.domega[joint.parent].cross(r) +
                                                       omega_parent_p.cross(omega_parent_p.cross(r)));
  Vector3<Scalar>& omega = data.omega[i];
  if (joint.type == JointType::Revolute) {
    omega = omega_parent + qd * z;                                       // (40)
    data.domega[i] = domega_parent + qdd * z + qd * omega_parent.cross(z);  // (42)
    data.ddp[i] = ddp_carried;                                           // (43)
  } else {
    omega = omega_parent;                                                // (40)
    data.domega[i] = domega_parent;                                      // (42)
    data.ddp[i] = ddp_carried + qdd * z + Scalar(2) * qd * omega.cross(z);  // (43)
  }
}

/// The Newton–Euler recursion behind rnea, nonlinearEffects and gravity. With kMotion
/// false, q̇ and q̈ are taken as zero and not read: only gravity (and `external`) act.
/// Sizes are checked by the callers.
template <bool kMotion, class Scalar, class Q, class V, class A>
const VectorX<Scalar>& newtonEuler(const Model<Scalar>& model, Data<Scalar>& data, const Eigen::MatrixBase<Q>& q,
                                   const Eigen::MatrixBase<V>& dq, const Eigen::MatrixBase<A>& ddq,
                                   const Wrenches<Scalar>* external, RotorModel rotor_model) {
  const int n = model.dof();

  // Initial conditions: a fixed base, gravity entering as the base acceleration p̈_0 − g_0.
  data.omega[0].setZero();
  data.domega[0].setZero();
  data.ddp[0] = -model.gravity();

  const auto& joints = model.jointRecords();
  const auto& spins = model.carriedSpins();

  // Forward recursion, i = 1..n: velocities and accelerations (eqs 40–44), and the
  // inertial wrench of augmented link i by itself.
  for (int i = 1; i <= n; ++i) {
    const JointRecord<Scalar>& joint = joints[i];
    data.rotation[i] = jointRotation(joint, Scalar(q[i - 1]));
    data.translation[i] = jointTranslation(joint, Scalar(q[i - 1]));

    Vector3<Scalar>& omega = data.omega[i];
    Vector3<Scalar>& domega = data.domega[i];
    Vector3<Scalar>& ddp = data.ddp[i];
    const Vector3<Scalar>& h = joint.first_moment;
    if constexpr (!kMotion) {
      ddp = data.rotation[i].transpose() * data.ddp[joint.parent];  // (43) at rest: gravity alone
      data.f[i] = joint.mass * ddp;            // (35)
      data.mu[i] = h.cross(ddp);               // (38)
    } else {
      propagateMotion(joint, data, i, Scalar(dq[i - 1]), Scalar(ddq[i - 1]));

      // Newton (35) and Euler (38) for augmented link i alone, about the origin of frame i
      // rather than its centre of mass: with the first moment m r_C, eq 44 gives
      // m p̈_C = m p̈_i + ω̇ × m r_C + ω × (ω × m r_C), and the moment of the inertial
      // forces is Î ω̇ + ω × Î ω + m r_C × p̈_i with Î about the origin (eq 27).
      data.f[i] = joint.mass * ddp + domega.cross(h) + omega.cross(omega.cross(h));
      data.mu[i] = joint.inertia_origin * domega + omega.cross(joint.inertia_origin * omega) + h.cross(ddp);
      if (rotor_model == RotorModel::Complete) {
        // The spin of each rotor j carried by link i, the last two terms of (38):
        // k_r,j q̈_j I_m,j z_m,j + k_r,j q̇_j I_m,j ω_i × z_m,j.
        for (int k = joint.carried_begin; k < joint.carried_end; ++k) {
          const CarriedSpin<Scalar>& spin = spins[k];
          data.mu[i] += spin.spin_inertia * (ddq[spin.joint - 1] * spin.axis + dq[spin.joint - 1] * omega.cross(spin.axis));
        }
      }
    }
    if (external) {
      data.f[i] -= external->col(i - 1).template head<3>();
      data.mu[i] -= external->col(i - 1).template tail<3>();
    }
  }

  // Backward recursion, i = n..1: children's wrenches have been added to f_i, μ_i (35, 38);
  // project on the joint axis and add the rotor's inertial torque (39).
  for (int i = n; i >= 1; --i) {
    const JointRecord<Scalar>& joint = joints[i];
    Scalar tau = joint.type == JointType::Revolute ? data.mu[i].dot(joint.axis) : data.f[i].dot(joint.axis);
    if constexpr (kMotion) {
      if (joint.rotor_mount >= 0 && rotor_model != RotorModel::Rigid) {
        // Section 4's usual model keeps only k_r,i² I_m,i q̈_i, on the diagonal of B. The
        // complete one has k_r,i I_m,i ω̇_m,iᵀ z_m,i, where by (45) z_m,iᵀ ω̇_m,i = z_m,iᵀ ω̇_M
        // + k_r,i q̈_i (the term k_r,i q̇_i ω_M × z_m,i is orthogonal to z_m,i); M is the mount.
        tau += joint.reflected_inertia * ddq[i - 1];
        if (rotor_model == RotorModel::Complete) {
          tau += joint.spin_inertia * joint.rotor_axis.dot(data.domega[joint.rotor_mount]);
        }
      }
    }
    data.tau[i - 1] = tau;

    if (joint.parent > 0) {
      const Vector3<Scalar> f_in_parent = data.rotation[i] * data.f[i];
      data.f[joint.parent] += f_in_parent;
      data.mu[joint.parent] += data.rotation[i] * data.mu[i] + data.translation[i].cross(f_in_parent);
    }
  }
  return data.tau;
}

}  // namespace detail

/// Inverse dynamics: the joint-side generalised forces τ (friction excluded) for which
/// the manipulator moves with q̈ at (q, q̇), under model.gravity(). Newton–Euler over
/// augmented links (eqs 35–45), O(n), no heap allocation for float and double.
/// @param rotor_model which rotor dynamics to include (default: the complete model).
/// @return data.tau, valid until the next call with this data.
/// @throws std::invalid_argument if a size does not match the model, naming the argument.
template <class Scalar, class Q, class V, class A>
const VectorX<Scalar>& rnea(const Model<Scalar>& model, Data<Scalar>& data, const Eigen::MatrixBase<Q>& q,
                            const Eigen::MatrixBase<V>& dq, const Eigen::MatrixBase<A>& ddq,
                            RotorModel rotor_model = RotorModel::Complete) {
  detail::checkMotion(model, data, q, dq, ddq, "rnea");
  return detail::newtonEuler<true>(model, data, q, dq, ddq, static_cast<const Wrenches<Scalar>*>(nullptr),
                                   rotor_model);
}

/// Inverse dynamics as above, with external wrenches acting on the links (column i-1:
/// force and moment on link i, about the origin of frame i, in frame i).
template <class Scalar, class Q, class V, class A>
const VectorX<Scalar>& rnea(const Model<Scalar>& model, Data<Scalar>& data, const Eigen::MatrixBase<Q>& q,
                            const Eigen::MatrixBase<V>& dq, const Eigen::MatrixBase<A>& ddq,
                            const Wrenches<typename detail::NonDeduced<Scalar>::type>& external,
                            RotorModel rotor_model = RotorModel::Complete) {
  detail::checkMotion(model, data, q, dq, ddq, "rnea");
  if (external.cols() != model.dof()) {
    throw std::invalid_argument("rnea: external wrenches have " + std::to_string(external.cols()) +
                                " columns, expected " + std::to_string(model.dof()) + " (one per link)");
  }
  return detail::newtonEuler<true>(model, data, q, dq, ddq, &external, rotor_model);
}

/// h(q, q̇) = C(q, q̇) q̇ + g(q): the velocity and gravity terms of eq 19, i.e. rnea with
/// q̈ = 0. O(n), no heap allocation.
/// @return data.tau.
template <class Scalar, class Q, class V>
const VectorX<Scalar>& nonlinearEffects(const Model<Scalar>& model, Data<Scalar>& data, const Eigen::MatrixBase<Q>& q,
                                        const Eigen::MatrixBase<V>& dq, RotorModel rotor_model = RotorModel::Complete) {
  const auto zero = VectorX<Scalar>::Zero(model.dof());
  detail::checkMotion(model, data, q, dq, zero, "nonlinearEffects");
  return detail::newtonEuler<true>(model, data, q, dq, zero, static_cast<const Wrenches<Scalar>*>(nullptr),
                                   rotor_model);
}

/// g(q) of eq 18: the generalised forces that hold the manipulator at rest at q. A
/// Newton–Euler pass without velocities (about a third of rnea's work); the rotors do
/// not enter it (eq 24). @return data.tau.
template <class Scalar, class Q>
const VectorX<Scalar>& gravity(const Model<Scalar>& model, Data<Scalar>& data, const Eigen::MatrixBase<Q>& q) {
  detail::checkData(model, data, "gravity");
  detail::checkVector<Scalar>(q, model.dof(), "gravity", "q");
  return detail::newtonEuler<false>(model, data, q, q, q, static_cast<const Wrenches<Scalar>*>(nullptr),
                                    RotorModel::Rigid);
}

}  // namespace geardyn

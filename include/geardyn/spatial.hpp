/// @file
/// The spatial algebra every algorithm shares (docs/architecture.md, "Conventions").
/// One 6-vector order for the whole library, Pinocchio's: linear first. A motion is
/// [v; ω], v the velocity of the body point at the frame's origin; a force is [f; n], n the
/// moment about the frame's origin. A placement (R, r) of frame i in frame λ (its parent,
/// or the world) maps coordinates p_λ = R p_i + r.
#pragma once

#include "geardyn/types.hpp"

namespace geardyn {

template <class Scalar> using Vector6 = Eigen::Matrix<Scalar, 6, 1>;
template <class Scalar> using Matrix6 = Eigen::Matrix<Scalar, 6, 6>;
/// 6 × k columns of motions or forces (e.g. a joint's motion subspace, a Jacobian).
template <class Scalar> using Matrix6X = Eigen::Matrix<Scalar, 6, Eigen::Dynamic>;

namespace spatial {

/// S(r), the matrix of the cross product: S(r) b = r × b.
template <class Scalar> Matrix3<Scalar> skew(const Vector3<Scalar>& r) {
  Matrix3<Scalar> S;
  S << Scalar(0), -r.z(), r.y(), r.z(), Scalar(0), -r.x(), -r.y(), r.x(), Scalar(0);
  return S;
}

/// m × n, the cross product of two motions: [ω_m × v_n + v_m × ω_n; ω_m × ω_n].
template <class Scalar, class M, class N> Vector6<Scalar> crossMotion(const M& m, const N& n) {
  Vector6<Scalar> out;
  out.template head<3>() =
      m.template tail<3>().cross(n.template head<3>()) + m.template head<3>().cross(n.template tail<3>());
  out.template tail<3>() = m.template tail<3>().cross(n.template tail<3>());
  return out;
}

/// m ×* f, the cross product of a motion and a force: [ω × f; ω × n + v × f].
template <class Scalar, class M, class F> Vector6<Scalar> crossForce(const M& m, const F& f) {
  Vector6<Scalar> out;
  out.template head<3>() = m.template tail<3>().cross(f.template head<3>());
  out.template tail<3>() =
      m.template tail<3>().cross(f.template tail<3>()) + m.template head<3>().cross(f.template head<3>());
  return out;
}

/// A motion given in frame λ, seen in frame i (placed by R, r in λ): ⁱX_λ m.
template <class Scalar, class M>
Vector6<Scalar> motionToChild(const Matrix3<Scalar>& R, const Vector3<Scalar>& r, const M& m) {
  Vector6<Scalar> out;
  out.template head<3>().noalias() = R.transpose() * (m.template head<3>() - r.cross(m.template tail<3>()));
  out.template tail<3>().noalias() = R.transpose() * m.template tail<3>();
  return out;
}

/// A motion given in frame i, seen in frame λ: λX_i m.
template <class Scalar, class M>
Vector6<Scalar> motionToParent(const Matrix3<Scalar>& R, const Vector3<Scalar>& r, const M& m) {
  Vector6<Scalar> out;
  out.template tail<3>().noalias() = R * m.template tail<3>();
  out.template head<3>() = R * m.template head<3>() + r.cross(out.template tail<3>());
  return out;
}

/// A force given in frame i, seen in frame λ: λX*_i f.
template <class Scalar, class F>
Vector6<Scalar> forceToParent(const Matrix3<Scalar>& R, const Vector3<Scalar>& r, const F& f) {
  Vector6<Scalar> out;
  out.template head<3>().noalias() = R * f.template head<3>();
  out.template tail<3>() = R * f.template tail<3>() + r.cross(out.template head<3>());
  return out;
}

/// A force given in frame λ, seen in frame i: ⁱX*_λ f.
template <class Scalar, class F>
Vector6<Scalar> forceToChild(const Matrix3<Scalar>& R, const Vector3<Scalar>& r, const F& f) {
  Vector6<Scalar> out;
  out.template head<3>().noalias() = R.transpose() * f.template head<3>();
  out.template tail<3>().noalias() = R.transpose() * (f.template tail<3>() - r.cross(f.template head<3>()));
  return out;
}

/// R S Rᵀ for a symmetric S, from T = S Rᵀ: the six entries R_aᵀ T_b on and above the
/// diagonal (R_a row a of R, T_b column b of T), mirrored: 45 multiplications, not 54.
template <class Scalar> GEARDYN_INLINE Matrix3<Scalar> rotateSymmetric(const Matrix3<Scalar>& R, const Matrix3<Scalar>& S) {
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

/// A rigid body's inertia about the origin of a frame, in that frame: mass m, first moment
/// h = m c (c the centre of mass) and rotational inertia Î about the origin. As a 6 × 6
/// matrix (`matrix`) it is [m 1, S(h)ᵀ; S(h), Î].
template <class Scalar> struct Inertia {
  Scalar mass = Scalar(0);
  Vector3<Scalar> first_moment = Vector3<Scalar>::Zero();
  Matrix3<Scalar> rotational = Matrix3<Scalar>::Zero();

  /// I v = [m v − h × ω; h × v + Î ω], the momentum of the body moving with v.
  template <class M> Vector6<Scalar> operator*(const M& v) const {
    Vector6<Scalar> out;
    out.template head<3>() = mass * v.template head<3>() - first_moment.cross(v.template tail<3>());
    out.template tail<3>() = first_moment.cross(v.template head<3>()) + rotational * v.template tail<3>();
    return out;
  }

  Matrix6<Scalar> matrix() const {
    Matrix6<Scalar> I;
    writeMatrix(I);
    return I;
  }

  /// matrix(), written into I in place.
  void writeMatrix(Matrix6<Scalar>& I) const {
    const Matrix3<Scalar> H = skew(first_moment);
    I.template topLeftCorner<3, 3>() = mass * Matrix3<Scalar>::Identity();
    I.template topRightCorner<3, 3>() = H.transpose();
    I.template bottomLeftCorner<3, 3>() = H;
    I.template bottomRightCorner<3, 3>() = rotational;
  }

  /// The same body seen in frame λ, where this frame is placed by (R, r): h' = m r + R h,
  /// Î' = R Î Rᵀ + 2 (rᵀw) 1 − r wᵀ − w rᵀ with w = m r / 2 + R h (Huygens–Steiner).
  GEARDYN_INLINE Inertia toParent(const Matrix3<Scalar>& R, const Vector3<Scalar>& r) const {
    const Vector3<Scalar> Rh = R * first_moment;
    const Vector3<Scalar> w = (Scalar(0.5) * mass) * r + Rh;
    Inertia out;
    out.mass = mass;
    out.first_moment = mass * r + Rh;
    out.rotational = rotateSymmetric(R, rotational);
    const Matrix3<Scalar> rw = r * w.transpose();
    out.rotational -= rw + rw.transpose();
    out.rotational.diagonal().array() += Scalar(2) * r.dot(w);
    return out;
  }

  GEARDYN_INLINE Inertia& operator+=(const Inertia& other) {
    mass += other.mass;
    first_moment += other.first_moment;
    rotational += other.rotational;
    return *this;
  }
};

/// parent += λX*_i I ⁱX_λ: a general (articulated) 6 × 6 inertia of frame i carried to
/// frame λ, by 3×3 blocks [A B; Bᵀ C] rotated, then shifted by r (S = S(r)):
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

}  // namespace spatial
}  // namespace geardyn

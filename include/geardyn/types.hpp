/// @file
/// Basic types shared by every geardyn header: vector aliases, joint types, placements,
/// inertials, rotors and the rotor-model selector.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

/// Marks a few small helpers of the recursions for inlining into their loops, where g++ 12
/// -O3 otherwise calls them out of line (bench/README.md, "Traps"). Used sparingly: forcing
/// more of them inline makes g++ stop inlining Eigen's own small functions in the larger
/// loops (aba became 40 % slower when every spatial helper was).
#define GEARDYN_INLINE EIGEN_ALWAYS_INLINE
/// Keeps a path the common case does not take (the rows of general rotors, the mimic
/// joints' tree) out of the recursion that branches to it: inlined, it costs that recursion
/// registers and a larger stack frame on every call (bench/README.md, "Traps").
#define GEARDYN_NOINLINE EIGEN_DONT_INLINE

namespace geardyn {

template <class Scalar> using Vector3 = Eigen::Matrix<Scalar, 3, 1>;
template <class Scalar> using Matrix3 = Eigen::Matrix<Scalar, 3, 3>;
template <class Scalar> using VectorX = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
template <class Scalar> using MatrixX = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
/// One external wrench per link, column i-1 for link i: rows 0-2 the force, rows 3-5 the
/// moment about the origin of frame i, both in frame i (Pinocchio's order: linear first).
template <class Scalar> using Wrenches = Eigen::Matrix<Scalar, 6, Eigen::Dynamic>;

/// The kind of joint i.
enum class JointType {
  /// A rotation q_i = θ_i (rad) about the joint axis: one coordinate, one velocity.
  Revolute,
  /// A translation q_i = d_i (m) along the joint axis: one coordinate, one velocity.
  Prismatic,
  /// The floating base (Pinocchio's JointModelFreeFlyer): joint 1, from the world (link 0)
  /// to the trunk (link 1). Seven coordinates [x y z qx qy qz qw]: the trunk's origin in the
  /// world and the unit quaternion of its orientation (trunk to world); six velocities
  /// [v; ω], the linear velocity of the trunk's origin and the angular velocity, both in
  /// the trunk's frame; accelerations their time derivatives; generalised forces
  /// [f; n], the force and the moment about the trunk's origin, in the trunk's frame.
  FreeFlyer,
};

/// Where joint i's coordinates sit in q and its velocities in q̇, q̈ and τ (Pinocchio's
/// idx_q, nq, idx_v, nv): q.segment(idx_q, nq), q̇.segment(idx_v, nv). A mimic joint has
/// none (nq = nv = 0) and its source's idx_q and idx_v, as in Pinocchio.
struct JointCoordinates {
  int idx_q = 0;
  int nq = 1;
  int idx_v = 0;
  int nv = 1;
};

/// Which rotor dynamics an algorithm includes.
enum class RotorModel {
  /// The complete model of the paper: rotor spin coupled to the carrier's rotation
  /// (eq 23 with all four terms; eqs 38, 39, 45).
  Complete,
  /// The usual approximation (Section 4): rotors locked to their carriers as rigid
  /// bodies, plus k_r² I_m added to the diagonal of B (Γᵀ diag(I_m) Γ for coupling rows).
  /// Eq 23 without its last term.
  Approximate,
  /// Rotors locked to their carriers, no spin at all: what a model without motor
  /// data gives.
  Rigid,
};

/// The dynamic parameters of joint i (eq 31), in their order within its block
/// π_i = π[11(i-1), 11i) of the model's parameter vector π: the mass, first moment and
/// inertia of augmented link i, in frame i, about the origin of frame i (on joint i),
/// and the axial inertia I_m,i of the rotor booked to joint i (Model::bookedRotor: the
/// first whose row is one entry on joint i, whichever link carries it). The I_m of every
/// other rotor follows the 11 n entries (Model::parameterCount).
enum class Parameter {
  Mass,            ///< m_i
  FirstMomentX,    ///< m_i p_C,x (the first moment m_i p_C, about the origin of frame i)
  FirstMomentY,    ///< m_i p_C,y
  FirstMomentZ,    ///< m_i p_C,z
  InertiaXX,       ///< Î_xx (Î_i of eq 27, about the origin of frame i)
  InertiaXY,       ///< Î_xy
  InertiaXZ,       ///< Î_xz
  InertiaYY,       ///< Î_yy
  InertiaYZ,       ///< Î_yz
  InertiaZZ,       ///< Î_zz
  RotorInertia,    ///< I_m,i, 0 without a booked rotor
};

/// The number of dynamic parameters per joint, 11 (eq 31): π has 11 n entries, then one
/// per rotor not booked to a joint.
inline constexpr int kParametersPerJoint = 11;

/// The index in π of parameter `parameter` of joint i (1..n).
constexpr int parameterIndex(int joint, Parameter parameter) {
  return kParametersPerJoint * (joint - 1) + static_cast<int>(parameter);
}

/// A constant rigid placement of a child frame in a parent frame:
/// p_parent = rotation * p_child + translation.
template <class Scalar> struct Placement {
  Matrix3<Scalar> rotation = Matrix3<Scalar>::Identity();
  Vector3<Scalar> translation = Vector3<Scalar>::Zero();

  /// URDF convention: `<origin xyz rpy>`, rotation = Rz(yaw) Ry(pitch) Rx(roll).
  static Placement fromXyzRpy(const Vector3<Scalar>& xyz, const Vector3<Scalar>& rpy) {
    using Angle = Eigen::AngleAxis<Scalar>;
    Placement placement;
    placement.rotation = (Angle(rpy.z(), Vector3<Scalar>::UnitZ()) *
                          Angle(rpy.y(), Vector3<Scalar>::UnitY()) *
                          Angle(rpy.x(), Vector3<Scalar>::UnitX()))
                             .toRotationMatrix();
    placement.translation = xyz;
    return placement;
  }

  /// Composition: (this * child) places child's child in this frame's parent.
  Placement operator*(const Placement& child) const {
    Placement composed;
    composed.rotation = rotation * child.rotation;
    composed.translation = rotation * child.translation + translation;
    return composed;
  }

  template <class NewScalar> Placement<NewScalar> cast() const {
    Placement<NewScalar> out;
    out.rotation = rotation.template cast<NewScalar>();
    out.translation = translation.template cast<NewScalar>();
    return out;
  }
};

/// Standard Denavit–Hartenberg row (the paper's convention, Section 2):
/// A_{i-1,i} = Rz(θ_i) Tz(d_i) Tx(a_i) Rx(α_i). For a revolute joint q_i is added to
/// theta; for a prismatic joint q_i is added to d.
template <class Scalar> struct DHParameters {
  Scalar a = Scalar(0);
  Scalar alpha = Scalar(0);
  Scalar d = Scalar(0);
  Scalar theta = Scalar(0);
};

/// Mass properties of a rigid body in its own frame.
template <class Scalar> struct Inertial {
  Scalar mass = Scalar(0);
  /// Centre of mass, in the body's frame.
  Vector3<Scalar> com = Vector3<Scalar>::Zero();
  /// Inertia tensor about the centre of mass, in the body frame's axes.
  Matrix3<Scalar> inertia = Matrix3<Scalar>::Zero();

  template <class NewScalar> Inertial<NewScalar> cast() const {
    Inertial<NewScalar> out;
    out.mass = NewScalar(mass);
    out.com = com.template cast<NewScalar>();
    out.inertia = inertia.template cast<NewScalar>();
    return out;
  }
};

/// Range, speed and effort limits of a joint (URDF `<limit>`): q in [lower, upper]
/// (±infinity for a continuous joint), |q̇| ≤ velocity, |τ| ≤ effort. Kept with the model
/// for users; no algorithm enforces them.
template <class Scalar> struct JointLimits {
  Scalar lower = -std::numeric_limits<Scalar>::infinity();
  Scalar upper = std::numeric_limits<Scalar>::infinity();
  Scalar velocity = std::numeric_limits<Scalar>::infinity();
  Scalar effort = std::numeric_limits<Scalar>::infinity();

  template <class NewScalar> JointLimits<NewScalar> cast() const {
    JointLimits<NewScalar> out;
    out.lower = NewScalar(lower);
    out.upper = NewScalar(upper);
    out.velocity = NewScalar(velocity);
    out.effort = NewScalar(effort);
    return out;
  }
};

/// A named frame fixed to a link: every link's own frame, and frames added with
/// ModelBuilder::addFrame (e.g. the links that a URDF fixed joint merged into their parent).
template <class Scalar> struct Frame {
  std::string name;
  /// The link (0..n) the frame is fixed to.
  int link = 0;
  /// The frame's placement in the link's frame.
  Placement<Scalar> placement;

  template <class NewScalar> Frame<NewScalar> cast() const {
    Frame<NewScalar> out;
    out.name = name;
    out.link = link;
    out.placement = placement.template cast<NewScalar>();
    return out;
  }
};

/// A mimic joint (URDF `<mimic>`): its coordinate follows another joint's,
/// q = multiplier · q_source + offset, and has no coordinate of its own in q, q̇, q̈, τ.
template <class Scalar> struct Mimic {
  /// The joint it follows (1..n; in a built model the final source, itself no mimic).
  int source = 0;
  Scalar multiplier = Scalar(1);
  /// rad, or m for a prismatic joint.
  Scalar offset = Scalar(0);

  template <class NewScalar> Mimic<NewScalar> cast() const { return {source, NewScalar(multiplier), NewScalar(offset)}; }
};

/// Marks a rotor mounted on the parent link of the joint it drives (the paper's case).
inline constexpr int kParentLink = -1;

/// One entry of a rotor's coupling row: the rotor turns by `ratio` q_joint relative to its
/// mount (docs/transmissions.md).
template <class Scalar> struct CouplingTerm {
  /// The joint (1..n).
  int joint = 0;
  /// γ: rad per rad, or rad/m for a prismatic joint; any non-zero sign.
  Scalar ratio = Scalar(0);

  template <class NewScalar> CouplingTerm<NewScalar> cast() const { return {joint, NewScalar(ratio)}; }
};

/// A motor rotor (eqs 1, 2, 20). Its mass distribution is symmetric about its spin axis:
/// axial inertia I_m, transverse inertia I_t, centre on the axis. Relative to its mount it
/// turns by its coupling row, θ_r = Σ_j γ_rj q_j (docs/transmissions.md): a single gear is
/// the one-entry row {j, k_r} (eq 1), a differential two rotors with two entries each.
template <class Scalar> struct Rotor {
  /// k_r of eq 1, θ̇_m = k_r q̇, for ModelBuilder::setRotor, which makes the row
  /// {joint, gear_ratio}. Any non-zero sign; rad/m for a prismatic joint. In a built model:
  /// the ratio of a one-entry row, 0 for a row of several entries.
  Scalar gear_ratio = Scalar(1);
  /// The coupling row, for ModelBuilder::addRotor (setRotor leaves it empty and uses
  /// gear_ratio). In a built model it is always filled, joints ascending.
  std::vector<CouplingTerm<Scalar>> coupling;
  /// A name, e.g. the URDF actuator's. Empty: "rotor<r>" in a built model, r its 1-based
  /// position in Model::rotors().
  std::string name;
  /// I_m = I_m,zz of eq 20, about the spin axis (kg m²).
  Scalar axial_inertia = Scalar(0);
  /// I_t = I_m,xx = I_m,yy of eq 20 (kg m²).
  Scalar transverse_inertia = Scalar(0);
  Scalar mass = Scalar(0);
  /// The link whose frame carries the stator (0 is the base). kParentLink: the parent
  /// link of the joint of a one-entry row.
  int mount = kParentLink;
  /// Centre of the rotor, in the mount link's description frame. Default (only for a
  /// one-entry row, mounted on its joint's parent): the joint's origin.
  std::optional<Vector3<Scalar>> center;
  /// Spin axis z_m in the mount link's description frame; normalised when the model is
  /// built. Default (only for a one-entry row, mounted on its joint's parent): the
  /// joint's axis.
  std::optional<Vector3<Scalar>> axis;
  /// True when the mount link's inertial already contains this rotor as a rigid body
  /// (as CAD-derived URDFs do): only the spin coupling is added, and mass and
  /// transverse_inertia must then be zero. False: the rotor's rigid body is added to
  /// the mount link (augmentation, eq 21).
  bool rigid_body_in_mount_inertial = false;

  template <class NewScalar> Rotor<NewScalar> cast() const {
    Rotor<NewScalar> out;
    out.gear_ratio = NewScalar(gear_ratio);
    for (const CouplingTerm<Scalar>& term : coupling) out.coupling.push_back(term.template cast<NewScalar>());
    out.name = name;
    out.axial_inertia = NewScalar(axial_inertia);
    out.transverse_inertia = NewScalar(transverse_inertia);
    out.mass = NewScalar(mass);
    out.mount = mount;
    if (center) out.center = center->template cast<NewScalar>();
    if (axis) out.axis = axis->template cast<NewScalar>();
    out.rigid_body_in_mount_inertial = rigid_body_in_mount_inertial;
    return out;
  }
};

namespace detail {

/// The plain number behind a scalar: itself for float and double, the value of an
/// Eigen::AutoDiffScalar. Used by validation, which never differentiates.
template <class Scalar> auto plainValue(const Scalar& x) {
  if constexpr (std::is_arithmetic_v<Scalar>) {
    return x;
  } else {
    return plainValue(x.value());
  }
}

}  // namespace detail
}  // namespace geardyn

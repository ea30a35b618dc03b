/// @file
/// Model<Scalar>: the immutable description of a gear-driven manipulator, with its
/// augmented links (eqs 21, 27) computed once. Build one with ModelBuilder.
#pragma once

#include "geardyn/types.hpp"

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace geardyn {

template <class Scalar> class ModelBuilder;
template <class Scalar> class Model;
template <class Scalar> Model<Scalar> withParameters(const Model<Scalar>& model, const VectorX<Scalar>& parameters);

namespace detail {

/// How a joint axis lies in its frame: along a coordinate axis (its motion then costs a
/// few multiplications) or anywhere.
enum class AxisKind { X, Y, Z, General };

/// What the recursions read for joint i, packed together (Model fills it when built).
/// An internal layout for the algorithms, not an interface: it may change.
template <class Scalar> struct JointRecord {
  Matrix3<Scalar> rotation;           ///< placement(i).rotation
  Vector3<Scalar> translation;        ///< placement(i).translation
  Vector3<Scalar> axis;               ///< axis(i)
  Scalar axis_sign = Scalar(1);       ///< ±1: axis(i) = axis_sign · e_k for an aligned axis
  AxisKind axis_kind = AxisKind::General;
  JointType type = JointType::Revolute;
  int parent = 0;
  Scalar mass = Scalar(0);            ///< augmentedLink(i): m, m p_C, Î
  Vector3<Scalar> first_moment;
  Matrix3<Scalar> inertia_origin;
  int rotor_mount = -1;               ///< the mount of rotor i, -1 without a rotor
  Vector3<Scalar> rotor_axis;         ///< z_m,i in the mount's frame
  Scalar gear_ratio = Scalar(0);      ///< k_r,i (0 without a rotor)
  Scalar spin_inertia = Scalar(0);    ///< k_r,i I_m,i
  Scalar reflected_inertia = Scalar(0);  ///< k_r,i² I_m,i
  int carried_begin = 0, carried_end = 0;  ///< range of Model::carriedSpins() of link i
};

/// A rotor's spin as seen by the link that carries it (eq 38's last two terms).
template <class Scalar> struct CarriedSpin {
  int joint;                          ///< the rotor's joint j
  Vector3<Scalar> axis;               ///< z_m,j in the carrier's frame
  Scalar spin_inertia;                ///< k_r,j I_m,j
};

}  // namespace detail

/// Augmented link i: link i together with the rigid bodies of the rotors it carries
/// (Section 4). All quantities in the frame of link i (whose origin lies on joint i).
template <class Scalar> struct AugmentedLink {
  /// m_i = m_ℓ,i + Σ m_m over the rotors carried.
  Scalar mass = Scalar(0);
  /// p_C,i: the centre of mass of the augmented link.
  Vector3<Scalar> com = Vector3<Scalar>::Zero();
  /// Ī_i of eq 21: inertia about the centre of mass p_C,i.
  Matrix3<Scalar> inertia_com = Matrix3<Scalar>::Zero();
  /// m_i p_C,i: the first moment about the origin of frame i.
  Vector3<Scalar> first_moment = Vector3<Scalar>::Zero();
  /// Î_i of eq 27, taken about the origin of frame i (on joint i): Ī_i + m_i S(p_C)ᵀS(p_C).
  Matrix3<Scalar> inertia_origin = Matrix3<Scalar>::Zero();

  template <class NewScalar> AugmentedLink<NewScalar> cast() const {
    AugmentedLink<NewScalar> out;
    out.mass = NewScalar(mass);
    out.com = com.template cast<NewScalar>();
    out.inertia_com = inertia_com.template cast<NewScalar>();
    out.first_moment = first_moment.template cast<NewScalar>();
    out.inertia_origin = inertia_origin.template cast<NewScalar>();
    return out;
  }
};

/// A kinematic tree of n joints moving links 1..n over a fixed base, link 0, in the
/// paper's numbering: joint i moves link i relative to its parent link λ(i) < i, and
/// q(i-1) is its coordinate. The frame of link i has its origin on joint i's axis; it is
/// placed in the parent's frame by placement(i) and then moved by the joint (a rotation
/// q_i about axis(i), or a translation q_i along it).
///
/// Immutable once built and safe to share between threads; each thread brings its own
/// Data. All vectors are in link frames.
template <class Scalar> class Model {
 public:
  /// Number of joints n (= size of q, q̇, q̈, τ).
  int dof() const { return static_cast<int>(parents_.size()) - 1; }

  /// λ(i) for joint i in 1..n.
  int parent(int i) const { return parents_[checkJoint(i)]; }
  JointType jointType(int i) const { return types_[checkJoint(i)]; }
  /// Placement of joint i's frame (at q_i = 0) in the frame of link λ(i).
  const Placement<Scalar>& placement(int i) const { return placements_[checkJoint(i)]; }
  /// Unit axis of joint i, in frame i.
  const Vector3<Scalar>& axis(int i) const { return axes_[checkJoint(i)]; }
  const std::string& jointName(int i) const { return joint_names_[checkJoint(i)]; }
  /// Name of link i in 0..n (0 is the base).
  const std::string& linkName(int i) const { return link_names_[checkLink(i)]; }
  /// Joint (= link) index with this name; throws std::invalid_argument if unknown.
  int jointIndex(const std::string& name) const { return findName(joint_names_, name, "joint", 1); }
  int linkIndex(const std::string& name) const { return findName(link_names_, name, "link", 0); }

  /// Limits of joint i, if it has any.
  const std::optional<JointLimits<Scalar>>& limits(int i) const { return limits_[checkJoint(i)]; }
  /// Every named frame: first the frame of each link 0..n (in link order, frame k is link
  /// k's own), then the frames added to the builder, in the order they were added.
  const std::vector<Frame<Scalar>>& frames() const { return frames_; }
  /// The frame with this name (a link's or an added one); throws std::invalid_argument
  /// if unknown.
  const Frame<Scalar>& frame(const std::string& name) const {
    for (const Frame<Scalar>& frame : frames_) {
      if (frame.name == name) return frame;
    }
    throw std::invalid_argument("no frame named '" + name + "'");
  }

  /// The link's own inertial (without rotors), in frame i.
  const Inertial<Scalar>& linkInertial(int i) const { return inertials_[checkJoint(i)]; }
  /// The rotor driving joint i, resolved: mount is a link index, center and axis
  /// are set, in the mount link's frame, axis of unit length.
  const std::optional<Rotor<Scalar>>& rotor(int i) const { return rotors_[checkJoint(i)]; }
  /// Augmented link i (eqs 21, 27): link i and the rigid bodies of the rotors it carries.
  const AugmentedLink<Scalar>& augmentedLink(int i) const { return augmented_[checkJoint(i)]; }
  /// The joints whose rotors link i (0..n) carries.
  const std::vector<int>& rotorsCarriedBy(int i) const { return carried_[checkLink(i)]; }
  /// The frame in which link i was described to the builder (the Denavit–Hartenberg
  /// frame i for ModelBuilder::addDHJoint, else frame i itself), placed in frame i.
  const Placement<Scalar>& descriptionFrame(int i) const { return description_frames_[checkLink(i)]; }

  /// Entry i (1..n, entry 0 unused) packs what the recursions read for joint i; the
  /// spins carried by link i are carriedSpins()[carried_begin, carried_end). Internal
  /// layout for the algorithms: read the accessors above instead.
  const std::vector<detail::JointRecord<Scalar>>& jointRecords() const { return records_; }
  const std::vector<detail::CarriedSpin<Scalar>>& carriedSpins() const { return carried_spins_; }

  /// Gravity acceleration g_0 in the base frame (default 9.81 m/s² along −z).
  const Vector3<Scalar>& gravity() const { return gravity_; }
  /// A copy of this model under another gravity.
  Model withGravity(const Vector3<Scalar>& gravity) const {
    if (!gravity.allFinite()) throw std::invalid_argument("withGravity: gravity is not finite");
    Model copy = *this;
    copy.gravity_ = gravity;
    return copy;
  }

  /// The same model in another scalar type (float, Eigen::AutoDiffScalar, ...).
  template <class NewScalar> Model<NewScalar> cast() const {
    Model<NewScalar> out;
    out.joint_names_ = joint_names_;
    out.link_names_ = link_names_;
    out.types_ = types_;
    out.parents_ = parents_;
    out.carried_ = carried_;
    out.gravity_ = gravity_.template cast<NewScalar>();
    out.placements_ = castAll<NewScalar>(placements_);
    out.description_frames_ = castAll<NewScalar>(description_frames_);
    out.inertials_ = castAll<NewScalar>(inertials_);
    out.frames_ = castAll<NewScalar>(frames_);
    for (const auto& limits : limits_) {
      out.limits_.push_back(limits ? std::optional<JointLimits<NewScalar>>(limits->template cast<NewScalar>())
                                   : std::nullopt);
    }
    out.augmented_ = castAll<NewScalar>(augmented_);
    for (const auto& axis : axes_) out.axes_.push_back(axis.template cast<NewScalar>());
    for (const auto& rotor : rotors_) {
      out.rotors_.push_back(rotor ? std::optional<Rotor<NewScalar>>(rotor->template cast<NewScalar>())
                                  : std::nullopt);
    }
    out.pack();
    return out;
  }

 private:
  template <class> friend class Model;
  friend class ModelBuilder<Scalar>;
  friend Model withParameters<Scalar>(const Model& model, const VectorX<Scalar>& parameters);

  Model() = default;

  // Fills records_ and carried_spins_ from the description and the augmented links.
  void pack() {
    const int n = dof();
    records_.assign(n + 1, detail::JointRecord<Scalar>());
    carried_spins_.clear();
    for (int i = 0; i <= n; ++i) {
      detail::JointRecord<Scalar>& record = records_[i];
      record.carried_begin = static_cast<int>(carried_spins_.size());
      for (int j : carried_[i]) {
        const Rotor<Scalar>& rotor = *rotors_[j];
        carried_spins_.push_back({j, *rotor.axis, rotor.gear_ratio * rotor.axial_inertia});
      }
      record.carried_end = static_cast<int>(carried_spins_.size());
      if (i == 0) continue;
      record.rotation = placements_[i].rotation;
      record.translation = placements_[i].translation;
      record.axis = axes_[i];
      for (int k = 0; k < 3; ++k) {
        const Vector3<Scalar> unit = Vector3<Scalar>::Unit(k);
        if (axes_[i] == unit || axes_[i] == -unit) {
          record.axis_kind = static_cast<detail::AxisKind>(k);
          record.axis_sign = axes_[i][k];
        }
      }
      record.type = types_[i];
      record.parent = parents_[i];
      record.mass = augmented_[i].mass;
      record.first_moment = augmented_[i].first_moment;
      record.inertia_origin = augmented_[i].inertia_origin;
      if (const auto& rotor = rotors_[i]) {
        record.rotor_mount = rotor->mount;
        record.rotor_axis = *rotor->axis;
        record.gear_ratio = rotor->gear_ratio;
        record.spin_inertia = rotor->gear_ratio * rotor->axial_inertia;
        record.reflected_inertia = rotor->gear_ratio * record.spin_inertia;
      }
    }
  }

  template <class NewScalar, class T> static auto castAll(const std::vector<T>& items) {
    std::vector<decltype(items.front().template cast<NewScalar>())> out;
    out.reserve(items.size());
    for (const auto& item : items) out.push_back(item.template cast<NewScalar>());
    return out;
  }

  int checkJoint(int i) const {
    if (i < 1 || i > dof()) {
      throw std::out_of_range("joint index " + std::to_string(i) + " is not in 1.." + std::to_string(dof()));
    }
    return i;
  }
  int checkLink(int i) const {
    if (i < 0 || i > dof()) {
      throw std::out_of_range("link index " + std::to_string(i) + " is not in 0.." + std::to_string(dof()));
    }
    return i;
  }
  static int findName(const std::vector<std::string>& names, const std::string& name, const char* what,
                      int first) {
    for (int i = first; i < static_cast<int>(names.size()); ++i) {
      if (names[i] == name) return i;
    }
    throw std::invalid_argument(std::string("no ") + what + " named '" + name + "'");
  }

  // Every vector has n + 1 entries, entry i for joint/link i; entry 0 is the base
  // (its joint entries are unused).
  std::vector<std::string> joint_names_;
  std::vector<std::string> link_names_;
  std::vector<JointType> types_;
  std::vector<int> parents_;
  std::vector<Placement<Scalar>> placements_;
  std::vector<Vector3<Scalar>> axes_;
  std::vector<Inertial<Scalar>> inertials_;
  std::vector<Placement<Scalar>> description_frames_;
  std::vector<std::optional<Rotor<Scalar>>> rotors_;
  std::vector<std::optional<JointLimits<Scalar>>> limits_;
  std::vector<Frame<Scalar>> frames_;
  std::vector<AugmentedLink<Scalar>> augmented_;
  std::vector<std::vector<int>> carried_;
  std::vector<detail::JointRecord<Scalar>> records_;
  std::vector<detail::CarriedSpin<Scalar>> carried_spins_;
  Vector3<Scalar> gravity_ = Vector3<Scalar>(Scalar(0), Scalar(0), Scalar(-9.81));
};

}  // namespace geardyn

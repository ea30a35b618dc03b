/// @file
/// Model<Scalar>: the immutable description of a gear-driven manipulator, with its
/// augmented links (eqs 21, 27) computed once. Build one with ModelBuilder.
#pragma once

#include "geardyn/spatial.hpp"
#include "geardyn/types.hpp"

#include <memory>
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
  /// The first joint of the run ending at i: run_first..i are consecutive, each the parent
  /// of the next (1 for every joint of a chain). An ancestor walk visits a run at a time.
  int run_first = 0;
  int idx_q = 0, idx_v = 0, nv = 1;   ///< coordinates(i)
  spatial::Inertia<Scalar> body;      ///< augmentedLink(i): m, m p_C, Î about the origin of frame i
  /// The rotor whose first coupling entry rides on joint i's own terms (the first rotor
  /// whose row starts with joint i), or -1: an index in Model::rotorRecords().
  int rotor = -1;
  int carried_begin = 0, carried_end = 0;  ///< the rotorRecords() that link i carries
};

/// One entry of a rotor's coupling row, packed: θ̇_r gains ratio · q̇[idx_v].
template <class Scalar> struct CouplingEntry {
  int joint = 0;                      ///< j
  int idx_v = 0;                      ///< q̇_j's index in q̇
  Scalar ratio = Scalar(0);           ///< γ_rj
};

/// What the recursions read for one rotor r (Model fills it when built): its mount, its
/// spin axis and inertia, and its coupling row θ̇_r = Σ_j γ_rj q̇_j (eqs 1, 2, 20;
/// docs/transmissions.md). Model::rotorRecords() lists them by mount, so that the rotors
/// a link carries are consecutive.
template <class Scalar> struct RotorRecord {
  int mount = 0;                      ///< the link M carrying its stator
  Vector3<Scalar> axis;               ///< z_m, in the mount's frame
  Scalar axial_inertia = Scalar(0);   ///< I_m
  int entries_begin = 0, entries_end = 0;  ///< its row in Model::couplingEntries()
  /// The row's first entry, inline: its joint j, q̇_j's index, γ_rj, γ_rj I_m, γ_rj² I_m.
  int joint = 0, idx_v = 0;
  Scalar gear_ratio = Scalar(0), spin_inertia = Scalar(0), reflected_inertia = Scalar(0);
  /// Whether the first entry rides on its joint's own terms (JointRecord::rotor); every
  /// other entry, and every entry of a rotor that does not ride, is added on its own.
  bool rides = false;
  /// Whether rnea and the regressor take it on the general path (Model::generalRotors()): a
  /// row of several entries, or a first entry that does not ride. Its θ̇_r, θ̈_r then come
  /// from one pass over the rows (detail::generalRotorRates) and rnea adds its torque along
  /// the row after the backward recursion. Else it is the paper's rotor, one entry k on the
  /// joint it rides: k q̇, k q̈ where they are needed (eqs 1, 45), its torque at that joint
  /// in the backward recursion (eq 39), as before coupling rows.
  bool general = true;
  int parameter = 0;                  ///< the index of its I_m in π
  int index = 0;                      ///< its position in Model::rotors()
};

/// Where entry k of the tree's configuration or velocity (Model::tree) comes from: entry
/// `index` of the model's q (q̇, q̈), times `scale`, plus `offset` (0 for velocities). The
/// velocity map is the constant P = ∂q_tree/∂q of the mimic joints (docs/transmissions.md).
template <class Scalar> struct TreeCoordinate {
  int index = 0;
  Scalar scale = Scalar(1);
  Scalar offset = Scalar(0);
};

/// Everything the builder is told about joint i and link i, in one record (entry 0 holds
/// the base's name and description frame).
template <class Scalar> struct JointDescription {
  std::string name;
  std::string link_name;
  JointType type = JointType::Revolute;
  int parent = -1;
  Placement<Scalar> placement;
  Vector3<Scalar> axis = Vector3<Scalar>::UnitZ();
  Inertial<Scalar> inertial;
  Placement<Scalar> description_frame;
  /// Given with ModelBuilder::setRotor; in a built model, the rotor booked to joint i.
  std::optional<Rotor<Scalar>> rotor;
  std::optional<JointLimits<Scalar>> limits;
  /// Given with ModelBuilder::setMimic; in a built model, resolved to an independent source.
  std::optional<Mimic<Scalar>> mimic;
  JointCoordinates coordinates;

  template <class NewScalar> JointDescription<NewScalar> cast() const {
    JointDescription<NewScalar> out;
    out.name = name;
    out.link_name = link_name;
    out.type = type;
    out.parent = parent;
    out.placement = placement.template cast<NewScalar>();
    out.axis = axis.template cast<NewScalar>();
    out.inertial = inertial.template cast<NewScalar>();
    out.description_frame = description_frame.template cast<NewScalar>();
    if (rotor) out.rotor = rotor->template cast<NewScalar>();
    if (limits) out.limits = limits->template cast<NewScalar>();
    if (mimic) out.mimic = mimic->template cast<NewScalar>();
    out.coordinates = coordinates;
    return out;
  }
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

/// A kinematic tree of n joints moving links 1..n over a base, link 0, in the paper's
/// numbering: joint i moves link i relative to its parent link λ(i) < i. The frame of link
/// i has its origin on joint i's axis; it is placed in the parent's frame by placement(i)
/// and then moved by the joint (a rotation q_i about axis(i), a translation q_i along it,
/// or for a free-flyer any motion). Joint i's coordinates are q.segment(idx_q, nq) and its
/// velocities q̇.segment(idx_v, nv) (coordinates(i)); q has nq() entries, q̇, q̈ and τ nv().
///
/// Link 0 is fixed. With a floating base (hasFloatingBase()), joint 1 is a free-flyer from
/// link 0, the world, to link 1, the trunk, and every other joint descends from the trunk.
///
/// Immutable once built and safe to share between threads; each thread brings its own
/// Data. All vectors are in link frames.
template <class Scalar> class Model {
 public:
  /// Number of joints n: joints 1..n, links 0..n.
  int jointCount() const { return static_cast<int>(joints_.size()) - 1; }
  /// Size of a configuration q (7 for a free-flyer, 1 for every other joint).
  int nq() const { return nq_; }
  /// Size of q̇, q̈ and τ, the degrees of freedom (6 for a free-flyer, 1 for every other joint).
  int nv() const { return nv_; }
  /// Whether joint 1 is a free-flyer (JointType::FreeFlyer).
  bool hasFloatingBase() const { return jointCount() > 0 && joints_[1].type == JointType::FreeFlyer; }
  /// Where joint i's coordinates and velocities sit in q, q̇, q̈ and τ.
  const JointCoordinates& coordinates(int i) const { return joints_[checkJoint(i)].coordinates; }

  /// Whether some joint is a mimic joint (ModelBuilder::setMimic).
  bool hasMimicJoints() const { return tree_ != nullptr; }
  /// Joint i's mimic relation, q_i = multiplier · q_source + offset with an independent
  /// source, if joint i is a mimic joint.
  const std::optional<Mimic<Scalar>>& mimic(int i) const { return joints_[checkJoint(i)].mimic; }
  /// The same robot with every mimic joint independent: every algorithm runs on it, from
  /// q_tree = P q + c, and projects its results onto the independent coordinates (τ = Pᵀ
  /// τ_tree, B = Pᵀ B_tree P, ...: virtual work, as Pinocchio's mimic joints;
  /// docs/transmissions.md). The model itself when it has no mimic joint.
  const Model& tree() const { return tree_ ? *tree_ : *this; }

  /// λ(i) for joint i in 1..n.
  int parent(int i) const { return joints_[checkJoint(i)].parent; }
  JointType jointType(int i) const { return joints_[checkJoint(i)].type; }
  /// Placement of joint i's frame (at q_i = 0) in the frame of link λ(i) (identity for a
  /// free-flyer).
  const Placement<Scalar>& placement(int i) const { return joints_[checkJoint(i)].placement; }
  /// Unit axis of joint i, in frame i (unused for a free-flyer).
  const Vector3<Scalar>& axis(int i) const { return joints_[checkJoint(i)].axis; }
  const std::string& jointName(int i) const { return joints_[checkJoint(i)].name; }
  /// Name of link i in 0..n (0 is the base).
  const std::string& linkName(int i) const { return joints_[checkLink(i)].link_name; }
  /// Joint (= link) index with this name; throws std::invalid_argument if unknown.
  int jointIndex(const std::string& name) const { return findName(name, &detail::JointDescription<Scalar>::name, "joint", 1); }
  int linkIndex(const std::string& name) const {
    return findName(name, &detail::JointDescription<Scalar>::link_name, "link", 0);
  }

  /// The joint numbers of `names`, a list of joint names in another order (e.g. Pinocchio's
  /// model.names without "universe"): entry k is the geardyn joint named names[k]. Joint
  /// orders differ on trees (docs/architecture.md); match joints by name with this.
  /// @throws std::invalid_argument naming the first name that is no joint of the model.
  std::vector<int> jointIndices(const std::vector<std::string>& names) const {
    std::vector<int> indices;
    indices.reserve(names.size());
    for (const std::string& name : names) indices.push_back(jointIndex(name));
    return indices;
  }

  /// Limits of joint i, if it has any.
  const std::optional<JointLimits<Scalar>>& limits(int i) const { return joints_[checkJoint(i)].limits; }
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
  const Inertial<Scalar>& linkInertial(int i) const { return joints_[checkJoint(i)].inertial; }
  /// The rotor booked to joint i (bookedRotor(i)), resolved: mount is a link index,
  /// center and axis are set, in the mount link's frame, axis of unit length.
  const std::optional<Rotor<Scalar>>& rotor(int i) const { return joints_[checkJoint(i)].rotor; }
  /// Every rotor, resolved as rotor(i) is, with its coupling row: first those given with
  /// ModelBuilder::setRotor in joint order, then those given with addRotor in their order.
  const std::vector<Rotor<Scalar>>& rotors() const { return rotors_; }
  /// The position in rotors() of the rotor booked to joint i: the first whose row is one
  /// entry on joint i, its I_m the entry Im_i of π; -1 if none.
  int bookedRotor(int i) const { return booked_[checkJoint(i)]; }
  /// The size of π: 11 per joint, then one I_m per rotor not booked to a joint.
  int parameterCount() const { return kParametersPerJoint * jointCount() + unbooked_rotors_; }
  /// Augmented link i (eqs 21, 27): link i and the rigid bodies of the rotors it carries.
  const AugmentedLink<Scalar>& augmentedLink(int i) const { return augmented_[checkJoint(i)]; }
  /// The rotors (positions in rotors()) that link i (0..n) carries.
  const std::vector<int>& rotorsCarriedBy(int i) const { return carried_[checkLink(i)]; }
  /// The frame in which link i was described to the builder (the Denavit–Hartenberg
  /// frame i for ModelBuilder::addDHJoint, else frame i itself), placed in frame i.
  const Placement<Scalar>& descriptionFrame(int i) const { return joints_[checkLink(i)].description_frame; }

  /// Entry i (1..n, entry 0 unused) packs what the recursions read for joint i; the
  /// rotors carried by link i are rotorRecords()[carried_begin, carried_end). Internal
  /// layout for the algorithms: read the accessors above instead.
  const std::vector<detail::JointRecord<Scalar>>& jointRecords() const { return records_; }
  const std::vector<detail::RotorRecord<Scalar>>& rotorRecords() const { return rotor_records_; }
  /// With mimic joints: entry k of tree().nq() (tree().nv()) coordinates, from q (q̇).
  const std::vector<detail::TreeCoordinate<Scalar>>& treeConfigurationMap() const { return tree_q_map_; }
  const std::vector<detail::TreeCoordinate<Scalar>>& treeVelocityMap() const { return tree_v_map_; }
  /// Every rotor's coupling row, rotor by rotor (RotorRecord::entries_begin..entries_end).
  const std::vector<detail::CouplingEntry<Scalar>>& couplingEntries() const { return coupling_entries_; }
  /// The rotorRecords() on the general path (RotorRecord::general), ascending.
  const std::vector<int>& generalRotors() const { return general_rotors_; }

  /// Gravity acceleration g_0 in the world frame, the frame of link 0 (default 9.81 m/s²
  /// along −z).
  const Vector3<Scalar>& gravity() const { return gravity_; }
  /// A copy of this model under another gravity.
  Model withGravity(const Vector3<Scalar>& gravity) const {
    if (!gravity.allFinite()) throw std::invalid_argument("withGravity: gravity is not finite");
    Model copy = *this;
    copy.gravity_ = gravity;
    if (tree_) copy.tree_ = std::make_shared<const Model>(tree_->withGravity(gravity));
    return copy;
  }

  /// The same model in another scalar type (float, Eigen::AutoDiffScalar, ...).
  template <class NewScalar> Model<NewScalar> cast() const {
    Model<NewScalar> out;
    out.joints_ = castAll<NewScalar>(joints_);
    out.rotors_ = castAll<NewScalar>(rotors_);
    out.booked_ = booked_;
    out.carried_ = carried_;
    out.gravity_ = gravity_.template cast<NewScalar>();
    out.frames_ = castAll<NewScalar>(frames_);
    out.augmented_ = castAll<NewScalar>(augmented_);
    if (tree_) out.tree_ = std::make_shared<const Model<NewScalar>>(tree_->template cast<NewScalar>());
    out.pack();
    return out;
  }

 private:
  template <class> friend class Model;
  friend class ModelBuilder<Scalar>;
  friend Model withParameters<Scalar>(const Model& model, const VectorX<Scalar>& parameters);

  Model() = default;

  // Fills the coordinates, records_, rotor_records_ and general_rotors_ from the description
  // and the augmented links.
  void pack() {
    const int n = jointCount();
    nq_ = nv_ = 0;
    for (int i = 1; i <= n; ++i) {
      if (joints_[i].mimic) continue;
      JointCoordinates& c = joints_[i].coordinates;
      const bool free = joints_[i].type == JointType::FreeFlyer;
      c = {nq_, free ? 7 : 1, nv_, free ? 6 : 1};
      nq_ += c.nq;
      nv_ += c.nv;
    }
    if (tree_) {
      packMimicJoints();
      return;
    }
    records_.assign(n + 1, detail::JointRecord<Scalar>());
    rotor_records_.clear();
    coupling_entries_.clear();
    const std::vector<int> parameter = rotorParameters();
    for (int i = 0; i <= n; ++i) {
      detail::JointRecord<Scalar>& record = records_[i];
      record.carried_begin = static_cast<int>(rotor_records_.size());
      for (int r : carried_[i]) packRotor(r, i, parameter[r]);
      record.carried_end = static_cast<int>(rotor_records_.size());
      if (i == 0) continue;
      const detail::JointDescription<Scalar>& joint = joints_[i];
      record.rotation = joint.placement.rotation;
      record.translation = joint.placement.translation;
      record.axis = joint.axis;
      for (int k = 0; k < 3; ++k) {
        const Vector3<Scalar> unit = Vector3<Scalar>::Unit(k);
        if (joint.axis == unit || joint.axis == -unit) {
          record.axis_kind = static_cast<detail::AxisKind>(k);
          record.axis_sign = joint.axis[k];
        }
      }
      record.type = joint.type;
      record.parent = joint.parent;
      record.run_first = i > 1 && joint.parent == i - 1 ? records_[i - 1].run_first : i;
      record.idx_q = joint.coordinates.idx_q;
      record.idx_v = joint.coordinates.idx_v;
      record.nv = joint.coordinates.nv;
      record.body.mass = augmented_[i].mass;
      record.body.first_moment = augmented_[i].first_moment;
      record.body.rotational = augmented_[i].inertia_origin;
    }
    general_rotors_.clear();
    for (int r = 0; r < static_cast<int>(rotor_records_.size()); ++r) {
      detail::RotorRecord<Scalar>& spin = rotor_records_[r];
      spin.general = !spin.rides || spin.entries_end - spin.entries_begin > 1;
      if (spin.general) general_rotors_.push_back(r);
    }
  }

  // Each rotor's I_m entry in π: the booked rotor's in its joint's block, the others' after
  // the 11 n (parameterCount); also the booked rotor's copy that rotor(i) returns.
  std::vector<int> rotorParameters() {
    const int n = jointCount();
    std::vector<int> parameter(rotors_.size(), -1);
    for (int i = 1; i <= n; ++i) {
      joints_[i].rotor.reset();
      if (booked_[i] < 0) continue;
      joints_[i].rotor = rotors_[booked_[i]];
      parameter[booked_[i]] = parameterIndex(i, Parameter::RotorInertia);
    }
    unbooked_rotors_ = 0;
    for (int& entry : parameter) {
      if (entry < 0) entry = kParametersPerJoint * n + unbooked_rotors_++;
    }
    return parameter;
  }

  // Appends rotor r, carried by link `mount`, to rotor_records_ with its row; the first
  // rotor whose row starts with a joint rides on it (JointRecord::rotor).
  void packRotor(int r, int mount, int parameter) {
    const Rotor<Scalar>& rotor = rotors_[r];
    detail::RotorRecord<Scalar> spin;
    spin.index = r;
    spin.mount = mount;
    spin.axis = *rotor.axis;
    spin.axial_inertia = rotor.axial_inertia;
    spin.entries_begin = static_cast<int>(coupling_entries_.size());
    for (const CouplingTerm<Scalar>& term : rotor.coupling) {
      coupling_entries_.push_back({term.joint, joints_[term.joint].coordinates.idx_v, term.ratio});
    }
    spin.entries_end = static_cast<int>(coupling_entries_.size());
    const detail::CouplingEntry<Scalar>& first = coupling_entries_[spin.entries_begin];
    spin.joint = first.joint;
    spin.idx_v = first.idx_v;
    spin.gear_ratio = first.ratio;
    spin.spin_inertia = first.ratio * rotor.axial_inertia;
    spin.reflected_inertia = first.ratio * spin.spin_inertia;
    spin.rides = records_[first.joint].rotor < 0;
    if (spin.rides) records_[first.joint].rotor = static_cast<int>(rotor_records_.size());
    spin.parameter = parameter;
    rotor_records_.push_back(spin);
  }

  // With mimic joints: their coordinates (their sources', none of their own), the maps
  // from q to the tree's coordinates, and the tree's records, which the algorithms read
  // through tree().
  void packMimicJoints() {
    const Model& tree = *tree_;
    tree_q_map_.assign(tree.nq(), {});
    tree_v_map_.assign(tree.nv(), {});
    for (int i = 1; i <= jointCount(); ++i) {
      const JointCoordinates& own = tree.joints_[i].coordinates;
      const std::optional<Mimic<Scalar>>& mimic = joints_[i].mimic;
      const JointCoordinates& source = joints_[mimic ? mimic->source : i].coordinates;
      if (mimic) joints_[i].coordinates = {source.idx_q, 0, source.idx_v, 0};
      for (int k = 0; k < own.nq; ++k) {
        tree_q_map_[own.idx_q + k] = {source.idx_q + k, mimic ? mimic->multiplier : Scalar(1), mimic ? mimic->offset : Scalar(0)};
      }
      for (int k = 0; k < own.nv; ++k) {
        tree_v_map_[own.idx_v + k] = {source.idx_v + k, mimic ? mimic->multiplier : Scalar(1), Scalar(0)};
      }
    }
    records_ = tree.records_;
    rotor_records_ = tree.rotor_records_;
    coupling_entries_ = tree.coupling_entries_;
    general_rotors_ = tree.general_rotors_;
    unbooked_rotors_ = tree.unbooked_rotors_;
  }

  template <class NewScalar, class T> static auto castAll(const std::vector<T>& items) {
    std::vector<decltype(items.front().template cast<NewScalar>())> out;
    out.reserve(items.size());
    for (const auto& item : items) out.push_back(item.template cast<NewScalar>());
    return out;
  }

  int checkJoint(int i) const {
    if (i < 1 || i > jointCount()) {
      throw std::out_of_range("joint index " + std::to_string(i) + " is not in 1.." + std::to_string(jointCount()));
    }
    return i;
  }
  int checkLink(int i) const {
    if (i < 0 || i > jointCount()) {
      throw std::out_of_range("link index " + std::to_string(i) + " is not in 0.." + std::to_string(jointCount()));
    }
    return i;
  }
  int findName(const std::string& name, std::string detail::JointDescription<Scalar>::*field, const char* what,
               int first) const {
    for (int i = first; i < static_cast<int>(joints_.size()); ++i) {
      if (joints_[i].*field == name) return i;
    }
    throw std::invalid_argument(std::string("no ") + what + " named '" + name + "'");
  }

  // Entry i for joint and link i; entry 0 is the base (its joint fields are unused).
  std::vector<detail::JointDescription<Scalar>> joints_;
  std::vector<Frame<Scalar>> frames_;
  std::vector<AugmentedLink<Scalar>> augmented_;
  std::vector<Rotor<Scalar>> rotors_;
  std::vector<int> booked_;                // entry i: bookedRotor(i); entry 0 unused (-1)
  std::vector<std::vector<int>> carried_;  // entry i: rotorsCarriedBy(i)
  std::vector<detail::JointRecord<Scalar>> records_;
  std::vector<detail::RotorRecord<Scalar>> rotor_records_;
  std::vector<detail::CouplingEntry<Scalar>> coupling_entries_;
  std::vector<int> general_rotors_;
  int nq_ = 0, nv_ = 0, unbooked_rotors_ = 0;
  // With mimic joints: the tree (every joint independent) and the maps onto it.
  std::shared_ptr<const Model> tree_;
  std::vector<detail::TreeCoordinate<Scalar>> tree_q_map_, tree_v_map_;
  Vector3<Scalar> gravity_ = Vector3<Scalar>(Scalar(0), Scalar(0), Scalar(-9.81));
};

}  // namespace geardyn

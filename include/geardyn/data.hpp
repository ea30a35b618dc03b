/// @file
/// Data<Scalar>: the preallocated workspace of the algorithms, one per thread.
#pragma once

#include "geardyn/model.hpp"
#include "geardyn/spatial.hpp"

#include <algorithm>
#include <string>
#include <vector>

namespace geardyn {

/// Workspace for one Model. Algorithms write here and allocate nothing; the results of
/// the last call stay readable. Entry i of each vector is link i (0 = the base), all in
/// frame i.
template <class Scalar> struct Data {
  explicit Data(const Model<Scalar>& model)
      : joint_count(model.jointCount()),
        nq(model.nq()),
        nv(model.nv()),
        rotation(joint_count + 1, Matrix3<Scalar>::Identity()),
        translation(joint_count + 1, Vector3<Scalar>::Zero()),
        world(joint_count + 1),
        motion_subspace(Matrix6X<Scalar>::Zero(6, nv)),
        omega(joint_count + 1, Vector3<Scalar>::Zero()),
        domega(joint_count + 1, Vector3<Scalar>::Zero()),
        ddp(joint_count + 1, Vector3<Scalar>::Zero()),
        f(joint_count + 1, Vector3<Scalar>::Zero()),
        mu(joint_count + 1, Vector3<Scalar>::Zero()),
        velocity(joint_count + 1, Vector3<Scalar>::Zero()),
        rotor_rate(VectorX<Scalar>::Zero(model.rotorRecords().size())),
        rotor_acceleration(VectorX<Scalar>::Zero(model.rotorRecords().size())),
        tau(VectorX<Scalar>::Zero(nv)),
        nle(VectorX<Scalar>::Zero(nv)),
        g(VectorX<Scalar>::Zero(nv)),
        velocity_terms(VectorX<Scalar>::Zero(nv)),
        mass_matrix(MatrixX<Scalar>::Zero(nv, nv)),
        mass_matrix_factor(MatrixX<Scalar>::Zero(nv, nv)),
        coriolis(MatrixX<Scalar>::Zero(nv, nv)),
        ddq(VectorX<Scalar>::Zero(nv)),
        composite(joint_count + 1),
        link_velocity(Matrix6X<Scalar>::Zero(6, joint_count + 1)),
        link_acceleration(Matrix6X<Scalar>::Zero(6, joint_count + 1)),
        subtree_inertia(joint_count + 1),
        total_mass(0),
        com(Vector3<Scalar>::Zero()),
        com_velocity(Vector3<Scalar>::Zero()),
        com_acceleration(Vector3<Scalar>::Zero()),
        com_jacobian(Eigen::Matrix<Scalar, 3, Eigen::Dynamic>::Zero(3, nv)),
        centroidal_momentum(Vector6<Scalar>::Zero()),
        centroidal_momentum_matrix(Matrix6X<Scalar>::Zero(6, nv)),
        regressor(MatrixX<Scalar>::Zero(nv, model.parameterCount())),
        aba_workspace(model) {
    if (!model.hasMimicJoints()) return;
    tree.emplace_back(model.tree());
    tree_q = VectorX<Scalar>::Zero(model.tree().nq());
    tree_v = tree_a = VectorX<Scalar>::Zero(model.tree().nv());
    tree_jacobian = Matrix6X<Scalar>::Zero(6, model.tree().nv());
  }

  /// The model this workspace was made for: its number of joints, nq and nv.
  int joint_count, nq, nv;

  // ---- kinematics (kinematics.hpp), written by every algorithm ----
  /// R^{λ(i)}_i(q), r_{λ(i),i}(q): orientation and origin of frame i in its parent's frame.
  std::vector<Matrix3<Scalar>> rotation;
  std::vector<Vector3<Scalar>> translation;
  /// Placement of frame i in the world, the frame of link 0 (massMatrix, coriolisMatrix,
  /// regressor, potentialEnergy).
  std::vector<Placement<Scalar>> world;
  /// S: every joint's motion subspace in the world, [linear; angular] about the world's
  /// origin, joint i in columns idx_v..idx_v+nv (massMatrix, coriolisMatrix, regressor).
  Matrix6X<Scalar> motion_subspace;
  // ---- end ----

  // ---- Newton–Euler (rnea.hpp), all in frame i ----
  /// ω_i, ω̇_i (eqs 40, 42).
  std::vector<Vector3<Scalar>> omega, domega;
  /// p̈_i − g_0 (eq 43, gravity folded in as a base acceleration).
  std::vector<Vector3<Scalar>> ddp;
  /// f_i, μ_i (eqs 35, 38): force and moment exerted on augmented link i by its parent,
  /// the moment about the origin of frame i.
  std::vector<Vector3<Scalar>> f, mu;
  /// ṗ_i: velocity of the origin of frame i (kineticEnergy).
  std::vector<Vector3<Scalar>> velocity;
  /// θ̇ = Γ q̇ and θ̈ = Γ q̈: each rotor's rate and acceleration relative to its mount, in
  /// the order of Model::rotorRecords(), scratch of the call that wrote them. rnea, its parts
  /// and the regressor write only the general rotors' (Model::generalRotors(); the paper's
  /// rotors' are k q̇, k q̈, computed where they are needed); coriolisMatrix, aba, the
  /// kinetic energy and the centroidal momentum write every rotor's θ̇ (detail::rotorRates).
  VectorX<Scalar> rotor_rate, rotor_acceleration;
  // ---- end ----

  // ---- results: each algorithm writes its own ----
  /// τ of the last rnea call.
  VectorX<Scalar> tau;
  /// h(q, q̇) = C(q, q̇) q̇ + g(q) of the last nonlinearEffects call (and of forwardDynamics).
  VectorX<Scalar> nle;
  /// g(q) of the last gravity call.
  VectorX<Scalar> g;
  /// C(q, q̇) q̇ of the last velocityTerms call.
  VectorX<Scalar> velocity_terms;
  /// B(q) of the last massMatrix call (eq 14; both triangles filled; also forwardDynamics).
  MatrixX<Scalar> mass_matrix;
  /// The Cholesky factor L of B (lower triangle, B = L Lᵀ) of the last forwardDynamics call.
  MatrixX<Scalar> mass_matrix_factor;
  /// C(q, q̇) of the last coriolisMatrix call.
  MatrixX<Scalar> coriolis;
  /// q̈ of the last forwardDynamics or aba call.
  VectorX<Scalar> ddq;
  // ---- end ----

  /// The composite rigid body of the subtree of link i, about the origin of frame i, in
  /// frame i (massMatrix).
  std::vector<spatial::Inertia<Scalar>> composite;

  // ---- frame kinematics (frames.hpp, centroidal.hpp) ----
  /// Column i: v_i, the spatial velocity [v; ω] of link i in frame i (v: of the body point
  /// at the origin of frame i; Pinocchio's data.v[i]); column 0, the world's, is zero
  /// (forwardKinematics with v, frameJacobianTimeVariation, centerOfMass with v,
  /// centroidalMomentum).
  Matrix6X<Scalar> link_velocity;
  /// Column i: a_i = v̇_i, the spatial acceleration of link i in frame i, without gravity
  /// (Pinocchio's data.a[i]; forwardKinematics and centerOfMass with a).
  Matrix6X<Scalar> link_acceleration;
  /// The augmented links of the subtree of link i together, about the world's origin in
  /// world axes (centerOfMassJacobian, centroidalMomentumMatrix; entry 0 the whole robot).
  std::vector<spatial::Inertia<Scalar>> subtree_inertia;
  /// The mass of augmented links 1..n (the moving bodies) and their centre of mass, its
  /// velocity and acceleration, in the world (centerOfMass, centerOfMassJacobian,
  /// centroidalMomentum, centroidalMomentumMatrix).
  Scalar total_mass;
  Vector3<Scalar> com, com_velocity, com_acceleration;
  /// J_com (3 × nv): ċ = J_com v (centerOfMassJacobian).
  Eigen::Matrix<Scalar, 3, Eigen::Dynamic> com_jacobian;
  /// h_G = [linear; angular about the centre of mass], world axes (centroidalMomentum;
  /// Pinocchio's data.hg).
  Vector6<Scalar> centroidal_momentum;
  /// A_G (6 × nv): h_G = A_G v (centroidalMomentumMatrix; Pinocchio's data.Ag).
  Matrix6X<Scalar> centroidal_momentum_matrix;
  // ---- end ----

  // ---- regressor (regressor.hpp) ----
  /// Y(q, q̇, q̈) of the last regressor call: nv × Model::parameterCount(), τ = Y π (eqs 32–34).
  MatrixX<Scalar> regressor;
  // ---- end ----

  // ---- coriolisMatrix workspace ----
  /// Scratch of coriolisMatrix (coriolis.hpp), in the world: each link's motion and the
  /// composite quantities of its subtree. Internal layout, may change.
  struct CoriolisWorkspace {
    explicit CoriolisWorkspace(int links, int nv)
        : velocity(Matrix6X<Scalar>::Zero(6, links)),
          axis_rate(Matrix6X<Scalar>::Zero(6, nv)),
          body(links),
          momentum(Eigen::Matrix<Scalar, 3, Eigen::Dynamic>::Zero(3, links)),
          coupling(links, Matrix3<Scalar>::Zero()),
          spin_moment(Eigen::Matrix<Scalar, 3, Eigen::Dynamic>::Zero(3, links)),
          spin_momentum(Eigen::Matrix<Scalar, 3, Eigen::Dynamic>::Zero(3, links)) {}
    /// Spatial velocity of link i [v_O; ω] (v_O: of the body point at the world's origin).
    Matrix6X<Scalar> velocity;
    /// Ṡ, the time derivative of data.motion_subspace.
    Matrix6X<Scalar> axis_rate;
    /// Composite of the subtree of link i about the world's origin: its inertia, linear
    /// momentum, and the top-left block of the Coriolis factor B.
    std::vector<spatial::Inertia<Scalar>> body;
    Eigen::Matrix<Scalar, 3, Eigen::Dynamic> momentum;
    std::vector<Matrix3<Scalar>> coupling;
    /// Rotor i on its joint's parent M (Complete): ½ s_i ω_M × z_i and s_i z_i, the
    /// rotor's terms in column and row i, folded into the backward walk of joint i.
    Eigen::Matrix<Scalar, 3, Eigen::Dynamic> spin_moment, spin_momentum;
  };
  /// Made with the constructor (this default initialiser runs there, after nv).
  CoriolisWorkspace coriolis_workspace{joint_count + 1, nv};
  // ---- end ----

  // ---- aba workspace ----
  /// Scratch of aba (aba.hpp, docs/aba.md). Internal layout, may change. Entry i is link i
  /// (0 = the base), in frame i; 6-vectors are [linear; angular]: motions of the frame's
  /// origin, forces with their moment about it. A rotor mounted on a link other than its
  /// joint's parent (and not the base) opens a "port", its q̈, carried through the
  /// articulated bodies on the tree path between the joint and the mount (docs/aba.md §4);
  /// that structure depends only on the model and is laid out here once.
  struct AbaWorkspace {
    template <class T> using Aligned = std::vector<T, Eigen::aligned_allocator<T>>;
    using Vector6 = geardyn::Vector6<Scalar>;
    using Matrix6 = geardyn::Matrix6<Scalar>;

    explicit AbaWorkspace(const Model<Scalar>& model) {
      const int n = model.jointCount();
      const auto& joints = model.jointRecords();
      const auto& rotors = model.rotorRecords();
      const auto& entries = model.couplingEntries();
      velocity.assign(n + 1, Vector6::Zero());
      bias_acceleration = acceleration = bias_force = U = velocity;
      inertia.assign(n + 1, Matrix6::Zero());
      D_inverse = u = self_inertia = VectorX<Scalar>::Zero(n + 1);
      parents.assign(n + 1, 0);
      mounts.assign(n + 1, -1);
      std::vector<int> depth(n + 1, 0);
      for (int j = 1; j <= n; ++j) {
        parents[j] = joints[j].parent;
        mounts[j] = joints[j].rotor >= 0 ? rotors[joints[j].rotor].mount : -1;
        depth[j] = depth[parents[j]] + 1;
      }
      const auto meet = [&](int a, int b) {  // the lowest link whose subtree holds links a and b
        while (a != b) {
          if (depth[a] >= depth[b]) a = parents[a]; else b = parents[b];
        }
        return a;
      };
      // Each coupling entry on the independent joint it moves: an entry on a mimic joint d
      // (q_d = m q_s + c) is γ m on its source s (docs/aba.md, A17).
      std::vector<int> entry_joint(entries.size());
      std::vector<Scalar> entry_ratio(entries.size());
      for (std::size_t e = 0; e < entries.size(); ++e) {
        const auto& mimic = model.mimic(entries[e].joint);
        entry_joint[e] = mimic ? mimic->source : entries[e].joint;
        entry_ratio[e] = mimic ? entries[e].ratio * mimic->multiplier : entries[e].ratio;
      }
      // What each joint's q̈ couples to beyond its own reduction (docs/aba.md §4, and
      // docs/transmissions.md): the mounts of its spins that do not ride on it (A12), the
      // other joints of its rotors' rows (their I_m γ γ) and the parents of its mimic
      // joints (A17). Self terms I_m γ² go to D; the ports of mimic joints also pass
      // through the mimic joints' own links (`passes`).
      std::vector<std::vector<int>> reach(n + 1), passes(n + 1);
      entry_slot.assign(entries.size(), -1);
      entry_spin = VectorX<Scalar>::Zero(static_cast<Eigen::Index>(entries.size()));
      // A riding first entry (the paper's one-entry code, on a joint that is no mimic joint)
      // is reduced with its joint (A9) and needs no port when its mount is the joint's parent.
      const auto rides = [&](const auto& rotor, int e) {
        return rotor.rides && e == rotor.entries_begin && !model.mimic(entries[e].joint);
      };
      for (const auto& rotor : rotors) {
        for (int e = rotor.entries_begin; e < rotor.entries_end; ++e) {
          const int j = entry_joint[e];
          const bool riding = rides(rotor, e);
          entry_spin[e] = entry_ratio[e] * rotor.axial_inertia;
          if (!riding) self_inertia[j] += entry_spin[e] * entry_ratio[e];
          if (rotor.mount != 0 && !(riding && rotor.mount == parents[j])) reach[j].push_back(rotor.mount);
          for (int f = rotor.entries_begin; f < rotor.entries_end; ++f) {
            if (entry_joint[f] != j) reach[j].push_back(entry_joint[f]);
            else if (f > e) self_inertia[j] += Scalar(2) * entry_spin[e] * entry_ratio[f];
          }
        }
      }
      for (int d = 1; d <= n; ++d) {
        if (const auto& mimic = model.mimic(d)) {
          reach[mimic->source].push_back(parents[d]);
          passes[mimic->source].push_back(d);
        }
      }
      joint_port.assign(n + 1, -1);
      std::vector<std::vector<int>> lists(n + 1);  // the ports of each link
      const auto addToPath = [&](int from, int to, int port) {
        for (int l = from;; l = parents[l]) {
          if (std::find(lists[l].begin(), lists[l].end(), port) == lists[l].end()) lists[l].push_back(port);
          if (l == to) break;
        }
      };
      for (int j = 1; j <= n; ++j) {
        if (reach[j].empty()) continue;
        int top = j;
        for (int link : reach[j]) top = meet(top, link);
        const int port = static_cast<int>(port_joint.size());
        port_joint.push_back(j);
        port_meet.push_back(top);
        joint_port[j] = port;
        for (int link : reach[j]) addToPath(link, top, port);
        for (int link : passes[j]) addToPath(link, top, port);
        if (top != j) addToPath(parents[j], top, port);
      }
      const auto slotOf = [&](int link, int port) {
        for (int k = 0; k < static_cast<int>(lists[link].size()); ++k) {
          if (lists[link][k] == port) return k;
        }
        return -1;
      };
      ports_begin.assign(n + 2, 0);
      square_begin.assign(n + 2, 0);
      own_slot.assign(n + 1, -1);
      new_slot.assign(n + 1, -1);
      for (int i = 0; i <= n; ++i) {
        const int r = static_cast<int>(lists[i].size());
        ports_begin[i + 1] = ports_begin[i] + r;
        square_begin[i + 1] = square_begin[i] + r * r;
        for (int port : lists[i]) {
          ports.push_back(port);
          const bool ends_here = port_meet[port] == i;
          const bool own = port_joint[port] == i;  // merged into joint i's own equation (A14)
          closes_here.push_back(ends_here && !own);
          slot_in_parent.push_back(ends_here || own ? -1 : slotOf(parents[i], port));
        }
        if (i == 0 || joint_port[i] < 0) continue;
        const int port = joint_port[i];
        own_slot[i] = slotOf(i, port);
        if (port_meet[port] != i) new_slot[i] = slotOf(parents[i], port);
      }
      // Each coupling entry's slot at its rotor's mount (A12), the rows' cross terms
      // I_m γ_j γ_k, at the lowest link that holds both joints' ports, and each mimic
      // joint's slot of its source's port (A17).
      for (const auto& rotor : rotors) {
        for (int e = rotor.entries_begin; e < rotor.entries_end; ++e) {
          const int j = entry_joint[e];
          if (rotor.mount != 0 && !(rides(rotor, e) && rotor.mount == parents[j])) {
            entry_slot[e] = slotOf(rotor.mount, joint_port[j]);
          }
          for (int f = e + 1; f < rotor.entries_end; ++f) {
            const int k = entry_joint[f];
            if (k == j) continue;
            const int link = meet(j, k);
            cross.push_back({link, slotOf(link, joint_port[j]), slotOf(link, joint_port[k]), entry_spin[e] * entry_ratio[f]});
          }
        }
      }
      mimic_slot.assign(n + 1, -1);
      for (int d = 1; d <= n; ++d) {
        if (const auto& mimic = model.mimic(d)) mimic_slot[d] = slotOf(d, joint_port[mimic->source]);
      }
      std::sort(cross.begin(), cross.end(), [](const Cross& a, const Cross& b) { return a.link < b.link; });
      cross_begin.assign(n + 2, 0);
      for (const Cross& term : cross) ++cross_begin[term.link + 1];
      for (int i = 0; i <= n; ++i) cross_begin[i + 1] += cross_begin[i];
      const int total = ports_begin[n + 1];
      port_coupling = Eigen::Matrix<Scalar, 6, Eigen::Dynamic>::Zero(6, total);
      port_inertia = VectorX<Scalar>::Zero(square_begin[n + 1]);
      port_bias = port_U = VectorX<Scalar>::Zero(total);
    }

    /// v_i, c_i = v_i × S_i q̇_i, a_i: spatial velocity, velocity-product and total
    /// spatial acceleration of link i.
    Aligned<Vector6> velocity, bias_acceleration, acceleration;
    /// p^A_i, I^A_i: articulated bias force and inertia; U_i, 1/D_i, u_i: joint i's
    /// reduction (docs/aba.md, A9).
    Aligned<Vector6> bias_force, U;
    Aligned<Matrix6> inertia;
    VectorX<Scalar> D_inverse, u;

    /// The model this structure was laid out for (aba checks it).
    std::vector<int> parents, mounts;
    /// Port p: q̈ of joint port_joint[p], closed at link port_meet[p] (the lowest link
    /// whose subtree holds the joint and all it couples to). joint_port[j]: joint j's port or -1.
    std::vector<int> port_joint, port_meet, joint_port;
    /// The ports of link i are ports[ports_begin[i] .. ports_begin[i+1]) (its slots);
    /// for each: whether it closes at i (A13), its slot in the parent's list (or -1).
    std::vector<int> ports_begin, ports, slot_in_parent;
    std::vector<bool> closes_here;
    /// Joint i's own port: its slot at link i, where it merges into joint i's equation
    /// (something it couples to lies in i's subtree), and at λ(i) when joint i's transfer
    /// opens it (its meet lies above i).
    std::vector<int> own_slot, new_slot;
    /// Each coupling entry's slot at its rotor's mount, where its spin couples to the
    /// mount's rotation (A12), or -1 (it rides on its joint, or the mount is the base);
    /// and its γ I_m on the independent joint it moves (γ m I_m on a mimic joint's source).
    std::vector<int> entry_slot;
    VectorX<Scalar> entry_spin;
    /// Mimic joint d: the slot of its source's port at link d, where d's motion m S_d q̈_s
    /// enters that port (A17); -1 for the other joints.
    std::vector<int> mimic_slot;
    /// I_m γ_j γ_k between two joints of a row, added to L at `link` (slots a, b there).
    struct Cross {
      int link, a, b;
      Scalar value;
    };
    std::vector<Cross> cross;
    /// The cross terms of link i: cross[cross_begin[i] .. cross_begin[i+1]).
    std::vector<int> cross_begin;
    /// Σ I_m γ_jj² of the entries on joint j that do not ride on it (its D).
    VectorX<Scalar> self_inertia;
    /// The port blocks of link i's articulated body: K (6 × r, columns ports_begin),
    /// L (r × r, stored from square_begin[i]), b (r); U of joint i for its ports.
    Eigen::Matrix<Scalar, 6, Eigen::Dynamic> port_coupling;
    std::vector<int> square_begin;
    VectorX<Scalar> port_inertia, port_bias, port_U;
  };
  /// Made with the model by Data's constructor (its last initialiser).
  AbaWorkspace aba_workspace;
  // ---- end ----

  // ---- mimic joints ----
  /// With mimic joints, one entry: the workspace of Model::tree(), where every algorithm
  /// runs before its results are projected here (empty without mimic joints).
  std::vector<Data> tree;
  /// The tree's q, q̇ and q̈ of the last call (Model::treeConfigurationMap, treeVelocityMap).
  VectorX<Scalar> tree_q, tree_v, tree_a;
  /// A frame Jacobian of the tree (frameJacobian, frameJacobianTimeVariation).
  Matrix6X<Scalar> tree_jacobian;
  // ---- end ----
};

}  // namespace geardyn

/// @file
/// Data<Scalar>: the preallocated workspace of the algorithms, one per thread.
#pragma once

#include "geardyn/model.hpp"


#include <vector>

namespace geardyn {

/// Workspace for one Model. Algorithms write here and allocate nothing; the results of
/// the last call stay readable. Entry i of each vector is link i (0 = the base), all in
/// frame i.
template <class Scalar> struct Data {
  explicit Data(const Model<Scalar>& model)
      : dof(model.dof()),
        rotation(dof + 1, Matrix3<Scalar>::Identity()),
        translation(dof + 1, Vector3<Scalar>::Zero()),
        omega(dof + 1, Vector3<Scalar>::Zero()),
        domega(dof + 1, Vector3<Scalar>::Zero()),
        ddp(dof + 1, Vector3<Scalar>::Zero()),
        f(dof + 1, Vector3<Scalar>::Zero()),
        mu(dof + 1, Vector3<Scalar>::Zero()),
        tau(VectorX<Scalar>::Zero(dof)),
        mass_matrix(MatrixX<Scalar>::Zero(dof, dof)),
        coriolis(MatrixX<Scalar>::Zero(dof, dof)),
        ddq(VectorX<Scalar>::Zero(dof)),
        velocity(dof + 1, Vector3<Scalar>::Zero()),
        world(dof + 1),
        composite_mass(dof + 1, Scalar(0)),
        composite_first_moment(dof + 1, Vector3<Scalar>::Zero()),
        composite_inertia(dof + 1, Matrix3<Scalar>::Zero()),
        motion_subspace(Eigen::Matrix<Scalar, 6, Eigen::Dynamic>::Zero(6, dof + 1)),
        regressor(MatrixX<Scalar>::Zero(dof, kParametersPerJoint * dof)),
        aba_workspace(model) {}

  /// The number of joints of the model this workspace was made for.
  int dof;
  /// R^{λ(i)}_i(q): orientation of frame i in the frame of its parent.
  std::vector<Matrix3<Scalar>> rotation;
  /// r_{λ(i),i}(q): origin of frame i in the frame of its parent.
  std::vector<Vector3<Scalar>> translation;
  /// ω_i, ω̇_i (eqs 40, 42).
  std::vector<Vector3<Scalar>> omega, domega;
  /// p̈_i − g_0 (eq 43, gravity folded in as a base acceleration).
  std::vector<Vector3<Scalar>> ddp;
  /// f_i, μ_i (eqs 35, 38): force and moment exerted on augmented link i by its parent,
  /// the moment about the origin of frame i.
  std::vector<Vector3<Scalar>> f, mu;
  /// The generalised forces of the last inverse dynamics call (rnea, gravity,
  /// nonlinearEffects).
  VectorX<Scalar> tau;
  /// B(q) of the last massMatrix call (eq 14; both triangles filled); after
  /// forwardDynamics, B's Cholesky factor (lower triangle).
  MatrixX<Scalar> mass_matrix;
  /// C(q, q̇) of the last coriolisMatrix call.
  MatrixX<Scalar> coriolis;
  /// q̈ of the last forward dynamics call.
  VectorX<Scalar> ddq;

  // ---- massMatrix, energies and forwardDynamics workspace (dynamics.hpp) ----
  /// ṗ_i: velocity of the origin of frame i (kineticEnergy).
  std::vector<Vector3<Scalar>> velocity;
  /// Placement of frame i in the base frame (potentialEnergy, regressor, massMatrix).
  std::vector<Placement<Scalar>> world;
  /// Composite rigid body of the subtree of link i, about the origin of frame i, in
  /// frame i: mass, first moment, inertia (massMatrix).
  std::vector<Scalar> composite_mass;
  std::vector<Vector3<Scalar>> composite_first_moment;
  std::vector<Matrix3<Scalar>> composite_inertia;
  /// S_i: joint i's motion at unit rate in the base frame, [a_i; p_i × a_i] (revolute) or
  /// [0; a_i] (prismatic), a_i its axis, p_i the origin of frame i (massMatrix, regressor).
  Eigen::Matrix<Scalar, 6, Eigen::Dynamic> motion_subspace;
  // ---- end ----

  // ---- regressor (regressor.hpp) ----
  /// Y(q, q̇, q̈) of the last regressor call: n × 11n, τ = Y π (eqs 32–34).
  MatrixX<Scalar> regressor;
  // ---- end ----

  // ---- coriolisMatrix workspace ----
  /// Scratch of coriolisMatrix (coriolis.hpp): the motion of every link in the base frame
  /// and the composite quantities of the subtree of each link. Internal layout, may change.
  struct CoriolisWorkspace {
    explicit CoriolisWorkspace(int dof)
        : rotation(dof + 1, Matrix3<Scalar>::Identity()),
          origin(Eigen::Matrix<Scalar, 3, Eigen::Dynamic>::Zero(3, dof + 1)),
          velocity(Eigen::Matrix<Scalar, 6, Eigen::Dynamic>::Zero(6, dof + 1)),
          axis(Eigen::Matrix<Scalar, 6, Eigen::Dynamic>::Zero(6, dof + 1)),
          axis_rate(Eigen::Matrix<Scalar, 6, Eigen::Dynamic>::Zero(6, dof + 1)),
          mass(VectorX<Scalar>::Zero(dof + 1)),
          first_moment(Eigen::Matrix<Scalar, 3, Eigen::Dynamic>::Zero(3, dof + 1)),
          momentum(Eigen::Matrix<Scalar, 3, Eigen::Dynamic>::Zero(3, dof + 1)),
          inertia(dof + 1, Matrix3<Scalar>::Zero()),
          coupling(dof + 1, Matrix3<Scalar>::Zero()),
          spin_moment(Eigen::Matrix<Scalar, 3, Eigen::Dynamic>::Zero(3, dof + 1)),
          spin_momentum(Eigen::Matrix<Scalar, 3, Eigen::Dynamic>::Zero(3, dof + 1)) {}
    /// R^0_i and p^0_i: orientation and origin of frame i in the base frame.
    std::vector<Matrix3<Scalar>> rotation;
    Eigen::Matrix<Scalar, 3, Eigen::Dynamic> origin;
    /// Spatial velocity of link i [ω; v_O] (v_O: of the point at the base origin).
    Eigen::Matrix<Scalar, 6, Eigen::Dynamic> velocity;
    /// Column i of the base-frame Jacobian, S_i, and its time derivative Ṡ_i.
    Eigen::Matrix<Scalar, 6, Eigen::Dynamic> axis, axis_rate;
    /// Composite of the subtree of link i about the base origin: mass, first moment,
    /// linear momentum, inertia Î_O, and the top-left block of the Coriolis factor B.
    VectorX<Scalar> mass;
    Eigen::Matrix<Scalar, 3, Eigen::Dynamic> first_moment, momentum;
    std::vector<Matrix3<Scalar>> inertia, coupling;
    /// Rotor i on its joint's parent M (Complete): ½ s_i ω_M × z_i and s_i z_i, the
    /// rotor's terms in column and row i, folded into the backward walk of joint i.
    Eigen::Matrix<Scalar, 3, Eigen::Dynamic> spin_moment, spin_momentum;
  };
  /// Made with the constructor (this default initialiser runs there, after dof).
  CoriolisWorkspace coriolis_workspace{dof};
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
    using Vector6 = Eigen::Matrix<Scalar, 6, 1>;
    using Matrix6 = Eigen::Matrix<Scalar, 6, 6>;

    explicit AbaWorkspace(const Model<Scalar>& model) {
      const int n = model.dof();
      const auto& joints = model.jointRecords();
      velocity.assign(n + 1, Vector6::Zero());
      bias_acceleration = acceleration = bias_force = U = velocity;
      inertia.assign(n + 1, Matrix6::Zero());
      D_inverse = u = VectorX<Scalar>::Zero(n + 1);
      parents.assign(n + 1, 0);
      mounts.assign(n + 1, -1);
      joint_port.assign(n + 1, -1);
      std::vector<int> depth(n + 1, 0);
      std::vector<std::vector<int>> lists(n + 1);  // the ports of each link, ascending
      for (int j = 1; j <= n; ++j) {
        parents[j] = joints[j].parent;
        mounts[j] = joints[j].rotor_mount;
        depth[j] = depth[parents[j]] + 1;
      }
      for (int j = 1; j <= n; ++j) {
        const int mount = mounts[j];
        if (mount <= 0 || mount == parents[j]) continue;  // no port: no rotor, the base, the parent
        const int port = static_cast<int>(port_joint.size());
        int a = j, b = mount;  // meet: the lowest link whose subtree holds link j and the mount
        while (a != b) {
          if (depth[a] >= depth[b]) a = parents[a]; else b = parents[b];
        }
        port_joint.push_back(j);
        port_meet.push_back(a);
        joint_port[j] = port;
        for (int l = mount;; l = parents[l]) {
          lists[l].push_back(port);
          if (l == a) break;
        }
        if (a != j) {
          for (int l = parents[j]; l != a; l = parents[l]) lists[l].push_back(port);
        }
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
      mount_slot.assign(n + 1, -1);
      for (int i = 0; i <= n; ++i) {
        const int r = static_cast<int>(lists[i].size());
        ports_begin[i + 1] = ports_begin[i] + r;
        square_begin[i + 1] = square_begin[i] + r * r;
        for (int port : lists[i]) {
          ports.push_back(port);
          const bool ends_here = port_meet[port] == i;
          closes_here.push_back(ends_here && port_joint[port] != i);
          slot_in_parent.push_back(ends_here ? -1 : slotOf(parents[i], port));
        }
        if (i == 0) continue;
        if (joint_port[i] >= 0) {
          const int port = joint_port[i];
          if (port_meet[port] == i) own_slot[i] = slotOf(i, port);
          else new_slot[i] = slotOf(parents[i], port);
          mount_slot[i] = slotOf(mounts[i], port);
        }
      }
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
    /// Port p: q̈ of joint port_joint[p], closed at link port_meet[p] (the lowest common
    /// ancestor of the joint's link and the mount). joint_port[j]: joint j's port or -1.
    std::vector<int> port_joint, port_meet, joint_port;
    /// The ports of link i are ports[ports_begin[i] .. ports_begin[i+1]) (its slots);
    /// for each: whether it closes at i (A13), its slot in the parent's list (or -1).
    std::vector<int> ports_begin, ports, slot_in_parent;
    std::vector<bool> closes_here;
    /// Joint i's own port: its slot at link i when it is reduced with joint i (the mount
    /// in i's subtree), or at λ(i) when joint i's transfer opens it; and at the mount.
    std::vector<int> own_slot, new_slot, mount_slot;
    /// The port blocks of link i's articulated body: K (6 × r, columns ports_begin),
    /// L (r × r, stored from square_begin[i]), b (r); U of joint i for its ports.
    Eigen::Matrix<Scalar, 6, Eigen::Dynamic> port_coupling;
    std::vector<int> square_begin;
    VectorX<Scalar> port_inertia, port_bias, port_U;
  };
  /// Made with the model by Data's constructor (its last initialiser).
  AbaWorkspace aba_workspace;
  // ---- end ----
};

}  // namespace geardyn

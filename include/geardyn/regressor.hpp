/// @file
/// The linear parametrisation of Section 5: τ = Y(q, q̇, q̈) π with 11 parameters per joint
/// (eqs 30–34), the model's parameter vector π, base parameters, and identification by
/// least squares.
#pragma once

#include "geardyn/builder.hpp"
#include "geardyn/configuration.hpp"
#include "geardyn/data.hpp"
#include "geardyn/dynamics.hpp"
#include "geardyn/model.hpp"
#include "geardyn/rnea.hpp"

#include <Eigen/QR>
#include <Eigen/SVD>

#include <cmath>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace geardyn {

/// π: the dynamic parameters of every joint, block i-1 (entries 11(i-1)..11i-1) for joint i
/// in the order of Parameter (eq 31): m_i, m_i p_C (x, y, z), Î_i (xx, xy, xz, yy, yz, zz)
/// of augmented link i (eqs 21, 27) in frame i about the origin of frame i — which lies on
/// joint i, as the paper's origin of frame i-1 does — and I_m,i of the rotor booked to
/// joint i (0 without one); then the I_m of each rotor not booked to a joint, in the order of
/// Model::rotors() (Model::parameterCount entries in all).
template <class Scalar> VectorX<Scalar> parameters(const Model<Scalar>& model) {
  const int n = model.jointCount();
  VectorX<Scalar> pi = VectorX<Scalar>::Zero(model.parameterCount());
  for (int i = 1; i <= n; ++i) {
    const AugmentedLink<Scalar>& link = model.augmentedLink(i);
    const Matrix3<Scalar>& I = link.inertia_origin;
    pi.template segment<kParametersPerJoint - 1>(parameterIndex(i, Parameter::Mass))
        << link.mass, link.first_moment, I(0, 0), I(0, 1), I(0, 2), I(1, 1), I(1, 2), I(2, 2);
  }
  for (const detail::RotorRecord<Scalar>& rotor : model.rotorRecords()) pi[rotor.parameter] = rotor.axial_inertia;
  return pi;
}

/// The names of π's entries: m1, mx1, my1, mz1, Ixx1, Ixy1, Ixz1, Iyy1, Iyz1, Izz1, Im1,
/// m2, ... (the number is the joint's), then Im_<rotor name> for each rotor not booked to a
/// joint.
template <class Scalar> std::vector<std::string> parameterNames(const Model<Scalar>& model) {
  static const char* const kNames[kParametersPerJoint] = {"m",   "mx",  "my",  "mz",  "Ixx", "Ixy",
                                                          "Ixz", "Iyy", "Iyz", "Izz", "Im"};
  std::vector<std::string> names;
  for (int i = 1; i <= model.jointCount(); ++i) {
    for (const char* name : kNames) names.push_back(name + std::to_string(i));
  }
  names.resize(model.parameterCount());
  for (const detail::RotorRecord<Scalar>& rotor : model.rotorRecords()) {
    if (rotor.parameter >= kParametersPerJoint * model.jointCount()) {
      names[rotor.parameter] = "Im_" + model.rotors()[rotor.index].name;
    }
  }
  return names;
}

/// A copy of `model` whose dynamic parameters are π (as `parameters` orders them), the
/// kinematics, rotors' coupling rows and mounts unchanged: parameters(withParameters(m, π))
/// == π exactly. Augmented link i becomes link i's inertial, so each rotor's rigid body
/// counts as part of its mount's inertial (Rotor::rigid_body_in_mount_inertial).
/// @throws std::invalid_argument if π has the wrong size or describes a link that is not
/// physical (checked as ModelBuilder checks a link), a negative I_m, or an I_m for a joint
/// without a booked rotor; the message names the joint, link or rotor.
template <class Scalar> Model<Scalar> withParameters(const Model<Scalar>& model, const VectorX<Scalar>& parameters) {
  const int n = model.jointCount();
  if (parameters.size() != model.parameterCount()) {
    throw std::invalid_argument("withParameters: the parameter vector has " + std::to_string(parameters.size()) +
                                " entries, expected " + std::to_string(model.parameterCount()) +
                                " (11 per joint, then one per rotor not booked to a joint)");
  }
  Model<Scalar> out = model;
  for (int i = 1; i <= n; ++i) {
    const auto p = parameters.template segment<kParametersPerJoint>(parameterIndex(i, Parameter::Mass));
    const std::string link = "link " + std::to_string(i) + " ('" + model.linkName(i) + "')";
    AugmentedLink<Scalar>& augmented = out.augmented_[i];
    augmented.mass = p[0];
    augmented.first_moment = p.template segment<3>(1);
    augmented.inertia_origin << p[4], p[5], p[6], p[5], p[7], p[8], p[6], p[8], p[9];
    const bool massless = !(detail::plainValue(augmented.mass) > 0);
    if (massless && detail::plainValue(augmented.first_moment.cwiseAbs().maxCoeff()) != 0) {
      throw std::invalid_argument("withParameters: " + link + " has a first moment but no mass");
    }
    augmented.com = massless ? Vector3<Scalar>::Zero() : Vector3<Scalar>(augmented.first_moment / augmented.mass);
    augmented.inertia_com = augmented.inertia_origin - augmented.mass * (augmented.com.squaredNorm() * Matrix3<Scalar>::Identity() -
                                                                         augmented.com * augmented.com.transpose());
    Inertial<Scalar>& inertial = out.joints_[i].inertial;
    inertial.mass = augmented.mass;
    inertial.com = augmented.com;
    inertial.inertia = augmented.inertia_com;
    ModelBuilder<Scalar>::checkInertial(inertial, "withParameters: " + link);
    if (model.bookedRotor(i) < 0 && detail::plainValue(p[static_cast<int>(Parameter::RotorInertia)]) != 0) {
      throw std::invalid_argument("withParameters: joint " + std::to_string(i) + " ('" + model.jointName(i) +
                                  "') has no rotor, so Im" + std::to_string(i) + " must be 0");
    }
  }
  const std::vector<std::string> names = parameterNames(model);
  for (const detail::RotorRecord<Scalar>& record : model.rotorRecords()) {
    const Scalar& rotor_inertia = parameters[record.parameter];
    if (!(detail::plainValue(rotor_inertia) >= 0) || !std::isfinite(detail::plainValue(rotor_inertia))) {
      const int joint = record.parameter / kParametersPerJoint + 1;
      const std::string owner = joint <= n ? "joint " + std::to_string(joint) + " ('" + model.jointName(joint) + "')"
                                           : "rotor '" + model.rotors()[record.index].name + "'";
      throw std::invalid_argument("withParameters: " + owner + ": rotor inertia " + names[record.parameter] +
                                  " must be finite and >= 0");
    }
    Rotor<Scalar>& rotor = out.rotors_[record.index];
    rotor.axial_inertia = rotor_inertia;
    rotor.transverse_inertia = Scalar(0);
    rotor.mass = Scalar(0);
    rotor.rigid_body_in_mount_inertial = true;
  }
  if (model.hasMimicJoints()) out.tree_ = std::make_shared<const Model<Scalar>>(withParameters(model.tree(), parameters));
  out.pack();
  return out;
}

/// The regressor Y(q, q̇, q̈) of eqs 32–34: τ = Y π for π = parameters(model), in the
/// chosen rotor model (Complete by default; Approximate keeps only γ_rj θ̈_r in rotor r's
/// I_m column, Rigid none). Row j, block i (columns 11(i-1)..11i-2) is joint j's share of the
/// wrench of augmented link i alone (eqs 35, 38 with unit parameters), non-zero only when
/// j is i or an ancestor: block upper-triangular for a chain (eq 34). The I_m column of
/// rotor r (11i-1 for the rotor booked to joint i, else after the 11 n) holds its spin:
/// γ_rj ω̇_m,rᵀ z_m,r in the row of each joint j of its coupling row (eq 39) and the spin
/// moment θ̈_r z_m,r + θ̇_r ω_M × z_m,r of eq 38 in the rows of the mount M and its
/// ancestors. One pass over the links and, for each, over its ancestors: O(n d) for a tree
/// of depth d, no heap allocation.
/// @return data.regressor (nv × Model::parameterCount()), valid until the next call with this data.
/// @throws std::invalid_argument if a size does not match the model, naming the argument.
template <class Scalar, class Q, class V, class A>
const MatrixX<Scalar>& regressor(const Model<Scalar>& model, Data<Scalar>& data, const Eigen::MatrixBase<Q>& q,
                                 const Eigen::MatrixBase<V>& dq, const Eigen::MatrixBase<A>& ddq,
                                 RotorModel rotor_model = RotorModel::Complete) {
  detail::checkMotion(model, data, q, dq, ddq, "regressor");
  if (model.hasMimicJoints()) {
    regressor(model.tree(), data.tree[0], detail::treeConfiguration(model, data, q),
              detail::treeVelocity(model, dq, data.tree_v), detail::treeVelocity(model, ddq, data.tree_a), rotor_model);
    detail::reduceMatrix(model, data.tree[0].regressor, data.regressor, true, false);
    return data.regressor;
  }
  const int n = model.jointCount();
  const auto& joints = model.jointRecords();
  const auto& rotors = model.rotorRecords();
  const Matrix6X<Scalar>& S = data.motion_subspace;
  MatrixX<Scalar>& Y = data.regressor;
  Y.setZero();

  detail::placeLinks(model, data, q, detail::kSubspaces);  // frame i and S_i in the world
  if (rotor_model != RotorModel::Rigid && !model.generalRotors().empty()) {
    detail::generalRotorRates(model, dq, ddq, data);
  }
  data.omega[0].setZero();
  data.domega[0].setZero();
  data.ddp[0] = -model.gravity();
  for (int i = 1; i <= n; ++i) {
    const detail::JointRecord<Scalar>& joint = joints[i];
    detail::propagateMotion(joint, data, i, dq, ddq);  // (40)–(43)
    const Vector3<Scalar>& omega = data.omega[i];
    const Vector3<Scalar>& domega = data.domega[i];
    const Vector3<Scalar>& ddp = data.ddp[i];
    const Placement<Scalar>& world = data.world[i];

    // The wrench [f; μ] of augmented link i alone, about the origin of frame i, per unit
    // parameter: f = m p̈ + ω̇ × h + ω × (ω × h) = m p̈ + G h (35, 44) and
    // μ = Î ω̇ + ω × Î ω + h × p̈ (38). Column k of `inertia_moment` is μ for Î = E_k, the
    // symmetric unit tensor of entry k (xx, xy, xz, yy, yz, zz).
    const Matrix3<Scalar> G = spatial::skew(domega) + spatial::skew(omega) * spatial::skew(omega);
    Eigen::Matrix<Scalar, 3, 6> inertia_moment;
    static constexpr int kRow[6] = {0, 0, 0, 1, 1, 2}, kCol[6] = {0, 1, 2, 1, 2, 2};
    for (int k = 0; k < 6; ++k) {
      const int a = kRow[k], b = kCol[k];
      Vector3<Scalar> E_domega = Vector3<Scalar>::Zero(), E_omega = Vector3<Scalar>::Zero();
      E_domega[a] = domega[b];
      E_domega[b] = domega[a];
      E_omega[a] = omega[b];
      E_omega[b] = omega[a];
      inertia_moment.col(k) = E_domega + omega.cross(E_omega);
    }

    // Each column c of joint i and of its ancestors takes the share [v; w]ᵀ [f; μ], with
    // [v; w] its motion S_c seen at the origin p_i of frame i, in frame i: w = a and
    // v = a × (p_i − p_j) for a revolute axis a through p_j, w = 0 and v = a for a prismatic
    // one (for a joint i of one velocity, a is joint i's axis in frame i and p_i lies on it).
    const Matrix3<Scalar> to_frame_i = world.rotation.transpose();
    for (int j = i; j > 0; j = joints[j].parent) {
      for (int c = joints[j].idx_v; c < joints[j].idx_v + joints[j].nv; ++c) {
        const bool turns = joints[j].type == JointType::Revolute ||
                           (joints[j].type == JointType::FreeFlyer && c - joints[j].idx_v >= 3);
        Vector3<Scalar> v = Vector3<Scalar>::Zero(), w = Vector3<Scalar>::Zero();
        if (j == i && joint.nv == 1) {
          (turns ? w : v) = joint.axis;
        } else {
          w = to_frame_i * S.col(c).template tail<3>();
          v = to_frame_i * (S.col(c).template head<3>() + S.col(c).template tail<3>().cross(world.translation));
        }
        auto row = Y.row(c).template segment<kParametersPerJoint - 1>(parameterIndex(i, Parameter::Mass));
        row[0] = v.dot(ddp);
        row.template segment<3>(1) = G.transpose() * v + ddp.cross(w);
        if (!turns) continue;
        row.template segment<6>(4) = inertia_moment.transpose() * w;
      }
    }
    // A rotor r carried by link i: its spin moment θ̈_r z_m + θ̇_r ω_i × z_m per unit I_m,r
    // (eq 38's last terms), in the world, shared by every column of i and its ancestors as
    // S_c,ωᵀ times it (zero for the columns that do not turn).
    for (int r = joint.carried_begin; rotor_model == RotorModel::Complete && r < joint.carried_end; ++r) {
      const detail::RotorRecord<Scalar>& rotor = rotors[r];
      const detail::SpinRates<Scalar> spin = detail::spinRates(rotor, r, dq, ddq, data);
      const Vector3<Scalar> moment =
          world.rotation * (spin.acceleration * rotor.axis + spin.rate * omega.cross(rotor.axis));
      auto column = Y.col(rotor.parameter);
      detail::forEachAncestorRun(joints, i, [&](int begin, int length) {
        for (int c = begin; c < begin + length; ++c) column[c] += S.col(c).template tail<3>().dot(moment);
      });
    }
  }

  // Each rotor's own term of (39) along its row: γ_rj ω̇_mᵀ z_m = γ_rj (θ̈_r + z_mᵀ ω̇_M) (45)
  // in row j.
  if (rotor_model == RotorModel::Rigid) return Y;
  const auto& entries = model.couplingEntries();
  for (int r = 0; r < static_cast<int>(rotors.size()); ++r) {
    const detail::RotorRecord<Scalar>& rotor = rotors[r];
    Scalar own = detail::spinRates(rotor, r, dq, ddq, data).acceleration;
    if (rotor_model == RotorModel::Complete) own += rotor.axis.dot(data.domega[rotor.mount]);
    for (int e = rotor.entries_begin; e < rotor.entries_end; ++e) Y(entries[e].idx_v, rotor.parameter) += entries[e].ratio * own;
  }
  return Y;
}

/// The settings of baseParameters.
struct BaseParameterOptions {
  /// The rotor model whose regressor is reduced.
  RotorModel rotor_model = RotorModel::Complete;
  /// Model::parameterCount() flags, one per entry of π: false for a parameter known to be zero (left out of
  /// every combination). Empty: all free.
  std::vector<bool> free;
  /// Random states (q, q̇, q̈) stacked; each gives nv rows. At least this many, and at
  /// least enough for twice as many rows as π has entries (a model with few coordinates and
  /// many links, mimic joints or rotors needs more states than rows per state).
  int samples = 40;
  /// Relative rank tolerance, on columns scaled to unit norm; ≤ 0: √ε of the scalar type.
  double tolerance = 0;
  /// Seed of the random states (q uniform within the joint limits, or in [−π, π] rad /
  /// [−1, 1] m; q̇, q̈ uniform in [−2, 2]).
  unsigned seed = 1;
};

/// Base parameters β = K π: the smallest set of combinations of π that determines τ, and
/// the columns of Y that carry them, so that τ = Y π = Y_b β with Y_b = Y(:, independent).
template <class Scalar> struct BaseParameters {
  /// The rotor model of the regressor reduced (identify uses the same).
  RotorModel rotor_model = RotorModel::Complete;
  /// The columns of Y (indices in π, ascending) kept as Y_b; base parameter b is named
  /// after independent[b], which it contains with coefficient 1.
  std::vector<int> independent;
  /// count × Model::parameterCount(): β = K π; K(:, independent) is the identity, Y_b K = Y.
  MatrixX<Scalar> K;
  /// Base parameter b as a readable combination of π, e.g. "Izz2 + 0.25·m3 + 6400·Im2".
  std::vector<std::string> combinations;

  /// The number of base parameters (the rank of Y over generic states).
  int count() const { return static_cast<int>(independent.size()); }
};

namespace detail {

/// q, q̇, q̈ drawn as BaseParameterOptions describes: q by randomConfiguration, q̇ and q̈
/// uniform in [−2, 2].
template <class Scalar>
void randomState(const Model<Scalar>& model, std::mt19937& rng, VectorX<Scalar>& q, VectorX<Scalar>& dq,
                 VectorX<Scalar>& ddq) {
  for (int i = 1; i <= model.jointCount(); ++i) {
    randomCoordinates(model, i, rng, q);
    const JointCoordinates& c = model.coordinates(i);
    for (int k = c.idx_v; k < c.idx_v + c.nv; ++k) {
      dq[k] = Scalar(std::uniform_real_distribution<double>(-2, 2)(rng));
      ddq[k] = Scalar(std::uniform_real_distribution<double>(-2, 2)(rng));
    }
  }
}

/// "c·name" terms joined with + and -, coefficients to 6 significant digits, 1 omitted.
template <class Scalar>
std::string combination(const std::vector<std::pair<Scalar, std::string>>& terms) {
  std::ostringstream out;
  out.precision(6);
  for (std::size_t t = 0; t < terms.size(); ++t) {
    const double c = double(plainValue(terms[t].first));
    if (t > 0) out << (c < 0 ? " - " : " + ");
    else if (c < 0) out << "-";
    const double magnitude = std::abs(c);
    if (std::abs(magnitude - 1) > 1e-9) out << magnitude << "·";
    out << terms[t].second;
  }
  return out.str();
}

}  // namespace detail

/// The base parameters of `model` (Gautier & Khalil 1990, numerically): Y stacked over
/// random states, columns scaled to unit norm, then taken in the order of π and kept when
/// their residual against the columns kept before exceeds the tolerance (a QR
/// factorisation without pivoting, re-orthogonalised); each dropped column is expressed in
/// the kept ones by least squares. A base parameter is thus the first parameter of its
/// group in π's order plus the later ones folded into it (the usual regrouping onto the
/// links nearer the base). Columns whose norm is below 100 ε of the largest are zero
/// (parameters without effect); they appear in no combination.
/// @throws std::invalid_argument if options.free has the wrong size.
template <class Scalar>
BaseParameters<Scalar> baseParameters(const Model<Scalar>& model, const BaseParameterOptions& options = {}) {
  using std::sqrt;
  const int n = model.nv(), p = model.parameterCount();
  if (!options.free.empty() && static_cast<int>(options.free.size()) != p) {
    throw std::invalid_argument("baseParameters: options.free has " + std::to_string(options.free.size()) +
                                " entries, expected " + std::to_string(p) + " (one per entry of π)");
  }
  if (options.samples < 1) throw std::invalid_argument("baseParameters: options.samples must be at least 1");
  const Scalar epsilon = Eigen::NumTraits<Scalar>::epsilon();
  const Scalar tolerance = options.tolerance > 0 ? Scalar(options.tolerance) : Scalar(sqrt(epsilon));

  const int samples = std::max(options.samples, (2 * p + n - 1) / n);
  Data<Scalar> data(model);
  MatrixX<Scalar> W(n * samples, p);
  std::mt19937 rng(options.seed);
  VectorX<Scalar> q(model.nq()), dq(n), ddq(n);
  for (int s = 0; s < samples; ++s) {
    detail::randomState(model, rng, q, dq, ddq);
    W.middleRows(s * n, n) = regressor(model, data, q, dq, ddq, options.rotor_model);
  }
  for (int c = 0; c < p; ++c) {
    if (!options.free.empty() && !options.free[c]) W.col(c).setZero();
  }
  const VectorX<Scalar> norms = W.colwise().norm().transpose();
  const Scalar zero_norm = Scalar(100) * epsilon * norms.maxCoeff();

  // Orthonormal basis of the kept columns, in π's order.
  BaseParameters<Scalar> base;
  base.rotor_model = options.rotor_model;
  MatrixX<Scalar> basis(W.rows(), p);  // its first count() columns are in use
  std::vector<int> dependent;
  for (int c = 0; c < p; ++c) {
    if (!(norms[c] > zero_norm)) continue;
    VectorX<Scalar> residual = W.col(c) / norms[c];
    const auto orthonormal = basis.leftCols(base.count());
    for (int pass = 0; pass < 2; ++pass) residual -= orthonormal * (orthonormal.transpose() * residual);
    const Scalar residual_norm = residual.norm();
    if (residual_norm > tolerance) {
      basis.col(base.count()) = residual / residual_norm;
      base.independent.push_back(c);
    } else {
      dependent.push_back(c);
    }
  }

  // K: the identity on the kept columns, and Y_d = Y_b K_d for the dropped ones.
  const int r = base.count();
  base.K = MatrixX<Scalar>::Zero(r, p);
  for (int b = 0; b < r; ++b) base.K(b, base.independent[b]) = Scalar(1);
  const MatrixX<Scalar> kept = W(Eigen::all, base.independent);
  const Eigen::ColPivHouseholderQR<MatrixX<Scalar>> kept_qr(kept);
  for (int d : dependent) {
    const VectorX<Scalar> coefficients = kept_qr.solve(W.col(d));
    for (int b = 0; b < r; ++b) {
      // Folded terms smaller than the tolerance, in scaled units, are rounding.
      const Scalar scaled = coefficients[b] * norms[base.independent[b]] / norms[d];
      if (std::abs(double(detail::plainValue(scaled))) > double(detail::plainValue(tolerance))) {
        base.K(b, d) = coefficients[b];
      }
    }
  }
  const std::vector<std::string> names = parameterNames(model);
  for (int b = 0; b < r; ++b) {
    std::vector<std::pair<Scalar, std::string>> terms{{Scalar(1), names[base.independent[b]]}};
    for (int c = 0; c < p; ++c) {
      if (c != base.independent[b] && base.K(b, c) != Scalar(0)) terms.emplace_back(base.K(b, c), names[c]);
    }
    base.combinations.push_back(detail::combination(terms));
  }
  return base;
}

/// One measurement for identification: τ at (q, q̇, q̈).
template <class Scalar> struct Sample {
  VectorX<Scalar> q, dq, ddq, tau;
};

/// The settings of identify.
template <class Scalar> struct IdentificationOptions {
  /// nv weights, one per velocity (one per joint without a floating base), multiplying that row's equations (e.g. 1/σ_j for joint
  /// j's torque noise σ_j: weighted least squares). Empty: all 1.
  VectorX<Scalar> joint_weights;
};

/// The result of identify.
template <class Scalar> struct Identification {
  /// β̂: the least-squares estimate of the base parameters.
  VectorX<Scalar> estimate;
  /// The standard deviation of each entry of β̂: √diag(σ̂² (WᵀW)⁻¹).
  VectorX<Scalar> standard_deviation;
  /// σ̂ = ‖W β̂ − τ‖ / √(rows − count): the residual's standard deviation (in weighted units).
  Scalar residual_deviation = Scalar(0);
  /// The condition number of W, the stacked (weighted) base regressor.
  Scalar condition_number = Scalar(0);
  /// The rows of W: n per sample.
  int equations = 0;
};

/// Identifies the base parameters from measured samples: β̂ minimises ‖W β − τ‖ with W the
/// base regressor Y_b (in base.rotor_model) stacked over the samples, each joint's rows
/// scaled by its weight. τ is the joint-side torque (friction removed, or modelled by the
/// caller). @throws std::invalid_argument if a sample's sizes do not match the model or it
/// holds a value that is not finite (naming the sample), there are fewer equations than
/// base parameters, or the samples do not excite every base parameter (W rank deficient).
template <class Scalar>
Identification<Scalar> identify(const Model<Scalar>& model, const BaseParameters<Scalar>& base,
                                const std::vector<Sample<Scalar>>& samples,
                                const IdentificationOptions<Scalar>& options = {}) {
  using std::sqrt;
  const int n = model.nv(), r = base.count();
  if (base.K.cols() != model.parameterCount()) {
    throw std::invalid_argument("identify: the base parameters were made for a model with " +
                                std::to_string(base.K.cols()) + " parameters, this model has " +
                                std::to_string(model.parameterCount()));
  }
  if (options.joint_weights.size() != 0 && options.joint_weights.size() != n) {
    throw std::invalid_argument("identify: " + std::to_string(options.joint_weights.size()) +
                                " joint weights, expected " + std::to_string(n) + " (one per velocity)");
  }
  const int rows = n * static_cast<int>(samples.size());
  if (rows <= r) {
    throw std::invalid_argument("identify: " + std::to_string(samples.size()) + " samples give " +
                                std::to_string(rows) + " equations, more than the " + std::to_string(r) +
                                " base parameters are needed");
  }
  const VectorX<Scalar> weights = options.joint_weights.size() ? options.joint_weights : VectorX<Scalar>::Ones(n);
  Data<Scalar> data(model);
  MatrixX<Scalar> W(rows, r);
  VectorX<Scalar> tau(rows);
  for (std::size_t s = 0; s < samples.size(); ++s) {
    const Sample<Scalar>& sample = samples[s];
    const std::string name = "identify: sample " + std::to_string(s);
    const std::pair<const char*, const VectorX<Scalar>*> vectors[] = {
        {"q", &sample.q}, {"dq", &sample.dq}, {"ddq", &sample.ddq}, {"tau", &sample.tau}};
    for (const auto& [label, vector] : vectors) {
      if (vector == &sample.q) detail::checkConfiguration(model, *vector, name.c_str());
      else detail::checkVector<Scalar>(*vector, n, name.c_str(), label);
      for (Eigen::Index k = 0; k < vector->size(); ++k) {
        if (!std::isfinite(double(detail::plainValue((*vector)[k])))) {
          throw std::invalid_argument(name + ": " + label + "[" + std::to_string(k) + "] is not finite");
        }
      }
    }
    const MatrixX<Scalar>& Y = regressor(model, data, sample.q, sample.dq, sample.ddq, base.rotor_model);
    W.middleRows(s * n, n) = weights.asDiagonal() * Y(Eigen::all, base.independent);
    tau.segment(s * n, n) = weights.asDiagonal() * sample.tau;
  }

  const Eigen::HouseholderQR<MatrixX<Scalar>> qr(W);
  const MatrixX<Scalar> R = qr.matrixQR().topRows(r).template triangularView<Eigen::Upper>();
  const Eigen::JacobiSVD<MatrixX<Scalar>> svd(R);
  const VectorX<Scalar>& singular = svd.singularValues();
  Identification<Scalar> result;
  result.equations = rows;
  result.condition_number = singular[r - 1] > Scalar(0) ? Scalar(singular[0] / singular[r - 1])
                                                         : Scalar(std::numeric_limits<double>::infinity());
  if (!(detail::plainValue(singular[r - 1]) > detail::plainValue(singular[0]) * Eigen::NumTraits<Scalar>::epsilon() * rows)) {
    throw std::invalid_argument("identify: the samples do not excite every base parameter (condition number " +
                                std::to_string(double(detail::plainValue(result.condition_number))) + ")");
  }
  result.estimate = qr.solve(tau);
  result.residual_deviation = Scalar((W * result.estimate - tau).norm() / sqrt(Scalar(rows - r)));
  const MatrixX<Scalar> R_inverse = R.template triangularView<Eigen::Upper>().solve(MatrixX<Scalar>::Identity(r, r));
  result.standard_deviation = result.residual_deviation * R_inverse.rowwise().norm();
  return result;
}

}  // namespace geardyn

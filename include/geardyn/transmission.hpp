/// @file
/// The transmission as a whole: the coupling matrix Γ of the rotors' rows (θ̇ = Γ q̇) and
/// the motor torques τ_m with Γᵀ τ_m = τ (docs/transmissions.md).
#pragma once

#include "geardyn/kinematics.hpp"
#include "geardyn/model.hpp"

#include <Eigen/QR>
#include <Eigen/SVD>

#include <stdexcept>
#include <string>
#include <vector>

namespace geardyn {

/// Γ (rotors × nv): row r is rotor r's coupling row (Model::rotors() order), θ̇_r = Γ_r q̇
/// relative to its mount; with mimic joints, on the independent coordinates (Γ_tree P: an
/// entry on a mimic joint counts on its source, times the multiplier). Allocates.
template <class Scalar> MatrixX<Scalar> couplingMatrix(const Model<Scalar>& model) {
  const Model<Scalar>& tree = model.tree();
  MatrixX<Scalar> tree_gamma = MatrixX<Scalar>::Zero(tree.rotors().size(), tree.nv());
  for (int r = 0; r < static_cast<int>(tree.rotors().size()); ++r) {
    for (const CouplingTerm<Scalar>& term : tree.rotors()[r].coupling) {
      tree_gamma(r, tree.coordinates(term.joint).idx_v) += term.ratio;
    }
  }
  if (!model.hasMimicJoints()) return tree_gamma;
  MatrixX<Scalar> gamma(tree_gamma.rows(), model.nv());
  detail::reduceMatrix(model, tree_gamma, gamma, false, true);
  return gamma;
}

/// The motor torques as one linear map, factorised once: τ_m = G τ, G = (Γ_Aᵀ)⁺ on the
/// actuated joints (every joint but a floating base's free-flyer, whose τ, the trunk's
/// wrench, no motor gives; G's columns for it are zero), so that Γ_Aᵀ τ_m = τ_A
/// (docs/transmissions.md). τ_m has one entry per rotor (Model::rotors() order), each
/// about its spin axis, reacting on its stator. Where the motors are redundant (more rotors
/// than actuated joints, e.g. two motors in parallel) τ_m is the least-norm solution,
/// Γ_A (Γ_Aᵀ Γ_A)⁻¹ τ_A. τ is typically rnea's, the joint-side torque of the rotor model of
/// choice. Making the map allocates; applying it does not.
template <class Scalar> class MotorTorqueMap {
 public:
  /// @throws std::invalid_argument naming the actuated joints that no row reaches, or, when
  ///         Γ_A has rank below their number, the joints whose torques the motors cannot set
  ///         independently: the support of Γ_A's null space (for v in it, v · τ_A =
  ///         (Γ_A v) · τ_m = 0 whatever τ_m).
  explicit MotorTorqueMap(const Model<Scalar>& model);

  /// τ_m for the joint torques τ (model.nv() entries), valid until the next call.
  /// @throws std::invalid_argument if τ has the wrong size.
  template <class T> const VectorX<Scalar>& operator()(const Eigen::MatrixBase<T>& tau) {
    detail::checkVector<Scalar>(tau, static_cast<int>(map_.cols()), "motorTorques", "tau");
    motor_torques_.noalias() = map_ * tau;
    return motor_torques_;
  }

  /// G (rotors × nv): τ_m = G τ.
  const MatrixX<Scalar>& matrix() const { return map_; }

 private:
  MatrixX<Scalar> map_;
  VectorX<Scalar> motor_torques_;
};

template <class Scalar> MotorTorqueMap<Scalar>::MotorTorqueMap(const Model<Scalar>& model) {
  const MatrixX<Scalar> gamma = couplingMatrix(model);
  const int first = model.hasFloatingBase() ? 6 : 0, actuated = model.nv() - first;
  std::vector<std::string> labels(actuated), without;
  for (int i = 1; i <= model.jointCount(); ++i) {
    const JointCoordinates& c = model.coordinates(i);
    if (c.nv != 1 || c.idx_v < first) continue;
    labels[c.idx_v - first] = std::to_string(i) + " ('" + model.jointName(i) + "')";
    if (!(gamma.col(c.idx_v).array() != Scalar(0)).any()) without.push_back(labels[c.idx_v - first]);
  }
  const auto joined = [](const std::vector<std::string>& items) {
    std::string text;
    for (const std::string& item : items) text += (text.empty() ? "" : ", ") + item;
    return text;
  };
  if (!without.empty()) {
    throw std::invalid_argument("motorTorques: " +
                                (without.size() == 1 ? "joint " + without[0] + " has no motor: no rotor's coupling row reaches it"
                                                     : "joints " + joined(without) +
                                                           " have no motor: no rotor's coupling row reaches them"));
  }
  const MatrixX<Scalar> actuated_gamma = gamma.rightCols(actuated);
  const Eigen::CompleteOrthogonalDecomposition<MatrixX<Scalar>> decomposition(actuated_gamma.transpose());
  if (decomposition.rank() < actuated) {
    const Eigen::JacobiSVD<MatrixX<Scalar>> svd(actuated_gamma, Eigen::ComputeFullV);
    const auto null_space = svd.matrixV().rightCols(actuated - decomposition.rank());
    std::vector<std::string> coupled;
    for (int k = 0; k < actuated; ++k) {
      if (null_space.row(k).norm() > Scalar(1e-9)) coupled.push_back(labels[k]);
    }
    throw std::invalid_argument("motorTorques: Γ is singular: the " + std::to_string(gamma.rows()) +
                                " rotors' rows have rank " + std::to_string(decomposition.rank()) + " over the " +
                                std::to_string(actuated) + " actuated joints, and the motors cannot set the torques of "
                                "joints " + joined(coupled) + " independently (some combination of them is 0 whatever "
                                "the motor torques)");
  }
  map_ = MatrixX<Scalar>::Zero(gamma.rows(), model.nv());
  map_.rightCols(actuated) = decomposition.pseudoInverse();
  motor_torques_ = VectorX<Scalar>::Zero(gamma.rows());
}

/// The motor torques τ_m for the joint torques τ: MotorTorqueMap(model)(τ), made for one
/// call (allocates; for many τ make the map once).
/// @throws std::invalid_argument as MotorTorqueMap's constructor, or if τ has the wrong size.
template <class Scalar, class T> VectorX<Scalar> motorTorques(const Model<Scalar>& model, const Eigen::MatrixBase<T>& tau) {
  detail::checkVector<Scalar>(tau, model.nv(), "motorTorques", "tau");
  return MotorTorqueMap<Scalar>(model)(tau);
}

}  // namespace geardyn

// The Lagrange quantities of a geardyn model read off rnea alone: g(q) = τ(q, 0, 0),
// column j of B(q) = τ(q, 0, e_j) − g(q), and the velocity terms C(q, q̇) q̇ =
// τ(q, q̇, 0) − g(q).
#pragma once

#include <geardyn/geardyn.hpp>

namespace geardyn_test {

inline Eigen::VectorXd gravityByRnea(const geardyn::Model<double>& model, const Eigen::VectorXd& q) {
  geardyn::Data<double> data(model);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(model.nv());
  return geardyn::rnea(model, data, q, zero, zero);
}

inline Eigen::MatrixXd massMatrixByRnea(const geardyn::Model<double>& model, const Eigen::VectorXd& q,
                                        geardyn::RotorModel rotor_model = geardyn::RotorModel::Complete) {
  const int n = model.nv();
  const geardyn::Model<double> weightless = model.withGravity(Eigen::Vector3d::Zero());
  geardyn::Data<double> data(weightless);
  Eigen::MatrixXd B(n, n);
  for (int j = 0; j < n; ++j) {
    B.col(j) = geardyn::rnea(weightless, data, q, Eigen::VectorXd::Zero(n), Eigen::VectorXd::Unit(n, j), rotor_model);
  }
  return B;
}

inline Eigen::VectorXd velocityTermsByRnea(const geardyn::Model<double>& model, const Eigen::VectorXd& q,
                                           const Eigen::VectorXd& dq,
                                           geardyn::RotorModel rotor_model = geardyn::RotorModel::Complete) {
  const geardyn::Model<double> weightless = model.withGravity(Eigen::Vector3d::Zero());
  geardyn::Data<double> data(weightless);
  return geardyn::rnea(weightless, data, q, dq, Eigen::VectorXd::Zero(model.nv()), rotor_model);
}

}  // namespace geardyn_test

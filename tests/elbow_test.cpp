// The elbow manipulator of the paper's Section 7, built from DH rows, against the
// closed form derived in docs/elbow.md (tests/elbow_closed_form.hpp).
#include "elbow_closed_form.hpp"
#include "support/elbow_model.hpp"
#include "support/rnea_columns.hpp"

#include <geardyn/geardyn.hpp>
#include <gtest/gtest.h>

#include <random>

namespace elbow_test {

using geardyn::JointType;
using geardyn::RotorModel;
using Eigen::Matrix3d;
using Eigen::Vector3d;
namespace elbow = geardyn_test::elbow;
using elbow::inertial;
using elbow::rotor;

double uniform(std::mt19937& rng, double low, double high) {
  return std::uniform_real_distribution<double>(low, high)(rng);
}

// Physically valid separate bodies satisfying the paper's assumptions (elbow.md).
elbow::ElbowBodies randomBodies(std::mt19937& rng) {
  elbow::ElbowBodies b;
  b.a2 = uniform(rng, 0.3, 0.8);
  b.a3 = uniform(rng, 0.2, 0.6);
  b.g = 9.81;
  b.kr1 = uniform(rng, 50, 150);
  b.kr2 = -uniform(rng, 50, 150);
  b.kr3 = uniform(rng, 20, 100);
  b.ml1 = uniform(rng, 5, 15);
  b.cl1 = Vector3d(uniform(rng, -0.05, 0.05), uniform(rng, -0.2, 0.0), uniform(rng, -0.05, 0.05));
  b.Il1 = Vector3d(uniform(rng, 0.1, 0.2), uniform(rng, 0.1, 0.2), uniform(rng, 0.1, 0.2)).asDiagonal();
  b.ml2 = uniform(rng, 3, 10);
  b.xl2 = -uniform(rng, 0.3, 0.7) * b.a2;
  b.Il2xx = uniform(rng, 0.01, 0.02);
  b.Il2yy = uniform(rng, 0.1, 0.3);
  b.Il2zz = b.Il2yy + uniform(rng, -1, 1) * b.Il2xx;  // triangle inequality
  b.ml3 = uniform(rng, 1, 5);
  b.xl3 = -uniform(rng, 0.3, 0.7) * b.a3;
  b.Il3xx = uniform(rng, 0.005, 0.01);
  b.Il3yy = uniform(rng, 0.05, 0.1);
  b.Il3zz = b.Il3yy + uniform(rng, -1, 1) * b.Il3xx;
  for (auto* rotor : {&b.It1, &b.It2, &b.It3}) *rotor = uniform(rng, 1e-4, 4e-4);
  b.Im1 = uniform(rng, 0.5, 1.9) * b.It1;
  b.Im2 = uniform(rng, 0.5, 1.9) * b.It2;
  b.Im3 = uniform(rng, 0.5, 1.9) * b.It3;
  b.mm1 = uniform(rng, 0.5, 2);
  b.mm2 = uniform(rng, 0.5, 2);
  b.mm3 = uniform(rng, 0.5, 2);
  b.cm1 = Vector3d(0, 0, uniform(rng, 0.1, 0.3));
  b.cm2 = Vector3d(uniform(rng, -0.1, 0.1), uniform(rng, -0.1, 0.1), uniform(rng, -0.1, 0.1));
  b.xm3 = -uniform(rng, 0.0, 1.0) * b.a2;
  return b;
}

Vector3d randomVector(std::mt19937& rng, double scale) {
  return Vector3d(uniform(rng, -scale, scale), uniform(rng, -scale, scale), uniform(rng, -scale, scale));
}

TEST(Elbow, MatchesHandDerivedClosedForm) {
  std::mt19937 rng(2024);
  for (int trial = 0; trial < 50; ++trial) {
    const elbow::ElbowBodies bodies = randomBodies(rng);
    const elbow::ElbowParams params = elbow::augment(bodies);
    const geardyn::Model<double> model = elbow::elbowModel(bodies);
    const Vector3d q = randomVector(rng, M_PI), dq = randomVector(rng, 3.0);
    const Matrix3d B = elbow::massMatrix(params, q);
    EXPECT_LT((geardyn_test::massMatrixByRnea(model, q) - B).norm(), 1e-12 * B.norm()) << "trial " << trial;
    const Vector3d velocity_terms = elbow::coriolisMatrix(params, q, dq) * dq;
    EXPECT_LT((geardyn_test::velocityTermsByRnea(model, q, dq) - velocity_terms).norm(),
              1e-12 * (1 + velocity_terms.norm()))
        << "trial " << trial;
    const Vector3d g = elbow::gravity(params, q);
    EXPECT_LT((geardyn_test::gravityByRnea(model, q) - g).norm(), 1e-12 * g.norm()) << "trial " << trial;
  }
}

TEST(Elbow, CompleteMinusApproximateIsExactlyTheRotorCoupling) {
  // b_12 = k_r2 I_m2 and b_13 = k_r3 s_2 I_m3 (Section 7): what the usual model drops.
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    const elbow::ElbowBodies bodies = randomBodies(rng);
    const geardyn::Model<double> model = elbow::elbowModel(bodies);
    const Vector3d q = randomVector(rng, M_PI);
    Matrix3d coupling = Matrix3d::Zero();
    coupling(0, 1) = coupling(1, 0) = bodies.kr2 * bodies.Im2;
    coupling(0, 2) = coupling(2, 0) = bodies.kr3 * std::sin(q[1]) * bodies.Im3;
    const Eigen::MatrixXd difference = geardyn_test::massMatrixByRnea(model, q, RotorModel::Complete) -
                                       geardyn_test::massMatrixByRnea(model, q, RotorModel::Approximate);
    EXPECT_LT((difference - coupling).cwiseAbs().maxCoeff(), 1e-13) << "trial " << trial;
    EXPECT_GT(coupling.cwiseAbs().maxCoeff(), 1e-4);
  }
}

TEST(Elbow, CouplingVanishesWhereRotorAxesAreOrthogonalToCarrierRotation) {
  // Section 4: the approximation is exact where z_m,i+1ᵀ ω_i ≡ 0. On the first two links
  // of the elbow with rotor 2 spinning about x_1, orthogonal to ω_1 = q̇_1 z_0 = q̇_1 y_1
  // (and rotor 1 on the base, which does not rotate), that holds for every motion.
  std::mt19937 rng(11);
  elbow::ElbowBodies bodies = randomBodies(rng);
  geardyn::ModelBuilder<double> builder;
  builder.addDHJoint(JointType::Revolute, {0.0, M_PI / 2, 0.0, 0.0}, inertial(bodies.ml1, bodies.cl1, bodies.Il1));
  builder.addDHJoint(JointType::Revolute, {bodies.a2, 0.0, 0.0, 0.0},
                     inertial(bodies.ml2, Vector3d(bodies.xl2, 0, 0), Vector3d(0.02, 0.2, 0.2).asDiagonal()));
  builder.setRotor(1, rotor(bodies.kr1, bodies.Im1, bodies.It1, bodies.mm1, bodies.cm1, Vector3d::UnitZ()));
  builder.setRotor(2, rotor(bodies.kr2, bodies.Im2, bodies.It2, bodies.mm2, bodies.cm2, Vector3d::UnitX()));
  const geardyn::Model<double> model = builder.build();
  geardyn::Data<double> data(model);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Vector2d q(uniform(rng, -3, 3), uniform(rng, -3, 3));
    const Eigen::Vector2d dq(uniform(rng, -3, 3), uniform(rng, -3, 3));
    const Eigen::Vector2d ddq(uniform(rng, -3, 3), uniform(rng, -3, 3));
    const Eigen::VectorXd complete = geardyn::rnea(model, data, q, dq, ddq, RotorModel::Complete);
    const Eigen::VectorXd approximate = geardyn::rnea(model, data, q, dq, ddq, RotorModel::Approximate);
    EXPECT_LT((complete - approximate).norm(), 1e-12 * complete.norm());
  }
}

}  // namespace elbow_test

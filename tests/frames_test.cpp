// frames.hpp and centroidal.hpp (docs/kinematics.md): frame placements against the
// Lagrange oracle's link transforms (tests/reference/lagrange.hpp) and, for a floating
// base, the trunk's pose read from q; frame Jacobians, their time variation, velocities,
// spatial and classical accelerations against finite differences on the manifold
// (geardyn::integrate) in the three reference frames; the centre of mass, its Jacobian
// and the centroidal momentum against sums over the augmented links by hand; the complete
// centroidal momentum conserved in free flight (aba, no gravity, τ = 0) and the rigid one
// not; argument checks; float and automatic differentiation. Random fixed-base chains and
// trees, and floating bases with a tree below the trunk and rotors on parents, on the
// trunk, on other links and on the world.
#include "reference/lagrange.hpp"
#include "reference/random_robot.hpp"
#include "support/from_reference.hpp"
#include "support/random_case.hpp"
#include "support/relative_error.hpp"

#include <geardyn/geardyn.hpp>
#include <gtest/gtest.h>
#include <unsupported/Eigen/AutoDiff>

#include <algorithm>
#include <iostream>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace frames_test {

using Eigen::Matrix3d;
using Eigen::MatrixXd;
using Eigen::Vector3d;
using Eigen::VectorXd;
using geardyn::ReferenceFrame;
using geardyn::RotorModel;
using geardyn_test::relativeError;
using Matrix6Xd = geardyn::Matrix6X<double>;
using Vector6d = geardyn::Vector6<double>;
using Matrix3Xd = Eigen::Matrix<double, 3, Eigen::Dynamic>;
using Pose = geardyn::Placement<double>;

// Even indices a fixed base, odd ones a floating base: at least 50 models in all.
constexpr int kModels = 60;
const ReferenceFrame kReferenceFrames[] = {ReferenceFrame::Local, ReferenceFrame::World,
                                           ReferenceFrame::LocalWorldAligned};

const char* label(ReferenceFrame rf) {
  switch (rf) {
    case ReferenceFrame::Local: return "Local";
    case ReferenceFrame::World: return "World";
    case ReferenceFrame::LocalWorldAligned: return "LocalWorldAligned";
  }
  return "?";
}

// A case of the shared generator (support/random_case.hpp) and its model, which carries
// two named frames.
struct Case : geardyn_test::RandomCase {
  Case(const geardyn_test::RandomCase& drawn, geardyn::Model<double> with_frames)
      : RandomCase(drawn), model(std::move(with_frames)) {}
  geardyn::Model<double> model;
};

// Model `index` and a random state on it: odd indices a floating base, 1..11 joints below
// the trunk, even ones a fixed base with 1..12 joints; chains and trees alternating;
// revolute and prismatic joints; rotors on the parent, on the trunk (30 %) or on any link
// (30 %, the world included). Two named frames at random placements on random links (the
// world included), drawn from a generator of their own. q̇ in [-2, 2], q̈ in [-5, 5].
Case randomCase(int index) {
  const bool floating = index % 2 == 1;
  geardyn_test::CaseOptions options;
  options.seed = 7100 + index;
  options.robot.floating_base = floating;
  options.robot.dof = floating ? 2 + (index / 2) % 11 : 1 + (index / 2) % 12;
  options.robot.tree = (index / 2) % 2 == 1;
  const geardyn_test::RandomCase c = geardyn_test::randomCase(options);
  std::mt19937 rng(8100 + index);
  std::vector<geardyn_test::NamedFrame> frames;
  for (const char* name : {"tool_a", "tool_b"}) {
    Pose placement;
    placement.rotation = geardyn_test::detail::randomRotation(rng);
    placement.translation = geardyn_test::detail::randomOffset(rng, 0.0, 0.5);
    frames.push_back({name, std::uniform_int_distribution<int>(0, options.robot.dof)(rng), placement});
  }
  return Case(c, geardyn_test::toModel(c.robot, geardyn_test::RotorBodies::Separate, frames));
}

// ---- small helpers --------------------------------------------------------------------

Pose inverse(const Pose& pose) {
  Pose out;
  out.rotation = pose.rotation.transpose();
  out.translation = -(out.rotation * pose.translation);
  return out;
}

Pose fromMatrix(const Eigen::Matrix4d& T) {
  Pose out;
  out.rotation = T.topLeftCorner<3, 3>();
  out.translation = T.topRightCorner<3, 1>();
  return out;
}

double poseError(const Pose& a, const Pose& b) {
  return std::max(relativeError(a.rotation, b.rotation), relativeError(a.translation, b.translation));
}

// The world placement of every frame of the model at q.
std::vector<Pose> framePlacements(const geardyn::Model<double>& model, geardyn::Data<double>& data, const VectorXd& q) {
  geardyn::forwardKinematics(model, data, q);
  std::vector<Pose> out;
  for (int f = 0; f < static_cast<int>(model.frames().size()); ++f) {
    out.push_back(geardyn::framePlacement(model, data, f));
  }
  return out;
}

// The frame's motion in rf from its placements at −ε, 0 and +ε along a curve, by central
// differences: Local the body twist from log(M(0)⁻¹ M(±ε)), World the spatial twist
// from log(M(±ε) M(0)⁻¹), LocalWorldAligned [ṗ; world ω].
Vector6d finiteMotion(const Pose& minus, const Pose& zero, const Pose& plus, double epsilon, ReferenceFrame rf) {
  using geardyn::detail::logarithm;
  const Vector6d world = (logarithm(plus * inverse(zero)) - logarithm(minus * inverse(zero))) / (2 * epsilon);
  switch (rf) {
    case ReferenceFrame::Local:
      return (logarithm(inverse(zero) * plus) - logarithm(inverse(zero) * minus)) / (2 * epsilon);
    case ReferenceFrame::World: return world;
    case ReferenceFrame::LocalWorldAligned: break;
  }
  Vector6d out;
  out << (plus.translation - minus.translation) / (2 * epsilon), world.tail<3>();
  return out;
}

// q(t) = q ⊕ (t v + t²/2 a): velocity v and acceleration a at t = 0, also for a free-flyer
// (its body twist is J_r(φ) φ̇ = φ̇ − ½ ad(φ) φ̇ + O(t²) = v + t a + O(t²), as ad(v) v = 0).
VectorXd along(const geardyn::Model<double>& model, const Case& c, double t) {
  return geardyn::integrate(model, c.q, (t * c.dq + 0.5 * t * t * c.ddq).eval());
}

// Σ over the model's rotors off link 0 of k_r I_m q̇_j z_m (world), from the public Rotor.
Vector3d spinMomentum(const geardyn::Model<double>& model, const geardyn::Data<double>& data, const VectorXd& v) {
  Vector3d spin = Vector3d::Zero();
  for (int j = 1; j <= model.jointCount(); ++j) {
    const auto& rotor = model.rotor(j);
    if (!rotor || rotor->mount == 0) continue;
    spin += rotor->gear_ratio * rotor->axial_inertia * v[model.coordinates(j).idx_v] *
            (data.world[rotor->mount].rotation * *rotor->axis);
  }
  return spin;
}

// ---- placements -----------------------------------------------------------------------

TEST(Frames, PlacementsEqualTheOracleAndTheFreeFlyerCoordinates) {
  double worst = 0;
  int floating = 0, named = 0;
  for (int index = 0; index < kModels; ++index) {
    const Case c = randomCase(index);
    geardyn::Data<double> data(c.model);
    geardyn::forwardKinematics(c.model, data, c.q);
    // The oracle's link poses in the world (for a floating base, the trunk's from q), and
    // geardyn's trunk placement against q's pose read directly.
    std::vector<Pose> links;
    for (const Eigen::Matrix4d& T : geardyn_test::linkTransforms(c.robot, c.q)) links.push_back(fromMatrix(T));
    if (c.robot.floating_base) {
      Pose trunk;
      trunk.translation = c.q.head<3>();
      trunk.rotation = Eigen::Quaterniond(c.q[6], c.q[3], c.q[4], c.q[5]).toRotationMatrix();
      const double error = poseError(geardyn::framePlacement(c.model, data, 1), trunk);
      EXPECT_LT(error, 1e-14) << "model " << index << ": the trunk's placement is not q's pose";
      worst = std::max(worst, error);
      ++floating;
    }
    ASSERT_EQ(static_cast<int>(links.size()), c.model.jointCount() + 1);
    for (int f = 0; f < static_cast<int>(c.model.frames().size()); ++f) {
      const geardyn::Frame<double>& frame = c.model.frames()[f];
      const Pose expected = links[frame.link] * frame.placement;
      const Pose placement = geardyn::framePlacement(c.model, data, f);
      const double error = poseError(placement, expected);
      worst = std::max(worst, error);
      EXPECT_LT(error, 1e-12) << "model " << index << ", frame " << frame.name;
      EXPECT_EQ(poseError(geardyn::framePlacement(c.model, data, frame.name), placement), 0.0);
      if (f > c.model.jointCount()) ++named;
    }
  }
  EXPECT_EQ(floating, kModels / 2);
  EXPECT_EQ(named, 2 * kModels);
  std::cout << "frame placements: largest error " << worst << "\n";
}

// ---- Jacobians and velocities ---------------------------------------------------------

TEST(Frames, JacobianEqualsFiniteDifferencesAndGivesTheVelocity) {
  constexpr double kEpsilon = 1e-6;
  double worst = 0, worst_velocity = 0;
  for (int index = 0; index < kModels; ++index) {
    const Case c = randomCase(index);
    const geardyn::Model<double>& model = c.model;
    const int frames = static_cast<int>(model.frames().size()), nv = model.nv();
    geardyn::Data<double> data(model);
    const std::vector<Pose> zero = framePlacements(model, data, c.q);
    // J of every frame in every reference frame, and J v against frameVelocity.
    std::vector<Matrix6Xd> jacobians;
    for (int f = 0; f < frames; ++f) {
      for (const ReferenceFrame rf : kReferenceFrames) {
        Matrix6Xd J(6, nv);
        geardyn::frameJacobian(model, data, c.q, f, rf, J);
        jacobians.push_back(J);
      }
    }
    geardyn::forwardKinematics(model, data, c.q, c.dq);
    for (int f = 0; f < frames; ++f) {
      for (int r = 0; r < 3; ++r) {
        const Vector6d velocity = geardyn::frameVelocity(model, data, f, kReferenceFrames[r]);
        const double error = relativeError(jacobians[3 * f + r] * c.dq, velocity);
        worst_velocity = std::max(worst_velocity, error);
        EXPECT_LT(error, 1e-12) << "model " << index << ", frame " << f << ", " << label(kReferenceFrames[r]);
      }
    }
    // Column k: the frame's motion along q ⊕ (t e_k).
    for (int k = 0; k < nv; ++k) {
      const VectorXd step = kEpsilon * VectorXd::Unit(nv, k);
      const std::vector<Pose> plus = framePlacements(model, data, geardyn::integrate(model, c.q, step));
      const std::vector<Pose> minus = framePlacements(model, data, geardyn::integrate(model, c.q, (-step).eval()));
      for (int f = 0; f < frames; ++f) {
        for (int r = 0; r < 3; ++r) {
          const Vector6d column = finiteMotion(minus[f], zero[f], plus[f], kEpsilon, kReferenceFrames[r]);
          const double error = relativeError(jacobians[3 * f + r].col(k), column);
          worst = std::max(worst, error);
          EXPECT_LT(error, 1e-7) << "model " << index << ", frame " << f << ", " << label(kReferenceFrames[r])
                                 << ", column " << k;
        }
      }
    }
  }
  std::cout << "frameJacobian: largest error against finite differences " << worst << ", of J v against frameVelocity "
            << worst_velocity << "\n";
}

TEST(Frames, JacobianOfAFrameOnTheWorldIsZeroAndColumnsOffThePathAreZero) {
  for (int index = 0; index < kModels; ++index) {
    const Case c = randomCase(index);
    geardyn::Data<double> data(c.model);
    Matrix6Xd J(6, c.model.nv());
    for (int f = 0; f < static_cast<int>(c.model.frames().size()); ++f) {
      geardyn::frameJacobian(c.model, data, c.q, f, ReferenceFrame::World, J);
      const int link = c.model.frames()[f].link;
      for (int j = 1; j <= c.model.jointCount(); ++j) {
        bool moves = false;
        for (int i = link; i > 0; i = c.model.parent(i)) moves = moves || i == j;
        const auto& coordinates = c.model.coordinates(j);
        if (!moves) {
          EXPECT_TRUE(J.middleCols(coordinates.idx_v, coordinates.nv).isZero(0.0)) << "frame " << f;
        }
      }
    }
  }
}

// ---- Jacobian time variation and accelerations ----------------------------------------

TEST(Frames, JacobianTimeVariationEqualsFiniteDifferencesAndGivesTheAcceleration) {
  constexpr double kEpsilon = 1e-6;
  double worst = 0, worst_acceleration = 0;
  for (int index = 0; index < kModels; ++index) {
    const Case c = randomCase(index);
    const geardyn::Model<double>& model = c.model;
    const int nv = model.nv();
    geardyn::Data<double> data(model);
    const VectorXd plus = geardyn::integrate(model, c.q, (kEpsilon * c.dq).eval());
    const VectorXd minus = geardyn::integrate(model, c.q, (-kEpsilon * c.dq).eval());
    for (int f = 0; f < static_cast<int>(model.frames().size()); ++f) {
      for (const ReferenceFrame rf : kReferenceFrames) {
        Matrix6Xd dJ(6, nv), J(6, nv), J_plus(6, nv), J_minus(6, nv);
        geardyn::frameJacobianTimeVariation(model, data, c.q, c.dq, f, rf, dJ);
        geardyn::frameJacobian(model, data, plus, f, rf, J_plus);
        geardyn::frameJacobian(model, data, minus, f, rf, J_minus);
        // q ⊕ t v moves with velocity v at every t (exp(t v) is a one-parameter group).
        const Matrix6Xd finite = (J_plus - J_minus) / (2 * kEpsilon);
        const double error = relativeError(dJ, finite);
        worst = std::max(worst, error);
        EXPECT_LT(error, 1e-7) << "model " << index << ", frame " << f << ", " << label(rf);
        // J a + dJ v: the spatial acceleration in Local and World, the classical one in
        // LocalWorldAligned.
        geardyn::frameJacobian(model, data, c.q, f, rf, J);
        geardyn::forwardKinematics(model, data, c.q, c.dq, c.ddq);
        const Vector6d expected = rf == ReferenceFrame::LocalWorldAligned
                                      ? geardyn::frameClassicalAcceleration(model, data, f, rf)
                                      : geardyn::frameAcceleration(model, data, f, rf);
        const double acceleration_error = relativeError((J * c.ddq + dJ * c.dq).eval(), expected);
        worst_acceleration = std::max(worst_acceleration, acceleration_error);
        EXPECT_LT(acceleration_error, 1e-12) << "model " << index << ", frame " << f << ", " << label(rf);
      }
    }
  }
  std::cout << "frameJacobianTimeVariation: largest error against finite differences " << worst
            << ", of J a + dJ v against the frame's acceleration " << worst_acceleration << "\n";
}

TEST(Frames, AccelerationIsTheTimeDerivativeOfTheVelocity) {
  // d/dt frameVelocity along q(t) = q ⊕ (t v + t²/2 a) with velocity v + t a (exact to
  // first order, which is all a derivative at t = 0 sees): Local and World are the
  // derivatives of their velocities (frameAcceleration); LocalWorldAligned's [ṗ; ω]
  // has the derivative [p̈; ω̇], frameClassicalAcceleration.
  constexpr double kEpsilon = 1e-5;
  double worst = 0;
  for (int index = 0; index < kModels; ++index) {
    const Case c = randomCase(index);
    const geardyn::Model<double>& model = c.model;
    geardyn::Data<double> data(model), plus(model), minus(model);
    geardyn::forwardKinematics(model, data, c.q, c.dq, c.ddq);
    geardyn::forwardKinematics(model, plus, along(model, c, kEpsilon), (c.dq + kEpsilon * c.ddq).eval());
    geardyn::forwardKinematics(model, minus, along(model, c, -kEpsilon), (c.dq - kEpsilon * c.ddq).eval());
    for (int f = 0; f < static_cast<int>(model.frames().size()); ++f) {
      for (const ReferenceFrame rf : kReferenceFrames) {
        const Vector6d finite =
            (geardyn::frameVelocity(model, plus, f, rf) - geardyn::frameVelocity(model, minus, f, rf)) / (2 * kEpsilon);
        const Vector6d acceleration = rf == ReferenceFrame::LocalWorldAligned
                                          ? geardyn::frameClassicalAcceleration(model, data, f, rf)
                                          : geardyn::frameAcceleration(model, data, f, rf);
        const double error = relativeError(acceleration, finite);
        worst = std::max(worst, error);
        EXPECT_LT(error, 1e-7) << "model " << index << ", frame " << f << ", " << label(rf);
      }
    }
  }
  std::cout << "frameAcceleration: largest error against d/dt frameVelocity " << worst << "\n";
}

TEST(Frames, ClassicalAccelerationIsTheSecondDerivativeOfAPointsPosition) {
  // The linear part of frameClassicalAcceleration is the acceleration of a body point: in
  // Local and LocalWorldAligned the frame's origin p (in the frame's axes, resp. the
  // world's), in World the body point at the world's origin at t = 0, whose world position
  // is M(t) M(0)⁻¹ 0. Second central differences along q(t) = q ⊕ (t v + t²/2 a), step
  // 1e-4. The angular part is frameAcceleration's.
  constexpr double kEpsilon = 1e-4;
  double worst = 0;
  for (int index = 0; index < kModels; ++index) {
    const Case c = randomCase(index);
    const geardyn::Model<double>& model = c.model;
    geardyn::Data<double> data(model);
    const std::vector<Pose> zero = framePlacements(model, data, c.q);
    const std::vector<Pose> plus = framePlacements(model, data, along(model, c, kEpsilon));
    const std::vector<Pose> minus = framePlacements(model, data, along(model, c, -kEpsilon));
    geardyn::forwardKinematics(model, data, c.q, c.dq, c.ddq);
    for (int f = 0; f < static_cast<int>(model.frames().size()); ++f) {
      const auto second = [&](const Vector3d& x_minus, const Vector3d& x_zero, const Vector3d& x_plus) {
        return Vector3d(((x_plus - x_zero) - (x_zero - x_minus)) / (kEpsilon * kEpsilon));
      };
      const Vector3d origin = second(minus[f].translation, zero[f].translation, plus[f].translation);
      // The body point at the world's origin at t = 0: M(t) M(0)⁻¹ applied to 0.
      const Vector3d world_point = second((minus[f] * inverse(zero[f])).translation, Vector3d::Zero(),
                                          (plus[f] * inverse(zero[f])).translation);
      for (const ReferenceFrame rf : kReferenceFrames) {
        const Vector6d classical = geardyn::frameClassicalAcceleration(model, data, f, rf);
        const Vector3d expected = rf == ReferenceFrame::World   ? world_point
                                  : rf == ReferenceFrame::Local ? Vector3d(zero[f].rotation.transpose() * origin)
                                                                : origin;
        const double error = relativeError(classical.head<3>(), expected);
        worst = std::max(worst, error);
        EXPECT_LT(error, 1e-6) << "model " << index << ", frame " << f << ", " << label(rf);
        EXPECT_EQ(classical.tail<3>(), geardyn::frameAcceleration(model, data, f, rf).tail<3>());
      }
    }
  }
  std::cout << "frameClassicalAcceleration: largest error against second differences of positions " << worst << "\n";
}

// ---- centre of mass -------------------------------------------------------------------

TEST(Centroidal, CenterOfMassItsJacobianVelocityAndAcceleration) {
  constexpr double kEpsilon = 1e-6, kSecondStep = 1e-4;
  double worst_com = 0, worst_jacobian = 0, worst_velocity = 0, worst_acceleration = 0;
  for (int index = 0; index < kModels; ++index) {
    const Case c = randomCase(index);
    const geardyn::Model<double>& model = c.model;
    const int nv = model.nv();
    geardyn::Data<double> data(model);
    // The mass-weighted mean of the augmented links' centres (Model::augmentedLink).
    geardyn::forwardKinematics(model, data, c.q);
    double mass = 0;
    Vector3d moment = Vector3d::Zero();
    for (int i = 1; i <= model.jointCount(); ++i) {
      const geardyn::AugmentedLink<double>& link = model.augmentedLink(i);
      mass += link.mass;
      moment += link.mass * (data.world[i].rotation * link.com + data.world[i].translation);
    }
    const Vector3d com = geardyn::centerOfMass(model, data, c.q);
    worst_com = std::max(worst_com, relativeError(com, (moment / mass).eval()));
    EXPECT_LT(relativeError(com, (moment / mass).eval()), 1e-13) << "model " << index;
    EXPECT_NEAR(data.total_mass, mass, 1e-12 * mass);

    const Matrix3Xd J = geardyn::centerOfMassJacobian(model, data, c.q);
    EXPECT_EQ(data.com, com);
    for (int k = 0; k < nv; ++k) {
      const VectorXd step = kEpsilon * VectorXd::Unit(nv, k);
      const Vector3d plus = geardyn::centerOfMass(model, data, geardyn::integrate(model, c.q, step));
      const Vector3d minus = geardyn::centerOfMass(model, data, geardyn::integrate(model, c.q, (-step).eval()));
      const double error = relativeError(J.col(k), ((plus - minus) / (2 * kEpsilon)).eval());
      worst_jacobian = std::max(worst_jacobian, error);
      EXPECT_LT(error, 1e-7) << "model " << index << ", column " << k;
    }
    geardyn::centerOfMass(model, data, c.q, c.dq);
    const double velocity_error = relativeError(data.com_velocity, (J * c.dq).eval());
    worst_velocity = std::max(worst_velocity, velocity_error);
    EXPECT_LT(velocity_error, 1e-12) << "model " << index;

    // c̈ by second differences along q ⊕ (t v + t²/2 a).
    const Vector3d plus = geardyn::centerOfMass(model, data, along(model, c, kSecondStep));
    const Vector3d minus = geardyn::centerOfMass(model, data, along(model, c, -kSecondStep));
    geardyn::centerOfMass(model, data, c.q, c.dq, c.ddq);
    EXPECT_LT(relativeError(data.com_velocity, (J * c.dq).eval()), 1e-12);
    const Vector3d second = ((plus - com) - (com - minus)) / (kSecondStep * kSecondStep);
    const double acceleration_error = relativeError(data.com_acceleration, second);
    worst_acceleration = std::max(worst_acceleration, acceleration_error);
    EXPECT_LT(acceleration_error, 1e-6) << "model " << index;
  }
  std::cout << "centre of mass: largest error " << worst_com << "; J_com against finite differences " << worst_jacobian
            << "; velocity against J_com v " << worst_velocity << "; acceleration against second differences "
            << worst_acceleration << "\n";
}

// ---- centroidal momentum --------------------------------------------------------------

TEST(Centroidal, MomentumMatrixEqualsTheLinksMomentaAndTheRotorSpin) {
  double worst_rigid = 0, worst_spin = 0, worst_product = 0, worst_linear = 0;
  int spinning = 0;
  for (int index = 0; index < kModels; ++index) {
    const Case c = randomCase(index);
    const geardyn::Model<double>& model = c.model;
    const int nv = model.nv();
    geardyn::Data<double> data(model);
    const Vector3d com = geardyn::centerOfMass(model, data, c.q);
    // By hand: column k is the momentum at unit rate k, each augmented link's m ċ and
    // (c_i − G) × m ċ_i + R Ī Rᵀ ω from the World velocity of its frame (frame i).
    Matrix6Xd expected(6, nv);
    for (int k = 0; k < nv; ++k) {
      geardyn::forwardKinematics(model, data, c.q, VectorXd::Unit(nv, k));
      Vector6d h = Vector6d::Zero();
      for (int i = 1; i <= model.jointCount(); ++i) {
        const geardyn::AugmentedLink<double>& link = model.augmentedLink(i);
        const Vector6d twist = geardyn::frameVelocity(model, data, i, ReferenceFrame::World);
        const Matrix3d& R = data.world[i].rotation;
        const Vector3d center = R * link.com + data.world[i].translation;
        const Vector3d linear = link.mass * (twist.head<3>() + twist.tail<3>().cross(center));
        h.head<3>() += linear;
        h.tail<3>() += (center - com).cross(linear) + R * link.inertia_com * R.transpose() * twist.tail<3>();
      }
      expected.col(k) = h;
    }
    const Matrix6Xd rigid = geardyn::centroidalMomentumMatrix(model, data, c.q, RotorModel::Rigid);
    const double rigid_error = relativeError(rigid, expected);
    worst_rigid = std::max(worst_rigid, rigid_error);
    EXPECT_LT(rigid_error, 1e-12) << "model " << index;
    EXPECT_EQ(geardyn::centroidalMomentumMatrix(model, data, c.q, RotorModel::Approximate), rigid);

    // Complete − Rigid: the spin k_r I_m z_m in the angular rows of the rotor's joint column.
    const Matrix6Xd complete = geardyn::centroidalMomentumMatrix(model, data, c.q, RotorModel::Complete);
    Matrix6Xd spin = Matrix6Xd::Zero(6, nv);
    for (int k = 0; k < nv; ++k) spin.col(k).tail<3>() = spinMomentum(model, data, VectorXd::Unit(nv, k));
    const double spin_error = relativeError((complete - rigid).eval(), spin);
    worst_spin = std::max(worst_spin, spin_error);
    EXPECT_LT(spin_error, 1e-14) << "model " << index;
    if (!spin.isZero(0.0)) ++spinning;

    // h_G = A_G v in every rotor model, and its linear part m ċ.
    for (const RotorModel mode : {RotorModel::Complete, RotorModel::Approximate, RotorModel::Rigid}) {
      const Matrix6Xd A = geardyn::centroidalMomentumMatrix(model, data, c.q, mode);
      const Vector6d h = geardyn::centroidalMomentum(model, data, c.q, c.dq, mode);
      const double error = relativeError(h, (A * c.dq).eval());
      worst_product = std::max(worst_product, error);
      EXPECT_LT(error, 1e-12) << "model " << index << ", mode " << int(mode);
      EXPECT_EQ(&geardyn::centroidalMomentum(model, data, c.q, c.dq, mode), &data.centroidal_momentum);
      const Vector3d com_velocity = data.com_velocity;
      geardyn::centerOfMass(model, data, c.q, c.dq);
      const double linear_error = relativeError(h.head<3>(), (data.total_mass * data.com_velocity).eval());
      worst_linear = std::max(worst_linear, linear_error);
      EXPECT_LT(linear_error, 1e-12) << "model " << index;
      EXPECT_LT(relativeError(com_velocity, data.com_velocity), 1e-12);
    }
  }
  EXPECT_GT(spinning, kModels / 2);
  std::cout << "centroidal momentum matrix: rigid against the links' momenta " << worst_rigid
            << "; complete - rigid against the spin columns " << worst_spin << "; h_G against A_G v " << worst_product
            << "; linear part against m c_dot " << worst_linear << "\n";
}

TEST(Centroidal, FreeFlightConservesTheCompleteMomentumNotTheRigidOne) {
  // τ = 0, no gravity: q̈ = aba (complete model); d/dt h along q ⊕ (t v + t²/2 q̈) with
  // velocity v + t q̈, by central differences (step 1e-5), part by part, each relative to
  // its own size: the linear momentum m ċ, the angular momentum about the moving CoM G
  // (m ċ is parallel to ċ, so its rate is the external moment about G, zero) and about
  // the world's origin. With the complete model's q̈ the rigid momentum, which lacks the
  // rotors' spin, is not conserved: its angular part changes wherever the spin momentum
  // is not negligible (above 1e-3 of the angular momentum about G). Two states per
  // floating model: the drawn one, and the same with the trunk's twist a tenth of it
  // (the legs swinging under a nearly still trunk, where the spin matters most).
  constexpr double kEpsilon = 1e-5;
  double worst = 0, least_rigid = 1e300;
  int states = 0, rigid_states = 0, on_trunk = 0, on_world = 0, elsewhere = 0;
  for (int index = 1; index < kModels; index += 2) {
    const Case c = randomCase(index);
    ASSERT_TRUE(c.robot.floating_base);
    const geardyn::Model<double> model = c.model.withGravity(Vector3d::Zero());
    for (const auto& rotor : model.rotorRecords()) {
      ++(rotor.mount == 1 ? on_trunk : rotor.mount == 0 ? on_world : elsewhere);
    }
    geardyn::Data<double> data(model);
    for (const double trunk_scale : {1.0, 0.1}) {
      Case motion = c;
      motion.dq.head<6>() *= trunk_scale;
      motion.ddq = geardyn::aba(model, data, motion.q, motion.dq, VectorXd::Zero(model.nv()).eval());
      using Parts = Eigen::Matrix<double, 9, 1>;  // m ċ, h about G, h about the world's origin
      const auto momentum = [&](double t, RotorModel mode) {
        const Vector6d h =
            geardyn::centroidalMomentum(model, data, along(model, motion, t), (motion.dq + t * motion.ddq).eval(), mode);
        Parts out;
        out << h, h.tail<3>() + data.com.cross(h.head<3>());
        return out;
      };
      const auto relativeRates = [&](RotorModel mode) {  // |d/dt part| / |part| for the three parts
        const Parts size = momentum(0, mode);
        const Parts rate = (momentum(kEpsilon, mode) - momentum(-kEpsilon, mode)) / (2 * kEpsilon);
        return Eigen::Vector3d(rate.segment<3>(0).norm() / size.segment<3>(0).norm(),
                               rate.segment<3>(3).norm() / size.segment<3>(3).norm(),
                               rate.segment<3>(6).norm() / size.segment<3>(6).norm());
      };
      const double complete = relativeRates(RotorModel::Complete).maxCoeff();
      worst = std::max(worst, complete);
      EXPECT_LT(complete, 1e-7) << "model " << index << ": the complete momentum changes, relative rate " << complete;
      ++states;
      geardyn::forwardKinematics(model, data, motion.q);
      const double spin = spinMomentum(model, data, motion.dq).norm();
      if (spin > 1e-3 * momentum(0, RotorModel::Complete).segment<3>(3).norm()) {
        const double rigid = relativeRates(RotorModel::Rigid)[1];
        least_rigid = std::min(least_rigid, rigid);
        ++rigid_states;
        EXPECT_GT(rigid, 1e-4) << "model " << index << ": the rigid momentum is conserved too";
      }
    }
  }
  EXPECT_GE(states, 20);
  EXPECT_GE(rigid_states, 10);
  EXPECT_GT(on_trunk, 0);
  EXPECT_GT(on_world, 0);
  EXPECT_GT(elsewhere, 0);
  std::cout << "free flight, " << states << " states (rotors: " << on_trunk << " on the trunk, " << on_world
            << " on the world, " << elsewhere << " on other links): largest relative rate of the complete momentum "
            << worst << "; smallest of the rigid one's angular part about G, in the " << rigid_states
            << " states with spin, " << least_rigid << "\n";
}

// ---- arguments ------------------------------------------------------------------------

template <class F> std::string messageOf(F&& call) {
  try {
    call();
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "(no std::invalid_argument)";
}

TEST(Frames, WrongSizesAndUnknownFramesThrowNamingTheArgument) {
  const Case c = randomCase(1);  // a floating base
  ASSERT_TRUE(c.robot.floating_base);
  const geardyn::Model<double>& model = c.model;
  const int nv = model.nv();
  geardyn::Data<double> data(model);
  const VectorXd short_q = c.q.head(nv);  // nv entries where nq are expected
  Matrix6Xd J(6, nv), narrow(6, nv - 1);
  const auto has = [](const std::string& message, const std::string& part) {
    return message.find(part) != std::string::npos;
  };
  EXPECT_TRUE(has(messageOf([&] { geardyn::forwardKinematics(model, data, short_q); }), "q has size"));
  EXPECT_TRUE(has(messageOf([&] { geardyn::forwardKinematics(model, data, c.q, c.ddq.head(nv - 1).eval()); }),
                  "v has size"));
  EXPECT_TRUE(has(messageOf([&] { geardyn::forwardKinematics(model, data, c.q, c.dq, c.ddq.head(2).eval()); }),
                  "a has size"));
  EXPECT_TRUE(has(messageOf([&] { geardyn::frameJacobian(model, data, short_q, 0, ReferenceFrame::Local, J); }),
                  "q has size"));
  EXPECT_TRUE(has(messageOf([&] { geardyn::frameJacobian(model, data, c.q, 1, ReferenceFrame::World, narrow); }),
                  "J has size"));
  EXPECT_TRUE(has(messageOf([&] {
                    geardyn::frameJacobianTimeVariation(model, data, c.q, c.dq, 1, ReferenceFrame::World, narrow);
                  }),
                  "dJ has size"));
  EXPECT_TRUE(has(messageOf([&] { geardyn::centerOfMassJacobian(model, data, short_q); }), "q has size"));
  EXPECT_TRUE(has(messageOf([&] { geardyn::centroidalMomentum(model, data, c.q, c.ddq.head(3).eval()); }),
                  "v has size"));
  EXPECT_TRUE(has(messageOf([&] { geardyn::centroidalMomentumMatrix(model, data, short_q); }), "q has size"));
  const std::string unknown = "no_such_frame";
  for (const auto& message :
       {messageOf([&] { geardyn::framePlacement(model, data, unknown); }),
        messageOf([&] { geardyn::frameVelocity(model, data, unknown); }),
        messageOf([&] { geardyn::frameAcceleration(model, data, unknown, ReferenceFrame::World); }),
        messageOf([&] { geardyn::frameClassicalAcceleration(model, data, unknown); }),
        messageOf([&] { geardyn::frameJacobian(model, data, c.q, unknown, ReferenceFrame::World, J); }),
        messageOf([&] {
          geardyn::frameJacobianTimeVariation(model, data, c.q, c.dq, unknown, ReferenceFrame::World, J);
        })}) {
    EXPECT_TRUE(has(message, "'no_such_frame'")) << message;
  }
  EXPECT_THROW(geardyn::framePlacement(model, data, static_cast<int>(model.frames().size())), std::out_of_range);
  EXPECT_THROW(geardyn::frameVelocity(model, data, -1), std::out_of_range);
  // A named frame by name is the frame by index.
  geardyn::forwardKinematics(model, data, c.q, c.dq, c.ddq);
  const int tool = static_cast<int>(model.frames().size()) - 1;
  EXPECT_EQ(geardyn::frameClassicalAcceleration(model, data, "tool_b", ReferenceFrame::LocalWorldAligned),
            geardyn::frameClassicalAcceleration(model, data, tool, ReferenceFrame::LocalWorldAligned));
}

// ---- other scalars --------------------------------------------------------------------

// The floating-base case with nv = kAutoDiffDofs, for derivatives of that fixed size
// (Eigen::AutoDiffScalar with dynamic derivatives does not mix constants and variables).
constexpr int kAutoDiffDofs = 10;

TEST(Frames, FloatAndAutomaticDifferentiation) {
  int index = 1;
  while (index < kModels && randomCase(index).model.nv() != kAutoDiffDofs) index += 2;
  ASSERT_LT(index, kModels);
  const Case c = randomCase(index);
  ASSERT_TRUE(c.robot.floating_base);
  const geardyn::Model<double>& model = c.model;
  const int nv = model.nv(), frame = static_cast<int>(model.frames().size()) - 1;
  geardyn::Data<double> data(model);
  Matrix6Xd J(6, nv), dJ(6, nv);
  geardyn::frameJacobian(model, data, c.q, frame, ReferenceFrame::LocalWorldAligned, J);
  geardyn::frameJacobianTimeVariation(model, data, c.q, c.dq, frame, ReferenceFrame::Local, dJ);
  const Matrix3Xd J_com = geardyn::centerOfMassJacobian(model, data, c.q);
  const Matrix6Xd A = geardyn::centroidalMomentumMatrix(model, data, c.q);
  geardyn::forwardKinematics(model, data, c.q, c.dq, c.ddq);
  const Vector6d classical = geardyn::frameClassicalAcceleration(model, data, frame, ReferenceFrame::World);

  // float: the same numbers to single precision.
  const geardyn::Model<float> model_f = model.cast<float>();
  geardyn::Data<float> data_f(model_f);
  const Eigen::VectorXf q_f = c.q.cast<float>(), v_f = c.dq.cast<float>(), a_f = c.ddq.cast<float>();
  geardyn::Matrix6X<float> J_f(6, nv), dJ_f(6, nv);
  geardyn::frameJacobian(model_f, data_f, q_f, frame, ReferenceFrame::LocalWorldAligned, J_f);
  geardyn::frameJacobianTimeVariation(model_f, data_f, q_f, v_f, frame, ReferenceFrame::Local, dJ_f);
  double worst_float = relativeError(J_f.cast<double>().eval(), J);
  worst_float = std::max(worst_float, relativeError(dJ_f.cast<double>().eval(), dJ));
  worst_float = std::max(
      worst_float, relativeError(geardyn::centerOfMassJacobian(model_f, data_f, q_f).cast<double>().eval(), J_com));
  worst_float = std::max(
      worst_float, relativeError(geardyn::centroidalMomentumMatrix(model_f, data_f, q_f).cast<double>().eval(), A));
  geardyn::forwardKinematics(model_f, data_f, q_f, v_f, a_f);
  worst_float = std::max(
      worst_float,
      relativeError(
          geardyn::frameClassicalAcceleration(model_f, data_f, frame, ReferenceFrame::World).cast<double>().eval(),
          classical));
  EXPECT_LT(worst_float, 1e-4);
  geardyn::centerOfMass(model_f, data_f, q_f, v_f, a_f);
  geardyn::centroidalMomentum(model_f, data_f, q_f, v_f);

  // Eigen::AutoDiffScalar: along q ⊕ δ, ∂p/∂δ is the LocalWorldAligned J's linear rows and
  // ∂c/∂δ is J_com; ∂h_G/∂v is A_G.
  using AD = Eigen::AutoDiffScalar<Eigen::Matrix<double, kAutoDiffDofs, 1>>;
  const geardyn::Model<AD> model_ad = model.cast<AD>();
  geardyn::Data<AD> data_ad(model_ad);
  geardyn::VectorX<AD> seeds(nv), q_ad = c.q.cast<AD>(), v_ad = c.dq.cast<AD>();
  for (int k = 0; k < nv; ++k) seeds[k] = AD(0.0, kAutoDiffDofs, k);
  const geardyn::VectorX<AD> moved = geardyn::integrate(model_ad, q_ad, seeds);
  geardyn::forwardKinematics(model_ad, data_ad, moved);
  const geardyn::Placement<AD> placement = geardyn::framePlacement(model_ad, data_ad, frame);
  const geardyn::Vector3<AD> com = geardyn::centerOfMass(model_ad, data_ad, moved);
  Matrix3Xd dp(3, nv), dc(3, nv);
  for (int r = 0; r < 3; ++r) {
    dp.row(r) = placement.translation[r].derivatives().transpose();
    dc.row(r) = com[r].derivatives().transpose();
  }
  double worst_ad = std::max(relativeError(dp, J.topRows<3>().eval()), relativeError(dc, J_com));
  for (int k = 0; k < nv; ++k) v_ad[k] = AD(c.dq[k], kAutoDiffDofs, k);
  const geardyn::Vector6<AD> h = geardyn::centroidalMomentum(model_ad, data_ad, q_ad, v_ad);
  Matrix6Xd dh(6, nv);
  for (int r = 0; r < 6; ++r) dh.row(r) = h[r].derivatives().transpose();
  worst_ad = std::max(worst_ad, relativeError(dh, A));
  EXPECT_LT(worst_ad, 1e-12);
  std::cout << "float against double: largest error " << worst_float << "; automatic differentiation against J, J_com "
            << "and A_G: " << worst_ad << "\n";
  geardyn::Matrix6X<AD> J_ad(6, nv);
  geardyn::frameJacobian(model_ad, data_ad, q_ad, frame, ReferenceFrame::Local, J_ad);
  geardyn::frameJacobianTimeVariation(model_ad, data_ad, q_ad, v_ad, frame, ReferenceFrame::World, J_ad);
  geardyn::centerOfMassJacobian(model_ad, data_ad, q_ad);
  geardyn::centroidalMomentumMatrix(model_ad, data_ad, q_ad);
  geardyn::forwardKinematics(model_ad, data_ad, q_ad, v_ad, v_ad);
  geardyn::frameClassicalAcceleration(model_ad, data_ad, frame, ReferenceFrame::LocalWorldAligned);
  geardyn::centerOfMass(model_ad, data_ad, q_ad, v_ad, v_ad);
}

}  // namespace frames_test

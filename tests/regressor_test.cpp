// The linear parametrisation (regressor.hpp): Y π against the Lagrange model of eqs 13–18,
// Y itself determined column by column from models that share the kinematics, the
// structure of eq 34, the parameter round trip, base parameters (random models and the
// elbow of Section 7, docs/regressor.md) and identification.
#include "reference/lagrange.hpp"
#include "reference/random_robot.hpp"
#include "support/random_case.hpp"
#include "support/elbow_model.hpp"
#include "support/from_reference.hpp"
#include "support/relative_error.hpp"

#include <geardyn/geardyn.hpp>
#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

namespace regressor_test {

using geardyn::Parameter;
using geardyn::RotorModel;
using geardyn_test::RefMode;
using Eigen::MatrixXd;
using Eigen::VectorXd;

const int kRandomModels = geardyn_test::randomModels(120);
constexpr int kP = geardyn::kParametersPerJoint;

using geardyn_test::RandomCase;

RandomCase randomCase(int index, double foreign_mount_probability = 0.3) {
  geardyn_test::CaseOptions options;
  options.seed = 7000 + index;
  options.robot.dof = 1 + index % 12;
  options.robot.tree = index % 2 == 1;
  options.robot.random_gravity = index % 3 == 0;
  options.robot.foreign_mount_probability = foreign_mount_probability;
  return geardyn_test::randomCase(options);
}

using geardyn_test::relativeError;

// Whether link a is link b or one of its ancestors.
bool isAncestorOrSelf(const geardyn::Model<double>& model, int a, int b) {
  for (int l = b; l > 0; l = model.parent(l)) {
    if (l == a) return true;
  }
  return a == 0;
}

// A physical random π for `model`: masses 0.5..5 kg, centres within 0.3 m, inertias from
// random principal moments, I_m 1e-5..1e-3 for the joints that have a rotor.
VectorXd randomPhysicalParameters(const geardyn::Model<double>& model, std::mt19937& rng) {
  VectorXd pi(kP * model.nv());
  for (int i = 1; i <= model.jointCount(); ++i) {
    const double m = geardyn_test::detail::uniform(rng, 0.5, 5.0);
    const Eigen::Vector3d c = geardyn_test::detail::randomOffset(rng, 0.0, 0.3);
    const Eigen::Matrix3d I = geardyn_test::detail::randomInertia(rng, m) +
                              m * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
    const double Im = model.rotor(i) ? geardyn_test::detail::logUniform(rng, 1e-5, 1e-3) : 0.0;
    pi.segment<kP>(geardyn::parameterIndex(i, Parameter::Mass)) << m, m * c, I(0, 0), I(0, 1), I(0, 2), I(1, 1),
        I(1, 2), I(2, 2), Im;
  }
  return pi;
}

const RefMode kModes[] = {RefMode::Complete, RefMode::Approximate, RefMode::Rigid};

TEST(Regressor, TimesParametersEqualsLagrange) {
  for (int index = 0; index < kRandomModels; ++index) {
    const RandomCase c = randomCase(index);
    for (auto bodies : {geardyn_test::RotorBodies::Separate, geardyn_test::RotorBodies::InMountInertial}) {
      const geardyn::Model<double> model = geardyn_test::toModel(c.robot, bodies);
      geardyn::Data<double> data(model);
      const VectorXd pi = geardyn::parameters(model);
      for (RefMode mode : kModes) {
        const VectorXd expected = geardyn_test::inverseDynamics(c.robot, c.q, c.dq, c.ddq, mode);
        const MatrixXd& Y = geardyn::regressor(model, data, c.q, c.dq, c.ddq, geardyn_test::toRotorModel(mode));
        ASSERT_EQ(Y.rows(), model.nv());
        ASSERT_EQ(Y.cols(), kP * model.nv());
        EXPECT_LT(relativeError(Y * pi, expected), 1e-9) << "model " << index << " mode " << int(mode);
      }
    }
  }
}

// Y is fixed by the kinematics and the state: with 11 n + 5 physical parameter vectors
// spanning R^{11n}, Y π_k = rnea(model with π_k) for all k determines every column.
TEST(Regressor, EveryColumnIsDeterminedByModelsSharingTheKinematics) {
  for (int index = 0; index < geardyn_test::randomModels(24); ++index) {
    const RandomCase c = randomCase(index);
    const geardyn::Model<double> model = geardyn_test::toModel(c.robot);
    const int p = kP * model.nv();
    std::mt19937 rng(31 + index);
    MatrixXd parameters(p, p + 5), torques(model.nv(), p + 5);
    for (int k = 0; k < p + 5; ++k) {
      parameters.col(k) = randomPhysicalParameters(model, rng);
      const geardyn::Model<double> variant = geardyn::withParameters(model, VectorXd(parameters.col(k)));
      geardyn::Data<double> variant_data(variant);
      torques.col(k) = geardyn::rnea(variant, variant_data, c.q, c.dq, c.ddq);
    }
    // Columns of joints without a rotor have no I_m to vary: rank p minus their number.
    int rotorless = 0;
    for (int i = 1; i <= model.jointCount(); ++i) rotorless += !model.rotor(i);
    EXPECT_EQ(Eigen::FullPivLU<MatrixXd>(parameters).rank(), p - rotorless) << "model " << index;
    geardyn::Data<double> data(model);
    const MatrixXd& Y = geardyn::regressor(model, data, c.q, c.dq, c.ddq);
    EXPECT_LT(relativeError(Y * parameters, torques), 1e-9) << "model " << index;
  }
}

// Eq 34: row j of block i is zero unless joint j is i or an ancestor of i; rotor i's column
// only has rows i and the mount's path to the base. With every rotor on its parent and a
// chain, Y is block upper-triangular.
TEST(Regressor, ZeroBlocksAreExactlyZero) {
  int chains = 0, checked_zeros = 0;
  for (int index = 0; index < kRandomModels; ++index) {
    const RandomCase c = randomCase(index, index % 4 == 0 ? 0.0 : 0.5);
    const geardyn::Model<double> model = geardyn_test::toModel(c.robot);
    geardyn::Data<double> data(model);
    const MatrixXd& Y = geardyn::regressor(model, data, c.q, c.dq, c.ddq);
    const int n = model.nv();
    const bool standard_chain = index % 4 == 0;  // a chain (even index), rotors on parents
    for (int i = 1; i <= n; ++i) {
      const auto& rotor = model.rotor(i);
      for (int j = 1; j <= n; ++j) {
        const bool link_share = isAncestorOrSelf(model, j, i);
        for (int k = 0; k < kP - 1; ++k) {
          if (!link_share) {
            EXPECT_EQ(Y(j - 1, kP * (i - 1) + k), 0.0) << "model " << index << " row " << j << " block " << i;
            ++checked_zeros;
          }
        }
        const bool rotor_share = rotor && (j == i || (rotor->mount > 0 && isAncestorOrSelf(model, j, rotor->mount)));
        if (!rotor_share) {
          EXPECT_EQ(Y(j - 1, geardyn::parameterIndex(i, Parameter::RotorInertia)), 0.0)
              << "model " << index << " row " << j << " rotor " << i;
        }
      }
    }
    if (standard_chain) {
      ++chains;
      for (int i = 1; i < n; ++i) {
        EXPECT_EQ(Y.block(i, kP * (i - 1), n - i, kP).cwiseAbs().maxCoeff(), 0.0) << "model " << index;
      }
    }
  }
  EXPECT_GT(chains, kRandomModels / 6);
  EXPECT_GT(checked_zeros, kRandomModels * 80);
}

TEST(Parameters, RoundTripIsExact) {
  for (int index = 0; index < geardyn_test::randomModels(40); ++index) {
    const RandomCase c = randomCase(index);
    const geardyn::Model<double> model = geardyn_test::toModel(c.robot);
    const VectorXd pi = geardyn::parameters(model);
    const geardyn::Model<double> same = geardyn::withParameters(model, pi);
    EXPECT_EQ(geardyn::parameters(same), pi) << "model " << index;
    geardyn::Data<double> data(model), same_data(same);
    for (RotorModel mode : {RotorModel::Complete, RotorModel::Approximate, RotorModel::Rigid}) {
      const VectorXd tau = geardyn::rnea(model, data, c.q, c.dq, c.ddq, mode);
      EXPECT_LT(relativeError(geardyn::rnea(same, same_data, c.q, c.dq, c.ddq, mode), tau), 1e-13);
    }
    std::mt19937 rng(5 + index);
    const VectorXd other = randomPhysicalParameters(model, rng);
    EXPECT_EQ(geardyn::parameters(geardyn::withParameters(model, other)), other) << "model " << index;
  }
}

TEST(Parameters, NamesFollowTheOrderOfEq31) {
  const RandomCase c = randomCase(2);
  const auto names = geardyn::parameterNames(geardyn_test::toModel(c.robot));
  ASSERT_EQ(names.size(), static_cast<std::size_t>(kP * 3));
  const std::vector<std::string> block2(names.begin() + kP, names.begin() + 2 * kP);
  EXPECT_EQ(block2, (std::vector<std::string>{"m2", "mx2", "my2", "mz2", "Ixx2", "Ixy2", "Ixz2", "Iyy2", "Iyz2",
                                              "Izz2", "Im2"}));
  EXPECT_EQ(geardyn::parameterIndex(2, Parameter::InertiaYY), kP + 7);
}

void expectThrowsWith(const std::function<void()>& call, const std::string& text) {
  try {
    call();
    ADD_FAILURE() << "no exception, expected one mentioning '" << text << "'";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find(text), std::string::npos) << error.what();
  }
}

TEST(Parameters, NonPhysicalParametersAreRefusedByName) {
  const RandomCase c = randomCase(5);  // 6 joints
  geardyn_test::RefRobot robot = c.robot;
  robot.joints[3].has_rotor = false;
  const geardyn::Model<double> model = geardyn_test::toModel(robot);
  const VectorXd pi = geardyn::parameters(model);
  expectThrowsWith([&] { geardyn::withParameters(model, VectorXd(pi.head(10))); }, "has 10 entries, expected 66");
  VectorXd bad = pi;
  bad[geardyn::parameterIndex(2, Parameter::Mass)] = -1;
  expectThrowsWith([&] { geardyn::withParameters(model, bad); }, "link 2");
  bad = pi;
  bad[geardyn::parameterIndex(3, Parameter::InertiaXX)] = -1;
  expectThrowsWith([&] { geardyn::withParameters(model, bad); }, "link 3");
  bad = pi;
  bad[geardyn::parameterIndex(4, Parameter::RotorInertia)] = 1e-4;
  expectThrowsWith([&] { geardyn::withParameters(model, bad); }, "joint 4 ('joint4') has no rotor, so Im4 must be 0");
  bad = pi;
  bad[geardyn::parameterIndex(5, Parameter::RotorInertia)] = -1e-4;
  expectThrowsWith([&] { geardyn::withParameters(model, bad); }, "joint 5");
  bad = pi;
  bad[geardyn::parameterIndex(6, Parameter::FirstMomentY)] = std::nan("");
  expectThrowsWith([&] { geardyn::withParameters(model, bad); }, "link 6");
}

TEST(Regressor, SizesAreChecked) {
  const geardyn::Model<double> model = geardyn_test::toModel(randomCase(3).robot);
  geardyn::Data<double> data(model);
  const VectorXd ok = VectorXd::Zero(model.nv()), wrong = VectorXd::Zero(model.nv() + 1);
  expectThrowsWith([&] { geardyn::regressor(model, data, wrong, ok, ok); }, "regressor: q has size");
  expectThrowsWith([&] { geardyn::regressor(model, data, ok, ok, wrong); }, "regressor: ddq has size");
}

// Y_b K π = Y π on states the reduction never saw, K(:, independent) = 1, and the count is
// the rank of Y over generic states.
// Y_b K = Y on random states (to 1e-8: a 1-DoF model with five links has base columns
// whose scaled singular values reach 1e-7), K(:, independent) = 1, and as many base
// parameters as the rank of Y stacked over further states (40, or twice as many rows as π
// has entries), in the complete and the usual model.
void expectBaseParametersReproduceTheRegressor(const geardyn::Model<double>& model, unsigned seed,
                                               const std::string& label) {
  for (RotorModel mode : {RotorModel::Complete, RotorModel::Approximate}) {
    geardyn::BaseParameterOptions options;
    options.rotor_model = mode;
    const auto base = geardyn::baseParameters(model, options);
    ASSERT_EQ(base.K.rows(), base.count());
    ASSERT_EQ(base.K.cols(), model.parameterCount());
    ASSERT_EQ(static_cast<int>(base.combinations.size()), base.count());
    EXPECT_EQ(MatrixXd(base.K(Eigen::all, base.independent)), MatrixXd::Identity(base.count(), base.count()));
    geardyn::Data<double> data(model);
    std::mt19937 rng(seed);
    const int n = model.nv(), states = std::max(40, 2 * model.parameterCount() / n + 1);
    MatrixXd stacked(n * states, model.parameterCount());
    for (int s = 0; s < states; ++s) {
      const VectorXd q = geardyn_test::randomVector(rng, n, 3.0), dq = geardyn_test::randomVector(rng, n, 2.0),
                     ddq = geardyn_test::randomVector(rng, n, 2.0);
      const MatrixXd& Y = geardyn::regressor(model, data, q, dq, ddq, mode);
      stacked.middleRows(s * n, n) = Y;
      EXPECT_LT(relativeError(MatrixXd(Y(Eigen::all, base.independent) * base.K), Y), 1e-8) << label;
    }
    // The rank of the columns scaled to unit norm (their scales span many decades: k² I_m
    // beside a light link's first moment), those of rounding size set to zero.
    const double largest = stacked.colwise().norm().maxCoeff();
    for (Eigen::Index c = 0; c < stacked.cols(); ++c) {
      const double norm = stacked.col(c).norm();
      stacked.col(c) = norm > 1e-13 * largest ? VectorXd(stacked.col(c) / norm) : VectorXd::Zero(stacked.rows());
    }
    Eigen::JacobiSVD<MatrixXd> svd(stacked);
    svd.setThreshold(1e-10);
    EXPECT_EQ(svd.rank(), base.count()) << label << " mode " << int(mode);
  }
}

TEST(BaseParameters, ReproduceTheRegressorAndCountTheRank) {
  for (int index = 0; index < geardyn_test::randomModels(60); ++index) {
    expectBaseParametersReproduceTheRegressor(geardyn_test::toModel(randomCase(index).robot), 100 + index,
                                              "model " + std::to_string(index));
  }
}

// Coupling rows (one Im column per further rotor) and mimic joints (fixed bases: q has nv
// entries), every other model each.
TEST(BaseParameters, ReproduceTheRegressorWithCouplingRowsAndMimicJoints) {
  int further_rotors = 0, mimic_models = 0;
  for (int index = 0; index < geardyn_test::randomModels(60); ++index) {
    geardyn_test::CaseOptions options;
    options.seed = 7500 + index;
    options.robot.dof = 2 + index % 10;
    options.robot.tree = index % 4 >= 2;
    options.robot.foreign_mount_probability = 0.3;
    options.robot.coupled_rotor_probability = 0.5;
    options.robot.mimic_probability = index % 2 == 1 ? 0.4 : 0.0;
    const geardyn::Model<double> model = geardyn_test::toModel(geardyn_test::randomCase(options).robot);
    further_rotors += model.parameterCount() - kP * model.jointCount();
    mimic_models += model.hasMimicJoints();
    expectBaseParametersReproduceTheRegressor(model, 200 + index, "model " + std::to_string(index));
  }
  EXPECT_GT(further_rotors, geardyn_test::randomModels(60));
  EXPECT_GT(mimic_models, geardyn_test::randomModels(60) / 4);
}

// Eight links that all follow one coordinate: one row per state, more base parameters than
// the 40 states asked for; baseParameters stacks enough states to find them all (with 40
// it found 40, and Y_b K missed Y by up to 30 %). Their columns are close to dependent (the
// links' angles are m q + c with different m), so Y_b K = Y holds to 1e-6 here and the
// numerical rank depends on its threshold (48 to 50 of them).
TEST(BaseParameters, OneCoordinateDrivingEightLinksGetsEnoughStates) {
  geardyn_test::CaseOptions options;
  options.seed = 7600;
  options.robot.dof = 8;
  options.robot.mimic_probability = 1.0;
  const geardyn::Model<double> model = geardyn_test::toModel(geardyn_test::randomCase(options).robot);
  ASSERT_EQ(model.nv(), 1);
  geardyn::BaseParameterOptions asked;
  asked.samples = 40;
  const auto base = geardyn::baseParameters(model, asked);
  EXPECT_GT(base.count(), 40);
  geardyn::Data<double> data(model);
  std::mt19937 rng(7601);
  for (int s = 0; s < 20; ++s) {
    const VectorXd q = geardyn_test::randomVector(rng, 1, 3.0), dq = geardyn_test::randomVector(rng, 1, 2.0),
                   ddq = geardyn_test::randomVector(rng, 1, 2.0);
    const MatrixXd& Y = geardyn::regressor(model, data, q, dq, ddq);
    EXPECT_LT(relativeError(MatrixXd(Y(Eigen::all, base.independent) * base.K), Y), 1e-6) << "state " << s;
  }
}

// Section 7 under the paper's assumptions (diagonal Î_i, first moments along x only), in
// geardyn's link frames: frame 1's z is the DH frame 1's y (α_1 = π/2), so Izz1 is the
// paper's Î_1yy; frames 2 and 3 have the DH axes. The analysis is in docs/regressor.md.
TEST(BaseParameters, ElbowMatchesTheAnalysisOfSection7) {
  geardyn_test::elbow::ElbowBodies b;
  b.a2 = 0.5; b.a3 = 0.4; b.kr1 = 80; b.kr2 = -100; b.kr3 = 50;
  b.ml1 = 8; b.Il1 = Eigen::Vector3d(0.1, 0.12, 0.14).asDiagonal();
  b.ml2 = 5; b.xl2 = -0.2; b.Il2xx = 0.01; b.Il2yy = 0.2; b.Il2zz = 0.2;
  b.ml3 = 3; b.xl3 = -0.2; b.Il3xx = 0.01; b.Il3yy = 0.05; b.Il3zz = 0.05;
  b.It1 = b.It2 = b.It3 = 2e-4; b.Im1 = b.Im2 = b.Im3 = 3e-4; b.mm1 = b.mm2 = b.mm3 = 1;
  b.cm2 = Eigen::Vector3d(0, 0.1, 0); b.xm3 = -0.3;
  const geardyn::Model<double> model = geardyn_test::elbow::elbowModel(b);
  geardyn::BaseParameterOptions options;
  options.free.assign(kP * 3, false);
  for (int i = 1; i <= 3; ++i) {
    for (Parameter p : {Parameter::Mass, Parameter::FirstMomentX, Parameter::InertiaXX, Parameter::InertiaYY,
                        Parameter::InertiaZZ, Parameter::RotorInertia}) {
      options.free[geardyn::parameterIndex(i, p)] = true;
    }
  }
  const double a2 = b.a2, k1 = b.kr1, k2 = b.kr2;
  const std::string a2_squared = std::to_string(a2 * a2).substr(0, 4), k1_squared = std::to_string(int(k1 * k1));
  const auto complete = geardyn::baseParameters(model, options);
  const std::vector<std::string> expected = {
      "Izz1 + " + k1_squared + "·Im1 + Iyy2 + " + a2_squared + "·m3 + Iyy3",  // π_1
      "mx2 + 0.5·m3",                                                      // π_2
      "Ixx2 - Iyy2 - " + a2_squared + "·m3",                               // π_3
      "Izz2 + " + a2_squared + "·m3",                                      // π_4 without k_r2² I_m2
      "Im2",                                                               // π_8
      "mx3",                                                               // π_6
      "Ixx3 - Iyy3",                                                       // π_5
      "Izz3",                                                              // π_7
      "Im3",                                                               // π_9
  };
  EXPECT_EQ(complete.combinations, expected);
  // The coefficients themselves, not only their printed digits.
  const auto column = [&](int joint, Parameter p) { return complete.K.col(geardyn::parameterIndex(joint, p)); };
  EXPECT_NEAR(column(3, Parameter::Mass)[0], a2 * a2, 1e-12);
  EXPECT_NEAR(column(3, Parameter::Mass)[1], a2, 1e-12);
  EXPECT_NEAR(column(3, Parameter::Mass)[2], -a2 * a2, 1e-12);
  EXPECT_NEAR(column(1, Parameter::RotorInertia)[0], k1 * k1, 1e-8);

  // The usual model cannot tell I_m2 from Î_2zz: it folds k_r2² I_m2 into π_4 as printed.
  options.rotor_model = RotorModel::Approximate;
  const auto usual = geardyn::baseParameters(model, options);
  ASSERT_EQ(usual.count(), 8);
  EXPECT_EQ(usual.combinations[3], "Izz2 + " + std::to_string(int(k2 * k2)) + "·Im2 + " + a2_squared + "·m3");
}

std::vector<geardyn::Sample<double>> simulatedSamples(const geardyn::Model<double>& model, int count,
                                                      const VectorXd& noise, std::mt19937& rng) {
  geardyn::Data<double> data(model);
  std::normal_distribution<double> gaussian(0.0, 1.0);
  std::vector<geardyn::Sample<double>> samples;
  const int n = model.nv();
  for (int s = 0; s < count; ++s) {
    geardyn::Sample<double> sample;
    sample.q = geardyn_test::randomVector(rng, n, 3.0);
    sample.dq = geardyn_test::randomVector(rng, n, 2.0);
    sample.ddq = geardyn_test::randomVector(rng, n, 4.0);
    sample.tau = geardyn::rnea(model, data, sample.q, sample.dq, sample.ddq);
    for (int j = 0; j < n; ++j) sample.tau[j] += noise[j] * gaussian(rng);
    samples.push_back(sample);
  }
  return samples;
}

TEST(Identification, RecoversTheBaseParametersWithinTheirStandardDeviations) {
  int noisy_estimates = 0;
  double sum_of_squares = 0;
  for (int index = 0; index < 12; ++index) {
    const RandomCase c = randomCase(index * 5 + 2);
    const geardyn::Model<double> model = geardyn_test::toModel(c.robot);
    const int n = model.nv();
    const auto base = geardyn::baseParameters(model);
    const VectorXd truth = base.K * geardyn::parameters(model);
    std::mt19937 rng(200 + index);

    // Noiseless: exact up to rounding, and the reported deviations are as small.
    const auto exact = geardyn::identify(model, base, simulatedSamples(model, 300, VectorXd::Zero(n), rng));
    EXPECT_LT(relativeError(exact.estimate, truth), 1e-8) << "model " << index;
    EXPECT_LT(exact.residual_deviation, 1e-9);
    EXPECT_GE(exact.condition_number, 1.0);

    // Noisy, each joint its own σ_j, weighted by 1/σ_j.
    VectorXd noise(n);
    for (int j = 0; j < n; ++j) noise[j] = 0.02 * (1 + j % 3);
    geardyn::IdentificationOptions<double> options;
    options.joint_weights = noise.cwiseInverse();
    const auto noisy = geardyn::identify(model, base, simulatedSamples(model, 300, noise, rng), options);
    EXPECT_NEAR(noisy.residual_deviation, 1.0, 0.1) << "weighted residuals have unit deviation";
    for (int b = 0; b < base.count(); ++b) {
      const double z = (noisy.estimate[b] - truth[b]) / noisy.standard_deviation[b];
      EXPECT_LT(std::abs(z), 4.5) << "model " << index << " " << base.combinations[b];
      sum_of_squares += z * z;
      ++noisy_estimates;
    }
  }
  // The standardised errors are unit normal: their mean square is near 1.
  EXPECT_NEAR(sum_of_squares / noisy_estimates, 1.0, 0.2) << noisy_estimates << " estimates";
}

TEST(Identification, BadInputIsRefusedByName) {
  const geardyn::Model<double> model = geardyn_test::toModel(randomCase(4).robot);
  const auto base = geardyn::baseParameters(model);
  std::mt19937 rng(1);
  auto samples = simulatedSamples(model, 100, VectorXd::Zero(model.nv()), rng);
  expectThrowsWith([&] { geardyn::identify(model, base, std::vector<geardyn::Sample<double>>(samples.begin(), samples.begin() + 1)); },
                   "more than the");
  samples[7].tau = VectorXd::Zero(2);
  expectThrowsWith([&] { geardyn::identify(model, base, samples); }, "sample 7: tau has size 2x1");
  // A robot standing still excites no inertia.
  auto still = simulatedSamples(model, 100, VectorXd::Zero(model.nv()), rng);
  for (auto& sample : still) {
    sample.q.setZero();
    sample.dq.setZero();
    sample.ddq.setZero();
  }
  expectThrowsWith([&] { geardyn::identify(model, base, still); }, "do not excite every base parameter");
  geardyn::IdentificationOptions<double> options;
  options.joint_weights = VectorXd::Ones(1);
  expectThrowsWith([&] { geardyn::identify(model, base, still, options); }, "1 joint weights, expected");
}

}  // namespace regressor_test

// Identification of the dynamic parameters (Section 5: τ = Y π, base parameters β = K π)
// of an arm whose "measured" torques come from the complete rotor model, once with the
// complete model and once with the usual diagonal-armature one (rotors as k_r² I_m on the
// diagonal of B). The arm follows an exciting trajectory, a finite Fourier series per
// joint; the torques get Gaussian noise. A second, different trajectory with noiseless
// torques then tests how well each identified model predicts τ.
//
//   geardyn-identify [--model MODEL.urdf] [--noise PERCENT] [--seed N]
//
// Defaults: the bundled PUMA 560, noise σ_j = 1 % of joint j's RMS torque, seed 1. The
// output is the same on every run (every random number comes from std::mt19937, whose
// sequence the C++ standard fixes, through the conversions below).
#include <geardyn/geardyn.hpp>
#include <geardyn/regressor.hpp>
#include <geardyn/urdf.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <random>
#include <string>
#include <vector>

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;
using geardyn::RotorModel;
using Model = geardyn::Model<double>;
using Samples = std::vector<geardyn::Sample<double>>;

const char* const kUsage = R"(Usage: geardyn-identify [--model MODEL.urdf] [--noise PERCENT] [--seed N]

Identifies the base parameters of MODEL.urdf (default: the bundled PUMA 560) from
torques simulated with the complete rotor model plus Gaussian noise along an exciting
trajectory (5 harmonics of 0.1 Hz, 100 Hz, one period), with the complete model and with
the usual diagonal-armature one, and compares their predictions on a second trajectory
(0.15 Hz) with noiseless torques.

Options:
  --model MODEL.urdf  the robot (default: examples/models/puma560.urdf)
  --noise PERCENT     torque noise of joint j: sigma_j = PERCENT % of joint j's RMS
                      torque along the trajectory (default 1; > 0)
  --seed N            seed of the noise (default 1); the trajectories are fixed
  -h, --help          show this help

Exit status: 0 on success, 1 for a model it cannot load or identify, 2 for a bad
command line.
)";

constexpr int kHarmonics = 5;
constexpr double kRate = 100;                // samples per second
constexpr double kExcitingFrequency = 0.1;   // Hz, the identification trajectory
constexpr double kValidationFrequency = 0.15;
constexpr unsigned kExcitingSeed = 1, kValidationSeed = 2;

/// Uniform in (0, 1) and standard normal (Box–Muller) draws from mt19937's raw output,
/// which the standard fixes (its distributions are implementation-defined).
struct Draws {
  std::mt19937 engine;
  explicit Draws(unsigned seed) : engine(seed) {}
  double uniform() { return (double(engine()) + 0.5) / 4294967296.0; }
  double gaussian() {
    const double radius = std::sqrt(-2 * std::log(uniform()));
    return radius * std::cos(2 * M_PI * uniform());
  }
};

/// q_j(t) = c_j + Σ_l (a_jl sin(l ω t) − b_jl cos(l ω t)) / (l ω), so that
/// q̇_j = Σ_l a_jl cos(l ω t) + b_jl sin(l ω t): periodic, with period 2π/ω.
struct FourierTrajectory {
  double omega;
  VectorXd center;
  MatrixXd a, b;  // n × harmonics

  void at(double t, VectorXd& q, VectorXd& dq, VectorXd& ddq) const {
    q = center;
    dq.setZero();
    ddq.setZero();
    for (int l = 1; l <= a.cols(); ++l) {
      const double w = l * omega, s = std::sin(w * t), c = std::cos(w * t);
      q += (a.col(l - 1) * s - b.col(l - 1) * c) / w;
      dq += a.col(l - 1) * c + b.col(l - 1) * s;
      ddq += w * (b.col(l - 1) * c - a.col(l - 1) * s);
    }
  }
};

/// Coefficients uniform in [−1, 1], then each joint's scaled so that over the samples it
/// stays within half its range around the middle of its limits (and within ±1.2 rad or
/// m), and its speed within half its velocity limit (2 rad/s or m/s without limits).
FourierTrajectory excitingTrajectory(const Model& model, double frequency, unsigned seed, int samples) {
  const int n = model.nv();
  Draws draws(seed);
  FourierTrajectory trajectory{2 * M_PI * frequency, VectorXd::Zero(n), MatrixXd(n, kHarmonics),
                               MatrixXd(n, kHarmonics)};
  for (int j = 0; j < n; ++j) {
    for (int l = 0; l < kHarmonics; ++l) {
      trajectory.a(j, l) = 2 * draws.uniform() - 1;
      trajectory.b(j, l) = 2 * draws.uniform() - 1;
    }
  }
  VectorXd amplitude = VectorXd::Constant(n, 1.2), speed = VectorXd::Constant(n, 2.0);
  for (int i = 1; i <= n; ++i) {
    const auto& limits = model.limits(i);
    if (!limits) continue;
    if (std::isfinite(limits->lower) && std::isfinite(limits->upper)) {
      trajectory.center[i - 1] = 0.5 * (limits->lower + limits->upper);
      amplitude[i - 1] = std::min(amplitude[i - 1], 0.25 * (limits->upper - limits->lower));
    }
    if (std::isfinite(limits->velocity)) speed[i - 1] = 0.5 * limits->velocity;
  }
  VectorXd q(n), dq(n), ddq(n), peak_q = VectorXd::Zero(n), peak_dq = VectorXd::Zero(n);
  for (int k = 0; k < samples; ++k) {
    trajectory.at(k / kRate, q, dq, ddq);
    peak_q = peak_q.cwiseMax((q - trajectory.center).cwiseAbs());
    peak_dq = peak_dq.cwiseMax(dq.cwiseAbs());
  }
  for (int j = 0; j < n; ++j) {
    const double scale = std::min(amplitude[j] / peak_q[j], speed[j] / peak_dq[j]);
    trajectory.a.row(j) *= scale;
    trajectory.b.row(j) *= scale;
  }
  return trajectory;
}

/// One period of the trajectory at kRate, with the complete model's torques (no noise).
Samples sampleTrajectory(const Model& model, geardyn::Data<double>& data, const FourierTrajectory& trajectory,
                         double frequency) {
  const int n = model.nv(), count = static_cast<int>(std::lround(kRate / frequency));
  Samples samples(count, {VectorXd(n), VectorXd(n), VectorXd(n), VectorXd(n)});
  for (int k = 0; k < count; ++k) {
    geardyn::Sample<double>& sample = samples[k];
    trajectory.at(k / kRate, sample.q, sample.dq, sample.ddq);
    sample.tau = geardyn::rnea(model, data, sample.q, sample.dq, sample.ddq, RotorModel::Complete);
  }
  return samples;
}

/// Per joint, √(mean of x_j²) over the samples, x = what(sample).
template <class What> VectorXd rootMeanSquare(const Samples& samples, What what) {
  VectorXd sum = VectorXd::Zero(samples.front().q.size());
  for (const geardyn::Sample<double>& sample : samples) sum += what(sample).cwiseAbs2();
  return (sum / double(samples.size())).cwiseSqrt();
}

/// One identification: the base parameters in a rotor model, what they are for the true
/// robot (K π), and the least-squares estimate.
struct Fit {
  const char* name;
  geardyn::BaseParameters<double> base;
  VectorXd truth;
  geardyn::Identification<double> result;

  double error(int b) const { return (result.estimate[b] - truth[b]) / result.standard_deviation[b]; }
  /// "28.0 (b39)": the largest |error(b)| and its parameter.
  std::string worstError() const {
    int worst = 0;
    for (int b = 1; b < base.count(); ++b) worst = std::abs(error(b)) > std::abs(error(worst)) ? b : worst;
    char text[32];
    std::snprintf(text, sizeof text, "%.1f (b%d)", std::abs(error(worst)), worst + 1);
    return text;
  }
};

Fit identifyWith(const char* name, RotorModel rotor_model, const Model& model, const Samples& samples,
                 const VectorXd& noise) {
  geardyn::BaseParameterOptions options;
  options.rotor_model = rotor_model;
  Fit fit{name, geardyn::baseParameters(model, options), {}, {}};
  fit.truth = fit.base.K * geardyn::parameters(model);
  // K's folded coefficients come from least squares: a combination that cancels exactly
  // (e.g. Ixx6 − Iyy6 of a symmetric body) comes out as rounding, ~1e-20, not 0.
  const double scale = fit.truth.cwiseAbs().maxCoeff();
  for (double& value : fit.truth) value = std::abs(value) < 1e-12 * scale ? 0.0 : value;
  geardyn::IdentificationOptions<double> weighting;
  weighting.joint_weights = noise.cwiseInverse();  // weighted least squares: σ̂ ≈ 1 for a right model
  fit.result = geardyn::identify(model, fit.base, samples, weighting);
  return fit;
}

/// The table of base parameters of one or more fits made on the same base (same
/// combinations): true value, then each fit's estimate, standard deviation and error in
/// standard deviations. Parameters are named after their leading entry of π, with a *
/// for a combination, which follows the table.
void printTable(const std::vector<const Fit*>& fits) {
  const geardyn::BaseParameters<double>& base = fits.front()->base;
  std::printf("\n%-11s %10s", "base", "true");
  for (std::size_t f = 0; f < fits.size(); ++f) std::printf(f + 1 < fits.size() ? "   %-27s" : "   %s", fits[f]->name);
  std::printf("\n%-11s %10s", "parameter", "(K pi)");
  for (std::size_t f = 0; f < fits.size(); ++f) std::printf("   %10s %9s %6s", "estimate", "std dev", "err/sd");
  std::printf("\n");
  std::vector<int> combined;
  for (int b = 0; b < base.count(); ++b) {
    const std::string& combination = base.combinations[b];
    const std::string leading = combination.substr(0, combination.find(' '));
    const bool is_combination = leading.size() != combination.size();
    if (is_combination) combined.push_back(b);
    std::printf("b%-3d %-6s %10.4g", b + 1, (leading + (is_combination ? "*" : "")).c_str(), fits.front()->truth[b]);
    for (const Fit* fit : fits) {
      std::printf("   %10.4g %9.2g %6.1f", fit->result.estimate[b], fit->result.standard_deviation[b], fit->error(b));
    }
    std::printf("\n");
  }
  // The combinations, several to a line while they fit in about 110 columns.
  std::string line;
  for (int b : combined) {
    const std::string item = "b" + std::to_string(b + 1) + " = " + base.combinations[b];
    if (!line.empty() && line.size() + 2 + item.size() > 110) {
      std::printf("* %s\n", line.c_str());
      line.clear();
    }
    line += (line.empty() ? "" : "; ") + item;
  }
  if (!line.empty()) std::printf("* %s\n", line.c_str());
}

[[noreturn]] void usageError(const std::string& message) {
  std::cerr << "geardyn-identify: " << message << " (see --help)\n";
  std::exit(2);
}

double numberArgument(const std::string& option, const std::string& text) {
  std::size_t used = 0;
  double value = 0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || !std::isfinite(value)) {
    usageError(option + " needs a number, got '" + text + "'");
  }
  return value;
}

}  // namespace

int main(int argc, char** argv) {
  std::string model_path = GEARDYN_EXAMPLES_DIR "/models/puma560.urdf";
  double noise_percent = 1;
  unsigned noise_seed = 1;
  for (int k = 1; k < argc; ++k) {
    const std::string option = argv[k];
    if (option == "-h" || option == "--help") {
      std::cout << kUsage;
      return 0;
    }
    if (option != "--model" && option != "--noise" && option != "--seed") usageError("unknown argument '" + option + "'");
    if (k + 1 >= argc) usageError(option + " needs a value");
    const std::string value = argv[++k];
    if (option == "--model") {
      model_path = value;
    } else if (option == "--noise") {
      noise_percent = numberArgument(option, value);
      if (!(noise_percent > 0)) usageError("--noise must be > 0 (percent of each joint's RMS torque), got " + value);
    } else {
      const double seed = numberArgument(option, value);
      if (seed < 0 || seed > 4294967295.0 || seed != std::floor(seed)) {
        usageError("--seed needs an integer from 0 to 4294967295, got " + value);
      }
      noise_seed = static_cast<unsigned>(seed);
    }
  }

  try {
    const Model model = geardyn::urdf::loadFile(model_path);
    geardyn::Data<double> data(model);
    const int n = model.nv();

    // The identification data: the exciting trajectory, complete-model torques plus noise.
    const FourierTrajectory exciting =
        excitingTrajectory(model, kExcitingFrequency, kExcitingSeed, std::lround(kRate / kExcitingFrequency));
    Samples samples = sampleTrajectory(model, data, exciting, kExcitingFrequency);
    const VectorXd tau_rms = rootMeanSquare(samples, [](const auto& s) { return s.tau; });
    const VectorXd noise = noise_percent / 100 * tau_rms;
    Draws draws(noise_seed);
    for (geardyn::Sample<double>& sample : samples) {
      for (int j = 0; j < n; ++j) sample.tau[j] += noise[j] * draws.gaussian();
    }

    const std::string file_name = model_path.substr(model_path.find_last_of('/') + 1);
    std::printf("%s, %d joints. Identification: %d harmonics of %g Hz, %zu samples at %g Hz (one period),\n",
                file_name.c_str(), n, kHarmonics, kExcitingFrequency, samples.size(), kRate);
    std::printf("torques of the complete model + Gaussian noise sd_j = %g %% of RMS tau_j (seed %u)\n", noise_percent,
                noise_seed);
    int width = 10;  // of the joint-name column
    for (int i = 1; i <= n; ++i) width = std::max(width, static_cast<int>(model.jointName(i).size()));
    std::printf("%-*s %16s %10s %10s %10s %10s\n", width, "joint", "q range", "peak dq", "peak ddq", "RMS tau", "noise sd");
    for (int j = 0; j < n; ++j) {
      double low = 1e300, high = -1e300, peak_dq = 0, peak_ddq = 0;
      for (const geardyn::Sample<double>& sample : samples) {
        low = std::min(low, sample.q[j]);
        high = std::max(high, sample.q[j]);
        peak_dq = std::max(peak_dq, std::abs(sample.dq[j]));
        peak_ddq = std::max(peak_ddq, std::abs(sample.ddq[j]));
      }
      std::printf("%-*s %7.2f..%-7.2f %10.3g %10.3g %10.4g %10.3g\n", width, model.jointName(j + 1).c_str(), low, high,
                  peak_dq, peak_ddq, tau_rms[j], noise[j]);
    }

    const Fit complete = identifyWith("complete model", RotorModel::Complete, model, samples, noise);
    const Fit usual = identifyWith("usual model (armature)", RotorModel::Approximate, model, samples, noise);
    const std::vector<const Fit*> fits = {&complete, &usual};

    std::printf("\nweighted least squares, %d equations    %16s %16s\n", complete.result.equations, "complete", "usual");
    std::printf("  base parameters                       %16d %16d\n", complete.base.count(), usual.base.count());
    std::printf("  condition number of W                 %16.3g %16.3g\n", complete.result.condition_number,
                usual.result.condition_number);
    std::printf("  residual sd (1: tau explained to the noise) %10.4f %16.4f\n", complete.result.residual_deviation,
                usual.result.residual_deviation);
    std::printf("  largest |estimate - K pi| / sd        %16s %16s\n", complete.worstError().c_str(),
                usual.worstError().c_str());
    if (complete.base.combinations == usual.base.combinations && complete.truth.isApprox(usual.truth, 1e-9)) {
      printTable(fits);
    } else {
      printTable({&complete});
      printTable({&usual});
    }

    // Validation: another trajectory, noiseless complete-model torques, each model's
    // prediction Y_b β̂ with the regressor in its own rotor model.
    const FourierTrajectory other = excitingTrajectory(model, kValidationFrequency, kValidationSeed,
                                                       std::lround(kRate / kValidationFrequency));
    const Samples validation = sampleTrajectory(model, data, other, kValidationFrequency);
    std::vector<VectorXd> rms_error;
    for (const Fit* fit : fits) {
      rms_error.push_back(rootMeanSquare(validation, [&](const geardyn::Sample<double>& s) -> VectorXd {
        const MatrixXd& Y = geardyn::regressor(model, data, s.q, s.dq, s.ddq, fit->base.rotor_model);
        return Y(Eigen::all, fit->base.independent) * fit->result.estimate - s.tau;
      }));
    }
    const VectorXd validation_rms = rootMeanSquare(validation, [](const auto& s) { return s.tau; });
    std::printf("\nvalidation: %d harmonics of %g Hz, %zu samples, noiseless complete-model tau\n", kHarmonics,
                kValidationFrequency, validation.size());
    std::printf("%-*s %12s %14s %14s %14s\n", width, "RMS (N m)", "tau", "error complete", "error usual", "usual/complete");
    for (int j = 0; j < n; ++j) {
      std::printf("%-*s %12.4g %14.3g %14.3g %14.1f\n", width, model.jointName(j + 1).c_str(), validation_rms[j],
                  rms_error[0][j], rms_error[1][j], rms_error[1][j] / rms_error[0][j]);
    }
    const auto overall = [n](const VectorXd& rms) { return std::sqrt(rms.squaredNorm() / n); };
    std::printf("%-*s %12.4g %14.3g %14.3g %14.1f\n", width, "all", overall(validation_rms), overall(rms_error[0]),
                overall(rms_error[1]), overall(rms_error[1]) / overall(rms_error[0]));
    // Each joint's error relative to its RMS torque, so that the wrist counts as much as
    // the shoulder.
    const VectorXd relative_complete = rms_error[0].cwiseQuotient(validation_rms),
                   relative_usual = rms_error[1].cwiseQuotient(validation_rms);
    std::printf("%-*s %12s %13.3g%% %13.3g%% %14.1f\n", width, "all, rel.", "", 100 * overall(relative_complete),
                100 * overall(relative_usual), overall(relative_usual) / overall(relative_complete));
  } catch (const std::exception& error) {
    std::cerr << "geardyn-identify: " << error.what() << "\n";
    return 1;
  }
  return 0;
}

// The MIT Mini Cheetah in a jump's flight phase: gravity, no contact, the trunk free. A
// controller swings the legs from the push-off pose, through a tuck, to the landing pose,
// with joint torques computed on the complete rotor model, the truth here. The same joint
// torques then drive the usual model (each rotor a diagonal armature k_r² I_m) from the
// same state (RK4, 1 ms), and the example reports where the usual model puts the robot at
// touch-down, and why: in flight the angular momentum about the centre of mass is
// conserved, and the rotors' spin (k_r I_m q̇ per rotor, 6:1 and 9.33:1 gears) is a good
// part of it, which the usual model does not have, so its trunk turns differently.
//
//   geardyn-legged [MODEL.urdf [OUTPUT_PREFIX]]
//
// Defaults: the bundled Mini Cheetah and ./legged (legged.csv, legged.svg).
#include <geardyn/centroidal.hpp>
#include <geardyn/geardyn.hpp>
#include <geardyn/urdf.hpp>

#include "../svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

namespace {

using Eigen::Quaterniond;
using Eigen::Vector3d;
using Eigen::VectorXd;
using geardyn::RotorModel;

constexpr double kStep = 1e-3;
constexpr double kFlight = 0.3;  // s: the time in the air after a take-off at 1.47 m/s upwards
constexpr double kPi = 3.14159265358979323846;

// Each leg's swing (abad, hip, knee; the model's joint axes are not mirrored, so every leg
// takes the same angles, but the abads splay the legs outwards, right legs negative):
//   q(t) = q_push + (q_land − q_push) (1 − cos πs) / 2 + q_tuck sin² πs,   s = t / T,
// from the push-off pose (feet behind the hips) to the landing pose (feet ahead), at rest
// at both ends; the knees tuck in between at up to 15 rad/s.
const double kPush[3] = {0.0, -1.0, 1.2}, kLand[3] = {0.2, -0.4, 1.4}, kTuck[3] = {0.0, -0.2, 1.4};

struct Swing {
  VectorXd q, dq, ddq;  // the 12 leg joints
};

Swing swing(const geardyn::Model<double>& model, double t) {
  const int legs = model.nv() - 6;
  Swing d{VectorXd(legs), VectorXd(legs), VectorXd(legs)};
  const double w = kPi / kFlight, c = std::cos(w * t), s = std::sin(w * t);
  for (int k = 0; k < legs; ++k) {
    const int j = k % 3;
    const double side = j == 0 && model.jointName(k + 2)[1] == 'R' ? -1 : 1;  // FR_, HR_
    const double span = side * (kLand[j] - kPush[j]) / 2, tuck = side * kTuck[j];
    d.q[k] = side * kPush[j] + span * (1 - c) + tuck * s * s;
    d.dq[k] = span * w * s + tuck * w * 2 * s * c;
    d.ddq[k] = span * w * w * c + tuck * w * w * 2 * (c * c - s * s);
  }
  return d;
}

// Computed torque in flight, on the complete model. The trunk's acceleration is not the
// controller's to choose: with no contact the trunk's rows of B a + h = [0; τ] are zero,
// which gives a_trunk = −B_tt⁻¹ (B_tl a_legs + h_t); then τ_legs = B_lt a_trunk + B_ll a_legs + h_l.
VectorXd flightTorques(const geardyn::Model<double>& model, geardyn::Data<double>& data, const VectorXd& q,
                       const VectorXd& dq, const Swing& d) {
  const int legs = model.nv() - 6;
  const VectorXd a_legs = d.ddq + 40.0 * (d.dq - dq.tail(legs)) + 400.0 * (d.q - q.tail(legs));
  const Eigen::MatrixXd B = geardyn::massMatrix(model, data, q);
  const VectorXd h = geardyn::nonlinearEffects(model, data, q, dq);
  VectorXd a(model.nv());
  a.tail(legs) = a_legs;
  a.head<6>() = -B.topLeftCorner<6, 6>().ldlt().solve(B.topRightCorner(6, legs) * a_legs + h.head<6>());
  VectorXd tau = VectorXd::Zero(model.nv());  // nothing on the trunk: no contact
  tau.tail(legs) = B.bottomRows(legs) * a + h.tail(legs);
  return tau;
}

struct Run {
  RotorModel rotor_model;
  const char* name;
  VectorXd q, dq;
  double energy0 = 0, work = 0;    // T + U at t = 0; the joint torques' work so far
  std::vector<VectorXd> positions;
  std::vector<Vector3d> momenta;   // angular momentum about the centre of mass, world axes
  std::vector<double> bookkeeping; // T + U − work − energy0: zero but for the integrator's error
};

double energy(const geardyn::Model<double>& model, geardyn::Data<double>& data, const Run& run) {
  return geardyn::kineticEnergy(model, data, run.q, run.dq, run.rotor_model) +
         geardyn::potentialEnergy(model, data, run.q);
}

Quaterniond orientation(const VectorXd& q) { return Quaterniond(q[6], q[3], q[4], q[5]); }  // w x y z

double degrees(double radians) { return radians * 180 / kPi; }

Vector3d rollPitchYaw(const VectorXd& q) {  // of the trunk, R = Rz(yaw) Ry(pitch) Rx(roll)
  const Eigen::Matrix3d R = orientation(q).toRotationMatrix();
  return Vector3d(std::atan2(R(2, 1), R(2, 2)), std::asin(-R(2, 0)), std::atan2(R(1, 0), R(0, 0)));
}

}  // namespace

int main(int argc, char** argv) {
  const std::string model_path = argc > 1 ? argv[1] : GEARDYN_EXAMPLES_DIR "/models/mini_cheetah.urdf";
  const std::string prefix = argc > 2 ? argv[2] : "legged";
  geardyn::urdf::LoadOptions options;
  options.floating_base = true;      // a free-flyer, root_joint, above the trunk: joint 1
  geardyn::urdf::LoadReport report;  // collects the warnings rather than printing them
  geardyn::Model<double> model = [&] {
    try {
      return geardyn::urdf::loadFile(model_path, options, &report);
    } catch (const std::exception& error) {
      std::cerr << "geardyn-legged: " << error.what() << "\n";
      std::exit(1);
    }
  }();
  geardyn::Data<double> data(model);
  const int legs = model.nv() - 6;
  if (!model.hasFloatingBase() || legs != 12) {
    std::cerr << "geardyn-legged: " << model_path
              << ": expected a floating base and 12 leg joints (the Mini Cheetah's)\n";
    return 1;
  }

  // Take-off. q = [x y z qx qy qz qw | legs]: the trunk 0.3 m up, level (quaternion
  // identity), the legs at the push-off pose. v = [v; ω | q̇ legs], v and ω in the trunk's
  // frame: rising at 1.47 m/s (back at this height after kFlight), 1 m/s forward, turning
  // a little about every axis; the legs at rest.
  VectorXd q0 = geardyn::neutral(model), v0 = VectorXd::Zero(model.nv());
  q0[2] = 0.3;
  q0.tail(legs) = swing(model, 0).q;
  v0.head<6>() << 1.0, 0.0, 9.81 * kFlight / 2, 0.2, 0.5, 0.3;
  std::vector<Run> runs = {{RotorModel::Complete, "complete", q0, v0, 0, 0, {}, {}, {}},
                           {RotorModel::Approximate, "usual", q0, v0, 0, 0, {}, {}, {}}};
  for (Run& run : runs) run.energy0 = energy(model, data, run);
  Run &complete = runs[0], &usual = runs[1];

  std::vector<double> times;
  double spin_peak = 0, work_peak = 0, speed_peak = 0;
  Vector3d torque_difference = Vector3d::Zero(), torque_peak = Vector3d::Zero();  // abad, hip, knee
  const int steps = static_cast<int>(kFlight / kStep + 0.5);
  for (int step = 0; step <= steps; ++step) {
    times.push_back(step * kStep);
    for (Run& run : runs) {
      run.positions.push_back(run.q);
      // Each model's own angular momentum: the complete model's includes the rotors' spin,
      // the usual model's (its rotors locked to their mounts, plus k_r² I_m) does not.
      run.momenta.push_back(geardyn::centroidalMomentum(model, data, run.q, run.dq, run.rotor_model).tail<3>());
      run.bookkeeping.push_back(energy(model, data, run) - run.work - run.energy0);
    }
    // The rotors' spin momentum on the complete model's flight: what the usual model lacks.
    const Vector3d locked =
        geardyn::centroidalMomentum(model, data, complete.q, complete.dq, RotorModel::Approximate).tail<3>();
    spin_peak = std::max(spin_peak, (complete.momenta.back() - locked).norm());
    speed_peak = std::max(speed_peak, complete.dq.tail(legs).cwiseAbs().maxCoeff());
    work_peak = std::max(work_peak, std::abs(complete.work));
    if (step == steps) break;

    // The controller acts on the complete model's state; the usual model gets the same τ.
    const VectorXd tau = flightTorques(model, data, complete.q, complete.dq, swing(model, step * kStep));

    // The joint torques the usual model gives for the complete model's motion (q, q̇, q̈).
    // It misses most of the hip's: the knee rotor, on the thigh, spins up with the knee,
    // and its reaction k_r I_m q̈_knee (9.33 × 63e-6 kg m² × 300 rad/s²) is the hip's load.
    const VectorXd ddq = geardyn::forwardDynamics(model, data, complete.q, complete.dq, tau);
    const VectorXd usual_tau = geardyn::rnea(model, data, complete.q, complete.dq, ddq, RotorModel::Approximate);
    for (int k = 0; k < legs; ++k) {
      torque_difference[k % 3] = std::max(torque_difference[k % 3], std::abs(usual_tau[6 + k] - tau[6 + k]));
      torque_peak[k % 3] = std::max(torque_peak[k % 3], std::abs(tau[6 + k]));
    }

    for (Run& run : runs) {
      const VectorXd before = run.q.tail(legs);
      geardyn::rungeKutta4Step(model, data, run.q, run.dq, tau, kStep, run.rotor_model);
      run.work += tau.tail(legs).dot(run.q.tail(legs) - before);  // τ is held over the step
    }
  }

  // CSV: the trunk's roll, pitch, yaw (rad) and height, the front-left hip and knee, for
  // both models, and the angle between the two trunk orientations (deg).
  const int hip = model.coordinates(model.jointIndices({"FL_hip_joint"})[0]).idx_q;
  const int knee = model.coordinates(model.jointIndices({"FL_knee_joint"})[0]).idx_q;
  std::vector<double> apart;  // deg
  for (size_t k = 0; k < times.size(); ++k) {
    apart.push_back(degrees(orientation(complete.positions[k]).angularDistance(orientation(usual.positions[k]))));
  }
  std::ofstream csv(prefix + ".csv");
  csv.precision(17);
  csv << "t";
  for (const char* name : {"complete", "approximate"}) {
    for (const char* column : {"roll", "pitch", "yaw", "z", "FL_hip", "FL_knee"}) csv << "," << column << "_" << name;
  }
  csv << ",orientation_difference_deg\n";
  for (size_t k = 0; k < times.size(); ++k) {
    csv << times[k];
    for (const Run& run : runs) {
      const VectorXd& q = run.positions[k];
      const Vector3d rpy = rollPitchYaw(q);
      csv << "," << rpy[0] << "," << rpy[1] << "," << rpy[2] << "," << q[2] << "," << q[hip] << "," << q[knee];
    }
    csv << "," << apart[k] << "\n";
  }

  // SVG: trunk roll, pitch, yaw (complete solid, usual dashed), the angle between the two
  // trunk orientations, and the front-left hip and knee.
  std::vector<double> angles[2][5];  // per run: roll, pitch, yaw (deg), hip, knee (rad)
  for (int r = 0; r < 2; ++r) {
    for (const VectorXd& q : runs[r].positions) {
      const Vector3d rpy = rollPitchYaw(q);
      for (int c = 0; c < 3; ++c) angles[r][c].push_back(degrees(rpy[c]));
      angles[r][3].push_back(q[hip]);
      angles[r][4].push_back(q[knee]);
    }
  }
  auto range = [&](int first, int last) {  // of angles[.][first..last]
    double low = 1e300, high = -1e300;
    for (int r = 0; r < 2; ++r) {
      for (int c = first; c <= last; ++c) {
        low = std::min(low, *std::min_element(angles[r][c].begin(), angles[r][c].end()));
        high = std::max(high, *std::max_element(angles[r][c].begin(), angles[r][c].end()));
      }
    }
    return std::make_pair(low, high);
  };
  const auto trunk_range = range(0, 2), leg_range = range(3, 4);
  const svg_plot::Panel trunk{80, 40, 640, 260, 0, kFlight, trunk_range.first, trunk_range.second};
  const svg_plot::Panel difference{80, 380, 640, 160, 0, kFlight, 0, *std::max_element(apart.begin(), apart.end())};
  const svg_plot::Panel leg{80, 620, 640, 200, 0, kFlight, leg_range.first, leg_range.second};
  const char* colours[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd"};
  const char* labels[] = {"trunk roll", "trunk pitch", "trunk yaw", "FL hip", "FL knee"};
  std::ofstream svg(prefix + ".svg");
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"900\" height=\"880\" font-family=\"sans-serif\">\n"
      << "<rect width=\"900\" height=\"880\" fill=\"white\"/>\n";
  svg_plot::frame(svg, trunk, "Mini Cheetah in flight, same joint torques: complete (solid), usual (dashed) model",
                  "deg");
  svg_plot::frame(svg, difference, "angle between the two models' trunk orientations", "deg");
  svg_plot::frame(svg, leg, "front-left leg", "rad");
  for (int c = 0; c < 5; ++c) {
    for (int r = 0; r < 2; ++r) svg_plot::polyline(svg, c < 3 ? trunk : leg, times, angles[r][c], colours[c], r == 1);
    svg << "<text x=\"740\" y=\"" << (c < 3 ? 60 : 580) + 18 * c << "\" font-size=\"12\" fill=\"" << colours[c] << "\">"
        << labels[c] << "</text>\n";
  }
  svg_plot::polyline(svg, difference, times, apart, "#333", false);
  svg << "</svg>\n";

  // The claims. Gravity is the only external force, so the centre of mass follows the same
  // parabola in both models: the trunk's position differs only as far as its orientation
  // and the legs do. Its orientation differs as the angular momentum is shared differently.
  int triangle = 0;
  for (const auto& warning : report.warnings) triangle += warning.message.find("triangle") != std::string::npos;
  std::printf("%s: floating base, %d joints, %d rotors, nq = %d, nv = %d; %zu load warnings, %d of them an inertia "
              "violating the triangle inequality (as published, docs/models.md)\n",
              model_path.c_str(), model.jointCount() - 1, static_cast<int>(model.rotorRecords().size()), model.nq(),
              model.nv(), report.warnings.size(), triangle);
  std::printf("flight of %g s, RK4 at h = %g s, legs from push-off through a tuck to landing, joint speeds up to "
              "%.1f rad/s; the same joint torques drive both models\n",
              kFlight, kStep, speed_peak);
  const VectorXd &qc = complete.positions.back(), &qu = usual.positions.back();
  const Vector3d rpy = (rollPitchYaw(qu) - rollPitchYaw(qc)).unaryExpr([](double a) { return degrees(a); });
  std::printf("at touch-down the usual model is off the complete one by:\n");
  std::printf("  trunk orientation %.3f deg (usual - complete: roll %.3f, pitch %.3f, yaw %.3f deg)\n", apart.back(),
              rpy[0], rpy[1], rpy[2]);
  std::printf("  trunk position %.3f mm\n", 1e3 * (qu.head<3>() - qc.head<3>()).norm());
  std::printf("  joint angles up to %.3f deg\n", degrees((qu.tail(legs) - qc.tail(legs)).cwiseAbs().maxCoeff()));
  std::printf("angular momentum about the centre of mass, each model its own (complete: rotor spin included):\n");
  for (const Run& run : runs) {
    double drift = 0;
    for (const Vector3d& h : run.momenta) drift = std::max(drift, (h - run.momenta.front()).norm());
    std::printf("  %-8s %.6f kg m^2/s, largest change %.2e relative\n", run.name, run.momenta.front().norm(),
                drift / run.momenta.front().norm());
  }
  std::printf("  the rotors' spin in the complete model's flight: up to %.4f kg m^2/s, %.1f%% of the total\n",
              spin_peak, 100 * spin_peak / complete.momenta.front().norm());
  std::printf("energy: T + U - (work of the joint torques), work up to %.4f J:\n", work_peak);
  for (const Run& run : runs) {
    double worst = 0;
    for (double e : run.bookkeeping) worst = std::max(worst, std::abs(e));
    std::printf("  %-8s constant to %.2e J\n", run.name, worst);
  }
  std::printf("joint torques the usual model gives for the complete model's motion, largest difference "
              "(percent of the group's peak torque):\n");
  const char* groups[] = {"abad", "hip", "knee"};
  for (int g = 0; g < 3; ++g) {
    std::printf("  %-5s %.4f N m of %.4f N m (%.1f%%)\n", groups[g], torque_difference[g], torque_peak[g],
                100 * torque_difference[g] / torque_peak[g]);
  }
  std::printf("wrote %s.csv and %s.svg\n", prefix.c_str(), prefix.c_str());
  return 0;
}

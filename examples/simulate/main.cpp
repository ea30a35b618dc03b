// An arm released under gravity with zero joint torques, simulated for 2 s with the
// complete rotor model and with the usual diagonal-armature model from the same initial
// state (RK4, 1 ms). Writes the trajectories and energies as CSV and draws them as SVG.
//
//   geardyn-simulate [MODEL.urdf [OUTPUT_PREFIX]]
//
// Defaults: the bundled PUMA 560 and ./simulate (simulate.csv, simulate.svg).
#include <geardyn/geardyn.hpp>
#include <geardyn/urdf.hpp>

#include "../svg_plot.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

namespace {

using Eigen::VectorXd;

constexpr double kStep = 1e-3;
constexpr double kDuration = 2.0;
constexpr int kSamplesEvery = 10;  // steps between recorded samples

struct Run {
  geardyn::RotorModel rotor_model;
  VectorXd q, dq;
  std::vector<VectorXd> positions;
  std::vector<double> energies;
};

double totalEnergy(const geardyn::Model<double>& model, geardyn::Data<double>& data, const Run& run) {
  return geardyn::kineticEnergy(model, data, run.q, run.dq, run.rotor_model) + geardyn::potentialEnergy(model, data, run.q);
}

using svg_plot::frame;
using svg_plot::Panel;
using svg_plot::polyline;

}  // namespace

int main(int argc, char** argv) {
  const std::string model_path = argc > 1 ? argv[1] : GEARDYN_EXAMPLES_DIR "/models/puma560.urdf";
  const std::string prefix = argc > 2 ? argv[2] : "simulate";
  geardyn::Model<double> model = [&] {
    try {
      return geardyn::urdf::loadFile(model_path);
    } catch (const std::exception& error) {
      std::cerr << "geardyn-simulate: " << error.what() << "\n";
      std::exit(1);
    }
  }();
  geardyn::Data<double> data(model);
  const int n = model.nv();

  // Released from rest with the arm stretched out, every joint a little off zero.
  VectorXd q0(n);
  for (int i = 0; i < n; ++i) q0[i] = 0.2 * (i % 2 == 0 ? 1 : -1) + 0.1 * i;
  std::vector<Run> runs = {{geardyn::RotorModel::Complete, q0, VectorXd::Zero(n), {}, {}},
                           {geardyn::RotorModel::Approximate, q0, VectorXd::Zero(n), {}, {}}};
  const VectorXd tau = VectorXd::Zero(n);
  std::vector<double> times;
  const int steps = static_cast<int>(kDuration / kStep + 0.5);
  for (int step = 0; step <= steps; ++step) {
    if (step % kSamplesEvery == 0) {
      times.push_back(step * kStep);
      for (Run& run : runs) {
        run.positions.push_back(run.q);
        run.energies.push_back(totalEnergy(model, data, run));
      }
    }
    if (step == steps) break;
    for (Run& run : runs) geardyn::rungeKutta4Step(model, data, run.q, run.dq, tau, kStep, run.rotor_model);
  }

  std::ofstream csv(prefix + ".csv");
  csv.precision(17);
  csv << "t";
  for (const char* name : {"complete", "approximate"}) {
    for (int i = 1; i <= n; ++i) csv << ",q_" << name << ":" << model.jointName(i);
    csv << ",energy_" << name;
  }
  csv << "\n";
  for (size_t k = 0; k < times.size(); ++k) {
    csv << times[k];
    for (const Run& run : runs) {
      for (int i = 0; i < n; ++i) csv << "," << run.positions[k][i];
      csv << "," << run.energies[k];
    }
    csv << "\n";
  }

  // Joint angles (complete: solid, usual: dashed), their difference, and each model's
  // energy change.
  double q_low = 1e300, q_high = -1e300, d_low = 0, d_high = 0, e_low = 0, e_high = 0;
  for (size_t k = 0; k < times.size(); ++k) {
    const VectorXd difference = runs[0].positions[k] - runs[1].positions[k];
    d_low = std::min(d_low, difference.minCoeff());
    d_high = std::max(d_high, difference.maxCoeff());
  }
  for (const Run& run : runs) {
    for (const VectorXd& q : run.positions) {
      q_low = std::min(q_low, q.minCoeff());
      q_high = std::max(q_high, q.maxCoeff());
    }
    for (double e : run.energies) {
      e_low = std::min(e_low, e - run.energies.front());
      e_high = std::max(e_high, e - run.energies.front());
    }
  }
  if (e_high - e_low < 1e-15) e_high = e_low + 1e-15;
  if (d_high - d_low < 1e-15) d_high = d_low + 1e-15;
  const char* colours[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f"};
  const Panel angles{80, 40, 640, 300, 0, kDuration, q_low, q_high};
  const Panel differences{80, 420, 640, 200, 0, kDuration, d_low, d_high};
  const Panel energy{80, 700, 640, 160, 0, kDuration, e_low, e_high};
  const std::string name = model_path.substr(model_path.find_last_of('/') + 1);
  std::ofstream svg(prefix + ".svg");
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"900\" height=\"920\" font-family=\"sans-serif\">\n"
      << "<rect width=\"900\" height=\"920\" fill=\"white\"/>\n";
  frame(svg, angles, name + " released under gravity, tau = 0: complete (solid) and usual (dashed) model", "q (rad)");
  frame(svg, differences, "q complete - q usual: what the rotor coupling changes", "rad");
  for (int i = 0; i < n; ++i) {
    for (size_t r = 0; r < runs.size(); ++r) {
      std::vector<double> values;
      for (const VectorXd& q : runs[r].positions) values.push_back(q[i]);
      polyline(svg, angles, times, values, colours[i % 8], r == 1);
    }
    std::vector<double> difference;
    for (size_t k = 0; k < times.size(); ++k) difference.push_back(runs[0].positions[k][i] - runs[1].positions[k][i]);
    polyline(svg, differences, times, difference, colours[i % 8], false);
    svg << "<text x=\"740\" y=\"" << 60 + 18 * i << "\" font-size=\"12\" fill=\"" << colours[i % 8] << "\">"
        << model.jointName(i + 1) << "</text>\n";
  }
  frame(svg, energy, "total energy T + U minus its initial value (RK4, h = 1 ms)", "J");
  for (size_t r = 0; r < runs.size(); ++r) {
    std::vector<double> change;
    for (double e : runs[r].energies) change.push_back(e - runs[r].energies.front());
    polyline(svg, energy, times, change, "#333", r == 1);
  }
  svg << "</svg>\n";

  std::printf("%s: %d joints, %g s at h = %g s (RK4), tau = 0 under gravity\n", model_path.c_str(), n, kDuration, kStep);
  std::printf("%-10s %14s %14s %14s\n", "joint", "q complete", "q usual", "difference");
  for (int i = 0; i < n; ++i) {
    const double complete = runs[0].positions.back()[i], usual = runs[1].positions.back()[i];
    std::printf("%-10s %14.6f %14.6f %14.6f\n", model.jointName(i + 1).c_str(), complete, usual, complete - usual);
  }
  for (const Run& run : runs) {
    double drift = 0;
    for (double e : run.energies) drift = std::max(drift, std::abs(e - run.energies.front()));
    std::printf("%s model: largest energy change %.3g J of %.6g J\n",
                run.rotor_model == geardyn::RotorModel::Complete ? "complete" : "usual", drift, run.energies.front());
  }
  std::printf("wrote %s.csv and %s.svg\n", prefix.c_str(), prefix.c_str());
  return 0;
}

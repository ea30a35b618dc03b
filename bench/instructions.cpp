// geardyn-instructions ROBOT ALGORITHM CALLS: calls one geardyn algorithm CALLS times on one
// of geardyn-bench's robots (complete model, fixed random state, q nudged each call so that
// nothing is hoisted), for bench/count_instructions, which runs it under callgrind with two
// values of CALLS: the difference is the instruction count of one call, free of the noise
// of timings on a shared machine (bench/README.md, "Instruction counts").
#include "geardyn_side.hpp"

#include <geardyn/geardyn.hpp>

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#ifndef GEARDYN_BENCH_MODELS_DIR
#define GEARDYN_BENCH_MODELS_DIR ""
#endif

int main(int argc, char** argv) {
  if (argc != 4) {
    std::cerr << "usage: geardyn-instructions ROBOT ALGORITHM CALLS\n"
                 "  ROBOT: a geardyn-bench robot (panda, mini_cheetah, quadruped18, chain<n>, ...)\n"
                 "  ALGORITHM: rnea, massMatrix, coriolisMatrix, aba, regressor\n";
    return 2;
  }
  const std::string name = argv[1], algorithm = argv[2];
  const long calls = std::atol(argv[3]);
  geardyn_bench::RobotOptions options;
  options.models_dir = GEARDYN_BENCH_MODELS_DIR;
  if (name.rfind("chain", 0) == 0) options.chain_lengths = {std::atoi(name.c_str() + 5)};
  std::ostringstream log;
  for (const geardyn_bench::Robot& robot : geardyn_bench::makeRobots(options, log)) {
    if (robot.name != name) continue;
    const geardyn::Model<double>& model = robot.model;
    geardyn::Data<double> data(model);
    std::mt19937 rng(1);
    const Eigen::VectorXd q0 = geardyn::randomConfiguration(model, rng);
    Eigen::VectorXd q = q0, v = Eigen::VectorXd::Random(model.nv()), a = Eigen::VectorXd::Random(model.nv());
    const std::vector<std::string> algorithms{"rnea", "massMatrix", "coriolisMatrix", "aba", "regressor"};
    const auto chosen = std::find(algorithms.begin(), algorithms.end(), algorithm) - algorithms.begin();
    if (chosen == static_cast<long>(algorithms.size())) {
      std::cerr << "geardyn-instructions: unknown algorithm '" << algorithm << "'\n";
      return 2;
    }
    double sink = 0;
    for (long k = 0; k < calls; ++k) {
      q[k % model.nv()] += 1e-9;
      switch (chosen) {
        case 0: sink += geardyn::rnea(model, data, q, v, a)[0]; break;
        case 1: sink += geardyn::massMatrix(model, data, q)(0, 0); break;
        case 2: sink += geardyn::coriolisMatrix(model, data, q, v)(0, 0); break;
        case 3: sink += geardyn::aba(model, data, q, v, a)[0]; break;
        default: sink += geardyn::regressor(model, data, q, v, a)(0, 0); break;
      }
    }
    std::cout << sink << "\n";
    return 0;
  }
  std::cerr << "geardyn-instructions: no robot '" << name << "'\n";
  return 2;
}

// geardyn-bench: geardyn's rnea timed side by side with Pinocchio and KDL on the same
// robots (bench/README.md). Google Benchmark's flags plus:
//   --models-dir=DIR     the bundled URDFs (default: the source tree's examples/models)
//   --panda-urdf=FILE    example-robot-data's panda.urdf (default: found at configure time;
//                        none: Panda's parameters typed in)
//   --chains=1,2,4,...   synthetic chain lengths (default 1,2,4,7,8,16,...,512)
//   --check-only         run the start-up cross-checks and exit
// Before timing anything it checks once that every peer computes the same torques as
// geardyn (extended tree = complete, armature = approximate, KDL = rigid) to 1e-9, and
// aborts with status 2 otherwise.
#include "geardyn_side.hpp"
#include "timing.hpp"

#include <geardyn/version.hpp>

#include <Eigen/Core>

#include <cstdio>
#include <cstring>
#include <exception>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#ifndef GEARDYN_BENCH_MODELS_DIR
#define GEARDYN_BENCH_MODELS_DIR ""
#endif
#ifndef GEARDYN_BENCH_PANDA_URDF
#define GEARDYN_BENCH_PANDA_URDF ""
#endif
#ifndef GEARDYN_BENCH_CXX_FLAGS
#define GEARDYN_BENCH_CXX_FLAGS "unknown"
#endif

namespace {

using namespace geardyn_bench;

std::string cpuModel() {
  std::ifstream cpuinfo("/proc/cpuinfo");
  for (std::string line; std::getline(cpuinfo, line);) {
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) return line.substr(colon + 2);
    }
  }
  return "unknown";
}

std::string compiler() {
#if defined(__clang__)
  return "clang " __clang_version__;
#elif defined(__GNUC__)
  return "g++ " __VERSION__;
#else
  return "unknown";
#endif
}

bool startsWith(const std::string& text, const std::string& prefix) { return text.rfind(prefix, 0) == 0; }

std::vector<int> parseList(const std::string& text) {
  std::vector<int> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    if (!item.empty()) out.push_back(std::stoi(item));
  }
  return out;
}

// "n = 7", or for a floating base "nv = 18, nq = 19, floating base (KDL: not timed)".
std::string sizes(const Robot& robot) {
  const RobotDescription& d = robot.description;
  if (!d.floating()) return "n = " + std::to_string(d.nv());
  return "nv = " + std::to_string(d.nv()) + ", nq = " + std::to_string(d.nq()) + ", floating base (KDL: not timed)";
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);

  RobotOptions options;
  options.models_dir = GEARDYN_BENCH_MODELS_DIR;
  options.panda_urdf = GEARDYN_BENCH_PANDA_URDF;
  bool check_only = false;
  for (int k = 1; k < argc; ++k) {
    const std::string arg = argv[k];
    if (startsWith(arg, "--models-dir=")) {
      options.models_dir = arg.substr(13);
    } else if (startsWith(arg, "--panda-urdf=")) {
      options.panda_urdf = arg.substr(13);
    } else if (startsWith(arg, "--chains=")) {
      options.chain_lengths = parseList(arg.substr(9));
    } else if (arg == "--check-only") {
      check_only = true;
    } else {
      std::cerr << "geardyn-bench: unknown argument '" << arg << "' (see --help for Google Benchmark's flags; ours: "
                << "--models-dir=DIR --panda-urdf=FILE --chains=1,2,... --check-only)\n";
      return 1;
    }
  }

  // The allocation counter must see allocations, or every "allocs 0" would mean nothing.
  {
    const long before = allocationCount();
    Eigen::VectorXd probe = Eigen::VectorXd::Zero(7);
    benchmark::DoNotOptimize(probe.data());
    if (allocationCount() == before) {
      std::cerr << "geardyn-bench: the allocation counter does not see Eigen's allocations: aborting\n";
      return 2;
    }
  }

  std::vector<Robot> robots;
  try {
    robots = makeRobots(options, std::cerr);
  } catch (const std::exception& error) {
    std::cerr << "geardyn-bench: cannot build the robots: " << error.what() << "\n";
    return 2;
  }

  std::cerr << "geardyn-bench: geardyn " << GEARDYN_VERSION_STRING;
#ifdef GEARDYN_BENCH_WITH_PINOCCHIO
  std::cerr << ", Pinocchio " << pinocchio_peer::version() << " (header-only)";
#else
  std::cerr << ", Pinocchio not built";
#endif
#ifdef GEARDYN_BENCH_WITH_KDL
  std::cerr << ", KDL " << kdl_peer::version();
#else
  std::cerr << ", KDL not built";
#endif
  std::cerr << "; " << compiler() << " " << GEARDYN_BENCH_CXX_FLAGS << "\n";
  for (const Robot& robot : robots) {
    std::cerr << "  " << robot.name << " (" << sizes(robot) << ", " << robot.description.rotors.size()
              << " rotors): " << robot.source << "\n";
  }

  int failures = 0;
  try {
    failures = crossCheck(robots, std::cerr);
  } catch (const std::exception& error) {
    std::cerr << "geardyn-bench: cross-check failed with an exception: " << error.what() << "\n";
    return 2;
  }
  if (failures > 0) {
    std::cerr << "geardyn-bench: " << failures
              << " cross-check(s) FAILED: the libraries do not compute the same model; not timing anything\n";
    return 2;
  }
  std::cerr << "geardyn-bench: cross-check passed\n";
  if (check_only) return 0;

  benchmark::AddCustomContext("geardyn", GEARDYN_VERSION_STRING);
  benchmark::AddCustomContext("compiler", compiler());
  benchmark::AddCustomContext("cxx_flags", GEARDYN_BENCH_CXX_FLAGS);
  benchmark::AddCustomContext("cpu_model", cpuModel());
  benchmark::AddCustomContext("eigen", std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) +
                                           "." + std::to_string(EIGEN_MINOR_VERSION));
#ifdef GEARDYN_BENCH_WITH_PINOCCHIO
  benchmark::AddCustomContext("pinocchio", pinocchio_peer::version() + " (header-only, compiled with cxx_flags)");
#endif
#ifdef GEARDYN_BENCH_WITH_KDL
  benchmark::AddCustomContext("kdl", kdl_peer::version() + " (Debian's shared library)");
#endif
  for (const Robot& robot : robots) {
    benchmark::AddCustomContext("robot." + robot.name, sizes(robot) + ": " + robot.source);
  }

  for (const Robot& robot : robots) {
    registerGeardynBenchmarks(robot);
#ifdef GEARDYN_BENCH_WITH_PINOCCHIO
    pinocchio_peer::registerBenchmarks(robot.description);
#endif
#ifdef GEARDYN_BENCH_WITH_KDL
    kdl_peer::registerBenchmarks(robot.description);
#endif
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

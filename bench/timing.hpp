// The timed loop shared by every benchmark of geardyn-bench.
#pragma once

#include "description.hpp"

#include <benchmark/benchmark.h>

#include <memory>
#include <string>
#include <utility>

namespace geardyn_bench {

/// Runs `call` in Google Benchmark's loop and reports two counters: `allocs`, heap
/// allocations per call (counted over the whole timed loop), and `dof`. `call` must pass
/// its result through benchmark::DoNotOptimize.
template <class Call> void timeLoop(benchmark::State& state, int dof, Call& call) {
  const long before = allocationCount();
  for (auto _ : state) call();
  const long after = allocationCount();
  state.counters["allocs"] = static_cast<double>(after - before) / static_cast<double>(state.iterations());
  state.counters["dof"] = dof;
}

/// Registers a benchmark named benchName(algorithm, library, variant, robot) around a
/// context (model, workspace, inputs), built once at registration and shared by every
/// repetition: inputs are drawn once per benchmark, before any timing.
template <class Context, class Call>
void registerTimed(const std::string& algorithm, const std::string& library, const std::string& variant,
                   const RobotDescription& robot, std::shared_ptr<Context> context, Call call) {
  const int dof = robot.nv();
  benchmark::RegisterBenchmark(benchName(algorithm, library, variant, robot.name).c_str(),
                               [context, call, dof](benchmark::State& state) mutable {
                                 auto bound = [&] { call(*context); };
                                 timeLoop(state, dof, bound);
                               });
}

}  // namespace geardyn_bench

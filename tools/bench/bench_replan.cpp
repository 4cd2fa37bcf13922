// Replanning through the planner object: an articulated object grounded once, then solved again from new
// configurations (Planner::solve_from with the codec's facts), against parsing and grounding from scratch.
//
//   bench_replan [--benchmark_filter=...]
// Arguments of each benchmark: joints, granularity (degrees). The domains are read from ARTIPLAN_DOMAINS_DIR.

#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "artiplan/articulated/codec.hpp"
#include "artiplan/articulated/generator.hpp"
#include "artiplan/pddl/parser.hpp"
#include "artiplan/planner.hpp"

namespace {

using namespace artiplan;

const pddl::Domain& conditional_domain() {
  static const pddl::Domain domain = pddl::load_domain(std::string(ARTIPLAN_DOMAINS_DIR) + "/" +
                                                       articulated::domain_path(articulated::Model::conditional));
  return domain;
}

// Random shapes, reproducible: one configuration per iteration, cycling through a fixed set.
std::vector<std::vector<int>> shapes(std::size_t joints, int granularity, int count) {
  std::vector<std::vector<int>> out;
  articulated::Random random(7);
  const int per_turn = 360 / granularity;
  for (int i = 0; i < count; ++i) {
    std::vector<int> shape(joints);
    for (int& k : shape) k = static_cast<int>(random.below(static_cast<std::uint64_t>(per_turn)));
    out.push_back(shape);
  }
  return out;
}

void BM_replan_from_facts(benchmark::State& state) {
  const auto joints = static_cast<std::size_t>(state.range(0));
  const int granularity = static_cast<int>(state.range(1));
  const articulated::Codec codec(articulated::Model::conditional, joints, granularity);
  const std::vector<std::vector<int>> starts = shapes(joints, granularity, 16);
  const std::vector<int> goal(joints, 0);
  Planner planner = Planner::from_ast(conditional_domain(), codec.problem("bench", starts[0], goal));
  if (!planner.ground().ok()) return state.SkipWithError("grounding failed");
  const articulated::Codec::Binding binding = codec.bind(planner.task());
  std::size_t i = 0, steps = 0;
  for (auto _ : state) {
    const Outcome outcome = planner.solve_from(binding.initial_facts(starts[i++ % starts.size()]));
    if (!outcome.solved()) return state.SkipWithError("not solved");
    steps += outcome.plan.size();
  }
  state.counters["plan_length"] = benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kAvgIterations);
}

void BM_plan_from_scratch(benchmark::State& state) {
  const auto joints = static_cast<std::size_t>(state.range(0));
  const int granularity = static_cast<int>(state.range(1));
  const articulated::Codec codec(articulated::Model::conditional, joints, granularity);
  const std::vector<std::vector<int>> starts = shapes(joints, granularity, 16);
  const std::vector<int> goal(joints, 0);
  std::size_t i = 0;
  for (auto _ : state) {
    Planner planner =
        Planner::from_ast(conditional_domain(), codec.problem("bench", starts[i++ % starts.size()], goal));
    if (!planner.solve().solved()) return state.SkipWithError("not solved");
  }
}

}  // namespace

BENCHMARK(BM_replan_from_facts)->Args({10, 30})->Args({50, 30})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_plan_from_scratch)->Args({10, 30})->Args({50, 30})->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();

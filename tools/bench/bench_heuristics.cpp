// Evaluations per second of each heuristic on the conditional articulated model (Capitanelli et al. 2017):
// a chain of N joints with K orientations each, where turning joint i also turns the absolute orientation of
// every joint after it through conditional effects. Built directly with TaskBuilder, the same task the
// grounder makes of domains/articulated/conditional-domain.pddl (static facts evaluated away).
//
//   bench_heuristics [--benchmark_filter=lmcut]
// Arguments of each benchmark: joints, orientations.

#include <benchmark/benchmark.h>

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "artiplan/search/heuristic.hpp"
#include "artiplan/task/task.hpp"

namespace {

using artiplan::task::FactId;
using artiplan::task::Literal;

struct ArticulatedTask {
  artiplan::task::Task task;
  std::vector<std::vector<FactId>> sample_states;  // valid states (one orientation per joint), sorted
};

ArticulatedTask make_conditional_task(std::uint32_t joints, std::uint32_t orientations) {
  artiplan::task::TaskBuilder b;
  // angle[j][a]: joint j+1 has absolute orientation a.
  std::vector<std::vector<FactId>> angle(joints);
  for (std::uint32_t j = 0; j < joints; ++j) {
    for (std::uint32_t a = 0; a < orientations; ++a)
      angle[j].push_back(b.add_fact("(angle-joint d" + std::to_string(a) + " j" + std::to_string(j + 1) + ")"));
    b.add_variable("j" + std::to_string(j + 1), angle[j], /*has_none_value=*/false);
  }
  for (const int step : {+1, -1}) {
    for (std::uint32_t j = 0; j < joints; ++j) {
      for (std::uint32_t link = 0; link < 2; ++link) {  // either link of the joint: the same physical rotation
        for (std::uint32_t a = 0; a < orientations; ++a) {
          const std::uint32_t next =
              (a + orientations + static_cast<std::uint32_t>(step + orientations)) % orientations;
          b.begin_operator(step > 0 ? "increase-angle" : "decrease-angle",
                           {"l" + std::to_string(j + link), "j" + std::to_string(j + 1)}, 1);
          b.add_precondition({angle[j][a], true});
          b.add_effect(angle[j][next], true);
          b.add_effect(angle[j][a], false);
          for (std::uint32_t js = j + 1; js < joints; ++js) {
            for (std::uint32_t a3 = 0; a3 < orientations; ++a3) {
              const std::uint32_t a4 = (a3 + static_cast<std::uint32_t>(step + orientations)) % orientations;
              const Literal condition[] = {{angle[js][a3], true}};
              const FactId add[] = {angle[js][a4]};
              const FactId del[] = {angle[js][a3]};
              b.add_conditional_effect(condition, add, del);
            }
          }
        }
      }
    }
  }
  std::mt19937 rng(42);
  std::uniform_int_distribution<std::uint32_t> orientation(0, orientations - 1);
  std::vector<FactId> initial;
  std::vector<Literal> goal;
  for (std::uint32_t j = 0; j < joints; ++j) {
    initial.push_back(angle[j][0]);
    goal.push_back({angle[j][orientation(rng)], true});
  }
  b.set_initial(initial);
  b.set_goal(goal);
  ArticulatedTask result{b.finish(), {initial}};
  for (int s = 0; s < 7; ++s) {
    std::vector<FactId> state;
    for (std::uint32_t j = 0; j < joints; ++j) state.push_back(angle[j][orientation(rng)]);
    result.sample_states.push_back(state);  // ascending: angle facts are numbered joint by joint
  }
  return result;
}

void evaluate(benchmark::State& bench, const std::string& name) {
  const auto joints = static_cast<std::uint32_t>(bench.range(0));
  const auto orientations = static_cast<std::uint32_t>(bench.range(1));
  const ArticulatedTask t = make_conditional_task(joints, orientations);
  auto heuristic = artiplan::search::make_heuristic(name, t.task, /*unit_costs=*/true);
  std::size_t next = 0;
  std::int64_t sum = 0;
  for (auto _ : bench) {
    sum += heuristic->evaluate(t.sample_states[next]);
    next = (next + 1) % t.sample_states.size();
  }
  benchmark::DoNotOptimize(sum);
  bench.counters["evals/s"] = benchmark::Counter(static_cast<double>(bench.iterations()), benchmark::Counter::kIsRate);
  bench.counters["effects"] = static_cast<double>(t.task.num_conditional_effects());
  bench.counters["h(init)"] =
      static_cast<double>(artiplan::search::make_heuristic(name, t.task, true)->evaluate(t.sample_states[0]));
}

void grid(benchmark::internal::Benchmark* b) {
  b->Args({10, 4})->Args({20, 12})->Args({50, 12})->Unit(benchmark::kMicrosecond);
}

void BM_blind(benchmark::State& s) {
  evaluate(s, "blind");
}
void BM_goalcount(benchmark::State& s) {
  evaluate(s, "goalcount");
}
void BM_max(benchmark::State& s) {
  evaluate(s, "max");
}
void BM_add(benchmark::State& s) {
  evaluate(s, "add");
}
void BM_ff(benchmark::State& s) {
  evaluate(s, "ff");
}
void BM_lmcut(benchmark::State& s) {
  evaluate(s, "lmcut");
}
BENCHMARK(BM_blind)->Apply(grid);
BENCHMARK(BM_goalcount)->Apply(grid);
BENCHMARK(BM_max)->Apply(grid);
BENCHMARK(BM_add)->Apply(grid);
BENCHMARK(BM_ff)->Apply(grid);
BENCHMARK(BM_lmcut)->Apply(grid);

}  // namespace

BENCHMARK_MAIN();

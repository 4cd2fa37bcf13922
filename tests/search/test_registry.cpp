// The engine registry: every engine declares its options consistently, option values are checked (type, range,
// choices, engines that do not take them) with messages naming engine and option, the values reach the engine,
// and an engine is refused a task that uses what it does not declare.

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "articulated_problems.hpp"
#include "search/engines.hpp"
#include "search_test_support.hpp"

namespace artiplan::search {
namespace {

bool holds_type(OptionType type, const OptionValue& value) {
  switch (type) {
    case OptionType::boolean:
      return std::holds_alternative<bool>(value);
    case OptionType::integer:
      return std::holds_alternative<std::int64_t>(value);
    case OptionType::real:
      return std::holds_alternative<double>(value);
    case OptionType::choice:
      return std::holds_alternative<std::string>(value);
  }
  return false;
}

TEST(Registry, EveryEngineDeclaresItsOptionsConsistently) {
  const std::vector<EngineInfo>& all = engines();
  ASSERT_GE(all.size(), 10U);
  EXPECT_EQ(all.front().name, "auto");
  std::set<std::string> names;
  std::map<std::string, OptionType> type_of;
  for (const EngineInfo& e : all) {
    SCOPED_TRACE(e.name);
    EXPECT_TRUE(names.insert(e.name).second) << "two engines called " << e.name;
    EXPECT_FALSE(e.description.empty());
    EXPECT_EQ(find_engine(e.name), &e);
    EngineOptions defaults;
    for (const OptionInfo& o : e.options) {
      SCOPED_TRACE(o.name);
      EXPECT_FALSE(o.help.empty());
      EXPECT_TRUE(holds_type(o.type, o.default_value));
      // One name, one type: the CLI makes one flag per option name.
      const auto [it, inserted] = type_of.emplace(o.name, o.type);
      EXPECT_EQ(it->second, o.type);
      EXPECT_EQ(o.type == OptionType::choice, !o.choices.empty());
      defaults[o.name] = o.default_value;
    }
    EXPECT_EQ(check_engine_options(e.name, defaults), "");
  }
  EXPECT_EQ(find_engine("dijkstra"), nullptr);
}

TEST(Registry, OptionsAreCheckedWithMessagesNamingEngineAndOption) {
  EXPECT_EQ(check_engine_options("iw", {{"width", 1}}), "");
  EXPECT_EQ(check_engine_options("astar", {{"weight", 2}}), "") << "an integer is a real number";
  EXPECT_EQ(check_engine_options("astar", {{"weight", 2.5}, {"heuristic", "max"}}), "");

  const std::string foreign = check_engine_options("agenda", {{"width", 2}});
  EXPECT_NE(foreign.find("engine 'agenda' has no option 'width' (it takes none)"), std::string::npos) << foreign;
  EXPECT_NE(foreign.find("engines that take it: iw, siw"), std::string::npos) << foreign;
  const std::string unknown = check_engine_options("astar", {{"depth", 3}});
  EXPECT_NE(unknown.find("its options: heuristic, weight"), std::string::npos) << unknown;
  EXPECT_EQ(unknown.find("engines that take it"), std::string::npos) << unknown;

  EXPECT_NE(check_engine_options("iw", {{"width", 3}}).find("must be between 1 and 2 (got 3)"), std::string::npos);
  EXPECT_NE(check_engine_options("wastar", {{"weight", 0.5}}).find("must be at least 1 (got 0.5)"), std::string::npos);
  EXPECT_NE(check_engine_options("iw", {{"width", 1.5}}).find("takes an integer"), std::string::npos);
  EXPECT_NE(check_engine_options("gbfs", {{"preferred-operators", "yes"}}).find("takes true or false"),
            std::string::npos);
  EXPECT_NE(check_engine_options("nope", {}).find("unknown engine 'nope'; engines: auto, "), std::string::npos);
}

TEST(Registry, TextValuesAreReadByTheOptionType) {
  EngineOptions options;
  EXPECT_EQ(set_option_from_text("gbfs", "preferred-operators", "off", options), "");
  EXPECT_EQ(options.at("preferred-operators"), OptionValue(false));
  EXPECT_EQ(set_option_from_text("gbfs", "heuristic", "add", options), "");
  EXPECT_EQ(options.at("heuristic"), OptionValue(std::string("add")));
  EXPECT_EQ(check_engine_options("gbfs", options), "");

  EngineOptions numbers;
  EXPECT_EQ(set_option_from_text("wastar", "weight", "1.5", numbers), "");
  EXPECT_EQ(numbers.at("weight"), OptionValue(1.5));
  EXPECT_NE(set_option_from_text("iw", "width", "two", numbers).find("option 'width' of engine 'iw' takes an integer"),
            std::string::npos);
  EXPECT_NE(set_option_from_text("iw", "width", "1x", numbers).find("(got '1x')"), std::string::npos);
  EXPECT_NE(set_option_from_text("astar", "weight", "nan", numbers).find("takes a number"), std::string::npos);
  EXPECT_NE(set_option_from_text("siw", "width", "0", numbers).find("between 1 and 2 (got 0)"), std::string::npos);
  EXPECT_NE(set_option_from_text("bfs", "weight", "2", numbers).find("engine 'bfs' has no option 'weight'"),
            std::string::npos);
  EXPECT_FALSE(numbers.contains("width")) << "a refused value is not stored";
}

TEST(Registry, SettingsFillInTheDefaults) {
  const EngineInfo& astar = *find_engine("astar");
  const detail::EngineSettings defaults = detail::settings_for(astar, {});
  EXPECT_EQ(defaults.choice("heuristic"), "lmcut");
  EXPECT_EQ(defaults.real("weight"), 1.0);
  const detail::EngineSettings given = detail::settings_for(astar, {{"weight", 4}});
  EXPECT_EQ(given.real("weight"), 4.0);
  EXPECT_FALSE(given.flag_or("preferred-operators", false)) << "astar does not declare it";
  EXPECT_THROW((void)given.integer("width"), std::logic_error);
  EXPECT_EQ(detail::settings_for(*find_engine("wastar"), {}).real("weight"), 3.0);
}

// Each declared option changes what its engine does (on small tasks where the difference is known).
TEST(Registry, TheGivenValuesReachTheEngine) {
  auto classic = [](const std::string& name) {
    const std::string dir = testing::source_path("domains/classic/" + name.substr(0, name.find('/')) + "/");
    return testing::load_task(dir + "domain.pddl", dir + name.substr(name.find('/') + 1) + ".pddl");
  };
  auto run = [](const testing::LoadedTask& loaded, const std::string& engine, EngineOptions engine_options) {
    SearchOptions options;
    options.engine = engine;
    options.engine_options = std::move(engine_options);
    options.decompose = false;
    const SearchResult result = solve(loaded.task, options);
    if (result.status == Status::solved) {
      EXPECT_TRUE(testing::validate_plan(loaded, result.plan).valid) << engine;
    }
    return result;
  };
  const testing::LoadedTask gripper = classic("gripper/p02");
  const SearchResult lmcut = run(gripper, "astar", {});
  const SearchResult blind = run(gripper, "astar", {{"heuristic", "blind"}});
  ASSERT_EQ(lmcut.status, Status::solved);
  EXPECT_EQ(lmcut.cost, blind.cost);
  EXPECT_GT(blind.statistics.expanded, lmcut.statistics.expanded);

  const testing::LoadedTask travel = classic("travel-costs/p01");
  EXPECT_EQ(run(travel, "astar", {}).cost, 3);
  EXPECT_EQ(run(travel, "astar", {{"weight", 5}}).cost, 5) << "weighted A* takes the greedy detour here";

  const auto generated = testing::random_articulated_problem(true, 4, 60, 3);
  const testing::LoadedTask conditional = testing::load_task_strings(
      testing::slurp_for_test(testing::source_path("domains/articulated/conditional-domain.pddl")), generated.text);
  const SearchResult preferred = run(conditional, "lazy-gbfs", {});
  const SearchResult plain = run(conditional, "lazy-gbfs", {{"preferred-operators", false}});
  ASSERT_EQ(preferred.status, Status::solved);
  ASSERT_EQ(plain.status, Status::solved);
  EXPECT_NE(preferred.statistics.evaluated, plain.statistics.evaluated);

  // Blocksworld's last problem: with the landmark count's preferred operators, lama evaluates two more states.
  const testing::LoadedTask blocks = classic("blocksworld/p03");
  const SearchResult landmark_preferred = run(blocks, "lama", {{"landmark-preferred", true}});
  const SearchResult ff_preferred = run(blocks, "lama", {{"landmark-preferred", false}});
  ASSERT_EQ(landmark_preferred.status, Status::solved);
  ASSERT_EQ(ff_preferred.status, Status::solved);
  EXPECT_NE(landmark_preferred.statistics.evaluated, ff_preferred.statistics.evaluated);

  // Type-based exploration: a fifth (lama) or third (gbfs, lazy-gbfs) open list of random picks, the same on
  // every run. The task has a plateau (three switches to turn on before the token comes back) for it to change.
  const testing::LoadedTask switches = testing::load_task_strings(R"pddl(
(define (domain token)
  (:requirements :strips :typing)
  (:types switch)
  (:constants s0 s1 s2 - switch)
  (:predicates (token) (first) (second) (off ?s - switch) (on ?s - switch))
  (:action use-first :parameters () :precondition (token) :effect (and (first) (not (token))))
  (:action use-second :parameters () :precondition (token) :effect (and (second) (not (token))))
  (:action flip :parameters (?s - switch) :precondition (off ?s) :effect (and (on ?s) (not (off ?s))))
  (:action refill :parameters () :precondition (and (on s0) (on s1) (on s2)) :effect (token))))pddl",
                                                                  R"pddl(
(define (problem two-uses) (:domain token)
  (:objects s3 s4 s5 - switch)
  (:init (token) (off s0) (off s1) (off s2) (off s3) (off s4) (off s5))
  (:goal (and (first) (second)))))pddl");
  for (const char* engine : {"lama", "gbfs", "lazy-gbfs"}) {
    SCOPED_TRACE(engine);
    const SearchResult greedy = run(switches, engine, {{"type-based", false}});
    const SearchResult typed = run(switches, engine, {{"type-based", true}});
    const SearchResult again = run(switches, engine, {{"type-based", true}});
    ASSERT_EQ(greedy.status, Status::solved);
    ASSERT_EQ(typed.status, Status::solved);
    EXPECT_NE(greedy.statistics.evaluated, typed.statistics.evaluated);
    EXPECT_EQ(typed.plan, again.plan);
    EXPECT_EQ(typed.statistics.evaluated, again.statistics.evaluated);
  }

  const testing::LoadedTask three =
      testing::load_task(testing::source_path("domains/articulated/conditional-domain.pddl"),
                         testing::source_path("domains/articulated/conditional-3joints-90.pddl"));
  EXPECT_EQ(run(three, "siw", {{"width", 1}}).status, Status::not_found);
  EXPECT_EQ(run(three, "siw", {{"width", 2}}).status, Status::solved);
}

TEST(Registry, AnEngineIsRefusedWhatItDoesNotSupport) {
  const testing::LoadedTask conditional =
      testing::load_task(testing::source_path("domains/articulated/conditional-domain.pddl"),
                         testing::source_path("domains/articulated/conditional-3joints-90.pddl"));
  ASSERT_TRUE(conditional.task.has_conditional_effects());
  const testing::LoadedTask derived =
      testing::load_task(testing::source_path("domains/classic/towers-derived/domain.pddl"),
                         testing::source_path("domains/classic/towers-derived/p01.pddl"));
  ASSERT_TRUE(derived.task.has_axioms());
  for (const detail::EngineSpec& registered : detail::engine_specs()) {
    SCOPED_TRACE(registered.info.name);
    SearchOptions options;
    options.engine = registered.info.name;
    options.limits.time_seconds = 10;
    // As declared: every engine takes both features today.
    ASSERT_TRUE(registered.info.conditional_effects && registered.info.axioms);
    EXPECT_EQ(detail::missing_support(registered.info, conditional.task), "");
    // The same engine without the declaration refuses the task, naming what is missing and who has it.
    detail::EngineSpec without = registered;
    without.info.conditional_effects = false;
    SearchResult r = detail::solve_with(without, conditional.task, options);
    EXPECT_EQ(r.status, Status::unsupported);
    EXPECT_NE(r.message.find("does not support conditional effects"), std::string::npos) << r.message;
    EXPECT_NE(r.message.find("engines that do: auto, lama"), std::string::npos) << r.message;
    without = registered;
    without.info.axioms = false;
    r = detail::solve_with(without, derived.task, options);
    EXPECT_EQ(r.status, Status::unsupported);
    EXPECT_NE(r.message.find("derived predicates"), std::string::npos) << r.message;
    // What it lacks does not matter on a task without it.
    EXPECT_EQ(detail::missing_support(without.info, conditional.task), "");
  }
}

}  // namespace
}  // namespace artiplan::search

// The engine registry: the one table that names the engines, their support and their options, and the checks of
// option values against it.

#include "artiplan/search/registry.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "artiplan/search/heuristic.hpp"
#include "search/engines.hpp"
#include "search/lama.hpp"
#include "search/optimal/astar_scp.hpp"

namespace artiplan::search {

namespace detail {

namespace {

OptionInfo width_option() {
  return {"width", OptionType::integer, std::int64_t{2}, "k of IW(k): states of novelty above k are pruned", 1, 2, {}};
}
OptionInfo heuristic_option(const std::string& default_name) {
  return {"heuristic", OptionType::choice, default_name,     "the heuristic guiding the search",
          -INFINITY,   INFINITY,           heuristic_names()};
}
OptionInfo weight_option(double default_weight) {
  return {"weight", OptionType::real, default_weight, "weight W of f = g + W h (1: A*)", 1, INFINITY, {}};
}
OptionInfo preferred_operators_option() {
  return {"preferred-operators",
          OptionType::boolean,
          true,
          "a second open list for the successors by the heuristic's preferred (helpful) operators",
          -INFINITY,
          INFINITY,
          {}};
}

OptionInfo landmark_preferred_option() {
  return {"landmark-preferred",
          OptionType::boolean,
          LamaConfig{}.landmark_preferred,
          "the landmark count's preferred operators (achievers of the next landmarks) join hFF's helpful actions",
          -INFINITY,
          INFINITY,
          {}};
}

OptionInfo type_based_option(bool default_value) {
  return {"type-based",
          OptionType::boolean,
          default_value,
          "a further open list that pops a random node of a random (h, g) class (type-based exploration)",
          -INFINITY,
          INFINITY,
          {}};
}

OptionInfo symmetry_option() {
  return {"symmetry",
          OptionType::boolean,
          false,
          "store states up to swaps of interchangeable objects (objects whose renaming maps the goal and every "
          "operator that can still apply onto themselves), without the variables no such operator reads",
          -INFINITY,
          INFINITY,
          {}};
}

OptionInfo junk_option() {
  return {"junk",
          OptionType::boolean,
          false,
          "symmetry, and prune the moves that pick up interchangeable objects which can only be carried about "
          "(empty air tanks), forgetting such objects once put down; incomplete and not optimal",
          -INFINITY,
          INFINITY,
          {}};
}

// Support flags in the order of EngineInfo: conditional effects, axioms, action costs, optimal, complete.
EngineInfo info(std::string name, std::string description, bool action_costs, bool optimal, bool complete,
                std::vector<OptionInfo> options = {}) {
  EngineInfo e;
  e.name = std::move(name);
  e.description = std::move(description);
  e.conditional_effects = true;
  e.axioms = true;
  e.action_costs = action_costs;
  e.optimal = optimal;
  e.complete = complete;
  e.options = std::move(options);
  return e;
}

std::vector<EngineSpec> make_table() {
  return {
      {info("auto", "the default: interleaved portfolio (goal agenda, LAMA, BFWS, lazy and eager greedy hFF)", true,
            false, true),
       [](const EngineInput& in) { return run_auto(in); }},
      {info("lama",
            "LAMA's search: lazy greedy best-first alternating hFF and landmark-count queues with preferred "
            "operators and boosting; with anytime, restarts weighted A* (5, 3, 2, 1) as LAMA does",
            true, false, true,
            {preferred_operators_option(), landmark_preferred_option(), type_based_option(LamaConfig{}.type_based)}),
       [](const EngineInput& in) { return run_lama(in); }},
      {info("bfs", "breadth-first search: optimal in plan length (ignores action costs)", false, true, true,
            {symmetry_option(), junk_option()}),
       [](const EngineInput& in) { return run_bfs(in); }},
      {info("iw", "iterated width IW(1)..IW(k); incomplete", false, false, false, {width_option()}),
       [](const EngineInput& in) { return run_iw(in, static_cast<int>(in.settings.integer("width"))); }},
      {info("siw", "serialised IW: IW(1)..IW(k) from goal to goal; incomplete", false, false, false, {width_option()}),
       [](const EngineInput& in) { return run_siw(in, static_cast<int>(in.settings.integer("width"))); }},
      {info("bfws", "best-first width search BFWS(f5): novelty over goal count and relaxed-plan facts", false, false,
            true, {symmetry_option()}),
       [](const EngineInput& in) { return run_bfws(in); }},
      {info("agenda", "best-first search along a goal agenda (reasonable goal orderings), novelty within stages", false,
            false, true),
       [](const EngineInput& in) { return run_agenda(in); }},
      {info("gbfs", "eager greedy best-first search", true, false, true,
            {heuristic_option("ff"), preferred_operators_option(), symmetry_option(), type_based_option(false)}),
       [](const EngineInput& in) { return run_gbfs(in, false); }},
      {info("lazy-gbfs", "lazy greedy best-first search", true, false, true,
            {heuristic_option("ff"), preferred_operators_option(), type_based_option(true)}),
       [](const EngineInput& in) { return run_gbfs(in, true); }},
      {info("astar",
            "A*; optimal with an admissible heuristic (lmcut, max, blind, scp) and weight 1, weighted A* above", true,
            true, true, {heuristic_option("lmcut"), weight_option(1.0)}),
       [](const EngineInput& in) {
         return run_astar(in, in.settings.real("weight"), in.settings.choice("heuristic"));
       }},
      {info("astar-scp", "A* with pattern databases over variable pairs, saturated cost partitioning; optimal", true,
            true, true),
       [](const EngineInput& in) { return run_astar_scp(in); }},
      {info("wastar", "weighted A*", true, false, true, {heuristic_option("ff"), weight_option(3.0)}),
       [](const EngineInput& in) {
         return run_astar(in, in.settings.real("weight"), in.settings.choice("heuristic"));
       }},
  };
}

}  // namespace

const std::vector<EngineSpec>& engine_specs() {
  static const std::vector<EngineSpec> table = make_table();
  return table;
}

const EngineSpec* find_spec(std::string_view name) {
  const auto& table = engine_specs();
  const auto it = std::find_if(table.begin(), table.end(), [&](const EngineSpec& e) { return e.info.name == name; });
  return it == table.end() ? nullptr : &*it;
}

EngineSettings settings_for(const EngineInfo& info, const EngineOptions& given) {
  EngineOptions values;
  for (const OptionInfo& option : info.options) {
    const auto it = given.find(option.name);
    OptionValue value = it == given.end() ? option.default_value : it->second;
    if (option.type == OptionType::real && std::holds_alternative<std::int64_t>(value))
      value = static_cast<double>(std::get<std::int64_t>(value));
    values.emplace(option.name, std::move(value));
  }
  return EngineSettings(std::move(values));
}

Outcome run_with_defaults(std::string_view name, const EngineInput& in) {
  return run_with_options(name, in, {});
}

Outcome run_with_options(std::string_view name, const EngineInput& in, const EngineOptions& given) {
  const EngineSpec* spec = find_spec(name);
  if (spec == nullptr) throw std::logic_error("no engine '" + std::string(name) + "' in the registry");
  const EngineSettings settings = settings_for(spec->info, given);
  const EngineInput input{in.task, in.generator, in.options, in.guard, in.context, settings};
  return spec->run(input);
}

const OptionValue& EngineSettings::at(std::string_view name) const {
  const auto it = values_.find(name);
  if (it == values_.end()) throw std::logic_error("engine option '" + std::string(name) + "' read but not declared");
  return it->second;
}
std::int64_t EngineSettings::integer(std::string_view name) const {
  return std::get<std::int64_t>(at(name));
}
double EngineSettings::real(std::string_view name) const {
  return std::get<double>(at(name));
}
bool EngineSettings::flag(std::string_view name) const {
  return std::get<bool>(at(name));
}
const std::string& EngineSettings::choice(std::string_view name) const {
  return std::get<std::string>(at(name));
}
bool EngineSettings::flag_or(std::string_view name, bool otherwise) const {
  return values_.contains(name) ? flag(name) : otherwise;
}

}  // namespace detail

namespace {

std::string join(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& n : names) text += (text.empty() ? "" : ", ") + n;
  return text;
}

std::string engine_names() {
  std::vector<std::string> names;
  for (const EngineInfo& e : engines()) names.push_back(e.name);
  return join(names);
}

std::string unknown_engine(std::string_view engine) {
  return "unknown engine '" + std::string(engine) + "'; engines: " + engine_names();
}

std::string undeclared(const EngineInfo& engine, std::string_view option) {
  std::vector<std::string> own, others;
  for (const OptionInfo& o : engine.options) own.push_back(o.name);
  for (const EngineInfo& e : engines())
    if (e.option(option) != nullptr) others.push_back(e.name);
  std::string message = "engine '" + engine.name + "' has no option '" + std::string(option) + "' (" +
                        (own.empty() ? "it takes none" : "its options: " + join(own)) + ")";
  if (!others.empty()) message += "; engines that take it: " + join(others);
  return message;
}

std::string describe(const OptionInfo& option) {
  switch (option.type) {
    case OptionType::boolean:
      return "true or false";
    case OptionType::integer:
      return "an integer";
    case OptionType::real:
      return "a number";
    case OptionType::choice:
      return "one of " + join(option.choices);
  }
  return "a value";
}

std::string number_text(double x) {
  std::ostringstream out;
  out << x;
  return out.str();
}

std::string range_text(const OptionInfo& option) {
  if (std::isinf(option.maximum)) return "at least " + number_text(option.minimum);
  if (std::isinf(option.minimum)) return "at most " + number_text(option.maximum);
  return "between " + number_text(option.minimum) + " and " + number_text(option.maximum);
}

// Empty if `value` is of the option's type and allowed; otherwise the message.
std::string check_value(const EngineInfo& engine, const OptionInfo& option, const OptionValue& value) {
  const std::string subject = "option '" + option.name + "' of engine '" + engine.name + "'";
  const std::string wrong_type = subject + " takes " + describe(option) + " (got " + to_string(value) + ")";
  switch (option.type) {
    case OptionType::boolean:
      return std::holds_alternative<bool>(value) ? "" : wrong_type;
    case OptionType::choice: {
      const auto* text = std::get_if<std::string>(&value);
      if (text == nullptr) return wrong_type;
      if (std::find(option.choices.begin(), option.choices.end(), *text) == option.choices.end())
        return subject + " takes " + describe(option) + " (got '" + *text + "')";
      return {};
    }
    case OptionType::integer:
    case OptionType::real: {
      double number = 0;
      if (const auto* i = std::get_if<std::int64_t>(&value))
        number = static_cast<double>(*i);
      else if (const auto* d = std::get_if<double>(&value); d != nullptr && option.type == OptionType::real)
        number = *d;
      else
        return wrong_type;
      if (!(number >= option.minimum && number <= option.maximum))
        return subject + " must be " + range_text(option) + " (got " + to_string(value) + ")";
      return {};
    }
  }
  return wrong_type;
}

std::optional<OptionValue> parse_value(OptionType type, std::string_view text) {
  const char* first = text.data();
  const char* last = text.data() + text.size();
  switch (type) {
    case OptionType::boolean:
      for (std::string_view yes : {"true", "yes", "on", "1"})
        if (text == yes) return true;
      for (std::string_view no : {"false", "no", "off", "0"})
        if (text == no) return false;
      return std::nullopt;
    case OptionType::integer: {
      std::int64_t value = 0;
      const auto [end, error] = std::from_chars(first, last, value);
      if (error != std::errc() || end != last) return std::nullopt;
      return value;
    }
    case OptionType::real: {
      double value = 0;
      const auto [end, error] = std::from_chars(first, last, value);
      if (error != std::errc() || end != last || !std::isfinite(value)) return std::nullopt;
      return value;
    }
    case OptionType::choice:
      return std::string(text);
  }
  return std::nullopt;
}

}  // namespace

const char* to_string(OptionType type) {
  switch (type) {
    case OptionType::boolean:
      return "boolean";
    case OptionType::integer:
      return "integer";
    case OptionType::real:
      return "real";
    case OptionType::choice:
      return "choice";
  }
  return "unknown";
}

std::string to_string(const OptionValue& value) {
  if (const auto* b = std::get_if<bool>(&value)) return *b ? "true" : "false";
  if (const auto* i = std::get_if<std::int64_t>(&value)) return std::to_string(*i);
  if (const auto* d = std::get_if<double>(&value)) return number_text(*d);
  return std::get<std::string>(value);
}

const OptionInfo* EngineInfo::option(std::string_view wanted) const {
  const auto it = std::find_if(options.begin(), options.end(), [&](const OptionInfo& o) { return o.name == wanted; });
  return it == options.end() ? nullptr : &*it;
}

const std::vector<EngineInfo>& engines() {
  static const std::vector<EngineInfo> infos = [] {
    std::vector<EngineInfo> all;
    for (const detail::EngineSpec& spec : detail::engine_specs()) all.push_back(spec.info);
    return all;
  }();
  return infos;
}

const EngineInfo* find_engine(std::string_view name) {
  const auto& all = engines();
  const auto it = std::find_if(all.begin(), all.end(), [&](const EngineInfo& e) { return e.name == name; });
  return it == all.end() ? nullptr : &*it;
}

std::string check_engine_options(std::string_view engine, const EngineOptions& options) {
  const EngineInfo* info = find_engine(engine);
  if (info == nullptr) return unknown_engine(engine);
  for (const auto& [name, value] : options) {
    const OptionInfo* option = info->option(name);
    if (option == nullptr) return undeclared(*info, name);
    if (std::string problem = check_value(*info, *option, value); !problem.empty()) return problem;
  }
  return {};
}

std::string set_option_from_text(std::string_view engine, std::string_view option, std::string_view text,
                                 EngineOptions& into) {
  const EngineInfo* info = find_engine(engine);
  if (info == nullptr) return unknown_engine(engine);
  const OptionInfo* declared = info->option(option);
  if (declared == nullptr) return undeclared(*info, option);
  const std::optional<OptionValue> value = parse_value(declared->type, text);
  if (!value)
    return "option '" + declared->name + "' of engine '" + info->name + "' takes " + describe(*declared) + " (got '" +
           std::string(text) + "')";
  if (std::string problem = check_value(*info, *declared, *value); !problem.empty()) return problem;
  into[declared->name] = *value;
  return {};
}

}  // namespace artiplan::search

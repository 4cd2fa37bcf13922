// plan-solve engines: the search engines with what each supports and the options each takes (the registry of
// artiplan::search).

#include <cmath>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>

#include "artiplan/search/registry.hpp"
#include "commands.hpp"

namespace artiplan::cli {

namespace {

nlohmann::json json_value(const search::OptionValue& value) {
  return std::visit([](const auto& v) { return nlohmann::json(v); }, value);
}

nlohmann::json json_option(const search::OptionInfo& o) {
  nlohmann::json out{{"name", o.name},
                     {"type", search::to_string(o.type)},
                     {"default", json_value(o.default_value)},
                     {"help", o.help}};
  // Bounds in the option's own type: 1 and 2 for an integer, 1.0 for a real.
  const auto bound = [&](double x) {
    return o.type == search::OptionType::integer ? nlohmann::json(static_cast<std::int64_t>(x)) : nlohmann::json(x);
  };
  if (std::isfinite(o.minimum)) out["minimum"] = bound(o.minimum);
  if (std::isfinite(o.maximum)) out["maximum"] = bound(o.maximum);
  if (!o.choices.empty()) out["choices"] = o.choices;
  return out;
}

std::string support_text(const search::EngineInfo& e) {
  std::string text = e.optimal ? "optimal" : "satisficing";
  text += e.complete ? ", complete" : ", incomplete";
  if (e.conditional_effects) text += ", conditional effects";
  if (e.axioms) text += ", axioms";
  if (e.action_costs) text += ", action costs";
  return text;
}

}  // namespace

std::string option_values_text(const search::OptionInfo& option) {
  std::string text;
  switch (option.type) {
    case search::OptionType::boolean:
      text = "true or false";
      break;
    case search::OptionType::choice:
      for (const std::string& c : option.choices) text += (text.empty() ? "" : "|") + c;
      break;
    case search::OptionType::integer:
    case search::OptionType::real: {
      text = search::to_string(option.type);
      const auto bound = [](double x) { return search::to_string(search::OptionValue{x}); };
      if (std::isfinite(option.minimum) && std::isfinite(option.maximum))
        text += " " + bound(option.minimum) + ".." + bound(option.maximum);
      else if (std::isfinite(option.minimum))
        text += " >= " + bound(option.minimum);
      else if (std::isfinite(option.maximum))
        text += " <= " + bound(option.maximum);
      break;
    }
  }
  return text;
}

int print_engines(bool json) {
  const std::vector<search::EngineInfo>& engines = search::engines();
  if (json) {
    nlohmann::json out = nlohmann::json::array();
    for (const search::EngineInfo& e : engines) {
      nlohmann::json options = nlohmann::json::array();
      for (const search::OptionInfo& o : e.options) options.push_back(json_option(o));
      out.push_back({{"name", e.name},
                     {"description", e.description},
                     {"conditional_effects", e.conditional_effects},
                     {"axioms", e.axioms},
                     {"action_costs", e.action_costs},
                     {"optimal", e.optimal},
                     {"complete", e.complete},
                     {"options", options}});
    }
    std::cout << out.dump(2) << "\n";
    return exit_ok;
  }
  for (const search::EngineInfo& e : engines) {
    std::cout << std::left << std::setw(10) << e.name << " " << e.description << " [" << support_text(e) << "]\n";
    for (const search::OptionInfo& o : e.options)
      std::cout << "             --" << o.name << " " << option_values_text(o) << " (default "
                << search::to_string(o.default_value) << "): " << o.help << "\n";
  }
  return exit_ok;
}

Command engines_command() {
  return {"engines",
          "List the search engines, what each supports (conditional effects, axioms, costs, optimality, "
          "completeness) and the options each takes",
          [](CLI::App& app) -> Runner {
            auto json = std::make_shared<bool>(false);
            app.add_flag("--json", *json, "as a JSON array");
            return [json]() -> int { return print_engines(*json); };
          }};
}

}  // namespace artiplan::cli

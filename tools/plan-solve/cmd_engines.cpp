// plan-solve engines: the search engines with what each supports (the registry of artiplan::search).

#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>

#include "artiplan/search/search.hpp"
#include "commands.hpp"

namespace artiplan::cli {

int print_engines(bool json) {
  const std::vector<search::EngineInfo> engines = search::engines();
  if (json) {
    nlohmann::json out = nlohmann::json::array();
    for (const search::EngineInfo& e : engines)
      out.push_back({{"name", e.name},
                     {"description", e.description},
                     {"conditional_effects", e.conditional_effects},
                     {"axioms", e.axioms},
                     {"action_costs", e.action_costs},
                     {"optimal", e.optimal}});
    std::cout << out.dump(2) << "\n";
    return exit_ok;
  }
  for (const search::EngineInfo& e : engines) {
    std::cout << std::left << std::setw(10) << e.name << " " << e.description << " ["
              << (e.optimal ? "optimal" : "satisficing");
    if (e.conditional_effects) std::cout << ", conditional effects";
    if (e.axioms) std::cout << ", axioms";
    if (e.action_costs) std::cout << ", action costs";
    std::cout << "]\n";
  }
  return exit_ok;
}

Command engines_command() {
  return {"engines", "List the search engines and what each supports (conditional effects, axioms, costs, optimality)",
          [](CLI::App& app) -> Runner {
            auto json = std::make_shared<bool>(false);
            app.add_flag("--json", *json, "as a JSON array");
            return [json]() -> int { return print_engines(*json); };
          }};
}

}  // namespace artiplan::cli

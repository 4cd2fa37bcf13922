#pragma once
// One instance: generate, parse, ground once, then solve with each engine, validate and decode every plan.

#include <cstdint>
#include <string>
#include <vector>

#include "artiplan/pddl/ast.hpp"
#include "series.hpp"

namespace artiplan::experiments {

struct RunRecord {
  InstanceSpec instance;
  std::string engine;
  std::string status;         ///< search::to_string of the status (solved, time limit, ...), or skipped, error
  bool valid = false;         ///< the plan passed the lifted validator and decodes to the goal configuration
  double ground_seconds = 0;  ///< parse + ground (shared by the engines of one instance)
  double search_seconds = 0;
  double total_seconds = 0;  ///< ground + search
  std::uint64_t expanded = 0;
  std::uint64_t generated = 0;
  std::size_t plan_length = 0;
  std::size_t optimal_length = 0;
  std::size_t operators = 0;
  std::size_t conditional_effects = 0;
  std::string message;
  [[nodiscard]] bool solved() const { return status == "solved" && valid; }
};

struct RunOptions {
  double time_limit_seconds = 10;
  std::size_t memory_limit_mib = 2048;
};

/// The domains, parsed once.
struct Domains {
  pddl::Domain basic;
  pddl::Domain conditional;
};
Domains load_domains(const std::string& domains_directory);

/// Runs `engines` on the instance; an engine listed in `skip` gets a "skipped" record without running.
std::vector<RunRecord> run_instance(const Domains& domains, const InstanceSpec& instance,
                                    const std::vector<std::string>& engines, const std::vector<std::string>& skip,
                                    const RunOptions& options);

}  // namespace artiplan::experiments

#pragma once
// The engine registry: every engine that search::solve() accepts, what it supports, and the options it takes
// (name, type, default, allowed values, one line of help). The CLI builds its flags and `plan-solve engines`
// its listing from this table, and solve() checks the options against it.

#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace artiplan::search {

/// The value of an engine option: bool for a flag, std::int64_t for an integer, double for a real number,
/// std::string for a choice among names.
using OptionValue = std::variant<bool, std::int64_t, double, std::string>;

enum class OptionType { boolean, integer, real, choice };
/// "boolean", "integer", "real", "choice".
const char* to_string(OptionType type);

/// One option an engine declares.
struct OptionInfo {
  std::string name;  ///< lower-case with dashes: "width", "preferred-operators"
  OptionType type = OptionType::integer;
  OptionValue default_value;
  std::string help;                                           ///< one line
  double minimum = -std::numeric_limits<double>::infinity();  ///< integer and real: the smallest allowed value
  double maximum = std::numeric_limits<double>::infinity();   ///< integer and real: the largest allowed value
  std::vector<std::string> choices;                           ///< choice: the allowed values
};

/// An engine, what it supports and the options it takes.
struct EngineInfo {
  std::string name;
  std::string description;           ///< one line
  bool conditional_effects = false;  ///< accepts tasks with conditional effects (others are refused: unsupported)
  bool axioms = false;               ///< accepts tasks with derived predicates (others are refused: unsupported)
  bool action_costs = false;         ///< searches by the task's action costs (otherwise by plan length)
  bool optimal = false;              ///< with its default options, a plan found is optimal (by cost if action_costs)
  bool complete = false;             ///< finds a plan when one exists, so that "no plan" is a proof
  std::vector<OptionInfo> options;

  /// The option called `name`, or null.
  [[nodiscard]] const OptionInfo* option(std::string_view name) const;
};

/// Option values by name, for SearchOptions::engine_options. Options not given take their default.
using EngineOptions = std::map<std::string, OptionValue, std::less<>>;

/// Every engine, in a fixed order ("auto" first). The table is immutable.
const std::vector<EngineInfo>& engines();
/// The engine called `name`, or null.
const EngineInfo* find_engine(std::string_view name);

/// Whether `options` suit the engine called `engine`: empty if they do, otherwise one message naming the engine
/// and the option (unknown engine, an option the engine does not declare, a value of the wrong type, out of
/// range or not among the choices). An integer is accepted for a real option.
std::string check_engine_options(std::string_view engine, const EngineOptions& options);

/// Reads `text` as the value of option `option` of engine `engine` and stores it in `into`: empty on success,
/// otherwise the same messages as check_engine_options(). Booleans are true/false, yes/no, on/off or 1/0.
std::string set_option_from_text(std::string_view engine, std::string_view option, std::string_view text,
                                 EngineOptions& into);

/// A value as text: "true", "2", "1.5", "lmcut".
std::string to_string(const OptionValue& value);

}  // namespace artiplan::search

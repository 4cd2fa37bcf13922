// Reading and writing plans in IPC format.

#include "artiplan/plan/plan_file.hpp"

#include <cctype>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <memory>
#include <sstream>

namespace artiplan::plan {

std::string PlanStep::str() const {
  std::string text = "(" + action;
  for (const std::string& argument : arguments) text += " " + argument;
  return text + ")";
}

std::string write_plan(const Plan& plan) {
  std::string text;
  for (const PlanStep& step : plan) text += step.str() + "\n";
  return text;
}

namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }
bool is_name_char(char c) { return !is_space(c) && c != '(' && c != ')' && c != ';' && c != '[' && c != ']'; }

std::string lower(std::string_view text) {
  std::string result(text);
  for (char& c : result) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return result;
}

// One line of a plan; reports its first error and gives up on the line.
class LineParser {
 public:
  LineParser(std::string_view line, const std::shared_ptr<const pddl::SourceFile>& file, std::uint32_t number,
             pddl::Diagnostics& diagnostics)
      : line_(line), file_(file), number_(number), diagnostics_(diagnostics) {}

  /// Parses the line: false on error; `step` is set when the line holds an action.
  bool parse(std::optional<PlanStep>& step) {
    skip_space();
    if (at_end()) return true;
    if (std::isdigit(static_cast<unsigned char>(peek())) != 0) {
      while (!at_end() && (std::isdigit(static_cast<unsigned char>(peek())) != 0 || peek() == '.')) ++i_;
      skip_space();
      if (at_end() || peek() != ':') return error("expected ':' after the step number");
      ++i_;
      skip_space();
    }
    if (at_end() || peek() != '(') return error("expected '(' to start an action");
    PlanStep result;
    result.location = location(i_);
    const std::size_t open = i_++;
    std::vector<std::string> names;
    for (;;) {
      skip_space();
      if (at_end()) {
        i_ = open;
        return error("missing ')' to close this action");
      }
      if (peek() == ')') break;
      if (!is_name_char(peek())) return error(std::string("unexpected '") + peek() + "' in an action");
      const std::size_t start = i_;
      while (!at_end() && is_name_char(peek())) ++i_;
      names.push_back(lower(line_.substr(start, i_ - start)));
    }
    if (names.empty()) return error("empty action: expected an action name after '('");
    ++i_;  // ')'
    skip_space();
    if (!at_end() && peek() == '[') {  // a duration, as temporal planners write it
      while (!at_end() && peek() != ']') ++i_;
      if (at_end()) return error("missing ']' after the duration");
      ++i_;
      skip_space();
    }
    if (!at_end()) return error("unexpected text after the action (one action a line)");
    result.action = std::move(names.front());
    result.arguments.assign(std::make_move_iterator(names.begin() + 1), std::make_move_iterator(names.end()));
    step = std::move(result);
    return true;
  }

 private:
  [[nodiscard]] bool at_end() const { return i_ >= line_.size(); }
  [[nodiscard]] char peek() const { return line_[i_]; }
  void skip_space() {
    while (!at_end() && is_space(peek())) ++i_;
  }
  [[nodiscard]] pddl::Location location(std::size_t column) const {
    return pddl::Location{file_, number_, static_cast<std::uint32_t>(column + 1)};
  }
  bool error(std::string message) {
    diagnostics_.error(location(i_), std::move(message));
    return false;
  }

  std::string_view line_;
  std::size_t i_ = 0;
  const std::shared_ptr<const pddl::SourceFile>& file_;
  std::uint32_t number_;
  pddl::Diagnostics& diagnostics_;
};

}  // namespace

std::optional<Plan> parse_plan(std::string_view text, std::string_view file_name, pddl::Diagnostics& diagnostics) {
  const auto file = std::make_shared<const pddl::SourceFile>(pddl::SourceFile{std::string(file_name), std::string(text)});
  const std::string_view all = file->text;
  Plan plan;
  bool ok = true;
  std::uint32_t number = 0;
  for (std::size_t begin = 0; begin <= all.size();) {
    std::size_t end = all.find('\n', begin);
    if (end == std::string_view::npos) end = all.size();
    std::string_view line = all.substr(begin, end - begin);
    if (const std::size_t comment = line.find(';'); comment != std::string_view::npos) line = line.substr(0, comment);
    ++number;
    std::optional<PlanStep> step;
    if (!LineParser(line, file, number, diagnostics).parse(step)) ok = false;
    if (step) plan.push_back(std::move(*step));
    begin = end + 1;
  }
  if (!ok) return std::nullopt;
  return plan;
}

std::optional<Plan> parse_plan_file(const std::string& path, pddl::Diagnostics& diagnostics) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const std::string reason = std::strerror(errno);
    diagnostics.error(pddl::Location{std::make_shared<const pddl::SourceFile>(pddl::SourceFile{path, ""}), 0, 0},
                      "cannot read the plan: " + reason);
    return std::nullopt;
  }
  std::ostringstream text;
  text << in.rdbuf();
  return parse_plan(text.str(), path, diagnostics);
}

}  // namespace artiplan::plan

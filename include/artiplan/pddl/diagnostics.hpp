#pragma once
// Source locations and diagnostics shared by the PDDL front end and everything that reports on PDDL input.

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace artiplan::pddl {

/// The text of one input file, kept alive by every location that points into it (for caret display).
struct SourceFile {
  std::string path;  ///< as given by the caller; "<string>" for in-memory input
  std::string text;
};

/// A position in a source file (1-based line and column). Locations never take part in AST equality:
/// two ASTs are equal when they say the same thing, wherever it was written.
struct Location {
  std::shared_ptr<const SourceFile> file;
  std::uint32_t line = 0;
  std::uint32_t column = 0;

  [[nodiscard]] bool known() const { return line != 0; }
  /// "path:line:column" (or "path" / "<unknown>" when parts are missing).
  [[nodiscard]] std::string str() const;
  friend bool operator==(const Location&, const Location&) { return true; }
};

enum class Severity { error, warning, note };

struct Diagnostic {
  Severity severity = Severity::error;
  Location location;
  std::string message;
  /// clang style: "file:line:col: error: message", then the offending line and a caret under the column.
  [[nodiscard]] std::string format() const;
};

/// Collects errors and warnings; parsing goes on after an error where it can, to report several at once.
class Diagnostics {
 public:
  void error(const Location& where, std::string message);
  void warning(const Location& where, std::string message);
  void note(const Location& where, std::string message);

  [[nodiscard]] bool has_errors() const { return error_count_ > 0; }
  [[nodiscard]] std::size_t error_count() const { return error_count_; }
  [[nodiscard]] const std::vector<Diagnostic>& all() const { return items_; }
  /// Every diagnostic formatted, one after the other.
  [[nodiscard]] std::string format() const;
  void clear();

 private:
  std::vector<Diagnostic> items_;
  std::size_t error_count_ = 0;
};

/// Thrown by the convenience loaders (load_domain, load_problem, ...) when the input has errors.
class PddlError : public std::runtime_error {
 public:
  explicit PddlError(Diagnostics diagnostics);
  [[nodiscard]] const Diagnostics& diagnostics() const { return diagnostics_; }

 private:
  Diagnostics diagnostics_;
};

}  // namespace artiplan::pddl

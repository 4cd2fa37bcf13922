// Source locations and the clang-style formatting of diagnostics.
#include "artiplan/pddl/diagnostics.hpp"

#include <algorithm>
#include <utility>

namespace artiplan::pddl {

std::string Location::str() const {
  std::string out = file ? file->path : std::string("<unknown>");
  if (known()) {
    out += ':';
    out += std::to_string(line);
    out += ':';
    out += std::to_string(column);
  }
  return out;
}

namespace {

const char* severity_name(Severity severity) {
  switch (severity) {
    case Severity::error:
      return "error";
    case Severity::warning:
      return "warning";
    case Severity::note:
      return "note";
  }
  return "error";
}

// The text of 1-based line `line`, without its end-of-line characters; empty when out of range.
std::string_view line_text(std::string_view text, std::uint32_t line) {
  std::size_t begin = 0;
  for (std::uint32_t current = 1; current < line; ++current) {
    const std::size_t newline = text.find('\n', begin);
    if (newline == std::string_view::npos) return {};
    begin = newline + 1;
  }
  std::size_t end = text.find('\n', begin);
  if (end == std::string_view::npos) end = text.size();
  if (end > begin && text[end - 1] == '\r') --end;
  return text.substr(begin, end - begin);
}

}  // namespace

std::string Diagnostic::format() const {
  std::string out = location.str();
  out += ": ";
  out += severity_name(severity);
  out += ": ";
  out += message;
  out += '\n';
  if (location.file && location.known()) {
    const std::string_view source_line = line_text(location.file->text, location.line);
    if (!source_line.empty()) {
      out += source_line;
      out += '\n';
      // Keep tabs so that the caret lines up under the column whatever the tab width.
      const std::size_t width = std::min<std::size_t>(location.column - 1, source_line.size());
      for (std::size_t i = 0; i < width; ++i) out += source_line[i] == '\t' ? '\t' : ' ';
      out += "^\n";
    }
  }
  return out;
}

void Diagnostics::error(const Location& where, std::string message) {
  items_.push_back({Severity::error, where, std::move(message)});
  ++error_count_;
}

void Diagnostics::warning(const Location& where, std::string message) {
  items_.push_back({Severity::warning, where, std::move(message)});
}

void Diagnostics::note(const Location& where, std::string message) {
  items_.push_back({Severity::note, where, std::move(message)});
}

std::string Diagnostics::format() const {
  std::string out;
  for (const Diagnostic& diagnostic : items_) out += diagnostic.format();
  return out;
}

void Diagnostics::clear() {
  items_.clear();
  error_count_ = 0;
}

namespace {
std::string first_error_message(const Diagnostics& diagnostics) {
  for (const Diagnostic& diagnostic : diagnostics.all()) {
    if (diagnostic.severity == Severity::error) return diagnostic.format();
  }
  return "PDDL input has errors";
}
}  // namespace

PddlError::PddlError(Diagnostics diagnostics)
    : std::runtime_error(first_error_message(diagnostics)), diagnostics_(std::move(diagnostics)) {}

}  // namespace artiplan::pddl

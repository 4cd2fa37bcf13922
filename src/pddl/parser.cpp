// The public entry points: text or file in, checked AST out.
#include "artiplan/pddl/parser.hpp"

#include <fstream>
#include <memory>
#include <sstream>

#include "checker.hpp"
#include "lexer.hpp"
#include "syntax_parser.hpp"

namespace artiplan::pddl {
namespace {

std::shared_ptr<const SourceFile> make_source(std::string text, std::string_view file_name) {
  return std::make_shared<const SourceFile>(SourceFile{std::string(file_name), std::move(text)});
}

bool read_whole_file(const std::string& path, std::string& text, Diagnostics& diagnostics) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    diagnostics.error(Location{std::make_shared<const SourceFile>(SourceFile{path, {}}), 0, 0},
                      "cannot open the file for reading");
    return false;
  }
  // A regular file is read in one piece into a string of its size; a pipe or device through a stream buffer.
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size >= 0) {
    in.seekg(0, std::ios::beg);
    text.resize(static_cast<std::size_t>(size));
    in.read(text.data(), size);
    text.resize(static_cast<std::size_t>(in.gcount()));
  } else {
    in.clear();
    std::ostringstream buffer;
    buffer << in.rdbuf();
    text = std::move(buffer).str();
  }
  if (in.bad()) {
    diagnostics.error(Location{std::make_shared<const SourceFile>(SourceFile{path, {}}), 0, 0},
                      "error while reading the file");
    return false;
  }
  return true;
}

std::optional<Domain> parse_domain_source(const std::shared_ptr<const SourceFile>& source, Diagnostics& diagnostics) {
  const std::size_t errors_before = diagnostics.error_count();
  const detail::LexedText lexed = detail::lex(source, diagnostics);
  detail::SyntaxParser parser(source, lexed, diagnostics);
  std::optional<Domain> domain = parser.domain();
  if (!domain) return std::nullopt;
  detail::check_domain(*domain, diagnostics);
  if (diagnostics.error_count() > errors_before) return std::nullopt;
  return domain;
}

std::optional<Problem> parse_problem_source(const std::shared_ptr<const SourceFile>& source, const Domain& domain,
                                            Diagnostics& diagnostics) {
  const std::size_t errors_before = diagnostics.error_count();
  const detail::LexedText lexed = detail::lex(source, diagnostics);
  detail::SyntaxParser parser(source, lexed, diagnostics);
  std::optional<Problem> problem = parser.problem();
  if (!problem) return std::nullopt;
  detail::check_problem(*problem, domain, diagnostics);
  if (diagnostics.error_count() > errors_before) return std::nullopt;
  return problem;
}

}  // namespace

std::optional<Domain> parse_domain(std::string_view text, std::string_view file_name, Diagnostics& diagnostics) {
  return parse_domain_source(make_source(std::string(text), file_name), diagnostics);
}

std::optional<Problem> parse_problem(std::string_view text, std::string_view file_name, const Domain& domain,
                                     Diagnostics& diagnostics) {
  return parse_problem_source(make_source(std::string(text), file_name), domain, diagnostics);
}

std::optional<Domain> parse_domain_file(const std::string& path, Diagnostics& diagnostics) {
  std::string text;
  if (!read_whole_file(path, text, diagnostics)) return std::nullopt;
  return parse_domain_source(make_source(std::move(text), path), diagnostics);
}

std::optional<Problem> parse_problem_file(const std::string& path, const Domain& domain, Diagnostics& diagnostics) {
  std::string text;
  if (!read_whole_file(path, text, diagnostics)) return std::nullopt;
  return parse_problem_source(make_source(std::move(text), path), domain, diagnostics);
}

Domain load_domain(const std::string& path) {
  Diagnostics diagnostics;
  std::optional<Domain> domain = parse_domain_file(path, diagnostics);
  if (!domain) throw PddlError(std::move(diagnostics));
  return std::move(*domain);
}

Problem load_problem(const std::string& path, const Domain& domain) {
  Diagnostics diagnostics;
  std::optional<Problem> problem = parse_problem_file(path, domain, diagnostics);
  if (!problem) throw PddlError(std::move(diagnostics));
  return std::move(*problem);
}

Domain load_domain_string(std::string_view text, std::string_view file_name) {
  Diagnostics diagnostics;
  std::optional<Domain> domain = parse_domain(text, file_name, diagnostics);
  if (!domain) throw PddlError(std::move(diagnostics));
  return std::move(*domain);
}

Problem load_problem_string(std::string_view text, const Domain& domain, std::string_view file_name) {
  Diagnostics diagnostics;
  std::optional<Problem> problem = parse_problem(text, file_name, domain, diagnostics);
  if (!problem) throw PddlError(std::move(diagnostics));
  return std::move(*problem);
}

}  // namespace artiplan::pddl

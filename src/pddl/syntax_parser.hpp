#pragma once
// Recursive-descent parser from tokens to the AST. Purely syntactic: names, arities and types are checked
// afterwards (domain_checker, problem_checker). Constructs outside the supported fragment are refused here,
// because the AST has no place for them.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "artiplan/pddl/ast.hpp"
#include "lexer.hpp"

namespace artiplan::pddl::detail {

/// Appends `from` to `to` (sections may repeat); a plain move in the usual case of one section.
template <typename T>
void append(std::vector<T>& to, std::vector<T>&& from) {
  if (to.empty()) {
    to = std::move(from);
  } else {
    to.insert(to.end(), std::make_move_iterator(from.begin()), std::make_move_iterator(from.end()));
  }
}

/// Nesting deeper than this is refused (an error, never a stack overflow).
inline constexpr int kMaxNesting = 200;

class SyntaxParser {
 public:
  SyntaxParser(std::shared_ptr<const SourceFile> file, const LexedText& lexed, Diagnostics& diagnostics);

  /// Parse a whole domain / problem file; nullopt only when the file is too broken to give any AST.
  /// Errors are reported to the diagnostics either way (the caller decides what an error means).
  std::optional<Domain> domain();
  std::optional<Problem> problem();

 private:
  /// Thrown after an error has been reported; caught where parsing can resume (next section or action).
  struct Failure {};

  // ---- cursor over the token array ----
  [[nodiscard]] const Token& peek(std::size_t ahead = 0) const;
  const Token& next();
  [[nodiscard]] std::string_view text(const Token& token) const;
  [[nodiscard]] Location location(const Token& token) const;
  [[nodiscard]] std::string describe(const Token& token) const;
  [[nodiscard]] bool at_close() const { return peek().kind == TokenKind::close; }
  [[nodiscard]] bool at_open() const { return peek().kind == TokenKind::open; }
  [[nodiscard]] bool at_name(std::string_view name) const;
  [[nodiscard]] bool open_followed_by(std::string_view name) const;
  std::uint32_t expect_open(std::string_view what);
  void expect_close(std::string_view what);
  const Token& expect_name(std::string_view what);
  void expect_keyword(std::string_view keyword);
  [[noreturn]] void fail(const Token& token, std::string message);
  [[noreturn]] void unsupported(const Token& token, std::string_view construct, std::string_view why);
  /// A section keyword seen again: warns (the sections are read one after the other) or, when a second
  /// one would be ambiguous (`:goal`, `:metric`, `:domain`), reports an error.
  void repeated_section(const Token& keyword_token, bool ambiguous);
  /// Moves the cursor just past the ')' that closes the '(' at `open_index`.
  void skip_past(std::uint32_t open_index);

  // ---- grammar shared by domains and problems ----
  enum class ListKind { variables, objects, types };
  std::vector<TypedName> typed_list(ListKind kind);
  std::vector<std::string> type_expression();
  std::vector<Name> requirements(const Token& keyword_token);
  Term term(bool allow_variables);
  std::vector<Term> terms_until_close(bool allow_variables);
  Condition condition();
  Condition condition_inner(std::uint32_t open_index);
  Effect effect();
  Effect effect_inner(std::uint32_t open_index);
  NumericExpression numeric_expression();
  double number(const Token& token, std::string_view what);

  // ---- domain ----
  void domain_section(Domain& domain);
  Action action(std::uint32_t open_index);
  DerivedPredicate derived(std::uint32_t open_index);
  std::vector<PredicateDeclaration> predicate_declarations();
  std::vector<FunctionDeclaration> function_declarations();

  // ---- problem ----
  void problem_section(Problem& problem);
  void init_element(Problem& problem);
  Metric metric(std::uint32_t open_index);

  /// Parses `(define (KIND name)` and leaves the cursor at the first section; returns the index of the
  /// define's '(' or nullopt (error reported) when the header is broken.
  std::optional<std::uint32_t> define_header(std::string_view kind, std::string& name, Location& location);
  /// After the last section: the define's ')' and nothing after it.
  void define_end(std::uint32_t define_open, std::string_view kind);
  /// Runs `section_body` on each `(:section ...)` of the define, recovering at the next section on error.
  template <typename Fn>
  void sections(std::uint32_t define_open, Fn section_body);

  std::shared_ptr<const SourceFile> file_;
  const LexedText& lexed_;
  Diagnostics& diagnostics_;
  std::size_t pos_ = 0;
  int depth_ = 0;
  std::vector<std::pair<std::string_view, Location>> sections_seen_;  // (keyword, where) of each section
};

template <typename Fn>
void SyntaxParser::sections(std::uint32_t define_open, Fn section_body) {
  const std::uint32_t define_close = lexed_.tokens[define_open].match;
  while (pos_ < define_close && peek().kind != TokenKind::end) {
    if (!at_open()) {
      diagnostics_.error(location(peek()), "expected '(' to start a section, found " + describe(peek()));
      while (pos_ < define_close && !at_open() && peek().kind != TokenKind::end) next();
      continue;
    }
    const auto open = static_cast<std::uint32_t>(pos_);
    try {
      section_body(open);
    } catch (const Failure&) {
      // already reported; go on with the next section
    }
    skip_past(open);
  }
}

}  // namespace artiplan::pddl::detail

// The token cursor and the grammar shared by domains and problems: typed lists, terms, conditions, effects.
#include "syntax_parser.hpp"

#include <charconv>
#include <cmath>
#include <utility>

namespace artiplan::pddl::detail {

namespace {

// Counts nesting on the way down so that hostile input gives an error instead of a stack overflow.
class NestingGuard {
 public:
  explicit NestingGuard(int& depth) : depth_(depth) { ++depth_; }
  ~NestingGuard() { --depth_; }
  NestingGuard(const NestingGuard&) = delete;
  NestingGuard& operator=(const NestingGuard&) = delete;

 private:
  int& depth_;
};

}  // namespace

SyntaxParser::SyntaxParser(std::shared_ptr<const SourceFile> file, const LexedText& lexed, Diagnostics& diagnostics)
    : file_(std::move(file)), lexed_(lexed), diagnostics_(diagnostics) {}

const Token& SyntaxParser::peek(std::size_t ahead) const {
  const std::size_t index = pos_ + ahead;
  return index < lexed_.tokens.size() ? lexed_.tokens[index] : lexed_.tokens.back();
}

const Token& SyntaxParser::next() {
  const Token& token = peek();
  if (pos_ + 1 < lexed_.tokens.size()) ++pos_;  // never move past the end token
  return token;
}

std::string_view SyntaxParser::text(const Token& token) const {
  return std::string_view(lexed_.lowered).substr(token.offset, token.length);
}

Location SyntaxParser::location(const Token& token) const {
  return Location{file_, token.line, token.column};
}

std::string SyntaxParser::describe(const Token& token) const {
  switch (token.kind) {
    case TokenKind::open:
      return "'('";
    case TokenKind::close:
      return "')'";
    case TokenKind::end:
      return "the end of the file";
    case TokenKind::name:
      break;
  }
  // Quote the name as written (not lower-cased), cut short if it is very long.
  std::string_view original = std::string_view(file_->text).substr(token.offset, token.length);
  if (original.size() > 40) return "'" + std::string(original.substr(0, 40)) + "...'";
  return "'" + std::string(original) + "'";
}

bool SyntaxParser::at_name(std::string_view name) const {
  return peek().kind == TokenKind::name && text(peek()) == name;
}

bool SyntaxParser::open_followed_by(std::string_view name) const {
  return peek().kind == TokenKind::open && peek(1).kind == TokenKind::name && text(peek(1)) == name;
}

std::uint32_t SyntaxParser::expect_open(std::string_view what) {
  if (!at_open()) fail(peek(), "expected '(' to start " + std::string(what) + ", found " + describe(peek()));
  const auto index = static_cast<std::uint32_t>(pos_);
  next();
  return index;
}

void SyntaxParser::expect_close(std::string_view what) {
  if (!at_close()) fail(peek(), "expected ')' to end " + std::string(what) + ", found " + describe(peek()));
  next();
}

const Token& SyntaxParser::expect_name(std::string_view what) {
  if (peek().kind != TokenKind::name) fail(peek(), "expected " + std::string(what) + ", found " + describe(peek()));
  return next();
}

void SyntaxParser::expect_keyword(std::string_view keyword) {
  if (!at_name(keyword)) fail(peek(), "expected '" + std::string(keyword) + "', found " + describe(peek()));
  next();
}

void SyntaxParser::fail(const Token& token, std::string message) {
  diagnostics_.error(location(token), std::move(message));
  throw Failure{};
}

void SyntaxParser::unsupported(const Token& token, std::string_view construct, std::string_view why) {
  std::string message = std::string(construct) + " is not supported";
  if (!why.empty()) {
    message += " (";
    message += why;
    message += ')';
  }
  fail(token, std::move(message));
}

void SyntaxParser::repeated_section(const Token& keyword_token, bool ambiguous) {
  const std::string_view keyword = text(keyword_token);
  for (const auto& [seen, where] : sections_seen_) {
    if (seen != keyword) continue;
    const std::string message =
        "a second " + describe(keyword_token) + " section (the first is at " + where.str() + ")";
    if (ambiguous) fail(keyword_token, message);
    diagnostics_.warning(location(keyword_token), message + "; reading both");
    return;
  }
  sections_seen_.emplace_back(keyword, location(keyword_token));
}

void SyntaxParser::skip_past(std::uint32_t open_index) {
  const std::uint32_t close = lexed_.tokens[open_index].match;
  pos_ = std::min<std::size_t>(close + 1, lexed_.tokens.size() - 1);
}

// ---- typed lists -------------------------------------------------------------------------------

std::vector<std::string> SyntaxParser::type_expression() {
  if (at_open()) {
    const std::uint32_t open = expect_open("a type");
    expect_keyword("either");
    std::vector<std::string> types;
    while (!at_close()) types.emplace_back(text(expect_name("a type name in 'either'")));
    if (types.empty()) fail(lexed_.tokens[open], "'either' needs at least one type");
    next();
    return types;
  }
  const Token& name = expect_name("a type name after '-'");
  if (text(name).front() == '?' || text(name).front() == ':')
    fail(name, "expected a type name, found " + describe(name));
  return {std::string(text(name))};
}

std::vector<TypedName> SyntaxParser::typed_list(ListKind kind) {
  std::vector<TypedName> items;
  std::size_t untyped_from = 0;  // items from here on still wait for their '- type'
  while (!at_close()) {
    const Token& token = peek();
    if (token.kind != TokenKind::name) {
      const char* what = kind == ListKind::variables ? "a variable"
                         : kind == ListKind::types   ? "a type name"
                                                     : "an object name";
      fail(token, std::string("expected ") + what + ", found " + describe(token));
    }
    if (text(token) == "-") {
      next();
      if (untyped_from == items.size()) fail(token, "'-' without names before it");
      std::vector<std::string> types = type_expression();
      for (std::size_t i = untyped_from; i + 1 < items.size(); ++i) items[i].types = types;
      items.back().types = std::move(types);
      untyped_from = items.size();
      continue;
    }
    const std::string_view name = text(token);
    const bool is_variable = name.front() == '?';
    if (kind == ListKind::variables && (!is_variable || name.size() == 1)) {
      fail(token, "expected a variable (a name starting with '?'), found " + describe(token));
    }
    if (kind != ListKind::variables && (is_variable || name.front() == ':')) {
      fail(token, std::string("expected ") + (kind == ListKind::types ? "a type name" : "an object name") + ", found " +
                      describe(token));
    }
    items.push_back(TypedName{std::string(name), {}, location(token)});
    next();
  }
  return items;
}

std::vector<Name> SyntaxParser::requirements(const Token& keyword_token) {
  std::vector<Name> out;
  if (at_close()) {
    // `(:requirements)`: the default, said explicitly in the AST so that later checks see it declared.
    diagnostics_.warning(location(keyword_token), "empty :requirements section; assuming :strips");
    out.push_back(Name{":strips", location(keyword_token)});
    return out;
  }
  while (!at_close()) {
    const Token& token = expect_name("a requirement such as :strips");
    if (text(token).front() != ':') fail(token, "expected a requirement such as :strips, found " + describe(token));
    out.push_back(Name{std::string(text(token)), location(token)});
  }
  return out;
}

// ---- terms and atoms ---------------------------------------------------------------------------

Term SyntaxParser::term(bool allow_variables) {
  const Token& token = peek();
  if (token.kind == TokenKind::open) {
    unsupported(token, "a function term as an argument", "object fluents; arguments must be variables or objects");
  }
  if (token.kind != TokenKind::name) fail(token, "expected a term (a variable or an object), found " + describe(token));
  const std::string_view name = text(token);
  if (name.front() == '?' && !allow_variables) fail(token, "a variable is not allowed here: " + describe(token));
  if (name.front() == ':' || name == "-")
    fail(token, "expected a term (a variable or an object), found " + describe(token));
  next();
  return Term{std::string(name), location(token)};
}

std::vector<Term> SyntaxParser::terms_until_close(bool allow_variables) {
  std::vector<Term> terms;
  std::size_t names = 0;
  while (lexed_.tokens[pos_ + names].kind == TokenKind::name) ++names;
  terms.reserve(names);
  while (!at_close()) terms.push_back(term(allow_variables));
  return terms;
}

// ---- conditions --------------------------------------------------------------------------------

Condition SyntaxParser::condition() {
  NestingGuard guard(depth_);
  if (depth_ > kMaxNesting) fail(peek(), "formula nested more than " + std::to_string(kMaxNesting) + " levels deep");
  const std::uint32_t open = expect_open("a condition");
  Condition result = condition_inner(open);
  expect_close("the condition");
  return result;
}

Condition SyntaxParser::condition_inner(std::uint32_t open_index) {
  Condition out;
  out.location = location(lexed_.tokens[open_index]);
  if (at_close()) return out;  // `()`: the empty conjunction, "true"
  const Token& head = peek();
  if (head.kind != TokenKind::name) fail(head, "expected a predicate or a logical operator, found " + describe(head));
  const std::string_view keyword = text(head);
  if (keyword == "and" || keyword == "or") {
    next();
    out.kind = keyword == "and" ? Condition::Kind::conjunction : Condition::Kind::disjunction;
    while (!at_close()) out.children.push_back(condition());
  } else if (keyword == "not") {
    next();
    out.kind = Condition::Kind::negation;
    out.children.push_back(condition());
  } else if (keyword == "imply") {
    next();
    out.kind = Condition::Kind::implication;
    out.children.push_back(condition());
    out.children.push_back(condition());
  } else if (keyword == "exists" || keyword == "forall") {
    next();
    out.kind = keyword == "exists" ? Condition::Kind::exists : Condition::Kind::forall;
    expect_open("the quantified variables");
    out.variables = typed_list(ListKind::variables);
    next();
    out.children.push_back(condition());
  } else if (keyword == "<" || keyword == ">" || keyword == "<=" || keyword == ">=") {
    unsupported(head, "the numeric comparison '" + std::string(keyword) + "'", "numeric fluents");
  } else if (keyword == "=" && (peek(1).kind == TokenKind::open || peek(2).kind == TokenKind::open)) {
    unsupported(head, "a numeric comparison '='", "numeric fluents; '=' compares objects only");
  } else if (keyword == "preference") {
    unsupported(head, "'preference'", ":preferences");
  } else if (keyword == "when") {
    fail(head, "'when' is an effect, not a condition");
  } else if (keyword.front() == ':' || keyword.front() == '?' || keyword == "-") {
    fail(head, "expected a predicate or a logical operator, found " + describe(head) +
                   (keyword.front() == ':' ? " (a ')' may be missing before it)" : ""));
  } else {
    next();
    out.kind = Condition::Kind::atom;
    out.atom.predicate = std::string(keyword);
    out.atom.location = out.location;  // an atom is located at its '(' like every other node
    out.atom.arguments = terms_until_close(true);
  }
  return out;
}

// ---- effects -----------------------------------------------------------------------------------

Effect SyntaxParser::effect() {
  NestingGuard guard(depth_);
  if (depth_ > kMaxNesting) fail(peek(), "effect nested more than " + std::to_string(kMaxNesting) + " levels deep");
  const std::uint32_t open = expect_open("an effect");
  Effect result = effect_inner(open);
  expect_close("the effect");
  return result;
}

Effect SyntaxParser::effect_inner(std::uint32_t open_index) {
  Effect out;
  out.location = location(lexed_.tokens[open_index]);
  if (at_close()) return out;  // `()`: no effect
  const Token& head = peek();
  if (head.kind != TokenKind::name) fail(head, "expected an effect, found " + describe(head));
  const std::string_view keyword = text(head);
  if (keyword == "and") {
    next();
    while (!at_close()) out.children.push_back(effect());
  } else if (keyword == "not") {
    next();
    out.kind = Effect::Kind::del;
    const std::uint32_t open = expect_open("the deleted atom");
    const Token& predicate = expect_name("a predicate");
    const std::string_view name = text(predicate);
    if (name == "and" || name == "or" || name == "not" || name == "forall" || name == "when" || name == "exists" ||
        name.front() == ':' || name.front() == '?') {
      fail(predicate, "'not' in an effect takes an atom, found " + describe(predicate));
    }
    out.atom.predicate = std::string(name);
    out.atom.location = location(lexed_.tokens[open]);
    out.atom.arguments = terms_until_close(true);
    expect_close("the deleted atom");
  } else if (keyword == "forall") {
    next();
    out.kind = Effect::Kind::forall;
    expect_open("the quantified variables");
    out.variables = typed_list(ListKind::variables);
    next();
    out.children.push_back(effect());
  } else if (keyword == "when") {
    next();
    out.kind = Effect::Kind::when;
    out.condition = condition();
    out.children.push_back(effect());
  } else if (keyword == "increase") {
    next();
    out.kind = Effect::Kind::increase;
    const std::uint32_t open = expect_open("the increased fluent, (total-cost)");
    const Token& fluent = expect_name("the fluent total-cost");
    if (text(fluent) != "total-cost") {
      unsupported(fluent, "increasing the fluent " + describe(fluent),
                  "numeric fluents; only (total-cost) can be increased");
    }
    out.atom.predicate = "total-cost";
    out.atom.location = location(lexed_.tokens[open]);
    out.atom.arguments = terms_until_close(true);
    expect_close("(total-cost)");
    out.value = numeric_expression();
  } else if (keyword == "decrease" || keyword == "assign" || keyword == "scale-up" || keyword == "scale-down") {
    unsupported(head, "the numeric effect '" + std::string(keyword) + "'",
                "numeric fluents; only (increase (total-cost) ...)");
  } else if (keyword == "at" && peek(1).kind == TokenKind::name &&
             (text(peek(1)) == "start" || text(peek(1)) == "end")) {
    unsupported(head, "'at " + std::string(text(peek(1))) + "'", ":durative-actions");
  } else if (keyword == "or" || keyword == "exists" || keyword == "imply") {
    fail(head, "'" + std::string(keyword) + "' is a condition, not an effect");
  } else if (keyword.front() == ':' || keyword.front() == '?' || keyword == "-") {
    fail(head, "expected an effect, found " + describe(head) +
                   (keyword.front() == ':' ? " (a ')' may be missing before it)" : ""));
  } else {
    next();
    out.kind = Effect::Kind::add;
    out.atom.predicate = std::string(keyword);
    out.atom.location = out.location;  // an atom is located at its '(' like every other node
    out.atom.arguments = terms_until_close(true);
  }
  return out;
}

double SyntaxParser::number(const Token& token, std::string_view what) {
  const std::string_view digits = text(token);
  double value = 0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (error != std::errc() || end != digits.data() + digits.size() || !std::isfinite(value)) {
    fail(token, "expected " + std::string(what) + ", found " + describe(token));
  }
  return value;
}

NumericExpression SyntaxParser::numeric_expression() {
  NumericExpression out;
  const Token& token = peek();
  out.location = location(token);
  if (token.kind == TokenKind::name) {
    out.kind = NumericExpression::Kind::number;
    out.number = number(token, "a number or a function term");
    next();
    return out;
  }
  if (token.kind != TokenKind::open) fail(token, "expected a number or a function term, found " + describe(token));
  const Token& head = peek(1);
  if (head.kind == TokenKind::name) {
    const std::string_view name = text(head);
    if (name == "+" || name == "-" || name == "*" || name == "/") {
      unsupported(head, "the arithmetic operator '" + std::string(name) + "'",
                  "numeric fluents; use a number or (f args)");
    }
  }
  next();
  out.kind = NumericExpression::Kind::function;
  const Token& function = expect_name("a function name");
  if (text(function).front() == '?' || text(function).front() == ':') {
    fail(function, "expected a function name, found " + describe(function));
  }
  out.function.predicate = std::string(text(function));
  out.function.location = location(token);
  out.function.arguments = terms_until_close(true);
  expect_close("the function term");
  return out;
}

// ---- the define frame --------------------------------------------------------------------------

std::optional<std::uint32_t> SyntaxParser::define_header(std::string_view kind, std::string& name, Location& where) {
  try {
    if (peek().kind == TokenKind::end) fail(peek(), "empty input: expected '(define (" + std::string(kind) + " ...)'");
    const std::uint32_t define_open = expect_open("'(define'");
    where = location(lexed_.tokens[define_open]);
    expect_keyword("define");
    const std::uint32_t header = expect_open("'(" + std::string(kind) + " name)'");
    std::string quoted_kind = "'";
    quoted_kind += kind;
    quoted_kind += '\'';
    const Token& kind_token = expect_name(quoted_kind);
    if (text(kind_token) != kind) {
      fail(kind_token, "expected " + quoted_kind + ", found " + describe(kind_token) +
                           (text(kind_token) == "domain"    ? " (this looks like a domain file)"
                            : text(kind_token) == "problem" ? " (this looks like a problem file)"
                                                            : ""));
    }
    name = std::string(text(expect_name("the " + std::string(kind) + " name")));
    if (!at_close()) fail(peek(), "expected ')' after the " + std::string(kind) + " name, found " + describe(peek()));
    skip_past(header);
    return define_open;
  } catch (const Failure&) {
    return std::nullopt;
  }
}

void SyntaxParser::define_end(std::uint32_t define_open, std::string_view kind) {
  const std::uint32_t close = lexed_.tokens[define_open].match;
  pos_ = std::min<std::size_t>(close + 1, lexed_.tokens.size() - 1);
  if (peek().kind != TokenKind::end && lexed_.balanced) {
    diagnostics_.error(location(peek()), "unexpected " + describe(peek()) + " after the end of the " +
                                             std::string(kind) + " (one file holds one define)");
  }
}

}  // namespace artiplan::pddl::detail

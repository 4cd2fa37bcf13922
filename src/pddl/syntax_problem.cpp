// The problem grammar: (define (problem n) (:domain d) (:objects ...) (:init ...) (:goal ...) (:metric ...)).
#include <charconv>
#include <utility>

#include "syntax_parser.hpp"

namespace artiplan::pddl::detail {

std::optional<Problem> SyntaxParser::problem() {
  Problem problem;
  const std::optional<std::uint32_t> define_open = define_header("problem", problem.name, problem.location);
  if (!define_open) return std::nullopt;
  sections(*define_open, [&](std::uint32_t) { problem_section(problem); });
  define_end(*define_open, "problem");
  return problem;
}

void SyntaxParser::problem_section(Problem& problem) {
  const std::uint32_t open = expect_open("a section");
  const Token& keyword_token = expect_name("a section keyword such as :objects or :init");
  const std::string_view keyword = text(keyword_token);
  if (keyword == ":requirements" || keyword == ":objects" || keyword == ":init") repeated_section(keyword_token, false);
  if (keyword == ":domain" || keyword == ":goal" || keyword == ":metric") repeated_section(keyword_token, true);
  if (keyword == ":domain") {
    const Token& name = expect_name("the domain name");
    problem.domain_name = std::string(text(name));
    problem.domain_name_location = location(name);
  } else if (keyword == ":requirements") {
    std::vector<Name> more = requirements(keyword_token);
    problem.requirements.insert(problem.requirements.end(), more.begin(), more.end());
  } else if (keyword == ":objects") {
    append(problem.objects, typed_list(ListKind::objects));
  } else if (keyword == ":init") {
    std::size_t elements = 0;  // the facts to come, counted by jumping from each '(' to its partner
    for (std::size_t k = pos_; k < lexed_.tokens.size() && lexed_.tokens[k].kind == TokenKind::open;
         k = lexed_.tokens[k].match + std::size_t{1})
      ++elements;  // an unpaired '(' is paired with the end token, which ends the count
    problem.init.reserve(problem.init.size() + elements);
    while (!at_close()) {
      // An error in one initial fact skips just that fact.
      const auto element_open = static_cast<std::uint32_t>(pos_);
      try {
        init_element(problem);
      } catch (const Failure&) {
        if (lexed_.tokens[element_open].kind != TokenKind::open) throw;
        skip_past(element_open);
      }
    }
  } else if (keyword == ":goal") {
    problem.goal = condition();
  } else if (keyword == ":metric") {
    problem.metric = metric(open);
  } else if (keyword == ":constraints") {
    unsupported(keyword_token, "the ':constraints' section", ":constraints");
  } else if (keyword == ":length") {
    diagnostics_.warning(location(keyword_token), "the ':length' section is ignored");
    skip_past(open);
    return;
  } else if (keyword == ":action" || keyword == ":predicates" || keyword == ":types" || keyword == ":constants") {
    fail(keyword_token, "the section " + describe(keyword_token) + " belongs in a domain file, not a problem");
  } else {
    fail(keyword_token, "unknown problem section " + describe(keyword_token) +
                            " (expected :domain, :requirements, :objects, :init, :goal or :metric)");
  }
  expect_close("the section");
}

void SyntaxParser::init_element(Problem& problem) {
  const std::uint32_t open = expect_open("an initial fact such as (on a b)");
  const Token& head = expect_name("a predicate name or '='");
  const std::string_view name = text(head);
  if (name == "=") {
    NumericFact fact;
    fact.location = location(lexed_.tokens[open]);
    if (!at_open()) fail(peek(), "expected a function term such as (total-cost) after '=', found " + describe(peek()));
    const std::uint32_t function_open = expect_open("a function term");
    const Token& function = expect_name("a function name");
    fact.function.predicate = std::string(text(function));
    fact.function.location = location(lexed_.tokens[function_open]);
    fact.function.arguments = terms_until_close(false);
    next();
    const Token& value = expect_name("a number");
    fact.value = number(value, "a number");
    expect_close("the numeric fact");
    problem.numeric_init.push_back(std::move(fact));
    return;
  }
  if (name == "at" && peek().kind == TokenKind::name && peek(1).kind == TokenKind::open) {
    double ignored = 0;
    const std::string_view maybe_time = text(peek());
    if (std::from_chars(maybe_time.data(), maybe_time.data() + maybe_time.size(), ignored).ec == std::errc()) {
      unsupported(head, "the timed initial literal '(at " + std::string(maybe_time) + " ...)'",
                  ":timed-initial-literals");
    }
  }
  if (name == "not") {
    // Closed world: a negative initial fact says nothing new.
    diagnostics_.warning(location(head), "negative fact in :init ignored (everything not listed is false)");
    skip_past(open);
    return;
  }
  if (name.front() == '?' || name.front() == ':' || name == "and" || name == "or" || name == "forall") {
    fail(head, "expected an initial fact such as (on a b), found " + describe(head));
  }
  Atom atom;
  atom.predicate = std::string(name);
  atom.location = location(lexed_.tokens[open]);
  atom.arguments = terms_until_close(false);
  next();
  problem.init.push_back(std::move(atom));
}

Metric SyntaxParser::metric(std::uint32_t) {
  Metric out;
  const Token& direction = expect_name("'minimize'");
  out.location = location(direction);
  if (text(direction) == "maximize")
    unsupported(direction, "':metric maximize'", "only (:metric minimize (total-cost))");
  if (text(direction) != "minimize") fail(direction, "expected 'minimize', found " + describe(direction));
  const Token& start = peek();
  out.expression = numeric_expression();
  if (out.expression.kind != NumericExpression::Kind::function || out.expression.function.predicate != "total-cost" ||
      !out.expression.function.arguments.empty()) {
    unsupported(start, "this metric", "only (:metric minimize (total-cost))");
  }
  return out;
}

}  // namespace artiplan::pddl::detail

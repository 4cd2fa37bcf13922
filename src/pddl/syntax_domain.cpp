// The domain grammar: (define (domain n) (:requirements ...) (:types ...) ... (:action ...) (:derived ...)).
#include <utility>

#include "syntax_parser.hpp"

namespace artiplan::pddl::detail {

std::optional<Domain> SyntaxParser::domain() {
  Domain domain;
  const std::optional<std::uint32_t> define_open = define_header("domain", domain.name, domain.location);
  if (!define_open) return std::nullopt;
  sections(*define_open, [&](std::uint32_t) { domain_section(domain); });
  define_end(*define_open, "domain");
  return domain;
}

void SyntaxParser::domain_section(Domain& domain) {
  const std::uint32_t open = expect_open("a section");
  const Token& keyword_token = expect_name("a section keyword such as :predicates or :action");
  const std::string_view keyword = text(keyword_token);
  if (keyword == ":requirements" || keyword == ":types" || keyword == ":constants" || keyword == ":predicates" ||
      keyword == ":functions") {
    repeated_section(keyword_token, false);
  }
  if (keyword == ":requirements") {
    std::vector<Name> more = requirements(keyword_token);
    domain.requirements.insert(domain.requirements.end(), more.begin(), more.end());
  } else if (keyword == ":types") {
    for (TypedName& type : typed_list(ListKind::types)) {
      domain.types.push_back(TypeDeclaration{std::move(type.name), std::move(type.types), type.location});
    }
  } else if (keyword == ":constants") {
    append(domain.constants, typed_list(ListKind::objects));
  } else if (keyword == ":predicates") {
    append(domain.predicates, predicate_declarations());
  } else if (keyword == ":functions") {
    append(domain.functions, function_declarations());
  } else if (keyword == ":action") {
    domain.actions.push_back(action(open));
    return;
  } else if (keyword == ":derived") {
    domain.derived_predicates.push_back(derived(open));
    return;
  } else if (keyword == ":durative-action") {
    unsupported(keyword_token, "':durative-action'", ":durative-actions");
  } else if (keyword == ":constraints") {
    unsupported(keyword_token, "the ':constraints' section", ":constraints");
  } else if (keyword == ":process" || keyword == ":event") {
    unsupported(keyword_token, "'" + std::string(keyword) + "'", "PDDL+ processes and events");
  } else if (keyword == ":domain" || keyword == ":objects" || keyword == ":init" || keyword == ":goal") {
    fail(keyword_token, "the section " + describe(keyword_token) + " belongs in a problem file, not a domain");
  } else {
    fail(keyword_token, "unknown domain section " + describe(keyword_token) +
                            " (expected :requirements, :types, :constants, :predicates, :functions, :action or "
                            ":derived)");
  }
  expect_close("the section");
}

std::vector<PredicateDeclaration> SyntaxParser::predicate_declarations() {
  std::vector<PredicateDeclaration> out;
  while (!at_close()) {
    const std::uint32_t open = expect_open("a predicate declaration such as (on ?x ?y)");
    const Token& name = expect_name("a predicate name");
    if (text(name).front() == '?' || text(name).front() == ':')
      fail(name, "expected a predicate name, found " + describe(name));
    PredicateDeclaration declaration{std::string(text(name)), typed_list(ListKind::variables),
                                     location(lexed_.tokens[open])};
    next();
    out.push_back(std::move(declaration));
  }
  return out;
}

std::vector<FunctionDeclaration> SyntaxParser::function_declarations() {
  std::vector<FunctionDeclaration> out;
  std::size_t untyped_from = 0;
  while (!at_close()) {
    if (at_name("-")) {
      const Token& dash = next();
      if (untyped_from == out.size()) fail(dash, "'-' without function declarations before it");
      const Token& type = expect_name("a function type such as 'number'");
      if (text(type) != "number") {
        unsupported(type, "the function type " + describe(type), ":object-fluents; functions must be of type number");
      }
      untyped_from = out.size();
      continue;
    }
    const std::uint32_t open = expect_open("a function declaration such as (total-cost)");
    const Token& name = expect_name("a function name");
    if (text(name).front() == '?' || text(name).front() == ':')
      fail(name, "expected a function name, found " + describe(name));
    FunctionDeclaration declaration;
    declaration.name = std::string(text(name));
    declaration.parameters = typed_list(ListKind::variables);
    declaration.location = location(lexed_.tokens[open]);
    next();
    out.push_back(std::move(declaration));
  }
  return out;
}

Action SyntaxParser::action(std::uint32_t open_index) {
  Action out;
  out.location = location(lexed_.tokens[open_index]);
  const Token& name = expect_name("the action name");
  if (text(name).front() == ':' || text(name).front() == '?')
    fail(name, "expected the action name, found " + describe(name));
  out.name = std::string(text(name));
  bool seen_parameters = false, seen_precondition = false, seen_effect = false;
  while (!at_close()) {
    const Token& keyword_token = expect_name("an action keyword (:parameters, :precondition or :effect)");
    const std::string_view keyword = text(keyword_token);
    auto once = [&](bool& seen) {
      if (seen) fail(keyword_token, "duplicate " + describe(keyword_token) + " in action '" + out.name + "'");
      seen = true;
    };
    if (keyword == ":parameters") {
      once(seen_parameters);
      expect_open("the parameter list");
      out.parameters = typed_list(ListKind::variables);
      next();
    } else if (keyword == ":precondition") {
      once(seen_precondition);
      out.precondition = condition();
    } else if (keyword == ":effect") {
      once(seen_effect);
      out.effect = effect();
    } else if (keyword == ":duration") {
      unsupported(keyword_token, "':duration'", ":durative-actions");
    } else if (keyword.front() == ':' &&
               (keyword == ":action" || keyword == ":derived" || keyword == ":predicates" || keyword == ":types")) {
      fail(keyword_token, "section " + describe(keyword_token) + " inside action '" + out.name +
                              "' (a ')' is probably missing before it)");
    } else {
      fail(keyword_token,
           "unknown action keyword " + describe(keyword_token) + " (expected :parameters, :precondition or :effect)");
    }
  }
  next();
  return out;
}

DerivedPredicate SyntaxParser::derived(std::uint32_t open_index) {
  DerivedPredicate out;
  out.location = location(lexed_.tokens[open_index]);
  expect_open("the derived predicate, e.g. (above ?x ?y)");
  const Token& name = expect_name("the derived predicate's name");
  if (text(name).front() == ':' || text(name).front() == '?') {
    fail(name, "expected the derived predicate's name, found " + describe(name));
  }
  out.predicate = std::string(text(name));
  out.parameters = typed_list(ListKind::variables);
  next();
  out.body = condition();
  expect_close("the derived predicate");
  return out;
}

}  // namespace artiplan::pddl::detail

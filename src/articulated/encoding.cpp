#include "artiplan/articulated/encoding.hpp"

#include <initializer_list>
#include <stdexcept>
#include <string>
#include <string_view>

#include "artiplan/articulated/codec.hpp"

namespace artiplan::articulated {

const char* to_string(Model model) {
  return model == Model::basic ? "basic" : "conditional";
}

std::string domain_path(Model model) {
  return model == Model::basic ? "articulated/basic-domain.pddl" : "articulated/conditional-domain.pddl";
}

namespace {
// Appending pieces to one reserved string (instead of "literal" + std::string chains) saves temporaries in the
// O(n²) affected list and sidesteps g++ 12's false -Wrestrict warning on operator+(const char*, string&&).
std::string concat(std::initializer_list<std::string_view> pieces) {
  std::size_t size = 0;
  for (std::string_view piece : pieces) size += piece.size();
  std::string result;
  result.reserve(size);
  for (std::string_view piece : pieces) result += piece;
  return result;
}
}  // namespace

std::string angle_object_name(int degrees) {
  return concat({"d", std::to_string(degrees)});
}

int steps_per_turn(int granularity_deg) {
  if (granularity_deg < 1 || granularity_deg >= 360 || 360 % granularity_deg != 0)
    throw std::invalid_argument("granularity must be a divisor of 360 below 360 (degrees), got " +
                                std::to_string(granularity_deg));
  return 360 / granularity_deg;
}

namespace {

void check_spec(const ProblemSpec& spec) {
  steps_per_turn(spec.granularity_deg);
  if (spec.joints == 0) throw std::invalid_argument("an articulated object needs at least one joint");
  if (spec.initial_steps.size() != spec.joints)
    throw std::invalid_argument("initial configuration has " + std::to_string(spec.initial_steps.size()) +
                                " orientations for " + std::to_string(spec.joints) + " joints");
  if (spec.goal_steps.size() != spec.joints)
    throw std::invalid_argument("goal configuration has " + std::to_string(spec.goal_steps.size()) +
                                " orientations for " + std::to_string(spec.joints) + " joints");
  if (spec.name.empty() || spec.name.find_first_of(" \t\r\n();") != std::string::npos)
    throw std::invalid_argument("problem name '" + spec.name + "' is not a PDDL name");
}

// Appends items separated by spaces, breaking lines so that files of 1000 joints stay readable.
class LineWriter {
 public:
  LineWriter(std::string& out, std::string indent) : out_(out), indent_(std::move(indent)) {}
  void item(std::initializer_list<std::string_view> pieces) {
    std::size_t size = 0;
    for (std::string_view piece : pieces) size += piece.size();
    if (column_ > 0 && column_ + 1 + size > 100) {
      out_ += '\n';
      column_ = 0;
    }
    if (column_ == 0) {
      out_ += indent_;
      column_ = indent_.size();
    } else {
      out_ += ' ';
      ++column_;
    }
    for (std::string_view piece : pieces) out_ += piece;
    column_ += size;
  }
  void end_line() {
    if (column_ > 0) out_ += '\n';
    column_ = 0;
  }

 private:
  std::string& out_;
  std::string indent_;
  std::size_t column_ = 0;
};

}  // namespace

std::string encode_problem(Model model, const ProblemSpec& spec) {
  check_spec(spec);
  const Codec codec(model, spec.joints, spec.granularity_deg);
  const pddl::Problem problem = codec.problem(spec.name, spec.initial_steps, spec.goal_steps);
  const std::size_t n = spec.joints;

  // The text of the codec's AST (one source of truth), laid out compactly so that files of 1000 joints stay
  // readable: the conditional model's affected facts dominate, about 26 bytes each, n(n-1) of them.
  std::string out;
  out.reserve(4096 + 64 * n + (model == Model::conditional ? 28 * n * n : 0));
  std::size_t start = 0;
  while (start < spec.header_comment.size()) {
    std::size_t end = spec.header_comment.find('\n', start);
    if (end == std::string::npos) end = spec.header_comment.size();
    out += "; ";
    out.append(spec.header_comment, start, end - start);
    out += '\n';
    start = end + 1;
  }
  out += concat({"(define (problem ", problem.name, ")\n  (:domain ", problem.domain_name, ")\n  (:objects\n"});
  {
    LineWriter objects(out, "    ");
    for (std::size_t i = 0; i < problem.objects.size(); ++i) {
      const pddl::TypedName& object = problem.objects[i];
      objects.item({object.name});
      if (i + 1 == problem.objects.size() || problem.objects[i + 1].types != object.types) {
        objects.item({"- ", object.types.front(), i + 1 == problem.objects.size() ? ")" : ""});
        objects.end_line();
      }
    }
  }
  auto write_atom = [](LineWriter& line, const pddl::Atom& atom) {
    if (atom.arguments.size() == 2)
      line.item({"(", atom.predicate, " ", atom.arguments[0].name, " ", atom.arguments[1].name, ")"});
    else
      line.item({"(", atom.predicate, " ", atom.arguments[0].name, " ", atom.arguments[1].name, " ",
                 atom.arguments[2].name, ")"});
  };
  out += "  (:init\n";
  {
    LineWriter init(out, "    ");
    for (std::size_t i = 0; i < problem.init.size(); ++i) {
      write_atom(init, problem.init[i]);
      if (i + 1 < problem.init.size() && problem.init[i + 1].predicate != problem.init[i].predicate) init.end_line();
    }
    init.end_line();
  }
  out += "  )\n  (:goal (and\n";
  {
    LineWriter goals(out, "    ");
    for (const pddl::Condition& goal : problem.goal.children) write_atom(goals, goal.atom);
    goals.end_line();
  }
  out += "  ))\n)\n";
  return out;
}

}  // namespace artiplan::articulated

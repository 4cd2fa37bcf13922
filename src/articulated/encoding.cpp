#include "artiplan/articulated/encoding.hpp"

#include <initializer_list>
#include <stdexcept>
#include <string>
#include <string_view>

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

int wrap_steps(long long steps, int per_turn) {
  long long r = steps % per_turn;
  return static_cast<int>(r < 0 ? r + per_turn : r);
}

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

// The value each model stores in (angle-joint ?a j_i), in steps: the relative angle of j_i (basic) or the
// absolute orientation of l_i (conditional).
std::vector<int> joint_values(Model model, const std::vector<int>& absolute_steps, int per_turn) {
  std::vector<int> values(absolute_steps.size());
  long long upstream = 0;
  for (std::size_t i = 0; i < absolute_steps.size(); ++i) {
    const long long own = absolute_steps[i];
    values[i] = wrap_steps(model == Model::basic ? own - upstream : own, per_turn);
    upstream = own;
  }
  return values;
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

std::string link(std::size_t i) {
  return concat({"l", std::to_string(i)});
}
std::string joint(std::size_t i) {
  return concat({"j", std::to_string(i)});
}

}  // namespace

std::string encode_problem(Model model, const ProblemSpec& spec) {
  check_spec(spec);
  const int per_turn = steps_per_turn(spec.granularity_deg);
  const std::size_t n = spec.joints;
  const std::vector<int> initial = joint_values(model, spec.initial_steps, per_turn);
  const std::vector<int> goal = joint_values(model, spec.goal_steps, per_turn);
  std::vector<std::string> angles(per_turn);
  for (int k = 0; k < per_turn; ++k) angles[k] = angle_object_name(k * spec.granularity_deg);
  std::vector<std::string> joint_names(n + 1);
  for (std::size_t i = 1; i <= n; ++i) joint_names[i] = joint(i);

  std::string out;
  // The conditional model's affected facts dominate: about 26 bytes each, n(n-1) of them.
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
  out += concat({"(define (problem ", spec.name, ")\n"});
  out += model == Model::basic ? "  (:domain articulated-basic)\n" : "  (:domain articulated-conditional)\n";
  out += "  (:objects\n";
  {
    LineWriter objects(out, "    ");
    for (std::size_t i = 0; i <= n; ++i) objects.item({link(i)});
    objects.item({"- link"});
    objects.end_line();
    for (std::size_t i = 1; i <= n; ++i) objects.item({joint(i)});
    objects.item({"- joint"});
    objects.end_line();
    for (const std::string& a : angles) objects.item({a});
    objects.item({"- angle)"});
    objects.end_line();
  }
  out += "  (:init\n";
  LineWriter init(out, "    ");
  for (std::size_t i = 1; i <= n; ++i) {
    const std::string j = joint(i);
    init.item({"(connected ", j, " ", link(i - 1), ")"});
    init.item({"(connected ", j, " ", link(i), ")"});
  }
  init.end_line();
  for (int k = 0; k < per_turn; ++k) init.item({"(angle-before ", angles[k], " ", angles[(k + 1) % per_turn], ")"});
  init.end_line();
  if (model == Model::conditional) {
    // Turning j_i turns l_i..l_n: every downstream joint's absolute angle moves with it, whichever of j_i's two
    // links the action names as ?link1, so both groundings are the same physical rotation.
    for (std::size_t i = 1; i <= n; ++i) {
      const std::string pivot = joint(i);
      for (std::size_t side = i - 1; side <= i; ++side) {
        const std::string named = link(side);  // ?link1 of the grounding
        for (std::size_t k = i + 1; k <= n; ++k) init.item({"(affected ", joint_names[k], " ", named, " ", pivot, ")"});
      }
      init.end_line();
    }
  }
  for (std::size_t i = 1; i <= n; ++i) init.item({"(angle-joint ", angles[initial[i - 1]], " ", joint_names[i], ")"});
  init.end_line();
  out += "  )\n  (:goal (and\n";
  LineWriter goals(out, "    ");
  for (std::size_t i = 1; i <= n; ++i) goals.item({"(angle-joint ", angles[goal[i - 1]], " ", joint_names[i], ")"});
  goals.end_line();
  out += "  ))\n)\n";
  return out;
}

}  // namespace artiplan::articulated

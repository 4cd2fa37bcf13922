#include "artiplan/articulated/variants.hpp"

#include <algorithm>
#include <cctype>
#include <stdexcept>

namespace artiplan::articulated {

namespace {

struct Names {
  const char* link;   // prefix of l0..ln
  const char* joint;  // prefix of j1..jn
  const char* angle;  // prefix of the angle for k·δ degrees
};

Names names_of(Variant variant) {
  return variant == Variant::authors ? Names{"Link_", "Joint_", "Angle_"} : Names{"l", "j", "d"};
}

std::string lower(std::string_view text) {
  std::string out(text);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

/// The number after `prefix` in `name` (case-insensitive), or nullopt.
std::optional<std::size_t> index_after(std::string_view prefix, std::string_view name) {
  const std::string p = lower(prefix), n = lower(name);
  if (n.size() <= p.size() || n.compare(0, p.size(), p) != 0) return std::nullopt;
  std::size_t value = 0;
  for (std::size_t i = p.size(); i < n.size(); ++i) {
    if (!std::isdigit(static_cast<unsigned char>(n[i]))) return std::nullopt;
    value = value * 10 + static_cast<std::size_t>(n[i] - '0');
  }
  return value;
}

void check_spec(const ProblemSpec& spec) {
  steps_per_turn(spec.granularity_deg);
  if (spec.joints == 0) throw std::invalid_argument("an articulated object needs at least one joint");
  if (spec.initial_steps.size() != spec.joints || spec.goal_steps.size() != spec.joints)
    throw std::invalid_argument("the configurations must give one orientation per joint (" +
                                std::to_string(spec.joints) + ")");
  if (spec.name.empty() || spec.name.find_first_of(" \t\r\n();") != std::string::npos)
    throw std::invalid_argument("problem name '" + spec.name + "' is not a PDDL name");
}

int wrap(long long steps, int per_turn) {
  const long long r = steps % per_turn;
  return static_cast<int>(r < 0 ? r + per_turn : r);
}

/// Writes space-separated items, breaking lines at 100 columns.
class Lines {
 public:
  explicit Lines(std::string& out) : out_(out) {}
  void item(const std::string& text) {
    if (column_ > 4 && column_ + 1 + text.size() > 100) end_line();
    if (column_ == 0) {
      out_ += "    ";
      column_ = 4;
    } else {
      out_ += ' ';
      ++column_;
    }
    out_ += text;
    column_ += text.size();
  }
  void end_line() {
    if (column_ > 0) out_ += '\n';
    column_ = 0;
  }

 private:
  std::string& out_;
  std::size_t column_ = 0;
};

}  // namespace

const char* to_string(Variant variant) {
  return variant == Variant::authors ? "authors" : "two-sided";
}

std::optional<Variant> variant_named(std::string_view name) {
  if (name == "authors") return Variant::authors;
  if (name == "two-sided") return Variant::two_sided;
  return std::nullopt;
}

std::string domain_path(Variant variant) {
  return variant == Variant::authors ? "articulated/authors-conditional-domain.pddl"
                                     : "articulated/two-sided-domain.pddl";
}

std::string encode_problem(Variant variant, const ProblemSpec& spec) {
  check_spec(spec);
  const int per_turn = steps_per_turn(spec.granularity_deg);
  const std::size_t n = spec.joints;
  const Names names = names_of(variant);
  const bool authors = variant == Variant::authors;
  auto link = [&](std::size_t i) { return names.link + std::to_string(i); };
  auto joint = [&](std::size_t i) { return names.joint + std::to_string(i); };
  auto angle = [&](int k) { return names.angle + std::to_string(wrap(k, per_turn) * spec.granularity_deg); };
  const std::string connected = authors ? "Connected" : "connected";
  const std::string has_angle = authors ? "HasAngle" : "angle-joint";
  const std::string before = authors ? "AngleOrd" : "angle-before";
  const std::string moves = authors ? "Affected" : "turns-with";
  auto fact = [](std::initializer_list<std::string> parts) {
    std::string text = "(";
    for (const std::string& p : parts) text += (text.size() > 1 ? " " : "") + p;
    return text + ")";
  };

  std::string out;
  out.reserve(4096 + 32 * n * n);
  std::size_t start = 0;
  while (start < spec.header_comment.size()) {
    std::size_t end = spec.header_comment.find('\n', start);
    if (end == std::string::npos) end = spec.header_comment.size();
    out += "; " + spec.header_comment.substr(start, end - start) + "\n";
    start = end + 1;
  }
  out += "(define (problem " + spec.name + ")\n";
  out += authors ? "  (:domain ArticulatedObject)\n" : "  (:domain articulated-two-sided)\n";
  out += "  (:objects\n";
  Lines lines(out);
  for (std::size_t i = 0; i <= n; ++i) lines.item(link(i));
  lines.item(authors ? "- Link" : "- link");
  lines.end_line();
  for (std::size_t i = 1; i <= n; ++i) lines.item(joint(i));
  lines.item(authors ? "- Joint" : "- joint");
  lines.end_line();
  for (int k = 0; k < per_turn; ++k) lines.item(angle(k));
  lines.item(authors ? "- Angle)" : "- angle)");
  lines.end_line();
  out += "  (:init\n";
  lines.item(fact({authors ? "Fixed" : "fixed", link(0)}));
  lines.end_line();
  for (std::size_t i = 1; i <= n; ++i) {
    lines.item(fact({connected, joint(i), link(i - 1)}));
    lines.item(fact({connected, joint(i), link(i)}));
  }
  lines.end_line();
  for (int k = 0; k < per_turn; ++k) lines.item(fact({before, angle(k), angle(k + 1)}));
  lines.end_line();
  for (std::size_t i = 1; i <= n; ++i) {
    if (authors) {
      // The downstream link l_i moves the joints after j_i; the upstream link l_{i-1} the joints before it
      // (j_i itself is stepped by the action).
      for (std::size_t k = i + 1; k <= n; ++k) lines.item(fact({moves, joint(k), link(i), joint(i)}));
      for (std::size_t k = 1; k < i; ++k) lines.item(fact({moves, joint(k), link(i - 1), joint(i)}));
    } else {
      // Exactly the orientations of the side that turns: l_i..l_n downstream, l_1..l_{i-1} upstream.
      for (std::size_t k = i; k <= n; ++k) lines.item(fact({moves, joint(k), link(i), joint(i)}));
      for (std::size_t k = 1; k < i; ++k) lines.item(fact({moves, joint(k), link(i - 1), joint(i)}));
    }
    lines.end_line();
  }
  for (std::size_t i = 1; i <= n; ++i) lines.item(fact({has_angle, angle(spec.initial_steps[i - 1]), joint(i)}));
  lines.end_line();
  out += "  )\n  (:goal (and\n";
  for (std::size_t i = 1; i <= n; ++i) lines.item(fact({has_angle, angle(spec.goal_steps[i - 1]), joint(i)}));
  lines.end_line();
  out += "  ))\n)\n";
  return out;
}

std::vector<double> apply_rotation(const std::vector<double>& absolute, const SidedRotation& rotation) {
  const std::size_t n = absolute.size();
  const std::size_t last = rotation.side == Side::upstream ? n + 1 : n;
  if (rotation.joint < 1 || rotation.joint > last)
    throw std::invalid_argument("rotation about joint j" + std::to_string(rotation.joint) + " of an object with " +
                                std::to_string(n) + " joints");
  if (rotation.direction != 1 && rotation.direction != -1)
    throw std::invalid_argument("rotation direction must be +1 or -1, got " + std::to_string(rotation.direction));
  std::vector<double> after = absolute;
  const double turn = rotation.direction * rotation.angle_deg;
  const std::size_t begin = rotation.side == Side::downstream ? rotation.joint - 1 : 0;
  const std::size_t end = rotation.side == Side::downstream ? n : rotation.joint - 1;
  for (std::size_t i = begin; i < end; ++i) after[i] = normalize_degrees(after[i] + turn);
  return after;
}

SidedRotation variant_rotation(Variant variant, const ProblemSpec& spec, const plan::PlanStep& call) {
  const Names names = names_of(variant);
  const std::string action = lower(call.action);
  const bool authors = variant == Variant::authors;
  const std::size_t arity = authors ? 5 : 2;
  auto fail = [&](const std::string& why) -> SidedRotation {
    throw std::invalid_argument("(" + call.action + " ...): " + why);
  };
  int direction = 0;
  if (action == (authors ? "increaseangle" : "turn-ccw")) direction = +1;
  if (action == (authors ? "decreaseangle" : "turn-cw")) direction = -1;
  if (direction == 0) return fail(std::string("not an action of the ") + to_string(variant) + " encoding");
  if (call.arguments.size() != arity) return fail("expected " + std::to_string(arity) + " arguments");
  const auto turned = index_after(names.link, call.arguments[0]);
  const auto pivot = index_after(names.joint, call.arguments[authors ? 2 : 1]);
  const std::size_t n = spec.joints;
  if (!turned || *turned > n) return fail("'" + call.arguments[0] + "' is not a link of the object");
  if (!pivot || *pivot < 1 || *pivot > n) return fail("not a joint of the object");
  if (*turned == 0) return fail("the ground link l0 is fixed");
  SidedRotation rotation{*pivot, Side::downstream, direction, static_cast<double>(spec.granularity_deg)};
  if (*turned == *pivot) return rotation;
  if (*turned + 1 != *pivot) return fail("the link is not at that joint");
  rotation.side = Side::upstream;
  if (authors) rotation.joint = *pivot + 1;  // j_d is stepped with the upstream joints: l1..l_d turn
  return rotation;
}

std::vector<double> decode_variant_state(Variant variant, const ProblemSpec& spec,
                                         const std::vector<std::string>& atoms) {
  const Names names = names_of(variant);
  const std::string predicate = variant == Variant::authors ? "(hasangle " : "(angle-joint ";
  std::vector<double> absolute(spec.joints, -1);
  for (const std::string& atom : atoms) {
    const std::string text = lower(atom);
    if (text.compare(0, predicate.size(), predicate) != 0 || text.back() != ')') continue;
    const std::string body = text.substr(predicate.size(), text.size() - predicate.size() - 1);
    const std::size_t space = body.find(' ');
    if (space == std::string::npos) continue;
    const auto degrees = index_after(names.angle, body.substr(0, space));
    const auto joint = index_after(names.joint, body.substr(space + 1));
    if (!degrees || !joint || *joint < 1 || *joint > spec.joints)
      throw std::invalid_argument("not an orientation of this object: " + atom);
    if (absolute[*joint - 1] >= 0) throw std::invalid_argument("two orientations for joint " + std::to_string(*joint));
    absolute[*joint - 1] = static_cast<double>(*degrees);
  }
  for (std::size_t i = 0; i < spec.joints; ++i)
    if (absolute[i] < 0) throw std::invalid_argument("no orientation for joint " + std::to_string(i + 1));
  return absolute;
}

}  // namespace artiplan::articulated

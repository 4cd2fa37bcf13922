// Reading a problem of either model back into a physical configuration, and a plan into rotations.

#include "artiplan/articulated/decoding.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <unordered_map>

namespace artiplan::articulated {

namespace {

[[noreturn]] void reject(const std::string& why) {
  throw std::invalid_argument("not an articulated-object problem: " + why);
}

std::string atom_text(const pddl::Atom& atom) {
  std::string text = "(" + atom.predicate;
  for (const pddl::Term& term : atom.arguments) text += " " + term.name;
  return text + ")";
}

// "d90" -> 90, "deg_270" -> 270; nothing when the name does not end in a number.
std::optional<long> degrees_in_name(const std::string& name) {
  std::size_t digits = name.size();
  while (digits > 0 && std::isdigit(static_cast<unsigned char>(name[digits - 1]))) --digits;
  if (digits == name.size() || name.size() - digits > 6) return std::nullopt;
  return std::stol(name.substr(digits));
}

bool declares(const pddl::Domain& domain, const char* predicate, std::size_t arity) {
  return std::any_of(domain.predicates.begin(), domain.predicates.end(), [&](const pddl::PredicateDeclaration& p) {
    return p.name == predicate && p.parameters.size() == arity;
  });
}

Model recognise_domain(const pddl::Domain& domain) {
  for (const char* predicate : {"connected", "angle-joint", "angle-before"})
    if (!declares(domain, predicate, 2)) reject("domain " + domain.name + " declares no binary predicate " + predicate);
  for (const char* action : {"increase-angle", "decrease-angle"})
    if (std::none_of(domain.actions.begin(), domain.actions.end(),
                     [&](const pddl::Action& a) { return a.name == action; }))
      reject("domain " + domain.name + " has no action " + action);
  return declares(domain, "affected", 3) ? Model::conditional : Model::basic;
}

// Names of the problem's objects, by role, with their indices.
struct Chain {
  std::vector<std::string> links;   // l0..ln
  std::vector<std::string> joints;  // j1..jn
  std::unordered_map<std::string, std::size_t> link_index, joint_index;
};

struct AngleCycle {
  int granularity_deg = 0;
  std::vector<std::string> names;  // names[k] is k·δ
  std::unordered_map<std::string, int> step;
};

AngleCycle read_angles(const std::vector<const pddl::Atom*>& before) {
  std::unordered_map<std::string, std::string> next;
  std::unordered_map<std::string, int> predecessors;
  for (const pddl::Atom* atom : before) {
    const std::string& from = atom->arguments[0].name;
    const std::string& to = atom->arguments[1].name;
    if (!next.emplace(from, to).second) reject("angle " + from + " has two successors in angle-before");
    if (++predecessors[to] > 1) reject("angle " + to + " has two predecessors in angle-before");
  }
  if (next.size() < 2) reject("angle-before must order at least two angles");
  std::string zero;
  for (const auto& [name, successor] : next)
    if (degrees_in_name(name) == 0L) zero = name;
  if (zero.empty()) reject("no angle object for 0 degrees in angle-before (expected a name such as d0)");

  AngleCycle cycle;
  std::string at = zero;
  do {
    cycle.step[at] = static_cast<int>(cycle.names.size());
    cycle.names.push_back(at);
    const auto it = next.find(at);
    if (it == next.end()) reject("angle-before must form one cycle through all angles; it stops at " + at);
    at = it->second;
    if (cycle.step.count(at) && at != zero) reject("angle-before cycles back to " + at + ", not to " + zero);
  } while (at != zero);
  if (cycle.names.size() != next.size()) reject("angle-before forms more than one cycle");
  const int per_turn = static_cast<int>(cycle.names.size());
  if (360 % per_turn != 0) reject(std::to_string(per_turn) + " angles do not divide 360 degrees evenly");
  cycle.granularity_deg = 360 / per_turn;
  for (int k = 0; k < per_turn; ++k)
    if (const auto degrees = degrees_in_name(cycle.names[k]); degrees && *degrees != long{k} * cycle.granularity_deg)
      reject("angle " + cycle.names[k] + " is " + std::to_string(k * cycle.granularity_deg) +
             " degrees by its place in the angle-before cycle");
  return cycle;
}

Chain read_chain(const std::vector<const pddl::Atom*>& connected, const std::vector<const pddl::Atom*>& affected) {
  std::unordered_map<std::string, std::vector<std::string>> links_of_joint, joints_of_link;
  std::vector<std::string> joint_order;
  for (const pddl::Atom* atom : connected) {
    const std::string& joint = atom->arguments[0].name;
    const std::string& link = atom->arguments[1].name;
    auto& links = links_of_joint[joint];
    if (links.empty()) joint_order.push_back(joint);
    if (std::find(links.begin(), links.end(), link) != links.end()) continue;  // a repeated fact
    links.push_back(link);
    joints_of_link[link].push_back(joint);
  }
  if (joint_order.empty()) reject("no connected facts");
  for (const auto& [joint, links] : links_of_joint)
    if (links.size() != 2) reject("joint " + joint + " connects " + std::to_string(links.size()) + " links, not 2");
  std::vector<std::string> ends;
  for (const auto& [link, joints] : joints_of_link) {
    if (joints.size() > 2) reject("link " + link + " has " + std::to_string(joints.size()) + " joints: not a chain");
    if (joints.size() == 1) ends.push_back(link);
  }
  if (ends.size() != 2) reject("the links do not form one open chain");
  std::sort(ends.begin(), ends.end());

  // The hidden link l0 is the end named l0; failing that, in the conditional model, the end whose joint turns
  // the others (it is the pivot of affected facts).
  std::string hidden;
  for (const std::string& end : ends)
    if (end == "l0") hidden = end;
  if (hidden.empty() && !affected.empty()) {
    for (const std::string& end : ends) {
      const std::string& joint = joints_of_link[end][0];
      if (std::any_of(affected.begin(), affected.end(),
                      [&](const pddl::Atom* a) { return a->arguments[2].name == joint; }))
        hidden = end;
    }
  }
  if (hidden.empty())
    reject("cannot tell which end of the chain (" + ends[0] + " or " + ends[1] + ") is the hidden link l0: name it l0");

  Chain chain;
  std::string link = hidden;
  std::string previous_joint;
  for (;;) {
    chain.link_index[link] = chain.links.size();
    chain.links.push_back(link);
    const auto& joints = joints_of_link[link];
    const auto next =
        std::find_if(joints.begin(), joints.end(), [&](const std::string& j) { return j != previous_joint; });
    if (next == joints.end()) break;
    const std::string& joint = *next;
    if (chain.joint_index.count(joint)) reject("the links form a cycle at joint " + joint);
    chain.joint_index[joint] = chain.joints.size();
    chain.joints.push_back(joint);
    const auto& pair = links_of_joint[joint];
    link = pair[0] == link ? pair[1] : pair[0];
    previous_joint = joint;
  }
  if (chain.joints.size() != links_of_joint.size()) reject("the joints do not form one chain");
  return chain;
}

// The faithful affected set: turning j_i (about either of its links) turns l_i..l_n, so it moves the angle of
// every joint j_k, k > i. Anything else would make some grounding unphysical.
void check_affected(const Chain& chain, const std::vector<const pddl::Atom*>& affected) {
  const std::size_t n = chain.joints.size();
  // seen[(k * (n + 1) + side) * n + i]: (affected j_{k+1} l_side j_{i+1}) is listed.
  std::vector<char> seen(n * (n + 1) * n, 0);
  for (const pddl::Atom* atom : affected) {
    const auto k = chain.joint_index.find(atom->arguments[0].name);
    const auto side = chain.link_index.find(atom->arguments[1].name);
    const auto i = chain.joint_index.find(atom->arguments[2].name);
    if (k == chain.joint_index.end() || side == chain.link_index.end() || i == chain.joint_index.end())
      reject(atom_text(*atom) + " names an object that is not a joint/link of the chain");
    const bool link_of_pivot = side->second == i->second || side->second == i->second + 1;
    if (!link_of_pivot || k->second <= i->second)
      reject(atom_text(*atom) + " is not physical: turning " + atom->arguments[2].name + " moves " +
             chain.links[i->second + 1] + ".." + chain.links.back() +
             " only, so it changes the angles of the joints after it, not " + atom->arguments[0].name);
    seen[(k->second * (n + 1) + side->second) * n + i->second] = 1;
  }
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t side = i; side <= i + 1; ++side)
      for (std::size_t k = i + 1; k < n; ++k)
        if (!seen[(k * (n + 1) + side) * n + i])
          reject("(affected " + chain.joints[k] + " " + chain.links[side] + " " + chain.joints[i] +
                 ") is missing: turning " + chain.joints[i] + " turns " + chain.joints[k] + " too");
}

// angle-joint values in steps (the model's own meaning), one per joint; `fallback` fills unlisted joints.
std::vector<int> read_joint_angles(const std::vector<const pddl::Atom*>& atoms, const Chain& chain,
                                   const AngleCycle& angles, const std::vector<int>* fallback, const char* where) {
  std::vector<int> values(chain.joints.size(), -1);
  for (const pddl::Atom* atom : atoms) {
    const auto angle = angles.step.find(atom->arguments[0].name);
    const auto joint = chain.joint_index.find(atom->arguments[1].name);
    if (angle == angles.step.end()) reject(atom_text(*atom) + " in the " + where + ": not an angle of angle-before");
    if (joint == chain.joint_index.end()) reject(atom_text(*atom) + " in the " + where + ": not a joint of the chain");
    int& value = values[joint->second];
    if (value >= 0 && value != angle->second)
      reject("the " + std::string(where) + " gives joint " + chain.joints[joint->second] + " two angles");
    value = angle->second;
  }
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (values[i] >= 0) continue;
    if (fallback == nullptr) reject("the initial state gives joint " + chain.joints[i] + " no angle-joint");
    values[i] = (*fallback)[i];
  }
  return values;
}

void collect_goal_atoms(const pddl::Condition& goal, std::vector<const pddl::Atom*>& atoms) {
  using Kind = pddl::Condition::Kind;
  if (goal.kind == Kind::conjunction) {
    for (const pddl::Condition& child : goal.children) collect_goal_atoms(child, atoms);
  } else if (goal.kind == Kind::atom && goal.atom.predicate == "angle-joint" && goal.atom.arguments.size() == 2) {
    atoms.push_back(&goal.atom);
  } else {
    reject("the goal must be a conjunction of angle-joint atoms");
  }
}

// Model values (steps) -> absolute orientations in degrees.
std::vector<double> to_absolute_degrees(Model model, const std::vector<int>& values, const AngleCycle& angles) {
  const int per_turn = static_cast<int>(angles.names.size());
  std::vector<double> absolute(values.size());
  int orientation = 0;
  for (std::size_t i = 0; i < values.size(); ++i) {
    orientation = model == Model::basic ? (orientation + values[i]) % per_turn : values[i];
    absolute[i] = orientation * angles.granularity_deg;
  }
  return absolute;
}

}  // namespace

DecodedProblem decode_problem(const pddl::Domain& domain, const pddl::Problem& problem) {
  const Model model = recognise_domain(domain);
  std::vector<const pddl::Atom*> connected, before, joint_angles, affected;
  for (const pddl::Atom& atom : problem.init) {
    const std::size_t arity = atom.arguments.size();
    if (atom.predicate == "connected" && arity == 2)
      connected.push_back(&atom);
    else if (atom.predicate == "angle-before" && arity == 2)
      before.push_back(&atom);
    else if (atom.predicate == "angle-joint" && arity == 2)
      joint_angles.push_back(&atom);
    else if (atom.predicate == "affected" && arity == 3 && model == Model::conditional)
      affected.push_back(&atom);
    else
      reject("unexpected initial fact " + atom_text(atom));
  }
  const AngleCycle angles = read_angles(before);
  const Chain chain = read_chain(connected, affected);
  if (model == Model::conditional) check_affected(chain, affected);

  const std::vector<int> initial = read_joint_angles(joint_angles, chain, angles, nullptr, "initial state");
  std::vector<const pddl::Atom*> goal_atoms;
  collect_goal_atoms(problem.goal, goal_atoms);
  const std::vector<int> goal = read_joint_angles(goal_atoms, chain, angles, &initial, "goal");

  DecodedProblem decoded;
  decoded.model = model;
  decoded.granularity_deg = angles.granularity_deg;
  decoded.joints = chain.joints.size();
  decoded.initial_absolute = to_absolute_degrees(model, initial, angles);
  decoded.goal_absolute = to_absolute_degrees(model, goal, angles);
  decoded.link_names = chain.links;
  decoded.joint_names = chain.joints;
  decoded.angle_names = angles.names;
  return decoded;
}

namespace {

std::string lower(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

std::unordered_map<std::string, std::size_t> index_names(const std::vector<std::string>& given, std::size_t count,
                                                         std::size_t first, const std::string& prefix, int scale = 1) {
  std::unordered_map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < count; ++i)
    index[given.empty() ? prefix + std::to_string((first + i) * scale) : lower(given[i])] = i;
  return index;
}

}  // namespace

std::vector<DecodedStep> decode_plan(const DecodedProblem& problem, const plan::Plan& plan) {
  const int delta = problem.granularity_deg;
  const int per_turn = steps_per_turn(delta);
  const std::size_t n = problem.joints;
  if (problem.initial_absolute.size() != n) throw std::invalid_argument("decoded problem has no initial configuration");
  const auto links = index_names(problem.link_names, n + 1, 0, "l");
  const auto joints = index_names(problem.joint_names, n, 1, "j");
  const auto angles = index_names(problem.angle_names, static_cast<std::size_t>(per_turn), 0, "d", delta);

  // Integer steps throughout, so that long plans accumulate no rounding.
  std::vector<int> absolute(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double steps = problem.initial_absolute[i] / delta;
    const long rounded = std::lround(steps);
    if (std::fabs(steps - rounded) > 1e-6)
      throw std::invalid_argument("initial orientation of link " + std::to_string(i + 1) + " is not a multiple of " +
                                  std::to_string(delta) + " degrees");
    absolute[i] = static_cast<int>(((rounded % per_turn) + per_turn) % per_turn);
  }
  // The value (angle-joint ? j_i) holds: the relative angle (basic) or l_i's orientation (conditional).
  auto model_value = [&](std::size_t i) {
    if (problem.model == Model::conditional) return absolute[i];
    return ((absolute[i] - (i == 0 ? 0 : absolute[i - 1])) % per_turn + per_turn) % per_turn;
  };

  std::vector<DecodedStep> steps;
  steps.reserve(plan.size());
  for (std::size_t s = 0; s < plan.size(); ++s) {
    const plan::PlanStep& call = plan[s];
    auto fail = [&](const std::string& why) {
      throw std::invalid_argument("plan step " + std::to_string(s + 1) + " " + call.str() + ": " + why);
    };
    const std::string name = lower(call.action);
    int direction = 0;
    if (name == "increase-angle")
      direction = +1;
    else if (name == "decrease-angle")
      direction = -1;
    else
      fail("not a rotation (expected increase-angle or decrease-angle)");
    if (call.arguments.size() != 5) fail("takes 5 arguments (?link1 ?link2 ?joint ?a1 ?a2)");
    std::vector<std::string> args;
    for (const std::string& a : call.arguments) args.push_back(lower(a));
    const auto link1 = links.find(args[0]), link2 = links.find(args[1]);
    const auto joint = joints.find(args[2]);
    const auto from = angles.find(args[3]), to = angles.find(args[4]);
    if (joint == joints.end()) fail(args[2] + " is not a joint of the object");
    if (link1 == links.end()) fail(args[0] + " is not a link of the object");
    if (link2 == links.end()) fail(args[1] + " is not a link of the object");
    if (from == angles.end()) fail(args[3] + " is not an angle of the problem");
    if (to == angles.end()) fail(args[4] + " is not an angle of the problem");
    const std::size_t i = joint->second;  // j_{i+1} joins l_i and l_{i+1}
    const bool joins = (link1->second == i && link2->second == i + 1) || (link1->second == i + 1 && link2->second == i);
    if (!joins) fail(args[0] + " and " + args[1] + " are not the two links of " + args[2]);
    const int current = model_value(i);
    if (static_cast<int>(from->second) != current)
      fail("the angle of " + args[2] + " is " + std::to_string(current * delta) + " degrees here, not " +
           std::to_string(from->second * delta));
    if (static_cast<int>(to->second) != ((current + direction) % per_turn + per_turn) % per_turn)
      fail(args[4] + " is not one step " + (direction > 0 ? "after " : "before ") + args[3]);

    for (std::size_t k = i; k < n; ++k) absolute[k] = ((absolute[k] + direction) % per_turn + per_turn) % per_turn;
    DecodedStep step;
    step.action = call;
    step.rotation = Rotation{i + 1, direction, static_cast<double>(delta)};
    step.absolute_after.resize(n);
    for (std::size_t k = 0; k < n; ++k) step.absolute_after[k] = absolute[k] * delta;
    steps.push_back(std::move(step));
  }
  return steps;
}

std::vector<double> decode_state(const DecodedProblem& problem, const std::vector<std::string>& atoms) {
  const int delta = problem.granularity_deg;
  const int per_turn = steps_per_turn(delta);
  const std::size_t n = problem.joints;
  const auto joints = index_names(problem.joint_names, n, 1, "j");
  const auto angles = index_names(problem.angle_names, static_cast<std::size_t>(per_turn), 0, "d", delta);
  std::vector<int> values(n, -1);
  const std::string prefix = "(angle-joint ";
  for (const std::string& atom : atoms) {
    const std::string text = lower(atom);
    if (text.compare(0, prefix.size(), prefix) != 0) continue;
    const std::size_t space = text.find(' ', prefix.size());
    const std::size_t close = text.find(')', prefix.size());
    if (space == std::string::npos || close == std::string::npos || close < space)
      throw std::invalid_argument("cannot read state atom " + atom);
    const auto angle = angles.find(text.substr(prefix.size(), space - prefix.size()));
    const auto joint = joints.find(text.substr(space + 1, close - space - 1));
    if (angle == angles.end() || joint == joints.end())
      throw std::invalid_argument("unknown angle or joint in " + atom);
    int& value = values[joint->second];
    if (value >= 0)
      throw std::invalid_argument("the state gives joint " + text.substr(space + 1, close - space - 1) + " two angles");
    value = static_cast<int>(angle->second);
  }
  std::vector<double> absolute(n);
  int orientation = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (values[i] < 0)
      throw std::invalid_argument("the state gives joint " +
                                  (problem.joint_names.empty() ? "j" + std::to_string(i + 1) : problem.joint_names[i]) +
                                  " no angle");
    orientation = problem.model == Model::basic ? (orientation + values[i]) % per_turn : values[i];
    absolute[i] = orientation * delta;
  }
  return absolute;
}

}  // namespace artiplan::articulated

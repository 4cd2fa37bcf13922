// The codec: the names of an encoded problem and what they mean, made once by the encoder.

#include "artiplan/articulated/codec.hpp"

#include <stdexcept>

namespace artiplan::articulated {

namespace {

int wrap(long long steps, int per_turn) {
  const long long r = steps % per_turn;
  return static_cast<int>(r < 0 ? r + per_turn : r);
}

pddl::Atom make_atom(const char* predicate, std::initializer_list<const std::string*> arguments) {
  pddl::Atom atom;
  atom.predicate = predicate;
  atom.arguments.reserve(arguments.size());
  for (const std::string* a : arguments) atom.arguments.push_back(pddl::Term{*a, {}});
  return atom;
}

}  // namespace

Codec::Codec(Model model, std::size_t joints, int granularity_deg) : model_(model), granularity_deg_(granularity_deg) {
  const int per_turn = articulated::steps_per_turn(granularity_deg);
  if (joints == 0) throw std::invalid_argument("an articulated object needs at least one joint");
  for (std::size_t i = 0; i <= joints; ++i) {
    link_names_.push_back("l" + std::to_string(i));
    link_index_.emplace(link_names_.back(), i);
  }
  for (std::size_t i = 1; i <= joints; ++i) {
    joint_names_.push_back("j" + std::to_string(i));
    joint_index_.emplace(joint_names_.back(), i - 1);
  }
  for (int k = 0; k < per_turn; ++k) {
    angle_names_.push_back(angle_object_name(k * granularity_deg));
    angle_index_.emplace(angle_names_.back(), k);
  }
}

const std::string& Codec::angle_name(int steps) const {
  return angle_names_[wrap(steps, steps_per_turn())];
}

std::vector<int> Codec::joint_values(const std::vector<int>& absolute_steps) const {
  std::vector<int> values(absolute_steps.size());
  long long upstream = 0;
  for (std::size_t i = 0; i < absolute_steps.size(); ++i) {
    const long long own = absolute_steps[i];
    values[i] = wrap(model_ == Model::basic ? own - upstream : own, steps_per_turn());
    upstream = own;
  }
  return values;
}

pddl::Atom Codec::value_atom(std::size_t joint, int value_steps) const {
  return make_atom("angle-joint", {&angle_name(value_steps), &joint_names_.at(joint)});
}

pddl::Problem Codec::problem(const std::string& name, const std::vector<int>& initial_absolute_steps,
                             const std::vector<int>& goal_absolute_steps) const {
  const std::size_t n = joints();
  if (initial_absolute_steps.size() != n || goal_absolute_steps.size() != n)
    throw std::invalid_argument("a configuration of " + std::to_string(n) + " links needs " + std::to_string(n) +
                                " orientations");
  pddl::Problem p;
  p.name = name;
  p.domain_name = model_ == Model::basic ? "articulated-basic" : "articulated-conditional";
  for (const std::string& l : link_names_) p.objects.push_back(pddl::TypedName{l, {"link"}, {}});
  for (const std::string& j : joint_names_) p.objects.push_back(pddl::TypedName{j, {"joint"}, {}});
  for (const std::string& a : angle_names_) p.objects.push_back(pddl::TypedName{a, {"angle"}, {}});
  for (std::size_t i = 0; i < n; ++i) {
    p.init.push_back(make_atom("connected", {&joint_names_[i], &link_names_[i]}));
    p.init.push_back(make_atom("connected", {&joint_names_[i], &link_names_[i + 1]}));
  }
  for (int k = 0; k < steps_per_turn(); ++k)
    p.init.push_back(make_atom("angle-before", {&angle_names_[k], &angle_name(k + 1)}));
  if (model_ == Model::conditional) {
    // Turning j_i turns l_i..l_n: every downstream joint's absolute angle moves with it, whichever of j_i's two
    // links the action names as ?link1, so both groundings are the same physical rotation.
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t side = i; side <= i + 1; ++side)
        for (std::size_t k = i + 1; k < n; ++k)
          p.init.push_back(make_atom("affected", {&joint_names_[k], &link_names_[side], &joint_names_[i]}));
  }
  const std::vector<int> initial = joint_values(initial_absolute_steps);
  for (std::size_t i = 0; i < n; ++i) p.init.push_back(value_atom(i, initial[i]));
  const std::vector<int> goal = joint_values(goal_absolute_steps);
  p.goal.kind = pddl::Condition::Kind::conjunction;
  for (std::size_t i = 0; i < n; ++i) {
    pddl::Condition c;
    c.kind = pddl::Condition::Kind::atom;
    c.atom = value_atom(i, goal[i]);
    p.goal.children.push_back(std::move(c));
  }
  return p;
}

DecodedProblem Codec::decoded(const std::vector<int>& initial_absolute_steps,
                              const std::vector<int>& goal_absolute_steps) const {
  DecodedProblem d;
  d.model = model_;
  d.granularity_deg = granularity_deg_;
  d.joints = joints();
  for (int k : initial_absolute_steps) d.initial_absolute.push_back(wrap(k, steps_per_turn()) * granularity_deg_);
  for (int k : goal_absolute_steps) d.goal_absolute.push_back(wrap(k, steps_per_turn()) * granularity_deg_);
  d.link_names = link_names_;
  d.joint_names = joint_names_;
  d.angle_names = angle_names_;
  return d;
}

std::optional<std::size_t> Codec::joint_index(std::string_view name) const {
  auto found = joint_index_.find(std::string(name));
  if (found == joint_index_.end()) return std::nullopt;
  return found->second;
}

std::optional<int> Codec::angle_steps(std::string_view name) const {
  auto found = angle_index_.find(std::string(name));
  if (found == angle_index_.end()) return std::nullopt;
  return found->second;
}

Codec::Binding Codec::bind(const task::Task& task) const {
  Binding b;
  b.codec_ = this;
  b.task_ = &task;
  b.value_fact_.assign(joints(), std::vector<std::optional<task::FactId>>(steps_per_turn()));
  b.is_value_fact_.assign(task.num_facts(), false);
  for (task::FactId f = 0; f < task.num_facts(); ++f) {
    const task::AtomView atom = task.atom(f);
    if (atom.predicate != "angle-joint" || atom.arguments.size() != 2) continue;
    const std::optional<int> value = angle_steps(atom.arguments[0]);
    const std::optional<std::size_t> joint = joint_index(atom.arguments[1]);
    if (!value || !joint) continue;
    b.value_fact_[*joint][*value] = f;
    b.value_facts_.push_back({f, *joint, *value});
    b.is_value_fact_[f] = true;
  }
  return b;
}

std::vector<task::FactId> Codec::Binding::facts(const std::vector<int>& absolute_steps) const {
  const std::vector<int> values = codec_->joint_values(absolute_steps);
  if (values.size() != codec_->joints())
    throw std::invalid_argument("a configuration of " + std::to_string(codec_->joints()) + " links needs as many " +
                                "orientations, not " + std::to_string(values.size()));
  std::vector<task::FactId> facts;
  for (std::size_t j = 0; j < values.size(); ++j) {
    const std::optional<task::FactId> f = value_fact_[j][values[j]];
    if (!f)
      throw std::invalid_argument("the task has no fact for " + codec_->joint_name(j) + " at " +
                                  std::to_string(values[j] * codec_->granularity_deg()) + " degrees");
    facts.push_back(*f);
  }
  return facts;
}

std::vector<task::FactId> Codec::Binding::initial_facts(const std::vector<int>& absolute_steps) const {
  std::vector<task::FactId> facts = this->facts(absolute_steps);
  for (task::FactId f : task_->initial_facts())
    if (!is_value_fact_[f]) facts.push_back(f);
  return facts;
}

std::vector<double> Codec::Binding::absolute_deg(const search::StateView& state) const {
  const std::size_t n = codec_->joints();
  std::vector<double> values(n, 0.0);
  for (const ValueFact& v : value_facts_)
    if (state.holds(v.fact)) values[v.joint] = v.value * codec_->granularity_deg();
  return codec_->model() == Model::basic ? to_absolute(values) : values;
}

std::optional<Rotation> Codec::Binding::rotation(task::OperatorId op) const {
  const task::OperatorView view = task_->op(op);
  int direction = 0;
  if (view.name == "increase-angle") direction = +1;
  if (view.name == "decrease-angle") direction = -1;
  if (direction == 0 || view.arguments.size() != 5) return std::nullopt;
  const std::optional<std::size_t> joint = codec_->joint_index(view.arguments[2]);
  if (!joint) return std::nullopt;
  return Rotation{*joint + 1, direction, static_cast<double>(codec_->granularity_deg())};
}

}  // namespace artiplan::articulated

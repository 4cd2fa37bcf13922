// PlanExecutor: the lifted semantics applied step by step to one current state.

#include <algorithm>

#include "artiplan/plan/validator.hpp"
#include "plan/derived_closure.hpp"
#include "plan/effect_collector.hpp"
#include "plan/evaluator.hpp"
#include "plan/ground_text.hpp"
#include "plan/validation_model.hpp"

namespace artiplan::plan {

using namespace detail;

struct PlanExecutor::Impl {
  ValidationModel task;
  bool ok = false;
  CompileError error;
  GroundAtomTable atoms;
  AtomSet state;
  std::vector<AtomId> derived_true;
  std::vector<ObjectId> binding;
  std::vector<std::uint32_t> key;
  CollectedEffects effects;
  double cost = 0;

  void reset() {
    state.clear();
    for (const auto& [predicate, arguments] : task.init) state.insert(atoms.intern(predicate, arguments));
    derived_true.clear();
    recompute_derived(task, atoms, state, derived_true, binding);
    cost = task.has_metric ? task.initial_total_cost : 0;
  }

  StepOutcome apply(const PlanStep& step);
  [[nodiscard]] std::string parameter_list(const CompiledAction& action) const;
};

namespace {

std::string type_text(const std::vector<std::string>& types) {
  if (types.empty()) return "object";
  if (types.size() == 1) return types[0];
  std::string text = "(either";
  for (const std::string& t : types) text += " " + t;
  return text + ")";
}

std::string plural(std::size_t n, const char* word) { return std::to_string(n) + " " + word + (n == 1 ? "" : "s"); }

}  // namespace

std::string PlanExecutor::Impl::parameter_list(const CompiledAction& action) const {
  std::string text = "(";
  for (std::size_t i = 0; i < action.parameters.size(); ++i) {
    if (i > 0) text += " ";
    text += action.parameters[i].name + " - " + type_text(action.parameters[i].types);
  }
  return text + ")";
}

PlanExecutor::StepOutcome PlanExecutor::Impl::apply(const PlanStep& step) {
  StepOutcome outcome;
  const auto fail = [&](Failure kind, std::string reason) {
    outcome.failure = kind;
    outcome.reason = std::move(reason);
    return outcome;
  };
  const auto found = task.action_ids.find(step.action);
  if (found == task.action_ids.end()) return fail(Failure::unknown_action, "unknown action " + step.action);
  const CompiledAction& action = task.actions[found->second];
  if (step.arguments.size() != action.parameters.size())
    return fail(Failure::wrong_arity, action.name + " takes " + plural(action.parameters.size(), "argument") + " " +
                                          parameter_list(action) + ", not " + std::to_string(step.arguments.size()));
  for (std::size_t i = 0; i < step.arguments.size(); ++i) {
    const std::optional<ObjectId> object = task.objects->find(step.arguments[i]);
    const std::string position = "argument " + std::to_string(i + 1) + " (" + action.parameters[i].name + ")";
    if (!object) return fail(Failure::unknown_object, position + ": unknown object " + step.arguments[i]);
    if (!task.objects->has_type(*object, action.parameters[i].types))
      return fail(Failure::wrong_type, position + ": " + step.arguments[i] + " is of type " +
                                           task.objects->declared_type(*object) + ", not " +
                                           type_text(action.parameters[i].types));
    binding[i] = *object;
  }

  Evaluator evaluator(atoms, state, binding);
  if (!evaluator.holds(action.precondition)) {
    GroundPrinter printer(task, action.slot_names, binding, action.parameters.size());
    const GroundPrinter::Explanation why = printer.explain(action.precondition, evaluator);
    outcome.failed_condition = why.condition;
    return fail(Failure::precondition_false, "precondition " + why.condition + " is false" +
                                                 (why.binding.empty() ? "" : " (for " + why.binding + ")"));
  }

  effects.clear();
  collect_effects(task, action.effect, evaluator, atoms, effects);
  if (task.has_metric && effects.cost_undefined) {
    std::string fluent = "(" + task.function_names[effects.undefined_fluent.predicate];
    for (ObjectId o : effects.undefined_arguments) fluent += " " + task.objects->name(o);
    fluent += ")";
    outcome.failed_condition = fluent;
    return fail(Failure::undefined_fluent, "the action's cost uses " + fluent + ", which the problem does not define");
  }
  // Deletes before adds: an atom both deleted and added stays true.
  for (AtomId id : effects.deletes) state.erase(id);
  for (AtomId id : effects.adds) state.insert(id);
  recompute_derived(task, atoms, state, derived_true, binding);
  cost += task.has_metric ? effects.cost : 1;
  return outcome;
}

PlanExecutor::PlanExecutor(const pddl::Domain& domain, const pddl::Problem& problem)
    : impl_(std::make_unique<Impl>()) {
  impl_->ok = compile_validation_model(domain, problem, impl_->task, impl_->error);
  if (!impl_->ok) return;
  impl_->binding.assign(std::max<std::size_t>(impl_->task.max_slots, 1), 0);
  impl_->reset();
}

PlanExecutor::~PlanExecutor() = default;
PlanExecutor::PlanExecutor(PlanExecutor&&) noexcept = default;
PlanExecutor& PlanExecutor::operator=(PlanExecutor&&) noexcept = default;

bool PlanExecutor::ok() const { return impl_->ok; }
Failure PlanExecutor::error_kind() const {
  if (impl_->ok) return Failure::none;
  return impl_->error.unsupported ? Failure::unsupported : Failure::invalid_task;
}
const std::string& PlanExecutor::error() const { return impl_->error.message; }

PlanExecutor::StepOutcome PlanExecutor::apply(const PlanStep& step) {
  if (!impl_->ok) {
    StepOutcome outcome;
    outcome.failure = error_kind();
    outcome.reason = impl_->error.message;
    return outcome;
  }
  return impl_->apply(step);
}

bool PlanExecutor::goal_holds(std::string* failed_condition, std::string* binding) const {
  if (!impl_->ok) return false;
  Impl& impl = *impl_;
  Evaluator evaluator(impl.atoms, impl.state, impl.binding);
  if (evaluator.holds(impl.task.goal)) return true;
  if (failed_condition != nullptr || binding != nullptr) {
    GroundPrinter printer(impl.task, impl.task.goal_slot_names, impl.binding, 0);
    GroundPrinter::Explanation why = printer.explain(impl.task.goal, evaluator);
    if (failed_condition != nullptr) *failed_condition = std::move(why.condition);
    if (binding != nullptr) *binding = std::move(why.binding);
  }
  return false;
}

StateSnapshot PlanExecutor::state() const {
  StateSnapshot snapshot;
  if (!impl_->ok) return snapshot;
  const Impl& impl = *impl_;
  impl.state.for_each([&](AtomId id) {
    std::string text = atom_text(impl.task, impl.atoms, id);
    (impl.task.predicates[impl.atoms.predicate(id)].derived ? snapshot.derived : snapshot.atoms)
        .push_back(std::move(text));
  });
  std::sort(snapshot.atoms.begin(), snapshot.atoms.end());
  std::sort(snapshot.derived.begin(), snapshot.derived.end());
  return snapshot;
}

double PlanExecutor::cost() const { return impl_->cost; }
bool PlanExecutor::has_metric() const { return impl_->ok && impl_->task.has_metric; }

void PlanExecutor::reset() {
  if (impl_->ok) impl_->reset();
}

}  // namespace artiplan::plan

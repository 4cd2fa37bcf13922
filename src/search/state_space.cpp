#include "artiplan/search/state_space.hpp"

#include <algorithm>

#include "search/compiled_task.hpp"
#include "search/state_registry.hpp"
#include "search/successor_generator.hpp"
#include "search/transition.hpp"

namespace artiplan::search {

struct StateSpace::Impl {
  explicit Impl(const task::Task& task)
      : compiled(task),
        generator(compiled),
        transition(compiled),
        registry(compiled.layout.words()),
        scratch(compiled.layout.words()) {}
  detail::CompiledTask compiled;
  detail::SuccessorGenerator generator;
  detail::Transition transition;
  detail::StateRegistry registry;
  std::vector<detail::Word> scratch;
};

StateSpace::StateSpace(const task::Task& task) : impl_(std::make_unique<Impl>(task)) {}
StateSpace::~StateSpace() = default;

StateSpace::StateId StateSpace::initial_state() {
  impl_->transition.initial_state(impl_->scratch.data());
  return impl_->registry.insert(impl_->scratch.data()).first;
}

void StateSpace::applicable_operators(StateId state, std::vector<task::OperatorId>& out) const {
  impl_->generator.applicable(impl_->registry.get(state), out);
}

StateSpace::StateId StateSpace::successor(StateId state, task::OperatorId op) {
  impl_->transition.apply(impl_->registry.get(state), op, impl_->scratch.data());
  return impl_->registry.insert(impl_->scratch.data()).first;
}

std::vector<task::FactId> StateSpace::true_facts(StateId state) const {
  const detail::CompiledTask& t = impl_->compiled;
  const detail::Word* s = impl_->registry.get(state);
  std::vector<task::FactId> facts;
  for (std::uint32_t v = 0; v < t.domain_size.size(); ++v) {
    const std::uint32_t value = t.layout.get(s, v);
    const task::Variable& var = t.task.variable(v);
    if (value < var.facts.size()) facts.push_back(var.facts[value]);
  }
  std::sort(facts.begin(), facts.end());
  return facts;
}

bool StateSpace::is_goal(StateId state) const {
  return impl_->compiled.is_goal(impl_->registry.get(state));
}

std::size_t StateSpace::num_states() const {
  return impl_->registry.size();
}

}  // namespace artiplan::search

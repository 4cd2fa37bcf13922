#include "plan/effect_collector.hpp"

namespace artiplan::plan::detail {

void collect_effects(const ValidationModel& task, const EffNode& effect, Evaluator& evaluator, GroundAtomTable& atoms,
                     CollectedEffects& out) {
  using K = EffNode::Kind;
  switch (effect.kind) {
    case K::add:
      out.adds.push_back(atoms.intern(effect.atom.predicate, evaluator.arguments(effect.atom)));
      break;
    case K::del:
      // An atom never interned was never true: deleting it changes nothing.
      if (const AtomId id = evaluator.find(effect.atom); id != no_atom) out.deletes.push_back(id);
      break;
    case K::conjunction:
      for (const EffNode& child : effect.children) collect_effects(task, child, evaluator, atoms, out);
      break;
    case K::forall:
    case K::when:
      evaluator.enumerate(effect.quantifier, [&] {
        collect_effects(task, effect.children[0], evaluator, atoms, out);
        return true;
      });
      break;
    case K::increase: {
      if (effect.value.is_number) {
        out.cost += effect.value.number;
        break;
      }
      const std::vector<std::uint32_t>& arguments = evaluator.arguments(effect.value.function);
      const AtomId id = task.fluents.find(effect.value.function.predicate, arguments);
      if (id == no_atom) {
        if (!out.cost_undefined) {
          out.cost_undefined = true;
          out.undefined_fluent = effect.value.function;
          out.undefined_arguments = arguments;
        }
      } else {
        out.cost += task.fluent_values[id];
      }
      break;
    }
  }
}

}  // namespace artiplan::plan::detail

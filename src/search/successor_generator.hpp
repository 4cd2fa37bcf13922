#pragma once
// Finds the applicable operators of a state without scanning them all: a decision tree over the variables of
// the operators' equality preconditions (as in Fast Downward). Each node tests one variable; operators that
// need a value follow that value's branch, the others follow the "don't care" branch. Inequality
// preconditions (X != a) are checked on the few operators the tree returns.

#include <cstdint>
#include <vector>

#include "search/compiled_task.hpp"

namespace artiplan::search::detail {

class SuccessorGenerator {
 public:
  explicit SuccessorGenerator(const CompiledTask& task);
  /// Appends the applicable operators to `out` (cleared first), in increasing id order.
  void applicable(const Word* state, std::vector<std::uint32_t>& out) const;
  [[nodiscard]] std::size_t memory_bytes() const;

 private:
  static constexpr std::uint32_t none = 0xFFFFFFFFU;
  struct Node {
    std::uint32_t var = none;    // none: a leaf (only immediate operators)
    std::uint32_t children = 0;  // into children_: domain_size[var] entries (none: no operator)
    std::uint32_t dont_care = none;
    std::uint32_t ops_begin = 0, ops_end = 0;  // into ops_: operators with no precondition left
  };
  struct Pending {
    std::uint32_t op;
    std::uint32_t position;  // next equality precondition to test
  };
  std::uint32_t build(std::vector<Pending>& ops);

  const CompiledTask& task_;
  std::vector<Node> nodes_;
  std::vector<std::uint32_t> children_;
  std::vector<std::uint32_t> ops_;
  std::vector<std::vector<Condition>> sorted_pre_;  // per operator: equalities by variable (build time only)
  std::uint32_t root_ = none;
  mutable std::vector<std::uint32_t> stack_;
};

}  // namespace artiplan::search::detail

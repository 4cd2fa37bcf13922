#include "search/successor_generator.hpp"

#include <algorithm>

namespace artiplan::search::detail {

SuccessorGenerator::SuccessorGenerator(const CompiledTask& task) : task_(task) {
  sorted_pre_.resize(task.operators.size());
  std::vector<Pending> all;
  for (std::uint32_t o = 0; o < task.operators.size(); ++o) {
    const CompiledOperator& op = task.operators[o];
    if (!op.satisfiable) continue;
    for (std::uint32_t i = op.precondition.begin; i < op.inequality.begin; ++i)
      sorted_pre_[o].push_back(task.conditions[i]);
    std::sort(sorted_pre_[o].begin(), sorted_pre_[o].end(),
              [](const Condition& a, const Condition& b) { return a.var < b.var; });
    all.push_back({o, 0});
  }
  root_ = build(all);
  sorted_pre_.clear();
  sorted_pre_.shrink_to_fit();
}

std::uint32_t SuccessorGenerator::build(std::vector<Pending>& ops) {
  if (ops.empty()) return none;
  const std::uint32_t index = static_cast<std::uint32_t>(nodes_.size());
  nodes_.emplace_back();
  std::uint32_t var = none;
  for (const Pending& p : ops)
    if (p.position < sorted_pre_[p.op].size()) var = std::min(var, sorted_pre_[p.op][p.position].var);
  std::vector<Pending> dont_care;
  std::vector<std::vector<Pending>> by_value;
  if (var != none) by_value.resize(task_.domain_size[var]);
  std::uint32_t ops_begin = static_cast<std::uint32_t>(ops_.size());
  for (const Pending& p : ops) {
    if (p.position == sorted_pre_[p.op].size()) {
      ops_.push_back(p.op);
    } else if (sorted_pre_[p.op][p.position].var == var) {
      by_value[sorted_pre_[p.op][p.position].value].push_back({p.op, p.position + 1});
    } else {
      dont_care.push_back(p);
    }
  }
  std::uint32_t ops_end = static_cast<std::uint32_t>(ops_.size());
  ops.clear();
  ops.shrink_to_fit();
  std::uint32_t children = static_cast<std::uint32_t>(children_.size());
  if (var != none) children_.resize(children_.size() + by_value.size(), none);
  for (std::size_t v = 0; v < by_value.size(); ++v) {
    const std::uint32_t child = build(by_value[v]);
    children_[children + v] = child;
  }
  const std::uint32_t dc = build(dont_care);
  Node& node = nodes_[index];
  node.var = var;
  node.children = children;
  node.dont_care = dc;
  node.ops_begin = ops_begin;
  node.ops_end = ops_end;
  return index;
}

void SuccessorGenerator::applicable(const Word* state, std::vector<std::uint32_t>& out) const {
  out.clear();
  if (root_ == none) return;
  stack_.clear();
  stack_.push_back(root_);
  while (!stack_.empty()) {
    const Node& node = nodes_[stack_.back()];
    stack_.pop_back();
    for (std::uint32_t i = node.ops_begin; i < node.ops_end; ++i) {
      const CompiledOperator& op = task_.operators[ops_[i]];
      if (op.inequality.empty() || task_.satisfied(state, op.inequality)) out.push_back(ops_[i]);
    }
    if (node.dont_care != none) stack_.push_back(node.dont_care);
    if (node.var != none) {
      const std::uint32_t child = children_[node.children + task_.layout.get(state, node.var)];
      if (child != none) stack_.push_back(child);
    }
  }
  std::sort(out.begin(), out.end());
}

std::size_t SuccessorGenerator::memory_bytes() const {
  return nodes_.capacity() * sizeof(Node) + children_.capacity() * 4 + ops_.capacity() * 4;
}

}  // namespace artiplan::search::detail

#include "search/novelty.hpp"

namespace artiplan::search::detail {

NoveltyTable::NoveltyTable(const CompiledTask& task, int max_width, std::size_t pair_budget_bytes)
    : task_(task), max_width_(max_width), pair_budget_bytes_(pair_budget_bytes) {}

NoveltyTable::Tables& NoveltyTable::tables(std::uint64_t partition) {
  if (last_ != nullptr && partition == last_key_) return *last_;
  auto [it, inserted] = partitions_.try_emplace(partition);
  if (inserted) {
    const std::size_t n = task_.num_atoms;
    it->second.atoms.assign((n + 63) / 64, 0);
    bytes_ += it->second.atoms.size() * 8 + 64;
    if (max_width_ >= 2) {
      const std::size_t pair_words = (n * (n - 1) / 2 + 63) / 64 + 1;
      if (bytes_ + pair_words * 8 <= pair_budget_bytes_) {
        it->second.pairs.assign(pair_words, 0);
        bytes_ += pair_words * 8;
      }
    }
  }
  last_key_ = partition;
  last_ = &it->second;
  return it->second;
}

void NoveltyTable::changed_variables(const CompiledTask& task, const Word* parent, const Word* state,
                                     std::vector<std::uint32_t>& out) {
  out.clear();
  const auto vars = static_cast<std::uint32_t>(task.domain_size.size());
  for (std::uint32_t v = 0; v < vars; ++v)
    if (task.layout.get(parent, v) != task.layout.get(state, v)) out.push_back(v);
}

int NoveltyTable::evaluate(std::uint64_t partition, const Word* state, const std::vector<std::uint32_t>* changed) {
  Tables& t = tables(partition);
  const std::size_t num_vars = task_.domain_size.size();
  atoms_.resize(num_vars);
  for (std::uint32_t v = 0; v < num_vars; ++v) atoms_[v] = task_.atom_offset[v] + task_.layout.get(state, v);
  bool new_atom = false;
  if (changed != nullptr) {
    for (std::uint32_t v : *changed) new_atom = test_and_set(t.atoms, atoms_[v]) || new_atom;
  } else {
    for (std::uint32_t a : atoms_) new_atom = test_and_set(t.atoms, a) || new_atom;
  }
  if (max_width_ < 2 || t.pairs.empty()) return new_atom ? 1 : 3;
  bool new_pair = false;
  if (changed != nullptr) {
    for (std::uint32_t v : *changed)
      for (std::uint32_t w = 0; w < num_vars; ++w)
        if (w != v) new_pair = test_and_set(t.pairs, pair_index(atoms_[v], atoms_[w])) || new_pair;
  } else {
    for (std::uint32_t v = 1; v < num_vars; ++v)
      for (std::uint32_t w = 0; w < v; ++w)
        new_pair = test_and_set(t.pairs, pair_index(atoms_[v], atoms_[w])) || new_pair;
  }
  return new_atom ? 1 : (new_pair ? 2 : 3);
}

}  // namespace artiplan::search::detail

#pragma once
// Novelty (Lipovetzky & Geffner): a state has novelty 1 if it makes some atom true for the first time, 2 if
// some pair of atoms, else 3 (meaning "more than 2"). Tables are kept per partition (a key such as the goal
// count), allocated when the partition is first seen. Atoms are FDR atoms (variable, value).

#include <cstdint>
#include <map>
#include <vector>

#include "search/compiled_task.hpp"

namespace artiplan::search::detail {

class NoveltyTable {
 public:
  /// `max_width` 1 or 2. Width 2 needs num_atoms²/2 bits per partition: when that exceeds
  /// `pair_budget_bytes` in total, pairs are no longer tracked and such states get novelty 3.
  NoveltyTable(const CompiledTask& task, int max_width, std::size_t pair_budget_bytes = 256U << 20);

  /// The novelty of `state` in `partition` (1, 2 or 3); records its atoms and pairs.
  /// `changed` (optional) lists the variables whose values differ from a parent that was evaluated in the
  /// same partition: then only pairs touching them can be new, which makes width 2 cheap.
  int evaluate(std::uint64_t partition, const Word* state, const std::vector<std::uint32_t>* changed = nullptr);
  [[nodiscard]] std::size_t memory_bytes() const { return bytes_; }

  /// The variables whose values differ between `parent` and `state`, for evaluate()'s `changed`.
  static void changed_variables(const CompiledTask& task, const Word* parent, const Word* state,
                                std::vector<std::uint32_t>& out);

 private:
  struct Tables {
    std::vector<std::uint64_t> atoms;
    std::vector<std::uint64_t> pairs;  // empty when over budget
  };
  Tables& tables(std::uint64_t partition);
  static bool test_and_set(std::vector<std::uint64_t>& bits, std::size_t i) {
    const std::uint64_t bit = std::uint64_t{1} << (i & 63);
    std::uint64_t& word = bits[i >> 6];
    const bool seen = (word & bit) != 0;
    word |= bit;
    return !seen;
  }
  [[nodiscard]] std::size_t pair_index(std::uint32_t a, std::uint32_t b) const {
    if (a > b) std::swap(a, b);
    return static_cast<std::size_t>(b) * (b - 1) / 2 + a;  // a < b
  }

  const CompiledTask& task_;
  int max_width_;
  std::size_t pair_budget_bytes_;
  std::size_t bytes_ = 0;
  std::map<std::uint64_t, Tables> partitions_;  // std::map: stable references, deterministic
  std::uint64_t last_key_ = ~std::uint64_t{0};
  Tables* last_ = nullptr;
  std::vector<std::uint32_t> atoms_;  // scratch: the state's atoms
};

}  // namespace artiplan::search::detail

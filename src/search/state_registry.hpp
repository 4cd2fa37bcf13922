#pragma once
// Interns packed states: one contiguous pool of words, an open-addressing hash set of state ids over it.
// A state is referred to by its id everywhere else; nothing points into the pool for long (it may move).

#include <cstdint>
#include <utility>
#include <vector>

#include "search/state_layout.hpp"

namespace artiplan::search::detail {

using StateId = std::uint32_t;
constexpr StateId no_state = 0xFFFFFFFFU;

class StateRegistry {
 public:
  explicit StateRegistry(std::uint32_t words_per_state);

  /// The id of `state` and whether it was new. `state` must not point into this registry's pool.
  std::pair<StateId, bool> insert(const Word* state);
  /// The id of `state`, or no_state.
  [[nodiscard]] StateId find(const Word* state) const;
  [[nodiscard]] const Word* get(StateId id) const { return pool_.data() + static_cast<std::size_t>(id) * words_; }
  [[nodiscard]] std::uint32_t size() const { return size_; }
  [[nodiscard]] std::uint32_t words() const { return words_; }
  [[nodiscard]] std::size_t memory_bytes() const { return pool_.capacity() * sizeof(Word) + table_.capacity() * 4; }

 private:
  [[nodiscard]] std::uint64_t hash(const Word* state) const;
  [[nodiscard]] bool equal(StateId id, const Word* state) const;
  void grow();

  std::uint32_t words_;
  std::vector<Word> pool_;
  std::vector<StateId> table_;  // no_state marks an empty slot; size is a power of two
  std::uint32_t size_ = 0;
};

}  // namespace artiplan::search::detail

#include "search/state_registry.hpp"

#include <cstring>
#include <stdexcept>

namespace artiplan::search::detail {

namespace {
std::uint64_t mix(std::uint64_t x) {  // a 64-bit finaliser (xor-shift-multiply)
  x ^= x >> 33;
  x *= 0xff51afd7ed558ccdULL;
  x ^= x >> 33;
  x *= 0xc4ceb9fe1a85ec53ULL;
  x ^= x >> 33;
  return x;
}
}  // namespace

StateRegistry::StateRegistry(std::uint32_t words_per_state) : words_(words_per_state), table_(1024, no_state) {}

std::uint64_t StateRegistry::hash(const Word* state) const {
  std::uint64_t h = 0x9e3779b97f4a7c15ULL;
  for (std::uint32_t i = 0; i < words_; ++i) h = mix(h ^ state[i]) + i;
  return h;
}

bool StateRegistry::equal(StateId id, const Word* state) const {
  return std::memcmp(get(id), state, words_ * sizeof(Word)) == 0;
}

StateId StateRegistry::find(const Word* state) const {
  const std::size_t mask = table_.size() - 1;
  for (std::size_t slot = hash(state) & mask;; slot = (slot + 1) & mask) {
    const StateId id = table_[slot];
    if (id == no_state) return no_state;
    if (equal(id, state)) return id;
  }
}

std::pair<StateId, bool> StateRegistry::insert(const Word* state) {
  if ((static_cast<std::size_t>(size_) + 1) * 10 > table_.size() * 7) grow();
  const std::size_t mask = table_.size() - 1;
  std::size_t slot = hash(state) & mask;
  for (;; slot = (slot + 1) & mask) {
    const StateId id = table_[slot];
    if (id == no_state) break;
    if (equal(id, state)) return {id, false};
  }
  if (size_ == no_state - 1) throw std::length_error("state registry full (2^32 states)");
  pool_.insert(pool_.end(), state, state + words_);
  table_[slot] = size_;
  return {size_++, true};
}

void StateRegistry::grow() {
  std::vector<StateId> bigger(table_.size() * 2, no_state);
  const std::size_t mask = bigger.size() - 1;
  for (StateId id = 0; id < size_; ++id) {
    std::size_t slot = hash(get(id)) & mask;
    while (bigger[slot] != no_state) slot = (slot + 1) & mask;
    bigger[slot] = id;
  }
  table_.swap(bigger);
}

}  // namespace artiplan::search::detail

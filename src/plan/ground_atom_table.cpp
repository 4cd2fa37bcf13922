#include "plan/ground_atom_table.hpp"

#include <algorithm>

namespace artiplan::plan::detail {

GroundAtomTable::GroundAtomTable() : offsets_{0}, slots_(64, no_atom) {}

std::uint64_t GroundAtomTable::hash(std::uint32_t predicate, std::span<const std::uint32_t> arguments) {
  // FNV-style mixing of 32-bit words, finished with a multiplicative spread (slots use the high bits).
  std::uint64_t h = 0xcbf29ce484222325ULL ^ predicate;
  for (std::uint32_t a : arguments) h = (h ^ a) * 0x100000001b3ULL + 0x9e3779b97f4a7c15ULL;
  return h * 0x9e3779b97f4a7c15ULL;
}

bool GroundAtomTable::equals(AtomId id, std::uint32_t predicate, std::span<const std::uint32_t> arguments) const {
  if (data_[offsets_[id]] != predicate) return false;
  const std::span<const std::uint32_t> stored = this->arguments(id);
  return std::equal(stored.begin(), stored.end(), arguments.begin(), arguments.end());
}

AtomId GroundAtomTable::find(std::uint32_t predicate, std::span<const std::uint32_t> arguments) const {
  const std::size_t mask = slots_.size() - 1;
  for (std::size_t i = static_cast<std::size_t>(hash(predicate, arguments) >> 32) & mask;; i = (i + 1) & mask) {
    const AtomId id = slots_[i];
    if (id == no_atom) return no_atom;
    if (equals(id, predicate, arguments)) return id;
  }
}

AtomId GroundAtomTable::intern(std::uint32_t predicate, std::span<const std::uint32_t> arguments) {
  if (const AtomId existing = find(predicate, arguments); existing != no_atom) return existing;
  if ((size() + 1) * 2 > slots_.size()) grow();
  const auto id = static_cast<AtomId>(size());
  data_.push_back(predicate);
  data_.insert(data_.end(), arguments.begin(), arguments.end());
  offsets_.push_back(static_cast<std::uint32_t>(data_.size()));
  const std::size_t mask = slots_.size() - 1;
  std::size_t i = static_cast<std::size_t>(hash(predicate, arguments) >> 32) & mask;
  while (slots_[i] != no_atom) i = (i + 1) & mask;
  slots_[i] = id;
  return id;
}

void GroundAtomTable::grow() {
  std::vector<AtomId> bigger(slots_.size() * 2, no_atom);
  const std::size_t mask = bigger.size() - 1;
  for (AtomId id = 0; id < size(); ++id) {
    std::size_t i = static_cast<std::size_t>(hash(predicate(id), arguments(id)) >> 32) & mask;
    while (bigger[i] != no_atom) i = (i + 1) & mask;
    bigger[i] = id;
  }
  slots_ = std::move(bigger);
}

}  // namespace artiplan::plan::detail

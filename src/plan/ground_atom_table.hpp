#pragma once
// Interned ground atoms: each distinct (predicate, arguments) tuple gets a dense id. Lookups take a span,
// so evaluating a condition never allocates.

#include <cstdint>
#include <span>
#include <vector>

namespace artiplan::plan::detail {

using AtomId = std::uint32_t;
inline constexpr AtomId no_atom = UINT32_MAX;

class GroundAtomTable {
 public:
  GroundAtomTable();

  /// The id of (predicate args...), or no_atom when it was never interned.
  [[nodiscard]] AtomId find(std::uint32_t predicate, std::span<const std::uint32_t> arguments) const;
  AtomId intern(std::uint32_t predicate, std::span<const std::uint32_t> arguments);

  [[nodiscard]] std::uint32_t predicate(AtomId id) const { return data_[offsets_[id]]; }
  [[nodiscard]] std::span<const std::uint32_t> arguments(AtomId id) const {
    return {data_.data() + offsets_[id] + 1, data_.data() + offsets_[id + 1]};
  }
  [[nodiscard]] std::size_t size() const { return offsets_.size() - 1; }

 private:
  [[nodiscard]] static std::uint64_t hash(std::uint32_t predicate, std::span<const std::uint32_t> arguments);
  [[nodiscard]] bool equals(AtomId id, std::uint32_t predicate, std::span<const std::uint32_t> arguments) const;
  void grow();

  std::vector<std::uint32_t> data_;     // predicate, arguments..., atom after atom
  std::vector<std::uint32_t> offsets_;  // start of each atom in data_, plus the end
  std::vector<AtomId> slots_;           // open addressing (linear probing), size a power of two
};

/// A set of atoms as a bit per atom id; grows with the table.
class AtomSet {
 public:
  [[nodiscard]] bool contains(AtomId id) const {
    return id / 64 < words_.size() && ((words_[id / 64] >> (id % 64)) & 1U) != 0;
  }
  void insert(AtomId id) {
    if (id / 64 >= words_.size()) words_.resize(id / 64 + 1, 0);
    words_[id / 64] |= std::uint64_t{1} << (id % 64);
  }
  void erase(AtomId id) {
    if (id / 64 < words_.size()) words_[id / 64] &= ~(std::uint64_t{1} << (id % 64));
  }
  void clear() { words_.assign(words_.size(), 0); }
  /// Every member, in increasing id order.
  template <typename F>
  void for_each(F&& f) const {
    for (std::size_t w = 0; w < words_.size(); ++w)
      for (std::uint64_t bits = words_[w]; bits != 0; bits &= bits - 1)
        f(static_cast<AtomId>(w * 64 + static_cast<std::size_t>(__builtin_ctzll(bits))));
  }

 private:
  std::vector<std::uint64_t> words_;
};

}  // namespace artiplan::plan::detail

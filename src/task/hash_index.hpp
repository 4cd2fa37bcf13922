#pragma once
// A multimap from 64-bit hashes to dense 32-bit ids in one open-addressing array: the caller keeps the
// items, hashes them, and compares the candidates an equal hash brings back. No allocation per item.

#include <cstdint>
#include <vector>

namespace artiplan::task::detail {

class HashIndex {
 public:
  /// Calls `visit(id)` for every id stored under `hash` until it returns true; returns whether one did.
  template <typename Visit>
  bool find(std::uint64_t hash, Visit&& visit) const {
    if (slots_.empty()) return false;
    for (std::size_t slot = spread(hash) & mask_;; slot = (slot + 1) & mask_) {
      const Slot& s = slots_[slot];
      if (s.id == empty) return false;
      if (s.hash == hash && visit(s.id)) return true;
    }
  }

  void insert(std::uint64_t hash, std::uint32_t id) {
    if ((size_ + 1) * 2 > slots_.size()) grow();
    place(hash, id);
    ++size_;
  }

  [[nodiscard]] std::size_t size() const { return size_; }

 private:
  static constexpr std::uint32_t empty = UINT32_MAX;
  struct Slot {
    std::uint64_t hash = 0;
    std::uint32_t id = empty;
  };
  // Callers' hashes may be weak in the low bits that pick the slot: mix every bit into them.
  static std::size_t spread(std::uint64_t h) {
    h = (h ^ (h >> 30)) * 0xbf58476d1ce4e5b9ULL;
    h = (h ^ (h >> 27)) * 0x94d049bb133111ebULL;
    return static_cast<std::size_t>(h ^ (h >> 31));
  }
  void place(std::uint64_t hash, std::uint32_t id) {
    std::size_t slot = spread(hash) & mask_;
    while (slots_[slot].id != empty) slot = (slot + 1) & mask_;
    slots_[slot] = Slot{hash, id};
  }
  void grow() {
    std::vector<Slot> old = std::move(slots_);
    slots_.assign(old.empty() ? 1024 : old.size() * 2, Slot{});
    mask_ = slots_.size() - 1;
    for (const Slot& s : old)
      if (s.id != empty) place(s.hash, s.id);
  }

  std::vector<Slot> slots_;
  std::size_t mask_ = 0;
  std::size_t size_ = 0;
};

}  // namespace artiplan::task::detail

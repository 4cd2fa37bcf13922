#pragma once
// Interned ground atoms: (predicate, object arguments) -> dense id, in one flat argument array with an
// open-addressing hash table. Ids are handed out in insertion order, which the fixpoint uses as its queue.

#include <cstdint>
#include <span>
#include <utility>
#include <vector>

namespace artiplan::task::detail {

class AtomTable {
 public:
  static constexpr std::uint32_t npos = UINT32_MAX;

  /// Registers a predicate and returns its id (ids must match the LiftedTask's, then internal ones follow).
  std::uint32_t add_predicate(std::uint32_t arity) {
    arity_.push_back(arity);
    return static_cast<std::uint32_t>(arity_.size() - 1);
  }
  [[nodiscard]] std::uint32_t arity(std::uint32_t predicate) const { return arity_[predicate]; }
  [[nodiscard]] std::size_t num_predicates() const { return arity_.size(); }

  [[nodiscard]] std::uint32_t find(std::uint32_t predicate, const std::uint32_t* args) const {
    if (slots_.empty()) return npos;
    const std::uint32_t n = arity_[predicate];
    for (std::size_t slot = hash(predicate, args, n) & mask_;; slot = (slot + 1) & mask_) {
      const std::uint32_t entry = slots_[slot];
      if (entry == 0) return npos;
      if (equal(entry - 1, predicate, args, n)) return entry - 1;
    }
  }

  /// The atom's id and whether it is new.
  std::pair<std::uint32_t, bool> insert(std::uint32_t predicate, const std::uint32_t* args) {
    if ((predicate_.size() + 1) * 2 > slots_.size()) grow();
    const std::uint32_t n = arity_[predicate];
    std::size_t slot = hash(predicate, args, n) & mask_;
    for (;; slot = (slot + 1) & mask_) {
      const std::uint32_t entry = slots_[slot];
      if (entry == 0) break;
      if (equal(entry - 1, predicate, args, n)) return {entry - 1, false};
    }
    const auto id = static_cast<std::uint32_t>(predicate_.size());
    predicate_.push_back(predicate);
    offset_.push_back(static_cast<std::uint32_t>(args_.size()));
    args_.insert(args_.end(), args, args + n);
    slots_[slot] = id + 1;
    return {id, true};
  }

  [[nodiscard]] std::size_t size() const { return predicate_.size(); }
  [[nodiscard]] std::uint32_t predicate(std::uint32_t atom) const { return predicate_[atom]; }
  [[nodiscard]] const std::uint32_t* args(std::uint32_t atom) const { return args_.data() + offset_[atom]; }
  [[nodiscard]] std::span<const std::uint32_t> arg_span(std::uint32_t atom) const {
    return {args_.data() + offset_[atom], arity_[predicate_[atom]]};
  }

 private:
  static std::size_t hash(std::uint32_t predicate, const std::uint32_t* args, std::uint32_t n) {
    std::uint64_t h = 0xcbf29ce484222325ULL ^ (predicate * 0x9e3779b97f4a7c15ULL);
    for (std::uint32_t i = 0; i < n; ++i) h = (h ^ args[i]) * 0x100000001b3ULL;
    return static_cast<std::size_t>(h ^ (h >> 31));
  }
  [[nodiscard]] bool equal(std::uint32_t atom, std::uint32_t predicate, const std::uint32_t* args,
                           std::uint32_t n) const {
    if (predicate_[atom] != predicate) return false;
    const std::uint32_t* stored = args_.data() + offset_[atom];
    for (std::uint32_t i = 0; i < n; ++i)
      if (stored[i] != args[i]) return false;
    return true;
  }
  void grow() {
    const std::size_t size = slots_.empty() ? 1024 : slots_.size() * 2;
    slots_.assign(size, 0);
    mask_ = size - 1;
    for (std::uint32_t atom = 0; atom < predicate_.size(); ++atom) {
      std::size_t slot = hash(predicate_[atom], args(atom), arity_[predicate_[atom]]) & mask_;
      while (slots_[slot] != 0) slot = (slot + 1) & mask_;
      slots_[slot] = atom + 1;
    }
  }

  std::vector<std::uint32_t> arity_;
  std::vector<std::uint32_t> predicate_;
  std::vector<std::uint32_t> offset_;
  std::vector<std::uint32_t> args_;
  std::vector<std::uint32_t> slots_;  // atom id + 1; 0 is empty
  std::size_t mask_ = 0;
};

}  // namespace artiplan::task::detail

#pragma once
// Packing of finite-domain variables into 64-bit words: each variable takes just the bits its domain needs
// and never straddles two words, so reading or writing one value is a shift and a mask.

#include <cstdint>
#include <span>
#include <vector>

namespace artiplan::search::detail {

using Word = std::uint64_t;

class StateLayout {
 public:
  StateLayout() = default;
  explicit StateLayout(std::span<const std::uint32_t> domain_sizes);

  [[nodiscard]] std::uint32_t words() const { return words_; }
  [[nodiscard]] std::size_t num_variables() const { return slots_.size(); }

  /// The word holding a variable.
  [[nodiscard]] std::uint32_t word_of(std::uint32_t var) const { return slots_[var].word; }
  [[nodiscard]] std::uint32_t get(const Word* state, std::uint32_t var) const {
    const Slot& s = slots_[var];
    return static_cast<std::uint32_t>((state[s.word] >> s.shift) & s.mask);
  }
  void set(Word* state, std::uint32_t var, std::uint32_t value) const {
    const Slot& s = slots_[var];
    state[s.word] = (state[s.word] & ~(s.mask << s.shift)) | (static_cast<Word>(value) << s.shift);
  }

 private:
  struct Slot {
    std::uint32_t word = 0;
    std::uint32_t shift = 0;
    Word mask = 0;
  };
  std::vector<Slot> slots_;
  std::uint32_t words_ = 0;
};

}  // namespace artiplan::search::detail

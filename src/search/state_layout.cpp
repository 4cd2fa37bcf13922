#include "search/state_layout.hpp"

#include <algorithm>
#include <bit>
#include <numeric>

namespace artiplan::search::detail {

StateLayout::StateLayout(std::span<const std::uint32_t> domain_sizes) : slots_(domain_sizes.size()) {
  std::vector<std::uint32_t> bits(domain_sizes.size());
  for (std::size_t v = 0; v < domain_sizes.size(); ++v)
    bits[v] = domain_sizes[v] <= 1 ? 0U : static_cast<std::uint32_t>(std::bit_width(domain_sizes[v] - 1));
  // First fit, widest variables first (ties by id, so the layout is deterministic).
  std::vector<std::uint32_t> order(domain_sizes.size());
  std::iota(order.begin(), order.end(), 0U);
  std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return bits[a] > bits[b]; });
  std::vector<std::uint32_t> used;  // bits used per word
  for (std::uint32_t v : order) {
    const std::uint32_t width = bits[v];
    std::size_t word = 0;
    while (word < used.size() && used[word] + width > 64) ++word;
    if (word == used.size()) used.push_back(0);
    slots_[v].word = static_cast<std::uint32_t>(word);
    slots_[v].shift = width == 0 ? 0 : used[word];
    slots_[v].mask = width == 0 ? 0 : (width == 64 ? ~Word{0} : ((Word{1} << width) - 1));
    used[word] += width;
  }
  words_ = std::max<std::uint32_t>(1, static_cast<std::uint32_t>(used.size()));
}

}  // namespace artiplan::search::detail

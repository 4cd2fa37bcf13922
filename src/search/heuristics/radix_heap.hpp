#pragma once
// A monotone priority queue (radix heap) for the relaxed explorations: keys never go below the last key popped,
// which holds for generalized Dijkstra with non-negative costs. Amortised O(log C) per operation, any integer
// costs, and once the buckets have grown to their working size no operation allocates.

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <utility>
#include <vector>

namespace artiplan::search::heuristics {

class RadixHeap {
 public:
  using Key = std::uint64_t;
  using Value = std::uint32_t;

  [[nodiscard]] bool empty() const { return size_ == 0; }

  void clear() {
    for (auto& bucket : buckets_) bucket.clear();
    last_ = 0;
    size_ = 0;
  }

  /// Requires key >= the last key popped.
  void push(Key key, Value value) {
    buckets_[bucket_of(key)].emplace_back(key, value);
    ++size_;
  }

  /// Removes an entry with the smallest key. Requires !empty().
  std::pair<Key, Value> pop() {
    if (buckets_[0].empty()) refill_first_bucket();
    std::pair<Key, Value> top = buckets_[0].back();
    buckets_[0].pop_back();
    --size_;
    return top;
  }

 private:
  [[nodiscard]] std::size_t bucket_of(Key key) const {
    return key == last_ ? 0 : 64 - static_cast<std::size_t>(std::countl_zero(key ^ last_));
  }

  // Moves the smallest key of the first non-empty bucket into last_ and spreads that bucket out: every entry
  // lands in a lower bucket, the minimal ones in bucket 0.
  void refill_first_bucket() {
    std::size_t i = 1;
    while (buckets_[i].empty()) ++i;
    Key smallest = buckets_[i].front().first;
    for (const auto& entry : buckets_[i]) smallest = std::min(smallest, entry.first);
    last_ = smallest;
    for (const auto& entry : buckets_[i]) buckets_[bucket_of(entry.first)].push_back(entry);
    buckets_[i].clear();
  }

  std::array<std::vector<std::pair<Key, Value>>, 65> buckets_;
  Key last_ = 0;
  std::size_t size_ = 0;
};

}  // namespace artiplan::search::heuristics

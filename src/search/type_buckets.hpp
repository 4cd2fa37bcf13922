#pragma once
// Type-based exploration (Xie, Müller, Holte and Imai, AAAI 2014): an open list that buckets entries by their
// type, the pair (h, g), and pops a uniformly random entry of a uniformly random bucket. Alternated with a
// greedy open list it keeps expanding nodes of every (h, g) class, so that a greedy search caught in a plateau
// or in a region of dead ends that h does not see also explores elsewhere.

#include <cstdint>
#include <deque>
#include <unordered_map>
#include <utility>
#include <vector>

namespace artiplan::search::detail {

template <class Item>
class TypeBuckets {
 public:
  /// `seed` fixes the sequence of random choices: the same search expands the same nodes on every run.
  explicit TypeBuckets(std::uint64_t seed = 0x5eed5eed5eed5eedULL) : random_state_(seed) {}

  void push(std::int64_t h, std::int64_t g, const Item& item) {
    const Type type{h, g};
    auto [it, inserted] = index_.try_emplace(type, static_cast<std::uint32_t>(buckets_.size()));
    if (inserted) {
      buckets_.emplace_back();
      types_.push_back(type);
    }
    buckets_[it->second].push_back(item);
    ++size_;
  }

  [[nodiscard]] bool empty() const { return size_ == 0; }
  [[nodiscard]] std::size_t size() const { return size_; }

  /// Removes and returns a random entry of a random bucket. Precondition: !empty().
  Item pop() {
    const auto b = static_cast<std::uint32_t>(next_random() % buckets_.size());
    std::deque<Item>& bucket = buckets_[b];
    const std::size_t i = next_random() % bucket.size();
    Item item = bucket[i];
    bucket[i] = bucket.back();
    bucket.pop_back();
    --size_;
    if (bucket.empty()) remove_bucket(b);
    return item;
  }

  /// An estimate that costs O(1): the entries, and per bucket its index entry, its type and the deque's
  /// bookkeeping with one partly used block.
  [[nodiscard]] std::size_t memory_bytes() const {
    constexpr std::size_t per_bucket =
        sizeof(Type) * 2 + sizeof(std::uint32_t) + 2 * sizeof(void*) + sizeof(std::deque<Item>) + 512;
    return size_ * sizeof(Item) + buckets_.size() * per_bucket;
  }

 private:
  struct Type {
    std::int64_t h, g;
    bool operator==(const Type&) const = default;
  };
  struct TypeHash {
    std::size_t operator()(const Type& t) const {
      return static_cast<std::size_t>(static_cast<std::uint64_t>(t.h) * 0x9E3779B97F4A7C15ULL ^
                                      static_cast<std::uint64_t>(t.g));
    }
  };

  void remove_bucket(std::uint32_t b) {
    index_.erase(types_[b]);
    const auto last = static_cast<std::uint32_t>(buckets_.size() - 1);
    if (b != last) {
      buckets_[b] = std::move(buckets_[last]);
      types_[b] = types_[last];
      index_[types_[b]] = b;
    }
    buckets_.pop_back();
    types_.pop_back();
  }

  // SplitMix64: the same numbers with every compiler and standard library.
  std::uint64_t next_random() {
    std::uint64_t z = (random_state_ += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }

  std::unordered_map<Type, std::uint32_t, TypeHash> index_;
  // Deques: a bucket of millions grows block by block, without the copy and the doubled peak of a vector.
  std::vector<std::deque<Item>> buckets_;
  std::vector<Type> types_;  // the type of each bucket
  std::size_t size_ = 0;
  std::uint64_t random_state_;
};

}  // namespace artiplan::search::detail

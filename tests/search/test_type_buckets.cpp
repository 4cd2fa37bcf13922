// Type-based exploration's open list (type_buckets.hpp): every entry comes out exactly once, a fixed seed gives
// the same order every run, and the bucket is drawn before the entry, so a class of one entry is not drowned by
// a class of thousands.

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "search/type_buckets.hpp"

namespace artiplan::search::detail {
namespace {

std::vector<int> drain(TypeBuckets<int>& buckets) {
  std::vector<int> order;
  while (!buckets.empty()) order.push_back(buckets.pop());
  return order;
}

TEST(TypeBuckets, EveryEntryComesOutOnce) {
  TypeBuckets<int> buckets;
  std::vector<int> pushed;
  for (int i = 0; i < 500; ++i) {
    buckets.push(i % 7, i % 3, i);
    pushed.push_back(i);
  }
  EXPECT_EQ(buckets.size(), 500U);
  EXPECT_GT(buckets.memory_bytes(), 500 * sizeof(int));
  std::vector<int> order = drain(buckets);
  EXPECT_TRUE(buckets.empty());
  EXPECT_NE(order, pushed) << "entries come out in a random order, not in the order pushed";
  std::sort(order.begin(), order.end());
  EXPECT_EQ(order, pushed);
}

TEST(TypeBuckets, PushesBetweenPopsKeepEveryEntry) {
  TypeBuckets<int> buckets;
  std::vector<int> popped;
  int next = 0;
  for (int round = 0; round < 100; ++round) {
    for (int k = 0; k < 3; ++k, ++next) buckets.push(next % 5, round % 4, next);
    popped.push_back(buckets.pop());
    popped.push_back(buckets.pop());
  }
  for (int v : drain(buckets)) popped.push_back(v);
  std::sort(popped.begin(), popped.end());
  ASSERT_EQ(popped.size(), 300U);
  for (int i = 0; i < 300; ++i) EXPECT_EQ(popped[static_cast<std::size_t>(i)], i);
}

TEST(TypeBuckets, TheSameSeedGivesTheSameOrder) {
  auto filled = [](std::uint64_t seed) {
    TypeBuckets<int> buckets(seed);
    for (int i = 0; i < 200; ++i) buckets.push(i % 11, i % 2, i);
    return buckets;
  };
  TypeBuckets<int> a = filled(7), b = filled(7), c = filled(8);
  const std::vector<int> order_a = drain(a);
  EXPECT_EQ(order_a, drain(b));
  EXPECT_NE(order_a, drain(c));
}

TEST(TypeBuckets, ASmallClassIsDrawnAsOftenAsALargeOne) {
  TypeBuckets<int> buckets;
  for (int i = 0; i < 10'000; ++i) buckets.push(5, 1, i);
  buckets.push(9, 1, -1);
  // Each pop draws one of the two classes with probability 1/2: the lone entry is out within 40 pops unless the
  // generator is broken (2^-40 otherwise, and the seed is fixed).
  int pops = 0;
  while (buckets.pop() != -1) ASSERT_LT(++pops, 40);
  EXPECT_EQ(buckets.size(), 10'000U - static_cast<std::size_t>(pops));
}

}  // namespace
}  // namespace artiplan::search::detail

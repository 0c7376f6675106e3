// The allocation counter behind the "allocates nothing" tests must itself count, or those
// tests would pass vacuously.
#include "support/alloc_counter.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

namespace terraforce::testing {
namespace {

TEST(AllocationCounter, CountsEveryHeapAllocation) {
  AllocationGuard guard;
  auto p = std::make_unique<int>(3);
  std::vector<double> v(100);
  EXPECT_EQ(guard.count(), 2u);
  EXPECT_EQ(*p + static_cast<int>(v.size()), 103);
}

TEST(AllocationCounter, StackWorkCountsNothing) {
  AllocationGuard guard;
  double sum = 0;
  for (int i = 0; i < 1000; ++i) sum += i;
  EXPECT_EQ(guard.count(), 0u);
  EXPECT_EQ(sum, 499500.0);
}

}  // namespace
}  // namespace terraforce::testing

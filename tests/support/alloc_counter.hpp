#pragma once
//! Counts heap allocations made by this thread (global operator new is replaced in the test
//! binary that links terraforce_test_support). Use AllocationGuard around a real-time section.

#include <cstddef>

namespace terraforce::testing {

/// Number of operator-new calls made by the calling thread since it started.
std::size_t allocation_count() noexcept;

/// Allocations in the scope: `AllocationGuard g; ...; EXPECT_EQ(g.count(), 0u);`
class AllocationGuard {
 public:
  AllocationGuard() noexcept : start_(allocation_count()) {}
  [[nodiscard]] std::size_t count() const noexcept { return allocation_count() - start_; }

 private:
  std::size_t start_;
};

}  // namespace terraforce::testing

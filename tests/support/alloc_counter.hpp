#pragma once
// The tests' view of the process's allocation counter (boomrt::allocation_counter,
// which boomrt_test_support links: it replaces operator new/delete and, outside
// sanitizer builds, malloc/calloc/realloc with counting versions), and a scope that
// also forbids Eigen's own allocations while it lives.
#include <cstddef>

namespace boomrt::test {

// Total allocations since process start (monotonic).
std::size_t allocation_count() noexcept;

// Counts allocations made while an instance is alive.
class AllocationScope {
 public:
  AllocationScope() noexcept;
  ~AllocationScope();
  AllocationScope(const AllocationScope&) = delete;
  AllocationScope& operator=(const AllocationScope&) = delete;
  std::size_t allocations() const noexcept;

 private:
  std::size_t start_;
  bool eigen_was_allowed_;
};

}  // namespace boomrt::test

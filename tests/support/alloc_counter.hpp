#pragma once
// Counts every heap allocation the process makes, so tests and benchmarks can
// assert that a real-time path allocates nothing. Linking boomrt_test_support
// replaces the global operator new/delete (and, outside sanitizer builds,
// malloc/calloc/realloc) with counting versions.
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

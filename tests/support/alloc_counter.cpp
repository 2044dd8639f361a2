#include "alloc_counter.hpp"

#include "boomrt/platform/allocation_counter.hpp"

#if defined(EIGEN_RUNTIME_NO_MALLOC)
#include <Eigen/Core>
#endif

namespace boomrt::test {

std::size_t allocation_count() noexcept { return platform::allocation_count(); }
AllocationScope::AllocationScope() noexcept : start_(allocation_count()), eigen_was_allowed_(true) {
#if defined(EIGEN_RUNTIME_NO_MALLOC)
  eigen_was_allowed_ = Eigen::internal::is_malloc_allowed();
  Eigen::internal::set_is_malloc_allowed(false);
#endif
}

AllocationScope::~AllocationScope() {
#if defined(EIGEN_RUNTIME_NO_MALLOC)
  Eigen::internal::set_is_malloc_allowed(eigen_was_allowed_);
#endif
}

std::size_t AllocationScope::allocations() const noexcept { return allocation_count() - start_; }

}  // namespace boomrt::test

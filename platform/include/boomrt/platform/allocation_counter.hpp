#pragma once
// Counts every heap allocation the process makes, so that a benchmark (boomrt-loopbench)
// can report and a test can assert that a real-time path allocates nothing. Linking
// boomrt::allocation_counter replaces the global operator new/delete and, outside
// sanitizer builds, glibc's malloc/calloc/realloc with counting versions: link it into
// executables that measure, never into a library an integrator links.
#include <cstddef>

namespace boomrt::platform {

// Total allocations since process start (monotonic, every thread).
std::size_t allocation_count() noexcept;

}  // namespace boomrt::platform

#pragma once
// Counts the process's heap allocations so boomrt-loopbench can report how many
// the loop made (the target is zero). Linking allocation_hook.cpp replaces malloc,
// calloc, realloc (glibc) and operator new with counting versions; the same idea
// as tests/support/alloc_counter.cpp, kept here so the tool needs no test code.
#include <cstddef>

namespace boomrt::loopbench {

std::size_t allocation_count() noexcept;

}  // namespace boomrt::loopbench

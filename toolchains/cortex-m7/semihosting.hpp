#pragma once
// ARM semihosting (the `bkpt 0xAB` calls a debugger or QEMU answers) for the test
// image: text output, the result of the run and a stack high-water mark. On a board
// without a debugger attached these calls fault; the image is for the emulator.
#include <cstdint>

namespace boomrt::m7 {

// Writes a NUL-terminated string to the host (SYS_WRITE0).
void write(const char* text);
// Writes v with `decimals` digits after the point, no heap and no printf.
void write_fixed(double v, int decimals);
// Writes v as d.ddde[+-]NN (4 significant digits).
void write_scientific(double v);
// Ends the run: QEMU exits with status 0 for success, 1 otherwise (SYS_EXIT).
[[noreturn]] void exit(bool success);

// Fills the free stack below the caller with a pattern, so that stack_used_bytes()
// can report the deepest point the stack reached afterwards.
void paint_stack();
std::uint32_t stack_used_bytes();

}  // namespace boomrt::m7

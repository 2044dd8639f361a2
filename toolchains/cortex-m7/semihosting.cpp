#include "semihosting.hpp"

extern "C" {
extern std::uint32_t _ebss;
extern std::uint32_t _estack;
}

namespace boomrt::m7 {
namespace {

constexpr std::uint32_t kSysWrite0 = 0x04u;
constexpr std::uint32_t kSysExit = 0x18u;
constexpr std::uint32_t kAdpStoppedApplicationExit = 0x20026u;
constexpr std::uint32_t kAdpStoppedRunTimeErrorUnknown = 0x20023u;
constexpr std::uint32_t kStackPattern = 0xDEADBEEFu;

std::uint32_t semihost_call(std::uint32_t op, const void* arg) {
  std::uint32_t result;
  __asm volatile("mov r0, %1\n\tmov r1, %2\n\tbkpt 0xAB\n\tmov %0, r0"
                 : "=r"(result)
                 : "r"(op), "r"(arg)
                 : "r0", "r1", "memory");
  return result;
}

}  // namespace

void write(const char* text) { semihost_call(kSysWrite0, text); }

void write_fixed(double v, int decimals) {
  char buf[48];
  int n = 0;
  if (!(v == v)) {
    write("nan");
    return;
  }
  if (v < 0) {
    buf[n++] = '-';
    v = -v;
  }
  double scale = 1.0;
  for (int i = 0; i < decimals; ++i) scale *= 10.0;
  if (v * scale >= 1.8e19) {
    write(n ? "-huge" : "huge");
    return;
  }
  std::uint64_t fixed = static_cast<std::uint64_t>(v * scale + 0.5);
  char digits[24];
  int d = 0;
  do {
    digits[d++] = static_cast<char>('0' + static_cast<int>(fixed % 10u));
    fixed /= 10u;
  } while (fixed != 0u || d <= decimals);
  while (d > 0) {
    if (d == decimals) buf[n++] = '.';
    buf[n++] = digits[--d];
  }
  buf[n] = '\0';
  write(buf);
}

void write_scientific(double v) {
  if (!(v == v)) {
    write("nan");
    return;
  }
  if (v < 0) {
    write("-");
    v = -v;
  }
  int exponent = 0;
  if (v != 0.0) {
    while (v >= 10.0 && exponent < 400) {
      v /= 10.0;
      ++exponent;
    }
    while (v < 1.0 && exponent > -400) {
      v *= 10.0;
      --exponent;
    }
  }
  if (v >= 9.9995) {  // rounds up to 10.000
    v /= 10.0;
    ++exponent;
  }
  write_fixed(v, 3);
  char buf[8];
  int n = 0;
  buf[n++] = 'e';
  buf[n++] = exponent < 0 ? '-' : '+';
  const int e = exponent < 0 ? -exponent : exponent;
  if (e >= 100) buf[n++] = static_cast<char>('0' + e / 100);
  buf[n++] = static_cast<char>('0' + (e / 10) % 10);
  buf[n++] = static_cast<char>('0' + e % 10);
  buf[n] = '\0';
  write(buf);
}

void exit(bool success) {
  // The ARM32 form of SYS_EXIT takes the reason code itself in r1.
  const std::uintptr_t reason = success ? kAdpStoppedApplicationExit : kAdpStoppedRunTimeErrorUnknown;
  semihost_call(kSysExit, reinterpret_cast<const void*>(reason));
  for (;;) {
  }
}

// Leaves 64 bytes below the caller's frame untouched for this function itself.
void paint_stack() {
  std::uint32_t* sp = static_cast<std::uint32_t*>(__builtin_frame_address(0));
  for (volatile std::uint32_t* p = &_ebss; p < sp - 16; ++p) *p = kStackPattern;
}

std::uint32_t stack_used_bytes() {
  const std::uint32_t* p = &_ebss;
  while (p < &_estack && *p == kStackPattern) ++p;
  return static_cast<std::uint32_t>(reinterpret_cast<std::uintptr_t>(&_estack) -
                                    reinterpret_cast<std::uintptr_t>(p));
}

}  // namespace boomrt::m7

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

// 32-bit integer part and the fraction digit by digit, all in the FPU's double
// arithmetic: no 64-bit integer division or soft-float helpers from libgcc.
void write_fixed(double v, int decimals) {
  if (!(v == v)) {
    write("nan");
    return;
  }
  char buf[64];
  int n = 0;
  if (v < 0) {
    buf[n++] = '-';
    v = -v;
  }
  double half_ulp = 0.5;
  for (int i = 0; i < decimals; ++i) half_ulp /= 10.0;
  v += half_ulp;
  if (v >= 4294967295.0) {
    write(n ? "-huge" : "huge");
    return;
  }
  std::uint32_t ipart = static_cast<std::uint32_t>(v);
  double frac = v - static_cast<double>(ipart);
  char digits[12];
  int d = 0;
  do {
    digits[d++] = static_cast<char>('0' + static_cast<int>(ipart % 10u));
    ipart /= 10u;
  } while (ipart != 0u);
  while (d > 0) buf[n++] = digits[--d];
  if (decimals > 0) buf[n++] = '.';
  for (int i = 0; i < decimals && n < 62; ++i) {
    frac *= 10.0;
    const int digit = static_cast<int>(frac);
    buf[n++] = static_cast<char>('0' + digit);
    frac -= digit;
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

// Start-up code of the Cortex-M7 test image: the vector table, the reset handler
// (copy .data, zero .bss, run static constructors, enable the FPU, call image_main) and
// fault handlers that end the run with a failure instead of hanging.
#include <cstdint>

#include "semihosting.hpp"

extern "C" {
// Symbols of mps2_an500.ld.
extern std::uint32_t _estack;
extern std::uint32_t _sidata;
extern std::uint32_t _sdata;
extern std::uint32_t _edata;
extern std::uint32_t _sbss;
extern std::uint32_t _ebss;
using InitFunction = void (*)();
extern InitFunction __init_array_start[];
extern InitFunction __init_array_end[];

int image_main();  // main.cpp; C++ forbids calling ::main
void Reset_Handler();
void Fault_Handler();
}

namespace {

using Handler = void (*)();

// ARMv7-M exception vectors 0..15; device interrupts are not used by the image.
struct VectorTable {
  std::uint32_t* initial_sp;
  Handler handlers[15];
};

// Coprocessor Access Control Register: CP10 and CP11 (the FPU) full access.
constexpr std::uintptr_t kCpacrAddress = 0xE000ED88u;
constexpr std::uint32_t kCpacrFpuFullAccess = 0xFu << 20;

}  // namespace

__attribute__((section(".isr_vector"), used)) const VectorTable g_vector_table = {
    &_estack,
    {
        Reset_Handler,  // 1 reset
        Fault_Handler,  // 2 NMI
        Fault_Handler,  // 3 HardFault
        Fault_Handler,  // 4 MemManage
        Fault_Handler,  // 5 BusFault
        Fault_Handler,  // 6 UsageFault (also: FPU used while disabled)
        nullptr, nullptr, nullptr, nullptr,
        Fault_Handler,  // 11 SVCall
        Fault_Handler,  // 12 DebugMonitor
        nullptr,
        Fault_Handler,  // 14 PendSV
        Fault_Handler,  // 15 SysTick
    }};

// Integer code only: the FPU is off until this function turns it on.
extern "C" void Reset_Handler() {
  for (std::uint32_t *src = &_sidata, *dst = &_sdata; dst < &_edata;) *dst++ = *src++;
  for (std::uint32_t* dst = &_sbss; dst < &_ebss;) *dst++ = 0u;
  boomrt::m7::paint_stack();

  volatile std::uint32_t* cpacr = reinterpret_cast<volatile std::uint32_t*>(kCpacrAddress);
  *cpacr = *cpacr | kCpacrFpuFullAccess;
  __asm volatile("dsb\n\tisb" ::: "memory");

  for (InitFunction* f = __init_array_start; f < __init_array_end; ++f) (*f)();

  const int status = image_main();
  boomrt::m7::exit(status == 0);
}

extern "C" void Fault_Handler() {
  boomrt::m7::write("boomrt cortex-m7: FAULT (an exception was taken)\n");
  boomrt::m7::exit(false);
}

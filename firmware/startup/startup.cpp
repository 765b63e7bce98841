// firmware/startup/startup.cpp: the vector table, the reset handler and the fault handler of the
// Cortex-M test programs. Reset enables the FPU where there is one (CPACR, before any floating
// instruction), copies .data, zeroes .bss, runs the constructors, calls main and exits QEMU with
// main's status. Any fault (a precondition's trap, a bad address, an FPU left off) prints what it
// can and exits with status 100 + the exception number, so a fault never hangs.
#include <cstdint>

#include "semihosting.hpp"

extern "C" {
// From the linker script (boards/sections.ld)
extern std::uint32_t __stack_top[];
extern std::uint32_t __data_load[], __data_start[], __data_end[], __bss_start[], __bss_end[];
using constructor = void (*)();
extern constructor __init_array_start[], __init_array_end[];

int main();
[[noreturn, gnu::naked]] void reset_handler();
[[gnu::naked]] void fault_handler();
[[noreturn]] void firmware_start();
}


// frame: the stacked r0-r3, r12, lr, pc, xpsr (on the main stack: these programs have no threads)
extern "C" [[noreturn, gnu::used]] void fault_report(const std::uint32_t* frame) {
  std::uint32_t ipsr;
  __asm__ volatile("mrs %0, ipsr" : "=r"(ipsr));
  const std::uint32_t exception = ipsr & 0x1ff;
  firmware::line l;
  l << "FAULT: exception " << exception << " at pc ";
  l.hex(frame[6], 8);
#if __ARM_ARCH_PROFILE == 'M' && __ARM_ARCH >= 7
  l << ", CFSR ";
  l.hex(*reinterpret_cast<volatile std::uint32_t*>(0xE000ED28), 8);
  l << ", HFSR ";
  l.hex(*reinterpret_cast<volatile std::uint32_t*>(0xE000ED2C), 8);
#endif
  l.end();
  firmware::exit(int(100 + exception));
}

extern "C" {
// Reset: the FPU first (CP10, CP11 full access), in assembly, so that no compiled code runs before it
[[gnu::naked]] void reset_handler() {
#if defined(__ARM_FP)
  __asm__ volatile(
      "ldr r0, =0xE000ED88\n"
      "ldr r1, [r0]\n"
      "ldr r2, =0x00F00000\n"
      "orr r1, r1, r2\n"
      "str r1, [r0]\n"
      "dsb\n"
      "isb\n"
      "b firmware_start\n");
#else
  __asm__ volatile("b firmware_start\n");
#endif
}

void firmware_start() {
  for (std::uint32_t *from = __data_load, *to = __data_start; to < __data_end;) *to++ = *from++;
  for (std::uint32_t* to = __bss_start; to < __bss_end;) *to++ = 0;
  for (constructor* c = __init_array_start; c < __init_array_end; ++c) (*c)();
  firmware::exit(main());
}

[[gnu::naked]] void fault_handler() { __asm__ volatile("mrs r0, msp\n ldr r1, =fault_report\n bx r1\n"); }

// The 16 system entries: initial stack, reset, NMI, HardFault, MemManage, BusFault, UsageFault,
// 4 reserved, SVCall, DebugMonitor, reserved, PendSV, SysTick (ARMv6-M has a subset; the others
// are reserved there). No interrupts are enabled, so no device vectors are needed.
using handler = void (*)();
struct vectors {
  const void* stack;
  handler system[15];
};
[[gnu::section(".isr_vector"), gnu::used]] const vectors vector_table = {
    __stack_top,
    {reset_handler, fault_handler, fault_handler, fault_handler, fault_handler, fault_handler, nullptr, nullptr,
     nullptr, nullptr, fault_handler, fault_handler, nullptr, fault_handler, fault_handler}};
}

// Bare-metal start-up for the Cortex-M4F of QEMU's mps2-an386 (an386.ld):
// the vector table, a reset handler that enables the FPU (CPACR, ARMv7-M ARM
// B3.2.20), copies .data from its load address, zeroes .bss, runs the static
// constructors and calls main(), and a fault handler. main()'s return value
// and any fault end the simulation through semihosting with an exit status.
#include <stdint.h>

#include "semihosting.hpp"

extern "C" {
extern uint32_t _estack, _sidata, _sdata, _edata, _sbss, _ebss;
extern void (*__init_array_start[])();
extern void (*__init_array_end[])();
// main() itself, under another C++ name: ISO C++ forbids calling ::main.
int firmware_main() __asm__("main");
[[noreturn]] void Reset_Handler();
[[noreturn]] void Fault_Handler();
}

namespace {
constexpr uint32_t kFaultStatus = 3;  // the exit status of a fault (the host reports it)
volatile uint32_t* const kCpacr = reinterpret_cast<volatile uint32_t*>(0xE000ED88u);
}  // namespace

void Reset_Handler() {
  *kCpacr |= 0xFu << 20;  // CP10 and CP11 (the FPU): full access
  __asm__ volatile("dsb\n\tisb" ::: "memory");
  for (uint32_t *s = &_sidata, *d = &_sdata; d < &_edata;) *d++ = *s++;
  for (uint32_t* d = &_sbss; d < &_ebss;) *d++ = 0;
  for (void (**f)() = __init_array_start; f < __init_array_end; ++f) (*f)();
  adrc::cortexm::exit(static_cast<uint32_t>(firmware_main()));
}

void Fault_Handler() {
  static const char kMsg[] = "cortexm: fault exception\n";
  adrc::cortexm::write(adrc::cortexm::open_console(8), kMsg, sizeof kMsg - 1);
  adrc::cortexm::exit(kFaultStatus);
}

// Initial SP, reset, then NMI, HardFault, MemManage, BusFault, UsageFault;
// the firmware enables no interrupts.
__attribute__((section(".isr_vector"), used)) void (*const adrc_vector_table[7])() = {
    reinterpret_cast<void (*)()>(&_estack), Reset_Handler, Fault_Handler, Fault_Handler,
    Fault_Handler,                          Fault_Handler, Fault_Handler};

// ARM semihosting (ARM IHI 0033, "Semihosting for AArch32 and AArch64"): the
// few calls the Cortex-M PIL firmware needs, as the debugger-side host (here
// qemu-system-arm -semihosting-config enable=on,target=native) implements
// them. On M-profile the call is BKPT 0xAB with the operation in r0 and a
// pointer to its argument block in r1; the result comes back in r0.
#pragma once

#include <stdint.h>

namespace adrc {
namespace cortexm {

enum SemihostingOp : uint32_t {
  kSysOpen = 0x01,
  kSysWrite = 0x05,
  kSysRead = 0x06,
  kSysExitExtended = 0x20,
};

inline int32_t semihost(uint32_t op, const void* args) {
  register uint32_t r0 __asm__("r0") = op;
  register const void* r1 __asm__("r1") = args;
  __asm__ volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
  return static_cast<int32_t>(r0);
}

// ":tt" is the host's console: mode 0 ("r") its stdin, 4 ("w") its stdout,
// 8 ("a") its stderr. Returns the handle, -1 on error.
inline int32_t open_console(uint32_t mode) {
  static const char kTt[] = ":tt";
  const uint32_t args[3] = {reinterpret_cast<uint32_t>(kTt), mode, 3};
  return semihost(kSysOpen, args);
}

// Reads up to n bytes; returns how many were read (0 at end of file).
inline uint32_t read(int32_t handle, void* buf, uint32_t n) {
  const uint32_t args[3] = {static_cast<uint32_t>(handle), reinterpret_cast<uint32_t>(buf), n};
  const int32_t left = semihost(kSysRead, args);  // the number of bytes NOT read
  return left < 0 || static_cast<uint32_t>(left) > n ? 0 : n - static_cast<uint32_t>(left);
}

// Writes n bytes; returns false if the host did not take them all.
inline bool write(int32_t handle, const void* buf, uint32_t n) {
  const uint32_t args[3] = {static_cast<uint32_t>(handle), reinterpret_cast<uint32_t>(buf), n};
  return semihost(kSysWrite, args) == 0;
}

// Ends the simulation with an exit status (ADP_Stopped_ApplicationExit).
[[noreturn]] inline void exit(uint32_t status) {
  const uint32_t args[2] = {0x20026u, status};
  semihost(kSysExitExtended, args);
  for (;;) {
  }
}

}  // namespace cortexm
}  // namespace adrc

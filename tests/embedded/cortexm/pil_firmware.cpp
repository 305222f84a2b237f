// Processor-in-the-loop firmware for a Cortex-M4F (QEMU's mps2-an386): the
// runtime core with a generated gains header (adrc design --emit-header),
// stepped once per sample by the host (tests/embedded/pil/pil_harness.cpp,
// which starts qemu-system-arm with this image and pipes on its stdin and
// stdout).
//
// Exchange, over the semihosting console (the host's stdin and stdout), in
// the chip's byte order (little-endian, as the host's):
//   chip -> host once: 'P', NY, the number of measured-state values per
//     frame (NX for a G-term design, else 0), NU, sizeof(Scalar);
//   host -> chip each sample: a command byte (0 step, 1 track(ua), 2
//     engage(ua), 3 set_rate_limit(ua)), y[NY] (and x[NX] for a G-term
//     design), ua[NU];
//   chip -> host each sample: u[NU], then the step's status byte.
// End of input at a frame boundary ends the run with exit status 0; a
// truncated frame or a console error with a non-zero status (semihosting
// SYS_EXIT_EXTENDED, which qemu-system-arm returns as its own).
//
// Build: arm-none-eabi-g++ -DADRC_PIL_GAINS='"gains.h"' -DADRC_PIL_NS=name
// (tests/embedded/cortexm/CMakeLists.txt).
#include <stdint.h>

#include "semihosting.hpp"
#include ADRC_PIL_GAINS
#include "../pil/pil_command.hpp"

namespace g = ADRC_PIL_NS;
namespace sh = adrc::cortexm;

namespace {

constexpr int kTruncatedFrame = 1, kConsoleError = 2;

// Reads exactly n bytes; false at end of input (n_read says how many came).
bool read_all(int32_t in, void* buf, uint32_t n, uint32_t& n_read) {
  uint8_t* p = static_cast<uint8_t*>(buf);
  n_read = 0;
  while (n_read < n) {
    const uint32_t k = sh::read(in, p + n_read, n - n_read);
    if (k == 0) return false;
    n_read += k;
  }
  return true;
}

}  // namespace

int main() {
  const int32_t in = sh::open_console(0), out = sh::open_console(4);
  if (in < 0 || out < 0) return kConsoleError;
  g::ControllerType ctl(g::gains);
  const bool measured = g::gains.use_measured_state;
  const uint8_t hello[5] = {'P', g::NY, static_cast<uint8_t>(measured ? g::NX : 0), g::NU, sizeof(g::Scalar)};
  if (!sh::write(out, hello, sizeof hello)) return kConsoleError;
  for (;;) {
    g::Scalar y[g::NY], x[g::NX], u[g::NU], ua[g::NU];
    uint8_t cmd = 0;
    uint32_t got = 0;
    if (!read_all(in, &cmd, 1, got)) return got == 0 ? 0 : kTruncatedFrame;
    if (!read_all(in, y, sizeof y, got)) return kTruncatedFrame;
    if (measured && !read_all(in, x, sizeof x, got)) return kTruncatedFrame;
    if (!read_all(in, ua, sizeof ua, got)) return kTruncatedFrame;
    const adrc::core::Status st = adrc_pil::run_command(ctl, cmd, measured, y, x, ua, u);
    uint8_t reply[sizeof u + 1];
    __builtin_memcpy(reply, u, sizeof u);
    reply[sizeof u] = st;
    if (!sh::write(out, reply, sizeof reply)) return kConsoleError;
  }
}

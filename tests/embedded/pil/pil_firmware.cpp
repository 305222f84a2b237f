// Processor-in-the-loop firmware for the ATmega328P: the runtime core with a
// generated gains header (adrc design --emit-header), stepped once per sample
// by the host (pil_harness.cpp, running this image in simavr).
//
// Exchange: a command (step, track, engage, set_rate_limit: issue 27's
// runtime calls) and only the sampled signals, through a mailbox in SRAM that the host
// reads and writes between instructions (the role a UART frame would play on
// a bench). The host writes y (and the measured state x for a G-term design),
// then increments seq_in; the firmware steps the controller, writes u and the
// status, then sets seq_out = seq_in. GPIOR0 is written just before and just
// after step(), so the host reads the cycles of the step itself from simavr's
// cycle counter (a marker write costs one cycle; the host subtracts the
// calibration pair written at start-up).
//
// Build: avr-g++ -mmcu=atmega328p -DADRC_PIL_GAINS='"gains.h"' -DADRC_PIL_NS=name
// (tests/embedded/CMakeLists.txt).
#include <avr/io.h>
#include <stdint.h>

#include ADRC_PIL_GAINS
#include "pil_command.hpp"

namespace g = ADRC_PIL_NS;

extern "C" {
struct AdrcPilMailbox {
  uint8_t seq_in;   // host -> chip: a new sample is in y, x
  uint8_t seq_out;  // chip -> host: u and status belong to sample seq_in
  uint8_t status;   // adrc::core::Status of the step
  uint8_t ready;    // 1 once the controller is constructed
  float y[g::NY];
  float x[g::NX];
  float u[g::NU];
  uint8_t cmd;  // host -> chip: 0 step, 1 track(ua), 2 engage(ua), 3 set_rate_limit(ua)
  float ua[g::NU];
};
volatile AdrcPilMailbox adrc_pil_mailbox;
}

int main() {
  g::ControllerType ctl(g::gains);
  GPIOR0 = 1;  // calibration pair: the marker overhead
  GPIOR0 = 2;
  uint8_t last = adrc_pil_mailbox.seq_in;  // before ready: the host may write seq_in right after
  adrc_pil_mailbox.ready = 1;
  for (;;) {
    while (adrc_pil_mailbox.seq_in == last) {
    }
    last = adrc_pil_mailbox.seq_in;
    float y[g::NY], x[g::NX], u[g::NU], ua[g::NU];
    for (unsigned i = 0; i < g::NY; ++i) y[i] = adrc_pil_mailbox.y[i];
    for (unsigned i = 0; i < g::NX; ++i) x[i] = adrc_pil_mailbox.x[i];
    for (unsigned i = 0; i < g::NU; ++i) ua[i] = adrc_pil_mailbox.ua[i];
    const uint8_t cmd = adrc_pil_mailbox.cmd;
    GPIOR0 = 1;
    const adrc::core::Status st = adrc_pil::run_command(ctl, cmd, g::gains.use_measured_state, y, x, ua, u);
    GPIOR0 = 2;
    for (unsigned i = 0; i < g::NU; ++i) adrc_pil_mailbox.u[i] = u[i];
    adrc_pil_mailbox.status = st;
    adrc_pil_mailbox.seq_out = last;
  }
}

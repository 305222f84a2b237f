// The chip side of the processor-in-the-loop test, whatever simulates the
// chip: one call per sample sends the sampled signals to the firmware and
// returns its u and status. pil_harness.cpp runs the plant and the
// comparison against any link; avr_link.hpp (simavr, ATmega328P) and
// qemu_link.hpp (qemu-system-arm, Cortex-M4F) are the two transports.
// Host only; C++17.
#pragma once

#include <cstdint>
#include <string>

#include "adrc/core/status.hpp"

namespace adrc::embedded {

class ChipLink {
 public:
  virtual ~ChipLink() = default;

  // The firmware's commands (issue 27's runtime calls): step(), track(ua),
  // engage(ua), set_rate_limit(ua as du; u = the held output, status 0).
  enum Command : std::uint8_t { kStep = 0, kTrack = 1, kEngage = 2, kRateLimit = 3 };

  // One sample: y[NY], and x[NX] when the design feeds back the measured
  // state (nullptr otherwise); fills u[NU] and returns the step's status.
  core::Status step(const float* y, const float* x, float* u) { return command(kStep, y, x, nullptr, u); }

  // One call of the firmware's controller; ua[NU] (the applied manual u or
  // the rate limit) for the commands that take it, else nullptr.
  virtual core::Status command(Command cmd, const float* y, const float* x, const float* ua, float* u) = 0;

  // Ends the run and checks that the firmware stopped cleanly; throws if not.
  virtual void finish() {}

  // The chip's cycles for the last step() if the simulator counts them.
  virtual bool counts_cycles() const { return false; }
  virtual std::uint64_t last_cycles() const { return 0; }
  virtual double clock_hz() const { return 0; }

  // The ulps of the input limit that |u_chip - u_host| may reach: the
  // chip's float arithmetic against the host's (each link says why).
  virtual double u_tolerance_ulps() const = 0;
  virtual std::string u_tolerance_reason() const = 0;

  virtual std::string name() const = 0;
};

}  // namespace adrc::embedded

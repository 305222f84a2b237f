// ChipLink over simavr: the ATmega328P firmware pil_firmware.cpp and its
// SRAM mailbox. The host writes y (and x), then increments seq_in; the
// firmware steps the controller, writes u and the status, then sets
// seq_out = seq_in. The cycles of step() itself are read from the GPIOR0
// markers around it, less the calibration pair's overhead.
// Host only; C++17.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

#include "avr_chip.hpp"
#include "chip_link.hpp"

namespace adrc::embedded {

class AvrLink : public ChipLink {
 public:
  static constexpr double kFcpu = 16e6;

  // ny, nx, nu: the firmware's mailbox dimensions (NY, NX, NU).
  AvrLink(const std::string& elf, unsigned ny, unsigned nx, unsigned nu)
      : chip_(elf), mb_(chip_.symbol("adrc_pil_mailbox")), ny_(ny), nx_(nx), nu_(nu) {
    chip_.run_until([&] { return chip_.read<std::uint8_t>(mb_ + 3) == 1 && chip_.marks().size() >= 2; },
                    10000000, "starting up");
    overhead_ = chip_.marks()[1].cycle - chip_.marks()[0].cycle;
    chip_.marks().clear();
  }

  core::Status command(Command cmd, const float* y, const float* x, const float* ua, float* u) override {
    const std::uint16_t c = at(ny_ + nx_ + nu_);  // cmd, then ua[NU], after u
    chip_.write(c, static_cast<std::uint8_t>(cmd));
    for (unsigned i = 0; i < nu_; ++i) chip_.write(static_cast<std::uint16_t>(c + 1 + 4 * i), ua ? ua[i] : 0.0f);
    for (unsigned i = 0; i < ny_; ++i) chip_.write(at(i), y[i]);
    for (unsigned i = 0; i < nx_; ++i) chip_.write(at(ny_ + i), x ? x[i] : 0.0f);
    seq_ = static_cast<std::uint8_t>(seq_ + 1);
    chip_.write(mb_ + 0, seq_);
    chip_.run_until([&] { return chip_.read<std::uint8_t>(mb_ + 1) == seq_; }, 10000000, "stepping");
    for (unsigned i = 0; i < nu_; ++i) u[i] = chip_.read<float>(at(ny_ + nx_ + i));
    const auto& m = chip_.marks();
    if (m.size() != 2 || m[0].value != 1 || m[1].value != 2)
      throw std::runtime_error("expected one marker pair per step, got " + std::to_string(m.size()) + " marks");
    cycles_ = m[1].cycle - m[0].cycle - overhead_;
    chip_.marks().clear();
    return chip_.read<std::uint8_t>(mb_ + 2);
  }

  bool counts_cycles() const override { return true; }
  std::uint64_t last_cycles() const override { return cycles_; }
  double clock_hz() const override { return kFcpu; }

  // Both sides evaluate the same sequence of IEEE 754 single operations (the
  // core's loops; avr-gcc has no FMA). The host rounds each correctly;
  // avr-libc's add/sub/mul round to nearest, but not in every last-bit case,
  // and flush subnormals to zero (the core's values are far above FLT_MIN).
  // A difference starts at one ulp in one operation and, through a stable
  // loop, stays within a few ulps of the largest magnitude in the step.
  double u_tolerance_ulps() const override { return 64; }
  std::string u_tolerance_reason() const override { return "64 ulp: avr-libc float rounding"; }

  std::string name() const override { return "ATmega328P at 16 MHz in simavr"; }

  std::uint64_t marker_overhead() const { return overhead_; }

 private:
  // The mailbox: seq_in, seq_out, status, ready, then y[NY], x[NX], u[NU],
  // cmd, ua[NU].
  std::uint16_t at(unsigned float_index) const { return static_cast<std::uint16_t>(mb_ + 4 + 4 * float_index); }

  AvrChip chip_;
  std::uint16_t mb_;
  unsigned ny_, nx_, nu_;
  std::uint8_t seq_ = 0;
  std::uint64_t overhead_ = 0, cycles_ = 0;
};

}  // namespace adrc::embedded

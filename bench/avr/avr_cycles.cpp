// Cycles per controller step on the ATmega328P, counted by simavr's cycle
// counter (bench_firmware.cpp writes GPIOR0 around each step). Prints, for
// the case study, the IWP and the IWP's PI^2 speed loop separately, the
// min / mean / max cycles over the firmware's 500 steps, the maximum control
// rate at 16 MHz (from the max), and the ratio to issue 4's careful float
// baseline (3300 cycles) and to our own hand-written baseline step.
// With a second firmware (bench_fixed.cpp) it does the same for the
// fixed-point core (10 kHz and 2 kHz case study) against the baseline step
// measured in that run, and prints the fixed-point goal (<= 1600 cycles).
//
// A benchmark, not a timed test: it fails only if the firmware misbehaves.
//
// usage: avr_cycles BENCH_FIRMWARE.elf [BENCH_FIXED.elf]
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <map>
#include <stdexcept>
#include <string>

#include "avr_chip.hpp"

namespace {

struct Stat {
  std::uint64_t n = 0, sum = 0, min = UINT64_MAX, max = 0;
  void add(std::uint64_t c) {
    ++n;
    sum += c;
    min = c < min ? c : min;
    max = c > max ? c : max;
  }
  double mean() const { return n ? double(sum) / double(n) : 0.0; }
};

struct Run {
  std::uint64_t overhead = 0;
  std::map<int, Stat> stats;  // by the opening marker
};

// Runs one firmware to its 0xFF marker; cycles between marker pairs.
Run measure(const char* elf) {
  adrc::embedded::AvrChip chip(elf);
  auto& marks = chip.marks();
  chip.run_until([&] { return !marks.empty() && marks.back().value == 0xFF; }, 200000000ULL, "benchmarking");
  if (!marks.empty() && marks[0].value == 0xEE)
    throw std::runtime_error(std::string(elf) + ": the firmware's self-check failed (AVR mul16 != mul16_portable)");
  if (marks.size() < 2 || marks[0].value != 0xF0 || marks[1].value != 0xF1)
    throw std::runtime_error(std::string(elf) + ": the firmware did not start with the calibration pair");
  Run r;
  r.overhead = marks[1].cycle - marks[0].cycle;
  for (std::size_t i = 2; i + 1 < marks.size(); i += 2) {
    const int a = marks[i].value, b = marks[i + 1].value;
    if (b != a + 1 || a % 2 != 1) throw std::runtime_error("unpaired marker " + std::to_string(a));
    r.stats[a].add(marks[i + 1].cycle - marks[i].cycle - r.overhead);
  }
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2 && argc != 3) {
    std::fprintf(stderr, "usage: %s BENCH_FIRMWARE.elf [BENCH_FIXED.elf]\n", argv[0]);
    return 2;
  }
  try {
    const Run run = measure(argv[1]);
    const std::uint64_t overhead = run.overhead;
    std::map<int, Stat> stats = run.stats;
    const double kF = 16e6, kBaseline = 3300;
    const Stat& base = stats[7];
    std::printf("ATmega328P cycles per step (simavr cycle counter, %llu steps each, marker overhead %llu "
                "subtracted)\n",
                static_cast<unsigned long long>(base.n), static_cast<unsigned long long>(overhead));
    std::printf("%-44s %7s %8s %7s %14s %12s %12s\n", "step", "min", "mean", "max", "max rate 16MHz",
                "/ 3300 base", "/ our C base");
    const struct {
      int marker;
      const char* name;
    } rows[] = {{1, "case study: adrc core (Gamma = diag(1,10))"},
                {3, "IWP: adrc core with G term (Gamma = [1,20])"},
                {5, "IWP: PI^2 wheel-speed loop"},
                {7, "case study: hand-written C baseline"}};
    for (const auto& r : rows) {
      const Stat& s = stats[r.marker];
      std::printf("%-44s %7llu %8.0f %7llu %11.0f Hz %12.3f %12.3f\n", r.name, static_cast<unsigned long long>(s.min),
                  s.mean(), static_cast<unsigned long long>(s.max), kF / double(s.max), double(s.max) / kBaseline,
                  double(s.max) / double(base.max));
    }
    const Stat &c = stats[1], &w = stats[3], &p = stats[5];
    std::printf("IWP controller + speed loop: max %llu cycles -> %.0f Hz\n",
                static_cast<unsigned long long>(w.max + p.max), kF / double(w.max + p.max));
    std::printf("goal: case study <= 3000 cycles: %s (%llu)\n", c.max <= 3000 ? "met" : "NOT met",
                static_cast<unsigned long long>(c.max));
    if (argc == 3) {
      Run fixed = measure(argv[2]);
      const Stat& fb = fixed.stats[7];
      std::printf("\nfixed-point core (%s; %llu steps each, marker overhead %llu subtracted)\n", argv[2],
                  static_cast<unsigned long long>(fb.n), static_cast<unsigned long long>(fixed.overhead));
      std::printf("%-44s %7s %8s %7s %14s %12s %12s\n", "step", "min", "mean", "max", "max rate 16MHz",
                  "/ 3300 base", "/ our C base");
      const struct {
        int marker;
        const char* name;
      } frows[] = {{1, "case study 10 kHz: fixed-point core"},
                   {3, "case study 2 kHz: fixed-point core"},
                   {7, "case study: hand-written C baseline"}};
      for (const auto& r : frows) {
        const Stat& s = fixed.stats[r.marker];
        std::printf("%-44s %7llu %8.0f %7llu %11.0f Hz %12.3f %12.3f\n", r.name,
                    static_cast<unsigned long long>(s.min), s.mean(), static_cast<unsigned long long>(s.max),
                    kF / double(s.max), double(s.max) / kBaseline, double(s.max) / double(fb.max));
      }
      const std::uint64_t fmax = std::max(fixed.stats[1].max, fixed.stats[3].max);
      std::printf("goal: fixed-point case study <= 1600 cycles: %s (%llu)\n", fmax <= 1600 ? "met" : "NOT met",
                  static_cast<unsigned long long>(fmax));
      std::printf("goal: fixed-point case study <= 3000 cycles: %s (%llu)\n", fmax <= 3000 ? "met" : "NOT met",
                  static_cast<unsigned long long>(fmax));
    }
    return 0;
  } catch (const std::exception& e) {
    std::printf("avr_cycles FAILED: %s\n", e.what());
    return 1;
  }
}

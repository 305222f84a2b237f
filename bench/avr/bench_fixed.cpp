// Cycle benchmark firmware of the fixed-point core for the ATmega328P (run by
// avr_cycles in simavr, like bench_firmware.cpp): one step at a time between
// two writes of GPIOR0.
//
//   markers 1/2   case study at 10 kHz, fixed-point step (generated header,
//                 embedded_case_study_10khz.toml)
//   markers 3/4   case study at 2 kHz, fixed-point step (embedded_case_study.toml)
//   markers 7/8   case study, hand-written float C baseline (baseline_step.c),
//                 the reference measured in the same run
//   0xF0/0xF1     an empty pair: the marker overhead, subtracted by the host
//   0xEE          the self-check failed: the AVR assembly mul16 differs from
//                 mul16_portable (fixed_point.hpp) on some input
//   0xFF          done
//
// The input is the decaying oscillation of bench_inputs.h, converted to
// the raw Q format outside the markers (a sensor would deliver raw counts).
#include <avr/io.h>
#include <stdint.h>

#include "bench_inputs.h"
#include "case_study_fixed.h"
#include "case_study_10khz_fixed.h"
#include "case_study_gains.h"

namespace c10 = embedded_case_study_10khz_diag_1_10_fixed;
namespace c2 = embedded_case_study_diag_1_10_fixed;
namespace cf = embedded_case_study_diag_1_10;  // the float header
namespace fx = adrc::core::fixed;

volatile int32_t sink;
volatile float amplitude = 0.02f;  // volatile: not folded

// mul16 (AVR assembly) against mul16_portable on edge values and 20000
// pseudo-random pairs (a 32-bit LCG); false on the first difference.
bool mul16_self_check() {
  const fx::q32 edge[] = {0, 1, -1, 255, 256, -256, 65535, 65536, -65536, 0x7FFFFFFFL, -0x7FFFFFFFL - 1, 0x00FF00FFL,
                          -0x00FF00FFL, 0x12345678L};
  const fx::q16 medge[] = {0, 1, -1, 255, 256, -256, 32767, -32767, -32767 - 1, 12345, -23456};
  for (fx::q32 x : edge)
    for (fx::q16 m : medge)
      if (fx::mul16(x, m) != fx::mul16_portable(x, m)) return false;
  uint32_t s = 12345u;
  for (int i = 0; i < 20000; ++i) {
    s = s * 1664525u + 1013904223u;
    const fx::q32 x = static_cast<fx::q32>(s);
    s = s * 1664525u + 1013904223u;
    const fx::q16 m = static_cast<fx::q16>(s >> 16);
    if (fx::mul16(x, m) != fx::mul16_portable(x, m)) return false;
  }
  return true;
}

int main() {
  const int kSteps = 500;
  if (!mul16_self_check()) {
    GPIOR0 = 0xEE;
    GPIOR0 = 0xFF;
    for (;;) {
    }
  }
  GPIOR0 = 0xF0;
  GPIOR0 = 0xF1;

  DecayingPhasor in(amplitude);

  c10::FixedController f10;
  c2::FixedController f2;
  // The baseline with the float gains of the 2 kHz design (float header).
  cs_baseline base = make_cs_baseline(cf::gains);

  for (int k = 0; k < kSteps; ++k) {
    float y, v;
    in.next(y, v);
    (void)v;

    const fx::q32 y10[1] = {fx::from_real(y, c10::kQy[0])}, y2[1] = {fx::from_real(y, c2::kQy[0])};
    fx::q32 u[1];
    GPIOR0 = 1;
    adrc::core::Status st = f10.step(y10, u);
    GPIOR0 = 2;
    sink = u[0] + st;

    GPIOR0 = 3;
    st = f2.step(y2, u);
    GPIOR0 = 4;
    sink = u[0] + st;

    GPIOR0 = 7;
    const float ub = cs_baseline_step(&base, y);
    GPIOR0 = 8;
    sink = static_cast<int32_t>(ub);
  }
  GPIOR0 = 0xFF;
  for (;;) {
  }
}

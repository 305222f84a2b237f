// Cross-compile check of the runtime core: instantiates the controller with
// the case study's and the IWP's dimensions in float (the chip's arithmetic)
// and links it without any C++ runtime. Built by avr-g++ for the ATmega328P and
// by arm-none-eabi-g++ for a Cortex-M4F; a compile or link error fails CTest.
#include "adrc/core/controller.hpp"

namespace {

using CaseStudy = adrc::core::Controller<float, 2, 1, 1, 1>;
using Iwp = adrc::core::Controller<float, 2, 1, 1, 1>;
using Mimo = adrc::core::Controller<float, 4, 2, 2, 2>;

// The gains live in a volatile-initialized object so the compiler cannot fold
// the step away.
CaseStudy::GainsType case_gains = {};
Mimo::GainsType mimo_gains = {};

volatile float sink;
volatile float source = 0.01f;

}  // namespace

int main() {
  case_gains.Phi[0][0] = 1.0f;
  case_gains.F[0][0] = source;
  case_gains.u_min[0] = -10.0f;
  case_gains.u_max[0] = 10.0f;
  case_gains.y_min[0] = -1e3f;
  case_gains.y_max[0] = 1e3f;
  CaseStudy c(case_gains);
  Iwp iwp(case_gains);
  Mimo mimo(mimo_gains);
  float y[1] = {source};
  float x[2] = {source, source};
  float u[1];
  float y2[2] = {source, source};
  float x4[4] = {source, source, source, source};
  float u2[2];
  unsigned char status = 0;
  for (int k = 0; k < 4; ++k) {
    status = static_cast<unsigned char>(status | c.step(y, u));
    sink = u[0];
    status = static_cast<unsigned char>(status | iwp.step(y, x, u));
    sink = u[0];
    status = static_cast<unsigned char>(status | mimo.step(y2, x4, u2));
    sink = u2[1];
  }
  c.reset();
  return status;
}

// The case study of Kang, Paek & Rim (2022), section 2.2, on an Arduino Uno:
// the error-based ADRC with Gamma = diag(1, 10) (eqs. 15-18) sampled at 2 kHz
// with a forward-Euler ESO. The plant of eq. (15) is a mathematical example,
// so this sketch is a template for any second-order plant: it reads the output
// error y on A0 (0..5 V mapped to -2..2) and writes u (-10..10) as PWM on pin
// 9 (0..255), for a plant emulated on another board or a scope.
//
// case_study_gains.h is generated, not written by hand:
//   adrc design scenarios/embedded_case_study.toml --emit-header case_study_gains.h
//        --y-min -2 --y-max 2   (one command line)
// (arduino/assemble_library.cmake puts it next to this sketch; docs/embedded.md).
#include <adrc.h>

#include "case_study_gains.h"

namespace gains = embedded_case_study_diag_1_10;

const uint8_t kInputPin = A0;
const uint8_t kOutputPin = 9;
const float kYPerCount = 4.0f / 1023.0f;  // A0 count -> y in [-2, 2]

gains::ControllerType adrc_ctl(gains::gains);
const unsigned long kTsMicros = static_cast<unsigned long>(gains::gains.Ts * 1e6f + 0.5f);
unsigned long next_sample = 0;
uint8_t last_status = 0;

void setup() {
  Serial.begin(115200);
  pinMode(kOutputPin, OUTPUT);
  Serial.println(F("adrc case study: Gamma = diag(1,10), Ts = 0.5 ms"));
  next_sample = micros();
}

void loop() {
  while (static_cast<long>(micros() - next_sample) < 0) {
  }
  next_sample += kTsMicros;
  const float y[gains::NY] = {analogRead(kInputPin) * kYPerCount - 2.0f};
  float u[gains::NU];
  const adrc::core::Status st = adrc_ctl.step(y, u);
  const float lo = gains::gains.u_min[0], hi = gains::gains.u_max[0];
  analogWrite(kOutputPin, static_cast<int>((u[0] - lo) / (hi - lo) * 255.0f + 0.5f));
  if (st != last_status) {  // report saturation and faults as they change
    last_status = st;
    Serial.println(st);
  }
}

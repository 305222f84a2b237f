// Inertia wheel pendulum stabilization on an Arduino Uno: the error-based
// ADRC of Kang, Paek & Rim (2022), section 3, with Gamma = [1, 20] (eq. 23),
// sampled at 1 ms, and the PI^2 wheel-speed loop of eq. (24).
//
// Each millisecond: read the tilt and the gyro (MPU-6050 over I2C, tilt from a
// complementary filter) and the wheel speed (quadrature encoder), run one ADRC
// step (u = commanded wheel acceleration), turn u into a motor current command
// with the PI^2 speed loop, and drive the motor (PWM + direction). A sensor
// reading that is NaN or outside the generated range (|tilt| > 0.5 rad, |gyro|
// > 35 rad/s) makes the step hold its output and raise kInputFault; the
// sketch then switches the motor off.
//
// iwp_gains.h is generated, not written by hand:
//   adrc design scenarios/embedded_iwp.toml --emit-header iwp_gains.h
//        --y-min -0.5 --y-max 0.5 --x-min -0.5,-35 --x-max 0.5,35   (one command line)
// (arduino/assemble_library.cmake puts it next to this sketch; docs/embedded.md).
// Adapt the hardware constants below to your build before the first run.
#include <Wire.h>
#include <adrc.h>

#include "iwp_gains.h"

namespace gains = embedded_iwp_1_20;

// ---- hardware -------------------------------------------------------------
const uint8_t kMpuAddress = 0x68;  // MPU-6050, AD0 low
const uint8_t kPwmPin = 9;         // motor driver PWM (Timer1, 490 Hz by default)
const uint8_t kDirPin = 8;         // motor driver direction
const uint8_t kEncoderA = 2;       // wheel encoder channel A (INT0)
const uint8_t kEncoderB = 3;       // wheel encoder channel B
const float kCountsPerRad = 1336.0f / 6.2831853f;        // encoder counts per wheel revolution / 2 pi
const float kAmpsFullScale = 1.0f;                       // motor current at 100 % PWM [A]
const float kGyroRadPerLsb = (250.0f / 32768.0f) * 0.017453293f;  // +-250 deg/s range
const float kTiltOffset = 0.0f;    // tilt reading when balanced [rad]: calibrate
const float kFilter = 0.98f;       // complementary filter: gyro weight
const int kGyroAxis = 0;           // gyro axis about the pivot (0 = x, 1 = y, 2 = z)

// ---- controller -----------------------------------------------------------
gains::ControllerType adrc_ctl(gains::gains);
adrc::iwp::Pi2SpeedLoop speed_loop(adrc::iwp::paper_pi2_gains(gains::gains.Ts, kAmpsFullScale));
const unsigned long kTsMicros = static_cast<unsigned long>(gains::gains.Ts * 1e6f + 0.5f);

volatile long encoder_count = 0;
long last_count = 0;
float tilt = 0.0f;
unsigned long next_sample = 0;
unsigned int telemetry = 0;

void on_encoder() { encoder_count += digitalRead(kEncoderB) ? -1 : 1; }

int16_t read16() {
  const int hi = Wire.read();
  const int lo = Wire.read();
  return static_cast<int16_t>((hi << 8) | lo);
}

// Tilt [rad] and its rate [rad/s]; NaN if the sensor does not answer.
void read_tilt(float& theta, float& gyro) {
  Wire.beginTransmission(kMpuAddress);
  Wire.write(0x3B);  // ACCEL_XOUT_H
  if (Wire.endTransmission(false) != 0 || Wire.requestFrom(kMpuAddress, static_cast<uint8_t>(14)) != 14) {
    theta = gyro = NAN;
    return;
  }
  int16_t raw[7];
  for (int i = 0; i < 7; ++i) raw[i] = read16();  // ax ay az temp gx gy gz
  gyro = raw[4 + kGyroAxis] * kGyroRadPerLsb;
  const float accel_tilt = atan2(static_cast<float>(raw[1]), static_cast<float>(raw[2]));
  tilt = kFilter * (tilt + gyro * gains::gains.Ts) + (1.0f - kFilter) * accel_tilt;
  theta = tilt - kTiltOffset;
}

void drive(float amps) {
  float duty = amps / kAmpsFullScale;
  digitalWrite(kDirPin, duty < 0 ? LOW : HIGH);
  if (duty < 0) duty = -duty;
  if (duty > 1) duty = 1;
  analogWrite(kPwmPin, static_cast<int>(duty * 255.0f + 0.5f));
}

void setup() {
  Serial.begin(115200);
  pinMode(kDirPin, OUTPUT);
  pinMode(kEncoderA, INPUT_PULLUP);
  pinMode(kEncoderB, INPUT_PULLUP);
  attachInterrupt(digitalPinToInterrupt(kEncoderA), on_encoder, RISING);
  Wire.begin();
  Wire.setClock(400000);
  Wire.beginTransmission(kMpuAddress);
  Wire.write(0x6B);  // PWR_MGMT_1: wake up
  Wire.write(0);
  Wire.endTransmission();
  drive(0);
  Serial.println(F("adrc IWP: Gamma = [1,20], Ts = 1 ms; hold the pendulum upright"));
  next_sample = micros();
}

void loop() {
  while (static_cast<long>(micros() - next_sample) < 0) {
  }
  next_sample += kTsMicros;

  float theta, gyro;
  read_tilt(theta, gyro);
  noInterrupts();
  const long count = encoder_count;
  interrupts();
  const float omega = (count - last_count) / (kCountsPerRad * gains::gains.Ts);
  last_count = count;

  // The regulation error: reference upright, so y = theta, x = [theta, theta'].
  const float y[gains::NY] = {theta};
  const float x[gains::NX] = {theta, gyro};
  float u[gains::NU];
  const adrc::core::Status st = adrc_ctl.step(y, x, u);
  if (adrc::core::is_fault(st)) {
    drive(0);  // fallen over or a sensor fault: motor off, start again from rest
    speed_loop.reset();
    adrc_ctl.reset();
  } else {
    drive(speed_loop.step(u[0], omega));
  }

  if (++telemetry == 200) {  // every 0.2 s
    telemetry = 0;
    Serial.print(theta, 4);
    Serial.print(' ');
    Serial.print(u[0], 2);
    Serial.print(' ');
    Serial.println(st);
  }
}

// Which way a result is better, for every described output: the simulation
// metrics (sim/metrics.hpp) and the loop analysis's outputs (loop_outputs.hpp).
// The robust study's worst sample, the worst-case search and the tuner read it.
#pragma once

#include <cmath>

namespace adrc::design {

// lower: the largest value is the worst (IAE, Ms, ...); higher: the smallest
// (margins, stable); magnitude: the largest |value| (a signed error); none:
// no worse direction (frequencies, bands, counts).
enum class Sense { lower, higher, magnitude, none };

// How bad a value is, larger being worse (Sense::none: the value itself).
constexpr double badness(Sense s, double v) {
  return s == Sense::higher ? -v : s == Sense::magnitude ? (v < 0 ? -v : v) : v;
}

}  // namespace adrc::design

// Code generation: the gains of one sampled design as a self-contained C++14
// header for the runtime core (`adrc design FILE --emit-header OUT.h`), for
// firmware (avr-gcc 5.4, arm-none-eabi-gcc) and the Arduino library. The
// header includes only "adrc/core/static_controller.hpp" and defines, in a
// namespace named after the scenario and the Gamma case (or HeaderOptions::name):
//
//   typedef float Scalar;                         // or double
//   constexpr unsigned NX, NQ, NU, NY;
//   typedef adrc::core::Gains<Scalar, NX, NQ, NU, NY> GainsType;
//   template <int = 0> struct Holder { static constexpr GainsType gains = {...}; };
//   static constexpr const GainsType& gains = Holder<>::gains;  // Phi, Gam, Lp, M, Ct, F, G, limits, Ts
//   typedef adrc::core::StaticController<GainsType, Holder<>::gains> ControllerType;
//
// (the gains are a compile-time constant of the controller, which folds their
// structural zeros and ones away).
//
// with a comment recording the scenario, Gamma, Ts and the design's poles.
// Every number is printed so that it reads back bit-exactly: %.9g with an f
// suffix for float (9 significant digits round-trip binary32), %.17g for
// double; -0 keeps its sign. Decimal rather than hex-float literals because
// hex floats are not C++14 (avr-gcc 5.4 -std=c++14 -Wpedantic rejects them).
//
// The emitter refuses, with ScenarioError naming the source, the case, the
// field, the value and what was expected:
//   - a continuous design (no [sampling] Ts): the core runs at a fixed Ts;
//   - a sampled closed loop that is not asymptotically stable (spectral
//     radius of the linearized sampled loop >= 1);
//   - a Ts that the scalar type cannot represent as a positive normal number;
//   - input limits that are not set or not finite (the chip needs a bound);
//   - a gain that is not finite in the scalar type (e.g. overflows float);
//   - a measurement range with the wrong size, a non-finite bound or min >= max.
#pragma once

#include <string>
#include <vector>

#include "adrc/design/design.hpp"
#include "adrc/scenario/scenario.hpp"
#include "adrc/scenario/text_file.hpp"  // write_text_file

namespace adrc::codegen {

enum class HeaderScalar { float32, float64 };

struct HeaderOptions {
  HeaderScalar scalar = HeaderScalar::float32;
  // C++ namespace of the generated constants; empty: make_header_name(s, c).
  std::string name;
  // Valid measurement ranges written into the gains (the controller holds
  // its output and raises kInputFault outside them). Empty: +-the largest
  // finite value of the scalar type, so only NaN and +-Inf fault.
  std::vector<double> y_min, y_max;  // NY each
  std::vector<double> x_min, x_max;  // NX each (the measured state error, G term)
  // Recorded in the header's comment (e.g. the command line); may be empty.
  std::string generator;
};

// A C++ identifier from the scenario's and the case's names:
// "paper_iwp" + "[1,20]" -> "paper_iwp_1_20".
std::string make_header_name(const scenario::Scenario& s, const scenario::GammaCase& c);

// The header text for design d of case c (d = design_case(s, c)).
std::string emit_header(const scenario::Scenario& s, const scenario::GammaCase& c, const design::Design& d,
                        const HeaderOptions& o = {});

}  // namespace adrc::codegen

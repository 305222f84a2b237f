// Code generation for the fixed-point runtime core (docs/fixed_point.md):
// `adrc design FILE --emit-header OUT.h --fixed-point` writes one sampled
// design as a self-contained C++14 header that includes only
// "adrc/core/fixed_point.hpp" and defines, in a namespace named
// make_header_name + "_fixed" (so it can sit beside the float header) or
// HeaderOptions::name:
//
//   constexpr int kQy[NY], kQx[NX], kQu[NU], kQe[NE], kQnu[NY], kQacc[NU];
//                          // (kQu = kQacc: u leaves in its sum's format)
//                          // Q formats: a real v is the int32 round(v 2^Q)
//   constexpr double kBoundE[NE];      // proven bound of the ESO state
//   constexpr double kStepErrorE[NE], kStepErrorU[NU];
//                          // one-step error bound against exact arithmetic
//                          // with the exact gains (worst case over the bounds)
//   constexpr double kRoundErrorE[NE], kRoundErrorU[NU];
//                          // the same with the quantized gains (rounding only)
//   class FixedController { Status step(y, [x,] u); reset(); ... };
//
// step() is straight-line code with the gains as int16 literals: the
// structural zeros of Phi, Gam, Lp, M, Ct, F and G are not emitted, the ones
// are plain (shifted) adds.
//
// Ranges (the method, docs/fixed_point.md): the ESO is an LTI system driven
// by the applied u (|u| <= the limits) and the measurement y (|y| <= the
// --y-min/--y-max range): predictor e+ = (Phi - Lp Ct) e + Gam u + Lp y,
// current e+ = Phi (I - M Ct) e + Phi M y + Gam u. Its l1 (peak-to-peak)
// gain, summed from the impulse response with a proven geometric tail,
// bounds |e_i| for every admissible input sequence from e(0) = 0. Each Q
// format leaves a factor 2 of headroom over the bound of every partial sum.
//
// Refusals (ScenarioError naming the source, the case, the field, the value
// and what was expected): everything the float emitter refuses, plus a
// missing --y-min/--y-max (or --x-min/--x-max with a G term), an observer
// whose error dynamics are not Schur stable, and a bound above 2^30.
#pragma once

#include <string>

#include "adrc/design/design.hpp"
#include "adrc/codegen/emit_header.hpp"
#include "adrc/scenario/scenario.hpp"

namespace adrc::codegen {

// The fixed-point header text for design d of case c (d = design_case(s, c)).
// Uses o.name, o.y_min/o.y_max (required), o.x_min/o.x_max (required with a
// G term) and o.generator; o.scalar is ignored.
std::string emit_fixed_header(const scenario::Scenario& s, const scenario::GammaCase& c, const design::Design& d,
                              const HeaderOptions& o);

}  // namespace adrc::codegen

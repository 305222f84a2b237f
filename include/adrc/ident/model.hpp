// Model structures of an identification: the process models of MATLAB's
// procest and ADRC's integrator chain.
//
// Process models (procest's type codes, and names):
//   P1D  fopdt              Kp e^{-Td s} / (1 + Tp1 s)
//   P2D  sopdt              Kp e^{-Td s} / ((1 + Tp1 s)(1 + Tp2 s))
//   P2DU sopdt-underdamped  Kp e^{-Td s} / (1 + 2 Zeta Tw s + (Tw s)^2), 0 < Zeta <= 1
//   P1DI integrating        Kp e^{-Td s} / (s (1 + Tp1 s))
// Without D the dead time is 0 and not estimated (P1, P2, P2U, P1I); a Z
// multiplies a second-order or integrating model by (1 + Tz s) (P2DZ,
// P2DUZ, P1DIZ; P1DZ has a direct feedthrough and is not offered). Each
// experiment adds its y0, the output at rest: the model starts at rest at
// the experiment's first input u(t0) (its equilibrium, or for an integrating
// model a constant output) and is driven by u - u(t0).
//
// ADRC's own, `adrc:N`: y^(N) = b0 u + f0, the integrator chain of the ESO's
// design model (b0 the input gain). `adrc:N:poles` also estimates the
// denominator s^N + a_{N-1} s^{N-1} + ... + a_0 (its poles), and known poles
// can be given instead (ModelSpec::known_poles). Each experiment adds its
// initial state x0 = (y, y', ..., y^(N-1)) at t0 and f0, a constant total
// disturbance.
#pragma once

#include <string>
#include <vector>

#include "adrc/design/types.hpp"

namespace adrc::ident {

struct ModelSpec {
  enum class Kind { process, chain } kind = Kind::process;
  int order = 1;             // poles: 1 or 2 (process), N (chain, 1..8)
  bool delay = true;         // D: Td estimated
  bool integrating = false;  // I
  bool underdamped = false;  // U
  bool zero = false;         // Z
  bool estimate_poles = false;     // adrc:N:poles
  design::ComplexVector known_poles;  // adrc:N with given poles (N of them, conjugate pairs)
};

// "fopdt", "sopdt", "sopdt-underdamped", "integrating" (optionally with
// "-zero"), a procest code ("P1D", "P2DUZ", ...), "adrc:N", "adrc:N:poles".
// A DataError naming the text and the accepted spellings otherwise.
ModelSpec parse_model(const std::string& text);

// The procest code, or "adrc:N" / "adrc:N:poles".
std::string model_name(const ModelSpec& m);
// One line: the model's formula.
std::string model_formula(const ModelSpec& m);

struct ParameterInfo {
  std::string name;
  double lower, upper;  // bounds (-inf/inf: none)
  std::string meaning;
  bool strict = false;  // lower excluded (a time constant): the fit keeps it above 1e-6 of the median step
};

// The model's own parameters, in order (theta).
std::vector<ParameterInfo> model_parameters(const ModelSpec& m);
// Each experiment's own (eta): y0, or x0_0..x0_{N-1} and f0.
std::vector<ParameterInfo> experiment_parameters(const ModelSpec& m);

// The model as x' = A x + B u, y = C x (u: the input, after u - u(t0) for a
// process model), and its dead time.
struct LtiModel {
  design::Matrix A, B, C;
  double delay = 0;
};
LtiModel to_lti(const ModelSpec& m, const std::vector<double>& theta);

}  // namespace adrc::ident

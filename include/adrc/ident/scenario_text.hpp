// An identified model as a scenario (docs/scenarios.md), for adrc design,
// run and robust:
//   [plant]        ADRC's design model: the integrator chain of the model's
//                  order (its poles without the zero), b0 its high-frequency
//                  gain (Kp/Tp1, Kp/(Tp1 Tp2), Kp/Tw^2, the integrating
//                  model's Kp/Tp1; adrc:N's own b0);
//   [lq], [observer]  Gao's bandwidth parameterization: controller poles at
//                  -omega_c (design/bandwidth.hpp), observer poles at -omega_o;
//   [sampling]     Ts the data's median step; [simulation] a sampled loop
//                  whose true plant is the fitted model as equations, its
//                  dead time the loop's input_delay;
//   [uncertainty]  a truncated normal per model parameter, mean the
//                  estimate, std its standard error (independent draws: the
//                  estimates' correlations are not carried), so adrc robust
//                  checks the design against what the data left open.
// The model is in deviations from the experiment's rest (u - u(t0), y - y0).
// A poor fit's warnings are written into the file as comments.
#pragma once

#include <string>
#include <vector>

#include "adrc/ident/identify.hpp"

namespace adrc::ident {

struct ScenarioChoices {
  std::string name;               // the scenario's name
  std::vector<std::string> data;  // the data files, for the header comment
  double omega_c = 0;             // 0: 1 / (Tp1 + Tp2 + Tw + 2 Td), or 10 / the data's span for adrc:N
  double omega_o = 0;             // 0: 4 omega_c
  int samples = 200;              // [uncertainty] samples
};

// b0 and the chain's order of the fitted model.
struct ChainModel {
  int order = 1;
  double b0 = 0;
};
ChainModel chain_model(const IdentifyResult& r);

// The scenario's TOML text.
std::string scenario_text(const IdentifyResult& r, const ScenarioChoices& c);

}  // namespace adrc::ident

// adrc for Arduino: the runtime core of the adrc library (error-based ADRC of
// Kang, Paek & Rim 2022, eqs. 4-7) and the IWP's PI^2 wheel-speed loop.
//
//   #include <adrc.h>
//   #include "iwp_gains.h"   // adrc design scenarios/embedded_iwp.toml --emit-header iwp_gains.h
//   embedded_iwp_1_20::ControllerType ctl(embedded_iwp_1_20::gains);
//   adrc::core::Status st = ctl.step(y, x, u);   // once per Ts
//
// A deployed loop (docs/embedded.md, "Engage, hand-back, rate limit"):
//   ctl.disengage();                  // manual: step() holds u, kDisengaged
//   ctl.track(y, x, u_manual);        // each sample while manual: the ESO follows
//   ctl.engage(y, x, u_manual, u);    // manual -> ADRC: u = u_manual (bumpless)
//   const float du[1] = {0.1f};       // |u(k) - u(k-1)| <= 0.1 (kRateLimited)
//   ctl.set_rate_limit(du);
//   ctl.held_output();                // ADRC -> manual: start from the last u
//
// The core headers under src/adrc/core/ are copied from the adrc repository's
// include/adrc/core/ by arduino/assemble_library.cmake; they are not kept
// twice in the repository (docs/embedded.md).
#ifndef ADRC_ARDUINO_ADRC_H
#define ADRC_ARDUINO_ADRC_H

#include "adrc/core/controller.hpp"
#include "adrc/core/status.hpp"
#include "adrc_pi2.h"

#endif

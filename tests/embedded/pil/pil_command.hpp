// The firmware side of ChipLink::Command (chip_link.hpp), shared by the
// ATmega328P and Cortex-M4F PIL firmware: one call of the runtime core per
// frame (issue 27's step, track, engage, set_rate_limit). After track and
// set_rate_limit, u is the held output. Target code: C++14, no library.
#pragma once

#include "adrc/core/status.hpp"

namespace adrc_pil {

template <class Ctl, typename T, unsigned NY, unsigned NX, unsigned NU>
inline adrc::core::Status run_command(Ctl& ctl, unsigned char cmd, bool measured, const T (&y)[NY], const T (&x)[NX],
                                      const T (&ua)[NU], T (&u)[NU]) {
  adrc::core::Status st = 0;
  if (cmd == 0)
    st = measured ? ctl.step(y, x, u) : ctl.step(y, u);
  else if (cmd == 1)
    st = measured ? ctl.track(y, x, ua) : ctl.track(y, ua);
  else if (cmd == 2)
    st = measured ? ctl.engage(y, x, ua, u) : ctl.engage(y, ua, u);
  else
    ctl.set_rate_limit(ua);
  if (cmd == 1 || cmd == 3)
    for (unsigned i = 0; i < NU; ++i) u[i] = ctl.held_output()[i];
  return st;
}

}  // namespace adrc_pil

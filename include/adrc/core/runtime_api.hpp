// The deployed-controller API shared by Controller and StaticController
// (issue 27, docs/embedded.md): step, engage (manual -> ADRC, bumpless),
// track (the ESO fed the applied manual u), the hand-back (disengage(),
// held_output(), last_status(), in EsoState) and the rate limit.
//
// D provides run(y, x, u, du, target, u_track), which is detail::eso_step on
// its gains and state.
#pragma once

#include "adrc/core/eso_step.hpp"
#include "adrc/core/status.hpp"

namespace adrc {
namespace core {
namespace detail {

template <typename D, typename T, unsigned NX, unsigned NE, unsigned NU, unsigned NY>
class RuntimeApi : public EsoState<T, NE, NU> {
 public:
  // Output-feedback step: y is the measured output error y - C r. While
  // disengaged: u held, the state untouched, kDisengaged.
  Status step(const T (&y)[NY], T (&u)[NU]) { return step_impl(y, nullptr, u); }
  // Step with a measured state error x - r for the G term (eq. 23).
  Status step(const T (&y)[NY], const T (&x)[NX], T (&u)[NU]) { return step_impl(y, x, u); }

  // Manual -> ADRC at this sample, in place of step(): the extended estimate
  // absorbs u_applied - u(e) (bumpless.hpp), so u, the first ADRC output,
  // equals u_applied within the bound stated there (and the input limits:
  // a u_applied outside them gives the limit). The rate limit, if set, is
  // taken from u_applied. On a fault (bad y, F_q F_q' singular) u is held,
  // the controller stays disengaged and the status says why.
  Status engage(const T (&y)[NY], const T (&u_applied)[NU], T (&u)[NU]) { return engage_impl(y, nullptr, u_applied, u); }
  Status engage(const T (&y)[NY], const T (&x)[NX], const T (&u_applied)[NU], T (&u)[NU]) {
    return engage_impl(y, x, u_applied, u);
  }

  // While manual: one ESO update on the measurement and the applied manual u
  // (eq. 4 with u = u_applied), so that the plant-state estimate is current
  // at engage(). A non-finite u_applied is kInputFault.
  Status track(const T (&y)[NY], const T (&u_applied)[NU]) { return track_impl(y, nullptr, u_applied); }
  Status track(const T (&y)[NY], const T (&x)[NX], const T (&u_applied)[NU]) { return track_impl(y, x, u_applied); }

 protected:
  Status engage_impl(const T (&y)[NY], const T* x, const T (&u_applied)[NU], T (&u)[NU]) {
    for (unsigned i = 0; i < NU; ++i)
      if (!is_finite(u_applied[i])) return this->done(hold(kInputFault, this->u_hold_, u));
    const Status s = self().run(y, x, u, this->rate_limit(), u_applied, nullptr);
    if (!is_fault(s)) this->engaged_ = true;
    return this->done(s);
  }

 private:
  D& self() { return *static_cast<D*>(this); }
  Status step_impl(const T (&y)[NY], const T* x, T (&u)[NU]) {
    if (!this->engaged_) return this->done(hold(kDisengaged, this->u_hold_, u));
    return this->done(self().run(y, x, u, this->rate_limit(), nullptr, nullptr));
  }
  Status track_impl(const T (&y)[NY], const T* x, const T (&u_applied)[NU]) {
    T u[NU];
    return this->done(self().run(y, x, u, nullptr, nullptr, u_applied));
  }
};

}  // namespace detail
}  // namespace core
}  // namespace adrc

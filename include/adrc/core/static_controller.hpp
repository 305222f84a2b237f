// The runtime controller with its gains as a compile-time constant: the
// generated header's `static constexpr` gains (adrc design --emit-header) are
// a template argument, so every structural zero and one of the sampled ESO
// (Phi = I + A~ Ts, B~u, C~ = [C 0]) and of F is folded away by the compiler
// and each gain is an immediate operand. Same algorithm and results as
// Controller (detail::eso_step); on a chip without an FPU it saves the
// run-time tests of Sum and the loads of the gains.
//
//   static constexpr GainsType gains = {...};
//   adrc::core::StaticController<GainsType, gains> ctl(gains);
#pragma once

#include "adrc/core/eso_step.hpp"
#include "adrc/core/runtime_api.hpp"
#include "adrc/core/gains.hpp"
#include "adrc/core/status.hpp"

namespace adrc {
namespace core {

template <typename GainsT, const GainsT& G>
class StaticController : public detail::RuntimeApi<StaticController<GainsT, G>, typename GainsT::Scalar, GainsT::kNX,
                                                   GainsT::kNE, GainsT::kNU, GainsT::kNY> {
 public:
  typedef GainsT GainsType;
  typedef typename GainsT::Scalar T;
  static constexpr unsigned NX = GainsT::kNX, NU = GainsT::kNU, NY = GainsT::kNY, NE = GainsT::kNE;

  // The argument must be G itself; it is taken for the same call as Controller's.
  explicit StaticController(const GainsT&) {}
  StaticController() {}

  const GainsT& gains() const { return G; }

 private:
  friend class detail::RuntimeApi<StaticController, T, NX, NE, NU, NY>;
  Status run(const T (&y)[NY], const T* x, T (&u)[NU], const T* du, const T* target, const T* u_track) {
    return detail::eso_step<true>(G, this->xhat_, this->u_hold_, y, x, u, du, target, u_track);
  }
};

}  // namespace core
}  // namespace adrc

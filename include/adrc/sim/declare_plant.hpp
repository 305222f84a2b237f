// declare<P>(info, make): completes a PlantInfo from a compiled plant struct
// P (the plant concept of sim/plant.hpp) and a factory P make(values). It
// fills the simulator dispatch (Simulator<P, NX, NQ> for the design's q =
// 1..NX extended states, NX = P::NM, the measured state's size, unless P
// declares NX) and the run-time-size f and h used for linearization, and
// checks that the declared channels match P's sizes.
#pragma once

#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

#include "adrc/sim/plant_registry.hpp"
#include "adrc/sim/simulator.hpp"

namespace adrc::sim {

namespace detail {

template <class P, class = void>
struct design_order {
  static constexpr unsigned value = P::NM;
};
template <class P>
struct design_order<P, std::void_t<decltype(P::NX)>> {
  static constexpr unsigned value = P::NX;
};

template <class P, unsigned NX, unsigned NQ = 1>
Result simulate_q(const P& plant, unsigned q, const design::Design& d, const SimOptions& o) {
  if (q == NQ) return Simulator<P, NX, NQ>(plant, d, o).run();
  if constexpr (NQ < NX) {
    return simulate_q<P, NX, NQ + 1>(plant, q, d, o);
  } else {
    throw SimError("simulation: q = " + std::to_string(q) + " extended states not supported (1 to n = " +
                   std::to_string(NX) + ")");
  }
}

// out = g(x) for a plant map g(const double (&)[NIn], double (&)[NOut]) given pointers.
template <unsigned NIn, unsigned NOut, class G>
void map_arrays(const double* x, double* out, G g) {
  double xx[NIn], yy[NOut];
  for (unsigned i = 0; i < NIn; ++i) xx[i] = x[i];
  g(xx, yy);
  for (unsigned i = 0; i < NOut; ++i) out[i] = yy[i];
}

}  // namespace detail

template <class P>
PlantInfo declare(PlantInfo info, P (*make)(const ParameterValues&)) {
  static_assert(is_plant_v<P>, "P must model the plant concept of sim/plant.hpp");
  constexpr unsigned NX = detail::design_order<P>::value;
  const auto mismatch = [&](const char* what, std::size_t declared, unsigned compiled) {
    if (declared != compiled)
      throw std::logic_error("plant \"" + info.name + "\" declares " + std::to_string(declared) + " " + what +
                             ", its struct has " + std::to_string(compiled));
  };
  mismatch("states", info.states.size(), P::N);
  mismatch("inputs", info.inputs.size(), P::NU);
  mismatch("outputs", info.outputs.size(), P::NY);
  mismatch("disturbances", info.disturbances.size(), P::ND);
  mismatch("measured states", info.measured.size(), P::NM);
  const std::string name = info.name;
  info.simulate = [make, name](const ParameterValues& v, const design::Design& d, const SimOptions& o) {
    const auto n = static_cast<unsigned>(d.lq.K.cols());
    const auto q = static_cast<unsigned>(d.aug.A.rows()) - n;
    const auto m = static_cast<unsigned>(d.lq.K.rows()), r = static_cast<unsigned>(d.aug.C.rows());
    if (n != NX || m != P::NU || r != P::NY)
      throw SimError("simulation: plant \"" + name + "\" runs under designs with n = " + std::to_string(NX) +
                     ", m = " + std::to_string(P::NU) + ", r = " + std::to_string(P::NY) + "; the design has n = " +
                     std::to_string(n) + ", m = " + std::to_string(m) + ", r = " + std::to_string(r));
    return detail::simulate_q<P, NX>(make(v), q, d, o);
  };
  info.f = [make](const ParameterValues& v, double t, const double* x, const double* u, const double* d,
                  double* dx) {
    const P p = make(v);
    double xx[P::N], uu[P::NU], dd[P::ND], out[P::N];
    for (unsigned i = 0; i < P::N; ++i) xx[i] = x[i];
    for (unsigned i = 0; i < P::NU; ++i) uu[i] = u[i];
    for (unsigned i = 0; i < P::ND; ++i) dd[i] = d[i];
    p(t, xx, uu, dd, out);
    for (unsigned i = 0; i < P::N; ++i) dx[i] = out[i];
  };
  info.h = [make](const ParameterValues& v, const double* x, double* y) {
    const P p = make(v);
    detail::map_arrays<P::N, P::NY>(x, y, [&](const auto& a, auto& b) { p.output(a, b); });
  };
  info.measured_state = [make](const ParameterValues& v, const double* x, double* xm) {
    const P p = make(v);
    detail::map_arrays<P::N, P::NM>(x, xm, [&](const auto& a, auto& b) { p.measured_state(a, b); });
  };
  return info;
}

}  // namespace adrc::sim

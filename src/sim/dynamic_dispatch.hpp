// Run-time sizes of a DynamicModel to the simulator's fixed template sizes.
//
// Two paths (simulate_dynamic in dynamic_plant.cpp picks one):
//  - fixed: Simulator<DynamicPlant<n, m, r, 4>, n, q> for n <= kFixedMaxN, q <= n,
//    m, r <= 2 when the plant's n is the design's; one translation unit per n
//    (dynamic_n1.cpp ... dynamic_n4.cpp) so they build in parallel. The
//    disturbance input is zero-padded to kFixedMaxP channels.
//  - padded (dynamic_padded.cpp): everything else up to the limits of
//    dynamic_plant.hpp, in one instantiation at the largest sizes, with the
//    plant's state, inputs, outputs and disturbances and the design's gains
//    zero-padded (design::pad_design); the padding is removed from the trace
//    and the metrics afterwards.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "adrc/sim/dynamic_plant.hpp"
#include "adrc/sim/simulator.hpp"

namespace adrc::sim::detail {

// ADRC_SIM_FIXED_MAX_N (CMake; 4, or 0 in the WebAssembly build, where the
// fixed grid would be 40% of the module): the largest n on the fixed path.
#ifndef ADRC_SIM_FIXED_MAX_N
#define ADRC_SIM_FIXED_MAX_N 4
#endif
inline constexpr unsigned kFixedMaxN = ADRC_SIM_FIXED_MAX_N, kFixedMaxM = 2, kFixedMaxR = 2, kFixedMaxP = 4;
static_assert(kFixedMaxN <= 4, "dynamic_n1.cpp ... dynamic_n4.cpp hold n <= 4");

// The plant concept of sim/plant.hpp around a DynamicModel; copies clone it,
// so every Simulator evaluates a model of its own. The model may have fewer
// states and outputs than N and NY: the rest of dx and y is zero (padding).
template <unsigned N_, unsigned NU_, unsigned NY_, unsigned ND_>
struct DynamicPlant {
  static constexpr unsigned N = N_, NU = NU_, NY = NY_, ND = ND_, NM = N_;
  std::unique_ptr<DynamicModel> model;

  explicit DynamicPlant(const DynamicModel& m) : model(m.clone()) {}
  DynamicPlant(const DynamicPlant& o) : model(o.model->clone()) {}
  DynamicPlant& operator=(const DynamicPlant& o) {
    if (this != &o) model = o.model->clone();
    return *this;
  }
  void operator()(double t, const double (&x)[N], const double (&u)[NU], const double (&d)[ND],
                  double (&dx)[N]) const {
    model->f(t, x, u, d, dx);
    for (unsigned i = model->n; i < N; ++i) dx[i] = 0.0;
  }
  void output(const double (&x)[N], double (&y)[NY]) const {
    model->h(x, y);
    for (unsigned i = model->r; i < NY; ++i) y[i] = 0.0;
  }
  void measured_state(const double (&x)[N], double (&xm)[NM]) const {
    for (unsigned i = 0; i < N; ++i) xm[i] = x[i];
  }
};

// Keeps the columns `cols` (in that order) of the row-major matrix v with
// `ncols` columns; ncols becomes cols.size().
void keep_columns(std::vector<double>& v, std::size_t& ncols, const std::vector<std::size_t>& cols);

// 0, 1, ..., k - 1.
std::vector<std::size_t> first_columns(std::size_t k);

// o.disturbance must be empty or have one signal per disturbance input of the plant.
void check_disturbance_count(const SimOptions& o, std::size_t p);

struct DynamicCall {
  const DynamicModel& model;
  const design::Design& d;
  const SimOptions& o;
  unsigned q, m, r;
};

template <unsigned N, unsigned Q, unsigned M, unsigned R>
Result run_dynamic(const DynamicCall& c) {
  constexpr unsigned P = kFixedMaxP;
  const std::size_t p = c.model.p;
  SimOptions o = c.o;
  check_disturbance_count(o, p);
  if (!o.disturbance.empty()) o.disturbance.resize(P);
  Result res = Simulator<DynamicPlant<N, M, R, P>, N, Q>(DynamicPlant<N, M, R, P>(c.model), c.d, o).run();
  Trace& tr = res.trace;
  if (tr.nd == P && p < P) keep_columns(tr.d, tr.nd, first_columns(p));  // drop the padding columns
  return res;
}

template <unsigned N, unsigned Q, unsigned M>
Result dynamic_r(const DynamicCall& c) {
  switch (c.r) {
    case 1: return run_dynamic<N, Q, M, 1>(c);
    case 2: return run_dynamic<N, Q, M, 2>(c);
    default: break;
  }
  throw SimError("simulation: r = " + std::to_string(c.r) + " outputs not on the fixed path (1 to 2)");
}

template <unsigned N, unsigned Q>
Result dynamic_m(const DynamicCall& c) {
  switch (c.m) {
    case 1: return dynamic_r<N, Q, 1>(c);
    case 2: return dynamic_r<N, Q, 2>(c);
    default: break;
  }
  throw SimError("simulation: m = " + std::to_string(c.m) + " inputs not on the fixed path (1 to 2)");
}

template <unsigned N, unsigned Q = 1>
Result dynamic_q(const DynamicCall& c) {
  if (c.q == Q) return dynamic_m<N, Q>(c);
  if constexpr (Q < N) {
    return dynamic_q<N, Q + 1>(c);
  } else {
    throw SimError("simulation: q = " + std::to_string(c.q) + " extended states not on the fixed path (1 to n = " +
                   std::to_string(N) + ")");
  }
}

Result dynamic_n1(const DynamicCall& c);
Result dynamic_n2(const DynamicCall& c);
Result dynamic_n3(const DynamicCall& c);
Result dynamic_n4(const DynamicCall& c);

// The padded path (dynamic_padded.cpp); the sizes are checked by the caller.
Result simulate_padded(const DynamicModel& model, const design::Design& d, const SimOptions& o);

}  // namespace adrc::sim::detail

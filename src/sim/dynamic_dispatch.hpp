// Run-time sizes of a DynamicModel to the simulator's fixed template sizes.
// One translation unit per n (dynamic_n1.cpp ... dynamic_n4.cpp) so they build
// in parallel. The disturbance input is zero-padded to kDynamicMaxP channels.
#pragma once

#include <memory>
#include <string>

#include "adrc/sim/dynamic_plant.hpp"
#include "adrc/sim/simulator.hpp"

namespace adrc::sim::detail {

// The plant concept of sim/plant.hpp around a DynamicModel; copies clone it,
// so every Simulator evaluates a model of its own.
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
  }
  void output(const double (&x)[N], double (&y)[NY]) const { model->h(x, y); }
  void measured_state(const double (&x)[N], double (&xm)[NM]) const {
    for (unsigned i = 0; i < N; ++i) xm[i] = x[i];
  }
};

struct DynamicCall {
  const DynamicModel& model;
  const design::Design& d;
  const SimOptions& o;
  unsigned q, m, r;
};

template <unsigned N, unsigned Q, unsigned M, unsigned R>
Result run_dynamic(const DynamicCall& c) {
  constexpr unsigned P = kDynamicMaxP;
  const std::size_t p = c.model.p;
  SimOptions o = c.o;
  if (!o.disturbance.empty()) {
    if (o.disturbance.size() != p)
      throw SimError("simulation: disturbance has " + std::to_string(o.disturbance.size()) +
                     " channels, the plant has " + std::to_string(p) + " disturbance inputs");
    o.disturbance.resize(P);
  }
  Result res = Simulator<DynamicPlant<N, M, R, P>, N, Q>(DynamicPlant<N, M, R, P>(c.model), c.d, o).run();
  Trace& tr = res.trace;
  if (tr.nd == P && p < P) {  // drop the padding columns
    std::vector<double> dd;
    dd.reserve(tr.size() * p);
    for (std::size_t k = 0; k < tr.size(); ++k)
      for (std::size_t i = 0; i < p; ++i) dd.push_back(tr.d[k * P + i]);
    tr.d.swap(dd);
    tr.nd = p;
  }
  return res;
}

template <unsigned N, unsigned Q, unsigned M>
Result dynamic_r(const DynamicCall& c) {
  switch (c.r) {
    case 1: return run_dynamic<N, Q, M, 1>(c);
    case 2: return run_dynamic<N, Q, M, 2>(c);
    default: break;
  }
  throw SimError("simulation: r = " + std::to_string(c.r) + " outputs not supported (1 to 2)");
}

template <unsigned N, unsigned Q>
Result dynamic_m(const DynamicCall& c) {
  switch (c.m) {
    case 1: return dynamic_r<N, Q, 1>(c);
    case 2: return dynamic_r<N, Q, 2>(c);
    default: break;
  }
  throw SimError("simulation: m = " + std::to_string(c.m) + " inputs not supported (1 to 2)");
}

template <unsigned N, unsigned Q = 1>
Result dynamic_q(const DynamicCall& c) {
  if (c.q == Q) return dynamic_m<N, Q>(c);
  if constexpr (Q < N) {
    return dynamic_q<N, Q + 1>(c);
  } else {
    throw SimError("simulation: q = " + std::to_string(c.q) + " extended states not supported (1 to n = " +
                   std::to_string(N) + ")");
  }
}

Result dynamic_n1(const DynamicCall& c);
Result dynamic_n2(const DynamicCall& c);
Result dynamic_n3(const DynamicCall& c);
Result dynamic_n4(const DynamicCall& c);

}  // namespace adrc::sim::detail

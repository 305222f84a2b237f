// Runtime-size dispatch of the LTI simulation to fixed template sizes. One
// translation unit per n (lti_n1.cpp ... lti_n4.cpp) so they build in parallel.
#pragma once

#include <string>

#include "adrc/sim/plants/lti.hpp"
#include "adrc/sim/simulate.hpp"

namespace adrc::sim::detail {

inline constexpr unsigned kLtiMaxNd = 4;  // disturbance inputs, zero-padded

struct LtiCall {
  const design::PlantModel& truth;
  const design::Matrix& Bd;  // the disturbance matrix actually used (n x p)
  const design::Design& d;
  const SimOptions& o;
  unsigned q, m, r;
};

template <unsigned N, unsigned Q, unsigned M, unsigned R>
Result run_lti(const LtiCall& c) {
  const auto plant = plants::make_lti<N, M, R, kLtiMaxNd>(c.truth, c.Bd);
  const std::size_t p = static_cast<std::size_t>(c.Bd.cols());
  SimOptions o = c.o;
  if (!o.disturbance.empty()) {
    if (o.disturbance.size() != p)
      throw SimError("simulation: disturbance has " + std::to_string(o.disturbance.size()) +
                     " channels, the plant's B_d has " + std::to_string(p) + " columns");
    o.disturbance.resize(kLtiMaxNd);
  }
  Result res = Simulator<plants::Lti<N, M, R, kLtiMaxNd>, N, Q>(plant, c.d, o).run();
  Trace& tr = res.trace;
  if (tr.nd == kLtiMaxNd && p < kLtiMaxNd) {  // drop the padding columns
    std::vector<double> dd;
    dd.reserve(tr.size() * p);
    for (std::size_t k = 0; k < tr.size(); ++k)
      for (std::size_t i = 0; i < p; ++i) dd.push_back(tr.d[k * kLtiMaxNd + i]);
    tr.d.swap(dd);
    tr.nd = p;
  }
  return res;
}

template <unsigned N, unsigned Q, unsigned M>
Result lti_r(const LtiCall& c) {
  switch (c.r) {
    case 1: return run_lti<N, Q, M, 1>(c);
    case 2: return run_lti<N, Q, M, 2>(c);
    default: break;
  }
  throw SimError("simulation: r = " + std::to_string(c.r) + " outputs not supported (1 to 2)");
}

template <unsigned N, unsigned Q>
Result lti_m(const LtiCall& c) {
  switch (c.m) {
    case 1: return lti_r<N, Q, 1>(c);
    case 2: return lti_r<N, Q, 2>(c);
    default: break;
  }
  throw SimError("simulation: m = " + std::to_string(c.m) + " inputs not supported (1 to 2)");
}

template <unsigned N, unsigned Q = 1>
Result lti_q(const LtiCall& c) {
  if (c.q == Q) return lti_m<N, Q>(c);
  if constexpr (Q < N) {
    return lti_q<N, Q + 1>(c);
  } else {
    throw SimError("simulation: q = " + std::to_string(c.q) + " extended states not supported (1 to n = " +
                   std::to_string(N) + ")");
  }
}

Result lti_n1(const LtiCall& c);
Result lti_n2(const LtiCall& c);
Result lti_n3(const LtiCall& c);
Result lti_n4(const LtiCall& c);

}  // namespace adrc::sim::detail

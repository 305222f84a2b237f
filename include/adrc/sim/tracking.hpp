// What a run reads from SimOptions::reference, validated and at fixed sizes:
// one ReferenceSignal per output (reference.hpp) and the map from their
// derivatives to the state reference r(t) of eq. (2) (state_reference.hpp).
// Inactive (v = 0, r = 0: the paper's regulation) when no reference is given.
#pragma once

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "adrc/design/design.hpp"
#include "adrc/sim/error.hpp"
#include "adrc/sim/metric_block.hpp"
#include "adrc/sim/options.hpp"
#include "adrc/sim/reference.hpp"
#include "adrc/sim/state_reference.hpp"

namespace adrc::sim {

template <unsigned NX, unsigned NY>
struct Tracking {
  bool active = false;
  bool smooth = true;  // no piecewise choice (only constants and sines)
  std::array<ReferenceSignal, NY> v{};
  bool has[NY] = {};         // the output is the design's (not zero padding)
  unsigned order[NY] = {};   // rho_i - 1: the derivatives of v_i that r needs
  unsigned offset[NY] = {};  // where v_i's derivatives start in w
  double M[NX][NX] = {};     // r = M w
  std::array<StepWindow, NY> window{};  // for the step metrics; regulation: from y(0) to 0

  Tracking() = default;

  // Throws SimError naming the output and what was expected; appends the
  // references' breakpoints.
  Tracking(const SimOptions& o, const design::Design& d, std::vector<double>& breakpoints) {
    if (o.reference.empty()) return;
    if (o.reference.size() != NY)
      throw SimError("simulation: reference has " + std::to_string(o.reference.size()) + " channels, expected " +
                     std::to_string(NY) + " (one per output)");
    bool any = false;
    for (const ReferenceSignal& s : o.reference) any = any || !s.empty();
    if (!any) return;
    const StateReference sr = state_reference(d);
    if (sr.M.rows() != NX) throw SimError("simulation: reference map has the wrong size");
    active = true;
    for (bool& h : has) h = true;
    unsigned off = 0;
    for (unsigned i = 0; i < NY; ++i) {
      if (sr.rho[i] == 0) {  // a zero-padded output (state_reference.hpp)
        if (!o.reference[i].empty())
          throw SimError("simulation: reference[" + std::to_string(i) + "] is given for an output the design lacks");
        has[i] = false;
        continue;
      }
      order[i] = sr.rho[i] - 1;
      offset[i] = off;
      off += sr.rho[i];
      v[i] = o.reference[i];
      v[i].default_smoothness(sr.rho[i]);
      v[i].validate("simulation: reference[" + std::to_string(i) + "]");
      v[i].breakpoints(o.T, breakpoints);
      for (const ReferenceTerm& k : v[i].terms())
        smooth = smooth && (k.kind == ReferenceTerm::Kind::constant || k.kind == ReferenceTerm::Kind::sine);
      window[i] = StepWindow{v[i].last_change(), v[i](o.T), v[i].settles()};
    }
    for (unsigned i = 0; i < NX; ++i)
      for (unsigned j = 0; j < NX; ++j) M[i][j] = sr.M(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
  }

  // v(t) and r(t) = M w(t); the piecewise choices at tm.
  void eval(double t, double tm, double (&vo)[NY], double (&r)[NX]) const {
    double w[NX] = {};
    for (unsigned i = 0; i < NY; ++i) {
      if (!has[i]) {
        vo[i] = 0;
        continue;
      }
      v[i].eval(t, tm, order[i], w + offset[i]);
      vo[i] = w[offset[i]];
    }
    for (unsigned i = 0; i < NX; ++i) {
      double s = 0;
      for (unsigned j = 0; j < NX; ++j) s += M[i][j] * w[j];
      r[i] = s;
    }
  }
};

}  // namespace adrc::sim

// The closed-loop simulator: a continuous plant (plant.hpp concept) under the
// runtime core's controller, integrated with Boost.Odeint.
//
// Continuous controller (the paper's case study): one ODE holds the plant
// state, the ESO state and the metric integrals; at every RK stage
// u = core::continuous_output(ESO stage state) and the ESO derivative is
// core::eso_derivative(y + noise, u) with the applied, saturated u.
//
// Sampled controller: core::Controller::step() at every Ts (an integer
// multiple of h) with a zero-order hold, applied after an optional input
// delay (one sample, and/or input_delay seconds);
// the ODE holds the plant state and the integrals.
//
// The sampled controller's scalar type is CtlScalar (double by default; float
// reproduces a firmware build bit for bit in the controller's arithmetic, the
// plant and the metrics stay double).
//
// With a measured-state design (ActsOn::measured, a G term) the controller is
// given plant.measured_state(x) + state noise.
//
// Faults (SimOptions::faults, fault.hpp; sampled only) change the readings at
// the samples and what the plant receives from the held u; the core's fault
// statuses are then counted (input_fault_time, state_fault_time) instead of
// ending the run, which they do without injected faults.
//
// Runtime features (SimOptions::rate_limit, ::transfer; sampled only): the
// core's rate limit, manual u with the ESO tracking it until the engage
// sample, a gain switch at the first sample at or after switch_at.
//
// The grid (grid.hpp) lands on every breakpoint of the signals; the metric
// table's entries (metrics.hpp, metric_block.hpp) are integrated with the same
// RK stages or taken at the grid points. With dopri5 the integrals are extra ODE states (they enter
// its error control); with RK4 they are kept beside the ODE state and summed
// with RK4's weights in odeint's order, m += dt/6 k1 + dt/3 k2 + dt/3 k3 +
// dt/6 k4, which is what odeint would compute for them as extra states,
// without carrying them through the stages. Signals are evaluated once per
// distinct stage time (RK4's two midpoint stages share one). Nothing
// allocates per step; a trace, if requested, grows by push_back every
// record_every grid points (trace.hpp). The steppers are in advance.hpp.
#pragma once

#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "adrc/core/continuous.hpp"
#include "adrc/core/controller.hpp"
#include "adrc/design/design.hpp"
#include "adrc/design/to_gains.hpp"
#include "adrc/sim/advance.hpp"
#include "adrc/sim/error.hpp"
#include "adrc/sim/fault.hpp"
#include "adrc/sim/grid.hpp"
#include "adrc/sim/metric_block.hpp"
#include "adrc/sim/options.hpp"
#include "adrc/sim/plant.hpp"
#include "adrc/sim/ring.hpp"
#include "adrc/sim/signal.hpp"
#include "adrc/sim/sim_inputs.hpp"
#include "adrc/sim/stage_cache.hpp"
#include "adrc/sim/trace.hpp"
#include "adrc/sim/tracking.hpp"

namespace adrc::sim {

// The right-hand side and its helpers run 4e5 times per simulated second at
// h = 1e-4; GCC otherwise keeps some of them out of line (bench/bench_sim.cpp).
#if defined(__GNUC__)
#define ADRC_SIM_HOT __attribute__((always_inline)) inline
#else
#define ADRC_SIM_HOT inline
#endif

template <class Plant, unsigned NX, unsigned NQ, typename CtlScalar = double>
class Simulator {
  static_assert(is_plant_v<Plant>, "Plant must model the plant concept of sim/plant.hpp");

 public:
  static constexpr unsigned N = Plant::N, NU = Plant::NU, NY = Plant::NY, ND = Plant::ND,
                            NM = Plant::NM, NE = NX + NQ;
  static_assert(N >= 1 && NU >= 1 && NY >= 1 && ND >= 1 && NM >= 1 && NM <= N,
                "plant dimensions must be >= 1 and NM <= N");
  using Block = MetricBlock<NY, NU>;
  static constexpr unsigned NMET = Block::NINT;  // the metric integrals
  using ContState = std::array<double, N + NE + NMET>;  // dopri5: metrics in the state
  using ContStateRk4 = std::array<double, N + NE>;     // rk4: metrics beside it
  using SampState = std::array<double, N + NMET>;
  using ContGains = core::ContinuousGains<double, NX, NQ, NU, NY>;
  using SampGains = core::Gains<CtlScalar, NX, NQ, NU, NY>;

  Simulator(const Plant& plant, const design::Design& d, const SimOptions& o)
      : plant_(plant), opt_(o) {
    const auto bad = [](const std::string& m) { throw SimError("simulation: " + m); };
    check_options(o);
    sampled_ = o.mode == ControllerMode::sampled ||
               (o.mode == ControllerMode::automatic && d.eso.has_value());
    if (sampled_) {
      if (!d.eso) bad("sampled mode needs a design with Ts (DesignSpec::Ts)");
      sg_ = design::to_gains<CtlScalar, NX, NQ, NU, NY>(d);
      Ts_ = d.eso->Ts;
      const double r = Ts_ / o.h;
      const double k = std::round(r);
      if (!(k >= 1) || std::abs(r - k) > 1e-9 * r)
        bad("Ts = " + text::precise(Ts_) + " is not an integer multiple of h = " + text::precise(o.h));
      ks_ = static_cast<std::uint64_t>(k);
    }
    cg_ = design::to_continuous_gains<double, NX, NQ, NU, NY>(d);
    measured_ = cg_.use_measured_state;
    if (measured_ && NM != NX)
      bad("the design feeds back a measured state of size n = " + std::to_string(NX) +
          ", the plant measures " + std::to_string(NM) + " states");

    const Transfer& tf = o.transfer;
    if ((!o.rate_limit.empty() || tf.engage_at >= 0 || tf.switch_at >= 0) && !sampled_)
      bad("rate_limit and [simulation.transfer] need the sampled controller (a design with Ts)");
    if (!o.rate_limit.empty() && o.rate_limit.size() != NU)
      bad("rate_limit has " + std::to_string(o.rate_limit.size()) + " entries, the plant has " + std::to_string(NU) +
          " inputs");
    for (double r : o.rate_limit)
      if (!(r > 0)) bad("rate_limit entries must be > 0 (u per s), got " + text::precise(r));
    if (tf.engage_at >= 0 && tf.manual_u.size() != NU)
      bad("transfer manual_u has " + std::to_string(tf.manual_u.size()) + " entries, the plant has " +
          std::to_string(NU) + " inputs");
    if (tf.switch_at >= 0) {
      if (!tf.switch_to || !tf.switch_to->eso) bad("transfer switch_at needs a sampled design to switch to");
      if (std::abs(tf.switch_to->eso->Ts - Ts_) > 1e-12 * Ts_) bad("the design switched to has another Ts");
      sg2_ = design::to_gains<CtlScalar, NX, NQ, NU, NY>(*tf.switch_to);
    }
    if (o.input_delay > 0 && !sampled_)
      bad("input_delay = " + text::precise(o.input_delay) +
          " s needs the sampled controller (a design with Ts); the continuous ESO has no delay line");
    in_ = Inputs(o, sampled_);
    if (!o.faults.empty()) {
      if (!sampled_)
        bad("faults need the sampled controller (a design with Ts); the continuous ESO has no samples to corrupt");
      for (std::size_t i = 0; i < o.faults.size(); ++i) check_fault(o.faults[i], i, NY, NM, NU, measured_);
      fault_breakpoints(o.faults, o.T, in_.breakpoints);
      t_clear_ = fault_clear_time(o.faults, o.T);
    }
    if (sampled_) {
      delay_ = o.input_delay + (o.one_sample_delay ? Ts_ : 0.0);
      // u switches at t_k + delay: grid points unless the delay is a multiple of h
      const double r = delay_ / o.h;
      if (std::abs(r - std::round(r)) > 1e-9 * std::max(1.0, r))
        for (std::uint64_t k = 0;; k += ks_) {  // t_k as the grid computes it, so q.t below is the same double
          const double t = static_cast<double>(k) * o.h + delay_;
          if (!(t < o.T)) break;
          in_.breakpoints.push_back(t);
        }
      // at most the samples within one delay wait, and never more than the run has
      pending_capacity_ = static_cast<std::size_t>(std::ceil(std::min(delay_, o.T) / Ts_ + 1e-9)) + 2;
    }
    const double steps = grid_steps(o.h, o.T, in_.breakpoints.size(), in_.periods);
    if (!(steps <= o.max_steps))
      bad("T = " + text::precise(o.T) + " s at h = " + text::precise(o.h) + " s is " + text::precise(steps) +
          " grid steps, more than max_steps = " + text::precise(o.max_steps) +
          " (raise [simulation] max_steps, or h, if the run is meant to be that long)");
    track_ = Track(o, d, in_.breakpoints);
    in_.smooth_signals = in_.smooth_signals && track_.smooth;
  }

  bool sampled() const { return sampled_; }
  double Ts() const { return Ts_; }
  const ContGains& continuous_gains() const { return cg_; }
  const SampGains& sampled_gains() const { return sg_; }

  // One run from the initial state; repeatable (const).
  Result run() const {
    Result r;
    r.sampled = sampled_;
    r.Ts = sampled_ ? Ts_ : 0.0;
    Trace* tr = opt_.record_every > 0 ? &r.trace : nullptr;
    if (tr) {
      tr->nx = N;
      tr->ny = NY;
      tr->ne = NE;
      tr->nu = NU;
      tr->nd = ND;
      const std::size_t n = static_cast<std::size_t>(opt_.T / opt_.h) / opt_.record_every + 8 +
                            in_.breakpoints.size();
      tr->t.reserve(n);
    }
    if (sampled_) {
      if (opt_.integrator == Integrator::rk4) {
        detail::Rk4Advance<SampState> adv;
        run_sampled(adv, r, tr);
      } else {
        detail::Dopri5Advance<SampState> adv(opt_.atol, opt_.rtol, opt_.h);
        run_sampled(adv, r, tr);
      }
    } else {
      if (opt_.integrator == Integrator::rk4) {
        detail::Rk4Advance<ContStateRk4> adv;
        run_continuous(adv, r, tr);
      } else {
        detail::Dopri5Advance<ContState> adv(opt_.atol, opt_.rtol, opt_.h);
        run_continuous(adv, r, tr);
      }
    }
    return r;
  }

 private:
  // ---- right-hand sides ------------------------------------------------------
  // u from the ESO state e and the plant state x; xn: the state noise (measured designs).
  // xr: the state reference r(t) (tracking), subtracted from the measured state (eq. 2).
  ADRC_SIM_HOT core::Status control(const double (&x)[N], const double (&e)[NE], const double (&xn)[NM],
                                    const double (&xr)[NX], double (&u)[NU]) const {
    for (unsigned j = 0; j < NU; ++j) u[j] = 0.0;
    if (measured_) {
      double xm[NM];
      plant_.measured_state(x, xm);
      if (in_.has_xnoise)
        for (unsigned i = 0; i < NM; ++i) xm[i] += xn[i];
      if constexpr (NM == NX)
        if (track_.active)
          for (unsigned i = 0; i < NM; ++i) xm[i] -= xr[i];
      return core::continuous_output(cg_, e, xm, u);
    }
    return core::continuous_output(cg_, e, static_cast<const double*>(nullptr), u);
  }

  using Stage = StageCache<ND, NY, NM, NMET, NX>;

  ADRC_SIM_HOT void eval_signals(double t, double tm, Stage& st) const { st.eval(in_, track_, measured_, t, tm); }

  template <class State>
  struct ContSys {
    const Simulator* s;
    double tm;
    Stage* st;
    void operator()(const State& z, State& dz, double t) const { s->cont_rhs(z, dz, t, tm, *st); }
  };

  template <class State>
  void cont_rhs(const State& z, State& dz, double t, double tm, Stage& sg) const {
    constexpr bool in_state = std::tuple_size<State>::value == N + NE + NMET;
    eval_signals(t, tm, sg);
    double x[N], e[NE];
    for (unsigned i = 0; i < N; ++i) x[i] = z[i];
    for (unsigned i = 0; i < NE; ++i) e[i] = z[N + i];
    double y[NY];
    plant_.output(x, y);
    double u[NU];
    const core::Status st = control(x, e, sg.xn, sg.r, u);
    if (st & core::kStateFault) sg.fault = true;
    // ESO and integrands before the plant: a plant calling libm (sin) then
    // has little live across those calls.
    double ym[NY];
    double ey[NY];  // the output error y - v of eq. (2)
    for (unsigned i = 0; i < NY; ++i) ey[i] = y[i] - sg.v[i];
    for (unsigned i = 0; i < NY; ++i) ym[i] = in_.has_ynoise ? ey[i] + sg.yn[i] : ey[i];
    double de[NE];
    core::eso_derivative(cg_, e, ym, u, de);
    for (unsigned i = 0; i < NE; ++i) dz[N + i] = de[i];
    double* dm;
    if constexpr (in_state) {
      dm = dz.data() + N + NE;
    } else {
      dm = sg.m[sg.k & 3u];
      ++sg.k;
    }
    Block::integrands(t, ey, u, (st & core::kSaturated) != 0, dm);
    double dx[N];
    plant_(t, x, u, sg.d, dx);
    for (unsigned i = 0; i < N; ++i) dz[i] = dx[i];
  }

  // u: the controller's held output (the metrics'); up: what the plant receives (u unless an actuator fault acts).
  struct SampSys {
    const Simulator* s;
    double tm;
    const double (*u)[NU];
    const double (*up)[NU];
    bool sat;
    void operator()(const SampState& z, SampState& dz, double t) const { s->samp_rhs(z, dz, t, tm, *u, *up, sat); }
  };

  void samp_rhs(const SampState& z, SampState& dz, double t, double tm, const double (&u)[NU],
                const double (&up)[NU], bool sat) const {
    double x[N];
    for (unsigned i = 0; i < N; ++i) x[i] = z[i];
    double y[NY];
    plant_.output(x, y);
    if (track_.active) {
      double v[NY], xr[NX];
      track_.eval(t, tm, v, xr);
      for (unsigned i = 0; i < NY; ++i) y[i] -= v[i];
    }
    double d[ND];
    for (unsigned i = 0; i < ND; ++i) d[i] = in_.dist[i].value_in_step(t, tm);
    double dx[N];
    plant_(t, x, up, d, dx);
    for (unsigned i = 0; i < N; ++i) dz[i] = dx[i];
    Block::integrands(t, y, u, sat, dz.data() + N);
  }

  // ---- grid-point bookkeeping -----------------------------------------------
  struct Accum {
    typename Block::Accum metrics;
    std::size_t points = 0;
  };

  void check(const double* v, unsigned n, const char* what, double t) const {
    for (unsigned i = 0; i < n; ++i)
      if (!(std::abs(v[i]) <= opt_.divergence_bound)) diverged(v[i], i, what, t);
  }
  // Out of line, so that check() stays small enough to inline in the loops.
  [[noreturn]] void diverged(double v, unsigned i, const char* what, double t) const {
    throw SimError("simulation diverged at t = " + text::precise(t) + ": " + what + "[" + std::to_string(i) +
                   "] = " + text::precise(v) + " (bound " + text::precise(opt_.divergence_bound) + ")");
  }

  // v: the reference at t (zero under regulation).
  ADRC_SIM_HOT void observe(Accum& a, double t, const double (&x)[N], const double (&e)[NE], const double (&u)[NU],
                            const double (&v)[NY], bool sat, Trace* tr, bool last) const {
    double y[NY], ey[NY];
    plant_.output(x, y);
    for (unsigned i = 0; i < NY; ++i) ey[i] = y[i] - v[i];
    Block::observe(a.metrics, t, ey, y, u, opt_.settle, track_.window.data());
    if (tr && (a.points % opt_.record_every == 0 || last)) {
      double d[ND];
      for (unsigned i = 0; i < ND; ++i) d[i] = in_.dist[i](t);
      record(*tr, t, x, y, e, u, d, sat);
      if (track_.active) tr->v.insert(tr->v.end(), v, v + NY);
    }
    ++a.points;
  }

  void finish(const Accum& a, const double* m, std::size_t steps, Result& r) const {
    Block::finish(a.metrics, m, opt_.T, opt_.settle, track_.window.data(), r.metrics);
    r.metrics.steps = steps;
  }

  Grid make_grid() const { return Grid(opt_.h, opt_.T, in_.breakpoints, in_.periods); }

  // ---- the two loops ---------------------------------------------------------
  template <class Advance>
  void run_continuous(Advance& adv, Result& r, Trace* tr) const {
    using State = typename Advance::state_type;
    constexpr bool in_state = Advance::kMetricsInState;
    static_assert(std::tuple_size<State>::value == N + NE + (in_state ? NMET : 0), "state layout");
    State z{};
    for (unsigned i = 0; i < N; ++i) z[i] = in_.x0[i];
    for (unsigned i = 0; i < NE; ++i) z[N + i] = in_.xhat0[i];
    double met[NMET] = {};  // the integrals when they are not in z
    Grid grid = make_grid();
    Accum acc;
    Stage sg;
    std::size_t steps = 0;
    bool changed = true;
    const auto look = [&](double t, bool last) {
      double x[N], e[NE], u[NU], xn[NM] = {}, v[NY] = {}, xr[NX] = {};
      for (unsigned i = 0; i < N; ++i) x[i] = z[i];
      for (unsigned i = 0; i < NE; ++i) e[i] = z[N + i];
      if (in_.has_xnoise && measured_)
        for (unsigned i = 0; i < NM; ++i) xn[i] = in_.xnoise[i](t);
      if (track_.active) track_.eval(t, t, v, xr);
      const core::Status st = control(x, e, xn, xr, u);
      observe(acc, t, x, e, u, v, (st & core::kSaturated) != 0, tr, last);
    };
    look(0.0, false);
    while (!grid.done()) {
      const double t0 = grid.current().t;
      const GridPoint& g = grid.next();
      sg.new_step(in_.smooth_signals);
      adv(ContSys<State>{this, 0.5 * (t0 + g.t), &sg}, z, t0, g.t, changed);
      ++steps;
      if (sg.fault)
        throw SimError("simulation diverged at t = " + text::precise(g.t) +
                       ": the control law became non-finite");
      if constexpr (!in_state) {
        // odeint's final RK4 combination (runge_kutta4_classic::do_step_impl:
        // 1.0 * m + dt6 k1 + dt3 k2 + dt3 k3 + dt6 k4), term by term, for the integrals.
        if (sg.k != 4) throw SimError("simulation: RK4 took " + std::to_string(sg.k) + " stages, expected 4");
        const double dt = g.t - t0, dt6 = dt / 6.0, dt3 = dt / 3.0;
        for (unsigned i = 0; i < NMET; ++i)
          met[i] = met[i] + dt6 * sg.m[0][i] + dt3 * sg.m[1][i] + dt3 * sg.m[2][i] + dt6 * sg.m[3][i];
      }
      check(z.data(), N, "x", g.t);
      check(z.data() + N, NE, "xhat", g.t);
      changed = g.breakpoint;
      look(g.t, grid.done());
    }
    if constexpr (in_state)
      finish(acc, z.data() + N + NE, steps, r);
    else
      finish(acc, met, steps, r);
  }

  template <class Advance>
  void run_sampled(Advance& adv, Result& r, Trace* tr) const {
    SampState z{};
    for (unsigned i = 0; i < N; ++i) z[i] = in_.x0[i];
    core::Controller<CtlScalar, NX, NQ, NU, NY> ctl(sg_);
    {
      CtlScalar e0[NE], u0[NU] = {};
      for (unsigned i = 0; i < NE; ++i) e0[i] = static_cast<CtlScalar>(in_.xhat0[i]);
      ctl.reset(e0, u0);
    }
    const Transfer& tf = opt_.transfer;
    if (!opt_.rate_limit.empty()) {
      CtlScalar du[NU];
      for (unsigned j = 0; j < NU; ++j) du[j] = static_cast<CtlScalar>(opt_.rate_limit[j] * Ts_);
      ctl.set_rate_limit(du);
    }
    CtlScalar um[NU] = {};
    for (unsigned j = 0; j < NU && tf.engage_at >= 0; ++j) um[j] = static_cast<CtlScalar>(tf.manual_u[j]);
    if (tf.engage_at >= 0) ctl.disengage();
    bool switched = false;
    const double snap = 1e-9 * opt_.h;  // a sample "at" an event time, as the grid computes it
    Accum acc;
    acc.metrics.faults = !opt_.faults.empty();
    acc.metrics.t_clear = t_clear_;
    FaultInjector faults(opt_.faults, NY, NM, NU);  // sized here, once
    double u_applied[NU] = {}, u_plant[NU] = {};
    bool sat_applied = false;
    core::Status st_last = core::kOk;
    detail::Ring<Pending> pending(pending_capacity_);
    const auto sample = [&](double t) {
      double x[N];
      for (unsigned i = 0; i < N; ++i) x[i] = z[i];
      double y[NY], v[NY] = {}, xr[NX] = {}, xm[NM] = {};
      plant_.output(x, y);
      if (track_.active) track_.eval(t, t, v, xr);
      if (in_.has_ynoise)
        for (unsigned i = 0; i < NY; ++i) y[i] += in_.ynoise[i](t);
      if (measured_) {
        plant_.measured_state(x, xm);
        if (in_.has_xnoise)
          for (unsigned i = 0; i < NM; ++i) xm[i] += in_.xnoise[i](t);
      }
      if (!faults.empty()) faults.sense(t, y, measured_ ? xm : nullptr);
      CtlScalar yc[NY];  // the measured output error y - C r of eq. (4)
      for (unsigned i = 0; i < NY; ++i) yc[i] = static_cast<CtlScalar>(y[i] - v[i]);
      CtlScalar uc[NU], xc[NX] = {};
      const bool use_x = NM == NX && measured_;  // measured_ needs NM == NX (checked in the constructor)
      if constexpr (NM == NX)
        for (unsigned i = 0; i < NM && use_x; ++i) xc[i] = static_cast<CtlScalar>(xm[i] - xr[i]);
      core::Status st;
      if (!ctl.is_engaged() && t + snap < tf.engage_at) {  // manual: the ESO tracks the applied u
        st = use_x ? ctl.track(yc, xc, um) : ctl.track(yc, um);
        for (unsigned j = 0; j < NU; ++j) uc[j] = um[j];
      } else if (!ctl.is_engaged()) {
        st = use_x ? ctl.engage(yc, xc, um, uc) : ctl.engage(yc, um, uc);
      } else if (tf.switch_at >= 0 && !switched && t + snap >= tf.switch_at) {
        switched = true;
        st = use_x ? ctl.switch_gains(sg2_, yc, xc, uc) : ctl.switch_gains(sg2_, yc, uc);
      } else {
        st = use_x ? ctl.step(yc, xc, uc) : ctl.step(yc, uc);
      }
      st_last = st;
      if (core::is_fault(st) && faults.empty())
        throw SimError("simulation diverged at t = " + text::precise(t) +
                       ": the sampled controller reported a fault (status " + std::to_string(st) + ")");
      double eh[NE], u[NU];
      for (unsigned i = 0; i < NE; ++i) eh[i] = static_cast<double>(ctl.state()[i]);
      for (unsigned j = 0; j < NU; ++j) u[j] = static_cast<double>(uc[j]);
      check(eh, NE, "xhat", t);
      const bool sat = (st & core::kSaturated) != 0;
      // queued to be applied at t + delay (ring.hpp: no allocation)
      Pending& q = pending.push();
      q.t = t + delay_;
      q.sat = sat;
      for (unsigned j = 0; j < NU; ++j) q.u[j] = u[j];
    };
    // The latest queued u due by t (within the grid's snap) is the plant's input.
    const auto apply_due = [&](double t) {
      bool any = false;
      while (!pending.empty() && pending.front().t <= t + 1e-9 * opt_.h) {
        const Pending& q = pending.front();
        for (unsigned j = 0; j < NU; ++j) u_applied[j] = q.u[j];
        sat_applied = q.sat;
        pending.pop();
        any = true;
      }
      return any;
    };
    const auto look = [&](double t, bool last) {
      double x[N], e[NE], v[NY] = {}, xr[NX];
      for (unsigned i = 0; i < N; ++i) x[i] = z[i];
      for (unsigned i = 0; i < NE; ++i) e[i] = static_cast<double>(ctl.state()[i]);
      if (track_.active) track_.eval(t, t, v, xr);
      observe(acc, t, x, e, u_applied, v, sat_applied, tr, last);
    };
    Grid grid = make_grid();
    std::size_t steps = 0;
    bool changed = true;
    sample(0.0);
    apply_due(0.0);
    look(0.0, false);
    while (!grid.done()) {
      const double t0 = grid.current().t;
      const GridPoint& g = grid.next();
      const double tm = 0.5 * (t0 + g.t);
      if (faults.acts_on_input()) faults.actuate(tm, u_applied, u_plant);
      adv(SampSys{this, tm, &u_applied, faults.acts_on_input() ? &u_plant : &u_applied, sat_applied}, z, t0, g.t,
          changed);
      ++steps;
      if (acc.metrics.faults)
        Block::status_step(acc.metrics, g.t - t0, (st_last & core::kInputFault) != 0,
                           (st_last & core::kStateFault) != 0);
      check(z.data(), N, "x", g.t);
      changed = g.breakpoint;
      if (!grid.done() && g.regular && g.k % ks_ == 0) {
        sample(g.t);
        changed = true;
      }
      if (!grid.done() && apply_due(g.t)) changed = true;
      look(g.t, grid.done());
    }
    finish(acc, z.data() + N, steps, r);
  }

  using Inputs = SimInputs<N, NE, ND, NY, NM>;
  using Track = Tracking<NX, NY>;
  Plant plant_;
  SimOptions opt_;
  bool sampled_ = false, measured_ = false;
  double Ts_ = 0;
  double delay_ = 0;  // sampled: input_delay, plus Ts with one_sample_delay
  double t_clear_ = std::numeric_limits<double>::quiet_NaN();  // the faults' last end (fault_clear_time)
  std::size_t pending_capacity_ = 2;
  struct Pending {
    double t = 0;  // when it is applied
    double u[NU] = {};
    bool sat = false;
  };
  std::uint64_t ks_ = 1;
  ContGains cg_{};
  SampGains sg_{};
  SampGains sg2_{};  // the gain set switched to (SimOptions::transfer)
  Inputs in_;
  Track track_;
};

}  // namespace adrc::sim

#undef ADRC_SIM_HOT

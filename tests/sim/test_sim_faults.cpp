// Faults in the loop (sim/fault.hpp): each sensor and actuator fault of the
// first-order plant against the hand-written recurrence
// (first_order_recurrence.hpp), the status times and the recovery time, the
// case study's recovery after a dropout, and the checks.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "adrc/sim/plants/case_study.hpp"
#include "first_order_recurrence.hpp"
#include "test_support.hpp"

namespace {

using namespace adrc;
using sim_test::FirstOrder;
using namespace sim_test::sampled;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
// A limit the loop stays below (first_order_recurrence.hpp's kUlim saturates
// it throughout, and a fault would not show in u).
constexpr double kLimit = 5;

Recurrence by_hand(const FirstOrder& p, const Hooks& hooks = {}) { return recurrence(p, false, 0, hooks, kLimit); }

sim::Fault fault(sim::FaultKind kind, double start, double end, double value = kNaN,
                 sim::FaultOn on = sim::FaultOn::output) {
  return sim::make_fault(kind, on, 0, start, end, value);
}

sim::Result run_faults(const FirstOrder& p, const std::vector<sim::Fault>& faults) {
  const design::Design d = design::design(p.spec(kLimit, kTs));
  sim::SimOptions o = options(false);
  o.faults = faults;
  return sim::Simulator<Plant, 1, 1, double>(plant(p), d, o).run();
}

// The simulator's trace at the samples against the recurrence. RK4 on
// x' = a x + const with h = 1e-3: truncation ~1e-17 per step; the rest is
// rounding in a differently ordered arithmetic, 1e-12 on O(1) states.
void expect_matches(const sim::Result& r, const Recurrence& ref, const std::string& what) {
  ASSERT_EQ(r.trace.size(), static_cast<std::size_t>(kSamples + 1)) << what;
  for (int k = 0; k <= kSamples; ++k) {
    EXPECT_NEAR(r.trace.x_at(k, 0), ref.x[k], 1e-12) << what << " k " << k;
    ASSERT_TRUE(std::isfinite(r.trace.u_at(k, 0))) << what << " k " << k;
    if (k < kSamples) {
      EXPECT_NEAR(r.trace.u_at(k, 0), ref.u_applied[k], 1e-12) << what << " k " << k;
      EXPECT_NEAR(r.trace.ehat_at(k, 0), ref.e1[k], 1e-12) << what << " k " << k;
      EXPECT_NEAR(r.trace.ehat_at(k, 1), ref.e2[k], 1e-12) << what << " k " << k;
    }
  }
}

bool in_window(int k, int k0, int k1) { return k >= k0 && k < k1; }

TEST(SimFaults, NonFiniteReadingsHoldTheLastGoodOutput) {
  // Samples 20..24 (t in [0.2, 0.25)) read NaN, +Inf or -Inf: the core flags
  // kInputFault, holds u_19 and leaves the ESO as it was.
  const FirstOrder p;
  for (const auto& [kind, bad] : {std::pair{sim::FaultKind::nan, kNaN}, {sim::FaultKind::inf, kInf},
                                  {sim::FaultKind::neg_inf, -kInf}}) {
    const sim::Result r = run_faults(p, {fault(kind, 0.2, 0.25)});
    const Recurrence ref =
        by_hand(p, {[bad = bad](int k, double x) { return in_window(k, 20, 25) ? bad : x; }, {}});
    const std::string what = sim::fault_kind_name(kind);
    EXPECT_EQ(ref.faults, 5);
    expect_matches(r, ref, what);
    for (int k = 20; k < 25; ++k) EXPECT_EQ(r.trace.u_at(k, 0), r.trace.u_at(19, 0)) << what << " k " << k;
    EXPECT_NE(r.trace.u_at(25, 0), r.trace.u_at(19, 0)) << what << ": the fault clears";
    // five samples of Ts, summed over the grid steps: rounding only
    EXPECT_NEAR(r.metrics["input_fault_time"][0], 5 * kTs, 1e-12) << what;
    EXPECT_EQ(r.metrics["state_fault_time"][0], 0.0) << what;
    EXPECT_TRUE(std::isfinite(r.metrics["recovery_time"][0])) << what;
  }
}

TEST(SimFaults, SensorFaultsMatchTheRecurrence) {
  const FirstOrder p;
  // stuck at 0.3 on samples 30..39; dropout on 30..39 holds x_29's reading;
  // spikes of +2 at samples 30, 35 (every 0.05 s) within [0.3, 0.4);
  // a drift of 0.5/s over [0.3, 0.6) adds 0.5 (t_k - 0.3).
  struct Case {
    sim::Fault f;
    std::function<double(int, double)> read;
  };
  std::vector<double> x_ref = by_hand(p).x;  // the fault-free run: readings before the window
  sim::Fault spike = fault(sim::FaultKind::spike, 0.3, 0.4, 2.0);
  spike.every = 0.05;
  const std::vector<Case> cases = {
      {fault(sim::FaultKind::stuck, 0.3, 0.4, 0.3), [](int k, double x) { return in_window(k, 30, 40) ? 0.3 : x; }},
      {fault(sim::FaultKind::dropout, 0.3, 0.4),
       [&](int k, double x) { return in_window(k, 30, 40) ? x_ref[29] : x; }},
      {spike, [](int k, double x) { return k == 30 || k == 35 ? x + 2.0 : x; }},
      {fault(sim::FaultKind::drift, 0.3, 0.6, 0.5),
       [](int k, double x) { return in_window(k, 30, 60) ? x + 0.5 * (k * kTs - 0.3) : x; }},
  };
  for (const Case& c : cases) {
    const std::string what = sim::fault_kind_name(c.f.kind);
    const sim::Result r = run_faults(p, {c.f});
    const Recurrence ref = by_hand(p, {c.read, {}});
    EXPECT_EQ(ref.faults, 0);
    expect_matches(r, ref, what);
    EXPECT_EQ(r.metrics["input_fault_time"][0], 0.0) << what;
    // the fault shows: the run differs from the fault-free one
    EXPECT_GT(std::abs(r.trace.x_at(60, 0) - x_ref[60]), 1e-6) << what;
  }
}

TEST(SimFaults, ActuatorFaultsMatchTheRecurrence) {
  // Windows on sample times, so each holds whole sample intervals: [0.1, 0.3).
  const FirstOrder p;
  struct Case {
    sim::Fault f;
    std::function<double(int, double)> act;
  };
  const std::vector<Recurrence> free = {by_hand(p)};
  const double u_at_10 = free[0].u_applied[10];
  const std::vector<Case> cases = {
      {fault(sim::FaultKind::effectiveness, 0.1, 0.3, 0.4, sim::FaultOn::input),
       [](int k, double u) { return in_window(k, 10, 30) ? 0.4 * u : u; }},
      {fault(sim::FaultKind::limit, 0.1, 0.3, 0.1, sim::FaultOn::input),
       [](int k, double u) { return in_window(k, 10, 30) ? std::clamp(u, -0.1, 0.1) : u; }},
      {fault(sim::FaultKind::stuck, 0.1, 0.3, -0.2, sim::FaultOn::input),
       [](int k, double u) { return in_window(k, 10, 30) ? -0.2 : u; }},
      // stuck without a value: the u held when the fault began (the fault-free u_10)
      {fault(sim::FaultKind::stuck, 0.1, 0.3, kNaN, sim::FaultOn::input),
       [&](int k, double u) { return in_window(k, 10, 30) ? u_at_10 : u; }},
  };
  for (const Case& c : cases) {
    const std::string what = std::string(sim::fault_kind_name(c.f.kind)) + " " + std::to_string(c.f.value);
    const sim::Result r = run_faults(p, {c.f});
    expect_matches(r, by_hand(p, {{}, c.act}), what);
    EXPECT_GT(std::abs(r.trace.x_at(30, 0) - free[0].x[30]), 1e-6) << what << ": the fault shows";
  }
}

TEST(SimFaults, StatusTimesAndRecoveryAreNaNWithoutFaults) {
  const FirstOrder p;
  const sim::Result r = run_faults(p, {});
  for (const char* m : {"input_fault_time", "state_fault_time", "recovery_time"})
    EXPECT_TRUE(std::isnan(r.metrics[m][0])) << m;
  // a fault that never clears within T has no recovery time
  const sim::Result q = run_faults(p, {fault(sim::FaultKind::drift, 0.5, kInf, 0.1)});
  EXPECT_TRUE(std::isnan(q.metrics["recovery_time"][0]));
  EXPECT_EQ(q.metrics["input_fault_time"][0], 0.0);
}

TEST(SimFaults, HugeSpikeIsAStateFaultAndNeverANonFiniteU) {
  // A reading of 1e308 passes the core's (unbounded) range check; the ESO
  // update overflows, so the core reports kStateFault and holds u.
  const FirstOrder p;
  sim::Fault f = fault(sim::FaultKind::spike, 0.2, 0.3, 1e308);
  f.every = kTs;
  const sim::Result r = run_faults(p, {f});
  EXPECT_NEAR(r.metrics["state_fault_time"][0], 10 * kTs, 1e-12);
  for (std::size_t k = 0; k < r.trace.size(); ++k) {
    ASSERT_TRUE(std::isfinite(r.trace.u_at(k, 0))) << k;
    ASSERT_TRUE(std::isfinite(r.trace.ehat_at(k, 0))) << k;
  }
  for (int k = 20; k < 30; ++k) EXPECT_EQ(r.trace.u_at(k, 0), r.trace.u_at(19, 0)) << k;
}

TEST(SimFaults, CaseStudyRecoversToTheFaultFreeBandAfterADropout) {
  // The paper's nonlinear plant, sampled at 1 ms (conventional ADRC, Gamma = 0), the pulse disturbance; the
  // sensor drops out (holds its last reading) for 0.2 s from t = 0.3, within
  // the pulse. Afterwards the error must return to the fault-free run's
  // settling band and stay there, and recovery_time must say when.
  const design::Design d = sim_test::case_study_design(0, true, 10, design::ActsOn::estimate, 1e-3);
  sim::SimOptions o;
  o.T = 10;
  o.h = 1e-4;
  o.disturbance = {sim::Signal::pulse(0.1, 0.5, 1.0)};
  const sim::plants::CaseStudy plant;
  const sim::Result free = sim::Simulator<sim::plants::CaseStudy, 2, 1>(plant, d, o).run();
  const double band = free.metrics["settle_band"][0];
  o.settle.absolute = band;
  o.record_every = 1;
  o.faults = {fault(sim::FaultKind::dropout, 0.3, 0.5)};
  const sim::Result r = sim::Simulator<sim::plants::CaseStudy, 2, 1>(plant, d, o).run();
  const double rec = r.metrics["recovery_time"][0];
  ASSERT_TRUE(std::isfinite(rec));
  EXPECT_GT(rec, 0.0) << "the dropout should push |e| out of the band";
  EXPECT_LT(0.5 + rec, o.T) << "recovered within the run";
  // From the trace: |e| within the band from 0.5 + rec on, and outside just before.
  std::size_t first_after = r.trace.size();
  for (std::size_t k = 0; k < r.trace.size(); ++k) {
    const double t = r.trace.t[k], e = std::abs(r.trace.y_at(k, 0));
    if (t >= 0.5 + rec - 1e-12) {
      if (first_after == r.trace.size()) first_after = k;
      EXPECT_LE(e, band) << "t = " << t;
    }
  }
  ASSERT_GT(first_after, 0u);
  EXPECT_GT(std::abs(r.trace.y_at(first_after - 1, 0)), band) << "recovery_time is when |e| last entered the band";
  // The dropout changed the response: its peak error exceeds the fault-free one.
  EXPECT_GT(r.metrics["peak_abs_e"][0], free.metrics["peak_abs_e"][0]);
}

TEST(SimFaults, BadFaultsAreRefusedNamingTheField) {
  const FirstOrder p;
  const design::Design d = design::design(p.spec(kLimit, kTs));
  const auto message = [&](const sim::Fault& f, sim::ControllerMode mode = sim::ControllerMode::automatic) {
    sim::SimOptions o = options(false);
    o.mode = mode;
    o.faults = {f};
    try {
      sim::Simulator<Plant, 1, 1, double> s(plant(p), d, o);
    } catch (const sim::SimError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const auto has = [](const std::string& m, const std::string& part) {
    EXPECT_NE(m.find(part), std::string::npos) << "message: " << m << "\nexpected: " << part;
  };
  has(message(fault(sim::FaultKind::nan, 0.5, 0.2)), "end = 0.2 s; expected end > start = 0.5");
  has(message(fault(sim::FaultKind::nan, -1, 0.2)), "start = -1 s; expected a finite time >= 0");
  has(message(fault(sim::FaultKind::nan, 0.1, 0.2, 1.0)), "kind = \"nan\" takes no value");
  has(message(fault(sim::FaultKind::stuck, 0.1, 0.2)), "needs value, the stuck reading");
  has(message(fault(sim::FaultKind::effectiveness, 0.1, 0.2, 1.5, sim::FaultOn::input)),
      "value = 1.5; kind = \"effectiveness\" expects the remaining effectiveness in [0, 1]");
  has(message(fault(sim::FaultKind::limit, 0.1, 0.2, 0.0, sim::FaultOn::input)), "expects the new limit");
  has(message(fault(sim::FaultKind::dropout, 0.1, 0.2, kNaN, sim::FaultOn::input)),
      "is a sensor fault and cannot act on u");
  has(message(fault(sim::FaultKind::limit, 0.1, 0.2, 1.0)), "is an actuator fault; it needs on = \"u\"");
  has(message(fault(sim::FaultKind::nan, 0.1, 0.2, kNaN, sim::FaultOn::state)), "needs a design that feeds back");
  sim::Fault ch = fault(sim::FaultKind::nan, 0.1, 0.2);
  ch.channel = 3;
  has(message(ch), "fault[0] (nan on y[3]): channel = 3 is out of range; expected 0 <= channel < 1");
  has(message(fault(sim::FaultKind::nan, 0.1, 0.2), sim::ControllerMode::continuous),
      "faults need the sampled controller");
}

}  // namespace

// Processor-in-the-loop test: the real firmware (the runtime core with an
// emitted gains header) runs on a simulated chip while the plant is simulated
// on the host, closed loop, exchanging only the sampled signals each sample
// (y, the measured state x for a G-term design, and u). The chip is a
// ChipLink (chip_link.hpp), picked by the firmware's ELF machine:
//   AVR: pil_firmware.cpp on an ATmega328P in simavr (avr_link.hpp);
//   ARM: cortexm/pil_firmware.cpp on a Cortex-M4F in qemu-system-arm
//        (mps2-an386, semihosting; qemu_link.hpp).
//
// The plant side mirrors the project's sampled simulation
// (adrc::sim::Simulator, simulator.hpp): the same plant, Boost.Odeint RK4 with
// step h on the same grid (sim/grid.hpp), piecewise-constant signals at the
// step's midpoint, u held over each sample. The reference is that simulator
// itself with CtlScalar = float (core::Controller<float> on the host).
//
// Two comparisons of u, sample by sample, with tolerances from float rounding:
//
// 1. The chip against its twin: the host's core::Controller<float> with the
//    simulator's gains, stepped on exactly the floats the chip was sent. Both
//    evaluate the same sequence of IEEE 754 single operations (the core's
//    loops; no FMA contraction: the host build is ISO -std=c++17, i.e.
//    -ffp-contract=off, on x86-64 without FMA). The link says how many ulps
//    of the input limit its arithmetic may add (ChipLink::u_tolerance_ulps:
//    0 for the M4F's correctly rounded FPU, 64 for avr-libc's float
//    routines); the figure printed is what the chip did (0 on both so far).
//
// 2. The chip against the trace of the host simulation itself, tolerance
//    tol_u = 64 ulp of the input limit, 64 * 2^(floor(log2 u_max) - 23)
//    (6.1e-5 for the case study's u_max = 10, 4.9e-4 for the IWP's 100).
//    This side integrates the plant with its own RK4 loop, which agrees with
//    the simulator's (which reuses smooth signals' values across steps) up to
//    double rounding. The chip's arithmetic being checked by 1., what is left
//    is a sample that lies that close to a float rounding boundary and is
//    sent as the neighbouring float: a one-ulp change of one input, which
//    moves u by that ulp times the input's gain and then decays through the
//    stable loop. 64 ulp of u_max is an allowance for that, not a worst-case
//    bound; the measured figure is far below it (the IWP's 7.1e-8 with a
//    bit-exact twin; the case study has none). The IAE must agree within 0.5 %.
//
// After the closed loop, fault injection: a NaN and an out-of-range value
// in y (and in the gyro for the IWP) must return kInputFault with u held at
// the last good output; a valid sample afterwards must clear the fault.
//
// With the argument "faults", the closed loop itself runs with the faults of
// pil_faults() (sim/fault.hpp: a NaN burst, a dropout, a spike, a drift, a
// loss of actuator effectiveness), applied on the host side by the same
// FaultInjector the simulator uses: the chip's statuses must equal its twin's,
// sample by sample, and its u and IAE must agree with the host simulation of
// the same faults as above.
//
// With the argument "transfer" (issue 27's runtime calls), the closed loop
// starts in manual with the ESO tracking (track), engages (engage) and runs
// under a rate limit (set_rate_limit), as the simulator's
// SimOptions::transfer and rate_limit do: the twin gets the same calls, and
// the engage sample's u must equal the manual u within core/bumpless.hpp's
// bound, every |du| stay within the rate limit.
//
// Also reported where the simulator counts them (simavr): the cycles of every
// step, their maximum against the budget Ts * f_CPU.
//
// usage: pil_harness PLANT FIRMWARE.elf SCENARIO.toml CASE T [faults|transfer]
//   PLANT: case_study | iwp
#include <boost/numeric/odeint/stepper/runge_kutta4.hpp>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <fstream>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "adrc/core/controller.hpp"
#include "adrc/core/status.hpp"
#include "adrc/design/to_gains.hpp"
#include "adrc/codegen/emit_header.hpp"
#include "adrc/scenario/scenario.hpp"
#include "adrc/sim/fault.hpp"
#include "adrc/sim/grid.hpp"
#include "adrc/sim/plants/case_study.hpp"
#include "adrc/sim/plants/iwp.hpp"
#include "adrc/sim/signal.hpp"
#include "adrc/sim/simulator.hpp"
#include "avr_link.hpp"
#include "qemu_link.hpp"

namespace {

using namespace adrc;
using embedded::ChipLink;

constexpr double kIaeTolerance = 0.005;  // the 0.5 %
constexpr double kTraceUlps = 64;        // u vs the host simulation: see the file comment

struct Figures {
  std::size_t samples = 0;
  double max_du = 0, t_max_du = 0, tol_u = 0;  // chip vs the host simulation's trace
  double max_du_twin = 0, tol_twin = 0;         // chip vs the host core on the chip's inputs
  std::size_t twin_differs = 0;                 // samples where the two are not bit-identical
  double iae_pil = 0, iae_host = 0;
  std::size_t chip_faults = 0;  // samples the chip flagged kInputFault or kStateFault
  double max_rate = 0;          // max |u(k) - u(k-1)| on the chip, with a rate limit
  std::uint64_t max_cycles = 0, sum_cycles = 0;
  double budget = 0;
  int failures = 0;
};

void fail(Figures& f, const std::string& m) {
  std::printf("FAIL: %s\n", m.c_str());
  ++f.failures;
}

// The closed loop with the chip as the controller; mirrors
// Simulator::run_sampled (no one-sample delay, x0 = xhat0 = 0).
template <class Plant, unsigned NX>
void run_pil(const Plant& plant, const design::Design& d, const sim::SimOptions& o, ChipLink& ctl,
             const sim::Result& host, Figures& f) {
  constexpr unsigned N = Plant::N, NU = Plant::NU, NY = Plant::NY, ND = Plant::ND;
  using State = std::array<double, N + NY>;  // plant state, IAE integrals
  const bool measured = d.G.size() > 0;
  const double Ts = d.eso->Ts;
  const auto ks = static_cast<std::uint64_t>(std::llround(Ts / o.h));
  f.budget = Ts * ctl.clock_hz();

  std::vector<double> bps, periods;
  for (std::size_t i = 0; i < o.disturbance.size(); ++i) {
    o.disturbance[i].breakpoints(o.T, bps);
    o.disturbance[i].periodic_breakpoints(periods);
  }
  sim::fault_breakpoints(o.faults, o.T, bps);
  sim::Grid grid(o.h, o.T, bps, periods);
  sim::FaultInjector faults(o.faults, NY, NX, NU);

  // The host trace at the sample instants: u after each sample.
  std::vector<double> u_host;
  {
    const sim::Trace& tr = host.trace;
    for (std::size_t k = 0; k < tr.size(); ++k) {
      const double r = tr.t[k] / Ts;
      if (std::abs(r - std::round(r)) < 1e-6 && tr.t[k] < o.T - 0.5 * Ts) u_host.push_back(tr.u_at(k, 0));
    }
  }

  // The twin: the host's float core with the same gains as the simulator's,
  // stepped on exactly the floats sent to the chip.
  const core::Gains<float, NX, 1, NU, NY> twin_gains = design::to_gains<float, NX, 1, NU, NY>(d);
  core::Controller<float, NX, 1, NU, NY> twin(twin_gains);
  State z{};
  double u_applied[NU] = {}, u_plant[NU] = {};
  const sim::Transfer& tf = o.transfer;
  bool engaged = tf.engage_at < 0;
  float ua[NU] = {}, du_max[NU] = {}, u_prev[NU] = {};
  for (unsigned j = 0; j < NU && !engaged; ++j) ua[j] = static_cast<float>(tf.manual_u[j]);
  if (!o.rate_limit.empty()) {
    for (unsigned j = 0; j < NU; ++j) du_max[j] = static_cast<float>(o.rate_limit[j] * Ts);  // as the simulator
    const float y0[NY] = {}, x0[NX] = {};
    float u0[NU];
    ctl.command(ChipLink::kRateLimit, y0, measured ? x0 : nullptr, du_max, u0);
    twin.set_rate_limit(du_max);
  }
  const auto sample = [&](double t) {
    double x[N], y[NY], xm[Plant::NM] = {};
    for (unsigned i = 0; i < N; ++i) x[i] = z[i];
    plant.output(x, y);
    if (measured) plant.measured_state(x, xm);
    if (!faults.empty()) faults.sense(t, y, measured ? xm : nullptr);
    float yc[NY], xc[NX], uc[NU];
    for (unsigned i = 0; i < NY; ++i) yc[i] = static_cast<float>(y[i]);
    if (measured)
      for (unsigned i = 0; i < NX; ++i) xc[i] = static_cast<float>(xm[i]);
    ChipLink::Command cmd = ChipLink::kStep;
    if (!engaged) cmd = t + 1e-9 * o.h < tf.engage_at ? ChipLink::kTrack : ChipLink::kEngage;
    const core::Status st = ctl.command(cmd, yc, measured ? xc : nullptr, engaged ? nullptr : ua, uc);
    if (core::is_fault(st)) {
      if (faults.empty()) throw std::runtime_error("the chip reported a fault at t = " + std::to_string(t));
      ++f.chip_faults;
    }
    f.max_cycles = std::max(f.max_cycles, ctl.last_cycles());
    f.sum_cycles += ctl.last_cycles();
    float ut[NU];
    core::Status st_twin;
    if (cmd == ChipLink::kTrack) {
      st_twin = measured ? twin.track(yc, xc, ua) : twin.track(yc, ua);
      for (unsigned j = 0; j < NU; ++j) ut[j] = twin.held_output()[j];
    } else if (cmd == ChipLink::kEngage) {
      // the engage bound (bumpless.hpp) on the chip's u, n = NE + NX, eps = 2^-24
      double a0 = 0;
      for (unsigned j = 0; j < NX + 1; ++j) a0 += std::abs(double(twin_gains.F[0][j]) * twin.state()[j]);
      const double bound = (2.0 * (2 * NX + 1) + 6) * std::ldexp(1.0, -24) * (3 * a0 + 2 * std::abs(double(ua[0])));
      st_twin = measured ? twin.engage(yc, xc, ua, ut) : twin.engage(yc, ua, ut);
      std::printf("  engage at t = %.4f s: |u - u_manual| = %.3g (bound %.3g)\n", t, std::abs(double(uc[0]) - ua[0]),
                  bound);
      if (!(std::abs(double(uc[0]) - ua[0]) <= bound)) fail(f, "the engage moved u by more than the bound");
      engaged = !core::is_fault(st);
    } else {
      st_twin = measured ? twin.step(yc, xc, ut) : twin.step(yc, ut);
    }
    if (!o.rate_limit.empty() && cmd != ChipLink::kTrack)  // the limit is on ADRC's u, not the operator's
      for (unsigned j = 0; j < NU; ++j) {
        const double d_u = std::abs(double(uc[j]) - u_prev[j]);
        f.max_rate = std::max(f.max_rate, d_u);
        if (d_u > double(du_max[j]) + std::ldexp(1.0, -23) * (std::abs(double(u_prev[j])) + du_max[j]))
          fail(f, "at t = " + std::to_string(t) + " |du| = " + std::to_string(d_u) + " beyond the rate limit");
      }
    for (unsigned j = 0; j < NU; ++j) u_prev[j] = uc[j];
    if (st_twin != st)
      fail(f, "at t = " + std::to_string(t) + " the chip's status is " + std::to_string(st) + ", its twin's " +
                  std::to_string(st_twin));
    if (std::memcmp(ut, uc, sizeof ut) != 0) ++f.twin_differs;
    for (unsigned j = 0; j < NU; ++j)
      f.max_du_twin = std::max(f.max_du_twin, std::abs(static_cast<double>(uc[j]) - static_cast<double>(ut[j])));
    for (unsigned j = 0; j < NU; ++j) u_applied[j] = static_cast<double>(uc[j]);
    if (f.samples < u_host.size()) {
      const double du = std::abs(u_applied[0] - u_host[f.samples]);
      if (du > f.max_du) {
        f.max_du = du;
        f.t_max_du = t;
      }
    }
    ++f.samples;
  };

  struct Sys {
    const Plant* p;
    const sim::SimOptions* o;
    const double* u;
    double tm;
    void operator()(const State& s, State& ds, double t) const {
      double x[N], dx[N], y[NY], d[ND] = {}, u1[NU];
      for (unsigned i = 0; i < N; ++i) x[i] = s[i];
      for (unsigned j = 0; j < NU; ++j) u1[j] = u[j];
      for (unsigned i = 0; i < ND && i < o->disturbance.size(); ++i) d[i] = o->disturbance[i].value_in_step(t, tm);
      (*p)(t, x, u1, d, dx);
      p->output(x, y);
      for (unsigned i = 0; i < N; ++i) ds[i] = dx[i];
      for (unsigned i = 0; i < NY; ++i) ds[N + i] = std::abs(y[i]);
    }
  };
  boost::numeric::odeint::runge_kutta4<State> rk4;
  sample(0.0);
  while (!grid.done()) {
    const double t0 = grid.current().t;
    const sim::GridPoint& g = grid.next();
    const double tm = 0.5 * (t0 + g.t);
    if (faults.acts_on_input()) faults.actuate(tm, u_applied, u_plant);
    rk4.do_step(Sys{&plant, &o, faults.acts_on_input() ? u_plant : u_applied, tm}, z, t0, g.t - t0);
    if (!grid.done() && g.regular && g.k % ks == 0) sample(g.t);
  }
  f.iae_pil = z[N];
  f.iae_host = host.metrics["iae"][0];
  if (f.samples != u_host.size())
    fail(f, "the PIL ran " + std::to_string(f.samples) + " samples, the host trace has " + std::to_string(u_host.size()));

  // Fault injection: the firmware must hold its last output and flag the input.
  float last[NU];
  for (unsigned j = 0; j < NU; ++j) last[j] = static_cast<float>(u_applied[j]);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  constexpr float kOutOfRange = 4.0f;  // outside both generated ranges (|y| <= 0.5 rad, |y| <= 2)
  struct Probe {
    const char* what;
    float y;
    float x1;
    bool fault;
  };
  const std::vector<Probe> probes = {
      {"y = NaN", nan, 0.0f, true},
      {"y = +Inf", std::numeric_limits<float>::infinity(), 0.0f, true},
      {"y out of range (4)", kOutOfRange, 0.0f, true},
      {"gyro x[1] = NaN", 0.0f, nan, measured},
      {"valid sample", 0.0f, 0.0f, false},
  };
  for (const Probe& p : probes) {
    float yc[NY], xc[NX], uc[NU];
    for (unsigned i = 0; i < NY; ++i) yc[i] = p.y;
    for (unsigned i = 0; i < NX; ++i) xc[i] = i == 0 ? (std::isfinite(p.y) && std::abs(p.y) < 1 ? p.y : 0.0f) : p.x1;
    const core::Status st = ctl.step(yc, measured ? xc : nullptr, uc);
    const bool faulted = (st & core::kInputFault) != 0;
    const bool held = std::memcmp(uc, last, sizeof uc) == 0;
    std::printf("  fault injection: %-20s -> status %u (%s), u = %.9g (%s)", p.what, unsigned(st),
                faulted ? "kInputFault" : "no fault", double(uc[0]), held ? "held" : "new");
    if (ctl.counts_cycles())
      std::printf(", %llu cycles", static_cast<unsigned long long>(ctl.last_cycles()));
    std::printf("\n");
    if (faulted != p.fault) fail(f, std::string(p.what) + ": expected " + (p.fault ? "kInputFault" : "no fault"));
    if (p.fault && !held) fail(f, std::string(p.what) + ": the output was not held at the last good value");
    if (!p.fault)
      for (unsigned j = 0; j < NU; ++j) last[j] = uc[j];
  }
  ctl.finish();
}

// The chip that runs the firmware, by the ELF header's e_machine.
std::unique_ptr<ChipLink> make_link(const std::string& elf, unsigned ny, unsigned nx, unsigned nu, bool measured) {
  constexpr unsigned kEmArm = 40, kEmAvr = 83;
  std::ifstream in(elf, std::ios::binary);
  unsigned char h[20] = {};
  if (!in.read(reinterpret_cast<char*>(h), sizeof h) || std::memcmp(h, "\x7f" "ELF", 4) != 0)
    throw std::runtime_error(elf + ": not an ELF file");
  const unsigned machine = h[18] | (h[19] << 8);  // little-endian e_machine: both targets are
  if (machine == kEmAvr) {
    auto avr = std::make_unique<embedded::AvrLink>(elf, ny, nx, nu);  // the mailbox always has x[NX]
    std::printf("  marker overhead %llu cycles (subtracted)\n",
                static_cast<unsigned long long>(avr->marker_overhead()));
    return avr;
  }
  if (machine == kEmArm) return std::make_unique<embedded::QemuLink>(elf, ny, measured ? nx : 0, nu);
  throw std::runtime_error(elf + ": e_machine " + std::to_string(machine) + "; expected " +
                           std::to_string(kEmAvr) + " (AVR, simavr) or " + std::to_string(kEmArm) +
                           " (ARM, qemu-system-arm)");
}

template <class Plant, unsigned NX>
int run(const Plant& plant, const scenario::Scenario& s, const scenario::GammaCase& c, const sim::SimOptions& o,
        const std::string& elf, double u_abs_max) {
  const design::Design d = scenario::design_case(s, c);
  sim::SimOptions ho = o;
  ho.record_every = 1;
  const sim::Result host = sim::Simulator<Plant, NX, 1, float>(plant, d, ho).run();
  const std::unique_ptr<ChipLink> link = make_link(elf, Plant::NY, NX, Plant::NU, d.G.size() > 0);
  std::printf("  chip: %s\n", link->name().c_str());
  Figures f;
  // ulps of the largest |u| (the input limit): see the file comment.
  const double ulp = std::ldexp(1.0, std::ilogb(u_abs_max) - 23);
  f.tol_u = kTraceUlps * ulp;
  f.tol_twin = link->u_tolerance_ulps() * ulp;
  run_pil<Plant, NX>(plant, d, o, *link, host, f);
  const double iae_rel = f.iae_pil / f.iae_host - 1;
  std::printf("  samples %zu at Ts = %g s, T = %g s\n", f.samples, d.eso->Ts, o.T);
  if (!o.faults.empty()) {
    std::printf("  faults: %zu; the chip flagged %zu samples, the host simulation %.6g s of kInputFault "
                "(%.0f samples)\n",
                o.faults.size(), f.chip_faults, host.metrics["input_fault_time"][0],
                host.metrics["input_fault_time"][0] / d.eso->Ts);
    if (f.chip_faults == 0) fail(f, "no fault reached the chip");
    if (std::abs(static_cast<double>(f.chip_faults) * d.eso->Ts -
                 host.metrics["input_fault_time"][0] - host.metrics["state_fault_time"][0]) > 1e-9)
      fail(f, "the chip flagged a different number of fault samples than the host simulation");
  }
  std::printf("  max |u_PIL - u_host| = %.3g (at t = %.4f s), tolerance %.3g (64 ulp of %g)\n", f.max_du,
              f.t_max_du, f.tol_u, u_abs_max);
  std::printf("  chip vs host core on the same inputs: max |du| = %.3g, %zu of %zu samples not bit-identical, "
              "tolerance %.3g (%s)\n",
              f.max_du_twin, f.twin_differs, f.samples, f.tol_twin, link->u_tolerance_reason().c_str());
  if (!o.rate_limit.empty())
    std::printf("  rate limit %.6g per sample: max |u(k) - u(k-1)| on the chip = %.6g\n", o.rate_limit[0] * d.eso->Ts,
                f.max_rate);
  std::printf("  IAE PIL = %.9g, host = %.9g, relative difference %.3g (tolerance %.3g)\n", f.iae_pil, f.iae_host,
              iae_rel, kIaeTolerance);
  if (link->counts_cycles())
    std::printf("  cycles per step: max %llu, mean %.0f; budget Ts * %g MHz = %.0f (%.0f%% used)\n",
                static_cast<unsigned long long>(f.max_cycles), double(f.sum_cycles) / double(f.samples),
                link->clock_hz() / 1e6, f.budget, 100.0 * double(f.max_cycles) / f.budget);
  else
    std::printf("  cycles per step: not counted (the simulator is not cycle-accurate)\n");
  if (!(f.max_du <= f.tol_u)) fail(f, "max |u_PIL - u_host| above the tolerance");
  if (!(f.max_du_twin <= f.tol_twin) || (f.tol_twin == 0 && f.twin_differs > 0))
    fail(f, "the chip's u differs from the host core's on the same inputs by more than the tolerance");
  if (!(std::abs(iae_rel) <= kIaeTolerance)) fail(f, "IAE differs by more than 0.5 %");
  if (link->counts_cycles() && !(double(f.max_cycles) < f.budget))
    fail(f, "a step takes longer than Ts on the " + link->name());
  std::printf("%s\n", f.failures ? "PIL FAILED" : "PIL passed");
  return f.failures ? 1 : 0;
}

}  // namespace

// The closed-loop faults of the "faults" runs, within the firmware's
// measurement ranges where a reading is meant to pass (|y| <= 2 for the case
// study; |theta| <= 0.5 rad, |gyro| <= 35 rad/s for the IWP).
std::vector<sim::Fault> pil_faults(bool iwp) {
  const double none = std::numeric_limits<double>::quiet_NaN();
  using K = sim::FaultKind;
  using On = sim::FaultOn;
  std::vector<sim::Fault> v = {
      sim::make_fault(K::nan, On::output, 0, 0.2, 0.23, none),     // a NaN burst in the pulse
      sim::make_fault(K::dropout, On::output, 0, 0.6, 0.7, none),  // the sensor repeats itself
      sim::make_fault(K::spike, On::output, 0, 1.0, 1.5, iwp ? 0.02 : 0.3),
      sim::make_fault(K::drift, On::output, 0, 1.5, 2.0, iwp ? 0.01 : 0.2),
      sim::make_fault(K::effectiveness, On::input, 0, 2.0, 2.5, 0.5),
  };
  v[2].every = 0.1;
  if (iwp) v.push_back(sim::make_fault(K::dropout, On::state, 1, 0.4, 0.45, none));  // the gyro
  return v;
}

int main(int argc, char** argv) {
  const std::string mode = argc == 7 ? argv[6] : "";
  if (argc != 6 && !(argc == 7 && (mode == "faults" || mode == "transfer"))) {
    std::fprintf(stderr, "usage: %s case_study|iwp FIRMWARE.elf SCENARIO.toml CASE T [faults|transfer]\n", argv[0]);
    return 2;
  }
  try {
    const std::string plant = argv[1], elf = argv[2];
    const scenario::Scenario s = scenario::load_scenario(argv[3]);
    const scenario::GammaCase& c = scenario::find_case(s, argv[4]);
    sim::SimOptions o;
    o.T = std::stod(argv[5]);
    o.h = 1e-4;
    const double u_abs_max = std::max(std::abs(s.spec.u_min(0)), std::abs(s.spec.u_max(0)));
    std::printf("PIL %s: %s, Gamma case \"%s\", firmware %s\n", plant.c_str(), s.name.c_str(), c.name.c_str(),
                elf.substr(elf.find_last_of('/') + 1).c_str());
    if (mode == "faults") o.faults = pil_faults(plant == "iwp");
    if (mode == "transfer") {  // manual u = 0.05 (the ESO tracking) until 0.3 s, in the pulse; 20 per s (0.01 per sample)
      o.transfer.engage_at = 0.3;
      o.transfer.manual_u = {0.05};
      o.rate_limit = {20.0};
    }
    if (plant == "case_study") {
      o.disturbance = {sim::Signal::pulse(0.1, 0.5, 1.0) + sim::Signal::sine(2, 1)};
      return run<sim::plants::CaseStudy, 2>(sim::plants::CaseStudy{}, s, c, o, elf, u_abs_max);
    }
    if (plant == "iwp") {
      sim::IwpPlant P;  // PI^2 speed loop and DC motor
      o.disturbance = {sim::Signal::pulse(0.1, 0.5, P.p.J() * 1.0)};
      return run<sim::IwpPlant, 2>(P, s, c, o, elf, u_abs_max);
    }
    std::fprintf(stderr, "unknown plant '%s'\n", plant.c_str());
    return 2;
  } catch (const std::exception& e) {
    std::printf("PIL FAILED: %s\n", e.what());
    return 1;
  }
}

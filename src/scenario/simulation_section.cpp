// The scenario's [simulation] and [reference] tables (schema: docs/scenarios.md).
//
// [simulation] maps onto sim::SimOptions and sim::PlantSpec; its
// [[simulation.disturbance]] cases each give d(t) as a sum of terms. Sizes are
// checked against the true plant (x0: its states; channels: its disturbance
// inputs) and the design (xhat0: n + q), so a wrong file fails here, with the
// key and its line, not inside the simulator.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

#include "toml_reader.hpp"

namespace adrc::scenario {

const std::vector<std::string>& metric_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v;
    for (const sim::MetricInfo& m : sim::kMetrics)
      if (m.format != sim::MetricFormat::flag) v.emplace_back(m.name);
    return v;
  }();
  return names;
}

double metric_value(const sim::Metrics& m, const std::string& name) { return m[name].at(0); }

namespace detail {

unsigned term_channel(const Reader& in, const toml::table& t, const std::string& path, unsigned channels,
                      const char* owner, const char* unit) {
  const toml::node* ch = t.get("channel");
  if (!ch) return 0;
  const auto* ci = ch->as_integer();
  if (!ci || ci->get() < 0 || ci->get() >= static_cast<std::int64_t>(channels))
    in.fail(path + " channel", ch,
            std::string("expected an integer ") + unit + " in [0, " + std::to_string(channels) + ") (" + owner +
                " " + std::to_string(channels) + " " + unit + (channels == 1 ? "" : "s") + "), got " + describe(*ch));
  return static_cast<unsigned>(ci->get());
}

namespace {

using sim::Term;

// One term of a signal: an inline table {kind = "...", amp = ..., ...}.
// Returns the term and its channel.
std::pair<Term, unsigned> parse_term(const Reader& in, const toml::node& node, const std::string& path,
                                     unsigned channels) {
  const toml::table& t = in.table(node, path);
  const Term::Kind kind = in.enumeration<Term::Kind>(in.required(t, "kind", path, "the term's kind"), path + " kind",
                                                     {{"constant", Term::Kind::constant},
                                                      {"step", Term::Kind::step},
                                                      {"pulse", Term::Kind::pulse},
                                                      {"sine", Term::Kind::sine},
                                                      {"noise", Term::Kind::noise}});
  Term k;
  k.kind = kind;
  const auto num = [&](std::string_view key, const std::string& expected) {
    return in.number(in.required(t, key, path, expected), path + " " + std::string(key));
  };
  switch (kind) {
    case Term::Kind::constant:
      in.check_keys(t, path, {"kind", "amp", "channel"});
      k.amp = num("amp", "the constant's value");
      break;
    case Term::Kind::step:
      in.check_keys(t, path, {"kind", "amp", "t0", "channel"});
      k.amp = num("amp", "the step's height");
      k.t0 = num("t0", "the step time in s");
      break;
    case Term::Kind::pulse:
      in.check_keys(t, path, {"kind", "amp", "t0", "t1", "channel"});
      k.amp = num("amp", "the pulse's height");
      k.t0 = num("t0", "the pulse's start in s");
      k.t1 = num("t1", "the pulse's end in s (the pulse is on for t0 <= t < t1)");
      if (!(k.t1 > k.t0))
        in.fail(path + " t1", t.get("t1"),
                "expected t1 > t0 = " + number_text(k.t0) + " (the pulse is on for t0 <= t < t1), got " +
                    number_text(k.t1));
      break;
    case Term::Kind::sine:
      in.check_keys(t, path, {"kind", "amp", "omega", "phase", "channel"});
      k.amp = num("amp", "the sine's amplitude");
      k.omega = num("omega", "the angular frequency in rad/s");
      if (const toml::node* ph = t.get("phase")) k.phase = in.number(*ph, path + " phase");
      break;
    case Term::Kind::noise: {
      in.check_keys(t, path, {"kind", "amp", "period", "seed", "channel"});
      k.amp = num("amp", "the noise's standard deviation");
      if (k.amp < 0) in.fail(path + " amp", t.get("amp"), "expected a standard deviation >= 0, got " + number_text(k.amp));
      k.period = in.positive(in.required(t, "period", path, "the sample period of the noise in s, > 0"),
                             path + " period");
      const toml::node& sn = in.required(t, "seed", path, "an integer seed >= 0");
      const auto* si = sn.as_integer();
      if (!si || si->get() < 0) in.fail(path + " seed", &sn, "expected an integer seed >= 0, got " + describe(sn));
      k.seed = static_cast<std::uint64_t>(si->get());
      break;
    }
  }
  return {k, term_channel(in, t, path, channels, "the signal has", "channel")};
}

// An array of terms -> one Signal per channel.
std::vector<sim::Signal> parse_signals(const Reader& in, const toml::node& node, const std::string& path,
                                       unsigned channels) {
  const auto* a = node.as_array();
  if (!a)
    in.fail(path, &node,
            "expected an array of terms, e.g. [{kind = \"sine\", amp = 2.0, omega = 1.0}], got " + describe(node));
  std::vector<sim::Signal> out(channels);
  for (std::size_t i = 0; i < a->size(); ++i) {
    const auto [term, ch] = parse_term(in, *a->get(i), path + "[" + std::to_string(i) + "]", channels);
    sim::Signal s;
    switch (term.kind) {
      case Term::Kind::constant: s = sim::Signal::constant(term.amp); break;
      case Term::Kind::step: s = sim::Signal::step(term.t0, term.amp); break;
      case Term::Kind::pulse: s = sim::Signal::pulse(term.t0, term.t1, term.amp); break;
      case Term::Kind::sine: s = sim::Signal::sine(term.amp, term.omega, term.phase); break;
      case Term::Kind::noise: s = sim::Signal::noise(term.amp, term.period, term.seed); break;
    }
    out[ch] += s;
  }
  return out;
}

std::vector<double> std_vector(const Vector& v) { return std::vector<double>(v.data(), v.data() + v.size()); }

std::vector<double> sized_vector(const Reader& in, const toml::table& t, std::string_view key,
                                 const std::string& path, std::size_t size, const std::string& meaning) {
  const toml::node* n = t.get(key);
  if (!n) return {};
  const Vector v = in.vector(*n, path + " " + std::string(key));
  if (static_cast<std::size_t>(v.size()) != size)
    in.fail(path + " " + std::string(key), n,
            "expected " + std::to_string(size) + " entries (" + meaning + "), got " + std::to_string(v.size()) + " " +
                render(*n));
  return std_vector(v);
}

// [[simulation.fault]]: sensor and actuator faults in time windows (sim/fault.hpp).
std::vector<sim::Fault> parse_faults(const Context& c, const toml::node& node, const sim::SimOptions& o,
                                     unsigned ny, unsigned nm, unsigned nu) {
  const Reader& in = c.in;
  const auto* a = node.as_array();
  if (!a || !a->is_array_of_tables())
    in.fail("[simulation] fault", &node, "expected [[simulation.fault]] tables, got " + describe(node));
  if (!a->empty() && (!c.s.spec.Ts || o.mode == sim::ControllerMode::continuous))
    in.fail("[simulation] fault", &node,
            "faults need the sampled controller ([sampling] Ts, controller \"auto\" or \"sampled\"); the "
            "continuous ESO has no samples to corrupt");
  const bool measured = c.s.spec.gamma_acts_on == design::ActsOn::measured;
  std::vector<sim::Fault> out;
  for (std::size_t i = 0; i < a->size(); ++i) {
    const std::string fp = "[[simulation.fault]] " + std::to_string(i);
    const toml::node& fn = *a->get(i);
    const toml::table& ft = *fn.as_table();
    in.check_keys(ft, fp, {"kind", "on", "channel", "start", "end", "value", "every"});
    sim::Fault f;
    f.kind = in.enumeration<sim::FaultKind>(
        in.required(ft, "kind", fp, "the fault's kind"), fp + " kind",
        {{"nan", sim::FaultKind::nan}, {"inf", sim::FaultKind::inf}, {"-inf", sim::FaultKind::neg_inf},
         {"stuck", sim::FaultKind::stuck}, {"dropout", sim::FaultKind::dropout}, {"spike", sim::FaultKind::spike},
         {"drift", sim::FaultKind::drift}, {"effectiveness", sim::FaultKind::effectiveness},
         {"limit", sim::FaultKind::limit}});
    if (const toml::node* v = ft.get("on"))
      f.on = in.enumeration<sim::FaultOn>(*v, fp + " on",
                                          {{"y", sim::FaultOn::output}, {"x", sim::FaultOn::state}, {"u", sim::FaultOn::input}});
    else if (!sim::sensor_kind(f.kind))
      f.on = sim::FaultOn::input;  // effectiveness and limit act on u only
    const unsigned n = f.on == sim::FaultOn::output ? ny : (f.on == sim::FaultOn::state ? nm : nu);
    f.channel = term_channel(in, ft, fp, n, "the true plant has",
                             f.on == sim::FaultOn::output ? "output" : (f.on == sim::FaultOn::state ? "measured state" : "input"));
    f.start = in.number(in.required(ft, "start", fp, "the fault's start in s"), fp + " start");
    if (const toml::node* v = ft.get("end")) f.end = in.number(*v, fp + " end");
    if (const toml::node* v = ft.get("value")) f.value = in.number(*v, fp + " value");
    if (const toml::node* v = ft.get("every")) f.every = in.number(*v, fp + " every");
    const std::string problem = sim::fault_problem(f, ny, nm, nu, measured);
    if (!problem.empty()) in.fail(fp, &fn, problem);
    out.push_back(f);
  }
  return out;
}

// [simulation] rate_limit and [simulation.transfer] (issue 27): the runtime
// core's rate limit, manual-to-auto transfer and gain switch (sim/options.hpp).
void parse_runtime(const Context& c, const toml::table& t, sim::SimOptions& o, std::string& switch_case,
                   unsigned nu) {
  const Reader& in = c.in;
  const std::string path = "[simulation]";
  const bool sampled = c.s.spec.Ts && o.mode != sim::ControllerMode::continuous;
  const std::string needs = "needs the sampled controller ([sampling] Ts, controller \"auto\" or \"sampled\")";
  if (const toml::node* v = t.get("rate_limit")) {
    if (!sampled) in.fail(path + " rate_limit", v, needs);
    o.rate_limit = sized_vector(in, t, "rate_limit", path, nu, "max |du/dt| per input in u's units per s, > 0");
    for (double r : o.rate_limit)
      if (!(r > 0)) in.fail(path + " rate_limit", v, "expected rates > 0 (u's units per s), got " + render(*v));
  }
  const toml::node* tn = t.get("transfer");
  if (!tn) return;
  const std::string tp = "[simulation.transfer]";
  const toml::table& tt = in.table(*tn, tp);
  in.check_keys(tt, tp, {"engage_at", "manual_u", "switch_at", "switch_to"});
  if (!sampled) in.fail(tp, tn, needs);
  sim::Transfer& tf = o.transfer;
  const auto time = [&](const char* key) {
    const toml::node* v = tt.get(key);
    const double x = in.number(*v, tp + " " + key);
    if (!(x >= 0 && x < o.T))
      in.fail(tp + " " + key, v, "expected a time in s in [0, T = " + number_text(o.T) + "), got " + number_text(x));
    return x;
  };
  if (tt.get("engage_at")) {
    tf.engage_at = time("engage_at");
    tf.manual_u = sized_vector(in, tt, "manual_u", tp, nu, "the manual u per input, applied before engage_at");
    if (tf.manual_u.empty()) in.fail(tp + " manual_u", tn, "engage_at needs manual_u, the u applied before it");
  } else if (const toml::node* v = tt.get("manual_u")) {
    in.fail(tp + " manual_u", v, "manual_u needs engage_at, the time ADRC takes over");
  }
  const toml::node* sw = tt.get("switch_to");
  if (tt.get("switch_at") && !sw) in.fail(tp + " switch_at", tt.get("switch_at"), "switch_at needs switch_to, a Gamma case");
  if (sw && !tt.get("switch_at")) in.fail(tp + " switch_to", sw, "switch_to needs switch_at, the time of the switch");
  if (!sw) return;
  tf.switch_at = time("switch_at");
  if (tf.engage_at >= 0 && !(tf.switch_at > tf.engage_at))
    in.fail(tp + " switch_at", tt.get("switch_at"),
            "expected a switch after engage_at = " + number_text(tf.engage_at) + ", got " + number_text(tf.switch_at));
  switch_case = in.string(*sw, tp + " switch_to");
  if (std::none_of(c.s.cases.begin(), c.s.cases.end(), [&](const GammaCase& g) { return g.name == switch_case; })) {
    std::string known;
    for (const auto& g : c.s.cases) known += (known.empty() ? "\"" : ", \"") + g.name + "\"";
    in.fail(tp + " switch_to", sw, "unknown Gamma case \"" + switch_case + "\"; [[compensator.Gamma]] names: " + known);
  }
}

}  // namespace

void parse_simulation(Context& c, const toml::node& node) {
  const Reader& in = c.in;
  const std::string path = "[simulation]";
  const toml::table& t = in.table(node, path);
  in.check_keys(t, path,
                {"T", "h", "integrator", "rtol", "atol", "controller", "one_sample_delay", "input_delay", "x0", "xhat0",
                 "record_every", "settle_relative", "settle_absolute", "divergence_bound", "max_steps", "plant", "disturbance",
                 "output_noise", "state_noise", "reference", "fault", "rate_limit", "transfer"});
  SimulationSpec sp;
  sim::SimOptions& o = sp.options;
  o.T = in.positive(in.required(t, "T", path, "the end time in s, > 0"), path + " T");
  o.h = in.positive(in.required(t, "h", path, "the integration step in s, > 0"), path + " h");
  if (o.h > o.T) in.fail(path + " h", t.get("h"), "expected h <= T = " + number_text(o.T) + ", got " + number_text(o.h));
  if (const toml::node* v = t.get("max_steps")) {
    o.max_steps = in.positive(*v, path + " max_steps");
    if (o.max_steps < 1) in.fail(path + " max_steps", v, "expected a step count >= 1, got " + number_text(o.max_steps));
  }
  if (std::ceil(o.T / o.h) > o.max_steps)
    in.fail(path + " T", t.get("T"),
            "T = " + number_text(o.T) + " s at h = " + number_text(o.h) + " s is " + number_text(std::ceil(o.T / o.h)) +
                " steps, more than max_steps = " + number_text(o.max_steps) +
                " (raise max_steps, or h, if the run is meant to be that long)");
  if (const toml::node* v = t.get("integrator"))
    o.integrator = in.enumeration(*v, path + " integrator", kIntegrators);
  if (const toml::node* v = t.get("rtol")) o.rtol = in.positive(*v, path + " rtol");
  if (const toml::node* v = t.get("atol")) o.atol = in.positive(*v, path + " atol");
  if (const toml::node* v = t.get("controller")) {
    o.mode = in.enumeration(*v, path + " controller", kControllerModes);
    if (o.mode == sim::ControllerMode::sampled && !c.s.spec.Ts)
      in.fail(path + " controller", v, "\"sampled\" needs a [sampling] table with Ts");
  }
  if (c.s.spec.Ts && o.mode != sim::ControllerMode::continuous) {
    const double ratio = *c.s.spec.Ts / o.h;
    if (std::abs(ratio - std::round(ratio)) > 1e-9 * ratio || std::round(ratio) < 1)
      in.fail(path + " h", t.get("h"),
              "expected the sampled controller's Ts = " + number_text(*c.s.spec.Ts) +
                  " to be an integer multiple of h, got h = " + number_text(o.h) + " (Ts / h = " +
                  number_text(ratio) + ")");
  }
  if (const toml::node* v = t.get("one_sample_delay")) {
    const auto* b = v->as_boolean();
    if (!b) in.fail(path + " one_sample_delay", v, "expected true or false, got " + describe(*v));
    o.one_sample_delay = b->get();
  }
  if (const toml::node* v = t.get("input_delay")) {
    o.input_delay = in.number(*v, path + " input_delay");
    if (!(o.input_delay >= 0))
      in.fail(path + " input_delay", v, "expected a delay in s, >= 0, got " + number_text(o.input_delay));
    if (o.input_delay > 0 && (!c.s.spec.Ts || o.mode == sim::ControllerMode::continuous))
      in.fail(path + " input_delay", v,
              "a delay needs the sampled controller ([sampling] Ts, controller \"auto\" or \"sampled\"); the "
              "continuous ESO has no delay line");
  }
  if (const toml::node* v = t.get("record_every")) {
    const auto* i = v->as_integer();
    if (!i || i->get() < 0)
      in.fail(path + " record_every", v, "expected an integer >= 0 (0: no trace), got " + describe(*v));
    o.record_every = static_cast<std::size_t>(i->get());
  }
  const toml::node* sr = t.get("settle_relative");
  const toml::node* sa = t.get("settle_absolute");
  if (sr && sa) in.fail(path + " settle_absolute", sa, "give either settle_relative or settle_absolute, not both");
  if (sr) {
    o.settle.relative = in.positive(*sr, path + " settle_relative");
    if (o.settle.relative >= 1)
      in.fail(path + " settle_relative", sr, "expected a fraction of the peak in (0, 1), got " + number_text(o.settle.relative));
  }
  if (sa) o.settle.absolute = in.positive(*sa, path + " settle_absolute");
  if (const toml::node* v = t.get("divergence_bound")) o.divergence_bound = in.positive(*v, path + " divergence_bound");

  const toml::node* pn = t.get("plant");
  sp.plant = parse_true_plant(c, pn ? &in.table(*pn, "[simulation.plant]") : nullptr);
  const unsigned nx = sp.plant.plant().n(), nd = sp.plant.plant().p(), nm = sp.plant.plant().nm();
  o.x0 = sized_vector(in, t, "x0", path, nx, "the true plant's states");
  o.xhat0 = sized_vector(in, t, "xhat0", path, static_cast<std::size_t>(c.dims.n + c.dims.q),
                         "the ESO's n + q states");

  const toml::node& dn = in.required(t, "disturbance", path,
                                     "an array of tables [[simulation.disturbance]] with name and terms");
  const auto* da = dn.as_array();
  if (!da || da->empty() || !da->is_array_of_tables())
    in.fail(path + " disturbance", &dn,
            "expected one or more [[simulation.disturbance]] tables, got " + describe(dn));
  for (std::size_t i = 0; i < da->size(); ++i) {
    const std::string dp = "[[simulation.disturbance]] " + std::to_string(i);
    const toml::table& dt = *da->get(i)->as_table();
    in.check_keys(dt, dp, {"name", "terms"});
    DisturbanceCase dc;
    dc.name = in.string(in.required(dt, "name", dp, "a name, e.g. \"sin\""), dp + " name");
    if (dc.name.empty()) in.fail(dp + " name", dt.get("name"), "expected a non-empty name, got \"\"");
    for (const DisturbanceCase& prev : sp.disturbances)
      if (prev.name == dc.name) in.fail(dp + " name", dt.get("name"), "duplicate disturbance name \"" + dc.name + "\"");
    const toml::node& terms = in.required(dt, "terms", dp, "an array of terms");
    dc.d = parse_signals(in, terms, dp + " terms", nd);
    for (const sim::Signal& sig : dc.d) {  // pulses and noise periods against h
      try {
        sig.validate(o.h, "the grid");
      } catch (const sim::SimError& e) {
        in.fail(dp + " terms", &terms, std::string(e.what()) + " (h is [simulation] h)");
      }
    }
    sp.disturbances.push_back(std::move(dc));
  }
  if (const toml::node* v = t.get("output_noise"))
    o.output_noise = parse_signals(in, *v, path + " output_noise", static_cast<unsigned>(c.dims.r));
  if (const toml::node* v = t.get("state_noise")) {
    if (c.s.spec.gamma_acts_on != design::ActsOn::measured)
      in.fail(path + " state_noise", v, "needs [compensator] acts_on = \"measured\" (no state is measured otherwise)");
    o.state_noise = parse_signals(in, *v, path + " state_noise", nm);
  }
  if (const toml::node* v = t.get("reference")) o.reference = parse_tracking(c, *v);
  if (const toml::node* v = t.get("fault"))
    o.faults = parse_faults(c, *v, o, sp.plant.plant().r(), nm, sp.plant.plant().m());
  parse_runtime(c, t, o, sp.switch_case, static_cast<unsigned>(c.dims.m));
  c.s.simulation = std::move(sp);
}

void parse_reference(Context& c, const toml::node& node) {
  const Reader& in = c.in;
  const std::string path = "[reference]";
  const toml::table& t = in.table(node, path);
  Reference& ref = c.s.reference;
  for (auto&& [key, value] : t) {
    const std::string k(key.str());
    if (k == "source") {
      ref.source = in.string(value, path + " source");
      continue;
    }
    if (k == "table") {
      ref.table = in.string(value, path + " table");
      continue;
    }
    if (k == "approximate") {
      const auto* a = value.as_array();
      if (!a) in.fail(path + " approximate", &value, "expected an array of metric names, got " + describe(value));
      for (const toml::node& e : *a) ref.approximate.push_back(in.string(e, path + " approximate"));
      continue;
    }
    const auto& names = metric_names();
    if (std::find(names.begin(), names.end(), k) == names.end()) {
      std::string known = "source, table, approximate";
      for (const auto& nm : names) known += ", " + nm;
      in.fail(path + " " + k, &value, "unknown key; known keys: " + known);
    }
    const std::string mp = "[reference." + k + "]";
    const toml::table& mt = in.table(value, mp);
    for (auto&& [dkey, dval] : mt) {
      const std::string dname(dkey.str());
      const std::string dp = "[reference." + k + "." + dname + "]";
      if (!c.s.simulation)
        in.fail(dp, &dval, "[reference] values need a [simulation] table with the disturbance cases");
      const auto& ds = c.s.simulation->disturbances;
      if (std::none_of(ds.begin(), ds.end(), [&](const DisturbanceCase& d) { return d.name == dname; })) {
        std::string known;
        for (const auto& d : ds) known += (known.empty() ? "\"" : ", \"") + d.name + "\"";
        in.fail(dp, &dval, "unknown disturbance case; [[simulation.disturbance]] names: " + known);
      }
      const toml::table& gt = in.table(dval, dp);
      for (auto&& [gkey, gval] : gt) {
        const std::string gname(gkey.str());
        if (std::none_of(c.s.cases.begin(), c.s.cases.end(), [&](const GammaCase& g) { return g.name == gname; })) {
          std::string known;
          for (const auto& g : c.s.cases) known += (known.empty() ? "\"" : ", \"") + g.name + "\"";
          in.fail(dp + " \"" + gname + "\"", &gval, "unknown Gamma case; [[compensator.Gamma]] names: " + known);
        }
        ref.values[k][dname][gname] = in.number(gval, dp + " \"" + gname + "\"");
      }
    }
  }
  for (const std::string& a : ref.approximate)
    if (!ref.values.count(a)) in.fail(path + " approximate", t.get("approximate"), "names \"" + a + "\", which has no values here");
}

}  // namespace detail
}  // namespace adrc::scenario

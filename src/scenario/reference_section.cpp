// [simulation.reference]: the reference v(t) of the outputs (sim/reference.hpp;
// schema: docs/scenarios.md). Checked here against the design model, so that
// a model the reference cannot be mapped onto fails at its key and line.
#include <string>

#include "adrc/sim/state_reference.hpp"
#include "toml_reader.hpp"

namespace adrc::scenario::detail {
namespace {

using Kind = sim::ReferenceTerm::Kind;

// One term: an inline table {kind = "...", ...}; returns the signal and its channel.
std::pair<sim::ReferenceSignal, unsigned> parse_reference_term(const Reader& in, const toml::node& node,
                                                               const std::string& path, unsigned channels) {
  const toml::table& t = in.table(node, path);
  const Kind kind = in.enumeration<Kind>(in.required(t, "kind", path, "the term's kind"), path + " kind",
                                         {{"constant", Kind::constant},
                                          {"step", Kind::step},
                                          {"ramp", Kind::ramp},
                                          {"sine", Kind::sine},
                                          {"move", Kind::move}});
  const auto num = [&](std::string_view key, const std::string& expected) {
    return in.number(in.required(t, key, path, expected), path + " " + std::string(key));
  };
  const auto opt = [&](std::string_view key, double dflt) {
    const toml::node* n = t.get(key);
    return n ? in.number(*n, path + " " + std::string(key)) : dflt;
  };
  sim::ReferenceSignal s;
  switch (kind) {
    case Kind::constant:
      in.check_keys(t, path, {"kind", "amp", "channel"});
      s = sim::ReferenceSignal::constant(num("amp", "the constant's value"));
      break;
    case Kind::step:
      in.check_keys(t, path, {"kind", "amp", "t0", "channel"});
      s = sim::ReferenceSignal::step(opt("t0", 0), num("amp", "the step's height"));
      break;
    case Kind::ramp: {
      in.check_keys(t, path, {"kind", "slope", "t0", "t1", "channel"});
      const double t0 = opt("t0", 0), t1 = opt("t1", std::numeric_limits<double>::infinity());
      if (!(t1 > t0))
        in.fail(path + " t1", t.get("t1"),
                "expected the ramp's end t1 > t0 = " + number_text(t0) + ", got " + number_text(t1));
      s = sim::ReferenceSignal::ramp(t0, num("slope", "the ramp's slope per s"), t1);
      break;
    }
    case Kind::sine:
      in.check_keys(t, path, {"kind", "amp", "omega", "phase", "channel"});
      s = sim::ReferenceSignal::sine(num("amp", "the sine's amplitude"),
                                     num("omega", "the angular frequency in rad/s"), opt("phase", 0));
      break;
    case Kind::move: {
      in.check_keys(t, path, {"kind", "amp", "t0", "duration", "smoothness", "channel"});
      const double D = in.positive(in.required(t, "duration", path, "the move's duration in s, > 0"),
                                   path + " duration");
      unsigned K = 0;
      if (const toml::node* k = t.get("smoothness")) {
        const auto* ki = k->as_integer();
        if (!ki || ki->get() < 1 || ki->get() > static_cast<std::int64_t>(sim::kMaxMoveSmoothness))
          in.fail(path + " smoothness", k,
                  "expected an integer in [1, " + std::to_string(sim::kMaxMoveSmoothness) +
                      "] (the derivatives that vanish at both ends; 2: minimum jerk), got " + describe(*k));
        K = static_cast<unsigned>(ki->get());
      }
      s = sim::ReferenceSignal::move(opt("t0", 0), D, num("amp", "the move's length"), K);
      break;
    }
  }
  return {s, term_channel(in, t, path, channels, "the plant has", "output")};
}

}  // namespace

std::vector<sim::ReferenceSignal> parse_tracking(Context& c, const toml::node& node) {
  const Reader& in = c.in;
  const std::string path = "[simulation.reference]";
  const toml::table& t = in.table(node, path);
  in.check_keys(t, path, {"terms", "prefilter", "setpoint_weight"});
  const auto channels = static_cast<unsigned>(c.dims.r);
  const toml::node& tn = in.required(t, "terms", path, "an array of terms, e.g. [{kind = \"step\", amp = 1.0}]");
  const auto* a = tn.as_array();
  if (!a || a->empty())
    in.fail(path + " terms", &tn,
            "expected a non-empty array of terms, e.g. [{kind = \"step\", amp = 1.0, t0 = 0.5}], got " +
                describe(tn));
  std::vector<sim::ReferenceSignal> out(channels);
  for (std::size_t i = 0; i < a->size(); ++i) {
    auto [s, ch] = parse_reference_term(in, *a->get(i), path + " terms[" + std::to_string(i) + "]", channels);
    out[ch] += s;
  }

  sim::Prefilter f;
  const toml::node* pn = t.get("prefilter");
  if (pn) {
    const std::string pp = path + " prefilter";
    const toml::table& pt = in.table(*pn, pp);
    in.check_keys(pt, pp, {"order", "bandwidth"});
    const toml::node& on = in.required(pt, "order", pp, "the filter's order k >= 1, omega^k / (s + omega)^k");
    const auto* oi = on.as_integer();
    if (!oi || oi->get() < 1 || oi->get() > 12)
      in.fail(pp + " order", &on, "expected an integer order in [1, 12], got " + describe(on));
    f.order = static_cast<unsigned>(oi->get());
    f.bandwidth = in.positive(in.required(pt, "bandwidth", pp, "omega in rad/s, > 0"), pp + " bandwidth");
  }
  if (const toml::node* wn = t.get("setpoint_weight")) {
    if (!pn)
      in.fail(path + " setpoint_weight", wn,
              "needs a prefilter: the weight is the share of each step passed unfiltered, the rest goes through "
              "the prefilter");
    f.weight = in.number(*wn, path + " setpoint_weight");
    if (!(f.weight >= 0 && f.weight <= 1))
      in.fail(path + " setpoint_weight", wn, "expected a weight in [0, 1], got " + number_text(f.weight));
  }
  for (sim::ReferenceSignal& s : out)
    if (!s.empty()) s.filtered(f);

  // The map onto the design model's state (tracking needs the relative degrees to sum to n).
  try {
    const design::PlantModel& p = c.s.spec.plant;
    (void)sim::state_reference(p.A, p.Bu, p.C);
  } catch (const sim::SimError& e) {
    std::string msg = e.what();
    const std::string prefix = "simulation: ";
    if (msg.rfind(prefix, 0) == 0) msg = msg.substr(prefix.size());
    in.fail(path, &t, msg);
  }
  return out;
}

}  // namespace adrc::scenario::detail

#include "facade.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>
#include <toml++/toml.h>

#include "adrc/codegen/emit_fixed_header.hpp"
#include "adrc/codegen/emit_header.hpp"
#include "adrc/design/error.hpp"
#include "adrc/design/loop_outputs.hpp"
#include "adrc/report/design_report.hpp"
#include "adrc/report/loop_figures.hpp"
#include "adrc/report/loop_report.hpp"
#include "adrc/report/tables.hpp"
#include "adrc/scenario/option_names.hpp"
#include "adrc/scenario/scenario.hpp"
#include "adrc/scenario/scenario_paths.hpp"
#include "adrc/sim/metrics.hpp"
#include "adrc/studies/result_table.hpp"
#include "adrc/studies/run.hpp"
#include "labels.hpp"

namespace adrc::web {
namespace {

json number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json numbers(const std::vector<double>& v) {
  json a = json::array();
  for (double x : v) a.push_back(number(x));
  return a;
}

// A failure of one stage, as the CLI words it (apps/adrc/main.cpp).
struct Failure {
  std::string stage, message;
};

std::string reply_error(const std::string& stage, const std::string& message) {
  return json{{"ok", false}, {"stage", stage}, {"error", message}}.dump();
}

// The request's scenario: "text" with "set" applied, and its source name.
struct Request {
  json body;
  std::string text, source;
};

// The request's object, its "text" and "source", nothing applied.
Request read_body(const std::string& request_json) {
  Request r;
  try {
    r.body = json::parse(request_json);
  } catch (const json::exception& e) {
    throw Failure{"request", std::string("the request is not JSON: ") + e.what()};
  }
  if (!r.body.is_object()) throw Failure{"request", "the request is not a JSON object"};
  const auto text = r.body.find("text");
  if (text == r.body.end() || !text->is_string()) throw Failure{"request", "the request has no \"text\" string"};
  r.source = r.body.value("source", std::string("<string>"));
  r.text = text->get<std::string>();
  return r;
}

Request read_request(const std::string& request_json) {
  Request r = read_body(request_json);
  const auto text_set = r.body.find("set_text");
  if (text_set != r.body.end()) {
    if (!text_set->is_array()) throw Failure{"request", "\"set_text\" is not an array of [path, string]"};
    for (const json& a : *text_set) {
      if (!a.is_array() || a.size() != 2 || !a[0].is_string() || !a[1].is_string())
        throw Failure{"request", "\"set_text\": " + a.dump() + " is not [path, string]"};
      try {
        r.text = scenario::set_string(r.text, a[0].get<std::string>(), a[1].get<std::string>(), r.source);
      } catch (const scenario::ScenarioError& e) {
        throw Failure{"scenario", e.what()};
      }
    }
  }
  const auto set = r.body.find("set");
  if (set == r.body.end()) return r;
  std::vector<std::pair<std::string, double>> assignments;
  if (!set->is_array()) throw Failure{"request", "\"set\" is not an array of [path, value]"};
  for (const json& a : *set) {
    if (!a.is_array() || a.size() != 2 || !a[0].is_string())
      throw Failure{"request", "\"set\": " + a.dump() + " is not [path, value]"};
    double v = 0;
    if (a[1].is_number()) {
      v = a[1].get<double>();
    } else if (a[1].is_string() && (a[1] == "inf" || a[1] == "-inf")) {  // JSON has no infinity
      v = a[1] == "inf" ? HUGE_VAL : -HUGE_VAL;
    } else {
      throw Failure{"request", r.source + ": " + a[0].get<std::string>() + " = " + a[1].dump() +
                                   ": expected a number"};
    }
    assignments.emplace_back(a[0].get<std::string>(), v);
  }
  try {
    r.text = scenario::set_numeric(r.text, assignments, r.source);
  } catch (const scenario::ScenarioError& e) {
    throw Failure{"scenario", e.what()};
  }
  return r;
}

scenario::Scenario parse(const Request& r) {
  try {
    return scenario::parse_scenario(r.text, r.source);
  } catch (const scenario::ScenarioError& e) {
    throw Failure{"scenario", e.what()};
  } catch (const design::DesignError& e) {
    throw Failure{"scenario", e.what()};
  }
}

// Runs f, turning the library's errors into the stage's Failure.
template <class F>
auto stage(const char* name, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const Failure&) {
    throw;
  } catch (const scenario::ScenarioError& e) {
    throw Failure{name, e.what()};
  } catch (const design::DesignError& e) {
    throw Failure{name, e.what()};
  } catch (const std::exception& e) {
    throw Failure{name, std::string("unexpected: ") + e.what()};
  }
}

template <class F>
std::string reply(F&& f) {
  try {
    json j = f();
    j["ok"] = true;
    return j.dump();
  } catch (const Failure& e) {
    return reply_error(e.stage, e.message);
  } catch (const std::exception& e) {
    return reply_error("request", std::string("unexpected: ") + e.what());
  } catch (...) {
    return reply_error("request", "unexpected exception");
  }
}

bool starts_with(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

// The rows of Gamma that act: row i reaches u through column i of
// Pi = (B_u'B_u)^-1 B_u' (eq. 7).
std::vector<bool> acting_rows(const design::Matrix& Pi) {
  std::vector<bool> acts(static_cast<std::size_t>(Pi.cols()));
  const double scale = Pi.cwiseAbs().maxCoeff();
  for (Eigen::Index i = 0; i < Pi.cols(); ++i)
    acts[static_cast<std::size_t>(i)] = Pi.col(i).cwiseAbs().maxCoeff() > 1e-12 * scale;
  return acts;
}

// The group of a control, or "" for a number the page does not offer.
std::string group_of(const std::string& path) {
  if (starts_with(path, "compensator.Gamma")) return "gamma";
  if (starts_with(path, "observer.")) return "observer";
  if (starts_with(path, "lq.")) return "lq";
  if (starts_with(path, "sampling.")) return "sampling";
  if (starts_with(path, "limits.")) return "limits";
  if (starts_with(path, "plant.") && !starts_with(path, "plant.operating_point")) return "plant";
  if (starts_with(path, "simulation.plant.")) return "plant";
  if (starts_with(path, "simulation.disturbance")) {
    const auto dot = path.rfind('.');
    return path.compare(dot, std::string::npos, ".amp") == 0 ? "disturbance" : "";
  }
  if (starts_with(path, "simulation.reference")) {
    const auto dot = path.rfind('.');
    const std::string leaf = path.substr(dot + 1);
    return leaf == "amp" || leaf == "slope" ? "reference" : "";
  }
  if (path == "simulation.T" || path == "simulation.h" || path == "simulation.input_delay") return "simulation";
  return "";
}

// The Gamma entry's row from ".value[i][j]", or -1.
int gamma_row(const std::string& path) {
  const auto at = path.rfind(".value[");
  if (at == std::string::npos) return -1;
  return std::stoi(path.substr(at + 7));
}

// The string settings the page offers as a choice, where the file has them:
// the values docs/scenarios.md lists (parse_scenario checks them).
struct Choice {
  const char* path;
  std::vector<std::string> options;
};
template <class E, std::size_t N>
std::vector<std::string> names(const scenario::OptionName<E> (&table)[N]) {
  std::vector<std::string> out;
  for (const auto& o : table) out.emplace_back(o.name);
  return out;
}
const std::vector<Choice>& choices() {  // the option tables (scenario/option_names.hpp)
  static const std::vector<Choice> all = {
      {"sampling.discretization", names(scenario::kEsoDiscretizations)},
      {"sampling.form", names(scenario::kEsoForms)},
      {"simulation.integrator", names(scenario::kIntegrators)},
      {"simulation.controller", names(scenario::kControllerModes)},
      {"compensator.acts_on", names(scenario::kActsOn)},
  };
  return all;
}

json trace_json(const studies::Cell& c, const scenario::Scenario& s, std::size_t n) {
  const sim::Trace& tr = c.result.trace;
  json y = json::array(), e = json::array(), u = json::array(), dhat = json::array(), d = json::array(),
       sat = json::array();
  for (std::size_t k = 0; k < tr.size(); ++k) {
    y.push_back(number(tr.y_at(k, 0)));
    e.push_back(number(tr.y_at(k, 0) - tr.v_at(k, 0)));
    u.push_back(number(tr.u_at(k, 0)));
    if (tr.ne > n) dhat.push_back(number(tr.ehat_at(k, n)));
    if (tr.nd > 0) d.push_back(number(tr.d_at(k, 0)));
    sat.push_back(tr.saturated[k] != 0);
  }
  return json{{"Gamma", s.cases[c.gamma].name},
              {"disturbance", s.simulation->disturbances[c.disturbance].name},
              {"t", numbers(tr.t)},
              {"y", y},
              {"e", e},
              {"u", u},
              {"dhat", dhat},
              {"d", d},
              {"saturated", sat}};
}

// The Bode data of each case: of the loop that runs (the sampled one when
// the design has Ts), or of both kinds.
json loops_json(const std::vector<studies::CaseAnalysis>& cases, bool both) {
  json out = json::array();
  for (const auto& c : cases)
    for (const design::LoopAnalysis* a : {&c.continuous, c.sampled ? &*c.sampled : nullptr}) {
      if (!a || (!both && c.sampled && a == &c.continuous)) continue;
      json cols = json::object();
      for (const auto& col : report::loop_columns(*a, report::figure_range(*a), true)) cols[col.name] = numbers(col.v);
      out.push_back(json{{"case", c.name}, {"kind", report::loop_kind(*a)}, {"columns", cols}});
    }
  return out;
}

const char* of_name(sim::MetricOf of) {
  switch (of) {
    case sim::MetricOf::output: return "output";
    case sim::MetricOf::input: return "input";
    case sim::MetricOf::run: break;
  }
  return "run";
}

const char* format_name(sim::MetricFormat f) {
  switch (f) {
    case sim::MetricFormat::sci: return "sci";
    case sim::MetricFormat::seconds: return "seconds";
    case sim::MetricFormat::percent: return "percent";
    case sim::MetricFormat::flag: break;
  }
  return "flag";
}

const char* sense_name(design::Sense s) {
  switch (s) {
    case design::Sense::lower: return "lower";
    case design::Sense::higher: return "higher";
    case design::Sense::magnitude: return "magnitude";
    case design::Sense::none: break;
  }
  return "none";
}

}  // namespace

std::string version() { return ADRC_WEB_VERSION; }

std::string describe() {
  return reply([] {
    json metrics = json::array();
    for (const sim::MetricInfo& m : sim::kMetrics)
      metrics.push_back(json{{"name", std::string(m.name)},
                             {"label", std::string(m.label)},
                             {"unit", std::string(m.unit)},
                             {"description", std::string(m.description)},
                             {"of", of_name(m.of)},
                             {"format", format_name(m.format)}});
    // The loop analysis's outputs (design::kLoopOutputs), in the same form.
    json loop = json::array();
    for (const design::LoopOutputInfo& o : design::kLoopOutputs)
      loop.push_back(json{{"name", std::string(o.name)},
                          {"label", std::string(o.label)},
                          {"unit", std::string(o.unit)},
                          {"description", std::string(o.description)},
                          {"of", o.of == design::LoopOutputOf::input ? "input" : "loop"},
                          {"better", sense_name(o.better)},
                          {"sampled_only", o.sampled_only}});
    return json{{"version", ADRC_WEB_VERSION}, {"metrics", metrics}, {"loop_outputs", loop}};
  });
}

std::string read_table(const std::string& request_json) {
  return reply([&] {
    const Request r = read_body(request_json);
    try {
      return studies::to_json(studies::read_table(r.text, r.source));
    } catch (const studies::TableError& e) {
      throw Failure{"table", e.what()};
    }
  });
}

std::string controls(const std::string& request_json) {
  return reply([&] {
    const Request r = read_request(request_json);
    const scenario::Scenario s = parse(r);
    const std::vector<std::string> paths = stage("scenario", [&] { return scenario::numeric_paths(r.text, r.source); });
    // Pi from the first case's design (Pi depends on B_u only); a refused
    // design offers every Gamma entry.
    std::vector<bool> acts;
    try {
      acts = acting_rows(scenario::design_case(s, s.cases.at(0)).Pi);
    } catch (const std::exception&) {
    }
    const toml::table doc = toml::parse(r.text);
    json controls = json::array();
    for (const std::string& p : paths) {
      const std::string g = group_of(p);
      if (g.empty()) continue;
      if (g == "gamma") {
        const int row = gamma_row(p);
        if (row < 0 || (!acts.empty() && (static_cast<std::size_t>(row) >= acts.size() ||
                                          !acts[static_cast<std::size_t>(row)])))
          continue;
      }
      const double v = scenario::numeric_value(r.text, p, r.source);  // +-inf as "inf", "-inf", as "set" takes them
      json c{{"path", p}, {"value", std::isinf(v) ? json(v > 0 ? "inf" : "-inf") : number(v)}, {"group", g}};
      c.update(describe_control(s, doc, p, g));
      controls.push_back(std::move(c));
    }
    controls = pair_symmetric(std::move(controls));
    json text_controls = json::array();
    for (const Choice& c : choices())
      if (const auto v = doc.at_path(c.path).value<std::string>())
        text_controls.push_back(json{{"path", c.path}, {"value", *v}, {"options", c.options}});
    json cases = json::array(), dist = json::array();
    for (const auto& c : s.cases) cases.push_back(c.name);
    if (s.simulation)
      for (const auto& d : s.simulation->disturbances) dist.push_back(d.name);
    return json{{"name", s.name},
                {"description", s.description},
                {"cases", cases},
                {"disturbances", dist},
                {"sampled", s.spec.Ts.has_value()},
                {"persistent", persistent_disturbances(s)},
                {"controls", controls},
                {"matrices", constrained_matrices(controls, paths, r.text, r.source)},
                {"units", trace_units(s)},
                {"choices", text_controls}};
  });
}

std::string evaluate(const std::string& request_json) {
  return reply([&] {
    const Request r = read_request(request_json);
    scenario::Scenario s = parse(r);
    const json& q = r.body;
    json out;
    out["resolved"] = r.text;
    if (q.contains("cases")) {  // only these Gamma cases (the page recomputes the one a slider moved)
      const auto names = stage("request", [&] { return q.at("cases").get<std::vector<std::string>>(); });
      s = stage("request", [&] { return scenario::select_cases(s, names, {}); });
    }
    const std::vector<design::Design> designs = stage("design", [&] { return scenario::design_all(s); });
    out["design"] = report::report_json(s, designs);
    json warnings = json::array();
    for (std::size_t i = 0; i < designs.size(); ++i)
      for (const std::string& w : designs[i].warnings) warnings.push_back(s.cases[i].name + ": " + w);
    out["warnings"] = warnings;
    if (q.value("analyze", true)) {
      try {
        const auto cases = studies::analyze_scenario(s);
        out["analysis"] = report::analysis_json(s, cases);
        out["loops"] = loops_json(cases, q.value("loops", std::string("shown")) == "all");
      } catch (const std::exception& e) {
        out["analysis_error"] = e.what();
      }
    }
    if (s.simulation && q.value("simulate", true)) {
      if (q.contains("disturbance"))
        s = stage("request", [&] { return scenario::select_cases(s, {}, {q.at("disturbance").get<std::string>()}); });
      // Traces of at most `points` rows; the metrics are the run's own, on
      // every grid step, whatever the decimation.
      const double points = std::max(2.0, q.value("points", 1500.0));
      sim::SimOptions& o = s.simulation->options;
      const double steps = std::ceil(o.T / o.h);
      o.record_every = static_cast<std::size_t>(std::max(1.0, std::ceil(steps / points)));
      const studies::ScenarioRun run = stage("simulation", [&] { return studies::run_scenario(s, true); });
      out["metrics"] = report::metrics_json(run);
      const std::size_t n = static_cast<std::size_t>(s.spec.plant.A.rows());
      json traces = json::array();
      for (const auto& c : run.cells) traces.push_back(trace_json(c, s, n));
      out["traces"] = traces;
    }
    return out;
  });
}

std::string emit_header(const std::string& request_json) {
  return reply([&] {
    const Request r = read_request(request_json);
    const scenario::Scenario s = parse(r);
    const scenario::GammaCase& c = stage("header", [&]() -> const scenario::GammaCase& {
      return scenario::find_case(s, r.body.value("case", std::string()));
    });
    const design::Design d = stage("design", [&] { return scenario::design_case(s, c); });
    codegen::HeaderOptions opt;
    opt.scalar = r.body.value("double", false) ? codegen::HeaderScalar::float64 : codegen::HeaderScalar::float32;
    opt.generator = std::string("adrc ") + ADRC_WEB_VERSION + " (web tuner)";
    const bool fixed = r.body.value("fixed_point", false);
    const std::string header =
        stage("header", [&] { return fixed ? codegen::emit_fixed_header(s, c, d, opt) : codegen::emit_header(s, c, d, opt); });
    return json{{"header", header}, {"file_name", codegen::make_header_name(s, c) + ".h"}};
  });
}

}  // namespace adrc::web

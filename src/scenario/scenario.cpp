// Scenario reader: TOML (toml++) to design::DesignSpec plus the Gamma cases.
//
// Layout: a Reader carries the source name and formats every error as
//   <source>: <key path>: <what was expected>, got <value> (line N)
// The top level and each table list their known keys; a key not listed is an
// error. The top-level tables are parsed in the order of kSections (the plant
// first: the other tables are checked against its dimensions), so adding a
// table is one line there plus its parse function.
#include "adrc/scenario/scenario.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <memory>
#include <sstream>
#include <tuple>
#include <utility>

#include <toml++/toml.h>

#include "toml_reader.hpp"

#include "adrc/scenario/text_file.hpp"
#include "adrc/design/compensator.hpp"
#include "adrc/design/error.hpp"

namespace adrc::scenario {
namespace detail {
// [uncertainty] (uncertainty_spec.cpp): validated, not stored.
void parse_uncertainty(Context& c, const toml::node& node);
}  // namespace detail
namespace {

using design::ComplexVector;
using design::Matrix;
using design::Vector;
using detail::Context;
using detail::describe;
using detail::Keys;
using detail::number_text;
using detail::quoted_list;
using detail::Reader;
using detail::render;
using detail::shape_text;

// ------------------------------------------------------------------- tables

void parse_name(Context& c, const toml::node& n) {
  c.s.name = c.in.string(n, "name");
  if (c.s.name.empty()) c.in.fail("name", &n, "expected a non-empty string, got \"\"");
}

void parse_description(Context& c, const toml::node& n) { c.s.description = c.in.string(n, "description"); }

void parse_lq(Context& c, const toml::node& node) {
  const Reader& in = c.in;
  const std::string path = "[lq]";
  const toml::table& t = in.table(node, path);
  in.check_keys(t, path, {"Q", "R"});
  const auto n = c.dims.n, m = c.dims.m;
  const toml::node& q = in.required(t, "Q", path, "the n x n = " + shape_text(n, n) + " state weight Q >= 0 (eq. 8)");
  c.s.spec.Q = in.matrix(q, "[lq] Q");
  in.require_shape(c.s.spec.Q, n, n, "[lq] Q", q, "n x n, n = " + std::to_string(n));
  const toml::node& r = in.required(t, "R", path, "the m x m = " + shape_text(m, m) + " input weight R > 0 (eq. 8)");
  c.s.spec.R = in.matrix(r, "[lq] R");
  in.require_shape(c.s.spec.R, m, m, "[lq] R", r, "m x m, m = " + std::to_string(m));
}

ComplexVector poles(const Reader& in, const toml::node& node, const std::string& path) {
  const auto* a = node.as_array();
  if (!a || a->empty())
    in.fail(path, &node, "expected a non-empty array of poles (numbers, or [re, im] for a complex pole), got " +
                             describe(node));
  ComplexVector v(static_cast<Eigen::Index>(a->size()));
  for (std::size_t i = 0; i < a->size(); ++i) {
    const toml::node& e = *a->get(i);
    const std::string entry = "entry " + std::to_string(i);
    if (const auto* pair = e.as_array()) {
      if (pair->size() != 2)
        in.fail(path, &e, entry + ": expected a number (real pole) or [re, im] (complex pole), got " + describe(e));
      v(static_cast<Eigen::Index>(i)) = {in.number(*pair->get(0), path, false, entry + " re"),
                                         in.number(*pair->get(1), path, false, entry + " im")};
    } else if (e.is_number()) {
      v(static_cast<Eigen::Index>(i)) = {in.number(e, path, false, entry), 0.0};
    } else {
      in.fail(path, &e, entry + ": expected a number (real pole) or [re, im] (complex pole), got " + describe(e));
    }
  }
  return v;
}

void parse_observer(Context& c, const toml::node& node) {
  const Reader& in = c.in;
  const std::string path = "[observer]";
  const toml::table& t = in.table(node, path);
  in.check_keys(t, path, {"poles", "bandwidth", "L"});
  const auto ne = c.dims.n + c.dims.q, r = c.dims.r;
  std::string given;
  for (const char* k : {"poles", "bandwidth", "L"})
    if (t.get(k)) given += (given.empty() ? "" : " and ") + std::string(k);
  const int count = int(t.contains("poles")) + int(t.contains("bandwidth")) + int(t.contains("L"));
  if (count != 1)
    in.fail(path, &t, "expected exactly one of poles, bandwidth, L, got " + (count ? given : std::string("none")));
  design::ObserverSpec& o = c.s.spec.observer;
  o = {};
  if (const toml::node* p = t.get("poles")) {
    o.poles = poles(in, *p, "[observer] poles");
    if (o.poles->size() != ne)
      in.fail("[observer] poles", p, "expected n + q = " + std::to_string(ne) + " poles, got " +
                                         std::to_string(o.poles->size()) + " " + render(*p));
  } else if (const toml::node* b = t.get("bandwidth")) {
    o.bandwidth = in.positive(*b, "[observer] bandwidth");
  } else {
    const toml::node& l = *t.get("L");
    const auto* a = l.as_array();
    if (a && !a->empty() && a->get(0)->is_number()) {  // 1-D: a column, needs r = 1
      if (r != 1)
        in.fail("[observer] L", &l, "a 1-D L is a column and needs r = 1 output, but C has r = " +
                                        std::to_string(r) + " rows; give L as an (n+q) x r = " +
                                        shape_text(ne, r) + " array of rows, got " + render(l));
      o.gain = Matrix(in.vector(l, "[observer] L"));
    } else {
      o.gain = in.matrix(l, "[observer] L");
    }
    in.require_shape(*o.gain, ne, r, "[observer] L", l,
                     "(n+q) x r, n + q = " + std::to_string(ne) + ", r = " + std::to_string(r));
  }
}

void parse_compensator(Context& c, const toml::node& node) {
  const Reader& in = c.in;
  const std::string path = "[compensator]";
  const toml::table& t = in.table(node, path);
  in.check_keys(t, path, {"acts_on", "Gamma"});
  if (const toml::node* a = t.get("acts_on"))
    c.s.spec.gamma_acts_on = in.enumeration(*a, "[compensator] acts_on", kActsOn);
  const toml::node& g = in.required(t, "Gamma", path, "one or more [[compensator.Gamma]] tables with name and value");
  const auto* cases = g.as_array();
  const std::string expected = "expected an array of tables [[compensator.Gamma]], each with name and value";
  if (cases && cases->empty()) in.fail("[compensator] Gamma", &g, expected + " (at least one), got []");
  if (!cases || !cases->is_array_of_tables()) in.fail("[compensator] Gamma", &g, expected + ", got " + describe(g));
  const auto n = c.dims.n;
  std::vector<const toml::node*> where;
  for (std::size_t i = 0; i < cases->size(); ++i) {
    const toml::table& e = *cases->get(i)->as_table();
    const std::string item = "[[compensator.Gamma]][" + std::to_string(i) + "]";
    in.check_keys(e, item, {"name", "value"});
    GammaCase gc;
    const toml::node& name = in.required(e, "name", item, "a string naming the case");
    gc.name = in.string(name, item + " name");
    if (gc.name.empty()) in.fail(item + " name", &name, "expected a non-empty string, got \"\"");
    for (std::size_t k = 0; k < c.s.cases.size(); ++k)
      if (c.s.cases[k].name == gc.name)
        in.fail(item + " name", &name,
                "names must be unique, got \"" + gc.name + "\" again (first at [[compensator.Gamma]][" +
                    std::to_string(k) + "], line " + std::to_string(where[k]->source().begin.line) + ")");
    const std::string vpath = item + " (\"" + gc.name + "\") value";
    const toml::node& v = in.required(e, "value", item, "the n x n = " + shape_text(n, n) + " matrix Gamma >= 0");
    gc.Gamma = in.matrix(v, vpath);
    in.require_shape(gc.Gamma, n, n, vpath, v, "n x n, n = " + std::to_string(n));
    try {
      design::validate_gamma(gc.Gamma, n);  // Gamma >= 0 (eq. 7)
    } catch (const design::DesignError& err) {
      in.fail(vpath, &v, std::string(err.what()) + "; got " + render(v));
    }
    c.s.cases.push_back(std::move(gc));
    where.push_back(&name);
  }
}

void parse_limits(Context& c, const toml::node& node) {
  const Reader& in = c.in;
  const std::string path = "[limits]";
  const toml::table& t = in.table(node, path);
  in.check_keys(t, path, {"u_min", "u_max"});
  const toml::node* lo = t.get("u_min");
  const toml::node* hi = t.get("u_max");
  if (!lo && !hi) return;
  if (!lo || !hi)
    in.fail(lo ? "[limits] u_max" : "[limits] u_min", &t,
            "missing; give both u_min and u_max (m entries each, -inf/inf for no bound) or neither");
  const auto m = c.dims.m;
  Vector& umin = c.s.spec.u_min;
  Vector& umax = c.s.spec.u_max;
  umin = in.vector(*lo, "[limits] u_min", true);
  umax = in.vector(*hi, "[limits] u_max", true);
  for (const auto& [key, v, nd] : {std::tuple{"[limits] u_min", &umin, lo}, std::tuple{"[limits] u_max", &umax, hi}})
    if (v->size() != m)
      in.fail(key, nd, "expected m = " + std::to_string(m) + " entries, got " + std::to_string(v->size()) + " " +
                           render(*nd));
  for (Eigen::Index i = 0; i < m; ++i)
    if (!(umin(i) < umax(i)))
      in.fail("[limits] u_min", lo, "expected u_min(" + std::to_string(i) + ") < u_max(" + std::to_string(i) +
                                        "), got " + number_text(umin(i)) + " and " + number_text(umax(i)));
}

void parse_sampling(Context& c, const toml::node& node) {
  const Reader& in = c.in;
  const std::string path = "[sampling]";
  const toml::table& t = in.table(node, path);
  in.check_keys(t, path, {"Ts", "discretization", "form"});
  c.s.spec.Ts = in.positive(in.required(t, "Ts", path, "the sample period in seconds, > 0"), "[sampling] Ts");
  if (const toml::node* d = t.get("discretization"))
    c.s.spec.discretization = in.enumeration(*d, "[sampling] discretization", kEsoDiscretizations);
  if (const toml::node* f = t.get("form"))
    c.s.spec.form = in.enumeration(*f, "[sampling] form", kEsoForms);
}

// The known top-level keys, parsed in this order. Add a table here.
struct Section {
  std::string_view key;
  bool required;
  void (*parse)(Context&, const toml::node&);
};
constexpr Section kSections[] = {
    {"name", true, parse_name},
    {"description", false, parse_description},
    {"plant", true, detail::parse_plant},
    {"lq", true, parse_lq},
    {"observer", true, parse_observer},
    {"compensator", true, parse_compensator},
    {"limits", false, parse_limits},
    {"sampling", false, parse_sampling},
    {"simulation", false, detail::parse_simulation},
    {"reference", false, detail::parse_reference},
    {"sweep", false, detail::parse_sweep},
    {"uncertainty", false, detail::parse_uncertainty},
};

}  // namespace

Scenario parse_scenario(std::string_view toml_text, const std::string& source) {
  Reader in(source);
  const toml::table root = detail::parse_document(toml_text, source);
  for (auto&& [key, value] : root) {
    const std::string_view k = key.str();
    if (std::none_of(std::begin(kSections), std::end(kSections), [&](const Section& s) { return s.key == k; })) {
      std::string known;
      for (const Section& s : kSections) known += (known.empty() ? "" : ", ") + std::string(s.key);
      in.fail(value.is_table() ? "[" + std::string(k) + "]" : std::string(k), &value,
              "unknown top-level key (= " + describe(value) + "); known keys: " + known);
    }
  }
  Scenario s;
  s.source = source;
  Context c{in, s, {}, &root};
  for (const Section& sec : kSections) {
    const toml::node* n = root.get(sec.key);
    if (n)
      sec.parse(c, *n);
    else if (sec.required)
      in.fail(sec.key == "name" ? "name" : "[" + std::string(sec.key) + "]", nullptr,
              sec.key == "name" ? "missing required key, expected a string" : "missing required table");
  }
  return s;
}

Scenario load_scenario(const std::string& path) { return parse_scenario(read_text_file(path, "scenario"), path); }

design::Design design_case(const Scenario& s, const GammaCase& c) {
  design::DesignSpec spec = s.spec;
  spec.Gamma = c.Gamma;
  try {
    return design::design(spec);
  } catch (const design::DesignError& e) {
    throw ScenarioError(s.source + ": Gamma case \"" + c.name + "\": " + e.what());
  }
}

std::vector<design::Design> design_all(const Scenario& s) {
  std::vector<design::Design> out;
  out.reserve(s.cases.size());
  for (const GammaCase& c : s.cases) out.push_back(design_case(s, c));
  return out;
}

sim::SimOptions simulation_options(const Scenario& s, std::size_t disturbance) {
  if (!s.simulation) throw ScenarioError(s.source + ": no [simulation] table: nothing to run (see docs/scenarios.md)");
  sim::SimOptions o = s.simulation->options;
  o.disturbance = s.simulation->disturbances.at(disturbance).d;
  for (const GammaCase& c : s.cases)  // the gain set of a switch (issue 27)
    if (!s.simulation->switch_case.empty() && c.name == s.simulation->switch_case)
      o.transfer.switch_to = std::make_shared<const design::Design>(design_case(s, c));
  return o;
}

}  // namespace adrc::scenario

// The scenario's [plant] (the design model) and [simulation.plant] (the true
// plant), read through the plant registry (sim/plant_registry.hpp): a builtin's
// parameters, units, ranges and error messages come from its declaration.
//
// [plant]: builtin = "<name>" with [plant.parameters], or the matrices A, B_u,
// B_f, C. A builtin's design model is its analytic model (model = "analytic",
// the default when it has one) or the linearization of its dynamics at
// [plant.operating_point] (model = "linearized"), with B_f on the input's
// channels unless B_f is given.
//
// [simulation.plant]: the same builtin with parameters overridden (its keys
// are parameter names; the rest come from [plant.parameters]), another
// builtin (builtin = "<name>", its own parameters), or, for a plant given by
// matrices, A, B_u, C and B_d overriding the design model's.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "adrc/design/error.hpp"
#include "adrc/sim/equation_plant.hpp"
#include "adrc/sim/linearize_plant.hpp"
#include "adrc/sim/plants/lti.hpp"
#include "toml_reader.hpp"

namespace adrc::scenario::detail {

namespace {

// "builtin \"iwp\"", or "the equations" for a plant given as equations.
std::string plant_label(const sim::PlantInfo& info) {
  return info.name == "equations" ? std::string("the equations") : "builtin \"" + info.name + "\"";
}

std::string parameter_list(const sim::PlantInfo& info) {
  std::string s;
  for (const sim::Parameter& p : info.parameters)
    s += (s.empty() ? "" : ", ") + p.name + (p.unit.empty() ? "" : " [" + p.unit + "]");
  return s.empty() ? std::string("none") : s;
}

// One parameter's value from TOML: a number, or one of a choice's strings
// (a boolean for a false/true choice).
double parameter_value(const Reader& in, const sim::Parameter& p, const toml::node& v, const std::string& path) {
  if (p.is_choice()) {
    if (const auto* b = v.as_boolean())
      if (p.choices.size() == 2 && p.choices[0] == "false" && p.choices[1] == "true") return b->get() ? 1.0 : 0.0;
    const auto* s = v.as_string();
    if (s)
      for (std::size_t i = 0; i < p.choices.size(); ++i)
        if (p.choices[i] == s->get()) return static_cast<double>(i);
    in.fail(path, &v, "expected " + p.range_text() + ", got " + describe(v));
  }
  const double x = in.number(v, path);
  if (!p.admits(x))
    in.fail(path, &v, "expected a value in " + p.range_text() + (p.unit.empty() ? "" : " " + p.unit) + " (" +
                          p.description + "), got " + number_text(x));
  return x;
}

}  // namespace

void read_parameters(const Reader& in, const toml::table& t, const std::string& path, const sim::PlantInfo& info,
                     sim::ParameterValues& v, Keys skip) {
  for (auto&& [key, value] : t) {
    const std::string k(key.str());
    if (std::find(skip.begin(), skip.end(), k) != skip.end()) continue;
    const sim::Parameter* p = nullptr;
    for (const sim::Parameter& q : info.parameters)
      if (q.name == k) p = &q;
    if (!p)
      in.fail(path + " " + k, &value,
              "unknown parameter (= " + describe(value) + ") of " + plant_label(info) + "; its parameters: " +
                  parameter_list(info) +
                  (skip.size() ? "; other keys: " + join(skip) : ""));
    v.set(k, parameter_value(in, *p, value, path + " " + k));
  }
}

void prepare_parameters(const Reader& in, const toml::node* at, const std::string& path, const sim::PlantInfo& info,
                        sim::ParameterValues& v) {
  if (!info.prepare) return;
  try {
    info.prepare(v);
  } catch (const std::exception& e) {
    in.fail(path, at, plant_label(info) + ": " + e.what());
  }
}

namespace {

design::Vector point(const Reader& in, const toml::table* t, std::string_view key, const std::string& path,
                     unsigned size, const std::vector<sim::Channel>& names) {
  design::Vector v = design::Vector::Zero(size);
  if (!t) return v;
  const toml::node* n = t->get(key);
  if (!n) return v;
  v = in.vector(*n, path + " " + std::string(key));
  if (v.size() != static_cast<Eigen::Index>(size)) {
    std::string list;
    for (const sim::Channel& c : names) list += (list.empty() ? "" : ", ") + c.name;
    in.fail(path + " " + std::string(key), n,
            "expected " + std::to_string(size) + " entries (" + list + "), got " + std::to_string(v.size()) + " " +
                render(*n));
  }
  return v;
}

// [plant.equations] (or [simulation.plant.equations]) -> EquationSpec; the
// texts are compiled later (sim::equation_plant_info), which reports their faults.
sim::EquationSpec read_equations(const Reader& in, const toml::node& node, const std::string& path) {
  const toml::table& t = in.table(node, path);
  in.check_keys(t, path, {"states", "inputs", "disturbances", "parameters", "dx", "y"});
  sim::EquationSpec e;
  e.where = path;
  const auto names = [&](std::string_view key, bool required, const std::string& what) {
    std::vector<std::string> out;
    const toml::node* v = t.get(key);
    if (!v) {
      if (required) in.fail(path + " " + std::string(key), &t, "missing required key, expected " + what);
      return out;
    }
    const auto* a = v->as_array();
    if (!a) in.fail(path + " " + std::string(key), v, "expected " + what + ", got " + describe(*v));
    for (std::size_t i = 0; i < a->size(); ++i)
      out.push_back(in.string(*a->get(i), path + " " + std::string(key) + "[" + std::to_string(i) + "]"));
    return out;
  };
  e.states = names("states", true, "an array of state names, e.g. [\"x1\", \"x2\"]");
  e.inputs = names("inputs", true, "an array of input names, e.g. [\"u\"]");
  e.disturbances = names("disturbances", false, "an array of disturbance names, e.g. [\"d\"]");
  if (const toml::node* pv = t.get("parameters")) {
    const std::string pp = path + " parameters";
    if (const auto* pt = pv->as_table()) {
      for (auto&& [key, value] : *pt)
        e.parameters.emplace_back(std::string(key.str()), in.number(value, pp + " " + std::string(key.str())));
    } else if (pv->as_array()) {
      for (const std::string& name : names("parameters", false, ""))
        e.parameters.emplace_back(name, std::numeric_limits<double>::quiet_NaN());
    } else {
      in.fail(pp, pv, "expected a table of values, e.g. {b = 10.5}, or an array of names whose values "
                      "[plant.parameters] gives, got " + describe(*pv));
    }
  }
  const toml::node& dx = in.required(t, "dx", path, "one expression per state, as an array or a table keyed by state");
  if (const auto* a = dx.as_array()) {
    for (std::size_t i = 0; i < a->size(); ++i) e.derivatives.push_back(in.string(*a->get(i), path + " dx[" + std::to_string(i) + "]"));
  } else if (const auto* dt = dx.as_table()) {
    for (auto&& [key, value] : *dt)
      if (std::find(e.states.begin(), e.states.end(), key.str()) == e.states.end())
        in.fail(path + " dx " + std::string(key.str()), &value, "not a state; the states: " + [&] {
          std::string s;
          for (const auto& n : e.states) s += (s.empty() ? "" : ", ") + n;
          return s;
        }());
    for (const std::string& st : e.states) {
      const toml::node* v = dt->get(st);
      if (!v) in.fail(path + " dx", &dx, "no equation for state " + st + " (one per state)");
      e.derivatives.push_back(in.string(*v, path + " dx " + st));
    }
  } else {
    in.fail(path + " dx", &dx, "expected an array of expressions (one per state) or a table {state = \"expression\"}, got " + describe(dx));
  }
  const toml::node& y = in.required(t, "y", path, "an array of output expressions, e.g. [\"x1\"]");
  const auto* ya = y.as_array();
  if (!ya) in.fail(path + " y", &y, "expected an array of output expressions, got " + describe(y));
  for (std::size_t i = 0; i < ya->size(); ++i) e.outputs.push_back(in.string(*ya->get(i), path + " y[" + std::to_string(i) + "]"));
  return e;
}

// Values from t's keys (but skip) for the equations' declared parameters.
void equation_parameters(const Reader& in, const toml::table& t, const std::string& path, sim::EquationSpec& e,
                         Keys skip) {
  for (auto&& [key, value] : t) {
    const std::string k(key.str());
    if (std::find(skip.begin(), skip.end(), k) != skip.end()) continue;
    auto it = std::find_if(e.parameters.begin(), e.parameters.end(), [&](const auto& p) { return p.first == k; });
    if (it == e.parameters.end()) {
      std::string known;
      for (const auto& p : e.parameters) known += (known.empty() ? "" : ", ") + p.first;
      in.fail(path + " " + k, &value, "unknown parameter (= " + describe(value) + ") of the equations; their parameters: " +
                                          (known.empty() ? std::string("none") : known));
    }
    it->second = in.number(value, path + " " + k);
  }
}

// Compiles e; a fault of its texts is reported as the EquationError words it
// (naming the equation, the position and the symbol), at the line of the key
// the text is in (dx, y, parameters, ...).
sim::PlantSpec compile_equations(const Reader& in, const toml::node& at, const sim::EquationSpec& e) {
  try {
    return sim::equation_plant(e);
  } catch (const sim::EquationError& err) {
    const std::string what = err.what();  // "<where> <field>...: ..."
    std::string field;
    if (what.rfind(e.where + " ", 0) == 0) {
      const std::size_t b = e.where.size() + 1;
      field = what.substr(b, what.find_first_of(".[: ", b) - b);
    }
    if (field == "derivatives") field = "dx";
    if (field == "outputs") field = "y";
    const toml::node* where = &at;
    if (const auto* t = at.as_table())
      if (const toml::node* n = t->get(field)) where = n;
    std::string msg = in.source() + ": " + what;
    if (where->source().begin.line > 0) msg += " (line " + std::to_string(where->source().begin.line) + ")";
    throw ScenarioError(msg);
  }
}

// The design model of a registered plant at its parameter values.
void builtin_model(Context& c, const toml::table& t) {
  const Reader& in = c.in;
  const sim::PlantInfo& info = c.s.plant.plant();
  ModelOrigin& origin = c.s.model;
  origin.kind = info.design_model ? ModelOrigin::Kind::analytic : ModelOrigin::Kind::linearized;
  if (const toml::node* m = t.get("model")) {
    origin.kind = in.enumeration<ModelOrigin::Kind>(*m, "[plant] model",
                                                    {{"analytic", ModelOrigin::Kind::analytic},
                                                     {"linearized", ModelOrigin::Kind::linearized}});
    if (origin.kind == ModelOrigin::Kind::analytic && !info.design_model)
      in.fail("[plant] model", m, plant_label(info) + " has no analytic design model; use \"linearized\"");
  }
  const toml::node* op = t.get("operating_point");
  const toml::node* bf = t.get("B_f");
  design::PlantModel& p = c.s.spec.plant;
  if (origin.kind == ModelOrigin::Kind::analytic) {
    if (op) in.fail("[plant.operating_point]", op, "needs model = \"linearized\"; the analytic model has none");
    if (bf) in.fail("[plant] B_f", bf, "needs model = \"linearized\"; the analytic model gives its own B_f");
    try {
      p = info.design_model(c.s.plant.values);
    } catch (const std::exception& e) {
      in.fail("[plant.parameters]", t.get("parameters"), e.what());
    }
    return;
  }
  const std::string opath = "[plant.operating_point]";
  const toml::table* ot = op ? &in.table(*op, opath) : nullptr;
  if (ot) in.check_keys(*ot, opath, {"x", "u", "d"});
  origin.x = point(in, ot, "x", opath, info.n(), info.states);
  origin.u = point(in, ot, "u", opath, info.m(), info.inputs);
  origin.d = point(in, ot, "d", opath, info.p(), info.disturbances);
  design::Linearization lin;
  try {
    lin = sim::linearize_plant(c.s.plant, origin.x, origin.u, origin.d);
  } catch (const std::exception& e) {
    in.fail(opath, op, "cannot linearize " + plant_label(info) + " here: " + e.what());
  }
  origin.f0 = lin.f0;
  origin.error_estimate = lin.error_estimate;
  if (const std::string why = sim::linearization_refusal(lin, plant_label(info)); !why.empty())
    in.fail(opath, op, why);
  design::Matrix Bf;
  if (bf) {
    Bf = in.matrix(*bf, "[plant] B_f");
    if (Bf.rows() != lin.A.rows())
      in.fail("[plant] B_f", bf, "expected n = " + std::to_string(lin.A.rows()) + " rows (n x q), got " +
                                     shape_text(Bf.rows(), Bf.cols()));
  }
  p = sim::linearized_model(lin, Bf);
}

}  // namespace

void parse_plant(Context& c, const toml::node& node) {
  const Reader& in = c.in;
  const std::string path = "[plant]";
  const toml::table& t = in.table(node, path);
  in.check_keys(t, path,
                {"builtin", "equations", "parameters", "model", "operating_point", "A", "B_u", "B_f", "C"});
  design::PlantModel& p = c.s.spec.plant;
  const toml::node* eqn = t.get("equations");
  if (eqn && t.get("builtin"))
    in.fail("[plant.equations]", eqn, "give either builtin or equations, not both");

  if (eqn) {
    for (const char* k : {"A", "B_u", "C"})
      if (const toml::node* m = t.get(k))
        in.fail(path + " " + k, m, "give either equations or the matrices A, B_u, C (and B_f), not both");
    sim::EquationSpec e = read_equations(in, *eqn, "[plant.equations]");
    if (const toml::node* params = t.get("parameters"))
      equation_parameters(in, in.table(*params, "[plant.parameters]"), "[plant.parameters]", e, {});
    c.s.plant = compile_equations(in, *eqn, e);
    builtin_model(c, t);
    c.s.builtin.clear();
  } else if (const toml::node* b = t.get("builtin")) {
    const std::string name = in.string(*b, "[plant] builtin");
    for (const char* k : {"A", "B_u", "C"})
      if (const toml::node* m = t.get(k))
        in.fail(path + " " + k, m,
                "give either builtin or the matrices A, B_u, C (and B_f), not both; builtin = \"" + name + "\"");
    std::shared_ptr<const sim::PlantInfo> info;
    try {
      info = sim::find_plant(name);
    } catch (const std::invalid_argument& e) {
      in.fail("[plant] builtin", b, e.what());
    }
    c.s.plant.info = info;
    c.s.plant.values = sim::ParameterValues(&info->parameters);
    const toml::node* params = t.get("parameters");
    if (params) read_parameters(in, in.table(*params, "[plant.parameters]"), "[plant.parameters]", *info, c.s.plant.values, {});
    prepare_parameters(in, params, "[plant.parameters]", *info, c.s.plant.values);
    builtin_model(c, t);
    c.s.builtin = name;
  } else {
    for (const char* k : {"parameters", "model", "operating_point"})
      if (const toml::node* v = t.get(k))
        in.fail(std::string(k) == "parameters" ? "[plant.parameters]" : path + " " + k, v,
                std::string(k) + " needs builtin = \"...\" or equations; the plant here is given by matrices");
    const std::string hint = "a matrix (or give [plant.equations], or builtin = one of " + sim::plant_names() + ")";
    const toml::node& a = in.required(t, "A", path, hint);
    p.A = in.matrix(a, "[plant] A");
    if (p.A.rows() != p.A.cols())
      in.fail("[plant] A", &a, "expected a square n x n matrix, got " + shape_text(p.A.rows(), p.A.cols()) + " " +
                                   render(a));
    const auto n = p.A.rows();
    const toml::node& bu = in.required(t, "B_u", path, "the n x m input matrix B_u");
    p.Bu = in.matrix(bu, "[plant] B_u");
    if (p.Bu.rows() != n)
      in.fail("[plant] B_u", &bu, "expected n = " + std::to_string(n) + " rows (n x m), got " +
                                      shape_text(p.Bu.rows(), p.Bu.cols()) + " " + render(bu));
    if (const toml::node* bf = t.get("B_f")) {
      p.Bf = in.matrix(*bf, "[plant] B_f");
      if (p.Bf.rows() != n)
        in.fail("[plant] B_f", bf, "expected n = " + std::to_string(n) + " rows (n x q), got " +
                                       shape_text(p.Bf.rows(), p.Bf.cols()) + " " + render(*bf));
    } else {
      p.Bf = Matrix::Identity(n, n);  // the paper's full form, eq. (3)
    }
    const toml::node& cn = in.required(t, "C", path, "the r x n output matrix C");
    p.C = in.matrix(cn, "[plant] C");
    if (p.C.cols() != n)
      in.fail("[plant] C", &cn, "expected n = " + std::to_string(n) + " columns (r x n), got " +
                                    shape_text(p.C.rows(), p.C.cols()) + " " + render(cn));
    c.s.builtin.clear();
    c.s.model = {};
    try {
      c.s.plant = sim::lti_plant(p);
    } catch (const std::exception& e) {
      in.fail(path, &t, e.what());
    }
  }
  c.dims = {p.A.rows(), p.Bu.cols(), p.Bf.cols(), p.C.rows()};
}

sim::PlantSpec parse_true_plant(Context& c, const toml::table* t) {
  const Reader& in = c.in;
  const std::string path = "[simulation.plant]";
  const toml::node* b = t ? t->get("builtin") : nullptr;
  const toml::node* eqn = t ? t->get("equations") : nullptr;
  if (b && eqn) in.fail(path + " equations", eqn, "give either builtin or equations, not both");
  if (eqn) {  // its own equations; the other keys are their parameters
    sim::EquationSpec e = read_equations(in, *eqn, "[simulation.plant.equations]");
    equation_parameters(in, *t, path, e, {"equations"});
    return compile_equations(in, *eqn, e);
  }
  if (!b && c.s.plant.plant().name == "lti") {  // matrices: the design model, unless overridden
    design::PlantModel truth = c.s.spec.plant;
    design::Matrix Bd;
    if (t) {
      in.check_keys(*t, path, {"A", "B_u", "C", "B_d", "builtin", "equations"});
      const Eigen::Index n = c.dims.n, m = c.dims.m, r = c.dims.r;
      const auto mat = [&](std::string_view key, Eigen::Index rows, Eigen::Index cols, const std::string& meaning,
                           design::Matrix& out) {
        if (const toml::node* v = t->get(key)) {
          out = in.matrix(*v, path + " " + std::string(key));
          in.require_shape(out, rows, cols, path + " " + std::string(key), *v, meaning);
        }
      };
      mat("A", n, n, "n x n, the design model's n", truth.A);
      mat("B_u", n, m, "n x m", truth.Bu);
      mat("C", r, n, "r x n", truth.C);
      if (const toml::node* v = t->get("B_d")) {
        Bd = in.matrix(*v, path + " B_d");
        if (Bd.rows() != n)
          in.fail(path + " B_d", v, "expected n = " + std::to_string(n) + " rows (n x n_d), got " +
                                        shape_text(Bd.rows(), Bd.cols()));
      }
    }
    try {
      return sim::lti_plant(truth, Bd);
    } catch (const std::exception& e) {
      in.fail(path, t, e.what());
    }
  }
  // The design's plant with [plant.parameters] and these overrides, or another builtin.
  sim::PlantSpec spec = c.s.plant;
  if (b) {
    const std::string name = in.string(*b, path + " builtin");
    try {
      spec.info = sim::find_plant(name);
    } catch (const std::invalid_argument& e) {
      in.fail(path + " builtin", b, e.what());
    }
    spec.values = sim::ParameterValues(&spec.info->parameters);
  }
  if (t) read_parameters(in, *t, path, *spec.info, spec.values, {"builtin", "equations"});
  prepare_parameters(in, t, path, *spec.info, spec.values);
  return spec;
}

}  // namespace adrc::scenario::detail

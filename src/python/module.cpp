// The extension module adrc._adrc: exceptions, the option structs
// (bind_options.cpp), then the design, simulation and study bindings.
#include <pybind11/numpy.h>

#include "adrc/design/error.hpp"
#include "adrc/design/loop_outputs.hpp"
#include "adrc/scenario/scenario.hpp"
#include "adrc/report/staged_dir.hpp"
#include "adrc/sim/equations.hpp"
#include "adrc/sim/error.hpp"
#include "bindings.hpp"

namespace adrc::python {

py::array take_vector(std::vector<double>&& v, const std::vector<py::ssize_t>& shape) {
  auto* owned = new std::vector<double>(std::move(v));
  py::capsule free_when_done(owned, [](void* p) { delete static_cast<std::vector<double>*>(p); });
  return py::array_t<double>(shape, owned->data(), free_when_done);
}

py::dict result_to_dict(sim::Result&& r) {
  py::dict out;
  sim::Metrics& m = r.metrics;
  const auto vec = [](std::vector<double>& v) {
    const auto n = static_cast<py::ssize_t>(v.size());
    return take_vector(std::move(v), {n});
  };
  for (std::size_t k = 0; k < sim::kMetricCount; ++k) {  // the metric table, one array per metric
    const sim::MetricInfo& info = sim::kMetrics[k];
    if (info.method == sim::MetricMethod::settled) {
      py::array_t<bool> flags(static_cast<py::ssize_t>(m.value[k].size()));
      for (std::size_t i = 0; i < m.value[k].size(); ++i) flags.mutable_at(static_cast<py::ssize_t>(i)) = m.value[k][i] != 0;
      out[py::str(std::string(info.name))] = flags;
    } else if (info.of == sim::MetricOf::run) {
      out[py::str(std::string(info.name))] = m.value[k].at(0);
    } else {
      out[py::str(std::string(info.name))] = vec(m.value[k]);
    }
  }
  out["steps"] = m.steps;

  sim::Trace& t = r.trace;
  const auto rows = static_cast<py::ssize_t>(t.size());
  const auto mat = [rows](std::vector<double>& v, std::size_t cols) {
    return take_vector(std::move(v), {rows, static_cast<py::ssize_t>(cols)});
  };
  out["t"] = take_vector(std::move(t.t), {rows});
  out["x"] = mat(t.x, t.nx);
  out["y"] = mat(t.y, t.ny);
  if (t.v.empty()) t.v.assign(t.size() * t.ny, 0.0);  // regulation: v = 0
  out["v"] = mat(t.v, t.ny);
  out["ehat"] = mat(t.ehat, t.ne);
  out["u"] = mat(t.u, t.nu);
  out["d"] = mat(t.d, t.nd);
  py::array_t<bool> sat(rows);
  for (py::ssize_t k = 0; k < rows; ++k) sat.mutable_at(k) = t.saturated[static_cast<std::size_t>(k)] != 0;
  out["saturated"] = sat;
  out["sampled"] = r.sampled;
  out["Ts"] = r.Ts;
  return out;
}

py::list metric_table() {
  py::list out;
  for (const sim::MetricInfo& m : sim::kMetrics) {
    py::dict d;
    d["name"] = std::string(m.name);
    d["label"] = std::string(m.label);
    d["unit"] = std::string(m.unit);
    d["description"] = std::string(m.description);
    d["of"] = m.of == sim::MetricOf::output ? "output" : (m.of == sim::MetricOf::input ? "input" : "run");
    out.append(d);
  }
  return out;
}

// design::kLoopOutputs as dicts (the loop analysis's outputs, described once).
py::list loop_output_table() {
  py::list out;
  for (const design::LoopOutputInfo& o : design::kLoopOutputs) {
    py::dict d;
    d["name"] = std::string(o.name);
    d["label"] = std::string(o.label);
    d["unit"] = std::string(o.unit);
    d["description"] = std::string(o.description);
    d["of"] = o.of == design::LoopOutputOf::input ? "input" : "loop";
    d["better"] = o.better == design::Sense::lower    ? "lower"
                  : o.better == design::Sense::higher ? "higher"
                  : o.better == design::Sense::magnitude ? "magnitude"
                                                         : "none";
    d["sampled_only"] = o.sampled_only;
    out.append(d);
  }
  return out;
}

void bad_choice(const std::string& what, const std::string& got, const std::string& accepted) {
  throw py::value_error(what + " must be one of " + accepted + ", got '" + got + "'");
}

}  // namespace adrc::python

PYBIND11_MODULE(_adrc, m) {
  namespace py = pybind11;
  m.doc() = "adrc._adrc: the C++ library's bindings. Use the package adrc, not this module.";
  m.attr("__version__") = ADRC_VERSION;

  // One base class for the library's errors; each C++ error class becomes a
  // subclass of it (and of ValueError) with the same message.
  py::object base = py::reinterpret_steal<py::object>(
      PyErr_NewException("adrc._adrc.Error", PyExc_ValueError, nullptr));
  m.attr("Error") = base;
  py::register_exception<adrc::design::DesignError>(m, "DesignError", base);
  py::register_exception<adrc::scenario::ScenarioError>(m, "ScenarioError", base);
  py::register_exception<adrc::sim::SimError>(m, "SimError", base);
  py::register_exception<adrc::report::OutputError>(m, "OutputError", base);
  py::register_exception<adrc::sim::EquationError>(m, "EquationError", base);
  // The package re-exports them: their repr and pickles name adrc.
  for (const char* name : {"Error", "DesignError", "ScenarioError", "SimError", "OutputError", "EquationError"})
    m.attr(name).attr("__module__") = "adrc";
  m.def("metric_table", &adrc::python::metric_table,
        "The metric table (include/adrc/sim/metrics.hpp): name, label, unit, description, of");
  m.def("loop_output_table", &adrc::python::loop_output_table,
        "The loop analysis's outputs (include/adrc/design/loop_outputs.hpp): name, label, unit, description, of, "
        "better, sampled_only");

  adrc::python::bind_options(m);
  adrc::python::bind_design(m);
  adrc::python::bind_plants(m);
  adrc::python::bind_sim(m);
  adrc::python::bind_controller(m);
  adrc::python::bind_analysis(m);
  adrc::python::bind_studies(m);
  adrc::python::bind_robust(m);
  adrc::python::bind_ident(m);
}

// The extension module adrc._adrc: exceptions, then the design and
// simulation bindings (bind_design.cpp, bind_sim.cpp).
#include <pybind11/numpy.h>

#include "adrc/design/error.hpp"
#include "adrc/io/scenario.hpp"
#include "adrc/report/staged_dir.hpp"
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
  out["iae"] = vec(m.iae);
  out["ise"] = vec(m.ise);
  out["itae"] = vec(m.itae);
  out["peak_abs_e"] = vec(m.peak_abs_e);
  out["settling_time"] = vec(m.settling_time);
  out["settle_band"] = vec(m.settle_band);
  out["int_abs_u"] = vec(m.int_abs_u);
  out["int_u2"] = vec(m.int_u2);
  out["max_abs_u"] = vec(m.max_abs_u);
  py::array_t<bool> settled(static_cast<py::ssize_t>(m.settled.size()));
  for (std::size_t i = 0; i < m.settled.size(); ++i) settled.mutable_at(static_cast<py::ssize_t>(i)) = m.settled[i] != 0;
  out["settled"] = settled;
  out["saturated_fraction"] = m.saturated_fraction;
  out["steps"] = m.steps;

  sim::Trace& t = r.trace;
  const auto rows = static_cast<py::ssize_t>(t.size());
  const auto mat = [rows](std::vector<double>& v, std::size_t cols) {
    return take_vector(std::move(v), {rows, static_cast<py::ssize_t>(cols)});
  };
  out["t"] = take_vector(std::move(t.t), {rows});
  out["x"] = mat(t.x, t.nx);
  out["y"] = mat(t.y, t.ny);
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
  py::register_exception<adrc::io::ScenarioError>(m, "ScenarioError", base);
  py::register_exception<adrc::sim::SimError>(m, "SimError", base);
  py::register_exception<adrc::report::OutputError>(m, "OutputError", base);

  adrc::python::bind_design(m);
  adrc::python::bind_plants(m);
  adrc::python::bind_sim(m);
}

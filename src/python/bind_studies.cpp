// Bindings of the studies layer: the result table (studies/result_table.hpp)
// and `adrc sweep` (studies/sweep.hpp). The Python layer
// (python/adrc/_sweep.py) builds the SweepResult, numpy columns and pandas.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <atomic>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

#include "adrc/studies/sweep.hpp"
#include "bindings.hpp"

namespace adrc::python {

namespace {

using studies::Column;
using studies::ResultTable;

// A column as a float64 array, or a list of str.
py::object column_values(const Column& c) {
  if (c.kind == Column::Kind::text) return py::cast(c.texts);
  py::array_t<double> a(static_cast<py::ssize_t>(c.numbers.size()));
  std::copy(c.numbers.begin(), c.numbers.end(), a.mutable_data());
  return std::move(a);
}

// axes: (key, values, spec) per axis. Ctrl-C: the main thread's progress
// calls check Python's signals, and a pending KeyboardInterrupt stops the sweep.
ResultTable sweep(const std::string& text, const std::string& source,
                  const std::vector<std::tuple<std::string, std::vector<double>, std::string>>& axes,
                  const std::string& combine, const std::string& case_name, const std::string& disturbance,
                  bool analysis, bool simulation, std::size_t jobs, std::size_t first, std::size_t last) {
  io::SweepSpec spec;
  if (axes.empty()) {
    spec = io::parse_sweep_table(text, source);
  } else {
    for (const auto& [key, values, s] : axes) spec.axes.push_back({key, values, s});
    if (combine != "product" && combine != "zip") bad_choice("combine", combine, "'product', 'zip'");
    spec.combine = combine == "zip" ? io::SweepSpec::Combine::zip : io::SweepSpec::Combine::product;
  }
  studies::SweepOptions o;
  o.case_name = case_name;
  o.disturbance = disturbance;
  o.analysis = analysis;
  o.simulation = simulation;
  o.jobs = jobs;
  o.first = first;
  o.last = last;
  std::atomic<bool> cancel{false};
  bool interrupted = false;
  const std::thread::id main = std::this_thread::get_id();
  o.cancel = &cancel;
  o.progress = [&](std::size_t, std::size_t) {
    if (std::this_thread::get_id() != main) return;
    py::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) {
      interrupted = true;
      cancel = true;
    }
  };
  try {
    py::gil_scoped_release release;
    return studies::run_sweep(text, source, spec, o);
  } catch (const studies::SweepCancelled&) {
    if (interrupted) throw py::error_already_set();  // the KeyboardInterrupt
    throw;
  }
}

}  // namespace

void bind_studies(py::module_& m) {
  py::register_exception<studies::TableError>(m, "TableError", m.attr("Error"));
  py::class_<ResultTable>(m, "ResultTable")
      .def_property_readonly("rows", &ResultTable::rows)
      .def_property_readonly("names",
                             [](const ResultTable& t) {
                               std::vector<std::string> n;
                               for (const Column& c : t.all()) n.push_back(c.name);
                               return n;
                             })
      .def("column", [](const ResultTable& t, const std::string& name) { return column_values(t.at(name)); })
      .def("is_text", [](const ResultTable& t, const std::string& name) { return t.at(name).kind == Column::Kind::text; })
      .def_property_readonly("meta", [](const ResultTable& t) { return t.meta.dump(); })
      .def("to_csv", &studies::to_csv)
      .def("to_json", [](const ResultTable& t) { return studies::to_json(t).dump(2) + "\n"; })
      .def("failures", [](const ResultTable& t) {
        py::list out;
        for (const auto& f : studies::failures(t)) out.append(py::make_tuple(f.status, f.rows, f.first_reason));
        return out;
      });
  m.def("read_table", &studies::read_table, py::arg("text"), py::arg("source") = "<string>");
  m.def("parse_vary", [](const std::string& s) {
    const io::SweepAxis a = io::parse_vary(s);
    return py::make_tuple(a.key, a.values, a.spec);
  });
  m.def("sweep", &sweep, py::arg("text"), py::arg("source"), py::arg("axes"), py::arg("combine"),
        py::arg("case_name"), py::arg("disturbance"), py::arg("analysis"), py::arg("simulation"), py::arg("jobs"),
        py::arg("first"), py::arg("last"));
}

}  // namespace adrc::python

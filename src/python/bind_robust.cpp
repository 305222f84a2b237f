// Bindings of `adrc robust` (studies/robust.hpp, worst_case.hpp): the Monte
// Carlo's table, its report (robust_report.hpp's JSON, the CLI's --json) and
// the worst-case search. The Python layer is python/adrc/_robust.py.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <atomic>
#include <optional>
#include <string>
#include <thread>

#include "adrc/studies/robust.hpp"
#include "adrc/report/robust_report.hpp"
#include "adrc/studies/worst_case.hpp"
#include "bindings.hpp"

namespace adrc::python {

studies::ResultTable run_interruptible(studies::StudyOptions& o,
                                       const std::function<studies::ResultTable(const studies::StudyOptions&)>& run) {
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
    return run(o);
  } catch (const studies::StudyCancelled&) {
    if (interrupted) throw py::error_already_set();  // the KeyboardInterrupt
    throw;
  }
}

studies::StudyOptions study_options(const std::string& case_name, const std::string& disturbance, bool analysis,
                                    bool simulation, std::size_t jobs, std::size_t first, std::size_t last,
                                    const std::string& cache) {
  studies::StudyOptions o;
  o.case_name = case_name;
  o.disturbance = disturbance;
  o.analysis = analysis;
  o.simulation = simulation;
  o.jobs = jobs;
  o.first = first;
  o.last = last;
  o.cache = cache;
  return o;
}

namespace {

scenario::UncertaintySpec spec_of(const std::string& text, const std::string& source, std::size_t samples,
                            const std::string& method, std::optional<std::uint64_t> seed) {
  studies::RobustOverrides ov;
  ov.samples = samples;
  ov.method = method;
  ov.seed_given = seed.has_value();
  ov.seed = seed.value_or(0);
  return studies::robust_spec(text, source, ov);
}

}  // namespace

void bind_robust(py::module_& m) {
  m.def(
      "robust",
      [](const std::string& text, const std::string& source, std::size_t samples, const std::string& method,
         std::optional<std::uint64_t> seed, const std::string& case_name, const std::string& disturbance,
         bool analysis, bool simulation, std::size_t jobs, std::size_t first, std::size_t last,
         const std::string& cache) {
        const scenario::UncertaintySpec spec = spec_of(text, source, samples, method, seed);
        studies::StudyOptions o = study_options(case_name, disturbance, analysis, simulation, jobs, first, last, cache);
        return run_interruptible(o, [&](const studies::StudyOptions& so) {
          return studies::run_robust(text, source, spec, so);
        });
      },
      py::arg("text"), py::arg("source"), py::arg("samples"), py::arg("method"), py::arg("seed"),
      py::arg("case_name"), py::arg("disturbance"), py::arg("analysis"), py::arg("simulation"), py::arg("jobs"),
      py::arg("first"), py::arg("last"), py::arg("cache"));
  // robust_report.hpp's JSON object, as text (the CLI's `adrc robust --json`).
  m.def(
      "robust_report",
      [](const studies::ResultTable& t) {
        py::gil_scoped_release release;
        return report::robust_json(t, studies::summarize(t)).dump();
      },
      py::arg("table"));
  m.def(
      "worst_case",
      [](const std::string& text, const std::string& source, std::size_t samples, const std::string& method,
         std::optional<std::uint64_t> seed, const std::string& column, const std::string& case_name,
         const std::string& disturbance, bool analysis, bool simulation, std::size_t global_evaluations,
         std::size_t local_evaluations, const std::optional<studies::ResultTable>& table) {
        const scenario::UncertaintySpec spec = spec_of(text, source, samples, method, seed);
        studies::WorstCaseOptions o;
        o.column = column;
        o.case_name = case_name;
        o.disturbance = disturbance;
        o.analysis = analysis;
        o.simulation = simulation;
        o.global_evaluations = global_evaluations;
        o.local_evaluations = local_evaluations;
        py::gil_scoped_release release;
        const studies::WorstCaseResult r = studies::worst_case(text, source, spec, o, table ? &*table : nullptr);
        return report::worst_case_json(r, spec).dump();
      },
      py::arg("text"), py::arg("source"), py::arg("samples"), py::arg("method"), py::arg("seed"), py::arg("column"),
      py::arg("case_name"), py::arg("disturbance"), py::arg("analysis"), py::arg("simulation"),
      py::arg("global_evaluations"), py::arg("local_evaluations"), py::arg("table"));
}

}  // namespace adrc::python

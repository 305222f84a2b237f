// Bindings of `adrc robust --worst-case` (studies/worst_case.hpp; the Monte
// Carlo itself is a study kind, bind_studies.cpp), and run_interruptible,
// which every study's run goes through. The Python layer is
// python/adrc/_robust.py.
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

void bind_robust(py::module_& m) {
  m.def(
      "worst_case",
      [](const std::string& text, const std::string& source, const studies::RobustOverrides& overrides,
         const studies::WorstCaseOptions& o, const std::optional<studies::ResultTable>& table) {
        const scenario::UncertaintySpec spec = studies::robust_spec(text, source, overrides);
        py::gil_scoped_release release;
        const studies::WorstCaseResult r = studies::worst_case(text, source, spec, o, table ? &*table : nullptr);
        return report::worst_case_json(r, spec).dump();
      },
      py::arg("text"), py::arg("source"), py::arg("overrides"), py::arg("options"), py::arg("table"));
}

}  // namespace adrc::python

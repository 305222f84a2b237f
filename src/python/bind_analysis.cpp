// Bindings of the loop analysis: state-space systems and their frequency
// response, norms and margins (include/adrc/design/state_space.hpp,
// norms.hpp, margins.hpp, ss_margins.hpp), the loop of a design
// (loop_analysis.hpp) and `adrc analyze` (report/loop_report.hpp). The Python
// layer (python/adrc/_analysis.py) normalizes the arrays; to_dict() is the
// CLI's JSON (report::analysis_json), parsed by Python's json module.
#include <pybind11/complex.h>
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>
#include <cstdio>
#include <complex>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "adrc/design/loop_outputs.hpp"
#include "adrc/design/loop_analysis.hpp"
#include "adrc/design/norms.hpp"
#include "adrc/design/ss_margins.hpp"
#include "adrc/design/state_space.hpp"
#include "adrc/report/loop_report.hpp"
#include "adrc/scenario/scenario.hpp"
#include "bindings.hpp"

namespace adrc::python {

namespace {

using design::LoopAnalysis;
using design::Matrix;
using design::StabilityMargins;
using design::StateSpace;

// G(w_k) for every k, as an array of shape (len(w), outputs, inputs).
py::array_t<std::complex<double>> freqresp_array(const StateSpace& sys, const std::vector<double>& w) {
  for (std::size_t k = 0; k < w.size(); ++k)
    if (!std::isfinite(w[k]))
      throw py::value_error("w[" + std::to_string(k) + "] = " + std::to_string(w[k]) +
                            ": frequencies must be finite [rad/s]");
  const design::FrequencyResponse fr(sys);
  const auto p = sys.outputs(), m = sys.inputs();
  py::array_t<std::complex<double>> out({static_cast<py::ssize_t>(w.size()), static_cast<py::ssize_t>(p),
                                         static_cast<py::ssize_t>(m)});
  auto o = out.mutable_unchecked<3>();
  for (std::size_t k = 0; k < w.size(); ++k) {
    const design::ComplexMatrix G = fr(w[k]);
    for (Eigen::Index i = 0; i < p; ++i)
      for (Eigen::Index j = 0; j < m; ++j) o(static_cast<py::ssize_t>(k), i, j) = G(i, j);
  }
  return out;
}

py::tuple peak(const design::PeakGain& g) { return py::make_tuple(g.value, g.frequency); }

// A case of `adrc analyze`, with the scenario it came from (for to_dict).
struct CaseResult {
  studies::CaseAnalysis analysis;
  std::shared_ptr<const scenario::Scenario> scenario;
};

// The JSON object of one case in `adrc analyze --json`, as a Python dict.
py::object case_dict(const scenario::Scenario& s, const studies::CaseAnalysis& c) {
  const std::string text = report::analysis_json(s, {c})["cases"][0].dump();
  return py::module_::import("json").attr("loads")(text);
}

std::string format(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

}  // namespace

// adrc.StateSpace's docstring (numpydoc).
constexpr const char* kStateSpaceDoc = R"(A linear system, continuous (``Ts = 0``) or discrete (``Ts > 0`` [s]).

``x' = A x + B u`` (or ``x[k+1] = A x[k] + B u[k]``), ``y = C x + D u``,
as python-control's ``StateSpace`` and MATLAB's ``ss`` (C++
``adrc::design::StateSpace``, include/adrc/design/state_space.hpp).

Parameters
----------
A : array_like, (n, n)
B : array_like, (n, m); a 1-D array is one column
C : array_like, (p, n); a 1-D array is one row
D : array_like, (p, m); a scalar 0 is the zero matrix. Default 0.
Ts : float
    Sample time [s]; 0 (default) for a continuous system.

Attributes
----------
A, B, C, D : ndarray
Ts : float
order, inputs, outputs : int
discrete : bool

Raises
------
ValueError
    A shape mismatch (the message names the matrix), a non-finite entry,
    or ``Ts < 0`` (:class:`DesignError` from the C++ check).
)";

void bind_analysis(py::module_& m) {
  // The arguments are read as python-control reads them (1-D B a column,
  // 1-D C a row, D = 0 the zero matrix) by adrc._analysis, at call time.
  py::class_<StateSpace>(m, "StateSpace", kStateSpaceDoc)
      .def(py::init([](const py::object& A, const py::object& B, const py::object& C, const py::object& D,
                       const py::object& Ts) {
             const py::tuple a = py::module_::import("adrc._analysis").attr("_state_space_arguments")(A, B, C, D, Ts);
             StateSpace s{a[0].cast<Matrix>(), a[1].cast<Matrix>(), a[2].cast<Matrix>(), a[3].cast<Matrix>(),
                          a[4].cast<double>()};
             design::validate(s);
             return s;
           }),
           py::arg("A"), py::arg("B"), py::arg("C"), py::arg("D") = 0.0, py::arg("Ts") = 0.0)
      .def_readonly("A", &StateSpace::A)
      .def_readonly("B", &StateSpace::B)
      .def_readonly("C", &StateSpace::C)
      .def_readonly("D", &StateSpace::D)
      .def_readonly("Ts", &StateSpace::Ts)
      .def_property_readonly("order", &StateSpace::order)
      .def_property_readonly("inputs", &StateSpace::inputs)
      .def_property_readonly("outputs", &StateSpace::outputs)
      .def_property_readonly("discrete", &StateSpace::discrete)
      .def("__repr__", [](const StateSpace& s) {
        return "StateSpace(order=" + std::to_string(s.order()) + ", inputs=" + std::to_string(s.inputs()) +
               ", outputs=" + std::to_string(s.outputs()) +
               (s.discrete() ? ", Ts=" + format(s.Ts) : std::string(", continuous")) + ")";
      });

  m.def("freqresp", &freqresp_array, py::arg("sys"), py::arg("w"));
  m.def("hinfnorm", [](const StateSpace& s) { return peak(design::hinfnorm(s)); }, py::arg("sys"));
  m.def("h2norm", &design::h2norm, py::arg("sys"));
  m.def("poles", &design::poles, py::arg("sys"));
  m.def("frequency_grid", py::overload_cast<const StateSpace&>(&design::frequency_grid), py::arg("sys"));

  py::class_<StabilityMargins>(m, "StabilityMargins",
                               "Gain, phase, delay and disk margins of a scalar loop "
                               "(include/adrc/design/margins.hpp).")
      .def_readonly("gain_margin", &StabilityMargins::gain_margin)
      .def_readonly("gm_frequency", &StabilityMargins::gm_frequency)
      .def_readonly("phase_margin", &StabilityMargins::phase_margin)
      .def_readonly("pm_frequency", &StabilityMargins::pm_frequency)
      .def_readonly("delay_margin", &StabilityMargins::delay_margin)
      .def_readonly("dm_frequency", &StabilityMargins::dm_frequency)
      .def_readonly("disk_margin", &StabilityMargins::disk_margin)
      .def_readonly("disk_gain_margin", &StabilityMargins::disk_gain_margin)
      .def_readonly("disk_phase_margin", &StabilityMargins::disk_phase_margin)
      .def_readonly("disk_frequency", &StabilityMargins::disk_frequency)
      .def_readonly("gain_margins", &StabilityMargins::gain_margins)
      .def_readonly("gm_frequencies", &StabilityMargins::gm_frequencies)
      .def_readonly("phase_margins", &StabilityMargins::phase_margins)
      .def_readonly("pm_frequencies", &StabilityMargins::pm_frequencies)
      .def_readonly("delay_margins", &StabilityMargins::delay_margins)
      .def("__repr__", [](const StabilityMargins& s) {
        return "StabilityMargins(GM " + format(s.gain_margin) + " at " + format(s.gm_frequency) + " rad/s, PM " +
               format(s.phase_margin) + " deg at " + format(s.pm_frequency) + " rad/s, DM " +
               format(s.delay_margin) + " s, disk " + format(s.disk_margin) + ")";
      });

  m.def("margins", py::overload_cast<const StateSpace&>(&design::margins), py::arg("sys"));
  m.def("margins", py::overload_cast<const StateSpace&, const std::vector<double>&>(&design::margins),
        py::arg("sys"), py::arg("grid"));

  using design::LoopSystems;
  py::class_<LoopSystems>(m, "LoopSystems",
                          "The loop's systems: plant, controller (u = -K z), L_i = K P and the "
                          "interconnection (include/adrc/design/loop_analysis.hpp).")
      .def_readonly("plant", &LoopSystems::plant)
      .def_readonly("controller", &LoopSystems::controller)
      .def_readonly("loop_input", &LoopSystems::loop_input)
      .def_readonly("closed", &LoopSystems::closed)
      .def_readonly("m", &LoopSystems::m)
      .def_readonly("q", &LoopSystems::q)
      .def_readonly("r", &LoopSystems::r)
      .def_readonly("nz", &LoopSystems::nz)
      .def("input_sensitivity", &LoopSystems::input_sensitivity)
      .def("output_sensitivity", &LoopSystems::output_sensitivity)
      .def("noise_to_u", &LoopSystems::noise_to_u)
      .def("disturbance_to_y", &LoopSystems::disturbance_to_y);

  py::class_<LoopAnalysis> loop_analysis(m, "LoopAnalysis",
                           "The loop analysis of a design, continuous or sampled "
                           "(include/adrc/design/loop_analysis.hpp).");
  loop_analysis.def_readonly("sampled", &LoopAnalysis::sampled)
      .def_readonly("Ts", &LoopAnalysis::Ts)
      .def_readonly("one_sample_delay", &LoopAnalysis::one_sample_delay)
      .def_readonly("input_delay", &LoopAnalysis::input_delay)
      .def_readonly("stable", &LoopAnalysis::stable)
      .def_readonly("poles", &LoopAnalysis::poles)
      .def_readonly("slowest_rate", &LoopAnalysis::slowest_rate)
      .def_readonly("spectral_radius", &LoopAnalysis::spectral_radius)
      .def_readonly("input", &LoopAnalysis::input)
      .def_readonly("output", &LoopAnalysis::output)
      .def_readonly("disk_margin", &LoopAnalysis::disk_margin)
      .def_property_readonly("Ms", [](const LoopAnalysis& a) { return peak(a.Ms); })
      .def_property_readonly("Mt", [](const LoopAnalysis& a) { return peak(a.Mt); })
      .def_property_readonly("Ms_output", [](const LoopAnalysis& a) { return peak(a.Ms_output); })
      .def_property_readonly("Mt_output", [](const LoopAnalysis& a) { return peak(a.Mt_output); })
      .def_property_readonly("noise_to_u", [](const LoopAnalysis& a) { return peak(a.noise_to_u); })
      .def_readonly("noise_to_u_h2", &LoopAnalysis::noise_to_u_h2)
      .def_readonly("disturbance_dc", &LoopAnalysis::disturbance_dc)
      .def_property_readonly("disturbance_peak", [](const LoopAnalysis& a) { return peak(a.disturbance_peak); })
      .def_readonly("bandwidth", &LoopAnalysis::bandwidth)
      .def_property_readonly("grid", [](const LoopAnalysis& a) {
        return py::array_t<double>(static_cast<py::ssize_t>(a.grid.size()), a.grid.data());
      })
      .def_readonly("systems", &LoopAnalysis::systems)
      .def("loop", [](const LoopAnalysis& a, const std::vector<double>& w) {
        return freqresp_array(a.systems.loop_input, w);
      }, py::arg("w"))
      .def("sensitivity", [](const LoopAnalysis& a, const std::vector<double>& w) {
        return freqresp_array(a.systems.input_sensitivity(), w);
      }, py::arg("w"))
      .def("complementary", [](const LoopAnalysis& a, const std::vector<double>& w) {
        return freqresp_array(design::complement(a.systems.input_sensitivity()), w);
      }, py::arg("w"))
      .def("to_dict", [](const LoopAnalysis& a) {
        // The loop's object of the CLI's JSON: a case holding it as its continuous
        // loop (analysis_json reads only the scenario's name, not used here).
        const py::object d = case_dict(scenario::Scenario{}, studies::CaseAnalysis{"", a, std::nullopt});
        return py::object(d["continuous"]);
      })
      .def("__repr__", [](const LoopAnalysis& a) {
        return std::string("LoopAnalysis(") + (a.sampled ? "sampled, Ts=" + format(a.Ts) : "continuous") +
               (a.stable ? ", stable" : ", UNSTABLE") + ", Ms " + format(a.Ms.value) + ", disk margin " +
               format(a.disk_margin) + ")";
      });
  // Every loop-level output of the descriptor table (design::kLoopOutputs) is
  // an attribute: those bound above keep their form (a peak as (value,
  // frequency)); a new entry of the table needs no line here.
  for (const design::LoopOutputInfo& o : design::kLoopOutputs)
    if (o.of == design::LoopOutputOf::loop && !py::hasattr(loop_analysis, std::string(o.name).c_str()))
      loop_analysis.def_property_readonly(std::string(o.name).c_str(),
                                          [f = o.value](const LoopAnalysis& a) { return f(a, 0); });

  py::class_<CaseResult>(m, "CaseAnalysis", "One Gamma case of `adrc analyze` (include/adrc/report/loop_report.hpp).")
      .def_property_readonly("name", [](const CaseResult& c) { return c.analysis.name; })
      .def_property_readonly("scenario", [](const CaseResult& c) { return c.scenario->name; })
      .def_property_readonly("continuous", [](const CaseResult& c) { return &c.analysis.continuous; },
                             py::return_value_policy::reference_internal)
      .def_property_readonly("sampled", [](const CaseResult& c) -> const LoopAnalysis* {
        return c.analysis.sampled ? &*c.analysis.sampled : nullptr;
      }, py::return_value_policy::reference_internal)
      .def("to_dict", [](const CaseResult& c) { return case_dict(*c.scenario, c.analysis); })
      .def("__repr__", [](const CaseResult& c) {
        return "CaseAnalysis('" + c.analysis.name + "', continuous" + (c.analysis.sampled ? ", sampled" : "") + ")";
      });

  m.def("analyze", [](const scenario::Scenario& s, const std::string& case_name) {
    std::vector<studies::CaseAnalysis> cases;
    {
      py::gil_scoped_release release;
      cases = studies::analyze_scenario(s, case_name);
    }
    const auto scenario = std::make_shared<const scenario::Scenario>(s);
    std::vector<CaseResult> out;
    for (auto& c : cases) out.push_back(CaseResult{std::move(c), scenario});
    return out;
  }, py::arg("scenario"), py::arg("case") = std::string());
}

}  // namespace adrc::python

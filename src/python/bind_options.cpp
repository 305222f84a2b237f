// The C++ option structs as Python classes (Drake's way): one object with a
// field per option, filled by the Python layer (python/adrc/_keywords.py maps
// each keyword of adrc.simulate, adrc.design, adrc.sweep, ... to a field, with
// its validation) and passed whole, instead of long positional argument lists.
//
//   SimOptions       sim::SimOptions (include/adrc/sim/options.hpp)
//   DesignSpec       design::DesignSpec (include/adrc/design/design.hpp)
//   StudyOptions     studies::StudyOptions (include/adrc/studies/options.hpp), shared by every study
//   RobustOverrides  studies::RobustOverrides (include/adrc/studies/robust.hpp)
//   WorstCaseOptions studies::WorstCaseOptions (include/adrc/studies/worst_case.hpp)
//   TuneVariable, TuneOptions  studies::TuneVariable, TuneOptions (include/adrc/studies/tune.hpp)
//   ParetoOptions    studies::ParetoOptions (include/adrc/studies/pareto.hpp)
//
// Plain fields are def_readwrite; an enum is a str property (its setter
// rejects an unknown name, listing the accepted ones); a parsed field (a
// Pareto objective list, a constraint list) is a str property whose setter
// parses it.
#include <pybind11/complex.h>
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "adrc/design/design.hpp"
#include "adrc/scenario/sweep_spec.hpp"
#include "adrc/sim/options.hpp"
#include "adrc/studies/constraints.hpp"
#include "adrc/studies/pareto.hpp"
#include "adrc/studies/robust.hpp"
#include "adrc/studies/options.hpp"
#include "adrc/studies/tune.hpp"
#include "adrc/studies/worst_case.hpp"
#include "bindings.hpp"

namespace adrc::python {

namespace {

sim::Integrator integrator_from(const std::string& s) { return option_from(scenario::kIntegrators, "integrator", s); }
std::string integrator_name(sim::Integrator i) { return std::string(scenario::option_name(scenario::kIntegrators, i)); }

sim::ControllerMode mode_from(const std::string& s) { return option_from(scenario::kControllerModes, "mode", s); }
std::string mode_name(sim::ControllerMode m) { return std::string(scenario::option_name(scenario::kControllerModes, m)); }

void bind_sim_options(py::module_& m) {
  using O = sim::SimOptions;
  py::class_<O>(m, "SimOptions", "The options of one simulation, sim::SimOptions (include/adrc/sim/options.hpp).")
      .def(py::init<>())
      .def_readwrite("T", &O::T)
      .def_readwrite("h", &O::h)
      .def_property("integrator", [](const O& o) { return integrator_name(o.integrator); },
                    [](O& o, const std::string& s) { o.integrator = integrator_from(s); })
      .def_readwrite("rtol", &O::rtol)
      .def_readwrite("atol", &O::atol)
      .def_property("mode", [](const O& o) { return mode_name(o.mode); },
                    [](O& o, const std::string& s) { o.mode = mode_from(s); })
      .def_readwrite("one_sample_delay", &O::one_sample_delay)
      .def_readwrite("input_delay", &O::input_delay)
      .def_readwrite("x0", &O::x0)
      .def_readwrite("xhat0", &O::xhat0)
      .def_readwrite("disturbance", &O::disturbance)
      .def_readwrite("output_noise", &O::output_noise)
      .def_readwrite("state_noise", &O::state_noise)
      .def_readwrite("reference", &O::reference)
      .def_readwrite("record_every", &O::record_every)
      .def_property("settle_relative", [](const O& o) { return o.settle.relative; },
                    [](O& o, double v) { o.settle.relative = v; })
      .def_property("settle_absolute", [](const O& o) { return o.settle.absolute; },
                    [](O& o, double v) { o.settle.absolute = v; })
      .def_readwrite("divergence_bound", &O::divergence_bound)
      .def_readwrite("faults", &O::faults);
}

void bind_design_spec(py::module_& m) {
  using S = design::DesignSpec;
  py::class_<S>(m, "DesignSpec",
                "What adrc.design passes to design::design, design::DesignSpec (include/adrc/design/design.hpp); "
                "exactly one of observer_poles, observer_bandwidth, observer_gain.")
      .def(py::init<>())
      .def_readwrite("plant", &S::plant)
      .def_readwrite("Q", &S::Q)
      .def_readwrite("R", &S::R)
      .def_property("observer_poles", [](const S& s) { return s.observer.poles; },
                    [](S& s, const std::optional<design::ComplexVector>& v) { s.observer.poles = v; })
      .def_property("observer_bandwidth", [](const S& s) { return s.observer.bandwidth; },
                    [](S& s, std::optional<double> v) { s.observer.bandwidth = v; })
      .def_property("observer_gain", [](const S& s) { return s.observer.gain; },
                    [](S& s, const std::optional<design::Matrix>& v) { s.observer.gain = v; })
      .def_readwrite("Gamma", &S::Gamma)
      .def_property(
          "acts_on", [](const S& s) { return std::string(scenario::option_name(scenario::kActsOn, s.gamma_acts_on)); },
          [](S& s, const std::string& v) { s.gamma_acts_on = option_from(scenario::kActsOn, "acts_on", v); })
      .def_readwrite("u_min", &S::u_min)
      .def_readwrite("u_max", &S::u_max)
      .def_readwrite("Ts", &S::Ts)
      .def_property(
          "discretization",
          [](const S& s) { return std::string(scenario::option_name(scenario::kEsoDiscretizations, s.discretization)); },
          [](S& s, const std::string& v) {
            s.discretization = option_from(scenario::kEsoDiscretizations, "discretization", v);
          })
      .def_property(
          "form", [](const S& s) { return std::string(scenario::option_name(scenario::kEsoForms, s.form)); },
          [](S& s, const std::string& v) { s.form = option_from(scenario::kEsoForms, "form", v); });
}

void bind_study_options(py::module_& m) {
  using SO = studies::StudyOptions;
  py::class_<SO>(m, "StudyOptions",
                 "The options of a sweep's or a Monte Carlo's run (the points [first, last), cache \"\": none).")
      .def(py::init<>())
      .def_readwrite("case_name", &SO::case_name)
      .def_readwrite("disturbance", &SO::disturbance)
      .def_readwrite("analysis", &SO::analysis)
      .def_readwrite("simulation", &SO::simulation)
      .def_readwrite("jobs", &SO::jobs)
      .def_readwrite("first", &SO::first)
      .def_readwrite("last", &SO::last)
      .def_readwrite("cache", &SO::cache);

  using RO = studies::RobustOverrides;
  py::class_<RO>(m, "RobustOverrides", "Overrides of a scenario's [uncertainty] N, method and seed (0, \"\", None: the file's).")
      .def(py::init<>())
      .def_readwrite("samples", &RO::samples)
      .def_readwrite("method", &RO::method)
      .def_property("seed", [](const RO& o) { return o.seed_given ? std::optional<std::uint64_t>(o.seed) : std::nullopt; },
                    [](RO& o, std::optional<std::uint64_t> v) {
                      o.seed_given = v.has_value();
                      o.seed = v.value_or(0);
                    });

  using WO = studies::WorstCaseOptions;
  py::class_<WO>(m, "WorstCaseOptions", "The options of the worst-case search (include/adrc/studies/worst_case.hpp).")
      .def(py::init<>())
      .def_readwrite("column", &WO::column)
      .def_readwrite("case_name", &WO::case_name)
      .def_readwrite("disturbance", &WO::disturbance)
      .def_readwrite("analysis", &WO::analysis)
      .def_readwrite("simulation", &WO::simulation)
      .def_readwrite("global_evaluations", &WO::global_evaluations)
      .def_readwrite("local_evaluations", &WO::local_evaluations);

  using TV = studies::TuneVariable;
  py::class_<TV>(m, "TuneVariable", "A tuned path and its box (log: searched in log10).")
      .def(py::init<>())
      .def_static("parse", [](const std::string& s) { return studies::parse_tune_variable(s); }, py::arg("text"),
                  "\"KEY=LO..HI\" or \"KEY=LO..HI:log\" (a ScenarioError naming the token otherwise)")
      .def_readwrite("key", &TV::key)
      .def_readwrite("lo", &TV::lo)
      .def_readwrite("hi", &TV::hi)
      .def_readwrite("log", &TV::log);
  using TO = studies::TuneOptions;
  py::class_<TO>(m, "TuneOptions", "The options of adrc tune (include/adrc/studies/tune.hpp).")
      .def(py::init<>())
      .def_readwrite("variables", &TO::variables)
      .def_readwrite("objective", &TO::objective)
      .def_readwrite("maximize", &TO::maximize)
      .def_readwrite("constraints", &TO::constraints)
      .def_readwrite("case_name", &TO::case_name)
      .def_readwrite("disturbance", &TO::disturbance)
      .def_readwrite("global_evaluations", &TO::global_evaluations)
      .def_readwrite("local_evaluations", &TO::local_evaluations)
      .def_readwrite("xtol_rel", &TO::xtol_rel);

  using PO = studies::ParetoOptions;
  py::class_<PO>(m, "ParetoOptions",
                 "The objectives and constraints of a Pareto front; the str setters parse (a TableError otherwise).")
      .def(py::init<>())
      .def_property("minimize",
                    [](const PO& o) {
                      std::string s;
                      for (const auto& x : o.objectives) {
                        if (!s.empty()) s += ",";
                        s += (x.maximize ? "max:" : "") + x.column;
                      }
                      return s;
                    },
                    [](PO& o, const std::string& v) { o.objectives = studies::parse_objectives(v, "minimize"); })
      .def_property("where",
                    [](const PO& o) { return o.where.empty() ? std::optional<std::string>() : o.where.expr; },
                    [](PO& o, const std::optional<std::string>& v) {
                      o.where = v ? studies::parse_constraints(*v, "where") : studies::Constraints{};
                    })
      .def_property("subject_to",
                    [](const PO& o) { return o.subject_to.empty() ? std::optional<std::string>() : o.subject_to.expr; },
                    [](PO& o, const std::optional<std::string>& v) {
                      o.subject_to = v ? studies::parse_constraints(*v, "subject_to") : studies::Constraints{};
                    });
}

}  // namespace

void bind_options(py::module_& m) {
  bind_sim_options(m);
  bind_design_spec(m);
  bind_study_options(m);
}

}  // namespace adrc::python

// Bindings of the simulator
// (sim::simulate), scenario files (scenario::load_scenario), scenario runs
// (studies::run_scenario) and `adrc reproduce` (report::reproduce). The GIL is
// released while C++ simulates.
#include <pybind11/complex.h>
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <iostream>
#include <limits>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "adrc/design/text.hpp"
#include "adrc/core/controller.hpp"
#include "adrc/design/to_gains.hpp"
#include "adrc/scenario/scenario.hpp"
#include "adrc/report/reproduce.hpp"
#include "adrc/studies/run.hpp"
#include "adrc/sim/simulate.hpp"
#include "bindings.hpp"

namespace adrc::python {

namespace {

py::dict run_to_dict(studies::ScenarioRun&& run) {
  py::dict out;
  out["name"] = run.scenario.name;
  py::list designs;
  for (auto& d : run.designs) designs.append(py::cast(std::move(d)));
  out["designs"] = designs;
  py::list cells;
  for (auto& c : run.cells) {
    py::dict cell;
    cell["gamma"] = c.gamma;
    cell["disturbance"] = c.disturbance;
    cell["gamma_name"] = run.scenario.cases.at(c.gamma).name;
    cell["disturbance_name"] = run.scenario.simulation->disturbances.at(c.disturbance).name;
    cell["result"] = result_to_dict(std::move(c.result));
    cells.append(cell);
  }
  out["cells"] = cells;
  return out;
}

// The CLI's progress lines (apps/adrc/main.cpp), on stderr.
void print_progress(std::size_t done, std::size_t total, const std::string& what) {
  if (what == "done")
    std::cerr << "adrc: " << total << " simulations done\n";
  else
    std::cerr << "adrc: [" << done + 1 << "/" << total << "] " << what << "\n";
}

}  // namespace

void bind_sim(py::module_& m) {
  py::class_<sim::Signal>(m, "Signal")
      .def(py::init<>())
      .def_static("constant", &sim::Signal::constant, py::arg("a"))
      .def_static("step", &sim::Signal::step, py::arg("t0"), py::arg("a"))
      .def_static("pulse", &sim::Signal::pulse, py::arg("t0"), py::arg("t1"), py::arg("a"))
      .def_static("sine", &sim::Signal::sine, py::arg("a"), py::arg("omega"), py::arg("phase") = 0.0)
      .def_static("noise", &sim::Signal::noise, py::arg("sigma"), py::arg("period"), py::arg("seed"))
      .def("__add__", [](const sim::Signal& a, const sim::Signal& b) { return a + b; })
      .def("__call__", [](const sim::Signal& s, double t) { return s(t); }, py::arg("t"))
      .def_property_readonly("empty", &sim::Signal::empty)
      .def("__repr__", [](const sim::Signal& s) {
        static const char* kinds[] = {"constant", "step", "pulse", "sine", "noise"};
        std::string out = "Signal(";
        for (std::size_t i = 0; i < s.terms().size(); ++i)
          out += (i ? " + " : "") + std::string(kinds[static_cast<int>(s.terms()[i].kind)]);
        return out + ")";
      });

  using sim::ReferenceSignal;
  py::class_<ReferenceSignal>(m, "Reference")
      .def(py::init<>())
      .def_static("constant", &ReferenceSignal::constant, py::arg("a"))
      .def_static("step", &ReferenceSignal::step, py::arg("t0"), py::arg("a"))
      .def_static("ramp", &ReferenceSignal::ramp, py::arg("t0"), py::arg("slope"),
                  py::arg("t1") = std::numeric_limits<double>::infinity())
      .def_static("sine", &ReferenceSignal::sine, py::arg("a"), py::arg("omega"), py::arg("phase") = 0.0)
      .def_static("move", &ReferenceSignal::move, py::arg("t0"), py::arg("duration"), py::arg("a"),
                  py::arg("smoothness") = 0u)
      .def("__add__", [](const ReferenceSignal& a, const ReferenceSignal& b) { return a + b; })
      .def(
          "filtered",
          [](const ReferenceSignal& r, unsigned order, double bandwidth, double weight) {
            ReferenceSignal out = r;
            out.filtered({order, bandwidth, weight});
            out.validate("Reference.filtered");
            return out;
          },
          py::arg("order"), py::arg("bandwidth"), py::arg("weight") = 0.0)
      .def("__call__", [](const ReferenceSignal& r, double t) { return r(t); }, py::arg("t"))
      .def(
          "derivatives",
          [](const ReferenceSignal& r, double t, unsigned K) {
            std::vector<double> out(K + 1);
            r.eval(t, K, out.data());
            return out;
          },
          py::arg("t"), py::arg("K"))
      .def_property_readonly("empty", &ReferenceSignal::empty)
      .def("__repr__", [](const ReferenceSignal& r) {
        static const char* kinds[] = {"constant", "step", "ramp", "sine", "move"};
        std::string out = "Reference(";
        for (std::size_t i = 0; i < r.terms().size(); ++i)
          out += (i ? " + " : "") + std::string(kinds[static_cast<int>(r.terms()[i].kind)]);
        if (r.prefilter().order > 0) out += ", prefilter order " + std::to_string(r.prefilter().order);
        return out + ")";
      });

  // A fault in the loop (sim/fault.hpp), spelled as in [[simulation.fault]].
  py::class_<sim::Fault>(m, "Fault")
      .def(py::init([](const std::string& kind, double start, double end, const std::string& on, unsigned channel,
                       double value, double every) {
             sim::Fault f = sim::make_fault(sim::FaultKind::nan, sim::FaultOn::output, channel, start, end, value, every);
             bool known = false;
             std::string names;
             for (int k = 0; k <= static_cast<int>(sim::FaultKind::limit); ++k) {
               const auto fk = static_cast<sim::FaultKind>(k);
               names += (names.empty() ? "'" : ", '") + std::string(sim::fault_kind_name(fk)) + "'";
               if (kind == sim::fault_kind_name(fk)) f.kind = fk, known = true;
             }
             if (!known) throw py::value_error("Fault: kind must be one of " + names + ", got '" + kind + "'");
             if (on == "y" || on == "x" || on == "u")
               f.on = on == "y" ? sim::FaultOn::output : (on == "x" ? sim::FaultOn::state : sim::FaultOn::input);
             else if (on.empty())
               f.on = sim::sensor_kind(f.kind) ? sim::FaultOn::output : sim::FaultOn::input;
             else
               throw py::value_error("Fault: on must be 'y', 'x' or 'u', got '" + on + "'");
             return f;
           }),
           py::arg("kind"), py::arg("start"), py::arg("end") = std::numeric_limits<double>::infinity(),
           py::arg("on") = "", py::arg("channel") = 0u, py::arg("value") = std::numeric_limits<double>::quiet_NaN(),
           py::arg("every") = 0.0)
      .def_property_readonly("kind", [](const sim::Fault& f) { return std::string(sim::fault_kind_name(f.kind)); })
      .def_property_readonly("on", [](const sim::Fault& f) { return std::string(sim::fault_on_name(f.on)); })
      .def_readonly("channel", &sim::Fault::channel)
      .def_readonly("start", &sim::Fault::start)
      .def_readonly("end", &sim::Fault::end)
      .def_readonly("value", &sim::Fault::value)
      .def_readonly("every", &sim::Fault::every)
      .def("__repr__", [](const sim::Fault& f) {
        return "Fault('" + std::string(sim::fault_kind_name(f.kind)) + "' on " + sim::fault_on_name(f.on) + "[" +
               std::to_string(f.channel) + "], " + text::precise(f.start) + " <= t < " + text::precise(f.end) +
               ")";
      });

  m.def("simulate", [](const sim::PlantSpec& p, const design::Design& d, const sim::SimOptions& o) {
    sim::Result r;
    {
      py::gil_scoped_release release;
      r = sim::simulate(p, d, o);
    }
    return result_to_dict(std::move(r));
  });

  using scenario::Scenario;
  py::class_<Scenario>(m, "Scenario")
      .def_readonly("name", &Scenario::name)
      .def_readonly("description", &Scenario::description)
      .def_readonly("source", &Scenario::source)
      .def_readonly("builtin", &Scenario::builtin)
      .def_property_readonly("plant", [](const Scenario& s) { return s.spec.plant; })
      .def_property_readonly("cases", [](const Scenario& s) {
        py::list out;
        for (const auto& c : s.cases) out.append(py::make_tuple(c.name, c.Gamma));
        return out;
      })
      .def_property_readonly("has_simulation", [](const Scenario& s) { return s.simulation.has_value(); })
      .def_property_readonly("disturbances", [](const Scenario& s) {
        std::vector<std::string> out;
        if (s.simulation)
          for (const auto& d : s.simulation->disturbances) out.push_back(d.name);
        return out;
      })
      .def_property_readonly("true_plant", [](const Scenario& s) -> py::object {
        if (!s.simulation) return py::none();
        return py::cast(s.simulation->plant);
      })
      .def_property("options",
                    [](const Scenario& s) -> py::object {
                      if (!s.simulation) return py::none();
                      return py::cast(s.simulation->options);
                    },
                    [](Scenario& s, const sim::SimOptions& o) {
                      if (!s.simulation) throw scenario::ScenarioError(s.source + ": no [simulation] table");
                      s.simulation->options = o;
                    })
      .def_property_readonly("reference", [](const Scenario& s) { return s.reference.values; })
      .def("designs", [](const Scenario& s) { return scenario::design_all(s); })
      .def("select", &scenario::select_cases, py::arg("gamma") = std::vector<std::string>(),
           py::arg("disturbance") = std::vector<std::string>())
      .def("__repr__", [](const Scenario& s) { return "Scenario('" + s.name + "', " + s.source + ")"; });

  m.def("load_scenario", &scenario::load_scenario, py::arg("path"));
  m.def("parse_scenario", &scenario::parse_scenario, py::arg("text"), py::arg("source") = "<string>");

  m.def("run_scenario", [](const Scenario& s, bool record, bool progress) {
    studies::ScenarioRun run;
    {
      py::gil_scoped_release release;
      run = studies::run_scenario(s, record, progress ? studies::Progress(print_progress) : studies::Progress());
    }
    return run_to_dict(std::move(run));
  }, py::arg("scenario"), py::arg("record"), py::arg("progress") = false);

  m.def("reproduce", [](const std::string& scenario_dir, const std::string& out, bool figures, bool progress) {
    report::ReproduceOptions o;
    o.scenario_dir = scenario_dir;
    o.out = out;
    o.figures = figures;
    if (progress) o.progress = print_progress;
    report::Reproduction r;
    {
      py::gil_scoped_release release;
      r = report::reproduce(o);
    }
    py::dict d;
    d["text"] = r.text;
    d["json"] = r.json.dump(2);
    d["markdown"] = r.markdown;
    d["case_study"] = run_to_dict(std::move(r.case_study));
    d["iwp"] = run_to_dict(std::move(r.iwp));
    return d;
  }, py::arg("scenario_dir"), py::arg("out"), py::arg("figures"), py::arg("progress"));
}

}  // namespace adrc::python

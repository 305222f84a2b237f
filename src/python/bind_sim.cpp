// Bindings of the runtime controller (core::Controller), the simulator
// (sim::simulate), scenario files (io::load_scenario), scenario runs
// (report::run_scenario) and `adrc reproduce` (report::reproduce). The GIL is
// released while C++ simulates.
#include <pybind11/complex.h>
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <iostream>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "adrc/core/controller.hpp"
#include "adrc/design/to_gains.hpp"
#include "adrc/io/scenario.hpp"
#include "adrc/report/reproduce.hpp"
#include "adrc/report/run.hpp"
#include "adrc/sim/simulate.hpp"
#include "bindings.hpp"

namespace adrc::python {

namespace {

// ---------------------------------------------------------------- Controller
// core::Controller has its sizes as template parameters; the common SISO sizes
// are instantiated here (n = 1..4 plant states, q = 1..n extended states,
// m = r = 1) behind one virtual interface.
struct AnyController {
  virtual ~AnyController() = default;
  virtual core::Status step(double y, double& u) = 0;
  virtual core::Status step_x(double y, const double* x, double& u) = 0;
  virtual void reset() = 0;
  virtual void reset_to(const double* xhat0, double u0) = 0;
  virtual std::vector<double> state() const = 0;
  virtual double held() const = 0;
  unsigned n = 0, q = 0;
  bool measured = false;
  double Ts = 0;
};

template <unsigned NX, unsigned NQ>
struct ControllerImpl final : AnyController {
  using Gains = core::Gains<double, NX, NQ, 1, 1>;
  static constexpr unsigned NE = NX + NQ;
  Gains g;
  core::Controller<double, NX, NQ, 1, 1> c;

  explicit ControllerImpl(const design::Design& d) : g(design::to_gains<double, NX, NQ, 1, 1>(d)), c(g) {
    n = NX;
    q = NQ;
    measured = g.use_measured_state;
    Ts = g.Ts;
  }
  core::Status step(double y, double& u) override {
    const double yy[1] = {y};
    double uu[1];
    const core::Status s = c.step(yy, uu);
    u = uu[0];
    return s;
  }
  core::Status step_x(double y, const double* x, double& u) override {
    const double yy[1] = {y};
    double xx[NX];
    for (unsigned i = 0; i < NX; ++i) xx[i] = x[i];
    double uu[1];
    const core::Status s = c.step(yy, xx, uu);
    u = uu[0];
    return s;
  }
  void reset() override { c.reset(); }
  void reset_to(const double* xhat0, double u0) override {
    double e[NE];
    for (unsigned i = 0; i < NE; ++i) e[i] = xhat0[i];
    const double uu[1] = {u0};
    c.reset(e, uu);
  }
  std::vector<double> state() const override {
    return std::vector<double>(c.state(), c.state() + NE);
  }
  double held() const override { return c.held_output()[0]; }
};

template <unsigned NX, unsigned NQ>
std::unique_ptr<AnyController> make_for(const design::Design& d) {
  return std::make_unique<ControllerImpl<NX, NQ>>(d);
}

std::unique_ptr<AnyController> make_controller(const design::Design& d) {
  const auto n = d.lq.K.cols(), m = d.lq.K.rows(), r = d.aug.C.rows(), q = d.aug.A.rows() - n;
  if (!d.eso)
    throw design::DesignError(
        "Controller: the design is continuous; the runtime controller is sampled, design with Ts=...");
  if (m != 1 || r != 1 || n < 1 || n > 4 || q < 1 || q > n)
    throw design::DesignError("Controller: sizes n=" + std::to_string(n) + ", q=" + std::to_string(q) +
                              ", m=" + std::to_string(m) + ", r=" + std::to_string(r) +
                              " are not compiled into the Python module; it has n = 1..4, q = 1..n, "
                              "m = r = 1 (src/python/bind_sim.cpp)");
  switch (n * 10 + q) {
    case 11: return make_for<1, 1>(d);
    case 21: return make_for<2, 1>(d);
    case 22: return make_for<2, 2>(d);
    case 31: return make_for<3, 1>(d);
    case 32: return make_for<3, 2>(d);
    case 33: return make_for<3, 3>(d);
    case 41: return make_for<4, 1>(d);
    case 42: return make_for<4, 2>(d);
    case 43: return make_for<4, 3>(d);
    default: return make_for<4, 4>(d);
  }
}

struct PyController {
  std::unique_ptr<AnyController> impl;
  core::Status status = core::kOk;

  [[noreturn]] void need_x() const {
    throw py::value_error(
        "Controller.step: this design applies Gamma to the measured state (acts_on='measured'); "
        "call step(y, r, x) with the measured state");
  }
  double step(double y, double r) {
    if (impl->measured) need_x();
    double u = 0;
    status = impl->step(y - r, u);
    return u;
  }
  double step_x(double y, double r, const py::array_t<double, py::array::c_style | py::array::forcecast>& x,
                const py::object& x_ref) {
    if (x.ndim() != 1 || x.shape(0) != static_cast<py::ssize_t>(impl->n))
      throw py::value_error("Controller.step: x must have shape (" + std::to_string(impl->n) + ",)");
    std::vector<double> e(x.data(), x.data() + impl->n);
    if (!x_ref.is_none()) {
      const auto xr = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(x_ref);
      if (!xr || xr.ndim() != 1 || xr.shape(0) != static_cast<py::ssize_t>(impl->n))
        throw py::value_error("Controller.step: x_ref must have shape (" + std::to_string(impl->n) + ",)");
      for (unsigned i = 0; i < impl->n; ++i) e[i] -= xr.at(i);
    }
    double u = 0;
    status = impl->step_x(y - r, e.data(), u);
    return u;
  }
};

// ------------------------------------------------------------ simulation
sim::Integrator integrator_from(const std::string& s) {
  if (s == "rk4") return sim::Integrator::rk4;
  if (s == "dopri5") return sim::Integrator::dopri5;
  bad_choice("integrator", s, "'rk4', 'dopri5'");
}
std::string integrator_name(sim::Integrator i) { return i == sim::Integrator::rk4 ? "rk4" : "dopri5"; }

sim::ControllerMode mode_from(const std::string& s) {
  if (s == "auto") return sim::ControllerMode::automatic;  // the spelling of TOML and the CLI
  if (s == "continuous") return sim::ControllerMode::continuous;
  if (s == "sampled") return sim::ControllerMode::sampled;
  bad_choice("mode", s, "'auto', 'continuous', 'sampled'");
}
std::string mode_name(sim::ControllerMode m) {
  switch (m) {
    case sim::ControllerMode::continuous: return "continuous";
    case sim::ControllerMode::sampled: return "sampled";
    default: return "auto";
  }
}

py::dict run_to_dict(report::ScenarioRun&& run) {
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

// A copy of s with only the named Gamma and disturbance cases (all if none
// named), in the order given; an unknown name is a ScenarioError listing the
// names there are.
io::Scenario select_cases(const io::Scenario& s, const std::vector<std::string>& gamma,
                          const std::vector<std::string>& disturbance) {
  io::Scenario out = s;
  const auto pick = [&s](const auto& all, const std::vector<std::string>& names, const char* what) {
    std::decay_t<decltype(all)> kept;
    for (const std::string& name : names) {
      bool found = false;
      for (const auto& c : all)
        if (c.name == name) {
          kept.push_back(c);
          found = true;
        }
      if (!found) {
        std::string there;
        for (const auto& c : all) there += (there.empty() ? "" : ", ") + ("\"" + c.name + "\"");
        throw io::ScenarioError(s.source + ": no " + what + " case \"" + name + "\"; the scenario has " + there);
      }
    }
    return kept;
  };
  if (!gamma.empty()) out.cases = pick(s.cases, gamma, "Gamma");
  if (!disturbance.empty()) {
    if (!s.simulation) throw io::ScenarioError(s.source + ": no [simulation] table");
    out.simulation->disturbances = pick(s.simulation->disturbances, disturbance, "disturbance");
  }
  return out;
}

}  // namespace

void bind_sim(py::module_& m) {
  py::class_<PyController>(m, "Controller")
      .def(py::init([](const design::Design& d) {
             PyController c;
             c.impl = make_controller(d);
             return c;
           }),
           py::arg("design"))
      .def("step", &PyController::step, py::arg("y"), py::arg("r") = 0.0)
      .def("step", &PyController::step_x, py::arg("y"), py::arg("r"), py::arg("x"), py::arg("x_ref") = py::none())
      .def("reset",
           [](PyController& c, const py::object& xhat0, double u0) {
             c.status = core::kOk;
             if (xhat0.is_none()) {
               if (u0 != 0) {
                 const std::vector<double> z(c.impl->n + c.impl->q, 0.0);
                 c.impl->reset_to(z.data(), u0);
               } else {
                 c.impl->reset();
               }
               return;
             }
             const auto e = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(xhat0);
             const auto ne = static_cast<py::ssize_t>(c.impl->n + c.impl->q);
             if (!e || e.ndim() != 1 || e.shape(0) != ne)
               throw py::value_error("Controller.reset: xhat0 must have shape (" + std::to_string(ne) + ",)");
             c.impl->reset_to(e.data(), u0);
           },
           py::arg("xhat0") = py::none(), py::arg("u0") = 0.0)
      .def_property_readonly("state", [](const PyController& c) {
        std::vector<double> s = c.impl->state();
        const auto n = static_cast<py::ssize_t>(s.size());
        return take_vector(std::move(s), {n});
      })
      .def_property_readonly("held_output", [](const PyController& c) { return c.impl->held(); })
      .def_property_readonly("status", [](const PyController& c) { return static_cast<int>(c.status); })
      .def_property_readonly("saturated", [](const PyController& c) { return (c.status & core::kSaturated) != 0; })
      .def_property_readonly("fault", [](const PyController& c) { return core::is_fault(c.status); })
      .def_property_readonly("Ts", [](const PyController& c) { return c.impl->Ts; })
      .def_property_readonly("n", [](const PyController& c) { return c.impl->n; })
      .def_property_readonly("q", [](const PyController& c) { return c.impl->q; })
      .def_property_readonly("uses_measured_state", [](const PyController& c) { return c.impl->measured; });
  m.attr("STATUS_SATURATED") = static_cast<int>(core::kSaturated);
  m.attr("STATUS_INPUT_FAULT") = static_cast<int>(core::kInputFault);
  m.attr("STATUS_STATE_FAULT") = static_cast<int>(core::kStateFault);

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

  py::class_<sim::SimOptions>(m, "SimOptions")
      .def(py::init<>())
      .def_readwrite("T", &sim::SimOptions::T)
      .def_readwrite("h", &sim::SimOptions::h)
      .def_property("integrator", [](const sim::SimOptions& o) { return integrator_name(o.integrator); },
                    [](sim::SimOptions& o, const std::string& s) { o.integrator = integrator_from(s); })
      .def_readwrite("rtol", &sim::SimOptions::rtol)
      .def_readwrite("atol", &sim::SimOptions::atol)
      .def_property("mode", [](const sim::SimOptions& o) { return mode_name(o.mode); },
                    [](sim::SimOptions& o, const std::string& s) { o.mode = mode_from(s); })
      .def_readwrite("one_sample_delay", &sim::SimOptions::one_sample_delay)
      .def_readwrite("x0", &sim::SimOptions::x0)
      .def_readwrite("xhat0", &sim::SimOptions::xhat0)
      .def_readwrite("disturbance", &sim::SimOptions::disturbance)
      .def_readwrite("output_noise", &sim::SimOptions::output_noise)
      .def_readwrite("state_noise", &sim::SimOptions::state_noise)
      .def_readwrite("record_every", &sim::SimOptions::record_every)
      .def_property("settle_relative", [](const sim::SimOptions& o) { return o.settle.relative; },
                    [](sim::SimOptions& o, double v) { o.settle.relative = v; })
      .def_property("settle_absolute", [](const sim::SimOptions& o) { return o.settle.absolute; },
                    [](sim::SimOptions& o, double v) { o.settle.absolute = v; })
      .def_readwrite("divergence_bound", &sim::SimOptions::divergence_bound);

  m.def("simulate", [](const sim::PlantSpec& p, const design::Design& d, const sim::SimOptions& o) {
    sim::Result r;
    {
      py::gil_scoped_release release;
      r = sim::simulate(p, d, o);
    }
    return result_to_dict(std::move(r));
  });

  using io::Scenario;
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
                      if (!s.simulation) throw io::ScenarioError(s.source + ": no [simulation] table");
                      s.simulation->options = o;
                    })
      .def_property_readonly("reference", [](const Scenario& s) { return s.reference.values; })
      .def("designs", [](const Scenario& s) { return io::design_all(s); })
      .def("select", &select_cases, py::arg("gamma") = std::vector<std::string>(),
           py::arg("disturbance") = std::vector<std::string>())
      .def("__repr__", [](const Scenario& s) { return "Scenario('" + s.name + "', " + s.source + ")"; });

  m.def("load_scenario", &io::load_scenario, py::arg("path"));
  m.def("parse_scenario", &io::parse_scenario, py::arg("text"), py::arg("source") = "<string>");

  m.def("run_scenario", [](const Scenario& s, bool record, bool progress) {
    report::ScenarioRun run;
    {
      py::gil_scoped_release release;
      run = report::run_scenario(s, record, progress ? report::Progress(print_progress) : report::Progress());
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

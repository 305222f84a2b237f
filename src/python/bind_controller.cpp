// Bindings of the runtime controller (core::Controller) as adrc._adrc.Controller.
// core::Controller has its sizes as template parameters: the SISO sizes
// n = 1..4, q = 1..n are instantiated as they are, every other design up to
// the run-time plants' limits (n <= 12, q <= 4, m, r <= 4: sim/dynamic_plant.hpp)
// runs zero-padded in one instantiation at those limits
// (design::to_padded_gains: the padding adds only exact zero terms).
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "adrc/core/controller.hpp"
#include "adrc/design/to_gains.hpp"
#include "adrc/sim/dynamic_plant.hpp"
#include "bindings.hpp"

namespace adrc::python {

namespace {

// ---------------------------------------------------------------- Controller
// The design's sizes; the arrays are the design's (r outputs, n states, m
// inputs, n + q estimates), whatever the instantiated sizes.
struct AnyController {
  virtual ~AnyController() = default;
  virtual core::Status step(const double* y, const double* x, double* u) = 0;  // x: nullptr if not measured
  virtual void reset() = 0;
  virtual void reset_to(const double* xhat0, const double* u0) = 0;
  virtual std::vector<double> state() const = 0;
  virtual std::vector<double> held() const = 0;
  // issue 27: track (cmd 1) or engage (cmd 2) with the applied u ua; the rate limit per sample (nullptr: none).
  virtual core::Status transfer(int cmd, const double* y, const double* x, const double* ua, double* u) = 0;
  virtual bool set_rate_limit(const double* du) = 0;
  virtual void disengage() = 0;
  virtual bool engaged() const = 0;
  unsigned n = 0, q = 0, m = 0, r = 0;
  bool measured = false;
  double Ts = 0;
};

template <unsigned NX, unsigned NQ, unsigned NU, unsigned NY>
struct ControllerImpl final : AnyController {
  static constexpr unsigned NE = NX + NQ;
  core::Gains<double, NX, NQ, NU, NY> g;
  core::Controller<double, NX, NQ, NU, NY> c;
  std::vector<unsigned> eso;  // entry i of the design's estimate in the core's

  explicit ControllerImpl(const design::Design& d)
      : g(design::to_padded_gains<double, NX, NQ, NU, NY>(d)), c(g) {
    n = static_cast<unsigned>(d.lq.K.cols());
    m = static_cast<unsigned>(d.lq.K.rows());
    r = static_cast<unsigned>(d.aug.C.rows());
    q = static_cast<unsigned>(d.aug.A.rows()) - n;
    for (unsigned i = 0; i < n + q; ++i) eso.push_back(design::padded_eso_index(i, n, NX));
    measured = g.use_measured_state;
    Ts = g.Ts;
  }
  core::Status step(const double* y, const double* x, double* u) override {
    double yy[NY] = {}, uu[NU];
    for (unsigned i = 0; i < r; ++i) yy[i] = y[i];
    core::Status s;
    if (x) {
      double xx[NX] = {};
      for (unsigned i = 0; i < n; ++i) xx[i] = x[i];
      s = c.step(yy, xx, uu);
    } else {
      s = c.step(yy, uu);
    }
    for (unsigned j = 0; j < m; ++j) u[j] = uu[j];
    return s;
  }
  core::Status transfer(int cmd, const double* y, const double* x, const double* ua, double* u) override {
    double yy[NY] = {}, xx[NX] = {}, a[NU] = {}, uu[NU] = {};
    for (unsigned i = 0; i < r; ++i) yy[i] = y[i];
    for (unsigned i = 0; x && i < n; ++i) xx[i] = x[i];
    for (unsigned j = 0; j < m; ++j) a[j] = ua[j];
    core::Status s;
    if (cmd == 1)
      s = x ? c.track(yy, xx, a) : c.track(yy, a);
    else
      s = x ? c.engage(yy, xx, a, uu) : c.engage(yy, a, uu);
    for (unsigned j = 0; j < m; ++j) u[j] = cmd == 1 ? c.held_output()[j] : uu[j];
    return s;
  }
  bool set_rate_limit(const double* du) override {
    if (!du) {
      c.clear_rate_limit();
      return true;
    }
    double d[NU];
    for (unsigned j = 0; j < NU; ++j) d[j] = j < m ? du[j] : std::numeric_limits<double>::infinity();
    return c.set_rate_limit(d);
  }
  void disengage() override { c.disengage(); }
  bool engaged() const override { return c.is_engaged(); }
  void reset() override { c.reset(); }
  void reset_to(const double* xhat0, const double* u0) override {
    double e[NE] = {}, uu[NU] = {};
    for (unsigned i = 0; i < n + q; ++i) e[eso[i]] = xhat0[i];
    for (unsigned j = 0; j < m; ++j) uu[j] = u0[j];
    c.reset(e, uu);
  }
  std::vector<double> state() const override {
    std::vector<double> s(n + q);
    for (unsigned i = 0; i < n + q; ++i) s[i] = c.state()[eso[i]];
    return s;
  }
  std::vector<double> held() const override { return std::vector<double>(c.held_output(), c.held_output() + m); }
};

template <unsigned NX, unsigned NQ, unsigned NU = 1, unsigned NY = 1>
std::unique_ptr<AnyController> make_for(const design::Design& d) {
  return std::make_unique<ControllerImpl<NX, NQ, NU, NY>>(d);
}

std::unique_ptr<AnyController> make_controller(const design::Design& d) {
  const auto n = d.lq.K.cols(), m = d.lq.K.rows(), r = d.aug.C.rows(), q = d.aug.A.rows() - n;
  if (!d.eso)
    throw design::DesignError(
        "Controller: the design is continuous; the runtime controller is sampled, design with Ts=...");
  constexpr unsigned kN = sim::kDynamicMaxN, kQ = sim::kDynamicMaxQ, kM = sim::kDynamicMaxM, kR = sim::kDynamicMaxR;
  if (n < 1 || n > kN || q < 1 || q > kQ || m < 1 || m > kM || r < 1 || r > kR)
    throw design::DesignError("Controller: sizes n=" + std::to_string(n) + ", q=" + std::to_string(q) +
                              ", m=" + std::to_string(m) + ", r=" + std::to_string(r) +
                              " exceed the Python module's limits n <= " + std::to_string(kN) + ", q <= " +
                              std::to_string(kQ) + ", m <= " + std::to_string(kM) + ", r <= " + std::to_string(kR) +
                              " (src/python/bind_controller.cpp)");
  if (m == 1 && r == 1 && q <= n && n <= 4) switch (n * 10 + q) {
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
  return make_for<kN, kQ, kM, kR>(d);
}

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

std::string shape_of(const Array& a) {
  std::string s = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) s += (i ? ", " : "") + std::to_string(a.shape(i));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

// A 1-D sequence of k numbers (or one number if k = 1, or for every entry if
// broadcast) as k doubles; `what` names it in errors.
std::vector<double> values(const py::handle& v, unsigned k, const std::string& what, const char* per,
                           bool broadcast = false) {
  const Array a = Array::ensure(v);
  if (!a)
    throw py::type_error("Controller." + what + " must be a number or a sequence of " + std::to_string(k) +
                         " numbers, got " + std::string(py::str(py::type::of(v).attr("__name__"))));
  if (a.ndim() == 0 && (k == 1 || broadcast)) return std::vector<double>(k, a.data()[0]);
  if (a.ndim() != 1 || a.shape(0) != static_cast<py::ssize_t>(k))
    throw py::value_error("Controller." + what + " must have shape (" + std::to_string(k) + ",) (one per " + per +
                          "), got shape " + shape_of(a));
  return std::vector<double>(a.data(), a.data() + k);
}

// u as a float for m = 1, else an array (m,).
py::object as_output(std::vector<double>&& u) {
  if (u.size() == 1) return py::float_(u[0]);
  const auto k = static_cast<py::ssize_t>(u.size());
  return take_vector(std::move(u), {k});
}

struct PyController {
  std::unique_ptr<AnyController> impl;
  core::Status status = core::kOk;

  [[noreturn]] void need_x() const {
    throw py::value_error(
        "Controller.step: this design applies Gamma to the measured state (acts_on='measured'); "
        "call step(y, r, x) with the measured state");
  }
  // The error y - r, one per output.
  std::vector<double> error(const py::handle& y, const py::handle& r) const {
    std::vector<double> e = values(y, impl->r, "step: y", "output");
    const std::vector<double> rr = values(r, impl->r, "step: r", "output", true);
    for (unsigned i = 0; i < impl->r; ++i) e[i] -= rr[i];
    return e;
  }
  py::object step(const py::object& y, const py::object& r) {
    if (impl->measured) need_x();
    const std::vector<double> e = error(y, r);
    std::vector<double> u(impl->m);
    status = impl->step(e.data(), nullptr, u.data());
    return as_output(std::move(u));
  }
  py::object step_x(const py::object& y, const py::object& r, const py::object& x, const py::object& x_ref) {
    const std::vector<double> e = error(y, r);
    std::vector<double> xe = values(x, impl->n, "step: x", "state");
    if (!x_ref.is_none()) {
      const std::vector<double> xr = values(x_ref, impl->n, "step: x_ref", "state");
      for (unsigned i = 0; i < impl->n; ++i) xe[i] -= xr[i];
    }
    std::vector<double> u(impl->m);
    status = impl->step(e.data(), xe.data(), u.data());
    return as_output(std::move(u));
  }
  // track (cmd 1) or engage (cmd 2); x: None for an output-feedback design.
  py::object transfer(int cmd, const py::object& y, const py::object& ua, const py::object& r, const py::object& x,
                      const py::object& x_ref) {
    const char* name = cmd == 1 ? "track" : "engage";
    if (impl->measured && x.is_none()) need_x();
    const std::vector<double> e = error(y, r);
    const std::vector<double> a = values(ua, impl->m, std::string(name) + ": u_applied", "input");
    std::vector<double> xe;
    if (!x.is_none()) {
      xe = values(x, impl->n, std::string(name) + ": x", "state");
      if (!x_ref.is_none()) {
        const std::vector<double> xr = values(x_ref, impl->n, std::string(name) + ": x_ref", "state");
        for (unsigned i = 0; i < impl->n; ++i) xe[i] -= xr[i];
      }
    }
    std::vector<double> u(impl->m);
    status = impl->transfer(cmd, e.data(), impl->measured ? xe.data() : nullptr, a.data(), u.data());
    return as_output(std::move(u));
  }
  void set_rate_limit(const py::object& rate) {
    if (rate.is_none()) {
      impl->set_rate_limit(nullptr);
      return;
    }
    std::vector<double> du = values(rate, impl->m, "set_rate_limit: rate", "input", true);
    for (double& v : du) {
      if (!(v > 0)) throw py::value_error("Controller.set_rate_limit: rate must be > 0 (u per s), got " + std::to_string(v));
      v *= impl->Ts;
    }
    impl->set_rate_limit(du.data());
  }
  void reset(const py::object& xhat0, const py::object& u0) {
    status = core::kOk;
    const std::vector<double> u = values(u0, impl->m, "reset: u0", "input", true);
    bool zero_u = true;
    for (double v : u) zero_u = zero_u && v == 0;
    if (xhat0.is_none() && zero_u) {
      impl->reset();
      return;
    }
    const std::vector<double> e =
        xhat0.is_none() ? std::vector<double>(impl->n + impl->q, 0.0)
                        : values(xhat0, impl->n + impl->q, "reset: xhat0", "estimate, n + q");
    impl->reset_to(e.data(), u.data());
  }
};

}  // namespace

// adrc.Controller's docstring (numpydoc).
constexpr const char* kControllerDoc = R"(The runtime controller, ``core::Controller`` (include/adrc/core/controller.hpp).

The same header-only code that runs on the microcontroller: per sample, one
observer update, one matrix-vector product and the saturation. ``step`` never
raises on bad numbers; a non-finite measurement holds the last output and
sets :attr:`fault`.

Parameters
----------
design : Design
    A sampled design (``design(..., Ts=...)``) with n <= 12 plant states,
    q <= 4 extended states, m <= 4 inputs and r <= 4 outputs (SISO designs
    with n <= 4, q <= n run at their own sizes, the others zero-padded, with
    the same u); larger ones raise DesignError naming the sizes.

Notes
-----
``u = c.step(y, r)`` feeds the core the measured output error ``y - r``
(the paper's error-based form, eq. 2: the core regulates e = y - r to zero),
updates the ESO and returns the saturated input u, which it also feeds back
into the ESO. ``step(y, r, x, x_ref=None)`` is for designs whose Gamma acts
on the measured state (``acts_on='measured'``, eq. 23): the core gets the
measured state error ``x - x_ref``. After each step, :attr:`status` holds
the core's status bits (``STATUS_SATURATED``, ``STATUS_INPUT_FAULT``,
``STATUS_STATE_FAULT``), :attr:`saturated` and :attr:`fault` the flags.
``reset(xhat0=None, u0=0.0)`` sets the estimate and the held output.

Bumpless transfer (docs/embedded.md section 7): ``disengage()`` hands back to
manual (``step`` then holds u, ``STATUS_DISENGAGED``); ``track(y, u_applied,
r=0.0, x=None, x_ref=None)`` feeds the ESO the applied manual u;
``engage(y, u_applied, r=0.0, x=None, x_ref=None)`` switches to ADRC and
returns the first u, the manual u within the bound of core/bumpless.hpp;
:attr:`engaged` says which. ``set_rate_limit(rate)`` limits |du/dt| per input
(u per s; rate Ts per sample; ``None`` clears it; ``STATUS_RATE_LIMITED``).
:attr:`state` is the ESO estimate (n + q,); :attr:`n`, :attr:`q`,
:attr:`m`, :attr:`r` are the design's sizes.

For MIMO designs ``y`` and ``r`` are sequences or arrays of r numbers (a
number as ``r`` is every output's reference), ``x`` and ``x_ref`` of n,
``xhat0`` of n + q and ``u0`` of m (or one number for all); ``step`` and
:attr:`held_output` return an array (m,), a float when m = 1. A wrong size
raises ValueError naming the argument and both shapes, a non-number
TypeError.

Examples
--------
>>> import numpy as np, adrc
>>> d = adrc.design("case_study", np.diag([20, 1]), 100, observer=[-400] * 3,
...                 Ts=1e-3, u_min=[-10], u_max=[10])
>>> c = adrc.Controller(d)
>>> u = c.step(0.1, 0.0)
)";

void bind_controller(py::module_& m) {
  py::class_<PyController>(m, "Controller", kControllerDoc)
      .def(py::init([](const design::Design& d) {
             PyController c;
             c.impl = make_controller(d);
             return c;
           }),
           py::arg("design"))
      .def("step", &PyController::step, py::arg("y"), py::arg("r") = 0.0)
      .def("step", &PyController::step_x, py::arg("y"), py::arg("r"), py::arg("x"), py::arg("x_ref") = py::none())
      .def("reset", &PyController::reset, py::arg("xhat0") = py::none(), py::arg("u0") = 0.0)
      .def("track",
           [](PyController& c, const py::object& y, const py::object& ua, const py::object& r, const py::object& x,
              const py::object& x_ref) { return c.transfer(1, y, ua, r, x, x_ref); },
           py::arg("y"), py::arg("u_applied"), py::arg("r") = 0.0, py::arg("x") = py::none(),
           py::arg("x_ref") = py::none())
      .def("engage",
           [](PyController& c, const py::object& y, const py::object& ua, const py::object& r, const py::object& x,
              const py::object& x_ref) { return c.transfer(2, y, ua, r, x, x_ref); },
           py::arg("y"), py::arg("u_applied"), py::arg("r") = 0.0, py::arg("x") = py::none(),
           py::arg("x_ref") = py::none())
      .def("disengage", [](PyController& c) { c.impl->disengage(); })
      .def("set_rate_limit", &PyController::set_rate_limit, py::arg("rate"))
      .def_property_readonly("engaged", [](const PyController& c) { return c.impl->engaged(); })
      .def_property_readonly("state", [](const PyController& c) {
        std::vector<double> s = c.impl->state();
        const auto n = static_cast<py::ssize_t>(s.size());
        return take_vector(std::move(s), {n});
      })
      .def_property_readonly("held_output", [](const PyController& c) { return as_output(c.impl->held()); })
      .def_property_readonly("status", [](const PyController& c) { return static_cast<int>(c.status); })
      .def_property_readonly("saturated", [](const PyController& c) { return (c.status & core::kSaturated) != 0; })
      .def_property_readonly("fault", [](const PyController& c) { return core::is_fault(c.status); })
      .def_property_readonly("Ts", [](const PyController& c) { return c.impl->Ts; })
      .def_property_readonly("n", [](const PyController& c) { return c.impl->n; })
      .def_property_readonly("q", [](const PyController& c) { return c.impl->q; })
      .def_property_readonly("m", [](const PyController& c) { return c.impl->m; })
      .def_property_readonly("r", [](const PyController& c) { return c.impl->r; })
      .def_property_readonly("uses_measured_state", [](const PyController& c) { return c.impl->measured; });
  m.attr("STATUS_SATURATED") = static_cast<int>(core::kSaturated);
  m.attr("STATUS_INPUT_FAULT") = static_cast<int>(core::kInputFault);
  m.attr("STATUS_STATE_FAULT") = static_cast<int>(core::kStateFault);
  m.attr("STATUS_RATE_LIMITED") = static_cast<int>(core::kRateLimited);
  m.attr("STATUS_DISENGAGED") = static_cast<int>(core::kDisengaged);
}

}  // namespace adrc::python

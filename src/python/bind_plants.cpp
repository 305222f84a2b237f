// Bindings of the plant registry (sim/plant_registry.hpp): adrc.plants() lists
// every builtin plant's declaration, PlantSpec.builtin(name, **params) picks
// one with its parameters, plant_model(name, **params) gives its design model.
// Nothing here names a plant: a new plant file appears here by itself.
//
// Plants given at run time: equations(...) compiles an EquationSpec
// (sim/equation_plant.hpp; faults of the text raise adrc.EquationError), and
// callable_plant(f, ...) wraps Python callables in a sim::DynamicModel
// (PyModel below) that takes the GIL for each call, since the simulation runs
// with the GIL released (bind_sim.cpp).
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "adrc/design/error.hpp"
#include "adrc/sim/dynamic_plant.hpp"
#include "adrc/sim/equation_plant.hpp"
#include "adrc/sim/error.hpp"
#include "adrc/sim/linearize_plant.hpp"
#include "adrc/sim/plant_registry.hpp"
#include "adrc/sim/plants/lti.hpp"
#include "bindings.hpp"

namespace adrc::python {

namespace {

py::list channels(const std::vector<sim::Channel>& cs) {
  py::list out;
  for (const sim::Channel& c : cs) {
    py::dict d;
    d["name"] = c.name;
    d["unit"] = c.unit;
    d["description"] = c.description;
    out.append(d);
  }
  return out;
}

py::object value_of(const sim::Parameter& p, double v) {
  if (p.is_choice()) return py::str(p.choices.at(static_cast<std::size_t>(v)));
  return py::float_(v);
}

py::dict describe(const sim::PlantInfo& info) {
  py::dict d;
  d["name"] = info.name;
  d["description"] = info.description;
  d["reference"] = info.reference;
  const sim::ParameterValues defaults = info.defaults();
  py::list params;
  for (const sim::Parameter& p : info.parameters) {
    py::dict e;
    e["name"] = p.name;
    e["unit"] = p.unit;
    e["description"] = p.description;
    e["default"] = value_of(p, defaults[p.name]);
    e["range"] = p.range_text();
    e["min"] = p.min;
    e["max"] = p.max;
    e["choices"] = p.choices;
    e["derived"] = p.derived;
    params.append(e);
  }
  d["parameters"] = params;
  d["states"] = channels(info.states);
  d["inputs"] = channels(info.inputs);
  d["outputs"] = channels(info.outputs);
  d["disturbances"] = channels(info.disturbances);
  d["measured"] = channels(info.measured);
  d["analytic_model"] = static_cast<bool>(info.design_model);
  return d;
}

// kwargs -> parameter values of spec (a number, or a choice's string; a bool
// for false/true), then the plant's prepare().
void set_parameters(sim::PlantSpec& spec, const py::kwargs& kw) {
  const std::string& name = spec.info->name;
  for (const auto& item : kw) {
    const std::string k = py::str(item.first);
    const sim::Parameter* found = nullptr;
    try {
      found = &spec.info->parameter(k);
    } catch (const std::invalid_argument& e) {
      throw py::value_error(e.what());
    }
    const sim::Parameter& p = *found;
    double v = 0;
    if (p.is_choice()) {
      if (py::isinstance<py::bool_>(item.second) && p.choices.size() == 2 && p.choices[1] == "true") {
        v = item.second.cast<bool>() ? 1 : 0;
      } else {
        const std::string s = py::str(item.second);
        std::size_t i = 0;
        while (i < p.choices.size() && p.choices[i] != s) ++i;
        if (i == p.choices.size())
          throw py::value_error(name + ": parameter " + k + " = '" + s + "', expected " + p.range_text());
        v = static_cast<double>(i);
      }
    } else {
      v = item.second.cast<double>();
    }
    try {
      spec.values.set(k, v);
    } catch (const std::invalid_argument& e) {
      throw py::value_error(name + ": " + e.what());
    }
  }
  if (spec.info->prepare) {
    try {
      spec.info->prepare(spec.values);
    } catch (const std::invalid_argument& e) {
      throw py::value_error(name + ": " + e.what());
    }
  }
}

sim::PlantSpec with_parameters(const std::string& name, const py::kwargs& kw) {
  sim::PlantSpec spec;
  spec.info = sim::find_plant(name);
  spec.values = sim::ParameterValues(&spec.info->parameters);
  set_parameters(spec, kw);
  return spec;
}

// ------------------------------------------------------------ design models

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v == 0 ? 0.0 : v);  // -0 as 0
  return buf;
}

std::string quoted_name(const sim::PlantInfo& info) {
  return info.name == "equations" || info.name == "callable" ? "the " + info.name + " plant" : "'" + info.name + "'";
}

design::Vector point(const std::optional<design::Vector>& v, unsigned size, const char* what,
                     const std::vector<sim::Channel>& names) {
  if (!v) return design::Vector::Zero(size);
  if (v->size() != static_cast<Eigen::Index>(size)) {
    std::string list;
    for (const sim::Channel& c : names) list += (list.empty() ? "" : ", ") + c.name;
    throw py::value_error(std::string("operating_point ") + what + ": expected " + std::to_string(size) +
                          " entries (" + list + "), got " + std::to_string(v->size()));
  }
  return *v;
}

design::Linearization linearize(const sim::PlantSpec& spec, const std::optional<design::Vector>& x,
                                const std::optional<design::Vector>& u, const std::optional<design::Vector>& d) {
  const sim::PlantInfo& info = spec.plant();
  return sim::linearize_plant(spec, point(x, info.n(), "x", info.states), point(u, info.m(), "u", info.inputs),
                              point(d, info.p(), "d", info.disturbances));
}

// The design model of spec: model "analytic", "linearized", or "" (analytic
// if the plant has one, else linearized), as [plant] model in a scenario.
design::PlantModel design_model(const sim::PlantSpec& spec, const std::string& model,
                                const std::optional<design::Vector>& x, const std::optional<design::Vector>& u,
                                const std::optional<design::Vector>& d, const std::optional<design::Matrix>& Bf) {
  const sim::PlantInfo& info = spec.plant();
  if (!model.empty() && model != "analytic" && model != "linearized")
    bad_choice("model", model, "'analytic', 'linearized'");
  const bool analytic = model.empty() ? static_cast<bool>(info.design_model) : model == "analytic";
  if (analytic) {
    if (!info.design_model)
      throw py::value_error(quoted_name(info) + " has no analytic design model; use model='linearized'");
    if (x || u || d)
      throw py::value_error("operating_point needs model='linearized'; the analytic model of " + quoted_name(info) +
                            " has none");
    if (Bf)
      throw py::value_error("Bf needs model='linearized'; the analytic model of " + quoted_name(info) +
                            " gives its own B_f");
    return info.design_model(spec.values);
  }
  const design::Linearization lin = linearize(spec, x, u, d);
  // The rule of [plant.operating_point] (sim/linearize_plant.hpp).
  if (const std::string why = sim::linearization_refusal(lin, quoted_name(info)); !why.empty())
    throw design::DesignError(why + " (operating_point)");
  if (Bf && Bf->rows() != lin.A.rows())
    throw py::value_error("Bf: expected n = " + std::to_string(lin.A.rows()) + " rows (n x q), got " +
                          std::to_string(Bf->rows()) + " x " + std::to_string(Bf->cols()));
  return sim::linearized_model(lin, Bf ? *Bf : design::Matrix());
}

// ------------------------------------------------------------ callable plants

std::string values(const double* v, unsigned k) {
  std::string s = "[";
  for (unsigned i = 0; i < k; ++i) s += (i ? ", " : "") + num(v[i]);
  return s + "]";
}

// A Python exception raised by a callable plant's f or output, as a C++
// exception (a SimError, so that C++ callers see one) carrying the message
// with the time; the translator registered in bind_plants() raises it as
// adrc.SimError from the original exception (its traceback kept), or
// re-raises the original if it is not an Exception (KeyboardInterrupt).
// py::error_already_set takes the GIL to release the Python objects, so this
// may be copied and destroyed anywhere.
class CallbackError : public sim::SimError {
 public:
  CallbackError(const std::string& what, py::error_already_set cause)
      : sim::SimError(what), cause_(std::move(cause)) {}
  const py::error_already_set& cause() const { return cause_; }

 private:
  py::error_already_set cause_;
};

PyObject* g_sim_error = nullptr;  // adrc._adrc.SimError, set in bind_plants()

void translate_callback_error(std::exception_ptr p) {
  if (!p) return;
  try {
    std::rethrow_exception(p);
  } catch (const CallbackError& e) {
    PyObject* value = e.cause().value().ptr();
    if (e.cause().trace()) PyException_SetTraceback(value, e.cause().trace().ptr());
    if (!PyObject_IsInstance(value, PyExc_Exception)) {  // KeyboardInterrupt, SystemExit: as they were
      PyErr_SetObject(reinterpret_cast<PyObject*>(Py_TYPE(value)), value);
      return;
    }
    py::object exc = py::reinterpret_steal<py::object>(PyObject_CallFunction(g_sim_error, "s", e.what()));
    if (!exc) return;  // the call's error is set
    PyException_SetCause(exc.ptr(), py::reinterpret_borrow<py::object>(value).release().ptr());  // steals
    PyErr_SetObject(g_sim_error, exc.ptr());
  }
}

// The Python callables, shared by a model and its clones; the last reference
// may drop on a thread without the GIL (a simulation's clone), so the
// deleter takes it.
struct Callables {
  py::object f, output;  // output: None for y = x[:r]
};

std::shared_ptr<const Callables> share(py::object f, py::object output) {
  return std::shared_ptr<const Callables>(new Callables{std::move(f), std::move(output)}, [](const Callables* c) {
    if (!Py_IsInitialized()) {  // interpreter gone: leak rather than touch it
      const_cast<Callables*>(c)->f.release();
      const_cast<Callables*>(c)->output.release();
      delete c;
      return;
    }
    py::gil_scoped_acquire gil;
    delete c;
  });
}

// dx = f(t, x, u, d) and y = output(x) in Python. Each call takes the GIL,
// passes float64 arrays holding x, u, d (reused from call to call unless the
// callable kept one: arg()), calls through vectorcall and checks the result.
// Measured cost in docs/python.md ("Any plant").
struct PyModel final : sim::DynamicModel {
  std::shared_ptr<const Callables> fns;

  PyModel() = default;
  // A clone shares the callables, not the arrays (it is made without the GIL).
  PyModel(const PyModel& o) : sim::DynamicModel(o), fns(o.fns) {}
  PyModel& operator=(const PyModel&) = delete;
  ~PyModel() override {
    if (!(arrays_[0] || arrays_[1] || arrays_[2]) || !Py_IsInitialized()) return;
    py::gil_scoped_acquire gil;
    for (PyObject*& a : arrays_) Py_CLEAR(a);
  }

  std::unique_ptr<sim::DynamicModel> clone() const override { return std::make_unique<PyModel>(*this); }

  static py::array_t<double> array(const double* v, unsigned k) {
    py::array_t<double> a(static_cast<py::ssize_t>(k));
    if (k) std::memcpy(a.mutable_data(), v, k * sizeof(double));
    return a;
  }

  // The array in slot i holding v (size k), GIL held: the one of the last
  // call if nobody else kept a reference to it (refcount 1) and it is still
  // a contiguous float64 vector of size k, else a new one. The callable sees
  // the same values either way; it may keep or modify what it gets.
  PyObject* arg(int i, const double* v, unsigned k) const {
    PyObject*& a = arrays_[i];
    if (a && Py_REFCNT(a) == 1) {
      auto* pa = py::detail::array_proxy(a);
      if (pa->nd == 1 && pa->dimensions[0] == static_cast<Py_intptr_t>(k) &&
          (pa->flags & py::detail::npy_api::NPY_ARRAY_C_CONTIGUOUS_) &&
          py::detail::array_descriptor_proxy(pa->descr)->type_num == py::detail::npy_api::NPY_DOUBLE_) {
        if (k) std::memcpy(pa->data, v, k * sizeof(double));
        return a;
      }
    }
    Py_CLEAR(a);
    a = array(v, k).release().ptr();
    return a;
  }

  std::string f_call(double t, const double* x, const double* u, const double* d) const {
    return "f(t = " + num(t) + ", x = " + values(x, n) + ", u = " + values(u, m) + ", d = " + values(d, p) + ")";
  }

  // "ValueError: message (file.py, line 12, in f)": the exception and the
  // innermost frame of its traceback.
  static std::string exception_text(const py::error_already_set& e) {
    std::string s = py::str(py::type::handle_of(e.value()).attr("__name__"));
    const std::string msg = py::str(e.value());
    if (!msg.empty()) s += ": " + msg;
    if (e.trace()) {
      py::object tb = e.trace();
      while (!tb.attr("tb_next").is_none()) tb = tb.attr("tb_next");
      const py::object code = tb.attr("tb_frame").attr("f_code");
      s += " (" + py::str(code.attr("co_filename")).cast<std::string>() + ", line " +
           py::str(tb.attr("tb_lineno")).cast<std::string>() + ", in " + py::str(code.attr("co_name")).cast<std::string>() +
           ")";
    }
    return s;
  }

  // ret as k finite doubles into out; what() names the call for messages
  // (only built on failure: formatting the values costs more than the call).
  template <class What>
  static void read(const py::object& ret, double* out, unsigned k, const char* name, const What& what) {
    const auto fail = [&](const std::string& why) {
      throw sim::SimError("callable plant: " + what() + " " + why);
    };
    PyObject* o = ret.ptr();
    if (PyList_Check(o) || PyTuple_Check(o)) {  // no array conversion for a plain sequence
      const Py_ssize_t size = PySequence_Fast_GET_SIZE(o);
      if (size != static_cast<Py_ssize_t>(k))
        fail("returned a " + std::string(Py_TYPE(o)->tp_name) + " of length " + std::to_string(size) +
             ", expected shape (" + std::to_string(k) + ",)");
      PyObject** items = PySequence_Fast_ITEMS(o);
      for (unsigned i = 0; i < k; ++i) {
        const double v = PyFloat_AsDouble(items[i]);
        if (v == -1.0 && PyErr_Occurred()) {
          PyErr_Clear();
          fail("returned " + std::string(name) + "[" + std::to_string(i) + "] of type " +
               Py_TYPE(items[i])->tp_name + ", expected a real number");
        }
        out[i] = v;
      }
    } else {
      const bool is_array = py::isinstance<py::array>(ret);
      const auto a = py::array_t<double, py::array::forcecast>::ensure(ret);
      if (!a || (!is_array && a.ndim() == 0))  // None, a number, an object: not a vector
        fail("returned " + std::string(Py_TYPE(o)->tp_name) + ", expected an array of shape (" +
                   std::to_string(k) + ",)");
      if (a.ndim() != 1 || a.shape(0) != static_cast<py::ssize_t>(k)) {
        std::string shape = "(";
        for (py::ssize_t i = 0; i < a.ndim(); ++i) shape += (i ? ", " : "") + std::to_string(a.shape(i));
        fail("returned an array of shape " + shape + (a.ndim() == 1 ? ",)" : ")") + ", expected (" +
             std::to_string(k) + ",)");
      }
      const auto v = a.unchecked<1>();
      for (unsigned i = 0; i < k; ++i) out[i] = v(i);
    }
    for (unsigned i = 0; i < k; ++i)
      if (!std::isfinite(out[i])) fail("returned " + std::string(name) + "[" + std::to_string(i) + "] = " + num(out[i]) +
                                       "; expected finite values");
  }

  void f(double t, const double* x, const double* u, const double* d, double* dx) const override {
    py::gil_scoped_acquire gil;
    py::object ret;
    try {
      const py::object tt = py::float_(t);
      PyObject* args[4] = {tt.ptr(), arg(0, x, n), arg(1, u, m), arg(2, d, p)};
      ret = py::reinterpret_steal<py::object>(PyObject_Vectorcall(fns->f.ptr(), args, 4, nullptr));
      if (!ret) throw py::error_already_set();
    } catch (py::error_already_set& e) {
      throw CallbackError("callable plant: " + f_call(t, x, u, d) + " raised " + exception_text(e), e);
    }
    read(ret, dx, n, "dx", [&] { return f_call(t, x, u, d); });
  }

  void h(const double* x, double* y) const override {
    if (fns->output.is_none()) {  // y = x[:r], without the GIL
      for (unsigned j = 0; j < r; ++j) y[j] = x[j];
      return;
    }
    py::gil_scoped_acquire gil;
    py::object ret;
    try {
      PyObject* args[1] = {arg(0, x, n)};
      ret = py::reinterpret_steal<py::object>(PyObject_Vectorcall(fns->output.ptr(), args, 1, nullptr));
      if (!ret) throw py::error_already_set();
    } catch (py::error_already_set& e) {
      throw CallbackError("callable plant: output(x = " + values(x, n) + ") raised " + exception_text(e), e);
    }
    read(ret, y, r, "y", [&] { return "output(x = " + values(x, n) + ")"; });
  }

 private:
  mutable PyObject* arrays_[3] = {nullptr, nullptr, nullptr};  // x, u, d; owned references
};

std::string callable_name(const py::object& f) {
  if (py::hasattr(f, "__qualname__")) return py::str(f.attr("__qualname__"));
  return py::repr(f);
}

sim::PlantSpec callable_plant(py::object f, unsigned n, unsigned m, unsigned p, py::object output, unsigned r) {
  if (!PyCallable_Check(f.ptr())) throw py::type_error("callable_plant: f must be callable, got " +
                                                       std::string(Py_TYPE(f.ptr())->tp_name));
  if (!output.is_none() && !PyCallable_Check(output.ptr()))
    throw py::type_error("callable_plant: output must be callable or None, got " +
                         std::string(Py_TYPE(output.ptr())->tp_name));
  if (n < 1) throw py::value_error("callable_plant: n must be >= 1 (states)");
  if (m < 1) throw py::value_error("callable_plant: m must be >= 1 (inputs)");
  if (r < 1) throw py::value_error("callable_plant: r must be >= 1 (outputs)");
  if (output.is_none() && r > n)
    throw py::value_error("callable_plant: y = x[:r] needs r <= n, got r = " + std::to_string(r) + ", n = " +
                          std::to_string(n) + "; give output=");
  std::string description = "a plant given as the Python callable " + callable_name(f) +
                            (output.is_none() ? ", y = x[:" + std::to_string(r) + "]"
                                              : ", y = " + callable_name(output) + "(x)");
  auto model = std::make_shared<PyModel>();
  model->n = n;
  model->m = m;
  model->p = p;
  model->r = r;
  model->fns = share(std::move(f), std::move(output));
  sim::PlantInfo info = sim::dynamic_plant_info(model, "callable", description);
  info.reference = info.description;
  return sim::PlantSpec(std::make_shared<const sim::PlantInfo>(std::move(info)));
}

// ------------------------------------------------------------ equations

sim::PlantSpec equations(std::vector<std::string> states, std::vector<std::string> inputs,
                         std::vector<std::string> dx, std::vector<std::string> y,
                         std::vector<std::string> disturbances,
                         std::vector<std::pair<std::string, double>> parameters, std::string where) {
  sim::EquationSpec e;
  e.where = std::move(where);
  e.states = std::move(states);
  e.inputs = std::move(inputs);
  e.disturbances = std::move(disturbances);
  e.parameters = std::move(parameters);
  e.derivatives = std::move(dx);
  e.outputs = std::move(y);
  return sim::equation_plant(e);  // EquationError -> adrc.EquationError
}

}  // namespace

void bind_plants(py::module_& m) {
  // sim::EquationError is a subclass of adrc.Error like the C++ errors of
  // module.cpp (which may register it itself).
  if (!py::hasattr(m, "EquationError"))
    py::register_exception<sim::EquationError>(m, "EquationError", m.attr("Error"));
  g_sim_error = m.attr("SimError").ptr();  // the module keeps it alive
  py::register_exception_translator(&translate_callback_error);

  m.def("plants", [] {
    py::list out;
    for (const auto& p : sim::plant_registry()) out.append(describe(*p));
    return out;
  });

  m.def("plant_names", [] {
    std::vector<std::string> out;
    for (const auto& p : sim::plant_registry()) out.push_back(p->name);
    return out;
  });

  py::class_<sim::PlantSpec>(m, "PlantSpec")
      .def_static("builtin", &with_parameters, py::arg("name"))
      .def_static("lti", [](const design::PlantModel& truth, const design::Matrix& Bd) {
        design::validate(truth);
        return sim::lti_plant(truth, Bd);
      }, py::arg("truth"), py::arg("Bd"))
      .def("with_parameters", [](const sim::PlantSpec& p, const py::kwargs& kw) {
        sim::PlantSpec out = p;
        set_parameters(out, kw);
        return out;
      })
      .def("design_model", &design_model, py::arg("model") = "", py::arg("x") = py::none(),
           py::arg("u") = py::none(), py::arg("d") = py::none(), py::arg("Bf") = py::none())
      .def("linearize", [](const sim::PlantSpec& p, const std::optional<design::Vector>& x,
                           const std::optional<design::Vector>& u, const std::optional<design::Vector>& d) {
        const design::Linearization lin = linearize(p, x, u, d);
        py::dict out;
        out["A"] = lin.A;
        out["Bu"] = lin.Bu;
        out["Bd"] = lin.Bd;
        out["C"] = lin.C;
        out["f0"] = lin.f0;
        out["error_estimate"] = lin.error_estimate;
        return out;
      }, py::arg("x") = py::none(), py::arg("u") = py::none(), py::arg("d") = py::none())
      .def_property_readonly("name", [](const sim::PlantSpec& p) { return p.plant().name; })
      .def_property_readonly("info", [](const sim::PlantSpec& p) { return describe(p.plant()); })
      .def_property_readonly("parameters", [](const sim::PlantSpec& p) {
        py::dict d;
        for (const sim::Parameter& q : p.plant().parameters) d[py::str(q.name)] = value_of(q, p.values[q.name]);
        return d;
      })
      .def_property_readonly("n", [](const sim::PlantSpec& p) { return p.plant().n(); })
      .def_property_readonly("m", [](const sim::PlantSpec& p) { return p.plant().m(); })
      .def_property_readonly("r", [](const sim::PlantSpec& p) { return p.plant().r(); })
      .def_property_readonly("p", [](const sim::PlantSpec& p) { return p.plant().p(); })
      .def_property_readonly("analytic_model", [](const sim::PlantSpec& p) {
        return static_cast<bool>(p.plant().design_model);
      })
      .def("__repr__", [](const sim::PlantSpec& p) { return "PlantSpec('" + p.plant().name + "')"; });

  // The design model of a builtin: its analytic model, or its linearization at
  // x = 0, u = 0, d = 0 if it has none.
  m.def("plant_model", [](const std::string& name, const py::kwargs& kw) {
    return design_model(with_parameters(name, kw), "", std::nullopt, std::nullopt, std::nullopt, std::nullopt);
  }, py::arg("name"));

  m.def("equations", &equations, py::arg("states"), py::arg("inputs"), py::arg("dx"), py::arg("y"),
        py::arg("disturbances"), py::arg("parameters"), py::arg("where"));

  m.def("callable_plant", &callable_plant, py::arg("f"), py::arg("n"), py::arg("m"), py::arg("p"),
        py::arg("output"), py::arg("r"));
}

}  // namespace adrc::python

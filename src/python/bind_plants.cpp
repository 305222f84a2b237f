// Bindings of the plant registry (sim/plant_registry.hpp): adrc.plants() lists
// every builtin plant's declaration, PlantSpec.builtin(name, **params) picks
// one with its parameters, plant_model(name, **params) gives its design model.
// Nothing here names a plant: a new plant file appears here by itself.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <string>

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

// kwargs -> parameter values: a number, or a choice's string (a bool for false/true).
sim::PlantSpec with_parameters(const std::string& name, const py::kwargs& kw) {
  sim::PlantSpec spec;
  spec.info = sim::find_plant(name);
  spec.values = sim::ParameterValues(&spec.info->parameters);
  for (const auto& item : kw) {
    const std::string k = py::str(item.first);
    const sim::Parameter& p = spec.info->parameter(k);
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
  return spec;
}

}  // namespace

void bind_plants(py::module_& m) {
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
      .def("__repr__", [](const sim::PlantSpec& p) { return "PlantSpec('" + p.plant().name + "')"; });

  // The design model of a builtin: its analytic model, or its linearization at
  // x = 0, u = 0, d = 0 if it has none.
  m.def("plant_model", [](const std::string& name, const py::kwargs& kw) {
    const sim::PlantSpec spec = with_parameters(name, kw);
    const sim::PlantInfo& info = spec.plant();
    if (info.design_model) return info.design_model(spec.values);
    const design::Vector x = design::Vector::Zero(info.n()), u = design::Vector::Zero(info.m()),
                         d = design::Vector::Zero(info.p());
    return sim::linearized_model(sim::linearize_plant(spec, x, u, d));
  }, py::arg("name"));
}

}  // namespace adrc::python

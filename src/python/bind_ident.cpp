// adrc.identify (python/adrc/_identify.py): the data reader and the fit of
// include/adrc/ident/, the result as the JSON of `adrc identify --json` with
// numpy arrays for each experiment's t, u, y and fitted y.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "adrc/design/text.hpp"
#include "adrc/ident/data.hpp"
#include "adrc/ident/error.hpp"
#include "adrc/ident/identify.hpp"
#include "adrc/ident/report.hpp"
#include "adrc/ident/scenario_text.hpp"
#include "bindings.hpp"

namespace adrc::python {
namespace {

using Arrays = std::tuple<std::string, std::vector<double>, std::vector<double>, std::vector<double>>;

py::object to_python(const nlohmann::json& j) {
  return py::module_::import("json").attr("loads")(j.dump());
}

py::array array(const std::vector<double>& v) {
  return take_vector(std::vector<double>(v), {static_cast<py::ssize_t>(v.size())});
}

}  // namespace

void bind_ident(py::module_& m) {
  py::register_exception<ident::DataError>(m, "DataError", m.attr("Error"));
  m.attr("DataError").attr("__module__") = "adrc";
  m.def(
      "read_data_csv",
      [](const std::string& path, const std::string& time, const std::string& input, const std::string& output) {
        ident::DataColumns c;
        c.time = time;
        c.input = input;
        c.output = output;
        std::vector<Arrays> out;
        for (const ident::Experiment& e : ident::load_data_csv(path, c)) out.emplace_back(e.name, e.t, e.u, e.y);
        return out;
      },
      py::arg("path"), py::arg("time"), py::arg("input"), py::arg("output"));
  m.def(
      "identify",
      [](const std::vector<Arrays>& data, const std::string& model, const std::string& validate,
         std::optional<std::vector<double>> initial, bool multi_start, int lags, double omega_c, double omega_o) {
        std::vector<ident::Experiment> experiments;
        for (const auto& [name, t, u, y] : data) {
          if (t.size() != u.size() || t.size() != y.size())
            throw ident::DataError(name + ": t, u and y must have one length, got " + std::to_string(t.size()) + ", " +
                                   std::to_string(u.size()) + ", " + std::to_string(y.size()));
          ident::Experiment e;
          e.name = e.source = name;
          e.input_name = "u";
          e.output_name = "y";
          for (std::size_t k = 0; k < t.size(); ++k) {
            const std::string line = std::to_string(k + 2);
            for (const auto& [v, col] : {std::pair{t[k], "t"}, std::pair{u[k], "u"}, std::pair{y[k], "y"}})
              if (!std::isfinite(v))
                throw ident::DataError(name + ": sample " + std::to_string(k) + ", " + col +
                                       ": expected a finite number, got " + text::precise(v));
            if (k > 0 && !(t[k] > t[k - 1]))
              throw ident::DataError(name + ": sample " + std::to_string(k) + ", t: time " + text::precise(t[k]) +
                                     " is not after " + text::precise(t[k - 1]) + ": expected increasing time");
            e.line.push_back(static_cast<int>(k) + 1);
          }
          if (t.empty()) throw ident::DataError(name + ": no samples");
          e.t = t;
          e.u = u;
          e.y = y;
          experiments.push_back(std::move(e));
        }
        ident::IdentifyOptions o;
        o.model = ident::parse_model(model);
        if (!validate.empty()) o.validation = ident::parse_validation(validate);
        o.initial = initial;
        o.multi_start = multi_start;
        o.lags = lags;
        ident::IdentifyResult r;
        {
          py::gil_scoped_release release;
          r = ident::identify(experiments, o);
        }
        py::dict out = to_python(ident::identify_json(r));
        py::list fits;
        for (const ident::ExperimentFit& f : r.experiments) {
          py::dict d;
          d["t"] = array(f.t);
          d["u"] = array(f.u);
          d["y"] = array(f.y);
          d["yhat"] = array(f.yhat);
          py::array_t<bool> est(static_cast<py::ssize_t>(f.estimation.size()));
          for (std::size_t k = 0; k < f.estimation.size(); ++k) est.mutable_at(static_cast<py::ssize_t>(k)) = f.estimation[k];
          d["estimation"] = est;
          fits.append(d);
        }
        out["arrays"] = fits;
        ident::ScenarioChoices c;
        c.name = "identified_" + ident::model_name(o.model);
        for (char& ch : c.name)
          if (ch == ':') ch = '_';
        c.omega_c = omega_c;
        c.omega_o = omega_o;
        try {
          out["scenario"] = ident::scenario_text(r, c);
        } catch (const std::exception& e) {
          out["scenario"] = py::none();
          out["scenario_error"] = std::string(e.what());
        }
        return out;
      },
      py::arg("data"), py::arg("model"), py::arg("validate"), py::arg("initial"), py::arg("multi_start"),
      py::arg("lags"), py::arg("omega_c"), py::arg("omega_o"));
}

}  // namespace adrc::python

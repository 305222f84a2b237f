// Bindings of the studies layer: the result table (studies/result_table.hpp),
// the study kinds of the registry (report/study_kinds.hpp: each kind's run
// and report, by name), `adrc pareto` (studies/pareto.hpp) and `adrc tune`
// (studies/tune.hpp). The Python layer (python/adrc/_table.py, _study.py,
// _executor.py, _pareto.py, _tune.py) builds the results, numpy columns and
// pandas.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "adrc/studies/pareto.hpp"
#include "adrc/report/pareto_report.hpp"
#include "adrc/studies/shard.hpp"
#include "adrc/report/study_kinds.hpp"
#include "adrc/studies/points.hpp"
#include "adrc/studies/tune.hpp"
#include "adrc/report/tune_report.hpp"
#include "bindings.hpp"

namespace adrc::python {

namespace {

using studies::Column;
using studies::ResultTable;

// A column as a float64 array, or a list of str.
py::object column_values(const Column& c) {
  if (c.kind == Column::Kind::text) return py::cast(c.texts);
  py::array_t<double> a(static_cast<py::ssize_t>(c.numbers.size()));
  std::copy(c.numbers.begin(), c.numbers.end(), a.mutable_data());
  return std::move(a);
}

// The kind's parameters as given (JSON text), checked against its kernel.
studies::StudyArgs study_args(const report::StudyKind& k, const std::string& json) {
  studies::StudyArgs a(nlohmann::json::parse(json));
  studies::check_args(k.kernel, a);
  return a;
}

// The rows of the points [o.first, o.last) of a study. Ctrl-C stops it (run_interruptible).
ResultTable run_study(const std::string& kind, const std::string& text, const std::string& source,
                      const std::string& args, studies::StudyOptions o) {
  const report::StudyKind& k = report::study_kind(kind);
  const studies::StudyArgs a = study_args(k, args);
  return run_interruptible(o, [&](const studies::StudyOptions& so) { return k.kernel.run(text, source, a, so); });
}

// The kind's report of t: (text, JSON text).
py::tuple study_report(const std::string& kind, const ResultTable& t, const std::string& args) {
  const report::StudyKind& k = report::study_kind(kind);
  const studies::StudyArgs a = study_args(k, args);
  report::StudyReport r;
  {
    py::gil_scoped_release release;
    r = k.report(t, a);
  }
  return py::make_tuple(r.text, r.json.dump());
}

// The registry: per kind its name, index, unit, table, what, description,
// failing statuses and parameters (name, type, help, default, report_only).
py::list study_kinds() {
  static const char* const types[] = {"count", "integer", "text", "texts"};
  py::list out;
  for (const report::StudyKind& k : report::study_kinds()) {
    py::list params;
    for (const studies::StudyParameter& p : k.kernel.parameters)
      params.append(py::dict(py::arg("name") = std::string(p.name), py::arg("type") = types[static_cast<int>(p.type)],
                             py::arg("help") = std::string(p.help), py::arg("default") = std::string(p.default_text),
                             py::arg("report_only") = p.report_only));
    py::list failing;
    for (std::string_view f : k.kernel.failing) failing.append(std::string(f));
    out.append(py::dict(py::arg("name") = std::string(k.name()), py::arg("index") = std::string(k.kernel.index),
                        py::arg("unit") = std::string(k.kernel.unit), py::arg("table") = std::string(k.kernel.table),
                        py::arg("what") = std::string(k.kernel.what),
                        py::arg("description") = std::string(k.kernel.description), py::arg("failing") = failing,
                        py::arg("parameters") = params));
  }
  return out;
}

// The front of t as `adrc pareto` computes it: "json" (pareto_report.hpp's
// object, as text: the objectives, the front, the knee, the counts) and the
// rows it lists only as counts. An empty front is the CLI's TableError. The
// GIL is released while it computes.
py::dict pareto(const ResultTable& t, studies::ParetoOptions opt, const std::string& source) {
  studies::ParetoResult r;
  std::string json;
  {
    py::gil_scoped_release release;
    r = studies::pareto_front(t, std::move(opt));
    if (!r.front.empty()) json = report::pareto_json(t, r, source).dump();
  }
  if (r.front.empty()) throw studies::TableError(source + ": no candidate row: " + r.rejection_summary());
  py::list rejected;
  for (const auto& x : r.rejected) {
    const auto& c = x.reason == studies::Rejection::where ? r.where : r.subject_to;
    const bool by_comparison = x.reason == studies::Rejection::where || x.reason == studies::Rejection::subject_to;
    rejected.append(py::make_tuple(x.row, studies::rejection_text(x.reason),
                                   by_comparison ? py::cast(c.items.at(x.comparison).source) : py::none()));
  }
  return py::dict(py::arg("json") = json, py::arg("candidates") = r.candidates, py::arg("dominated") = r.dominated,
                  py::arg("rejected") = rejected);
}

// `adrc tune`: "json"
// (tune_report.hpp's object, as text), and what it does not hold: the best
// row and the history as ResultTables, the tuned TOML, the objective (JSON
// spells infinities as text). The GIL is released while it runs (no Ctrl-C:
// tune has no cancel hook).
py::dict tune(const std::string& text, const std::string& source, const studies::TuneOptions& o) {
  studies::TuneResult r;
  std::string json;
  {
    py::gil_scoped_release release;
    r = studies::tune(text, source, o);
    json = report::tune_json(o, r).dump();
  }
  return py::dict(py::arg("json") = json, py::arg("objective") = r.objective, py::arg("row") = std::move(r.row),
                  py::arg("tuned_toml") = r.tuned_toml, py::arg("history") = std::move(r.history));
}

}  // namespace

void bind_studies(py::module_& m) {
  py::register_exception<studies::TableError>(m, "TableError", m.attr("Error"));
  m.attr("TableError").attr("__module__") = "adrc";
  py::class_<ResultTable>(m, "ResultTable")
      .def_property_readonly("rows", &ResultTable::rows)
      .def_property_readonly("names",
                             [](const ResultTable& t) {
                               std::vector<std::string> n;
                               for (const Column& c : t.all()) n.push_back(c.name);
                               return n;
                             })
      .def("column", [](const ResultTable& t, const std::string& name) { return column_values(t.at(name)); })
      .def("is_text", [](const ResultTable& t, const std::string& name) { return t.at(name).kind == Column::Kind::text; })
      .def_property_readonly("meta", [](const ResultTable& t) { return t.meta.dump(); })
      .def("select", &ResultTable::select, py::arg("rows"))
      .def("to_csv", &studies::to_csv)
      .def("to_json", [](const ResultTable& t) { return studies::to_json(t).dump(2) + "\n"; })
      .def("failures", [](const ResultTable& t) {
        py::list out;
        for (const auto& f : studies::failures(t)) out.append(py::make_tuple(f.status, f.rows, f.first_reason));
        return out;
      });
  m.def("read_table", &studies::read_table, py::arg("text"), py::arg("source") = "<string>");
  m.def("parse_vary", [](const std::string& s) {
    const scenario::SweepAxis a = scenario::parse_vary(s);
    return py::make_tuple(a.key, a.values, a.spec);
  });
  m.def("study_kinds", &study_kinds, "The study kinds of the registry (include/adrc/report/study_kinds.hpp)");
  m.def("run_study", &run_study, py::arg("kind"), py::arg("text"), py::arg("source"), py::arg("args"),
        py::arg("options"));
  m.def("study_report", &study_report, py::arg("kind"), py::arg("table"), py::arg("args"));
  m.def("pareto", &pareto, py::arg("table"), py::arg("options"), py::arg("source"));
  m.def("tune", &tune, py::arg("text"), py::arg("source"), py::arg("options"));
  // The tables of a sweep's shards (any order) as the whole run's table
  // (studies/shard.hpp): python/adrc/_executor.py merges its chunks with it.
  m.def(
      "merge_tables",
      [](const std::vector<ResultTable>& tables, const std::vector<std::string>& sources, std::size_t points) {
        py::gil_scoped_release release;
        return studies::merge_tables(tables, sources, points);
      },
      py::arg("tables"), py::arg("sources"), py::arg("points") = 0);
}

}  // namespace adrc::python

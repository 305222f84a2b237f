// Internal to the Python extension adrc._adrc: the pieces shared by its
// translation units. The bindings are a thin layer over the C++ library;
// argument normalization (1-D/2-D shapes, dtypes) and most numpydoc
// docstrings live in python/adrc/ (one module per topic).
#pragma once

#include <pybind11/pybind11.h>

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "adrc/scenario/option_names.hpp"
#include "adrc/sim/options.hpp"
#include "adrc/studies/options.hpp"
#include "adrc/studies/result_table.hpp"

namespace adrc::python {

namespace py = pybind11;

void bind_options(py::module_& m);  // the option structs as classes (bind_options.cpp), first
void bind_design(py::module_& m);
void bind_sim(py::module_& m);
void bind_controller(py::module_& m);  // adrc.Controller (bind_controller.cpp)
void bind_plants(py::module_& m);  // before bind_sim: Scenario.true_plant returns a PlantSpec
void bind_analysis(py::module_& m);  // adrc.StateSpace, margins, analyze (bind_analysis.cpp)
void bind_studies(py::module_& m);   // adrc.sweep, the result table (bind_studies.cpp)
void bind_robust(py::module_& m);    // adrc.robust, the worst case (bind_robust.cpp)
void bind_ident(py::module_& m);     // adrc.identify, adrc.DataError (bind_ident.cpp)

// Runs a study with o's progress checking Python's signals (on the calling
// thread, with the GIL), so that Ctrl-C stops it: the KeyboardInterrupt is
// rethrown. The GIL is released while it runs.
studies::ResultTable run_interruptible(studies::StudyOptions& o,
                                       const std::function<studies::ResultTable(const studies::StudyOptions&)>& run);

// A numpy array that owns `v` (moved, no copy), with the given shape.
py::array take_vector(std::vector<double>&& v, const std::vector<py::ssize_t>& shape);

// sim::Result as a dict of numpy arrays and numbers (python/adrc/_result.py
// turns it into adrc.Result). The vectors are moved out of r.
py::dict result_to_dict(sim::Result&& r);

// The metric table as a list of dicts (python/adrc/_result.py reads it).
py::list metric_table();
py::list loop_output_table();

// Throws py::value_error listing the accepted names.
[[noreturn]] void bad_choice(const std::string& what, const std::string& got, const std::string& accepted);

// The value an option table (scenario/option_names.hpp) spells s, or bad_choice.
template <class E, std::size_t N>
E option_from(const scenario::OptionName<E> (&table)[N], const std::string& what, const std::string& s) {
  if (const auto v = scenario::parse_option(table, s)) return *v;
  bad_choice(what, s, scenario::option_list(table, '\''));
}

}  // namespace adrc::python

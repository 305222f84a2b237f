// Scenario files (TOML): a plant, LQ weights, observer, one or several Gamma,
// input limits and the sample time. The schema is in docs/scenarios.md. Every
// key is checked: an unknown or missing key, a wrong type or shape, or a bad
// value throws ScenarioError naming the file, the key, the value and what was
// expected.
//
// Two stages. parse_scenario checks the schema and everything local to one
// value: types, shapes against the plant's n, m, q, r, finiteness, enums,
// Ts > 0, u_min < u_max, Gamma >= 0 (with the line of the offending key).
// design_case runs the design layer, which checks the properties of the whole
// (Assumptions 1-2, Q >= 0, R > 0, a stable observer); its DesignError comes
// back as ScenarioError prefixed with the file and the Gamma case's name.
#pragma once

#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "adrc/design/design.hpp"
#include "adrc/design/paper_plants.hpp"
#include "adrc/sim/options.hpp"
#include "adrc/sim/plant_registry.hpp"
#include "adrc/sim/signal.hpp"

namespace adrc::scenario {

class ScenarioError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

struct GammaCase {
  std::string name;     // e.g. "conventional", "diag(1,10)" (Table 1 row names)
  design::Matrix Gamma; // n x n
};

// One disturbance case of [simulation] (a column of the paper's Table 1):
// d(t) per disturbance input of the true plant.
struct DisturbanceCase {
  std::string name;               // e.g. "sin", "pulse"
  std::vector<sim::Signal> d;     // one signal per channel
};

// [simulation]: the true plant and how to run it (docs/scenarios.md).
// options.disturbance is empty; each disturbance case supplies it.
struct SimulationSpec {
  sim::PlantSpec plant;
  sim::SimOptions options;
  std::vector<DisturbanceCase> disturbances;  // at least one
  std::string switch_case;  // [simulation.transfer] switch_to: the Gamma case switched to, or empty
};

// [reference]: published values to compare against, keyed
// metric -> disturbance case -> Gamma case, e.g. iae.sin["diag(1,10)"].
// Metrics: the names of the metric table (sim/metrics.hpp), of output/input 0.
struct Reference {
  std::string source;   // e.g. "Kang, Paek & Rim (2022), Table 1"
  std::string table;    // e.g. "table1"
  std::map<std::string, std::map<std::string, std::map<std::string, double>>> values;
  // metric names whose published values are approximate (read off a figure)
  std::vector<std::string> approximate;
};

// Where the design model spec.plant came from ([plant] model).
struct ModelOrigin {
  enum class Kind { matrices, analytic, linearized } kind = Kind::matrices;
  // linearized: the operating point (x*, u*, d*), f(x*, u*, d*) and the
  // Jacobians' estimated absolute error (design/linearize.hpp).
  design::Vector x, u, d, f0;
  double error_estimate = 0;
};

struct Scenario {
  std::string name;
  std::string description;
  std::string source;         // file name, for messages
  std::string builtin;        // a registered plant's name ([plant] builtin), or "" for matrices
  sim::PlantSpec plant;       // [plant]: the plant and its [plant.parameters]
  ModelOrigin model;          // how spec.plant was obtained from it
  design::DesignSpec spec;    // spec.Gamma is unset; see cases
  std::vector<GammaCase> cases;
  std::optional<SimulationSpec> simulation;
  Reference reference;        // empty values if absent
};

// The metric names [reference] accepts, in the metric table's order
// (sim/metrics.hpp; all but the settling flags).
const std::vector<std::string>& metric_names();
// The value of a named metric for output/input 0; throws std::invalid_argument
// listing the metrics for an unknown name.
double metric_value(const sim::Metrics& m, const std::string& name);

Scenario parse_scenario(std::string_view toml_text, const std::string& source = "<string>");
// source = path as given; a missing or unreadable file is a ScenarioError.
Scenario load_scenario(const std::string& path);

// The design for one case: spec with Gamma = case.Gamma. Design errors are
// rethrown as ScenarioError prefixed with the source and the case's name.
design::Design design_case(const Scenario& s, const GammaCase& c);

// design_case for every case, in the file's order (result i is s.cases[i]).
std::vector<design::Design> design_all(const Scenario& s);

// The case called `name`; an empty name selects the only case and is an
// error when the scenario has several (the message lists them).
const GammaCase& find_case(const Scenario& s, const std::string& name);

// s with only the named Gamma and disturbance cases, in the order named (an
// empty list keeps them all); an unknown name is a ScenarioError listing the
// scenario's cases.
Scenario select_cases(const Scenario& s, const std::vector<std::string>& gamma,
                      const std::vector<std::string>& disturbance);

// The options of one run: [simulation]'s, under disturbance case k (an index
// into SimulationSpec::disturbances). A ScenarioError without [simulation].
sim::SimOptions simulation_options(const Scenario& s, std::size_t disturbance);

}  // namespace adrc::scenario

// The plant registry: every plant the toolkit can simulate declares itself
// once, as a PlantInfo: its name, parameters (name, unit, default, valid
// range), its state, input, output, disturbance and measured-state channels,
// its dynamics and, optionally, its analytic design model. Scenario parsing,
// the simulator's dispatch, the Python binding, the error messages and the
// table in docs/scenarios.md all read these declarations.
//
// A builtin plant is one file in src/sim/plants/ (docs/plants.md):
//
//   ADRC_REGISTER_PLANT(my_plant) {
//     PlantInfo info;
//     info.name = "my_plant";
//     ...
//     return declare<MyPlant>(std::move(info), make_my_plant);
//   }
//
// CMake lists the files of src/sim/plants/ and generates the registry from
// them, so nothing else is edited. Plants given at run time (LTI matrices,
// equations) build a PlantInfo the same way and are not registered.
#pragma once

#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "adrc/design/augment.hpp"
#include "adrc/design/design.hpp"
#include "adrc/sim/options.hpp"

namespace adrc::sim {

// One parameter. A numeric parameter takes values in [min, max] (an open end
// with min_open/max_open); a choice parameter (choices non-empty) is written
// as one of the strings, and its value is the index.
struct Parameter {
  std::string name;
  std::string unit;         // SI, "" if dimensionless
  std::string description;
  double value = 0;         // the default
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false, max_open = false;
  std::vector<std::string> choices;
  // A parameter the plant derives in prepare() unless it is given (e.g. the
  // IWP's k_t from the speed-loop bandwidth); value is the default's result.
  bool derived = false;

  Parameter() = default;
  // A number in [min, max]; min_open: (min, max].
  Parameter(std::string name_, std::string unit_, std::string description_, double value_,
            double min_ = -std::numeric_limits<double>::infinity(),
            double max_ = std::numeric_limits<double>::infinity(), bool min_open_ = false, bool max_open_ = false)
      : name(std::move(name_)), unit(std::move(unit_)), description(std::move(description_)), value(value_),
        min(min_), max(max_), min_open(min_open_), max_open(max_open_) {}
  // One of choices; the default is choices[index].
  static Parameter choice(std::string name_, std::string description_, std::vector<std::string> choices_,
                          unsigned index = 0) {
    Parameter p(std::move(name_), "", std::move(description_), index);
    p.choices = std::move(choices_);
    return p;
  }

  bool is_choice() const { return !choices.empty(); }
  bool admits(double v) const;           // finite and in range, or a valid index
  std::string range_text() const;       // e.g. "[0, inf)", "(0, 1]", "one of \"a\", \"b\""
};

// A named channel (state, input, output, disturbance or measured state).
struct Channel {
  std::string name;
  std::string unit;
  std::string description;
};

// Parameter values in declaration order, looked up by name at set-up time.
// It points into its PlantInfo's parameters: keep the PlantInfo alive (PlantSpec does).
class ParameterValues {
 public:
  ParameterValues() = default;
  explicit ParameterValues(const std::vector<Parameter>* decl);
  double operator[](std::string_view name) const;  // throws std::out_of_range naming it
  void set(std::string_view name, double v);
  bool given(std::string_view name) const;          // set() explicitly, not the default
  void clear_given(std::string_view name);          // a derived value set by prepare()
  const std::vector<double>& values() const { return v_; }
  const std::vector<Parameter>& declaration() const { return *decl_; }

 private:
  std::size_t index(std::string_view name) const;
  const std::vector<Parameter>* decl_ = nullptr;
  std::vector<double> v_;
  std::vector<bool> given_;
};

struct PlantInfo {
  std::string name;         // the scenario's builtin = "..."
  std::string description;  // one line
  std::string reference;    // where the model comes from (paper equation, textbook)
  std::vector<Parameter> parameters;
  std::vector<Channel> states, inputs, outputs, disturbances, measured;

  // Checks and completes the values (derived parameters, cross-parameter
  // rules); throws std::invalid_argument naming the parameter and the value.
  std::function<void(ParameterValues&)> prepare;
  // The closed loop under a design: the simulator instantiated for this plant.
  std::function<Result(const ParameterValues&, const design::Design&, const SimOptions&)> simulate;
  // The same dynamics at run time size, for linearization:
  // dx = f(t, x, u, d) (sizes n, m, p -> n) and y = h(x) (n -> r).
  std::function<void(const ParameterValues&, double t, const double* x, const double* u, const double* d,
                     double* dx)>
      f;
  std::function<void(const ParameterValues&, const double* x, double* y)> h;
  // x_m = measured_state(x) (n -> nm); empty: x itself (nm = n).
  std::function<void(const ParameterValues&, const double* x, double* xm)> measured_state;
  // The analytic design model (A, B_u, B_f, C), if the plant has one.
  std::function<design::PlantModel(const ParameterValues&)> design_model;

  unsigned n() const { return static_cast<unsigned>(states.size()); }
  unsigned m() const { return static_cast<unsigned>(inputs.size()); }
  unsigned r() const { return static_cast<unsigned>(outputs.size()); }
  unsigned p() const { return static_cast<unsigned>(disturbances.size()); }
  unsigned nm() const { return static_cast<unsigned>(measured.size()); }

  // The defaults, prepared.
  ParameterValues defaults() const;
  // Throws std::invalid_argument naming the plant and listing its parameters.
  const Parameter& parameter(std::string_view name) const;
};

// The builtin plants, sorted by name.
const std::vector<std::shared_ptr<const PlantInfo>>& plant_registry();
// Throws std::invalid_argument listing the builtin names.
std::shared_ptr<const PlantInfo> find_plant(std::string_view name);
// "case_study", "dc_motor", ... as a quoted, comma-separated list.
std::string plant_names();

// A plant chosen at run time: its declaration and its parameter values.
struct PlantSpec {
  std::shared_ptr<const PlantInfo> info;
  ParameterValues values;

  PlantSpec() = default;
  explicit PlantSpec(std::shared_ptr<const PlantInfo> i);  // the defaults, prepared
  const PlantInfo& plant() const { return *info; }
};

// A PlantSpec for a builtin with its defaults.
PlantSpec builtin_plant(std::string_view name);

}  // namespace adrc::sim

// Registration, at global scope in src/sim/plants/<ident>.cpp: defines the
// function that returns the plant's PlantInfo; the registry generated from the
// folder's file names calls it once.
#define ADRC_REGISTER_PLANT(ident)                              \
  namespace adrc::sim {                                         \
  PlantInfo adrc_declare_plant_##ident();                       \
  }                                                             \
  ::adrc::sim::PlantInfo adrc::sim::adrc_declare_plant_##ident()

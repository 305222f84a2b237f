// Every option that the scenario files, the bindings and the web page spell as
// a string, with its enum: one table per option. The parsers, the reports,
// the bindings and the web facade read these; an option's spelling is
// written here only.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "adrc/core/gains.hpp"
#include "adrc/design/c2d.hpp"
#include "adrc/design/design.hpp"
#include "adrc/design/eso_c2d.hpp"
#include "adrc/scenario/uncertainty_spec.hpp"
#include "adrc/sim/options.hpp"

namespace adrc::scenario {

template <class E>
struct OptionName {
  std::string_view name;  // as written in a scenario, a keyword or a request
  E value;
  std::string_view description;  // for prose (a generated header's comment)
};

// [sampling] discretization: the ESO's c2d (eq. 4; design/eso_c2d.hpp).
inline constexpr OptionName<design::EsoDiscretization> kEsoDiscretizations[] = {
    {"euler", design::EsoDiscretization::euler, "forward Euler"},
    {"zoh", design::EsoDiscretization::zoh, "zoh"},
    {"matched", design::EsoDiscretization::matched, "matched"},
};
// [sampling] form: where the measurement enters the discrete ESO.
inline constexpr OptionName<core::EsoForm> kEsoForms[] = {
    {"predictor", core::EsoForm::predictor, "predictor"},
    {"current", core::EsoForm::current, "current"},
};
// c2d(..., method): a plant's discretization.
inline constexpr OptionName<design::C2dMethod> kC2dMethods[] = {
    {"zoh", design::C2dMethod::zoh, "zoh"},
    {"euler", design::C2dMethod::euler, "forward Euler"},
};
// [simulation] integrator.
inline constexpr OptionName<sim::Integrator> kIntegrators[] = {
    {"rk4", sim::Integrator::rk4, "classic Runge-Kutta, fixed step h"},
    {"dopri5", sim::Integrator::dopri5, "Dormand-Prince 5(4), error-controlled"},
};
// [simulation] controller.
inline constexpr OptionName<sim::ControllerMode> kControllerModes[] = {
    {"auto", sim::ControllerMode::automatic, "sampled if the design has Ts, else continuous"},
    {"continuous", sim::ControllerMode::continuous, "continuous"},
    {"sampled", sim::ControllerMode::sampled, "sampled"},
};
// [compensator] acts_on: what Gamma multiplies (eq. 7, or eq. 23's measured state).
inline constexpr OptionName<design::ActsOn> kActsOn[] = {
    {"estimate", design::ActsOn::estimate, "the ESO's estimate"},
    {"measured", design::ActsOn::measured, "the measured state"},
};
// [uncertainty] method.
inline constexpr OptionName<UncertaintySpec::Method> kSamplingMethods[] = {
    {"random", UncertaintySpec::Method::random, "pseudo-random"},
    {"lhs", UncertaintySpec::Method::lhs, "Latin hypercube"},
    {"sobol", UncertaintySpec::Method::sobol, "Sobol sequence"},
};

// The entry of a value (every enum value has one).
template <class E, std::size_t N>
constexpr const OptionName<E>& option_of(const OptionName<E> (&table)[N], E v) {
  for (const OptionName<E>& o : table)
    if (o.value == v) return o;
  return table[0];
}
template <class E, std::size_t N>
constexpr std::string_view option_name(const OptionName<E> (&table)[N], E v) {
  return option_of(table, v).name;
}

// The value spelled s, if any.
template <class E, std::size_t N>
constexpr std::optional<E> parse_option(const OptionName<E> (&table)[N], std::string_view s) {
  for (const OptionName<E>& o : table)
    if (o.name == s) return o.value;
  return std::nullopt;
}

// The spellings for a message: "\"euler\", \"zoh\", \"matched\"" (quote '"'),
// or with another quote character.
template <class E, std::size_t N>
std::string option_list(const OptionName<E> (&table)[N], char quote = '"') {
  std::string out;
  for (const OptionName<E>& o : table) {
    if (!out.empty()) out += ", ";
    out += quote;
    out += o.name;
    out += quote;
  }
  return out;
}

}  // namespace adrc::scenario

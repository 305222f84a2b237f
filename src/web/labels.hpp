// What the web tuner shows of a scenario's numbers and signals: each control's
// label in the paper's notation (1-based indices: Γ₂₂, Q₁₂, R₁₁, λ₁, ω_o, Ts),
// its unit and description (the plant registry's, sim/plant_registry.hpp, for
// plant parameters and channels; the schema's, docs/scenarios.md, for the rest),
// the matrices whose entries the library checks together (Q, R, Γ), and the
// units of the traces. The facade's controls() adds them to its reply
// (facade.hpp); nothing here changes a number.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <toml++/toml.h>

#include "adrc/scenario/scenario.hpp"

namespace adrc::web {

using json = nlohmann::ordered_json;

// The fields the page shows of one control (path, group as controls() gives
// them): "label", "unit" ("" when none; "[y]", "[u]", "[d]" for the unit of
// the plant's output, input or disturbance when the plant gives none),
// "description", and where they apply "case" (the Γ or disturbance case)
// and "matrix": {"name", "row", "col"} (0-based; name: the path without the
// entry's indices).
json describe_control(const scenario::Scenario& s, const toml::table& doc, const std::string& path,
                      const std::string& group);

// Merges each pair of controls (i, j), (j, i) of a matrix the library
// requires symmetric (Q, R) into one control with "paths": [both], when the
// file gives them the same value: a change sets both entries.
json pair_symmetric(json controls);

// The matrices the controls' entries belong to that the library checks as a
// whole: [{"name", "symbol", "requires": "psd" | "pd" | "psd_symmetric_part",
// "symmetric": bool, "value": [[...]] (the file's)}]. paths: every numeric path.
json constrained_matrices(const json& controls, const std::vector<std::string>& paths, const std::string& text,
                          const std::string& source);

// The units of the traces: {"y", "u", "d", "ehat"}, each {"name", "unit",
// "placeholder" (what to say when unit is "": e.g. "units of y")}: output 0,
// input 0 and disturbance 0 of the simulated plant, and the ESO's state n + 1.
json trace_units(const scenario::Scenario& s);

// The disturbance cases that never let the error settle: a sine or noise
// term of nonzero amplitude keeps e moving to the end of the run.
json persistent_disturbances(const scenario::Scenario& s);

}  // namespace adrc::web

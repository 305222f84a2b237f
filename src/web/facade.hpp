// The web tuner's facade: the library behind a few functions of
// JSON text in and JSON text out, the same kind of thin layer as src/python/.
// The WebAssembly module (bind.cpp) exports them to the page's Web Worker
// (web/worker.js); the native twin adrc_web_eval (eval_main.cpp) runs the same
// functions on the same requests, so the tests can compare the two builds.
//
// Every request is an object with the scenario's TOML "text", its "source"
// (the name messages start with) and optional "set": [[path, value], ...],
// numbers of the scenario replaced by scenario::set_numeric (scenario_paths.hpp)
// before it is parsed, and "set_text": [[path, string], ...], strings replaced
// by scenario::set_string (the discretization, the integrator). Every reply is an object with "ok": true, or "ok":
// false with "error" (the message the CLI prints after "adrc: error: ") and
// "stage" (request, scenario, design, simulation, analysis, header, table). No
// function throws; numbers that are not finite are written as null.
#pragma once

#include <string>

namespace adrc::web {

// The scenario's numbers that the page offers as controls:
//   {"ok", "name", "description", "cases": [Gamma case names],
//    "disturbances": [names], "sampled": bool,
//    "controls": [{"path", "value" (a number, or "inf" / "-inf"), "group",
//                  "label", "unit", "description", ["case"], ["matrix"], ["paths"]}],
//    "matrices": [...], "units": {"y", "u", "d", "ehat"}, "persistent": [names],
//    "choices": [{"path", "value", "options": [...]}]}  (the string settings the file has)
// group: gamma (only the entries that act: row i of Gamma acts when column i
// of (B_u'B_u)^-1 B_u' is not zero, eq. 7), observer, lq, sampling, limits,
// plant, disturbance, reference, simulation. label (the paper's notation,
// 1-based: "Γ₂₂", "Q₁₂ = Q₂₁"), unit, description, case, matrix: labels.hpp;
// "paths": a symmetric pair of Q or R, one control setting both entries (its
// "path" is the first). "matrices": Q, R and each case's Γ, the file's values
// and what the library requires of them (labels.hpp, constrained_matrices).
// "units": of the traces (trace_units); "persistent": the disturbance cases
// under which the error never settles (a sine or noise term).
std::string controls(const std::string& request_json);

// The scenario designed, simulated and analysed:
//   {"ok", "resolved" (the TOML text with "set" applied: what `adrc design`
//    reads back), "design" (`adrc design --json`), "metrics" (`adrc run
//    --json`; absent without [simulation]), "analysis" (`adrc analyze --json`,
//    or "analysis_error"), "loops": [{"case", "kind", "columns": {name: [...]}}]
//    (the Bode data of `adrc analyze --out`: w, |L| and phase, of the loop that
//    runs, or of both kinds with "loops": "all"), "traces": [{"Gamma",
//    "disturbance", "t", "y", "e", "u", "dhat", "d", "saturated"}] (output 0,
//    input 0, the first disturbance estimate and disturbance input 0 of the
//    simulated plant as applied (sim::Trace::d; empty without one), at most
//    "points" rows, default 1500), "warnings": [...]}
// Optional request keys: "cases" (these Gamma cases only, by name),
// "disturbance" (simulate that disturbance case only), "points",
// "simulate" (default true), "analyze" (default true).
std::string evaluate(const std::string& request_json);

// `adrc design --emit-header` of one case: {"ok", "header", "file_name"}.
// Optional: "case" (the Gamma case's name), "double" (bool), "fixed_point" (bool).
std::string emit_header(const std::string& request_json);

// A result table of `adrc sweep` (CSV or JSON), read by the studies library's
// reader (studies::read_table, result_table.hpp): the request {"text",
// "source"} (the name messages start with), the reply the table as the
// sweep's JSON writes it: {"ok", "meta", "columns": [{"name", "kind": "number"
// | "text"}], "rows": [{name: value}]}, a number cell a number, null when
// missing, "inf" / "-inf"; a text cell a string. A table the reader refuses
// is stage "table" with the reader's message (what `adrc merge` prints).
std::string read_table(const std::string& request_json);

// The descriptor tables the page builds its columns from:
//   {"ok", "version", "metrics": [{"name", "label", "unit", "description",
//    "of": "output" | "input" | "run", "format": "sci" | "seconds" |
//    "percent" | "flag"}]}  (sim::kMetrics, in its order: the keys of
//    evaluate's "metrics" cases; "of" says whether the value is an array per
//    output, per input, or one number)
//   "loop_outputs": [{"name", "label", "unit", "description", "of": "loop" |
//    "input", "better": "lower" | "higher" | "magnitude" | "none",
//    "sampled_only"}]}  (design::kLoopOutputs: the keys of evaluate's
//    "analysis", input_margins[i] holding the "input" ones)
std::string describe();

// The library's version ("0.1.0").
std::string version();

}  // namespace adrc::web

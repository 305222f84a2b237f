// Shared helpers of the io tests: the shipped scenarios' paths, a small valid
// scenario to break one piece at a time, and catchers for ScenarioError.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "adrc/scenario/scenario.hpp"

namespace adrc::scenario::test {

inline std::string shipped(const std::string& name) { return std::string(ADRC_SOURCE_DIR) + "/scenarios/" + name; }

// A valid scenario with the case study's matrices written out; each test
// replaces one part. Line numbers: name is line 1, [plant] line 2, A line 3.
struct Toml {
  std::string head = "name = \"t\"\n";
  std::string plant =
      "[plant]\n"
      "A = [[0, 1], [0.025, 0.025]]\n"
      "B_u = [[0], [10]]\n"
      "B_f = [[0], [1]]\n"
      "C = [[1, 0]]\n";
  std::string lq = "[lq]\nQ = [[20, 0], [0, 1]]\nR = [[100]]\n";
  std::string observer = "[observer]\npoles = [-400, -400, -400]\n";
  std::string compensator =
      "[compensator]\n"
      "[[compensator.Gamma]]\n"
      "name = \"g\"\n"
      "value = [[1, 0], [0, 10]]\n";
  std::string extra;
  std::string str() const { return head + plant + lq + observer + compensator + extra; }
};

// The message of the ScenarioError f() throws; a test failure if none.
template <typename F>
std::string error_of(F f) {
  try {
    f();
  } catch (const ScenarioError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected a ScenarioError";
  return "";
}

// The message of the ScenarioError parse_scenario throws; a test failure if none.
inline std::string parse_error(const std::string& text) {
  try {
    parse_scenario(text, "bad.toml");
  } catch (const ScenarioError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected a ScenarioError from parse_scenario for:\n" << text;
  return "";
}

// The scenario must parse; the message of the ScenarioError design_all throws.
inline std::string design_error(const std::string& text) {
  Scenario s;
  try {
    s = parse_scenario(text, "bad.toml");
  } catch (const ScenarioError& e) {
    ADD_FAILURE() << "expected the scenario to parse, got: " << e.what();
    return "";
  }
  try {
    design_all(s);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected a ScenarioError from design_all for:\n" << text;
  return "";
}

}  // namespace adrc::scenario::test

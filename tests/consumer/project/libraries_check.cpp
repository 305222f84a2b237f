// The upper libraries from outside the project (an installed tree, the .deb):
// the paper's case study as adrc::report compiles it in, read by
// adrc::scenario and designed by adrc::design, against the gain the paper
// prints; and an equation plant of adrc::sim (muparser) against its formula.
#include <cmath>
#include <cstdio>
#include <string>

#include "adrc/report/paper_scenarios.hpp"
#include "adrc/scenario/scenario.hpp"
#include "adrc/sim/equations.hpp"
#include "adrc/sim/simulate.hpp"
#include "adrc/studies/result_table.hpp"  // includes nlohmann/json.hpp, as the report headers do

namespace {
int failures = 0;
void expect(bool ok, const std::string& what) {
  if (!ok) {
    std::printf("FAIL %s\n", what.c_str());
    ++failures;
  }
}
}  // namespace

int main() {
  using namespace adrc;
  // Kang, Paek & Rim (2022), the case study: K_LQ = [0.449, 0.318] for
  // Q = diag(20, 1), R = 100, printed truncated to three decimals, so each
  // gain lies in [printed, printed + 0.001).
  const report::EmbeddedScenario* cs = nullptr;
  for (const auto& s : report::paper_scenarios())
    if (s.name == "paper_case_study") cs = &s;
  expect(cs != nullptr, "report::paper_scenarios() has no paper_case_study");
  if (cs) {
    const scenario::Scenario s = scenario::parse_scenario(cs->text, cs->name);
    const auto designs = scenario::design_all(s);
    expect(!designs.empty(), "design_all gave no design");
    const double paper[2] = {0.449, 0.318};
    for (const auto& d : designs)
      for (int j = 0; j < 2; ++j)
        expect(d.lq.K(0, j) >= paper[j] && d.lq.K(0, j) < paper[j] + 1e-3,
               "K_LQ(0," + std::to_string(j) + ") = " + std::to_string(d.lq.K(0, j)) + ", the paper prints " +
                   std::to_string(paper[j]) + " (truncated)");
  }

  // dx = -a sin(x) + u with a = 2 at x = pi/6, u = 3: -2 * 0.5 + 3 = 2. One
  // sin and two roundings: 1e-12.
  sim::EquationSpec eq;
  eq.where = "[consumer]";
  eq.states = {"x"};
  eq.inputs = {"u"};
  eq.parameters = {{"a", 2.0}};
  eq.derivatives = {"-a*sin(x) + u"};
  eq.outputs = {"x"};
  const sim::EquationSystem sys(eq);
  const double x = std::acos(-1.0) / 6, u = 3;
  double dx = 0;
  sys.derivative(0.0, &x, &u, nullptr, &dx);
  expect(std::fabs(dx - 2.0) <= 1e-12, "equation plant: dx = " + std::to_string(dx) + ", expected 2");

  std::printf("libraries_check: %s\n", failures ? "FAILED" : "ok (the paper's K_LQ, an equation plant)");
  return failures ? 1 : 0;
}

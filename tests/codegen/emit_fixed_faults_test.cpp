// `adrc design --emit-header --fixed-point`: a measurement outside the
// header's ranges is a range fault that holds the output and the state (the
// header compiled by emit_fixed_test_util.hpp's checker), and the emitter's
// refusals of ranges, designs and limits it cannot bound.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "adrc/core/controller.hpp"
#include "adrc/codegen/emit_fixed_header.hpp"
#include "adrc/scenario/scenario.hpp"
#include "../scenario/scenario_test_util.hpp"
#include "emit_fixed_test_util.hpp"

namespace adrc::codegen {
namespace {

using namespace fixed_test;
using scenario::test::shipped;
using ::testing::HasSubstr;

TEST(EmitFixedHeader, RangeFaultHoldsTheOutput) {
  const scenario::Scenario s = scenario::load_scenario(shipped("embedded_case_study.toml"));
  const design::Design d = scenario::design_case(s, scenario::find_case(s, ""));
  const Compiled c = compile("fault", emit_fixed_header(s, scenario::find_case(s, ""), d, ranges({-2}, {2})), false);
  if (!c.ok) return;
  const Info in = info(c, 2, false);
  const long long two = 1LL << in.qy[0];
  // e = 0, held u = 3 (raw), y = 2 (edge: valid), 2 + 1 ulp, -2 - 1 ulp, NaN (from_real: int32 minimum).
  std::ostringstream input;
  input << "step\n";
  for (long long y : {2 * two, 2 * two + 1, -2 * two - 1, -2147483648LL}) input << "0 0 0 3 " << y << " 0 0\n";
  std::istringstream out(run(c, input.str(), "fault"));
  double zero;
  out >> zero;
  int st;
  long long e[3], u;
  out >> st >> e[0] >> e[1] >> e[2] >> u;
  EXPECT_EQ(st & core::kInputFault, 0);
  EXPECT_NE(u, 3);
  for (int k = 0; k < 3; ++k) {
    out >> st >> e[0] >> e[1] >> e[2] >> u;
    ASSERT_TRUE(static_cast<bool>(out));
    EXPECT_EQ(st, core::kInputFault) << k;
    EXPECT_EQ(u, 3) << "the held output";
    EXPECT_EQ(e[0], 0);
    EXPECT_EQ(e[2], 0) << "the state is untouched";
  }
}

std::string refusal(const scenario::Scenario& s, const HeaderOptions& o) {
  try {
    emit_fixed_header(s, s.cases.at(0), scenario::design_case(s, s.cases.at(0)), o);
  } catch (const scenario::ScenarioError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected a ScenarioError";
  return "";
}

TEST(EmitFixedHeader, Refusals) {
  scenario::Scenario s = scenario::load_scenario(shipped("embedded_case_study.toml"));
  EXPECT_THAT(refusal(s, {}), HasSubstr("--y-min has 0 and --y-max has 0 values; expected 1 each"));
  EXPECT_THAT(refusal(s, ranges({1}, {-1})), HasSubstr("--y-min[0] = 1, --y-max[0] = -1: expected finite bounds"));
  EXPECT_THAT(refusal(s, ranges({-1e9}, {1e9})), HasSubstr("above 2^30"));
  const scenario::Scenario iwp = scenario::load_scenario(shipped("embedded_iwp.toml"));
  EXPECT_THAT(refusal(iwp, ranges({-0.5}, {0.5})), HasSubstr("--x-min has 0 and --x-max has 0 values; expected 2"));
  scenario::Scenario cont = scenario::load_scenario(shipped("paper_case_study.toml"));
  EXPECT_THAT(refusal(cont, ranges({-1}, {1})), HasSubstr("the design is continuous"));
  s.spec.u_min.resize(0);
  s.spec.u_max.resize(0);
  EXPECT_THAT(refusal(s, ranges({-1}, {1})), HasSubstr("limits.u_min / limits.u_max are not set"));
}

}  // namespace
}  // namespace adrc::codegen

// [simulation] rate_limit and [simulation.transfer] (issue 27): the keys'
// errors, and scenarios/examples/case_study_transfer.toml run through the
// simulator (which steps the runtime core's Controller): u continuous at the
// engage and the gain switch within the bound of core/bumpless.hpp, the rate
// limit never exceeded, and the loop regulating afterwards.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "adrc/design/to_gains.hpp"
#include "adrc/scenario/scenario.hpp"
#include "adrc/sim/simulate.hpp"
#include "scenario_test_util.hpp"

namespace adrc::scenario {
namespace {

using test::parse_error;
using test::Toml;
using ::testing::AllOf;
using ::testing::HasSubstr;

std::string with(const std::string& sim_keys, const std::string& transfer, bool sampled = true) {
  Toml t;
  t.extra = "[[compensator.Gamma]]\nname = \"h\"\nvalue = [[0, 0], [0, 0]]\n" +
            std::string(sampled ? "[sampling]\nTs = 1e-3\n" : "") + "[simulation]\nT = 1.0\nh = 1e-4\n" + sim_keys +
            (transfer.empty() ? "" : "[simulation.transfer]\n" + transfer) +
            "[[simulation.disturbance]]\nname = \"p\"\nterms = [{kind = \"pulse\", amp = 1.0, t0 = 0.1, t1 = 0.5}]\n";
  return t.str();
}

TEST(ScenarioRuntime, KeysAreRead) {
  const Scenario s = parse_scenario(
      with("rate_limit = [50.0]\n", "engage_at = 0.2\nmanual_u = [0.1]\nswitch_at = 0.6\nswitch_to = \"h\"\n"),
      "ok.toml");
  const sim::SimOptions& o = s.simulation->options;
  ASSERT_EQ(o.rate_limit.size(), 1u);
  EXPECT_EQ(o.rate_limit[0], 50.0);
  EXPECT_EQ(o.transfer.engage_at, 0.2);
  EXPECT_EQ(o.transfer.manual_u, std::vector<double>{0.1});
  EXPECT_EQ(o.transfer.switch_at, 0.6);
  EXPECT_EQ(s.simulation->switch_case, "h");
  const sim::SimOptions run = simulation_options(s, 0);
  ASSERT_TRUE(run.transfer.switch_to);
  EXPECT_TRUE(run.transfer.switch_to->eso.has_value());
}

TEST(ScenarioRuntime, BadKeysAreRefused) {
  EXPECT_THAT(parse_error(with("rate_limit = [1.0, 2.0]\n", "")),
              AllOf(HasSubstr("bad.toml"), HasSubstr("[simulation] rate_limit"), HasSubstr("expected 1 entries"),
                    HasSubstr("got 2 [1, 2]")));
  EXPECT_THAT(parse_error(with("rate_limit = [-1.0]\n", "")),
              AllOf(HasSubstr("[simulation] rate_limit"), HasSubstr("expected rates > 0"), HasSubstr("-1")));
  EXPECT_THAT(parse_error(with("rate_limit = [1.0]\n", "", false)),
              AllOf(HasSubstr("[simulation] rate_limit"), HasSubstr("needs the sampled controller")));
  EXPECT_THAT(parse_error(with("", "engage_at = 0.2\nmanual_u = [0.1]\n", false)),
              AllOf(HasSubstr("[simulation.transfer]"), HasSubstr("needs the sampled controller")));
  EXPECT_THAT(parse_error(with("", "engage_at = 0.2\n")),
              AllOf(HasSubstr("[simulation.transfer] manual_u"), HasSubstr("engage_at needs manual_u")));
  EXPECT_THAT(parse_error(with("", "manual_u = [0.1]\n")), HasSubstr("manual_u needs engage_at"));
  EXPECT_THAT(parse_error(with("", "engage_at = 2.0\nmanual_u = [0.1]\n")),
              AllOf(HasSubstr("[simulation.transfer] engage_at"), HasSubstr("[0, T = 1)"), HasSubstr("got 2")));
  EXPECT_THAT(parse_error(with("", "engage_at = 0.2\nmanual_u = [0.1, 0.2]\n")),
              AllOf(HasSubstr("[simulation.transfer] manual_u"), HasSubstr("expected 1 entries")));
  EXPECT_THAT(parse_error(with("", "switch_at = 0.5\nswitch_to = \"nope\"\n")),
              AllOf(HasSubstr("[simulation.transfer] switch_to"), HasSubstr("unknown Gamma case \"nope\""),
                    HasSubstr("\"g\", \"h\"")));
  EXPECT_THAT(parse_error(with("", "switch_at = 0.5\n")), HasSubstr("switch_at needs switch_to"));
  EXPECT_THAT(parse_error(with("", "switch_to = \"h\"\n")), HasSubstr("switch_to needs switch_at"));
  EXPECT_THAT(parse_error(with("", "engage_at = 0.5\nmanual_u = [0.1]\nswitch_at = 0.4\nswitch_to = \"h\"\n")),
              AllOf(HasSubstr("[simulation.transfer] switch_at"), HasSubstr("after engage_at = 0.5")));
  EXPECT_THAT(parse_error(with("", "engage = 0.5\n")), AllOf(HasSubstr("unknown key"), HasSubstr("engage")));
}

// The engage bound of core/bumpless.hpp for the double core (NX = 2, NE = 3:
// n = 5), on the estimate e just before the event (predictor form: the law
// acts on e).
double engage_bound(const design::Design& d, const sim::Trace& tr, std::size_t k, double target) {
  const auto g = design::to_gains<double, 2, 1, 1, 1>(d);
  double a0 = 0;
  for (unsigned j = 0; j < 3; ++j) a0 += std::abs(g.F[0][j] * tr.ehat_at(k, j));
  return (2 * 5 + 6) * std::numeric_limits<double>::epsilon() / 2 * (3 * a0 + 2 * std::abs(target));
}

TEST(ScenarioRuntime, TransferExampleIsBumplessRateLimitedAndRegulates) {
  const Scenario s = load_scenario(test::shipped("examples/case_study_transfer.toml"));
  ASSERT_EQ(s.cases[0].name, "conventional");
  const design::Design d = design_case(s, s.cases[0]);
  sim::SimOptions o = simulation_options(s, 0);
  o.record_every = 1;  // every grid point: h = 0.1 ms, a sample every 10
  const double Ts = 1e-3, engage = o.transfer.engage_at, sw = o.transfer.switch_at;
  const double um = o.transfer.manual_u[0], du = o.rate_limit[0] * Ts;
  const sim::Result r = sim::simulate(s.simulation->plant, d, o);
  const sim::Trace& tr = r.trace;
  ASSERT_GT(tr.size(), 100000u);
  double prev = 0;
  bool seen_engage = false, seen_switch = false;
  for (std::size_t k = 0; k < tr.size(); ++k) {
    const double t = tr.t[k], u = tr.u_at(k, 0);
    ASSERT_TRUE(std::isfinite(u));
    if (t < engage - 1e-9) {
      ASSERT_EQ(u, um) << "manual until engage_at, t = " << t;
    } else if (!seen_engage) {  // the first ADRC sample: the manual u (bumpless.hpp)
      seen_engage = true;
      EXPECT_LE(std::abs(u - um), engage_bound(d, tr, k - 1, um)) << "t = " << t;
    } else if (!seen_switch && t >= sw - 1e-9) {
      seen_switch = true;
      EXPECT_LE(std::abs(u - prev), engage_bound(*o.transfer.switch_to, tr, k - 1, prev)) << "t = " << t;
    }
    // the rate limit, up to the rounding of u(k-1) +- du (one ulp)
    ASSERT_LE(std::abs(u - prev), du + std::numeric_limits<double>::epsilon() * (std::abs(prev) + du)) << t;
    prev = u;
  }
  EXPECT_TRUE(seen_engage && seen_switch);
  // Then the loop regulates: |e| within 1e-2 over the last 2 s (the
  // disturbance 2 sin t leaves about 2e-3 at T = 15 s; the initial transient
  // peaks at 0.2).
  double late = 0;
  for (std::size_t k = 0; k < tr.size(); ++k)
    if (tr.t[k] >= 13.0) late = std::max(late, std::abs(tr.y_at(k, 0)));
  EXPECT_LT(late, 1e-2);
}

}  // namespace
}  // namespace adrc::scenario

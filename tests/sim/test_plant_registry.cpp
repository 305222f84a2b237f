// The plant registry (sim/plant_registry.hpp) and its builtins: the
// declarations (names, channel counts, parameters and their defaults) and
// the error messages. The linearizations, the dynamics and the closed loops
// of the builtins are in test_plant_linearization.cpp,
// test_plant_dynamics.cpp and test_plant_closed_loop.cpp.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include "adrc/design/design.hpp"
#include "adrc/sim/error.hpp"
#include "adrc/sim/plant_registry.hpp"
#include "adrc/sim/simulate.hpp"
#include "plant_registry_test_util.hpp"
#include "test_support.hpp"

namespace {

using namespace adrc;
using sim_test::builtin_with;
using sim_test::cart_design;
using sim_test::choice_index;
using sim_test::motor_design;
using ::testing::AllOf;
using ::testing::HasSubstr;

// ---------------------------------------------------------------- declarations

// The channel counts each plant file's header comment gives (n, m, r, p, the
// measured state), and whether it has an analytic design model.
struct Declared {
  const char* name;
  unsigned n, m, r, p, nm;
};
constexpr Declared kDeclared[] = {
    {"cart_pendulum", 4, 1, 2, 1, 4},  // [p, p', phi, phi'], F, y = [p, phi], F_d
    {"case_study", 2, 1, 1, 1, 2},     // eq. (15)
    {"dc_motor", 2, 1, 1, 1, 2},       // [theta, omega], voltage, theta, load torque
    {"iwp", 6, 1, 1, 1, 2},            // [theta, theta', omega, omega_ref, z1, z2], measured (theta, theta')
};

TEST(PlantRegistry, NamesSortedUniqueAndFindable) {
  const auto& reg = sim::plant_registry();
  std::vector<std::string> names;
  for (const auto& p : reg) {
    ASSERT_TRUE(p);
    names.push_back(p->name);
  }
  EXPECT_TRUE(std::is_sorted(names.begin(), names.end()));
  EXPECT_EQ(std::adjacent_find(names.begin(), names.end()), names.end()) << "duplicate name";
  for (const Declared& d : kDeclared)
    EXPECT_NE(std::find(names.begin(), names.end(), d.name), names.end()) << d.name;
  std::string quoted;
  for (const std::string& n : names) quoted += (quoted.empty() ? "\"" : ", \"") + n + "\"";
  EXPECT_EQ(sim::plant_names(), quoted);
  for (const auto& p : reg) {
    EXPECT_EQ(sim::find_plant(p->name), p) << p->name;  // the registry's one object
    const sim::PlantSpec s = sim::builtin_plant(p->name);
    EXPECT_EQ(s.info, p) << p->name;
    EXPECT_EQ(s.values.values(), p->defaults().values()) << p->name;
  }
}

TEST(PlantRegistry, DeclaredChannelCounts) {
  for (const Declared& d : kDeclared) {
    SCOPED_TRACE(d.name);
    const auto info = sim::find_plant(d.name);
    EXPECT_EQ(info->n(), d.n);
    EXPECT_EQ(info->m(), d.m);
    EXPECT_EQ(info->r(), d.r);
    EXPECT_EQ(info->p(), d.p);
    EXPECT_EQ(info->nm(), d.nm);
    ASSERT_TRUE(info->design_model) << "every builtin so far has an analytic model";
    // The design model lives on the measured state (the design's n is nm).
    const design::PlantModel pm = info->design_model(info->defaults());
    EXPECT_EQ(pm.A.rows(), d.nm);
    EXPECT_EQ(pm.A.cols(), d.nm);
    EXPECT_EQ(pm.Bu.rows(), d.nm);
    EXPECT_EQ(pm.Bu.cols(), d.m);
    EXPECT_EQ(pm.Bf.rows(), d.nm);
    EXPECT_GE(pm.Bf.cols(), 1);
    EXPECT_EQ(pm.C.rows(), d.r);
    EXPECT_EQ(pm.C.cols(), d.nm);
  }
}

TEST(PlantRegistry, EveryEntryIsWellFormed) {
  for (const auto& info : sim::plant_registry()) {
    SCOPED_TRACE(info->name);
    EXPECT_FALSE(info->description.empty());
    EXPECT_FALSE(info->reference.empty());
    EXPECT_GE(info->n(), 1u);
    EXPECT_GE(info->m(), 1u);
    EXPECT_GE(info->r(), 1u);
    EXPECT_GE(info->nm(), 1u);
    EXPECT_LE(info->nm(), info->n());
    for (const auto* kind : {&info->states, &info->inputs, &info->outputs, &info->disturbances, &info->measured}) {
      std::set<std::string> seen;
      for (const sim::Channel& c : *kind) {
        EXPECT_FALSE(c.name.empty());
        EXPECT_TRUE(seen.insert(c.name).second) << "duplicate channel " << c.name;
      }
    }
    ASSERT_TRUE(info->simulate);
    ASSERT_TRUE(info->f);
    ASSERT_TRUE(info->h);

    std::set<std::string> pnames;
    for (const sim::Parameter& p : info->parameters) {
      SCOPED_TRACE(p.name);
      EXPECT_TRUE(pnames.insert(p.name).second) << "duplicate parameter";
      EXPECT_TRUE(p.admits(p.value)) << "default " << p.value << " outside " << p.range_text();
      EXPECT_FALSE(p.range_text().empty());
      EXPECT_EQ(&info->parameter(p.name), &p);
      if (p.is_choice()) {
        EXPECT_FALSE(p.admits(static_cast<double>(p.choices.size())));
        EXPECT_FALSE(p.admits(0.5));
      }
      EXPECT_FALSE(p.admits(std::numeric_limits<double>::quiet_NaN()));
    }

    sim::ParameterValues v;
    ASSERT_NO_THROW(v = info->defaults());
    ASSERT_EQ(v.values().size(), info->parameters.size());
    for (std::size_t i = 0; i < info->parameters.size(); ++i) {
      const sim::Parameter& p = info->parameters[i];
      SCOPED_TRACE(p.name);
      EXPECT_FALSE(v.given(p.name));  // defaults are not "given", derived ones included
      EXPECT_TRUE(p.admits(v.values()[i]));
      if (!p.derived) {
        EXPECT_EQ(v.values()[i], p.value);
      }
      EXPECT_EQ(v[p.name], v.values()[i]);
    }

    // f and h at the origin with the defaults are finite.
    const std::vector<double> x(info->n(), 0.0), u(info->m(), 0.0), d(info->p(), 0.0);
    std::vector<double> dx(info->n(), std::numeric_limits<double>::quiet_NaN()), y(info->r(), std::nan(""));
    info->f(v, 0.0, x.data(), u.data(), d.data(), dx.data());
    info->h(v, x.data(), y.data());
    for (double e : dx) EXPECT_TRUE(std::isfinite(e));
    for (double e : y) EXPECT_TRUE(std::isfinite(e));
  }
}

TEST(PlantRegistry, IwpDerivedTorqueConstantMatchesItsDeclaredDefault) {
  // k_t is derived (calibrated to speed_bandwidth = 30 rad/s in prepare); the
  // declared default is that calibration's result printed to 16 digits, and
  // the calibration stops at a relative bracket of 1e-14: 1e-12 relative.
  const auto info = sim::find_plant("iwp");
  const sim::Parameter& kt = info->parameter("k_t");
  EXPECT_TRUE(kt.derived);
  EXPECT_NEAR(info->defaults()["k_t"], kt.value, 1e-12 * kt.value);
  // With the ideal actuator there is no speed loop and nothing to calibrate.
  const sim::PlantSpec ideal = builtin_with("iwp", {{"actuator", choice_index(*info, "actuator", "ideal")}});
  EXPECT_FALSE(ideal.values.given("k_t"));
}

// ---------------------------------------------------------------- errors

TEST(PlantRegistryErrors, ParameterOutOfRangeNamesParameterValueAndRange) {
  sim::PlantSpec s = sim::builtin_plant("dc_motor");
  EXPECT_THROW(s.values.set("J", -1e-5), std::invalid_argument);
  EXPECT_EQ(sim_test::what_of([&] { s.values.set("J", -1e-5); }),
            "parameter J = -1e-05 is out of range, expected (0, inf) (kg m^2)");
  EXPECT_THAT(sim_test::what_of([&] { s.values.set("J", 0); }), HasSubstr("parameter J = 0 is out of range, expected (0, inf)"));
  EXPECT_THAT(sim_test::what_of([&] { s.values.set("b", std::numeric_limits<double>::quiet_NaN()); }),
              AllOf(HasSubstr("parameter b = nan"), HasSubstr("[0, inf)"), HasSubstr("N m s/rad")));
  EXPECT_EQ(s.values["J"], 5e-5);  // a rejected value leaves the old one
  EXPECT_FALSE(s.values.given("J"));
  sim::PlantSpec iwp = sim::builtin_plant("iwp");
  EXPECT_THAT(sim_test::what_of([&] { iwp.values.set("actuator", 2); }),
              AllOf(HasSubstr("parameter actuator = 2"), HasSubstr("one of \"pi2_motor\", \"ideal\"")));
  sim::PlantSpec cs = sim::builtin_plant("case_study");  // unbounded and dimensionless: no unit in the message
  EXPECT_EQ(sim_test::what_of([&] { cs.values.set("b", INFINITY); }), "parameter b = inf is out of range, expected (-inf, inf)");
}

TEST(PlantRegistryErrors, UnknownParameterListsTheParameters) {
  sim::PlantSpec s = sim::builtin_plant("dc_motor");
  EXPECT_THROW(s.values.set("L", 1e-3), std::out_of_range);
  EXPECT_EQ(sim_test::what_of([&] { s.values.set("L", 1e-3); }),
            "unknown parameter \"L\"; the plant's parameters: J, b, k_t, k_e, R, T_c, omega_c");
  EXPECT_THAT(sim_test::what_of([&] { (void)s.values["inductance"]; }), HasSubstr("unknown parameter \"inductance\""));
  EXPECT_THAT(sim_test::what_of([&] { (void)s.plant().parameter("L"); }),
              AllOf(HasSubstr("plant \"dc_motor\" has no parameter \"L\""),
                    HasSubstr("its parameters: J, b, k_t, k_e, R, T_c, omega_c")));
}

TEST(PlantRegistryErrors, UnknownPlantListsTheNames) {
  EXPECT_THROW(sim::find_plant("pendulum"), std::invalid_argument);
  const std::string msg = sim_test::what_of([] { sim::find_plant("pendulum"); });
  EXPECT_THAT(msg, AllOf(HasSubstr("unknown builtin plant \"pendulum\""), HasSubstr("\"cart_pendulum\""),
                         HasSubstr("\"case_study\""), HasSubstr("\"dc_motor\""), HasSubstr("\"iwp\""),
                         HasSubstr(sim::plant_names())));
  EXPECT_THAT(sim_test::what_of([] { sim::builtin_plant(""); }), HasSubstr("unknown builtin plant \"\""));
}

TEST(PlantRegistryErrors, DesignOfTheWrongSizeNamesBothSizes) {
  const design::Design motor = motor_design(0, false);  // n = 2, m = 1, r = 1
  sim::SimOptions o;
  o.T = 0.01;
  const sim::PlantSpec cart = sim::builtin_plant("cart_pendulum");
  EXPECT_THROW(sim::simulate(cart, motor, o), sim::SimError);
  EXPECT_EQ(sim_test::what_of([&] { sim::simulate(cart, motor, o); }),
            "simulation: plant \"cart_pendulum\" runs under designs with n = 4, m = 1, r = 2; the design has "
            "n = 2, m = 1, r = 1");
  // The IWP's designs live on its 2 measured states, not its 6 states.
  const design::Design cartd = cart_design(0, false);
  EXPECT_THAT(sim_test::what_of([&] { sim::simulate(sim::builtin_plant("iwp"), cartd, o); }),
              HasSubstr("plant \"iwp\" runs under designs with n = 2, m = 1, r = 1; the design has n = 4, m = 1, "
                        "r = 2"));
  EXPECT_THAT(sim_test::what_of([] { sim::simulate(sim::PlantSpec(), design::Design(), sim::SimOptions()); }),
              HasSubstr("no plant given"));
}

TEST(PlantRegistryErrors, IwpPrepareRejectsBothTorqueConstantAndBandwidth) {
  sim::PlantSpec s = sim::builtin_plant("iwp");
  s.values.set("k_t", 4e-3);
  s.values.set("speed_bandwidth", 25);
  EXPECT_THAT(sim_test::what_of([&] { s.plant().prepare(s.values); }),
              HasSubstr("give either k_t or speed_bandwidth"));
}

}  // namespace

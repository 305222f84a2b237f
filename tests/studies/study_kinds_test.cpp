// The registry of study kinds (report/study_kinds.hpp) and the kernels'
// contract (studies/kernel.hpp). A kind's run is compared with its kernel's
// own entry called directly (run_sweep, run_robust), which must give the
// same table; the reports' counts with the status column counted here.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "adrc/report/study_kinds.hpp"
#include "adrc/scenario/scenario.hpp"
#include "adrc/scenario/sweep_spec.hpp"
#include "adrc/scenario/text_file.hpp"
#include "adrc/studies/robust.hpp"
#include "adrc/studies/sweep.hpp"
#include "studies_test_util.hpp"

namespace adrc::studies {
namespace {

using ::testing::HasSubstr;
using report::study_kind;
using report::study_kinds;

std::string robust_text() {
  return scenario::read_text_file(std::string(ADRC_SOURCE_DIR) + "/scenarios/examples/robust_case_study.toml");
}

StudyOptions first(std::size_t n) {
  StudyOptions o;
  o.last = n;
  o.jobs = 2;
  return o;
}

TEST(StudyKinds, EachKindRunsItsScenarioTableAsItsKernelDoes) {
  const std::string robust = robust_text();
  const StudyKernel& r = study_kind("robust").kernel;
  EXPECT_EQ(r.index, "sample");
  EXPECT_EQ(r.points(robust, "r.toml", {}), robust_spec(robust, "r.toml", {}).samples);
  EXPECT_EQ(to_csv(r.run(robust, "r.toml", {}, first(3))),
            to_csv(run_robust(robust, "r.toml", robust_spec(robust, "r.toml", {}), first(3))));

  const std::string sweep = robust + "\n[sweep]\n[[sweep.vary]]\nkey = \"observer.poles[0]\"\nvalues = [-300.0, -400.0]\n";
  const StudyKernel& s = study_kind("sweep").kernel;
  EXPECT_EQ(s.index, "point");
  EXPECT_EQ(s.points(sweep, "s.toml", {}), 2u);
  StudyOptions o = first(2);
  o.simulation = false;
  EXPECT_EQ(to_csv(s.run(sweep, "s.toml", {}, o)),
            to_csv(run_sweep(sweep, "s.toml", scenario::parse_sweep_table(sweep, "s.toml"), o)));
}

TEST(StudyKinds, ParametersReachTheKernel) {
  const std::string robust = robust_text();
  const StudyKernel& r = study_kind("robust").kernel;
  const StudyArgs a(nlohmann::json{{"samples", 5}, {"method", "lhs"}, {"seed", 7}});
  check_args(r, a);
  RobustOverrides ov;
  ov.samples = 5;
  ov.method = "lhs";
  ov.seed_given = true;
  ov.seed = 7;
  EXPECT_EQ(r.points(robust, "r.toml", a), 5u);
  EXPECT_EQ(to_csv(r.run(robust, "r.toml", a, first(2))),
            to_csv(run_robust(robust, "r.toml", robust_spec(robust, "r.toml", ov), first(2))));

  const StudyKernel& s = study_kind("sweep").kernel;
  const StudyArgs v(nlohmann::json{{"vary", {"observer.bandwidth=100,200,400", "lq.R[0][0]=1,2"}}, {"combine", "zip"}});
  check_args(s, v);
  EXPECT_THAT(test::error_of([&] { s.points(robust, "r.toml", v); }), HasSubstr("zip"));  // 3 and 2 values
  const StudyArgs p(nlohmann::json{{"vary", {"lq.R[0][0]=1,2,3", "lq.Q[0][0]=1,10"}}});
  EXPECT_EQ(s.points(robust, "r.toml", p), 6u);  // the product by default
}

TEST(StudyKinds, BadParametersNameTheKindTheParameterAndWhatWasExpected) {
  const StudyKernel& r = study_kind("robust").kernel;
  EXPECT_THAT(test::error_of([&] { check_args(r, StudyArgs(nlohmann::json{{"sample", 3}})); }),
              HasSubstr("robust: unknown parameter \"sample\"; its parameters are samples, method, seed, metrics"));
  EXPECT_THAT(test::error_of([&] { check_args(r, StudyArgs(nlohmann::json{{"samples", 0}})); }),
              HasSubstr("robust: parameter samples = 0: expected an integer >= 1"));
  EXPECT_THAT(test::error_of([&] { check_args(r, StudyArgs(nlohmann::json{{"samples", 2.5}})); }),
              HasSubstr("expected an integer >= 1"));
  EXPECT_THAT(test::error_of([&] { check_args(r, StudyArgs(nlohmann::json{{"seed", -1}})); }),
              HasSubstr("robust: parameter seed = -1: expected an integer >= 0"));
  EXPECT_THAT(test::error_of([&] { check_args(r, StudyArgs(nlohmann::json{{"method", 3}})); }),
              HasSubstr("parameter method = 3: expected a text"));
  const StudyKernel& s = study_kind("sweep").kernel;
  EXPECT_THAT(test::error_of([&] { check_args(s, StudyArgs(nlohmann::json{{"vary", "a=1"}})); }),
              HasSubstr("sweep: parameter vary = \"a=1\": expected a list of texts"));
  EXPECT_THAT(test::error_of([&] { check_args(s, StudyArgs(nlohmann::json::array())); }),
              HasSubstr("sweep: the parameters must be named values"));
  EXPECT_THAT(test::error_of([&] { s.points(robust_text(), "r.toml", StudyArgs(nlohmann::json{{"combine", "dot"}})); }),
              HasSubstr("sweep: combine \"dot\": expected \"product\" or \"zip\""));
}

TEST(StudyKinds, NamesAreUniqueAndLeaveTheSharedOptionsFree) {
  const std::set<std::string> shared = {"case", "disturbance", "analysis", "simulation", "jobs", "cache", "shard",
                                        "first", "last", "csv", "json", "quiet", "source", "executor", "chunk_size",
                                        "resume"};
  std::set<std::string> kinds;
  for (const report::StudyKind& k : study_kinds()) {
    EXPECT_TRUE(kinds.insert(std::string(k.name())).second) << k.name();
    EXPECT_FALSE(k.kernel.unit.empty());
    EXPECT_FALSE(k.kernel.description.empty());
    EXPECT_NE(k.report, nullptr);
    std::set<std::string> names;
    for (const StudyParameter& p : k.kernel.parameters) {
      EXPECT_TRUE(names.insert(std::string(p.name)).second) << k.name() << ": " << p.name;
      EXPECT_EQ(shared.count(std::string(p.name)), 0u) << k.name() << ": " << p.name;
    }
  }
}

TEST(StudyKinds, ReportsCountTheRowsOfTheTable) {
  const std::string robust = robust_text();
  // lq.R[0][0] = -1 is refused (an "invalid" row), 1 designs.
  const StudyArgs v(nlohmann::json{{"vary", {"lq.R[0][0]=-1,1"}}});
  StudyOptions o;
  o.simulation = false;
  const report::StudyKind& k = study_kind("sweep");
  const ResultTable t = k.kernel.run(robust, "r.toml", v, o);
  std::size_t ok = 0;
  for (const std::string& st : t.at("status").texts) ok += st == "ok" || st == "unstable";
  ASSERT_GT(ok, 0u);
  ASSERT_LT(ok, t.rows());
  const report::StudyReport r = k.report(t, v);
  EXPECT_EQ(r.json["rows"], t.rows());
  EXPECT_EQ(r.json["points"], 2);
  EXPECT_EQ(r.json["failed"].get<std::size_t>() + r.json["ok"].get<std::size_t>(), t.rows());
  EXPECT_THAT(r.text, HasSubstr("2 points, " + std::to_string(t.rows()) + " rows"));
  EXPECT_EQ(study_failed(k.kernel, t), "");  // not every row failed
  const ResultTable bad = k.kernel.run(robust, "r.toml", StudyArgs(nlohmann::json{{"vary", {"lq.R[0][0]=-1"}}}), o);
  EXPECT_EQ(study_failed(k.kernel, bad), "every row of the sweep failed (reasons above)");
}

TEST(StudyKinds, AnUnknownKindListsTheKinds) {
  EXPECT_THAT(test::error_of([] { study_kind("identify"); }),
              HasSubstr("unknown study kind \"identify\"; the kinds are sweep, robust"));
}

}  // namespace
}  // namespace adrc::studies

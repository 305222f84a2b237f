// The study engine: the one pool (pool.hpp) and the registry of study kinds
// (kinds.hpp). The pool's independent values are counts and indices written
// by the tasks themselves; a kind's run is compared with its kernel called
// directly (run_sweep, run_robust), which must give the same table.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <string>
#include <vector>

#include "adrc/scenario/sweep_spec.hpp"
#include "adrc/scenario/text_file.hpp"
#include "adrc/studies/kinds.hpp"
#include "adrc/studies/pool.hpp"
#include "adrc/studies/robust.hpp"
#include "adrc/studies/sweep.hpp"
#include "studies_test_util.hpp"

namespace adrc::studies {
namespace {

using ::testing::HasSubstr;

TEST(Pool, RunsEveryTaskOnceOnAnyNumberOfThreads) {
  for (std::size_t jobs : {1u, 2u, 7u, 64u}) {
    std::vector<std::atomic<int>> hits(1000);
    PoolRun how;
    how.jobs = jobs;
    std::size_t last = 0, calls = 0;
    how.progress = [&](std::size_t done, std::size_t total) {  // serialized: no lock here
      EXPECT_EQ(total, hits.size());
      EXPECT_EQ(done, last + 1);
      last = done;
      ++calls;
    };
    EXPECT_EQ(parallel_for(hits.size(), [&](std::size_t i) { ++hits[i]; }, how), hits.size());
    for (const auto& h : hits) EXPECT_EQ(h.load(), 1);
    EXPECT_EQ(calls, hits.size());
  }
  EXPECT_EQ(parallel_for(0, [](std::size_t) { FAIL(); }), 0u);
}

TEST(Pool, RethrowsTheLowestFailingTaskAfterAllFinished) {
  std::atomic<int> ran{0};
  PoolRun how;
  how.jobs = 4;
  try {
    parallel_for(
        100,
        [&](std::size_t i) {
          ++ran;
          if (i == 37 || i == 80) throw std::runtime_error("task " + std::to_string(i));
        },
        how);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "task 37");
  }
  EXPECT_EQ(ran.load(), 100);  // a failure does not stop the others
}

TEST(Pool, CancelledStartsNoNewTask) {
  std::atomic<bool> cancel{false};
  PoolRun how;
  how.jobs = 1;  // in order: the flag is set during task 9
  how.cancel = &cancel;
  const std::size_t done = parallel_for(100, [&](std::size_t i) { if (i == 9) cancel = true; }, how);
  EXPECT_EQ(done, 10u);
}

TEST(StudyKinds, EachKindRunsItsScenarioTableAsItsKernelDoes) {
  const std::string robust = scenario::read_text_file(std::string(ADRC_SOURCE_DIR) +
                                                      "/scenarios/examples/robust_case_study.toml");
  StudyOptions o;
  o.first = 0;
  o.last = 3;
  o.jobs = 2;
  const StudyKind& k = study_kind("robust");
  EXPECT_EQ(k.index, "sample");
  EXPECT_EQ(k.unit, "samples");
  EXPECT_EQ(k.points(robust, "r.toml"), robust_spec(robust, "r.toml", {}).samples);
  EXPECT_EQ(to_csv(k.run(robust, "r.toml", o)), to_csv(run_robust(robust, "r.toml", robust_spec(robust, "r.toml", {}), o)));

  const std::string sweep = robust + "\n[sweep]\n[[sweep.vary]]\nkey = \"observer.poles[0]\"\nvalues = [-300.0, -400.0]\n";
  const StudyKind& s = study_kind("sweep");
  EXPECT_EQ(s.index, "point");
  EXPECT_EQ(s.points(sweep, "s.toml"), 2u);
  o.last = 2;
  o.simulation = false;
  EXPECT_EQ(to_csv(s.run(sweep, "s.toml", o)),
            to_csv(run_sweep(sweep, "s.toml", scenario::parse_sweep_table(sweep, "s.toml"), o)));
  for (const StudyKind& kind : study_kinds()) EXPECT_EQ(study_unit(kind.index), kind.unit);
}

TEST(StudyKinds, AnUnknownKindListsTheKinds) {
  EXPECT_THAT(test::error_of([] { study_kind("identify"); }),
              HasSubstr("unknown study kind \"identify\"; the kinds are sweep, robust"));
}

}  // namespace
}  // namespace adrc::studies

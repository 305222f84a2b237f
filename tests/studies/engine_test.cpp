// The study engine's one pool (pool.hpp). Its independent values are counts
// and indices written by the tasks themselves.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <string>
#include <vector>

#include "adrc/studies/pool.hpp"

namespace adrc::studies {
namespace {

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

}  // namespace
}  // namespace adrc::studies

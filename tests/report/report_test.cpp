// The report layer: the atomic report folder, the trace CSV and the
// comparison arithmetic, on hand-built inputs with known answers.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "adrc/report/staged_dir.hpp"
#include "adrc/report/tables.hpp"
#include "adrc/report/traces.hpp"
#include "report_test_util.hpp"

namespace {

namespace fs = std::filesystem;
using namespace adrc;

using report_test::fresh_dir;
using report_test::read;

std::size_t entries(const fs::path& dir) {
  return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

TEST(StagedDir, CommitReplacesTheTargetWhole) {
  const fs::path root = fresh_dir("commit");
  const fs::path target = root / "out";
  fs::create_directories(target);
  std::ofstream(target / "old.txt") << "old";
  {
    report::StagedDir d(target);
    d.write("a/b.txt", "new");
    EXPECT_TRUE(fs::exists(target / "old.txt"));  // untouched until commit
    EXPECT_FALSE(fs::exists(target / "a"));
    d.commit();
  }
  EXPECT_EQ(read(target / "a" / "b.txt"), "new");
  EXPECT_FALSE(fs::exists(target / "old.txt"));
  EXPECT_EQ(entries(root), 1u);  // no staging or old folder left
}

TEST(StagedDir, WithoutCommitNothingIsLeftBehind) {
  const fs::path root = fresh_dir("abort");
  const fs::path target = root / "out";
  try {
    report::StagedDir d(target);
    d.write("x.csv", "1,2\n");
    throw std::runtime_error("a failure mid-report");
  } catch (const std::runtime_error&) {
  }
  EXPECT_FALSE(fs::exists(target));
  EXPECT_EQ(entries(root), 0u);
}

TEST(StagedDir, BadTargetsAreRefusedWithTheirPath) {
  const fs::path root = fresh_dir("bad");
  try {
    report::StagedDir d(root / "missing" / "out");
    FAIL() << "expected OutputError";
  } catch (const report::OutputError& e) {
    EXPECT_NE(std::string(e.what()).find("does not exist"), std::string::npos) << e.what();
  }
  std::ofstream(root / "file") << "x";
  EXPECT_THROW(report::StagedDir(root / "file"), report::OutputError);
}

TEST(Traces, CsvHasTheDocumentedColumns) {
  sim::Trace tr;
  tr.nx = 2;
  tr.ny = 1;
  tr.ne = 3;
  tr.nu = 1;
  tr.nd = 1;
  tr.t = {0.0, 0.5};
  tr.x = {1, 2, 3, 4};
  tr.y = {1, 3};
  tr.ehat = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6};
  tr.u = {-10, 2.5};
  tr.d = {0, 1};
  tr.saturated = {1, 0};
  EXPECT_EQ(report::trace_csv(tr),
            "t,y,e,ehat1,ehat2,ehat3,u,d,saturated\n"
            "0,1,1,0.1,0.2,0.3,-10,0,1\n"
            "0.5,3,3,0.4,0.5,0.6,2.5,1,0\n");
}

TEST(Traces, SlugsAreFileNameSafe) {
  EXPECT_EQ(report::slug("diag(1,10)"), "diag_1_10");
  EXPECT_EQ(report::slug("[1,20]"), "1_20");
  EXPECT_EQ(report::slug("conventional"), "conventional");
  EXPECT_EQ(report::slug("///"), "case");
}

}  // namespace

// The figures of adrc robust --out (report/robust_figures.hpp): the ECDF's
// datablock rows for a known input and the step direction that makes them a
// right-continuous CDF, one plot element per non-empty series, non-finite
// values left out and counted, the log-axis rule, the rank correlation in
// the scatter's title, mismatched lengths rejected naming the series, and a
// real render into a StagedDir (PNG signatures, the kept script, nothing
// else left behind).
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <stdlib.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "adrc/report/robust_figures.hpp"
#include "adrc/report/staged_dir.hpp"
#include "report_test_util.hpp"

namespace {

namespace fs = std::filesystem;
using adrc::report::OutputError;
using adrc::report::robust_ecdf_commands;
using adrc::report::robust_scatter_commands;
using adrc::report::RobustFigure;
using ::testing::HasSubstr;
using ::testing::Not;

const std::string kPngSignature = "\x89PNG\r\n\x1a\n";
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

std::size_t count(const std::string& s, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t i = s.find(what); i != std::string::npos; i = s.find(what, i + 1)) ++n;
  return n;
}

// The rows of datablock `name` ("$ecdf0"), as numbers.
std::vector<std::pair<double, double>> datablock(const std::string& s, const std::string& name) {
  std::vector<std::pair<double, double>> rows;
  const std::size_t at = s.find(name + " << EOD\n");
  if (at == std::string::npos) {
    ADD_FAILURE() << "no datablock " << name;
    return rows;
  }
  std::stringstream in(s.substr(at));
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line) && line != "EOD") {
    const std::size_t tab = line.find('\t');
    EXPECT_NE(tab, std::string::npos) << line;
    rows.emplace_back(std::stod(line.substr(0, tab)), std::stod(line.substr(tab + 1)));
  }
  return rows;
}

// The plot command: from "plot " to the end of its last continued line.
std::string plot_command(const std::string& s) {
  const std::size_t at = s.find("\nplot ");
  if (at == std::string::npos) return "";
  const std::size_t end = s.find("\nset output\n", at);
  return s.substr(at + 1, end - at - 1);
}

RobustFigure figure() {
  RobustFigure f;
  f.stem = "iae_sin";
  f.title = "paper_case_study: iae, d = sin";
  f.metric = "iae";
  f.parameter = "plant.b_0";
  f.rank_correlation = -0.981;
  f.series = {{"Gamma_a", {3, 1, 2}, {30, 10, 20}}, {"Gamma_b", {}, {}}, {"Gamma_c", {5, 4}, {50, 40}}};
  return f;
}

TEST(RobustFigures, EcdfRowsAndSteps) {
  const std::string s = robust_ecdf_commands(figure(), "iae_sin_ecdf.png");
  // {3, 1, 2}: a start at (1, 0), then (x_(k), k/n).
  const auto a = datablock(s, "$ecdf0");
  const std::vector<std::pair<double, double>> want = {{1, 0}, {1, 1.0 / 3}, {2, 2.0 / 3}, {3, 1}};
  ASSERT_EQ(a.size(), want.size());
  for (std::size_t k = 0; k < want.size(); ++k) {
    EXPECT_EQ(a[k].first, want[k].first) << k;
    EXPECT_NEAR(a[k].second, want[k].second, 1e-9) << k;
  }
  const auto c = datablock(s, "$ecdf2");
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c[0], (std::pair<double, double>{4, 0}));
  EXPECT_EQ(c[1], (std::pair<double, double>{4, 0.5}));
  EXPECT_EQ(c[2], (std::pair<double, double>{5, 1}));
  // `steps` runs horizontally to the next row's x, then vertically: F jumps at x_(k).
  const std::string p = plot_command(s);
  EXPECT_EQ(count(p, " with steps "), 2u);  // the empty Gamma_b draws nothing
  EXPECT_EQ(count(s, "fsteps"), 0u);
  EXPECT_THAT(p, HasSubstr("$ecdf0 using 1:2 with steps"));
  EXPECT_THAT(p, HasSubstr("title 'Gamma_a' noenhanced"));
  EXPECT_THAT(p, HasSubstr("title 'Gamma_c' noenhanced"));
  EXPECT_THAT(s, Not(HasSubstr("Gamma_b")));
  EXPECT_THAT(s, Not(HasSubstr("$ecdf1")));
  // The palette by position: Gamma_c keeps the third colour.
  EXPECT_THAT(p, HasSubstr("lc rgb '#9400d3' title 'Gamma_a'"));
  EXPECT_THAT(p, HasSubstr("lc rgb '#56b4e9' title 'Gamma_c'"));
  EXPECT_THAT(s, HasSubstr("set output 'iae_sin_ecdf.png'\n"));
  EXPECT_THAT(s, HasSubstr("set title 'paper_case_study: iae, d = sin' noenhanced\n"));
  EXPECT_THAT(s, HasSubstr("set grid ytics\n"));
  EXPECT_THAT(s, HasSubstr("set xlabel 'iae' noenhanced\n"));
  EXPECT_THAT(s, Not(HasSubstr("not shown")));
}

TEST(RobustFigures, ScatterPointsAndRankCorrelation) {
  const std::string s = robust_scatter_commands(figure(), "iae_sin_scatter.png");
  const auto a = datablock(s, "$scatter0");
  EXPECT_EQ(a, (std::vector<std::pair<double, double>>{{30, 3}, {10, 1}, {20, 2}}));  // (parameter, metric)
  const std::string p = plot_command(s);
  EXPECT_EQ(count(p, " with points pt 7 "), 2u);
  EXPECT_THAT(s, Not(HasSubstr("Gamma_b")));
  EXPECT_THAT(s, HasSubstr("rank corr. -0.98"));
  EXPECT_THAT(s, HasSubstr("set xlabel 'plant.b_0' noenhanced\n"));
  EXPECT_THAT(s, HasSubstr("set ylabel 'iae' noenhanced\n"));
  RobustFigure f = figure();
  f.rank_correlation = kNaN;
  EXPECT_THAT(robust_scatter_commands(f, "x.png"), Not(HasSubstr("rank corr.")));
  f.rank_correlation = -0.001;
  EXPECT_THAT(robust_scatter_commands(f, "x.png"), HasSubstr("rank corr. 0.00"));
}

TEST(RobustFigures, NonFiniteLeftOutAndCounted) {
  RobustFigure f = figure();
  f.series[0].metric = {3, kNaN, 1, kInf, 2, -kInf};
  f.series[0].parameter = {30, 1, 10, 1, 20, 1};
  f.series[2].parameter = {kNaN, 40};  // the scatter leaves out (NaN, 5)
  const std::string e = robust_ecdf_commands(f, "e.png");
  const auto a = datablock(e, "$ecdf0");
  ASSERT_EQ(a.size(), 4u);  // n = 3 finite values
  EXPECT_NEAR(a[1].second, 1.0 / 3, 1e-9);
  EXPECT_EQ(a.back(), (std::pair<double, double>{3, 1}));
  EXPECT_THAT(e, HasSubstr("set label '3 samples not shown (non-finite)'"));
  for (const auto& [x, y] : a) EXPECT_TRUE(std::isfinite(x) && std::isfinite(y));
  const std::string s = robust_scatter_commands(f, "s.png");
  EXPECT_EQ(datablock(s, "$scatter0").size(), 3u);
  EXPECT_EQ(datablock(s, "$scatter2"), (std::vector<std::pair<double, double>>{{40, 4}}));
  EXPECT_THAT(s, HasSubstr("set label '4 samples not shown (non-finite)'"));
  // A series with no finite value draws nothing and has no legend entry.
  f.series[2].metric = {kNaN, kInf};
  const std::string only = robust_ecdf_commands(f, "e.png");
  EXPECT_EQ(count(plot_command(only), " with steps "), 1u);
  EXPECT_THAT(only, Not(HasSubstr("Gamma_c")));
  EXPECT_THAT(only, HasSubstr("5 samples not shown (non-finite)"));
  // Nothing finite at all: an empty plot that still renders.
  for (auto& series : f.series) series.metric.assign(series.metric.size(), kNaN);
  EXPECT_EQ(plot_command(robust_ecdf_commands(f, "e.png")), "plot NaN notitle");
  EXPECT_EQ(plot_command(robust_scatter_commands(f, "s.png")), "plot NaN notitle");
}

TEST(RobustFigures, LogAxisWhenPositiveOverTwoDecades) {
  RobustFigure f = figure();
  // Linear: the metric spans 5 (1..5), the parameter 5 (10..50).
  EXPECT_THAT(robust_ecdf_commands(f, "e.png"), Not(HasSubstr("logscale")));
  EXPECT_THAT(robust_scatter_commands(f, "s.png"), Not(HasSubstr("logscale")));
  // Over two decades across the series (1 in one, 500 in another): log x, "(log)".
  f.series[2].metric = {500, 4};
  std::string e = robust_ecdf_commands(f, "e.png");
  EXPECT_THAT(e, HasSubstr("set logscale x\nset format x '%g'\n"));
  EXPECT_THAT(e, HasSubstr("set xlabel 'iae (log)' noenhanced\n"));
  EXPECT_THAT(e, Not(HasSubstr("logscale y")));
  std::string s = robust_scatter_commands(f, "s.png");
  EXPECT_THAT(s, HasSubstr("set logscale y\n"));
  EXPECT_THAT(s, HasSubstr("set ylabel 'iae (log)' noenhanced\n"));
  EXPECT_THAT(s, Not(HasSubstr("logscale x")));
  // Exactly two decades: linear.
  f.series[2].metric = {100, 4};
  EXPECT_THAT(robust_ecdf_commands(f, "e.png"), Not(HasSubstr("logscale")));
  // A value not positive: linear, however wide the span.
  f.series[2].metric = {1e6, 0};
  EXPECT_THAT(robust_ecdf_commands(f, "e.png"), Not(HasSubstr("logscale")));
  f.series[2].metric = {1e6, -1};
  EXPECT_THAT(robust_ecdf_commands(f, "e.png"), Not(HasSubstr("logscale")));
  // Non-finite values do not count: 0 left out, the rest spans 1..1000.
  f.series[2].metric = {1000, 4};
  f.series[0].metric = {3, 1, kNaN};
  EXPECT_THAT(robust_ecdf_commands(f, "e.png"), HasSubstr("set logscale x"));
  // The parameter axis of the scatter.
  f = figure();
  f.series[0].parameter = {0.01, 10, 20};
  s = robust_scatter_commands(f, "s.png");
  EXPECT_THAT(s, HasSubstr("set logscale x\n"));
  EXPECT_THAT(s, HasSubstr("set xlabel 'plant.b_0 (log)' noenhanced\n"));
}

TEST(RobustFigures, MismatchedLengthsNameTheSeries) {
  RobustFigure f = figure();
  f.series[2].parameter = {50};
  const auto expect_names_series = [](const auto& call) {
    try {
      call();
      ADD_FAILURE() << "no OutputError";
    } catch (const OutputError& e) {
      EXPECT_THAT(std::string(e.what()), HasSubstr("Gamma_c")) << e.what();
      EXPECT_THAT(std::string(e.what()), HasSubstr("iae_sin")) << e.what();
    }
  };
  expect_names_series([&] { robust_scatter_commands(f, "s.png"); });
  const fs::path root = adrc::report_test::fresh_dir("robust_mismatch");
  {
    adrc::report::StagedDir d(root / "out");
    expect_names_series([&] { adrc::report::write_robust_figures(d, {f}); });
    EXPECT_TRUE(fs::is_empty(d.staging()));  // checked before anything is rendered
  }
  // Without a scatter the parameter values are not used: any length is fine.
  f.parameter = "";
  EXPECT_NO_THROW(robust_ecdf_commands(f, "e.png"));
}

bool gnuplot_on_path() {
  const char* path = getenv("PATH");
  std::stringstream dirs(path ? path : "");
  std::string dir;
  while (std::getline(dirs, dir, ':'))
    if (!dir.empty() && access((fs::path(dir) / "gnuplot").c_str(), X_OK) == 0) return true;
  return false;
}

TEST(RobustFigures, RendersIntoStagedDir) {
  if (!gnuplot_on_path()) GTEST_SKIP() << "gnuplot is not on PATH";
  const fs::path root = adrc::report_test::fresh_dir("robust_render");
  RobustFigure wide = figure();
  wide.stem = "ms_step";
  wide.metric = "Ms";
  wide.parameter = "";  // no scatter
  wide.series[0].metric = {1.2, kInf, 900};
  RobustFigure empty = figure();
  empty.stem = "empty";
  for (auto& series : empty.series) series.metric.assign(series.metric.size(), kNaN);
  {
    adrc::report::StagedDir d(root / "out");
    adrc::report::write_robust_figures(d, {figure(), wide, empty});
    d.commit();
  }
  const fs::path out = root / "out";
  for (const char* png : {"iae_sin_ecdf.png", "iae_sin_scatter.png", "ms_step_ecdf.png", "empty_ecdf.png",
                          "empty_scatter.png"})
    EXPECT_EQ(adrc::report_test::read(out / png).substr(0, 8), kPngSignature) << png;
  EXPECT_FALSE(fs::exists(out / "ms_step_scatter.png"));
  const std::string kept = adrc::report_test::read(out / "robust_figures.gp");
  EXPECT_THAT(kept, HasSubstr("set terminal pngcairo"));
  EXPECT_THAT(kept, HasSubstr("set output 'iae_sin_scatter.png'"));
  EXPECT_THAT(kept, HasSubstr("set output 'ms_step_ecdf.png'"));
  // Nothing but the PNGs and the script (no per-figure scripts or stderr files).
  std::size_t entries = 0;
  for (const auto& e : fs::directory_iterator(out)) {
    EXPECT_TRUE(e.path().extension() == ".png" || e.path().filename() == "robust_figures.gp") << e.path();
    ++entries;
  }
  EXPECT_EQ(entries, 6u);
}

TEST(RobustFigures, GnuplotMissingThrows) {
  const fs::path root = adrc::report_test::fresh_dir("robust_no_gnuplot");
  const std::string path = getenv("PATH");
  setenv("PATH", (root / "no-gnuplot-here").c_str(), 1);
  {
    adrc::report::StagedDir d(root / "out");
    try {
      adrc::report::write_robust_figures(d, {figure()});
      ADD_FAILURE() << "no OutputError";
    } catch (const OutputError& e) {
      EXPECT_THAT(std::string(e.what()), HasSubstr("gnuplot"));
    }
  }
  setenv("PATH", path.c_str(), 1);
  EXPECT_FALSE(fs::exists(root / "out"));
}

}  // namespace

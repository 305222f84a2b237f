// The figure of adrc pareto --out (report/pareto_figure.hpp): the PNG is
// written (signature checked), replaced atomically, and left untouched with
// no staging folder behind when gnuplot cannot run; the script labels the
// knee and every k-th front point whose label overlaps none placed, and
// picks log axes by the data's span.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <stdlib.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "adrc/report/pareto_figure.hpp"
#include "adrc/report/staged_dir.hpp"
#include "report_test_util.hpp"

namespace {

namespace fs = std::filesystem;
using adrc::report::ParetoPlot;
using ::testing::HasSubstr;
using ::testing::Not;

const std::string kPngSignature = "\x89PNG\r\n\x1a\n";

// A front of n points on y = 1/x, x in [1, 1000], each dominated by a shifted copy.
ParetoPlot hyperbola(std::size_t n, std::size_t k = 2) {
  ParetoPlot p;
  p.title = "case_study: Pareto front";
  p.axes = {"iae", "int_u2"};
  if (k == 3) p.axes.push_back("Ms");
  p.label_note = "labels: (Gamma, R)";
  for (std::size_t i = 0; i < n; ++i) {
    const double x = std::pow(1000.0, static_cast<double>(i) / static_cast<double>(n - 1));
    ParetoPlot::Point f{{x, 1 / x}, "(" + std::to_string(i) + ", a_b)"};
    ParetoPlot::Point d{{2 * x, 2 / x}, ""};
    if (k == 3) {
      f.f.push_back(static_cast<double>(i));
      d.f.push_back(0);
    }
    p.front.push_back(f);
    p.dominated.push_back(d);
  }
  p.infeasible.push_back({std::vector<double>(k, 0.5), ""});
  p.knee = n / 2;
  return p;
}

std::size_t count(const std::string& s, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t i = s.find(what); i != std::string::npos; i = s.find(what, i + 1)) ++n;
  return n;
}

TEST(ParetoFigure, WritesPng) {
  const fs::path dir = adrc::report_test::fresh_dir("pareto_png");
  for (const std::size_t k : {2u, 3u}) {
    const fs::path png = dir / ("front" + std::to_string(k) + ".png");
    adrc::report::write_pareto_figure(png.string(), hyperbola(40, k));
    EXPECT_EQ(adrc::report_test::read(png).substr(0, 8), kPngSignature);
  }
  // Nothing but the PNGs is left in the folder.
  std::size_t entries = 0;
  for (const auto& e : fs::directory_iterator(dir)) entries += e.path().extension() == ".png" ? 1 : 100;
  EXPECT_EQ(entries, 2u);
}

TEST(ParetoFigure, FailureLeavesNothing) {
  const fs::path dir = adrc::report_test::fresh_dir("pareto_fail");
  const fs::path png = dir / "front.png";
  { std::ofstream(png) << "old"; }
  const std::string path = getenv("PATH");
  setenv("PATH", "/nonexistent", 1);  // no gnuplot
  EXPECT_THROW(adrc::report::write_pareto_figure(png.string(), hyperbola(5)), adrc::report::OutputError);
  setenv("PATH", path.c_str(), 1);
  EXPECT_EQ(adrc::report_test::read(png), "old");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
  EXPECT_THROW(adrc::report::write_pareto_figure((dir / "no" / "front.png").string(), hyperbola(5)),
               adrc::report::OutputError);
  EXPECT_THROW(adrc::report::write_pareto_figure(dir.string(), hyperbola(5)), adrc::report::OutputError);
}

TEST(ParetoFigure, LabelsEveryKthAndTheKnee) {
  // 40 points evenly spaced on log axes, 1/39 of the plot apart in x and y:
  // k = ceil(40 / 15) = 3, so the knee (20) and points 0, 3, ..., 39 but 21,
  // whose label, 0.026 of the plot's height below the knee's and as wide,
  // would overlap it (labels are 0.035 high).
  const std::string s = adrc::report::pareto_figure_commands(hyperbola(40), "f.png");
  EXPECT_EQ(count(s, "set label '("), 13u);
  EXPECT_THAT(s, Not(HasSubstr("set label '(21, a_b)'")));
  EXPECT_EQ(count(s, "set label 'knee (20, a_b)'"), 1u);
  EXPECT_THAT(s, HasSubstr("noenhanced"));  // a_b is not a subscript
  EXPECT_THAT(s, HasSubstr("set logscale x"));  // x spans 3 decades
  EXPECT_THAT(s, HasSubstr("set xlabel 'iae (log)'"));
  EXPECT_THAT(s, HasSubstr("with linespoints"));
  // 10 points: every one labelled; 3 objectives: a palette, no line.
  const std::string few = adrc::report::pareto_figure_commands(hyperbola(10, 3), "f.png");
  EXPECT_EQ(count(few, "set label '("), 9u);
  EXPECT_THAT(few, HasSubstr("palette"));
  EXPECT_THAT(few, HasSubstr("set cblabel 'Ms'"));
  EXPECT_THAT(few, Not(HasSubstr("with linespoints")));
}

TEST(ParetoFigure, LinearAxesForNarrowOrSignedData) {
  ParetoPlot p;
  p.axes = {"a", "b"};
  p.front = {{{-1, 5}, "x"}, {{1, 50}, "y"}};  // x not positive, y one decade
  const std::string s = adrc::report::pareto_figure_commands(p, "f.png");
  EXPECT_THAT(s, Not(HasSubstr("logscale")));
}

}  // namespace

// The figures and data of `adrc analyze --out` (report/loop_figures.hpp) for
// the paper's two scenarios and a MIMO example: the files, the PNG
// signatures, the CSV columns, and the CSV's values against an independent
// evaluation of the loop, L(w) = K(w) P(w) from the controller and the plant
// (not the loop_input system the CSV is computed from), with S = (I + L)^-1
// and T = L (I + L)^-1. The CSV prints 10 significant digits: a value is
// compared with a relative tolerance of 1e-9 (the rounding, 5e-10, plus the
// two evaluations' own, ~1e-11 on these loops; they have
// |1 + l| >= 1/Ms >= 0.4).
#include <gtest/gtest.h>
#include <stdlib.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "adrc/design/state_space.hpp"
#include "adrc/report/loop_report.hpp"
#include "adrc/scenario/scenario.hpp"
#include "adrc/report/loop_figures.hpp"
#include "adrc/report/staged_dir.hpp"
#include "report_test_util.hpp"

namespace {

namespace fs = std::filesystem;
using namespace adrc;
using design::ComplexMatrix;
using design::FrequencyResponse;
using design::LoopAnalysis;

constexpr double kPi = 3.14159265358979323846;
constexpr double kCsvTol = 1e-9;

using report_test::fresh_dir;
using report_test::read;

scenario::Scenario scenario(const std::string& file) {
  return scenario::load_scenario(std::string(ADRC_SOURCE_DIR) + "/scenarios/" + file);
}

struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  std::size_t col(const std::string& name) const {
    for (std::size_t j = 0; j < header.size(); ++j)
      if (header[j] == name) return j;
    ADD_FAILURE() << "no column " << name;
    return 0;
  }
  std::vector<double> column(const std::string& name) const {
    const std::size_t j = col(name);
    std::vector<double> v;
    for (const auto& r : rows) v.push_back(r[j]);
    return v;
  }
  // The row at frequency w (figure_grid holds every marked frequency).
  std::size_t row(double w) const {
    for (std::size_t k = 0; k < rows.size(); ++k)
      if (std::abs(rows[k][0] - w) <= kCsvTol * w) return k;
    ADD_FAILURE() << "no row at w = " << w;
    return 0;
  }
};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream s(line);
  std::string f;
  while (std::getline(s, f, ',')) out.push_back(f);
  return out;
}

Csv parse_csv(const std::string& text) {
  Csv c;
  std::stringstream s(text);
  std::string line;
  std::getline(s, line);
  c.header = split(line);
  while (std::getline(s, line)) {
    std::vector<double> r;
    for (const std::string& f : split(line)) r.push_back(std::stod(f));
    EXPECT_EQ(r.size(), c.header.size()) << line;
    c.rows.push_back(r);
  }
  return c;
}

bool near(double a, double b, double rtol) { return std::abs(a - b) <= rtol * std::max(std::abs(b), 1e-300); }

// L(w) = K(w) P_u(w), independently of loop_systems' loop_input.
ComplexMatrix loop_gain(const LoopAnalysis& a, double w) {
  const FrequencyResponse K(a.systems.controller), P(a.systems.plant);
  return K(w) * P(w).leftCols(a.systems.m);
}

// The CSV of one SISO loop against L = K P: |L|, Re, Im, |S|, |T|, the
// unwrapped phase, and |L| = 1 with the phase margin at the gain crossover.
void check_siso_csv(const Csv& c, const LoopAnalysis& a) {
  const auto w = c.column("w [rad/s]");
  ASSERT_GT(w.size(), 500u);
  // The merged range of the figure's cases: it holds this case's.
  const report::FrequencyRange own = report::figure_range(a);
  EXPECT_LE(w.front(), own.lo * (1 + kCsvTol));
  EXPECT_GE(w.back(), own.hi * (1 - kCsvTol));
  EXPECT_DOUBLE_EQ(own.hi, a.grid.back());
  EXPECT_GE(own.lo, a.grid.front());
  EXPECT_LE(own.lo, own.hi / 1e3);
  for (std::size_t k = 1; k < w.size(); ++k) ASSERT_LT(w[k - 1], w[k]) << "row " << k;
  if (a.sampled) {
    EXPECT_NEAR(w.back(), kPi / a.Ts, kCsvTol * w.back());  // up to the Nyquist frequency
  }
  const std::size_t mag = c.col("|L| [1]"), ph = c.col("phase L [deg]"), re = c.col("Re L [1]"),
                    im = c.col("Im L [1]"), S = c.col("|S| [1]"), T = c.col("|T| [1]");
  for (std::size_t k = 0; k < c.rows.size(); k += 37) {
    const auto& r = c.rows[k];
    const std::complex<double> L = loop_gain(a, r[0])(0, 0);
    const double tol = kCsvTol;
    EXPECT_TRUE(near(r[mag], std::abs(L), tol)) << "w " << r[0] << ": " << r[mag] << " vs " << std::abs(L);
    EXPECT_NEAR(r[re], L.real(), tol * std::abs(L)) << "w " << r[0];
    EXPECT_NEAR(r[im], L.imag(), tol * std::abs(L)) << "w " << r[0];
    EXPECT_TRUE(near(r[S], 1 / std::abs(1.0 + L), tol)) << "w " << r[0];
    EXPECT_TRUE(near(r[T], std::abs(L / (1.0 + L)), tol)) << "w " << r[0];
    // The phase is arg L up to whole turns.
    const double turns = (r[ph] - std::arg(L) * 180 / kPi) / 360;
    EXPECT_NEAR(turns, std::round(turns), 1e-8) << "w " << r[0];
  }
  for (std::size_t k = 1; k < c.rows.size(); ++k)
    ASSERT_LT(std::abs(c.rows[k][ph] - c.rows[k - 1][ph]), 180) << "phase not unwrapped at w " << c.rows[k][0];
  // The marked crossings are rows of the CSV, where |L| = 1 (PM) and L < 0 real (GM).
  const design::StabilityMargins& m = a.input[0];
  ASSERT_TRUE(std::isfinite(m.pm_frequency));
  const auto& p = c.rows[c.row(m.pm_frequency)];
  EXPECT_NEAR(p[mag], 1.0, kCsvTol);
  EXPECT_NEAR(p[ph] - m.phase_margin, -180, 1e-6) << "the phase margin is measured from -180 deg";
  if (std::isfinite(m.gm_frequency)) {
    const auto& g = c.rows[c.row(m.gm_frequency)];
    EXPECT_TRUE(near(g[mag], 1 / m.gain_margin, kCsvTol)) << g[mag] << " vs GM " << m.gain_margin;
    EXPECT_LT(g[re], 0);
    EXPECT_NEAR(g[im], 0, kCsvTol * g[mag]);
  }
  // The peaks of the sensitivity figure: Ms on the |S| column.
  if (std::isfinite(a.Ms.frequency) && a.Ms.frequency > w.front()) {
    EXPECT_TRUE(near(c.rows[c.row(a.Ms.frequency)][S], a.Ms.value, 1e-7)) << "Ms " << a.Ms.value;
  }
}

void expect_png(const fs::path& p) {
  ASSERT_TRUE(fs::is_regular_file(p)) << p;
  const std::string b = read(p);
  EXPECT_EQ(b.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << p;
  EXPECT_GT(b.size(), 20000u) << p << ": too small to hold the curves";
}

struct Rendered {
  scenario::Scenario s;
  std::vector<studies::CaseAnalysis> cases;
  fs::path dir;
  std::vector<std::string> files;
};

Rendered render(const std::string& file, const std::string& name) {
  Rendered r{scenario(file), {}, fresh_dir(name) / "out", {}};
  r.cases = studies::analyze_scenario(r.s);
  report::StagedDir d(r.dir);
  r.files = report::write_loop_figures(d, r.s, r.cases);
  d.commit();
  return r;
}

const std::string kSisoHeader =
    "w [rad/s],|L| [1],phase L [deg],Re L [1],Im L [1],|S| [1],|T| [1],";

TEST(LoopFigures, CaseStudyContinuous) {
  const Rendered r = render("paper_case_study.toml", "case_study");
  ASSERT_EQ(r.cases.size(), 4u);
  std::vector<std::string> expected;
  for (const char* c : {"conventional", "diag_1_1", "diag_1_10", "diag_1_100"})
    expected.push_back(std::string(c) + "_continuous.csv");
  for (const char* f : {"bode_continuous.png", "nyquist_continuous.png", "sensitivity_continuous.png",
                        "loop_figures.gp"})
    expected.push_back(f);
  std::vector<std::string> files = r.files, on_disk;
  for (const auto& e : fs::directory_iterator(r.dir)) on_disk.push_back(e.path().filename().string());
  std::sort(files.begin(), files.end());
  std::sort(expected.begin(), expected.end());
  std::sort(on_disk.begin(), on_disk.end());
  EXPECT_EQ(files, expected);
  EXPECT_EQ(on_disk, expected);  // no sampled loop (no [sampling]), no scripts or stderr left
  for (const char* f : {"bode_continuous.png", "nyquist_continuous.png", "sensitivity_continuous.png"})
    expect_png(r.dir / f);
  EXPECT_EQ(std::distance(fs::directory_iterator(r.dir.parent_path()), fs::directory_iterator()), 1);
  for (const studies::CaseAnalysis& c : r.cases) {
    SCOPED_TRACE(c.name);
    const std::string text = read(r.dir / report::loop_csv_path(c.name, c.continuous));
    EXPECT_EQ(text.substr(0, text.find('\n')),
              kSisoHeader + "|S_o| [1],|T_o| [1],|noise->u| [u/y],|d->y| [y/d]");
    check_siso_csv(parse_csv(text), c.continuous);
  }
  const std::string gp = read(r.dir / "loop_figures.gp");
  EXPECT_NE(gp.find("paper\\_case\\_study: continuous loop"), std::string::npos);
  EXPECT_NE(gp.find("diag(1,10): GM "), std::string::npos);
  EXPECT_NE(gp.find("frequency [rad/s]"), std::string::npos);
  EXPECT_NE(gp.find("|L| [dB]"), std::string::npos);
  EXPECT_NE(gp.find("phase [deg]"), std::string::npos);
}

TEST(LoopFigures, IwpContinuousAndSampled) {
  const Rendered r = render("paper_iwp.toml", "iwp");
  ASSERT_EQ(r.cases.size(), 3u);
  for (const char* kind : {"continuous", "sampled"})
    for (const char* fig : {"bode", "nyquist", "sensitivity"})
      expect_png(r.dir / (std::string(fig) + "_" + kind + ".png"));
  for (const studies::CaseAnalysis& c : r.cases) {
    ASSERT_TRUE(c.sampled);
    for (const LoopAnalysis* a : {&c.continuous, &*c.sampled}) {
      SCOPED_TRACE(c.name + " " + report::loop_kind(*a));
      const std::string text = read(r.dir / report::loop_csv_path(c.name, *a));
      // z = [y; x] (the measured Gamma term): S_o and T_o are 3 x 3.
      EXPECT_EQ(text.substr(0, text.find('\n')),
                kSisoHeader + "sigma_max S_o [1],sigma_min S_o [1],sigma_max T_o [1],sigma_min T_o [1],"
                              "|noise->u| [u/y],|d->y| [y/d]");
      const Csv csv = parse_csv(text);
      check_siso_csv(csv, *a);
      // The output sensitivity against (I + P K)^-1, independently.
      const FrequencyResponse K(a->systems.controller), P(a->systems.plant);
      for (std::size_t k = 0; k < csv.rows.size(); k += 101) {
        const double w = csv.rows[k][0];
        const ComplexMatrix Lo = P(w).leftCols(a->systems.m) * K(w);
        const ComplexMatrix So = (ComplexMatrix::Identity(3, 3) + Lo).inverse();
        const auto sv = Eigen::JacobiSVD<ComplexMatrix>(So).singularValues();
        EXPECT_TRUE(near(csv.rows[k][csv.col("sigma_max S_o [1]")], sv(0), 1e-8)) << "w " << w;
      }
    }
  }
  const std::string gp = read(r.dir / "loop_figures.gp");
  EXPECT_NE(gp.find("paper\\_iwp: sampled loop, T_s = 0.001 s"), std::string::npos);
  EXPECT_NE(gp.find("π/T_s"), std::string::npos);  // the Nyquist frequency line
  EXPECT_NE(gp.find("[1,20]: GM "), std::string::npos);
}

TEST(LoopFigures, MimoLoopAtATimeColumns) {
  // Three carts (m = 3): the singular values of L and each l_i = 1/[S]_ii - 1,
  // against S = (I + K P)^-1 computed here; |l_i| = 1 at input i's PM frequency.
  const scenario::Scenario s = scenario::load_scenario(std::string(ADRC_SOURCE_DIR) + "/scenarios/examples/three_carts_mimo.toml");
  const auto cases = studies::analyze_scenario(s, s.cases.front().name);
  const LoopAnalysis& a = cases.front().continuous;
  ASSERT_EQ(a.systems.m, 3);
  const Csv c = parse_csv(report::loop_csv(a, report::figure_range(a)));
  EXPECT_EQ(c.header[1], "sigma_max L [1]");
  EXPECT_EQ(c.header[2], "sigma_min L [1]");
  EXPECT_EQ(c.header[3], "|l_1| [1]");
  EXPECT_EQ(c.header[4], "phase l_1 [deg]");
  for (std::size_t k = 0; k < c.rows.size(); k += 53) {
    const double w = c.rows[k][0];
    const ComplexMatrix L = loop_gain(a, w);
    const ComplexMatrix S = (ComplexMatrix::Identity(3, 3) + L).inverse();
    const auto sv = Eigen::JacobiSVD<ComplexMatrix>(L).singularValues();
    EXPECT_TRUE(near(c.rows[k][c.col("sigma_max L [1]")], sv(0), 1e-8)) << "w " << w;
    EXPECT_TRUE(near(c.rows[k][c.col("sigma_min L [1]")], sv(2), 1e-8)) << "w " << w;
    for (int i = 0; i < 3; ++i) {
      const std::complex<double> l = 1.0 / S(i, i) - 1.0;
      const std::string n = "l_" + std::to_string(i + 1);
      EXPECT_TRUE(near(c.rows[k][c.col("|" + n + "| [1]")], std::abs(l), 1e-8)) << n << " at w " << w;
    }
  }
  for (int i = 0; i < 3; ++i) {
    const double wpm = a.input[static_cast<std::size_t>(i)].pm_frequency;
    ASSERT_TRUE(std::isfinite(wpm));
    EXPECT_NEAR(c.rows[c.row(wpm)][c.col("|l_" + std::to_string(i + 1) + "| [1]")], 1.0, kCsvTol);
  }
}

TEST(LoopFigures, FailuresLeaveNothingBehind) {
  const scenario::Scenario s = scenario("paper_case_study.toml");
  const auto cases = studies::analyze_scenario(s, "diag(1,10)");
  const fs::path root = fresh_dir("loop_fail");
  // The output folder's parent does not exist.
  EXPECT_THROW(report::StagedDir(root / "missing" / "out"), report::OutputError);
  EXPECT_FALSE(fs::exists(root / "missing"));
  // gnuplot cannot be started (not on PATH): the CSVs already staged are
  // removed with the staging folder, and a previous report stays as it was.
  fs::create_directories(root / "out");
  std::ofstream(root / "out" / "marker") << "previous report";
  const std::string path = getenv("PATH") ? getenv("PATH") : "";
  setenv("PATH", (root / "no-gnuplot-here").c_str(), 1);
  try {
    report::StagedDir d(root / "out");
    report::write_loop_figures(d, s, cases);
    d.commit();
    ADD_FAILURE() << "expected OutputError";
  } catch (const report::OutputError& e) {
    EXPECT_NE(std::string(e.what()).find("gnuplot"), std::string::npos) << e.what();
  }
  setenv("PATH", path.c_str(), 1);
  std::vector<std::string> left;
  for (const auto& e : fs::directory_iterator(root)) left.push_back(e.path().filename().string());
  EXPECT_EQ(left, std::vector<std::string>{"out"});
  left.clear();
  for (const auto& e : fs::directory_iterator(root / "out")) left.push_back(e.path().filename().string());
  EXPECT_EQ(left, std::vector<std::string>{"marker"});
}

}  // namespace

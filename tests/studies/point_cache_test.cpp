// Resuming a study from its cache (studies/point_cache.hpp): the table is the
// uncached run's byte for byte, whether every point, some or none are cached;
// a key changes with anything the rows depend on, so nothing is reused
// across a different case, option or (for adrc robust) a different nominal
// controller; a damaged entry is computed again.
#include "adrc/studies/point_cache.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "adrc/scenario/scenario_paths.hpp"
#include "adrc/studies/robust.hpp"
#include "adrc/studies/sweep.hpp"
#include "studies_test_util.hpp"

namespace adrc::studies {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const std::string kScenario =
    "name = \"lin\"\n"
    "[plant]\nA = [[0, 1], [0.025, 0.025]]\nB_u = [[0], [10]]\nB_f = [[0], [1]]\nC = [[1, 0]]\n"
    "[lq]\nQ = [[20, 0], [0, 1]]\nR = [[100]]\n"
    "[observer]\nbandwidth = 400.0\n"
    "[compensator]\n[[compensator.Gamma]]\nname = \"g\"\nvalue = [[1, 0], [0, 10]]\n"
    "[simulation]\nT = 1.0\nh = 1e-3\nintegrator = \"dopri5\"\n"
    "[[simulation.disturbance]]\nname = \"sin\"\nterms = [{kind = \"sine\", amp = 2.0, omega = 1.0}]\n"
    "[[simulation.disturbance]]\nname = \"pulse\"\nterms = [{kind = \"pulse\", amp = 1.0, t0 = 0.1, t1 = 0.5}]\n";

std::vector<fs::path> entries(const fs::path& dir) {
  std::vector<fs::path> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

struct CacheDir : ::testing::Test {
  fs::path dir = fs::temp_directory_path() / ("adrc_point_cache_" + std::to_string(::getpid()) + "_" +
                                              ::testing::UnitTest::GetInstance()->current_test_info()->name());
  void SetUp() override { fs::remove_all(dir); }
  void TearDown() override { fs::remove_all(dir); }
};

scenario::SweepSpec grid() {
  scenario::SweepSpec s;
  s.axes = {scenario::parse_vary("compensator.Gamma[g].value[1][1]=0..40:5"), scenario::parse_vary("lq.R[0][0]=10,100")};
  return s;
}

TEST_F(CacheDir, SweepResumesByteForByte) {
  StudyOptions plain;
  const std::string whole = to_json(run_sweep(kScenario, "s.toml", grid(), plain)).dump();
  StudyOptions o;
  o.cache = dir.string();
  EXPECT_EQ(to_json(run_sweep(kScenario, "s.toml", grid(), o)).dump(), whole);
  std::vector<fs::path> e = entries(dir);
  EXPECT_EQ(e.size(), 10u);  // one per point, each with both disturbances' rows
  // lose four entries, damage one: the re-run computes those five again, and only those
  for (std::size_t k = 0; k < 4; ++k) fs::remove(e[k]);
  std::ofstream(e[4]) << "{ not json";
  const auto before = fs::last_write_time(e[7]);
  EXPECT_EQ(to_json(run_sweep(kScenario, "s.toml", grid(), o)).dump(), whole);
  EXPECT_EQ(entries(dir).size(), 10u);
  EXPECT_EQ(fs::last_write_time(e[7]), before);  // read, not rewritten
  // a point shared with another sweep (R = 100, Gamma = 20) is read from the cache
  scenario::SweepSpec other;
  other.axes = {scenario::parse_vary("compensator.Gamma[g].value[1][1]=20"), scenario::parse_vary("lq.R[0][0]=100,1000")};
  const std::string o2 = to_json(run_sweep(kScenario, "s.toml", other, o)).dump();
  EXPECT_EQ(o2, to_json(run_sweep(kScenario, "s.toml", other, plain)).dump());
  EXPECT_EQ(entries(dir).size(), 11u);  // only R = 1000 is new
}

TEST_F(CacheDir, KeysChangeWithWhatTheRowsDependOn) {
  StudyOptions o;
  o.cache = dir.string();
  run_sweep(kScenario, "s.toml", grid(), o);
  o.disturbance = "sin";  // other rows: other keys
  run_sweep(kScenario, "s.toml", grid(), o);
  EXPECT_EQ(entries(dir).size(), 20u);
  o.analysis = false;
  run_sweep(kScenario, "s.toml", grid(), o);
  EXPECT_EQ(entries(dir).size(), 30u);
}

TEST_F(CacheDir, RobustKeysIncludeTheNominalController) {
  // The same sampled plants under another nominal design (R = 50): the
  // controller differs, so no sample may be reused.
  const std::string unc = "[uncertainty]\nsamples = 6\nseed = 2\n[[uncertainty.parameter]]\n"
                          "key = \"simulation.disturbance[sin].terms[0].amp\"\nuniform = [1.0, 3.0]\n";
  const std::string a = kScenario + unc;
  const std::string b = scenario::set_numeric(a, {{"lq.R[0][0]", 50.0}});
  StudyOptions o;
  o.cache = dir.string();
  o.disturbance = "sin";
  const std::string ta = to_json(run_robust(a, "a.toml", robust_spec(a, "a.toml"), o)).dump();
  EXPECT_EQ(entries(dir).size(), 6u);
  const std::string tb = to_json(run_robust(b, "b.toml", robust_spec(b, "b.toml"), o)).dump();
  EXPECT_EQ(entries(dir).size(), 12u);
  StudyOptions plain;
  plain.disturbance = "sin";
  EXPECT_EQ(tb, to_json(run_robust(b, "b.toml", robust_spec(b, "b.toml"), plain)).dump());
  EXPECT_NE(ta, tb);
}

TEST_F(CacheDir, AFileIsNotAFolder) {
  fs::create_directories(dir);
  std::ofstream(dir / "f") << "x";
  StudyOptions o;
  o.cache = (dir / "f").string();
  EXPECT_THAT(test::error_of([&] { run_sweep(kScenario, "s.toml", grid(), o); }),
              HasSubstr("--cache \"" + (dir / "f").string() + "\": cannot create the folder"));
}

}  // namespace
}  // namespace adrc::studies

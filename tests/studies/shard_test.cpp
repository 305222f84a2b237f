// Shards: K/N splits [0, P) into N contiguous ranges that partition it (for
// any P and N, checked exhaustively for small ones), and the shards' tables
// merge, in any order, to the unsharded sweep's, byte for byte.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "adrc/studies/shard.hpp"
#include "adrc/studies/sweep.hpp"
#include "studies_test_util.hpp"

namespace adrc::studies {
namespace {

using ::testing::HasSubstr;
using test::error_of;

TEST(Shard, RangesPartitionThePoints) {
  for (std::size_t p = 0; p <= 40; ++p)
    for (std::size_t n = 1; n <= 45; ++n) {
      std::size_t next = 0;
      for (std::size_t k = 0; k < n; ++k) {
        const auto [first, last] = shard_range(p, {k, n});
        ASSERT_EQ(first, next) << p << " points, shard " << k << "/" << n;
        ASSERT_LE(last - first, p / n + 1);  // balanced: sizes differ by at most one
        ASSERT_GE(last - first, p / n);
        next = last;
      }
      ASSERT_EQ(next, p);
    }
  // the largest sweep over the most shards: no overflow
  const std::size_t P = scenario::kMaxSweepPoints, N = kMaxShards;
  EXPECT_EQ(shard_range(P, {N - 1, N}).second, P);
  EXPECT_EQ(shard_range(P, {N / 2, N}).first, P / 2);
}

TEST(Shard, ParseNamesTheToken) {
  const Shard s = parse_shard("3/8");
  EXPECT_EQ(s.index, 3u);
  EXPECT_EQ(s.count, 8u);
  EXPECT_THAT(error_of([] { parse_shard("3"); }), HasSubstr("found no '/'"));
  EXPECT_THAT(error_of([] { parse_shard("x/8"); }), HasSubstr("K \"x\""));
  EXPECT_THAT(error_of([] { parse_shard("1/"); }), HasSubstr("N \"\""));
  EXPECT_THAT(error_of([] { parse_shard("-1/8"); }), HasSubstr("K \"-1\""));
  EXPECT_THAT(error_of([] { parse_shard("8/8"); }), HasSubstr("K = 8, expected 0 <= K < N = 8"));
  EXPECT_THAT(error_of([] { parse_shard("0/0"); }), HasSubstr("N = 0"));
  EXPECT_THAT(error_of([] { parse_shard("0/99999999999"); }), HasSubstr("expected N <= 4294967296"));
}

const char* kScenario =
    "name = \"lin\"\n"
    "[plant]\nA = [[0, 1], [0.025, 0.025]]\nB_u = [[0], [10]]\nB_f = [[0], [1]]\nC = [[1, 0]]\n"
    "[lq]\nQ = [[20, 0], [0, 1]]\nR = [[100]]\n"
    "[observer]\nbandwidth = 400.0\n"
    "[compensator]\n[[compensator.Gamma]]\nname = \"g\"\nvalue = [[1, 0], [0, 10.0]]\n"
    "[simulation]\nT = 1.0\nh = 1e-3\n"
    "[[simulation.disturbance]]\nname = \"pulse\"\nterms = [{kind = \"pulse\", amp = 1.0, t0 = 0.1, t1 = 0.5}]\n";

TEST(Shard, MergedShardsAreTheWholeSweepByteForByte) {
  scenario::SweepSpec spec;
  spec.axes = {scenario::parse_vary("compensator.Gamma[g].value[1][1]=0..100:5"), scenario::parse_vary("lq.R[0][0]=1,10")};
  const ResultTable whole = run_sweep(kScenario, "s.toml", spec, {});
  const std::string csv = to_csv(whole), json = to_json(whole).dump(1);
  std::mt19937 rng(7);
  for (std::size_t n : {1u, 2u, 3u, 7u, 10u, 13u}) {  // 13 > 10 points: empty shards
    std::vector<ResultTable> parts;
    std::vector<std::string> names;
    for (std::size_t k = 0; k < n; ++k) {
      StudyOptions o;
      std::tie(o.first, o.last) = shard_range(10, {k, n});
      parts.push_back(run_sweep(kScenario, "s.toml", spec, o));
      names.push_back("shard" + std::to_string(k));
    }
    std::vector<std::size_t> order(n);
    for (std::size_t i = 0; i < n; ++i) order[i] = i;
    std::shuffle(order.begin(), order.end(), rng);
    std::vector<ResultTable> shuffled, from_csv;
    std::vector<std::string> shuffled_names;
    for (std::size_t i : order) {
      shuffled.push_back(read_table(to_json(parts[i]).dump(), names[i]));
      from_csv.push_back(read_table(to_csv(parts[i]), names[i]));
      shuffled_names.push_back(names[i]);
    }
    EXPECT_EQ(to_json(merge_tables(shuffled, shuffled_names)).dump(1), json) << n << " shards";
    EXPECT_EQ(to_csv(merge_tables(from_csv, shuffled_names, 10)), csv) << n << " shards, CSV";
  }
}

TEST(Shard, MergeRefusesGapsOverlapsAndOtherSweeps) {
  scenario::SweepSpec spec;
  spec.axes = {scenario::parse_vary("compensator.Gamma[g].value[1][1]=0..100:6")};
  std::vector<ResultTable> p;
  for (std::size_t k = 0; k < 3; ++k) {
    StudyOptions o;
    std::tie(o.first, o.last) = shard_range(6, {k, 3});
    p.push_back(run_sweep(kScenario, "s.toml", spec, o));
  }
  EXPECT_THAT(error_of([&] { merge_tables({p[0], p[2]}, {"a", "c"}); }),
              HasSubstr("points [2, 4) are in no table (a ends at 2, c starts at 4)"));
  EXPECT_THAT(error_of([&] { merge_tables({p[0], p[1]}, {"a", "b"}); }), HasSubstr("points [4, 6) of the 6 are in no table"));
  EXPECT_THAT(error_of([&] { merge_tables({p[0], p[1], p[1], p[2]}, {"a", "b", "b2", "c"}); }),
              HasSubstr("points [2, 4) are in two tables: b and b2"));
  scenario::SweepSpec other;
  other.axes = {scenario::parse_vary("compensator.Gamma[g].value[1][1]=0..50:6")};
  StudyOptions o;
  std::tie(o.first, o.last) = shard_range(6, {1, 3});
  const ResultTable q = run_sweep(kScenario, "s.toml", other, o);
  EXPECT_THAT(error_of([&] { merge_tables({p[0], q, p[2]}, {"a", "q", "c"}); }),
              HasSubstr("q and a are not shards of one sweep: their \"axes\" differs"));
  scenario::SweepSpec two;
  two.axes = {spec.axes[0], scenario::parse_vary("lq.R[0][0]=1")};
  const ResultTable r = run_sweep(kScenario, "s.toml", two, o);
  EXPECT_THAT(error_of([&] { merge_tables({p[0], r}, {"a", "r"}); }), HasSubstr("r and a are not shards of one sweep"));
  // CSV carries no point count: a missing last shard shows only with points given
  const ResultTable c0 = read_table(to_csv(p[0]), "a.csv"), c1 = read_table(to_csv(p[1]), "b.csv");
  EXPECT_EQ(merge_tables({c0, c1}, {"a.csv", "b.csv"}).rows(), 4u);
  EXPECT_THAT(error_of([&] { merge_tables({c0, c1}, {"a.csv", "b.csv"}, 6); }), HasSubstr("points [4, 6) of the 6"));
  EXPECT_THAT(error_of([&] { merge_tables({}, {}); }), HasSubstr("no tables"));
}

}  // namespace
}  // namespace adrc::studies

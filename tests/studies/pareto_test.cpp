// Pareto fronts (studies/pareto.hpp): the front against a brute-force O(n^2)
// reference on seeded random point sets (2 and 3 objectives, with ties and
// exact duplicates), the properties of a front, the knee on fronts where it
// is known in closed form, and the filtering of a table (status, --where,
// --subject-to, NaN objectives, maximized objectives). Fronts are compared
// exactly (index sets); the knee's closed forms have no tolerance (an index).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <tuple>
#include <utility>

#include "adrc/studies/pareto.hpp"

namespace {

using namespace adrc::studies;
using ::testing::ElementsAre;
using ::testing::HasSubstr;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool dominates(const std::vector<double>& v, std::size_t k, std::size_t a, std::size_t b) {
  bool strict = false;
  for (std::size_t j = 0; j < k; ++j) {
    if (v[a * k + j] > v[b * k + j]) return false;
    strict = strict || v[a * k + j] < v[b * k + j];
  }
  return strict;
}

// The front by definition, in index order.
std::vector<std::size_t> brute_force(const std::vector<double>& v, std::size_t k) {
  const std::size_t n = v.size() / k;
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < n; ++i) {
    bool dominated = false;
    for (std::size_t j = 0; j < n && !dominated; ++j) dominated = dominates(v, k, j, i);
    if (!dominated) out.push_back(i);
  }
  return out;
}

// n points of k objectives: integers in [0, levels) (ties and duplicates when
// levels is small), or uniform in [0, 1) when levels is 0.
std::vector<double> random_points(std::mt19937& rng, std::size_t n, std::size_t k, int levels) {
  std::uniform_int_distribution<int> level(0, std::max(levels - 1, 0));
  std::uniform_real_distribution<double> unit(0, 1);
  std::vector<double> v(n * k);
  for (double& x : v) x = levels ? level(rng) : unit(rng);
  return v;
}

TEST(Pareto, MatchesBruteForceOnRandomSets) {
  std::mt19937 rng(20220417);
  for (const std::size_t k : {2u, 3u})
    for (const int levels : {0, 3, 5, 20})
      for (const std::size_t n : {1u, 2u, 7u, 50u, 300u}) {
        const std::vector<double> v = random_points(rng, n, k, levels);
        std::vector<std::size_t> front = non_dominated(v, k);
        // In lexicographic order of the objectives.
        for (std::size_t i = 1; i < front.size(); ++i) {
          const auto a = v.begin() + static_cast<std::ptrdiff_t>(front[i - 1] * k);
          const auto b = v.begin() + static_cast<std::ptrdiff_t>(front[i] * k);
          EXPECT_FALSE(std::lexicographical_compare(b, b + static_cast<std::ptrdiff_t>(k), a,
                                                    a + static_cast<std::ptrdiff_t>(k)));
        }
        std::sort(front.begin(), front.end());
        EXPECT_EQ(front, brute_force(v, k)) << "k " << k << ", levels " << levels << ", n " << n;
      }
}

TEST(Pareto, FrontProperties) {
  std::mt19937 rng(7);
  for (const std::size_t k : {2u, 3u}) {
    const std::vector<double> v = random_points(rng, 2000, k, 30);
    const std::vector<std::size_t> front = non_dominated(v, k);
    std::vector<bool> on(v.size() / k, false);
    for (const std::size_t i : front) on[i] = true;
    for (const std::size_t f : front)  // no front point is dominated by any point
      for (std::size_t j = 0; j < on.size(); ++j) ASSERT_FALSE(dominates(v, k, j, f));
    for (std::size_t i = 0; i < on.size(); ++i) {  // every other point is dominated by a front point
      if (on[i]) continue;
      ASSERT_TRUE(std::any_of(front.begin(), front.end(), [&](std::size_t f) { return dominates(v, k, f, i); }));
    }
  }
}

TEST(Pareto, DuplicatesAllKept) {
  // (1,1) twice, (0,2) once, (2,0) dominated by nothing, (1,2) dominated.
  const std::vector<double> v = {1, 1, 0, 2, 1, 1, 2, 0, 1, 2};
  EXPECT_THAT(non_dominated(v, 2), ElementsAre(1u, 0u, 2u, 3u));
  const std::vector<double> same = {5, 5, 5, 5, 5, 5, 5, 5, 5};
  EXPECT_THAT(non_dominated(same, 3), ElementsAre(0u, 1u, 2u));
}

TEST(Pareto, LargeFrontsAreFast) {
  // 1e5 points all on the front (the plane x + y + z = 1; the line x + y = 1):
  // O(n^2) would take minutes; the bound (5 s) only catches that.
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> unit(0, 1);
  // On a grid of 2^-20, so that the last objective, 1 - the others, is exact.
  const auto grid = [](double x) { return std::floor(x * (1 << 20)) / (1 << 20); };
  for (const std::size_t k : {2u, 3u}) {
    const std::size_t n = 100000;
    std::vector<double> v;
    for (std::size_t i = 0; i < n; ++i) {
      const double a = grid(unit(rng)), b = k == 3 ? grid(unit(rng) * (1 - a)) : 0.0;
      if (k == 3)
        v.insert(v.end(), {a, b, 1 - a - b});
      else
        v.insert(v.end(), {a, 1 - a});
    }
    const auto t0 = std::chrono::steady_clock::now();
    const std::vector<std::size_t> front = non_dominated(v, k);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_EQ(front.size(), n);
    EXPECT_LT(s, 5.0) << "k " << k;
    RecordProperty(k == 2 ? "seconds_2" : "seconds_3", std::to_string(s));
  }
}

TEST(Pareto, KneeOnHyperbola) {
  // y = 1/x at x = 1/4 ... 4, symmetric under x <-> y: the knee is x = 1.
  std::vector<double> v;
  for (const double x : {0.25, 1.0 / 3, 0.5, 1.0, 2.0, 3.0, 4.0}) v.insert(v.end(), {x, 1 / x});
  EXPECT_EQ(knee_point(v, 2), 3u);
}

TEST(Pareto, KneeOnConvexPolyline) {
  // Normalized: (0,1), (0.1,0.3), (0.2,0.1), (1,0): the sums 1, 0.4, 0.3, 1.
  EXPECT_EQ(knee_point({0, 10, 1, 3, 2, 1, 10, 0}, 2), 2u);
}

TEST(Pareto, KneeOfSmallAndStraightFronts) {
  EXPECT_EQ(knee_point({3, 4}, 2), 0u);           // one point
  EXPECT_EQ(knee_point({0, 1, 1, 0}, 2), 0u);     // two: equally near the utopia point, the first
  EXPECT_EQ(knee_point({0, 2, 1, 1, 2, 0}, 2), 1u);  // a straight front: nearest the utopia point
  EXPECT_EQ(knee_point({0, 3, 2, 2, 3, 0}, 2), 1u);  // concave: nearest the utopia point, (2/3, 2/3)
}

TEST(Pareto, KneeOfThreeObjectives) {
  // The simplex x + y + z = 1 on a grid of 1/6: nearest the utopia point is (1/3, 1/3, 1/3).
  std::vector<double> v;
  std::size_t centre = 0;
  for (int i = 0; i <= 6; ++i)
    for (int j = 0; i + j <= 6; ++j) {
      if (i == 2 && j == 2) centre = v.size() / 3;
      v.insert(v.end(), {i / 6.0, j / 6.0, (6 - i - j) / 6.0});
    }
  EXPECT_EQ(knee_point(v, 3), centre);
}

TEST(Pareto, Objectives) {
  const auto o = parse_objectives("IAE, max:disk_margin ,min:compensator.Gamma[diag(1,10)].value[1][1]", "--minimize");
  ASSERT_EQ(o.size(), 3u);
  EXPECT_EQ(o[0].column, "IAE");
  EXPECT_FALSE(o[0].maximize);
  EXPECT_EQ(o[1].column, "disk_margin");
  EXPECT_TRUE(o[1].maximize);
  EXPECT_EQ(o[2].column, "compensator.Gamma[diag(1,10)].value[1][1]");
  const auto error = [](const std::string& list) {
    try {
      parse_objectives(list, "--minimize");
    } catch (const TableError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_THAT(error("iae"), HasSubstr("--minimize \"iae\": 1 objective; expected 2 or 3"));
  EXPECT_THAT(error("a,b,c,d"), HasSubstr("--minimize \"a,b,c,d\": 4 objectives; expected 2 or 3"));
  EXPECT_THAT(error("a,,b"), HasSubstr("objective 2 is empty"));
  EXPECT_THAT(error("a,max:"), HasSubstr("objective 2 is empty"));
}

// A table of rows (status, disturbance, Ms, iae, u).
ResultTable table(const std::vector<std::tuple<std::string, std::string, double, double, double>>& rows) {
  ResultTable t;
  for (const auto& [name, kind] : {std::pair{"point", Column::Kind::number}, {"gain", Column::Kind::number},
                                   {"case", Column::Kind::text}, {"disturbance", Column::Kind::text},
                                   {"status", Column::Kind::text}, {"Ms", Column::Kind::number},
                                   {"iae", Column::Kind::number}, {"int_u2", Column::Kind::number}})
    t.add_column(name, kind);
  for (const auto& [status, d, ms, iae, u] : rows) {
    const std::size_t r = t.add_row();
    t.set(r, 0, static_cast<double>(r));
    t.set(r, 1, 10.0 * static_cast<double>(r));
    t.set(r, 2, std::string("c"));
    t.set(r, 3, d);
    t.set(r, 4, status);
    t.set(r, 5, ms);
    t.set(r, 6, iae);
    t.set(r, 7, u);
  }
  return t;
}

TEST(Pareto, FrontOfATable) {
  const ResultTable t = table({
      {"ok", "sin", 1.2, 3, 1},        // 0 front
      {"ok", "sin", 1.3, 1, 3},        // 1 front
      {"ok", "sin", 1.4, 2, 2},        // 2 front (knee)
      {"ok", "sin", 1.1, 3, 3},        // 3 dominated
      {"unstable", "sin", 1.1, 0, 0},  // 4 not ok
      {"ok", "pulse", 1.1, 0, 0},      // 5 --where
      {"ok", "sin", 3.0, 0.5, 0.5},    // 6 --subject-to
      {"ok", "sin", 1.0, kNaN, 0},     // 7 NaN objective
      {"ok", "sin", kNaN, 0, 0},       // 8 NaN in a constraint: fails it
  });
  ParetoOptions o;
  o.objectives = parse_objectives("IAE,Int_U2", "--minimize");
  o.where = parse_constraints("disturbance == sin", "--where");
  o.subject_to = parse_constraints("Ms <= 2, int_u2 >= 0", "--subject-to");
  const ParetoResult r = pareto_front(t, o);
  EXPECT_EQ(r.objectives[0].column, "iae");
  EXPECT_EQ(r.objectives[1].column, "int_u2");
  EXPECT_EQ(r.rows, 9u);
  EXPECT_THAT(r.candidates, ElementsAre(0u, 1u, 2u, 3u));
  EXPECT_THAT(r.front, ElementsAre(1u, 2u, 0u));  // by iae
  EXPECT_EQ(r.knee, 1u);
  EXPECT_THAT(r.dominated, ElementsAre(3u));
  EXPECT_EQ(r.count(Rejection::status), 1u);
  EXPECT_EQ(r.count(Rejection::where), 1u);
  EXPECT_EQ(r.count(Rejection::subject_to), 2u);
  EXPECT_EQ(r.count(Rejection::objective), 1u);
  EXPECT_THAT(r.count_by_comparison(Rejection::subject_to), ElementsAre(2u, 0u));
  EXPECT_EQ(r.rejection_summary(),
            "of 9 rows, 1 is not ok (status), --where \"disturbance == sin\" removed 1, --subject-to \"Ms <= 2, "
            "int_u2 >= 0\" removed 2 (Ms <= 2: 2, int_u2 >= 0: 0), 1 had a missing (NaN) objective");
  EXPECT_THAT(parameter_columns(t), ElementsAre("gain"));
}

TEST(Pareto, MaximizedObjective) {
  const ResultTable t = table({{"ok", "sin", 1.2, 1, 0}, {"ok", "sin", 1.5, 2, 0}, {"ok", "sin", 1.1, 3, 0}});
  ParetoOptions o;
  o.objectives = parse_objectives("iae,max:Ms", "--minimize");
  const ParetoResult r = pareto_front(t, o);
  EXPECT_THAT(r.front, ElementsAre(0u, 1u));  // row 2: worse iae and lower Ms than row 1
  EXPECT_THAT(r.dominated, ElementsAre(2u));
}

TEST(Pareto, UnknownObjectiveListsNumericColumns) {
  const ResultTable t = table({{"ok", "sin", 1, 1, 1}});
  ParetoOptions o;
  o.objectives = parse_objectives("iae,foo", "--minimize");
  try {
    pareto_front(t, o);
    FAIL() << "no error";
  } catch (const TableError& e) {
    EXPECT_STREQ(e.what(), "objective \"foo\": no such column; the numeric columns are: point, gain, Ms, iae, int_u2");
  }
  o.objectives = parse_objectives("iae,case", "--minimize");
  EXPECT_THROW(pareto_front(t, o), TableError);
}

TEST(Pareto, NoCandidates) {
  const ResultTable t = table({{"design", "sin", 1, 1, 1}, {"ok", "sin", 1, kNaN, 1}});
  ParetoOptions o;
  o.objectives = parse_objectives("iae,int_u2", "--minimize");
  const ParetoResult r = pareto_front(t, o);
  EXPECT_TRUE(r.front.empty());
  EXPECT_TRUE(r.candidates.empty());
  EXPECT_EQ(r.rejection_summary(), "of 2 rows, 1 is not ok (status), 1 had a missing (NaN) objective");
}

}  // namespace

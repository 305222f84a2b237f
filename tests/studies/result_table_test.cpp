// The result table's CSV and JSON: numbers read back bit for bit (the exact
// comparison is the point: a sweep's rows must survive a file), text quoted,
// and every malformed input refused with its source and line.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstring>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

#include "adrc/studies/result_table.hpp"

namespace adrc::studies {
namespace {

using ::testing::HasSubstr;

std::uint64_t bits(double x) {
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}
double from_bits(std::uint64_t b) {
  double x;
  std::memcpy(&x, &b, sizeof x);
  return x;
}
using Kind = Column::Kind;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const TableError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no TableError";
  return "";
}

// Random doubles over the whole range: any bit pattern that is not a NaN, and the edge values.
ResultTable random_table(std::uint64_t seed, std::size_t rows) {
  std::mt19937_64 rng(seed);
  const double edges[] = {0.0, -0.0, kInf, -kInf, 5e-324, -5e-324, std::numeric_limits<double>::max(),
                          std::numeric_limits<double>::min(), 0.1, 1e23, kNaN};
  ResultTable t;
  t.add_column("a", Kind::number);
  t.add_column("name, with \"quotes\"", Kind::text);
  t.add_column("b[1]", Kind::number);
  const char* texts[] = {"ok", "diag(1,10)", "say \"hi\"", "two\nlines", "", "x,y", " spaced ", "1", "inf"};
  for (std::size_t r = 0; r < rows; ++r) {
    const std::size_t i = t.add_row();
    double v;
    do v = from_bits(rng()); while (std::isnan(v));
    t.set(i, 0, r < std::size(edges) ? edges[r] : v);
    t.set(i, 1, std::string(texts[rng() % std::size(texts)]) + (r % 3 ? "" : "x"));
    t.set(i, 2, std::ldexp(static_cast<double>(rng() >> 11), static_cast<int>(rng() % 200) - 100));
  }
  return t;
}

void expect_same(const ResultTable& a, const ResultTable& b) {
  ASSERT_EQ(a.columns(), b.columns());
  ASSERT_EQ(a.rows(), b.rows());
  for (std::size_t c = 0; c < a.columns(); ++c) {
    EXPECT_EQ(a.column(c).name, b.column(c).name);
    ASSERT_EQ(a.column(c).kind, b.column(c).kind) << a.column(c).name;
    for (std::size_t r = 0; r < a.rows(); ++r) {
      if (a.column(c).kind == Kind::text) {
        EXPECT_EQ(a.column(c).texts[r], b.column(c).texts[r]);
      } else {
        const double x = a.column(c).numbers[r], y = b.column(c).numbers[r];
        if (std::isnan(x))
          EXPECT_TRUE(std::isnan(y)) << "row " << r;
        else  // bit for bit, so -0.0 and 0.0 differ
          EXPECT_EQ(bits(x), bits(y)) << "row " << r << ": " << x;
      }
    }
  }
}

TEST(ResultTable, CsvRoundTripsBitForBit) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const ResultTable t = random_table(seed, 300);
    expect_same(t, read_table(to_csv(t), "t.csv"));
  }
}

TEST(ResultTable, JsonRoundTripsBitForBitAndKeepsInfinity) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    ResultTable t = random_table(seed, 300);
    t.meta["scenario"] = "s";
    const ResultTable back = read_table(to_json(t).dump(1), "t.json");
    expect_same(t, back);
    EXPECT_EQ(back.meta["scenario"], "s");
  }
  ResultTable t;
  t.add_column("gm", Kind::number);
  t.set(t.add_row(), 0, kInf);
  t.set(t.add_row(), 0, kNaN);
  const auto j = to_json(t);
  EXPECT_EQ(j["rows"][0]["gm"], "inf");
  EXPECT_TRUE(j["rows"][1]["gm"].is_null());
}

TEST(ResultTable, CsvQuotesOnlyWhatNeedsIt) {
  ResultTable t;
  t.add_column("point", Kind::number);
  t.add_column("compensator.Gamma[diag(1,10)].value[1][1]", Kind::number);
  t.add_column("case", Kind::text);
  const std::size_t r = t.add_row();
  t.set(r, 0, 3.0);
  t.set(r, 1, 0.1);
  t.set(r, 2, std::string("say \"x\""));
  EXPECT_EQ(to_csv(t), "point,\"compensator.Gamma[diag(1,10)].value[1][1]\",case\n3,0.1,\"say \"\"x\"\"\"\n");
}

// An empty or numeric-looking text is quoted, so that an all-empty text
// column (a sweep's reasons when every row is ok) reads back as text.
TEST(ResultTable, TextThatLooksLikeANumberOrMissingStaysText) {
  ResultTable t;
  t.add_column("reason", Kind::text);
  t.add_column("case", Kind::text);
  t.add_column("spectral_radius", Kind::number);
  const std::size_t r = t.add_row();
  t.set(r, 1, std::string("1"));
  EXPECT_EQ(to_csv(t), "reason,case,spectral_radius\n\"\",\"1\",\n");
  expect_same(t, read_table(to_csv(t), "t.csv"));
}

TEST(ResultTable, ReadsCrlfBlankLinesAndPlusSign) {
  const ResultTable t = read_table("a,b\r\n+1,x\r\n\r\n2.5e-3,\"y\"\r\n", "w.csv");
  ASSERT_EQ(t.rows(), 2u);
  EXPECT_EQ(t.at("a").numbers[0], 1.0);
  EXPECT_EQ(t.at("a").numbers[1], 2.5e-3);
  EXPECT_EQ(t.at("b").kind, Kind::text);
  EXPECT_EQ(t.at("b").texts[1], "y");
}

TEST(ResultTable, MalformedInputNamesSourceAndLine) {
  EXPECT_THAT(error_of([] { read_table("a,b\n1,2\n3\n", "r.csv"); }), HasSubstr("r.csv:3: 1 fields, expected 2"));
  EXPECT_THAT(error_of([] { read_table("a,b\n1,\"2\n", "r.csv"); }), HasSubstr("r.csv:2: a quoted field is not closed"));
  EXPECT_THAT(error_of([] { read_table("a,b\n1,x\"y\n", "r.csv"); }), HasSubstr("r.csv:2: a quote inside"));
  EXPECT_THAT(error_of([] { read_table("", "r.csv"); }), HasSubstr("r.csv: empty"));
  EXPECT_THAT(error_of([] { read_table("a,a\n1,2\n", "r.csv"); }), HasSubstr("column \"a\" appears twice"));
  EXPECT_THAT(error_of([] { read_table("a,\n1,2\n", "r.csv"); }), HasSubstr("column 2 has no name"));
  EXPECT_THAT(error_of([] { read_table("{\"rows\": []}", "r.json"); }), HasSubstr("r.json: expected an object with \"columns\""));
  EXPECT_THAT(error_of([] { read_table("{\"columns\": [{\"name\": \"a\", \"kind\": \"float\"}], \"rows\": []}", "r.json"); }),
              HasSubstr("columns[0]"));
  EXPECT_THAT(error_of([] {
                read_table("{\"columns\": [{\"name\": \"a\", \"kind\": \"number\"}], \"rows\": [{\"a\": \"x\"}]}", "r.json");
              }),
              HasSubstr("rows[0][\"a\"]: expected a number, null, \"inf\" or \"-inf\", found \"x\""));
  EXPECT_THAT(error_of([] {
                read_table("{\"columns\": [{\"name\": \"a\", \"kind\": \"number\"}], \"rows\": [{\"b\": 1}]}", "r.json");
              }),
              HasSubstr("\"b\" is not a column"));
  EXPECT_THAT(error_of([] { read_table("{\"columns\": [", "r.json"); }), HasSubstr("r.json: not valid JSON"));
}

TEST(ResultTable, AtListsTheColumnsAndAppendChecksThem) {
  ResultTable a, b;
  a.add_column("iae", Kind::number);
  a.add_column("Ms", Kind::number);
  b.add_column("iae", Kind::number);
  b.add_column("Mt", Kind::number);
  EXPECT_THAT(error_of([&] { a.at("foo"); }), HasSubstr("no column \"foo\"; the columns are: iae, Ms"));
  EXPECT_THAT(error_of([&] { a.append(b); }), HasSubstr("column 2 is \"Ms\" in one table and \"Mt\""));
  ResultTable c = a;
  c.set(c.add_row(), 0, 1.0);
  a.append(c);
  a.append(c);
  EXPECT_EQ(a.rows(), 2u);
  EXPECT_EQ(a.at("iae").numbers[1], 1.0);
  EXPECT_TRUE(std::isnan(a.at("Ms").numbers[1]));
  EXPECT_THAT(error_of([&] { a.add_column("late", Kind::number); }), HasSubstr("after the first row"));
  EXPECT_THAT(error_of([&] { a.set(0, 0, std::string("x")); }), HasSubstr("holds numbers"));
}

}  // namespace
}  // namespace adrc::studies

// A table of study results: one row per run, named columns, each of numbers
// or of text. What `adrc sweep` writes and `adrc pareto` reads, as CSV or JSON.
//
// CSV (RFC 4180): a header row of the column names, then one line per row; a
// field holding a comma, a quote or a line break is quoted ("" for a quote),
// and so is a text that would read as a number or as missing ("", "1").
// Numbers are written in the shortest form that reads back bit for bit
// (0.1, 5e-324, inf, -inf), never quoted; a missing number (NaN) is an empty
// field.
//
// JSON: {"meta": {...}, "columns": [{"name": ..., "kind": "number"|"text"}],
// "rows": [{name: value, ...}, ...]}. JSON has no infinity, so +-inf are the
// strings "inf" and "-inf"; a missing number is null.
//
// Reading either back gives the same table (numbers bit for bit); in CSV a
// text column is one with a quoted field or a field that is not a number in
// some row (a table with no rows reads as all numbers), in JSON the declared kind.
#pragma once

#include <cstddef>
#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace adrc::studies {

class TableError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Column {
  enum class Kind { number, text };
  std::string name;
  Kind kind = Kind::number;
  std::vector<double> numbers;     // kind == number: one per row, NaN = missing
  std::vector<std::string> texts;  // kind == text: one per row
};

class ResultTable {
 public:
  // Adds an empty column (before any row); a repeated name is a TableError.
  void add_column(std::string name, Column::Kind kind);

  std::size_t rows() const { return rows_; }
  std::size_t columns() const { return cols_.size(); }
  const std::vector<Column>& all() const { return cols_; }
  const Column& column(std::size_t i) const { return cols_.at(i); }

  // The column named, or nullptr.
  const Column* find(std::string_view name) const;
  // The column named; a TableError naming it and listing the columns otherwise.
  const Column& at(std::string_view name) const;

  // Appends a row, every column missing (NaN, ""); then set its cells.
  std::size_t add_row();
  void set(std::size_t row, std::size_t col, double v);
  void set(std::size_t row, std::size_t col, std::string v);
  // The same columns and meta with the given rows, in that order ({}: none).
  ResultTable select(const std::vector<std::size_t>& rows) const;
  // Appends the rows of another table with the same columns (a TableError
  // naming the first difference otherwise).
  void append(const ResultTable& other);

  // The cell as text: a text cell as is, a number in its shortest round-trip form ("" if missing).
  std::string cell_text(std::size_t row, std::size_t col) const;

  nlohmann::ordered_json meta = nlohmann::ordered_json::object();  // JSON only: how the table was made

 private:
  std::vector<Column> cols_;
  std::size_t rows_ = 0;
};

std::string to_csv(const ResultTable& t);
nlohmann::ordered_json to_json(const ResultTable& t);

// Reads CSV or JSON (JSON when the first non-blank character is '{'). Errors
// are TableErrors naming the source, the line (CSV) and what was expected.
ResultTable read_table(std::string_view text, const std::string& source = "<string>");

// A whole text as a number, as the readers take it: std::from_chars (exponents,
// "inf", "-inf"), a leading '+' allowed, "nan" and trailing characters refused.
bool parse_number(std::string_view s, double& v);

// The shortest text that reads back as v bit for bit ("inf", "-inf"; "" for NaN).
std::string number_text(double v);

// v as the table's JSON holds it: a number, null for NaN, "inf" / "-inf".
nlohmann::ordered_json json_number(double v);

}  // namespace adrc::studies

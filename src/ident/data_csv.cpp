// The CSV reader of measured data (ident/data.hpp).
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include "adrc/design/text.hpp"
#include "adrc/ident/data.hpp"
#include "adrc/ident/error.hpp"

namespace adrc::ident {
namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> split_fields(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(',', start);
    out.push_back(trim(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start)));
    if (comma == std::string_view::npos) return out;
    start = comma + 1;
  }
}

std::string shown(std::string_view s) {
  std::string out = "\"";
  for (const char c : s.substr(0, 40)) out += (static_cast<unsigned char>(c) < 0x20 || c == '"') ? '?' : c;
  if (s.size() > 40) out += "...";
  return out + "\"";
}

std::string list(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

}  // namespace

std::vector<Experiment> read_data_csv(std::string_view text, const std::string& source, const DataColumns& columns) {
  // The lines, with their numbers, skipping blank and comment lines.
  std::vector<std::pair<int, std::string_view>> lines;
  int number = 0;
  for (std::size_t start = 0; start <= text.size();) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    ++number;
    const std::string_view line = trim(text.substr(start, end - start));
    if (!line.empty() && line.front() != '#') lines.emplace_back(number, line);
    start = end + 1;
  }
  if (lines.empty()) throw DataError(source + ": no header: expected a first line naming the columns (t, u, y)");

  const int header_line = lines.front().first;  // not a structured binding: lambdas capture it
  const std::string_view header_text = lines.front().second;
  std::vector<std::string> names;
  for (std::string_view f : split_fields(header_text)) {
    if (f.size() >= 2 && f.front() == '"' && f.back() == '"') f = f.substr(1, f.size() - 2);
    if (f.empty())
      throw DataError(source + ": line " + std::to_string(header_line) + ", column " + std::to_string(names.size() + 1) +
                      ": empty column name in the header");
    for (const auto& n : names)
      if (n == f)
        throw DataError(source + ": line " + std::to_string(header_line) + ": column " + shown(f) + " named twice");
    names.emplace_back(f);
  }
  const auto index_of = [&](const std::string& name) -> int {
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i] == name) return static_cast<int>(i);
    return -1;
  };
  const auto require = [&](const std::string& name, const char* option) {
    const int i = index_of(name);
    if (i < 0)
      throw DataError(source + ": line " + std::to_string(header_line) + ": missing column " + shown(name) + " (" +
                      option + "); the columns are: " + list(names));
    return i;
  };

  const int it = require(columns.time, "--time");
  const int ie = index_of(columns.experiment);
  std::string input = columns.input, output = columns.output;
  if (!input.empty()) require(input, "--input");
  if (!output.empty()) require(output, "--output");
  if (input.empty() || output.empty()) {
    std::vector<std::string> rest;
    for (const auto& n : names)
      if (n != columns.time && n != columns.experiment && n != input && n != output) rest.push_back(n);
    const std::size_t wanted = (input.empty() ? 1 : 0) + (output.empty() ? 1 : 0);
    if (rest.size() != wanted)
      throw DataError(source + ": line " + std::to_string(header_line) + ": cannot tell the " +
                      (input.empty() ? (output.empty() ? "input and output" : "input") : "output") +
                      " columns apart: besides time (and experiment) the header has " + std::to_string(rest.size()) +
                      " column(s) (" + list(rest) + "), expected " + std::to_string(wanted) +
                      "; name them with --input and --output");
    if (input.empty()) input = rest.front();
    if (output.empty()) output = rest.back();
  }
  const int iu = require(input, "--input");
  const int iy = require(output, "--output");
  if (iu == iy) throw DataError(source + ": the input and the output are the same column " + shown(input));

  std::vector<Experiment> out;
  std::map<std::string, std::size_t, std::less<>> by_name;
  for (std::size_t k = 1; k < lines.size(); ++k) {
    const auto [line, row] = lines[k];
    const std::vector<std::string_view> fields = split_fields(row);
    const std::string where = source + ": line " + std::to_string(line);
    if (fields.size() != names.size())
      throw DataError(where + ": " + std::to_string(fields.size()) + " fields, expected " +
                      std::to_string(names.size()) + " (the header's: " + list(names) + ")");
    const auto number_at = [&](int i) {
      const std::string_view f = fields[static_cast<std::size_t>(i)];
      double v = 0;
      const char* first = f.data();
      const char* last = f.data() + f.size();
      if (!f.empty() && *first == '+') ++first;
      const auto [ptr, ec] = std::from_chars(first, last, v);
      const std::string at = where + ", column " + shown(names[static_cast<std::size_t>(i)]);
      if (f.empty() || ec == std::errc::invalid_argument || ptr != last)
        throw DataError(at + ": expected a number, got " + shown(f));
      if (ec == std::errc::result_out_of_range || !std::isfinite(v))
        throw DataError(at + ": expected a finite number, got " + shown(f));
      return v;
    };
    const double t = number_at(it), u = number_at(iu), y = number_at(iy);
    std::string key = ie >= 0 ? std::string(fields[static_cast<std::size_t>(ie)]) : std::string();
    auto found = by_name.find(key);
    if (found == by_name.end()) {
      found = by_name.emplace(key, out.size()).first;
      Experiment e;
      e.source = source;
      e.name = ie >= 0 ? source + "[" + key + "]" : source;
      e.input_name = input;
      e.output_name = output;
      out.push_back(std::move(e));
    }
    Experiment& e = out[found->second];
    if (!e.t.empty() && !(t > e.t.back()))
      throw DataError(where + ", column " + shown(columns.time) + ": time " + text::precise(t) +
                      " is not after " + text::precise(e.t.back()) + " (line " + std::to_string(e.line.back()) +
                      (ie >= 0 ? ", experiment " + shown(key) : std::string()) + "): expected increasing time");
    e.t.push_back(t);
    e.u.push_back(u);
    e.y.push_back(y);
    e.line.push_back(line);
  }
  if (out.empty()) throw DataError(source + ": no data: a header and no rows");
  return out;
}

std::vector<Experiment> load_data_csv(const std::string& path, const DataColumns& columns) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw DataError(path + ": cannot open the data file: is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw DataError(path + ": cannot open the data file: no such file or not readable");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw DataError(path + ": cannot read the data file");
  return read_data_csv(text.str(), path, columns);
}

}  // namespace adrc::ident

#include "adrc/studies/result_table.hpp"
#include "../scenario/from_chars.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <system_error>

namespace adrc::studies {
namespace {

using json = nlohmann::ordered_json;
constexpr double kMissing = std::numeric_limits<double>::quiet_NaN();

std::string csv_field(const std::string& s, bool force_quotes = false) {
  if (!force_quotes && s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string q = "\"";
  for (const char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

struct Field {
  std::string text;
  bool quoted = false;  // written in quotes: text, even when empty or numeric
  bool empty() const { return text.empty() && !quoted; }
};

// RFC 4180 records; line numbers (1-based) of each record's start.
std::vector<std::vector<Field>> csv_records(std::string_view text, const std::string& source,
                                            std::vector<std::size_t>& lines) {
  std::vector<std::vector<Field>> out;
  std::vector<Field> rec;
  Field field;
  bool quoted = false, in_record = false;
  std::size_t line = 1, start = 1;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"') {
        if (i + 1 < text.size() && text[i + 1] == '"') {
          field.text += '"';
          ++i;
        } else {
          quoted = false;
        }
      } else {
        if (c == '\n') ++line;
        field.text += c;
      }
      continue;
    }
    if (!in_record) {
      in_record = true;
      start = line;
    }
    if (c == '"') {
      if (!field.empty())
        throw TableError(source + ":" + std::to_string(line) + ": a quote inside an unquoted field");
      quoted = field.quoted = true;
    } else if (c == ',') {
      rec.push_back(std::move(field));
      field = {};
    } else if (c == '\n' || c == '\r') {
      if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
      rec.push_back(std::move(field));
      field = {};
      if (!(rec.size() == 1 && rec[0].empty())) {  // blank lines are skipped
        out.push_back(std::move(rec));
        lines.push_back(start);
      }
      rec.clear();
      in_record = false;
      ++line;
    } else {
      field.text += c;
    }
  }
  if (quoted) throw TableError(source + ":" + std::to_string(start) + ": a quoted field is not closed");
  if (in_record) {
    rec.push_back(std::move(field));
    if (!(rec.size() == 1 && rec[0].empty())) {
      out.push_back(std::move(rec));
      lines.push_back(start);
    }
  }
  return out;
}

ResultTable read_csv(std::string_view text, const std::string& source) {
  std::vector<std::size_t> lines;
  const auto recs = csv_records(text, source, lines);
  if (recs.empty()) throw TableError(source + ": empty: expected a header row of column names");
  const std::vector<Field>& head = recs[0];
  const std::size_t nc = head.size();
  std::vector<bool> numeric(nc, true);
  for (std::size_t r = 1; r < recs.size(); ++r) {
    if (recs[r].size() != nc)
      throw TableError(source + ":" + std::to_string(lines[r]) + ": " + std::to_string(recs[r].size()) +
                       " fields, expected " + std::to_string(nc) + " (the header's)");
    for (std::size_t c = 0; c < nc; ++c) {
      const Field& f = recs[r][c];
      double v;
      if (f.quoted || (!f.empty() && !parse_number(f.text, v))) numeric[c] = false;
    }
  }
  ResultTable t;
  for (std::size_t c = 0; c < nc; ++c) {
    if (head[c].text.empty()) throw TableError(source + ":" + std::to_string(lines[0]) + ": column " + std::to_string(c + 1) + " has no name");
    try {
      t.add_column(head[c].text, numeric[c] ? Column::Kind::number : Column::Kind::text);
    } catch (const TableError& e) {
      throw TableError(source + ":" + std::to_string(lines[0]) + ": " + e.what());
    }
  }
  for (std::size_t r = 1; r < recs.size(); ++r) {
    const std::size_t row = t.add_row();
    for (std::size_t c = 0; c < nc; ++c) {
      if (numeric[c]) {
        double v = kMissing;
        if (!recs[r][c].empty()) parse_number(recs[r][c].text, v);
        t.set(row, c, v);
      } else {
        t.set(row, c, recs[r][c].text);
      }
    }
  }
  return t;
}

ResultTable read_json(std::string_view text, const std::string& source) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    throw TableError(source + ": not valid JSON: " + e.what());
  }
  const auto need = [&](const json& node, const char* key, bool array) -> const json& {
    if (!node.is_object() || !node.contains(key) || (array ? !node[key].is_array() : false))
      throw TableError(source + ": expected an object with \"" + key + "\"" + (array ? " (an array)" : ""));
    return node[key];
  };
  ResultTable t;
  const json& cols = need(j, "columns", true);
  std::vector<std::string> names;
  for (std::size_t c = 0; c < cols.size(); ++c) {
    const json& col = cols[c];
    if (!col.is_object() || !col.contains("name") || !col["name"].is_string() || !col.contains("kind") ||
        !col["kind"].is_string() || (col["kind"] != "number" && col["kind"] != "text"))
      throw TableError(source + ": columns[" + std::to_string(c) +
                       "]: expected {\"name\": string, \"kind\": \"number\" or \"text\"}");
    names.push_back(col["name"].get<std::string>());
    try {
      t.add_column(names.back(), col["kind"] == "number" ? Column::Kind::number : Column::Kind::text);
    } catch (const TableError& e) {
      throw TableError(source + ": " + e.what());
    }
  }
  const json& rows = need(j, "rows", true);
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const json& row = rows[r];
    const std::string where = source + ": rows[" + std::to_string(r) + "]";
    if (!row.is_object()) throw TableError(where + ": expected an object");
    const std::size_t i = t.add_row();
    for (std::size_t c = 0; c < names.size(); ++c) {
      const auto it = row.find(names[c]);
      if (it == row.end()) continue;  // missing
      const json& v = *it;
      if (t.column(c).kind == Column::Kind::text) {
        if (!v.is_string()) throw TableError(where + "[\"" + names[c] + "\"]: expected a string, found " + v.dump());
        t.set(i, c, v.get<std::string>());
      } else if (v.is_number()) {
        t.set(i, c, v.get<double>());
      } else if (v.is_null()) {
        t.set(i, c, kMissing);
      } else if (v == "inf" || v == "-inf") {
        t.set(i, c, v == "inf" ? std::numeric_limits<double>::infinity() : -std::numeric_limits<double>::infinity());
      } else {
        throw TableError(where + "[\"" + names[c] + "\"]: expected a number, null, \"inf\" or \"-inf\", found " +
                         v.dump());
      }
    }
    for (auto it = row.begin(); it != row.end(); ++it)
      if (!t.find(it.key())) throw TableError(where + ": \"" + it.key() + "\" is not a column");
  }
  if (j.contains("meta")) t.meta = j["meta"];
  return t;
}

}  // namespace

bool parse_number(std::string_view s, double& v) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty()) return false;
  const auto r = scenario::detail::from_chars(s.data(), s.data() + s.size(), v);  // emscripten has no std:: one
  return r.ec == std::errc() && r.ptr == s.data() + s.size() && !std::isnan(v);
}

std::string number_text(double v) {
  if (std::isnan(v)) return "";
  return fmt::format("{}", v);  // shortest round trip; "inf", "-inf"
}

void ResultTable::add_column(std::string name, Column::Kind kind) {
  if (rows_ != 0) throw TableError("column \"" + name + "\" added after the first row");
  if (find(name)) throw TableError("column \"" + name + "\" appears twice");
  cols_.push_back(Column{std::move(name), kind, {}, {}});
}

const Column* ResultTable::find(std::string_view name) const {
  for (const Column& c : cols_)
    if (c.name == name) return &c;
  return nullptr;
}

const Column& ResultTable::at(std::string_view name) const {
  if (const Column* c = find(name)) return *c;
  std::string list;
  for (const Column& c : cols_) list += (list.empty() ? "" : ", ") + c.name;
  throw TableError("no column \"" + std::string(name) + "\"; the columns are: " + list);
}

std::size_t ResultTable::add_row() {
  for (Column& c : cols_) {
    if (c.kind == Column::Kind::number)
      c.numbers.push_back(kMissing);
    else
      c.texts.emplace_back();
  }
  return rows_++;
}

void ResultTable::set(std::size_t row, std::size_t col, double v) {
  Column& c = cols_.at(col);
  if (c.kind != Column::Kind::number) throw TableError("column \"" + c.name + "\" holds text, not numbers");
  c.numbers.at(row) = v;
}

void ResultTable::set(std::size_t row, std::size_t col, std::string v) {
  Column& c = cols_.at(col);
  if (c.kind != Column::Kind::text) throw TableError("column \"" + c.name + "\" holds numbers, not text");
  c.texts.at(row) = std::move(v);
}

ResultTable ResultTable::select(const std::vector<std::size_t>& rows) const {
  ResultTable t;
  t.meta = meta;
  t.cols_.reserve(cols_.size());
  for (const Column& c : cols_) {
    Column out{c.name, c.kind, {}, {}};
    for (std::size_t r : rows) {
      if (c.kind == Column::Kind::number)
        out.numbers.push_back(c.numbers.at(r));
      else
        out.texts.push_back(c.texts.at(r));
    }
    t.cols_.push_back(std::move(out));
  }
  t.rows_ = rows.size();
  return t;
}

void ResultTable::append(const ResultTable& other) {
  if (other.cols_.size() != cols_.size())
    throw TableError("tables of " + std::to_string(cols_.size()) + " and " + std::to_string(other.cols_.size()) +
                     " columns");
  for (std::size_t c = 0; c < cols_.size(); ++c)
    if (other.cols_[c].name != cols_[c].name || other.cols_[c].kind != cols_[c].kind)
      throw TableError("column " + std::to_string(c + 1) + " is \"" + cols_[c].name + "\" in one table and \"" +
                       other.cols_[c].name + "\" in the other (or of another kind)");
  for (std::size_t c = 0; c < cols_.size(); ++c) {
    auto& n = cols_[c].numbers;
    auto& s = cols_[c].texts;
    n.insert(n.end(), other.cols_[c].numbers.begin(), other.cols_[c].numbers.end());
    s.insert(s.end(), other.cols_[c].texts.begin(), other.cols_[c].texts.end());
  }
  rows_ += other.rows_;
}

std::string ResultTable::cell_text(std::size_t row, std::size_t col) const {
  const Column& c = cols_.at(col);
  return c.kind == Column::Kind::text ? c.texts.at(row) : number_text(c.numbers.at(row));
}

std::string to_csv(const ResultTable& t) {
  std::string out;
  for (std::size_t c = 0; c < t.columns(); ++c) out += (c ? "," : "") + csv_field(t.column(c).name);
  out += "\n";
  for (std::size_t r = 0; r < t.rows(); ++r) {
    for (std::size_t c = 0; c < t.columns(); ++c) {
      // text is quoted when it could read as a number or as missing
      double v;
      const bool text = t.column(c).kind == Column::Kind::text;
      const std::string cell = t.cell_text(r, c);
      out += (c ? "," : "") + csv_field(cell, text && (cell.empty() || parse_number(cell, v)));
    }
    out += "\n";
  }
  return out;
}

json to_json(const ResultTable& t) {
  json j;
  j["meta"] = t.meta;
  json cols = json::array();
  for (const Column& c : t.all())
    cols.push_back(json{{"name", c.name}, {"kind", c.kind == Column::Kind::number ? "number" : "text"}});
  j["columns"] = cols;
  json rows = json::array();
  for (std::size_t r = 0; r < t.rows(); ++r) {
    json row = json::object();
    for (const Column& c : t.all()) {
      if (c.kind == Column::Kind::text) {
        row[c.name] = c.texts[r];
      } else {
        const double v = c.numbers[r];
        row[c.name] = json_number(v);
      }
    }
    rows.push_back(std::move(row));
  }
  j["rows"] = rows;
  return j;
}

ResultTable read_table(std::string_view text, const std::string& source) {
  const std::size_t first = text.find_first_not_of(" \t\r\n");
  if (first != std::string_view::npos && text[first] == '{') return read_json(text, source);
  return read_csv(text, source);
}

nlohmann::ordered_json json_number(double v) {
  return std::isnan(v) ? json(nullptr) : std::isinf(v) ? json(v > 0 ? "inf" : "-inf") : json(v);
}

}  // namespace adrc::studies

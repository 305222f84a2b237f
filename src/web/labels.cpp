#include "labels.hpp"

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "adrc/scenario/scenario_paths.hpp"

namespace adrc::web {
namespace {

// One key of a path and its [selectors] (names unquoted), e.g.
// compensator.Gamma[diag(1,10)].value[1][0] -> compensator | Gamma [diag(1,10)] | value [1] [0].
struct Segment {
  std::string key;
  std::vector<std::string> sel;
};

// The canonical paths of scenario::numeric_paths (scenario_paths.hpp's grammar).
std::vector<Segment> split_path(const std::string& p) {
  std::vector<Segment> out;
  std::size_t i = 0;
  const auto quoted = [&](char close) {  // at '"': the unescaped text up to the closing quote
    std::string s;
    for (++i; i < p.size() && p[i] != '"'; ++i) s += p[i] == '\\' && i + 1 < p.size() ? p[++i] : p[i];
    ++i;
    if (close && i < p.size() && p[i] == close) ++i;
    return s;
  };
  while (i < p.size()) {
    Segment seg;
    if (p[i] == '"') {
      seg.key = quoted(0);
    } else {
      while (i < p.size() && p[i] != '.' && p[i] != '[') seg.key += p[i++];
    }
    while (i < p.size() && p[i] == '[') {
      ++i;
      if (i < p.size() && p[i] == '"') {
        seg.sel.push_back(quoted(']'));
      } else {
        std::string s;
        while (i < p.size() && p[i] != ']') s += p[i++];
        ++i;
        seg.sel.push_back(s);
      }
    }
    if (i < p.size() && p[i] == '.') ++i;
    out.push_back(std::move(seg));
  }
  return out;
}

bool is_index(const std::string& s) { return !s.empty() && s.find_first_not_of("0123456789") == std::string::npos; }

// 1-based subscripts of 0-based indices: {1, 0} -> "₂₁"; with a two-digit
// index, separated: {9, 0} -> "₁₀,₁".
std::string subscript(const std::vector<std::string>& idx) {
  static const char* digits[] = {"₀", "₁", "₂", "₃", "₄", "₅", "₆", "₇", "₈", "₉"};
  std::string out;
  bool wide = false;
  for (const std::string& s : idx) wide = wide || !is_index(s) || std::stoul(s) >= 9;
  for (std::size_t k = 0; k < idx.size(); ++k) {
    if (k && wide) out += ",";
    if (!is_index(idx[k])) {
      out += idx[k];
      continue;
    }
    for (char c : std::to_string(std::stoul(idx[k]) + 1)) out += digits[c - '0'];
  }
  return out;
}

const sim::Parameter* parameter(const sim::PlantSpec& p, const std::string& name) {
  if (!p.info) return nullptr;
  for (const sim::Parameter& q : p.info->parameters)
    if (q.name == name) return &q;
  return nullptr;
}

const sim::PlantSpec& simulated(const scenario::Scenario& s) { return s.simulation ? s.simulation->plant : s.plant; }

// The unit of channel k of a plant's inputs, outputs or disturbances, or the
// placeholder "[u]" ("[y]", "[d]") when the plant gives none.
std::string channel_unit(const std::vector<sim::Channel>& ch, std::size_t k, const char* placeholder) {
  return k < ch.size() && !ch[k].unit.empty() ? ch[k].unit : placeholder;
}

// The name of channel k, with a 1-based subscript when there are several.
std::string channel_name(const std::vector<sim::Channel>& ch, std::size_t k, const char* fallback) {
  const std::string n = k < ch.size() ? ch[k].name : fallback;
  return ch.size() > 1 ? n + subscript({std::to_string(k)}) : n;
}

// A term of a signal table in the file: its kind ("" if absent) and channel.
std::pair<std::string, std::size_t> term_of(const toml::node* terms, std::size_t k) {
  const toml::array* a = terms ? terms->as_array() : nullptr;
  const toml::table* t = a && k < a->size() ? a->get(k)->as_table() : nullptr;
  if (!t) return {"", 0};
  return {t->get("kind") ? t->get("kind")->value_or(std::string()) : std::string(),
          t->get("channel") ? static_cast<std::size_t>(t->get("channel")->value_or(std::int64_t{0})) : 0};
}

std::size_t count_terms(const toml::node* terms) {
  const toml::array* a = terms ? terms->as_array() : nullptr;
  return a ? a->size() : 0;
}

// The [[simulation.disturbance]] table named `name`.
const toml::table* disturbance_table(const toml::table& doc, const std::string& name) {
  const toml::array* a = doc.at_path("simulation.disturbance").as_array();
  if (!a) return nullptr;
  for (const toml::node& n : *a)
    if (const toml::table* t = n.as_table(); t && t->get("name") && t->get("name")->value_or(std::string()) == name)
      return t;
  return nullptr;
}

const char* term_formula(const std::string& kind) {
  static const std::map<std::string, const char*> f = {
      {"constant", "a"},          {"step", "a for t ≥ t0"},          {"pulse", "a for t0 ≤ t < t1"},
      {"sine", "a sin(ω t + φ)"}, {"noise", "a N(0, 1), held over each period"}, {"ramp", "slope (t − t0)"},
      {"move", "a smooth move of length a"}};
  const auto it = f.find(kind);
  return it == f.end() ? "a" : it->second;
}

json info(std::string label, std::string unit, std::string description) {
  return json{{"label", std::move(label)}, {"unit", std::move(unit)}, {"description", std::move(description)}};
}

// The path without its last `count` selectors ("lq.Q[0][1]" -> "lq.Q").
std::string without_indices(const std::string& path, int count) {
  std::string p = path;
  for (int k = 0; k < count; ++k) p.erase(p.rfind('['));
  return p;
}

// An entry of a matrix: label, matrix and position. rows = the indices.
json matrix_entry(json j, const std::string& path, const std::vector<std::string>& rc) {
  if (rc.size() == 2 && is_index(rc[0]) && is_index(rc[1]))
    j["matrix"] = json{{"name", without_indices(path, 2)}, {"row", std::stoi(rc[0])}, {"col", std::stoi(rc[1])}};
  return j;
}

json plant_control(const scenario::Scenario& s, const std::vector<Segment>& seg, const std::string& path) {
  const bool truth = seg[0].key == "simulation";
  const std::string& leaf = seg.back().key;
  if (seg.size() >= 2 && !seg.back().sel.empty())  // a matrix plant's entry: A₁₂, B_u₂₁
    return matrix_entry(info(leaf + subscript(seg.back().sel), "", "the plant's " + leaf + " (design model)"), path,
                        seg.back().sel);
  const sim::Parameter* p = parameter(truth ? simulated(s) : s.plant, leaf);
  const bool equation = path.find(".equations.") != std::string::npos;
  std::string d = p ? p->description : equation ? "a parameter of the plant's equations" : "a plant parameter";
  if (truth) d = "the simulated (true) plant's: " + d;
  return info(truth ? leaf + " (true plant)" : leaf, p ? p->unit : "", d);
}

json signal_control(const scenario::Scenario& s, const toml::table& doc, const std::vector<Segment>& seg) {
  const sim::PlantSpec& plant = simulated(s);
  const std::string& leaf = seg.back().key;
  const bool disturbance = seg[1].key == "disturbance";
  const toml::node* terms = nullptr;
  std::string name;
  if (disturbance) {
    name = seg[1].sel.empty() ? "" : seg[1].sel[0];
    if (!name.empty() && is_index(name)) {
      const toml::array* a = doc.at_path("simulation.disturbance").as_array();
      const std::size_t k = std::stoul(name);
      if (a && k < a->size() && a->get(k)->as_table() && a->get(k)->as_table()->get("name"))
        name = a->get(k)->as_table()->get("name")->value_or(name);
    }
    const toml::table* t = disturbance_table(doc, name);
    terms = t ? t->get("terms") : nullptr;
  } else {
    terms = doc.at_path("simulation.reference.terms").node();
  }
  const std::size_t k = seg.size() >= 3 && !seg[2].sel.empty() && is_index(seg[2].sel[0]) ? std::stoul(seg[2].sel[0]) : 0;
  const auto [kind, channel] = term_of(terms, k);
  const std::string nth = count_terms(terms) > 1 ? " (term " + std::to_string(k + 1) + ")" : "";
  json j;
  if (disturbance) {
    const std::string d = channel_name(plant.info ? plant.info->disturbances : std::vector<sim::Channel>{}, channel, "d");
    j = info("amplitude" + nth, channel_unit(plant.info ? plant.info->disturbances : std::vector<sim::Channel>{}, channel, "[d]"),
             "the amplitude a of " + d + "(t)'s " + (kind.empty() ? "" : kind + " ") + "term: " + term_formula(kind));
    j["case"] = name;
  } else {
    const std::vector<sim::Channel> none;
    const auto& out = plant.info ? plant.info->outputs : none;
    const std::string v = "v" + (out.size() > 1 ? subscript({std::to_string(channel)}) : std::string());
    const std::string unit = channel_unit(out, channel, "[y]");
    const std::string what = leaf == "slope" ? "slope" : kind == "step" ? "step height" : kind == "move" ? "move length" : "amplitude";
    j = info(v + " " + what + nth, leaf == "slope" ? unit + "/s" : unit,
             "the reference " + v + "(t)'s " + (kind.empty() ? "" : kind + " ") + "term: " + term_formula(kind));
  }
  return j;
}

}  // namespace

json describe_control(const scenario::Scenario& s, const toml::table& doc, const std::string& path,
                      const std::string& group) {
  const std::vector<Segment> seg = split_path(path);
  const std::string& leaf = seg.back().key;
  const std::vector<std::string>& idx = seg.back().sel;
  if (group == "gamma") {
    json j = matrix_entry(info("Γ" + subscript(idx), "",
                               "the compensator's Γ of eq. (7), u_D = Π(−Γe − ê_{n+1}); the library requires "
                               "its symmetric part to be positive semidefinite"),
                          path, idx);
    if (seg.size() >= 2 && !seg[1].sel.empty()) j["case"] = seg[1].sel[0];
    return j;
  }
  if (group == "lq") {
    const bool q = leaf == "Q";
    return matrix_entry(info(leaf + subscript(idx), "",
                             q ? "the LQ state weight Q of eq. (8): symmetric, positive semidefinite"
                               : "the LQ input weight R of eq. (8): symmetric, positive definite"),
                        path, idx);
  }
  if (group == "observer") {
    if (leaf == "poles") {
      const std::string l = "λ" + subscript({idx.empty() ? "0" : idx[0]});
      const std::string part = idx.size() == 2 ? (idx[1] == "0" ? "Re " : "Im ") : "";
      return info(part + l, "rad/s", "an observer pole: eig(Ã − L C̃) of eq. (4) is placed here (Re < 0)");
    }
    if (leaf == "bandwidth") return info("ω_o", "rad/s", "the observer bandwidth: every pole of Ã − L C̃ at −ω_o");
    return matrix_entry(info(leaf + subscript(idx), "", "the observer gain L of eq. (4)"), path, idx);
  }
  if (group == "sampling") return info(leaf == "Ts" ? "Ts" : leaf, "s", "the controller's sample period");
  if (group == "limits") {
    const sim::PlantSpec& p = simulated(s);
    const std::vector<sim::Channel> none;
    const auto& in = p.info ? p.info->inputs : none;
    const std::size_t k = idx.empty() || !is_index(idx[0]) ? 0 : std::stoul(idx[0]);
    const bool max = leaf == "u_max";
    return info(channel_name(in, k, "u") + (max ? " max" : " min"), channel_unit(in, k, "[u]"),
                std::string(max ? "the upper" : "the lower") + " limit of the input (the runtime controller saturates u)");
  }
  if (group == "plant") return plant_control(s, seg, path);
  if (group == "disturbance" || group == "reference") return signal_control(s, doc, seg);
  if (group == "simulation") {
    if (leaf == "T") return info("T", "s", "the simulated run's length");
    if (leaf == "h") return info("h", "s", "the integration step (a fixed-step integrator's)");
    if (leaf == "input_delay") return info("input delay", "s", "a pure delay on the plant input");
  }
  return info(leaf + subscript(idx), "", "");
}

json pair_symmetric(json controls) {
  std::map<std::string, std::size_t> at;  // matrix name + (row, col) -> index
  const auto key = [](const json& m, int r, int c) {
    return m["name"].get<std::string>() + "|" + std::to_string(r) + "|" + std::to_string(c);
  };
  for (std::size_t k = 0; k < controls.size(); ++k)
    if (controls[k].contains("matrix") && controls[k]["group"] == "lq") {
      const json& m = controls[k]["matrix"];
      at[key(m, m["row"], m["col"])] = k;
    }
  std::vector<bool> drop(controls.size());
  for (std::size_t k = 0; k < controls.size(); ++k) {
    json& c = controls[k];
    if (!c.contains("matrix") || c["group"] != "lq") continue;
    const json m = c["matrix"];
    const int r = m["row"], col = m["col"];
    if (r >= col) continue;
    const auto mirror = at.find(key(m, col, r));
    if (mirror == at.end() || controls[mirror->second]["value"] != c["value"]) continue;
    const json& other = controls[mirror->second];
    c["paths"] = json::array({c["path"], other["path"]});
    c["label"] = c["label"].get<std::string>() + " = " + other["label"].get<std::string>();
    c["description"] = c["description"].get<std::string>() + "; one control sets both entries";
    drop[mirror->second] = true;
  }
  json out = json::array();
  for (std::size_t k = 0; k < controls.size(); ++k)
    if (!drop[k]) out.push_back(std::move(controls[k]));
  return out;
}

json constrained_matrices(const json& controls, const std::vector<std::string>& paths, const std::string& text,
                          const std::string& source) {
  json out = json::array();
  std::vector<std::string> seen;
  for (const json& c : controls) {
    if (!c.contains("matrix")) continue;
    const std::string name = c["matrix"]["name"];
    const std::string g = c["group"];
    if (g != "gamma" && g != "lq") continue;
    bool known = false;
    for (const std::string& n : seen) known = known || n == name;
    if (known) continue;
    seen.push_back(name);
    // The file's entries name[i][j], in document order (rows of columns).
    json value = json::array();
    for (const std::string& p : paths) {
      if (p.rfind(name + "[", 0) != 0) continue;
      const std::vector<Segment> seg = split_path(p);
      const std::vector<std::string>& rc = seg.back().sel;
      if (rc.size() != 2 || without_indices(p, 2) != name) continue;
      const std::size_t r = std::stoul(rc[0]), col = std::stoul(rc[1]);
      while (value.size() <= r) value.push_back(json::array());
      while (value[r].size() <= col) value[r].push_back(nullptr);
      value[r][col] = scenario::numeric_value(text, p, source);
    }
    const bool R = g == "lq" && name.substr(name.size() - 1) == "R";
    out.push_back(json{{"name", name},
                       {"symbol", g == "gamma" ? "Γ" : name.substr(name.size() - 1)},
                       {"requires", g == "gamma" ? "psd_symmetric_part" : R ? "pd" : "psd"},
                       {"symmetric", g == "lq"},
                       {"value", value}});
  }
  return out;
}

json trace_units(const scenario::Scenario& s) {
  const sim::PlantSpec& p = simulated(s);
  const std::vector<sim::Channel> none;
  const auto unit = [&](const std::vector<sim::Channel>& ch, const char* fallback) {
    const std::string name = ch.empty() ? fallback : ch[0].name;
    return json{{"name", name}, {"unit", ch.empty() ? "" : ch[0].unit}, {"placeholder", "units of " + name}};
  };
  json out;
  out["y"] = unit(p.info ? p.info->outputs : none, "y");
  out["u"] = unit(p.info ? p.info->inputs : none, "u");
  out["d"] = unit(p.info ? p.info->disturbances : none, "d");
  // ê_{n+1} estimates the total disturbance in B_f's first column: where that
  // is one state x_i of the design model, ê_{n+1} has the unit of ẋ_i.
  const design::PlantModel& m = s.spec.plant;
  const auto n = m.A.rows();
  std::string e = "", of = "the ESO's state " + std::to_string(n + 1);
  if (m.Bf.cols() > 0) {
    Eigen::Index row = -1, nonzero = 0;
    for (Eigen::Index i = 0; i < m.Bf.rows(); ++i)
      if (m.Bf(i, 0) != 0) row = i, ++nonzero;
    if (nonzero == 1) {
      of = "ẋ" + subscript({std::to_string(row)});
      const auto& st = s.plant.info ? s.plant.info->states : none;
      if (st.size() == static_cast<std::size_t>(n) && !st[static_cast<std::size_t>(row)].unit.empty()) {
        const std::string u = st[static_cast<std::size_t>(row)].unit;
        e = u.size() > 2 && u.substr(u.size() - 2) == "/s" ? u + "^2" : u + "/s";
      }
    }
  }
  out["ehat"] = json{{"name", "ê" + subscript({std::to_string(n)})}, {"unit", e}, {"placeholder", "units of " + of}};
  return out;
}

json persistent_disturbances(const scenario::Scenario& s) {
  json out = json::array();
  if (!s.simulation) return out;
  for (const scenario::DisturbanceCase& d : s.simulation->disturbances) {
    bool moving = false;
    for (const sim::Signal& sig : d.d)
      for (const sim::Term& t : sig.terms())
        moving = moving || ((t.kind == sim::Term::Kind::sine || t.kind == sim::Term::Kind::noise) && t.amp != 0);
    if (moving) out.push_back(d.name);
  }
  return out;
}

}  // namespace adrc::web

#include "adrc/design/text.hpp"
#include "adrc/sim/equations.hpp"

#include <muParser.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

namespace adrc::sim {
namespace {

// muparser's own limits (muParserDef.h: MaxLenIdentifier, MaxLenExpression).
constexpr std::size_t kMaxIdentifier = 100;
constexpr std::size_t kMaxExpression = 20000;

// muparser 2.3.3 defines _pi as 3.141592653589 (13 digits, 8e-13 off); every
// parser here redefines it to the double nearest pi.
constexpr double kPi = 3.14159265358979323846;

// The builtin functions and constants of a default mu::Parser, by name.
struct Builtins {
  std::set<std::string> functions, constants;
};

const Builtins& builtins() {
  static const Builtins b = [] {
    Builtins r;
    const mu::Parser p;
    for (const auto& f : p.GetFunDef()) r.functions.insert(f.first);
    for (const auto& c : p.GetConst()) r.constants.insert(c.first);
    return r;
  }();
  return b;
}

bool is_identifier(const std::string& s) {
  auto alpha = [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; };
  auto digit = [](char c) { return c >= '0' && c <= '9'; };
  if (s.empty() || !alpha(s[0])) return false;
  return std::all_of(s.begin(), s.end(), [&](char c) { return alpha(c) || digit(c); });
}

std::string quoted(const std::string& s) { return "\"" + s + "\""; }

std::string join(const std::vector<std::string>& v, const char* sep = ", ") {
  std::string s;
  for (const auto& e : v) s += (s.empty() ? "" : sep) + e;
  return s;
}

template <class C>
std::string join_keys(const C& c) {
  return join(std::vector<std::string>(c.begin(), c.end()));
}

// The first "=" that is not part of <=, >=, == or != (muparser's assignment
// operator), or npos.
std::size_t find_assignment(const std::string& s) {
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] != '=') continue;
    const bool after_op = i > 0 && std::string("<>=!").find(s[i - 1]) != std::string::npos;
    const bool before_eq = i + 1 < s.size() && s[i + 1] == '=';
    if (after_op) continue;
    if (before_eq) {
      ++i;  // "==": skip its second '='
      continue;
    }
    return i;
  }
  return std::string::npos;
}

bool is_blank(const std::string& s) {
  return std::all_of(s.begin(), s.end(), [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; });
}

}  // namespace

struct EquationSystem::Impl {
  EquationSpec spec;
  unsigned n, m, p, q;
  // The parsers' variables, bound by address: t, x (n), u (m), d (p), the
  // parameters (q). One heap block owned here, so it never moves.
  std::unique_ptr<double[]> vars;
  // All derivatives as one comma-separated expression, and all outputs. Eval
  // is const in muparser but caches its stack; an Impl is reached through a
  // pointer from the const members, so one object serves one thread at a time.
  mutable mu::Parser f, h;
  // Outputs that are a state's bare name (y = x1, the common case) are copied
  // without the interpreter: y_state[j] is the state's index, or -1.
  std::vector<int> y_state;
  bool y_direct = false;  // every output is a bare state
  // Likewise derivatives that are a bare symbol (dx1 = x2, a chain of
  // integrators): dx_slot[i] is its index in vars, or -1; f evaluates the
  // others, f_rows[k] being the state of f's k-th value.
  std::vector<int> dx_slot;
  std::vector<unsigned> f_rows;
  mutable std::vector<double> dx_buf;  // n: dx is written only when every value is finite

  // validated: s is the spec of a constructed system (a copy): compile the
  // combined expressions only, skipping the checks and the cross-check.
  Impl(const EquationSpec& s, bool validated);

  double* t() const { return vars.get(); }
  double* x() const { return vars.get() + 1; }
  double* u() const { return x() + n; }
  double* d() const { return u() + m; }
  double* par() const { return d() + p; }

  std::string prefix() const { return spec.where.empty() ? "" : spec.where + " "; }
  std::string dx_label(unsigned i) const { return "dx." + spec.states[i]; }
  static std::string y_label(unsigned j) { return "outputs[" + std::to_string(j) + "]"; }
  [[noreturn]] void fail(const std::string& what) const { throw EquationError(prefix() + what); }

  // The slot in vars of a text that is one bare symbol (t, a state, an input,
  // a disturbance, a parameter; only states unless with_time_and_inputs), else -1.
  int bare_slot(const std::string& text, bool with_time_and_inputs) const;
  void check_symbols() const;
  std::string known_symbols(bool with_time_and_inputs) const;
  void define(mu::Parser& parser, bool with_time_and_inputs) const;
  double compile_one(mu::Parser& parser, const std::string& label, const std::string& text, bool is_output) const;
  void compile_all(mu::Parser& parser, const std::vector<std::string>& texts, const std::vector<double>* expected,
                   const char* what) const;
  std::string values_text(bool with_time_and_inputs) const;
  [[noreturn]] void fail_nonfinite(const std::string& label, const std::string& text, double value,
                                   bool with_time_and_inputs) const;
};

EquationSystem::Impl::Impl(const EquationSpec& s, bool validated)
    : spec(s),
      n(static_cast<unsigned>(s.states.size())),
      m(static_cast<unsigned>(s.inputs.size())),
      p(static_cast<unsigned>(s.disturbances.size())),
      q(static_cast<unsigned>(s.parameters.size())),
      vars(new double[1 + s.states.size() + s.inputs.size() + s.disturbances.size() + s.parameters.size()]) {
  const unsigned slots = 1 + n + m + p;
  for (unsigned k = 0; k < slots; ++k) vars[k] = 0.5 + 0.25 * k;  // a generic point for the cross-check
  for (unsigned k = 0; k < q; ++k) par()[k] = spec.parameters[k].second;
  y_direct = true;
  for (const std::string& text : spec.outputs) {
    const int idx = bare_slot(text, false);
    y_state.push_back(idx < 0 ? -1 : idx - 1);  // a state: slot 1 + i
    y_direct = y_direct && idx >= 0;
  }
  std::vector<std::string> f_texts;
  dx_buf.assign(spec.derivatives.size(), 0.0);
  for (unsigned i = 0; i < spec.derivatives.size(); ++i) {
    dx_slot.push_back(bare_slot(spec.derivatives[i], true));
    if (dx_slot.back() < 0) {
      f_rows.push_back(i);
      f_texts.push_back(spec.derivatives[i]);
    }
  }
  if (validated) {
    define(f, true);
    define(h, false);
    if (!f_texts.empty()) compile_all(f, f_texts, nullptr, "derivatives");
    compile_all(h, spec.outputs, nullptr, "outputs");
    return;
  }
  if (n == 0) fail("states: expected at least one state, got none");
  if (spec.derivatives.size() != n)
    fail("derivatives: expected one expression per state (n = " + std::to_string(n) + ": " + join(spec.states) +
         "), got " + std::to_string(spec.derivatives.size()));
  if (spec.outputs.empty()) fail("outputs: expected at least one output expression, got none");
  check_symbols();

  // Each expression alone first, so that an error names its equation and a
  // position in its own text.
  std::vector<double> fx(n), hx(spec.outputs.size());
  {
    mu::Parser one;
    define(one, true);
    for (unsigned i = 0; i < n; ++i) fx[i] = compile_one(one, dx_label(i), spec.derivatives[i], false);
  }
  {
    mu::Parser one;
    define(one, false);
    for (unsigned j = 0; j < spec.outputs.size(); ++j) hx[j] = compile_one(one, y_label(j), spec.outputs[j], true);
  }
  define(f, true);
  define(h, false);
  std::vector<double> f_expected;
  for (unsigned i : f_rows) f_expected.push_back(fx[i]);
  if (!f_texts.empty()) compile_all(f, f_texts, &f_expected, "derivatives");
  compile_all(h, spec.outputs, &hx, "outputs");
}

int EquationSystem::Impl::bare_slot(const std::string& text, bool with_time_and_inputs) const {
  const std::size_t b = text.find_first_not_of(" \t"), e = text.find_last_not_of(" \t");
  const std::string bare = b == std::string::npos ? std::string() : text.substr(b, e - b + 1);
  const auto find = [&](const std::vector<std::string>& names, const double* base) {
    for (std::size_t k = 0; k < names.size(); ++k)
      if (names[k] == bare) return static_cast<int>(base + k - vars.get());
    return -1;
  };
  int slot = find(spec.states, x());
  if (slot >= 0 || !with_time_and_inputs) return slot;
  if (bare == "t") return 0;
  if ((slot = find(spec.inputs, u())) >= 0) return slot;
  if ((slot = find(spec.disturbances, d())) >= 0) return slot;
  std::vector<std::string> names;
  for (const auto& pr : spec.parameters) names.push_back(pr.first);
  return find(names, par());
}

void EquationSystem::Impl::check_symbols() const {
  const Builtins& b = builtins();
  std::map<std::string, std::string> declared;  // name -> "states[0]"
  auto check = [&](const char* list, std::size_t k, const std::string& name) {
    const std::string field = std::string(list) + "[" + std::to_string(k) + "] " + quoted(name);
    if (!is_identifier(name))
      fail(field + ": a symbol name must be an identifier ([A-Za-z_][A-Za-z0-9_]*)");
    if (name.size() > kMaxIdentifier)
      fail(field + ": a symbol name has at most " + std::to_string(kMaxIdentifier) + " characters (muparser), got " +
           std::to_string(name.size()));
    if (name == "t") fail(field + ": \"t\" is reserved (time)");
    if (b.functions.count(name)) fail(field + ": " + quoted(name) + " is reserved (a muparser function)");
    if (b.constants.count(name)) fail(field + ": " + quoted(name) + " is reserved (a muparser constant)");
    const auto [it, fresh] = declared.emplace(name, std::string(list) + "[" + std::to_string(k) + "]");
    if (!fresh) fail(field + ": " + quoted(name) + " is already declared as " + it->second);
  };
  for (std::size_t k = 0; k < spec.states.size(); ++k) check("states", k, spec.states[k]);
  for (std::size_t k = 0; k < spec.inputs.size(); ++k) check("inputs", k, spec.inputs[k]);
  for (std::size_t k = 0; k < spec.disturbances.size(); ++k) check("disturbances", k, spec.disturbances[k]);
  for (std::size_t k = 0; k < spec.parameters.size(); ++k) {
    const auto& [name, value] = spec.parameters[k];
    check("parameters", k, name);
    const std::string field = "parameters[" + std::to_string(k) + "] " + quoted(name);
    if (std::isnan(value)) fail(field + ": no value given");
    if (!std::isfinite(value)) fail(field + ": expected a finite value, got " + text::precise(value));
  }
}

std::string EquationSystem::Impl::known_symbols(bool with_time_and_inputs) const {
  std::vector<std::string> groups;
  std::vector<std::string> names;
  for (const auto& pr : spec.parameters) names.push_back(pr.first);
  if (with_time_and_inputs) groups.push_back("t (time)");
  groups.push_back(join(spec.states) + " (states)");
  if (with_time_and_inputs && m) groups.push_back(join(spec.inputs) + " (inputs)");
  if (with_time_and_inputs && p) groups.push_back(join(spec.disturbances) + " (disturbances)");
  if (q) groups.push_back(join(names) + " (parameters)");
  groups.push_back(join_keys(builtins().constants) + " (constants)");
  return join(groups, "; ");
}

void EquationSystem::Impl::define(mu::Parser& parser, bool with_time_and_inputs) const {
  parser.DefineConst("_pi", kPi);
  if (with_time_and_inputs) {
    parser.DefineVar("t", t());
    for (unsigned k = 0; k < m; ++k) parser.DefineVar(spec.inputs[k], u() + k);
    for (unsigned k = 0; k < p; ++k) parser.DefineVar(spec.disturbances[k], d() + k);
  }
  for (unsigned k = 0; k < n; ++k) parser.DefineVar(spec.states[k], x() + k);
  for (unsigned k = 0; k < q; ++k) parser.DefineVar(spec.parameters[k].first, par() + k);
}

// Compiles one expression and returns its value at the current variables.
double EquationSystem::Impl::compile_one(mu::Parser& parser, const std::string& label, const std::string& text,
                                         bool is_output) const {
  const std::string head = label + " = " + quoted(text) + ": ";
  if (is_blank(text)) fail(head + "the expression is empty");
  if (const std::size_t at = find_assignment(text); at != std::string::npos)
    fail(head + "\"=\" at position " + std::to_string(at) +
         " (0-based) would assign a variable; compare with ==, or remove it");
  try {
    parser.SetExpr(text);
    int count = 0;
    const double* v = parser.Eval(count);
    if (count != 1)
      fail(head + "gives " + std::to_string(count) + " values (a comma separates expressions); expected one");
    return v[0];
  } catch (const mu::Parser::exception_type& e) {
    // muparser appends a space to the text; a position past the end means "at the end".
    const int len = static_cast<int>(text.size());
    const std::string at =
        e.GetPos() < 0 ? std::string()
                       : " at position " + std::to_string(std::min(e.GetPos(), len)) + " (0-based" +
                             (e.GetPos() >= len ? ", the end)" : ")");
    std::string token = e.GetToken();
    token.erase(token.find_last_not_of(" \t") + 1);  // muparser's appended space
    if (e.GetCode() == mu::ecUNASSIGNABLE_TOKEN && is_identifier(token)) {
      const std::size_t after = text.find_first_not_of(" \t", static_cast<std::size_t>(e.GetPos()) + token.size());
      const bool call = after != std::string::npos && text[after] == '(';
      if (call && !builtins().functions.count(token))
        fail(head + "unknown function " + quoted(token) + at + "; the functions are " +
             join_keys(builtins().functions));
      if (is_output) {
        const char* kind = token == "t" ? "the time"
                           : std::count(spec.inputs.begin(), spec.inputs.end(), token) ? "an input"
                           : std::count(spec.disturbances.begin(), spec.disturbances.end(), token) ? "a disturbance"
                                                                                                   : nullptr;
        if (kind)
          fail(head + quoted(token) + at + " is " + kind +
               "; outputs y = h(x) may reference only states and parameters, not inputs, disturbances or t");
      }
      if (!builtins().functions.count(token))
        fail(head + "unknown symbol " + quoted(token) + at + "; the symbols are " + known_symbols(!is_output));
      fail(head + "function " + quoted(token) + at + " needs its arguments in parentheses");
    }
    // muparser's token for a missing ")" is the ")" it expected.
    if (e.GetCode() == mu::ecMISSING_PARENS) token.clear();
    fail(head + "syntax error" + at + (token.empty() ? "" : " near " + quoted(token)) + ": " + e.GetMsg());
  }
}

// Compiles the comma-separated list of texts and checks that it evaluates to
// the values of the expressions compiled alone (if expected is given).
void EquationSystem::Impl::compile_all(mu::Parser& parser, const std::vector<std::string>& texts,
                                       const std::vector<double>* expected, const char* what) const {
  std::string all;
  for (const auto& e : texts) all += (all.empty() ? "(" : ",(") + e + ")";
  if (all.size() > kMaxExpression)
    fail(std::string(what) + ": together " + std::to_string(all.size()) + " characters; muparser accepts at most " +
         std::to_string(kMaxExpression));
  int count = 0;
  const double* v = nullptr;
  try {
    parser.SetExpr(all);
    v = parser.Eval(count);
  } catch (const mu::Parser::exception_type& e) {
    fail(std::string(what) + ": internal error: the expressions compile alone but not together: " + e.GetMsg());
  }
  bool same = count == static_cast<int>(texts.size());
  for (int k = 0; same && expected && k < count; ++k)
    same = v[k] == (*expected)[k] || (std::isnan(v[k]) && std::isnan((*expected)[k]));
  if (!same) fail(std::string(what) + ": internal error: muparser evaluates the expressions together differently");
}

std::string EquationSystem::Impl::values_text(bool with_time_and_inputs) const {
  std::string s;
  auto add = [&](const std::vector<std::string>& names, const double* v) {
    for (std::size_t k = 0; k < names.size(); ++k) s += (s.empty() ? "" : ", ") + names[k] + " = " + text::precise(v[k]);
  };
  add(spec.states, x());
  if (with_time_and_inputs) {
    add(spec.inputs, u());
    add(spec.disturbances, d());
  }
  return s;
}

void EquationSystem::Impl::fail_nonfinite(const std::string& label, const std::string& text, double value,
                                          bool with_time_and_inputs) const {
  fail(label + " = " + quoted(text) + " gave " + text::precise(value) +
       (with_time_and_inputs ? " at t = " + text::precise(*t()) : std::string()) + ": " + values_text(with_time_and_inputs));
}

EquationSystem::EquationSystem(const EquationSpec& spec) : impl_(std::make_unique<Impl>(spec, false)) {}

EquationSystem::EquationSystem(const EquationSystem& other)
    : impl_(other.impl_ ? std::make_unique<Impl>(other.impl_->spec, true) : nullptr) {}

EquationSystem& EquationSystem::operator=(const EquationSystem& other) {
  if (this != &other) impl_ = other.impl_ ? std::make_unique<Impl>(other.impl_->spec, true) : nullptr;
  return *this;
}

EquationSystem::EquationSystem(EquationSystem&& other) noexcept = default;
EquationSystem& EquationSystem::operator=(EquationSystem&& other) noexcept = default;
EquationSystem::~EquationSystem() = default;

unsigned EquationSystem::n() const { return impl_->n; }
unsigned EquationSystem::m() const { return impl_->m; }
unsigned EquationSystem::p() const { return impl_->p; }
unsigned EquationSystem::r() const { return static_cast<unsigned>(impl_->spec.outputs.size()); }
const EquationSpec& EquationSystem::spec() const { return impl_->spec; }

void EquationSystem::set_parameter(std::string_view name, double value) {
  auto& params = impl_->spec.parameters;
  for (unsigned k = 0; k < impl_->q; ++k) {
    if (params[k].first != name) continue;
    if (!std::isfinite(value))
      impl_->fail("set_parameter: parameter " + quoted(params[k].first) + ": expected a finite value, got " +
                  text::precise(value));
    params[k].second = value;
    impl_->par()[k] = value;
    return;
  }
  std::vector<std::string> names;
  for (const auto& pr : params) names.push_back(pr.first);
  impl_->fail("set_parameter: unknown parameter " + quoted(std::string(name)) + "; the parameters are " +
              (names.empty() ? std::string("none") : join(names)));
}

void EquationSystem::derivative(double t, const double* x, const double* u, const double* d, double* dx) const {
  Impl& s = *impl_;
  *s.t() = t;
  std::copy_n(x, s.n, s.x());
  if (s.m) std::copy_n(u, s.m, s.u());
  if (s.p) std::copy_n(d, s.p, s.d());
  double* out = s.dx_buf.data();
  if (!s.f_rows.empty()) {
    int count = 0;
    const double* v = s.f.Eval(count);
    for (std::size_t k = 0; k < s.f_rows.size(); ++k) out[s.f_rows[k]] = v[k];
  }
  for (unsigned i = 0; i < s.n; ++i) {
    if (s.dx_slot[i] >= 0) out[i] = s.vars[static_cast<std::size_t>(s.dx_slot[i])];  // muparser's value, exactly
    if (!std::isfinite(out[i])) s.fail_nonfinite(s.dx_label(i), s.spec.derivatives[i], out[i], true);
  }
  std::copy_n(out, s.n, dx);
}

void EquationSystem::output(const double* x, double* y) const {
  Impl& s = *impl_;
  if (s.y_direct) {  // the value muparser would return, exactly
    for (std::size_t j = 0; j < s.y_state.size(); ++j) {
      y[j] = x[s.y_state[j]];
      if (!std::isfinite(y[j])) {
        std::copy_n(x, s.n, s.x());  // the message reports the state
        s.fail_nonfinite(Impl::y_label(static_cast<unsigned>(j)), s.spec.outputs[j], y[j], false);
      }
    }
    return;
  }
  std::copy_n(x, s.n, s.x());
  int count = 0;
  const double* v = s.h.Eval(count);
  const unsigned r = static_cast<unsigned>(s.spec.outputs.size());
  for (unsigned j = 0; j < r; ++j)
    if (!std::isfinite(v[j])) s.fail_nonfinite(Impl::y_label(j), s.spec.outputs[j], v[j], false);
  std::copy_n(v, r, y);
}

}  // namespace adrc::sim

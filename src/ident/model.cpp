// Model structures: names, parameters and bounds (ident/model.hpp).
#include "adrc/ident/model.hpp"

#include <cctype>
#include <limits>
#include <string>

#include "adrc/ident/error.hpp"
#include "model_sim.hpp"

namespace adrc::ident {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
const char* const kSpellings =
    "fopdt, sopdt, sopdt-underdamped, integrating (each optionally -zero, but fopdt), a procest code "
    "(P1, P1D, P2, P2D, P2U, P2DU, P1I, P1DI, with Z for a zero: P2DZ, ...), adrc:N or adrc:N:poles (N = 1..8)";

[[noreturn]] void refuse(const std::string& text, const std::string& why) {
  throw DataError("--model \"" + text + "\": " + why + "; expected one of " + kSpellings);
}

ModelSpec parse_code(const std::string& text, std::string code) {
  ModelSpec m;
  if (code.size() < 2 || code[0] != 'P' || (code[1] != '1' && code[1] != '2')) refuse(text, "unknown model");
  m.order = code[1] - '0';
  m.delay = false;
  std::string seen;
  for (std::size_t i = 2; i < code.size(); ++i) {
    const char c = code[i];
    if (seen.find(c) != std::string::npos || std::string("DIUZ").find(c) == std::string::npos)
      refuse(text, std::string("unexpected letter '") + c + "' in the procest code");
    seen += c;
    if (c == 'D') m.delay = true;
    if (c == 'I') m.integrating = true;
    if (c == 'U') m.underdamped = true;
    if (c == 'Z') m.zero = true;
  }
  if (m.integrating && m.order != 1) refuse(text, "an integrating model has one lag here (P1I, P1DI)");
  if (m.underdamped && m.order != 2) refuse(text, "an underdamped model has two poles (P2U, P2DU)");
  if (m.zero && m.order == 1 && !m.integrating)
    refuse(text, "a first-order model with a zero has a direct feedthrough, not offered");
  return m;
}

}  // namespace

ModelSpec parse_model(const std::string& text) {
  if (text.rfind("adrc:", 0) == 0) {
    ModelSpec m;
    m.kind = ModelSpec::Kind::chain;
    m.delay = false;
    std::string rest = text.substr(5);
    const std::size_t colon = rest.find(':');
    if (colon != std::string::npos) {
      if (rest.substr(colon + 1) != "poles") refuse(text, "after adrc:N only \":poles\" may follow");
      m.estimate_poles = true;
      rest = rest.substr(0, colon);
    }
    if (rest.size() != 1 || rest[0] < '1' || rest[0] > '8') refuse(text, "N must be an integer 1..8");
    m.order = rest[0] - '0';
    return m;
  }
  std::string base = text;
  bool zero = false;
  if (base.size() > 5 && base.compare(base.size() - 5, 5, "-zero") == 0) {
    zero = true;
    base = base.substr(0, base.size() - 5);
  }
  std::string code;
  if (base == "fopdt") code = "P1D";
  else if (base == "sopdt") code = "P2D";
  else if (base == "sopdt-underdamped") code = "P2DU";
  else if (base == "integrating") code = "P1DI";
  if (!code.empty()) return parse_code(text, zero ? code + "Z" : code);
  std::string upper;
  for (const char c : text) upper += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return parse_code(text, upper);
}

std::string model_name(const ModelSpec& m) {
  if (m.kind == ModelSpec::Kind::chain) return "adrc:" + std::to_string(m.order) + (m.estimate_poles ? ":poles" : "");
  std::string s = "P" + std::to_string(m.order);
  if (m.delay) s += "D";
  if (m.integrating) s += "I";
  if (m.underdamped) s += "U";
  if (m.zero) s += "Z";
  return s;
}

std::string model_formula(const ModelSpec& m) {
  if (m.kind == ModelSpec::Kind::chain) {
    const std::string n = std::to_string(m.order);
    if (m.estimate_poles) return "y^(" + n + ") + a_" + std::to_string(m.order - 1) + " y^(" + std::to_string(m.order - 1) + ") + ... + a_0 y = b0 u + f0";
    if (m.known_poles.size() > 0) return "b0 / prod(s - p_i), the poles given, with f0 a constant disturbance";
    return "y^(" + n + ") = b0 u + f0";
  }
  std::string num = "Kp";
  if (m.zero) num += " (1 + Tz s)";
  if (m.delay) num += " e^(-Td s)";
  std::string den;
  if (m.integrating) den = "s (1 + Tp1 s)";
  else if (m.underdamped) den = "(1 + 2 Zeta Tw s + (Tw s)^2)";
  else if (m.order == 2) den = "((1 + Tp1 s)(1 + Tp2 s))";
  else den = "(1 + Tp1 s)";
  return num + " / " + den;
}

std::vector<ParameterInfo> model_parameters(const ModelSpec& m) {
  std::vector<ParameterInfo> p;
  if (m.kind == ModelSpec::Kind::chain) {
    p.push_back({"b0", -kInf, kInf, "input gain"});
    if (m.estimate_poles)
      for (int i = 0; i < m.order; ++i)
        p.push_back({"a" + std::to_string(i), -kInf, kInf, "denominator coefficient of s^" + std::to_string(i)});
    return p;
  }
  p.push_back({"Kp", -kInf, kInf, m.integrating ? "gain [y/(u s)]" : "static gain [y/u]"});
  if (m.underdamped) {
    p.push_back({"Tw", 0, kInf, "time constant of the complex poles, 1/omega_n [s]", true});
    p.push_back({"Zeta", 0, 1, "damping ratio", true});
  } else {
    p.push_back({"Tp1", 0, kInf, "time constant [s]", true});
    if (m.order == 2) p.push_back({"Tp2", 0, kInf, "second time constant [s]", true});
  }
  if (m.delay) p.push_back({"Td", 0, kInf, "dead time [s]"});
  if (m.zero) p.push_back({"Tz", -kInf, kInf, "zero's time constant [s]"});
  return p;
}

std::vector<ParameterInfo> experiment_parameters(const ModelSpec& m) {
  if (m.kind == ModelSpec::Kind::process) return {{"y0", -kInf, kInf, "output at rest before the experiment"}};
  std::vector<ParameterInfo> p;
  for (int i = 0; i < m.order; ++i)
    p.push_back({"x0_" + std::to_string(i), -kInf, kInf, "initial y^(" + std::to_string(i) + ")"});
  p.push_back({"f0", -kInf, kInf, "constant total disturbance"});
  return p;
}

LtiModel to_lti(const ModelSpec& m, const std::vector<double>& theta) {
  if (theta.size() != model_parameters(m).size())
    throw DataError("model " + model_name(m) + ": " + std::to_string(theta.size()) + " parameters given, expected " +
                    std::to_string(model_parameters(m).size()));
  const detail::Lti<double> s = detail::build(m, theta.data());
  LtiModel out{s.A, s.B, s.C, s.delay};
  if (m.kind == ModelSpec::Kind::chain) out.B *= theta[0];
  return out;
}

}  // namespace adrc::ident

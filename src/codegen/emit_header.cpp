#include "adrc/codegen/emit_header.hpp"

#include <fmt/format.h>

#include <cctype>
#include <cfloat>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <utility>

#include "adrc/design/text.hpp"
#include "adrc/scenario/option_names.hpp"
#include "header_checks.hpp"

namespace adrc::codegen {
namespace {

using design::Matrix;
using detail::comment_safe;

// The shortest decimal that reads back as v (messages and comments).
std::string shortest(double v) { return fmt::format("{}", v); }

// A literal that reads back as exactly v in the scalar type (v already
// rounded to it). Always carries a '.' or an exponent, so "1" becomes "1.0f".
std::string literal(double v, HeaderScalar s) {
  std::string t = s == HeaderScalar::float32 ? fmt::format("{:.9g}", v) : fmt::format("{:.17g}", v);
  if (t.find_first_of(".e") == std::string::npos) t += ".0";
  if (s == HeaderScalar::float32) t += "f";
  return t;
}

const char* scalar_name(HeaderScalar s) { return s == HeaderScalar::float32 ? "float" : "double"; }

double scalar_max(HeaderScalar s) {
  return s == HeaderScalar::float32 ? static_cast<double>(FLT_MAX) : DBL_MAX;
}

double to_scalar(double v, HeaderScalar s) {
  return s == HeaderScalar::float32 ? static_cast<double>(static_cast<float>(v)) : v;
}

class Emitter {
 public:
  Emitter(const scenario::Scenario& s, const scenario::GammaCase& c, const HeaderOptions& o) : s_(s), c_(c), o_(o) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw scenario::ScenarioError(s_.source + ": Gamma case \"" + c_.name + "\": --emit-header: " + what);
  }

  // v in the scalar type; refuses a value that is not finite there.
  double value(const std::string& field, double v) const {
    const double r = to_scalar(v, o_.scalar);
    if (!std::isfinite(r))
      fail(fmt::format("{} = {} is not finite in {}; expected a finite gain (|value| <= {})", field,
                       shortest(v), scalar_name(o_.scalar), shortest(scalar_max(o_.scalar))));
    return r;
  }

  // "{a, b}" for a vector, "{{a, b}, {c, d}}" for a matrix (rows x cols).
  std::string matrix(const std::string& field, const Matrix& M, Eigen::Index rows, Eigen::Index cols) const {
    std::string out = "{";
    for (Eigen::Index i = 0; i < rows; ++i) {
      out += i ? ", {" : "{";
      for (Eigen::Index j = 0; j < cols; ++j)
        out += (j ? ", " : "") + literal(value(fmt::format("{}({},{})", field, i, j), M(i, j)), o_.scalar);
      out += "}";
    }
    return out + "}";
  }

  std::string vector(const std::string& field, const std::vector<double>& v) const {
    std::string out = "{";
    for (std::size_t i = 0; i < v.size(); ++i)
      out += (i ? ", " : "") + literal(value(fmt::format("{}[{}]", field, i), v[i]), o_.scalar);
    return out + "}";
  }

  // A measurement range: the option, or +-max of the scalar type.
  void range(const char* lo_name, const char* hi_name, const std::vector<double>& lo,
             const std::vector<double>& hi, std::size_t n, std::vector<double>& out_lo,
             std::vector<double>& out_hi) const {
    if (lo.empty() && hi.empty()) {
      out_lo.assign(n, -scalar_max(o_.scalar));
      out_hi.assign(n, scalar_max(o_.scalar));
      return;
    }
    if (lo.size() != n || hi.size() != n)
      fail(fmt::format("{} has {} and {} has {} values; expected {} each (one per {})", lo_name, lo.size(),
                       hi_name, hi.size(), n, lo_name[0] == 'y' ? "output" : "state"));
    for (std::size_t i = 0; i < n; ++i) {
      if (!std::isfinite(lo[i]) || !std::isfinite(hi[i]))
        fail(fmt::format("{}[{}] = {}, {}[{}] = {}: expected finite bounds", lo_name, i, shortest(lo[i]), hi_name,
                         i, shortest(hi[i])));
      if (!(lo[i] < hi[i]))
        fail(fmt::format("{}[{}] = {} >= {}[{}] = {}: expected min < max", lo_name, i, shortest(lo[i]), hi_name, i,
                         shortest(hi[i])));
    }
    out_lo = lo;
    out_hi = hi;
  }

 private:
  const scenario::Scenario& s_;
  const scenario::GammaCase& c_;
  const HeaderOptions& o_;
};

}  // namespace

std::string make_header_name(const scenario::Scenario& s, const scenario::GammaCase& c) {
  std::string out;
  for (const std::string& part : {s.name, c.name}) {
    std::string p;
    for (char ch : part) {
      const bool ok = std::isalnum(static_cast<unsigned char>(ch)) != 0;
      if (ok)
        p += static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
      else if (!p.empty() && p.back() != '_')
        p += '_';
    }
    while (!p.empty() && p.back() == '_') p.pop_back();
    if (p.empty()) continue;
    out += (out.empty() ? "" : "_") + p;
  }
  if (out.empty()) out = "gains";
  if (std::isdigit(static_cast<unsigned char>(out[0]))) out = "g_" + out;
  return out;
}

std::string emit_header(const scenario::Scenario& s, const scenario::GammaCase& c, const design::Design& d,
                        const HeaderOptions& o) {
  const Emitter em(s, c, o);
  const std::string name = o.name.empty() ? make_header_name(s, c) : o.name;
  if (const std::string why = detail::emit_refusal(d, name); !why.empty()) em.fail(why);
  const design::DiscreteEso& e = *d.eso;
  const double rho = d.sampled->spectral_radius;
  const double ts = to_scalar(e.Ts, o.scalar);
  const double min_normal = o.scalar == HeaderScalar::float32 ? static_cast<double>(FLT_MIN) : DBL_MIN;
  if (!(std::isfinite(ts) && ts >= min_normal))
    em.fail(fmt::format("sampling.Ts = {} s is not representable in {}; expected a positive normal number "
                        "in [{}, {}]",
                        shortest(e.Ts), scalar_name(o.scalar), shortest(min_normal), shortest(scalar_max(o.scalar))));

  const auto NX = d.lq.K.cols(), NU = d.lq.K.rows(), NE = d.aug.A.rows(), NY = d.aug.C.rows();
  const auto NQ = NE - NX;
  for (Eigen::Index i = 0; i < NU; ++i)
    if (!std::isfinite(to_scalar(d.u_min(i), o.scalar)) || !std::isfinite(to_scalar(d.u_max(i), o.scalar)))
      em.fail(fmt::format("limits.u_min[{}] = {}, limits.u_max[{}] = {}: expected finite input limits in {}",
                          i, shortest(d.u_min(i)), i, shortest(d.u_max(i)), scalar_name(o.scalar)));

  const bool measured = d.G.size() > 0;
  const Matrix G = measured ? d.G : Matrix::Zero(NU, NX);
  std::vector<double> y_lo, y_hi, x_lo, x_hi;
  em.range("y_min", "y_max", o.y_min, o.y_max, static_cast<std::size_t>(NY), y_lo, y_hi);
  em.range("x_min", "x_max", o.x_min, o.x_max, static_cast<std::size_t>(NX), x_lo, x_hi);
  const std::vector<double> u_lo(d.u_min.data(), d.u_min.data() + NU), u_hi(d.u_max.data(), d.u_max.data() + NU);

  // Values first, so that a refusal leaves no partial text.
  const std::string v_ts = literal(ts, o.scalar);
  const std::string v_phi = em.matrix("Phi", e.Phi, NE, NE), v_gam = em.matrix("Gam", e.Gam, NE, NU),
                    v_lp = em.matrix("Lp", e.Lp, NE, NY), v_m = em.matrix("M", e.M, NE, NY),
                    v_ct = em.matrix("Ct", e.Ct, NY, NE), v_f = em.matrix("F", d.F, NU, NE),
                    v_g = em.matrix("G", G, NU, NX);
  const std::string v_umin = em.vector("u_min", u_lo), v_umax = em.vector("u_max", u_hi),
                    v_ymin = em.vector("y_min", y_lo), v_ymax = em.vector("y_max", y_hi),
                    v_xmin = em.vector("x_min", x_lo), v_xmax = em.vector("x_max", x_hi);

  std::string guard = "ADRC_GENERATED_";
  for (char ch : name) guard += static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  guard += "_H";
  const std::string source = std::filesystem::path(s.source).filename().string();
  const std::string form(scenario::option_name(scenario::kEsoForms, e.form));

  std::string h;
  h += "/* Generated by adrc (Kang, Paek & Rim 2022 error-based ADRC). Do not edit; regenerate with\n";
  std::string ranges;
  const auto list = [&](const char* flag, const std::vector<double>& v) {
    if (v.empty()) return;
    ranges += std::string(" ") + flag + " ";
    for (std::size_t i = 0; i < v.size(); ++i) ranges += (i ? "," : "") + fmt::format("{}", v[i]);
  };
  list("--y-min", o.y_min);
  list("--y-max", o.y_max);
  list("--x-min", o.x_min);
  list("--x-max", o.x_max);
  h += "   `adrc design " + comment_safe(source) + " --emit-header OUT.h --case \"" + comment_safe(c.name) + "\"" +
       (o.scalar == HeaderScalar::float64 ? " --double" : "") + ranges + "`.\n";
  if (!o.generator.empty()) h += "   Generator: " + comment_safe(o.generator) + "\n";
  h += "\n";
  h += "   Scenario:          " + comment_safe(s.name) + " (" + comment_safe(source) + ")\n";
  if (!s.description.empty()) h += "                      " + comment_safe(s.description) + "\n";
  h += "   Gamma case:        \"" + comment_safe(c.name) + "\", Gamma = " + text::format_matrix(d.Gamma) + "\n";
  h += "   Gamma_effective:   " + text::format_matrix(d.Gamma_effective) + " (B_u Pi Gamma, the part that acts)\n";
  h += "   Control law:       " +
       std::string(measured ? "u = sat(-F e^ - G x), G = Pi Gamma on the measured state error (eq. 23)"
                            : "u = sat(-F e^), F = [K_LQ + Pi Gamma, Pi B_f] (eqs. 5-7)") +
       "\n";
  h += "   K_LQ = " + text::format_matrix(d.lq.K) + ", L = " + text::format_matrix(d.L) + "\n";
  h += "   F = " + text::format_matrix(d.F) + (measured ? ", G = " + text::format_matrix(d.G) : std::string()) + "\n";
  h += fmt::format("   Sampling:          Ts = {} s ({} Hz), {} ESO, {} form\n", text::format_number(e.Ts),
                   text::format_number(1.0 / e.Ts), scenario::option_of(scenario::kEsoDiscretizations, e.method).description, form);
  h += "   Observer poles:    " + text::format_poles(text::sorted_continuous_poles(d.observer_poles)) + " (continuous)\n";
  h += "   Closed-loop poles: " + text::format_poles(text::sorted_continuous_poles(d.continuous.poles)) +
       " (continuous linearization)\n";
  h += "   Sampled poles:     " + text::format_poles(text::sorted_sampled_poles(d.sampled->poles)) + "\n";
  h += "   Spectral radius:   " + text::format_number(rho) + " (sampled closed loop, < 1)\n";
  h += fmt::format("   Scalar:            {}; numbers round-trip exactly ({})\n", scalar_name(o.scalar),
                   o.scalar == HeaderScalar::float32 ? "%.9g" : "%.17g");
  h += "\n";
  h += "   Use:  " + name + "::ControllerType ctl(" + name + "::gains);\n";
  h += "         adrc::core::Status st = ctl.step(y, " + std::string(measured ? "x, " : "") + "u);\n";
  h += "   y is the measured output error y - C r";
  h += measured ? ", x the measured state error x - r.\n" : ".\n";
  h += "*/\n";
  h += "#ifndef " + guard + "\n#define " + guard + "\n\n";
  h += "#include \"adrc/core/static_controller.hpp\"\n\n";
  h += "namespace " + name + " {\n\n";
  h += fmt::format("typedef {} Scalar;\n", scalar_name(o.scalar));
  h += fmt::format("constexpr unsigned NX = {}, NQ = {}, NU = {}, NY = {};\n", NX, NQ, NU, NY);
  h += "typedef adrc::core::Gains<Scalar, NX, NQ, NU, NY> GainsType;\n";
  h += "\n";
  h += "// The gains are a static member of a class template: that has linkage in every\n";
  h += "// translation unit (C++14 has no inline variables), so it can be the template\n";
  h += "// argument of StaticController, which folds every structural 0 and 1 away.\n";
  h += "template <int = 0>\n";
  h += "struct Holder {\n";
  h += "  static constexpr GainsType gains = {\n";
  h += fmt::format("      adrc::core::EsoForm::{},\n", form);
  const std::pair<std::string, std::string> fields[] = {
      {v_ts, "Ts [s] (" + shortest(e.Ts) + ")"},
      {v_phi, "Phi"},
      {v_gam, "Gam"},
      {v_lp, "Lp"},
      {v_m, "M"},
      {v_ct, "Ct"},
      {v_f, "F"},
      {v_g, "G"},
      {measured ? "true" : "false", "use_measured_state"},
      {v_umin, "u_min"},
      {v_umax, "u_max"},
      {v_ymin, "y_min: valid measurement range"},
      {v_ymax, "y_max"},
      {v_xmin, "x_min: valid measured-state range"},
      {v_xmax, "x_max"}};
  const std::size_t nf = sizeof fields / sizeof fields[0];
  for (std::size_t i = 0; i < nf; ++i)
    h += "      " + fields[i].first + (i + 1 < nf ? ",  // " : "   // ") + fields[i].second + "\n";
  h += "  };\n";
  h += "};\n";
  h += "template <int I>\n";
  h += "constexpr GainsType Holder<I>::gains;\n\n";
  h += "static constexpr const GainsType& gains = Holder<>::gains;\n";
  h += "typedef adrc::core::StaticController<GainsType, Holder<>::gains> ControllerType;\n\n";
  if (s.simulation && !s.simulation->options.rate_limit.empty()) {  // [simulation] rate_limit (issue 27)
    std::string v;
    for (std::size_t i = 0; i < s.simulation->options.rate_limit.size(); ++i)
      v += (i ? ", " : "") + literal(to_scalar(s.simulation->options.rate_limit[i] * e.Ts, o.scalar), o.scalar);
    h += "// The rate limit per sample, [simulation] rate_limit times Ts: ctl.set_rate_limit(kRateLimit).\n";
    h += "constexpr Scalar kRateLimit[NU] = {" + v + "};\n\n";
  }
  h += "}  // namespace " + name + "\n\n";
  h += "#endif  // " + guard + "\n";
  return h;
}

}  // namespace adrc::codegen

#include "adrc/codegen/emit_fixed_header.hpp"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <vector>

#include "adrc/design/text.hpp"
#include "adrc/scenario/option_names.hpp"
#include "header_checks.hpp"

namespace adrc::codegen {
namespace {

using design::Matrix;
using design::Vector;
using detail::comment_safe;

std::string num(double v) { return fmt::format("{}", v); }

// The largest fraction bits f <= 30 with b 2^f <= 2^30 (a factor 2 of headroom
// below the int32 limit); INT_MIN-free because b < 2^30 is checked first.
int frac_bits(double b) {
  if (!(b > 0)) return 30;
  int e = 0;
  std::frexp(b, &e);  // b <= 2^e
  return std::min(30, 30 - e);
}

// One term g * src of a fixed-point sum.
struct Product {
  std::string field;  // e.g. "Phi(1,0)", for the quantization report
  double g;           // the exact (double) gain
  std::string src;    // C++ expression of the source, an int32 in Q fsrc
  int fsrc;
  double bsrc;  // bound of |src|
  double rsrc;  // one-step error bound of src against exact arithmetic
  double qsrc;  // the same, rounding only (against exact arithmetic with the quantized gains)
};

// One-step error bounds of a sum: against the exact gains, and rounding only.
struct Err {
  double total = 0, round = 0;
};

class FixedEmitter {
 public:
  FixedEmitter(const scenario::Scenario& s, const scenario::GammaCase& c) : s_(s), c_(c) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw scenario::ScenarioError(s_.source + ": Gamma case \"" + c_.name + "\": --emit-header --fixed-point: " + what);
  }

  int frac(const std::string& what, double b) const {
    if (!(b <= std::ldexp(1.0, 30)))
      fail(fmt::format("{} is bounded by {}, above 2^30 = {}; expected a bound the int32 Q formats hold (narrow "
                       "--y-min/--y-max or the limits)",
                       what, num(b), num(std::ldexp(1.0, 30))));
    return frac_bits(b);
  }

  // |e_i| <= sum_k sum_j |(A^k B)_ij| W_j for every input sequence with
  // |w_j| <= W_j from e(0) = 0. The sum runs to the first K with
  // a = ||A^K||_inf <= 1e-6; the rest is at most a / (1 - a) times
  // T = sum_j W_j sum_{k<K} max_p |(A^k B)_pj|, since for k = mK + r,
  // |(A^k B)_ij| <= a^m max_p |(A^r B)_pj|.
  Vector l1_bound(const Matrix& A, const Matrix& B, const Vector& W) const {
    const double rho = A.eigenvalues().cwiseAbs().maxCoeff();
    if (!(rho < 1))
      fail(fmt::format("the observer's error dynamics have spectral radius {}; expected < 1 (a Schur-stable ESO, "
                       "whose l1 gain bounds the state)",
                       num(rho)));
    Vector S = Vector::Zero(A.rows());
    double T = 0;
    Matrix P = B, Ak = Matrix::Identity(A.rows(), A.cols());
    for (int k = 0; k < 1000000; ++k) {
      S += P.cwiseAbs() * W;
      T += (P.cwiseAbs().colwise().maxCoeff().transpose().array() * W.array()).sum();
      P = A * P;
      Ak = A * Ak;
      const double a = Ak.cwiseAbs().rowwise().sum().maxCoeff();
      if (a <= 1e-6) return (S.array() + T * a / (1 - a)).matrix();
    }
    fail(fmt::format("the observer's error dynamics (spectral radius {}) decay too slowly for the l1 bound; expected "
                     "||A^k|| <= 1e-6 within 10^6 samples",
                     num(rho)));
  }

  // Statements computing `var` (int32, Q fd) = sum of the terms; sets the
  // one-step error bounds of var (real units) and appends to the report.
  std::string sum(const std::string& var, int fd, const std::vector<Product>& terms, Err& err) {
    std::string code;
    const double ulp = std::ldexp(1.0, -fd);
    err = Err{};
    bool first = true;
    for (const Product& t : terms) {
      if (t.g == 0) continue;
      std::string expr;
      bool negate = false;
      const int S = t.fsrc - fd;
      // Exact +-1, or a gain that quantizes to +-1 (e.g. Phi = 1 + a Ts below
      // the mantissa's resolution): a shifted add, no product.
      int k = 0, R = 0;
      long long m = 0;
      double gq = t.g;
      if (t.g != 1 && t.g != -1) {
        int e = 0;
        std::frexp(std::abs(t.g), &e);  // |g| in [2^(e-1), 2^e)
        k = 15 - e;                     // |g| 2^k in [2^14, 2^15)
        m = std::llround(std::ldexp(t.g, k));
        if (std::llabs(m) > 32767) m = std::llround(std::ldexp(t.g, --k));
        R = k - 16 + t.fsrc - fd;
        if (R > 30) {  // a gain tiny against the ulp ratio: fewer mantissa bits
          k -= R - 30;
          R = 30;
          m = std::llround(std::ldexp(t.g, k));
        }
        if (R < -30)
          fail(fmt::format("{} = {} needs a left shift of {} bits after the product; expected <= 30", t.field,
                           num(t.g), -R));
        gq = std::ldexp(static_cast<double>(m), -k);
      }
      err.total += std::abs(gq - t.g) * t.bsrc + std::max(std::abs(gq), std::abs(t.g)) * t.rsrc;
      err.round += std::abs(gq) * t.qsrc;
      if (gq == 1 || gq == -1) {
        if (S < -30 || S > 31) fail(fmt::format("{}: shift by {} bits; expected |shift| <= 30", t.field, S));
        if (gq != t.g)
          report_ += fmt::format("     {:<10} = {:<24} -> {:>6} (a shifted add)   rel. error {:.2e}\n", t.field,
                                 num(t.g), gq, std::abs(gq - t.g) / std::abs(t.g));
        expr = fmt::format("fx::shift<{}>({}, ovf)", S, t.src);
        negate = gq < 0;
        err.total += S > 0 ? 0.5 * ulp : 0.0;
        err.round += S > 0 ? 0.5 * ulp : 0.0;
        ++shifts_;
      } else {
        report_ += fmt::format("     {:<10} = {:<24} -> {:>6} * 2^{:<4} rel. error {:.2e}{}\n", t.field, num(t.g), m,
                               -k, std::abs(gq - t.g) / std::abs(t.g), m == 0 ? " (quantized to 0: dropped)" : "");
        if (m == 0) continue;
        const double op = (R > 0 ? 0.5 + std::ldexp(1.0, -R) : std::ldexp(1.0, -R)) * ulp;  // mul<R>
        err.total += op;
        err.round += op;
        expr = fmt::format("fx::mul<{}>({}, {}, ovf)", R, t.src, m);
        ++muls_;
      }
      if (first)
        code += fmt::format("    q32 {} = {};\n", var, negate ? "fx::neg(" + expr + ", ovf)" : expr);
      else
        code += fmt::format("    {} = fx::{}({}, {}, ovf);\n", var, negate ? "sub" : "add", var, expr);
      first = false;
    }
    if (first) code += fmt::format("    const q32 {} = 0;\n", var);
    return code;
  }

  const std::string& report() const { return report_; }
  int muls() const { return muls_; }
  int shifts() const { return shifts_; }

 private:
  const scenario::Scenario& s_;
  const scenario::GammaCase& c_;
  std::string report_;
  int muls_ = 0, shifts_ = 0;
};

std::string int_list(const std::vector<int>& v) {
  std::string o = "{";
  for (std::size_t i = 0; i < v.size(); ++i) o += (i ? ", " : "") + std::to_string(v[i]);
  return o + "}";
}

std::string dbl_list(const std::vector<double>& v) {
  std::string o = "{";
  for (std::size_t i = 0; i < v.size(); ++i) o += (i ? ", " : "") + fmt::format("{:.17g}", v[i]);
  return o + "}";
}

std::string q32_list(const std::vector<long long>& v) {
  std::string o = "{";
  for (std::size_t i = 0; i < v.size(); ++i)
    o += (i ? ", " : "") + (v[i] == -2147483648LL ? std::string("-2147483647 - 1") : std::to_string(v[i]));
  return o + "}";
}

// A measurement range, required for the fixed-point Q formats.
void check_range(const FixedEmitter& em, const char* lo_name, const char* hi_name, const std::vector<double>& lo,
                 const std::vector<double>& hi, std::size_t n, const char* what) {
  if (lo.size() != n || hi.size() != n)
    em.fail(fmt::format("--{} has {} and --{} has {} values; expected {} each (one per {}): the fixed-point Q "
                        "formats are chosen from this range",
                        lo_name, lo.size(), hi_name, hi.size(), n, what));
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isfinite(lo[i]) || !std::isfinite(hi[i]) || !(lo[i] < hi[i]))
      em.fail(fmt::format("--{}[{}] = {}, --{}[{}] = {}: expected finite bounds with min < max", lo_name, i,
                          num(lo[i]), hi_name, i, num(hi[i])));
}

}  // namespace

std::string emit_fixed_header(const scenario::Scenario& s, const scenario::GammaCase& c, const design::Design& d,
                              const HeaderOptions& o) {
  FixedEmitter em(s, c);
  const std::string name = o.name.empty() ? make_header_name(s, c) + "_fixed" : o.name;
  if (const std::string why = detail::emit_refusal(d, name); !why.empty()) em.fail(why);
  const design::DiscreteEso& e = *d.eso;
  const auto NX = d.lq.K.cols(), NU = d.lq.K.rows(), NE = d.aug.A.rows(), NY = d.aug.C.rows();
  const bool measured = d.G.size() > 0;
  const bool current = e.form == core::EsoForm::current;
  check_range(em, "y-min", "y-max", o.y_min, o.y_max, static_cast<std::size_t>(NY), "output");
  if (measured) check_range(em, "x-min", "x-max", o.x_min, o.x_max, static_cast<std::size_t>(NX), "state");

  // ---- Bounds (docs/fixed_point.md, "Ranges") ------------------------------
  Vector U(NU), Y(NY), X = Vector::Zero(NX);
  for (Eigen::Index i = 0; i < NU; ++i) U(i) = std::max(std::abs(d.u_min(i)), std::abs(d.u_max(i)));
  for (Eigen::Index i = 0; i < NY; ++i)
    Y(i) = std::max(std::abs(o.y_min[static_cast<std::size_t>(i)]), std::abs(o.y_max[static_cast<std::size_t>(i)]));
  if (measured)
    for (Eigen::Index i = 0; i < NX; ++i)
      X(i) = std::max(std::abs(o.x_min[static_cast<std::size_t>(i)]), std::abs(o.x_max[static_cast<std::size_t>(i)]));
  const Matrix I = Matrix::Identity(NE, NE);
  const Matrix Ao = current ? Matrix(e.Phi * (I - e.M * e.Ct)) : Matrix(e.Phi - e.Lp * e.Ct);
  Matrix Bo(NE, NU + NY);
  Bo << e.Gam, (current ? Matrix(e.Phi * e.M) : e.Lp);
  Vector W(NU + NY);
  W << U, Y;
  const Vector E = em.l1_bound(Ao, Bo, W);
  const Vector Nu = Y + e.Ct.cwiseAbs() * E;
  const Vector Ec = current ? Vector(E + e.M.cwiseAbs() * Nu) : E;
  const Matrix G = measured ? d.G : Matrix::Zero(NU, NX);
  const Vector Ua = d.F.cwiseAbs() * Ec + G.cwiseAbs() * X;
  const Vector En = e.Phi.cwiseAbs() * Ec + e.Gam.cwiseAbs() * U + (current ? Vector::Zero(NE) : Vector(e.Lp.cwiseAbs() * Nu));

  // ---- Q formats -------------------------------------------------------------
  std::vector<int> qy, qx, qu, qe, qnu, qec, qacc;
  for (Eigen::Index i = 0; i < NY; ++i) {
    qy.push_back(em.frac(fmt::format("y[{}]", i), Y(i)));
    qnu.push_back(em.frac(fmt::format("the innovation nu[{}]", i), Nu(i)));
  }
  for (Eigen::Index i = 0; i < NX; ++i) qx.push_back(measured ? em.frac(fmt::format("x[{}]", i), X(i)) : 30);
  // u leaves in the format of its sum: no shift after the clamp (the
  // resolution, 2^-kQacc, is still far finer than any actuator's).
  for (Eigen::Index i = 0; i < NU; ++i) {
    qacc.push_back(em.frac(fmt::format("the control-law sum for u[{}]", i), std::max(Ua(i), U(i))));
    qu.push_back(qacc.back());
  }
  for (Eigen::Index i = 0; i < NE; ++i) {
    qe.push_back(em.frac(fmt::format("the ESO state e[{}] and its update", i), std::max(E(i), En(i))));
    qec.push_back(current ? em.frac(fmt::format("the corrected estimate e_c[{}]", i), Ec(i)) : qe.back());
  }

  // ---- The step, as straight-line code ------------------------------------
  std::string body;
  std::vector<Err> r_nu(NY), r_ec(NE), r_u(NU), r_e(NE);
  std::vector<double> r_uo(NU), q_uo(NU), r_ev(NE), q_ev(NE);
  body += "    // nu = y - Ct e (eq. 4)\n";
  for (Eigen::Index i = 0; i < NY; ++i) {
    std::vector<Product> t{{"y", 1.0, fmt::format("y[{}]", i), qy[i], Y(i), 0.0, 0.0}};
    for (Eigen::Index j = 0; j < NE; ++j)
      t.push_back({fmt::format("Ct({},{})", i, j), -e.Ct(i, j), fmt::format("e_[{}]", j), qe[j], E(j), 0.0, 0.0});
    body += em.sum(fmt::format("nu{}", i), qnu[i], t, r_nu[i]);
  }
  std::string ec_name = "e_";
  if (current) {
    body += "    // e_c = e + M nu (current form)\n";
    for (Eigen::Index i = 0; i < NE; ++i) {
      std::vector<Product> t{{"e", 1.0, fmt::format("e_[{}]", i), qe[i], E(i), 0.0, 0.0}};
      for (Eigen::Index j = 0; j < NY; ++j)
        t.push_back({fmt::format("M({},{})", i, j), e.M(i, j), fmt::format("nu{}", j), qnu[j], Nu(j),
                     r_nu[j].total, r_nu[j].round});
      body += em.sum(fmt::format("ec{}", i), qec[i], t, r_ec[i]);
    }
  }
  const auto ec = [&](Eigen::Index j) {
    return current ? fmt::format("ec{}", j) : fmt::format("e_[{}]", j);
  };
  body += measured ? "    // u = sat(-F e_c - G x) (eqs. 5-7, 23)\n" : "    // u = sat(-F e_c) (eqs. 5-7)\n";
  std::vector<long long> umin_acc, umax_acc;
  for (Eigen::Index i = 0; i < NU; ++i) {
    std::vector<Product> t;
    for (Eigen::Index j = 0; j < NE; ++j)
      t.push_back({fmt::format("F({},{})", i, j), -d.F(i, j), ec(j), qec[j], Ec(j), r_ec[j].total, r_ec[j].round});
    for (Eigen::Index j = 0; j < NX; ++j)
      t.push_back({fmt::format("G({},{})", i, j), -G(i, j), fmt::format("x[{}]", j), qx[j], X(j), 0.0, 0.0});
    body += em.sum(fmt::format("a{}", i), qacc[i], t, r_u[i]);
    // The limits rounded inwards: the clamp never exceeds the real limits (<= 1 ulp inside).
    umin_acc.push_back(static_cast<long long>(std::ceil(std::ldexp(d.u_min(i), qacc[i]))));
    umax_acc.push_back(static_cast<long long>(std::floor(std::ldexp(d.u_max(i), qacc[i]))));
    r_u[i].total += std::ldexp(1.0, -qacc[i]);
    r_u[i].round += std::ldexp(1.0, -qacc[i]);
    r_uo[i] = r_u[i].total + (qacc[i] > qu[i] ? std::ldexp(0.5, -qu[i]) : 0.0);
    q_uo[i] = r_u[i].round + (qacc[i] > qu[i] ? std::ldexp(0.5, -qu[i]) : 0.0);
    body += fmt::format("    const q32 ua{0} = fx::clamp(a{0}, kUMinAcc[{0}], kUMaxAcc[{0}], st);\n", i);
    body += fmt::format("    const q32 uo{0} = fx::shift<{1}>(ua{0}, ovf);\n", i, qacc[i] - qu[i]);
  }
  body += current ? "    // e+ = Phi e_c + Gam u\n" : "    // e+ = Phi e + Gam u + Lp nu\n";
  for (Eigen::Index i = 0; i < NE; ++i) {
    std::vector<Product> t;
    for (Eigen::Index j = 0; j < NE; ++j)
      t.push_back({fmt::format("Phi({},{})", i, j), e.Phi(i, j), ec(j), qec[j], Ec(j), r_ec[j].total,
                   r_ec[j].round});
    for (Eigen::Index j = 0; j < NU; ++j)
      t.push_back({fmt::format("Gam({},{})", i, j), e.Gam(i, j), fmt::format("ua{}", j), qacc[j], U(j),
                   r_u[j].total, r_u[j].round});
    if (!current)
      for (Eigen::Index j = 0; j < NY; ++j)
        t.push_back({fmt::format("Lp({},{})", i, j), e.Lp(i, j), fmt::format("nu{}", j), qnu[j], Nu(j),
                     r_nu[j].total, r_nu[j].round});
    body += em.sum(fmt::format("n{}", i), qe[i], t, r_e[i]);
    r_ev[static_cast<std::size_t>(i)] = r_e[i].total;
    q_ev[static_cast<std::size_t>(i)] = r_e[i].round;
  }
  body += "    if (ovf) return hold(adrc::core::kStateFault, u);\n";
  for (Eigen::Index i = 0; i < NE; ++i) body += fmt::format("    e_[{0}] = n{0};\n", i);
  for (Eigen::Index i = 0; i < NU; ++i) body += fmt::format("    u[{0}] = u_hold_[{0}] = uo{0};\n", i);
  body += "    return st;\n";

  // ---- Raw measurement ranges (inclusive), rounded inwards ---------------------
  std::vector<long long> ymin_raw, ymax_raw, xmin_raw, xmax_raw;
  for (Eigen::Index i = 0; i < NY; ++i) {
    ymin_raw.push_back(static_cast<long long>(std::ceil(std::ldexp(o.y_min[static_cast<std::size_t>(i)], qy[i]))));
    ymax_raw.push_back(static_cast<long long>(std::floor(std::ldexp(o.y_max[static_cast<std::size_t>(i)], qy[i]))));
  }
  if (measured)
    for (Eigen::Index i = 0; i < NX; ++i) {
      xmin_raw.push_back(static_cast<long long>(std::ceil(std::ldexp(o.x_min[static_cast<std::size_t>(i)], qx[i]))));
      xmax_raw.push_back(static_cast<long long>(std::floor(std::ldexp(o.x_max[static_cast<std::size_t>(i)], qx[i]))));
    }

  // ---- The text ------------------------------------------------------------
  const std::string source = std::filesystem::path(s.source).filename().string();
  std::string cmd = "adrc design " + source + " --emit-header OUT.h --fixed-point --case \"" + c.name + "\"";
  const auto list = [&](const char* flag, const std::vector<double>& v) {
    if (v.empty()) return;
    cmd += std::string(" ") + flag + " ";
    for (std::size_t i = 0; i < v.size(); ++i) cmd += (i ? "," : "") + num(v[i]);
  };
  list("--y-min", o.y_min);
  list("--y-max", o.y_max);
  list("--x-min", o.x_min);
  list("--x-max", o.x_max);
  const auto vec = [](const Vector& v) {
    std::vector<double> r(v.data(), v.data() + v.size());
    return r;
  };
  const auto qline = [](const char* what, const std::vector<int>& q) {
    std::string l = fmt::format("     {:<34}", what);
    for (std::size_t i = 0; i < q.size(); ++i) l += fmt::format("{}Q{} (ulp 2^-{})", i ? ", " : "", q[i], q[i]);
    return l + "\n";
  };
  std::string guard = "ADRC_GENERATED_FIXED_";
  for (char ch : name) guard += static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  guard += "_H";

  std::string h;
  h += "/* Generated by adrc (Kang, Paek & Rim 2022 error-based ADRC), fixed-point core. Do not edit;\n";
  h += "   regenerate with `" + comment_safe(cmd) + "`.\n";
  if (!o.generator.empty()) h += "   Generator: " + comment_safe(o.generator) + "\n";
  h += "\n";
  h += "   Scenario:   " + comment_safe(s.name) + " (" + comment_safe(source) + "), Gamma case \"" + comment_safe(c.name) +
       "\", Gamma = " + text::format_matrix(d.Gamma) + "\n";
  h += "   F = " + text::format_matrix(d.F) + (measured ? ", G = " + text::format_matrix(d.G) : std::string()) + "\n";
  h += fmt::format("   Sampling:   Ts = {} s ({} Hz), {} form; sampled spectral radius {}\n", text::format_number(e.Ts),
                   text::format_number(1.0 / e.Ts), scenario::option_name(scenario::kEsoForms, e.form), text::format_number(d.sampled->spectral_radius));
  h += "\n   Q formats (a real v is the int32 round(v 2^Q); docs/fixed_point.md):\n";
  h += qline("y (input, range check)", qy);
  if (measured) h += qline("x (input, range check)", qx);
  h += qline("u (output)", qu);
  h += qline("e (ESO state)", qe);
  h += qline("nu (innovation)", qnu);
  if (current) h += qline("e_c (corrected estimate)", qec);
  h += qline("u before saturation", qacc);
  h += "   Bounds (l1 gain of the ESO from |u| <= the limits and |y| <= the y range, e(0) = 0):\n";
  h += "     |e| <= " + dbl_list(vec(E)) + "\n";
  h += "   Gains as int16 mantissa * 2^-k (structural 0 and +-1 cost nothing and are not listed):\n";
  h += em.report();
  h += fmt::format("   Cost: {} 16x32 products, {} shifted adds per step; no 64-bit arithmetic.\n", em.muls(),
                   em.shifts());
  h += "   One-step error from the same state against exact arithmetic with the exact gains (kStepErrorE,\n"
       "   kStepErrorU: worst case over the bounds) and with the quantized gains (kRoundErrorE, kRoundErrorU):\n";
  h += "     e+: " + dbl_list(r_ev) + ", u: " + dbl_list(r_uo) + "\n";
  h += "     e+: " + dbl_list(q_ev) + ", u: " + dbl_list(q_uo) + "\n";
  h += "\n   Use:  " + name + "::FixedController ctl;\n";
  h += "         adrc::core::Status st = ctl.step(y, " + std::string(measured ? "x, " : "") +
       "u);  // int32 raw values in Q kQy, kQx; u in Q kQu\n";
  h += "   y is the measured output error y - C r; adrc::core::fixed::from_real / to_real convert.\n*/\n";
  h += "#ifndef " + guard + "\n#define " + guard + "\n\n";
  h += "#include \"adrc/core/fixed_point.hpp\"\n#include \"adrc/core/status.hpp\"\n\n";
  h += "namespace " + name + " {\n\n";
  h += "typedef adrc::core::fixed::q32 q32;\n";
  h += fmt::format("constexpr unsigned NX = {}, NQ = {}, NU = {}, NY = {}, NE = {};\n", NX, NE - NX, NU, NY, NE);
  h += fmt::format("constexpr double Ts = {:.17g};  // [s]\n", e.Ts);
  h += "constexpr int kQy[NY] = " + int_list(qy) + ";\n";
  if (measured) h += "constexpr int kQx[NX] = " + int_list(qx) + ";\n";
  h += "constexpr int kQu[NU] = " + int_list(qu) + ";\n";
  h += "constexpr int kQe[NE] = " + int_list(qe) + ";\n";
  h += "constexpr int kQnu[NY] = " + int_list(qnu) + ";\n";
  h += "constexpr int kQacc[NU] = " + int_list(qacc) + ";\n";
  h += "constexpr double kBoundE[NE] = " + dbl_list(vec(E)) + ";\n";
  h += "constexpr double kStepErrorE[NE] = " + dbl_list(r_ev) + ";\n";
  h += "constexpr double kStepErrorU[NU] = " + dbl_list(r_uo) + ";\n";
  h += "constexpr double kRoundErrorE[NE] = " + dbl_list(q_ev) + ";\n";
  h += "constexpr double kRoundErrorU[NU] = " + dbl_list(q_uo) + ";\n";
  h += "constexpr q32 kYMin[NY] = " + q32_list(ymin_raw) + ", kYMax[NY] = " + q32_list(ymax_raw) +
       ";  // valid raw y, inclusive\n";
  if (measured)
    h += "constexpr q32 kXMin[NX] = " + q32_list(xmin_raw) + ", kXMax[NX] = " + q32_list(xmax_raw) + ";\n";
  h += "constexpr q32 kUMinAcc[NU] = " + q32_list(umin_acc) + ", kUMaxAcc[NU] = " + q32_list(umax_acc) +
       ";  // limits in Q kQacc\n\n";
  h += "class FixedController {\n public:\n";
  h += "  FixedController() { reset(); }\n";
  h += "  // Zero estimate, zero held output.\n";
  h += "  void reset() {\n    for (unsigned i = 0; i < NE; ++i) e_[i] = 0;\n"
       "    for (unsigned i = 0; i < NU; ++i) u_hold_[i] = 0;\n  }\n";
  h += "  // Estimate in Q kQe, held output in Q kQu.\n";
  h += "  void reset(const q32 (&e0)[NE], const q32 (&u0)[NU]) {\n    for (unsigned i = 0; i < NE; ++i) e_[i] = e0[i];\n"
       "    for (unsigned i = 0; i < NU; ++i) u_hold_[i] = u0[i];\n  }\n";
  h += "  // One sample. An out-of-range y" + std::string(measured ? " or x" : "") +
       " holds the last u and returns kInputFault;\n"
       "  // a saturated sum (outside the proven bounds) leaves the state, holds u, returns kStateFault.\n";
  h += std::string("  adrc::core::Status step(const q32 (&y)[NY], ") + (measured ? "const q32 (&x)[NX], " : "") +
       "q32 (&u)[NU]) {\n";
  h += "    namespace fx = adrc::core::fixed;\n";
  h += "    for (unsigned i = 0; i < NY; ++i)\n"
       "      if (y[i] < kYMin[i] || y[i] > kYMax[i]) return hold(adrc::core::kInputFault, u);\n";
  if (measured)
    h += "    for (unsigned i = 0; i < NX; ++i)\n"
         "      if (x[i] < kXMin[i] || x[i] > kXMax[i]) return hold(adrc::core::kInputFault, u);\n";
  h += "    bool ovf = false;\n    adrc::core::Status st = adrc::core::kOk;\n";
  h += body;
  h += "  }\n";
  h += "  const q32 (&state() const)[NE] { return e_; }\n";
  h += "  const q32 (&held_output() const)[NU] { return u_hold_; }\n\n private:\n";
  h += "  adrc::core::Status hold(adrc::core::Status s, q32 (&u)[NU]) const {\n"
       "    for (unsigned i = 0; i < NU; ++i) u[i] = u_hold_[i];\n    return s;\n  }\n";
  h += "  q32 e_[NE];\n  q32 u_hold_[NU];\n};\n\n";
  h += "}  // namespace " + name + "\n\n#endif  // " + guard + "\n";
  return h;
}

}  // namespace adrc::codegen

#include "adrc/design/linearize.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "adrc/design/error.hpp"
#include "adrc/design/text.hpp"

namespace adrc::design {
namespace {

const double kC = std::cbrt(DBL_EPSILON);
// Written after the last value f or h may write; still there afterwards, or
// the function wrote more values than its size.
constexpr double kGuard = -1.2345678901234567e-300;

std::string list(const double* v, Eigen::Index size) {
  std::string s = "[";
  for (Eigen::Index k = 0; k < size; ++k) s += (k ? ", " : "") + text::precise(v[k]);
  return s + "]";
}

[[noreturn]] void fail(const std::string& what) { throw DesignError("linearize: " + what); }

void require_finite(const char* name, const Vector& v) {
  for (Eigen::Index k = 0; k < v.size(); ++k)
    if (!std::isfinite(v(k)))
      fail("the operating point must be finite, got " + std::string(name) + "[" + std::to_string(k) +
           "] = " + text::precise(v(k)));
}

// The evaluation points and the functions' values at them. x, u, d hold the
// current point (the operating point, one entry perturbed); out has a guard.
struct Evaluator {
  const VectorFunction& f;
  const OutputFunction& h;
  Vector x, u, d;
  std::vector<double> out;

  // where: "the operating point, for f0" or "x[1] - 3.03e-06, for A = df/dx".
  [[noreturn]] void fail_at(const char* fn, const std::string& why, const std::string& where) const {
    fail(std::string(fn) + " " + why + " at x = " + list(x.data(), x.size()) + ", u = " + list(u.data(), u.size()) +
         ", d = " + list(d.data(), d.size()) + " (" + where + ")");
  }

  // Calls f (rows = n) or h (rows = r) and checks every value.
  const double* eval(bool output, Eigen::Index rows, const std::string& where) {
    std::fill(out.begin(), out.end(), std::numeric_limits<double>::quiet_NaN());
    out[rows] = kGuard;
    if (output)
      h(x.data(), out.data());
    else
      f(x.data(), u.data(), d.data(), out.data());
    const char* fn = output ? "h" : "f";
    const char* var = output ? "y" : "dx";
    if (out[rows] != kGuard)
      fail_at(fn, "wrote past " + std::string(var) + "[" + std::to_string(rows - 1) + "]: expected " +
                      std::to_string(rows) + " values",
              where);
    for (Eigen::Index i = 0; i < rows; ++i)
      if (!std::isfinite(out[i]))
        fail_at(fn, "gave " + std::string(var) + "[" + std::to_string(i) + "] = " + text::precise(out[i]) +
                        " (non-finite, or not written)",
                where);
    return out.data();
  }
};

// One column of a Jacobian by Richardson-extrapolated central differences in
// the variable z = v(j); adds the error estimate of each entry to *err.
void column(Evaluator& ev, Vector& v, const char* vname, Eigen::Index j, bool output, Eigen::Index rows,
            const char* jacobian, Matrix& J, double* err) {
  const double z = v(j);
  const double step = (z + kC * std::max(1.0, std::abs(z))) - z;
  const std::string name = std::string(vname) + "[" + std::to_string(j) + "]";
  std::vector<double> fp(rows), D1(rows), big(rows, 0.0);
  for (int level = 0; level < 2; ++level) {
    const double s = level == 0 ? step : step / 2;
    const double zp = z + s, zm = z - s;
    v(j) = zp;
    const double* a = ev.eval(output, rows, name + " + " + text::precise(zp - z) + ", for " + jacobian);
    std::copy(a, a + rows, fp.begin());
    v(j) = zm;
    const double* b = ev.eval(output, rows, name + " - " + text::precise(z - zm) + ", for " + jacobian);
    v(j) = z;
    const double width = (zp - z) + (z - zm);  // the exact differences (Sterbenz)
    for (Eigen::Index i = 0; i < rows; ++i) {
      const double D = (fp[i] - b[i]) / width;
      big[i] = std::max({big[i], std::abs(fp[i]), std::abs(b[i])});
      if (level == 0) {
        D1[i] = D;
        continue;
      }
      const double R = (4 * D - D1[i]) / 3;
      J(i, j) = R;
      *err = std::max(*err, std::abs(R - D) + 3 * DBL_EPSILON * big[i] / step);
    }
  }
}

}  // namespace

Linearization linearize(const VectorFunction& f, const OutputFunction& h, const Vector& x, const Vector& u,
                        const Vector& d, unsigned r) {
  if (!f) fail("f is empty");
  if (!h) fail("h is empty");
  const Eigen::Index n = x.size(), m = u.size(), p = d.size(), rr = r;
  if (n == 0) fail("x must have at least one state, got size 0");
  if (r == 0) fail("r must be at least 1 (outputs), got 0");
  require_finite("x", x);
  require_finite("u", u);
  require_finite("d", d);

  Evaluator ev{f, h, x, u, d, std::vector<double>(std::max(n, rr) + 1)};
  Linearization lin;
  lin.step_rule_c = kC;
  lin.error_estimate = 0;
  const double* f0 = ev.eval(false, n, "the operating point, for f0");
  lin.f0 = Eigen::Map<const Vector>(f0, n);
  ev.eval(true, rr, "the operating point, for h");

  lin.A.resize(n, n);
  lin.Bu.resize(n, m);
  lin.Bd.resize(n, p);
  lin.C.resize(rr, n);
  for (Eigen::Index j = 0; j < n; ++j) column(ev, ev.x, "x", j, false, n, "A = df/dx", lin.A, &lin.error_estimate);
  for (Eigen::Index j = 0; j < m; ++j) column(ev, ev.u, "u", j, false, n, "B_u = df/du", lin.Bu, &lin.error_estimate);
  for (Eigen::Index j = 0; j < p; ++j) column(ev, ev.d, "d", j, false, n, "B_d = df/dd", lin.Bd, &lin.error_estimate);
  for (Eigen::Index j = 0; j < n; ++j) column(ev, ev.x, "x", j, true, rr, "C = dh/dx", lin.C, &lin.error_estimate);
  return lin;
}

}  // namespace adrc::design

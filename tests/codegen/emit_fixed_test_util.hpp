// Shared by the fixed-point header tests (emit_fixed_*_test.cpp): the
// case-study loop (also pasted into the checker program), the checker that
// compiles a generated header on its own (host compiler, -std=c++14
// -Wpedantic -Wconversion -Werror, as avr-gcc 5.4 sees it) and runs its
// controller, the header's constants as the checker reads them, and the
// gains as the documented rule quantizes them.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "adrc/codegen/emit_fixed_header.hpp"
#include "adrc/scenario/scenario.hpp"

namespace adrc::codegen::fixed_test {

// ---- shared with the checker program (pasted between the markers) ----
// The case-study loop: a ZOH-sampled plant x+ = Ad x + Bu u + Bd d, y = C x,
// regulated to 0 from x0, with a disturbance step and a sinusoid on the
// B_f channel; noise0 is added to the first measurement. step(y) returns
// the controller's u. Records u and y per sample; returns the IAE.
struct Loop {
  int n = 2, steps = 0;
  double Ad[2][2], Bu[2], Bd[2], C[2], x0[2], Ts = 0;
  double d_step = 0, t_step = 0, d_amp = 0, d_freq = 0, noise0 = 0;
};

template <class Step>
double run_loop(const Loop& p, Step step, std::vector<double>& u_out, std::vector<double>& y_out) {
  double x[2] = {p.x0[0], p.x0[1]}, iae = 0;
  u_out.assign(static_cast<std::size_t>(p.steps), 0.0);
  y_out.assign(static_cast<std::size_t>(p.steps), 0.0);
  for (int k = 0; k < p.steps; ++k) {
    const double t = k * p.Ts;
    const double y = p.C[0] * x[0] + p.C[1] * x[1];
    const double u = step(y + (k == 0 ? p.noise0 : 0.0));
    u_out[static_cast<std::size_t>(k)] = u;
    y_out[static_cast<std::size_t>(k)] = y;
    iae += std::fabs(y) * p.Ts;
    const double d = (t >= p.t_step ? p.d_step : 0.0) + p.d_amp * std::sin(p.d_freq * t);
    const double n0 = p.Ad[0][0] * x[0] + p.Ad[0][1] * x[1] + p.Bu[0] * u + p.Bd[0] * d;
    const double n1 = p.Ad[1][0] * x[0] + p.Ad[1][1] * x[1] + p.Bu[1] * u + p.Bd[1] * d;
    x[0] = n0;
    x[1] = n1;
  }
  return iae;
}
// ---- end of shared code ----

inline std::string read_text(const std::string& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

inline std::string shared_code() {
  const std::string me = read_text(std::string(ADRC_SOURCE_DIR) + "/tests/codegen/emit_fixed_test_util.hpp");
  const std::string a = "// ---- shared with the checker", b = "// ---- end of shared code";
  const auto i = me.find(a), j = me.find(b);
  if (i == std::string::npos || j == std::string::npos) return "";
  return me.substr(i, j - i);
}

// The checker: reads a mode and records on stdin, answers on stdout.
//   "info": NE NU NY, Q formats, kStepErrorE, kStepErrorU
//   "step" then records (e raw[NE], u0 raw[NU], y raw[NY], x raw[NX]):
//          status, e+ raw, u raw
//   "loop" then a Loop: per sample u y status
inline std::string checker_source(const std::string& ns, bool measured) {
  std::string c = "#include <cmath>\n#include <cstdio>\n#include <iostream>\n#include <string>\n#include <vector>\n"
                  "#include \"gains.h\"\nnamespace chk {\n" + shared_code() + "}\n";
  c += "namespace g = " + ns + ";\nnamespace fx = adrc::core::fixed;\n";
  c += R"(int main() {
  std::string mode;
  std::cin >> mode;
  std::printf("%.17g", 0.0);
  std::printf("\n");
  if (mode == "info") {
    std::printf("%u %u %u\n", g::NE, g::NU, g::NY);
    for (unsigned i = 0; i < g::NE; ++i) std::printf("%d %.17g %.17g\n", g::kQe[i], g::kStepErrorE[i], g::kRoundErrorE[i]);
    for (unsigned i = 0; i < g::NU; ++i) std::printf("%d %.17g %.17g\n", g::kQu[i], g::kStepErrorU[i], g::kRoundErrorU[i]);
    for (unsigned i = 0; i < g::NY; ++i) std::printf("%d\n", g::kQy[i]);
)";
  c += measured ? "    for (unsigned i = 0; i < g::NX; ++i) std::printf(\"%d\\n\", g::kQx[i]);\n" : "";
  c += R"(    return 0;
  }
  if (mode == "step") {
    long long v;
    for (;;) {
      fx::q32 e[g::NE], u0[g::NU], y[g::NY], x[g::NX], u[g::NU];
      for (unsigned i = 0; i < g::NE; ++i) { if (!(std::cin >> v)) return 0; e[i] = static_cast<fx::q32>(v); }
      for (unsigned i = 0; i < g::NU; ++i) { std::cin >> v; u0[i] = static_cast<fx::q32>(v); }
      for (unsigned i = 0; i < g::NY; ++i) { std::cin >> v; y[i] = static_cast<fx::q32>(v); }
      for (unsigned i = 0; i < g::NX; ++i) { std::cin >> v; x[i] = static_cast<fx::q32>(v); }
      g::FixedController ctl;
      ctl.reset(e, u0);
)";
  c += measured ? "      const int st = ctl.step(y, x, u);\n" : "      (void)x;\n      const int st = ctl.step(y, u);\n";
  c += R"(      std::printf("%d", st);
      for (unsigned i = 0; i < g::NE; ++i) std::printf(" %ld", static_cast<long>(ctl.state()[i]));
      for (unsigned i = 0; i < g::NU; ++i) std::printf(" %ld", static_cast<long>(u[i]));
      std::printf("\n");
    }
  }
)";
  if (!measured)
    c += R"(  if (mode == "loop") {
    chk::Loop p;
    std::cin >> p.steps >> p.Ts;
    for (int i = 0; i < 2; ++i) std::cin >> p.Ad[i][0] >> p.Ad[i][1] >> p.Bu[i] >> p.Bd[i] >> p.C[i] >> p.x0[i];
    std::cin >> p.d_step >> p.t_step >> p.d_amp >> p.d_freq >> p.noise0;
    g::FixedController ctl;
    std::vector<int> sts;
    std::vector<double> u, y;
    chk::run_loop(p, [&](double yv) {
      fx::q32 yr[g::NY] = {}, ur[g::NU];  // the loop is SISO; sized by the header so MIMO headers compile
      yr[0] = fx::from_real(yv, g::kQy[0]);
      sts.push_back(ctl.step(yr, ur));
      return fx::to_real<double>(ur[0], g::kQu[0]);
    }, u, y);
    for (std::size_t k = 0; k < u.size(); ++k) std::printf("%.17g %.17g %d\n", u[k], y[k], sts[k]);
  }
)";
  c += "  return 0;\n}\n";
  return c;
}

struct Compiled {
  std::filesystem::path dir;
  std::string exe;
  bool ok = false;
};

inline Compiled compile(const std::string& tag, const std::string& header, bool measured) {
  Compiled r;
  r.dir = std::filesystem::path(ADRC_BINARY_DIR) / "tests" / "io" / ("emit_fixed_" + tag);
  std::filesystem::create_directories(r.dir);
  scenario::write_text_file((r.dir / "gains.h").string(), header);
  const auto p = header.find("namespace "), q = header.find(" {", p);
  std::ofstream(r.dir / "checker.cpp") << checker_source(header.substr(p + 10, q - p - 10), measured);
  r.exe = (r.dir / "checker").string();
  const std::string log = (r.dir / "compile.log").string();
  const int rc = std::system((std::string("'") + ADRC_CXX_COMPILER +
                              "' -std=c++14 -O1 -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wdouble-promotion "
                              "-Werror -I'" + ADRC_SOURCE_DIR + "/include' -I'" + r.dir.string() + "' '" +
                              (r.dir / "checker.cpp").string() + "' -o '" + r.exe + "' > '" + log + "' 2>&1")
                                 .c_str());
  r.ok = rc == 0;
  EXPECT_TRUE(r.ok) << "the generated header does not compile:\n" << read_text(log) << "\n" << header;
  return r;
}

inline std::string run(const Compiled& c, const std::string& input, const std::string& name) {
  const auto in = c.dir / (name + ".in"), out = c.dir / (name + ".out");
  std::ofstream(in) << input;
  const int rc = std::system(("'" + c.exe + "' < '" + in.string() + "' > '" + out.string() + "'").c_str());
  EXPECT_EQ(rc, 0);
  return read_text(out.string());
}

struct Info {
  unsigned ne = 0, nu = 0, ny = 0;
  std::vector<int> qe, qu, qy, qx;
  std::vector<double> re, ru, qe_err, qu_err;  // kStepError*, kRoundError*
};

inline Info info(const Compiled& c, unsigned nx, bool measured) {
  std::istringstream s(run(c, "info\n", "info"));
  Info i;
  double zero;
  s >> zero >> i.ne >> i.nu >> i.ny;
  i.qe.resize(i.ne);
  i.re.resize(i.ne);
  i.qu.resize(i.nu);
  i.ru.resize(i.nu);
  i.qy.resize(i.ny);
  i.qe_err.resize(i.ne);
  i.qu_err.resize(i.nu);
  for (unsigned k = 0; k < i.ne; ++k) s >> i.qe[k] >> i.re[k] >> i.qe_err[k];
  for (unsigned k = 0; k < i.nu; ++k) s >> i.qu[k] >> i.ru[k] >> i.qu_err[k];
  for (unsigned k = 0; k < i.ny; ++k) s >> i.qy[k];
  if (measured) {
    i.qx.resize(nx);
    for (unsigned k = 0; k < nx; ++k) s >> i.qx[k];
  }
  EXPECT_TRUE(static_cast<bool>(s)) << "bad info output";
  return i;
}

inline double q2d(long long v, int q) { return std::ldexp(static_cast<double>(v), -q); }

// A gain as the documented rule quantizes it (docs/fixed_point.md): 0 and
// +-1 exact, else an int16 mantissa m = round(g 2^k) with |g| 2^k in
// [2^14, 2^15), one bit less if rounding reaches 2^15. (The emitter's
// fallback for gains tiny against the ulp ratio does not arise in these
// designs: no header here reports one.)
inline double quantized(double g) {
  if (g == 0 || g == 1 || g == -1) return g;
  int e = 0;
  std::frexp(std::fabs(g), &e);
  int k = 15 - e;
  long long m = std::llround(std::ldexp(g, k));
  if (std::llabs(m) > 32767) m = std::llround(std::ldexp(g, --k));
  return std::ldexp(static_cast<double>(m), -k);
}

template <class G>
G quantized_gains(G g) {
  constexpr unsigned NE = G::kNE;
  for (unsigned i = 0; i < NE; ++i) {
    for (unsigned j = 0; j < NE; ++j) g.Phi[i][j] = quantized(g.Phi[i][j]);
    for (unsigned j = 0; j < G::kNU; ++j) g.Gam[i][j] = quantized(g.Gam[i][j]);
    for (unsigned j = 0; j < G::kNY; ++j) {
      g.Lp[i][j] = quantized(g.Lp[i][j]);
      g.M[i][j] = quantized(g.M[i][j]);
      g.Ct[j][i] = quantized(g.Ct[j][i]);
    }
  }
  for (unsigned i = 0; i < G::kNU; ++i) {
    for (unsigned j = 0; j < NE; ++j) g.F[i][j] = quantized(g.F[i][j]);
    for (unsigned j = 0; j < G::kNX; ++j) g.G[i][j] = quantized(g.G[i][j]);
  }
  return g;
}


inline HeaderOptions ranges(std::vector<double> ylo, std::vector<double> yhi) {
  HeaderOptions o;
  o.y_min = std::move(ylo);
  o.y_max = std::move(yhi);
  return o;
}


}  // namespace adrc::codegen::fixed_test

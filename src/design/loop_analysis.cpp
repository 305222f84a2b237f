#include "adrc/design/loop_analysis.hpp"

#include <boost/math/tools/toms748_solve.hpp>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <numeric>

#include "adrc/design/c2d.hpp"
#include "adrc/design/error.hpp"

namespace adrc::design {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::vector<Eigen::Index> range(Eigen::Index first, Eigen::Index count) {
  std::vector<Eigen::Index> v(static_cast<std::size_t>(count));
  std::iota(v.begin(), v.end(), first);
  return v;
}

// K with u = -K z, z = [y - v; x - r] (measured) or y - v.
StateSpace controller(const Design& d, const LoopOptions& opt) {
  const auto& a = d.aug;
  const auto m = a.Bu.cols(), r = a.C.rows(), ne = a.A.rows();
  const auto n = ne - d.aug.Bh.cols();
  const bool measured = d.G.size() > 0;
  const auto nz = measured ? r + n : r;
  StateSpace K;
  K.B.resize(ne, nz);
  K.D = Matrix::Zero(m, nz);
  if (!opt.sampled) {
    K.A = a.A - a.Bu * d.F - d.L * a.C;
    K.B.leftCols(r) = d.L;
    K.C = d.F;
    if (measured) K.B.rightCols(n) = -a.Bu * d.G, K.D.rightCols(n) = d.G;
  } else {
    if (!d.eso) throw DesignError("loop analysis: the sampled loop needs a design with Ts ([sampling] Ts)");
    // core/gains.hpp: e_c = (I - M C~) e + M z_y, u = -F e_c - G z_x,
    // e+ = Phi e_c + Gam u + Lp (z_y - C~ e).
    const DiscreteEso& e = *d.eso;
    const Matrix Ec = Matrix::Identity(ne, ne) - e.M * e.Ct;
    const Matrix PhiF = e.Phi - e.Gam * d.F;
    K.Ts = e.Ts;
    K.A = PhiF * Ec - e.Lp * e.Ct;
    K.B.leftCols(r) = PhiF * e.M + e.Lp;
    K.C = d.F * Ec;
    K.D.leftCols(r) = d.F * e.M;
    if (measured) K.B.rightCols(n) = -e.Gam * d.G, K.D.rightCols(n) = d.G;
  }
  return K;
}

// u -> z with the B_f channel as a second input block: [B_u, B_f]; sampled,
// the ZOH plant, with an input delay tau = (j + f) Ts, 0 <= f < 1 (the
// modified z-transform; Franklin, Powell & Workman, Digital Control, 4.3.4):
// on [t_k, t_k + f Ts) the plant sees u_{k-j-1}, then u_{k-j}, so
//   x+ = Phi x + G0 u_{k-j} + G1 u_{k-j-1} + Gd d,
//   G0 = Gamma(Ts - f Ts), G1 = Phi(Ts - f Ts) Gamma(f Ts),
// and the past inputs w_i = u_{k-i}, i = 1 .. j + [f > 0], are states after x.
StateSpace plant_system(const PlantModel& p, bool measured, double Ts, double delay) {
  const auto n = p.A.rows(), r = p.C.rows(), m = p.Bu.cols(), q = p.Bf.cols();
  const auto nm = p.Cm.size() > 0 ? p.Cm.rows() : n;  // the measured state's size
  if (delay > 0 && !(Ts > 0))
    throw DesignError("loop analysis: an input delay (" + std::to_string(delay) +
                      " s) needs the sampled loop: the continuous loop with a delay is not rational");
  StateSpace P;
  P.Ts = Ts;
  long j = 0;
  double f = 0;
  if (delay > 0) {
    const double ratio = delay / Ts;
    j = static_cast<long>(std::floor(ratio + 1e-9));
    f = ratio - static_cast<double>(j);
    if (f < 1e-9) f = 0;  // a whole number of samples (within the simulator's grid snap)
  }
  const auto D = static_cast<Eigen::Index>(j + (f > 0 ? 1 : 0));  // delay registers
  const auto N = n + D * m;
  P.A = Matrix::Zero(N, N);
  P.B = Matrix::Zero(N, m + q);
  if (Ts > 0) {
    Matrix B(n, m + q);
    B << p.Bu, p.Bf;
    const Discretized full = c2d(p.A, B, Ts, C2dMethod::zoh);
    P.A.topLeftCorner(n, n) = full.Ad;
    P.B.block(0, m, n, q) = full.Bd.rightCols(q);
    Matrix G0 = full.Bd.leftCols(m), G1;
    if (f > 0) {
      const Discretized late = c2d(p.A, p.Bu, (1 - f) * Ts, C2dMethod::zoh);
      G0 = late.Bd;
      G1 = late.Ad * c2d(p.A, p.Bu, f * Ts, C2dMethod::zoh).Bd;
    }
    // u_{k-i} is the input for i = 0, else the register w_i
    const auto place = [&](Eigen::Index i, const Matrix& G) {
      if (i == 0)
        P.B.topLeftCorner(n, m) += G;
      else
        P.A.block(0, n + (i - 1) * m, n, m) += G;
    };
    place(j, G0);
    if (f > 0) place(j + 1, G1);
    if (D > 0) {
      P.B.block(n, 0, m, m).setIdentity();  // w_1+ = u_k
      for (Eigen::Index i = 1; i < D; ++i) P.A.block(n + i * m, n + (i - 1) * m, m, m).setIdentity();
    }
  } else {
    P.A = p.A;
    P.B << p.Bu, p.Bf;
  }
  P.C = Matrix::Zero(measured ? r + nm : r, N);
  P.C.topLeftCorner(r, n) = p.C;
  if (measured) {
    if (p.Cm.size() > 0)
      P.C.block(r, 0, nm, n) = p.Cm;
    else
      P.C.block(r, 0, n, n).setIdentity();
  }
  P.D = Matrix::Zero(P.C.rows(), m + q);
  return P;
}

}  // namespace

std::string loop_refusal(const PlantModel& p, const Design& d) {
  const auto n_design = d.aug.A.rows() - d.aug.Bh.cols();
  if (p.Bu.cols() != d.aug.Bu.cols() || p.C.rows() != d.aug.C.rows())
    return "the plant has m = " + std::to_string(p.Bu.cols()) + " inputs and r = " + std::to_string(p.C.rows()) +
           " outputs, the design " + std::to_string(d.aug.Bu.cols()) + " and " + std::to_string(d.aug.C.rows());
  const auto nm = p.Cm.size() > 0 ? p.Cm.rows() : p.A.rows();
  if (d.G.size() > 0 && nm != n_design)
    return "the design feeds back the measured state (a G term, n = " + std::to_string(n_design) + "), the plant " +
           (p.Cm.size() > 0 ? "measures " + std::to_string(nm) + " states"
                            : "has " + std::to_string(p.A.rows()) + " states and no measured-state map") +
           ": the loop needs a measured state of the design's order";
  return "";
}

LoopSystems loop_systems(const PlantModel& p, const Design& d, const LoopOptions& opt) {
  validate(p);
  LoopSystems s;
  if (const std::string why = loop_refusal(p, d); !why.empty()) throw DesignError("loop analysis: " + why);
  const bool measured = d.G.size() > 0;
  s.m = p.Bu.cols();
  s.q = p.Bf.cols();
  s.r = p.C.rows();
  s.controller = controller(d, opt);
  s.nz = s.controller.inputs();
  const double delay = s.controller.Ts > 0 ? opt.input_delay + (opt.one_sample_delay ? s.controller.Ts : 0.0)
                                           : opt.input_delay;
  s.plant = plant_system(p, measured, s.controller.Ts, delay);
  s.reference_M = opt.reference_M;
  s.rho = opt.rho;
  const StateSpace& K = s.controller;
  const StateSpace& P = s.plant;
  const auto n = P.order(), nk = K.order(), m = s.m, q = s.q, r = s.r, nz = s.nz;
  const Matrix Bu = P.B.leftCols(m), Bd = P.B.rightCols(q), Cz = P.C;

  // L_i = K P_u: x' = A x + B_u w, xi' = Ak xi + Bk Cz x, out = Dk Cz x + Ck xi.
  StateSpace& Li = s.loop_input;
  Li.Ts = P.Ts;
  Li.A = Matrix::Zero(n + nk, n + nk);
  Li.A.topLeftCorner(n, n) = P.A;
  Li.A.bottomLeftCorner(nk, n) = K.B * Cz;
  Li.A.bottomRightCorner(nk, nk) = K.A;
  Li.B = Matrix::Zero(n + nk, m);
  Li.B.topRows(n) = Bu;
  Li.C.resize(m, n + nk);
  Li.C << K.D * Cz, K.C;
  Li.D = Matrix::Zero(m, m);

  // The interconnection: u = -Dk (Cz x + n) - Ck xi + w_u.
  StateSpace& c = s.closed;
  c.Ts = P.Ts;
  c.A.resize(n + nk, n + nk);
  c.A << P.A - Bu * K.D * Cz, -Bu * K.C, K.B * Cz, K.A;
  c.B = Matrix::Zero(n + nk, m + q + nz);
  c.B.topRows(n) << Bu, Bd, -Bu * K.D;
  c.B.bottomRightCorner(nk, nz) = K.B;
  c.C = Matrix::Zero(m + r + nz, n + nk);
  c.C.topRows(m) << -K.D * Cz, -K.C;
  c.C.block(m, 0, r, n) = Cz.topRows(r);  // y = C x (the delay registers do not show)
  c.C.bottomLeftCorner(nz, n) = Cz;
  c.D = Matrix::Zero(m + r + nz, m + q + nz);
  c.D.topLeftCorner(m, m).setIdentity();
  c.D.topRightCorner(m, nz) = -K.D;
  c.D.bottomRightCorner(nz, nz).setIdentity();
  return s;
}

StateSpace LoopSystems::input_sensitivity() const { return subsystem(closed, range(0, m), range(0, m)); }
StateSpace LoopSystems::output_sensitivity() const {
  return subsystem(closed, range(m + r, nz), range(m + q, nz));
}
StateSpace LoopSystems::noise_to_u() const { return subsystem(closed, range(0, m), range(m + q, r)); }
StateSpace LoopSystems::disturbance_to_y() const { return subsystem(closed, range(m, r), range(m, q)); }
StateSpace LoopSystems::reference_to_y_error() const { return subsystem(closed, range(m, r), range(m + q, nz)); }

ReferenceToY::ReferenceToY(const LoopSystems& s) : M_(s.reference_M), rho_(s.rho), r_(s.r), nz_(s.nz) {}

ComplexMatrix ReferenceToY::from(const ComplexMatrix& n_to_y, double w) const {
  // y = (n -> y) (-z_ref), z_ref = Xi v.
  ComplexMatrix Xi = ComplexMatrix::Zero(nz_, r_);
  Xi.topRows(r_).setIdentity();
  if (nz_ > r_ && M_.size()) {
    const auto n = nz_ - r_;
    ComplexMatrix W = ComplexMatrix::Zero(n, r_);
    Eigen::Index row = 0;
    for (Eigen::Index i = 0; i < r_ && i < static_cast<Eigen::Index>(rho_.size()); ++i)
    {
      std::complex<double> jwk = 1;  // (jw)^k by products: std::pow(0, 0) is NaN
      for (unsigned k = 0; k < rho_[static_cast<std::size_t>(i)] && row < n; ++k, ++row, jwk *= std::complex<double>(0, w))
        W(row, i) = jwk;
    }
    Xi.bottomRows(n) = M_.cast<std::complex<double>>() * W;
  }
  return -n_to_y * Xi;
}

LoopAnalysis analyze_loop(const PlantModel& p, const Design& d, const LoopOptions& opt) {
  LoopAnalysis a;
  a.systems = loop_systems(p, d, opt);
  const LoopSystems& s = a.systems;
  a.sampled = s.closed.discrete();
  a.Ts = s.closed.Ts;
  a.one_sample_delay = a.sampled && opt.one_sample_delay;
  a.input_delay = a.sampled ? opt.input_delay : 0.0;
  // One eigendecomposition of the closed loop: every block below shares its A.
  a.poles = poles(s.closed);
  a.stable = is_stable(a.poles, a.sampled);
  if (a.sampled) {
    a.spectral_radius = a.poles.size() ? a.poles.cwiseAbs().maxCoeff() : 0;
    a.slowest_rate = std::log(a.spectral_radius) / a.Ts;
  } else {
    a.slowest_rate = a.poles.size() ? a.poles.real().maxCoeff() : -kInf;
  }

  // The grid: shaped by the open-loop and the closed-loop poles.
  std::vector<std::complex<double>> features = frequency_features(s.loop_input);
  for (const auto& f : frequency_features(s.closed, a.poles)) features.push_back(f);
  a.grid = frequency_grid(features, a.Ts);
  const std::size_t K = a.grid.size();

  // One pass of the whole closed loop over the grid gives every block
  // (inputs [w_u | d | n], outputs [u | y | z + n]): the sensitivities of the
  // multiloop margins, the peaks' grid values, the bandwidth's scan.
  const FrequencyResponse CL(s.closed);
  const ComplexMatrix G0 = CL(0.0);
  const auto cl = [&](double w) { return w == 0 ? G0 : CL(w); };
  std::vector<ComplexMatrix> Gk(K);
  for (std::size_t k = 0; k < K; ++k) Gk[k] = CL(a.grid[k]);
  const Eigen::Index m = s.m, q = s.q, r = s.r, nz = s.nz;

  // Loop-at-a-time margins: l_i = 1/[S]_ii - 1; one channel: l = L directly.
  // S_i is the closed loop's block w_u -> u, S_o its block n -> z + n.
  const auto sensitivity_margins = [&](Eigen::Index row, Eigen::Index col) {
    std::vector<std::complex<double>> v(K);
    for (std::size_t k = 0; k < K; ++k) v[k] = 1.0 / Gk[k](row, col) - 1.0;
    return margins([&](double w) { return 1.0 / CL(w)(row, col) - 1.0; }, a.grid, v, a.Ts);
  };
  if (m == 1) {
    // L = K(w) P_u(w), the factors' responses multiplied: orders n_K and n
    // solved apart cost n_K^3 + n^3 against (n_K + n)^3 for L's series form.
    const FrequencyResponse Kf(s.controller), Pf(subsystem(s.plant, range(0, nz), range(0, m)));
    ComplexMatrix Kw, Pw;
    const auto l = [&](double w) {
      Kf.evaluate(w, Kw);
      Pf.evaluate(w, Pw);
      if (!Kw.allFinite() || !Pw.allFinite()) return std::complex<double>(kInf);  // at a pole, as L's own solve
      std::complex<double> v = 0;
      for (Eigen::Index j = 0; j < nz; ++j) v += Kw(0, j) * Pw(j, 0);
      return v;
    };
    a.input.push_back(margins(l, a.grid, a.Ts));
  } else {
    for (Eigen::Index i = 0; i < m; ++i) a.input.push_back(sensitivity_margins(i, i));
  }
  for (Eigen::Index i = 0; i < r; ++i) {
    if (m == 1 && nz == 1) {  // one loop: broken at the output it is L again
      a.output.push_back(a.input[0]);
      continue;
    }
    a.output.push_back(sensitivity_margins(m + r + i, m + q + i));
  }

  // Peaks: each block's grid peak, refined, seeds AB13DD (norms.hpp). H2
  // from the gramian. Infinite when unstable.
  const ReferenceToY Tvy(s);
  const ComplexMatrix Im = ComplexMatrix::Identity(m, m), Iz = ComplexMatrix::Identity(nz, nz);
  // The blocks as functions of the closed loop's response G.
  const std::vector<std::function<double(const ComplexMatrix&)>> block = {
      [&](const ComplexMatrix& G) { return max_singular_value(G.topLeftCorner(m, m)); },           // S_i
      [&](const ComplexMatrix& G) { return max_singular_value(Im - G.topLeftCorner(m, m)); },      // T_i
      [&](const ComplexMatrix& G) { return max_singular_value(G.block(m + r, m + q, nz, nz)); },   // S_o
      [&](const ComplexMatrix& G) { return max_singular_value(Iz - G.block(m + r, m + q, nz, nz)); },  // T_o
      [&](const ComplexMatrix& G) { return max_singular_value(G.block(0, m + q, m, r)); },         // n_y -> u
      [&](const ComplexMatrix& G) { return max_singular_value(G.block(m, m, r, q)); },             // d -> y
      [&](const ComplexMatrix& G) { return max_singular_value(G.topLeftCorner(m, m) - 0.5 * Im); },  // S_i - I/2
  };
  // One loop (m = nz = 1): S_o = 1/(1 + PK) is S_i = 1/(1 + KP), so blocks 2, 3 are blocks 0, 1.
  const bool one_loop = m == 1 && nz == 1;
  std::vector<PeakGain> peaks(block.size());
  std::vector<double> values(K);
  for (std::size_t b = 0; b < block.size(); ++b) {
    if (one_loop && (b == 2 || b == 3)) continue;
    for (std::size_t k = 0; k < K; ++k) values[k] = block[b](Gk[k]);
    peaks[b] = grid_peak([&](double w) { return block[b](cl(w)); }, a.grid, values);
  }
  const StateSpace S = s.input_sensitivity();
  a.Ms = hinfnorm(S, peaks[0], a.poles);
  a.Mt = hinfnorm(complement(S), peaks[1], a.poles);
  if (one_loop) {
    a.Ms_output = a.Ms;
    a.Mt_output = a.Mt;
  } else {
    const StateSpace Sout = s.output_sensitivity();
    a.Ms_output = hinfnorm(Sout, peaks[2], a.poles);
    a.Mt_output = hinfnorm(complement(Sout), peaks[3], a.poles);
  }
  const StateSpace nu = s.noise_to_u();
  a.noise_to_u = hinfnorm(nu, peaks[4], a.poles);
  a.noise_to_u_h2 = h2norm(nu);
  a.disturbance_peak = hinfnorm(s.disturbance_to_y(), peaks[5], a.poles);
  a.disk_margin = disk_margin_from_peak(hinfnorm(shifted(S, -0.5), peaks[6], a.poles).value);
  a.disturbance_dc = a.stable ? max_singular_value(G0.block(m, m, r, q)) : kInf;

  // Bandwidth: the first -3 dB point of v -> y below the DC gain.
  a.bandwidth = kNaN;
  if (a.stable) {
    const auto gain = [&](const ComplexMatrix& G, double w) {
      return max_singular_value(Tvy.from(G.block(m, m + q, r, nz), w));
    };
    const double target = gain(G0, 0.0) / std::sqrt(2.0);
    const auto f = [&](double w) { return gain(cl(w), w) - target; };
    double prev_w = 0, prev_f = gain(G0, 0.0) - target;
    for (std::size_t k = 0; k < K; ++k) {
      const double w = a.grid[k], fw = gain(Gk[k], w) - target;
      if (prev_f > 0 && fw <= 0) {
        std::uintmax_t iters = 200;
        const auto root = boost::math::tools::toms748_solve(f, prev_w, w, prev_f, fw,
                                                            boost::math::tools::eps_tolerance<double>(52), iters);
        a.bandwidth = 0.5 * (root.first + root.second);
        break;
      }
      prev_w = w, prev_f = fw;
    }
    if (std::isnan(a.bandwidth) && target > 0) a.bandwidth = kInf;
  }
  return a;
}

}  // namespace adrc::design

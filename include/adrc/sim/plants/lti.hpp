// A generic LTI plant for the simulator (sim/plant.hpp concept):
//
//   x' = A x + B_u u + B_d d,   y = C x,   measured state = x (NM = N).
//
// make_lti() builds one from design::PlantModel matrices (the true plant,
// which may differ from the design model); B_d defaults to the model's B_f,
// the channels the ESO's extended states stand for. LtiModel and lti_plant()
// are the same plant at run-time size, as scenarios and Python build it.
#pragma once

#include <memory>
#include <string>

#include "adrc/design/augment.hpp"
#include "adrc/sim/dynamic_plant.hpp"
#include "adrc/sim/error.hpp"

namespace adrc::sim::plants {

template <unsigned N_, unsigned NU_, unsigned NY_, unsigned ND_>
struct Lti {
  static constexpr unsigned N = N_, NU = NU_, NY = NY_, ND = ND_, NM = N_;
  double A[N][N] = {};
  double Bu[N][NU] = {};
  double Bd[N][ND] = {};
  double C[NY][N] = {};

  void operator()(double /*t*/, const double (&x)[N], const double (&u)[NU], const double (&d)[ND],
                  double (&dx)[N]) const {
    for (unsigned i = 0; i < N; ++i) {
      double s = 0;
      for (unsigned j = 0; j < N; ++j) s += A[i][j] * x[j];
      for (unsigned j = 0; j < NU; ++j) s += Bu[i][j] * u[j];
      for (unsigned j = 0; j < ND; ++j) s += Bd[i][j] * d[j];
      dx[i] = s;
    }
  }
  void output(const double (&x)[N], double (&y)[NY]) const {
    for (unsigned i = 0; i < NY; ++i) {
      double s = 0;
      for (unsigned j = 0; j < N; ++j) s += C[i][j] * x[j];
      y[i] = s;
    }
  }
  void measured_state(const double (&x)[N], double (&xm)[NM]) const {
    for (unsigned i = 0; i < N; ++i) xm[i] = x[i];
  }
};

// A, B_u, C from m; B_d = Bd if it has columns, else m.Bf. B_d may have fewer
// than ND columns; the rest are zero (the runtime dispatch pads to a fixed
// ND). Throws SimError on dimensions that do not match the template.
template <unsigned N, unsigned NU, unsigned NY, unsigned ND>
Lti<N, NU, NY, ND> make_lti(const design::PlantModel& m, const design::Matrix& Bd = design::Matrix()) {
  const design::Matrix& D = Bd.cols() > 0 ? Bd : m.Bf;
  const auto dims = [](const design::Matrix& M) {
    return std::to_string(M.rows()) + "x" + std::to_string(M.cols());
  };
  if (m.A.rows() != N || m.A.cols() != N || m.Bu.rows() != N || m.Bu.cols() != NU ||
      m.C.rows() != NY || m.C.cols() != N || (D.size() > 0 && (D.rows() != N || D.cols() > ND)))
    throw SimError("lti plant: A " + dims(m.A) + ", B_u " + dims(m.Bu) + ", C " + dims(m.C) +
                   ", B_d " + dims(D) + " do not fit n = " + std::to_string(N) + ", m = " +
                   std::to_string(NU) + ", r = " + std::to_string(NY) + ", at most " +
                   std::to_string(ND) + " disturbance inputs");
  Lti<N, NU, NY, ND> p;
  for (unsigned i = 0; i < N; ++i) {
    for (unsigned j = 0; j < N; ++j) p.A[i][j] = m.A(i, j);
    for (unsigned j = 0; j < NU; ++j) p.Bu[i][j] = m.Bu(i, j);
    for (Eigen::Index j = 0; j < D.cols(); ++j) p.Bd[i][static_cast<unsigned>(j)] = D(i, j);
  }
  for (unsigned i = 0; i < NY; ++i)
    for (unsigned j = 0; j < N; ++j) p.C[i][j] = m.C(i, j);
  return p;
}

// x' = A x + B_u u + B_d d, y = C x at run-time size.
struct LtiModel final : DynamicModel {
  design::Matrix A, Bu, Bd, C;
  LtiModel(const design::PlantModel& model, const design::Matrix& Bd_);
  std::unique_ptr<DynamicModel> clone() const override { return std::make_unique<LtiModel>(*this); }
  void f(double t, const double* x, const double* u, const double* d, double* dx) const override;
  void h(const double* x, double* y) const override;
};

}  // namespace adrc::sim::plants

namespace adrc::sim {
// The plant "lti": truth's A, B_u, C with B_d = Bd (or truth.Bf if Bd has no
// columns); its design model is truth itself. Throws SimError on bad shapes.
PlantSpec lti_plant(const design::PlantModel& truth, const design::Matrix& Bd = design::Matrix());
}  // namespace adrc::sim

// The case study's true plant, eq. (15):
//
//   x1' = x2
//   x2' = (x1 + x2 + sin x1 + sin x2) / 40 + d + b u,   y = x1
//
// with the true input gain b = 10.5 (the design model, eq. 17, has 10). The
// measured state is x (NM = 2), for a design whose Gamma acts on it.
#pragma once

#include <cmath>

namespace adrc::sim::plants {

struct CaseStudy {
  static constexpr unsigned N = 2, NU = 1, NY = 1, ND = 1, NM = 2;
  double b = 10.5;

  void operator()(double /*t*/, const double (&x)[2], const double (&u)[1], const double (&d)[1],
                  double (&dx)[2]) const {
    dx[0] = x[1];
    dx[1] = (x[0] + x[1] + std::sin(x[0]) + std::sin(x[1])) / 40 + d[0] + b * u[0];
  }
  void output(const double (&x)[2], double (&y)[1]) const { y[0] = x[0]; }
  void measured_state(const double (&x)[2], double (&xm)[2]) const {
    xm[0] = x[0];
    xm[1] = x[1];
  }
};

}  // namespace adrc::sim::plants

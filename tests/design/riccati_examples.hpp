// The CAREX and DAREX benchmark examples (Benner, Laub & Mehrmann, "A
// collection of benchmark examples for the numerical solution of algebraic
// Riccati equations I: continuous-time case", SPC 95_22, 1995, v2.0 1999;
// "... II: discrete-time case", SPC 95_23; SLICOT BB01AD / BB02AD), as data
// for tests that run every example through two solvers. Numbering and
// parameter values as in test_care*.cpp, which derives each example's
// reference solution; built from the reports' formulas.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "matrix_util.hpp"
#include "adrc/design/types.hpp"

namespace adrc::design::test {

struct RiccatiExample {
  std::string name;
  Matrix A, B, Q, R;
};

inline std::vector<RiccatiExample> carex_examples() {
  std::vector<RiccatiExample> v;
  const Matrix I2 = Matrix::Identity(2, 2), I3 = Matrix::Identity(3, 3);
  v.push_back({"CAREX 1.1", mat(2, 2, {0, 1, 0, 0}), mat(2, 1, {0, 1}), mat(2, 2, {1, 0, 0, 2}), scalar(1)});
  v.push_back({"CAREX 1.2", mat(2, 2, {4, 3, -4.5, -3.5}), mat(2, 1, {1, -1}), mat(2, 2, {9, 6, 6, 4}), scalar(1)});
  for (const double eps : {1.0, 1e-6})
    v.push_back({"CAREX 2.1 eps=" + std::to_string(eps), mat(2, 2, {1, 0, 0, -2}), mat(2, 1, {eps, 0}),
                 mat(2, 2, {1, 1, 1, 1}), scalar(1)});
  {
    const Matrix C = mat(1, 2, {10, 100});
    v.push_back({"CAREX 2.2 eps=1e-8", mat(2, 2, {-0.1, 0, 0, -0.02}), mat(2, 2, {0.1, 0, 0.001, 0.01}),
                 C.transpose() * C, mat(2, 2, {1 + 1e-8, 1, 1, 1})});
  }
  for (const double eps : {1.0, 1e6})
    v.push_back({"CAREX 2.3 eps=" + std::to_string(eps), mat(2, 2, {0, eps, 0, 0}), mat(2, 1, {0, 1}), I2,
                 scalar(1)});
  for (const double eps : {1.0, 1e-7})
    v.push_back({"CAREX 2.4 eps=" + std::to_string(eps), mat(2, 2, {1 + eps, 1, 1, 1 + eps}), I2, eps * eps * I2,
                 I2});
  for (const double eps : {1.0, 0.1, 1e-4})
    v.push_back({"CAREX 2.5 eps=" + std::to_string(eps), mat(2, 2, {3 - eps, 1, 4, 2 - eps}), mat(2, 1, {1, 1}),
                 mat(2, 2, {4 * eps - 11, 2 * eps - 5, 2 * eps - 5, 2 * eps - 2}), scalar(1)});
  for (const double eps : {1.0, 1e6}) {
    const Matrix V = I3 - (2.0 / 3.0) * Matrix::Ones(3, 3);
    const Eigen::Vector3d a(eps, 2 * eps, 3 * eps), w(1 / eps, 1, eps);
    v.push_back({"CAREX 2.6 eps=" + std::to_string(eps), V * a.asDiagonal() * V, I3, V * w.asDiagonal() * V,
                 eps * I3});
  }
  {
    const double eps = 1e-6;
    const Matrix C = mat(2, 4, {1, 0, 0, 0, 0, 0, 1, 0});
    v.push_back({"CAREX 2.7",
                 mat(4, 4, {0, 0.4, 0, 0, 0, 0, 0.345, 0, 0, -0.524 / eps, -0.465 / eps, 0.262 / eps, 0, 0, 0,
                            -1 / eps}),
                 mat(4, 1, {0, 0, 0, 1 / eps}), C.transpose() * C, scalar(1)});
  }
  for (const double eps : {1e-2, 1e-6})
    v.push_back({"CAREX 2.8 eps=" + std::to_string(eps),
                 mat(4, 4, {-eps, 1, 0, 0, -1, -eps, 0, 0, 0, 0, eps, 1, 0, 0, -1, eps}), Matrix::Ones(4, 1),
                 Matrix::Ones(4, 4), scalar(1)});
  {
    const int l = 20, n = 2 * l - 1;
    Matrix A = Matrix::Zero(n, n), B = Matrix::Zero(n, l), C = Matrix::Zero(l - 1, n);
    for (int k = 0; k < l; ++k) {
      A(2 * k, 2 * k) = -1;
      B(2 * k, k) = 1;
    }
    for (int k = 0; k < l - 1; ++k) {
      A(2 * k + 1, 2 * k) = 1;
      A(2 * k + 1, 2 * k + 2) = -1;
      C(k, 2 * k + 1) = 1;
    }
    v.push_back({"CAREX 3.1", A, B, 10 * C.transpose() * C, Matrix::Identity(l, l)});
  }
  {
    const int n = 64;
    Matrix A = -2 * Matrix::Identity(n, n);
    for (int i = 0; i < n; ++i) {
      A(i, (i + 1) % n) = 1;
      A(i, (i + n - 1) % n) = 1;
    }
    const Matrix I = Matrix::Identity(n, n);
    v.push_back({"CAREX 3.2", A, I, I, I});
  }
  {
    const int n = 21;
    Matrix A = Matrix::Zero(n, n), B = Matrix::Zero(n, 1), Q = Matrix::Zero(n, n);
    for (int i = 0; i + 1 < n; ++i) A(i, i + 1) = 1;
    B(n - 1, 0) = 1;
    Q(0, 0) = 1;
    v.push_back({"CAREX 4.1", A, B, Q, scalar(1)});
  }
  return v;
}

inline std::vector<RiccatiExample> darex_examples() {
  std::vector<RiccatiExample> v;
  const Matrix I2 = Matrix::Identity(2, 2), I3 = Matrix::Identity(3, 3);
  v.push_back({"DAREX 1.3", mat(2, 2, {0, 1, 0, 0}), mat(2, 1, {0, 1}), mat(2, 2, {1, 2, 2, 4}), scalar(1)});
  for (const double eps : {1.0, 1e6})
    v.push_back({"DAREX 2.1 eps=" + std::to_string(eps), mat(2, 2, {4, 3, -4.5, -3.5}), mat(2, 1, {1, -1}),
                 mat(2, 2, {9, 6, 6, 4}), scalar(eps)});
  for (const double eps : {1.0, 1e6})
    v.push_back({"DAREX 2.3 eps=" + std::to_string(eps), mat(2, 2, {0, eps, 0, 0}), mat(2, 1, {0, 1}), I2,
                 scalar(1)});
  for (const double eps : {1.0, 1e6}) {
    const Matrix V = I3 - (2.0 / 3.0) * Matrix::Ones(3, 3);
    const Eigen::Vector3d a(0, 1, 3);
    v.push_back({"DAREX 2.4 eps=" + std::to_string(eps), V * a.asDiagonal() * V, I3, V * (eps * I3) * V,
                 eps * I3});
  }
  {
    const int n = 100;
    Matrix A = Matrix::Zero(n, n), B = Matrix::Zero(n, 1);
    for (int i = 0; i + 1 < n; ++i) A(i, i + 1) = 1;
    B(n - 1, 0) = 1;
    v.push_back({"DAREX 4.1", A, B, Matrix::Identity(n, n), scalar(1)});
  }
  return v;
}

// The example called `name` in v.
inline RiccatiExample find_example(const std::vector<RiccatiExample>& v, const std::string& name) {
  for (const RiccatiExample& e : v)
    if (e.name == name) return e;
  throw std::invalid_argument("no Riccati example named " + name);
}

}  // namespace adrc::design::test

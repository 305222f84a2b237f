// Small helpers shared by the design tests: matrices from row-major lists,
// relative errors, and the message of a DesignError.
#pragma once

#include <Eigen/Dense>

#include <functional>
#include <initializer_list>
#include <string>

#include "adrc/design/error.hpp"
#include "adrc/design/types.hpp"

namespace adrc::design::test {

// rows x cols from a row-major list.
inline Matrix mat(Eigen::Index rows, Eigen::Index cols, std::initializer_list<double> v) {
  Matrix m(rows, cols);
  auto it = v.begin();
  for (Eigen::Index i = 0; i < rows; ++i)
    for (Eigen::Index j = 0; j < cols; ++j) m(i, j) = *it++;
  return m;
}

inline Matrix scalar(double v) { return Matrix::Constant(1, 1, v); }

// ||X - ref||_F / ||ref||_F
inline double rel(const Matrix& X, const Matrix& ref) { return (X - ref).norm() / ref.norm(); }

// The message of the DesignError f throws, or a marker a HasSubstr check fails on.
inline std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const DesignError& e) {
    return e.what();
  }
  return "<no DesignError thrown>";
}

}  // namespace adrc::design::test

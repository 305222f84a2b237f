// Numbers, matrices and poles as text, for every message and report above the
// runtime core: one place for the spellings (NaN, -0, infinities), the
// precisions and the order poles are listed in.
#pragma once

#include <cmath>
#include <cstdio>
#include <complex>
#include <string>

#include "adrc/design/types.hpp"

namespace adrc::text {

// printf's %.<digits>g with -0 written as 0 and any NaN as "nan" (never
// "-nan"); infinities are "inf" / "-inf".
inline std::string general(double v, int digits = 6) {
  if (std::isnan(v)) return "nan";
  if (v == 0) v = 0;  // -0 -> 0
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

// Nine significant digits: the numbers an error message quotes back.
inline std::string precise(double v) { return general(v, 9); }

// A table cell: "-" for NaN (undefined), else general(v, digits).
inline std::string or_dash(double v, int digits = 6) { return std::isnan(v) ? "-" : general(v, digits); }

// %.6g, with -0 printed as 0: the reports' numbers.
std::string format_number(double v);
// re, or re+imj / re-imj.
std::string format_complex(const std::complex<double>& z);
// MATLAB-style: [a, b; c, d]; a 1 x k row [a, b], a k x 1 column [a; b]; an empty matrix [].
std::string format_matrix(const design::Matrix& M);
// [p1, p2, ...] with complex entries as re+imj.
std::string format_poles(const design::ComplexVector& poles);

// Sorted copies of a set of poles: continuous by real part, slowest first;
// sampled by modulus, largest first (ties by real, then imaginary part).
design::ComplexVector sorted_continuous_poles(const design::ComplexVector& poles);
design::ComplexVector sorted_sampled_poles(const design::ComplexVector& poles);

}  // namespace adrc::text

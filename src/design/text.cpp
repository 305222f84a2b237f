#include "adrc/design/text.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <vector>

namespace adrc::text {
namespace {

using design::ComplexVector;
using design::Matrix;

ComplexVector sorted(const ComplexVector& v, bool (*before)(const std::complex<double>&, const std::complex<double>&)) {
  std::vector<std::complex<double>> p(v.data(), v.data() + v.size());
  std::stable_sort(p.begin(), p.end(), before);
  ComplexVector out(v.size());
  for (Eigen::Index i = 0; i < v.size(); ++i) out(i) = p[static_cast<std::size_t>(i)];
  return out;
}


}  // namespace

std::string format_number(double v) { return general(v); }

std::string format_complex(const std::complex<double>& z) {
  if (z.imag() == 0) return format_number(z.real());
  return format_number(z.real()) + (z.imag() < 0 ? "-" : "+") + format_number(std::abs(z.imag())) + "j";
}


std::string format_matrix(const Matrix& M) {
  std::string s = "[";
  for (Eigen::Index i = 0; i < M.rows(); ++i) {
    if (i) s += "; ";
    for (Eigen::Index j = 0; j < M.cols(); ++j) s += (j ? ", " : "") + format_number(M(i, j));
  }
  return s + "]";
}


std::string format_poles(const ComplexVector& poles) {
  std::string s = "[";
  for (Eigen::Index i = 0; i < poles.size(); ++i) s += (i ? ", " : "") + format_complex(poles(i));
  return s + "]";
}


ComplexVector sorted_continuous_poles(const ComplexVector& poles) {
  return sorted(poles, [](const std::complex<double>& a, const std::complex<double>& b) {
    return a.real() != b.real() ? a.real() > b.real() : a.imag() > b.imag();
  });
}


ComplexVector sorted_sampled_poles(const ComplexVector& poles) {
  return sorted(poles, [](const std::complex<double>& a, const std::complex<double>& b) {
    const double ra = std::abs(a), rb = std::abs(b);
    return ra != rb ? ra > rb : (a.real() != b.real() ? a.real() > b.real() : a.imag() > b.imag());
  });
}


}  // namespace adrc::text

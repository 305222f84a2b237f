// Matrix types of the design layer (host only): Eigen, double precision.
#pragma once

#include <Eigen/Dense>

namespace adrc::design {

using Matrix = Eigen::MatrixXd;
using Vector = Eigen::VectorXd;
using ComplexVector = Eigen::VectorXcd;

}  // namespace adrc::design

#include "adrc/design/augment.hpp"

#include "check.hpp"

namespace adrc::design {

void validate(const PlantModel& p) {
  const std::string where = "plant";
  detail::require_square(where, "A", p.A);
  const auto n = p.A.rows();
  if (p.Bu.rows() != n || p.Bu.cols() == 0)
    detail::fail(where, "B_u must have n = " + std::to_string(n) + " rows and at least one column, got " +
                            detail::shape(p.Bu));
  if (p.Bf.rows() != n || p.Bf.cols() == 0)
    detail::fail(where, "B_f must have n = " + std::to_string(n) + " rows and at least one column, got " +
                            detail::shape(p.Bf));
  if (p.C.cols() != n || p.C.rows() == 0)
    detail::fail(where, "C must have n = " + std::to_string(n) + " columns and at least one row, got " +
                            detail::shape(p.C));
  detail::require_finite(where, "A", p.A);
  detail::require_finite(where, "B_u", p.Bu);
  detail::require_finite(where, "B_f", p.Bf);
  detail::require_finite(where, "C", p.C);
  if (p.Cm.size() > 0) {
    if (p.Cm.cols() != n)
      detail::fail(where, "Cm must have n = " + std::to_string(n) + " columns, got " + detail::shape(p.Cm));
    detail::require_finite(where, "Cm", p.Cm);
  }
}

// Eq. (3), with the identity block generalized to B_f.
AugmentedModel augment(const PlantModel& p) {
  validate(p);
  const auto n = p.A.rows(), m = p.Bu.cols(), q = p.Bf.cols(), r = p.C.rows();
  AugmentedModel a;
  a.A = Matrix::Zero(n + q, n + q);
  a.A.topLeftCorner(n, n) = p.A;
  a.A.topRightCorner(n, q) = p.Bf;
  a.Bu = Matrix::Zero(n + q, m);
  a.Bu.topRows(n) = p.Bu;
  a.C = Matrix::Zero(r, n + q);
  a.C.leftCols(n) = p.C;
  a.Bh = Matrix::Zero(n + q, q);
  a.Bh.bottomRows(q) = Matrix::Identity(q, q);
  return a;
}

}  // namespace adrc::design

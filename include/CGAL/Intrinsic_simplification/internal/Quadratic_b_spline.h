// Copyright (c) 2026 The Intrinsic_simplification developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_INTRINSIC_SIMPLIFICATION_INTERNAL_QUADRATIC_B_SPLINE_H
#define CGAL_INTRINSIC_SIMPLIFICATION_INTERNAL_QUADRATIC_B_SPLINE_H

#include <cmath>

namespace CGAL {
namespace Intrinsic_simplification {
namespace internal {

/// The quadratic B-spline of support [-1.5, 1.5] (paper equation 6), 0.75 at 0: the weights of
/// the enhanced neighbourhoods' covariance and of the resampling's fits.
inline double quadratic_b_spline(double t)
{
  t = std::abs(t);
  return t <= 0.5 ? 0.75 - t * t : t < 1.5 ? 0.5 * (1.5 - t) * (1.5 - t) : 0.0;
}

} // namespace internal
} // namespace Intrinsic_simplification
} // namespace CGAL

#endif // CGAL_INTRINSIC_SIMPLIFICATION_INTERNAL_QUADRATIC_B_SPLINE_H

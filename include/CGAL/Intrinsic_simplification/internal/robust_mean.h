// Copyright (c) 2026 The Intrinsic_simplification developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_INTRINSIC_SIMPLIFICATION_INTERNAL_ROBUST_MEAN_H
#define CGAL_INTRINSIC_SIMPLIFICATION_INTERNAL_ROBUST_MEAN_H

#include <algorithm>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Intrinsic_simplification {
namespace internal {

// The limit above which a spacing or an edge length counts as an outlier's: 8 times the median.
// An outlier's spacing is its distance to the scan: a plain mean lets one point 1000 radii away
// from a 5000-point sphere inflate it 4.6 times; the median alone would ignore the sparser half
// of a non-uniform scan (0.75 of the mean on CGAL's radar scan, whose band would be porous). The
// gated mean is 0.95 of the mean on the radar scan (114 points of 21k left out), 0.998 on the
// building, the mean on the others; at 4 times the median (0.99 on the building) the building at
// 2.5 % kept already fails separation (its band is porous there, issue 15).
constexpr double outlier_median_factor = 8;

inline double outlier_limit(std::vector<double> values)
{
  if (values.empty()) return 0;
  auto middle = values.begin() + std::ptrdiff_t(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  return outlier_median_factor * *middle;
}

// The mean of the values at most outlier_limit(), summed in ascending order (the same result
// whatever the order of the input).
inline double robust_mean(std::vector<double> values)
{
  if (values.empty()) return 0;
  std::sort(values.begin(), values.end());
  const double limit = outlier_median_factor * values[values.size() / 2];
  double total = 0;
  std::size_t count = 0;
  for (; count < values.size() && values[count] <= limit; ++count) total += values[count];
  return total / double(count);
}

} // namespace internal
} // namespace Intrinsic_simplification
} // namespace CGAL

#endif // CGAL_INTRINSIC_SIMPLIFICATION_INTERNAL_ROBUST_MEAN_H

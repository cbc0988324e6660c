// Copyright (c) 2026 The Intrinsic_simplification developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_INTRINSIC_SIMPLIFICATION_INTERNAL_ANGLE_GAP_H
#define CGAL_INTRINSIC_SIMPLIFICATION_INTERNAL_ANGLE_GAP_H

#include <CGAL/number_type_config.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace CGAL {
namespace Intrinsic_simplification {
namespace internal {

// A monotone function of the polar angle of (a, b) != 0, in [0, 4): no trigonometry.
inline double diamond_angle(double a, double b)
{
  const double t = b / (std::abs(a) + std::abs(b));
  return a >= 0 ? (b >= 0 ? t : 4 + t) : 2 - t;
}

// A direction on a tangent plane, for largest_angle_gap(): its pseudo-angle, then (a, b) != 0.
typedef std::array<double, 3> Plane_direction;

inline Plane_direction plane_direction(double a, double b) { return {{diamond_angle(a, b), a, b}}; }

/*
The largest angle between successive directions around the origin of a plane (radians, in
[0, 2 pi]; 2 pi for fewer than two directions, or all of one pseudo-angle). Sorts `directions` by pseudo-angle, then takes the
largest gap by the pseudo-angle of (dot, cross) of successive directions, which is monotone in the
angle from one to the next: one atan2 in all. Two directions sorted in one order whose cross
product rounds to the other sign (nearly parallel) are 0 apart: the difference of their sorted
pseudo-angles tells (below 1, a quarter turn at most).
*/
inline double largest_angle_gap(std::vector<Plane_direction>& directions)
{
  if (directions.size() < 2) return 2 * CGAL_PI;
  std::sort(directions.begin(), directions.end(), [](const auto& x, const auto& y) { return x[0] < y[0]; });
  if (directions.front()[0] == directions.back()[0]) return 2 * CGAL_PI; // all one way: nothing surrounds
  double widest = -1, dot = 0, cross = 0;
  for (std::size_t j = 0; j < directions.size(); ++j) {
    const bool wraps = j + 1 == directions.size();
    const auto& x = directions[j];
    const auto& y = directions[wraps ? 0 : j + 1];
    const double d = x[1] * y[1] + x[2] * y[2], cr = x[1] * y[2] - x[2] * y[1];
    double g = diamond_angle(d, cr);
    if (g > 2 && y[0] - x[0] + (wraps ? 4 : 0) < 1) g = 0;
    if (g > widest) widest = g, dot = d, cross = cr;
  }
  double gap = widest == 0 ? 0 : std::atan2(cross, dot);
  if (gap < 0) gap += 2 * CGAL_PI;
  return gap;
}

} // namespace internal
} // namespace Intrinsic_simplification
} // namespace CGAL

#endif // CGAL_INTRINSIC_SIMPLIFICATION_INTERNAL_ANGLE_GAP_H

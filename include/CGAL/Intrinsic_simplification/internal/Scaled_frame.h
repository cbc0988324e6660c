// Copyright (c) 2026 The Intrinsic_simplification developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_INTRINSIC_SIMPLIFICATION_INTERNAL_SCALED_FRAME_H
#define CGAL_INTRINSIC_SIMPLIFICATION_INTERNAL_SCALED_FRAME_H

#include <CGAL/Intrinsic_simplification/errors.h>

#include <CGAL/number_utils.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Intrinsic_simplification {
namespace internal {

// The frame sample_points() and resample_points() compute in: the points scaled by a power of two (exactly), so that the
// largest half-extent of their bounding box lies in [0.5, 1). Every finite input then has
// distances of order 1, far from the overflow and underflow of squared distances (double) and of
// arrival times (float), and the result does not depend on the unit: points scaled by 2^k give
// the same samples.
struct Scaled_frame
{
  // The scale 2^e as two factors, each a double even when 2^e is not (extents of subnormal size).
  double factor[2] = {1, 1};
  std::array<double, 3> lo{{0, 0, 0}}, hi{{0, 0, 0}}; // bounding box, scaled

  double to_frame(double x) const { return x * factor[0] * factor[1]; }
  double to_user(double x) const { return x / factor[0] / factor[1]; }
};

template <class PointAt>
Scaled_frame scaled_frame(std::size_t n, const PointAt& user_point_at, const std::string& who)
{
  const double inf = std::numeric_limits<double>::infinity();
  std::array<double, 3> lo{{inf, inf, inf}}, hi{{-inf, -inf, -inf}};
  for (std::size_t i = 0; i < n; ++i) {
    const auto p = user_point_at(i);
    const double c[3] = {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
    for (int a = 0; a < 3; ++a) {
      if (!std::isfinite(c[a]))
        throw Invalid_input(who + "point " + std::to_string(i) +
                            " has a non-finite coordinate; remove or repair it first.");
      lo[a] = (std::min)(lo[a], c[a]);
      hi[a] = (std::max)(hi[a], c[a]);
    }
  }
  Scaled_frame f;
  // Half-extents, computed without overflow (the extent of [-1e308, 1e308] is not a double).
  const double half = (std::max)({hi[0] / 2 - lo[0] / 2, hi[1] / 2 - lo[1] / 2, hi[2] / 2 - lo[2] / 2});
  if (half > 0) {
    const int e = -(std::ilogb(half) + 1);
    f.factor[0] = std::ldexp(1.0, e / 2);
    f.factor[1] = std::ldexp(1.0, e - e / 2);
  }
  for (int a = 0; a < 3; ++a) {
    f.lo[a] = f.to_frame(lo[a]);
    f.hi[a] = f.to_frame(hi[a]);
  }
  return f;
}


// Random access to the points of a forward range, in the caller's units and in the scaled frame:
// through the range's own iterators when they allow it, else a copy of the points.
template <class PointRange, class PointMap, class Point_3>
class Scaled_points
{
  static constexpr bool random_access = std::is_base_of<std::random_access_iterator_tag,
      typename std::iterator_traits<typename PointRange::const_iterator>::iterator_category>::value;

public:
  Scaled_points(const PointRange& points, PointMap point_map, std::size_t n, const std::string& who)
      : points_(points), point_map_(point_map), n_(n)
  {
    if constexpr (!random_access) {
      copy_.reserve(n);
      for (const auto& item : points) copy_.push_back(get(point_map, item));
    }
    frame_ = scaled_frame(n, [&](std::size_t i) { return user_point(i); }, who);
  }

  Point_3 user_point(std::size_t i) const
  {
    if constexpr (random_access)
      return get(point_map_, *(points_.begin() + std::ptrdiff_t(i)));
    else
      return copy_[i];
  }

  Point_3 operator()(std::size_t i) const // in the scaled frame
  {
    const Point_3 p = user_point(i);
    return Point_3(frame_.to_frame(CGAL::to_double(p.x())), frame_.to_frame(CGAL::to_double(p.y())),
                   frame_.to_frame(CGAL::to_double(p.z())));
  }

  const Scaled_frame& frame() const { return frame_; }
  std::size_t size() const { return n_; }

private:
  const PointRange& points_;
  PointMap point_map_;
  std::size_t n_;
  std::vector<Point_3> copy_;
  Scaled_frame frame_;
};

} // namespace internal
} // namespace Intrinsic_simplification
} // namespace CGAL

#endif // CGAL_INTRINSIC_SIMPLIFICATION_INTERNAL_SCALED_FRAME_H

// Copyright (c) 2026 The Intrinsic_simplification developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_INTRINSIC_SIMPLIFICATION_INTERNAL_DISTINCT_POSITIONS_H
#define CGAL_INTRINSIC_SIMPLIFICATION_INTERNAL_DISTINCT_POSITIONS_H

#include <CGAL/Intrinsic_simplification/errors.h>
#include <CGAL/Intrinsic_simplification/internal/Implicit_kd_tree_3.h>
#include <CGAL/Intrinsic_simplification/internal/parallel.h>

#include <CGAL/number_utils.h>

#include <boost/property_map/property_map.hpp>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Intrinsic_simplification {
namespace internal {

/*
The distinct positions of a range of points, in double coordinates: exact duplicates (merged
scans have many) share one position, which a kd-tree needs (CGAL's cannot split a pile of
identical points) and which the neighbourhoods and the spacing estimates want (a copy at
distance 0 says nothing of the surface around a point). What `distinct_positions()` returns.
*/
struct Distinct_positions
{
  typedef Implicit_kd_tree_3::Point Point;
  static constexpr std::uint32_t none = Implicit_kd_tree_3::none;

  std::vector<Point> position;            // the distinct positions: lexicographic order, or the tree's
  std::vector<std::uint32_t> position_of; // per input point, its position (`none`: refused by the policy)
  std::vector<std::uint32_t> first_point; // per position, the first input point there (when asked for)
};

// Policies for the points `distinct_positions()` reads: `accept(p, i)` says whether input point
// `i`, at `p`, takes part (false: its position is `none`); it may throw instead.

inline bool is_finite(const Distinct_positions::Point& p)
{
  return std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]);
}

// Points with a non-finite coordinate are left out.
struct Skip_non_finite
{
  bool operator()(const Distinct_positions::Point& p, std::size_t) const { return is_finite(p); }
};

// A point with a non-finite coordinate is an error: Invalid_input, its message led by `who`.
struct Reject_non_finite
{
  std::string who; // e.g. "Enhanced_neighborhoods: "
  bool operator()(const Distinct_positions::Point& p, std::size_t i) const
  {
    if (!is_finite(p))
      throw Invalid_input(who + "point " + std::to_string(i) + " has a non-finite coordinate; remove or repair it first.");
    return true;
  }
};

// Every point takes part: for callers that have checked the coordinates already.
struct Accept_every_point
{
  bool operator()(const Distinct_positions::Point&, std::size_t) const { return true; }
};

/*
The distinct positions of `points` (`get(point_map, item)`, converted to double) that `accept`
takes: sorted by position then input index, so that duplicates become runs, one position per run.
Without `tree` the positions are in lexicographic order; with it, `tree` is built over them and
they are in its order (position t is slot t of the tree: spatially coherent). `first_point` is
filled when `with_first_points`. Sorts and maps in parallel with `Parallel_tag`; the result does
not depend on the tag.
\pre `accept` refuses (throws) from index 2^32 - 1 on, or the range is shorter
*/
template <class ConcurrencyTag, class PointRange, class PointMap, class Accept>
Distinct_positions distinct_positions(const PointRange& points, PointMap point_map, const Accept& accept,
                                      Implicit_kd_tree_3* tree = nullptr, bool with_first_points = false)
{
  typedef Distinct_positions::Point Point;
  constexpr std::uint32_t none = Distinct_positions::none;
  struct Entry // a position and an index, what the sort and the tree build move
  {
    Point p;
    std::uint32_t i;
  };
  typedef std::vector<Entry, Default_init_allocator<Entry> > Entries;

  std::size_t n = 0;
  for (auto it = points.begin(); it != points.end(); ++it) ++n;
  Entries sorted;
  if (n < std::size_t(none)) sorted.reserve(n);
  {
    std::size_t i = 0;
    for (auto it = points.begin(); it != points.end(); ++it, ++i) {
      const auto& q = get(point_map, *it);
      const Point p{{CGAL::to_double(q.x()), CGAL::to_double(q.y()), CGAL::to_double(q.z())}};
      if (!accept(p, i)) continue;
      if (i >= std::size_t(none)) throw std::length_error("distinct_positions(): too many points (at most 2^32 - 1)");
      sorted.push_back(Entry{p, std::uint32_t(i)});
    }
  }
  internal::sort<ConcurrencyTag>(sorted.begin(), sorted.end(), [](const Entry& a, const Entry& b) {
    return a.p < b.p || (a.p == b.p && a.i < b.i);
  });
  // One entry per run, its `i` the run's number (compacted in place); position_of holds runs first.
  Distinct_positions out;
  out.position_of.assign(n, none);
  std::vector<std::uint32_t> first_of_run;
  std::size_t m = 0;
  for (std::size_t j = 0; j < sorted.size(); ++j) {
    const std::uint32_t i = sorted[j].i; // before the compaction overwrites it
    if (j == 0 || sorted[j].p != sorted[m - 1].p) {
      sorted[m] = Entry{sorted[j].p, std::uint32_t(m)};
      ++m;
      if (with_first_points) first_of_run.push_back(i);
    }
    out.position_of[i] = std::uint32_t(m - 1);
  }
  sorted.resize(m);

  if (tree != nullptr) tree->template build<ConcurrencyTag>(sorted); // permutes the runs into tree order
  out.position.resize(m);
  if (tree == nullptr) { // the runs are the positions
    for_each_index<ConcurrencyTag>(m, [&](std::size_t t) { out.position[t] = sorted[t].p; });
    out.first_point.swap(first_of_run);
    return out;
  }
  std::vector<std::uint32_t, Default_init_allocator<std::uint32_t> > slot_of_run(m);
  if (with_first_points) out.first_point.resize(m);
  for_each_index<ConcurrencyTag>(m, [&](std::size_t t) {
    out.position[t] = sorted[t].p;
    slot_of_run[sorted[t].i] = std::uint32_t(t);
    if (with_first_points) out.first_point[t] = first_of_run[sorted[t].i];
  });
  Entries().swap(sorted);
  std::vector<std::uint32_t>().swap(first_of_run);
  for_each_index<ConcurrencyTag>(n, [&](std::size_t i) {
    if (out.position_of[i] != none) out.position_of[i] = slot_of_run[out.position_of[i]];
  });
  return out;
}

} // namespace internal
} // namespace Intrinsic_simplification
} // namespace CGAL

#endif // CGAL_INTRINSIC_SIMPLIFICATION_INTERNAL_DISTINCT_POSITIONS_H

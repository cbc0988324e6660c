// Copyright (c) 2026 The Intrinsic_simplification developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_INTRINSIC_SIMPLIFICATION_INTERNAL_BAND_GROUPS_H
#define CGAL_INTRINSIC_SIMPLIFICATION_INTERNAL_BAND_GROUPS_H

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <numeric>
#include <vector>

namespace CGAL {
namespace Intrinsic_simplification {
namespace internal {

/*
The points split into groups that each fit in one band grid (`Offset_band_grid_3` holds at most
2^21 cells along an axis), such that no band component spans two groups: a scan with an outlier
kilometres away, or clusters far apart, gets one band per group instead of a refusal, with the
same distances (points of different groups are infinitely far apart in the band anyway).

Two points share a band component only through a chain of points each within `reach` (twice the
radius plus a link) of the next. Cells of side `reach`, joined when they are adjacent (26
neighbours) and both hold points, give clusters that are unions of band components (coarser is
fine). Clusters are then packed into groups by the coarse cell of half the largest extent that
holds their lower corner, so that a group's extent stays within `max_extent` along each axis.
*/
struct Band_groups
{
  std::vector<std::vector<std::size_t> > members; // per group, its points in increasing order; empty: one group of all
  double oversized_extent = 0; // > 0: a cluster spans this much along an axis, more than max_extent
};

template <class PointAt>
Band_groups band_groups(std::size_t n, const PointAt& point_at, const std::array<double, 3>& lo,
                        const std::array<double, 3>& hi, double reach, double max_extent)
{
  Band_groups result;
  if (hi[0] - lo[0] <= max_extent && hi[1] - lo[1] <= max_extent && hi[2] - lo[2] <= max_extent) return result;

  typedef std::array<std::int64_t, 3> Cell;
  auto cell_of = [&](const std::array<double, 3>& c, double side) {
    return Cell{std::int64_t(std::floor((c[0] - lo[0]) / side)), std::int64_t(std::floor((c[1] - lo[1]) / side)),
                std::int64_t(std::floor((c[2] - lo[2]) / side))};
  };
  auto coordinates = [&](std::size_t i) {
    const auto p = point_at(i);
    return std::array<double, 3>{double(p.x()), double(p.y()), double(p.z())};
  };
  std::vector<std::pair<Cell, std::uint32_t> > by_cell(n);
  for (std::size_t i = 0; i < n; ++i) by_cell[i] = {cell_of(coordinates(i), reach), std::uint32_t(i)};
  std::sort(by_cell.begin(), by_cell.end());
  std::vector<Cell> cells;
  std::vector<std::uint32_t> cell_of_point(n);
  for (const auto& e : by_cell) {
    if (cells.empty() || cells.back() != e.first) cells.push_back(e.first);
    cell_of_point[e.second] = std::uint32_t(cells.size() - 1);
  }
  decltype(by_cell)().swap(by_cell);

  // Clusters: union-find over occupied cells and their occupied neighbours (13 forward ones).
  std::vector<std::uint32_t> parent(cells.size());
  std::iota(parent.begin(), parent.end(), std::uint32_t(0));
  auto find = [&](std::uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (std::size_t c = 0; c < cells.size(); ++c)
    for (std::int64_t dx = 0; dx <= 1; ++dx)
      for (std::int64_t dy = -1; dy <= 1; ++dy)
        for (std::int64_t dz = -1; dz <= 1; ++dz) {
          if (dx == 0 && (dy < 0 || (dy == 0 && dz <= 0))) continue;
          const Cell q{cells[c][0] + dx, cells[c][1] + dy, cells[c][2] + dz};
          const auto it = std::lower_bound(cells.begin(), cells.end(), q);
          if (it == cells.end() || *it != q) continue;
          const std::uint32_t a = find(std::uint32_t(c)), b = find(std::uint32_t(it - cells.begin()));
          if (a != b) parent[(std::max)(a, b)] = (std::min)(a, b);
        }

  // Each cluster's bounding box.
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<std::array<double, 6> > box(cells.size(), {inf, inf, inf, -inf, -inf, -inf});
  for (std::size_t i = 0; i < n; ++i) {
    auto& b = box[find(cell_of_point[i])];
    const auto c = coordinates(i);
    for (int a = 0; a < 3; ++a) {
      b[a] = (std::min)(b[a], c[a]);
      b[3 + a] = (std::max)(b[3 + a], c[a]);
    }
  }
  // Groups: a cluster wider than half the limit alone, the others by the coarse cell of their
  // lower corner; numbered in the order of their first point.
  const double coarse = max_extent / 2;
  std::vector<std::pair<Cell, std::uint32_t> > group_key(cells.size()); // per cluster root
  for (std::size_t c = 0; c < cells.size(); ++c) {
    if (find(std::uint32_t(c)) != c) continue;
    const auto& b = box[c];
    const double extent = (std::max)({b[3] - b[0], b[4] - b[1], b[5] - b[2]});
    if (extent > max_extent) {
      result.oversized_extent = extent;
      return result;
    }
    if (extent > coarse)
      group_key[c] = {Cell{-1, -1, -1}, std::uint32_t(c)}; // its own group
    else
      group_key[c] = {cell_of({b[0], b[1], b[2]}, coarse), 0};
  }
  std::map<std::pair<Cell, std::uint32_t>, std::size_t> group_index;
  std::vector<std::uint32_t> group_of_root(cells.size(), std::uint32_t(-1));
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t root = find(cell_of_point[i]);
    if (group_of_root[root] == std::uint32_t(-1)) {
      const auto inserted = group_index.emplace(group_key[root], result.members.size());
      if (inserted.second) result.members.emplace_back();
      group_of_root[root] = std::uint32_t(inserted.first->second);
    }
    result.members[group_of_root[root]].push_back(i);
  }
  return result;
}

} // namespace internal
} // namespace Intrinsic_simplification
} // namespace CGAL

#endif // CGAL_INTRINSIC_SIMPLIFICATION_INTERNAL_BAND_GROUPS_H

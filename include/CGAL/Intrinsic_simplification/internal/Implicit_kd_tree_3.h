// Copyright (c) 2026 The Intrinsic_simplification developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_INTRINSIC_SIMPLIFICATION_INTERNAL_IMPLICIT_KD_TREE_3_H
#define CGAL_INTRINSIC_SIMPLIFICATION_INTERNAL_IMPLICIT_KD_TREE_3_H

#include <CGAL/Intrinsic_simplification/internal/parallel.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace CGAL {
namespace Intrinsic_simplification {
namespace internal {

/*
A kd-tree of points in 3D whose shape is implicit: the points are permuted so that every node of
a complete binary tree of depth `depth` covers a contiguous range, halved at each level (median
split on the widest axis of the range), the leaves holding at most `bucket` points. Only the
split axis and value of each internal node are stored (9 bytes per `bucket` points), the points
being the caller's, in tree order. Splits by count, so duplicates are harmless. Exact k nearest
neighbours by descent with the incremental distance to the cells (Arya and Mount).
*/
class Implicit_kd_tree_3
{
public:
  typedef std::array<double, 3> Point;
  static constexpr std::uint32_t none = (std::numeric_limits<std::uint32_t>::max)();
  static constexpr std::size_t bucket = 8;

  /// Permutes `entries` (each with `.p`, a `Point`) into tree order and records the splits.
  template <class ConcurrencyTag, class Entries>
  void build(Entries& entries)
  {
    n_ = entries.size();
    depth_ = 0;
    while (((n_ + (std::size_t(1) << depth_) - 1) >> depth_) > bucket) ++depth_; // leaves of at most ceil(n / 2^depth) <= bucket points
    const std::size_t internal_nodes = std::size_t(1) << depth_; // heap indices 1 .. 2^depth - 1
    axis_.assign(internal_nodes, 0);
    value_.assign(internal_nodes, 0.0);
    low_ = high_ = n_ > 0 ? entries[0].p : Point{0.0, 0.0, 0.0}; // the root's cell, for count_within()
    for (std::size_t t = 1; t < n_; ++t)
      for (int a = 0; a < 3; ++a) {
        low_[a] = (std::min)(low_[a], entries[t].p[a]);
        high_[a] = (std::max)(high_[a], entries[t].p[a]);
      }
    for (int level = 0; level < depth_; ++level) {
      const std::size_t count = std::size_t(1) << level;
      for_each_index<ConcurrencyTag>(count, [&](std::size_t j) {
        std::size_t lo, hi;
        range(level, j, lo, hi);
        Point mn = entries[lo].p, mx = mn;
        for (std::size_t t = lo + 1; t < hi; ++t)
          for (int a = 0; a < 3; ++a) {
            mn[a] = (std::min)(mn[a], entries[t].p[a]);
            mx[a] = (std::max)(mx[a], entries[t].p[a]);
          }
        int axis = 0;
        for (int a = 1; a < 3; ++a)
          if (mx[a] - mn[a] > mx[axis] - mn[axis]) axis = a;
        const std::size_t mid = lo + (hi - lo) / 2;
        std::nth_element(entries.begin() + std::ptrdiff_t(lo), entries.begin() + std::ptrdiff_t(mid),
                         entries.begin() + std::ptrdiff_t(hi),
                         [axis](const auto& a, const auto& b) { return a.p[axis] < b.p[axis]; });
        const std::size_t h = count + j;
        axis_[h] = std::uint8_t(axis);
        value_[h] = entries[mid].p[axis];
      });
    }
  }

  std::size_t size() const { return n_; }

  /*
  The `k` nearest points to `q` among `points` (the tree-ordered points given to `build()`), but
  slot `exclude`: their slots in `index` and squared distances in `d2`, ascending; returns how
  many were found (min(k, size), less one when `exclude` is a slot).
  */
  template <class Points>
  int nearest(const Points& points, const Point& q, int k, std::uint32_t* index, double* d2,
              std::uint32_t exclude = none) const
  {
    if (k <= 0 || n_ == 0) return 0;
    Search<Points> s{points, q, k, index, d2, exclude, 0, {0.0, 0.0, 0.0}};
    descend(s, 1, 0, 0, n_, 0.0);
    return s.found;
  }

  /*
  The same for the point of slot `t` itself, excluded: from its leaf up, each ancestor's other
  child searched when its half-space is nearer than the k-th distance found (the path down is
  known from the slot, so no descent compares coordinates to reach the leaf).
  */
  template <class Points>
  int nearest_to_slot(const Points& points, std::size_t t, int k, std::uint32_t* index, double* d2) const
  {
    if (k <= 0 || n_ == 0) return 0;
    Search<Points> s{points, points[t], k, index, d2, std::uint32_t(t), 0, {0.0, 0.0, 0.0}};
    std::size_t path[64], first[64], last[64], lo = 0, hi = n_, h = 1; // the ancestors and their ranges
    for (int level = 0; level < depth_; ++level) {
      path[level] = h;
      first[level] = lo;
      last[level] = hi;
      const std::size_t mid = lo + (hi - lo) / 2;
      if (t < mid) { hi = mid; h = 2 * h; } else { lo = mid; h = 2 * h + 1; }
    }
    for (std::size_t u = lo; u < hi; ++u) s.visit(std::uint32_t(u));
    for (int level = depth_ - 1; level >= 0; --level) {
      const std::size_t a = path[level], child = level + 1 < depth_ ? path[level + 1] : h;
      const int axis = axis_[a];
      const double diff = s.q[axis] - value_[a];
      if (s.found == s.k && !(diff * diff < s.d2[s.k - 1])) continue;
      // q lies in the ancestor's cell, so the other child's cell is |diff| away, along `axis` only.
      const std::size_t mid = first[level] + (last[level] - first[level]) / 2;
      s.offset[axis] = diff;
      if (child % 2 == 1) descend(s, 2 * a, level + 1, first[level], mid, diff * diff);
      else descend(s, 2 * a + 1, level + 1, mid, last[level], diff * diff);
      s.offset[axis] = 0;
    }
    return s.found;
  }

  /*
  How many of `points` (the tree-ordered points) lie at squared distance below `r2` from `q`,
  but slot `exclude`. Cells wholly inside the ball count by their size and cells wholly outside
  are skipped, so that the cost does not grow with the count (a ball holding every point costs
  one test).
  */
  template <class Points>
  std::size_t count_within(const Points& points, const Point& q, double r2, std::uint32_t exclude = none) const
  {
    if (n_ == 0 || !(r2 > 0)) return 0;
    Point low = low_, high = high_;
    return count_in_cell(points, q, r2, exclude, 1, 0, 0, n_, low, high);
  }

private:
  // The count of count_within() in the cell [low, high] of heap node h (range [lo, hi)).
  template <class Points>
  std::size_t count_in_cell(const Points& points, const Point& q, double r2, std::uint32_t exclude, std::size_t h,
                            int level, std::size_t lo, std::size_t hi, Point& low, Point& high) const
  {
    // Rounding is monotone: no point of the cell is nearer than `nearest` or farther than `farthest`.
    double nearest = 0, farthest = 0;
    for (int a = 0; a < 3; ++a) {
      const double below = low[a] - q[a], above = q[a] - high[a];
      const double in = (std::max)(0.0, (std::max)(below, above)), out = (std::max)(q[a] - low[a], high[a] - q[a]);
      nearest += in * in;
      farthest += out * out;
    }
    if (!(nearest < r2)) return 0;
    if (farthest < r2) return (hi - lo) - (exclude >= lo && exclude < hi ? 1 : 0);
    if (level == depth_) {
      std::size_t count = 0;
      for (std::size_t t = lo; t < hi; ++t) {
        const auto& p = points[t];
        const double dx = q[0] - p[0], dy = q[1] - p[1], dz = q[2] - p[2];
        count += t != exclude && dx * dx + dy * dy + dz * dz < r2;
      }
      return count;
    }
    // The split point is the right half's first; both halves lie on their side of it, ties included.
    const int a = axis_[h];
    const std::size_t mid = lo + (hi - lo) / 2;
    const double old_high = high[a], old_low = low[a];
    high[a] = value_[h];
    std::size_t count = count_in_cell(points, q, r2, exclude, 2 * h, level + 1, lo, mid, low, high);
    high[a] = old_high;
    low[a] = value_[h];
    count += count_in_cell(points, q, r2, exclude, 2 * h + 1, level + 1, mid, hi, low, high);
    low[a] = old_low;
    return count;
  }

  template <class Points>
  struct Search
  {
    const Points& points;
    const Point& q;
    int k;
    std::uint32_t* index;
    double* d2;
    std::uint32_t exclude;
    int found;
    double offset[3];
    void visit(std::uint32_t t)
    {
      if (t == exclude) return;
      const auto& p = points[t];
      const double dx = q[0] - p[0], dy = q[1] - p[1], dz = q[2] - p[2];
      offer(t, dx * dx + dy * dy + dz * dz);
    }
    void offer(std::uint32_t t, double d)
    {
      if (found == k && !(d < d2[k - 1])) return;
      int i = found < k ? found++ : k - 1;
      for (; i > 0 && d2[i - 1] > d; --i) { d2[i] = d2[i - 1]; index[i] = index[i - 1]; }
      d2[i] = d;
      index[i] = t;
    }
  };

  // The range of node j (0-based) of level `level`.
  void range(int level, std::size_t j, std::size_t& lo, std::size_t& hi) const
  {
    lo = 0;
    hi = n_;
    for (int b = level - 1; b >= 0; --b) {
      const std::size_t mid = lo + (hi - lo) / 2;
      if ((j >> b) & 1) lo = mid; else hi = mid;
    }
  }

  template <class S>
  void descend(S& s, std::size_t h, int level, std::size_t lo, std::size_t hi, double rd) const
  {
    if (level == depth_) {
      for (std::size_t t = lo; t < hi; ++t) s.visit(std::uint32_t(t));
      return;
    }
    const int a = axis_[h];
    const double diff = s.q[a] - value_[h];
    const std::size_t mid = lo + (hi - lo) / 2;
    const bool left_first = diff < 0;
    if (left_first) descend(s, 2 * h, level + 1, lo, mid, rd);
    else descend(s, 2 * h + 1, level + 1, mid, hi, rd);
    const double old = s.offset[a], far_rd = rd - old * old + diff * diff;
    if (s.found == s.k && !(far_rd < s.d2[s.k - 1])) return;
    s.offset[a] = diff;
    if (left_first) descend(s, 2 * h + 1, level + 1, mid, hi, far_rd);
    else descend(s, 2 * h, level + 1, lo, mid, far_rd);
    s.offset[a] = old;
  }

  std::size_t n_ = 0;
  int depth_ = 0;
  std::vector<std::uint8_t> axis_;
  std::vector<double> value_;
  Point low_{{0.0, 0.0, 0.0}}, high_{{0.0, 0.0, 0.0}}; // the bounding box of the points
};

} // namespace internal
} // namespace Intrinsic_simplification
} // namespace CGAL

#endif // CGAL_INTRINSIC_SIMPLIFICATION_INTERNAL_IMPLICIT_KD_TREE_3_H

// Copyright (c) 2026 The Intrinsic_simplification developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_INTRINSIC_SIMPLIFICATION_INTERNAL_CELL_GRID_NEIGHBORS_H
#define CGAL_INTRINSIC_SIMPLIFICATION_INTERNAL_CELL_GRID_NEIGHBORS_H

#include <CGAL/Intrinsic_simplification/internal/parallel.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Intrinsic_simplification {
namespace internal {

/*
Exact k nearest neighbours of query points among a fixed point set, on a uniform grid of cubic
cells: the points sorted by cell (one sort, no tree), the cells around a query searched shell by
shell (the cells at Chebyshev distance r, for r = 0, 1, ...) until the next shell lies farther
than the k-th distance found. For a sample of queries among millions of points it is several
times cheaper than a kd-tree, whose build then costs more than all the queries. A query whose
neighbours lie more than `max_shells` shells away (an isolated point, or cells much smaller than
the spacing) is refused: the caller answers it another way.
*/
class Cell_grid_neighbors
{
public:
  typedef std::array<double, 3> Point;

  /// Indexes `points[i]` for `i` in `[0, n)` (any `point(i)` returning three doubles by `[]`) on
  /// cells of side `cell`, widened if the extent would need more than 2^21 cells per axis.
  template <class ConcurrencyTag, class PointAt>
  static Cell_grid_neighbors build(std::size_t n, const PointAt& point, double cell)
  {
    Cell_grid_neighbors g;
    g.build_grid<ConcurrencyTag>(n, point, cell);
    return g;
  }

  std::size_t largest_cell() const { return largest_cell_; }

  /// The `k` smallest squared distances from `q` to the points, ascending, in `out` (at most
  /// `max_k`); false when they are not all within `max_shells` shells, or fewer than `k` points exist.
  static constexpr int max_k = 16, max_shells = 8;
  bool nearest(const Point& q, int k, double* out) const
  {
    if (k < 1 || k > max_k || std::size_t(k) > count_) return false;
    std::int64_t c[3];
    double to_face = std::numeric_limits<double>::infinity(); // from q to the nearest face of its cell
    for (int a = 0; a < 3; ++a) {
      const double u = (q[a] - origin_[a]) / cell_;
      c[a] = std::int64_t(std::floor(u));
      to_face = (std::min)(to_face, cell_ * (std::min)(u - double(c[a]), double(c[a] + 1) - u));
    }
    int found = 0;
    auto offer = [&](double d2) { keep_smallest(d2, k, out, found); };
    auto scan = [&](std::int64_t x, std::int64_t y, std::int64_t z) {
      if (x < 0 || y < 0 || z < 0 || x > max_coordinate || y > max_coordinate || z > max_coordinate) return;
      const std::uint64_t key = (std::uint64_t(x) << 42) | (std::uint64_t(y) << 21) | std::uint64_t(z);
      const auto it = std::lower_bound(keys_.begin(), keys_.end(), key);
      if (it == keys_.end() || *it != key) return;
      const std::size_t cell = std::size_t(it - keys_.begin());
      for (std::uint32_t j = first_[cell]; j < first_[cell + 1]; ++j) {
        const double* p = &xyz_[3 * std::size_t(j)];
        const double dx = q[0] - p[0], dy = q[1] - p[1], dz = q[2] - p[2];
        offer(dx * dx + dy * dy + dz * dz);
      }
    };
    for (std::int64_t r = 0; r <= max_shells; ++r) {
      for (std::int64_t dx = -r; dx <= r; ++dx)
        for (std::int64_t dy = -r; dy <= r; ++dy) {
          const bool side = dx == -r || dx == r || dy == -r || dy == r; // the whole z column, else its two ends
          for (std::int64_t dz = -r; dz <= r; dz += (side || r == 0) ? 1 : 2 * r)
            scan(c[0] + dx, c[1] + dy, c[2] + dz);
        }
      // Every point beyond shell r is at least r cells and the way to q's own cell face away, less
      // the rounding of the cell coordinates of q and of that point: u = (x - origin) / cell is at
      // most 2^21 (the cell is widened to make it so), so each is off by at most 2^21 ulps of 1.
      const double beyond = (std::max)(0.0, double(r) * cell_ + to_face - rounding_margin * cell_);
      if (found == k && out[k - 1] <= beyond * beyond) return true;
    }
    return false;
  }

  /// Same as `nearest()`, over every point (for the queries it refuses).
  bool nearest_by_scan(const Point& q, int k, double* out) const
  {
    if (k < 1 || k > max_k || std::size_t(k) > count_) return false;
    int found = 0;
    for (std::size_t j = 0; j < count_; ++j) {
      const double* p = &xyz_[3 * j];
      const double dx = q[0] - p[0], dy = q[1] - p[1], dz = q[2] - p[2];
      keep_smallest(dx * dx + dy * dy + dz * dz, k, out, found);
    }
    return true;
  }

private:
  // The k smallest values offered so far, ascending, in out[0, found).
  static void keep_smallest(double d2, int k, double* out, int& found)
  {
    if (found == k && !(d2 < out[k - 1])) return;
    int i = found < k ? found++ : k - 1;
    for (; i > 0 && out[i - 1] > d2; --i) out[i] = out[i - 1];
    out[i] = d2;
  }

  static constexpr std::int64_t max_coordinate = (std::int64_t(1) << 21) - 1;
  // Twice the rounding of two cell coordinates below 2^21 (in cells).
  static constexpr double rounding_margin = 4 * double(max_coordinate + 1) * std::numeric_limits<double>::epsilon();
  struct Keyed_point // trivial, so that the array is not zeroed before its parallel fill
  {
    std::uint64_t key;
    std::uint32_t index;
    bool operator<(const Keyed_point& o) const { return key < o.key || (key == o.key && index < o.index); }
  };
  typedef std::vector<Keyed_point, Default_init_allocator<Keyed_point> > Keyed_points;

  template <class ConcurrencyTag, class PointAt>
  void build_grid(std::size_t n, const PointAt& point, double cell)
  {
    count_ = n;
    double lo[3], hi[3];
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::numeric_limits<double>::infinity();
      hi[a] = -lo[a];
    }
    for (std::size_t i = 0; i < n; ++i)
      for (int a = 0; a < 3; ++a) {
        lo[a] = (std::min)(lo[a], double(point(i)[a]));
        hi[a] = (std::max)(hi[a], double(point(i)[a]));
      }
    cell_ = cell;
    for (int a = 0; a < 3; ++a) {
      origin_[a] = n > 0 ? lo[a] : 0;
      if (n > 0) cell_ = (std::max)(cell_, (hi[a] - lo[a]) / double(max_coordinate - 1));
    }
    if (!std::isfinite(cell_)) { // an extent beyond the doubles: one cell, which callers decline
      count_ = largest_cell_ = n;
      return;
    }
    Keyed_points keyed(n); // not zeroed: every entry is written below
    for_each_index<ConcurrencyTag>(n, [&](std::size_t i) {
      std::uint64_t key = 0;
      for (int a = 0; a < 3; ++a) {
        const std::int64_t c = (std::min)(max_coordinate, std::int64_t((double(point(i)[a]) - origin_[a]) / cell_));
        key = (key << 21) | std::uint64_t(c);
      }
      keyed[i] = Keyed_point{key, std::uint32_t(i)};
    });
    sort_by_cell<ConcurrencyTag>(keyed);
    xyz_.resize(3 * n);
    for_each_index<ConcurrencyTag>(n, [&](std::size_t j) {
      for (int a = 0; a < 3; ++a) xyz_[3 * j + std::size_t(a)] = double(point(keyed[j].index)[a]);
    });
    for (std::size_t j = 0; j < n; ++j)
      if (j == 0 || keyed[j].key != keyed[j - 1].key) {
        keys_.push_back(keyed[j].key);
        first_.push_back(std::uint32_t(j));
      }
    first_.push_back(std::uint32_t(n));
    for (std::size_t c = 0; c + 1 < first_.size(); ++c)
      largest_cell_ = (std::max)(largest_cell_, std::size_t(first_[c + 1] - first_[c]));
  }

  // Points sorted by x (as after a Less_xyz_3 sort) come in slabs of one x cell: each slab is
  // sorted on its own, in parallel (2-3 times faster than one sort of all at 4M points).
  template <class ConcurrencyTag>
  static void sort_by_cell(Keyed_points& keyed)
  {
    auto slab = [](const Keyed_point& e) { return e.key >> 42; };
    const bool by_slab = std::is_sorted(keyed.begin(), keyed.end(),
                                        [&](const Keyed_point& a, const Keyed_point& b) { return slab(a) < slab(b); });
    if (!by_slab) {
      internal::sort<ConcurrencyTag>(keyed.begin(), keyed.end(), std::less<Keyed_point>());
      return;
    }
    std::vector<std::size_t> starts;
    for (std::size_t j = 0; j < keyed.size(); ++j)
      if (j == 0 || slab(keyed[j]) != slab(keyed[j - 1])) starts.push_back(j);
    starts.push_back(keyed.size());
    for_each_index<ConcurrencyTag>(starts.size() - 1, [&](std::size_t k) {
      std::sort(keyed.begin() + std::ptrdiff_t(starts[k]), keyed.begin() + std::ptrdiff_t(starts[k + 1]));
    });
  }

  double origin_[3] = {0, 0, 0};
  double cell_ = 1;
  std::size_t count_ = 0, largest_cell_ = 0;
  std::vector<std::uint64_t> keys_;    // the nonempty cells, sorted
  std::vector<std::uint32_t> first_;   // per nonempty cell: where its points start in xyz_ (and one past the end)
  std::vector<double, Default_init_allocator<double> > xyz_; // the points' coordinates in cell order
};

} // namespace internal
} // namespace Intrinsic_simplification
} // namespace CGAL

#endif // CGAL_INTRINSIC_SIMPLIFICATION_INTERNAL_CELL_GRID_NEIGHBORS_H

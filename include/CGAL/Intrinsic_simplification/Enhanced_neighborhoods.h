// Copyright (c) 2026 The Intrinsic_simplification developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_INTRINSIC_SIMPLIFICATION_ENHANCED_NEIGHBORHOODS_H
#define CGAL_INTRINSIC_SIMPLIFICATION_ENHANCED_NEIGHBORHOODS_H

#include <CGAL/Intrinsic_simplification/errors.h>
#include <CGAL/Intrinsic_simplification/internal/parallel.h>

#include <CGAL/Intrinsic_simplification/internal/Distinct_positions.h>
#include <CGAL/Intrinsic_simplification/internal/Angle_gap.h>
#include <CGAL/Intrinsic_simplification/internal/Implicit_kd_tree_3.h>
#include <CGAL/Intrinsic_simplification/internal/Quadratic_b_spline.h>

#include <CGAL/property_map.h>

#include <Eigen/Dense>

#include <boost/range/iterator_range.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <iterator>
#include <limits>
#include <numeric>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Intrinsic_simplification {

/*!
\ingroup PkgIntrinsicSimplificationRef

How `Enhanced_neighborhoods` grows a neighbourhood (paper section 3.3.1).
*/
struct Enhanced_neighborhood_parameters
{
  /// The neighbourhood starts with this many nearest neighbours (the paper: 8 to 18).
  std::size_t min_neighbors = 8;
  /// It grows up to this many; a point whose neighbours still leave an angular gap is a border point.
  std::size_t max_neighbors = 64;
  /// The largest angle allowed between successive neighbours around the point, projected on its
  /// tangent plane (radians; default 120 degrees). On a uniformly random sampling (CGAL's
  /// armadillo, 1M points) 90 degrees sends 13 % of the points past 18 neighbours, 120 degrees
  /// 1.9 %; a point on a straight border sees a gap of 180 degrees.
  double max_angle_gap = 2.0943951023931957;
  /// The normal is reliable when the smallest eigenvalue of the weighted covariance is at most
  /// this fraction of the middle one (an elongated neighbourhood, one row of a scan, is not).
  double max_normal_eigenvalue_ratio = 0.25;
  /// Neighbours farther than this are never taken (in the points' unit; infinite: no limit).
  double max_radius = std::numeric_limits<double>::infinity();
};

/*!
\ingroup PkgIntrinsicSimplificationRef

\brief Enhanced k-nearest neighbourhoods (paper section 3.3.1): each point's nearest neighbours,
grown from `min_neighbors` until the normal of their weighted covariance is reliable and no
angle between successive neighbours, projected on the tangent plane, exceeds `max_angle_gap`.

On a scan whose rows are much denser than its columns, the standard k nearest neighbours of a point
lie on its own row; the enhanced neighbourhood reaches the rows beside it. A point that cannot
close its neighbourhood within `max_neighbors` neighbours and `max_radius` is a *border point*: the
rim of a legitimate boundary, or of a hole larger than the neighbourhood can bridge.

The weights are the paper's quadratic B-spline (its equation 6), `B(3 d / (2 r))` with `d` the
distance to the point and `r` the distance of the farthest neighbour, around the weighted
centroid. The neighbourhoods grow in steps (`min_neighbors`, then 1.5 times per step, up to
`max_neighbors`), so a neighbourhood is the smallest step that closes, not the smallest count. A
point with fewer candidates than a step (fewer positions within `max_radius`, or in all) takes
that step with all of them, and grows no further.

Costs: a kd-tree over the distinct positions (`internal::Implicit_kd_tree_3`), then per point one
query of 1.5 `min_neighbors` neighbours and, when the neighbourhood does not close within it, one
of `max_neighbors`; a 3x3 eigen-decomposition per step, and the angles only for the steps whose
normal is reliable (and the last). On CGAL's armadillo sampled to 1M points: 1.6 s on 2 cores
with `CGAL::Parallel_tag` (`benchmark_neighborhoods`, benchmarks.md section 5); 54 % of the
points close at 8 neighbours, 86 % within 12 (11 on average). Memory: 40 bytes per distinct position (normal, radii, spacing, gap and variation as floats), 4 per
input point and 4 per neighbour: about 90 bytes per point on that sampling; 60 more per position
while they are computed (the positions and the kd-tree).

Exact duplicates share one neighbourhood (their position's) and are not each other's neighbours:
a copy at distance 0 says nothing of the surface around the point. Neighbours are reported by the
index of the first point at their position.

\tparam Kernel a CGAL kernel
*/
template <class Kernel>
class Enhanced_neighborhoods
{
public:
  typedef typename Kernel::FT FT;
  typedef typename Kernel::Point_3 Point_3;
  typedef typename Kernel::Vector_3 Vector_3;

  /// Computes the neighbourhoods of `points` (any forward range, through `point_map`), in
  /// parallel with `CGAL::Parallel_tag`. The result does not depend on the tag.
  /// \throws Invalid_input for non-finite coordinates, fewer than `min_neighbors + 1` distinct
  ///         positions, or parameters out of range.
  template <class ConcurrencyTag, class PointRange, class PointMap>
  Enhanced_neighborhoods(const PointRange& points, PointMap point_map,
                         const Enhanced_neighborhood_parameters& parameters, ConcurrencyTag)
  {
    compute<ConcurrencyTag>(points, point_map, parameters);
  }

  /// The same with the range's value type as the point.
  template <class ConcurrencyTag, class PointRange>
  Enhanced_neighborhoods(const PointRange& points, const Enhanced_neighborhood_parameters& parameters, ConcurrencyTag tag)
      : Enhanced_neighborhoods(points, CGAL::Identity_property_map<Point_3>(), parameters, tag)
  {}

  /// Number of input points.
  std::size_t size() const { return position_of_.size(); }

  /// The neighbours of point `i`, nearest first (indices of input points; `i` itself is not among them).
  boost::iterator_range<const std::uint32_t*> neighbors(std::size_t i) const
  {
    const std::size_t t = position_of_[i];
    const Block& b = blocks_[t / block_size];
    const std::uint32_t* base = b.neighbors.data();
    return boost::make_iterator_range(base + b.first[t % block_size], base + b.first[t % block_size + 1]);
  }

  /// The unit normal of the neighbourhood's weighted covariance (its orientation is arbitrary).
  Vector_3 normal(std::size_t i) const
  {
    const Summary& m = summary_[position_of_[i]];
    return Vector_3(m.normal[0], m.normal[1], m.normal[2]);
  }

  /// Whether point `i` could not close its neighbourhood (a border point).
  bool is_border(std::size_t i) const { return summary_[position_of_[i]].border != 0; }

  /// The distance from point `i` to its farthest neighbour.
  FT radius(std::size_t i) const { return FT(summary_[position_of_[i]].radius); }

  /// The distance from point `i` to its `min_neighbors`-th nearest neighbour (the standard neighbourhood's radius).
  FT standard_radius(std::size_t i) const { return FT(summary_[position_of_[i]].standard_radius); }

  /// The spacing of distinct position `t` (`position(i)`): the mean distance from it to its 6
  /// nearest neighbours and itself, as `compute_average_spacing()` counts it (within `max_radius`).
  double position_spacing(std::size_t t) const { return summary_[t].spacing; }

  /// The distinct position of point `i`, in `[0, number_of_positions())`.
  std::size_t position(std::size_t i) const { return position_of_[i]; }

  /// The largest angle between successive neighbours of `i` around it, on its tangent plane (radians).
  double max_angle_gap(std::size_t i) const { return summary_[position_of_[i]].gap; }

  /// The surface variation of `i` (Pauly, Gross and Kobbelt 2002): `l0 / (l0 + l1 + l2)`, the
  /// eigenvalues `l0 <= l1 <= l2` of its neighbourhood's weighted covariance; 0 on a plane, at
  /// most 1/3 (isotropic points). On a smooth surface it grows as the square of the curvature times
  /// the neighbourhood's radius.
  double surface_variation(std::size_t i) const { return summary_[position_of_[i]].variation; }

  /// Whether the normal of `i` passed the eigenvalue test (false at creases and corners that no
  /// step could resolve; the neighbourhood is then the largest step's).
  bool has_reliable_normal(std::size_t i) const { return summary_[position_of_[i]].reliable != 0; }

  /// Number of distinct positions.
  std::size_t number_of_positions() const { return summary_.size(); }

  /// The distance from point `i` to the nearest neighbour off its tangent plane (more than 60
  /// degrees from it) among the candidates examined, or infinity: another part of the surface,
  /// which a ball of radius half that distance does not reach.
  FT off_sheet_distance(std::size_t i) const { return FT(summary_[position_of_[i]].off_sheet); }

private:
  typedef internal::Implicit_kd_tree_3::Point Point;

  struct Candidate
  {
    std::size_t position;
    double distance;
  };

  // What grow() reuses from one call to the next (one per thread: the buffers keep their capacity).
  struct Growth_scratch
  {
    std::vector<Eigen::Vector3d> offset;            // per candidate, its position minus the point's
    std::vector<double> weight;                     // per candidate, its weight at the current step
    std::vector<internal::Plane_direction> directions;
  };

  struct Verdict
  {
    std::size_t count = 0; // neighbours kept
    std::array<double, 3> normal{{0, 0, 1}};
    double gap = 0;
    bool closed = false, reliable = false;
    double radius = 0;     // distance of the farthest kept neighbour
    double variation = 0;  // l0 / (l0 + l1 + l2) of the weighted covariance
    double off_sheet = std::numeric_limits<double>::infinity();
  };

  template <class ConcurrencyTag, class PointRange, class PointMap>
  void compute(const PointRange& points, PointMap point_map, const Enhanced_neighborhood_parameters& prm)
  {
    const std::string who = "Enhanced_neighborhoods: ";
    if (prm.min_neighbors < 3 || prm.max_neighbors < prm.min_neighbors || prm.max_neighbors > 4096)
      throw Invalid_input(who + "min_neighbors is " + std::to_string(prm.min_neighbors) + " and max_neighbors " +
                          std::to_string(prm.max_neighbors) + "; they must satisfy 3 <= min <= max <= 4096.");
    if (!(prm.max_angle_gap > 0 && prm.max_angle_gap <= 2 * CGAL_PI))
      throw Invalid_input(who + "max_angle_gap is " + std::to_string(prm.max_angle_gap) + "; it must be in (0, 2 pi].");
    if (!(prm.max_normal_eigenvalue_ratio > 0 && prm.max_normal_eigenvalue_ratio <= 1))
      throw Invalid_input(who + "max_normal_eigenvalue_ratio must be in (0, 1].");
    if (!(prm.max_radius > 0))
      throw Invalid_input(who + "max_radius must be > 0.");

    // Distinct positions in tree order (spatially coherent): position t is slot t of the tree.
    internal::Implicit_kd_tree_3 tree;
    const internal::Reject_non_finite finite{who};
    internal::Distinct_positions distinct = internal::distinct_positions<ConcurrencyTag>(
        points, point_map,
        [&](const Point& p, std::size_t i) {
          finite(p, i);
          if (i >= std::size_t(internal::Implicit_kd_tree_3::none))
            throw Invalid_input(who + "too many points (at most 2^32 - 2).");
          return true;
        },
        &tree, true);
    const std::size_t m = distinct.position.size();
    if (m < prm.min_neighbors + 1)
      throw Invalid_input(who + std::to_string(m) + " distinct positions; at least min_neighbors + 1 = " +
                          std::to_string(prm.min_neighbors + 1) + " are needed.");
    position_of_ = std::move(distinct.position_of);
    const std::vector<Point>& position = distinct.position;
    const std::vector<std::uint32_t>& representative = distinct.first_point; // position -> its first input point

    // The growth steps: min, then 1.5 times per step, up to max. One query of 1.5 times the
    // minimum (most points close within it), then one of the maximum for the others: on CGAL's
    // building scan, where 41 % of the points grow and 15 % reach the maximum, that takes 0.80
    // times as long as queries doubling from the first.
    const std::size_t first_query = (std::min)(prm.max_neighbors, prm.min_neighbors * 3 / 2);
    std::vector<std::size_t> first_steps{prm.min_neighbors}, later_steps; // within the first query, after it
    for (std::size_t k = prm.min_neighbors; k < prm.max_neighbors;) {
      k = (std::min)(prm.max_neighbors, (std::max)(k + 1, k * 3 / 2));
      (k <= first_query ? first_steps : later_steps).push_back(k);
    }

    summary_.resize(m);
    blocks_.resize((m + block_size - 1) / block_size);
    struct Scratch
    {
      std::vector<std::uint32_t> index;
      std::vector<double> d2;
      std::vector<Candidate> candidates;
      std::vector<std::uint32_t> neighbors; // the block's lists, copied out once at its end
      Growth_scratch growth;
    };
    internal::Per_thread<Scratch> scratch;
    internal::for_each_index<ConcurrencyTag>(blocks_.size(), [&](std::size_t block) {
      Scratch& sc = scratch.local();
      std::vector<Candidate>& c = sc.candidates;
      Block& out = blocks_[block];
      const std::size_t begin = block * block_size, end = (std::min)(m, begin + block_size);
      out.first.reserve(end - begin + 1);
      out.first.push_back(0);
      sc.neighbors.clear();
      for (std::size_t i = begin; i < end; ++i) {
        // The point's k nearest within max_radius (fewer when there are fewer positions).
        const auto nearest = [&](std::size_t k) {
          k = (std::min)(k, m - 1);
          sc.index.resize(k);
          sc.d2.resize(k);
          const int found = tree.nearest_to_slot(position, i, int(k), sc.index.data(), sc.d2.data());
          c.clear();
          for (int j = 0; j < found; ++j) {
            const double d = std::sqrt(sc.d2[std::size_t(j)]);
            if (d > prm.max_radius) break;
            c.push_back(Candidate{sc.index[std::size_t(j)], d});
          }
        };
        nearest(first_query);
        double standard_radius = 0, spacing = 0;
        if (!c.empty()) {
          standard_radius = c[(std::min)(prm.min_neighbors, c.size()) - 1].distance;
          for (std::size_t j = 0; j < (std::min)(std::size_t(6), c.size()); ++j) spacing += c[j].distance;
          spacing /= 7; // with the point itself, as compute_average_spacing()
        }
        Verdict v = grow(position, i, c, first_steps, prm, sc.growth);
        // Not closed, and more candidates than the first query holds: the later steps.
        if (!(v.closed && v.reliable) && !later_steps.empty() && c.size() == first_query) {
          nearest(prm.max_neighbors);
          v = grow(position, i, c, later_steps, prm, sc.growth);
        }
        for (std::size_t k = 0; k < v.count; ++k) sc.neighbors.push_back(representative[c[k].position]);
        out.first.push_back(std::uint32_t(sc.neighbors.size()));
        Summary& sum = summary_[i];
        for (int a = 0; a < 3; ++a) sum.normal[a] = float(v.normal[std::size_t(a)]);
        sum.radius = float(v.radius);
        sum.standard_radius = float(standard_radius);
        sum.spacing = float(spacing);
        sum.gap = float(v.gap);
        sum.off_sheet = float(v.off_sheet);
        sum.variation = float(v.variation);
        sum.border = !v.closed;
        sum.reliable = v.reliable;
      }
      out.neighbors.assign(sc.neighbors.begin(), sc.neighbors.end()); // no growth slack kept
    });
  }

  // The first of `steps` whose neighbours `c` give a reliable normal and no angular gap above the
  // limit; else the verdict of the last step tried (count 0 if none). A step beyond the
  // candidates takes all of them, and is the last.
  static Verdict grow(const std::vector<Point>& position, std::size_t i, const std::vector<Candidate>& c,
                      const std::vector<std::size_t>& steps, const Enhanced_neighborhood_parameters& prm,
                      Growth_scratch& scratch)
  {
    Verdict last;
    std::vector<Eigen::Vector3d>& offset = scratch.offset; // of the first offset.size() candidates
    std::vector<double>& weight = scratch.weight;
    std::vector<internal::Plane_direction>& directions = scratch.directions;
    offset.clear();
    const Point& p = position[i];
    const Eigen::Vector3d origin(p[0], p[1], p[2]);
    for (std::size_t step = 0; step < steps.size(); ++step) {
      const std::size_t count = (std::min)(steps[step], c.size());
      const bool last_step = count == c.size() || step + 1 == steps.size();
      if (count < 3) {
        last.count = count;
        last.radius = count > 0 ? c[count - 1].distance : 0;
        last.gap = 2 * CGAL_PI;
        break;
      }
      Verdict v;
      v.count = count;
      v.radius = c[count - 1].distance;
      // The offsets of the candidates from the point, once per call (the steps share them).
      for (std::size_t j = offset.size(); j < count; ++j) {
        const Point& q = position[c[j].position];
        offset.push_back(Eigen::Vector3d(q[0], q[1], q[2]) - origin);
      }
      // Weighted covariance around the weighted centroid, the point itself included.
      const double support = c[count - 1].distance * (1 + 1e-9);
      auto spline = [&](double d) { return internal::quadratic_b_spline(1.5 * d / support); };
      const double own = spline(0);
      Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
      double total = own;
      weight.resize(count);
      for (std::size_t j = 0; j < count; ++j) {
        const double w = weight[j] = spline(c[j].distance);
        centroid += w * offset[j];
        total += w;
      }
      centroid /= total;
      Eigen::Matrix3d cov = own * centroid * centroid.transpose();
      for (std::size_t j = 0; j < count; ++j) {
        const Eigen::Vector3d e = offset[j] - centroid;
        cov += weight[j] * e * e.transpose();
      }
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen;
      eigen.computeDirect(cov);
      const Eigen::Vector3d lambda = eigen.eigenvalues(); // ascending
      const Eigen::Vector3d n = eigen.eigenvectors().col(0).normalized();
      v.normal = {{n[0], n[1], n[2]}};
      v.reliable = lambda[1] > 0 && lambda[0] <= prm.max_normal_eigenvalue_ratio * lambda[1];
      const double trace = lambda.sum();
      v.variation = trace > 0 ? (std::max)(0.0, lambda[0]) / trace : 0;
      if (!v.reliable && !last_step) continue; // not the answer, and a later step of this call replaces it
      // Directions of the neighbours on the tangent plane, sorted by a pseudo-angle (monotone in
      // the polar angle, no atan2), and the largest angle between successive ones.
      const Eigen::Vector3d u = eigen.eigenvectors().col(2).normalized(), w = n.cross(u);
      directions.clear();
      for (std::size_t j = 0; j < count; ++j) {
        const Eigen::Vector3d& e = offset[j];
        const double a = e.dot(u), b = e.dot(w), along = std::abs(e.dot(n));
        if (along > 0.8660254037844386 * c[j].distance) {
          v.off_sheet = (std::min)(v.off_sheet, c[j].distance);
          continue; // no direction on the plane
        }
        if (a == 0 && b == 0) continue;
        directions.push_back(internal::plane_direction(a, b));
      }
      v.gap = internal::largest_angle_gap(directions);
      v.closed = v.gap <= prm.max_angle_gap;
      if (v.closed && v.reliable) return v;
      last = v;
      if (count == c.size()) break; // no more candidates
    }
    // No step both closed and reliable: closed by the angles alone (a crease, a corner) counts as
    // closed; otherwise a border point, with its largest neighbourhood.
    return last;
  }

  // What is kept of a position's neighbourhood (floats: 40 bytes).
  struct Summary
  {
    float normal[3];
    float radius, standard_radius, spacing, gap, off_sheet, variation;
    std::uint8_t border, reliable;
  };
  // The neighbour lists of `block_size` consecutive positions in one array (no allocation per
  // point); blocks are the unit of parallel work, small enough to share a scan of 5,000 points
  // evenly between the threads.
  static constexpr std::size_t block_size = 256;
  struct Block
  {
    std::vector<std::uint32_t> first; // per position of the block, where its list starts; one more at the end
    std::vector<std::uint32_t> neighbors;
  };

  std::vector<std::uint32_t> position_of_; // input point -> distinct position
  std::vector<Summary> summary_;           // per position
  std::vector<Block> blocks_;
};


/*!
\ingroup PkgIntrinsicSimplificationRef

\brief Adaptive offset radii (paper section 3.3.3): each point's ball reaches `reach` times the
distance to its enhanced neighbourhood's farthest neighbour, and that neighbour's ball reaches as
far back (the distance is shared by both ends), so that the balls of a sparse part of the scan
overlap as those of a dense part do.

The radius `r_i` of point `i` is the largest of `min_radius`, `reach` times its own neighbourhood
radius and `reach` times the radii of the points whose farthest neighbour it is, then bounded by
`max_radius` and by half the distance to the nearest neighbour off its tangent plane (another
part of the surface; never below `min_radius`). Border points (`Enhanced_neighborhoods::is_border()`)
grow their balls only to their standard neighbourhood (`standard_radius()`), also when they are
another point's farthest neighbour, which
follows the border without reaching across it: a legitimate boundary, or a hole too large for the
neighbourhoods, stays open.

The paper's balls reach the farthest neighbour (`reach` = 1). The default, 0.75, leaves two balls
whose centres are `d` apart a lens `1.1 d` across (the band stays open to the front there, a grid
spacing being at most `0.6 d` where the balls grow: `intrinsic_simplify_point_set()` grows them
from 2.5 spacings), and keeps the band smaller and apart from other parts of the surface: on
CGAL's building scan, 11.4 nodes per input point against 13.0 at `reach` = 1 at 50 % kept, 2.5
against 2.8 at 2 % (the density report holds at both); on spheres whose density varies 1:30, the
same exact separation (1.0006 rho) at both.

\returns one radius per input point, in input order.
\pre `0 < reach`, `min_radius <= max_radius`
*/
template <class Kernel>
std::vector<double> adaptive_offset_radii(const Enhanced_neighborhoods<Kernel>& neighborhoods, double min_radius,
                                          double max_radius, double reach = 0.75)
{
  const std::size_t n = neighborhoods.size();
  std::vector<double> r(n, min_radius);
  for (std::size_t i = 0; i < n; ++i) {
    const auto nb = neighborhoods.neighbors(i);
    if (nb.empty()) continue;
    if (neighborhoods.is_border(i)) {
      r[i] = (std::max)(r[i], CGAL::to_double(neighborhoods.standard_radius(i)));
      continue;
    }
    const double d = reach * CGAL::to_double(neighborhoods.radius(i));
    r[i] = (std::max)(r[i], d);
    const std::size_t far = nb.back();
    if (!neighborhoods.is_border(far)) r[far] = (std::max)(r[far], d);
  }
  for (std::size_t i = 0; i < n; ++i) {
    const double apart = 0.5 * CGAL::to_double(neighborhoods.off_sheet_distance(i));
    r[i] = (std::max)(min_radius, (std::min)({r[i], max_radius, apart}));
  }
  return r;
}

} // namespace Intrinsic_simplification
} // namespace CGAL

#endif // CGAL_INTRINSIC_SIMPLIFICATION_ENHANCED_NEIGHBORHOODS_H

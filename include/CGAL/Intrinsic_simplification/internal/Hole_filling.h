// Copyright (c) 2026 The Intrinsic_simplification developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_INTRINSIC_SIMPLIFICATION_INTERNAL_HOLE_FILLING_H
#define CGAL_INTRINSIC_SIMPLIFICATION_INTERNAL_HOLE_FILLING_H

#include <CGAL/Intrinsic_simplification/Enhanced_neighborhoods.h>
#include <CGAL/Intrinsic_simplification/Jet_projection.h>
#include <CGAL/Intrinsic_simplification/internal/Angle_gap.h>
#include <CGAL/Intrinsic_simplification/internal/Distinct_positions.h>
#include <CGAL/Intrinsic_simplification/internal/Implicit_kd_tree_3.h>
#include <CGAL/Intrinsic_simplification/internal/parallel.h>

#include <boost/range/irange.hpp>

#include <Eigen/Dense>

#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

namespace CGAL {
namespace Intrinsic_simplification {
namespace internal {

// The empty disc of a hole point, in standard radii of its nearest input point (see below).
inline constexpr double empty_disc_factor = 1.25;

/*
Points on the surface across the holes the adaptive band bridges (paper section 3.3.3, its
figures 6 and 11), which the sampler then treats as input points: a resampled output covers the
hole as it covers the scan.

A band node is in a hole when the input point nearest to it (among those whose ball holds it) is
not a border point and is farther from it along that point's tangent plane than its standard
(8-nearest-neighbour) radius: no input point's own neighbourhood reaches it. Its `fit_neighbors`
nearest input points must surround it on their weighted support plane (no angle between
successive ones above `max_angle_gap`, as an enhanced neighbourhood; beyond the rim of a border
or of a scan they all lie on one side) and determine a quadratic jet fitted with the paper's
B-spline weights; the node is moved onto it when it is the grid node nearest to the point of the
jet (within half a spacing along every axis), and kept if no input point is within 1.25 times
its standard radius of the result: a random sampling has gaps wider than its neighbourhoods (the
largest empty disc among N uniform random points is about sqrt(ln N / 8) times the 8-neighbour
radius: 1.1 at 20,000 points, 1.3 at 10^6), and they are no holes. The rim of a true hole inflates
that radius (half its disc is empty), so the factor cannot grow much: on a sphere of 20,000
points with a hole of radius 4 s (test_resample), 1.5 fills no hole at 10 % kept; 1.25 fills it
and leaves no hole point in the gaps of the sampling at 10 % and 20 % (2 at 40 %, 16 at factor 1).
*/
template <class Kernel>
struct Hole_points
{
  std::vector<typename Kernel::Point_3> position;
  std::vector<typename Kernel::Vector_3> normal; // of the jet, its orientation arbitrary
  std::vector<std::size_t> nearest;               // the input point nearest to the node it came from
};

// `per_point` (one value per input point, or empty) extended to the hole points: each takes the
// value of its nearest input point, as a band node does.
template <class T, class Kernel>
std::vector<T> extended_to_hole_points(std::vector<T> per_point, const Hole_points<Kernel>& holes)
{
  if (per_point.empty()) return per_point;
  per_point.reserve(per_point.size() + holes.nearest.size());
  for (std::size_t k = 0; k < holes.nearest.size(); ++k) per_point.push_back(per_point[holes.nearest[k]]);
  return per_point;
}

template <class ConcurrencyTag, class Kernel, class Band, class Global, class PointMap>
Hole_points<Kernel> hole_points(const std::vector<std::unique_ptr<Band> >& bands, const Global& global,
                                const Enhanced_neighborhoods<Kernel>& neighborhoods, PointMap point_map,
                                std::size_t n, double max_angle_gap, int fit_neighbors = 24)
{
  typedef typename Kernel::Point_3 Point_3;
  typedef typename Kernel::Vector_3 Vector_3;
  const auto vec = [](const Point_3& p) {
    return Eigen::Vector3d(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  };

  // The nodes no input point's neighbourhood reaches, with the standard radius of their nearest point.
  struct Candidate
  {
    Eigen::Vector3d x;
    double reach, half_spacing; // of the node's nearest input point; of its band's grid
    std::size_t nearest;
  };
  std::vector<Candidate> candidates;
  for (std::size_t g = 0; g < bands.size(); ++g) {
    const Band& band = *bands[g];
    const double half_spacing = 0.5 * CGAL::to_double(band.spacing());
    std::vector<char> in_hole(band.number_of_nodes(), 0);
    for_each_index<ConcurrencyTag>(band.number_of_nodes(), [&](std::size_t node) {
      const std::size_t i = global(g, band.nearest_point(typename Band::Node(node)));
      if (neighborhoods.is_border(i)) return;
      const Eigen::Vector3d e = vec(band.position(typename Band::Node(node))) - vec(get(point_map, i));
      const Vector_3 normal = neighborhoods.normal(i);
      const double along = e.dot(Eigen::Vector3d(CGAL::to_double(normal.x()), CGAL::to_double(normal.y()),
                                                 CGAL::to_double(normal.z())));
      const double reach = CGAL::to_double(neighborhoods.standard_radius(i));
      in_hole[node] = e.squaredNorm() - along * along > reach * reach;
    });
    for (std::size_t node = 0; node < band.number_of_nodes(); ++node)
      if (in_hole[node]) {
        const std::size_t i = global(g, band.nearest_point(typename Band::Node(node)));
        candidates.push_back(Candidate{vec(band.position(typename Band::Node(node))),
                                       CGAL::to_double(neighborhoods.standard_radius(i)), half_spacing, i});
      }
  }
  Hole_points<Kernel> out;
  if (candidates.empty()) return out;

  // The jets across the holes, from the input points around each candidate node.
  Implicit_kd_tree_3 tree;
  const Distinct_positions positions = distinct_positions<ConcurrencyTag>(
      boost::irange<std::size_t>(0, n), point_map, Accept_every_point(), &tree);
  Jet_projection_parameters fit;
  fit.weighting = Jet_weighting::b_spline;
  struct Scratch
  {
    std::vector<std::uint32_t> index;
    std::vector<double> d2;
    std::vector<Eigen::Vector3d> p;
    std::vector<Plane_direction> directions;
  };
  Per_thread<Scratch> scratch;
  std::vector<char> kept(candidates.size(), 0);
  std::vector<Eigen::Vector3d> moved(candidates.size()), normal(candidates.size());
  for_each_index<ConcurrencyTag>(candidates.size(), [&](std::size_t c) {
    Scratch& sc = scratch.local();
    const Eigen::Vector3d& x = candidates[c].x;
    sc.index.resize(std::size_t(fit_neighbors));
    sc.d2.resize(std::size_t(fit_neighbors));
    const int found = tree.nearest(positions.position, {{x[0], x[1], x[2]}}, fit_neighbors, sc.index.data(), sc.d2.data());
    if (found < 6) return;
    sc.p.clear();
    for (int j = 0; j < found; ++j) {
      const auto& q = positions.position[sc.index[std::size_t(j)]];
      sc.p.emplace_back(q[0], q[1], q[2]);
    }
    const Jet_weights weights(fit, x, sc.p);
    const Support_plane plane = support_plane(x, sc.p, weights);
    sc.directions.clear();
    for (const auto& q : sc.p) {
      const Eigen::Vector3d e = q - plane.q;
      const double a = e.dot(plane.u), b = e.dot(plane.v);
      if (std::abs(e.dot(plane.n)) > 0.8660254037844386 * e.norm() || (a == 0 && b == 0)) continue; // off the plane
      sc.directions.push_back(plane_direction(a, b));
    }
    if (largest_angle_gap(sc.directions) > max_angle_gap) return; // not surrounded: beyond a rim
    const auto [y, n_y] = jet_on_plane(plane, sc.p, weights, 2);
    if ((y - x).cwiseAbs().maxCoeff() > candidates[c].half_spacing) return; // another node is nearer to the jet here
    const double reach = empty_disc_factor * candidates[c].reach;
    for (const auto& q : sc.p)
      if ((q - y).squaredNorm() <= reach * reach) return; // a gap of the sampling, not a hole
    kept[c] = 1;
    moved[c] = y;
    normal[c] = n_y;
  });
  for (std::size_t c = 0; c < candidates.size(); ++c)
    if (kept[c]) {
      out.position.emplace_back(moved[c][0], moved[c][1], moved[c][2]);
      out.normal.emplace_back(normal[c][0], normal[c][1], normal[c][2]);
      out.nearest.push_back(candidates[c].nearest);
    }
  return out;
}

} // namespace internal
} // namespace Intrinsic_simplification
} // namespace CGAL

#endif // CGAL_INTRINSIC_SIMPLIFICATION_INTERNAL_HOLE_FILLING_H

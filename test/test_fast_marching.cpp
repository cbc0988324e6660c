// Copyright (c) 2026 The Intrinsic_simplification developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The source-aware front propagation in the offset band against distances no one here computed:
// straight segments (Euclidean distances, exact up to single precision), bends around a fold
// (unrolled distances on a dihedral and a cylinder), great circles on a sphere; against itself
// (incremental vs multi-source, buckets vs heap, every heap), and against the speed's scaling.

#define BOOST_TEST_MODULE fast_marching
#include <boost/test/included/unit_test.hpp>

#include "analytic_surfaces.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Intrinsic_simplification/Fast_marching_3.h>
#include <CGAL/Intrinsic_simplification/Offset_band_grid_3.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <random>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
namespace IS = CGAL::Intrinsic_simplification;
typedef IS::Offset_band_grid_3<K> Band;
typedef IS::Fast_marching_3<Band> Fmm;

namespace {

double euclidean(const Point& a, const Point& b) { return std::sqrt(CGAL::to_double(CGAL::squared_distance(a, b))); }

// A rotation to a generic orientation, so that a planar band is not aligned with the grid.
Point tilt(const Point& p)
{
  const double a = 0.5, b = 0.3; // about x, then about y
  const double y = std::cos(a) * p.y() - std::sin(a) * p.z(), z1 = std::sin(a) * p.y() + std::cos(a) * p.z();
  return Point(std::cos(b) * p.x() + std::sin(b) * z1, y, -std::sin(b) * p.x() + std::cos(b) * z1);
}

std::vector<Point> tilted_plane(std::size_t n)
{
  std::vector<Point> pts;
  for (const Point& p : analytic::plane<Point>(n, 1.0)) pts.push_back(tilt(p));
  return pts;
}

// The band the simplification uses by default: spacing s (the average spacing), radius 2 s.
Band default_band(const std::vector<Point>& pts)
{
  return Band(pts, IS::default_offset_band_parameters(pts, CGAL::Identity_property_map<Point>(), 1.0, 2.0, 0));
}

std::size_t closest_to(const std::vector<Point>& pts, const Point& q)
{
  std::size_t best = 0;
  for (std::size_t i = 1; i < pts.size(); ++i)
    if (CGAL::squared_distance(pts[i], q) < CGAL::squared_distance(pts[best], q)) best = i;
  return best;
}

// Relative errors of the solver's distances at the input points against `reference`, over the
// points whose reference distance lies in [lo, hi].
struct Errors
{
  double max_over = 0, max_under = 0, mean = 0; // (t - ref) / ref: largest above, largest below, mean
  double min_over_euclidean = std::numeric_limits<double>::infinity(); // smallest t / |p - source|
  std::size_t count = 0;
};
Errors measure(const Band& band, const Fmm& fmm, const std::vector<Point>& pts, const Point& source,
               const std::function<double(const Point&)>& reference, double lo, double hi)
{
  Errors e;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const double g = reference(pts[i]);
    const double t = fmm.time_at(pts[i], band.home_node(i));
    const double d = euclidean(pts[i], source);
    if (d > 0) e.min_over_euclidean = std::min(e.min_over_euclidean, t / d);
    if (g < lo || g > hi) continue;
    const double rel = (t - g) / g;
    e.max_over = std::max(e.max_over, rel);
    e.max_under = std::max(e.max_under, -rel);
    e.mean += rel;
    ++e.count;
  }
  e.mean /= double(std::max<std::size_t>(1, e.count));
  return e;
}

} // namespace

// Wherever the straight segment from the source stays in the band (a plane patch, tilted against
// the grid), the distance is the Euclidean distance to the nearest source, up to single precision:
// several sources, inserted one by one, by sweep() and by propagate(). The band's cells are a
// staircase of its smooth boundary: a segment cutting a corner of it by more than half a spacing
// counts as leaving the band, and the path bends there, so nodes on the boundary (and, rarely,
// nodes in the shadow of a bump of it: measured 1 in 10,000 input points, by 0.17 %) may arrive
// later, by less than two spacings (measured 1.63). Never earlier than the straight segment.
struct Straight_errors
{
  double worst_point = 0, below = 0, worst_boundary = 0; // relative, relative, absolute / h
  std::size_t points_off = 0, interior_off = 0, points = 0, interior = 0;
};
template <class Nearest>
Straight_errors straight_errors(const Band& band, const Fmm& fmm, const std::vector<Point>& pts, const Nearest& nearest)
{
  Straight_errors e;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const double g = nearest(pts[i]);
    if (g == 0) continue;
    // From the anchors of the home node and its neighbours, as the sampler evaluates a point (a
    // point next to a bisector may be nearer to the source of the cell across).
    const Band::Node home = band.home_node(i);
    double t = fmm.time_at(pts[i], home);
    for (int d = 0; d < 6; ++d)
      if (band.neighbor(home, d) != Band::null_node()) t = std::min(t, fmm.time_at_from(pts[i], band.neighbor(home, d)));
    const double rel = std::abs(t - g) / g;
    e.worst_point = std::max(e.worst_point, rel);
    e.points_off += rel > 1e-6;
    ++e.points;
  }
  for (Band::Node n = 0; n < band.number_of_nodes(); ++n) {
    const double g = nearest(band.position(n)), rel = (fmm.time(n) - g) / std::max(g, 1e-300);
    e.below = std::max(e.below, -rel);
    if (band.is_on_boundary(n))
      e.worst_boundary = std::max(e.worst_boundary, (fmm.time(n) - g) / band.spacing());
    else {
      e.interior_off += std::abs(rel) > 1e-6;
      ++e.interior;
    }
  }
  return e;
}

BOOST_AUTO_TEST_CASE(straight_segments_give_euclidean_distances)
{
  const std::vector<Point> pts = tilted_plane(20000);
  const Band band = default_band(pts);
  const std::vector<std::size_t> sources = {0, 7001, 12345, 19999, 4242};
  for (bool by_sweep : {true, false}) {
    Fmm fmm(band);
    std::vector<Point> seeded;
    for (std::size_t k = 0; k < sources.size(); ++k) {
      fmm.add_source(pts[sources[k]], Fmm::Label(k));
      seeded.push_back(pts[sources[k]]);
      if (by_sweep) fmm.sweep(); else fmm.propagate();
      const Straight_errors e = straight_errors(band, fmm, pts, [&](const Point& p) {
        double d = std::numeric_limits<double>::infinity();
        for (const Point& s : seeded) d = std::min(d, euclidean(p, s));
        return d;
      });
      BOOST_TEST_MESSAGE((by_sweep ? "sweep" : "propagate") << ", " << k + 1 << " sources: input points off by more than 1e-6: "
                         << e.points_off << " of " << e.points << " (worst " << e.worst_point << "), interior nodes off: "
                         << e.interior_off << " of " << e.interior << ", boundary nodes late by at most " << e.worst_boundary
                         << " h, largest shortfall " << e.below << ", bends " << fmm.number_of_bends());
      BOOST_TEST(e.below <= 1e-6); // never shorter than the straight segment
      BOOST_TEST(e.points_off <= e.points / 2000);
      BOOST_TEST(e.worst_point <= 0.005);
      BOOST_TEST(e.interior_off <= e.interior / 100);
      BOOST_TEST(e.worst_boundary <= 2.0);
    }
  }
}

// Inside a convex band (a solid ball of points) every straight segment stays in.
BOOST_AUTO_TEST_CASE(convex_band_is_exact_inside)
{
  std::mt19937 random(5);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Point> pts;
  while (pts.size() < 30000) {
    const Point p(u(random), u(random), u(random));
    if (p.x() * p.x() + p.y() * p.y() + p.z() * p.z() <= 1) pts.push_back(p);
  }
  const Band band = default_band(pts);
  Fmm fmm(band);
  fmm.add_source(pts[0], 0);
  fmm.add_source(pts[1], 1);
  fmm.sweep();
  const Straight_errors e = straight_errors(band, fmm, pts, [&](const Point& p) { return std::min(euclidean(p, pts[0]), euclidean(p, pts[1])); });
  BOOST_TEST_MESSAGE("solid ball: interior nodes off by more than 1e-6: " << e.interior_off << " of " << e.interior
                     << ", boundary nodes late by at most " << e.worst_boundary << " h, input points off " << e.points_off
                     << " (worst " << e.worst_point << ")");
  BOOST_TEST(e.interior_off == 0u);
  BOOST_TEST(e.points_off == 0u);
  BOOST_TEST(e.below <= 1e-6);
  BOOST_TEST(e.worst_boundary <= 2.0);
}

// Around a fold the path bends: on two half-planes meeting at an angle (90 and 30 degrees), the
// distance to a point of the other face is the unfolded one; the solver's polyline is never
// shorter than the straight segment and within a few percent of the unfolded distance.
BOOST_AUTO_TEST_CASE(dihedral_bends_follow_the_unfolded_distance)
{
  for (double degrees : {90.0, 30.0}) {
    const double a = degrees * analytic::pi / 180;
    // Face 0: y = 0, x in [0, 1]; face 1: the same rotated by a about the z axis; z in [0, 1].
    std::mt19937 random(9);
    std::uniform_real_distribution<double> u(0, 1);
    std::vector<Point> pts;
    std::vector<int> face;
    for (int i = 0; i < 40000; ++i) {
      const double r = u(random), z = u(random);
      const int f = i % 2;
      pts.push_back(f == 0 ? Point(r, 0, z) : Point(r * std::cos(a), r * std::sin(a), z));
      face.push_back(f);
    }
    const Band band = default_band(pts);
    const Point source(0.5, 0, 0.5); // on face 0
    pts.push_back(source);
    face.push_back(0);
    const Band band_with_source = default_band(pts);
    Fmm fmm(band_with_source);
    fmm.add_source(source, 0);
    fmm.sweep();
    // Unfolded: face 1 rotated onto the extension of face 0 beyond the edge (x < 0).
    auto unfolded = [&](const Point& p) {
      const double r = std::sqrt(p.x() * p.x() + p.y() * p.y());
      return std::sqrt((0.5 + r) * (0.5 + r) + (p.z() - 0.5) * (p.z() - 0.5));
    };
    double worst_over = 0, worst_under = 0, min_over_euclidean = std::numeric_limits<double>::infinity();
    std::size_t count = 0;
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
      const double t = fmm.time_at(pts[i], band_with_source.home_node(i));
      min_over_euclidean = std::min(min_over_euclidean, t / std::max(1e-300, euclidean(pts[i], source)));
      const double r = std::sqrt(pts[i].x() * pts[i].x() + pts[i].y() * pts[i].y());
      if (face[i] != 1 || r < 0.1) continue; // away from the edge, where both faces' bands merge
      const double g = unfolded(pts[i]);
      worst_over = std::max(worst_over, (t - g) / g);
      worst_under = std::max(worst_under, (g - t) / g);
      ++count;
    }
    const double h = band_with_source.spacing();
    BOOST_TEST_MESSAGE(degrees << " degrees: " << count << " points on the far face, time / unfolded - 1 in [" << -worst_under
                       << ", " << worst_over << "], h = " << h << ", smallest time / Euclidean " << min_over_euclidean
                       << ", bends " << fmm.number_of_bends());
    BOOST_TEST(count > 10000u);
    BOOST_TEST(min_over_euclidean >= 1 - 1e-6);
    BOOST_TEST(worst_over <= 0.01);
    // Near the edge the bands of the two faces merge, within r / sin(a / 2) of it, and the path cuts
    // across: shorter by at most twice that, over unfolded distances of at least 0.6.
    BOOST_TEST(worst_under <= 2 * band_with_source.max_radius() / std::sin(a / 2) / 0.6);
    (void)band;
  }
}

// A cylinder unrolls to a plane: geodesics are straight there, curved in space; the band's
// distance cuts inside the curve by at most its thickness.
BOOST_AUTO_TEST_CASE(cylinder_and_sphere_geodesics)
{
  {
    const double R = 0.3;
    const std::vector<Point> pts = analytic::cylinder<Point>(60000, R, 2.0);
    const Band band = default_band(pts);
    const std::size_t source = closest_to(pts, Point(R, 0, 1.0));
    Fmm fmm(band);
    fmm.add_source(pts[source], 0);
    fmm.sweep();
    const Errors e = measure(band, fmm, pts, pts[source],
                             [&](const Point& p) { return analytic::cylinder_geodesic(p, pts[source], R); }, 0.1, 0.9);
    const double r = band.max_radius();
    BOOST_TEST_MESSAGE("cylinder R = " << R << ": time / geodesic - 1 in [" << -e.max_under << ", " << e.max_over
                       << "], mean " << e.mean << ", band radius / R " << r / R << ", smallest time / Euclidean " << e.min_over_euclidean);
    BOOST_TEST(e.count > 10000u);
    BOOST_TEST(e.min_over_euclidean >= 1 - 1e-6);
    // Segments from anchors on a curved wall may be sent around the staircase (bends): later by up
    // to 1.1 % measured. The inner wall of the band is at R - r, its cells reach sqrt(3) h / 2
    // deeper: shorter by at most that, relative to R.
    BOOST_TEST(e.max_over <= 0.02);
    BOOST_TEST(e.max_under <= (r + band.spacing()) / R);
  }
  {
    const std::vector<Point> pts = analytic::sphere<Point>(40000, 1.0);
    const Band band = default_band(pts);
    Fmm fmm(band);
    fmm.add_source(pts[0], 0);
    fmm.sweep();
    const Errors e = measure(band, fmm, pts, pts[0], [&](const Point& p) { return analytic::sphere_geodesic(p, pts[0], 1.0); },
                             0.05, 3.0);
    const double r = band.max_radius();
    BOOST_TEST_MESSAGE("sphere: time / great circle - 1 in [" << -e.max_under << ", " << e.max_over << "], mean " << e.mean
                       << ", band radius " << r << ", smallest time / chord " << e.min_over_euclidean);
    BOOST_TEST(e.min_over_euclidean >= 1 - 1e-6);
    BOOST_TEST(e.max_over <= 0.01);
    // As on the cylinder, and the polyline's segments between anchors on the inner wall dip below
    // it by up to a cell: shorter by at most r + 2 h (measured 5.8 % with r + 2 h = 6.4 %).
    BOOST_TEST(e.max_under <= r + 2 * band.spacing());
  }
}

BOOST_AUTO_TEST_CASE(no_leak_between_sheets_farther_apart_than_the_band)
{
  std::vector<Point> pts = analytic::plane<Point>(20000, 1.0, 0.0, 11);
  const std::size_t bottom = pts.size();
  const std::vector<Point> top = analytic::plane<Point>(20000, 1.0, 0.25, 12);
  pts.insert(pts.end(), top.begin(), top.end());
  IS::Offset_band_parameters prm;
  prm.spacing = 0.02;
  prm.radius = 0.08;
  const Band band(pts, prm);
  Fmm fmm(band);
  fmm.add_source(pts[0], 0);
  fmm.propagate();
  std::size_t reached_top = 0, unreached_bottom = 0;
  for (Band::Node n = 0; n < band.number_of_nodes(); ++n) {
    const bool on_top = band.nearest_point(n) >= bottom;
    if (on_top && fmm.time(n) != Fmm::infinity()) ++reached_top;
    if (!on_top && fmm.time(n) == Fmm::infinity()) ++unreached_bottom;
  }
  BOOST_TEST(reached_top == 0u);
  BOOST_TEST(unreached_bottom == 0u);
}

// Inserting sources one by one gives the multi-source result: the same times and labels up to
// ties at bisectors; a new source changes exactly its own Voronoi cell.
BOOST_AUTO_TEST_CASE(incremental_insertion_equals_multi_source_run)
{
  const std::vector<Point> pts = analytic::sphere<Point>(30000, 1.0);
  const Band band = default_band(pts);
  const std::vector<std::size_t> sources = {0, 5000, 10000, 15000, 20000, 25000, 29999, 123, 4567};
  for (bool by_sweep : {true, false}) {
    Fmm batch(band), incremental(band);
    for (std::size_t k = 0; k < sources.size(); ++k) batch.add_source(pts[sources[k]], Fmm::Label(k));
    if (by_sweep) batch.sweep(); else batch.propagate();
    for (std::size_t k = 0; k < sources.size(); ++k) {
      const std::vector<double> before = incremental.times();
      incremental.add_source(pts[sources[k]], Fmm::Label(k));
      if (by_sweep) incremental.sweep(); else incremental.propagate();
      std::size_t changed = 0, cell = 0;
      for (Band::Node n = 0; n < band.number_of_nodes(); ++n) {
        changed += incremental.time(n) < before[n];
        cell += incremental.label(n) == Fmm::Label(k);
      }
      BOOST_TEST(changed == cell);
    }
    double max_diff = 0;
    std::size_t label_diff = 0;
    for (Band::Node n = 0; n < band.number_of_nodes(); ++n) {
      max_diff = std::max(max_diff, std::abs(batch.time(n) - incremental.time(n)));
      label_diff += batch.label(n) != incremental.label(n);
    }
    BOOST_TEST_MESSAGE((by_sweep ? "sweep" : "propagate") << ": max |T_incremental - T_batch| = " << max_diff << " (h = "
                       << band.spacing() << "), label differences " << label_diff << " of " << band.number_of_nodes());
    BOOST_TEST(max_diff <= 0.5 * band.spacing());
    BOOST_TEST(label_diff <= band.number_of_nodes() / 200);
  }
}

// The bucketed sweep against the heap-ordered march: labels differ at ties only.
BOOST_AUTO_TEST_CASE(bucketed_sweep_equals_heap_order)
{
  const std::vector<Point> pts = analytic::sphere<Point>(30000, 1.0);
  const Band band = default_band(pts);
  for (std::size_t count : {1, 50}) {
    Fmm heap(band), buckets(band);
    for (std::size_t k = 0; k < count; ++k) {
      heap.add_source(pts[k * 599], Fmm::Label(k));
      buckets.add_source(pts[k * 599], Fmm::Label(k));
    }
    heap.propagate();
    buckets.sweep();
    double worst = 0, worst_absolute = 0;
    std::size_t label_diff = 0;
    for (Band::Node n = 0; n < band.number_of_nodes(); ++n) {
      worst = std::max(worst, std::abs(heap.time(n) - buckets.time(n)) / std::max(1e-300, heap.time(n)));
      worst_absolute = std::max(worst_absolute, std::abs(heap.time(n) - buckets.time(n)));
      label_diff += heap.label(n) != buckets.label(n);
    }
    BOOST_TEST_MESSAGE(count << " sources: largest relative time difference " << worst << ", label differences " << label_diff);
    // The order of the visits decides which of two equal candidates a node takes, and so where a
    // path bends along the staircase of the boundary: times differ there, by less than the two spacings
// a boundary node may arrive late (see straight_segments_give_euclidean_distances).
    BOOST_TEST(worst_absolute <= 2 * band.spacing());
    BOOST_TEST(label_diff <= band.number_of_nodes() / 200);
  }
}

BOOST_AUTO_TEST_CASE(speed_scales_arrival_times)
{
  const std::vector<Point> pts = analytic::plane<Point>(40000, 1.0, 0.5);
  IS::Offset_band_parameters prm;
  prm.spacing = 0.01;
  prm.radius = 0.04;
  Band band(pts, prm);
  const std::size_t source = closest_to(pts, Point(0.2, 0.5, 0.5));
  Fmm unit(band);
  unit.add_source(pts[source], 0);
  unit.propagate();
  // F = 2 everywhere doubles T.
  band.set_point_speeds(std::vector<float>(pts.size(), 2.0f));
  Fmm doubled(band);
  doubled.add_source(pts[source], 0);
  doubled.propagate();
  double worst = 0;
  for (Band::Node n = 0; n < band.number_of_nodes(); ++n)
    worst = std::max(worst, std::abs(doubled.time(n) - 2 * unit.time(n)) / std::max(1e-12, unit.time(n)));
  BOOST_TEST(worst < 1e-9);
  // A slow half (F = 2 for x > 0.5): along the line y = 0.5, T = 0.3 + 2 (x - 0.5) beyond the interface.
  std::vector<float> speed(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) speed[i] = pts[i].x() > 0.5 ? 2.0f : 1.0f;
  band.set_point_speeds(speed);
  Fmm slow(band);
  slow.add_source(pts[source], 0);
  slow.propagate();
  std::size_t checked = 0, bad = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const Point& p = pts[i];
    if (std::abs(p.y() - 0.5) > 0.01 || p.x() < 0.6 || p.x() > 0.95) continue;
    const double predicted = 0.3 + 2 * (p.x() - 0.5), t = slow.time_at(p, band.home_node(i));
    ++checked;
    if (std::abs(t - predicted) > 0.03 * predicted + 4 * prm.spacing) ++bad;
    BOOST_TEST(t > euclidean(p, pts[source]) + 0.5 * (p.x() - 0.5)); // clearly slower than the unit speed
  }
  BOOST_TEST(checked > 100u);
  BOOST_TEST(bad == 0u);
  BOOST_CHECK_THROW(band.set_point_speeds(std::vector<float>(pts.size(), 0.0f)), IS::Invalid_input);
  BOOST_CHECK_THROW(band.set_point_speeds(std::vector<float>(3, 1.0f)), IS::Invalid_input);
}

BOOST_AUTO_TEST_CASE(all_heaps_give_the_same_times)
{
  const std::vector<Point> pts = analytic::sphere<Point>(10000, 1.0);
  const Band band(pts, IS::default_offset_band_parameters(pts));
  auto run = [&](auto fmm) {
    fmm.add_source(pts[0], 0);
    fmm.add_source(pts[777], 1);
    fmm.propagate();
    return fmm.times();
  };
  const std::vector<double> ref = run(IS::Fast_marching_3<Band, IS::D_ary_heap_selector<4> >(band));
  BOOST_TEST((run(IS::Fast_marching_3<Band, IS::Pairing_heap_selector>(band)) == ref));
  BOOST_TEST((run(IS::Fast_marching_3<Band, IS::Fibonacci_heap_selector>(band)) == ref));
  BOOST_TEST((run(IS::Fast_marching_3<Band, IS::D_ary_heap_selector<2> >(band)) == ref));
  BOOST_TEST((run(IS::Fast_marching_3<Band, IS::Lazy_d_ary_heap_selector<4> >(band)) == ref));

  // Incremental insertions: every march starts from an empty narrow band again.
  auto run_incremental = [&](auto fmm) {
    for (std::size_t k = 0; k < 6; ++k) {
      fmm.add_source(pts[k * 1601], IS::Fast_marching_3<Band>::Label(k));
      fmm.propagate();
    }
    return fmm.times();
  };
  const std::vector<double> ref_incremental = run_incremental(IS::Fast_marching_3<Band, IS::D_ary_heap_selector<4> >(band));
  BOOST_TEST((run_incremental(IS::Fast_marching_3<Band, IS::Lazy_d_ary_heap_selector<4> >(band)) == ref_incremental));
}


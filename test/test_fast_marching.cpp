// Copyright (c) 2026 The Intrinsic_simplification developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Fast Marching in the offset band against surfaces with known geodesics (plane, sphere,
// cylinder), against itself (incremental vs multi-source), and against the Eikonal equation's
// scaling with the speed.

#define BOOST_TEST_MODULE fast_marching
#include <boost/test/included/unit_test.hpp>

#include "analytic_surfaces.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Intrinsic_simplification/Fast_marching_3.h>
#include <CGAL/tags.h>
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

// Arrival time at an arbitrary point of the band: trilinear interpolation of the node times.
double time_at(const Band& band, const Fmm& fmm, const Point& p)
{
  std::vector<std::pair<Band::Node, double> > w;
  band.interpolation_weights(p, std::back_inserter(w));
  double t = 0;
  for (const auto& nw : w) t += nw.second * fmm.time(nw.first);
  return t;
}

struct Errors
{
  double max_relative = 0, mean_relative = 0, mean_absolute = 0;
  std::size_t count = 0;
};

// Errors of T from `source` against `geodesic` at the points whose geodesic distance is at least `min_distance`.
Errors measure(const Band& band, IS::Fmm_order order, const std::vector<Point>& pts, std::size_t source,
               const std::function<double(const Point&, const Point&)>& geodesic, double min_distance,
               double max_distance = std::numeric_limits<double>::infinity())
{
  Fmm fmm(band, order);
  fmm.add_source(pts[source], 0);
  fmm.propagate();
  Errors e;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const double g = geodesic(pts[source], pts[i]);
    if (g < min_distance || g > max_distance) continue;
    const double err = std::abs(time_at(band, fmm, pts[i]) - g);
    e.max_relative = std::max(e.max_relative, err / g);
    e.mean_relative += err / g;
    e.mean_absolute += err;
    ++e.count;
  }
  e.mean_relative /= double(e.count);
  e.mean_absolute /= double(e.count);
  return e;
}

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

std::size_t closest_to(const std::vector<Point>& pts, const Point& q)
{
  std::size_t best = 0;
  for (std::size_t i = 1; i < pts.size(); ++i)
    if (CGAL::squared_distance(pts[i], q) < CGAL::squared_distance(pts[best], q)) best = i;
  return best;
}

} // namespace

BOOST_AUTO_TEST_CASE(plane_error_bound_and_convergence)
{
  const std::vector<Point> pts = tilted_plane(60000);
  // Source near the middle of the patch; distances up to 0.35 stay inside it.
  const std::size_t centre = closest_to(pts, tilt(Point(0.5, 0.5, 0)));
  const IS::Offset_band_parameters coarse = IS::default_offset_band_parameters(pts);
  // Convergence: halve h at the same radius (the band gets twice as many nodes thick). Halving both
  // does not converge: Memoli and Sapiro's bound needs h/r -> 0.
  IS::Offset_band_parameters fine = coarse;
  fine.spacing /= 2;
  const Band band_coarse(pts, coarse), band_fine(pts, fine);
  const auto geodesic = [](const Point& a, const Point& b) { return euclidean(a, b); };
  for (IS::Fmm_order order : {IS::Fmm_order::first, IS::Fmm_order::second}) {
    const Errors ec = measure(band_coarse, order, pts, centre, geodesic, 0.1, 0.35);
    const Errors ef = measure(band_fine, order, pts, centre, geodesic, 0.1, 0.35);
    BOOST_TEST_MESSAGE("plane order " << int(order) + 1 << ": h=" << coarse.spacing << " max " << ec.max_relative
                       << " mean " << ec.mean_relative << " | h=" << fine.spacing << " max " << ef.max_relative
                       << " mean " << ef.mean_relative);
    // Measured: first order 4.1% max, 2.1% mean at >= 29 h from the source; second order 0.7%, 0.26%.
    BOOST_TEST(ec.max_relative < (order == IS::Fmm_order::first ? 0.05 : 0.01));
    BOOST_TEST(ef.mean_absolute < 0.75 * ec.mean_absolute);
  }
}

BOOST_AUTO_TEST_CASE(sphere_great_circle_distances)
{
  const std::vector<Point> pts = analytic::sphere<Point>(200000, 1.0);
  const IS::Offset_band_parameters prm = IS::default_offset_band_parameters(pts);
  const Band band(pts, prm);
  const auto geodesic = [](const Point& a, const Point& b) { return analytic::sphere_geodesic(a, b, 1.0); };
  const Errors e1 = measure(band, IS::Fmm_order::first, pts, 0, geodesic, 0.2);
  const Errors e2 = measure(band, IS::Fmm_order::second, pts, 0, geodesic, 0.2);
  BOOST_TEST_MESSAGE("sphere h=" << prm.spacing << " r=" << prm.radius << " nodes=" << band.number_of_nodes()
                     << ": first order max " << e1.max_relative << " mean " << e1.mean_relative
                     << "; second order max " << e2.max_relative << " mean " << e2.mean_relative);
  BOOST_TEST(e1.count > 150000u);
  BOOST_TEST(e1.max_relative <= 0.03);
  BOOST_TEST(e1.mean_relative <= 0.015);
  BOOST_TEST(e2.max_relative <= 0.6 * e1.max_relative);
  BOOST_TEST(e2.mean_relative <= 0.015);
}

BOOST_AUTO_TEST_CASE(cylinder_geodesics_unroll_to_straight_lines)
{
  const double R = 1.0, H = 3.0;
  const std::vector<Point> pts = analytic::cylinder<Point>(150000, R, H);
  const std::size_t source = closest_to(pts, Point(R, 0, H / 2));
  const Band band(pts, IS::default_offset_band_parameters(pts));
  const auto geodesic = [R](const Point& a, const Point& b) { return analytic::cylinder_geodesic(a, b, R); };
  // Up to 1.4: the geodesics stay on the open cylinder (away from its ends at z = 0 and z = H).
  const Errors e1 = measure(band, IS::Fmm_order::first, pts, source, geodesic, 0.3, 1.4);
  const Errors e2 = measure(band, IS::Fmm_order::second, pts, source, geodesic, 0.3, 1.4);
  BOOST_TEST_MESSAGE("cylinder: first order max " << e1.max_relative << " mean " << e1.mean_relative
                     << "; second order max " << e2.max_relative << " mean " << e2.mean_relative);
  BOOST_TEST(e1.max_relative <= 0.03);
  BOOST_TEST(e2.max_relative <= 0.02);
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

BOOST_AUTO_TEST_CASE(incremental_insertion_equals_multi_source_run)
{
  const std::vector<Point> pts = analytic::sphere<Point>(30000, 1.0);
  const Band band(pts, IS::default_offset_band_parameters(pts));
  const std::vector<std::size_t> sources = {0, 5000, 10000, 15000, 20000, 25000, 29999, 123, 4567};
  // Each source marched by propagate() (heap order), by sweep() (buckets; it skips updates that
  // would repeat an earlier one, by stamps kept from sweep to sweep), or by sweeps alternately
  // sequential and parallel (whose lowerings share one stamp).
  enum Method { by_propagate, by_sweep, by_alternating_sweeps };
  for (auto [order, method] : {std::make_pair(IS::Fmm_order::first, by_propagate), std::make_pair(IS::Fmm_order::second, by_propagate),
                               std::make_pair(IS::Fmm_order::first, by_sweep), std::make_pair(IS::Fmm_order::first, by_alternating_sweeps)}) {
    Fmm batch(band, order), incremental(band, order);
    for (std::size_t k = 0; k < sources.size(); ++k) batch.add_source(pts[sources[k]], Fmm::Label(k));
    batch.propagate();
    std::size_t changed_total = 0;
    for (std::size_t k = 0; k < sources.size(); ++k) {
      const std::vector<double> before = incremental.times();
      incremental.add_source(pts[sources[k]], Fmm::Label(k));
      if (method == by_propagate)
        incremental.propagate();
      else if (method == by_sweep || k % 2 == 0)
        incremental.sweep();
      else
        incremental.sweep<CGAL::Parallel_tag>();
      std::size_t changed = 0;
      for (Band::Node n = 0; n < band.number_of_nodes(); ++n) changed += incremental.time(n) < before[n];
      // A new source changes exactly its own Voronoi cell.
      std::size_t cell = 0;
      for (Band::Node n = 0; n < band.number_of_nodes(); ++n) cell += incremental.label(n) == Fmm::Label(k);
      BOOST_TEST(changed == cell);
      changed_total += changed;
    }
    // Tolerance. A front only uses nodes of its own label, so a node next to a bisector may keep a
    // time computed while a neighbour still had its label: times agree within one spacing (mean
    // 0.5% of it), labels everywhere but at ties: nodes equidistant, within one spacing, from the two
    // sources, by the single-source distances.
    std::vector<std::vector<double> > single;
    for (std::size_t k = 0; k < sources.size(); ++k) {
      Fmm one(band, order);
      one.add_source(pts[sources[k]], 0);
      one.propagate();
      single.push_back(one.times());
    }
    double max_diff = 0, sum_diff = 0;
    std::size_t label_diff = 0, label_diff_off_bisector = 0;
    for (Band::Node n = 0; n < band.number_of_nodes(); ++n) {
      const double diff = std::abs(batch.time(n) - incremental.time(n));
      max_diff = std::max(max_diff, diff);
      sum_diff += diff;
      if (batch.label(n) == incremental.label(n)) continue;
      ++label_diff;
      // A tie: the node is (within one spacing) as far from the incremental label's source as from the batch one's.
      const bool on_bisector =
          std::abs(single[incremental.label(n)][n] - single[batch.label(n)][n]) <= band.spacing();
      label_diff_off_bisector += !on_bisector;
    }
    BOOST_TEST_MESSAGE("order " << int(order) + 1 << ", method " << int(method) << ": max |T_incremental - T_batch| = " << max_diff
                       << " (h = " << band.spacing() << "), mean " << sum_diff / double(band.number_of_nodes())
                       << ", label differences " << label_diff << " of " << band.number_of_nodes()
                       << ", nodes changed in all " << changed_total);
    BOOST_TEST(max_diff <= band.spacing());
    BOOST_TEST(sum_diff / double(band.number_of_nodes()) <= 5e-3 * band.spacing());
    BOOST_TEST(label_diff <= band.number_of_nodes() / 100);
    BOOST_TEST(label_diff_off_bisector == 0u);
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
    const double predicted = 0.3 + 2 * (p.x() - 0.5), t = time_at(band, slow, p);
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
  BOOST_TEST((run(IS::Fast_marching_3<Band, IS::Radix_heap_selector>(band)) == ref));

  // Incremental insertions: every march starts from an empty narrow band again.
  auto run_incremental = [&](auto fmm) {
    for (std::size_t k = 0; k < 6; ++k) {
      fmm.add_source(pts[k * 1601], IS::Fast_marching_3<Band>::Label(k));
      fmm.propagate();
    }
    return fmm.times();
  };
  const std::vector<double> ref_incremental = run_incremental(IS::Fast_marching_3<Band, IS::D_ary_heap_selector<4> >(band));
  BOOST_TEST((run_incremental(IS::Fast_marching_3<Band, IS::Radix_heap_selector>(band)) == ref_incremental));
}

// The bucketed sweep against the heap-ordered march: one source (no bisector: the same fixed
// point, up to float rounding), many sources (labels differ at ties only, times within the
// bisector tolerance of the incremental test), and seeds farther apart in time than the bucket
// ring (64 buckets of h/2), which wait in its overflow. Sequential and parallel (threads visit
// the nodes of a bucket concurrently: the order of ties varies, the tolerances do not).
BOOST_AUTO_TEST_CASE(bucketed_sweep_equals_heap_order)
{
  const std::vector<Point> pts = analytic::sphere<Point>(30000, 1.0);
  const Band band(pts, IS::default_offset_band_parameters(pts));
  const double h = band.spacing();
  auto compare = [&](const std::vector<std::size_t>& sources, double time_offset_step, double max_allowed,
                     std::size_t max_label_diff, bool parallel) {
    Fmm heap(band), bucketed(band);
    for (std::size_t k = 0; k < sources.size(); ++k)
      for (Fmm* f : {&heap, &bucketed}) {
        std::vector<std::pair<Band::Node, double> > around;
        band.nodes_around(pts[sources[k]], band.source_radius(), std::back_inserter(around));
        for (const auto& nd : around) f->seed(nd.first, nd.second + double(k) * time_offset_step, Fmm::Label(k));
      }
    heap.propagate();
    const std::size_t visits = parallel ? bucketed.sweep<CGAL::Parallel_tag>() : bucketed.sweep();
    double max_diff = 0;
    std::size_t label_diff = 0;
    for (Band::Node n = 0; n < band.number_of_nodes(); ++n) {
      BOOST_REQUIRE(std::isfinite(bucketed.time(n)));
      max_diff = std::max(max_diff, std::abs(heap.time(n) - bucketed.time(n)));
      label_diff += heap.label(n) != bucketed.label(n);
    }
    BOOST_TEST_MESSAGE((parallel ? "parallel, " : "") << sources.size() << " sources, offset " << time_offset_step << ": max |T_sweep - T_heap| = " << max_diff
                       << " (h = " << h << "), label differences " << label_diff << ", visits per node "
                       << double(visits) / double(band.number_of_nodes()));
    BOOST_TEST(max_diff <= max_allowed);
    BOOST_TEST(label_diff <= max_label_diff);
    BOOST_TEST(visits >= band.number_of_nodes());
    BOOST_TEST(visits <= 2 * band.number_of_nodes());
  };
  std::vector<std::size_t> many;
  for (std::size_t k = 0; k < 200; ++k) many.push_back(k * 149);
  for (bool parallel : {false, true}) {
    compare({0}, 0, 1e-5, 0, parallel);
    compare(many, 0, h, band.number_of_nodes() / 100, parallel);
    // Staggered seeds: source k starts 40 h after source k - 1 (the ring spans 32 h).
    compare({0, 7000, 14000, 21000}, 40 * h, h, band.number_of_nodes() / 100, parallel);
  }
}

// The sweep's skipped updates (stamps kept from sweep to sweep) lose nothing. From one source the
// fixed point is unique, so a sweep on a solver that already swept (after reset(), and again
// without it, from a seed of an existing label) must give exactly the heap order's times, also
// with a speed varying inside the source ball (where a seed's exact time can exceed what a
// neighbouring seed's update gives, so that a seed must not count as already updated), and with
// the stamps' clock wrapping around in the middle of a sweep. Then a
// parallel sweep from many sources (buckets large enough for the concurrent visits, whose
// lowerings share one stamp) followed by sequential insertions agrees with a batch run.
BOOST_AUTO_TEST_CASE(sweep_skips_only_updates_that_repeat)
{
  const std::vector<Point> pts = analytic::sphere<Point>(30000, 1.0);
  Band band(pts, IS::default_offset_band_parameters(pts));
  std::mt19937 random(7);
  std::vector<float> speed(pts.size());
  for (float& f : speed) f = std::uniform_real_distribution<float>(1.0f, 4.0f)(random);
  typedef IS::Fast_marching_3<Band, IS::Radix_heap_selector> Bucketed;
  // Largest |T_sweep - T_heap| / T_heap over the nodes.
  auto max_relative_difference = [&](const Bucketed& swept, const Fmm& heap) {
    double worst = 0;
    for (Band::Node n = 0; n < band.number_of_nodes(); ++n)
      worst = std::max(worst, std::abs(swept.time(n) - heap.time(n)) / std::max(1e-12, heap.time(n)));
    return worst;
  };
  for (bool varying : {false, true}) {
    band.set_point_speeds(varying ? speed : std::vector<float>());
    Bucketed reused(band);
    reused.add_source(pts[100], 0);
    reused.sweep();
    for (std::size_t source : {std::size_t(0), std::size_t(12345)}) {
      reused.reset();
      reused.add_source(pts[source], 0);
      if (source != 0) reused.advance_stamp_clock(100000); // the clock wraps during this sweep (all stamps cleared)
      reused.sweep();
      Fmm heap(band);
      heap.add_source(pts[source], 0);
      heap.propagate();
      const double worst = max_relative_difference(reused, heap);
      BOOST_TEST_MESSAGE((varying ? "varying" : "unit") << " speed, source " << source
                         << ": max relative |T_sweep - T_heap| after reset() " << worst);
      BOOST_TEST(worst <= 1e-5);
    }
    // A second source of the same label on the swept solver: the union of the two fronts.
    reused.add_source(pts[20000], 0);
    reused.sweep();
    Fmm heap(band);
    heap.add_source(pts[12345], 0);
    heap.add_source(pts[20000], 0);
    heap.propagate();
    const double worst = max_relative_difference(reused, heap);
    BOOST_TEST_MESSAGE((varying ? "varying" : "unit") << " speed, a second seed of label 0: max relative difference " << worst);
    BOOST_TEST(worst <= 1e-5);
  }
  band.set_point_speeds({});
  std::vector<std::size_t> sources;
  for (std::size_t k = 0; k < 300; ++k) sources.push_back(k * 97);
  Fmm batch(band);
  Bucketed mixed(band);
  for (std::size_t k = 0; k < sources.size(); ++k) {
    batch.add_source(pts[sources[k]], Fmm::Label(k));
    if (k < 290) mixed.add_source(pts[sources[k]], Fmm::Label(k));
  }
  batch.propagate();
  mixed.sweep<CGAL::Parallel_tag>();
  for (std::size_t k = 290; k < sources.size(); ++k) {
    mixed.add_source(pts[sources[k]], Fmm::Label(k));
    mixed.sweep();
  }
  double max_diff = 0;
  std::size_t label_diff = 0;
  for (Band::Node n = 0; n < band.number_of_nodes(); ++n) {
    max_diff = std::max(max_diff, std::abs(batch.time(n) - mixed.time(n)));
    label_diff += batch.label(n) != mixed.label(n);
  }
  BOOST_TEST_MESSAGE("300 sources, 290 by a parallel sweep then 10 by sequential ones: max |dT| " << max_diff
                     << " (h = " << band.spacing() << "), label differences " << label_diff);
  BOOST_TEST(max_diff <= band.spacing());
  BOOST_TEST(label_diff <= band.number_of_nodes() / 100);
}

// Buckets follow the speed (half a spacing times the smallest speed): a slow band is swept with
// as few visits as a unit-speed one, and a negative time is refused.
BOOST_AUTO_TEST_CASE(bucketed_sweep_follows_the_speed)
{
  const std::vector<Point> pts = analytic::sphere<Point>(10000, 1.0);
  Band band(pts, IS::default_offset_band_parameters(pts));
  band.set_point_speeds(std::vector<float>(pts.size(), 0.01f));
  Fmm heap(band), bucketed(band);
  heap.add_source(pts[0], 0);
  bucketed.add_source(pts[0], 0);
  heap.propagate();
  const std::size_t visits = bucketed.sweep();
  double max_rel = 0;
  for (Band::Node n = 0; n < band.number_of_nodes(); ++n)
    if (heap.time(n) > 0) max_rel = std::max(max_rel, std::abs(heap.time(n) - bucketed.time(n)) / heap.time(n));
  BOOST_TEST_MESSAGE("speed 0.01: visits per node " << double(visits) / double(band.number_of_nodes()) << ", max rel diff " << max_rel);
  BOOST_TEST(max_rel <= 1e-6);
  BOOST_TEST(visits <= 2 * band.number_of_nodes());
  BOOST_CHECK_THROW(bucketed.seed(0, -1.0, 0), IS::Invalid_input);
  BOOST_CHECK_THROW(bucketed.seed(0, std::numeric_limits<double>::quiet_NaN(), 0), IS::Invalid_input);
}

// The radix heap against std::priority_queue: monotone pushes (never below the last pop)
// interleaved with pops, duplicates included, and a restart after it runs empty.
// The order of a large sweep bucket: by blocks of 2^shift node indices, queue order kept within
// a block, nothing lost or added (duplicates included).
BOOST_AUTO_TEST_CASE(large_buckets_go_by_blocks_in_queue_order)
{
  std::mt19937 random(11);
  std::uniform_int_distribution<std::uint32_t> node(0, 99999);
  std::vector<std::uint32_t> nodes(20000);
  for (auto& n : nodes) n = node(random);
  nodes[5] = nodes[17]; // a duplicate
  const std::vector<std::uint32_t> queued = nodes;
  IS::internal::Block_order_scratch<std::uint32_t> scratch;
  IS::internal::order_by_block(nodes, 100000, 12, scratch);
  BOOST_REQUIRE_EQUAL(nodes.size(), queued.size());
  std::vector<std::uint32_t> a = nodes, b = queued;
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  BOOST_TEST((a == b));
  bool blocks_ascending = true;
  for (std::size_t i = 1; i < nodes.size(); ++i) blocks_ascending = blocks_ascending && (nodes[i - 1] >> 12) <= (nodes[i] >> 12);
  BOOST_TEST(blocks_ascending);
  // Within a block, the order of the queue.
  std::vector<std::uint32_t> expected;
  for (std::uint32_t block = 0; block <= (99999u >> 12); ++block)
    for (std::uint32_t n : queued)
      if ((n >> 12) == block) expected.push_back(n);
  BOOST_TEST((nodes == expected));
}

BOOST_AUTO_TEST_CASE(radix_heap_pops_in_key_order)
{
  struct Item { std::uint64_t key; };
  IS::Radix_heap_selector::heap<Item, void> heap;
  std::priority_queue<std::uint64_t, std::vector<std::uint64_t>, std::greater<std::uint64_t> > reference;
  std::mt19937_64 random(7);
  for (int round = 0; round < 2; ++round) {
    std::uint64_t last = 0;
    for (int step = 0; step < 20000; ++step) {
      if (reference.empty() || random() % 3 != 0) {
        const std::uint64_t key = last + (random() % 4 == 0 ? 0 : random() >> (24 + random() % 40));
        heap.push(Item{key});
        reference.push(key);
      } else {
        BOOST_REQUIRE(!heap.empty());
        BOOST_TEST(heap.top().key == reference.top());
        last = reference.top();
        heap.pop();
        reference.pop();
      }
      BOOST_TEST(heap.size() == reference.size());
    }
    while (!reference.empty()) {
      BOOST_TEST(heap.top().key == reference.top());
      heap.pop();
      reference.pop();
    }
    BOOST_TEST(heap.empty());
  }
}

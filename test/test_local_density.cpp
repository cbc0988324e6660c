// Copyright (c) 2026 The Intrinsic_simplification developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A locally varying density bound (the named parameter local_density_bound): on a plane patch of
// two halves of bound r and 2r, each half's separation and coverage hold against its own bound,
// measured here by brute force in Euclidean distance (the geodesic one on a plane); the samples
// per area follow 1 / rho^2; a constant bound is density_bound bit for bit; bad bounds are
// refused with the range untouched; and the local density check fails where it should.

#define BOOST_TEST_MODULE local_density
#include <boost/test/included/unit_test.hpp>

#include "analytic_surfaces.h"
#include "test_data.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Intrinsic_simplification/Density_guarantee_checker.h>
#include <CGAL/intrinsic_resample_point_set.h>
#include <CGAL/intrinsic_simplify_point_set.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <utility>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef K::Vector_3 Vector;
typedef std::pair<Point, double> Bounded_point; // a point and its local density bound
namespace IS = CGAL::Intrinsic_simplification;
namespace ISP = CGAL::Intrinsic_simplification::parameters;

namespace {

const CGAL::First_of_pair_property_map<Bounded_point> point_map;
const CGAL::Second_of_pair_property_map<Bounded_point> rho_map;

// The unit square of the plane z = 0, bound r for x < 1/2 and 2r for x >= 1/2.
constexpr double r = 0.03;
double half_rho(const Point& p) { return p.x() < 0.5 ? r : 2 * r; }

std::vector<Bounded_point> with_rho(const std::vector<Point>& points, double (*rho)(const Point&))
{
  std::vector<Bounded_point> out;
  for (const Point& p : points) out.emplace_back(p, rho(p));
  return out;
}

std::vector<Bounded_point> with_rho(const std::vector<Point>& points, double rho)
{
  std::vector<Bounded_point> out;
  for (const Point& p : points) out.emplace_back(p, rho);
  return out;
}

double distance(const Point& a, const Point& b) { return std::sqrt(CGAL::squared_distance(a, b)); }

// The samples of a local sampling of the two halves, with their insertion radii and report.
struct Two_halves
{
  std::vector<Bounded_point> points; // the kept ones first, in progressive order
  std::size_t kept = 0;
  std::vector<double> radii;
  IS::Density_report report;

  explicit Two_halves(unsigned int seed, std::size_t n = 60000)
    : points(with_rho(analytic::plane<Point>(n, 1.0, 0, seed), half_rho))
  {
    auto first_removed = CGAL::intrinsic_simplify_point_set<CGAL::Sequential_tag>(
        points, ISP::combine(ISP::local_density_bound(rho_map), ISP::insertion_radii(std::ref(radii)),
                             ISP::density_report(std::ref(report)),
                             CGAL::parameters::point_map(point_map).random_seed(seed)));
    kept = std::size_t(first_removed - points.begin());
  }
};

} // namespace

// Each half against its own bound, in exact (Euclidean) distance: a sample b inserted after a is
// at least rho(b) from it, so every pair at least min(rho(a), rho(b)) apart; every input point p
// within rho(p) of a sample; the ratios radius / rho(sample) never increase (the prefix property).
// The only allowance is the float rounding of the band's arrival times (1e-5 relative).
BOOST_AUTO_TEST_CASE(each_half_holds_its_own_bound)
{
  const double rounding = 1e-5;
  for (unsigned int seed : {1u, 2u}) {
    const Two_halves h(seed);
    BOOST_REQUIRE(h.kept > 10u);
    BOOST_REQUIRE(h.radii.size() == h.kept);
    // Separation against the later sample's bound, and against the smaller bound of each pair.
    double later_ratio = std::numeric_limits<double>::infinity(), pair_ratio = later_ratio;
    double within_small = later_ratio, within_large = later_ratio;
    for (std::size_t b = 1; b < h.kept; ++b)
      for (std::size_t a = 0; a < b; ++a) {
        const Point &pa = h.points[a].first, &pb = h.points[b].first;
        const double d = distance(pa, pb), ra = h.points[a].second, rb = h.points[b].second;
        later_ratio = (std::min)(later_ratio, d / rb);
        pair_ratio = (std::min)(pair_ratio, d / (std::min)(ra, rb));
        if (ra == r && rb == r) within_small = (std::min)(within_small, d / r);
        if (ra == 2 * r && rb == 2 * r) within_large = (std::min)(within_large, d / (2 * r));
      }
    // Coverage: every input point within its own bound of a sample.
    double cover_small = 0, cover_large = 0;
    for (const Bounded_point& p : h.points) {
      double nearest = std::numeric_limits<double>::infinity();
      for (std::size_t s = 0; s < h.kept; ++s) nearest = (std::min)(nearest, distance(p.first, h.points[s].first));
      double& worst = p.second == r ? cover_small : cover_large;
      worst = (std::max)(worst, nearest / p.second);
    }
    // The ratio order: radius / rho(sample) never increases (the first is infinite).
    std::size_t increases = 0;
    for (std::size_t i = 2; i < h.kept; ++i)
      increases += h.radii[i] / h.points[i].second > h.radii[i - 1] / h.points[i - 1].second;
    // The radii are the exact distances to the earlier samples.
    double radius_error = 0;
    for (std::size_t b = 1; b < h.kept; ++b) {
      double nearest = std::numeric_limits<double>::infinity();
      for (std::size_t a = 0; a < b; ++a) nearest = (std::min)(nearest, distance(h.points[a].first, h.points[b].first));
      radius_error = (std::max)(radius_error, std::abs(h.radii[b] - nearest) / nearest);
    }
    BOOST_TEST_MESSAGE("seed " << seed << ": " << h.kept << " samples; separation over the later bound "
                       << later_ratio << ", over the smaller " << pair_ratio << " (bound r half " << within_small
                       << ", 2r half " << within_large << "); coverage r half " << cover_small << ", 2r half "
                       << cover_large << "; radii relative error " << radius_error << "; ratio increases "
                       << increases << "; report " << h.report.to_json());
    BOOST_TEST(later_ratio >= 1 - rounding);
    BOOST_TEST(pair_ratio >= 1 - rounding);
    BOOST_TEST(within_small >= 1 - rounding);
    BOOST_TEST(within_large >= 1 - rounding);
    BOOST_TEST(cover_small <= 1 + rounding);
    BOOST_TEST(cover_large <= 1 + rounding);
    BOOST_TEST(increases == 0u);
    BOOST_TEST(radius_error <= rounding);
    // Each bound is reached, not just respected: a half sampled to the other's bound would give
    // coverage near 1/2 (2r half at r) or separation near 1/2 (r half at 2r).
    BOOST_TEST(cover_small > 0.8);
    BOOST_TEST(cover_large > 0.8);
    // The independent check agrees.
    BOOST_TEST(h.report.local);
    BOOST_TEST(h.report.ok(), h.report.failed_clauses());
    BOOST_TEST(h.report.local_rho_scale < 1); // the bound stopped the sampling
    BOOST_TEST(h.report.min_local_rho == r * h.report.local_rho_scale);
    BOOST_TEST(h.report.max_local_rho == 2 * r * h.report.local_rho_scale);
  }
}

// Samples per area go as 1 / rho^2: the half of bound r gets about 4 times the samples of the
// half of bound 2r, counted away from the square's border and from the line x = 1/2 (2 spacings of
// the 2r half). Measured: see the message. 4 is the limit of a continuous surface; the tolerance,
// 10 %, holds the spread of the seeds and refuses any other law (2 for a density linear in
// 1 / rho, 8 for its cube).
BOOST_AUTO_TEST_CASE(samples_per_area_go_as_the_inverse_square_of_rho)
{
  std::size_t small = 0, large = 0;
  for (unsigned int seed : {1u, 2u, 3u}) {
    const Two_halves h(seed);
    std::size_t s = 0, l = 0;
    for (std::size_t i = 0; i < h.kept; ++i) {
      const Point& p = h.points[i].first;
      if (p.y() < 4 * r || p.y() > 1 - 4 * r) continue;
      if (p.x() > 4 * r && p.x() < 0.5 - 4 * r) ++s;
      if (p.x() > 0.5 + 4 * r && p.x() < 1 - 4 * r) ++l;
    }
    BOOST_TEST_MESSAGE("seed " << seed << ": bound r / bound 2r samples per area " << s << " / " << l << " = "
                       << double(s) / double(l));
    small += s;
    large += l;
  }
  const double ratio = double(small) / double(large);
  BOOST_TEST_MESSAGE("bound r / bound 2r samples per area, 3 seeds: " << small << " / " << large << " = " << ratio);
  BOOST_TEST(ratio > 4 * 0.9);
  BOOST_TEST(ratio < 4 * 1.1);
}

// A constant local bound is density_bound, bit for bit: the same samples and radii, alone and
// with a size that stops first, and resampled (the holes' points taking their nearest point's
// bound).
BOOST_AUTO_TEST_CASE(a_constant_bound_is_density_bound)
{
  const std::vector<Point> sphere = analytic::sphere<Point>(20000, 1.0);
  for (const double rho : {0.1, 0.0731}) {
    for (const std::size_t size : {std::size_t(0), std::size_t(300)}) {
      std::vector<Bounded_point> local = with_rho(sphere, rho), global = local;
      std::vector<double> radii_local, radii_global;
      auto end_local = size == 0 ? CGAL::intrinsic_simplify_point_set<CGAL::Sequential_tag>(
                                       local, ISP::combine(ISP::local_density_bound(rho_map),
                                                           ISP::insertion_radii(std::ref(radii_local)),
                                                           CGAL::parameters::point_map(point_map)))
                                 : CGAL::intrinsic_simplify_point_set<CGAL::Sequential_tag>(
                                       local, ISP::combine(ISP::local_density_bound(rho_map),
                                                           ISP::insertion_radii(std::ref(radii_local)),
                                                           CGAL::parameters::point_map(point_map).number_of_output_points(size)));
      auto end_global = size == 0 ? CGAL::intrinsic_simplify_point_set<CGAL::Sequential_tag>(
                                        global, ISP::combine(ISP::density_bound(rho),
                                                             ISP::insertion_radii(std::ref(radii_global)),
                                                             CGAL::parameters::point_map(point_map)))
                                  : CGAL::intrinsic_simplify_point_set<CGAL::Sequential_tag>(
                                        global, ISP::combine(ISP::density_bound(rho),
                                                             ISP::insertion_radii(std::ref(radii_global)),
                                                             CGAL::parameters::point_map(point_map).number_of_output_points(size)));
      BOOST_TEST_MESSAGE("rho " << rho << ", size " << size << ": " << (end_local - local.begin()) << " samples");
      BOOST_TEST((end_local - local.begin()) == (end_global - global.begin()));
      BOOST_TEST((local == global));
      BOOST_TEST((radii_local == radii_global));
    }
    const std::vector<Bounded_point> input = with_rho(sphere, rho);
    std::vector<std::pair<Point, Vector> > out_local, out_global;
    CGAL::intrinsic_resample_point_set<CGAL::Sequential_tag>(
        input, std::back_inserter(out_local), ISP::local_density_bound(rho_map).point_map(point_map));
    CGAL::intrinsic_resample_point_set<CGAL::Sequential_tag>(
        input, std::back_inserter(out_global), ISP::density_bound(rho).point_map(point_map));
    BOOST_TEST(!out_local.empty());
    BOOST_TEST((out_local == out_global));
  }
}

// A size that stops first: the report checks every local bound times the largest ratio left,
// which is then above 1, and passes; the same report checked against either constant bound
// fails, the check needs the local one.
BOOST_AUTO_TEST_CASE(the_local_report_scales_with_the_ratio_left_and_needs_the_local_bound)
{
  std::vector<Bounded_point> points = with_rho(analytic::plane<Point>(60000, 1.0, 0, 5), half_rho);
  IS::Density_report report;
  auto end = CGAL::intrinsic_simplify_point_set<CGAL::Sequential_tag>(
      points, ISP::combine(ISP::local_density_bound(rho_map), ISP::density_report(std::ref(report)),
                           CGAL::parameters::point_map(point_map).number_of_output_points(300)));
  BOOST_REQUIRE((end - points.begin()) == 300);
  BOOST_TEST_MESSAGE("300 samples: " << report.to_json());
  BOOST_TEST(report.local_rho_scale > 1);
  BOOST_TEST(report.ok(), report.failed_clauses());

  // The full sampling to the bound, checked against r and 2r everywhere.
  const Two_halves h(5);
  std::vector<Point> input, samples;
  for (const Bounded_point& p : h.points) input.push_back(p.first);
  for (std::size_t i = 0; i < h.kept; ++i) samples.push_back(h.points[i].first);
  const IS::Neighbor_graph_density_checker<K> checker(input);
  const IS::Density_report at_r = checker(samples, r), at_2r = checker(samples, 2 * r);
  BOOST_TEST_MESSAGE("against r: " << at_r.failed_clauses() << "; against 2r: " << at_2r.failed_clauses());
  BOOST_TEST(at_r.separation_ok);
  BOOST_TEST(!at_r.coverage_ok); // the 2r half is covered at 2r only
  BOOST_TEST(!at_2r.separation_ok); // the r half is r apart only
}

// The local check fails where it should: samples moved closer than their bound, a region left
// uncovered; and passes on the sampling itself.
BOOST_AUTO_TEST_CASE(the_local_check_fails_where_it_should)
{
  const Two_halves h(7);
  std::vector<Point> input, samples;
  std::vector<double> point_rho, sample_rho;
  for (const Bounded_point& p : h.points) {
    input.push_back(p.first);
    point_rho.push_back(p.second);
  }
  for (std::size_t i = 0; i < h.kept; ++i) {
    samples.push_back(h.points[i].first);
    sample_rho.push_back(h.points[i].second);
  }
  const IS::Neighbor_graph_density_checker<K> checker(input);
  const IS::Density_report good = checker(samples, point_rho, sample_rho);
  BOOST_TEST_MESSAGE("the sampling: " << good.to_json());
  BOOST_TEST(good.ok(), good.failed_clauses());
  BOOST_TEST(good.min_separation_ratio >= 0.98);
  BOOST_TEST(good.coverage_ratio <= 1.0 + 0.05 + 2 * good.mean_edge_length / r);

  // In each half, a sample moved to 0.6 of its bound from another of the same half.
  for (const double x : {0.25, 0.75}) {
    std::size_t a = h.kept, b = h.kept;
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < h.kept; ++i) // the sample nearest to (x, 1/2), and its nearest
      if (distance(samples[i], Point(x, 0.5, 0)) < best) best = distance(samples[i], Point(x, 0.5, 0)), a = i;
    best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < h.kept; ++i)
      if (i != a && distance(samples[i], samples[a]) < best) best = distance(samples[i], samples[a]), b = i;
    const double rho = sample_rho[a];
    BOOST_REQUIRE(sample_rho[b] == rho);
    std::vector<Point> moved = samples;
    const Vector u = (samples[b] - samples[a]) / distance(samples[a], samples[b]);
    moved[b] = samples[a] + 0.6 * rho * u;
    const IS::Density_report bad = checker(moved, point_rho, sample_rho);
    BOOST_TEST_MESSAGE("a sample moved to 0.6 rho of another at x = " << x << ": " << bad.to_json());
    BOOST_TEST(!bad.separation_ok);
    BOOST_TEST(bad.min_separation_ratio < 0.61);
    BOOST_TEST(bad.min_close_pair_graph_ratio < 0.98);
  }

  // A band of the 2r half left without samples: x > 0.8.
  std::vector<Point> fewer;
  std::vector<double> fewer_rho;
  for (std::size_t i = 0; i < h.kept; ++i)
    if (samples[i].x() < 0.8) {
      fewer.push_back(samples[i]);
      fewer_rho.push_back(sample_rho[i]);
    }
  const IS::Density_report uncovered = checker(fewer, point_rho, fewer_rho);
  BOOST_TEST_MESSAGE("no sample beyond x = 0.8: " << uncovered.to_json());
  BOOST_TEST(!uncovered.coverage_ok);
  BOOST_TEST(uncovered.number_of_uncovered_points > 0u);
  BOOST_TEST(uncovered.coverage_ratio > 1.5);

  // The r half's bound halved: its points are up to twice their bound from a sample, and its
  // neighbours twice as far as allowed; the 2r half still passes alone.
  std::vector<double> halved = point_rho, halved_samples = sample_rho;
  for (double& v : halved) if (v == r) v = r / 2;
  for (double& v : halved_samples) if (v == r) v = r / 2;
  const IS::Density_report tight = checker(samples, halved, halved_samples);
  BOOST_TEST_MESSAGE("the r half checked at r / 2: " << tight.to_json());
  BOOST_TEST(!tight.coverage_ok);
  BOOST_TEST(!tight.neighbors_ok);
  BOOST_TEST(tight.separation_ok);

  // Sizes that do not match are refused.
  BOOST_CHECK_THROW(checker(samples, point_rho, std::vector<double>(samples.size() + 1, r)), std::invalid_argument);
}

// A bound of 0, -1, NaN or infinity: refused with the point's index and its value, the range
// untouched (in place and resampled); both bounds together refused.
BOOST_AUTO_TEST_CASE(bad_bounds_are_refused_and_the_range_left_intact)
{
  const double bad[] = {0.0, -1.0, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()};
  for (double v : bad) {
    std::vector<Bounded_point> points = with_rho(analytic::plane<Point>(3000, 1.0), 0.1);
    points[17].second = v;
    test_data::check_bad_value_refused(
        points, v, "local_density_bound",
        [](std::vector<Bounded_point>& pts) {
          CGAL::intrinsic_simplify_point_set<CGAL::Sequential_tag>(
              pts, ISP::local_density_bound(rho_map).point_map(point_map).number_of_output_points(100));
        },
        [](std::vector<Bounded_point>& pts, std::vector<std::pair<Point, Vector> >& out) {
          CGAL::intrinsic_resample_point_set<CGAL::Sequential_tag>(
              pts, std::back_inserter(out), ISP::local_density_bound(rho_map).point_map(point_map));
        });
  }

  std::vector<Bounded_point> points = with_rho(analytic::plane<Point>(3000, 1.0), 0.1);
  const std::vector<Bounded_point> copy = points;
  try {
    CGAL::intrinsic_simplify_point_set<CGAL::Sequential_tag>(
        points, ISP::combine(ISP::local_density_bound(rho_map), ISP::density_bound(0.1),
                             CGAL::parameters::point_map(point_map)));
    BOOST_ERROR("both bounds were not refused");
  } catch (const IS::Invalid_input& e) {
    const std::string what = e.what();
    BOOST_TEST_MESSAGE("refused: " << what);
    BOOST_TEST(what.find("density_bound and local_density_bound") != std::string::npos);
  }
  BOOST_TEST((points == copy));
}

// Copyright (c) 2026 The Intrinsic_simplification developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Per-point weights (the named parameter point_weights): samples crowd where weights are large
// as the weighted metric predicts, weights all one change nothing, bad weights are refused with
// the input untouched; the weighted density report holds where the guarantee does and fails where
// it does not.

#define BOOST_TEST_MODULE weights
#include <boost/test/included/unit_test.hpp>

#include "analytic_surfaces.h"
#include "test_data.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/intrinsic_resample_point_set.h>
#include <CGAL/intrinsic_simplify_point_set.h>
#include <CGAL/property_map.h>

#include <boost/property_map/function_property_map.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace IS = CGAL::Intrinsic_simplification;
namespace ISP = CGAL::Intrinsic_simplification::parameters;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef K::Vector_3 Vector;
typedef CGAL::Point_set_3<Point> Point_set;
typedef IS::Neighbor_graph_density_checker<K> Checker;
typedef std::pair<Point, double> Weighted_point;

namespace {

// A unit square of the plane z = 0, weight 1 for x < 1/2 and 2 for x >= 1/2.
double half_weight(const Point& p) { return p.x() < 0.5 ? 1.0 : 2.0; }

std::vector<Weighted_point> weighted(const std::vector<Point>& points, double (*weight)(const Point&))
{
  std::vector<Weighted_point> out;
  for (const Point& p : points) out.emplace_back(p, weight(p));
  return out;
}

double one(const Point&) { return 1.0; }

std::vector<Weighted_point> points_with(const std::vector<Point>& points, double weight)
{
  std::vector<Weighted_point> out;
  for (const Point& p : points) out.emplace_back(p, weight);
  return out;
}

double length(double ax, double ay, double bx, double by) { return std::hypot(bx - ax, by - ay); }

// The smallest of a convex function over [lo, hi], by ternary search.
template <class F>
double convex_min(const F& f, double lo, double hi)
{
  for (int i = 0; i < 100 && hi - lo > 1e-12; ++i) {
    const double a = lo + (hi - lo) / 3, b = hi - (hi - lo) / 3;
    if (f(a) < f(b)) hi = b; else lo = a;
  }
  return f(0.5 * (lo + hi));
}

// The exact distance of the metric of half_weight() on the plane z = 0: the shortest path is
// straight within a half, and crosses the line x = 1/2 where it refracts (the light half is never
// dearer, so a light-light path stays in it; a light-heavy path crosses once; a heavy-heavy path
// is straight or dips into the light half, crossing twice). Each refraction point minimises a
// convex function of its ordinate.
double weighted_distance(const Point& p, const Point& q)
{
  const double c = 0.5;
  const bool hp = half_weight(p) > 1, hq = half_weight(q) > 1;
  const double ax = p.x(), ay = p.y(), bx = q.x(), by = q.y();
  if (!hp && !hq) return length(ax, ay, bx, by);
  if (hp != hq) { // light a, heavy b
    const double lx = hp ? bx : ax, ly = hp ? by : ay, hx = hp ? ax : bx, hy = hp ? ay : by;
    return convex_min([&](double t) { return length(lx, ly, c, t) + 2 * length(c, t, hx, hy); },
                      (std::min)(ly, hy), (std::max)(ly, hy));
  }
  const double straight = 2 * length(ax, ay, bx, by);
  if (length(ax, ay, bx, by) + (ax - c) + (bx - c) >= straight) return straight; // a lower bound of any dip
  const double lo = (std::min)(ay, by), hi = (std::max)(ay, by);
  const double dip = convex_min(
      [&](double t1) {
        return convex_min([&](double t2) { return 2 * length(ax, ay, c, t1) + std::abs(t2 - t1) + 2 * length(c, t2, bx, by); },
                          lo, hi);
      },
      lo, hi);
  return (std::min)(straight, dip);
}

} // namespace

// With weight w, distances are w times Euclidean ones: a sample's weighted disc of radius rho is
// a Euclidean disc of radius rho / w, so a weight 2 region gets 4 times the samples per area of a
// weight 1 region.
BOOST_AUTO_TEST_CASE(samples_crowd_as_the_square_of_the_weight)
{
  // Three planes and seeds, 60,000 points to 1,000 each; the counts summed over them.
  std::size_t light = 0, heavy = 0, misplaced = 0;
  for (unsigned int seed : {1u, 2u, 3u}) {
    Point_set ps;
    for (const Point& p : analytic::plane<Point>(60000, 1.0, 0, seed)) ps.insert(p);
    auto weight = ps.add_property_map<float>("weight", 1.f).first;
    for (auto i : ps) weight[i] = float(half_weight(ps.point(i)));
    std::vector<double> radii;
    auto first_removed = CGAL::intrinsic_simplify_point_set<CGAL::Sequential_tag>(
        ps, ISP::combine(ISP::point_weights(weight), ISP::insertion_radii(std::ref(radii)),
                         CGAL::parameters::point_map(ps.point_map()).number_of_output_points(1000).random_seed(seed)));
    BOOST_REQUIRE(std::size_t(std::distance(ps.begin(), first_removed)) == 1000u);
    // Counted away from the square's border and from the line where the weight changes (2.5
    // final spacings of the weight 1 side, 5 of the weight 2 side), whose samples follow them.
    std::size_t l = 0, h = 0;
    for (auto it = ps.begin(); it != first_removed; ++it) {
      const Point& p = ps.point(*it);
      misplaced += weight[*it] != float(half_weight(p)); // the property follows its point
      if (p.y() < 0.1 || p.y() > 0.9) continue;
      if (p.x() > 0.1 && p.x() < 0.4) ++l;
      if (p.x() > 0.6 && p.x() < 0.9) ++h;
    }
    BOOST_TEST_MESSAGE("seed " << seed << ": weight 2 / weight 1 samples per area " << h << " / " << l << " = "
                       << double(h) / double(l) << ", final weighted radius " << radii.back());
    light += l;
    heavy += h;
  }
  const double ratio = double(heavy) / double(light);
  BOOST_TEST_MESSAGE("weight 2 / weight 1 samples per area, 3 seeds: " << heavy << " / " << light << " = " << ratio);
  BOOST_TEST(misplaced == 0u);
  // Measured 3.89 (3.80, 3.90, 3.96 per seed). 4 is the limit of a continuous surface: coverage
  // is owed to input points only, and the weight 2 side holds 4 times fewer of them per weighted
  // area, so it needs a little less than 4 times the samples (3.72 at 2,000 samples, 4.02 at
  // 1,000 from 240,000 points). The 10 % tolerance holds that bias and the seeds' spread (3.80
  // to 3.96 one by one), and refuses any other law (2 for a density linear in the
  // weight, 16 for its fourth power).
  BOOST_TEST(ratio > 4 * 0.9);
  BOOST_TEST(ratio < 4 * 1.1);
}

// The guarantee in the weighted metric, against its exact distances (which share nothing with the
// band): samples at least rho apart, every input point within rho of a sample, rho the last
// insertion radius.
BOOST_AUTO_TEST_CASE(guarantee_holds_in_the_exact_weighted_metric)
{
  std::vector<Weighted_point> points = weighted(analytic::plane<Point>(60000, 1.0), half_weight);
  std::vector<double> radii;
  const double h = 0.006; // about the default (1.5 average spacings), given to state the tolerance
  auto first_removed = CGAL::intrinsic_simplify_point_set<CGAL::Sequential_tag>(
      points, ISP::combine(ISP::point_weights(CGAL::Second_of_pair_property_map<Weighted_point>()),
                           ISP::insertion_radii(std::ref(radii)), ISP::grid_spacing(h),
                           CGAL::parameters::point_map(CGAL::First_of_pair_property_map<Weighted_point>())
                               .number_of_output_points(1000)));
  const std::size_t m = std::size_t(first_removed - points.begin());
  BOOST_REQUIRE(m == 1000u);
  const double rho = radii.back();
  // Weighted lengths are at least Euclidean ones (w >= 1): only pairs closer than rho matter.
  double separation = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < m; ++i)
    for (std::size_t j = i + 1; j < m; ++j)
      if (CGAL::squared_distance(points[i].first, points[j].first) < rho * rho)
        separation = (std::min)(separation, weighted_distance(points[i].first, points[j].first));
  double coverage = 0, coverage_away = 0; // over all points; over those farther than rho from the jump
  for (std::size_t k = 0; k < points.size(); k += 7) {
    double nearest = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < m; ++i)
      if (CGAL::squared_distance(points[k].first, points[i].first) < 1.2 * 1.2 * rho * rho)
        nearest = (std::min)(nearest, weighted_distance(points[k].first, points[i].first));
    coverage = (std::max)(coverage, nearest);
    if (std::abs(points[k].first.x() - 0.5) > rho) coverage_away = (std::max)(coverage_away, nearest);
  }

  BOOST_TEST_MESSAGE("weighted metric, rho " << rho << ": separation " << separation / rho << " rho, coverage "
                     << coverage / rho << " rho, " << (coverage - rho) / h << " grid spacings over rho; farther than rho "
                     << "from the jump " << coverage_away / rho << " rho");
  // 2 % of rho: the band's distances where the weight is constant (chord against arc, floats; the
  // unweighted tests' tolerance). Measured: separation 1.00 rho, coverage 0.997 rho away from the jump.
  BOOST_TEST(separation >= rho * 0.98);
  BOOST_TEST(coverage_away <= rho * 1.02);
  // Next to the jump, a node takes the weight of its nearest point and a point is evaluated at
  // its home node's weight: the band moves the line x = 1/2 by up to about a grid spacing, which
  // a path crossing it pays (2 - 1) h less or more. Measured: coverage 1.027 rho, 0.17 h over rho
  // (on the default grid, 1.09 rho at a point 0.9 average spacings from the line).
  BOOST_TEST(coverage <= rho * 1.02 + (2 - 1) * h);
}

// Parts too far apart for one grid get bands of their own (members of groups): each keeps its
// own points' weights; and Parallel_tag gives the same result.
BOOST_AUTO_TEST_CASE(weights_follow_their_points_into_separate_bands)
{
  std::vector<Weighted_point> points = weighted(analytic::plane<Point>(20000, 1.0, 0, 5), one);
  for (const Point& p : analytic::plane<Point>(20000, 1.0, 0, 6)) points.emplace_back(Point(p.x() + 1e5, p.y(), 0), 2.0);
  const CGAL::First_of_pair_property_map<Weighted_point> point_map;
  const CGAL::Second_of_pair_property_map<Weighted_point> weight_map;
  std::size_t nodes = 0;
  std::vector<Weighted_point> sequential = points, parallel = points;
  auto first_removed = CGAL::intrinsic_simplify_point_set<CGAL::Sequential_tag>(
      sequential, ISP::combine(ISP::point_weights(weight_map), ISP::number_of_band_nodes(std::ref(nodes)),
                               CGAL::parameters::point_map(point_map).number_of_output_points(2000)));
  // Counted away from the borders (3 final spacings of the weight 1 square).
  std::size_t light = 0, heavy = 0;
  for (auto it = sequential.begin(); it != first_removed; ++it) {
    const double x = it->first.x() - (it->second > 1 ? 1e5 : 0), y = it->first.y();
    if (x > 0.15 && x < 0.85 && y > 0.15 && y < 0.85) (it->second > 1 ? heavy : light) += 1;
  }
  BOOST_TEST_MESSAGE("two far parts, weights 1 and 2: " << heavy << " / " << light << " samples inside");
  BOOST_TEST(nodes > 0u);
  // Measured 3.85; the tolerance of samples_crowd_as_the_square_of_the_weight, for its reasons.
  BOOST_TEST(double(heavy) / double(light) > 4 * 0.9);
  BOOST_TEST(double(heavy) / double(light) < 4 * 1.1);
#ifdef CGAL_LINKED_WITH_TBB
  CGAL::intrinsic_simplify_point_set<CGAL::Parallel_tag>(
      parallel, ISP::point_weights(weight_map).point_map(point_map).number_of_output_points(2000));
  BOOST_TEST((parallel == sequential));
#endif
}

// Weights all one: the metric of no weights, the same samples and radii bit for bit, in place,
// copied and resampled.
BOOST_AUTO_TEST_CASE(weights_all_one_change_nothing)
{
  const std::vector<Point> points = analytic::sphere<Point>(20000, 1.0);
  std::vector<Weighted_point> with = weighted(points, one), without = with;
  const CGAL::First_of_pair_property_map<Weighted_point> point_map;
  const CGAL::Second_of_pair_property_map<Weighted_point> weight_map;
  std::vector<double> radii_with, radii_without;
  CGAL::intrinsic_simplify_point_set<CGAL::Sequential_tag>(
      with, ISP::combine(ISP::point_weights(weight_map), ISP::insertion_radii(std::ref(radii_with)),
                         CGAL::parameters::point_map(point_map).number_of_output_points(500)));
  CGAL::intrinsic_simplify_point_set<CGAL::Sequential_tag>(
      without, ISP::combine(ISP::insertion_radii(std::ref(radii_without)),
                            CGAL::parameters::point_map(point_map).number_of_output_points(500)));
  BOOST_TEST((with == without));
  BOOST_TEST((radii_with == radii_without));
  // Weights all 2, 2^99 or 2^-99 (the ends of the accepted range): the same samples, every length
  // scaled by the power of two exactly (no overflow nor underflow of the float times).
  for (const double c : {2.0, std::ldexp(1.0, 99), std::ldexp(1.0, -99)}) {
    std::vector<Weighted_point> scaled = points_with(points, c);
    std::vector<double> radii_scaled;
    CGAL::intrinsic_simplify_point_set<CGAL::Sequential_tag>(
        scaled, ISP::combine(ISP::point_weights(weight_map), ISP::insertion_radii(std::ref(radii_scaled)),
                             CGAL::parameters::point_map(point_map).number_of_output_points(500)));
    BOOST_TEST(std::equal(scaled.begin(), scaled.end(), without.begin(),
                          [](const Weighted_point& a, const Weighted_point& b) { return a.first == b.first; }));
    BOOST_REQUIRE(radii_scaled.size() == radii_without.size());
    std::size_t not_scaled = 0;
    for (std::size_t i = 0; i < radii_scaled.size(); ++i) not_scaled += !(radii_scaled[i] == c * radii_without[i]);
    BOOST_TEST(not_scaled == 0u, "weight " << c << ": " << not_scaled << " radii not scaled exactly");
  }

  // Resampled (the holes' points weighing as their nearest input point).
  const std::vector<Weighted_point> input = weighted(points, one);
  std::vector<std::pair<Point, Vector> > out_with, out_without;
  CGAL::intrinsic_resample_point_set<CGAL::Sequential_tag>(
      input, std::back_inserter(out_with),
      ISP::point_weights(weight_map).point_map(point_map).number_of_output_points(300));
  CGAL::intrinsic_resample_point_set<CGAL::Sequential_tag>(
      input, std::back_inserter(out_without), CGAL::parameters::point_map(point_map).number_of_output_points(300));
  BOOST_TEST(out_with.size() == 300u);
  BOOST_TEST((out_with == out_without));
}

// A weight 0, -1, NaN or inf: refused with the point's index and its value, the input untouched;
// a density report with weights and a local bound is refused, and so are the checker's bad weights.
BOOST_AUTO_TEST_CASE(bad_weights_are_refused_and_the_input_left_intact)
{
  const CGAL::First_of_pair_property_map<Weighted_point> point_map;
  const CGAL::Second_of_pair_property_map<Weighted_point> weight_map;
  const double bad[] = {0.0, -1.0, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                        1e-300, 1e300, 3e38, 0.9e-30, 1.1e30};
  for (double w : bad) {
    std::vector<Weighted_point> points = weighted(analytic::plane<Point>(3000, 1.0), one);
    points[17].second = w;
    test_data::check_bad_value_refused(
        points, w, "point_weights",
        [&](std::vector<Weighted_point>& pts) {
          CGAL::intrinsic_simplify_point_set<CGAL::Sequential_tag>(
              pts, ISP::point_weights(weight_map).point_map(point_map).number_of_output_points(100));
        },
        [&](std::vector<Weighted_point>& pts, std::vector<std::pair<Point, Vector> >& out) {
          CGAL::intrinsic_resample_point_set<CGAL::Sequential_tag>(
              pts, std::back_inserter(out),
              ISP::point_weights(weight_map).point_map(point_map).number_of_output_points(100));
        });
  }

  // A density report with weights and a local bound: the weighted check has no local mode.
  std::vector<Weighted_point> points = weighted(analytic::plane<Point>(3000, 1.0), half_weight);
  const std::vector<Weighted_point> copy = points;
  IS::Density_report report;
  const auto rho_map = boost::make_function_property_map<Weighted_point, double>(
      [](const Weighted_point&) { return 0.05; });
  try {
    CGAL::intrinsic_simplify_point_set<CGAL::Sequential_tag>(
        points, ISP::combine(ISP::point_weights(weight_map), ISP::density_report(std::ref(report)),
                             ISP::local_density_bound(rho_map), CGAL::parameters::point_map(point_map)));
    BOOST_ERROR("a density report with weights and a local bound was not refused");
  } catch (const IS::Invalid_input& e) {
    const std::string what = e.what();
    BOOST_TEST_MESSAGE("refused: " << what);
    BOOST_TEST(what.find("density_report") != std::string::npos);
    BOOST_TEST(what.find("local_density_bound") != std::string::npos);
    BOOST_TEST(what.find("point_weights") != std::string::npos);
  }
  BOOST_TEST((points == copy));

  // The checker's own: a weight per point, each in [1e-30, 1e30]; no local bound once weighted.
  std::vector<Point> in;
  for (const Weighted_point& p : copy) in.push_back(p.first);
  Checker checker(in);
  BOOST_CHECK_THROW(checker.set_point_weights(std::vector<double>(in.size() - 1, 1.0)), std::invalid_argument);
  std::vector<double> w(in.size(), 1.0);
  w[5] = 0;
  BOOST_CHECK_THROW(checker.set_point_weights(w), std::invalid_argument);
  w[5] = 1;
  BOOST_CHECK_THROW(checker.set_point_weights(w, -1.0), std::invalid_argument);
  BOOST_TEST(!checker.weighted());
  checker.set_point_weights(w);
  BOOST_TEST(checker.weighted());
  const std::vector<Point> samples(in.begin(), in.begin() + 10);
  BOOST_CHECK_THROW(checker(samples, std::vector<double>(in.size(), 0.1), std::vector<double>(10, 0.1)),
                    std::invalid_argument);
}

namespace {

std::vector<Point> first_points(const std::vector<Weighted_point>& points, std::size_t m)
{
  std::vector<Point> out;
  for (std::size_t i = 0; i < m; ++i) out.push_back(points[i].first);
  return out;
}

} // namespace

// The weighted report of the two-half plane holds. The unweighted check of the same samples fails
// separation (weight 2 samples are rho / 2 apart in Euclidean distance) and passes coverage, as the
// manual says. Samples moved closer than rho in the weighted metric fail separation, a region
// left uncovered in the weighted metric fails coverage (where the unweighted check passes).
BOOST_AUTO_TEST_CASE(weighted_report_holds_and_fails_where_it_should)
{
  std::vector<Weighted_point> points = weighted(analytic::plane<Point>(60000, 1.0, 0, 7), half_weight);
  const std::vector<Weighted_point> input = points;
  IS::Density_report report;
  auto first_removed = CGAL::intrinsic_simplify_point_set<CGAL::Sequential_tag>(
      points, ISP::combine(ISP::point_weights(CGAL::Second_of_pair_property_map<Weighted_point>()),
                           ISP::density_report(std::ref(report)),
                           CGAL::parameters::point_map(CGAL::First_of_pair_property_map<Weighted_point>())
                               .number_of_output_points(500)));
  const std::size_t m = std::size_t(first_removed - points.begin());
  const double rho = report.rho, l = report.mean_edge_length;
  BOOST_TEST_MESSAGE("weighted report: " << report.to_json());
  BOOST_TEST_MESSAGE("rho " << rho / l << " l; coverage " << report.coverage_radius / rho << " rho, "
                     << (report.coverage_radius - rho) / (l * report.max_weight) << " w_max l over rho; neighbours "
                     << report.max_neighbor_distance / rho << " rho, "
                     << (report.max_neighbor_distance - 2 * rho) / (l * report.max_weight) << " w_max l over 2 rho");
  BOOST_TEST(report.weighted);
  BOOST_TEST(report.min_weight == 1.0);
  BOOST_TEST(report.max_weight == 2.0);
  BOOST_TEST(report.ok(), "failed: " << report.failed_clauses());

  // The checker alone, on the input: unweighted, then weighted.
  std::vector<Point> in;
  std::vector<double> w;
  for (const Weighted_point& p : input) {
    in.push_back(p.first);
    w.push_back(p.second);
  }
  Checker checker(in);
  std::vector<Point> samples = first_points(points, m);
  const IS::Density_report plain = checker(samples, rho);
  BOOST_TEST_MESSAGE("unweighted: min separation " << plain.min_separation / rho << " rho, close pairs "
                     << plain.number_of_close_pairs << ", coverage " << plain.coverage_radius / rho << " rho");
  BOOST_TEST(!plain.separation_ok);
  BOOST_TEST(plain.coverage_ok);
  checker.set_point_weights(w);
  const IS::Density_report again = checker(samples, rho);
  BOOST_TEST(again.ok(), "failed: " << again.failed_clauses());

  // A sample of the weight 2 side, away from the line and the border, gets a partner 0.3 rho away
  // in Euclidean distance: 0.6 rho in the weighted metric, which the bound tells exactly (every
  // weight within reach is 2) and the graph finds below rho.
  std::size_t a = m;
  for (std::size_t i = 0; i < m && a == m; ++i)
    if (samples[i].x() > 0.7 && samples[i].x() < 0.8 && samples[i].y() > 0.4 && samples[i].y() < 0.6) a = i;
  BOOST_REQUIRE(a < m);
  std::size_t partner = 0;
  for (std::size_t k = 1; k < in.size(); ++k)
    if (std::abs(std::sqrt(CGAL::squared_distance(in[k], samples[a])) - 0.3 * rho) <
        std::abs(std::sqrt(CGAL::squared_distance(in[partner], samples[a])) - 0.3 * rho))
      partner = k;
  const double e = std::sqrt(CGAL::squared_distance(in[partner], samples[a]));
  std::vector<Point> crowded = samples;
  crowded.push_back(in[partner]);
  const IS::Density_report close = checker(crowded, rho);
  BOOST_TEST_MESSAGE("a partner " << e / rho << " rho away (Euclidean): lower bound " << close.min_separation_lower_bound / rho
                     << " rho, along the graph " << close.min_close_pair_graph_distance / rho << " rho, "
                     << close.number_of_close_pairs << " close pairs");
  BOOST_TEST(!close.separation_proven);
  BOOST_TEST(!close.separation_ok);
  BOOST_TEST(close.number_of_close_pairs >= 1u);
  BOOST_TEST(close.number_of_close_pairs > again.number_of_close_pairs);
  BOOST_TEST(close.min_separation_lower_bound <= 2 * e * (1 + 1e-12)); // a lower bound of the pair's 2 e
  BOOST_TEST(close.min_close_pair_graph_distance >= 2 * e * (1 - 1e-6)); // the graph is never below the plane's metric
  BOOST_TEST(close.min_close_pair_graph_distance < rho - close.tolerance);

  // The samples within 0.8 rho (Euclidean) of that sample removed: 1.6 rho in the weighted metric,
  // beyond rho and the coverage tolerance; within rho in Euclidean distance.
  std::vector<Point> holed;
  for (const Point& q : samples)
    if (CGAL::squared_distance(q, samples[a]) >= 0.64 * rho * rho) holed.push_back(q);
  const IS::Density_report uncovered = checker(holed, rho);
  BOOST_TEST_MESSAGE("a hole: coverage " << uncovered.coverage_radius / rho << " rho, tolerance "
                     << uncovered.coverage_tolerance / rho << " rho");
  BOOST_TEST(!uncovered.coverage_ok);
  BOOST_TEST(uncovered.coverage_radius >= 1.6 * rho * (1 - 1e-6));
  checker.set_point_weights({});
  BOOST_TEST(checker(holed, rho).coverage_ok);
}

// A curvature-sensitive sampling of a spheroid: the report is checked with the weights the
// sampling used (1 to 1 + S) and holds. At S = 1 the estimate's noise from point to point leaves
// the closest pair 1.009 rho apart along the graph (0.88 rho at S = 3: manual, "Weights").
BOOST_AUTO_TEST_CASE(weighted_report_holds_on_a_curvature_sensitive_spheroid)
{
  std::vector<Point> points;
  for (const Point& p : analytic::sphere<Point>(30000, 1.0, 9)) points.emplace_back(p.x(), p.y(), 2 * p.z());
  IS::Density_report report;
  std::vector<Point> out;
  CGAL::intrinsic_simplify_point_set<CGAL::Sequential_tag>(
      points, std::back_inserter(out),
      ISP::combine(ISP::curvature_sensitivity(1.0), ISP::density_report(std::ref(report)),
                   CGAL::parameters::number_of_output_points(1000)));
  const double rho = report.rho, l = report.mean_edge_length;
  BOOST_TEST_MESSAGE("curvature-sensitive spheroid: " << report.to_json());
  BOOST_TEST_MESSAGE("rho " << rho / l << " l; coverage " << report.coverage_radius / rho << " rho, "
                     << (report.coverage_radius - rho) / (l * report.max_weight) << " w_max l over rho; neighbours "
                     << (report.max_neighbor_distance - 2 * rho) / (l * report.max_weight) << " w_max l over 2 rho");
  BOOST_TEST(report.weighted);
  BOOST_TEST(report.min_weight >= 1.0);
  BOOST_TEST(report.max_weight == 2.0, boost::test_tools::tolerance(1e-6));
  BOOST_TEST(report.ok(), "failed: " << report.failed_clauses());
}

// Weights all one: the weighted report's values are the unweighted report's, bit for bit.
BOOST_AUTO_TEST_CASE(weighted_report_with_weights_all_one_is_the_unweighted_one)
{
  const std::vector<Weighted_point> points = weighted(analytic::sphere<Point>(20000, 1.0), one);
  const CGAL::First_of_pair_property_map<Weighted_point> point_map;
  const CGAL::Second_of_pair_property_map<Weighted_point> weight_map;
  IS::Density_report with, without;
  std::vector<Weighted_point> a = points, b = points;
  CGAL::intrinsic_simplify_point_set<CGAL::Sequential_tag>(
      a, ISP::combine(ISP::point_weights(weight_map), ISP::density_report(std::ref(with)),
                      CGAL::parameters::point_map(point_map).number_of_output_points(500)));
  CGAL::intrinsic_simplify_point_set<CGAL::Sequential_tag>(
      b, ISP::combine(ISP::density_report(std::ref(without)),
                      CGAL::parameters::point_map(point_map).number_of_output_points(500)));
  BOOST_TEST(with.weighted);
  BOOST_TEST(!without.weighted);
  BOOST_TEST(with.min_weight == 1.0);
  BOOST_TEST(with.max_weight == 1.0);
  BOOST_TEST(with.rho == without.rho);
  BOOST_TEST(with.tolerance == without.tolerance);
  BOOST_TEST(with.coverage_tolerance == without.coverage_tolerance);
  BOOST_TEST(with.neighbor_tolerance == without.neighbor_tolerance);
  BOOST_TEST(with.min_separation == without.min_separation);
  BOOST_TEST(with.number_of_close_pairs == without.number_of_close_pairs);
  BOOST_TEST((with.min_close_pair_graph_distance == without.min_close_pair_graph_distance ||
              (std::isnan(with.min_close_pair_graph_distance) && std::isnan(without.min_close_pair_graph_distance))));
  BOOST_TEST(with.number_of_separation_visits == without.number_of_separation_visits);
  BOOST_TEST(with.coverage_radius == without.coverage_radius);
  BOOST_TEST(with.farthest_point == without.farthest_point);
  BOOST_TEST(with.number_of_neighbor_pairs == without.number_of_neighbor_pairs);
  BOOST_TEST(with.max_neighbor_distance == without.max_neighbor_distance);
  BOOST_TEST(with.min_neighbor_distance == without.min_neighbor_distance);
  BOOST_TEST(with.separation_proven == without.separation_proven);
  BOOST_TEST(with.ok() == without.ok());
  BOOST_TEST(with.ok());
  // The bound is the Euclidean distance itself with weights one.
  BOOST_TEST(with.min_separation_lower_bound >= with.min_separation);
  // The JSON tells the weighted one: the unweighted one's fields, then its own.
  const std::string json = with.to_json(), plain = without.to_json();
  BOOST_TEST(json.find("\"weighted\": true") != std::string::npos);
  BOOST_TEST(plain.find("weighted") == std::string::npos);
  BOOST_TEST(json.compare(0, plain.size() - 1, plain, 0, plain.size() - 1) == 0);
}

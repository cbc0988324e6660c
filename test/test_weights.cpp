// Copyright (c) 2026 The Intrinsic_simplification developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Per-point weights (the named parameter point_weights): samples crowd where weights are large
// as the weighted metric predicts, weights all one change nothing, bad weights are refused with
// the input untouched.

#define BOOST_TEST_MODULE weights
#include <boost/test/included/unit_test.hpp>

#include "analytic_surfaces.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/intrinsic_resample_point_set.h>
#include <CGAL/intrinsic_simplify_point_set.h>
#include <CGAL/property_map.h>

#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <utility>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef K::Vector_3 Vector;
typedef CGAL::Point_set_3<Point> Point_set;
typedef std::pair<Point, double> Weighted_point;
namespace IS = CGAL::Intrinsic_simplification;
namespace ISP = CGAL::Intrinsic_simplification::parameters;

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
// and the density report, which checks unweighted distances, is refused with weights.
BOOST_AUTO_TEST_CASE(bad_weights_are_refused_and_the_input_left_intact)
{
  const CGAL::First_of_pair_property_map<Weighted_point> point_map;
  const CGAL::Second_of_pair_property_map<Weighted_point> weight_map;
  const double bad[] = {0.0, -1.0, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                        1e-300, 1e300};
  for (double w : bad) {
    std::vector<Weighted_point> points = weighted(analytic::plane<Point>(3000, 1.0), one);
    points[17].second = w;
    const std::vector<Weighted_point> copy = points;
    const auto same = [&] {
      for (std::size_t i = 0; i < points.size(); ++i)
        if (!(points[i].first == copy[i].first) ||
            !(points[i].second == copy[i].second || (std::isnan(points[i].second) && std::isnan(copy[i].second))))
          return false;
      return true;
    };
    try {
      CGAL::intrinsic_simplify_point_set<CGAL::Sequential_tag>(
          points, ISP::point_weights(weight_map).point_map(point_map).number_of_output_points(100));
      BOOST_ERROR("weight " << w << " was not refused");
    } catch (const IS::Invalid_input& e) {
      const std::string what = e.what();
      BOOST_TEST_MESSAGE("refused: " << what);
      BOOST_TEST(what.find("intrinsic_simplify_point_set()") != std::string::npos);
      BOOST_TEST(what.find("point_weights") != std::string::npos);
      BOOST_TEST(what.find("point 17 is " + IS::internal::number(w)) != std::string::npos);
      BOOST_TEST(what.find("> 0") != std::string::npos);
    }
    BOOST_TEST(same());
    std::vector<std::pair<Point, Vector> > out;
    BOOST_CHECK_THROW(CGAL::intrinsic_resample_point_set<CGAL::Sequential_tag>(
                          points, std::back_inserter(out),
                          ISP::point_weights(weight_map).point_map(point_map).number_of_output_points(100)),
                      IS::Invalid_input);
    BOOST_TEST(out.empty());
    BOOST_TEST(same());
  }

  std::vector<Weighted_point> points = weighted(analytic::plane<Point>(3000, 1.0), half_weight);
  const std::vector<Weighted_point> copy = points;
  IS::Density_report report;
  try {
    CGAL::intrinsic_simplify_point_set<CGAL::Sequential_tag>(
        points, ISP::combine(ISP::point_weights(weight_map), ISP::density_report(std::ref(report)),
                             CGAL::parameters::point_map(point_map).number_of_output_points(100)));
    BOOST_ERROR("a density report with weights was not refused");
  } catch (const IS::Invalid_input& e) {
    const std::string what = e.what();
    BOOST_TEST_MESSAGE("refused: " << what);
    BOOST_TEST(what.find("density_report") != std::string::npos);
    BOOST_TEST(what.find("point_weights") != std::string::npos);
  }
  BOOST_TEST((points == copy));
}

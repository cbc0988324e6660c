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
  Point_set ps;
  for (const Point& p : analytic::plane<Point>(60000, 1.0)) ps.insert(p);
  auto weight = ps.add_property_map<float>("weight", 1.f).first;
  for (auto i : ps) weight[i] = float(half_weight(ps.point(i)));

  std::vector<double> radii;
  auto first_removed = CGAL::intrinsic_simplify_point_set<CGAL::Sequential_tag>(
      ps, ISP::combine(ISP::point_weights(weight), ISP::insertion_radii(std::ref(radii)),
                       CGAL::parameters::point_map(ps.point_map()).number_of_output_points(2000)));
  BOOST_REQUIRE(std::size_t(std::distance(ps.begin(), first_removed)) == 2000u);
  // Counted away from the square's border and from the line where the weight changes (2.5 and 5
  // times the final spacing of the weight 1 side), whose samples follow the border.
  std::size_t light = 0, heavy = 0, misplaced = 0;
  for (auto it = ps.begin(); it != first_removed; ++it) {
    const Point& p = ps.point(*it);
    misplaced += weight[*it] != float(half_weight(p)); // properties follow the points
    if (p.y() < 0.1 || p.y() > 0.9) continue;
    if (p.x() > 0.1 && p.x() < 0.4) ++light;
    if (p.x() > 0.6 && p.x() < 0.9) ++heavy;
  }
  const double ratio = double(heavy) / double(light);
  BOOST_TEST_MESSAGE("weight 2 / weight 1 samples per area: " << heavy << " / " << light << " = " << ratio
                     << ", final weighted radius " << radii.back());
  BOOST_TEST(misplaced == 0u);
  // Tolerance 10 %: a region of the weight 1 side holds about 220 samples, whose count varies by
  // a few percent with the seed and the packing's phase against the region's edges (measured
  // ratio: see the message above).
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

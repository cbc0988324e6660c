// Copyright (c) 2026 The Intrinsic_simplification developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Farthest_point_sampler_3 on a coarse grid (cells of about two nodes across, the default band
// at 10 % kept and less): insertion radii and point distances against exact great-circle
// distances, and the exact count at high retention.

#define BOOST_TEST_MODULE farthest_point_sampler
#include <boost/test/included/unit_test.hpp>

#include "analytic_surfaces.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Intrinsic_simplification/Farthest_point_sampler_3.h>
#include <CGAL/Intrinsic_simplification/Offset_band_grid_3.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_3.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
namespace IS = CGAL::Intrinsic_simplification;
typedef IS::Offset_band_grid_3<K> Band;
typedef IS::Farthest_point_sampler_3<Band> Sampler;

namespace {

// A unit sphere's points and its band with grid spacing `h` and radius `r` in average spacings.
struct Sphere_band
{
  std::vector<Point> pts;
  double s;
  Band band;
  Sphere_band(std::size_t n, double h, double r)
    : pts(analytic::sphere<Point>(n, 1.0)),
      s(IS::default_offset_band_parameters(pts, CGAL::Identity_property_map<Point>(), 1.0, 2.0, 0).spacing),
      band(pts, [&] {
        IS::Offset_band_parameters prm;
        prm.spacing = h * s;
        prm.radius = r * s;
        return prm;
      }())
  {}
};

} // namespace

// 40k points to 4000 (10 %) on the default band there (spacing 1.5 s, radius 2.5 s): rho is about
// two grid spacings, so a point's nearest sample often labels no node next to the point's home
// node. Each insertion radius must still be the sample's distance to the earlier ones. In exact
// great-circle distance the sample is never nearer than its radius (an overestimated radius puts
// it too close to another: evaluating points from their home node and its neighbours only gave
// 0.73 of it), and no farther than the arc over the radius's chord once the radius is small
// enough for chords to stay in the band (relative rho^2 / 24).
BOOST_AUTO_TEST_CASE(insertion_radii_are_exact_when_cells_are_two_nodes_across)
{
  Sphere_band sb(40000, 1.5, 2.5);
  Sampler sampler(sb.band, [&](std::size_t i) { return sb.pts[i]; }, 7);
  sampler.insert_while([&] { return sampler.samples().size() < 4000; });
  BOOST_REQUIRE_EQUAL(sampler.samples().size(), 4000u);
  const double rho = sampler.farthest_distance();
  BOOST_TEST_MESSAGE("rho " << rho << " = " << rho / sb.band.spacing() << " grid spacings");
  BOOST_TEST(rho < 2.5 * sb.band.spacing()); // the case this test is about

  // On a sphere the geodesic grows with the chord: the nearest sample in Euclidean distance is
  // the nearest one.
  auto great_circle = [](double chord2) { return 2 * std::asin((std::min)(1.0, std::sqrt(chord2) / 2)); };
  std::vector<Point> samples;
  double lowest = std::numeric_limits<double>::infinity(), highest = 0;
  for (const auto& smp : sampler.samples()) {
    const Point p = sb.pts[smp.point];
    if (!samples.empty()) {
      double chord2 = std::numeric_limits<double>::infinity();
      for (const Point& q : samples) chord2 = (std::min)(chord2, CGAL::squared_distance(p, q));
      const double ratio = great_circle(chord2) / smp.insertion_radius;
      lowest = (std::min)(lowest, ratio);
      if (smp.insertion_radius <= 3 * rho) highest = (std::max)(highest, ratio); // longer: bent paths, chords
    }
    samples.push_back(p);
  }
  BOOST_TEST_MESSAGE("exact distance / insertion radius: at least " << lowest << ", at most " << highest
                     << " once the radius is below 3 rho");
  BOOST_TEST(lowest >= 0.9999);
  BOOST_TEST(highest <= 1.001);

  // Every input point's distance and cell: those of its nearest sample in exact distance.
  typedef CGAL::Search_traits_3<K> Traits;
  typedef CGAL::Orthogonal_k_neighbor_search<Traits> Search;
  Search::Tree tree(samples.begin(), samples.end());
  std::size_t wrong_cells = 0;
  double worst = 0;
  for (std::size_t i = 0; i < sb.pts.size(); ++i) {
    Search search(tree, sb.pts[i], 2);
    auto it = search.begin();
    const Point nearest = it->first;
    const double exact = great_circle(it->second);
    const double second = great_circle((++it)->second);
    worst = (std::max)(worst, std::abs(sampler.distance(i) - exact) / rho);
    if (samples[sampler.cell(i)] != nearest && second - exact > 1e-3 * rho) ++wrong_cells; // not a tie
  }
  BOOST_TEST_MESSAGE("largest point distance error " << worst << " rho, cells of other samples " << wrong_cells);
  BOOST_TEST(worst <= 1e-3);
  BOOST_TEST(wrong_cells == 0u);
}

// Half of 20k points on a grid of 1.5 average spacings: rho is under one grid spacing, a new
// sample's home node may stay nearer to an older sample, and the sample must still be at distance
// 0 of itself: every requested sample is given, each at a distinct point.
BOOST_AUTO_TEST_CASE(every_requested_sample_on_a_coarse_grid)
{
  Sphere_band sb(20000, 1.5, 2.5);
  Sampler sampler(sb.band, [&](std::size_t i) { return sb.pts[i]; }, 3);
  sampler.insert_while([&] { return sampler.samples().size() < 10000; });
  BOOST_TEST(sampler.samples().size() == 10000u);
  std::vector<std::size_t> points;
  for (const auto& smp : sampler.samples()) {
    points.push_back(smp.point);
    BOOST_TEST(sampler.distance(smp.point) == 0.0);
  }
  std::sort(points.begin(), points.end());
  BOOST_TEST((std::adjacent_find(points.begin(), points.end()) == points.end())); // distinct
  for (std::size_t k = 1; k < sampler.samples().size(); ++k)
    BOOST_TEST_REQUIRE(sampler.samples()[k].insertion_radius <= sampler.samples()[k - 1].insertion_radius);
}

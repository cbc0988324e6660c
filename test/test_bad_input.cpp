// Copyright (c) 2026 The Intrinsic_simplification developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// intrinsic_simplify_point_set() under bad and hostile input: every finite input gives the
// number of points asked (or all distinct positions) with a report that holds, or a refusal that
// names what to change; the caller's points are never modified; outputs after an interruption
// describe what was kept. (The command-line tool's corpus: test/bad_input/bad_input.py.)

#define BOOST_TEST_MODULE bad_input
#include <boost/test/included/unit_test.hpp>

#include "analytic_surfaces.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/intrinsic_simplify_point_set.h>
#include <CGAL/Intrinsic_simplification/Density_guarantee_checker.h>
#include <CGAL/Intrinsic_simplification/Offset_band_grid_3.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
namespace IS = CGAL::Intrinsic_simplification;
namespace ISP = CGAL::Intrinsic_simplification::parameters;

namespace {

struct Result
{
  std::vector<Point> out;
  std::vector<double> radii;
  std::vector<std::size_t> cells;
  IS::Density_report report;
};

// The default simplification of `pts` to `m` points with every output; checks that `pts` is left as it was.
Result simplify(const std::vector<Point>& pts, std::size_t m)
{
  const std::vector<Point> copy = pts;
  Result r;
  CGAL::intrinsic_simplify_point_set<CGAL::Sequential_tag>(
      pts, std::back_inserter(r.out),
      ISP::combine(ISP::insertion_radii(std::ref(r.radii)), ISP::voronoi_cells(std::ref(r.cells)),
                   ISP::density_report(std::ref(r.report)), CGAL::parameters::number_of_output_points(m)));
  BOOST_TEST((pts == copy));
  return r;
}

std::vector<Point> transformed(std::vector<Point> pts, double scale, double offset)
{
  for (Point& p : pts) p = Point(p.x() * scale + offset, p.y() * scale + offset, p.z() * scale + offset);
  return pts;
}

// The message of the exception `call` throws, which must be of type E ("" if none is thrown).
template <class E, class Call>
std::string refusal(Call call)
{
  try {
    call();
  } catch (const E& e) {
    BOOST_TEST_MESSAGE("refused: " << e.what());
    return e.what();
  }
  BOOST_ERROR("not refused");
  return "";
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

} // namespace

// One point 1000 radii away inflated the mean spacing 4.6 times: the grid became too coarse for
// the output's spacing and the report failed separation. The outlier is a component of its own,
// sampled first among the unsampled ones; the sphere's result is as without it.
BOOST_AUTO_TEST_CASE(outliers_do_not_coarsen_the_band)
{
  const std::vector<Point> sphere = analytic::sphere<Point>(5000, 1.0);
  const Result alone = simplify(sphere, 200);
  for (std::size_t outliers : {1, 10}) {
    std::vector<Point> pts = sphere;
    for (std::size_t i = 0; i < outliers; ++i) pts.emplace_back(1000.0 + 37.0 * double(i), -50.0 * double(i), 20.0);
    const Result r = simplify(pts, 200);
    BOOST_TEST(r.out.size() == 200u);
    BOOST_TEST(r.report.ok(), outliers << " outliers: fails " << r.report.failed_clauses());
    BOOST_TEST(std::count_if(r.out.begin(), r.out.end(), [](const Point& p) { return p.x() > 500; }) == std::ptrdiff_t(outliers));
    BOOST_TEST(r.report.rho <= 1.1 * alone.report.rho);
    BOOST_TEST(r.report.mean_edge_length <= 1.05 * alone.report.mean_edge_length); // the checker's tolerances too
  }
}

// Any finite coordinates: scaled by powers of two the result is the same bit for bit (radii
// scaled exactly); scaled by 1e-320 to 1e300 or moved by 1e14, all points asked and a report that
// holds. Before the scaled frame: 1 point ("ok") at 1e-150, a refusal at 1e150 and 1e300, a failed
// check at 1e40 (float times overflowed).
BOOST_AUTO_TEST_CASE(any_finite_scale_or_position)
{
  const std::vector<Point> sphere = analytic::sphere<Point>(5000, 1.0);
  const Result unit = simplify(sphere, 200);
  BOOST_REQUIRE(unit.report.ok());
  for (int exponent : {-1000, -500, 500, 1000}) {
    const double scale = std::ldexp(1.0, exponent);
    const Result r = simplify(transformed(sphere, scale, 0), 200);
    BOOST_TEST_REQUIRE(r.out.size() == 200u);
    bool same = true;
    for (std::size_t k = 0; k < 200; ++k)
      same = same && r.out[k] == transformed({unit.out[k]}, scale, 0)[0] &&
             (r.radii[k] == unit.radii[k] * scale || (std::isinf(r.radii[k]) && std::isinf(unit.radii[k])));
    BOOST_TEST(same, "scaled by 2^" << exponent);
    BOOST_TEST(r.report.ok(), "2^" << exponent << ": fails " << r.report.failed_clauses());
  }
  for (double scale : {1e-320, 1e-300, 1e-150, 1e40, 1e150, 1e300}) { // 1e-320: subnormal coordinates
    const Result r = simplify(transformed(sphere, scale, 0), 200);
    BOOST_TEST(r.out.size() == 200u, "scale " << scale);
    BOOST_TEST(r.report.ok(), "scale " << scale << ": fails " << r.report.failed_clauses());
    BOOST_TEST(std::abs(r.report.rho / scale / unit.report.rho - 1) < 0.05, "scale " << scale);
  }
  for (double offset : {1e9, 1e14}) {
    const Result r = simplify(transformed(sphere, 1, offset), 200);
    BOOST_TEST(r.out.size() == 200u, "offset " << offset);
    BOOST_TEST(r.report.ok(), "offset " << offset << ": fails " << r.report.failed_clauses());
  }
}

// Clusters far apart for their spacing exceeded the grid's 2^21 cells along an axis and were
// refused with a message about a grid spacing the caller never gave: each group of nearby points
// now gets its own band, and the sampling runs over all of them.
BOOST_AUTO_TEST_CASE(far_apart_parts_get_bands_of_their_own)
{
  std::vector<Point> clusters;
  for (int c = 0; c < 10; ++c)
    for (const Point& p : analytic::sphere<Point>(500, 1e-6, std::uint32_t(c + 1))) clusters.emplace_back(p.x() + c, p.y(), p.z());
  const Result r = simplify(clusters, 1000);
  BOOST_TEST(r.out.size() == 1000u);
  BOOST_TEST(r.report.ok(), "fails " << r.report.failed_clauses());
  for (int c = 0; c < 10; ++c) // every cluster its share: the same area each
    BOOST_TEST(std::abs(std::count_if(r.out.begin(), r.out.end(), [&](const Point& p) { return std::abs(p.x() - c) < 0.5; }) - 100) <= 6);
  // Every point in the cell of a sample of its own cluster.
  std::size_t wrong = 0;
  for (std::size_t i = 0; i < clusters.size(); ++i)
    wrong += std::abs(clusters[i].x() - r.out[r.cells[i]].x()) > 0.5;
  BOOST_TEST(wrong == 0u);
  // Non-increasing radii across the groups: a farthest point sampling of the whole.
  BOOST_TEST(std::is_sorted(r.radii.rbegin(), r.radii.rend()));

  std::vector<Point> spheres = analytic::sphere<Point>(5000, 1.0, 1);
  for (const Point& p : analytic::sphere<Point>(5000, 1.0, 2)) spheres.emplace_back(p.x() + 1e6, p.y(), p.z());
  const Result two = simplify(spheres, 200);
  BOOST_TEST(two.out.size() == 200u);
  BOOST_TEST(two.report.ok(), "fails " << two.report.failed_clauses());
  // Each sphere a farthest point sampling of its own: every insertion radius (from the 20th of the
  // sphere on) within 2 % of the exact great-circle distance to the earlier samples of that
  // sphere (measured: -1.6 % at worst, the band's straight segments cutting inside the sphere),
  // and the two shares about equal (two random samplings of the same sphere: the sequences differ,
  // 96 and 104 measured).
  for (const bool far_sphere : {false, true}) {
    std::vector<Point> own;
    std::vector<double> radius;
    for (std::size_t k = 0; k < two.out.size(); ++k)
      if ((two.out[k].x() > 1e5) == far_sphere) {
        own.emplace_back(far_sphere ? two.out[k].x() - 1e6 : two.out[k].x(), two.out[k].y(), two.out[k].z());
        radius.push_back(two.radii[k]);
      }
    double worst = 0;
    for (std::size_t k = 20; k < own.size(); ++k) {
      double exact = std::numeric_limits<double>::infinity();
      for (std::size_t j = 0; j < k; ++j) exact = (std::min)(exact, analytic::sphere_geodesic(own[k], own[j], 1.0));
      worst = (std::max)(worst, std::abs(radius[k] / exact - 1));
    }
    BOOST_TEST_MESSAGE("sphere " << far_sphere << ": " << own.size() << " samples, radii within " << worst << " of exact");
    BOOST_TEST(worst <= 0.02);
    BOOST_TEST(std::abs(double(own.size()) - 100) <= 6);
  }
}

// The count contract: min(m, number of distinct positions) points, whatever the distribution.
BOOST_AUTO_TEST_CASE(exactly_the_points_asked_or_every_distinct_position)
{
  const std::vector<Point> few = analytic::sphere<Point>(300, 1.0);
  BOOST_TEST(simplify(few, 1000).out.size() == 300u);
  std::vector<Point> copies;
  for (int k = 0; k < 5; ++k) copies.insert(copies.end(), few.begin(), few.end());
  const Result r = simplify(copies, 1000);
  BOOST_TEST(r.out.size() == 300u);
  std::vector<Point> distinct = r.out;
  std::sort(distinct.begin(), distinct.end());
  BOOST_TEST((std::unique(distinct.begin(), distinct.end()) == distinct.end()));
  // Uniform noise around a sphere: 250 isolated points, more components of the band than
  // samples. All 200 points asked; the report cannot hold (components left without a sample are
  // infinitely far: rho is infinite) and says so.
  std::vector<Point> noisy = analytic::sphere<Point>(5000, 1.0);
  std::mt19937 random(3);
  std::uniform_real_distribution<double> coordinate(-5, 5);
  for (int i = 0; i < 250; ++i) noisy.emplace_back(coordinate(random), coordinate(random), coordinate(random));
  const Result n = simplify(noisy, 200);
  BOOST_TEST(n.out.size() == 200u);
  BOOST_TEST(std::isinf(n.report.rho));
  BOOST_TEST(!n.report.ok());
}

// Given band parameters are used as given, before any estimate that needs more points; every
// refusal names the parameter to change and its value.
BOOST_AUTO_TEST_CASE(refusals_name_the_parameter)
{
  const std::vector<Point> three = {Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0)};
  std::vector<Point> out;
  const std::string few = refusal<IS::Invalid_input>([&] {
    CGAL::intrinsic_simplify_point_set<CGAL::Sequential_tag>(three, std::back_inserter(out),
                                                             CGAL::parameters::number_of_output_points(2));
  });
  BOOST_TEST((contains(few, "grid_spacing") && contains(few, "offset_radius") && contains(few, "7 distinct")));
  out.clear();
  CGAL::intrinsic_simplify_point_set<CGAL::Sequential_tag>(
      three, std::back_inserter(out),
      ISP::combine(ISP::grid_spacing(0.25), ISP::offset_radius(0.5), CGAL::parameters::number_of_output_points(3)));
  BOOST_TEST(out.size() == 3u);

  std::vector<Point> sphere = analytic::sphere<Point>(2000, 1.0); // in place: refused, left as it was
  const std::vector<Point> sphere_copy = sphere;
  const std::string radius = refusal<IS::Invalid_input>([&] {
    CGAL::intrinsic_simplify_point_set<CGAL::Sequential_tag>(sphere, ISP::combine(ISP::grid_spacing(0.1), ISP::offset_radius(0.05)));
  });
  BOOST_TEST((contains(radius, "offset_radius is 0.05") && contains(radius, "grid_spacing 0.1")));
  const std::string default_spacing = refusal<IS::Invalid_input>([&] {
    CGAL::intrinsic_simplify_point_set<CGAL::Sequential_tag>(sphere, ISP::offset_radius(0.01));
  });
  BOOST_TEST((contains(default_spacing, "offset_radius is 0.01") && contains(default_spacing, "grid_spacing")));
  BOOST_TEST(contains(refusal<IS::Invalid_input>([&] {
    CGAL::intrinsic_simplify_point_set<CGAL::Sequential_tag>(sphere, CGAL::parameters::number_of_output_points(0));
  }), "number_of_output_points is 0"));
  BOOST_TEST(contains(refusal<IS::Invalid_input>([&] {
    CGAL::intrinsic_simplify_point_set<CGAL::Sequential_tag>(sphere, ISP::offset_radius(-1.0));
  }), "offset_radius is -1"));
  const std::string nodes = refusal<IS::Band_size_exceeded>([&] {
    CGAL::intrinsic_simplify_point_set<CGAL::Sequential_tag>(sphere, ISP::max_band_nodes(std::size_t(1000)));
  });
  BOOST_TEST((contains(nodes, "max_band_nodes = 1000") && contains(nodes, "grid_spacing")));
  // A negative int would wrap to no limit: refused before it becomes one, as 0 is.
  for (const int bad : {0, -1})
    BOOST_TEST(contains(refusal<IS::Invalid_input>([&] {
      CGAL::intrinsic_simplify_point_set<CGAL::Sequential_tag>(sphere, ISP::max_band_nodes(bad));
    }), "max_band_nodes is " + std::to_string(bad)));
  BOOST_TEST((sphere == sphere_copy)); // refused in place: left as it was

  // A connected line of 30000 points 1 apart on a grid of 0.01: 3 million cells along x, more
  // than one grid holds; refused with the extent and what to change.
  std::vector<Point> line;
  for (int i = 0; i < 30000; ++i) line.emplace_back(double(i), 0, 0);
  const std::string extent = refusal<IS::Invalid_input>([&] {
    CGAL::intrinsic_simplify_point_set<CGAL::Sequential_tag>(line, ISP::combine(ISP::grid_spacing(0.01), ISP::offset_radius(0.6)));
  });
  BOOST_TEST((contains(extent, "spans 29999") && contains(extent, "larger grid_spacing")));
}

// Interrupted before the first sample: nothing kept, and no output names a sample that does not
// exist (voronoi_cells named sample 4294967295); interrupted later: every cell a kept sample.
BOOST_AUTO_TEST_CASE(outputs_after_an_interruption_describe_what_was_kept)
{
  const std::vector<Point> sphere = analytic::sphere<Point>(4000, 1.0);
  for (std::size_t stop_after : {0, 7}) {
    std::size_t calls = 0;
    const std::function<bool(double)> stop = [&](double progress) { return progress >= 1.0 || calls++ < stop_after; };
    Result r;
    CGAL::intrinsic_simplify_point_set<CGAL::Sequential_tag>(
        sphere, std::back_inserter(r.out),
        ISP::combine(ISP::insertion_radii(std::ref(r.radii)), ISP::voronoi_cells(std::ref(r.cells)),
                     ISP::density_report(std::ref(r.report)),
                     CGAL::parameters::number_of_output_points(100).callback(stop)));
    BOOST_TEST(r.out.size() == stop_after);
    BOOST_TEST(r.radii.size() == stop_after);
    BOOST_TEST(r.report.number_of_samples == stop_after);
    BOOST_TEST(r.cells.size() == sphere.size());
    const std::size_t named = std::size_t(std::count_if(r.cells.begin(), r.cells.end(), [&](std::size_t c) { return c < stop_after; }));
    const std::size_t none = std::size_t(std::count(r.cells.begin(), r.cells.end(), IS::no_cell));
    BOOST_TEST(named + none == sphere.size());
    BOOST_TEST((stop_after == 0 ? none : named) == sphere.size());
    if (stop_after == 0) BOOST_TEST(!r.report.ok());
  }
}

// Non-finite coordinates are refused naming the point; the input is left as it was.
BOOST_AUTO_TEST_CASE(non_finite_points_are_refused_by_index)
{
  std::vector<Point> pts = analytic::sphere<Point>(2000, 1.0);
  pts[5] = Point(std::numeric_limits<double>::quiet_NaN(), 0, 0);
  pts[9] = Point(0, std::numeric_limits<double>::infinity(), 0);
  const std::vector<Point> copy = pts;
  const std::string what = refusal<IS::Invalid_input>([&] {
    CGAL::intrinsic_simplify_point_set<CGAL::Sequential_tag>(pts, CGAL::parameters::number_of_output_points(10));
  });
  BOOST_TEST(contains(what, "point 5 has a non-finite coordinate"));
  BOOST_TEST(std::equal(pts.begin(), pts.end(), copy.begin(), [](const Point& a, const Point& b) {
    return (a == b) || (std::isnan(a.x()) && std::isnan(b.x()));
  }));
}

// The engine's classes compute in the caller's unit: each refuses, up front and saying why, the
// scales where its numbers would overflow or underflow (the function scales the points first).
BOOST_AUTO_TEST_CASE(engine_classes_refuse_scales_they_cannot_compute)
{
  const std::vector<Point> sphere = analytic::sphere<Point>(2000, 1.0);
  for (double scale : {1e-32, 1e32}) {
    const std::vector<Point> pts = transformed(sphere, scale, 0);
    IS::Offset_band_parameters prm;
    prm.spacing = 0.05 * scale;
    prm.radius = 0.125 * scale;
    const std::string what = refusal<IS::Invalid_input>([&] { IS::Offset_band_grid_3<K> band(pts, prm); });
    BOOST_TEST((contains(what, "outside [1e-30, 1e30]") && contains(what, "scale the points")));
  }
  for (double scale : {1e-32, 1e32}) {
    const std::vector<Point> pts = transformed(sphere, scale, 0);
    const std::string what = refusal<IS::Invalid_input>([&] { IS::Neighbor_graph_density_checker<K> checker(pts); });
    BOOST_TEST((contains(what, "edge lengths (float)") && contains(what, "scale the points")));
  }
}

// Keeping every point cost 275 s and 5 GB on 20k points when the grid followed the output's
// spacing down to an eighth of it: the default grid is now no finer than 0.9 input spacings, so the
// band holds a bounded number of nodes per input point at any reduction, 100 % included.
BOOST_AUTO_TEST_CASE(keeping_every_point_has_a_bounded_band)
{
  const std::vector<Point> sphere = analytic::sphere<Point>(20000, 1.0);
  const double s = IS::default_offset_band_parameters(sphere, CGAL::Identity_property_map<Point>(), 1.0, 2.5, 0).spacing;
  const IS::Offset_band_grid_3<K> band(sphere, IS::internal::simplification_band_parameters(s, s));
  const double nodes_per_point = double(band.number_of_nodes()) / double(sphere.size());
  BOOST_TEST_MESSAGE("keeping every point: " << nodes_per_point << " nodes per input point");
  BOOST_TEST(nodes_per_point <= 12.0);
  const Result all = simplify(sphere, sphere.size());
  BOOST_TEST(all.out.size() == sphere.size());
  BOOST_TEST(all.report.ok(), "fails " << all.report.failed_clauses());
}

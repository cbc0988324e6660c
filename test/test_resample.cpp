// Copyright (c) 2026 The Intrinsic_simplification developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Resampling (paper 3.2, 3.3.2): samples projected onto local jets, judged by the exact distance
// to the surface they were drawn from, side by side with CGAL's jet_smooth_point_set followed by
// grid_simplify_point_set, and with WLOP, at the same output size.

#define BOOST_TEST_MODULE resample
#include <boost/test/included/unit_test.hpp>

#include "test_data.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/read_points.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/compute_average_spacing.h>
#include <CGAL/grid_simplify_point_set.h>
#include <CGAL/intrinsic_resample_point_set.h>
#include <CGAL/jet_smooth_point_set.h>
#include <CGAL/wlop_simplify_and_regularize_point_set.h>

#include <boost/property_map/function_property_map.hpp>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <numeric>
#include <random>
#include <set>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef K::Vector_3 Vector;
namespace IS = CGAL::Intrinsic_simplification;
namespace ISP = CGAL::Intrinsic_simplification::parameters;

namespace {

struct Sphere_sample
{
  std::vector<Point> clean, noisy;
  double spacing = 0; // of the clean points
};

// Uniformly random points on the unit sphere, and the same with isotropic Gaussian noise of
// sigma = noise * spacing (fixed seeds).
Sphere_sample noisy_sphere(std::size_t n, double noise)
{
  Sphere_sample s;
  std::mt19937 gen(7);
  std::normal_distribution<double> g(0, 1);
  while (s.clean.size() < n) {
    const Vector v(g(gen), g(gen), g(gen));
    const double l = std::sqrt(v.squared_length());
    if (l > 1e-9) s.clean.push_back(CGAL::ORIGIN + v / l);
  }
  s.spacing = CGAL::compute_average_spacing<CGAL::Sequential_tag>(s.clean, 6);
  for (const Point& p : s.clean)
    s.noisy.push_back(p + noise * s.spacing * Vector(g(gen), g(gen), g(gen)));
  return s;
}

struct Distance
{
  double mean = 0, max = 0;
};

// Distances to the unit sphere.
Distance to_sphere(const std::vector<Point>& pts)
{
  Distance d;
  for (const Point& p : pts) {
    const double e = std::abs(std::sqrt((p - CGAL::ORIGIN).squared_length()) - 1);
    d.mean += e;
    d.max = (std::max)(d.max, e);
  }
  d.mean /= double(pts.size());
  return d;
}

std::vector<Point> positions(const std::vector<std::pair<Point, Vector> >& v)
{
  std::vector<Point> p;
  for (const auto& x : v) p.push_back(x.first);
  return p;
}

// CGAL's pipeline: jet smoothing with k neighbours, then the grid cell that leaves about m points.
std::vector<Point> jet_smooth_then_grid(std::vector<Point> pts, unsigned int k, std::size_t m, double spacing)
{
  CGAL::jet_smooth_point_set<CGAL::Parallel_tag>(pts, k);
  double lo = spacing, hi = 20 * spacing;
  std::vector<Point> best;
  for (int step = 0; step < 40; ++step) {
    const double cell = (lo + hi) / 2;
    std::vector<Point> q = pts;
    q.erase(CGAL::grid_simplify_point_set(q, cell), q.end());
    if (best.empty() || std::abs(double(q.size()) - double(m)) < std::abs(double(best.size()) - double(m))) best = q;
    (q.size() > m ? lo : hi) = cell;
  }
  return best;
}

} // namespace

// The test: Gaussian noise of half the spacing, 20000 points resampled to 2000.
BOOST_AUTO_TEST_CASE(a_noisy_sphere_comes_closer_to_the_sphere)
{
  const Sphere_sample s = noisy_sphere(20000, 0.5);
  const std::size_t m = 2000;
  const Distance input = to_sphere(s.noisy);

  std::vector<std::pair<Point, Vector> > ours;
  std::vector<std::size_t> sources;
  CGAL::intrinsic_resample_point_set<CGAL::Parallel_tag>(
      s.noisy, std::back_inserter(ours),
      ISP::combine(ISP::source_indices(std::ref(sources)), CGAL::parameters::number_of_output_points(m)));
  BOOST_REQUIRE_EQUAL(ours.size(), m);
  const Distance resampled = to_sphere(positions(ours));
  // The subset itself, before the projection, is as far as the input.
  std::vector<Point> subset;
  for (std::size_t i : sources) subset.push_back(s.noisy[i]);
  const Distance subsampled = to_sphere(subset);

  const std::vector<Point> cgal = jet_smooth_then_grid(s.noisy, 24, m, s.spacing);
  std::vector<Point> wlop, wlop_input = s.noisy; // WLOP takes a mutable range
  CGAL::wlop_simplify_and_regularize_point_set<CGAL::Parallel_tag>(wlop_input, std::back_inserter(wlop),
                                                                   CGAL::parameters::select_percentage(10.0));
  const Distance jet_grid = to_sphere(cgal), wlop_distance = to_sphere(wlop);
  const double sp = s.spacing;
  std::cout << "noisy sphere 20000 -> " << m << ", distances to the sphere in input spacings (mean / max):\n"
            << "  input                   " << input.mean / sp << " / " << input.max / sp << "\n"
            << "  our subset              " << subsampled.mean / sp << " / " << subsampled.max / sp << "\n"
            << "  ours resampled (k 24)   " << resampled.mean / sp << " / " << resampled.max / sp << "\n"
            << "  jet_smooth 24 + grid    " << jet_grid.mean / sp << " / " << jet_grid.max / sp << " (" << cgal.size()
            << " points)\n"
            << "  WLOP                    " << wlop_distance.mean / sp << " / " << wlop_distance.max / sp << " ("
            << wlop.size() << " points)\n";
  BOOST_TEST(resampled.mean < 0.5 * input.mean);
  BOOST_TEST(resampled.max < 0.5 * input.max);
  BOOST_TEST(resampled.mean < 0.5 * subsampled.mean);
  // CGAL's own smoothing with the same neighbourhood size is the peer: no worse than it.
  BOOST_TEST(resampled.mean <= 1.05 * jet_grid.mean);

  // Every output point comes from a distinct input point and moved by about the noise.
  BOOST_TEST(std::set<std::size_t>(sources.begin(), sources.end()).size() == m);
  double moved = 0;
  for (std::size_t j = 0; j < m; ++j)
    moved = (std::max)(moved, std::sqrt(CGAL::squared_distance(ours[j].first, s.noisy[sources[j]])));
  BOOST_TEST(moved < 3 * sp);
}

// Every weighting and degree puts points of a clean sphere back on it; the normals are the
// sphere's; with a normal map they are oriented as the input's.
BOOST_AUTO_TEST_CASE(a_clean_sphere_stays_on_the_sphere)
{
  const Sphere_sample s = noisy_sphere(5000, 0);
  std::vector<Vector> normals;
  for (const Point& p : s.clean) normals.push_back(p - CGAL::ORIGIN);
  std::vector<std::size_t> index(s.clean.size());
  std::iota(index.begin(), index.end(), std::size_t(0));
  const auto point_map = boost::make_function_property_map<std::size_t, Point>([&](std::size_t i) { return s.clean[i]; });
  const auto normal_map = boost::make_function_property_map<std::size_t, Vector>([&](std::size_t i) { return normals[i]; });
  for (IS::Jet_weighting w : {IS::Jet_weighting::unweighted, IS::Jet_weighting::gaussian, IS::Jet_weighting::b_spline})
    for (int degree : {2, 3}) {
      std::vector<std::pair<Point, Vector> > out;
      CGAL::intrinsic_resample_point_set<CGAL::Sequential_tag>(
          index, std::back_inserter(out),
          ISP::combine(ISP::jet_weighting(w),
                       CGAL::parameters::point_map(point_map).normal_map(normal_map).degree_fitting(degree).degree_monge(degree)));
      BOOST_REQUIRE_EQUAL(out.size(), 500u);
      const Distance d = to_sphere(positions(out));
      double worst_cosine = 1;
      for (const auto& [p, n] : out)
        worst_cosine = (std::min)(worst_cosine, (n * (p - CGAL::ORIGIN)) / std::sqrt(n.squared_length() *
                                                                                     (p - CGAL::ORIGIN).squared_length()));
      BOOST_TEST_INFO("weighting " << int(w) << ", degree " << degree << ": mean " << d.mean / s.spacing << " max "
                                   << d.max / s.spacing << " spacings, worst normal cosine " << worst_cosine);
      BOOST_TEST(d.max < 0.01 * s.spacing);
      BOOST_TEST(worst_cosine > 0.999); // oriented outwards, as the normal map, within 2.6 degrees
    }
}

// The samples are the simplification's, in its progressive order.
BOOST_AUTO_TEST_CASE(the_samples_are_the_simplifications)
{
  const Sphere_sample s = noisy_sphere(6000, 0.3);
  std::vector<std::size_t> sources;
  std::vector<std::pair<Point, Vector> > out;
  CGAL::intrinsic_resample_point_set<CGAL::Parallel_tag>(
      s.noisy, std::back_inserter(out),
      ISP::combine(ISP::source_indices(std::ref(sources)), CGAL::parameters::select_percentage(5.0)));
  std::vector<std::size_t> index(s.noisy.size());
  std::iota(index.begin(), index.end(), std::size_t(0));
  const auto point_map = boost::make_function_property_map<std::size_t, Point>([&](std::size_t i) { return s.noisy[i]; });
  std::vector<std::size_t> kept;
  CGAL::intrinsic_simplify_point_set<CGAL::Sequential_tag>(
      index, std::back_inserter(kept), CGAL::parameters::point_map(point_map).select_percentage(5.0));
  BOOST_TEST(sources == kept, boost::test_tools::per_element());
  BOOST_TEST(out.size() == kept.size());
}

// A Point_set_3 with normals: the oriented normals agree with the input's.
BOOST_AUTO_TEST_CASE(a_point_set_with_normals)
{
  const Sphere_sample s = noisy_sphere(4000, 0.2);
  CGAL::Point_set_3<Point> set(true);
  for (const Point& p : s.noisy) set.insert(p, (p - CGAL::ORIGIN) / std::sqrt((p - CGAL::ORIGIN).squared_length()));
  std::vector<std::pair<Point, Vector> > out;
  CGAL::intrinsic_resample_point_set<CGAL::Parallel_tag>(
      set, std::back_inserter(out), CGAL::parameters::point_map(set.point_map()).normal_map(set.normal_map()));
  BOOST_REQUIRE_EQUAL(out.size(), 400u);
  std::size_t inward = 0;
  for (const auto& [p, n] : out)
    if (n * (p - CGAL::ORIGIN) < 0) ++inward;
  BOOST_TEST(inward == 0u);
}

// A given normal map is read whatever the range: here a Point_set_3 without a normal property,
// whose inward normals live in a property of another name; and the set's own parameters() (an
// unset normal map) is no normal map.
BOOST_AUTO_TEST_CASE(a_given_normal_map_is_read_whatever_the_point_set)
{
  const Sphere_sample s = noisy_sphere(4000, 0.2);
  CGAL::Point_set_3<Point> set(false);
  auto inward_normals = set.add_property_map<Vector>("inward", Vector(0, 0, 0)).first;
  for (const Point& p : s.noisy)
    inward_normals[*set.insert(p)] = -(p - CGAL::ORIGIN) / std::sqrt((p - CGAL::ORIGIN).squared_length());
  BOOST_REQUIRE(!set.has_normal_map());
  std::vector<std::pair<Point, Vector> > out;
  CGAL::intrinsic_resample_point_set<CGAL::Sequential_tag>(
      set, std::back_inserter(out), CGAL::parameters::point_map(set.point_map()).normal_map(inward_normals));
  BOOST_REQUIRE_EQUAL(out.size(), 400u);
  std::size_t outward = 0;
  for (const auto& [p, n] : out)
    if (n * (p - CGAL::ORIGIN) > 0) ++outward;
  BOOST_TEST(outward == 0u);

  std::vector<std::pair<Point, Vector> > unoriented;
  CGAL::intrinsic_resample_point_set<CGAL::Sequential_tag>(set, std::back_inserter(unoriented), set.parameters());
  BOOST_REQUIRE_EQUAL(unoriented.size(), 400u);
  for (std::size_t j = 0; j < out.size(); ++j) {
    BOOST_TEST(unoriented[j].first == out[j].first);
    BOOST_TEST(std::abs(unoriented[j].second * out[j].second) > 0.999);  // the same fit, either orientation
  }
}

namespace {

// The angle between p and the unit vector c, seen from the centre: the geodesic distance on the unit sphere.
double arc(const Point& p, const Vector& c)
{
  const Vector v = p - CGAL::ORIGIN;
  return std::acos((std::max)(-1.0, (std::min)(1.0, (v * c) / std::sqrt(v.squared_length()))));
}

// The largest geodesic distance from a point of the unit sphere (a dense Fibonacci sampling) that
// `counts`, to the nearest of `pts`.
template <class Counts>
double coverage_on_sphere(const std::vector<Point>& pts, const Counts& counts)
{
  const std::size_t m = 100000;
  const double golden = CGAL_PI * (3 - std::sqrt(5.0));
  double worst = 0;
  for (std::size_t i = 0; i < m; ++i) {
    const double z = 1 - 2 * (double(i) + 0.5) / double(m), r = std::sqrt(1 - z * z);
    const Point q(r * std::cos(golden * double(i)), r * std::sin(golden * double(i)), z);
    if (!counts(q)) continue;
    double nearest = CGAL_PI;
    for (const Point& p : pts) nearest = (std::min)(nearest, arc(p, q - CGAL::ORIGIN));
    worst = (std::max)(worst, nearest);
  }
  return worst;
}

} // namespace

// Paper 3.3.3: a hole the band bridges is filled, one too large keeps its border.
BOOST_AUTO_TEST_CASE(small_holes_are_filled_and_large_ones_kept)
{
  const Sphere_sample sphere = noisy_sphere(20000, 0);
  const double s = sphere.spacing, small = 4 * s, large = 10 * s;
  const Vector small_centre(1, 0, 0), large_centre(-1, 0, 0);
  std::vector<Point> holed, large_only;
  for (const Point& p : sphere.clean) {
    if (arc(p, large_centre) < large) continue;
    large_only.push_back(p);
    if (arc(p, small_centre) >= small) holed.push_back(p);
  }
  const auto resample = [&](const std::vector<Point>& pts, bool fill, std::vector<std::size_t>& sources) {
    std::vector<std::pair<Point, Vector> > out;
    CGAL::intrinsic_resample_point_set<CGAL::Parallel_tag>(
        pts, std::back_inserter(out),
        ISP::combine(ISP::fill_holes(fill), ISP::source_indices(std::ref(sources)),
                     CGAL::parameters::number_of_output_points(2000)));
    return positions(out);
  };
  std::vector<std::size_t> sources, unused;
  const std::vector<Point> filled = resample(holed, true, sources), kept = resample(holed, false, unused),
                           reference = resample(large_only, true, unused);
  // Coverage of the sphere but the large hole, and of the small hole and its surroundings.
  const auto outside_large = [&](const Point& q) { return arc(q, large_centre) >= large; };
  const auto near_small = [&](const Point& q) { return arc(q, small_centre) < small + 3 * s; };
  const double coverage_filled = coverage_on_sphere(filled, outside_large),
               coverage_kept = coverage_on_sphere(kept, outside_large),
               coverage_reference = coverage_on_sphere(reference, outside_large),
               hole_filled = coverage_on_sphere(filled, near_small), hole_kept = coverage_on_sphere(kept, near_small);
  std::size_t hole_points = 0, in_small = 0, in_large = 0;
  double off_sphere = 0;
  for (std::size_t j = 0; j < filled.size(); ++j) {
    if (sources[j] == IS::no_source) {
      ++hole_points;
      off_sphere = (std::max)(off_sphere, std::abs(std::sqrt((filled[j] - CGAL::ORIGIN).squared_length()) - 1));
    }
    in_small += arc(filled[j], small_centre) < small;
    in_large += arc(filled[j], large_centre) < large;
  }
  std::cout << "sphere, holes of radius 4 s and 10 s, 2000 points: exact coverage radius (outside the large hole) "
            << coverage_filled / s << " s filled, " << coverage_kept / s << " s without filling, "
            << coverage_reference / s << " s without the small hole; around the small hole " << hole_filled / s
            << " s filled, " << hole_kept / s << " s without filling; " << hole_points
            << " points fill holes (within " << off_sphere / s << " s of the sphere), " << in_small
            << " in the small hole, " << in_large << " in the large one\n";
  BOOST_TEST(hole_points >= 1u);
  BOOST_TEST(in_small >= 1u);
  BOOST_TEST(in_large == 0u);
  BOOST_TEST(off_sphere < 0.05 * s);
  // The filled hole is covered as the rest of the sphere is; the coverage of the whole differs by
  // the trajectory of the sampling (up to 10 % between these three calls).
  BOOST_TEST(hole_filled <= 1.05 * coverage_reference);
  BOOST_TEST(coverage_filled <= 1.15 * coverage_reference);
  BOOST_TEST(hole_kept > 1.2 * coverage_reference); // the hole matters at this size: the test can fail
}

// CGAL's scans, with holes and uneven density (radar, building): the independent check of the
// samples holds, and every output point, filling a hole or not, lies near the scan.
BOOST_AUTO_TEST_CASE(real_scans_are_resampled)
{
  for (const std::string name : {"points_3/radar.xyz", "points_3/building.ply"}) {
    const std::vector<Point> pts = test_data::read_data_points<Point>(name);
    std::vector<std::pair<Point, Vector> > out;
    std::vector<std::size_t> sources;
    IS::Density_report report;
    CGAL::intrinsic_resample_point_set<CGAL::Parallel_tag>(
        pts, std::back_inserter(out),
        ISP::combine(ISP::source_indices(std::ref(sources)), ISP::density_report(std::ref(report)),
                     CGAL::parameters::select_percentage(10.0)));
    const double s = CGAL::compute_average_spacing<CGAL::Parallel_tag>(pts, 6);
    // The distance from every output point to the nearest input point (CGAL's kd-tree).
    typedef CGAL::Orthogonal_k_neighbor_search<CGAL::Search_traits_3<K> > Search;
    const Search::Tree tree(pts.begin(), pts.end());
    // A projected point stays within the data around its source: nearer to an input point than the
    // source's 24th neighbour is to it (scans have isolated points whose neighbours lie tens of
    // spacings away, and are moved by as much; the fit's own bound, half the radius of its
    // enhanced neighbourhood, may be larger: the neighbourhood grows where 24 do not surround).
    double farthest_hole = 0, farthest_projected = 0;
    std::size_t holes = 0;
    for (std::size_t j = 0; j < out.size(); ++j) {
      const double nearest = std::sqrt(Search(tree, out[j].first, 1).begin()->second);
      if (sources[j] == IS::no_source) {
        ++holes, farthest_hole = (std::max)(farthest_hole, nearest);
        continue;
      }
      double reach = 0;
      for (const auto& neighbor : Search(tree, pts[sources[j]], 25)) reach = (std::max)(reach, std::sqrt(neighbor.second));
      farthest_projected = (std::max)(farthest_projected, nearest / reach);
    }
    std::cout << name << ": " << pts.size() << " -> " << out.size() << ", " << holes
              << " filling holes; farthest from the scan: " << farthest_projected
              << " of the source's 24-neighbour radius projected, " << farthest_hole / s << " s filling; report " << (report.ok() ? "ok" : report.failed_clauses()) << "\n";
    BOOST_TEST_INFO(name);
    BOOST_TEST(out.size() == (pts.size() + 5) / 10);
    BOOST_TEST(report.ok());
    BOOST_TEST(holes >= 1u); // both scans have holes the band bridges
    BOOST_TEST(farthest_projected <= 1.0);
    BOOST_TEST(farthest_hole < 8 * s); // inside a bridged hole, at most about max_offset_radius (5 s) from its rim
  }
}

BOOST_AUTO_TEST_CASE(bad_parameters_are_refused)
{
  const Sphere_sample s = noisy_sphere(2000, 0);
  std::vector<std::pair<Point, Vector> > out;
  const auto refused = [&](auto np, const std::string& says) {
    try {
      CGAL::intrinsic_resample_point_set<CGAL::Sequential_tag>(s.clean, std::back_inserter(out), np);
    } catch (const IS::Invalid_input& e) {
      const std::string what = e.what();
      BOOST_TEST_INFO(what);
      BOOST_TEST(what.find("intrinsic_resample_point_set(): ") == 0u);
      BOOST_TEST(what.find(says) != std::string::npos);
      return;
    }
    BOOST_ERROR("not refused: " << says);
  };
  refused(CGAL::parameters::degree_fitting(5), "degree_fitting is 5");
  refused(CGAL::parameters::degree_fitting(2).degree_monge(3), "degree_monge is 3");
  refused(ISP::fitting_neighbors(3), "fitting_neighbors is 3");
  // A plane's fit alone is not refused: its Monge form defaults to degree 1, as if given.
  std::vector<std::pair<Point, Vector> > plane_fit, plane_fit_given;
  BOOST_CHECK_NO_THROW(CGAL::intrinsic_resample_point_set<CGAL::Sequential_tag>(
      s.clean, std::back_inserter(plane_fit), CGAL::parameters::degree_fitting(1)));
  CGAL::intrinsic_resample_point_set<CGAL::Sequential_tag>(
      s.clean, std::back_inserter(plane_fit_given), CGAL::parameters::degree_fitting(1).degree_monge(1));
  BOOST_TEST(plane_fit.size() == 200u);
  BOOST_TEST((plane_fit == plane_fit_given));
  refused(CGAL::parameters::number_of_output_points(0), "number_of_output_points");
  BOOST_TEST(out.empty());
  // Fewer distinct points than a fit needs.
  const std::vector<Point> few(s.clean.begin(), s.clean.begin() + 20);
  try {
    CGAL::intrinsic_resample_point_set<CGAL::Sequential_tag>(few, std::back_inserter(out));
    BOOST_ERROR("20 points for fits of 24 neighbours were not refused");
  } catch (const IS::Invalid_input& e) {
    BOOST_TEST(std::string(e.what()).find("fitting_neighbors") != std::string::npos);
  }
  BOOST_TEST(out.empty());
}

// Hole points only where there is a hole: the gaps of a uniform random sampling (the largest
// empty disc among N random points is about sqrt(ln N / 8) times the 8-neighbour radius, 1.1 times
// at 20,000 points) are not holes, and on the sphere with a hole of radius 4 s every hole point lies
// in that hole. Returns the hole points (without a hole, and outside the hole) at m output points.
std::pair<std::size_t, std::size_t> hole_points_without_a_hole(std::size_t m)
{
  const Sphere_sample sphere = noisy_sphere(20000, 0);
  const double s = sphere.spacing, small = 4 * s;
  const Vector small_centre(1, 0, 0);
  std::vector<Point> holed;
  for (const Point& p : sphere.clean)
    if (arc(p, small_centre) >= small) holed.push_back(p);
  std::size_t outside = 0, inside = 0, anywhere = 0;
  for (const std::vector<Point>* pts : std::vector<const std::vector<Point>*>{&sphere.clean, &holed}) {
    std::vector<std::pair<Point, Vector> > out;
    std::vector<std::size_t> sources;
    CGAL::intrinsic_resample_point_set<CGAL::Parallel_tag>(
        *pts, std::back_inserter(out),
        ISP::combine(ISP::source_indices(std::ref(sources)), CGAL::parameters::number_of_output_points(m)));
    for (std::size_t j = 0; j < out.size(); ++j) {
      if (sources[j] != IS::no_source) continue;
      if (pts == &sphere.clean) ++anywhere;
      else (arc(out[j].first, small_centre) < small ? inside : outside) += 1;
    }
  }
  std::cout << "sphere, 20000 points -> " << m << ": " << anywhere << " hole points without a hole; with a hole of "
            << "radius 4 s: " << inside << " in it, " << outside << " elsewhere\n";
  return {anywhere, outside};
}

BOOST_AUTO_TEST_CASE(no_hole_points_where_there_is_no_hole)
{
  for (std::size_t m : {2000, 4000}) {
    const auto [anywhere, outside] = hole_points_without_a_hole(m);
    BOOST_TEST(anywhere == 0u);
    BOOST_TEST(outside == 0u);
  }
}

// Known limit: at 40 % kept the grid is finer (0.9 s) and more nodes are candidates: 2 hole
// points fall in gaps of the random sampling (16 with a threshold of 1 standard radius instead of
// Hole_filling.h's 1.25; 0 at 1.5, which no longer fills the hole of radius 4 s at 10 %).
BOOST_AUTO_TEST_CASE(no_hole_points_where_there_is_no_hole_at_40_percent, *boost::unit_test::expected_failures(1))
{
  const auto [anywhere, outside] = hole_points_without_a_hole(8000);
  BOOST_TEST(anywhere == 0u);
  BOOST_TEST(outside == 0u);
}

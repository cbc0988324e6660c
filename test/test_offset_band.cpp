// Copyright (c) 2026 The Intrinsic_simplification developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The offset band against its definition: a brute-force dense grid on small inputs, the
// invariants on larger ones, the predicted node count on a plane, and the refusals.

#define BOOST_TEST_MODULE offset_band
#include <boost/test/included/unit_test.hpp>

#include "analytic_surfaces.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/compute_average_spacing.h>
#include <CGAL/Intrinsic_simplification/Offset_band_grid_3.h>
#include <CGAL/Intrinsic_simplification/internal/Point_components.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <queue>
#include <random>
#include <set>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
namespace IS = CGAL::Intrinsic_simplification;
typedef IS::Offset_band_grid_3<K> Band;

namespace {

// Reference components by breadth-first search: per node its component (numbered in the order of
// their smallest node), and the size of each.
struct Reference_components
{
  std::vector<std::uint32_t> label;
  std::vector<std::size_t> size;
};
Reference_components reference_components(const Band& band)
{
  const std::uint32_t none = std::numeric_limits<std::uint32_t>::max();
  Reference_components rc;
  rc.label.assign(band.number_of_nodes(), none);
  for (Band::Node s = 0; s < band.number_of_nodes(); ++s) {
    if (rc.label[s] != none) continue;
    const std::uint32_t c = std::uint32_t(rc.size.size());
    std::queue<Band::Node> q;
    q.push(s);
    rc.label[s] = c;
    std::size_t count = 0;
    while (!q.empty()) {
      const Band::Node n = q.front();
      q.pop();
      ++count;
      for (int d = 0; d < 6; ++d) {
        const Band::Node m = band.neighbor(n, d);
        if (m != Band::null_node() && rc.label[m] == none) { rc.label[m] = c; q.push(m); }
      }
    }
    rc.size.push_back(count);
  }
  return rc;
}

std::size_t count_components(const Band& band) { return reference_components(band).size.size(); }

double dist(const Point& a, const Point& b) { return std::sqrt(CGAL::to_double(CGAL::squared_distance(a, b))); }

// Every structural invariant of a band built on `pts` with radii `radius(i)`.
template <class Radius>
void check_invariants(const Band& band, const std::vector<Point>& pts, Radius radius)
{
  const double h = band.spacing();
  std::size_t bad_neighbors = 0, bad_nearest = 0, too_far = 0;
  for (Band::Node n = 0; n < band.number_of_nodes(); ++n) {
    const auto g = band.grid_coordinates(n);
    for (int d = 0; d < 6; ++d) {
      const Band::Node m = band.neighbor(n, d);
      if (m == Band::null_node()) continue;
      auto gm = band.grid_coordinates(m);
      gm[d / 2] -= (d % 2) ? 1 : -1;
      if (gm != g || band.neighbor(m, d ^ 1) != n) ++bad_neighbors;
    }
    const std::size_t i = band.nearest_point(n);
    const double d = dist(band.position(n), pts[i]);
    if (d > radius(i) * (1 + 1e-6)) ++bad_nearest;
    if (d > radius(i) + h * std::sqrt(3.0)) ++too_far;
    if (band.locate(g) != n) ++bad_neighbors;
  }
  BOOST_TEST(bad_neighbors == 0u);
  BOOST_TEST(bad_nearest == 0u);
  BOOST_TEST(too_far == 0u);
  // Every input point lies inside the band: its nearest grid node is a band node.
  std::size_t outside = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const Band::Node n = band.home_node(i);
    if (n == Band::null_node() || dist(band.position(n), pts[i]) > 0.5 * std::sqrt(3.0) * h * (1 + 1e-9)) ++outside;
  }
  BOOST_TEST(outside == 0u);
}

} // namespace

BOOST_AUTO_TEST_CASE(matches_brute_force_dense_grid)
{
  // Random points, per-point radii: the band must be exactly the dense-grid nodes within r_i of some p_i,
  // each with the nearest such point.
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> u(0, 1), ur(0.08, 0.2);
  std::vector<Point> pts;
  IS::Offset_band_parameters prm;
  prm.spacing = 0.05;
  for (int i = 0; i < 60; ++i) {
    pts.emplace_back(u(gen), u(gen), u(gen));
    prm.radii.push_back(ur(gen));
  }
  const Band band(pts, prm);
  std::size_t expected = 0, mismatches = 0;
  std::set<std::array<std::int64_t, 3> > brute;
  // Brute force over a dense grid aligned with the band's origin (position of any node minus its coordinates).
  const Point o0 = band.position(0);
  const auto g0 = band.grid_coordinates(0);
  const double ox = o0.x() - g0[0] * prm.spacing, oy = o0.y() - g0[1] * prm.spacing, oz = o0.z() - g0[2] * prm.spacing;
  for (std::int64_t x = 0; x < 40; ++x)
    for (std::int64_t y = 0; y < 40; ++y)
      for (std::int64_t z = 0; z < 40; ++z) {
        const Point q(ox + x * prm.spacing, oy + y * prm.spacing, oz + z * prm.spacing);
        double best = std::numeric_limits<double>::infinity();
        for (std::size_t i = 0; i < pts.size(); ++i) {
          const double d = dist(q, pts[i]);
          if (d <= prm.radii[i] && d < best) best = d;
        }
        const Band::Node n = band.locate({x, y, z});
        if (best == std::numeric_limits<double>::infinity()) {
          if (n != Band::null_node() && std::abs(dist(q, pts[band.nearest_point(n)]) - prm.radii[band.nearest_point(n)]) > 1e-6) ++mismatches;
          continue;
        }
        ++expected;
        // Ties within float precision may pick either point.
        if (n == Band::null_node() ||
            std::abs(dist(q, pts[band.nearest_point(n)]) - best) > 1e-5)
          ++mismatches;
      }
  BOOST_TEST(mismatches == 0u);
  BOOST_TEST(band.number_of_nodes() >= expected);
  BOOST_TEST(band.number_of_nodes() <= expected + expected / 100); // only float ties at r_i may differ
  check_invariants(band, pts, [&](std::size_t i) { return prm.radii[i]; });
}

BOOST_AUTO_TEST_CASE(sphere_invariants_with_default_parameters)
{
  const std::vector<Point> pts = analytic::sphere<Point>(20000, 1.0);
  const IS::Offset_band_parameters prm = IS::default_offset_band_parameters(pts);
  BOOST_TEST(prm.spacing > 0);
  BOOST_TEST(prm.radius == 2.5 * prm.spacing);
  const Band band(pts, prm);
  check_invariants(band, pts, [&](std::size_t) { return prm.radius; });
  BOOST_TEST(count_components(band) == 1u);
  // Sequential and parallel builds give the same band.
  const Band parallel(pts, prm, CGAL::Identity_property_map<const Point>(),
#ifdef CGAL_LINKED_WITH_TBB
                      CGAL::Parallel_tag()
#else
                      CGAL::Sequential_tag()
#endif
  );
  BOOST_REQUIRE(parallel.number_of_nodes() == band.number_of_nodes());
  std::size_t differ = 0;
  for (Band::Node n = 0; n < band.number_of_nodes(); ++n)
    differ += parallel.grid_coordinates(n) != band.grid_coordinates(n) || parallel.nearest_point(n) != band.nearest_point(n);
  BOOST_TEST(differ == 0u);
}

BOOST_AUTO_TEST_CASE(plane_node_count_is_predicted)
{
  // A dense planar patch: the band is the r-offset of a square, whose volume is known. The patch is
  // tilted so that no grid plane lies at exactly the radius from it (ties at r would decide the count).
  const double L = 1.0, h = 0.01, r = 0.04;
  std::vector<Point> pts;
  const double a = 0.4, b = 0.7;
  for (const Point& p : analytic::plane<Point>(200000, L, 0.0)) {
    const double y = std::cos(a) * p.y(), z1 = std::sin(a) * p.y();
    pts.emplace_back(std::cos(b) * p.x() + std::sin(b) * z1, y, -std::sin(b) * p.x() + std::cos(b) * z1);
  }
  IS::Offset_band_parameters prm;
  prm.spacing = h;
  prm.radius = r;
  const Band band(pts, prm);
  const double pi = analytic::pi;
  const double volume = L * L * 2 * r + 4 * L * pi * r * r / 2 + 4.0 / 3.0 * pi * r * r * r;
  const double predicted = volume / (h * h * h);
  BOOST_TEST_MESSAGE("plane: " << band.number_of_nodes() << " nodes, predicted " << predicted);
  BOOST_TEST(double(band.number_of_nodes()) > 0.95 * predicted);
  BOOST_TEST(double(band.number_of_nodes()) < 1.05 * predicted);
  // Memory: 28 bytes per node plus 4 per point.
  BOOST_TEST(band.memory_bytes() <= 28 * band.number_of_nodes() + 4 * pts.size() + 4096);
  check_invariants(band, pts, [&](std::size_t) { return r; });
  // Interior nodes have six neighbours; the band boundary exists (top and bottom faces).
  std::size_t boundary = 0;
  for (Band::Node n = 0; n < band.number_of_nodes(); ++n) boundary += band.is_on_boundary(n);
  BOOST_TEST(boundary > 0u);
  BOOST_TEST(boundary < band.number_of_nodes());
}

BOOST_AUTO_TEST_CASE(two_sheets_farther_than_the_band_are_two_components)
{
  std::vector<Point> pts = analytic::plane<Point>(20000, 1.0, 0.0, 11);
  const std::vector<Point> top = analytic::plane<Point>(20000, 1.0, 0.25, 12);
  pts.insert(pts.end(), top.begin(), top.end());
  IS::Offset_band_parameters prm;
  prm.spacing = 0.02;
  prm.radius = 0.08; // the band is 0.16 thick, the sheets 0.25 apart
  const Band band(pts, prm);
  BOOST_TEST(count_components(band) == 2u);
  prm.radius = 0.14; // now the balls overlap between the sheets
  BOOST_TEST(count_components(Band(pts, prm)) == 1u);
}

// The size estimate that guards max_nodes is close to the truth on a curved and a flat surface,
// for thin and thick bands (an overestimate refuses bands that would fit).
BOOST_AUTO_TEST_CASE(size_estimate_is_close)
{
  const std::vector<Point> sphere = analytic::sphere<Point>(50000, 1.0);
  const std::vector<Point> plane = analytic::plane<Point>(50000, 1.0);
  for (const std::vector<Point>* pts : {&sphere, &plane})
    for (double radius_factor : {2.0, 4.0, 8.0}) {
      IS::Offset_band_parameters prm;
      prm.spacing = pts == &sphere ? 0.02 : 0.008;
      prm.radius = radius_factor * prm.spacing;
      const double ratio = Band::estimate_number_of_nodes(*pts, prm, CGAL::Identity_property_map<const Point>()) /
                           double(Band(*pts, prm).number_of_nodes());
      BOOST_TEST_MESSAGE((pts == &sphere ? "sphere" : "plane") << ", r = " << radius_factor << " h: estimate / actual " << ratio);
      BOOST_TEST(ratio > 0.8);
      BOOST_TEST(ratio < 1.7);
    }
}

BOOST_AUTO_TEST_CASE(refuses_bad_parameters_with_clear_messages)
{
  const std::vector<Point> pts = analytic::sphere<Point>(20000, 1.0);
  IS::Offset_band_parameters prm;
  prm.spacing = 1e-4;
  prm.radius = 6e-3;
  // A huge band (~10^10 nodes) is refused before any per-node allocation, with the figures in the message.
  try {
    Band band(pts, prm);
    BOOST_ERROR("a band of ~10^10 nodes was not refused");
  } catch (const IS::Band_size_exceeded& e) {
    const std::string what = e.what();
    BOOST_TEST(what.find("max_band_nodes") != std::string::npos);
    BOOST_TEST(what.find("spacing") != std::string::npos);
    BOOST_TEST(e.estimated_nodes > e.node_limit);
  }
  // Raising the limit is how a caller accepts a large band.
  prm.spacing = 0.05;
  prm.radius = 0.2;
  prm.max_nodes = 1000;
  BOOST_CHECK_THROW(Band(pts, prm), IS::Band_size_exceeded);
  prm.max_nodes = 10000000;
  BOOST_CHECK_NO_THROW(Band(pts, prm));

  prm.radius = 0.01; // smaller than the spacing
  BOOST_CHECK_THROW(Band(pts, prm), IS::Invalid_input);
  prm.radius = 0.2;
  prm.spacing = -1;
  BOOST_CHECK_THROW(Band(pts, prm), IS::Invalid_input);
  prm.spacing = std::numeric_limits<double>::quiet_NaN();
  BOOST_CHECK_THROW(Band(pts, prm), IS::Invalid_input);
  prm.spacing = 0.05;
  BOOST_CHECK_THROW(Band(std::vector<Point>(), prm), IS::Invalid_input);
  std::vector<Point> with_nan = pts;
  with_nan[10] = Point(0, std::numeric_limits<double>::quiet_NaN(), 0);
  BOOST_CHECK_THROW(Band(with_nan, prm), IS::Invalid_input);
  BOOST_CHECK_THROW(IS::default_offset_band_parameters(with_nan), IS::Invalid_input);
  with_nan[10] = Point(0, std::numeric_limits<double>::infinity(), 0);
  BOOST_CHECK_THROW(Band(with_nan, prm), IS::Invalid_input);
  // All points at one place: no spacing can be derived.
  BOOST_CHECK_THROW(IS::default_offset_band_parameters(std::vector<Point>(50, Point(1, 2, 3))), IS::Invalid_input);
  prm.radii.assign(3, 0.2); // wrong count
  BOOST_CHECK_THROW(Band(pts, prm), IS::Invalid_input);
}

BOOST_AUTO_TEST_CASE(sampled_average_spacing_matches_cgal)
{
  // Above 200,000 points the default parameters average the spacing over 100,000 query points.
  const std::vector<Point> pts = analytic::sphere<Point>(300000, 1.0, 5);
  const double full = CGAL::compute_average_spacing<CGAL::Sequential_tag>(pts, 6);
  const double sampled =
      IS::internal::average_spacing<CGAL::Sequential_tag>(pts, CGAL::Identity_property_map<const Point>(), pts.size());
  BOOST_TEST_MESSAGE("average spacing: CGAL " << full << ", sampled " << sampled);
  BOOST_TEST(std::abs(sampled - full) <= 0.01 * full);
}

// Components by union-find (internal::label_components) against a breadth-first search written
// here: the same labels (numbered in the order of their smallest node) and sizes, on a band with
// many components (scattered clusters, several of one point) and on a connected sphere.
BOOST_AUTO_TEST_CASE(component_labels_match_a_breadth_first_search)
{
  std::vector<Point> clusters;
  std::mt19937 random(7);
  std::uniform_real_distribution<double> coordinate(0.0, 10.0), jitter(-0.05, 0.05);
  for (int c = 0; c < 40; ++c) {
    const Point centre(coordinate(random), coordinate(random), coordinate(random));
    for (int k = 0; k < 1 + c % 7 * 30; ++k)
      clusters.push_back(centre + K::Vector_3(jitter(random), jitter(random), jitter(random)));
  }
  IS::Offset_band_parameters prm;
  prm.spacing = 0.02;
  prm.radius = 0.05;
  const std::vector<Point> sphere = analytic::sphere<Point>(20000, 1.0, 3);
  const std::vector<Band> bands = {Band(clusters, prm), Band(sphere, IS::default_offset_band_parameters(sphere))};
  for (const Band& band : bands) {
    std::vector<std::uint32_t> label;
    const std::vector<std::size_t> size = IS::internal::label_components(band, label);
    const Reference_components expected = reference_components(band);
    BOOST_TEST_MESSAGE(expected.size.size() << " components over " << band.number_of_nodes() << " nodes");
    BOOST_TEST(size.size() == expected.size.size());
    BOOST_TEST((size == expected.size));
    BOOST_TEST((label == expected.label));
  }
  BOOST_TEST(count_components(bands[0]) >= 30u); // the clusters are mostly apart
}


// Copyright (c) 2026 The Intrinsic_simplification developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The neighbour-graph density checker against exact farthest point samplings of a plane patch
// (Euclidean) and a sphere (great circles): they pass, its graph distances bracket the exact
// ones as its documentation states, and it fails where it should (samples too close, a region
// without samples, a component without samples); separation along the graph where Euclidean
// distance cannot certify it (a folded sheet whose sides face each other across a thin gap: it
// passes, and fails where samples are close on the surface too; the searches bounded); exact
// graph distances on a line; its kd-tree against brute force; bad input; the same report with
// either concurrency tag.

#define BOOST_TEST_MODULE density_checker
#include <boost/test/included/unit_test.hpp>

#include "analytic_surfaces.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Intrinsic_simplification/Density_guarantee_checker.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
namespace IS = CGAL::Intrinsic_simplification;
typedef IS::Neighbor_graph_density_checker<K> Checker;

#ifdef CGAL_LINKED_WITH_TBB
typedef CGAL::Parallel_tag Concurrency_tag;
#else
typedef CGAL::Sequential_tag Concurrency_tag;
#endif

namespace {

const double inf = std::numeric_limits<double>::infinity();

double euclidean(const Point& a, const Point& b) { return std::sqrt(CGAL::to_double(CGAL::squared_distance(a, b))); }
double great_circle(const Point& a, const Point& b) { return analytic::sphere_geodesic(a, b, 1.0); }
// The chord of a great-circle arc of length `arc` on the unit sphere.
double chord(double arc) { return 2 * std::sin(arc / 2); }

// A brute-force exact farthest point sampling of `pts` in the metric `dist`, from pts[0]: the
// samples, `rho` the final farthest distance (the exact coverage radius of the samples), and
// per point its exact distance to the nearest sample.
struct Sampling
{
  std::vector<Point> samples;
  double rho = 0;
  std::vector<double> nearest;
};
template <class Distance>
Sampling farthest_point_sampling(const std::vector<Point>& pts, std::size_t m, Distance dist)
{
  Sampling s;
  s.nearest.assign(pts.size(), inf);
  std::size_t next = 0;
  for (std::size_t k = 0; k < m; ++k) {
    s.samples.push_back(pts[next]);
    std::size_t far = 0;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      s.nearest[i] = (std::min)(s.nearest[i], dist(pts[next], pts[i]));
      if (s.nearest[i] > s.nearest[far]) far = i;
    }
    next = far;
    s.rho = s.nearest[far];
  }
  return s;
}

// The exact coverage radius of `samples` over `pts` and per point the exact distance.
template <class Distance>
double exact_coverage(const std::vector<Point>& pts, const std::vector<Point>& samples, Distance dist,
                      std::vector<double>* nearest = nullptr)
{
  double radius = 0;
  if (nearest) nearest->assign(pts.size(), inf);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    double d = inf;
    for (const Point& q : samples) d = (std::min)(d, dist(pts[i], q));
    if (nearest) (*nearest)[i] = d;
    radius = (std::max)(radius, d);
  }
  return radius;
}

// The point at great-circle distance `t` from a towards b on the unit sphere.
Point along_great_circle(const Point& a, const Point& b, double t)
{
  const double omega = great_circle(a, b), wa = std::sin(omega - t) / std::sin(omega), wb = std::sin(t) / std::sin(omega);
  return Point(wa * a.x() + wb * b.x(), wa * a.y() + wb * b.y(), wa * a.z() + wb * b.z());
}

bool contains(const std::string& text, const std::string& word) { return text.find(word) != std::string::npos; }

// A folded sheet: the unit squares z = 0 and z = gap joined along x = 1 by a half cylinder of
// diameter gap, isometric to the rectangle [0, 2 + pi gap / 2] x [0, 1] (its unfolding, where
// geodesics are straight). `fold` maps a point of the unfolding (x, y, 0) onto the sheet.
struct Folded_sheet
{
  double gap;
  double length() const { return 2 + analytic::pi * gap / 2; }
  Point fold(const Point& u) const
  {
    const double a = u.x(), radius = gap / 2;
    if (a <= 1) return Point(a, u.y(), 0);
    if (a <= 1 + analytic::pi * radius) {
      const double angle = (a - 1) / radius;
      return Point(1 + radius * std::sin(angle), u.y(), radius - radius * std::cos(angle));
    }
    return Point(2 + analytic::pi * radius - a, u.y(), gap);
  }
  bool on_upper_square(const Point& u) const { return u.x() > 1 + analytic::pi * gap / 2; }
  // Uniform random points of the unfolding.
  std::vector<Point> unfolded_points(std::size_t n, std::uint32_t seed) const
  {
    std::mt19937 gen(seed);
    std::uniform_real_distribution<double> u(0, 1);
    std::vector<Point> pts;
    for (std::size_t i = 0; i < n; ++i) {
      const double a = length() * u(gen), y = u(gen);
      pts.emplace_back(a, y, 0);
    }
    return pts;
  }
  std::vector<Point> folded(const std::vector<Point>& unfolded) const
  {
    std::vector<Point> pts;
    for (const Point& u : unfolded) pts.push_back(fold(u));
    return pts;
  }
};

// The nodes within Euclidean distance `radius` of q, by brute force.
std::size_t nodes_within(const std::vector<Point>& pts, const Point& q, double radius)
{
  return std::size_t(std::count_if(pts.begin(), pts.end(), [&](const Point& p) { return euclidean(p, q) <= radius; }));
}

// Separation along the graph alone, whatever the Euclidean distances: every pair is then a close
// pair (rho infinite, a finite tolerance), and the search from each sample stops at the nearest
// other sample along the graph.
double graph_separation(const Checker& checker, const std::vector<Point>& samples, std::size_t* visits = nullptr)
{
  IS::Density_tolerances every_pair;
  every_pair.separation = 0;
  const IS::Density_report r = checker(samples, inf, every_pair);
  if (visits) *visits = r.number_of_separation_visits;
  BOOST_TEST(r.number_of_close_pairs == samples.size() * (samples.size() - 1) / 2);
  return r.min_close_pair_graph_distance;
}

} // namespace

BOOST_AUTO_TEST_CASE(exact_sampling_of_a_plane_passes)
{
  const std::vector<Point> pts = analytic::plane<Point>(20000, 1.0);
  const Checker checker(pts, Checker::default_k, Concurrency_tag());
  BOOST_TEST(checker.number_of_nodes() == pts.size());
  BOOST_TEST(checker.number_of_components() == 1u);
  for (std::size_t m : {30, 300}) {
    const Sampling s = farthest_point_sampling(pts, m, euclidean);
    const IS::Density_report r = checker(s.samples, s.rho);
    BOOST_TEST_MESSAGE("plane, " << m << " samples: " << r.to_json());
    BOOST_TEST(r.ok(), m << " samples fail " << r.failed_clauses());
    BOOST_TEST(r.number_of_samples == m);
    BOOST_TEST(r.number_of_unreached_points == 0u);
    // Exact samples: every pair at least rho apart; on a plane the graph is never shorter than
    // the Euclidean (here geodesic) distance, and its excess is the stated one.
    BOOST_TEST(r.min_separation >= s.rho);
    BOOST_TEST(r.coverage_radius >= s.rho * (1 - 1e-6));
    BOOST_TEST(r.coverage_radius <= s.rho + r.coverage_tolerance);
    BOOST_TEST(r.max_neighbor_distance <= 2 * s.rho + r.neighbor_tolerance);
    BOOST_TEST(r.min_neighbor_distance >= r.min_separation * (1 - 1e-6));
    // Cells of a planar sampling: about three neighbour pairs per sample (a triangulation has
    // 3m - 3 - h edges, h samples on the hull; a few more where four cells meet at a corner).
    BOOST_TEST(r.number_of_neighbor_pairs >= 2 * m);
    BOOST_TEST(double(r.number_of_neighbor_pairs) <= 3.1 * double(m));
  }
}

BOOST_AUTO_TEST_CASE(exact_sampling_of_a_sphere_passes_and_brackets_the_great_circle_distances)
{
  const std::vector<Point> pts = analytic::sphere<Point>(20000, 1.0);
  const Checker checker(pts, Checker::default_k, Concurrency_tag());
  const double l = checker.mean_edge_length();
  const Checker::Stretch_bound b = Checker::stretch_bound(checker.k());
  for (std::size_t m : {50, 200, 1000}) {
    const Sampling s = farthest_point_sampling(pts, m, great_circle);
    const IS::Density_report r = checker(s.samples, s.rho);
    BOOST_TEST_MESSAGE("sphere, " << m << " samples: " << r.to_json());
    BOOST_TEST(r.ok(), m << " samples fail " << r.failed_clauses());
    // The coverage radius against the exact one (rho): never below it by more than chord
    // against arc, above it by at most the stated tolerance.
    BOOST_TEST(r.coverage_radius >= chord(s.rho) * (1 - 1e-6));
    BOOST_TEST(r.coverage_radius <= s.rho + r.coverage_tolerance);
    BOOST_TEST(r.coverage_tolerance == b.relative * s.rho + b.coverage_edges * l);
    // Separation: the smallest chord, at least the chord of rho.
    BOOST_TEST(r.min_separation >= chord(s.rho) * (1 - 1e-9));
    // Point by point: graph distance between the chord and the stretched arc, within the worst
    // pair excess of the documentation's table at k = 12 (2.3 l, here 2.5 l).
    const std::vector<double> d = checker.distances(s.samples);
    std::size_t below = 0, above = 0;
    double worst = 0;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      worst = (std::max)(worst, (d[i] - (1 + b.relative) * s.nearest[i]) / l);
      if (d[i] < chord(s.nearest[i]) * (1 - 1e-5)) ++below; // float sums: 1e-5
      if (d[i] > (1 + b.relative) * s.nearest[i] + 2.5 * l) ++above;
    }
    BOOST_TEST_MESSAGE("largest (d - (1 + a) e) / l: " << worst);
    BOOST_TEST(below == 0u);
    BOOST_TEST(above == 0u);
  }
}

BOOST_AUTO_TEST_CASE(separation_fails_when_samples_are_too_close)
{
  const std::vector<Point> pts = analytic::sphere<Point>(20000, 1.0);
  const Checker checker(pts);
  const Sampling s = farthest_point_sampling(pts, 200, great_circle);
  BOOST_REQUIRE(checker(s.samples, s.rho).ok());

  // One sample more, 0.9 rho from the first along the great circle to the second: only the
  // separation fails, and its measure is at most the chord of 0.9 rho.
  std::vector<Point> added = s.samples;
  added.push_back(along_great_circle(s.samples[0], s.samples[1], 0.9 * s.rho));
  const IS::Density_report r = checker(added, s.rho);
  BOOST_TEST_MESSAGE("a sample added: " << r.to_json());
  BOOST_TEST(!r.separation_ok);
  BOOST_TEST(r.failed_clauses() == "separation");
  BOOST_TEST(r.min_separation <= chord(0.9 * s.rho) + 1e-9);

  // The second sample moved to 0.5 rho of the first.
  std::vector<Point> moved = s.samples;
  moved[1] = along_great_circle(s.samples[0], s.samples[1], 0.5 * s.rho);
  const IS::Density_report r2 = checker(moved, s.rho);
  BOOST_TEST(!r2.separation_ok);
  BOOST_TEST(contains(r2.failed_clauses(), "separation"));
  BOOST_TEST(r2.min_separation <= chord(0.5 * s.rho) + 1e-9);

  // The tolerance boundary: a claimed bound 1 % above the smallest chord is proven by it, 3 % is
  // not; above it the pairs nearer than rho - tolerance are judged along the graph, with the same
  // boundary: 1 % above the smallest graph distance between two samples passes, 3 % fails.
  const double sep = checker(s.samples, 0).min_separation;
  BOOST_TEST(checker(s.samples, sep * 1.01).separation_proven);
  BOOST_TEST(checker(s.samples, sep * 1.01).separation_ok);
  BOOST_TEST(!checker(s.samples, sep * 1.03).separation_proven);
  const double graph_sep = graph_separation(checker, s.samples);
  BOOST_TEST_MESSAGE("smallest chord " << sep << ", smallest graph distance " << graph_sep << " between two samples");
  BOOST_TEST(graph_sep >= sep);
  const IS::Density_report above = checker(s.samples, graph_sep * 1.01), beyond = checker(s.samples, graph_sep * 1.03);
  BOOST_TEST(!above.separation_proven);
  BOOST_TEST(above.number_of_close_pairs > 0u);
  BOOST_TEST(above.separation_ok);
  BOOST_TEST(!beyond.separation_ok);
  BOOST_TEST(beyond.min_close_pair_graph_distance == graph_sep);
}

// A thin part: two sheets 0.3 rho apart, joined along one edge. An exact farthest point sampling
// (straight lines in the unfolding) puts samples face to face across the gap: Euclidean
// separation fails, but along the graph those pairs are at least rho apart, and the report holds.
BOOST_AUTO_TEST_CASE(samples_facing_across_a_thin_part_pass_along_the_graph)
{
  const Folded_sheet sheet{0.05};
  const std::vector<Point> unfolded = sheet.unfolded_points(40000, 11), pts = sheet.folded(unfolded);
  const Sampling s = farthest_point_sampling(unfolded, 60, euclidean);
  const std::vector<Point> samples = sheet.folded(s.samples);
  const Checker checker(pts, Checker::default_k, Concurrency_tag());
  BOOST_TEST_REQUIRE(checker.number_of_components() == 1u); // joined by the fold, not across the gap
  const IS::Density_report r = checker(samples, s.rho);
  BOOST_TEST_MESSAGE("folded sheet, gap " << sheet.gap / s.rho << " rho, rho " << s.rho / checker.mean_edge_length()
                     << " l: " << r.to_json());
  BOOST_TEST(sheet.gap <= 0.35 * s.rho);
  BOOST_TEST(sheet.gap >= 0.25 * s.rho);
  // Euclidean separation alone fails: samples face each other across the gap.
  BOOST_TEST(!r.separation_proven);
  BOOST_TEST(r.min_separation < 0.5 * s.rho);
  BOOST_TEST(r.number_of_close_pairs >= 5u);
  // Along the graph every close pair is at least rho - tolerance apart: the report holds.
  BOOST_TEST(r.min_close_pair_graph_distance >= s.rho - r.tolerance);
  BOOST_TEST(r.separation_ok);
  BOOST_TEST(r.ok(), r.failed_clauses());
  // The same report either way.
  const Checker sequential(pts, Checker::default_k, CGAL::Sequential_tag());
  BOOST_TEST(sequential(samples, s.rho).to_json() == r.to_json());

  // Two separate sheets 0.3 rho apart, the same points on both, so that every sample has its
  // twin straight across the gap: two components, whose samples never meet along the graph.
  const std::vector<Point> lower = analytic::plane<Point>(20000, 1.0);
  const Sampling ls = farthest_point_sampling(lower, 40, euclidean);
  const double gap = 0.3 * ls.rho;
  std::vector<Point> two = lower, twins = ls.samples;
  for (const Point& p : lower) two.emplace_back(p.x(), p.y(), gap);
  for (const Point& q : ls.samples) twins.emplace_back(q.x(), q.y(), gap);
  const Checker two_checker(two, Checker::default_k, Concurrency_tag());
  BOOST_TEST_REQUIRE(two_checker.number_of_components() == 2u);
  const IS::Density_report r2 = two_checker(twins, ls.rho);
  BOOST_TEST_MESSAGE("two sheets " << gap / ls.rho << " rho apart: " << r2.to_json());
  BOOST_TEST(!r2.separation_proven);
  BOOST_TEST(std::abs(r2.min_separation - gap) <= 1e-12);
  BOOST_TEST(r2.number_of_close_pairs >= ls.samples.size());
  BOOST_TEST(r2.min_close_pair_graph_distance == inf);
  BOOST_TEST(r2.ok(), r2.failed_clauses());
}

// The same folded sheet with one sample of the upper square moved to 0.5 rho of another one on
// that square: the pair is close along the graph too, and separation fails, naming its distance.
BOOST_AUTO_TEST_CASE(samples_close_along_the_surface_fail_separation_along_the_graph)
{
  const Folded_sheet sheet{0.05};
  const std::vector<Point> unfolded = sheet.unfolded_points(40000, 11), pts = sheet.folded(unfolded);
  Sampling s = farthest_point_sampling(unfolded, 60, euclidean);
  const Checker checker(pts);
  BOOST_REQUIRE(checker(sheet.folded(s.samples), s.rho).ok());
  // Sample a (on the upper square, away from its edges) and another upper one, b, moved to the
  // input point nearest to 0.5 rho of a on that square.
  const double l = checker.mean_edge_length(), margin = 0.6 * s.rho;
  std::size_t a = s.samples.size(), b = s.samples.size();
  for (std::size_t i = 0; i < s.samples.size(); ++i) {
    const Point& u = s.samples[i];
    if (!sheet.on_upper_square(u)) continue;
    if (a == s.samples.size() && u.x() > sheet.length() - 1 + margin && u.x() < sheet.length() - margin &&
        u.y() > margin && u.y() < 1 - margin)
      a = i;
    else if (b == s.samples.size())
      b = i;
  }
  BOOST_REQUIRE(a < s.samples.size());
  BOOST_REQUIRE(b < s.samples.size());
  const Point target(s.samples[a].x() + 0.5 * s.rho, s.samples[a].y(), 0);
  const Point* moved_to = &unfolded[0];
  for (const Point& u : unfolded)
    if (euclidean(u, target) < euclidean(*moved_to, target)) moved_to = &u;
  BOOST_REQUIRE(euclidean(*moved_to, target) < l);
  s.samples[b] = *moved_to;
  const double e = euclidean(s.samples[a], s.samples[b]); // a straight line on the square: the geodesic

  const IS::Density_report r = checker(sheet.folded(s.samples), s.rho);
  BOOST_TEST_MESSAGE("a sample moved to " << e / s.rho << " rho of another: " << r.to_json());
  BOOST_TEST(!r.separation_ok);
  BOOST_TEST(contains(r.failed_clauses(), "separation"));
  BOOST_TEST(!r.separation_proven);
  // The graph distance named is that pair's: at least the geodesic, above it by at most the
  // worst pair excess of the documentation's table at k = 12 (2.3 l, here 2.5 l), below rho.
  BOOST_TEST(r.min_close_pair_graph_distance < s.rho - r.tolerance);
  BOOST_TEST(r.min_close_pair_graph_distance >= e * (1 - 1e-6));
  BOOST_TEST(r.min_close_pair_graph_distance <= (1 + Checker::stretch_bound(checker.k()).relative) * e + 2.5 * l);
}

// The searches are bounded: from the close samples only, each settling only nodes within
// Euclidean distance rho of its sample (the graph is never shorter than a straight line); and
// with every pair close (rho infinite), each stops at the nearest other sample along the graph
// instead of sweeping the whole graph.
BOOST_AUTO_TEST_CASE(the_graph_searches_are_bounded)
{
  const Folded_sheet sheet{0.05};
  const std::vector<Point> unfolded = sheet.unfolded_points(40000, 11), pts = sheet.folded(unfolded);
  const Sampling s = farthest_point_sampling(unfolded, 60, euclidean);
  const std::vector<Point> samples = sheet.folded(s.samples);
  const Checker checker(pts, Checker::default_k, Concurrency_tag());
  const IS::Density_report r = checker(samples, s.rho);
  std::size_t within = 0, close_samples = 0; // nodes within rho of the close samples
  for (std::size_t i = 0; i < samples.size(); ++i) {
    bool close = false;
    for (std::size_t j = 0; j < samples.size(); ++j)
      close |= j != i && euclidean(samples[i], samples[j]) < s.rho - r.tolerance;
    if (!close) continue;
    ++close_samples;
    within += nodes_within(pts, samples[i], s.rho);
  }
  BOOST_TEST_MESSAGE(close_samples << " close samples of " << samples.size() << ": " << r.number_of_separation_visits
                     << " nodes settled, " << within << " nodes within rho of them, " << pts.size() << " in all");
  BOOST_TEST(r.number_of_close_pairs > 0u);
  BOOST_TEST(r.number_of_separation_visits > 0u);
  BOOST_TEST(r.number_of_separation_visits <= within);
  BOOST_TEST(within < close_samples * pts.size() / 4);

  // Every pair close: one search per sample, each stopping at the nearest other one.
  std::size_t visits = 0;
  const double g = graph_separation(checker, samples, &visits);
  BOOST_TEST_MESSAGE("every pair close: " << visits << " nodes settled (" << double(visits) / double(pts.size())
                     << " per node), smallest graph distance " << g / s.rho << " rho");
  BOOST_TEST(g >= s.rho - r.tolerance);
  BOOST_TEST(visits <= 6 * pts.size());

  // Without close pairs no search.
  const std::vector<Point> plane = analytic::plane<Point>(20000, 1.0);
  const Sampling ps = farthest_point_sampling(plane, 100, euclidean);
  const IS::Density_report rp = Checker(plane)(ps.samples, ps.rho);
  BOOST_TEST(rp.separation_proven);
  BOOST_TEST(rp.number_of_close_pairs == 0u);
  BOOST_TEST(rp.number_of_separation_visits == 0u);
  BOOST_TEST(rp.min_close_pair_graph_distance == inf);
}

BOOST_AUTO_TEST_CASE(coverage_fails_where_samples_are_removed)
{
  const std::vector<Point> pts = analytic::sphere<Point>(20000, 1.0);
  const Checker checker(pts);
  const Sampling s = farthest_point_sampling(pts, 500, great_circle);
  BOOST_REQUIRE(checker(s.samples, s.rho).ok());

  // No sample in the cap z > 0.7: coverage fails, its farthest point is in the cap, and the
  // coverage radius brackets the exact one of the remaining samples.
  std::vector<Point> kept;
  for (const Point& q : s.samples)
    if (q.z() <= 0.7) kept.push_back(q);
  BOOST_REQUIRE(kept.size() < s.samples.size());
  const IS::Density_report r = checker(kept, s.rho);
  BOOST_TEST_MESSAGE("cap removed: " << r.to_json());
  BOOST_TEST(!r.coverage_ok);
  BOOST_TEST(contains(r.failed_clauses(), "coverage"));
  BOOST_TEST(r.separation_ok);
  BOOST_TEST(r.number_of_unreached_points == 0u);
  BOOST_TEST(pts[r.farthest_point].z() > 0.7);
  const double exact = exact_coverage(pts, kept, great_circle);
  BOOST_TEST(r.coverage_radius >= chord(exact) * (1 - 1e-6));
  BOOST_TEST(r.coverage_radius <= exact + checker.default_tolerances(exact).coverage);

  // On a plane, the samples within 2 rho of one removed: its former position is then more than
  // 2 rho from every sample, beyond the tolerance (0.05 rho + 2 l, l < rho / 4 here).
  const std::vector<Point> plane = analytic::plane<Point>(20000, 1.0);
  const Checker plane_checker(plane);
  const Sampling ps = farthest_point_sampling(plane, 300, euclidean);
  const Point centre = ps.samples[150];
  std::vector<Point> holed;
  for (const Point& q : ps.samples)
    if (euclidean(q, centre) > 2 * ps.rho) holed.push_back(q);
  const IS::Density_report rp = plane_checker(holed, ps.rho);
  BOOST_TEST_MESSAGE("disk removed: " << rp.to_json());
  BOOST_TEST(plane_checker.mean_edge_length() < ps.rho / 4);
  BOOST_TEST(!rp.coverage_ok);
  BOOST_TEST(contains(rp.failed_clauses(), "coverage"));
  BOOST_TEST(rp.separation_ok);
  BOOST_TEST(rp.coverage_radius >= 2 * ps.rho);
  BOOST_TEST(euclidean(plane[rp.farthest_point], centre) <= 2 * ps.rho);
}

BOOST_AUTO_TEST_CASE(a_component_without_samples_is_unreached)
{
  // A square of 10000 points and, 5 units above, a smaller one of 2000 points.
  std::vector<Point> pts = analytic::plane<Point>(10000, 1.0);
  const std::vector<Point> second = analytic::plane<Point>(2000, 0.5, 5.0, 7);
  pts.insert(pts.end(), second.begin(), second.end());
  const Checker checker(pts, Checker::default_k, Concurrency_tag());
  BOOST_TEST(checker.number_of_components() == 2u);

  const std::vector<Point> first(pts.begin(), pts.begin() + 10000);
  const Sampling s = farthest_point_sampling(first, 100, euclidean);
  const IS::Density_report r = checker(s.samples, s.rho);
  BOOST_TEST_MESSAGE("second square without samples: " << r.to_json());
  BOOST_TEST(r.number_of_unreached_points == 2000u);
  BOOST_TEST(!r.coverage_ok);
  BOOST_TEST(r.coverage_radius == inf);
  BOOST_TEST(r.farthest_point >= 10000u);
  BOOST_TEST(r.coverage_radius_of_reached_points <= s.rho + r.coverage_tolerance);
  BOOST_TEST(r.separation_ok);
  BOOST_TEST(r.neighbors_ok);
  BOOST_TEST(contains(r.to_json(), "\"coverage_radius\": null"));
  BOOST_TEST(contains(r.to_json(), "\"number_of_unreached_points\": 2000"));

  // One sample on the second square: every point reached.
  std::vector<Point> both = s.samples;
  both.push_back(second[0]);
  const IS::Density_report r2 = checker(both, s.rho);
  BOOST_TEST(r2.number_of_unreached_points == 0u);
  BOOST_TEST(std::isfinite(r2.coverage_radius));
}

BOOST_AUTO_TEST_CASE(graph_distances_are_exact_on_a_line)
{
  // 3000 points 1 apart on the x axis, k = 2: the graph is the path, its distances |x - x0|,
  // which reach 2998 edge lengths (past the window of buckets). A point a million away is
  // joined to the two ends' nearest, its distance the edge length.
  std::vector<Point> pts;
  for (int i = 0; i < 3000; ++i) pts.emplace_back(i, 0, 0);
  pts.emplace_back(1e6, 0, 0);
  const Checker checker(pts, 2);
  BOOST_TEST(checker.number_of_components() == 1u);
  const std::vector<double> d = checker.distances({Point(0, 0, 0)});
  std::size_t wrong = 0;
  for (int i = 0; i < 3000; ++i)
    if (d[std::size_t(i)] != double(i)) ++wrong;
  BOOST_TEST(wrong == 0u);
  BOOST_TEST(std::abs(d[3000] - 1e6) <= 0.125); // float: 1e6 to 1/16
  // A sample off the line, between two points: joined to the two, 0.5 from each.
  const std::vector<double> d2 = checker.distances({Point(10.5, 0, 0)});
  for (int i : {0, 10, 11, 500, 2999}) BOOST_TEST(d2[std::size_t(i)] == std::abs(i - 10.5));
  // Two samples: every point goes to the nearer (the smaller index at a tie: no difference in d).
  const std::vector<double> d3 = checker.distances({Point(0, 0, 0), Point(2999, 0, 0)});
  for (int i : {0, 1000, 1499, 1500, 2999}) BOOST_TEST(d3[std::size_t(i)] == double((std::min)(i, 2999 - i)));
}

namespace {
// Random points, a tight cluster and duplicates, in the checker's kd-tree.
struct Kd_tree_points
{
  struct Entry { std::array<double, 3> p; std::uint32_t i; };
  struct Positions { const std::vector<Entry>& e; const std::array<double, 3>& operator[](std::size_t t) const { return e[t].p; } };
  std::vector<Entry> e;
  IS::internal::Implicit_kd_tree_3 tree;
  explicit Kd_tree_points(std::mt19937& gen)
  {
    std::uniform_real_distribution<double> u(-1, 1);
    for (std::uint32_t i = 0; i < 3000; ++i) e.push_back(Entry{{u(gen), u(gen), u(gen)}, i});
    for (std::uint32_t i = 0; i < 500; ++i) e.push_back(Entry{{1e-6 * u(gen), 1e-6 * u(gen), 0}, 3000 + i});
    for (std::uint32_t i = 0; i < 100; ++i) e.push_back(Entry{e[i].p, 3500 + i});
    tree.build<Concurrency_tag>(e);
  }
};
} // namespace

BOOST_AUTO_TEST_CASE(kd_tree_finds_the_exact_nearest_neighbours)
{
  // Random points, a tight cluster and duplicates; queries at random positions and at the
  // points themselves (excluded), against brute force.
  std::mt19937 gen(5);
  std::uniform_real_distribution<double> u(-1, 1);
  const Kd_tree_points points(gen);
  const std::vector<Kd_tree_points::Entry>& e = points.e;
  const IS::internal::Implicit_kd_tree_3& tree = points.tree;
  const Kd_tree_points::Positions pos{e};
  auto d2 = [](const std::array<double, 3>& a, const std::array<double, 3>& b) {
    return (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]);
  };
  std::size_t mismatches = 0;
  for (int q = 0; q < 400; ++q) {
    const bool self = q % 2 == 0;
    const std::uint32_t slot = std::uint32_t(gen() % e.size());
    const std::array<double, 3> p = self ? e[slot].p : std::array<double, 3>{u(gen), u(gen), u(gen)};
    const std::uint32_t exclude = self ? slot : IS::internal::Implicit_kd_tree_3::none;
    for (int k : {1, 12, 40}) {
      std::vector<std::uint32_t> idx(static_cast<std::size_t>(k));
      std::vector<double> dist(static_cast<std::size_t>(k));
      std::vector<double> brute;
      for (std::size_t t = 0; t < e.size(); ++t)
        if (std::uint32_t(t) != exclude) brute.push_back(d2(p, e[t].p));
      std::sort(brute.begin(), brute.end());
      auto check = [&](int found) {
        if (found != k) ++mismatches;
        for (int j = 0; j < found; ++j)
          if (dist[std::size_t(j)] != brute[std::size_t(j)] || d2(p, e[idx[std::size_t(j)]].p) != dist[std::size_t(j)] ||
              idx[std::size_t(j)] == exclude)
            ++mismatches;
      };
      check(tree.nearest(pos, p, k, idx.data(), dist.data(), exclude));
      if (self) check(tree.nearest_to_slot(pos, slot, k, idx.data(), dist.data())); // the graph's query
    }
  }
  BOOST_TEST(mismatches == 0u);
}

BOOST_AUTO_TEST_CASE(kd_tree_counts_the_points_in_a_ball)
{
  // Random points, a tight cluster and duplicates; balls from empty to holding every point,
  // around random positions and around the points themselves (excluded), against brute force.
  std::mt19937 gen(6);
  std::uniform_real_distribution<double> u(-1, 1);
  const Kd_tree_points points(gen);
  const std::vector<Kd_tree_points::Entry>& e = points.e;
  const IS::internal::Implicit_kd_tree_3& tree = points.tree;
  const Kd_tree_points::Positions pos{e};
  std::size_t mismatches = 0;
  for (int q = 0; q < 300; ++q) {
    const bool self = q % 2 == 0;
    const std::uint32_t slot = std::uint32_t(gen() % e.size());
    const std::array<double, 3> p = self ? e[slot].p : std::array<double, 3>{u(gen), u(gen), u(gen)};
    const std::uint32_t exclude = self ? slot : IS::internal::Implicit_kd_tree_3::none;
    for (double r : {0.0, 1e-7, 0.05, 0.3, 1.0, 4.0, inf}) {
      std::size_t brute = 0;
      for (std::size_t t = 0; t < e.size(); ++t) {
        const double dx = p[0] - e[t].p[0], dy = p[1] - e[t].p[1], dz = p[2] - e[t].p[2];
        brute += std::uint32_t(t) != exclude && dx * dx + dy * dy + dz * dz < r * r;
      }
      if (tree.count_within(pos, p, r * r, exclude) != brute) ++mismatches;
    }
  }
  BOOST_TEST(mismatches == 0u);
}

BOOST_AUTO_TEST_CASE(a_point_far_from_the_surface_makes_no_neighbours_across_the_gap)
{
  // A sampled square and one point 0.2 above its centre (25 mean edge lengths), a sample on
  // it: its edges down to the square are gaps, so it has no neighbours and the clause holds.
  std::vector<Point> pts = analytic::plane<Point>(20000, 1.0);
  const Sampling s = farthest_point_sampling(pts, 300, euclidean);
  pts.emplace_back(0.5, 0.5, 0.2);
  const Checker checker(pts);
  BOOST_TEST(checker.number_of_components() == 1u); // the point's k nearest join it to the square
  BOOST_TEST(checker.neighbor_edge_limit() < 0.2);
  std::vector<Point> samples = s.samples;
  samples.push_back(pts.back());
  const IS::Density_report r = checker(samples, s.rho);
  BOOST_TEST_MESSAGE("with a far point: " << r.to_json());
  BOOST_TEST(r.ok(), r.failed_clauses());
  BOOST_TEST(r.number_of_neighbor_pairs == checker(s.samples, s.rho).number_of_neighbor_pairs);
  // Counted, any of its edges (at least 0.2 long) would fail the clause on its own.
  BOOST_TEST(0.2 > 2 * s.rho + r.neighbor_tolerance);
}

BOOST_AUTO_TEST_CASE(samples_off_the_input_points_are_attached)
{
  // Resampling: samples pushed 0.1 % off the sphere and rotated a little away from the input
  // points still pass, with distances close to those of the original positions.
  const std::vector<Point> pts = analytic::sphere<Point>(20000, 1.0);
  const Checker checker(pts);
  const Sampling s = farthest_point_sampling(pts, 200, great_circle);
  std::vector<Point> moved;
  for (const Point& q : s.samples) moved.emplace_back(1.001 * q.x() + 1e-3, 1.001 * q.y(), 1.001 * q.z());
  const IS::Density_report r = checker(s.samples, s.rho), rm = checker(moved, s.rho);
  BOOST_TEST(rm.ok(), rm.failed_clauses());
  BOOST_TEST(std::abs(rm.coverage_radius - r.coverage_radius) <= 3 * checker.mean_edge_length());
  BOOST_TEST(rm.number_of_samples == r.number_of_samples);
}

BOOST_AUTO_TEST_CASE(duplicates_and_point_maps_give_the_same_report)
{
  const std::vector<Point> pts = analytic::sphere<Point>(5000, 1.0);
  const Sampling s = farthest_point_sampling(pts, 100, great_circle);
  const Checker checker(pts);
  const IS::Density_report r = checker(s.samples, s.rho);

  // Every point 20 times (more than k): the same graph, the same measures.
  std::vector<Point> repeated;
  for (int c = 0; c < 20; ++c) repeated.insert(repeated.end(), pts.begin(), pts.end());
  const Checker repeated_checker(repeated);
  BOOST_TEST(repeated_checker.number_of_nodes() == pts.size());
  BOOST_TEST(repeated_checker.number_of_input_points() == repeated.size());
  const IS::Density_report rr = repeated_checker(s.samples, s.rho);
  BOOST_TEST(rr.coverage_radius == r.coverage_radius);
  BOOST_TEST(rr.max_neighbor_distance == r.max_neighbor_distance);
  BOOST_TEST(rr.number_of_neighbor_pairs == r.number_of_neighbor_pairs);
  BOOST_TEST(rr.number_of_input_points == 20 * r.number_of_input_points);

  // A range of pairs read through a property map.
  std::vector<std::pair<Point, int> > items;
  for (std::size_t i = 0; i < pts.size(); ++i) items.emplace_back(pts[i], int(i));
  const Checker mapped(items, CGAL::First_of_pair_property_map<std::pair<Point, int> >());
  BOOST_TEST(mapped(s.samples, s.rho).to_json() == r.to_json());
}

BOOST_AUTO_TEST_CASE(both_concurrency_tags_give_the_same_report)
{
  const std::vector<Point> pts = analytic::sphere<Point>(50000, 1.0);
  const Sampling s = farthest_point_sampling(pts, 2000, great_circle);
  const Checker sequential(pts, Checker::default_k, CGAL::Sequential_tag());
  const Checker concurrent(pts, Checker::default_k, Concurrency_tag());
  const IS::Density_report a = sequential(s.samples, s.rho), b = concurrent(s.samples, s.rho);
  BOOST_TEST_MESSAGE("sequential: " << a.to_json());
  BOOST_TEST(a.to_json() == b.to_json());
  BOOST_TEST(sequential.distances(s.samples) == concurrent.distances(s.samples));
  BOOST_TEST(a.ok(), a.failed_clauses());
}

BOOST_AUTO_TEST_CASE(bad_input_has_a_clear_answer)
{
  const std::vector<Point> pts = analytic::plane<Point>(2000, 1.0);
  const Checker checker(pts);
  const Sampling s = farthest_point_sampling(pts, 20, euclidean);

  // No sample: every point unreached; the other clauses hold.
  const IS::Density_report none = checker({}, s.rho);
  BOOST_TEST(none.number_of_unreached_points == pts.size());
  BOOST_TEST(!none.coverage_ok);
  BOOST_TEST(none.separation_ok);
  BOOST_TEST(none.neighbors_ok);
  BOOST_TEST(none.failed_clauses() == "coverage");
  BOOST_TEST(none.min_separation == inf);
  BOOST_TEST(none.number_of_neighbor_pairs == 0u);

  // One sample: separation holds (infinite), coverage reads the farthest point.
  const IS::Density_report one = checker({pts[0]}, s.rho);
  BOOST_TEST(one.separation_ok);
  BOOST_TEST(one.min_separation == inf);
  BOOST_TEST(one.number_of_unreached_points == 0u);
  BOOST_TEST(!one.coverage_ok);
  BOOST_TEST(one.coverage_radius >= exact_coverage(pts, {pts[0]}, euclidean));

  // NaN or negative rho: every clause fails.
  for (double bad : {std::numeric_limits<double>::quiet_NaN(), -1.0}) {
    const IS::Density_report r = checker(s.samples, bad);
    BOOST_TEST(!r.separation_ok);
    BOOST_TEST(!r.coverage_ok);
    BOOST_TEST(!r.neighbors_ok);
    BOOST_TEST(r.failed_clauses() == "separation coverage neighbours");
  }
  BOOST_TEST(contains(checker(s.samples, std::numeric_limits<double>::quiet_NaN()).to_json(), "{\"rho\": null,"));

  // A sample with a NaN coordinate: separation fails (NaN), the others are measured without it.
  std::vector<Point> with_nan = s.samples;
  with_nan.emplace_back(std::numeric_limits<double>::quiet_NaN(), 0, 0);
  const IS::Density_report rn = checker(with_nan, s.rho), rs = checker(s.samples, s.rho);
  BOOST_TEST(std::isnan(rn.min_separation));
  BOOST_TEST(!rn.separation_ok);
  BOOST_TEST(rn.coverage_radius == rs.coverage_radius);
  BOOST_TEST(contains(rn.to_json(), "\"min_separation\": null"));

  // Input points with a non-finite coordinate are unreached; the others as before.
  std::vector<Point> with_inf = pts;
  with_inf.emplace_back(0, inf, 0);
  const Checker inf_checker(with_inf);
  BOOST_TEST(inf_checker.number_of_nodes() == pts.size());
  const IS::Density_report ri = inf_checker(s.samples, s.rho);
  BOOST_TEST(ri.number_of_unreached_points == 1u);
  BOOST_TEST(ri.farthest_point == pts.size());
  BOOST_TEST(ri.coverage_radius_of_reached_points == rs.coverage_radius);

  // Fewer points than k: a complete graph, straight-line distances.
  const std::vector<Point> few = {Point(0, 0, 0), Point(1, 0, 0), Point(3, 0, 0)};
  const Checker few_checker(few);
  BOOST_TEST(few_checker.number_of_edges() == 3u);
  const std::vector<double> d = few_checker.distances({Point(0, 0, 0)});
  BOOST_TEST(d[2] == 3.0);
  BOOST_TEST(few_checker({Point(0, 0, 0), Point(3, 0, 0)}, 2.0).ok());

  // No input point: nothing to cover.
  const Checker empty(std::vector<Point>{});
  BOOST_TEST(empty.number_of_nodes() == 0u);
  BOOST_TEST(empty({Point(0, 0, 0)}, 1.0).ok());
  BOOST_TEST(empty({}, 1.0).ok());
  // Two samples at one place and no graph to tell them apart: the Euclidean verdict.
  const IS::Density_report twice = empty({Point(0, 0, 0), Point(0, 0, 0)}, 1.0);
  BOOST_TEST(!twice.separation_ok);
  BOOST_TEST(twice.number_of_close_pairs == 1u);
  BOOST_TEST(std::isnan(twice.min_close_pair_graph_distance));
  // With a graph, they are 0 apart along it.
  const IS::Density_report twice_on_plane = checker({pts[0], pts[0]}, s.rho);
  BOOST_TEST(!twice_on_plane.separation_ok);
  BOOST_TEST(twice_on_plane.min_close_pair_graph_distance == 0.0);

  BOOST_CHECK_THROW(Checker(pts, 0), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(the_report_writes_every_field)
{
  const std::vector<Point> pts = analytic::plane<Point>(2000, 1.0);
  const Checker checker(pts);
  const Sampling s = farthest_point_sampling(pts, 20, euclidean);
  const IS::Density_report r = checker(s.samples, s.rho);
  const std::string json = r.to_json();
  for (const char* field : {"rho", "tolerance", "coverage_tolerance", "neighbor_tolerance", "k", "mean_edge_length",
                            "neighbor_edge_limit", "number_of_input_points", "number_of_samples",
                            "number_of_neighbor_pairs", "number_of_unreached_points", "min_separation",
                            "number_of_close_pairs", "min_close_pair_graph_distance", "number_of_separation_visits",
                            "coverage_radius", "coverage_radius_of_reached_points", "farthest_point",
                            "max_neighbor_distance", "min_neighbor_distance", "separation_proven", "separation_ok",
                            "coverage_ok", "neighbors_ok", "ok"})
    BOOST_TEST(contains(json, std::string("\"") + field + "\": "), field);
  BOOST_TEST(std::count(json.begin(), json.end(), ':') == 25);
  BOOST_TEST(contains(json, "\"k\": 12"));
  BOOST_TEST(contains(json, "\"ok\": true"));
  // The default tolerances as documented at k = 12.
  const IS::Density_tolerances t = checker.default_tolerances(s.rho);
  BOOST_TEST(t.separation == 0.02 * s.rho);
  BOOST_TEST(t.coverage == 0.05 * s.rho + 2 * checker.mean_edge_length());
  BOOST_TEST(t.neighbor == 0.1 * s.rho + 4 * checker.mean_edge_length());
  BOOST_TEST(r.tolerance == t.separation);
}

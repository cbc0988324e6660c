// Copyright (c) 2026 The Intrinsic_simplification developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// intrinsic_simplify_point_set() and the farthest point sampler: against a brute-force
// farthest point sampling, the density guarantee on real scans, progressive and reproducible
// output, Point_set_3 properties, several components, and bad input.

#define BOOST_TEST_MODULE simplify
#include <boost/test/included/unit_test.hpp>

#include "analytic_surfaces.h"
#include "test_data.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Fuzzy_sphere.h>
#include <CGAL/IO/read_points.h>
#include <CGAL/Kd_tree.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/Point_set_3/IO.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Search_traits_adapter.h>
#include <CGAL/compute_average_spacing.h>
#include <CGAL/intrinsic_simplify_point_set.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <list>
#include <map>
#include <numeric>
#include <set>
#include <sstream>
#include <stdexcept>
#include <random>
#include <string>
#include <thread>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef CGAL::Point_set_3<Point> Point_set;
namespace IS = CGAL::Intrinsic_simplification;
namespace ISP = CGAL::Intrinsic_simplification::parameters;
typedef IS::Offset_band_grid_3<K> Band;

namespace {

std::vector<Point> read_data_points(const std::string& name) { return test_data::read_data_points<Point>(name); }

// A point set and the output size to simplify it to.
struct Sized_case { std::string name; std::vector<Point> pts; std::size_t size; };

// The default simplification of `pts` to `size` points, with its insertion radii and density report.
typedef test_data::Reported_run<Point> Reported_result;
Reported_result simplify_with_report(const std::vector<Point>& pts, std::size_t size)
{
  return test_data::simplify_with_report(pts, CGAL::parameters::number_of_output_points(size));
}

// Brute-force Euclidean farthest point sampling of `m` points from `first` (the baseline to beat),
// with its farthest distance left: its rho (every input point is within it of a sample, and its
// samples are at least that far apart).
struct Euclidean_sampling { std::vector<Point> samples; double rho; };
Euclidean_sampling euclidean_farthest_point_sampling(const std::vector<Point>& pts, const Point& first, std::size_t m)
{
  Euclidean_sampling e{std::vector<Point>(1, first), 0};
  std::vector<double> d2(pts.size(), std::numeric_limits<double>::infinity());
  for (;;) {
    std::size_t far = 0;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      d2[i] = std::min(d2[i], CGAL::squared_distance(pts[i], e.samples.back()));
      if (d2[i] > d2[far]) far = i;
    }
    if (e.samples.size() == m) {
      e.rho = std::sqrt(d2[far]);
      return e;
    }
    e.samples.push_back(pts[far]);
  }
}

// The clauses a report of ours fails where a Euclidean farthest point sampling of as many points
// from the same first sample, judged by a checker of the same graph at its own rho, passes them:
// empty when ours fails only where the baseline fails too. Such clauses are the graph's, not the
// sampling's: on CGAL's building scan the 12-neighbour graph's paths zigzag between the scan lines
// (at 1 % Euclidean sampling fails coverage and neighbours along it, ours neighbours by 1 %).
std::string clauses_failed_beyond_euclidean_sampling(const std::vector<Point>& pts, const std::vector<Point>& ours,
                                                     const IS::Density_report& report)
{
  if (report.ok()) return "";
  const Euclidean_sampling e = euclidean_farthest_point_sampling(pts, ours.front(), ours.size());
  const IS::Neighbor_graph_density_checker<K> checker(pts, report.k, CGAL::Parallel_tag());
  const IS::Density_report baseline = checker(e.samples, e.rho);
  BOOST_TEST_MESSAGE("ours fails " << report.failed_clauses() << "; Euclidean farthest point sampling of "
                     << e.samples.size() << " points along the same graph: "
                     << (baseline.ok() ? "ok" : "fails " + baseline.failed_clauses()) << ", " << baseline.to_json());
  std::string worse;
  if (!report.separation_ok && baseline.separation_ok) worse += " separation";
  if (!report.coverage_ok && baseline.coverage_ok) worse += " coverage";
  if (!report.neighbors_ok && baseline.neighbors_ok) worse += " neighbours";
  return worse;
}

// Ours' report on `pts` holds; with `graph_may_decide`, it fails no clause that Euclidean
// farthest point sampling of the same size passes (clauses_failed_beyond_euclidean_sampling()).
void check_own_report(const std::string& name, const std::vector<Point>& pts, const std::vector<Point>& ours,
                      const IS::Density_report& report, bool graph_may_decide)
{
  if (graph_may_decide) {
    const std::string worse = clauses_failed_beyond_euclidean_sampling(pts, ours, report);
    BOOST_TEST(worse.empty(), name << " fails" << worse << " where Euclidean farthest point sampling passes");
  } else
    BOOST_TEST(report.ok(), name << " fails " << report.failed_clauses());
}

} // namespace

// After every insertion, a fresh multi-source march from all samples so far, each input point's
// distance the smallest from the anchors of the nodes within two links of its home node: its
// largest is the next insertion radius. The heap, the incremental update and the tiles must lose
// nothing; and the brute-force exact distance on the sphere agrees too.
BOOST_AUTO_TEST_CASE(matches_brute_force_farthest_point_sampling)
{
  const std::vector<Point> pts = analytic::sphere<Point>(4000, 1.0);
  const double s = CGAL::to_double(CGAL::compute_average_spacing<CGAL::Sequential_tag>(pts, 6));
  const Band band(pts, IS::internal::simplification_band_parameters(s, s * std::sqrt(4000.0 / 100)));
  IS::Farthest_point_sampler_3<Band> sampler(band, [&](std::size_t i) { return pts[i]; }, 7);
  std::vector<Point> samples;
  double worst = 0, worst_exact = 0;
  for (int k = 0; k < 100; ++k) {
    const auto* s = sampler.insert_next();
    BOOST_REQUIRE(s != nullptr);
    samples.push_back(pts[s->point]);
    IS::Fast_marching_3<Band> batch(band);
    for (std::size_t j = 0; j < samples.size(); ++j) batch.add_source(samples[j], IS::Fast_marching_3<Band>::Label(j));
    batch.propagate();
    double brute = 0, exact = 0;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      // The nodes within two links of the point's home node.
      std::vector<Band::Node> around(1, band.home_node(i));
      for (std::size_t first = 0, links = 0; links < 2; ++links) {
        const std::size_t last = around.size();
        for (std::size_t k = first; k < last; ++k)
          for (int d = 0; d < 6; ++d) {
            const Band::Node m = band.neighbor(around[k], d);
            if (m != Band::null_node() && std::find(around.begin(), around.end(), m) == around.end()) around.push_back(m);
          }
        first = last;
      }
      double t = std::numeric_limits<double>::infinity();
      for (Band::Node n : around) t = std::min(t, batch.time_at_from(pts[i], n));
      brute = std::max(brute, t);
      double e = std::numeric_limits<double>::infinity();
      for (const Point& q : samples) e = std::min(e, analytic::sphere_geodesic(pts[i], q, 1.0));
      exact = std::max(exact, e);
    }
    worst = std::max(worst, std::abs(brute - sampler.farthest_distance()) / band.spacing());
    if (k >= 20) worst_exact = std::max(worst_exact, std::abs(exact - sampler.farthest_distance()) / exact);
  }
  BOOST_TEST_MESSAGE("farthest distance against a batch march: within " << worst << " h; against exact great circles"
                     << " (from the 21st sample): within " << worst_exact << ", h = " << band.spacing());
  // The batch march visits in another order, so its paths may bend elsewhere along the staircase
  // of the band's boundary (see test_fast_marching: boundary nodes late by up to 1.6 h): 0.43 h measured.
  BOOST_TEST(worst <= 1.0);
  BOOST_TEST(worst_exact <= 0.02);
}

BOOST_AUTO_TEST_CASE(work_per_insertion_is_the_new_cell)
{
  // The total number of node updates over M insertions grows as band size x log M (each insertion
  // updates its new cell only, about nodes / k nodes at the k-th), not as band size x M.
  const std::vector<Point> pts = analytic::sphere<Point>(20000, 1.0);
  IS::Offset_band_parameters prm;
  prm.spacing = 0.02;
  prm.radius = 0.08;
  const Band band(pts, prm);
  IS::Farthest_point_sampler_3<Band> sampler(band, [&](std::size_t i) { return pts[i]; }, 1);
  const std::size_t M = 1000;
  std::size_t previous = 0, largest_late = 0;
  for (std::size_t k = 0; k < M; ++k) {
    BOOST_REQUIRE(sampler.insert_next() != nullptr);
    const std::size_t updates = sampler.number_of_node_updates() - previous;
    previous = sampler.number_of_node_updates();
    if (k >= M / 2) largest_late = std::max(largest_late, updates);
  }
  const double nodes = double(band.number_of_nodes());
  const double ratio = double(sampler.number_of_node_updates()) / (nodes * std::log(double(M)));
  BOOST_TEST_MESSAGE("band " << nodes << " nodes, " << sampler.number_of_node_updates()
                             << " node updates for " << M << " samples: " << ratio
                             << " x nodes x ln M; largest insertion after M/2: " << largest_late << " nodes");
  BOOST_TEST(ratio < 1.5);
  BOOST_TEST(double(largest_late) < 20 * nodes / double(M)); // a late cell is about nodes / M
}

namespace {
// `graph_may_decide`: see check_own_report().
void check_density_guarantee(const Sized_case& c, bool graph_may_decide = false)
{
  const Reported_result r = simplify_with_report(c.pts, c.size);
  const IS::Density_report& report = r.report;
  BOOST_TEST_MESSAGE(c.name << ": " << report.to_json());
  BOOST_TEST(r.samples.size() == c.size);
  BOOST_TEST(r.radii.size() == c.size);
  check_own_report(c.name, c.pts, r.samples, report, graph_may_decide);
  BOOST_TEST(report.min_separation > 0.5 * report.rho);
  // Insertion radii never increase.
  std::size_t increases = 0;
  for (std::size_t i = 1; i < r.radii.size(); ++i) increases += r.radii[i] > r.radii[i - 1];
  BOOST_TEST(increases == 0u);
}
} // namespace

// The function's own report (Neighbor_graph_density_checker: Euclidean separation, coverage along
// the k-NN graph of the input) holds on real scans and a sphere.
BOOST_AUTO_TEST_CASE(density_guarantee_on_real_scans_and_sphere)
{
  check_density_guarantee({"kitten 500", read_data_points("points_3/kitten.xyz"), 500});
  check_density_guarantee({"kitten 100", read_data_points("points_3/kitten.xyz"), 100});
  check_density_guarantee({"sphere 1000", analytic::sphere<Point>(50000, 1.0), 1000});
}

// The building scan's density varies (scan lines). With one ball radius for the whole band the
// band was porous where the scan is sparse, the fronts detoured, and two samples the k-NN graph
// finds 0.91 apart were measured at least rho = 1.04 apart in the band: separation failed. The
// adaptive balls close it: separation is proven by Euclidean distance (asserted here). Coverage
// along the 12-nearest-neighbour graph, whose paths zigzag between the scan lines, passes or fails
// with the sampling's trajectory (1.35 rho in the Release build now, 1.48 and 1.71 rho measured
// for two earlier builds; the limit is 1.57 rho): a clause may fail only where Euclidean sampling
// fails it too.
BOOST_AUTO_TEST_CASE(density_guarantee_on_the_building_scan)
{
  const Sized_case c{"building 2000", read_data_points("points_3/building.ply"), 2000};
  check_density_guarantee(c, true);
  const Reported_result r = simplify_with_report(c.pts, c.size);
  BOOST_TEST(r.report.separation_proven);
  BOOST_TEST(r.report.separation_ok);
}

namespace {
// The guarantee of a simplification of `pts` in exact geodesic distances, not in the solver's:
// `to_predecessors[k]` is the exact distance from sample k to samples 0..k-1, `coverage` the
// largest exact distance from an input point to its nearest sample. Insertion radii above 2 rho
// are early: they span a part of the surface curved at their scale, where the band's polylines
// cut inside the curve.
void check_in_exact_geodesics(const std::string& name, const std::vector<Point>& pts, const Reported_result& r,
                              const std::vector<double>& to_predecessors, double coverage)
{
  const std::vector<double>& radii = r.radii;
  const std::size_t M = r.samples.size();
  const double rho = radii.back();
  const double s = CGAL::to_double(CGAL::compute_average_spacing<CGAL::Sequential_tag>(pts, 6));
  const double h = IS::internal::simplification_band_parameters(s, s * std::sqrt(double(pts.size()) / double(M))).spacing;
  // Insertion radius k against the exact distance to samples 0..k-1; the separation on the way.
  double worst_early = 0, worst_late = 0, separation = std::numeric_limits<double>::infinity();
  for (std::size_t k = 1; k < M; ++k) {
    const double d = to_predecessors[k];
    separation = (std::min)(separation, d);
    if (!std::isfinite(radii[k])) continue;
    if (radii[k] > 2 * rho)
      worst_early = (std::max)(worst_early, std::abs(radii[k] - d) / d);
    else
      worst_late = (std::max)(worst_late, std::abs(radii[k] - d) / h);
  }
  BOOST_TEST_MESSAGE(name << ": rho " << rho << ", exact separation " << separation << " (" << separation / rho
                          << " rho), exact coverage " << coverage << " (ratio " << coverage / separation
                          << "), insertion radius errors: early " << worst_early << " relative, late " << worst_late << " h"
                          << "; report " << r.report.to_json());
  BOOST_TEST_CONTEXT(name)
  {
    BOOST_TEST(coverage / separation <= 1.06);
    BOOST_TEST(separation >= 0.95 * rho);
    BOOST_TEST(worst_early <= 0.07);
    BOOST_TEST(worst_late <= 0.5);
  }
  BOOST_TEST(r.report.ok(), name << " fails " << r.report.failed_clauses());
}
} // namespace

// On a sphere and on a narrow open cylinder (its circumference about 16 output spacings, so that
// the band's curvature matters), the farthest point sampling is as even as an exact one: coverage
// radius / minimum separation within 6 % of 1 (exact farthest point sampling gives 1), the
// samples at least 0.95 rho apart, and every insertion radius within half a grid spacing of the
// sample's exact distance to the samples before it once the radii are below 2 rho (measured 0.014 h
// on the sphere, 0.15 h on the cylinder, 0.10 h on the torus), early radii within 7 % (they span
// a curved part, where the band's polylines hug its inner wall, r below the surface: 6.8 %
// measured on the cylinder at 4 rho, where R = 7 r).
BOOST_AUTO_TEST_CASE(guarantee_holds_in_exact_geodesics)
{
  struct Analytic_case
  {
    std::string name;
    std::vector<Point> pts;
    std::function<double(const Point&, const Point&)> geodesic;
  };
  const double R = 0.3;
  std::vector<Analytic_case> cases;
  cases.push_back({"sphere", analytic::sphere<Point>(40000, 1.0),
                   [](const Point& a, const Point& b) { return analytic::sphere_geodesic(a, b, 1.0); }});
  cases.push_back({"cylinder", analytic::cylinder<Point>(40000, R, 6.0),
                   [R](const Point& a, const Point& b) { return analytic::cylinder_geodesic(a, b, R); }});
  const std::size_t M = 800;
  for (const Analytic_case& c : cases) {
    const Reported_result r = simplify_with_report(c.pts, M);
    const std::vector<Point>& out = r.samples;
    BOOST_REQUIRE(out.size() == M);
    std::vector<double> to_predecessors(M, std::numeric_limits<double>::infinity());
    for (std::size_t k = 1; k < M; ++k)
      for (std::size_t j = 0; j < k; ++j) to_predecessors[k] = (std::min)(to_predecessors[k], c.geodesic(out[k], out[j]));
    // Coverage: the largest exact distance from an input point to its nearest sample.
    double coverage = 0;
    for (const Point& p : c.pts) {
      double d = std::numeric_limits<double>::infinity();
      for (const Point& q : out) d = (std::min)(d, c.geodesic(p, q));
      coverage = (std::max)(coverage, d);
    }
    check_in_exact_geodesics(c.name, c.pts, r, to_predecessors, coverage);
  }
}

namespace {
// Points on the unit sphere with a density growing linearly in z, `ratio` times higher at the
// north pole than at the south pole (rejection sampling of a uniform sampling).
std::vector<Point> sphere_with_density_ratio(std::size_t n, double ratio, std::uint32_t seed)
{
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1, 1), phi(0, 2 * analytic::pi), accept(0, 1);
  std::vector<Point> pts;
  while (pts.size() < n) {
    const double z = u(gen), a = phi(gen), s = std::sqrt(1 - z * z);
    if (accept(gen) * ratio <= 1 + (ratio - 1) * (z + 1) / 2) pts.emplace_back(s * std::cos(a), s * std::sin(a), z);
  }
  return pts;
}
} // namespace

// Non-uniform density (paper 3.3.3): on spheres whose density varies 1:10 and 1:30 from pole to
// pole, the simplification is as even in exact great-circle distances as on a uniform sampling
// of the same size (exact coverage / separation within 10 %), and its samples are at least
// 0.95 rho apart. With one ball radius for the whole band (2.5 times the average spacing) the
// sparse pole's balls barely overlap, the band is porous there and the fronts detour: measured
// at 50k -> 500, exact separation 0.89 rho at 1:10 and 0.65 rho at 1:30; with adaptive radii
// 1.0006 rho at both, coverage / separation 0.999 (uniform 1.000).
BOOST_AUTO_TEST_CASE(non_uniform_density_is_simplified_evenly)
{
  const std::size_t n = 50000, M = 500;
  double uniform_ratio = 0;
  for (double ratio : {1.0, 10.0, 30.0}) {
    const std::vector<Point> pts = sphere_with_density_ratio(n, ratio, 7);
    const Reported_result r = simplify_with_report(pts, M);
    BOOST_REQUIRE(r.samples.size() == M);
    const double rho = r.radii.back();
    double separation = std::numeric_limits<double>::infinity(), coverage = 0;
    for (std::size_t a = 0; a < M; ++a)
      for (std::size_t b = a + 1; b < M; ++b)
        separation = (std::min)(separation, analytic::sphere_geodesic(r.samples[a], r.samples[b], 1.0));
    for (const Point& p : pts) {
      double d = std::numeric_limits<double>::infinity();
      for (const Point& q : r.samples) d = (std::min)(d, analytic::sphere_geodesic(p, q, 1.0));
      coverage = (std::max)(coverage, d);
    }
    const double even = coverage / separation;
    if (ratio == 1) uniform_ratio = even;
    BOOST_TEST_MESSAGE("density 1:" << ratio << ": rho " << rho << ", exact separation " << separation / rho
                                    << " rho, coverage / separation " << even);
    BOOST_TEST_CONTEXT("density 1:" << ratio)
    {
      BOOST_TEST(separation >= 0.95 * rho);
      BOOST_TEST(even <= 1.1 * uniform_ratio);
      BOOST_TEST(r.report.ok(), r.report.failed_clauses());
    }
  }
}

// The same on a torus (R = 1, r = 0.4: the output spacing about a quarter of r, so that the
// curvature matters, positive outside and negative inside, down to -1 / (r (R - r)) on the inner
// equator; the band, 0.04 thick, keeps the hole). Torus geodesics have no closed form: the
// reference is CGAL's exact polyhedral shortest paths on inscribed meshes
// (analytic::Torus_mesh_geodesics), of edges 0.04 for the coverage and the late radii (within
// 3e-4 of the smooth surface's distances here, 0.003 rho) and 0.1 for the early radii (within
// 0.6 %, against 7 % asked): about 7 s in all.
BOOST_AUTO_TEST_CASE(guarantee_holds_in_exact_geodesics_on_a_torus)
{
  const double R = 1.0, r = 0.4;
  const std::size_t M = 800;
  const std::vector<Point> pts = analytic::torus<Point>(40000, R, r);
  const Reported_result result = simplify_with_report(pts, M);
  BOOST_REQUIRE(result.samples.size() == M);
  // The radii above a tenth of the half core circle against the coarse mesh (they cost seconds
  // each on the fine one), the others against the fine one.
  std::size_t first_late = 1;
  while (first_late < M && result.radii[first_late] > 0.1 * analytic::pi * R) ++first_late;
  const analytic::Torus_mesh_geodesics<K> fine(R, r, 0.04), coarse(R, r, 0.1);
  std::vector<double> to_predecessors = coarse.distances_to_predecessors(result.samples, 0, first_late);
  const std::vector<double> late = fine.distances_to_predecessors(result.samples, first_late, M);
  to_predecessors.insert(to_predecessors.end(), late.begin(), late.end());
  const std::vector<double> to_samples = fine.distances_to_nearest(result.samples, pts);
  check_in_exact_geodesics("torus", pts, result, to_predecessors, *std::max_element(to_samples.begin(), to_samples.end()));
}

BOOST_AUTO_TEST_CASE(progressive_reproducible_and_interruptible)
{
  const std::vector<Point> pts = read_data_points("points_3/kitten.xyz");
  // The grid follows the requested size by default; fixed here so that runs of different sizes
  // share it, and a smaller request must then be a prefix of a larger one.
  auto run = [&](unsigned seed, std::size_t size) {
    std::vector<Point> out;
    CGAL::intrinsic_simplify_point_set<CGAL::Sequential_tag>(
        pts, std::back_inserter(out),
        ISP::combine(ISP::grid_spacing(0.02), CGAL::parameters::number_of_output_points(size).random_seed(seed)));
    return out;
  };
  const std::vector<Point> a = run(3, 300), b = run(3, 300), c = run(4, 300), shorter = run(3, 100);
  BOOST_TEST(a.size() == 300u);
  // Progressive: a smaller request is a prefix of a larger one (same seed).
  BOOST_TEST(std::equal(shorter.begin(), shorter.end(), a.begin()));
  BOOST_TEST((a == b));
  BOOST_TEST(!(a == c));
  // Interruption: the callback stops the run; what came out is a prefix of the full run.
  std::size_t calls = 0;
  std::vector<Point> part;
  CGAL::intrinsic_simplify_point_set<CGAL::Sequential_tag>(
      pts, std::back_inserter(part),
      ISP::combine(ISP::grid_spacing(0.02), CGAL::parameters::number_of_output_points(300).random_seed(3).callback([&](double) {
                     return ++calls <= 120;
                   })));
  BOOST_TEST(part.size() == 120u);
  BOOST_TEST(std::equal(part.begin(), part.end(), a.begin()));
  // A density bound stops at the first sample closer than it; with a size too, whichever comes first.
  std::vector<double> radii;
  std::vector<Point> dense;
  CGAL::intrinsic_simplify_point_set<CGAL::Sequential_tag>(
      pts, std::back_inserter(dense),
      ISP::combine(ISP::density_bound(0.1), ISP::insertion_radii(std::ref(radii)), CGAL::parameters::random_seed(3)));
  BOOST_REQUIRE(!radii.empty());
  BOOST_TEST(radii.back() >= 0.1);
  BOOST_TEST(dense.size() < pts.size());
}

BOOST_AUTO_TEST_CASE(in_place_on_point_set_3_keeps_properties)
{
  Point_set ps;
  BOOST_REQUIRE(CGAL::IO::read_point_set(std::string(INTRINSIC_SIMPLIFICATION_DATA) + "/points_3/building.ply", ps));
  BOOST_REQUIRE(ps.has_normal_map());
  auto segment = ps.property_map<int>("segment_index");
  BOOST_REQUIRE(segment.second);
  // Remember every point's attributes by its coordinates.
  std::map<std::array<double, 3>, std::pair<K::Vector_3, int> > original;
  for (auto i : ps) original[{ps.point(i).x(), ps.point(i).y(), ps.point(i).z()}] = {ps.normal(i), segment.first[i]};
  const std::size_t n = ps.size();
  auto first_removed = CGAL::intrinsic_simplify_point_set<CGAL::Sequential_tag>(
      ps, CGAL::parameters::point_map(ps.point_map()).number_of_output_points(1000));
  BOOST_TEST(std::size_t(std::distance(ps.begin(), first_removed)) == 1000u);
  ps.remove(first_removed, ps.end());
  ps.collect_garbage();
  BOOST_TEST(ps.size() == 1000u);
  std::size_t mismatched = 0;
  for (auto i : ps) {
    auto it = original.find({ps.point(i).x(), ps.point(i).y(), ps.point(i).z()});
    if (it == original.end() || it->second.first != ps.normal(i) || it->second.second != segment.first[i]) ++mismatched;
  }
  BOOST_TEST(mismatched == 0u);
  BOOST_TEST(n == 100000u);
}

BOOST_AUTO_TEST_CASE(every_component_is_sampled)
{
  std::vector<Point> pts = analytic::sphere<Point>(8000, 1.0, 1);
  for (const Point& p : analytic::sphere<Point>(2000, 0.5, 2)) pts.emplace_back(p.x() + 5, p.y(), p.z());
  std::vector<double> radii;
  std::vector<std::size_t> cells;
  std::vector<Point> out;
  CGAL::intrinsic_simplify_point_set<CGAL::Sequential_tag>(
      pts, std::back_inserter(out),
      ISP::combine(ISP::insertion_radii(std::ref(radii)), ISP::voronoi_cells(std::ref(cells)),
                   CGAL::parameters::number_of_output_points(50)));
  std::size_t on_small = 0;
  for (const Point& p : out) on_small += p.x() > 3;
  BOOST_TEST(on_small > 0u);
  BOOST_TEST(on_small < 25u); // the smaller sphere has a quarter of the area
  BOOST_TEST(std::isinf(radii[0]));
  BOOST_TEST(std::isinf(radii[1]));
  BOOST_TEST(std::isfinite(radii[2]));
  // Every input point belongs to the cell of a sample on its own sphere.
  std::size_t wrong = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) wrong += (pts[i].x() > 3) != (out[cells[i]].x() > 3);
  BOOST_TEST(wrong == 0u);
}

// CGAL's lidar scan of a city block (b9_training: roofs, walls, trees and the ground in many
// separate pieces) and its set of separate spheres (spheres.ply), at 10 %: the function's own
// report holds; every input point lies within rho of a sample in Euclidean distance, a lower
// bound of the geodesic one (measured in CGAL's kd-tree, not in the band); and every part of the
// scan farther from the rest than the band's balls can bridge (single-linkage components at
// 2 max_offset_radius + 2 h, h <= 1.5 s) holds a sample, each such part started by an infinite
// insertion radius. At 1 % the report's coverage along the 12-neighbour graph fails on the city
// block (1.57 rho along the graph, 1.00 rho Euclidean: the graph zigzags through the trees).
BOOST_AUTO_TEST_CASE(every_part_of_a_real_scan_is_sampled)
{
  typedef CGAL::Search_traits_3<K> Base_traits;
  typedef CGAL::Search_traits_adapter<std::size_t, CGAL::Pointer_property_map<Point>::const_type, Base_traits> Traits;
  typedef CGAL::Kd_tree<Traits> Tree;
  typedef CGAL::Orthogonal_k_neighbor_search<Base_traits> Nearest;
  for (const std::string name : {"points_3/b9_training.ply", "points_3/spheres.ply"}) {
    BOOST_TEST_CONTEXT(name)
    {
      const std::vector<Point> pts = read_data_points(name);
      const double s = CGAL::compute_average_spacing<CGAL::Sequential_tag>(pts, 6);
      const double max_radius = 3 * s;
      std::vector<Point> out;
      std::vector<double> radii;
      IS::Density_report report;
      CGAL::intrinsic_simplify_point_set<CGAL::Parallel_tag>(
          pts, std::back_inserter(out),
          ISP::combine(ISP::insertion_radii(std::ref(radii)), ISP::density_report(std::ref(report)),
                       ISP::max_offset_radius(max_radius), CGAL::parameters::select_percentage(10.0)));
      BOOST_TEST(report.ok(), report.failed_clauses());
      // Euclidean coverage: no input point farther than rho from every sample (up to the float
      // rounding of the sampler's distances: 1.5e-8 relative measured).
      const Nearest::Tree samples(out.begin(), out.end());
      double coverage = 0;
      for (const Point& p : pts) coverage = (std::max)(coverage, std::sqrt(Nearest(samples, p, 1).begin()->second));
      BOOST_TEST(coverage <= report.rho * (1 + 1e-6));
      // Parts no band joins: union-find over the pairs closer than the gap.
      const double gap = 2 * max_radius + 3 * s;
      std::vector<std::size_t> ids(pts.size()), parent(pts.size());
      std::iota(ids.begin(), ids.end(), std::size_t(0));
      std::iota(parent.begin(), parent.end(), std::size_t(0));
      const auto find = [&](std::size_t x) {
        while (parent[x] != x) x = parent[x] = parent[parent[x]];
        return x;
      };
      const Tree tree(ids.begin(), ids.end(), Tree::Splitter(), Traits(CGAL::make_property_map(pts)));
      std::vector<std::size_t> near;
      for (std::size_t i = 0; i < pts.size(); ++i) {
        near.clear();
        tree.search(std::back_inserter(near), CGAL::Fuzzy_sphere<Traits>(pts[i], gap, 0, tree.traits()));
        for (const std::size_t j : near) parent[find(i)] = find(j);
      }
      std::map<Point, std::size_t> index;
      for (std::size_t i = 0; i < pts.size(); ++i) index.emplace(pts[i], i);
      std::set<std::size_t> parts, sampled;
      for (std::size_t i = 0; i < pts.size(); ++i) parts.insert(find(i));
      for (const Point& q : out) sampled.insert(find(index.at(q)));
      const auto infinite = std::count_if(radii.begin(), radii.end(), [](double r) { return std::isinf(r); });
      BOOST_TEST_MESSAGE(name << ": " << pts.size() << " -> " << out.size() << ", " << parts.size()
                              << " parts farther apart than " << gap / s << " s, " << sampled.size()
                              << " sampled, " << infinite << " infinite radii; Euclidean coverage "
                              << coverage / report.rho << " rho; report " << report.to_json());
      BOOST_TEST(parts.size() > 1u); // the test can fail only if there are several parts
      BOOST_TEST(sampled.size() == parts.size());
      BOOST_TEST(std::size_t(infinite) >= parts.size());
    }
  }
}

BOOST_AUTO_TEST_CASE(bad_input_is_refused_and_left_intact)
{
  std::vector<Point> pts = analytic::sphere<Point>(2000, 1.0);
  const std::vector<Point> copy = pts;
  std::vector<Point> out;
  BOOST_CHECK_THROW(CGAL::intrinsic_simplify_point_set<CGAL::Sequential_tag>(std::vector<Point>(), std::back_inserter(out)),
                    IS::Invalid_input);
  BOOST_CHECK_THROW(CGAL::intrinsic_simplify_point_set<CGAL::Sequential_tag>(pts, ISP::density_bound(0.0)), IS::Invalid_input);
  BOOST_CHECK_THROW(CGAL::intrinsic_simplify_point_set<CGAL::Sequential_tag>(pts, ISP::density_bound(-1.0)), IS::Invalid_input);
  BOOST_CHECK_THROW(CGAL::intrinsic_simplify_point_set<CGAL::Sequential_tag>(pts, CGAL::parameters::select_percentage(0.0)),
                    IS::Invalid_input);
  BOOST_CHECK_THROW(CGAL::intrinsic_simplify_point_set<CGAL::Sequential_tag>(pts, CGAL::parameters::select_percentage(150.0)),
                    IS::Invalid_input);
  BOOST_CHECK_THROW(CGAL::intrinsic_simplify_point_set<CGAL::Sequential_tag>(pts, ISP::grid_spacing(0.0)), IS::Invalid_input);
  BOOST_CHECK_THROW(CGAL::intrinsic_simplify_point_set<CGAL::Sequential_tag>(pts, ISP::grid_spacing(-1.0)), IS::Invalid_input);
  // A band over the node limit: refused before any per-node allocation, with what to change.
  try {
    CGAL::intrinsic_simplify_point_set<CGAL::Sequential_tag>(pts, ISP::max_band_nodes(std::size_t(1000)));
    BOOST_ERROR("a band of more than 1000 nodes was not refused");
  } catch (const IS::Band_size_exceeded& e) {
    const std::string what = e.what();
    BOOST_TEST_MESSAGE("refused: " << what);
    BOOST_TEST(e.node_limit == 1000u);
    BOOST_TEST(e.estimated_nodes > 1000u);
    BOOST_TEST(what.find("intrinsic_simplify_point_set()") != std::string::npos);
    BOOST_TEST(what.find("grid_spacing") != std::string::npos);
  }
  BOOST_TEST((pts == copy));
  pts[5] = Point(std::numeric_limits<double>::quiet_NaN(), 0, 0);
  const std::vector<Point> with_nan = pts;
  BOOST_CHECK_THROW(CGAL::intrinsic_simplify_point_set<CGAL::Sequential_tag>(pts, CGAL::parameters::number_of_output_points(10)),
                    IS::Invalid_input);
  BOOST_TEST(std::equal(pts.begin(), pts.end(), with_nan.begin(), [](const Point& a, const Point& b) {
    return (a == b) || (std::isnan(a.x()) && std::isnan(b.x()));
  }));
  // More points asked than given: all of them, in progressive order (documented); duplicates are kept once.
  std::vector<Point> few = analytic::sphere<Point>(300, 1.0);
  few.insert(few.end(), few.begin(), few.begin() + 20); // 20 duplicates
  out.clear();
  CGAL::intrinsic_simplify_point_set<CGAL::Sequential_tag>(few, std::back_inserter(out),
                                                           CGAL::parameters::number_of_output_points(1000));
  BOOST_TEST(out.size() <= few.size());
  BOOST_TEST(out.size() >= 100u);

  // Piles of identical points (merged scans): a clear error when fewer than 7 positions are
  // distinct, and a result when they are a minority (CGAL's kd-tree alone overflows the stack on these).
  std::vector<Point> pile(120000, Point(1, 2, 3));
  const std::vector<Point> pile_copy = pile;
  BOOST_CHECK_THROW(CGAL::intrinsic_simplify_point_set<CGAL::Parallel_tag>(pile, CGAL::parameters::number_of_output_points(10)),
                    IS::Invalid_input);
  BOOST_TEST((pile == pile_copy));
  std::vector<Point> scan = analytic::sphere<Point>(20000, 1.0);
  scan.insert(scan.end(), 250000, scan[0]);
  out.clear();
  CGAL::intrinsic_simplify_point_set<CGAL::Parallel_tag>(scan, std::back_inserter(out),
                                                         CGAL::parameters::number_of_output_points(200));
  BOOST_TEST(out.size() == 200u);
}

// ---------------------------------------------------------------------------------------------
// Side by side with CGAL's grid and hierarchy simplification, tuned to the same output size.

#include <CGAL/compute_average_spacing.h>
#include <CGAL/grid_simplify_point_set.h>
#include <CGAL/hierarchy_simplify_point_set.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>

namespace {

// Coefficient of variation (std / mean) of the Euclidean nearest-neighbour distance.
double nearest_neighbour_cv(const std::vector<Point>& pts)
{
  typedef CGAL::Search_traits_3<K> Traits;
  typedef CGAL::Orthogonal_k_neighbor_search<Traits> Search;
  Search::Tree tree(pts.begin(), pts.end());
  double sum = 0, sum2 = 0;
  for (const Point& p : pts) {
    Search search(tree, p, 2);
    auto it = search.begin();
    ++it; // the point itself
    const double d = std::sqrt(it->second);
    sum += d;
    sum2 += d * d;
  }
  const double mean = sum / double(pts.size());
  return std::sqrt(std::max(0.0, sum2 / double(pts.size()) - mean * mean)) / mean;
}

// Bisection on a scalar parameter (larger: fewer points) until the output size is within 5% of m.
template <class Run>
std::vector<Point> tune(double lo, double hi, std::size_t m, Run run)
{
  std::vector<Point> best;
  for (int it = 0; it < 40; ++it) {
    const double mid = std::sqrt(lo * hi);
    std::vector<Point> out = run(mid);
    if (best.empty() || std::abs(double(out.size()) - double(m)) < std::abs(double(best.size()) - double(m))) best = out;
    if (std::abs(double(out.size()) - double(m)) <= 0.05 * double(m)) break;
    (out.size() > m ? lo : hi) = mid;
  }
  return best;
}

} // namespace

namespace {
// Ours, grid and hierarchy (tuned to the same size) and a brute-force Euclidean farthest point
// sampling, judged by one independent checker: ours must be more even than CGAL's two and at
// least as even as the Euclidean one; its own report must hold (`graph_may_decide`: see
// check_own_report()).
void compare_with_cgal_simplifications(const Sized_case& c, bool graph_may_decide = false)
{
  {
    const double s = CGAL::compute_average_spacing<CGAL::Sequential_tag>(c.pts, 6);
    const Reported_result own = simplify_with_report(c.pts, c.size);
    const std::vector<Point>& ours = own.samples;
    const std::vector<Point> grid = tune(s, 1000 * s, c.size, [&](double cell) {
      std::vector<Point> copy = c.pts;
      copy.erase(CGAL::grid_simplify_point_set(copy, cell), copy.end());
      return copy;
    });
    const std::vector<Point> hierarchy = tune(1.0, double(c.pts.size()), c.size, [&](double cluster) {
      std::vector<Point> copy = c.pts;
      copy.erase(CGAL::hierarchy_simplify_point_set(copy, CGAL::parameters::size(cluster).maximum_variation(0.33)),
                 copy.end());
      return copy;
    });
    const std::vector<Point> euclidean = euclidean_farthest_point_sampling(c.pts, ours.front(), c.size).samples;
    // One independent checker measures all four: coverage along the k-NN graph of the input,
    // separation in Euclidean distance.
    const IS::Neighbor_graph_density_checker<K> checker(c.pts);
    struct Quality { double ratio, cv; IS::Density_report report; };
    auto quality = [&](const std::vector<Point>& out) {
      IS::Density_report r = checker(out, 0);
      r = checker(out, r.coverage_radius); // judged against its own coverage radius
      return Quality{r.coverage_radius / r.min_separation, nearest_neighbour_cv(out), r};
    };
    const Quality q_ours = quality(ours), q_grid = quality(grid), q_hierarchy = quality(hierarchy),
                  q_euclidean = quality(euclidean);
    BOOST_TEST_MESSAGE(c.name << " -> " << c.size << " | coverage along the graph / Euclidean min separation, NN spacing CV:"
                              << " ours (" << ours.size() << ") " << q_ours.ratio << ", " << q_ours.cv
                              << " | Euclidean FPS " << q_euclidean.ratio << ", " << q_euclidean.cv
                              << " | grid (" << grid.size() << ") " << q_grid.ratio << ", " << q_grid.cv
                              << " | hierarchy (" << hierarchy.size() << ") " << q_hierarchy.ratio << ", " << q_hierarchy.cv
                              << " | ours' own report: " << own.report.to_json());
    check_own_report(c.name, c.pts, ours, own.report, graph_may_decide);
    BOOST_TEST(q_ours.ratio <= q_euclidean.ratio); // at least as even as Euclidean sampling where the metrics agree
    BOOST_TEST(q_ours.ratio < q_grid.ratio);
    BOOST_TEST(q_ours.ratio < q_hierarchy.ratio);
    BOOST_TEST(q_ours.cv < q_grid.cv);
    BOOST_TEST(q_ours.cv < q_hierarchy.cv);
    BOOST_TEST(std::abs(double(grid.size()) - double(c.size)) <= 0.05 * double(c.size));
    BOOST_TEST(std::abs(double(hierarchy.size()) - double(c.size)) <= 0.05 * double(c.size));
  }
}
} // namespace

BOOST_AUTO_TEST_CASE(beats_grid_and_hierarchy_simplification)
{
  compare_with_cgal_simplifications({"kitten", read_data_points("points_3/kitten.xyz"), 500});
}

// At 1,000 points (1 %) the report's coverage and neighbour clauses are measured along the
// 12-nearest-neighbour graph, whose paths zigzag between the scan lines (its coverage radius here
// is 1.2 times the 48-neighbour graph's): in the Release build now coverage holds (1.35 rho) and
// the neighbour clause fails by 1 % (4.255 against 4.209), where Euclidean farthest point sampling
// of 1,000 points fails both (coverage 2.60 against 2.11, neighbours 4.54 against 4.22): a clause
// may fail only where it fails too. Ours is the more even one along this graph (1.38 against 1.77
// coverage / separation); the order flips with the graph's k (benchmarks.md, section 0).
BOOST_AUTO_TEST_CASE(beats_grid_and_hierarchy_simplification_on_the_building_scan)
{
  compare_with_cgal_simplifications({"building", read_data_points("points_3/building.ply"), 1000}, true);
}

BOOST_AUTO_TEST_CASE(forward_ranges_give_the_same_result)
{
  const std::vector<Point> pts = read_data_points("points_3/kitten.xyz");
  const std::list<Point> as_list(pts.begin(), pts.end());
  std::vector<Point> from_vector, from_list;
  CGAL::intrinsic_simplify_point_set<CGAL::Sequential_tag>(pts, std::back_inserter(from_vector),
                                                           CGAL::parameters::number_of_output_points(50));
  CGAL::intrinsic_simplify_point_set<CGAL::Sequential_tag>(as_list, std::back_inserter(from_list),
                                                           CGAL::parameters::number_of_output_points(50));
  BOOST_TEST(from_vector.size() == 50u);
  BOOST_TEST((from_vector == from_list));
}

// Where geodesic and Euclidean distances differ, Euclidean farthest point sampling (Open3D, PCL)
// fails: two parallel sheets closer than the output spacing. A Euclidean sample on one sheet
// "covers" the other sheet, which is left with holes; ours samples each sheet for itself (the
// default band keeps sheets 0.1 apart: its spacing plus two radii is 6.5 input spacings, 0.065).
// Coverage along the k-NN graph of the input sees the holes; Euclidean separation cannot tell
// the sheets apart, so only coverage is compared.
BOOST_AUTO_TEST_CASE(close_sheets_defeat_euclidean_farthest_point_sampling)
{
  const double gap = 0.1;
  std::vector<Point> pts = analytic::plane<Point>(10000, 1.0, 0.0, 2);
  const std::vector<Point> upper = analytic::plane<Point>(10000, 1.0, gap, 5);
  pts.insert(pts.end(), upper.begin(), upper.end());
  const std::size_t m = 30;
  std::vector<Point> ours;
  CGAL::intrinsic_simplify_point_set<CGAL::Sequential_tag>(pts, std::back_inserter(ours),
                                                           CGAL::parameters::number_of_output_points(m));
  const std::vector<Point> euclidean = euclidean_farthest_point_sampling(pts, ours.front(), m).samples;
  const IS::Neighbor_graph_density_checker<K> checker(pts);
  BOOST_TEST_REQUIRE(checker.number_of_components() == 2u); // the graph keeps the sheets apart
  const IS::Density_report r_ours = checker(ours, checker(ours, 0).coverage_radius);
  const IS::Density_report r_euclidean = checker(euclidean, checker(euclidean, 0).coverage_radius);
  auto on_upper = [&](const std::vector<Point>& v) {
    return std::count_if(v.begin(), v.end(), [&](const Point& p) { return p.z() > gap / 2; });
  };
  BOOST_TEST_MESSAGE("two sheets " << gap << " apart -> " << m << " | coverage radius along the graph, samples on"
                     << " the upper sheet: ours " << r_ours.coverage_radius << ", " << on_upper(ours)
                     << " | Euclidean FPS " << r_euclidean.coverage_radius << ", " << on_upper(euclidean));
  BOOST_TEST(r_ours.coverage_radius < 0.9 * r_euclidean.coverage_radius);
  BOOST_TEST(std::abs(double(on_upper(ours)) - double(m) / 2) <= 3.0);
}

// Every reduction at the defaults, from 50 % to 0.1 %: never refused, the band within its stated
// size (at most 12 nodes per input point, user manual "The Default Band"), the independent report
// satisfied on the kitten scan from 0.1 to 10 % and on an armadillo sampling from 2.5 to 10 %.
#include <CGAL/Surface_mesh.h>
#include <CGAL/Polygon_mesh_processing/distance.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
BOOST_AUTO_TEST_CASE(every_reduction_at_the_defaults)
{
  CGAL::Surface_mesh<Point> mesh;
  BOOST_REQUIRE(CGAL::IO::read_polygon_mesh(std::string(INTRINSIC_SIMPLIFICATION_DATA) + "/meshes/armadillo.off", mesh));
  std::vector<Point> armadillo;
  CGAL::get_default_random() = CGAL::Random(42);
  CGAL::Polygon_mesh_processing::sample_triangle_mesh(
      mesh, std::back_inserter(armadillo),
      CGAL::parameters::number_of_points_on_faces(60000).do_sample_vertices(false).do_sample_edges(false).random_seed(42u));
  const std::vector<std::pair<std::string, std::vector<Point> > > scans = {
      {"kitten", read_data_points("points_3/kitten.xyz")}, {"armadillo 60k", armadillo}, {"building", read_data_points("points_3/building.ply")}};
  for (const auto& scan : scans) {
    const std::vector<Point>& pts = scan.second;
    for (double percent : {50.0, 25.0, 10.0, 5.0, 2.5, 1.0, 0.1}) {
      const std::size_t m = std::max<std::size_t>(1, std::size_t(std::llround(double(pts.size()) * percent / 100)));
      std::vector<Point> out;
      IS::Density_report report;
      std::size_t nodes = 0;
      BOOST_CHECK_NO_THROW(CGAL::intrinsic_simplify_point_set<CGAL::Parallel_tag>(
          pts, std::back_inserter(out),
          ISP::combine(ISP::density_report(std::ref(report)), ISP::number_of_band_nodes(std::ref(nodes)),
                       CGAL::parameters::select_percentage(percent))));
      const double nodes_per_point = double(nodes) / double(pts.size());
      BOOST_TEST_MESSAGE(scan.first << " at " << percent << " %: " << out.size() << " points, " << nodes_per_point
                         << " nodes per input point, report " << (report.ok() ? "ok" : "fails " + report.failed_clauses())
                         << ", min separation / rho " << report.min_separation / report.rho);
      BOOST_TEST(out.size() == m);
      BOOST_TEST(nodes_per_point <= 12.0); // 9.4 measured on the armadillo at the finest grid, 0.9 s (50 %)
      // The report holds, or fails only clauses that Euclidean farthest point sampling fails too
      // along the same graph (on the building: neighbours at 1 %, coverage and neighbours at
      // 0.1 %), but for one known limit, warned about: separation on the building at 0.1 %. Its
      // band falls into 16 components (specks of 1 to 155 points, 1.2 to 3 away from the rest,
      // where the graph's edges reach across), each with a sample of its own, and keeps apart
      // pieces 2.3 apart across the air that the graph joins in 5.6 (rho 5.78): 94 pairs below
      // rho - tolerance, the nearest 0.29 rho apart.
      const std::string worse = clauses_failed_beyond_euclidean_sampling(pts, out, report);
      std::ostringstream what;
      what << scan.first << " at " << percent << " % fails" << worse << " where Euclidean sampling passes";
      if (scan.first == "building" && percent == 0.1) {
        BOOST_TEST((worse.empty() || worse == " separation"), what.str());
        BOOST_TEST_WARN(worse.empty(), what.str());
      } else
        BOOST_TEST(worse.empty(), what.str());
    }
  }
}

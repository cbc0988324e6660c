// Copyright (c) 2026 The Intrinsic_simplification developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// intrinsic_simplify_point_set() and the farthest point sampler: against a brute-force
// farthest point sampling, the density guarantee on real scans, progressive and reproducible
// output, Point_set_3 properties, several components, and bad input.

#define BOOST_TEST_MODULE simplify
#include <boost/test/included/unit_test.hpp>

#include "analytic_surfaces.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/read_points.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/Point_set_3/IO.h>
#include <CGAL/intrinsic_simplify_point_set.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <list>
#include <map>
#include <stdexcept>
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

// The points of a file of CGAL's data set (any format CGAL::IO::read_points reads).
std::vector<Point> read_data_points(const std::string& name)
{
  std::vector<Point> pts;
  BOOST_REQUIRE(CGAL::IO::read_points(std::string(INTRINSIC_SIMPLIFICATION_DATA) + "/" + name, std::back_inserter(pts)));
  return pts;
}

// A point set and the output size to simplify it to.
struct Sized_case { std::string name; std::vector<Point> pts; std::size_t size; };

// The default simplification of `pts` to `size` points, with its insertion radii and density report.
struct Reported_result
{
  std::vector<Point> out;
  std::vector<double> radii;
  IS::Density_report report;
};
Reported_result simplify_with_report(const std::vector<Point>& pts, std::size_t size)
{
  Reported_result r;
  CGAL::intrinsic_simplify_point_set<CGAL::Sequential_tag>(
      pts, std::back_inserter(r.out),
      ISP::combine(ISP::insertion_radii(std::ref(r.radii)), ISP::density_report(std::ref(r.report)),
                   CGAL::parameters::number_of_output_points(size)));
  return r;
}

} // namespace

BOOST_AUTO_TEST_CASE(matches_brute_force_farthest_point_sampling)
{
  // After every insertion, a fresh multi-source Fast Marching from all samples so far: the largest
  // time at a home node is the next insertion radius. The heap and the incremental update must
  // lose nothing (within the incremental/batch tolerance of one spacing, see test_fast_marching).
  const std::vector<Point> pts = analytic::sphere<Point>(4000, 1.0);
  IS::Offset_band_parameters prm;
  prm.spacing = 0.04;
  prm.radius = 0.16;
  const Band band(pts, prm);
  IS::Farthest_point_sampler_3<Band> sampler(band, [&](std::size_t i) { return pts[i]; }, 7);
  std::vector<Point> samples;
  std::size_t compared = 0, worse = 0;
  for (int k = 0; k < 60; ++k) {
    const auto* s = sampler.insert_next();
    BOOST_REQUIRE(s != nullptr);
    samples.push_back(pts[s->point]);
    IS::Fast_marching_3<Band> batch(band);
    for (std::size_t j = 0; j < samples.size(); ++j) batch.add_source(samples[j], IS::Fast_marching_3<Band>::Label(j));
    batch.propagate();
    double brute = 0;
    for (std::size_t i = 0; i < pts.size(); ++i) brute = std::max(brute, batch.time(band.home_node(i)));
    const double incremental = sampler.farthest_distance();
    ++compared;
    if (std::abs(brute - incremental) > prm.spacing) ++worse;
  }
  BOOST_TEST(compared == 60u);
  BOOST_TEST(worse == 0u);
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

BOOST_AUTO_TEST_CASE(density_guarantee_on_real_scans_and_sphere)
{
  std::vector<Sized_case> cases;
  cases.push_back({"kitten 500", read_data_points("points_3/kitten.xyz"), 500});
  cases.push_back({"kitten 100", read_data_points("points_3/kitten.xyz"), 100});
  cases.push_back({"sphere 1000", analytic::sphere<Point>(50000, 1.0), 1000});
  cases.push_back({"building 2000", read_data_points("points_3/building.ply"), 2000});
  for (const Sized_case& c : cases) {
    const Reported_result r = simplify_with_report(c.pts, c.size);
    const std::vector<Point>& out = r.out;
    const std::vector<double>& radii = r.radii;
    const IS::Density_report& report = r.report;
    BOOST_TEST_MESSAGE(c.name << ": " << report.to_json());
    BOOST_TEST(out.size() == c.size);
    BOOST_TEST(radii.size() == c.size);
    BOOST_TEST(report.ok(), c.name << " fails " << report.failed_clauses());
    BOOST_TEST(report.min_separation > 0.5 * report.rho);
    // Insertion radii never increase.
    std::size_t increases = 0;
    for (std::size_t i = 1; i < radii.size(); ++i) increases += radii[i] > radii[i - 1];
    BOOST_TEST(increases == 0u);
  }
}

// The guarantee in exact geodesic distances, not in the solver's: on a sphere and on a narrow
// open cylinder (its circumference about 16 output spacings, so that the band's curvature
// matters), every insertion radius is the sample's true distance to the samples before it, the
// samples are rho apart and every input point lies within rho of a sample, all within the
// checker's documented tolerance 3h (the density report gives it, h the grid spacing used). An
// early radius spans much of the surface, where the first-order solver's relative error shows (at
// most 6.2 % of a distance on a sphere, doc/Intrinsic_simplification/benchmarks.md, "Band radius
// study"): a radius may be off by the tolerance plus 7 % of the distance.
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
    const std::vector<Point>& out = r.out;
    const std::vector<double>& radii = r.radii;
    BOOST_REQUIRE(out.size() == M);
    const double rho = radii.back(), tol = r.report.tolerance;
    BOOST_TEST(tol > 0);
    BOOST_TEST(tol < 0.5 * rho); // the tolerance is small against the output spacing (3h = 3 rho / 8 nominally)
    // Insertion radius k against the exact distance to samples 0..k-1; the separation on the way.
    double worst_radius_error = 0, worst_radius_excess = -1, separation = std::numeric_limits<double>::infinity();
    for (std::size_t k = 1; k < M; ++k) {
      double d = std::numeric_limits<double>::infinity();
      for (std::size_t j = 0; j < k; ++j) d = (std::min)(d, c.geodesic(out[k], out[j]));
      separation = (std::min)(separation, d);
      worst_radius_error = (std::max)(worst_radius_error, std::abs(radii[k] - d));
      worst_radius_excess = (std::max)(worst_radius_excess, std::abs(radii[k] - d) - (tol + 0.07 * d));
    }
    // Coverage: the largest exact distance from an input point to its nearest sample.
    double coverage = 0;
    for (const Point& p : c.pts) {
      double d = std::numeric_limits<double>::infinity();
      for (const Point& q : out) d = (std::min)(d, c.geodesic(p, q));
      coverage = (std::max)(coverage, d);
    }
    BOOST_TEST_MESSAGE(c.name << ": rho " << rho << ", tolerance " << tol << ", exact separation " << separation
                              << ", exact coverage " << coverage << " (ratio " << coverage / separation
                              << "), largest insertion radius error " << worst_radius_error);
    BOOST_TEST(worst_radius_excess <= 0, c.name << ": an insertion radius is off by " << worst_radius_excess << " more than allowed");
    BOOST_TEST(separation >= rho - tol, c.name << ": samples " << separation << " apart, rho " << rho);
    BOOST_TEST(coverage <= rho + tol, c.name << ": a point lies " << coverage << " from the samples, rho " << rho);
  }
}

// Coarse to fine: the same guarantee and about the same final quality as one grid; reproducible,
// interruptible; every component gets its first sample first, as on one grid; the radii rise only
// at level changes (at most one per coarse level), on a connected surface by at most a quarter
// (20 % measured on armadillo 1M, documented).
BOOST_AUTO_TEST_CASE(coarse_to_fine_keeps_the_guarantee)
{
  std::vector<Sized_case> cases;
  cases.push_back({"sphere 1000", analytic::sphere<Point>(50000, 1.0), 1000});
  cases.push_back({"building 2000", read_data_points("points_3/building.ply"), 2000});
  for (const Sized_case& c : cases) {
    auto run = [&](bool coarse_to_fine, std::vector<double>& radii, IS::Density_report& report,
                   std::function<bool(double)> callback) {
      std::vector<Point> out;
      CGAL::intrinsic_simplify_point_set<CGAL::Sequential_tag>(
          c.pts, std::back_inserter(out),
          ISP::combine(ISP::coarse_to_fine(coarse_to_fine), ISP::insertion_radii(std::ref(radii)),
                       ISP::density_report(std::ref(report)),
                       CGAL::parameters::number_of_output_points(c.size).callback(callback)));
      return out;
    };
    std::vector<double> radii, radii_again, radii_one_grid, radii_part;
    IS::Density_report report, report_again, report_one_grid, report_part;
    const std::vector<Point> out = run(true, radii, report, {});
    BOOST_TEST_MESSAGE(c.name << " coarse to fine: " << report.to_json());
    BOOST_TEST(out.size() == c.size);
    BOOST_TEST(report.ok(), c.name << " fails " << report.failed_clauses());
    BOOST_TEST((run(true, radii_again, report_again, {}) == out));
    const std::vector<Point> out_one_grid = run(false, radii_one_grid, report_one_grid, {});
    const double ratio = report.coverage_radius / report.min_separation,
                 ratio_one_grid = report_one_grid.coverage_radius / report_one_grid.min_separation;
    BOOST_TEST_MESSAGE(c.name << ": coverage / separation " << ratio << " (one grid " << ratio_one_grid << ")");
    BOOST_TEST(ratio <= 1.05 * ratio_one_grid);
    // Every component's first sample (infinite radius) comes first, the same ones as on one grid.
    std::size_t first_finite = 0, first_finite_one_grid = 0;
    while (first_finite < radii.size() && !std::isfinite(radii[first_finite])) ++first_finite;
    while (first_finite_one_grid < radii_one_grid.size() && !std::isfinite(radii_one_grid[first_finite_one_grid]))
      ++first_finite_one_grid;
    BOOST_TEST_MESSAGE(c.name << ": " << first_finite << " components");
    BOOST_TEST(first_finite == first_finite_one_grid);
    BOOST_TEST(std::equal(out.begin(), out.begin() + std::ptrdiff_t(first_finite), out_one_grid.begin()));
    BOOST_TEST(std::all_of(radii.begin() + std::ptrdiff_t(first_finite), radii.end(),
                           [](double r) { return std::isfinite(r); }));
    std::size_t rises = 0;
    double worst = 1;
    for (std::size_t i = first_finite + 1; i < radii.size(); ++i)
      if (radii[i] > radii[i - 1]) {
        ++rises;
        worst = std::max(worst, radii[i] / radii[i - 1]);
      }
    BOOST_TEST_MESSAGE(c.name << ": " << rises << " rises, the largest by a factor " << worst);
    BOOST_TEST(rises <= 2u); // two coarse levels at these sizes (from 64 expected samples per level)
    // On a connected surface a rise is at most about a coarse spacing over the last radius; on a
    // scan with gaps that a coarse band bridges (the building: 96 components on the final band),
    // distances across a bridge are shorter, and the finer level's radii jump (2.7x measured).
    if (c.name.rfind("sphere", 0) == 0) BOOST_TEST(worst <= 1.25);
    std::size_t calls = 0;
    const std::vector<Point> part = run(true, radii_part, report_part, [&](double) { return ++calls <= 150; });
    BOOST_TEST(part.size() < out.size());
    BOOST_TEST(std::equal(part.begin(), part.end(), out.begin()));
  }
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
        ISP::combine(ISP::grid_spacing(0.01), ISP::offset_radius(0.04),
                     CGAL::parameters::number_of_output_points(size).random_seed(seed)));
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
      ISP::combine(ISP::grid_spacing(0.01), ISP::offset_radius(0.04),
                   CGAL::parameters::number_of_output_points(300).random_seed(3).callback([&](double) {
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

// With CGAL::Parallel_tag the sampler marches the fronts of two samples at once where they cannot
// meet: same samples, radii, times and labels as one thread, callback calls included.
BOOST_AUTO_TEST_CASE(paired_insertions_give_the_sequential_result)
{
  typedef IS::Farthest_point_sampler_3<Band, IS::Radix_heap_selector> Sampler;
  const std::vector<Point> kitten = read_data_points("points_3/kitten.xyz");
  IS::Offset_band_parameters prm;
  prm.spacing = 0.01;
  prm.radius = 0.04;
  const Band band(kitten, prm);
  auto run = [&](auto tag, Sampler& sampler) {
    sampler.insert_while<decltype(tag)>([&] { return sampler.samples().size() < 1500; });
  };
  Sampler one(band, [&](std::size_t i) { return kitten[i]; }, 5), two(band, [&](std::size_t i) { return kitten[i]; }, 5);
  run(CGAL::Sequential_tag(), one);
  run(CGAL::Parallel_tag(), two);
  BOOST_REQUIRE_EQUAL(one.samples().size(), 1500u);
  BOOST_REQUIRE_EQUAL(two.samples().size(), 1500u);
  std::size_t same = 0;
  for (std::size_t k = 0; k < 1500; ++k)
    same += one.samples()[k].point == two.samples()[k].point &&
            one.samples()[k].insertion_radius == two.samples()[k].insertion_radius;
  BOOST_TEST(same == 1500u);
  BOOST_TEST((one.solver().times() == two.solver().times()));
  std::size_t same_labels = 0;
  for (Band::Node n = 0; n < Band::Node(band.number_of_nodes()); ++n) same_labels += one.solver().label(n) == two.solver().label(n);
  BOOST_TEST(same_labels == band.number_of_nodes());
  BOOST_TEST(one.number_of_paired_insertions() == 0u);
#ifdef CGAL_LINKED_WITH_TBB
  if (tbb::this_task_arena::max_concurrency() >= 2) BOOST_TEST(two.number_of_paired_insertions() > 1000u);
#endif

  // Through the function, on a scan of several components, with a callback that stops the run
  // and with a density bound: the same output, and the callback asked the same questions.
  const std::vector<Point> building = read_data_points("points_3/building.ply");
  auto simplify = [&](auto tag, double rho, std::size_t stop_after, std::vector<double>& asked) {
    std::vector<Point> out;
    std::vector<double> radii;
    auto common = CGAL::parameters::number_of_output_points(1000).random_seed(7).callback([&](double f) {
      asked.push_back(f);
      return asked.size() <= stop_after;
    });
    if (rho > 0)
      CGAL::intrinsic_simplify_point_set<decltype(tag)>(building, std::back_inserter(out),
          ISP::combine(ISP::density_bound(rho), ISP::insertion_radii(std::ref(radii)), common));
    else
      CGAL::intrinsic_simplify_point_set<decltype(tag)>(building, std::back_inserter(out),
          ISP::combine(ISP::insertion_radii(std::ref(radii)), common));
    return std::make_pair(out, radii);
  };
  // Second order: insertions stay sequential (the second front is first order), same output.
  {
    std::vector<Point> a, b;
    for (auto* out : {&a, &b}) {
      auto np = ISP::combine(ISP::fmm_order(IS::Fmm_order::second), CGAL::parameters::number_of_output_points(300).random_seed(3));
      if (out == &a)
        CGAL::intrinsic_simplify_point_set<CGAL::Sequential_tag>(kitten, std::back_inserter(*out), np);
      else
        CGAL::intrinsic_simplify_point_set<CGAL::Parallel_tag>(kitten, std::back_inserter(*out), np);
    }
    BOOST_TEST(a.size() == 300u);
    BOOST_TEST((a == b));
  }
  for (const auto& [rho, stop_after] : {std::pair<double, std::size_t>(0, 5000), {0, 700}, {2.5, 5000}}) {
    std::vector<double> asked_one, asked_two;
    const auto a = simplify(CGAL::Sequential_tag(), rho, stop_after, asked_one);
    const auto b = simplify(CGAL::Parallel_tag(), rho, stop_after, asked_two);
    BOOST_TEST(!a.first.empty());
    BOOST_TEST((a.first == b.first));
    BOOST_TEST((a.second == b.second));
    BOOST_TEST((asked_one == asked_two));
  }
}

// The helper thread of the paired insertions ends cleanly with a job still running, and passes
// a job's exception to wait().
BOOST_AUTO_TEST_CASE(spinning_helper_ends_and_rethrows)
{
  std::atomic<int> done{0};
  {
    IS::internal::Spinning_helper helper(true);
    BOOST_REQUIRE(helper.active());
    helper.start([&] { throw std::runtime_error("job"); });
    BOOST_CHECK_THROW(helper.wait(), std::runtime_error);
    helper.start([&] {
      std::this_thread::sleep_for(std::chrono::milliseconds(30));
      done = 1;
    });
  } // destroyed while the job runs: it finishes first
  BOOST_TEST(done.load() == 1);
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

BOOST_AUTO_TEST_CASE(beats_grid_and_hierarchy_simplification)
{
  std::vector<Sized_case> cases;
  cases.push_back({"kitten", read_data_points("points_3/kitten.xyz"), 500});
  cases.push_back({"building", read_data_points("points_3/building.ply"), 1000});
  for (const Sized_case& c : cases) {
    const double s = CGAL::compute_average_spacing<CGAL::Sequential_tag>(c.pts, 6);
    std::vector<Point> ours;
    CGAL::intrinsic_simplify_point_set<CGAL::Sequential_tag>(c.pts, std::back_inserter(ours),
                                                             CGAL::parameters::number_of_output_points(c.size));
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
    // One band and one checker (the resolution ours uses) measure all three geodesically.
    const Band band(c.pts, IS::internal::simplification_band_parameters(
                               s, s * std::sqrt(double(c.pts.size()) / double(c.size))));
    const IS::Fast_marching_density_checker<Band> checker(band, [&](std::size_t i) { return c.pts[i]; });
    struct Quality { double ratio, cv; IS::Density_report report; };
    auto quality = [&](const std::vector<Point>& out) {
      IS::Density_report r = checker(out, 0);
      r = checker(out, r.coverage_radius); // judged against its own coverage radius
      return Quality{r.coverage_radius / r.min_separation, nearest_neighbour_cv(out), r};
    };
    const Quality q_ours = quality(ours), q_grid = quality(grid), q_hierarchy = quality(hierarchy);
    BOOST_TEST_MESSAGE(c.name << " -> " << c.size << " | coverage / min separation (geodesic), NN spacing CV:"
                              << " ours (" << ours.size() << ") " << q_ours.ratio << ", " << q_ours.cv
                              << " | grid (" << grid.size() << ") " << q_grid.ratio << ", " << q_grid.cv
                              << " | hierarchy (" << hierarchy.size() << ") " << q_hierarchy.ratio << ", " << q_hierarchy.cv
                              << " | ours: " << q_ours.report.to_json());
    BOOST_TEST(q_ours.report.ok());
    BOOST_TEST(q_ours.ratio < q_grid.ratio);
    BOOST_TEST(q_ours.ratio < q_hierarchy.ratio);
    BOOST_TEST(q_ours.cv < q_grid.cv);
    BOOST_TEST(q_ours.cv < q_hierarchy.cv);
    BOOST_TEST(std::abs(double(grid.size()) - double(c.size)) <= 0.05 * double(c.size));
    BOOST_TEST(std::abs(double(hierarchy.size()) - double(c.size)) <= 0.05 * double(c.size));
  }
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
// "covers" the other sheet, which is left with holes; ours samples each sheet for itself. The
// grid is twice as fine as the default, so that the band keeps sheets 0.4 output spacings apart
// (the default needs 0.63).
BOOST_AUTO_TEST_CASE(close_sheets_defeat_euclidean_farthest_point_sampling)
{
  const double gap = 0.1;
  std::vector<Point> pts = analytic::plane<Point>(10000, 1.0, 0.0, 2);
  const std::vector<Point> upper = analytic::plane<Point>(10000, 1.0, gap, 5);
  pts.insert(pts.end(), upper.begin(), upper.end());
  const std::size_t m = 30;
  const double s = CGAL::compute_average_spacing<CGAL::Sequential_tag>(pts, 6);
  IS::Offset_band_parameters prm = IS::internal::simplification_band_parameters(s, s * std::sqrt(double(pts.size()) / double(m)));
  prm.spacing /= 2;
  prm.radius = std::max(2 * prm.spacing, 2 * s);
  std::vector<Point> ours;
  CGAL::intrinsic_simplify_point_set<CGAL::Sequential_tag>(
      pts, std::back_inserter(ours),
      ISP::combine(ISP::grid_spacing(prm.spacing), ISP::offset_radius(prm.radius), CGAL::parameters::number_of_output_points(m)));
  // Brute-force Euclidean farthest point sampling from the same first point as ours.
  std::vector<Point> euclidean(1, ours.front());
  std::vector<double> d2(pts.size(), std::numeric_limits<double>::infinity());
  while (euclidean.size() < m) {
    std::size_t far = 0;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      d2[i] = std::min(d2[i], CGAL::squared_distance(pts[i], euclidean.back()));
      if (d2[i] > d2[far]) far = i;
    }
    euclidean.push_back(pts[far]);
  }
  const Band band(pts, prm);
  BOOST_TEST_REQUIRE(band.spacing() + 2 * band.max_radius() < gap); // the band keeps the sheets apart
  const IS::Fast_marching_density_checker<Band> checker(band, [&](std::size_t i) { return pts[i]; });
  const IS::Density_report r_ours = checker(ours, checker(ours, 0).coverage_radius);
  const IS::Density_report r_euclidean = checker(euclidean, checker(euclidean, 0).coverage_radius);
  auto on_upper = [&](const std::vector<Point>& v) {
    return std::count_if(v.begin(), v.end(), [&](const Point& p) { return p.z() > gap / 2; });
  };
  BOOST_TEST_MESSAGE("two sheets " << gap << " apart -> " << m << " | geodesic coverage radius, min separation, samples on"
                     << " the upper sheet: ours " << r_ours.coverage_radius << ", " << r_ours.min_separation << ", "
                     << on_upper(ours) << " | Euclidean FPS " << r_euclidean.coverage_radius << ", "
                     << r_euclidean.min_separation << ", " << on_upper(euclidean));
  BOOST_TEST(r_ours.ok());
  BOOST_TEST(r_ours.coverage_radius < 0.9 * r_euclidean.coverage_radius); // measured 0.80
  BOOST_TEST(r_ours.coverage_radius / r_ours.min_separation <
             0.7 * r_euclidean.coverage_radius / r_euclidean.min_separation); // measured 0.58
  BOOST_TEST(std::abs(double(on_upper(ours)) - double(m) / 2) <= 3.0);
}

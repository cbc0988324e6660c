// Copyright (c) 2026 The Intrinsic_simplification developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Levels_of_detail on a real run (CGAL's kitten scan): every cut, at a radius or at a size,
// satisfies the independent density check for its own coverage radius; the cuts nest; a shorter
// run is the prefix the helper cuts; bad arguments are refused.

#define BOOST_TEST_MODULE levels_of_detail
#include <boost/test/included/unit_test.hpp>

#include "test_data.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/read_points.h>
#include <CGAL/compute_average_spacing.h>
#include <CGAL/Intrinsic_simplification/Density_guarantee_checker.h>
#include <CGAL/Intrinsic_simplification/Levels_of_detail.h>
#include <CGAL/intrinsic_simplify_point_set.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
namespace IS = CGAL::Intrinsic_simplification;
namespace ISP = CGAL::Intrinsic_simplification::parameters;

namespace {

const double inf = std::numeric_limits<double>::infinity();

std::vector<Point> kitten() { return test_data::read_data_points<Point>("points_3/kitten.xyz"); }

typedef test_data::Reported_run<Point> Run;

Run simplify(const std::vector<Point>& pts, std::size_t size)
{
  return test_data::simplify_with_report(pts, CGAL::parameters::number_of_output_points(size).random_seed(5));
}

std::vector<Point> prefix(const std::vector<Point>& samples, std::size_t k)
{
  return std::vector<Point>(samples.begin(), samples.begin() + std::ptrdiff_t(k));
}

// One run of the kitten to 1000 points, its levels and the checker on the input, shared by the tests.
struct Fixture
{
  std::vector<Point> pts = kitten();
  Run run = simplify(pts, 1000);
  IS::Levels_of_detail levels{run.radii, run.report.rho};
  IS::Neighbor_graph_density_checker<K> checker{pts};
};

struct Shared
{
  static const Fixture& get()
  {
    static const Fixture f;
    return f;
  }
  const std::vector<Point>& pts = get().pts;
  const Run& run = get().run;
  const IS::Levels_of_detail& levels = get().levels;
  const IS::Neighbor_graph_density_checker<K>& checker = get().checker;
};

} // namespace

BOOST_FIXTURE_TEST_SUITE(levels_of_detail, Shared)

// A cut at each of 12 radii from the insertion radius of sample 3 down to the final radius
// (geometric steps, so that most fall between two radii): the smallest prefix that covers within
// the radius, dense enough, no denser than needed, checked for its own radius and for the radius.
// Prefixes of 1 and 2 samples fail coverage (the next test prints them: along the graph the farthest
// distance is 1.15 times the band's, at half the kitten's size, where the band cuts across
// concavities that the graph goes round); every prefix from 3 to 1000 samples passed (all 1000
// checked once; the next test checks every 7th).
BOOST_AUTO_TEST_CASE(cuts_at_a_radius_hold_the_density_check)
{
  BOOST_REQUIRE(run.samples.size() == 1000u);
  BOOST_REQUIRE(run.report.ok());
  BOOST_TEST(levels.number_of_samples() == 1000u);
  BOOST_TEST(levels.coverage_radius(1000) == run.report.rho);
  const double top = run.radii[3], bottom = run.report.rho;
  BOOST_REQUIRE(std::isfinite(top));
  BOOST_TEST(levels.prefix_size(top) == 3u);
  std::size_t previous = 0;
  for (int j = 0; j <= 11; ++j) {
    const double radius = j == 11 ? bottom : top * std::pow(bottom / top, j / 11.0);
    const std::size_t k = levels.prefix_size(radius);
    const IS::Density_report own = checker(prefix(run.samples, k), levels.coverage_radius(k));
    BOOST_TEST_MESSAGE("radius " << radius << ": " << k << " samples, coverage " << levels.coverage_radius(k)
                                 << ", separation " << levels.separation(k) << ": " << own.to_json());
    BOOST_TEST(levels.coverage_radius(k) <= radius);
    if (k > 1) BOOST_TEST(levels.coverage_radius(k - 1) > radius); // the smallest such prefix
    BOOST_TEST(levels.separation(k) >= levels.coverage_radius(k));
    if (k < levels.number_of_samples()) BOOST_TEST(levels.separation(k) > radius);
    BOOST_TEST(own.ok(), "radius " << radius << ", " << k << " samples fail " << own.failed_clauses());
    BOOST_TEST(own.number_of_samples == k);
    const IS::Density_report at_radius = checker(prefix(run.samples, k), radius);
    BOOST_TEST(at_radius.ok(), "radius " << radius << ", " << k << " samples fail " << at_radius.failed_clauses());
    // Each cut is a prefix of the next, finer one: its size does not decrease.
    BOOST_TEST(k >= previous);
    previous = k;
  }
  BOOST_TEST(previous == 1000u); // the last radius is the final one: every sample
}

// Cuts at sizes, every 7th from 3 to 1000: the check holds for the coverage radius the helper
// gives; a cut at that radius gives that size back (or a smaller prefix, at equal radii).
BOOST_AUTO_TEST_CASE(cuts_at_a_size_hold_the_density_check)
{
  std::vector<std::size_t> sizes;
  for (std::size_t k = 3; k < 1000; k += 7) sizes.push_back(k);
  sizes.push_back(1000);
  for (std::size_t k : sizes) {
    const double rho = levels.coverage_radius(k);
    const IS::Density_report r = checker(prefix(run.samples, k), rho);
    BOOST_TEST(r.ok(), k << " samples, rho " << rho << ", fail " << r.failed_clauses());
    const std::size_t back = levels.prefix_size(rho);
    BOOST_TEST(back <= k);
    BOOST_TEST(levels.coverage_radius(back) == rho);
  }
  // Not asserted (manual, "Levels of Detail"): the coarsest prefixes, as the checker sees them.
  for (std::size_t k : {std::size_t(1), std::size_t(2)}) {
    const IS::Density_report r = checker(prefix(run.samples, k), levels.coverage_radius(k));
    BOOST_TEST_MESSAGE(k << " samples: coverage radius " << levels.coverage_radius(k) << ", along the graph "
                         << r.coverage_radius << " (" << r.coverage_radius / levels.coverage_radius(k)
                         << " times), tolerance " << r.coverage_tolerance << ": "
                         << (r.ok() ? std::string("ok") : "fails " + r.failed_clauses()));
  }
  BOOST_TEST(std::isinf(levels.coverage_radius(0)));
  BOOST_TEST(std::isinf(levels.separation(0)));
  BOOST_TEST(std::isinf(levels.separation(1)));
  BOOST_TEST(levels.separation(2) == run.radii[1]);
}

// On a band fixed by grid_spacing and offset_radius, a shorter run of the same seed is the prefix
// that the helper cuts from the longer one, its report's rho the coverage radius the helper gives.
// (The default band is sized by the output size, so that runs to two sizes differ: levels come
// from one run, as the tool's --levels.)
BOOST_AUTO_TEST_CASE(a_shorter_run_on_the_same_band_is_the_prefix)
{
  const double s = CGAL::to_double(CGAL::compute_average_spacing<CGAL::Sequential_tag>(pts, 6));
  const auto fixed = [&](std::size_t size) {
    return test_data::simplify_with_report(
        pts, ISP::combine(ISP::grid_spacing(s), ISP::offset_radius(2.5 * s),
                          CGAL::parameters::number_of_output_points(size).random_seed(5)));
  };
  const Run longer = fixed(400);
  const IS::Levels_of_detail long_levels(longer.radii, longer.report.rho);
  for (std::size_t k : {std::size_t(30), std::size_t(300)}) {
    const Run shorter = fixed(k);
    BOOST_TEST((shorter.samples == prefix(longer.samples, k)), k);
    BOOST_TEST(shorter.report.rho == long_levels.coverage_radius(k), k);
    const IS::Levels_of_detail cut(shorter.radii, shorter.report.rho);
    for (std::size_t j = 0; j <= k; j += k / 3)
      BOOST_TEST(cut.coverage_radius(j) == long_levels.coverage_radius(j), j);
  }
}

// Without the report: one sample more, its radius the final one.
BOOST_AUTO_TEST_CASE(one_more_sample_gives_the_final_radius)
{
  const IS::Levels_of_detail cut(std::vector<double>(run.radii.begin(), run.radii.begin() + 500), run.radii[500]);
  BOOST_TEST(cut.number_of_samples() == 500u);
  BOOST_TEST(cut.coverage_radius(500) == levels.coverage_radius(500));
  BOOST_TEST(cut.prefix_size(run.radii[500]) == levels.prefix_size(run.radii[500]));
}

BOOST_AUTO_TEST_CASE(bad_arguments_are_refused)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto says = [](const std::string& part) {
    return [part](const IS::Invalid_input& e) { return std::string(e.what()).find(part) != std::string::npos; };
  };
  // Not a progressive result.
  BOOST_CHECK_EXCEPTION(IS::Levels_of_detail({inf, 1.0, 2.0}, 0.5), IS::Invalid_input, says("never increase"));
  BOOST_CHECK_EXCEPTION(IS::Levels_of_detail({inf, nan}, 0.5), IS::Invalid_input, says("insertion radius 1 is nan"));
  BOOST_CHECK_EXCEPTION(IS::Levels_of_detail({inf, -1.0}, 0.0), IS::Invalid_input, says(">= 0"));
  BOOST_CHECK_EXCEPTION(IS::Levels_of_detail({inf, 1.0}, 2.0), IS::Invalid_input, says("from 0 to the last"));
  BOOST_CHECK_EXCEPTION(IS::Levels_of_detail({inf, 1.0}, -0.5), IS::Invalid_input, says("final_radius is -0.5"));
  BOOST_CHECK_EXCEPTION(IS::Levels_of_detail({inf, 1.0}, nan), IS::Invalid_input, says("final_radius is nan"));
  BOOST_CHECK_EXCEPTION(IS::Levels_of_detail({}, 1.0), IS::Invalid_input, says("no samples"));
  BOOST_CHECK_NO_THROW(IS::Levels_of_detail({}, inf));
  BOOST_CHECK_NO_THROW(IS::Levels_of_detail({inf, 1.0, 1.0}, 0.0)); // equal radii, and every point a sample
  // Bad cuts.
  BOOST_CHECK_EXCEPTION(levels.prefix_size(nan), IS::Invalid_input, says("finite and >= 0"));
  BOOST_CHECK_EXCEPTION(levels.prefix_size(-1), IS::Invalid_input, says("finite and >= 0"));
  BOOST_CHECK_EXCEPTION(levels.prefix_size(inf), IS::Invalid_input, says("finite and >= 0"));
  BOOST_CHECK_EXCEPTION(levels.prefix_size(0.5 * run.report.rho), IS::Invalid_input, says("below the final radius"));
  BOOST_CHECK_EXCEPTION(levels.coverage_radius(1001), IS::Invalid_input, says("from 0 to 1000"));
  BOOST_CHECK_EXCEPTION(levels.separation(1001), IS::Invalid_input, says("from 0 to 1000"));
  // One sample, every point covered within the final radius; equal radii: the first prefix.
  const IS::Levels_of_detail one({inf}, 3.0);
  BOOST_TEST(one.prefix_size(3.0) == 1u);
  const IS::Levels_of_detail ties({inf, 2.0, 2.0, 1.0}, 0.0);
  BOOST_TEST(ties.prefix_size(2.0) == 1u); // sample 0 alone covers within r[1] = 2
  BOOST_TEST(ties.prefix_size(1.5) == 3u);
  BOOST_TEST(ties.prefix_size(0.0) == 4u);
}

BOOST_AUTO_TEST_SUITE_END()

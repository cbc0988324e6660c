// Copyright (c) 2026 The Intrinsic_simplification developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Enhanced k-nearest neighbourhoods (paper 3.3.1) and adaptive offset radii (3.3.3), against
// configurations whose answer is known: scan rows much denser than the columns, the rim of a
// disc, a sphere's normals, duplicates, a density step.

#define BOOST_TEST_MODULE enhanced_neighborhoods
#include <boost/test/included/unit_test.hpp>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Intrinsic_simplification/Enhanced_neighborhoods.h>
#include <CGAL/intrinsic_simplify_point_set.h>

#include "analytic_surfaces.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <utility>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
namespace IS = CGAL::Intrinsic_simplification;

namespace {
IS::Enhanced_neighborhoods<K> neighborhoods(const std::vector<Point>& pts,
                                            const IS::Enhanced_neighborhood_parameters& prm = {})
{
  return IS::Enhanced_neighborhoods<K>(pts, prm, CGAL::Parallel_tag());
}

// Uniformly random points on the unit disc of the plane z = 0 (fixed seed).
std::vector<Point> random_disc(std::size_t n)
{
  std::mt19937 gen(3);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Point> pts;
  while (pts.size() < n) {
    const double x = u(gen), y = u(gen);
    if (x * x + y * y <= 1) pts.emplace_back(x, y, 0);
  }
  return pts;
}

// 17,000 random points of the rectangle [0, 2] x [0, 1] of the plane z = 0, its right half 16
// times sparser than its left (fixed seed).
std::vector<Point> density_step()
{
  std::mt19937 gen(5);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Point> pts;
  while (pts.size() < 17000) {
    const double x = 2 * u(gen), y = u(gen);
    if (x < 1 || u(gen) < 1.0 / 16) pts.emplace_back(x, y, 0);
  }
  return pts;
}

// The largest angle between successive ones of `a` (radians, any order) around the circle; 2 pi
// for fewer than two.
double largest_gap(std::vector<double> a)
{
  if (a.size() < 2) return 2 * analytic::pi;
  std::sort(a.begin(), a.end());
  double gap = a.front() + 2 * analytic::pi - a.back();
  for (std::size_t j = 1; j < a.size(); ++j) gap = (std::max)(gap, a[j] - a[j - 1]);
  return gap;
}

// The largest angle between successive directions from p to qs, projected on the plane z = 0.
double planar_gap(const Point& p, const std::vector<Point>& qs)
{
  std::vector<double> a;
  for (const Point& q : qs) a.push_back(std::atan2(q.y() - p.y(), q.x() - p.x()));
  return largest_gap(std::move(a));
}
} // namespace

// Rows along x, 0.05 apart along the row and 0.8 apart across: the 8 nearest neighbours of a point
// lie on its own row (gap pi), the enhanced neighbourhood reaches the rows beside it.
BOOST_AUTO_TEST_CASE(anisotropic_rows_are_surrounded)
{
  std::vector<Point> pts;
  for (int row = 0; row < 11; ++row)
    for (int i = 0; i < 200; ++i) pts.emplace_back(i * 0.05, row * 0.8, 0);
  const IS::Enhanced_neighborhood_parameters prm;
  const auto nb = neighborhoods(pts, prm);
  std::size_t interior = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const int row = int(i / 200), col = int(i % 200);
    if (row < 2 || row > 8 || col < 40 || col > 160) continue; // well inside
    ++interior;
    // The standard neighbourhood: the 8 nearest, by brute force.
    std::vector<std::pair<double, std::size_t> > by_distance;
    for (std::size_t j = 0; j < pts.size(); ++j)
      if (j != i) by_distance.emplace_back(CGAL::squared_distance(pts[i], pts[j]), j);
    std::partial_sort(by_distance.begin(), by_distance.begin() + 8, by_distance.end());
    std::vector<Point> standard;
    for (int k = 0; k < 8; ++k) standard.push_back(pts[by_distance[std::size_t(k)].second]);
    BOOST_TEST(planar_gap(pts[i], standard) > 3.1);
    std::vector<Point> enhanced;
    bool above = false, below = false;
    for (std::uint32_t j : nb.neighbors(i)) {
      enhanced.push_back(pts[j]);
      above |= pts[j].y() > pts[i].y() + 0.5;
      below |= pts[j].y() < pts[i].y() - 0.5;
    }
    BOOST_TEST_CONTEXT("point " << i)
    {
      BOOST_TEST(!nb.is_border(i));
      BOOST_TEST((above && below));
      BOOST_TEST(planar_gap(pts[i], enhanced) <= prm.max_angle_gap + 1e-12);
      BOOST_TEST(std::abs(nb.max_angle_gap(i) - planar_gap(pts[i], enhanced)) < 1e-6); // stored as a float
      BOOST_TEST(nb.radius(i) >= 0.8);
      BOOST_TEST(std::abs(std::abs(nb.normal(i).z()) - 1) < 1e-6);
    }
  }
  BOOST_TEST(interior > 500u);
}

namespace {
// What brute_force_check() saw: how the brute-force neighbourhoods ended.
struct Growth_tally
{
  std::size_t at_first_step = 0, grown = 0, unclosed = 0, unreliable = 0, truncated = 0;
};

// Every neighbourhood of `pts` against a brute-force evaluation of every growth step (min, then
// 1.5 times per step, up to max) over the other points within max_radius, sorted by distance: the
// first step whose normal is reliable and whose largest angle gap (atan2 on the plane of the two
// largest eigenvectors) is within the limit, else the last step tried; a step beyond the N
// candidates takes all N and is the last. Neighbours, normal (up to sign), radii, spacing, gap,
// variation, off-sheet distance, border and reliability flags.
Growth_tally brute_force_check(const std::vector<Point>& pts, const IS::Enhanced_neighborhood_parameters& prm)
{
  const auto nb = neighborhoods(pts, prm);
  std::vector<std::size_t> steps{prm.min_neighbors};
  while (steps.back() < prm.max_neighbors)
    steps.push_back((std::min)(prm.max_neighbors, (std::max)(steps.back() + 1, steps.back() * 3 / 2)));
  Growth_tally tally;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    std::vector<std::pair<double, std::size_t> > others;
    for (std::size_t j = 0; j < pts.size(); ++j) {
      const double d = std::sqrt(CGAL::squared_distance(pts[i], pts[j]));
      if (j != i && d <= prm.max_radius) others.emplace_back(d, j);
    }
    std::sort(others.begin(), others.end());
    const std::size_t available = (std::min)(others.size(), prm.max_neighbors);
    std::size_t count = 0;
    bool closed = false, reliable = false;
    double gap = 2 * analytic::pi, variation = 0, off_sheet = std::numeric_limits<double>::infinity();
    Eigen::Vector3d normal(0, 0, 1);
    for (std::size_t k : steps) {
      count = (std::min)(k, available);
      if (count < 3) break; // no plane: unclosed, unreliable
      const double support = others[count - 1].first * (1 + 1e-9);
      const double own = IS::internal::quadratic_b_spline(0);
      Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
      double total = own;
      std::vector<Eigen::Vector3d> e(count);
      std::vector<double> w(count);
      for (std::size_t j = 0; j < count; ++j) {
        const Point& q = pts[others[j].second];
        e[j] = Eigen::Vector3d(q.x() - pts[i].x(), q.y() - pts[i].y(), q.z() - pts[i].z());
        w[j] = IS::internal::quadratic_b_spline(1.5 * others[j].first / support);
        centroid += w[j] * e[j];
        total += w[j];
      }
      centroid /= total;
      Eigen::Matrix3d cov = own * centroid * centroid.transpose();
      for (std::size_t j = 0; j < count; ++j) cov += w[j] * (e[j] - centroid) * (e[j] - centroid).transpose();
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen;
      eigen.computeDirect(cov);
      const Eigen::Vector3d lambda = eigen.eigenvalues();
      reliable = lambda[1] > 0 && lambda[0] <= prm.max_normal_eigenvalue_ratio * lambda[1];
      variation = lambda.sum() > 0 ? (std::max)(0.0, lambda[0]) / lambda.sum() : 0;
      normal = eigen.eigenvectors().col(0).normalized();
      const Eigen::Vector3d a = eigen.eigenvectors().col(1), b = eigen.eigenvectors().col(2);
      std::vector<double> angle;
      off_sheet = std::numeric_limits<double>::infinity();
      for (std::size_t j = 0; j < count; ++j)
        if (std::abs(e[j].dot(normal)) <= 0.8660254037844386 * others[j].first)
          angle.push_back(std::atan2(e[j].dot(b), e[j].dot(a)));
        else
          off_sheet = (std::min)(off_sheet, others[j].first);
      gap = largest_gap(std::move(angle));
      closed = gap <= prm.max_angle_gap;
      if ((closed && reliable) || count < k) break;
    }
    tally.at_first_step += count == prm.min_neighbors;
    tally.grown += count > prm.min_neighbors && closed && reliable;
    tally.unclosed += !closed;
    tally.unreliable += closed && !reliable;
    tally.truncated += available < prm.max_neighbors && !(closed && reliable);
    const auto got = nb.neighbors(i);
    BOOST_TEST_CONTEXT("point " << i << ", " << count << " neighbours by brute force")
    {
      BOOST_TEST(got.size() == count);
      for (std::size_t j = 0; j < (std::min)(count, std::size_t(got.size())); ++j)
        BOOST_TEST(got[j] == others[j].second);
      BOOST_TEST(nb.is_border(i) == !closed);
      BOOST_TEST(nb.has_reliable_normal(i) == reliable);
      if (count == 0) continue;
      const double standard = others[(std::min)(prm.min_neighbors, others.size()) - 1].first;
      double spacing = 0;
      for (std::size_t j = 0; j < (std::min)(std::size_t(6), others.size()); ++j) spacing += others[j].first / 7;
      // Floats: radii, gap, variation and off-sheet distance are stored in single precision.
      BOOST_TEST(std::abs(nb.radius(i) - others[count - 1].first) <= 1e-6 * others[count - 1].first);
      BOOST_TEST(std::abs(nb.standard_radius(i) - standard) <= 1e-6 * standard);
      BOOST_TEST(std::abs(nb.position_spacing(nb.position(i)) - spacing) <= 1e-6 * spacing);
      BOOST_TEST(std::abs(nb.max_angle_gap(i) - gap) < 1e-5);
      BOOST_TEST(std::abs(nb.surface_variation(i) - variation) < 1e-6);
      const auto n = nb.normal(i);
      BOOST_TEST(std::abs(n.x() * normal[0] + n.y() * normal[1] + n.z() * normal[2]) > 1 - 1e-6);
      const double got_off = CGAL::to_double(nb.off_sheet_distance(i));
      BOOST_TEST((std::isinf(off_sheet) ? std::isinf(got_off) : std::abs(got_off - off_sheet) <= 1e-6 * off_sheet));
    }
  }
  return tally;
}

// Scan-like rows (random along the row, 15 times sparser across, the outer rows a border), 7 of
// the 15 noisy across the plane (fixed seed).
std::vector<Point> noisy_rows()
{
  std::mt19937 gen(8);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Point> pts;
  for (int row = 0; row < 15; ++row)
    for (int i = 0; i < 150; ++i)
      pts.emplace_back(3 * u(gen), 0.3 * row + 0.02 * u(gen), row % 2 == 0 ? 0.0 : 0.05 * (u(gen) - 0.5));
  return pts;
}
} // namespace

// The rows at the default parameters: points close at the first step, grow and close, reach the
// maximum unclosed, or close with an unreliable normal; the brute force agrees on every one.
BOOST_AUTO_TEST_CASE(every_neighborhood_is_the_first_step_that_closes_by_brute_force)
{
  const IS::Enhanced_neighborhood_parameters prm;
  const Growth_tally t = brute_force_check(noisy_rows(), prm);
  BOOST_TEST_MESSAGE(t.at_first_step << " close at " << prm.min_neighbors << " neighbours, " << t.grown
                                     << " grow and close, " << t.unclosed << " reach " << prm.max_neighbors
                                     << " unclosed, " << t.unreliable << " close with an unreliable normal");
  BOOST_TEST(t.at_first_step > 0u);
  BOOST_TEST(t.grown > 0u);
  BOOST_TEST(t.unclosed > 0u);
  BOOST_TEST(t.unreliable > 0u);
}

// Fewer candidates than the steps: a finite max_radius (0.1, a third of the rows' spacing across),
// inputs of 21, 40 and 50 points (between steps), and a ladder of two steps (min 6, max 8: one
// query); the brute force agrees.
BOOST_AUTO_TEST_CASE(truncated_neighborhoods_match_the_brute_force)
{
  IS::Enhanced_neighborhood_parameters near;
  near.max_radius = 0.1;
  const Growth_tally t = brute_force_check(noisy_rows(), near);
  BOOST_TEST_MESSAGE(t.truncated << " of the rows' points end short of " << near.max_neighbors
                                 << " candidates within " << near.max_radius);
  BOOST_TEST(t.truncated > 100u);
  for (std::size_t n : {21u, 40u, 50u}) {
    std::vector<Point> few = noisy_rows();
    few.resize(n);
    brute_force_check(few, IS::Enhanced_neighborhood_parameters());
  }
  IS::Enhanced_neighborhood_parameters short_ladder;
  short_ladder.min_neighbors = 6;
  short_ladder.max_neighbors = 8;
  brute_force_check(noisy_rows(), short_ladder);
}

// A disc, uniformly random: the points on its rim are border points, the interior ones are not.
// (A point a quarter spacing inside the rim may still have a neighbour nearer than the rim in
// the outward direction, which closes its gap: 1 of 94 here.)
BOOST_AUTO_TEST_CASE(the_rim_of_a_disc_is_a_border)
{
  const std::vector<Point> pts = random_disc(20000);
  const double s = std::sqrt(analytic::pi / 20000.0); // spacing
  const auto nb = neighborhoods(pts);
  std::size_t rim = 0, rim_border = 0, inner = 0, inner_border = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const double r = std::sqrt(pts[i].x() * pts[i].x() + pts[i].y() * pts[i].y());
    if (r > 1 - 0.25 * s) {
      ++rim;
      rim_border += nb.is_border(i);
    } else if (r < 1 - 5 * s) {
      ++inner;
      inner_border += nb.is_border(i);
    }
  }
  BOOST_TEST_MESSAGE("rim: " << rim_border << " of " << rim << " border; interior: " << inner_border << " of " << inner);
  BOOST_TEST(rim > 50u);
  BOOST_TEST(double(rim_border) >= 0.95 * double(rim));
  BOOST_TEST(inner_border == 0u);
}

// On a sphere: normals radial, no border, the enhanced neighbourhood at least the standard one;
// the same result with either concurrency tag.
BOOST_AUTO_TEST_CASE(sphere_normals_and_determinism)
{
  const std::vector<Point> pts = analytic::sphere<Point>(20000, 1.0);
  const auto nb = neighborhoods(pts);
  const IS::Enhanced_neighborhoods<K> sequential(pts, IS::Enhanced_neighborhood_parameters(), CGAL::Sequential_tag());
  double worst = 1;
  std::size_t border = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const auto n = nb.normal(i);
    worst = (std::min)(worst, std::abs(n.x() * pts[i].x() + n.y() * pts[i].y() + n.z() * pts[i].z()));
    border += nb.is_border(i);
    BOOST_TEST(nb.neighbors(i).size() >= 8u);
    BOOST_TEST(nb.radius(i) >= nb.standard_radius(i));
    BOOST_TEST(std::equal(nb.neighbors(i).begin(), nb.neighbors(i).end(), sequential.neighbors(i).begin(),
                          sequential.neighbors(i).end()));
  }
  BOOST_TEST(worst > 0.99);
  BOOST_TEST(border == 0u);
}

// Copies of a position share its neighbourhood and are not each other's neighbours.
BOOST_AUTO_TEST_CASE(duplicates_share_a_neighborhood)
{
  std::vector<Point> pts = analytic::plane<Point>(2000, 1.0);
  const std::size_t n = pts.size();
  for (std::size_t i = 0; i < n; i += 10) pts.push_back(pts[i]);
  const auto nb = neighborhoods(pts);
  BOOST_TEST(nb.number_of_positions() == n);
  for (std::size_t c = n; c < pts.size(); ++c) {
    const std::size_t original = (c - n) * 10;
    BOOST_TEST(std::equal(nb.neighbors(c).begin(), nb.neighbors(c).end(), nb.neighbors(original).begin(),
                          nb.neighbors(original).end()));
    for (std::uint32_t j : nb.neighbors(c)) BOOST_TEST(pts[j] != pts[c]);
  }
}

// Adaptive radii on a plane whose right half is 16 times sparser (spacing 4 times larger): the
// sparse balls grow with their neighbourhoods (three quarters of the way to the farthest
// neighbour, whose ball reaches as far back), bounded by the maximum; border points keep their
// standard radius. One radius for the whole band would give a ratio of 1 between the halves.
BOOST_AUTO_TEST_CASE(adaptive_radii_follow_the_density)
{
  const std::vector<Point> pts = density_step();
  const auto nb = neighborhoods(pts);
  const double dense = 1.0 / std::sqrt(16000.0), r_min = 2.5 * dense, r_max = 8 * r_min;
  const std::vector<double> r = IS::adaptive_offset_radii(nb, r_min, r_max);
  BOOST_REQUIRE(r.size() == pts.size());
  double sparse_mean = 0, dense_mean = 0;
  std::size_t sparse = 0, dense_count = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    BOOST_TEST(r[i] >= r_min);
    BOOST_TEST(r[i] <= r_max);
    if (nb.is_border(i))
      BOOST_TEST(r[i] >= (std::min)(r_max, std::max(r_min, double(nb.standard_radius(i)))) - 1e-15);
    else {
      BOOST_TEST(r[i] >= (std::min)(r_max, 0.75 * double(nb.radius(i))) - 1e-15);
      const std::uint32_t far = nb.neighbors(i).back();
      if (!nb.is_border(far)) BOOST_TEST(r[far] >= (std::min)(r_max, 0.75 * double(nb.radius(i))) - 1e-15);
    }
    if (pts[i].x() > 1.2 && pts[i].x() < 1.8 && pts[i].y() > 0.2 && pts[i].y() < 0.8) sparse_mean += r[i], ++sparse;
    if (pts[i].x() > 0.2 && pts[i].x() < 0.8 && pts[i].y() > 0.2 && pts[i].y() < 0.8) dense_mean += r[i], ++dense_count;
  }
  sparse_mean /= double(sparse);
  dense_mean /= double(dense_count);
  BOOST_TEST_MESSAGE("mean radius: dense " << dense_mean / dense << " dense spacings, sparse " << sparse_mean / dense);
  BOOST_TEST(sparse_mean >= 0.5 * 4 * dense_mean); // the radii follow at least half the spacing ratio, 4
}

// A border point's ball reaches no farther than its standard neighbourhood, also where it is the
// farthest neighbour of an interior point (whose ball would otherwise be shared): a rim ball must
// not reach across the rim. On a disc, and on the density step's rim.
BOOST_AUTO_TEST_CASE(border_balls_stay_within_their_standard_radius)
{
  for (const std::vector<Point>& pts : {random_disc(20000), density_step()}) {
    const auto nb = neighborhoods(pts);
    const double r_min = 2.5 / std::sqrt(double(pts.size())), r_max = 8 * r_min;
    const std::vector<double> r = IS::adaptive_offset_radii(nb, r_min, r_max);
    std::size_t border = 0, far_of_interior = 0, above = 0;
    std::vector<bool> is_far(pts.size(), false);
    for (std::size_t i = 0; i < pts.size(); ++i)
      if (!nb.is_border(i) && !nb.neighbors(i).empty()) is_far[nb.neighbors(i).back()] = true;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      if (!nb.is_border(i)) continue;
      ++border;
      far_of_interior += is_far[i];
      if (r[i] > (std::max)(r_min, double(nb.standard_radius(i))) + 1e-15) ++above;
    }
    BOOST_TEST_MESSAGE(border << " border points, " << far_of_interior << " of them an interior point's farthest "
                              << "neighbour, " << above << " radii above the bound");
    BOOST_TEST(far_of_interior > 0u);  // the case this test is about occurs
    BOOST_TEST(above == 0u);
  }
}

// intrinsic_simplify_point_set() returns the border label of every input point: the same as the
// neighbourhoods', with the adaptive band or a given radius; the rim of a disc is sampled.
BOOST_AUTO_TEST_CASE(the_function_returns_border_points)
{
  const std::vector<Point> pts = random_disc(20000);
  namespace ISP = IS::parameters;
  const auto nb = neighborhoods(pts);
  std::size_t expected = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) expected += nb.is_border(i);
  BOOST_TEST(expected > 200u);
  for (const bool given_radius : {false, true}) {
    std::vector<bool> border;
    std::vector<Point> out;
    if (given_radius)
      CGAL::intrinsic_simplify_point_set<CGAL::Sequential_tag>(
          pts, std::back_inserter(out),
          ISP::combine(ISP::border_points(std::ref(border)), ISP::offset_radius(0.04),
                       CGAL::parameters::number_of_output_points(500)));
    else
      CGAL::intrinsic_simplify_point_set<CGAL::Sequential_tag>(
          pts, std::back_inserter(out),
          ISP::combine(ISP::border_points(std::ref(border)), CGAL::parameters::number_of_output_points(500)));
    BOOST_REQUIRE(border.size() == pts.size());
    std::size_t agree = 0;
    for (std::size_t i = 0; i < pts.size(); ++i) agree += border[i] == nb.is_border(i);
    BOOST_TEST(agree == pts.size(), "given radius " << given_radius);
    // Samples within a spacing of the rim: the border is covered, not skipped.
    const std::size_t near_rim = std::size_t(std::count_if(out.begin(), out.end(), [](const Point& p) {
      return std::sqrt(p.x() * p.x() + p.y() * p.y()) > 1 - 0.02;
    }));
    BOOST_TEST(near_rim >= 20u, "given radius " << given_radius << ": " << near_rim << " samples near the rim");
  }
}

BOOST_AUTO_TEST_CASE(bad_input_is_refused)
{
  std::vector<Point> pts = analytic::plane<Point>(100, 1.0);
  pts[7] = Point(std::numeric_limits<double>::quiet_NaN(), 0, 0);
  BOOST_CHECK_THROW(neighborhoods(pts), IS::Invalid_input);
  const std::vector<Point> few(20, Point(1, 2, 3));
  BOOST_CHECK_THROW(neighborhoods(few), IS::Invalid_input);
  IS::Enhanced_neighborhood_parameters prm;
  prm.min_neighbors = 2;
  BOOST_CHECK_THROW(neighborhoods(analytic::plane<Point>(100, 1.0), prm), IS::Invalid_input);
  prm = {};
  prm.max_angle_gap = 0;
  BOOST_CHECK_THROW(neighborhoods(analytic::plane<Point>(100, 1.0), prm), IS::Invalid_input);
  prm = {};
  prm.max_radius = std::numeric_limits<double>::quiet_NaN();
  BOOST_CHECK_THROW(neighborhoods(analytic::plane<Point>(100, 1.0), prm), IS::Invalid_input);
}

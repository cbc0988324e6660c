// Copyright (c) 2026 The Intrinsic_simplification developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Curvature-sensitive sampling (paper section 4, figure 8): the two estimates follow the exact
// curvature of a spheroid, the samples of curvature_sensitivity crowd where it bends, strength 0
// is the uniform sampling bit for bit, the result approximates a real scan better than CGAL's
// curvature-adaptive hierarchy simplification at the same size, bad parameters are refused.

#define BOOST_TEST_MODULE curvature
#include <boost/test/included/unit_test.hpp>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/Point_set_3/IO.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/hierarchy_simplify_point_set.h>
#include <CGAL/Intrinsic_simplification/Curvature_estimation.h>
#include <CGAL/intrinsic_simplify_point_set.h>
#include <CGAL/property_map.h>

#include <Eigen/Dense>
#include <boost/iterator/function_output_iterator.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numeric>
#include <random>
#include <string>
#include <utility>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef CGAL::Point_set_3<Point> Point_set;
typedef std::pair<Point, double> Point_with_value;
typedef CGAL::First_of_pair_property_map<Point_with_value> Point_of;
typedef CGAL::Second_of_pair_property_map<Point_with_value> Value_of;
namespace IS = CGAL::Intrinsic_simplification;
namespace ISP = CGAL::Intrinsic_simplification::parameters;

namespace {

constexpr double pi = 3.14159265358979323846;

// Uniform random points (by area, fixed seed) on the spheroid x^2 + y^2 + (z / c)^2 = 1: the unit
// sphere's uniform points mapped by (x, y, c z), kept with probability proportional to the area
// the map gives them.
std::vector<Point> spheroid(std::size_t n, double c, std::uint32_t seed = 5)
{
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1, 1), phi(0, 2 * pi), keep(0, 1);
  std::vector<Point> pts;
  while (pts.size() < n) {
    const double z = u(gen), a = phi(gen), s = std::sqrt(1 - z * z);
    const double x = s * std::cos(a), y = s * std::sin(a);
    if (keep(gen) * (std::max)(1.0, c) > c * std::sqrt(x * x + y * y + z * z / (c * c))) continue;
    pts.emplace_back(x, y, c * z);
  }
  return pts;
}

// The exact curvedness sqrt((k1^2 + k2^2) / 2) = sqrt(2 H^2 - K) of that spheroid at p.
double spheroid_curvedness(const Point& p, double c)
{
  const double x = p.x(), y = p.y(), z = p.z();
  const double h = std::sqrt(x * x + y * y + z * z / (c * c * c * c));
  const double K = 1 / (c * c * std::pow(h, 4));
  const double H = (x * x + y * y + z * z - 2 - c * c) / (2 * c * c * std::pow(h, 3));
  return std::sqrt((std::max)(0.0, 2 * H * H - K));
}

std::vector<double> ranks(const std::vector<double>& v)
{
  std::vector<std::size_t> order(v.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return v[a] < v[b]; });
  std::vector<double> r(v.size());
  for (std::size_t i = 0; i < order.size();) { // ties share their mean rank
    std::size_t j = i;
    while (j < order.size() && v[order[j]] == v[order[i]]) ++j;
    for (std::size_t t = i; t < j; ++t) r[order[t]] = 0.5 * double(i + j - 1);
    i = j;
  }
  return r;
}

// Spearman's rank correlation.
double rank_correlation(const std::vector<double>& a, const std::vector<double>& b)
{
  const std::vector<double> ra = ranks(a), rb = ranks(b);
  const double n = double(a.size()), mean = (n - 1) / 2;
  double sab = 0, saa = 0, sbb = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    sab += (ra[i] - mean) * (rb[i] - mean);
    saa += (ra[i] - mean) * (ra[i] - mean);
    sbb += (rb[i] - mean) * (rb[i] - mean);
  }
  return sab / std::sqrt(saa * sbb);
}

template <class Estimator>
std::vector<double> estimate(const std::vector<Point>& pts, const Estimator& estimator)
{
  std::vector<Point_with_value> with;
  for (const Point& p : pts) with.emplace_back(p, -1.0);
  estimator(with);
  std::vector<double> out;
  for (const auto& pv : with) out.push_back(pv.second);
  return out;
}

std::vector<double> surface_variation(const std::vector<Point>& pts, unsigned int k)
{
  return estimate(pts, [&](std::vector<Point_with_value>& with) {
    IS::estimate_surface_variation<CGAL::Sequential_tag>(with, k, Value_of(), CGAL::parameters::point_map(Point_of()));
  });
}

std::vector<double> jet_curvature(const std::vector<Point>& pts, unsigned int k)
{
  return estimate(pts, [&](std::vector<Point_with_value>& with) {
    IS::estimate_jet_curvature<CGAL::Sequential_tag>(with, k, Value_of(), CGAL::parameters::point_map(Point_of()));
  });
}

typedef CGAL::Search_traits_3<K> Traits;
typedef CGAL::Orthogonal_k_neighbor_search<Traits> Search;

// Per point of `pts`, the Euclidean distance to its nearest other point.
std::vector<double> nearest_distances(const std::vector<Point>& pts)
{
  Search::Tree tree(pts.begin(), pts.end());
  std::vector<double> d;
  for (const Point& p : pts) {
    Search search(tree, p, 2);
    d.push_back(std::sqrt(std::next(search.begin())->second));
  }
  return d;
}

std::vector<Point> simplified(const std::vector<Point>& pts, std::size_t m, double strength)
{
  std::vector<Point> out;
  CGAL::intrinsic_simplify_point_set<CGAL::Sequential_tag>(
      pts, std::back_inserter(out),
      ISP::combine(ISP::curvature_sensitivity(strength), CGAL::parameters::number_of_output_points(m)));
  return out;
}

} // namespace

// Both estimates rank the points of a spheroid (axes 1, 1, 3: curvedness 0.71 at the equator to 3
// at the poles) as its exact curvature does, and the jets' value is the curvature itself.
BOOST_AUTO_TEST_CASE(the_estimates_follow_the_exact_curvature)
{
  const double c = 3;
  const std::vector<Point> pts = spheroid(40000, c);
  std::vector<double> exact;
  for (const Point& p : pts) exact.push_back(spheroid_curvedness(p, c));
  const std::vector<double> variation8 = surface_variation(pts, 8), variation24 = surface_variation(pts, 24);
  const std::vector<double> jets = jet_curvature(pts, 24);
  const double r8 = rank_correlation(variation8, exact), r24 = rank_correlation(variation24, exact),
               rj = rank_correlation(jets, exact);
  std::vector<double> relative;
  for (std::size_t i = 0; i < pts.size(); ++i) relative.push_back(std::abs(jets[i] - exact[i]) / exact[i]);
  std::nth_element(relative.begin(), relative.begin() + std::ptrdiff_t(relative.size() / 2), relative.end());
  BOOST_TEST_MESSAGE("spheroid 1, 1, 3 (40k points): rank correlation with the exact curvedness: surface variation k 8 "
                     << r8 << ", k 24 " << r24 << ", jets k 24 " << rj << "; jets' median relative error "
                     << relative[relative.size() / 2]);
  // Measured 0.45 and 0.64: the surface variation is rough (the paper says so), since it grows as
  // the square of the neighbourhood's radius, which varies from point to point of a random sampling.
  BOOST_TEST(r8 > 0.35);
  BOOST_TEST(r24 > 0.55);
  BOOST_TEST(rj > 0.9);
  BOOST_TEST(relative[relative.size() / 2] < 0.05);
}

// Samples crowd where the spheroid bends: their spacing falls where the exact curvature grows,
// and more so with a larger strength; at strength 0 they do not follow the curvature.
BOOST_AUTO_TEST_CASE(samples_crowd_where_the_surface_bends)
{
  const double c = 3;
  const std::vector<Point> pts = spheroid(40000, c);
  double previous = 0;
  for (double strength : {0.0, 1.0, 3.0}) {
    const std::vector<Point> out = simplified(pts, 2000, strength);
    BOOST_TEST(out.size() == 2000u);
    const std::vector<double> spacing = nearest_distances(out);
    std::vector<double> density, curvedness;
    for (std::size_t i = 0; i < out.size(); ++i) {
      density.push_back(1 / (spacing[i] * spacing[i]));
      curvedness.push_back(spheroid_curvedness(out[i], c));
    }
    const double r = rank_correlation(density, curvedness);
    BOOST_TEST_MESSAGE("strength " << strength << ": rank correlation of the sample density (1 / nearest sample "
                                   "distance^2) with the exact curvedness " << r);
    if (strength == 0)
      BOOST_TEST(std::abs(r) < 0.2);
    else
      BOOST_TEST(r > previous + 0.1);
    previous = (std::max)(r, 0.0);
  }
  BOOST_TEST(previous > 0.6);
}

// Strength 0 is the uniform sampling bit for bit, and then the density report is available.
BOOST_AUTO_TEST_CASE(strength_zero_is_the_uniform_sampling)
{
  const std::vector<Point> pts = spheroid(20000, 3);
  std::vector<double> radii0, radii1;
  IS::Density_report report;
  std::vector<Point> uniform, zero;
  CGAL::intrinsic_simplify_point_set<CGAL::Sequential_tag>(
      pts, std::back_inserter(uniform),
      ISP::combine(ISP::insertion_radii(std::ref(radii0)), CGAL::parameters::number_of_output_points(500)));
  CGAL::intrinsic_simplify_point_set<CGAL::Sequential_tag>(
      pts, std::back_inserter(zero),
      ISP::combine(ISP::curvature_sensitivity(0.0), ISP::insertion_radii(std::ref(radii1)),
                   ISP::density_report(std::ref(report)), CGAL::parameters::number_of_output_points(500)));
  BOOST_TEST(uniform == zero);
  BOOST_TEST(radii0 == radii1);
  BOOST_TEST(report.ok());
  // And curvature_weights at strength 0 is all ones.
  const std::vector<double> w = IS::curvature_weights(surface_variation(pts, 8), 0.0);
  BOOST_TEST(std::all_of(w.begin(), w.end(), [](double x) { return x == 1.0; }));
}

// The weights of curvature_weights, through point_weights, are what curvature_sensitivity uses:
// the same samples (the driver's estimate is the surface variation at 8 neighbours).
BOOST_AUTO_TEST_CASE(curvature_sensitivity_is_curvature_weights_of_the_surface_variation)
{
  const std::vector<Point> pts = spheroid(20000, 3);
  const std::vector<double> w = IS::curvature_weights(surface_variation(pts, 8), 2.0);
  Point_set set;
  auto weight = set.add_property_map<double>("weight", 1.0).first;
  for (std::size_t i = 0; i < pts.size(); ++i) weight[*set.insert(pts[i])] = w[i];
  std::vector<Point> by_weights;
  CGAL::intrinsic_simplify_point_set<CGAL::Sequential_tag>(
      set, boost::make_function_output_iterator([&](Point_set::Index i) { by_weights.push_back(set.point(i)); }),
      ISP::combine(ISP::point_weights(weight), CGAL::parameters::number_of_output_points(800)));
  BOOST_TEST(by_weights == simplified(pts, 800, 2.0));
}

namespace {

// The surface approximation error of a simplification: per input point, its distance to the
// least-squares plane of its `k` nearest samples.
std::vector<double> approximation_errors(const std::vector<Point>& input, const std::vector<Point>& samples, int k)
{
  Search::Tree tree(samples.begin(), samples.end());
  std::vector<double> e;
  for (const Point& p : input) {
    Search search(tree, p, unsigned(k));
    std::vector<Eigen::Vector3d> q;
    for (const auto& hit : search) q.emplace_back(hit.first.x(), hit.first.y(), hit.first.z());
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (const auto& x : q) centroid += x;
    centroid /= double(q.size());
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (const auto& x : q) cov += (x - centroid) * (x - centroid).transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(cov);
    const Eigen::Vector3d n = eigen.eigenvectors().col(0);
    e.push_back(std::abs((Eigen::Vector3d(p.x(), p.y(), p.z()) - centroid).dot(n)));
  }
  return e;
}

double mean(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0) / double(v.size()); }

std::vector<Point> read_points(const std::string& name)
{
  Point_set set;
  const std::string file = std::string(INTRINSIC_SIMPLIFICATION_DATA) + "/" + name;
  BOOST_TEST_REQUIRE(CGAL::IO::read_point_set(file, set), "cannot read " << file);
  return std::vector<Point>(set.points().begin(), set.points().end());
}

} // namespace

// Against CGAL's curvature-adaptive hierarchy simplification (maximum_variation 0.02 to 0.1; at
// 1/3, its default, it does not adapt) at the same size on real scans: the input points lie closer
// to the planes of their nearest samples with ours, on average. Measured (mean distance, ours at
// curvature_sensitivity 2 against hierarchy): kitten -> 314, 180, 144: 0.0103 / 0.0128, 0.0166 /
// 0.0177, 0.0195 / 0.0202; bunny -> 844, 436, 272: 0.0074 / 0.0116, 0.0114 / 0.0165, 0.0151 /
// 0.0198, and there below the uniform sampling's 0.0082, 0.0125, 0.0158.
BOOST_AUTO_TEST_CASE(approximates_real_scans_better_than_adaptive_hierarchy_simplification)
{
  for (const char* name : {"points_3/kitten.xyz", "meshes/bunny00.off"}) {
    const std::vector<Point> pts = read_points(name);
    for (double variation : {0.02, 0.05, 0.1}) {
      std::vector<Point> hierarchy = pts;
      hierarchy.erase(CGAL::hierarchy_simplify_point_set(
                          hierarchy, CGAL::parameters::size(double(pts.size()) / 100).maximum_variation(variation)),
                      hierarchy.end());
      const std::size_t m = hierarchy.size();
      const std::vector<double> e_h = approximation_errors(pts, hierarchy, 6);
      const std::vector<double> e_u = approximation_errors(pts, simplified(pts, m, 0.0), 6);
      const std::vector<double> e_c = approximation_errors(pts, simplified(pts, m, 2.0), 6);
      BOOST_TEST_MESSAGE(name << " (" << pts.size() << " points) -> " << m << ", hierarchy maximum_variation "
                              << variation << ": mean distance to the plane of the 6 nearest samples: hierarchy "
                              << mean(e_h) << ", ours uniform " << mean(e_u) << ", ours curvature 2 " << mean(e_c));
      BOOST_TEST(mean(e_c) < mean(e_h));
      if (pts.size() > 10000) BOOST_TEST(mean(e_c) < mean(e_u)); // on the kitten (5k points) they are within 2 %
    }
  }
}

BOOST_AUTO_TEST_CASE(bad_parameters_are_refused)
{
  std::vector<Point> pts = spheroid(2000, 3);
  const std::vector<Point> copy = pts;
  for (double s : {-1.0, 101.0, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    BOOST_CHECK_EXCEPTION(CGAL::intrinsic_simplify_point_set<CGAL::Sequential_tag>(pts, ISP::curvature_sensitivity(s)),
                          IS::Invalid_input, [](const IS::Invalid_input& e) {
                            return std::string(e.what()).find("curvature_sensitivity is") != std::string::npos;
                          });
    BOOST_CHECK_THROW(IS::curvature_weights(std::vector<double>{0.1, 0.2}, s), IS::Invalid_input);
  }
  IS::Density_report report;
  // The weighted report has no local mode (test_weights checks the weighted report).
  BOOST_CHECK_EXCEPTION(CGAL::intrinsic_simplify_point_set<CGAL::Sequential_tag>(
                            pts, ISP::combine(ISP::curvature_sensitivity(1.0), ISP::density_report(std::ref(report)),
                                              ISP::local_density_bound(CGAL::Constant_property_map<Point, double>(0.1)))),
                        IS::Invalid_input, [](const IS::Invalid_input& e) {
                          return std::string(e.what()).find("curvature_sensitivity > 0") != std::string::npos;
                        });
  BOOST_TEST(pts == copy); // the range untouched
  BOOST_CHECK_EXCEPTION(IS::curvature_weights(std::vector<double>{0.1, -0.2, 0.3}, 1.0), IS::Invalid_input,
                        [](const IS::Invalid_input& e) { return std::string(e.what()).find("point 1 is") != std::string::npos; });
  std::vector<Point_with_value> with;
  for (const Point& p : pts) with.emplace_back(p, 0.0);
  BOOST_CHECK_THROW(IS::estimate_surface_variation<CGAL::Sequential_tag>(with, 2, Value_of(),
                                                                          CGAL::parameters::point_map(Point_of())),
                    IS::Invalid_input);
  BOOST_CHECK_THROW(IS::estimate_jet_curvature<CGAL::Sequential_tag>(
                        with, 24, Value_of(), CGAL::parameters::point_map(Point_of()).degree_monge(1)),
                    IS::Invalid_input);
  BOOST_CHECK_THROW(IS::estimate_jet_curvature<CGAL::Sequential_tag>(with, 5, Value_of(),
                                                                      CGAL::parameters::point_map(Point_of())),
                    IS::Invalid_input);
}

// A flat scan stays uniform: on a tilted plane the surface variation is rounding noise (the
// closed-form eigenvalues of a plane's covariance), counted as 0, and curvature_sensitivity gives
// the uniform samples bit for bit.
BOOST_AUTO_TEST_CASE(a_flat_scan_stays_uniform)
{
  std::mt19937 gen(3);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Point> pts;
  for (int i = 0; i < 20000; ++i) {
    const double a = u(gen), b = u(gen);
    pts.emplace_back(a, b, 1 - a - b); // the plane x + y + z = 1
  }
  BOOST_TEST(simplified(pts, 500, 3.0) == simplified(pts, 500, 0.0));
}

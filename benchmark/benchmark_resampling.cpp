// Copyright (c) 2026 The Intrinsic_simplification developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Resampling on noisy spheres: the distance of the resampled points to the true sphere and the
// angle of their normals to the true normal, for every weighting of the fit and several
// neighbourhood sizes, beside CGAL's jet_smooth_point_set + grid_simplify_point_set and WLOP at
// the same output size; and the cost of the projection per output point (the call against the
// subsampling call with the same parameters, in the same run).
//
// Usage: benchmark_resampling [points = 20000] [density ratio of the two hemispheres = 1]
//                             [noise in input spacings = 0.5] [kept fraction = 0.1]

#include "measure.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/compute_average_spacing.h>
#include <CGAL/grid_simplify_point_set.h>
#include <CGAL/intrinsic_resample_point_set.h>
#include <CGAL/jet_smooth_point_set.h>
#include <CGAL/wlop_simplify_and_regularize_point_set.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef K::Vector_3 Vector;
namespace IS = CGAL::Intrinsic_simplification;
namespace ISP = IS::parameters;
using Intrinsic_simplification_benchmark::Clock;
using Intrinsic_simplification_benchmark::seconds_since;

namespace {

struct Error
{
  double mean = 0, max = 0, normal_degrees = -1; // normal: mean angle to the true normal
};

Error to_sphere(const std::vector<Point>& p, const std::vector<Vector>& normals = {})
{
  Error e;
  double angle = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vector radial = p[i] - CGAL::ORIGIN;
    const double r = std::sqrt(radial.squared_length()), d = std::abs(r - 1);
    e.mean += d;
    e.max = (std::max)(e.max, d);
    if (!normals.empty()) {
      const double c = std::abs(radial * normals[i]) / (r * std::sqrt(normals[i].squared_length()));
      angle += std::acos((std::min)(1.0, c)) * 180 / CGAL_PI;
    }
  }
  e.mean /= double(p.size());
  if (!normals.empty()) e.normal_degrees = angle / double(p.size());
  return e;
}

void print(const std::string& what, const Error& e, double spacing, double seconds, std::size_t size)
{
  std::printf("%-28s %6zu  %7.3f  %7.3f  ", what.c_str(), size, e.mean / spacing, e.max / spacing);
  if (e.normal_degrees >= 0)
    std::printf("%7.2f", e.normal_degrees);
  else
    std::printf("%7s", "-");
  std::printf("  %7.3f\n", seconds);
}

} // namespace

int main(int argc, char** argv)
{
  const std::size_t n = argc > 1 ? std::stoul(argv[1]) : 20000;
  const double ratio = argc > 2 ? std::stod(argv[2]) : 1;
  const double noise = argc > 3 ? std::stod(argv[3]) : 0.5;
  const double kept = argc > 4 ? std::stod(argv[4]) : 0.1;

  // Uniformly random on the unit sphere, the southern hemisphere thinned by `ratio`.
  std::mt19937 gen(7);
  std::normal_distribution<double> g(0, 1);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Point> clean;
  while (clean.size() < n) {
    const Vector v(g(gen), g(gen), g(gen));
    const double l = std::sqrt(v.squared_length());
    if (l > 1e-9 && (v.z() > 0 || u(gen) < 1 / ratio)) clean.push_back(CGAL::ORIGIN + v / l);
  }
  const double s = CGAL::compute_average_spacing<CGAL::Sequential_tag>(clean, 6);
  std::vector<Point> noisy;
  for (const Point& p : clean) noisy.push_back(p + noise * s * Vector(g(gen), g(gen), g(gen)));
  const std::size_t m = std::size_t(std::llround(kept * double(n)));

  std::printf("unit sphere, %zu points, density 1:%g, Gaussian noise %g s (s = %.5f the average spacing), "
              "resampled to %zu\n",
              n, ratio, noise, s, m);
  std::printf("%-28s %6s  %7s  %7s  %7s  %7s\n", "method", "points", "mean/s", "max/s", "normal", "seconds");
  print("input", to_sphere(noisy), s, 0, n);

  // The subsampling alone, for the cost of the projection.
  auto t0 = Clock::now();
  std::vector<Point> subset;
  CGAL::intrinsic_simplify_point_set<CGAL::Parallel_tag>(noisy, std::back_inserter(subset),
                                                          CGAL::parameters::number_of_output_points(m));
  const double subsampling = seconds_since(t0);
  print("ours, subset", to_sphere(subset), s, subsampling, subset.size());

  const char* names[] = {"unweighted", "gaussian", "b_spline"};
  for (IS::Jet_weighting w : {IS::Jet_weighting::unweighted, IS::Jet_weighting::gaussian, IS::Jet_weighting::b_spline})
    for (int k : {12, 24, 48}) {
      t0 = Clock::now();
      std::vector<std::pair<Point, Vector> > out;
      CGAL::intrinsic_resample_point_set<CGAL::Parallel_tag>(
          noisy, std::back_inserter(out),
          ISP::combine(ISP::jet_weighting(w), ISP::fitting_neighbors(k), CGAL::parameters::number_of_output_points(m)));
      const double t = seconds_since(t0);
      std::vector<Point> p;
      std::vector<Vector> normals;
      for (const auto& x : out) p.push_back(x.first), normals.push_back(x.second);
      print(std::string("ours, ") + names[int(w)] + " k " + std::to_string(k), to_sphere(p, normals), s, t, p.size());
    }

  for (unsigned int k : {12u, 24u, 48u}) {
    t0 = Clock::now();
    std::vector<Point> smoothed = noisy;
    CGAL::jet_smooth_point_set<CGAL::Parallel_tag>(smoothed, k);
    // The grid cell that leaves the number of points nearest m (bisection; the time is one grid pass).
    double lo = s, hi = 20 * s, t = seconds_since(t0);
    std::vector<Point> best;
    for (int step = 0; step < 40; ++step) {
      const double cell = (lo + hi) / 2;
      std::vector<Point> q = smoothed;
      const auto t1 = Clock::now();
      q.erase(CGAL::grid_simplify_point_set(q, cell), q.end());
      if (step == 0) t += seconds_since(t1);
      if (best.empty() || std::abs(double(q.size()) - double(m)) < std::abs(double(best.size()) - double(m))) best = q;
      (q.size() > m ? lo : hi) = cell;
    }
    print("jet_smooth k " + std::to_string(k) + " + grid", to_sphere(best), s, t, best.size());
  }
  {
    t0 = Clock::now();
    std::vector<Point> wlop, input = noisy;
    CGAL::wlop_simplify_and_regularize_point_set<CGAL::Parallel_tag>(
        input, std::back_inserter(wlop), CGAL::parameters::select_percentage(100.0 * kept));
    print("WLOP (default radius)", to_sphere(wlop), s, seconds_since(t0), wlop.size());
  }
  return 0;
}

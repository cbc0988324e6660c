// Copyright (c) 2026 The Intrinsic_simplification developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Point samplings of surfaces with known geodesics, for the tests and benchmarks.

#ifndef INTRINSIC_SIMPLIFICATION_TEST_ANALYTIC_SURFACES_H
#define INTRINSIC_SIMPLIFICATION_TEST_ANALYTIC_SURFACES_H

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

namespace analytic {

constexpr double pi = 3.14159265358979323846;

// Uniform random points (fixed seed) on the sphere of radius R centred at the origin.
template <class Point>
std::vector<Point> sphere(std::size_t n, double R, std::uint32_t seed = 1)
{
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1, 1), phi(0, 2 * pi);
  std::vector<Point> pts;
  pts.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double z = u(gen), a = phi(gen), s = std::sqrt(1 - z * z);
    pts.emplace_back(R * s * std::cos(a), R * s * std::sin(a), R * z);
  }
  return pts;
}

// Great-circle distance on the sphere of radius R centred at the origin, between the radial
// projections of a and b.
template <class Point>
double sphere_geodesic(const Point& a, const Point& b, double R)
{
  const double na = std::sqrt(a.x() * a.x() + a.y() * a.y() + a.z() * a.z());
  const double nb = std::sqrt(b.x() * b.x() + b.y() * b.y() + b.z() * b.z());
  const double c = (a.x() * b.x() + a.y() * b.y() + a.z() * b.z()) / (na * nb);
  return R * std::acos(std::max(-1.0, std::min(1.0, c)));
}

// Uniform random points on the square [0, L]^2 of the plane z = z0.
template <class Point>
std::vector<Point> plane(std::size_t n, double L, double z0 = 0, std::uint32_t seed = 2)
{
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(0, L);
  std::vector<Point> pts;
  pts.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double x = u(gen), y = u(gen);
    pts.emplace_back(x, y, z0);
  }
  return pts;
}

// Uniform random points on the cylinder x^2 + y^2 = R^2, 0 <= z <= H.
template <class Point>
std::vector<Point> cylinder(std::size_t n, double R, double H, std::uint32_t seed = 3)
{
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> a(0, 2 * pi), u(0, H);
  std::vector<Point> pts;
  pts.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double t = a(gen), z = u(gen);
    pts.emplace_back(R * std::cos(t), R * std::sin(t), z);
  }
  return pts;
}

// Geodesic distance on that cylinder (unrolled: a straight line in (R * angle, z)).
template <class Point>
double cylinder_geodesic(const Point& a, const Point& b, double R)
{
  double d = std::abs(std::atan2(a.y(), a.x()) - std::atan2(b.y(), b.x()));
  d = std::min(d, 2 * pi - d);
  const double dz = a.z() - b.z();
  return std::sqrt(R * R * d * d + dz * dz);
}

} // namespace analytic

#endif

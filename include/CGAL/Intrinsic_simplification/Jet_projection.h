// Copyright (c) 2026 The Intrinsic_simplification developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_INTRINSIC_SIMPLIFICATION_JET_PROJECTION_H
#define CGAL_INTRINSIC_SIMPLIFICATION_JET_PROJECTION_H

#include <CGAL/Intrinsic_simplification/errors.h>
#include <CGAL/Intrinsic_simplification/internal/Quadratic_b_spline.h>

#include <CGAL/Monge_via_jet_fitting.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Intrinsic_simplification {

/*!
\ingroup PkgIntrinsicSimplificationRef

How a local polynomial (a jet) weighs the neighbours it is fitted to.
*/
enum class Jet_weighting
{
  /// No weights: CGAL's `Monge_via_jet_fitting`, as `jet_smooth_point_set()` uses it.
  unweighted,
  /// `exp(-d^2 / h^2)` with one global scale `h` (paper section 3.2, for uniform scans).
  gaussian,
  /// The quadratic B-spline `B(3 d / (2 r))`, `r` the radius of the point's own neighbourhood
  /// (paper equation 6, for scans of varying density).
  b_spline
};

/*!
\ingroup PkgIntrinsicSimplificationRef

How `project_onto_jet()` fits its polynomial.
*/
struct Jet_projection_parameters
{
  /// The weights of the fit.
  Jet_weighting weighting = Jet_weighting::unweighted;
  /// Degree of the fitted polynomial, 1 to 4.
  int degree_fitting = 2;
  /// Degree of CGAL's Monge form (`unweighted` only), 1 to `degree_fitting`.
  int degree_monge = 2;
  /// The scale `h` of `gaussian` weights (> 0, in the points' unit).
  double gaussian_scale = 0;
};

namespace internal {

inline void check(const Jet_projection_parameters& prm)
{
  const std::string who = "project_onto_jet(): ";
  if (prm.degree_fitting < 1 || prm.degree_fitting > 4)
    throw Invalid_input(who + "degree_fitting is " + std::to_string(prm.degree_fitting) + "; it must be 1 to 4.");
  if (prm.weighting == Jet_weighting::unweighted && (prm.degree_monge < 1 || prm.degree_monge > prm.degree_fitting))
    throw Invalid_input(who + "degree_monge is " + std::to_string(prm.degree_monge) +
                        "; it must be 1 to degree_fitting (" + std::to_string(prm.degree_fitting) + ").");
  if (prm.weighting == Jet_weighting::gaussian && !(prm.gaussian_scale > 0 && std::isfinite(prm.gaussian_scale)))
    throw Invalid_input(who + "gaussian weights need a finite gaussian_scale > 0.");
}

inline int number_of_monomials(int degree) { return (degree + 1) * (degree + 2) / 2; }

// The weights of the paper's fits, of the distance to a centre: the global Gaussian, or the
// B-spline whose support reaches just past the farthest of the points from `s` (its weight is
// about 1e-18, dropped by jet_on_plane()).
struct Jet_weights
{
  Jet_weights(const Jet_projection_parameters& prm, const Eigen::Vector3d& s, const std::vector<Eigen::Vector3d>& p)
      : gaussian(prm.weighting == Jet_weighting::gaussian), h(prm.gaussian_scale)
  {
    for (const auto& x : p) support = (std::max)(support, (x - s).norm());
    support *= 1 + 1e-9;
  }

  double operator()(double d) const
  {
    return gaussian ? std::exp(-(d * d) / (h * h)) : quadratic_b_spline(1.5 * d / support);
  }

  bool gaussian;
  double h, support = 0;
};

// The support plane of paper section 3.2: through the weighted centroid of the points `p`,
// normal to the smallest axis of their weighted covariance (weights of the distance to `s`), and
// `q`, the projection of `s` onto it; `u`, `v` and `n` a direct orthonormal frame.
struct Support_plane
{
  Eigen::Vector3d q, u, v, n;
};

inline Support_plane support_plane(const Eigen::Vector3d& s, const std::vector<Eigen::Vector3d>& p,
                                   const Jet_weights& weight)
{
  std::vector<double> w(p.size());
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  double total = 0;
  for (std::size_t j = 0; j < p.size(); ++j) {
    w[j] = weight((p[j] - s).norm());
    centroid += w[j] * (p[j] - s);
    total += w[j];
  }
  double squares = 0;
  for (double x : w) squares += x * x;
  if (!(total * total >= 3 * squares)) { // fewer than 3 points effectively weighted (an outlier): equal weights
    std::fill(w.begin(), w.end(), 1.0);
    centroid = Eigen::Vector3d::Zero();
    for (const auto& x : p) centroid += x - s;
    total = double(p.size());
  }
  centroid = s + centroid / total;
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (std::size_t j = 0; j < p.size(); ++j) cov += w[j] * (p[j] - centroid) * (p[j] - centroid).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen;
  eigen.computeDirect(cov);
  Support_plane plane;
  plane.n = eigen.eigenvectors().col(0).normalized();
  plane.u = eigen.eigenvectors().col(2).normalized();
  plane.v = plane.n.cross(plane.u);
  plane.q = s - (s - centroid).dot(plane.n) * plane.n;
  return plane;
}

// The polynomial z(x, y) over the plane around q, fitted to the points `p` by weighted least
// squares (weights of the distance to q), in coordinates scaled by the weights' support
// (conditioning): q moved onto it, and its unit normal there. Where the points do not determine
// the degree (fewer weighted points than monomials, or all on a curve) it is lowered, down to the
// plane itself.
inline std::pair<Eigen::Vector3d, Eigen::Vector3d> jet_on_plane(const Support_plane& plane,
                                                                const std::vector<Eigen::Vector3d>& p,
                                                                const Jet_weights& weight, int degree)
{
  const double scale = weight.support > 0 ? weight.support : 1;
  std::vector<double> w(p.size());
  double heaviest = 0;
  for (std::size_t j = 0; j < p.size(); ++j) heaviest = (std::max)(heaviest, w[j] = weight((p[j] - plane.q).norm()));
  // Rows of negligible weight dropped (the B-spline's farthest point, the Gaussian's tail): they
  // would count towards the monomials without determining them.
  std::vector<std::array<double, 4> > rows; // x, y, z, sqrt(weight)
  for (std::size_t j = 0; j < p.size(); ++j) {
    if (!(w[j] > 1e-8 * heaviest)) continue;
    const Eigen::Vector3d e = p[j] - plane.q;
    rows.push_back({{e.dot(plane.u) / scale, e.dot(plane.v) / scale, e.dot(plane.n) / scale, std::sqrt(w[j])}});
  }
  for (int d = degree; d >= 1; --d) {
    const int monomials = number_of_monomials(d);
    if (int(rows.size()) < monomials) continue;
    Eigen::MatrixXd A(rows.size(), monomials);
    Eigen::VectorXd b(rows.size());
    for (std::size_t r = 0; r < rows.size(); ++r) {
      const auto& row = rows[r];
      int c = 0;
      for (int total_degree = 0; total_degree <= d; ++total_degree)
        for (int k = total_degree; k >= 0; --k) // x^k y^(total_degree - k)
          A(Eigen::Index(r), c++) = row[3] * std::pow(row[0], k) * std::pow(row[1], total_degree - k);
      b(Eigen::Index(r)) = row[3] * row[2];
    }
    const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(A);
    if (qr.rank() < monomials) continue;
    const Eigen::VectorXd a = qr.solve(b);
    // a(0) the height at q, a(1) = dz/dx, a(2) = dz/dy (the coordinates share one scale).
    if (!(std::isfinite(a(0)) && std::isfinite(a(1)) && std::isfinite(a(2))) || std::abs(a(0)) > 1) continue;
    return {plane.q + scale * a(0) * plane.n, (plane.n - a(1) * plane.u - a(2) * plane.v).normalized()};
  }
  return {plane.q, plane.n};
}

} // namespace internal

/*!
\ingroup PkgIntrinsicSimplificationRef

\brief Projects `query` onto a bivariate polynomial fitted to it and its `neighbors` (paper
sections 3.2 and 3.3.2), and returns the projected point with the polynomial's unit normal there.

With `Jet_weighting::unweighted`, CGAL's `Monge_via_jet_fitting` is fitted to `query` (first) and
its neighbours and the result is its Monge origin and normal, as in `jet_smooth_point_set()`. With
weights, the paper's moving least squares: a support plane through the weighted centroid of the
points, normal to the smallest axis of their weighted covariance; `query` projected onto it
gives `q`; a polynomial of degree `degree_fitting` in the plane's coordinates around `q`, fitted by
weighted least squares with weights of the distances to `q`; the result is `q` moved onto it. Where
the neighbours do not determine the polynomial (too few, or all on a curve), the degree is lowered,
down to the plane. A projection that lands farther from every neighbour than half the farthest
neighbour's distance to `query` extrapolates the data (an isolated outlier beyond the scan's
edge): `query` is then returned unmoved, with the fit's normal.

The normal's orientation is arbitrary: orient it with a known normal if one is needed.

\tparam Kernel a CGAL kernel
\tparam PointRange a range of `Kernel::Point_3`
\param query the point projected, a data point of the fit (not repeated among `neighbors`)
\param neighbors the other points fitted, at least 3, not all on a line
\param prm the fit
\throws Invalid_input on parameters out of range, or fewer than 3 neighbours.
*/
template <class Kernel, class PointRange>
std::pair<typename Kernel::Point_3, typename Kernel::Vector_3>
project_onto_jet(const typename Kernel::Point_3& query, const PointRange& neighbors, const Jet_projection_parameters& prm)
{
  typedef typename Kernel::Point_3 Point_3;
  typedef typename Kernel::Vector_3 Vector_3;
  internal::check(prm);
  const Eigen::Vector3d s(CGAL::to_double(query.x()), CGAL::to_double(query.y()), CGAL::to_double(query.z()));
  std::vector<Eigen::Vector3d> p{s}; // the query is fitted too
  for (const Point_3& x : neighbors) p.emplace_back(CGAL::to_double(x.x()), CGAL::to_double(x.y()), CGAL::to_double(x.z()));
  if (p.size() < 4)
    throw Invalid_input("project_onto_jet(): " + std::to_string(p.size() - 1) + " neighbours; at least 3 are needed.");

  // A projection that lands farther from every fitted point than half the farthest of them from
  // the query is an extrapolation (an isolated outlier beyond the data): the query stays where it
  // is, with the fit's normal. So does a fit that is not finite, with the points' plane's normal.
  double farthest = 0;
  for (const auto& x : p) farthest = (std::max)(farthest, (x - s).norm());
  const auto checked = [&](const Eigen::Vector3d& point, Eigen::Vector3d normal) -> std::pair<Point_3, Vector_3> {
    if (!(point.allFinite() && normal.allFinite())) {
      Jet_projection_parameters equal; // Gaussian weights of infinite scale: all 1
      equal.weighting = Jet_weighting::gaussian;
      equal.gaussian_scale = std::numeric_limits<double>::infinity();
      normal = internal::support_plane(s, p, internal::Jet_weights(equal, s, p)).n;
      return {query, Vector_3(normal[0], normal[1], normal[2])};
    }
    double nearest = std::numeric_limits<double>::infinity();
    for (std::size_t j = 1; j < p.size(); ++j) nearest = (std::min)(nearest, (p[j] - point).norm());
    const bool moved = nearest <= 0.5 * farthest;
    return {moved ? Point_3(point[0], point[1], point[2]) : query, Vector_3(normal[0], normal[1], normal[2])};
  };

  if (prm.weighting == Jet_weighting::unweighted) {
    // CGAL's jet needs as many points as monomials: lower the degrees until it has them.
    const int available = int(p.size());
    int d = prm.degree_fitting;
    while (d > 1 && internal::number_of_monomials(d) > available) --d;
    std::vector<Point_3> fitted;
    fitted.reserve(p.size() + 1);
    fitted.push_back(query); // first: the Monge origin is its projection
    for (const Point_3& x : neighbors) fitted.push_back(x);
    typedef CGAL::Monge_via_jet_fitting<Kernel> Fitting;
    Fitting fitting;
    const typename Fitting::Monge_form monge =
        fitting(fitted.begin(), fitted.end(), std::size_t(d), std::size_t((std::min)(prm.degree_monge, d)));
    const Point_3 o = monge.origin();
    const Vector_3 m = monge.normal_direction();
    return checked(Eigen::Vector3d(CGAL::to_double(o.x()), CGAL::to_double(o.y()), CGAL::to_double(o.z())),
                   Eigen::Vector3d(CGAL::to_double(m.x()), CGAL::to_double(m.y()), CGAL::to_double(m.z())));
  }

  const internal::Jet_weights weights(prm, s, p);
  const internal::Support_plane plane = internal::support_plane(s, p, weights);
  const auto [point, normal] = internal::jet_on_plane(plane, p, weights, prm.degree_fitting);
  return checked(point, normal);
}

} // namespace Intrinsic_simplification
} // namespace CGAL

#endif // CGAL_INTRINSIC_SIMPLIFICATION_JET_PROJECTION_H

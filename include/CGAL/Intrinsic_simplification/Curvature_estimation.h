// Copyright (c) 2026 The Intrinsic_simplification developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_INTRINSIC_SIMPLIFICATION_CURVATURE_ESTIMATION_H
#define CGAL_INTRINSIC_SIMPLIFICATION_CURVATURE_ESTIMATION_H

#include <CGAL/Intrinsic_simplification/Enhanced_neighborhoods.h>
#include <CGAL/Intrinsic_simplification/errors.h>
#include <CGAL/Intrinsic_simplification/internal/parallel.h>

#include <CGAL/Monge_via_jet_fitting.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <string>
#include <vector>

// Curvature-sensitive sampling (paper section 4, figure 8): two estimates of how much the surface
// bends at every point, and the mapping from an estimate to the point weights
// (`parameters::point_weights`) that make the samples crowd where it bends.

namespace CGAL {
namespace Intrinsic_simplification {
namespace internal {

template <class PointRange, class NamedParameters>
std::vector<typename CGAL::Point_set_processing_3_np_helper<PointRange, NamedParameters>::Geom_traits::Point_3>
points_of(const PointRange& points, const NamedParameters& np)
{
  typedef CGAL::Point_set_processing_3_np_helper<PointRange, NamedParameters> NP_helper;
  const auto point_map = NP_helper::get_const_point_map(points, np);
  std::vector<typename NP_helper::Geom_traits::Point_3> p;
  for (auto it = points.begin(); it != points.end(); ++it) p.push_back(get(point_map, *it));
  return p;
}

inline Enhanced_neighborhood_parameters neighborhoods_from(unsigned int k, const std::string& who)
{
  if (k < 3 || k > 1024)
    throw Invalid_input(who + "k is " + std::to_string(k) + "; it must be 3 to 1024.");
  Enhanced_neighborhood_parameters prm;
  prm.min_neighbors = k;
  prm.max_neighbors = (std::max)(prm.max_neighbors, std::size_t(4) * k);
  return prm;
}

// The enhanced neighbourhoods of `p` grown from k neighbours; a refusal names the calling function and k.
template <class Kernel, class ConcurrencyTag>
Enhanced_neighborhoods<Kernel> neighborhoods_of(const std::vector<typename Kernel::Point_3>& p, unsigned int k,
                                                const std::string& who)
{
  const Enhanced_neighborhood_parameters prm = neighborhoods_from(k, who);
  try {
    return Enhanced_neighborhoods<Kernel>(p, prm, ConcurrencyTag());
  } catch (const Invalid_input& e) {
    throw Invalid_input(who + e.what() + " (k is " + std::to_string(k) + ": give a smaller k, or more points)");
  }
}

template <class PointRange, class OutputMap, class Values>
void put_in_order(PointRange& points, OutputMap map, const Values& values)
{
  std::size_t i = 0;
  for (auto it = points.begin(); it != points.end(); ++it) put(map, *it, values[i++]);
}

} // namespace internal

/*!
\ingroup PkgIntrinsicSimplificationRef

\brief Estimates the surface variation of every point (Pauly, Gross and Kobbelt, "Efficient
simplification of point-sampled surfaces", 2002), as the paper does for its curvature-sensitive
sampling: `l0 / (l0 + l1 + l2)`, the eigenvalues `l0 <= l1 <= l2` of the weighted covariance of the
point's enhanced neighbourhood (`Enhanced_neighborhoods`, grown from `k` nearest neighbours).

It is 0 on a plane and at most 1/3; on a smooth surface it grows as the square of the curvature
times the neighbourhood's radius, so it depends on `k` and on the local spacing, and it is rough
on a random sampling: on a spheroid its rank correlation with the exact curvature is 0.45 at
`k` = 8 and 0.64 at 24, against 0.9999 for `estimate_jet_curvature()` (user manual,
"Curvature-sensitive sampling"). It is large at creases and corners, where a jet fits no smooth
polynomial. It costs a fraction of the jets (no fit: a 3x3 eigen-decomposition per step).

\tparam ConcurrencyTag `CGAL::Sequential_tag` or `CGAL::Parallel_tag`
\tparam PointRange a model of `Range` with a `ForwardIterator`
\tparam OutputMap a writable property map from the range's value type to a number
\param points the input points (only the output map is written)
\param k the number of nearest neighbours a neighbourhood starts from, 3 to 1024 (the paper: 8
       to 18); more neighbours smooth the estimate over a larger area
\param variation receives the estimate of every point
\param np an optional sequence of named parameters among the ones listed below
\cgalNamedParamsBegin
  \cgalParamNBegin{point_map}
    \cgalParamDescription{a property map associating points to the elements of the point range `points`}
    \cgalParamType{a model of `ReadablePropertyMap` whose key type is the value type of the iterator of
                   `PointRange` and whose value type is `geom_traits::Point_3`}
    \cgalParamDefault{`CGAL::Identity_property_map<geom_traits::Point_3>`; for a `CGAL::Point_set_3`, its point map}
  \cgalParamNEnd

  \cgalParamNBegin{geom_traits}
    \cgalParamDescription{an instance of a geometric traits class}
    \cgalParamType{a model of `Kernel`}
    \cgalParamDefault{a CGAL kernel deduced from the point type, using `CGAL::Kernel_traits`}
  \cgalParamNEnd
\cgalNamedParamsEnd
\throws Invalid_input on non-finite coordinates, fewer than `k + 1` distinct positions or `k` out of range
*/
template <class ConcurrencyTag, class PointRange, class OutputMap,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
void estimate_surface_variation(PointRange& points, unsigned int k, OutputMap variation,
                                const NamedParameters& np = CGAL::parameters::default_values())
{
  typedef typename CGAL::Point_set_processing_3_np_helper<PointRange, NamedParameters>::Geom_traits Kernel;
  const std::vector<typename Kernel::Point_3> p = internal::points_of(points, np);
  const Enhanced_neighborhoods<Kernel> neighborhoods =
      internal::neighborhoods_of<Kernel, ConcurrencyTag>(p, k, "estimate_surface_variation(): ");
  std::vector<double> values(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) values[i] = neighborhoods.surface_variation(i);
  internal::put_in_order(points, variation, values);
}

/*!
\ingroup PkgIntrinsicSimplificationRef

\brief Estimates the curvedness `sqrt((k1^2 + k2^2) / 2)` of every point, `k1` and `k2` the principal
curvatures of a jet fitted by CGAL's `Monge_via_jet_fitting` to the point and its enhanced
neighbourhood (`Enhanced_neighborhoods`, grown from `k` nearest neighbours), in the points' inverse
unit.

Unlike `estimate_surface_variation()` it estimates the curvature itself (the inverse of a
length: on a spheroid the median relative error is 0.14 % at `k` = 24), and it sees saddles and
cylinders as they are; where the neighbourhood spans a crease it fits the polynomial that bends
most, so its value there depends on `k`. It costs one least-squares fit per point: several times
the surface variation (benchmarks.md, "Curvature estimates").

\tparam ConcurrencyTag `CGAL::Sequential_tag` or `CGAL::Parallel_tag`
\tparam PointRange a model of `Range` with a `ForwardIterator`
\tparam OutputMap a writable property map from the range's value type to a number
\param points the input points
\param k the number of nearest neighbours a neighbourhood starts from, 6 to 1024 (24 is CGAL's
       advice for jets on real scans)
\param curvedness receives the estimate of every point
\param np an optional sequence of named parameters among the ones listed below
\cgalNamedParamsBegin
  \cgalParamNBegin{point_map}
    \cgalParamDescription{a property map associating points to the elements of the point range `points`}
    \cgalParamType{a model of `ReadablePropertyMap` whose key type is the value type of the iterator of
                   `PointRange` and whose value type is `geom_traits::Point_3`}
    \cgalParamDefault{`CGAL::Identity_property_map<geom_traits::Point_3>`; for a `CGAL::Point_set_3`, its point map}
  \cgalParamNEnd

  \cgalParamNBegin{degree_fitting}
    \cgalParamDescription{the degree of the fitted polynomial (as in `jet_estimate_normals()`)}
    \cgalParamType{int, from 2 to 4}
    \cgalParamDefault{`2`}
    \cgalParamExtra{see `CGAL::Monge_via_jet_fitting`. Where duplicate positions leave fewer neighbours than the
                    polynomial has coefficients, the largest degree they determine is fitted; with fewer than 5
                    neighbours the estimate is 0.}
  \cgalParamNEnd

  \cgalParamNBegin{degree_monge}
    \cgalParamDescription{the degree of the Monge form, whose coefficients give the principal curvatures}
    \cgalParamType{int, from 2 to `degree_fitting`}
    \cgalParamDefault{`2`}
    \cgalParamExtra{see `CGAL::Monge_via_jet_fitting`}
  \cgalParamNEnd

  \cgalParamNBegin{geom_traits}
    \cgalParamDescription{an instance of a geometric traits class}
    \cgalParamType{a model of `Kernel`}
    \cgalParamDefault{a CGAL kernel deduced from the point type, using `CGAL::Kernel_traits`}
  \cgalParamNEnd
\cgalNamedParamsEnd
\throws Invalid_input on non-finite coordinates, fewer than `k + 1` distinct positions, or
        parameters out of range
*/
template <class ConcurrencyTag, class PointRange, class OutputMap,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
void estimate_jet_curvature(PointRange& points, unsigned int k, OutputMap curvedness,
                            const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  typedef typename CGAL::Point_set_processing_3_np_helper<PointRange, NamedParameters>::Geom_traits Kernel;
  typedef typename Kernel::Point_3 Point_3;
  const std::string who = "estimate_jet_curvature(): ";
  const int degree_fitting = int(choose_parameter(get_parameter(np, CGAL::internal_np::degree_fitting), 2));
  const int degree_monge = int(choose_parameter(get_parameter(np, CGAL::internal_np::degree_monge), 2));
  if (degree_fitting < 2 || degree_fitting > 4 || degree_monge < 2 || degree_monge > degree_fitting)
    throw Invalid_input(who + "degree_fitting is " + std::to_string(degree_fitting) + " and degree_monge " +
                        std::to_string(degree_monge) + "; curvatures need 2 <= degree_monge <= degree_fitting <= 4.");
  if (k < 6) throw Invalid_input(who + "k is " + std::to_string(k) + "; a jet of degree 2 needs k >= 6.");
  const std::vector<Point_3> p = internal::points_of(points, np);
  const Enhanced_neighborhoods<Kernel> neighborhoods = internal::neighborhoods_of<Kernel, ConcurrencyTag>(p, k, who);
  std::vector<double> values(p.size());
  internal::for_each_index<ConcurrencyTag>(p.size(), [&](std::size_t i) {
    std::vector<Point_3> fitted{p[i]}; // first: the Monge origin is its projection
    for (std::size_t j : neighborhoods.neighbors(i)) fitted.push_back(p[j]);
    if (fitted.size() < 6) return; // too few distinct neighbours for any curvature: 0
    // Fewer neighbours than monomials (duplicates cut the neighbourhood): the largest degree they determine.
    std::size_t d = std::size_t(degree_fitting);
    while ((d + 1) * (d + 2) / 2 > fitted.size()) --d;
    typedef CGAL::Monge_via_jet_fitting<Kernel> Fitting;
    Fitting fitting;
    const typename Fitting::Monge_form monge =
        fitting(fitted.begin(), fitted.end(), d, std::size_t((std::min)(degree_monge, int(d))));
    const double k1 = CGAL::to_double(monge.principal_curvatures(0)), k2 = CGAL::to_double(monge.principal_curvatures(1));
    const double c = std::sqrt(0.5 * (k1 * k1 + k2 * k2));
    values[i] = std::isfinite(c) ? c : 0;
  });
  internal::put_in_order(points, curvedness, values);
}

/*!
\ingroup PkgIntrinsicSimplificationRef

\brief The point weights (`parameters::point_weights`) of a curvature-sensitive sampling: from a
curvature estimate `c` of every point (`estimate_surface_variation()`, `estimate_jet_curvature()`
or any measure >= 0 of how much matters there), `w = 1 + strength * min(1, c / c95)`, `c95` the
estimate below which 95 % of the points lie.

Weights run from 1 (flat) to `1 + strength` (the 5 % most curved points and beyond), linearly in
the estimate between: since samples crowd as the square of the weight, the most curved parts get
up to `(1 + strength)^2` times the samples per area of the flat ones, whatever the estimate's unit.
The 95th percentile, not the maximum, sets the scale, so that a few outliers or creases do not
flatten everything else. `strength` 0, or an estimate 0 at 95 % of the points, gives weights all
1: the uniform sampling, bit for bit.

\param estimates the estimate of every point, in input order, finite and >= 0
\param strength the sensitivity, in [0, 100]
\returns one weight per point, in input order
\throws Invalid_input on a negative or non-finite estimate (naming its index) or a strength out of range
*/
template <class EstimateRange>
std::vector<double> curvature_weights(const EstimateRange& estimates, double strength)
{
  const std::string who = "curvature_weights(): ";
  if (!(strength >= 0 && strength <= 100))
    throw Invalid_input(who + "strength is " + internal::number(strength) + "; it must be in [0, 100] (0: uniform).");
  std::vector<double> c(std::begin(estimates), std::end(estimates));
  for (std::size_t i = 0; i < c.size(); ++i)
    if (!(c[i] >= 0 && std::isfinite(c[i])))
      throw Invalid_input(who + "the estimate of point " + std::to_string(i) + " is " + internal::number(c[i]) +
                          "; estimates must be finite and >= 0.");
  std::vector<double> w(c.size(), 1.0);
  if (c.empty() || strength == 0) return w;
  std::vector<double> sorted = c;
  const std::size_t rank = std::size_t(0.95 * double(sorted.size() - 1));
  std::nth_element(sorted.begin(), sorted.begin() + std::ptrdiff_t(rank), sorted.end());
  const double c95 = sorted[rank];
  if (!(c95 > 0)) return w;
  for (std::size_t i = 0; i < c.size(); ++i) w[i] = 1 + strength * (std::min)(1.0, c[i] / c95);
  return w;
}

} // namespace Intrinsic_simplification
} // namespace CGAL

#endif // CGAL_INTRINSIC_SIMPLIFICATION_CURVATURE_ESTIMATION_H

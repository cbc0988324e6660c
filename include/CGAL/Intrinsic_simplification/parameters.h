// Copyright (c) 2026 The Intrinsic_simplification developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_INTRINSIC_SIMPLIFICATION_PARAMETERS_H
#define CGAL_INTRINSIC_SIMPLIFICATION_PARAMETERS_H

#include <CGAL/Named_function_parameters.h>

#include <cstddef>
#include <functional>
#include <limits>

namespace CGAL {
namespace Intrinsic_simplification {
namespace internal_np {
// Tags of the package's own named parameters (kept out of CGAL::parameters, where a later CGAL
// may add the same names).
enum density_bound_t { density_bound };
enum local_density_bound_t { local_density_bound };
enum grid_spacing_t { grid_spacing };
enum offset_radius_t { offset_radius };
enum max_offset_radius_t { max_offset_radius };
enum max_band_nodes_t { max_band_nodes };
enum insertion_radii_t { insertion_radii };
enum voronoi_cells_t { voronoi_cells };
enum density_report_t { density_report };
enum number_of_band_nodes_t { number_of_band_nodes };
enum border_points_t { border_points };
enum point_weights_t { point_weights };
enum curvature_sensitivity_t { curvature_sensitivity };
enum jet_weighting_t { jet_weighting };
enum fitting_neighbors_t { fitting_neighbors };
enum source_indices_t { source_indices };
enum fill_holes_t { fill_holes };
} // namespace internal_np

/// In `voronoi_cells`: the cell of an input point whose component of the band has no sample.
constexpr std::size_t no_cell = (std::numeric_limits<std::size_t>::max)();
/// In `source_indices`: a point that fills a hole (it comes from no input point).
constexpr std::size_t no_source = (std::numeric_limits<std::size_t>::max)();

/*!
\ingroup PkgIntrinsicSimplificationRef

The package's named parameters. In CGAL 5.5 a package parameter cannot be chained after a
built-in one (`CGAL::parameters::point_map(pm).density_bound(r)` does not compile), but it can
start a chain (`parameters::density_bound(r).point_map(pm)`), and `combine(a, b)` joins two packs:
`combine(parameters::density_bound(r), parameters::insertion_radii(std::ref(radii)),
CGAL::parameters::point_map(pm).callback(cb))`. Package parameters do not chain with each other
either: join them with `combine()`.
*/
namespace parameters {

#define CGAL_INTRINSIC_SIMPLIFICATION_PARAMETER(NAME)                                                     \
  template <class T>                                                                                      \
  CGAL::Named_function_parameters<T, internal_np::NAME##_t> NAME(const T& value)                          \
  {                                                                                                       \
    return CGAL::Named_function_parameters<T, internal_np::NAME##_t>(value);                              \
  }

/// A density bound `rho > 0`: the sampling stops once every input point is closer than `rho` to a sample (default: unused; `intrinsic_simplify_point_set()`).
CGAL_INTRINSIC_SIMPLIFICATION_PARAMETER(density_bound)
/// A density bound `rho(p) > 0` per point, a readable property map: the sampling stops once every point `p` is within its `rho(p)` of a sample (default: unused; `intrinsic_simplify_point_set()`).
CGAL_INTRINSIC_SIMPLIFICATION_PARAMETER(local_density_bound)
/// The grid spacing `h` of the offset band (default: from the points' average spacing and the output asked for; `intrinsic_simplify_point_set()`).
CGAL_INTRINSIC_SIMPLIFICATION_PARAMETER(grid_spacing)
/// One radius for every ball of the offset band (default: adaptive balls; `intrinsic_simplify_point_set()`).
CGAL_INTRINSIC_SIMPLIFICATION_PARAMETER(offset_radius)
/// The largest radius of the adaptive balls (default: twice the uniform radius; `intrinsic_simplify_point_set()`).
CGAL_INTRINSIC_SIMPLIFICATION_PARAMETER(max_offset_radius)
/// The largest number of nodes of the offset band (default: `max(10^8, 16 n)` for `n` input points; `intrinsic_simplify_point_set()`).
CGAL_INTRINSIC_SIMPLIFICATION_PARAMETER(max_band_nodes)
/// Output, `std::ref(v)` of a `std::vector<double>`: the insertion radius of every sample, in output order (`intrinsic_simplify_point_set()`).
CGAL_INTRINSIC_SIMPLIFICATION_PARAMETER(insertion_radii)
/// Output, `std::ref(v)` of a `std::vector<std::size_t>`: per input point, the output rank of the sample whose Voronoi cell holds it, or `no_cell` (`intrinsic_simplify_point_set()`).
CGAL_INTRINSIC_SIMPLIFICATION_PARAMETER(voronoi_cells)
/// Output, `std::ref(r)` of a `Density_report`: the independent check of the result (`intrinsic_simplify_point_set()`).
CGAL_INTRINSIC_SIMPLIFICATION_PARAMETER(density_report)
/// Output, `std::ref(x)` of a `std::size_t`: the number of nodes of the offset band, all its groups together (`intrinsic_simplify_point_set()`).
CGAL_INTRINSIC_SIMPLIFICATION_PARAMETER(number_of_band_nodes)
/// Output, `std::ref(v)` of a `std::vector<bool>`: per input point, whether it is a border point (`Enhanced_neighborhoods::is_border()`; `intrinsic_simplify_point_set()`).
CGAL_INTRINSIC_SIMPLIFICATION_PARAMETER(border_points)
/// The weight `w` of every point, a readable property map to numbers in [1e-30, 1e30]: lengths are integrals of `w`, and samples crowd where it is large (default: 1; `intrinsic_simplify_point_set()`).
CGAL_INTRINSIC_SIMPLIFICATION_PARAMETER(point_weights)
/// Curvature-sensitive sampling: a strength `S` in [0, 100], the points weighing from 1 where flat to `1 + S` where most curved (default: 0, uniform; `intrinsic_simplify_point_set()`, `curvature_weights()`).
CGAL_INTRINSIC_SIMPLIFICATION_PARAMETER(curvature_sensitivity)

/// Resampling: the weights of the fits, a `Jet_weighting` (default: `Jet_weighting::unweighted`; `intrinsic_resample_point_set()`).
CGAL_INTRINSIC_SIMPLIFICATION_PARAMETER(jet_weighting)
/// Resampling: how many nearest neighbours each fit starts from, 6 to 1024 (default: 24; `intrinsic_resample_point_set()`).
CGAL_INTRINSIC_SIMPLIFICATION_PARAMETER(fitting_neighbors)
/// Output of resampling, `std::ref(v)` of a `std::vector<std::size_t>`: per output point, the input point it was projected from, or `no_source` (`intrinsic_resample_point_set()`).
CGAL_INTRINSIC_SIMPLIFICATION_PARAMETER(source_indices)
/// Resampling: whether the holes the band bridges are filled, a `bool` (default: true; `intrinsic_resample_point_set()`).
CGAL_INTRINSIC_SIMPLIFICATION_PARAMETER(fill_holes)

#undef CGAL_INTRINSIC_SIMPLIFICATION_PARAMETER

/// Joins two named-parameter packs into one (the parameters of `a` first).
template <class T, class Tag, class NP>
CGAL::Named_function_parameters<T, Tag, NP>
combine(const CGAL::Named_function_parameters<T, Tag, CGAL::internal_np::No_property>& a, const NP& b)
{
  return CGAL::Named_function_parameters<T, Tag, NP>(a.v, b);
}

template <class T, class Tag, class Base, class NP>
auto combine(const CGAL::Named_function_parameters<T, Tag, Base>& a, const NP& b)
{
  auto rest = combine(static_cast<const Base&>(a), b);
  return CGAL::Named_function_parameters<T, Tag, decltype(rest)>(a.v, rest);
}

/// Joins three or more packs.
template <class A, class B, class C, class... More>
auto combine(const A& a, const B& b, const C& c, const More&... more)
{
  return combine(a, combine(b, c, more...));
}

} // namespace parameters
} // namespace Intrinsic_simplification
} // namespace CGAL

#endif // CGAL_INTRINSIC_SIMPLIFICATION_PARAMETERS_H

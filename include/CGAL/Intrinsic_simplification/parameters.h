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

/// Density bound rho > 0: sampling stops once the farthest distance is below it.
CGAL_INTRINSIC_SIMPLIFICATION_PARAMETER(density_bound)
/// A readable property map from the range's value type to a length rho(p) > 0, a density bound per point: sampling stops once every point is within its rho of a sample (`intrinsic_simplify_point_set()`).
CGAL_INTRINSIC_SIMPLIFICATION_PARAMETER(local_density_bound)
/// Grid spacing h of the offset band.
CGAL_INTRINSIC_SIMPLIFICATION_PARAMETER(grid_spacing)
/// Radius r of the offset balls.
CGAL_INTRINSIC_SIMPLIFICATION_PARAMETER(offset_radius)
/// Largest radius of the adaptive balls (default: twice the uniform radius; never below it); ignored with `offset_radius`.
CGAL_INTRINSIC_SIMPLIFICATION_PARAMETER(max_offset_radius)
/// Refuse bands of more nodes (default 10^8).
CGAL_INTRINSIC_SIMPLIFICATION_PARAMETER(max_band_nodes)
/// Output: `std::vector<double>&` receiving the insertion radius of every sample, in output order.
CGAL_INTRINSIC_SIMPLIFICATION_PARAMETER(insertion_radii)
/// Output: `std::vector<std::size_t>&` receiving, per input point (input order), the output rank of the sample whose Voronoi cell holds it (`no_cell` when its component has no sample: the sampling was interrupted, or the components outnumber the points asked).
CGAL_INTRINSIC_SIMPLIFICATION_PARAMETER(voronoi_cells)
/// Output: `Density_report&` receiving the independent check of the result.
CGAL_INTRINSIC_SIMPLIFICATION_PARAMETER(density_report)
/// Output: `std::size_t&` receiving the number of nodes of the offset band (of all its groups).
CGAL_INTRINSIC_SIMPLIFICATION_PARAMETER(number_of_band_nodes)
/// Output: `std::vector<bool>&` receiving, per input point (input order), whether it is a border point (`Enhanced_neighborhoods::is_border()`: the rim of a boundary or of a hole too large to bridge; its ball does not grow across it).
CGAL_INTRINSIC_SIMPLIFICATION_PARAMETER(border_points)
/// A readable property map from the range's value type to a number, the weight `w > 0` of every point (a `Point_set_3` property map works): distances are integrals of `w` along the path, and samples crowd where it is large (`intrinsic_simplify_point_set()`).
CGAL_INTRINSIC_SIMPLIFICATION_PARAMETER(point_weights)
/// Curvature-sensitive sampling: a strength `S` in [0, 100] (default 0: uniform); the points weigh `1` where flat to `1 + S` where most curved, from their surface variation (`curvature_weights()`, `estimate_surface_variation()`).
CGAL_INTRINSIC_SIMPLIFICATION_PARAMETER(curvature_sensitivity)

/// Resampling: the weights of the local fit, a `Jet_weighting` (`intrinsic_resample_point_set()`).
CGAL_INTRINSIC_SIMPLIFICATION_PARAMETER(jet_weighting)
/// Resampling: how many nearest neighbours each local fit starts from (`intrinsic_resample_point_set()`).
CGAL_INTRINSIC_SIMPLIFICATION_PARAMETER(fitting_neighbors)
/// Output of resampling: `std::vector<std::size_t>&` receiving, per output point, the input point it was projected from, or `no_source` for a point filling a hole.
CGAL_INTRINSIC_SIMPLIFICATION_PARAMETER(source_indices)
/// Resampling: whether the holes the band bridges are filled (`bool`, default true; `intrinsic_resample_point_set()`).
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

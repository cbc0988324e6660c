// Copyright (c) 2026 The Intrinsic_simplification developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_INTRINSIC_SIMPLIFY_POINT_SET_H
#define CGAL_INTRINSIC_SIMPLIFY_POINT_SET_H

#include <CGAL/Intrinsic_simplification/Density_guarantee_checker.h>
#include <CGAL/Intrinsic_simplification/errors.h>
#include <CGAL/Intrinsic_simplification/internal/Sampling_settings.h>
#include <CGAL/Intrinsic_simplification/internal/sample_points.h>
#include <CGAL/Intrinsic_simplification/parameters.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/assertions.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <cstddef>
#include <iterator>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Intrinsic_simplification {
namespace internal {

template <class T> struct is_named_parameters : std::false_type {};
template <class T, class Tag, class Base>
struct is_named_parameters<CGAL::Named_function_parameters<T, Tag, Base> > : std::true_type {};

// The samples (input indices, in progressive order) of a point range, the named parameters'
// outputs written.
template <class ConcurrencyTag, class PointRange, class NamedParameters>
std::vector<std::size_t> intrinsic_sample(const PointRange& points, const NamedParameters& np)
{
  typedef CGAL::Point_set_processing_3_np_helper<PointRange, NamedParameters> NP_helper;
  typedef typename NP_helper::Geom_traits Kernel;
  const std::string function = "intrinsic_simplify_point_set";
  const std::size_t n = std::size_t(std::distance(points.begin(), points.end()));
  check_number_of_points(n, function);
  Sampling_settings settings = sampling_settings(np, n, function);
  read_point_weights(points, np, settings);
  read_local_density_bound(points, np, settings);
  const Scaled_points<PointRange, typename NP_helper::Const_point_map, typename Kernel::Point_3> scaled(
      points, NP_helper::get_const_point_map(points, np), n, settings.who);
  Sampling_result result = sample_points<ConcurrencyTag, Kernel>(scaled, settings, nullptr);
  assign_sampling_outputs(np, result);
  return std::move(result.indices);
}

/// Reorders `points` so that the items of input indices `kept` come first, in that order, the
/// others after them in their original order; returns an iterator to the first of the others.
template <class PointRange>
typename PointRange::iterator move_kept_first(PointRange& points, const std::vector<std::size_t>& kept)
{
  typedef typename std::iterator_traits<typename PointRange::iterator>::value_type Item;
  std::vector<Item> items(points.begin(), points.end());
  std::vector<char> is_kept(items.size(), 0);
  for (std::size_t i : kept) {
    CGAL_precondition(i < items.size());
    is_kept[i] = 1;
  }
  auto out = points.begin();
  for (std::size_t i : kept) *out++ = items[i];
  auto first_removed = out;
  for (std::size_t i = 0; i < items.size(); ++i)
    if (!is_kept[i]) *out++ = items[i];
  return first_removed;
}

} // namespace internal
} // namespace Intrinsic_simplification

/*!
\ingroup PkgIntrinsicSimplificationRef

\brief Simplifies a point set intrinsically, by geodesic farthest point sampling, in place.

Reorders `points` so that the kept points come first, in progressive order (every prefix is a
coarser farthest-point sampling), the others after them in their original order, and returns an
iterator to the first removed point (erase-remove idiom, as `grid_simplify_point_set()`). All
properties of the kept points are kept. On an exception the range is left untouched.

Distances are measured in the offset band of the points, from virtual sources
(`Fast_marching_3`): Euclidean wherever the straight segment stays in the band, polylines inside
it where the surface bends; every input point's distance is evaluated at the point itself, and
the next sample is the farthest input point. With `rho` the final farthest distance, kept points
are at least `rho` apart, every input point is within `rho` of a kept point, and neighbouring kept
points are at most `2 rho` apart; `density_report` checks this in metrics that share nothing with
the band (`Neighbor_graph_density_checker`). With `point_weights` all of this holds in the weighted
metric, lengths being integrals of the weight, and `density_report` checks it there.

\tparam ConcurrencyTag `CGAL::Sequential_tag` or `CGAL::Parallel_tag` (the enhanced neighbourhoods, the
        band construction and the density report on all cores; the same result either way)
\tparam PointRange a model of `Range` whose iterator is a `ForwardIterator`, for instance
        `std::vector<Point_3>` or `CGAL::Point_set_3`

\param points the input points
\param np an optional sequence of named parameters among:
\cgalNamedParamsBegin
  \cgalParamNBegin{point_map} a readable property map from the range's value type to `Point_3` \cgalParamNEnd
  \cgalParamNBegin{geom_traits} a model of `Kernel` \cgalParamNEnd
  \cgalParamNBegin{number_of_output_points} how many points to keep (at most the input size) \cgalParamNEnd
  \cgalParamNBegin{select_percentage} the percentage to keep, in (0, 100]; default 10 when neither a size nor a density bound is given \cgalParamNEnd
  \cgalParamNBegin{random_seed} the seed of the first sample; default 42: results are reproducible bit for bit \cgalParamNEnd
  \cgalParamNBegin{callback} `std::function<bool(double)>` called with the progress in [0, 1]; returning false stops with a valid progressive prefix \cgalParamNEnd
  \cgalParamNBegin{Intrinsic_simplification::parameters::density_bound} stop when the farthest distance falls below rho; with a size, whichever comes first \cgalParamNEnd
  \cgalParamNBegin{Intrinsic_simplification::parameters::local_density_bound}
    \cgalParamDescription{a density bound `rho(p)` per point: points are taken by largest ratio `d(p) / rho(p)` of their distance to the samples over their bound, and sampling stops once every ratio is below 1 (with a size or a percentage, whichever comes first). With `R` the largest ratio left: a sample `b` is at least `R rho(b)` from every earlier sample (so every pair at least `R min(rho(a), rho(b))` apart), every input point `p` within `R rho(p)` of a sample, and two samples whose cells share a boundary point `x` at most `2 R rho(x)` apart; `density_report` checks these local clauses, and `insertion_radii` stay distances, which may then increase (user manual, "Local density bound"). A constant map gives the result of `density_bound` with that value bit for bit. Not with `density_bound`; with `point_weights`, weighted lengths}
    \cgalParamType{a readable property map from the range's value type to a number, finite and > 0, in the points' units (for instance a `Point_set_3` property map)}
    \cgalParamDefault{none: the bound, if any, is `density_bound`}
  \cgalParamNEnd
  \cgalParamNBegin{Intrinsic_simplification::parameters::point_weights}
    \cgalParamDescription{the weight `w` of every point: the speed of the front (`Offset_band_grid_3::set_point_speeds()`), each band node taking the weight of its nearest input point. Distances are then integrals of `w` along the path, and so are rho, `density_bound` and `insertion_radii`: samples crowd where `w` is large, a region of weight 2 getting about 4 times the samples per area of a region of weight 1. Weights all equal to one give the unweighted result bit for bit. `density_report` then checks the weighted guarantee (`Neighbor_graph_density_checker::set_point_weights()`); not with `local_density_bound` too (user manual, "Weights")}
    \cgalParamType{a readable property map from the range's value type to a number, finite and > 0, from 1e-30 to 1e30 (arrival times are floats), for instance a `Point_set_3` property map}
    \cgalParamDefault{`w = 1` everywhere}
  \cgalParamNEnd
  \cgalParamNBegin{Intrinsic_simplification::parameters::curvature_sensitivity}
    \cgalParamDescription{curvature-sensitive sampling (paper figure 8): every point weighs `w = 1 + S min(1, c / c95)`, `c` its surface variation (`estimate_surface_variation()`, from the enhanced neighbourhoods the call computes anyway), `c95` the value below which 95 % of the points lie (`curvature_weights()`): samples crowd where the surface bends, up to `(1 + S)^2` times the density of flat parts. Times `point_weights` when both are given; distances are weighted, as with `point_weights` (so are `density_bound` and `local_density_bound`), and so is `density_report`'s check (not with `local_density_bound` too). Uniform below 9 distinct positions (no neighbourhoods). User manual, "Curvature-sensitive sampling"}
    \cgalParamType{`double` `S` in [0, 100]}
    \cgalParamDefault{0: uniform (the result without it, bit for bit)}
  \cgalParamNEnd
  \cgalParamNBegin{Intrinsic_simplification::parameters::grid_spacing, offset_radius, max_offset_radius, max_band_nodes} the offset band (defaults: the grid spacing half the expected output spacing within [0.9 s, 1.5 s], `s` the average spacing of the points; adaptive balls (`adaptive_offset_radii()`) from the uniform radius `r0 = max(2.5 s, 2.5 h / 1.5)` up to `max_offset_radius`, default `2 r0`, reaching each point's enhanced neighbourhood (`Enhanced_neighborhoods`); a given `offset_radius` gives every ball that radius instead; the node limit 16 per input point, at least 10^8) \cgalParamNEnd
  \cgalParamNBegin{Intrinsic_simplification::parameters::insertion_radii, voronoi_cells, density_report, number_of_band_nodes, border_points} outputs (pass `std::ref(x)`; `border_points` is all false for a set of fewer than 9 distinct positions, where no neighbourhood is computed) \cgalParamNEnd
\cgalNamedParamsEnd

\throws Intrinsic_simplification::Invalid_input on an empty range, non-finite coordinates or bad parameters
        (a weight or a local bound out of range names the point's index and its value; `density_report` with
        `local_density_bound` and `point_weights` or `curvature_sensitivity` > 0; `density_bound` with
        `local_density_bound`).
\throws Intrinsic_simplification::Band_size_exceeded when the offset band would be too large.
*/
template <class ConcurrencyTag, class PointRange, class NamedParameters = CGAL::parameters::Default_named_parameters,
          class = std::enable_if_t<Intrinsic_simplification::internal::is_named_parameters<NamedParameters>::value> >
typename PointRange::iterator intrinsic_simplify_point_set(PointRange& points,
                                                           const NamedParameters& np = CGAL::parameters::default_values())
{
  return Intrinsic_simplification::internal::move_kept_first(
      points, Intrinsic_simplification::internal::intrinsic_sample<ConcurrencyTag>(points, np));
}

/*!
\ingroup PkgIntrinsicSimplificationRef

Same as the in-place version, but copies the kept items (the range's value type), in progressive
order, to `out` and leaves `points` unchanged.
*/
template <class ConcurrencyTag, class PointRange, class OutputIterator, class NamedParameters = CGAL::parameters::Default_named_parameters,
          class = std::enable_if_t<!Intrinsic_simplification::internal::is_named_parameters<OutputIterator>::value> >
OutputIterator intrinsic_simplify_point_set(const PointRange& points, OutputIterator out,
                                            const NamedParameters& np = CGAL::parameters::default_values())
{
  const std::vector<std::size_t> kept =
      Intrinsic_simplification::internal::intrinsic_sample<ConcurrencyTag>(points, np);
  std::vector<typename PointRange::const_iterator> items; // random access to any forward range
  items.reserve(std::size_t(std::distance(points.begin(), points.end())));
  for (auto it = points.begin(); it != points.end(); ++it) items.push_back(it);
  for (std::size_t i : kept) *out++ = *items[i];
  return out;
}

} // namespace CGAL

#endif // CGAL_INTRINSIC_SIMPLIFY_POINT_SET_H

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
\param np an optional sequence of named parameters among the ones listed below; the package's own, in
       `Intrinsic_simplification::parameters`, start a chain or are joined to CGAL's with
       `Intrinsic_simplification::parameters::combine()`
\cgalNamedParamsBegin
  \cgalParamNBegin{point_map}
    \cgalParamDescription{a property map associating points to the elements of the point range `points`}
    \cgalParamType{a model of `ReadablePropertyMap` whose key type is the value type of the iterator of
                   `PointRange` and whose value type is `geom_traits::Point_3`}
    \cgalParamDefault{`CGAL::Identity_property_map<geom_traits::Point_3>`; for a `CGAL::Point_set_3`, its point map}
  \cgalParamNEnd

  \cgalParamNBegin{number_of_output_points}
    \cgalParamDescription{how many points to keep}
    \cgalParamType{an integral value, at least 1}
    \cgalParamDefault{unused: `select_percentage` sets the size}
    \cgalParamExtra{At most the number of input points. Points at one position are at distance 0 of each
                    other: at most one point per distinct position is kept.}
    \cgalParamExtra{Replaces `select_percentage`. With `density_bound` or `local_density_bound`, the sampling
                    stops at whichever is reached first.}
  \cgalParamNEnd

  \cgalParamNBegin{select_percentage}
    \cgalParamDescription{the percentage of the input points to keep: `n p / 100` rounded to the nearest integer,
                          at least 1, for `n` input points}
    \cgalParamType{floating scalar value in (0, 100]}
    \cgalParamDefault{`10` when neither `number_of_output_points` nor a density bound (`density_bound`,
                      `local_density_bound`) is given; otherwise unused}
    \cgalParamExtra{Ignored when `number_of_output_points` is given. With a density bound, the sampling stops at
                    whichever is reached first.}
  \cgalParamNEnd

  \cgalParamNBegin{Intrinsic_simplification::parameters::density_bound}
    \cgalParamDescription{the density bound `rho`: the sampling stops once every input point is closer than `rho`
                          to a kept point, so that kept points are at least `rho` apart and every input point is
                          within `rho` of one (\ref ISGuarantee)}
    \cgalParamType{floating scalar value, finite and > 0, in the points' unit}
    \cgalParamDefault{unused: the size alone stops the sampling}
    \cgalParamExtra{With a size (`number_of_output_points` or `select_percentage`), whichever is reached first;
                    without one, the size is not limited. The default grid spacing follows `rho` when it is
                    finer than the size's (`grid_spacing`).}
    \cgalParamExtra{With `point_weights` or `curvature_sensitivity`, `rho` is a weighted length. Not with
                    `local_density_bound` (`Invalid_input`: a constant `local_density_bound` is `density_bound`).}
  \cgalParamNEnd

  \cgalParamNBegin{Intrinsic_simplification::parameters::local_density_bound}
    \cgalParamDescription{a density bound `rho(p)` per point: points are taken by largest ratio `d(p) / rho(p)` of
                          their distance to the kept points over their bound, and the sampling stops once every
                          ratio is below 1. With `R` the largest ratio left, a kept point `b` is at least
                          `R rho(b)` from every earlier one (so every pair at least `R min(rho(a), rho(b))` apart),
                          every input point `p` within `R rho(p)` of a kept point, and two kept points whose cells
                          share a boundary point `x` at most `2 R rho(x)` apart (\ref ISLocalBound)}
    \cgalParamType{a model of `ReadablePropertyMap` whose key type is the value type of the iterator of
                   `PointRange` and whose value type is a number, finite and > 0, in the points' unit (for
                   instance a `Point_set_3` property map)}
    \cgalParamDefault{unused: the bound, if any, is `density_bound`}
    \cgalParamExtra{A constant map gives the result of `density_bound` with that value, bit for bit. The default
                    grid spacing follows the smallest bound. With a size, whichever is reached first.}
    \cgalParamExtra{`insertion_radii` stay distances, and may then increase from one kept point to the next.
                    `density_report` checks the local clauses. Not with `density_bound`; with `point_weights`
                    or `curvature_sensitivity`, the lengths are weighted, and `density_report` is then refused
                    (`Invalid_input`).}
  \cgalParamNEnd

  \cgalParamNBegin{Intrinsic_simplification::parameters::point_weights}
    \cgalParamDescription{the weight `w` of every point, the speed of the front
                          (`Offset_band_grid_3::set_point_speeds()`), each band node taking the weight of its
                          nearest input point: lengths are integrals of `w` along the path, and so are `rho`,
                          `density_bound` and `insertion_radii`; kept points crowd where `w` is large, about as
                          `w^2` per area (\ref ISWeights)}
    \cgalParamType{a model of `ReadablePropertyMap` whose key type is the value type of the iterator of
                   `PointRange` and whose value type is a number in [1e-30, 1e30] (for instance a `Point_set_3`
                   property map)}
    \cgalParamDefault{`w = 1` for every point}
    \cgalParamExtra{The weights are stored in single precision (arrival times are floats). Weights all equal to
                    one give the unweighted result bit for bit. A weight out of range is refused
                    (`Invalid_input`, naming the point and its weight).}
    \cgalParamExtra{`density_report` checks the weighted guarantee
                    (`Neighbor_graph_density_checker::set_point_weights()`). Multiplied by the weights of
                    `curvature_sensitivity` when both are given.}
  \cgalParamNEnd

  \cgalParamNBegin{Intrinsic_simplification::parameters::curvature_sensitivity}
    \cgalParamDescription{the strength `S` of a curvature-sensitive sampling (paper figure 8): every point weighs
                          `w = 1 + S min(1, c / c95)`, `c` its surface variation (`estimate_surface_variation()`,
                          from the enhanced neighbourhoods of the call), `c95` the value below which 95 % of the
                          points lie (`curvature_weights()`): kept points crowd where the surface bends, up to
                          `(1 + S)^2` times the density of flat parts (\ref ISCurvature)}
    \cgalParamType{floating scalar value in [0, 100]}
    \cgalParamDefault{`0`: uniform (the result without it, bit for bit)}
    \cgalParamExtra{Lengths are then weighted, as with `point_weights` (so are `density_bound`,
                    `local_density_bound` and `density_report`'s check), the weights multiplying those of
                    `point_weights` when both are given. A surface variation below `1e-9` counts as 0 (flat).
                    Uniform below 9 distinct positions (no neighbourhoods).}
  \cgalParamNEnd

  \cgalParamNBegin{random_seed}
    \cgalParamDescription{the seed of the first kept point of every connected component of the band (a random
                          point of the largest component without one); every later one is the farthest point}
    \cgalParamType{unsigned int}
    \cgalParamDefault{`42`}
    \cgalParamExtra{The same input and named parameters give the same result bit for bit, with
                    `CGAL::Sequential_tag` and `CGAL::Parallel_tag`.}
  \cgalParamNEnd

  \cgalParamNBegin{callback}
    \cgalParamDescription{a mechanism to get feedback on the advancement of the algorithm while it is running and
                          to interrupt it if needed}
    \cgalParamType{an instance of `std::function<bool(double)>`}
    \cgalParamDefault{unused}
    \cgalParamExtra{It is called on the calling thread before every insertion, with the number of points kept so
                    far over the size asked for (the number of input points when only a density bound stops
                    the sampling), and once with `1.0` at the end. If it returns `false`, the sampling stops and
                    the points kept so far are the result: a valid progressive prefix. The neighbourhoods and the
                    band are built before its first call.}
  \cgalParamNEnd

  \cgalParamNBegin{Intrinsic_simplification::parameters::grid_spacing}
    \cgalParamDescription{the spacing `h` of the offset band's grid (`Offset_band_grid_3`)}
    \cgalParamType{floating scalar value, finite and > 0, in the points' unit}
    \cgalParamDefault{half the expected output spacing, but no finer than `0.9 s` and no coarser than `1.5 s`,
                      `s` the average spacing of the points (outliers left out); the expected output spacing is
                      `s sqrt(n / m)` for `m` points kept of `n`, or `rho` (the smallest `local_density_bound`)
                      when that is smaller or when no size is given (\ref ISSimplificationBand)}
    \cgalParamExtra{Straight distances do not depend on it: the grid serves the band's shape (connected where the
                    scan is, apart where the surface is) and the Voronoi cells.}
    \cgalParamExtra{The ball radius must be 1 to 64 grid spacings (`Invalid_input`): the default radius being
                    at least `2.5 s`, a spacing below `2.5 s / 64` needs an `offset_radius` too. A coarser grid
                    makes a smaller band; a connected part of the points wider than `2^21 - 2` grid cells along
                    an axis is refused (`Invalid_input`).}
  \cgalParamNEnd

  \cgalParamNBegin{Intrinsic_simplification::parameters::offset_radius}
    \cgalParamDescription{the radius of every ball of the offset band (a uniform band)}
    \cgalParamType{floating scalar value, finite and > 0, in the points' unit}
    \cgalParamDefault{unused: adaptive balls (`adaptive_offset_radii()`, paper section 3.3.3), each at least the
                      uniform radius `r0 = max(2.5 s, 2.5 h / 1.5)` and grown to reach the point's enhanced
                      neighbourhood (`Enhanced_neighborhoods`), up to `max_offset_radius`}
    \cgalParamExtra{1 to 64 grid spacings (`Invalid_input`). Given, no enhanced neighbourhood is computed (unless
                    `border_points` or `curvature_sensitivity` needs them); given with `grid_spacing`, no spacing
                    is estimated either, and any number of points is accepted (else at least 7 distinct
                    positions are needed).}
  \cgalParamNEnd

  \cgalParamNBegin{Intrinsic_simplification::parameters::max_offset_radius}
    \cgalParamDescription{the largest radius of an adaptive ball}
    \cgalParamType{floating scalar value, finite and > 0, in the points' unit}
    \cgalParamDefault{`2 r0`, twice the uniform radius (see `offset_radius`)}
    \cgalParamExtra{Never below `r0`: a smaller value gives uniform balls of radius `r0`. Ignored with
                    `offset_radius`. A larger value lets the band bridge larger holes (\ref ISHoles) and grows
                    it where the points are sparse.}
  \cgalParamNEnd

  \cgalParamNBegin{Intrinsic_simplification::parameters::max_band_nodes}
    \cgalParamDescription{the largest number of nodes of the offset band, all its groups together: a larger band
                          is refused with `Band_size_exceeded` before its arrays are allocated (\ref ISBandLimit)}
    \cgalParamType{`std::size_t`, at least 1 (0 or a negative value is refused with `Invalid_input`)}
    \cgalParamDefault{`max(10^8, 16 n)`, `n` the number of input points}
    \cgalParamExtra{The default follows the input, so that the band of the default parameters is not refused
                    (\ref ISSimplificationBand gives its size).}
  \cgalParamNEnd

  \cgalParamNBegin{Intrinsic_simplification::parameters::insertion_radii}
    \cgalParamDescription{an output: the insertion radius of every kept point, in output order: its distance to
                          the earlier kept points when it was chosen, infinite for the first of every connected
                          component of the band}
    \cgalParamType{`std::reference_wrapper<std::vector<double> >` (pass `std::ref(v)`)}
    \cgalParamDefault{unused}
    \cgalParamExtra{In the points' unit; weighted lengths with `point_weights` or `curvature_sensitivity`. The
                    radii never increase, except with `local_density_bound`; `Levels_of_detail` cuts the result
                    at a size or a radius with them.}
  \cgalParamNEnd

  \cgalParamNBegin{Intrinsic_simplification::parameters::voronoi_cells}
    \cgalParamDescription{an output: per input point, in input order, the output rank of the kept point whose
                          geodesic Voronoi cell holds it, or `no_cell` when its component of the band has no kept
                          point (the sampling was interrupted, or the components outnumber the points asked for)}
    \cgalParamType{`std::reference_wrapper<std::vector<std::size_t> >` (pass `std::ref(v)`)}
    \cgalParamDefault{unused (not computed)}
  \cgalParamNEnd

  \cgalParamNBegin{Intrinsic_simplification::parameters::border_points}
    \cgalParamDescription{an output: per input point, in input order, whether it is a border point
                          (`Enhanced_neighborhoods::is_border()`: the rim of a boundary or of a hole too large to
                          bridge, whose ball does not grow across it)}
    \cgalParamType{`std::reference_wrapper<std::vector<bool> >` (pass `std::ref(v)`)}
    \cgalParamDefault{unused (not computed)}
    \cgalParamExtra{The enhanced neighbourhoods are computed for it, also with `offset_radius`. All false for a
                    set of fewer than 9 distinct positions, where no neighbourhood is computed.}
  \cgalParamNEnd

  \cgalParamNBegin{Intrinsic_simplification::parameters::number_of_band_nodes}
    \cgalParamDescription{an output: the number of nodes of the offset band, all its groups together}
    \cgalParamType{`std::reference_wrapper<std::size_t>` (pass `std::ref(x)`)}
    \cgalParamDefault{unused}
  \cgalParamNEnd

  \cgalParamNBegin{Intrinsic_simplification::parameters::density_report}
    \cgalParamDescription{an output: the independent check of the density guarantee
                          (`Neighbor_graph_density_checker`, with its default `k`, against the final farthest
                          distance `Density_report::rho`), in metrics that share nothing with the band
                          (\ref ISGuarantee)}
    \cgalParamType{`std::reference_wrapper<Density_report>` (pass `std::ref(report)`)}
    \cgalParamDefault{unused (not computed: it builds a k-NN graph of the input)}
    \cgalParamExtra{The weighted guarantee with `point_weights` or `curvature_sensitivity`; the local clauses
                    with `local_density_bound`. Not with `local_density_bound` together with
                    `point_weights` or `curvature_sensitivity` > 0 (`Invalid_input`).}
  \cgalParamNEnd

  \cgalParamNBegin{geom_traits}
    \cgalParamDescription{an instance of a geometric traits class}
    \cgalParamType{a model of `Kernel`}
    \cgalParamDefault{a CGAL kernel deduced from the point type, using `CGAL::Kernel_traits`}
  \cgalParamNEnd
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

\brief Simplifies a point set intrinsically, by geodesic farthest point sampling, into an output
iterator.

Same as the in-place version, but copies the kept items (the range's value type), in progressive
order, to `out` and leaves `points` unchanged. The same named parameters give the same points in the
same order.

\tparam ConcurrencyTag `CGAL::Sequential_tag` or `CGAL::Parallel_tag` (the same result either way)
\tparam PointRange a model of `Range` whose iterator is a `ForwardIterator`
\tparam OutputIterator an output iterator accepting the value type of `PointRange`

\param points the input points (unchanged)
\param out where the kept items go
\param np an optional sequence of named parameters, the same as those of the in-place
       `intrinsic_simplify_point_set(PointRange&, const NamedParameters&)`, with the same meaning
       and defaults

\returns the output iterator past the last item written.

\throws Intrinsic_simplification::Invalid_input and Intrinsic_simplification::Band_size_exceeded as the
        in-place version does; nothing is written to `out` then.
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

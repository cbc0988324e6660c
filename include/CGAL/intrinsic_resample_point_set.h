// Copyright (c) 2026 The Intrinsic_simplification developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_INTRINSIC_RESAMPLE_POINT_SET_H
#define CGAL_INTRINSIC_RESAMPLE_POINT_SET_H

#include <CGAL/intrinsic_simplify_point_set.h>

#include <CGAL/Intrinsic_simplification/Enhanced_neighborhoods.h>
#include <CGAL/Intrinsic_simplification/Jet_projection.h>
#include <CGAL/Intrinsic_simplification/errors.h>
#include <CGAL/Intrinsic_simplification/internal/Distinct_positions.h>
#include <CGAL/Intrinsic_simplification/internal/Hole_filling.h>
#include <CGAL/Intrinsic_simplification/internal/Sampling_settings.h>
#include <CGAL/Intrinsic_simplification/internal/Scaled_frame.h>
#include <CGAL/Intrinsic_simplification/internal/parallel.h>
#include <CGAL/Intrinsic_simplification/internal/robust_mean.h>
#include <CGAL/Intrinsic_simplification/internal/sample_points.h>

#include <CGAL/Point_set_3.h>

#include <boost/property_map/function_property_map.hpp>
#include <boost/range/irange.hpp>

#include <algorithm>
#include <cstddef>
#include <iterator>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Intrinsic_simplification {
namespace internal {

/// Whether a given normal map can be read: always, but for the normal map of a `Point_set_3`
/// that has no normal property (what its `parameters()` pass for a set without normals).
template <class PointRange, class NormalMap>
bool readable_normals(const PointRange&, const NormalMap&) { return true; }

template <class Point, class Vector, class NormalMap>
bool readable_normals(const CGAL::Point_set_3<Point, Vector>&, const NormalMap& normal_map)
{
  if constexpr (std::is_same<NormalMap, typename CGAL::Point_set_3<Point, Vector>::Vector_map>::value)
    return bool(normal_map);
  else
    return true;
}

/// The fit of the resampling, from the named parameters (the Gaussian scale set later).
template <class NamedParameters>
Jet_projection_parameters resampling_fit(const NamedParameters& np)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  Jet_projection_parameters fit;
  fit.weighting = choose_parameter(get_parameter(np, internal_np::jet_weighting), fit.weighting);
  fit.degree_fitting = int(choose_parameter(get_parameter(np, CGAL::internal_np::degree_fitting), fit.degree_fitting));
  // By default the Monge form is of degree 2, or 1 on a plane's fit (which has no degree 2).
  fit.degree_monge = int(choose_parameter(get_parameter(np, CGAL::internal_np::degree_monge),
                                          (std::min)(fit.degree_monge, fit.degree_fitting)));
  return fit;
}

// The samples of a resampling projected onto their jets (scaled frame), with the source of each
// (an input index, or no_source for a hole point), the input point whose normal orients it, and
// the sampling's outputs.
template <class Kernel>
struct Resampling
{
  std::vector<std::pair<typename Kernel::Point_3, typename Kernel::Vector_3> > projected;
  std::vector<std::size_t> sources, oriented_by;
  Sampling_result sampling;
  Scaled_frame frame;
};

// The resampling of the n points of a range: the fits grown from `fitting_neighbors` neighbours,
// holes filled when `fill`. Compiled once per concurrency tag, kernel, point range and map (see
// Sampling_settings).
template <class ConcurrencyTag, class Kernel, class PointRange, class PointMap>
Resampling<Kernel> resample_points(const PointRange& points, PointMap point_map, std::size_t n,
                                   const Sampling_settings& settings, Jet_projection_parameters fit,
                                   std::size_t fitting_neighbors, bool fill)
{
  typedef typename Kernel::Point_3 Point_3;
  // The fits compute in the frame the sampling computes in. Enough distinct points for a fit,
  // checked before the sampling's work.
  const Scaled_points<PointRange, PointMap, Point_3> scaled(points, point_map, n, settings.who);
  const auto scaled_map = boost::make_function_property_map<std::size_t, Point_3>(
      [&](std::size_t i) { return scaled(i); });
  Enhanced_neighborhood_parameters grown;
  grown.min_neighbors = fitting_neighbors;
  grown.max_neighbors = (std::max)(grown.max_neighbors, 4 * grown.min_neighbors);
  if (distinct_positions<ConcurrencyTag>(boost::irange<std::size_t>(0, n), scaled_map, Accept_every_point())
          .position.size() < grown.min_neighbors + 1)
    throw Invalid_input(settings.who + "each fit needs fitting_neighbors + 1 = " + std::to_string(grown.min_neighbors + 1) +
                        " distinct points, and the input has fewer: give a smaller fitting_neighbors.");

  Resampling<Kernel> r;
  r.frame = scaled.frame();
  Hole_points<Kernel> holes;
  r.sampling = sample_points<ConcurrencyTag, Kernel>(scaled, settings, fill ? &holes : nullptr);
  const std::vector<std::size_t>& samples = r.sampling.indices;
  std::optional<Enhanced_neighborhoods<Kernel> > neighborhoods;
  neighborhoods.emplace(boost::irange<std::size_t>(0, n), scaled_map, grown, ConcurrencyTag());
  if (fit.weighting == Jet_weighting::gaussian) {
    std::vector<double> radii;
    for (std::size_t i : samples)
      if (i < n) radii.push_back(CGAL::to_double(neighborhoods->radius(i)));
    fit.gaussian_scale = radii.empty() ? 1 : robust_mean(std::move(radii)) / 2;
  }

  // Input points projected; hole points are on their jets already (hole_points()).
  r.projected.resize(samples.size());
  r.sources.resize(samples.size());
  r.oriented_by.resize(samples.size());
  for_each_index<ConcurrencyTag>(samples.size(), [&](std::size_t j) {
    const std::size_t i = samples[j];
    if (i >= n) {
      r.projected[j] = {holes.position[i - n], holes.normal[i - n]};
      r.sources[j] = no_source;
      r.oriented_by[j] = holes.nearest[i - n];
      return;
    }
    std::vector<Point_3> around;
    for (std::size_t t : neighborhoods->neighbors(i)) around.push_back(scaled(t));
    r.projected[j] = project_onto_jet<Kernel>(scaled(i), around, fit);
    r.sources[j] = r.oriented_by[j] = i;
  });
  return r;
}

} // namespace internal
} // namespace Intrinsic_simplification

/*!
\ingroup PkgIntrinsicSimplificationRef

\brief Resamples a point set intrinsically (paper sections 3.2 and 3.3.2): the samples of
`intrinsic_simplify_point_set()`, each projected onto a polynomial fitted to its neighbourhood.

Writes one `std::pair<Point_3, Vector_3>` per sample to `out`, in progressive order: the projected
point and the unit normal of the polynomial there. Where no hole is filled (see below, and
`fill_holes`), the samples are those the same named parameters give
`intrinsic_simplify_point_set()`; either way the density guarantee holds for the samples before
the projection, which moves each by about the noise of the scan.

Each fit takes the enhanced neighbourhood (`Enhanced_neighborhoods`) grown from
`fitting_neighbors` nearest neighbours: the nearest, and more where they do not surround the
sample. By default the fit is CGAL's `Monge_via_jet_fitting` of degree 2, unweighted, as in
`jet_smooth_point_set()`; `Jet_weighting::b_spline` is the paper's quadratic B-spline of the
neighbourhood's radius, `Jet_weighting::gaussian` its Gaussian of one global scale (half the robust
mean of the samples' neighbourhood radii). Unweighted is the default: the weights lower the fit's effective number of
points, and on noisy scans it removes the most noise at equal neighbourhood size; neither weighting
beats the other clearly, also where the density varies (benchmarks.md, "Resampling").

Holes (paper section 3.3.3): the adaptive band bridges a hole whose rim points' enhanced
neighbourhoods close across it, with balls up to `max_offset_radius`. Its nodes there, which no
input point's neighbourhood reaches, are moved onto jets fitted across the hole (the paper's
B-spline weights, 24 neighbours that surround the node) and sampled as input points are, so that
the output covers the hole evenly; border points (a legitimate boundary, or a hole too large to
bridge) keep their border, and no node beyond a rim is used (its neighbours do not surround it).

\tparam ConcurrencyTag `CGAL::Sequential_tag` or `CGAL::Parallel_tag`
\tparam PointRange a model of `Range` whose iterator is a `ForwardIterator`
\tparam OutputIterator an output iterator accepting `std::pair<Point_3, Vector_3>`

\param points the input points (unchanged)
\param out where the resampled points go
\param np an optional sequence of named parameters among the ones listed below: those of
       `intrinsic_simplify_point_set()`, the same for the samples before their projection, and the fit's; the
       package's own, in `Intrinsic_simplification::parameters`, start a chain or are joined to CGAL's with
       `Intrinsic_simplification::parameters::combine()`
\cgalNamedParamsBegin
  \cgalParamNBegin{point_map}
    \cgalParamDescription{a property map associating points to the elements of the point range `points`}
    \cgalParamType{a model of `ReadablePropertyMap` whose key type is the value type of the iterator of
                   `PointRange` and whose value type is `geom_traits::Point_3`}
    \cgalParamDefault{`CGAL::Identity_property_map<geom_traits::Point_3>`; for a `CGAL::Point_set_3`, its point map}
  \cgalParamNEnd

  \cgalParamNBegin{number_of_output_points}
    \cgalParamDescription{how many points to write}
    \cgalParamType{an integral value, at least 1}
    \cgalParamDefault{unused: `select_percentage` sets the size}
    \cgalParamExtra{At most the number of input points, points filling holes included. Points at one position
                    are at distance 0 of each other: at most one sample per distinct position.}
    \cgalParamExtra{Replaces `select_percentage`. With `density_bound` or `local_density_bound`, the sampling
                    stops at whichever is reached first.}
  \cgalParamNEnd

  \cgalParamNBegin{select_percentage}
    \cgalParamDescription{the number of points to write, as a percentage of the input points: `n p / 100`
                          rounded to the nearest integer, at least 1, for `n` input points}
    \cgalParamType{floating scalar value in (0, 100]}
    \cgalParamDefault{`10` when neither `number_of_output_points` nor a density bound (`density_bound`,
                      `local_density_bound`) is given; otherwise unused}
    \cgalParamExtra{Ignored when `number_of_output_points` is given. With a density bound, the sampling stops at
                    whichever is reached first.}
  \cgalParamNEnd

  \cgalParamNBegin{Intrinsic_simplification::parameters::density_bound}
    \cgalParamDescription{the density bound `rho`: the sampling stops once every input point is closer than `rho`
                          to a sample, so that samples are at least `rho` apart and every input point is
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
                          their distance to the samples over their bound, and the sampling stops once every
                          ratio is below 1. With `R` the largest ratio left, a sample `b` is at least
                          `R rho(b)` from every earlier one (so every pair at least `R min(rho(a), rho(b))` apart),
                          every input point `p` within `R rho(p)` of a sample, and two samples whose cells
                          share a boundary point `x` at most `2 R rho(x)` apart (\ref ISLocalBound)}
    \cgalParamType{a model of `ReadablePropertyMap` whose key type is the value type of the iterator of
                   `PointRange` and whose value type is a number, finite and > 0, in the points' unit (for
                   instance a `Point_set_3` property map)}
    \cgalParamDefault{unused: the bound, if any, is `density_bound`}
    \cgalParamExtra{A constant map gives the result of `density_bound` with that value, bit for bit. The default
                    grid spacing follows the smallest bound. With a size, whichever is reached first.}
    \cgalParamExtra{`insertion_radii` stay distances, and may then increase from one sample to the next.
                    `density_report` checks the local clauses. Not with `density_bound`; with `point_weights`
                    or `curvature_sensitivity`, the lengths are weighted, and `density_report` is then refused
                    (`Invalid_input`).}
  \cgalParamNEnd

  \cgalParamNBegin{Intrinsic_simplification::parameters::point_weights}
    \cgalParamDescription{the weight `w` of every point, the speed of the front
                          (`Offset_band_grid_3::set_point_speeds()`), each band node taking the weight of its
                          nearest input point: lengths are integrals of `w` along the path, and so are `rho`,
                          `density_bound` and `insertion_radii`; samples crowd where `w` is large, about as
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
                          points lie (`curvature_weights()`): samples crowd where the surface bends, up to
                          `(1 + S)^2` times the density of flat parts (\ref ISCurvature)}
    \cgalParamType{floating scalar value in [0, 100]}
    \cgalParamDefault{`0`: uniform (the result without it, bit for bit)}
    \cgalParamExtra{Lengths are then weighted, as with `point_weights` (so are `density_bound`,
                    `local_density_bound` and `density_report`'s check), the weights multiplying those of
                    `point_weights` when both are given. A surface variation below `1e-9` counts as 0 (flat).
                    Uniform below 9 distinct positions (no neighbourhoods).}
  \cgalParamNEnd

  \cgalParamNBegin{random_seed}
    \cgalParamDescription{the seed of the first sample of every connected component of the band (a random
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
    \cgalParamExtra{It is called on the calling thread before every insertion, with the number of samples so far
                    over the size asked for (the number of input points when only a density bound stops
                    the sampling), and once with `1.0` at the end. If it returns `false`, the sampling stops and
                    the samples so far are projected and written: a valid progressive prefix. The neighbourhoods
                    and the band are built before its first call, the projection after its last.}
  \cgalParamNEnd

  \cgalParamNBegin{Intrinsic_simplification::parameters::grid_spacing}
    \cgalParamDescription{the spacing `h` of the offset band's grid (`Offset_band_grid_3`)}
    \cgalParamType{floating scalar value, finite and > 0, in the points' unit}
    \cgalParamDefault{half the expected output spacing, but no finer than `0.9 s` and no coarser than `1.5 s`,
                      `s` the average spacing of the points (outliers left out); the expected output spacing is
                      `s sqrt(n / m)` for `m` samples of `n` points, or `rho` (the smallest `local_density_bound`)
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
                    `border_points`, `curvature_sensitivity` or `fill_holes` needs them); given with `grid_spacing`, no spacing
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
    \cgalParamDescription{the largest number of nodes of the offset band, all its groups together, also once
                          built again with the points filling holes: a larger band is refused with
                          `Band_size_exceeded` before its arrays are allocated (\ref ISBandLimit)}
    \cgalParamType{`std::size_t`}
    \cgalParamDefault{`max(10^8, 16 n)`, `n` the number of input points}
    \cgalParamExtra{The default follows the input, so that the band of the default parameters is not refused
                    (\ref ISSimplificationBand gives its size).}
  \cgalParamNEnd

  \cgalParamNBegin{Intrinsic_simplification::parameters::insertion_radii}
    \cgalParamDescription{an output: the insertion radius of every sample, in output order: its distance to the
                          earlier samples when it was chosen (before the projection), infinite for the first of
                          every connected component of the band}
    \cgalParamType{`std::reference_wrapper<std::vector<double> >` (pass `std::ref(v)`)}
    \cgalParamDefault{unused}
    \cgalParamExtra{In the points' unit; weighted lengths with `point_weights` or `curvature_sensitivity`. The
                    radii never increase, except with `local_density_bound`; `Levels_of_detail` cuts the result
                    at a size or a radius with them.}
  \cgalParamNEnd

  \cgalParamNBegin{Intrinsic_simplification::parameters::voronoi_cells}
    \cgalParamDescription{an output: per input point, in input order, the output rank of the sample whose
                          geodesic Voronoi cell holds it (possibly a point filling a hole), or `no_cell` when its
                          component of the band has no sample (the sampling was interrupted, or the components
                          outnumber the points asked for)}
    \cgalParamType{`std::reference_wrapper<std::vector<std::size_t> >` (pass `std::ref(v)`)}
    \cgalParamDefault{unused (not computed)}
  \cgalParamNEnd

  \cgalParamNBegin{Intrinsic_simplification::parameters::border_points}
    \cgalParamDescription{an output: per input point, in input order, whether it is a border point
                          (`Enhanced_neighborhoods::is_border()`: the rim of a boundary or of a hole too large to
                          bridge, whose ball does not grow across it)}
    \cgalParamType{`std::reference_wrapper<std::vector<bool> >` (pass `std::ref(v)`)}
    \cgalParamDefault{unused (not computed)}
    \cgalParamExtra{All false for a set of fewer than 9 distinct positions, where no neighbourhood is
                    computed.}
  \cgalParamNEnd

  \cgalParamNBegin{Intrinsic_simplification::parameters::number_of_band_nodes}
    \cgalParamDescription{an output: the number of nodes of the offset band, all its groups together (with
                          filled holes, the band built again with the points filling them)}
    \cgalParamType{`std::reference_wrapper<std::size_t>` (pass `std::ref(x)`)}
    \cgalParamDefault{unused}
  \cgalParamNEnd

  \cgalParamNBegin{Intrinsic_simplification::parameters::density_report}
    \cgalParamDescription{an output: the independent check of the density guarantee of the samples before the
                          projection (`Neighbor_graph_density_checker` over the input points, with its default
                          `k`, against the final farthest distance `Density_report::rho`), in metrics that share
                          nothing with the band (\ref ISGuarantee)}
    \cgalParamType{`std::reference_wrapper<Density_report>` (pass `std::ref(report)`)}
    \cgalParamDefault{unused (not computed: it builds a k-NN graph of the input)}
    \cgalParamExtra{The weighted guarantee with `point_weights` or `curvature_sensitivity`; the local clauses
                    with `local_density_bound`. Not with `local_density_bound` together with
                    `point_weights` or `curvature_sensitivity` > 0 (`Invalid_input`).}
  \cgalParamNEnd

  \cgalParamNBegin{normal_map}
    \cgalParamDescription{a property map associating normals to the elements of the point range `points`: every
                          output normal is oriented as the input normal of its sample (of the input point nearest
                          to a point filling a hole)}
    \cgalParamType{a model of `ReadablePropertyMap` whose key type is the value type of the iterator of
                   `PointRange` and whose value type is `geom_traits::Vector_3`}
    \cgalParamDefault{unused (for a `CGAL::Point_set_3`, `points.parameters()` passes its normal map)}
    \cgalParamExtra{Without normals, each output normal is the unit normal of its fit, with either orientation.
                    A given map is read for any range; the normal map of a `CGAL::Point_set_3` without a
                    normal property (`has_normal_map()` false) counts as none.}
  \cgalParamNEnd

  \cgalParamNBegin{Intrinsic_simplification::parameters::fitting_neighbors}
    \cgalParamDescription{how many nearest neighbours the neighbourhood of a fit starts from: the enhanced
                          neighbourhood (`Enhanced_neighborhoods`) grows from them where they do not surround the
                          sample, up to `max(64, 4 fitting_neighbors)` neighbours}
    \cgalParamType{an integral value from 6 to 1024}
    \cgalParamDefault{`24` (`jet_smooth_point_set()`'s advice for real scans)}
    \cgalParamExtra{More neighbours remove more noise and more detail. The input needs `fitting_neighbors + 1`
                    distinct positions (`Invalid_input`). The fits across holes take 24 neighbours, whatever
                    its value.}
  \cgalParamNEnd

  \cgalParamNBegin{Intrinsic_simplification::parameters::jet_weighting}
    \cgalParamDescription{the weights of the neighbours in a fit}
    \cgalParamType{`Jet_weighting`}
    \cgalParamDefault{`Jet_weighting::unweighted`: CGAL's `Monge_via_jet_fitting`, as in `jet_smooth_point_set()`}
    \cgalParamExtra{`Jet_weighting::b_spline` is the paper's quadratic B-spline of the neighbourhood's radius,
                    `Jet_weighting::gaussian` its Gaussian of one global scale, half the robust mean of the
                    samples' neighbourhood radii. The weights lower the fit's effective number of points: on
                    noisy scans the unweighted fit removes the most noise at equal `fitting_neighbors`
                    (\ref ISResampling).}
  \cgalParamNEnd

  \cgalParamNBegin{degree_fitting}
    \cgalParamDescription{the degree of the fitted polynomial}
    \cgalParamType{int, from 1 to 4}
    \cgalParamDefault{`2`}
    \cgalParamExtra{Where the neighbours do not determine the polynomial (too few, or all on a curve), the degree
                    is lowered, down to the plane. With `Jet_weighting::unweighted`, at least `degree_monge`.}
  \cgalParamNEnd

  \cgalParamNBegin{degree_monge}
    \cgalParamDescription{the degree of the Monge form of CGAL's `Monge_via_jet_fitting`}
    \cgalParamType{int, from 1 to `degree_fitting`}
    \cgalParamDefault{`min(2, degree_fitting)`}
    \cgalParamExtra{Used with `Jet_weighting::unweighted` only; the weighted fits take the normal of their
                    polynomial.}
  \cgalParamNEnd

  \cgalParamNBegin{Intrinsic_simplification::parameters::fill_holes}
    \cgalParamDescription{whether the holes the band bridges are filled: the band's nodes there are moved onto jets
                          fitted across the hole and sampled as input points are (\ref ISHoles)}
    \cgalParamType{`bool`}
    \cgalParamDefault{`true`}
    \cgalParamExtra{With `false`, the samples are those of `intrinsic_simplify_point_set()` with the same named
                    parameters.}
  \cgalParamNEnd

  \cgalParamNBegin{Intrinsic_simplification::parameters::source_indices}
    \cgalParamDescription{an output: per output point, the index of the input point it was projected from, or
                          `no_source` for a point filling a hole}
    \cgalParamType{`std::reference_wrapper<std::vector<std::size_t> >` (pass `std::ref(v)`)}
    \cgalParamDefault{unused}
  \cgalParamNEnd

  \cgalParamNBegin{geom_traits}
    \cgalParamDescription{an instance of a geometric traits class}
    \cgalParamType{a model of `Kernel`}
    \cgalParamDefault{a CGAL kernel deduced from the point type, using `CGAL::Kernel_traits`}
  \cgalParamNEnd
\cgalNamedParamsEnd

\returns the output iterator past the last pair written.

\throws Intrinsic_simplification::Invalid_input as `intrinsic_simplify_point_set()` does, and on
        fit parameters out of range or fewer distinct points than a fit needs.
\throws Intrinsic_simplification::Band_size_exceeded when the offset band would be too large.
*/
template <class ConcurrencyTag, class PointRange, class OutputIterator,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
OutputIterator intrinsic_resample_point_set(const PointRange& points, OutputIterator out,
                                            const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using CGAL::parameters::is_default_parameter;
  namespace is = Intrinsic_simplification;
  typedef CGAL::Point_set_processing_3_np_helper<PointRange, NamedParameters> NP_helper;
  typedef typename NP_helper::Geom_traits Kernel;
  typedef typename Kernel::Point_3 Point_3;
  typedef typename Kernel::Vector_3 Vector_3;
  const std::string function = "intrinsic_resample_point_set", who = function + "(): ";

  // The fit's parameters checked before the sampling's work.
  is::Jet_projection_parameters fit = is::internal::resampling_fit(np);
  if (fit.weighting == is::Jet_weighting::gaussian) fit.gaussian_scale = 1; // checked once known
  try {
    is::internal::check(fit);
  } catch (const is::Invalid_input& e) {
    throw is::Invalid_input(who + std::string(e.what()).substr(std::string("project_onto_jet(): ").size()));
  }
  const double k = double(choose_parameter(get_parameter(np, is::internal_np::fitting_neighbors), 24));
  if (!(k >= 6 && k <= 1024))
    throw is::Invalid_input(who + "fitting_neighbors is " + is::internal::number(k) + "; it must be 6 to 1024.");

  const std::size_t n = std::size_t(std::distance(points.begin(), points.end()));
  is::internal::check_number_of_points(n, function);
  is::internal::Sampling_settings settings = is::internal::sampling_settings(np, n, function);
  is::internal::read_point_weights(points, np, settings);
  is::internal::read_local_density_bound(points, np, settings);
  const bool fill = choose_parameter(get_parameter(np, is::internal_np::fill_holes), true);
  is::internal::Resampling<Kernel> r = is::internal::resample_points<ConcurrencyTag, Kernel>(
      points, NP_helper::get_const_point_map(points, np), n, settings, fit, std::size_t(k), fill);
  std::vector<std::pair<Point_3, Vector_3> >& result = r.projected;
  const std::vector<std::size_t>& oriented_by = r.oriented_by;
  const std::size_t m = result.size();

  // Normals oriented as the input's (a given normal_map, or a Point_set_3's own), read in one
  // pass over the range (any forward range): the outputs sorted by the input point orienting each.
  if constexpr (NP_helper::has_normal_map()) {
    const auto normal_map = NP_helper::get_normal_map(points, np);
    if (is::internal::readable_normals(points, normal_map)) {
      std::vector<std::pair<std::size_t, std::size_t> > by_input(m);
      for (std::size_t j = 0; j < m; ++j) by_input[j] = {oriented_by[j], j};
      std::sort(by_input.begin(), by_input.end());
      auto next = by_input.begin();
      std::size_t i = 0;
      for (auto it = points.begin(); it != points.end() && next != by_input.end(); ++it, ++i)
        for (; next != by_input.end() && next->first == i; ++next)
          if (CGAL::to_double(result[next->second].second * get(normal_map, *it)) < 0)
            result[next->second].second = -result[next->second].second;
    }
  }
  const is::internal::Scaled_frame& frame = r.frame;
  for (const auto& [p, normal] : result)
    *out++ = std::make_pair(Point_3(frame.to_user(CGAL::to_double(p.x())), frame.to_user(CGAL::to_double(p.y())),
                                    frame.to_user(CGAL::to_double(p.z()))),
                            normal);
  is::internal::assign_sampling_outputs(np, r.sampling);
  is::internal::assign_output(np, is::internal_np::source_indices, r.sources);
  return out;
}

} // namespace CGAL

#endif // CGAL_INTRINSIC_RESAMPLE_POINT_SET_H

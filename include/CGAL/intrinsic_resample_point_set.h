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
#include <utility>
#include <vector>

namespace CGAL {
namespace Intrinsic_simplification {
namespace internal {

/// Whether a range carries normals: a `Point_set_3` when it has a normal map; any other range
/// when a `normal_map` is given (checked by the caller).
template <class PointRange>
bool has_normals(const PointRange&) { return true; }

template <class Point, class Vector>
bool has_normals(const CGAL::Point_set_3<Point, Vector>& points) { return points.has_normal_map(); }

/// The fit of the resampling, from the named parameters (the Gaussian scale set later).
template <class NamedParameters>
Jet_projection_parameters resampling_fit(const NamedParameters& np)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  Jet_projection_parameters fit;
  fit.weighting = choose_parameter(get_parameter(np, internal_np::jet_weighting), fit.weighting);
  fit.degree_fitting = int(choose_parameter(get_parameter(np, CGAL::internal_np::degree_fitting), fit.degree_fitting));
  fit.degree_monge = int(choose_parameter(get_parameter(np, CGAL::internal_np::degree_monge), fit.degree_monge));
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
points, and on noisy scans it removes the most noise at equal neighbourhood size; the B-spline
beats the Gaussian where the density varies (benchmarks.md, "Resampling").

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
\param np the named parameters of `intrinsic_simplify_point_set()`, and:
\cgalNamedParamsBegin
  \cgalParamNBegin{normal_map} a readable property map to `Vector_3` (default: a `Point_set_3`'s own normal map, if it has one): every output normal is oriented as the input normal of its sample (of the input point nearest to a point filling a hole); without normals the orientation is arbitrary \cgalParamNEnd
  \cgalParamNBegin{degree_fitting} the degree of the fitted polynomial, 1 to 4; default 2 \cgalParamNEnd
  \cgalParamNBegin{degree_monge} the degree of CGAL's Monge form, with `Jet_weighting::unweighted`; default 2 \cgalParamNEnd
  \cgalParamNBegin{Intrinsic_simplification::parameters::jet_weighting} a `Jet_weighting`; default `unweighted` \cgalParamNEnd
  \cgalParamNBegin{Intrinsic_simplification::parameters::fitting_neighbors} how many nearest neighbours a fit starts from, 6 to 1024; default 24 (`jet_smooth_point_set()`'s advice for real scans; more removes more noise and more detail) \cgalParamNEnd
  \cgalParamNBegin{Intrinsic_simplification::parameters::fill_holes} whether the holes the band bridges are filled (`bool`; default true): see below \cgalParamNEnd
  \cgalParamNBegin{Intrinsic_simplification::parameters::source_indices} output (`std::ref(v)`, a `std::vector<std::size_t>`): per output point, the index of the input point it was projected from, or `no_source` for a point filling a hole \cgalParamNEnd
\cgalNamedParamsEnd

\throws Intrinsic_simplification::Invalid_input as `intrinsic_simplify_point_set()` does, and on
        fit parameters out of range or fewer distinct points than a fit needs.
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
    if (is::internal::has_normals(points)) {
      const auto normal_map = NP_helper::get_normal_map(points, np);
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

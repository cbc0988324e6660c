// Copyright (c) 2026 The Intrinsic_simplification developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_INTRINSIC_SIMPLIFY_POINT_SET_H
#define CGAL_INTRINSIC_SIMPLIFY_POINT_SET_H

#include <CGAL/Intrinsic_simplification/Density_guarantee_checker.h>
#include <CGAL/Intrinsic_simplification/Farthest_point_sampler_3.h>
#include <CGAL/Intrinsic_simplification/Offset_band_grid_3.h>
#include <CGAL/Intrinsic_simplification/errors.h>
#include <CGAL/Intrinsic_simplification/parameters.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <iterator>
#include <limits>
#include <optional>
#include <random>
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

template <class NP, class Tag, class T>
void assign_output(const NP& np, Tag tag, const T& value)
{
  using CGAL::parameters::get_parameter;
  using CGAL::parameters::is_default_parameter;
  if constexpr (!std::is_same<decltype(get_parameter(np, tag)), CGAL::internal_np::Param_not_found>::value)
    get_parameter(np, tag).get() = value;
}

/// The default band of points of average spacing `s` simplified to an expected output spacing
/// `output_spacing`: balls of radius `2.5 s`, so that the balls of neighbouring points overlap,
/// on a grid of spacing `output_spacing / 2`, but no finer than `0.8 s` and no coarser than
/// `1.5 s`. Distances do not depend on the grid where segments are straight (`Fast_marching_3`),
/// and every point is evaluated from the anchors of the nodes around it
/// (`Farthest_point_sampler_3`), so the grid serves the band's shape (connected where the scan is,
/// apart where the surface is: at most 1.5 s, then at least 2.5 nodes across) and the Voronoi
/// cells: at about two nodes across, a cell may own no node next to a point it holds. Measured on
/// a sphere of 200k points in exact geodesics: every insertion radius is the exact distance to the
/// earlier samples from 50 % to 1 % kept. Nodes per input point: about 2 at 1.5 s (10 % kept and
/// less), 6 at s, 11-13 at 0.8 s (50 %). A given `spacing` replaces the grid's, and the radius is
/// then at least `2.5 / 1.5` of it.
inline Offset_band_parameters simplification_band_parameters(double s, double output_spacing,
                                                             std::optional<double> spacing = std::nullopt)
{
  Offset_band_parameters prm;
  prm.spacing = spacing ? *spacing : (std::min)(1.5 * s, (std::max)(0.8 * s, output_spacing / 2));
  prm.radius = (std::max)(prm.spacing * 2.5 / 1.5, 2.5 * s);
  return prm;
}

/// The samples (input indices, in progressive order) of a point range, with the named parameters' outputs.
template <class ConcurrencyTag, class PointRange, class NamedParameters>
std::vector<std::size_t> intrinsic_sample(const PointRange& points, const NamedParameters& np)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using CGAL::parameters::is_default_parameter;
  typedef CGAL::Point_set_processing_3_np_helper<PointRange, NamedParameters> NP_helper;
  typedef typename NP_helper::Const_point_map PointMap;
  typedef typename NP_helper::Geom_traits Kernel;
  typedef Offset_band_grid_3<Kernel> Band;
  double farthest_distance = 0;
  namespace ip = Intrinsic_simplification::internal_np;

  const PointMap point_map = NP_helper::get_const_point_map(points, np);
  const std::size_t n = std::size_t(std::distance(points.begin(), points.end()));
  if (n == 0) throw Invalid_input("intrinsic_simplify_point_set(): the point range is empty.");

  // How many samples: number_of_output_points, else select_percentage (default 10%), capped by n.
  const bool has_size = !is_default_parameter<NamedParameters, CGAL::internal_np::number_of_output_points_t>::value;
  const bool has_percentage = !is_default_parameter<NamedParameters, CGAL::internal_np::select_percentage_t>::value;
  const bool has_rho = !is_default_parameter<NamedParameters, ip::density_bound_t>::value;
  const double rho = choose_parameter(get_parameter(np, ip::density_bound), 0.0);
  if (has_rho && !(rho > 0 && std::isfinite(rho)))
    throw Invalid_input("intrinsic_simplify_point_set(): density_bound is " + std::to_string(rho) +
                        "; it must be finite and > 0.");
  std::size_t target = n;
  if (has_size) {
    const double m = double(choose_parameter(get_parameter(np, CGAL::internal_np::number_of_output_points), 0));
    if (!(m >= 1)) throw Invalid_input("intrinsic_simplify_point_set(): number_of_output_points must be >= 1.");
    target = std::size_t((std::min)(m, double(n)));
  } else if (has_percentage || !has_rho) {
    const double pct = choose_parameter(get_parameter(np, CGAL::internal_np::select_percentage), 10.0);
    if (!(pct > 0 && pct <= 100))
      throw Invalid_input("intrinsic_simplify_point_set(): select_percentage is " + std::to_string(pct) +
                          "; it must be in (0, 100].");
    target = (std::max)(std::size_t(1), std::size_t(std::llround(double(n) * pct / 100.0)));
  }
  const std::function<bool(double)> callback =
      choose_parameter(get_parameter(np, CGAL::internal_np::callback), std::function<bool(double)>());
  const unsigned int seed = choose_parameter(get_parameter(np, CGAL::internal_np::random_seed), 42u);

  // The band, from the average input spacing s.
  const double s = default_offset_band_parameters<ConcurrencyTag>(points, point_map, 1.0, 2.0, 0).spacing;
  constexpr bool given_spacing = !is_default_parameter<NamedParameters, ip::grid_spacing_t>::value;
  constexpr bool given_radius = !is_default_parameter<NamedParameters, ip::offset_radius_t>::value;
  // The expected output spacing: s times the square root of the size ratio, or rho.
  const bool has_target = has_size || has_percentage || !has_rho;
  double output_spacing = has_target ? s * std::sqrt(double(n) / double(target)) : rho;
  if (has_rho) output_spacing = (std::min)(output_spacing, rho);
  Offset_band_parameters prm = simplification_band_parameters(
      s, output_spacing, given_spacing ? std::optional<double>(choose_parameter(get_parameter(np, ip::grid_spacing), 0.0)) : std::nullopt);
  if (given_radius)
    prm.radius = double(choose_parameter(get_parameter(np, ip::offset_radius), 0.0));
  // The default band holds at most about 14 nodes per input point (user manual, "The Default Band"): its
  // node limit follows the input, so that the limit is never what refuses a default call.
  prm.max_nodes = choose_parameter(get_parameter(np, ip::max_band_nodes), (std::max)(prm.max_nodes, 16 * n));
  // The band's own message names its parameters; say where they came from and what the caller can change.
  auto make_band = [&]() {
    try {
      return Band(points, prm, point_map, ConcurrencyTag());
    } catch (const Band_size_exceeded& e) {
      throw Band_size_exceeded(
          std::string(e.what()) + " intrinsic_simplify_point_set(): " +
              (!given_spacing && !given_radius ? "the default grid spacing is 0.8 to 1.5 times the average spacing of the points (" +
                                                     std::to_string(s) + "), the radius 2.5 times: give a larger grid_spacing or max_band_nodes, or split the input."
                                               : std::string("a larger grid_spacing or a smaller offset_radius shrinks the band.")),
          e.estimated_nodes, e.node_limit);
    }
  };

  // Random access to the points: through the range's own iterators when they allow it, else a copy.
  typedef typename Kernel::Point_3 Point_3;
  std::vector<Point_3> coordinates;
  constexpr bool random_access = std::is_base_of<std::random_access_iterator_tag,
      typename std::iterator_traits<typename PointRange::const_iterator>::iterator_category>::value;
  if constexpr (!random_access) {
    coordinates.reserve(n);
    for (const auto& item : points) coordinates.push_back(get(point_map, item));
  }
  const auto point_at = [&](std::size_t i) -> Point_3 {
    if constexpr (random_access)
      return get(point_map, *(points.begin() + std::ptrdiff_t(i)));
    else
      return coordinates[i];
  };
  // Before every insertion: the target not reached, the density bound not reached, and the
  // callback not refusing.
  std::vector<std::size_t> indices;
  std::vector<double> radii;
  {
    const Band band = make_band();
    typedef Farthest_point_sampler_3<Band> Sampler;
    Sampler sampler(band, point_at, seed);
    bool interrupted = false;
    sampler.insert_while([&] {
      const std::size_t done = sampler.samples().size();
      if (done >= target || (has_rho && sampler.farthest_distance() < rho)) return false;
      interrupted = callback && !callback(double(done) / double(target));
      return !interrupted;
    });
    if (callback) callback(1.0);
    for (const auto& smp : sampler.samples()) {
      indices.push_back(smp.point);
      radii.push_back(double(smp.insertion_radius));
    }
    if constexpr (!std::is_same<decltype(get_parameter(np, ip::voronoi_cells)), CGAL::internal_np::Param_not_found>::value) {
      std::vector<std::size_t> cells(n);
      for (std::size_t i = 0; i < n; ++i) cells[i] = sampler.cell(i);
      get_parameter(np, ip::voronoi_cells).get() = cells;
    }
    farthest_distance = double(sampler.farthest_distance());
  } // the band and the sampler freed before the check
  assign_output(np, ip::insertion_radii, radii);
  if constexpr (!std::is_same<decltype(get_parameter(np, ip::density_report)), CGAL::internal_np::Param_not_found>::value) {
    std::vector<Point_3> sample_points;
    for (std::size_t i : indices) sample_points.push_back(point_at(i));
    get_parameter(np, ip::density_report).get() =
        Neighbor_graph_density_checker<Kernel>(points, point_map, Neighbor_graph_density_checker<Kernel>::default_k,
                                               ConcurrencyTag())(sample_points, farthest_distance);
  }
  return indices;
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
the band (`Neighbor_graph_density_checker`).

\tparam ConcurrencyTag `CGAL::Sequential_tag` or `CGAL::Parallel_tag` (the spacing estimate, the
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
  \cgalParamNBegin{Intrinsic_simplification::parameters::grid_spacing, offset_radius, max_band_nodes} the offset band (defaults: the radius is 2.5 times the average spacing `s` of the points, the grid spacing half the expected output spacing within [0.8 s, 1.5 s]: about 2 nodes per input point at 11 % kept and less, 6 at 25 %, at most 14 at 50 %; the node limit 16 per input point, at least 10^8) \cgalParamNEnd
  \cgalParamNBegin{Intrinsic_simplification::parameters::insertion_radii, voronoi_cells, density_report} outputs (pass `std::ref(x)`) \cgalParamNEnd
\cgalNamedParamsEnd

\throws Intrinsic_simplification::Invalid_input on an empty range, non-finite coordinates or bad parameters.
\throws Intrinsic_simplification::Band_size_exceeded when the offset band would be too large.
*/
template <class ConcurrencyTag, class PointRange, class NamedParameters = CGAL::parameters::Default_named_parameters,
          class = std::enable_if_t<Intrinsic_simplification::internal::is_named_parameters<NamedParameters>::value> >
typename PointRange::iterator intrinsic_simplify_point_set(PointRange& points,
                                                           const NamedParameters& np = CGAL::parameters::default_values())
{
  const std::vector<std::size_t> kept =
      Intrinsic_simplification::internal::intrinsic_sample<ConcurrencyTag>(points, np);
  typedef typename std::iterator_traits<typename PointRange::iterator>::value_type Item;
  std::vector<Item> items(points.begin(), points.end());
  std::vector<char> is_kept(items.size(), 0);
  for (std::size_t i : kept) is_kept[i] = 1;
  auto out = points.begin();
  for (std::size_t i : kept) *out++ = items[i];
  auto first_removed = out;
  for (std::size_t i = 0; i < items.size(); ++i)
    if (!is_kept[i]) *out++ = items[i];
  return first_removed;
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

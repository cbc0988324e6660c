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

/// The default band of a simplification to `output_spacing` (the expected spacing of the kept
/// points) of points of average spacing `s`: the grid resolves the output, not the input, with a
/// spacing an eighth of the output spacing; the radius is two spacings (a band four nodes thick:
/// at the scale of the output, the first-order error of such a band, a few percent, is well inside
/// the checker's tolerance, and it holds half the nodes of r = 4h), but at least 2 s so that the
/// balls of neighbouring points overlap. A given `spacing` replaces the default one, and the radius
/// follows it (the band refuses a bad one).
inline Offset_band_parameters simplification_band_parameters(double s, double output_spacing,
                                                             std::optional<double> spacing = std::nullopt)
{
  Offset_band_parameters prm;
  prm.spacing = spacing ? *spacing : output_spacing / 8;
  prm.radius = (std::max)(2 * prm.spacing, 2 * s);
  return prm;
}

/// The first point (in the order of `candidates`) of every cell of a grid of side `cell`: the
/// input of a coarse level (see `intrinsic_sample()`).
template <class ConcurrencyTag, class PointAt>
std::vector<std::uint32_t> one_point_per_cell(const std::vector<std::uint32_t>& candidates, const PointAt& point_at,
                                              const std::array<double, 3>& origin, double cell)
{
  std::vector<std::pair<std::uint64_t, std::uint32_t> > keyed(candidates.size());
  for_each_index<ConcurrencyTag>(candidates.size(), [&](std::size_t k) {
    const auto p = point_at(candidates[k]);
    std::uint64_t key = 0;
    for (int a = 0; a < 3; ++a)
      key = (key << 21) | std::uint64_t(std::floor((CGAL::to_double(p[a]) - origin[a]) / cell)); // < 2^21: the band checked the extent
    keyed[k] = {key, std::uint32_t(k)};
  });
  internal::sort<ConcurrencyTag>(keyed.begin(), keyed.end(), std::less<std::pair<std::uint64_t, std::uint32_t> >());
  std::vector<std::uint32_t> kept;
  for (std::size_t k = 0; k < keyed.size(); ++k)
    if (k == 0 || keyed[k].first != keyed[k - 1].first) kept.push_back(candidates[keyed[k].second]);
  std::sort(kept.begin(), kept.end());
  return kept;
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
  const Fmm_order order = choose_parameter(get_parameter(np, ip::fmm_order), Fmm_order::first);
  const bool coarse_to_fine = choose_parameter(get_parameter(np, ip::coarse_to_fine), false);

  // The band, from the expected output spacing (the average input spacing s times the square
  // root of the size ratio, or rho).
  const double s = default_offset_band_parameters<ConcurrencyTag>(points, point_map, 1.0, 4.0, 0).spacing;
  const bool has_target = has_size || has_percentage || !has_rho;
  double output_spacing = has_target ? s * std::sqrt(double(n) / double(target)) : rho;
  if (has_rho) output_spacing = (std::min)(output_spacing, rho);
  constexpr bool given_spacing = !is_default_parameter<NamedParameters, ip::grid_spacing_t>::value;
  constexpr bool given_radius = !is_default_parameter<NamedParameters, ip::offset_radius_t>::value;
  Offset_band_parameters prm = simplification_band_parameters(
      s, output_spacing,
      given_spacing ? std::optional<double>(choose_parameter(get_parameter(np, ip::grid_spacing), 0.0)) : std::nullopt);
  if (given_radius)
    prm.radius = double(choose_parameter(get_parameter(np, ip::offset_radius), 0.0));
  prm.max_nodes = choose_parameter(get_parameter(np, ip::max_band_nodes), prm.max_nodes);
  // The band's own message names its parameters; say where they came from and what the caller can change.
  auto make_band = [&]() {
    try {
      return Band(points, prm, point_map, ConcurrencyTag());
    } catch (const Band_size_exceeded& e) {
      throw Band_size_exceeded(
          std::string(e.what()) + " intrinsic_simplify_point_set(): " +
              (!given_spacing && !given_radius ? "for " + std::to_string(target) + " of " + std::to_string(n) +
                                  " points the default grid spacing is an eighth of the expected output spacing (" +
                                  std::to_string(output_spacing) + ") and the radius at least twice the average spacing (" +
                                  std::to_string(s) + "): keeping fewer points, or a larger grid_spacing, shrinks the band."
                            : std::string("a larger grid_spacing or a smaller offset_radius shrinks the band.")),
          e.estimated_nodes, e.node_limit);
    }
  };
  const Band band = make_band();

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
  // Coarse to fine (opt-in). Farthest point sampling on one grid costs about nodes x ln(samples)
  // node updates: the first samples sweep the whole band for cells many output spacings wide. Level l
  // (L down to 0) has the spacing h_l = 2^l h_0, h_0 the final one, and a band around one input
  // point per cell of side h_l and the samples so far; it takes samples while the farthest distance
  // is at least 8 h_l, the ratio of radius to spacing that level 0 reaches at the end, then the next
  // level starts from all the samples in one sweep. Nodes shrink 4 times per level (the coarse
  // levels together cost a third of level 0), and level 0 does ln 4 sweeps' worth of updates, not
  // ln M; but one sweep from M/4 sources is a fixed cost (measured: 1.4x faster in all at 1M -> 10k).
  // A level sees one point per cell, so the next level finds points up to about a coarse spacing
  // farther: the radius may rise there (measured: by up to 20%); hence not the default. The first
  // sample of every component of the final band is drawn before the levels, as on one grid (a
  // coarse band may merge components).
  // Levels stop above 64 expected samples. Each sampler and coarse band lives in its own scope.
  // The radix heap narrow band: no handles, and faster than the d-ary heaps on large bands
  // (doc/Intrinsic_simplification/benchmarks.md).
  typedef Farthest_point_sampler_3<Band, Radix_heap_selector> Sampler;
  std::vector<std::size_t> indices;
  std::vector<double> radii;
  const double expected_size = has_target ? double(target) : double(n) * (s / output_spacing) * (s / output_spacing);
  int levels = 0;
  while (coarse_to_fine && levels < 12 && expected_size / std::pow(4.0, levels + 1) >= 64) ++levels;
  std::vector<std::vector<std::uint32_t> > level_input(levels + 1);
  if (levels > 0) {
    std::array<double, 3> origin; // the smallest coordinates: cell coordinates are >= 0
    origin.fill(std::numeric_limits<double>::infinity());
    for (std::size_t i = 0; i < n; ++i)
      for (int a = 0; a < 3; ++a) origin[a] = (std::min)(origin[a], CGAL::to_double(point_at(i)[a]));
    std::vector<std::uint32_t> all(n);
    for (std::size_t i = 0; i < n; ++i) all[i] = std::uint32_t(i);
    for (int l = 1; l <= levels; ++l)
      level_input[l] = one_point_per_cell<ConcurrencyTag>(l == 1 ? all : level_input[l - 1], point_at, origin,
                                                          std::ldexp(prm.spacing, l));
  }
  // Before every insertion, on every level: the target not reached and the callback not refusing.
  bool interrupted = false;
  auto keep_going = [&](std::size_t done) {
    if (interrupted || done >= target) return false;
    interrupted = callback && !callback(double(done) / double(target));
    return !interrupted;
  };
  // Every component of the final band gets its first sample first, the same as on one grid; the
  // components are kept for the final sampler (their per-point lists are freed once all are sampled).
  std::optional<Point_components<Band> > final_components;
  if (levels > 0) {
    final_components.emplace(band);
    std::mt19937 random(seed);
    while (!final_components->all_sampled() && keep_going(indices.size())) {
      indices.push_back(final_components->take_unsampled(random));
      radii.push_back(std::numeric_limits<double>::infinity());
    }
  }
  for (int l = levels; l >= 1 && !interrupted && indices.size() < target; --l) {
    const double hl = std::ldexp(prm.spacing, l);
    std::vector<std::uint32_t>& input = level_input[l];
    // The samples so far are points of this level (local indices in `chosen`).
    const std::size_t cell_points = input.size(); // sorted; the samples not among them go after
    std::vector<std::size_t> chosen;
    for (std::size_t i : indices) {
      const auto it = std::lower_bound(input.begin(), input.begin() + std::ptrdiff_t(cell_points), std::uint32_t(i));
      if (it != input.begin() + std::ptrdiff_t(cell_points) && *it == std::uint32_t(i))
        chosen.push_back(std::size_t(it - input.begin()));
      else {
        chosen.push_back(input.size());
        input.push_back(std::uint32_t(i));
      }
    }
    std::vector<Point_3> level_points(input.size());
    for (std::size_t k = 0; k < input.size(); ++k) level_points[k] = point_at(input[k]);
    // The level's spacing, and the final radius where it is larger (a given offset_radius too).
    Offset_band_parameters lp = simplification_band_parameters(s, output_spacing, hl);
    lp.radius = (std::min)((std::max)(lp.radius, prm.radius), 64 * hl);
    lp.max_nodes = prm.max_nodes;
    const Band level_band(level_points, lp, CGAL::Identity_property_map<const Point_3>(), ConcurrencyTag());
    Sampler sampler(level_band, [&](std::size_t k) { return level_points[k]; }, seed, order);
    sampler.add_samples(chosen, radii);
    const std::size_t before = indices.size();
    sampler.template insert_while<ConcurrencyTag>([&] {
      if (!keep_going(before + sampler.samples().size() - chosen.size())) return false;
      const double farthest = double(sampler.farthest_distance());
      return !(farthest < 8 * hl || (has_rho && farthest < rho)); // else on to the finer level
    });
    for (std::size_t k = chosen.size(); k < sampler.samples().size(); ++k) {
      indices.push_back(input[sampler.samples()[k].point]);
      radii.push_back(double(sampler.samples()[k].insertion_radius));
    }
  }
  double farthest = 0;
  {
    Sampler sampler = final_components ? Sampler(band, point_at, seed, order, std::move(*final_components))
                                       : Sampler(band, point_at, seed, order);
    sampler.add_samples(indices, radii);
    indices.clear();
    radii.clear();
    // Stops too where the grid resolves no denser sampling.
    sampler.template insert_while<ConcurrencyTag>([&] {
      return keep_going(sampler.samples().size()) && !(has_rho && sampler.farthest_distance() < rho);
    });
    if (callback) callback(1.0);
    for (const auto& s : sampler.samples()) {
      indices.push_back(s.point);
      radii.push_back(double(s.insertion_radius));
    }
    farthest = double(sampler.farthest_distance());
    if constexpr (!std::is_same<decltype(get_parameter(np, ip::voronoi_cells)), CGAL::internal_np::Param_not_found>::value) {
      std::vector<std::size_t> cells(n);
      for (std::size_t i = 0; i < n; ++i) cells[i] = sampler.solver().label(band.home_node(i));
      get_parameter(np, ip::voronoi_cells).get() = cells;
    }
  }
  assign_output(np, ip::insertion_radii, radii);
  if constexpr (!std::is_same<decltype(get_parameter(np, ip::density_report)), CGAL::internal_np::Param_not_found>::value) {
    std::vector<Point_3> sample_points;
    for (std::size_t i : indices) sample_points.push_back(point_at(i));
    get_parameter(np, ip::density_report).get() =
        Fast_marching_density_checker<Band>(band, point_at, order)(
            sample_points, farthest);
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

With `rho` the final farthest distance (the largest geodesic distance from the surface to the
kept points), the result satisfies, up to a few grid spacings (see `Fast_marching_density_checker`):
kept points are at least `rho` apart, every point is within `rho` of a kept point, and
neighbouring kept points are at most `2 rho` apart.

\tparam ConcurrencyTag `CGAL::Sequential_tag` or `CGAL::Parallel_tag` (band construction, and
        two insertions at once where their fronts cannot meet; the same result either way)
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
  \cgalParamNBegin{Intrinsic_simplification::parameters::grid_spacing, offset_radius, max_band_nodes, fmm_order} the offset band and the solver (defaults: derived from the data and the output size) \cgalParamNEnd
  \cgalParamNBegin{Intrinsic_simplification::parameters::coarse_to_fine} `true`: take the first samples on coarser grids (spacing doubled per level, down to the final one at a quarter of the output size), each level starting from the samples of the previous one in one sweep. About 1.4 times faster on large reductions (1M to 10k points), same guarantee and quality of the final set; but the insertion radii are measured on each level's grid, so they may rise at a level change (by up to 20% measured on a 1M-point scan; more where a coarse band bridges gaps of the scan: 2.7 times on the building scan). Every component gets its first sample first, as on one grid. Default `false`: radii never increase. \cgalParamNEnd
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

// Copyright (c) 2026 The Intrinsic_simplification developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_INTRINSIC_SIMPLIFY_POINT_SET_H
#define CGAL_INTRINSIC_SIMPLIFY_POINT_SET_H

#include <CGAL/Intrinsic_simplification/Density_guarantee_checker.h>
#include <CGAL/Intrinsic_simplification/Enhanced_neighborhoods.h>
#include <CGAL/Intrinsic_simplification/Farthest_point_sampler_3.h>
#include <CGAL/Intrinsic_simplification/Offset_band_grid_3.h>
#include <CGAL/Intrinsic_simplification/errors.h>
#include <CGAL/Intrinsic_simplification/internal/Band_groups.h>
#include <CGAL/Intrinsic_simplification/internal/Hole_filling.h>
#include <CGAL/Intrinsic_simplification/parameters.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <boost/property_map/function_property_map.hpp>
#include <boost/range/irange.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <iterator>
#include <limits>
#include <memory>
#include <optional>
#include <random>
#include <sstream>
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
  if constexpr (!CGAL::parameters::is_default_parameter<NP, Tag>::value)
    CGAL::parameters::get_parameter(np, tag).get() = value;
}

/// The default band of points of average spacing `s` simplified to an expected output spacing
/// `output_spacing`: balls of radius `2.5 s`, so that the balls of neighbouring points overlap,
/// on a grid of spacing `output_spacing / 2`, but no finer than `0.9 s` and no coarser than
/// `1.5 s`. Distances do not depend on the grid where segments are straight (`Fast_marching_3`),
/// and every point is evaluated from the anchors of the nodes around it
/// (`Farthest_point_sampler_3`), so the grid serves the band's shape (connected where the scan is,
/// apart where the surface is: at most 1.5 s, then at least 2.5 nodes across) and the Voronoi
/// cells: at about two nodes across, a cell may own no node next to a point it holds. Measured on
/// a sphere of 200k points in exact geodesics: every insertion radius is the exact distance to the
/// earlier samples from 50 % to 1 % kept (at 50 % on a grid of s, one radius was 0.968 of it: the
/// floor 0.9 s keeps a margin). Nodes per input point: about 2 at 1.5 s (10 % kept and less), 6 at
/// s, 7.7-9.4 at 0.9 s (50 %) on CGAL's kitten, ball and building scans and the armadillo, 12.6 on
/// the radar scan. A given `spacing` replaces the grid's, and the radius is then at least
/// `2.5 / 1.5` of it.
inline Offset_band_parameters simplification_band_parameters(double s, double output_spacing,
                                                             std::optional<double> spacing = std::nullopt)
{
  Offset_band_parameters prm;
  prm.spacing = spacing ? *spacing : (std::min)(1.5 * s, (std::max)(0.9 * s, output_spacing / 2));
  prm.radius = (std::max)(prm.spacing * 2.5 / 1.5, 2.5 * s);
  return prm;
}

// The frame the function computes in: the points scaled by a power of two (exactly), so that the
// largest half-extent of their bounding box lies in [0.5, 1). Every finite input then has
// distances of order 1, far from the overflow and underflow of squared distances (double) and of
// arrival times (float), and the result does not depend on the unit: points scaled by 2^k give
// the same samples.
struct Scaled_frame
{
  // The scale 2^e as two factors, each a double even when 2^e is not (extents of subnormal size).
  double factor[2] = {1, 1};
  std::array<double, 3> lo{{0, 0, 0}}, hi{{0, 0, 0}}; // bounding box, scaled

  double to_frame(double x) const { return x * factor[0] * factor[1]; }
  double to_user(double x) const { return x / factor[0] / factor[1]; }
};

template <class PointAt>
Scaled_frame scaled_frame(std::size_t n, const PointAt& user_point_at, const std::string& who)
{
  const double inf = std::numeric_limits<double>::infinity();
  std::array<double, 3> lo{{inf, inf, inf}}, hi{{-inf, -inf, -inf}};
  for (std::size_t i = 0; i < n; ++i) {
    const auto p = user_point_at(i);
    const double c[3] = {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
    for (int a = 0; a < 3; ++a) {
      if (!std::isfinite(c[a]))
        throw Invalid_input(who + "point " + std::to_string(i) +
                            " has a non-finite coordinate; remove or repair it first.");
      lo[a] = (std::min)(lo[a], c[a]);
      hi[a] = (std::max)(hi[a], c[a]);
    }
  }
  Scaled_frame f;
  // Half-extents, computed without overflow (the extent of [-1e308, 1e308] is not a double).
  const double half = (std::max)({hi[0] / 2 - lo[0] / 2, hi[1] / 2 - lo[1] / 2, hi[2] / 2 - lo[2] / 2});
  if (half > 0) {
    const int e = -(std::ilogb(half) + 1);
    f.factor[0] = std::ldexp(1.0, e / 2);
    f.factor[1] = std::ldexp(1.0, e - e / 2);
  }
  for (int a = 0; a < 3; ++a) {
    f.lo[a] = f.to_frame(lo[a]);
    f.hi[a] = f.to_frame(hi[a]);
  }
  return f;
}


// Random access to the points of a forward range, in the caller's units and in the scaled frame:
// through the range's own iterators when they allow it, else a copy of the points.
template <class PointRange, class PointMap, class Point_3>
class Scaled_points
{
  static constexpr bool random_access = std::is_base_of<std::random_access_iterator_tag,
      typename std::iterator_traits<typename PointRange::const_iterator>::iterator_category>::value;

public:
  Scaled_points(const PointRange& points, PointMap point_map, std::size_t n, const std::string& who)
      : points_(points), point_map_(point_map)
  {
    if constexpr (!random_access) {
      copy_.reserve(n);
      for (const auto& item : points) copy_.push_back(get(point_map, item));
    }
    frame_ = scaled_frame(n, [&](std::size_t i) { return user_point(i); }, who);
  }

  Point_3 user_point(std::size_t i) const
  {
    if constexpr (random_access)
      return get(point_map_, *(points_.begin() + std::ptrdiff_t(i)));
    else
      return copy_[i];
  }

  Point_3 operator()(std::size_t i) const // in the scaled frame
  {
    const Point_3 p = user_point(i);
    return Point_3(frame_.to_frame(CGAL::to_double(p.x())), frame_.to_frame(CGAL::to_double(p.y())),
                   frame_.to_frame(CGAL::to_double(p.z())));
  }

  const Scaled_frame& frame() const { return frame_; }

private:
  const PointRange& points_;
  PointMap point_map_;
  std::vector<Point_3> copy_;
  Scaled_frame frame_;
};

// Lengths of a density report, computed in the scaled frame, back in user units.
inline void to_user_units(Density_report& r, const Scaled_frame& frame)
{
  for (double* v : {&r.rho, &r.tolerance, &r.coverage_tolerance, &r.neighbor_tolerance, &r.mean_edge_length,
                    &r.neighbor_edge_limit, &r.min_separation, &r.min_close_pair_graph_distance, &r.coverage_radius,
                    &r.coverage_radius_of_reached_points, &r.max_neighbor_distance, &r.min_neighbor_distance})
    *v = frame.to_user(*v);
}

inline std::string number(double v)
{
  std::ostringstream o;
  o.precision(6);
  o << v;
  return o.str();
}

/// The samples (input indices, in progressive order) of a point range, with the named parameters' outputs.
/// With `holes`, the band's bridged holes are filled (`hole_points()`): the samples may then be
/// hole points, of indices `n + k` for `holes->position[k]` (scaled frame, as it returns them).
template <class ConcurrencyTag, class PointRange, class NamedParameters,
          class Kernel = typename CGAL::Point_set_processing_3_np_helper<PointRange, NamedParameters>::Geom_traits>
std::vector<std::size_t> intrinsic_sample(const PointRange& points, const NamedParameters& np,
                                          const std::string& function = "intrinsic_simplify_point_set",
                                          Hole_points<Kernel>* holes = nullptr)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using CGAL::parameters::is_default_parameter;
  typedef CGAL::Point_set_processing_3_np_helper<PointRange, NamedParameters> NP_helper;
  typedef typename NP_helper::Const_point_map PointMap;
  typedef typename Kernel::Point_3 Point_3;
  typedef Offset_band_grid_3<Kernel> Band;
  typedef Farthest_point_sampler_3<Band> Sampler;
  namespace ip = Intrinsic_simplification::internal_np;
  const std::string who = function + "(): ";

  const PointMap point_map = NP_helper::get_const_point_map(points, np);
  const std::size_t n = std::size_t(std::distance(points.begin(), points.end()));
  if (n == 0) throw Invalid_input(who + "the point range is empty.");
  if (n >= std::size_t((std::numeric_limits<std::uint32_t>::max)()))
    throw Invalid_input(who + std::to_string(n) + " points; at most 4294967294 are supported: split the input.");

  // How many samples: number_of_output_points, else select_percentage (default 10%), capped by n.
  const bool has_size = !is_default_parameter<NamedParameters, CGAL::internal_np::number_of_output_points_t>::value;
  const bool has_percentage = !is_default_parameter<NamedParameters, CGAL::internal_np::select_percentage_t>::value;
  const bool has_rho = !is_default_parameter<NamedParameters, ip::density_bound_t>::value;
  const double rho = choose_parameter(get_parameter(np, ip::density_bound), 0.0);
  if (has_rho && !(rho > 0 && std::isfinite(rho)))
    throw Invalid_input(who + "density_bound is " + number(rho) + "; it must be finite and > 0.");
  std::size_t target = n;
  if (has_size) {
    const double m = double(choose_parameter(get_parameter(np, CGAL::internal_np::number_of_output_points), 0));
    if (!(m >= 1)) throw Invalid_input(who + "number_of_output_points is " + number(m) + "; it must be >= 1.");
    target = std::size_t((std::min)(m, double(n)));
  } else if (has_percentage || !has_rho) {
    const double pct = choose_parameter(get_parameter(np, CGAL::internal_np::select_percentage), 10.0);
    if (!(pct > 0 && pct <= 100))
      throw Invalid_input(who + "select_percentage is " + number(pct) + "; it must be in (0, 100].");
    target = (std::max)(std::size_t(1), std::size_t(std::llround(double(n) * pct / 100.0)));
  }
  const std::function<bool(double)> callback =
      choose_parameter(get_parameter(np, CGAL::internal_np::callback), std::function<bool(double)>());
  const unsigned int seed = choose_parameter(get_parameter(np, CGAL::internal_np::random_seed), 42u);

  // The band parameters given, checked in the caller's units.
  constexpr bool given_spacing = !is_default_parameter<NamedParameters, ip::grid_spacing_t>::value;
  constexpr bool given_radius = !is_default_parameter<NamedParameters, ip::offset_radius_t>::value;
  constexpr bool given_max_radius = !is_default_parameter<NamedParameters, ip::max_offset_radius_t>::value;
  const double user_max_radius = double(choose_parameter(get_parameter(np, ip::max_offset_radius), 0.0));
  if (given_max_radius && !(user_max_radius > 0 && std::isfinite(user_max_radius)))
    throw Invalid_input(who + "max_offset_radius is " + number(user_max_radius) + "; it must be finite and > 0.");
  const double user_spacing = double(choose_parameter(get_parameter(np, ip::grid_spacing), 0.0));
  const double user_radius = double(choose_parameter(get_parameter(np, ip::offset_radius), 0.0));
  if (given_spacing && !(user_spacing > 0 && std::isfinite(user_spacing)))
    throw Invalid_input(who + "grid_spacing is " + number(user_spacing) + "; it must be finite and > 0.");
  if (given_radius && !(user_radius > 0 && std::isfinite(user_radius)))
    throw Invalid_input(who + "offset_radius is " + number(user_radius) + "; it must be finite and > 0.");
  if (given_spacing && given_radius && !(user_radius >= user_spacing && user_radius <= 64 * user_spacing))
    throw Invalid_input(who + "offset_radius is " + number(user_radius) + " with grid_spacing " + number(user_spacing) +
                        "; the radius must be 1 to 64 grid spacings, so that every point has band nodes around it.");

  const Scaled_points<PointRange, PointMap, Point_3> scaled_points(points, point_map, n, who);
  const Scaled_frame& frame = scaled_points.frame();
  const auto to_frame = [&](double x) { return frame.to_frame(x); }; // user units to the frame's
  const auto to_user = [&](double x) { return frame.to_user(x); };   // and back
  const auto point_at = [&](std::size_t i) -> Point_3 { // input points, then the holes' points
    return i < n ? scaled_points(i) : holes->position[i - n];
  };
  const auto scaled_map = boost::make_function_property_map<std::size_t, Point_3>(point_at);
  const auto all_points = boost::irange<std::size_t>(0, n);

  // The band, from the average input spacing s (not needed when both band parameters are given).
  // Without a given radius the balls are adaptive (paper 3.3.3): the enhanced neighbourhoods give
  // both the radii and the spacing.
  Offset_band_parameters prm;
  double s = 0;
  std::optional<Enhanced_neighborhoods<Kernel> > neighborhoods;
  constexpr bool wants_borders = !is_default_parameter<NamedParameters, ip::border_points_t>::value;
  if (!given_radius || wants_borders || holes != nullptr) {
    const Enhanced_neighborhood_parameters enhanced;
    if (n > enhanced.min_neighbors) // else too few positions: uniform balls
      try {
        neighborhoods.emplace(all_points, scaled_map, enhanced, ConcurrencyTag());
      } catch (const Invalid_input&) { // fewer distinct positions than a neighbourhood needs
      }
    if (neighborhoods && !given_radius) {
      std::vector<double> spacings(neighborhoods->number_of_positions());
      for (std::size_t t = 0; t < spacings.size(); ++t) spacings[t] = neighborhoods->position_spacing(t);
      s = robust_mean(std::move(spacings));
    }
  }
  if (!(given_spacing && given_radius) && !(neighborhoods && !given_radius))
    s = average_spacing<ConcurrencyTag>(all_points, scaled_map, n);
  if (!(given_spacing && given_radius)) {
    if (!(s > 0))
      throw Invalid_input(who + std::to_string(n) + " points at fewer than 7 distinct positions: the default offset "
                                "band needs 7 to estimate the spacing; give both grid_spacing and offset_radius.");
    // The expected output spacing: s times the square root of the size ratio, or rho.
    const bool has_target = has_size || has_percentage || !has_rho;
    double output_spacing = has_target ? s * std::sqrt(double(n) / double(target)) : to_frame(rho);
    if (has_rho) output_spacing = (std::min)(output_spacing, to_frame(rho));
    prm = simplification_band_parameters(s, output_spacing,
                                         given_spacing ? std::optional<double>(to_frame(user_spacing)) : std::nullopt);
  } else
    prm.spacing = to_frame(user_spacing);
  if (given_radius) prm.radius = to_frame(user_radius);
  if (!(prm.radius >= prm.spacing && prm.radius <= 64 * prm.spacing))
    throw Invalid_input(who + (given_spacing ? "grid_spacing is " : "offset_radius is ") +
                        number(to_user(given_spacing ? prm.spacing : prm.radius)) + " with " +
                        (given_spacing ? "offset_radius " : "grid_spacing ") +
                        number(to_user(given_spacing ? prm.radius : prm.spacing)) + " (default: from the average spacing " +
                        number(to_user(s)) + "); the radius must be 1 to 64 grid spacings: change the one given.");
  // The default band holds about 10 nodes per input point at most (13 on a scan as non-uniform as
  // CGAL's radar; user manual, "The Default Band"): its node limit follows the input, so that the
  // limit is never what refuses a default call.
  const std::size_t node_limit = choose_parameter(get_parameter(np, ip::max_band_nodes), (std::max)(prm.max_nodes, 16 * n));
  const std::string band_origin = !given_spacing && !given_radius
      ? "the default grid spacing is 0.9 to 1.5 times the average spacing of the points (" + number(to_user(s)) +
            "), the radius 2.5 times"
      : std::string("grid_spacing ") + number(to_user(prm.spacing)) + ", offset_radius " + number(to_user(prm.radius));

  std::vector<bool> border; // the border_points output
  if (wants_borders) {
    border.assign(n, false);
    if (neighborhoods)
      for (std::size_t i = 0; i < n; ++i) border[i] = neighborhoods->is_border(i);
  }
  // Adaptive radii: from the uniform radius up to max_offset_radius (default 2 times it).
  if (neighborhoods && !given_radius) {
    const double max_radius = given_max_radius ? to_frame(user_max_radius) : 2 * prm.radius;
    prm.radii = adaptive_offset_radii(*neighborhoods, prm.radius, (std::max)(max_radius, prm.radius));
    prm.radius = *std::max_element(prm.radii.begin(), prm.radii.end());
  }
  // Groups of points that each fit in one band grid (one group unless the points lie far apart);
  // one band per group, a group's local point j being the point global(g, j).
  const double h = prm.spacing;
  Band_groups groups;
  const auto global = [&](std::size_t g, std::size_t j) { return groups.members.empty() ? j : groups.members[g][j]; };
  std::vector<std::unique_ptr<Band> > bands;
  std::size_t nodes = 0;
  const auto build_bands = [&](std::size_t total) {
    bands.clear();
    nodes = 0;
    const double r = prm.radius, max_extent = 0.99 * (double(Band::max_cells_per_axis) * h) - 2 * (r + h);
    groups = band_groups(total, point_at, frame.lo, frame.hi, 2 * (r + h), max_extent);
    if (groups.oversized_extent > 0)
      throw Invalid_input(who + "a connected part of the points spans " + number(to_user(groups.oversized_extent)) +
                          " along an axis, more than the band's " + std::to_string(Band::max_cells_per_axis) +
                          " grid cells (" + band_origin + "): give a larger grid_spacing, or split the input.");
    const auto points_of_band = boost::make_function_property_map<std::size_t, Point_3>(point_at);
    const std::size_t number_of_groups = groups.members.empty() ? 1 : groups.members.size();
    for (std::size_t g = 0; g < number_of_groups; ++g) {
      prm.max_nodes = node_limit - (std::min)(nodes, node_limit);
      try {
        if (groups.members.empty())
          bands.push_back(std::make_unique<Band>(boost::irange<std::size_t>(0, total), prm, points_of_band, ConcurrencyTag()));
        else {
          Offset_band_parameters group_prm = prm;
          if (!prm.radii.empty()) {
            group_prm.radii.clear();
            for (std::size_t i : groups.members[g]) group_prm.radii.push_back(prm.radii[i]);
          }
          bands.push_back(std::make_unique<Band>(groups.members[g], group_prm, points_of_band, ConcurrencyTag()));
        }
      } catch (const Band_size_exceeded& e) {
        throw Band_size_exceeded(who + "the offset band would hold about " + std::to_string(nodes + e.estimated_nodes) +
                                     " nodes, more than max_band_nodes = " + std::to_string(node_limit) + " (" +
                                     band_origin + "): give a larger grid_spacing" + (given_radius ? " or a smaller offset_radius" : "") +
                                     ", a larger max_band_nodes, or split the input.",
                                 nodes + e.estimated_nodes, node_limit);
      }
      nodes += bands.back()->number_of_nodes();
    }
  };
  if (holes == nullptr) neighborhoods.reset(); // freed before the band is built
  build_bands(n);
  // Hole filling: the band built again with the holes' points, each with the smallest ball of
  // the input points (the band's source radius unchanged); the node limit is the input's.
  if (holes != nullptr && neighborhoods) {
    *holes = hole_points<ConcurrencyTag>(bands, global, *neighborhoods, scaled_map, n, Enhanced_neighborhood_parameters().max_angle_gap);
    neighborhoods.reset();
    if (n + holes->position.size() >= std::size_t((std::numeric_limits<std::uint32_t>::max)()))
      throw Invalid_input(who + std::to_string(n) + " points and " + std::to_string(holes->position.size()) +
                          " filling holes; at most 4294967294 in all are supported: split the input, or keep the holes.");
    if (!holes->position.empty()) {
      if (!prm.radii.empty())
        prm.radii.resize(n + holes->position.size(), *std::min_element(prm.radii.begin(), prm.radii.end()));
      build_bands(n + holes->position.size());
    }
  }
  const std::size_t number_of_groups = bands.size();
  std::vector<std::unique_ptr<Sampler> > samplers;
  for (std::size_t g = 0; g < number_of_groups; ++g)
    samplers.push_back(std::make_unique<Sampler>(
        *bands[g], [&, g](std::size_t j) { return point_at(global(g, j)); },
        seed + 0x9E3779B9u * unsigned(g))); // the seed itself for the first group

  // Farthest point sampling over the groups: while a component has no sample, a point of the
  // largest such; then the group of the farthest point. Before every insertion: the target not
  // reached, the density bound not reached, and the callback not refusing.
  const auto next = [&]() -> std::pair<std::size_t, double> {
    std::size_t best = number_of_groups, best_size = 0;
    for (std::size_t g = 0; g < number_of_groups; ++g) {
      const std::size_t c = samplers[g]->largest_unsampled_component();
      if (c > best_size) best = g, best_size = c;
    }
    if (best != number_of_groups) return {best, std::numeric_limits<double>::infinity()};
    double radius = -1;
    for (std::size_t g = 0; g < number_of_groups; ++g) {
      const double t = double(samplers[g]->next_insertion_radius());
      if (t > radius) best = g, radius = t;
    }
    return {best, radius};
  };
  std::vector<std::size_t> indices;
  std::vector<double> radii; // user units
  std::vector<std::vector<std::size_t> > rank_in_output(number_of_groups); // per group, per local sample
  for (;;) {
    const std::size_t done = indices.size();
    if (done >= target) break;
    const auto [g, radius] = next();
    if (!(radius > 0) || (has_rho && radius < to_frame(rho))) break;
    if (callback && !callback(double(done) / double(target))) break;
    const auto* sample = samplers[g]->insert_next();
    CGAL_assertion(sample != nullptr);
    if (sample == nullptr) break;
    rank_in_output[g].push_back(done);
    indices.push_back(global(g, sample->point));
    radii.push_back(to_user(double(sample->insertion_radius)));
  }
  if (callback) callback(1.0);
  const double farthest_distance = next().second; // scaled frame
  if constexpr (!is_default_parameter<NamedParameters, ip::voronoi_cells_t>::value) {
    std::vector<std::size_t>& cells = get_parameter(np, ip::voronoi_cells).get();
    cells.assign(n, no_cell);
    for (std::size_t g = 0; g < number_of_groups; ++g)
      for (std::size_t j = 0, m = bands[g]->number_of_input_points(); j < m; ++j) {
        const std::size_t c = samplers[g]->cell(j), i = global(g, j);
        if (i < n && c < rank_in_output[g].size()) cells[i] = rank_in_output[g][c]; // input points only
      }
  }
  samplers.clear(); // the bands and the samplers freed before the check
  bands.clear();
  assign_output(np, ip::insertion_radii, radii);
  assign_output(np, ip::border_points, border);
  assign_output(np, ip::number_of_band_nodes, nodes);
  if constexpr (!is_default_parameter<NamedParameters, ip::density_report_t>::value) {
    std::vector<Point_3> sample_points;
    for (std::size_t i : indices) sample_points.push_back(point_at(i));
    typedef Neighbor_graph_density_checker<Kernel> Checker;
    Density_report report = Checker(all_points, scaled_map, Checker::default_k, ConcurrencyTag())(
        sample_points, farthest_distance);
    to_user_units(report, frame);
    get_parameter(np, ip::density_report).get() = report;
  }
  return indices;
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
the band (`Neighbor_graph_density_checker`).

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
  \cgalParamNBegin{Intrinsic_simplification::parameters::grid_spacing, offset_radius, max_offset_radius, max_band_nodes} the offset band (defaults: the grid spacing half the expected output spacing within [0.9 s, 1.5 s], `s` the average spacing of the points; adaptive balls (`adaptive_offset_radii()`) from the uniform radius `r0 = max(2.5 s, 2.5 h / 1.5)` up to `max_offset_radius`, default `2 r0`, reaching each point's enhanced neighbourhood (`Enhanced_neighborhoods`); a given `offset_radius` gives every ball that radius instead; the node limit 16 per input point, at least 10^8) \cgalParamNEnd
  \cgalParamNBegin{Intrinsic_simplification::parameters::insertion_radii, voronoi_cells, density_report, number_of_band_nodes, border_points} outputs (pass `std::ref(x)`; `border_points` is all false for a set of fewer than 9 distinct positions, where no neighbourhood is computed) \cgalParamNEnd
\cgalNamedParamsEnd

\throws Intrinsic_simplification::Invalid_input on an empty range, non-finite coordinates or bad parameters.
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

// Copyright (c) 2026 The Intrinsic_simplification developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_INTRINSIC_SIMPLIFICATION_INTERNAL_SAMPLING_SETTINGS_H
#define CGAL_INTRINSIC_SIMPLIFICATION_INTERNAL_SAMPLING_SETTINGS_H

#include <CGAL/Intrinsic_simplification/Density_guarantee_checker.h>
#include <CGAL/Intrinsic_simplification/errors.h>
#include <CGAL/Intrinsic_simplification/parameters.h>

#include <CGAL/Named_function_parameters.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Intrinsic_simplification {
namespace internal {

// The named parameters of a sampling, read and checked, as plain values: the sampling itself
// (sample_points()) is then compiled once per point range and point map, not once per
// combination of named parameters (once per concurrency tag, kernel, range and map). Lengths in
// the caller's units.
struct Sampling_settings
{
  std::string who;            // "function(): ", the messages' prefix
  std::size_t target = 0;     // how many samples at most
  bool has_target = true;     // a size or a percentage (given, or the default 10 % without rho) stops it
  std::optional<double> rho;  // density_bound
  bool local_bound = false;   // local_density_bound given (its values: local_rho)
  unsigned int seed = 42;     // random_seed
  std::function<bool(double)> callback;
  std::optional<double> grid_spacing, offset_radius, max_offset_radius;
  std::optional<std::size_t> max_band_nodes;
  bool wants_borders = false, wants_cells = false, wants_report = false; // outputs asked for
  std::vector<float> weights; // point_weights, per input point (input order); empty without them
  double curvature_strength = 0; // curvature_sensitivity: weights (times point_weights) from the surface variation
  std::vector<double> local_rho; // local_density_bound, per input point (input order, caller's units); empty without it
};

// What a sampling gives: the samples (indices, in progressive order) and the outputs asked for.
struct Sampling_result
{
  std::vector<std::size_t> indices;
  std::vector<double> radii;       // insertion radii, caller's units
  std::vector<bool> border;        // per input point, when asked for
  std::vector<std::size_t> cells;  // per input point, when asked for
  std::size_t band_nodes = 0;
  Density_report report;           // when asked for
};

template <class NP, class Tag, class T>
void assign_output(const NP& np, Tag tag, T&& value)
{
  if constexpr (!CGAL::parameters::is_default_parameter<NP, Tag>::value)
    CGAL::parameters::get_parameter(np, tag).get() = std::forward<T>(value);
}

// A sampling needs at least one point, and indices that fit 32 bits.
inline void check_number_of_points(std::size_t n, const std::string& function)
{
  const std::string who = function + "(): ";
  if (n == 0) throw Invalid_input(who + "the point range is empty.");
  if (n >= std::size_t((std::numeric_limits<std::uint32_t>::max)()))
    throw Invalid_input(who + std::to_string(n) + " points; at most 4294967294 are supported: split the input.");
}

// When the sampling stops: number_of_output_points, else select_percentage (default 10 % unless
// a bound is given), capped by n; density_bound or local_density_bound, not both.
template <class NamedParameters>
void read_stop_settings(const NamedParameters& np, std::size_t n, Sampling_settings& s)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using CGAL::parameters::is_default_parameter;
  namespace ip = Intrinsic_simplification::internal_np;
  const std::string& who = s.who;
  const bool has_size = !is_default_parameter<NamedParameters, CGAL::internal_np::number_of_output_points_t>::value;
  const bool has_percentage = !is_default_parameter<NamedParameters, CGAL::internal_np::select_percentage_t>::value;
  if constexpr (!is_default_parameter<NamedParameters, ip::density_bound_t>::value) {
    const double rho = double(get_parameter(np, ip::density_bound));
    if (!(rho > 0 && std::isfinite(rho)))
      throw Invalid_input(who + "density_bound is " + number(rho) + "; it must be finite and > 0.");
    s.rho = rho;
  }
  s.local_bound = !is_default_parameter<NamedParameters, ip::local_density_bound_t>::value;
  // One bound or the other: a point would have two, and which one stops is not the caller's to guess.
  if (s.rho && s.local_bound)
    throw Invalid_input(who + "density_bound and local_density_bound are both given; give one: a constant "
                              "local_density_bound is density_bound.");
  const bool has_bound = s.rho || s.local_bound;
  s.target = n;
  if (has_size) {
    const double m = double(choose_parameter(get_parameter(np, CGAL::internal_np::number_of_output_points), 0));
    if (!(m >= 1)) throw Invalid_input(who + "number_of_output_points is " + number(m) + "; it must be >= 1.");
    s.target = std::size_t((std::min)(m, double(n)));
  } else if (has_percentage || !has_bound) {
    const double pct = choose_parameter(get_parameter(np, CGAL::internal_np::select_percentage), 10.0);
    if (!(pct > 0 && pct <= 100))
      throw Invalid_input(who + "select_percentage is " + number(pct) + "; it must be in (0, 100].");
    s.target = (std::max)(std::size_t(1), std::size_t(std::llround(double(n) * pct / 100.0)));
  }
  s.has_target = has_size || has_percentage || !has_bound;
}

// The band parameters given, checked in the caller's units.
template <class NamedParameters>
void read_band_settings(const NamedParameters& np, Sampling_settings& s)
{
  using CGAL::parameters::get_parameter;
  using CGAL::parameters::is_default_parameter;
  namespace ip = Intrinsic_simplification::internal_np;
  const auto positive = [&](auto tag, const char* name, std::optional<double>& value) {
    if constexpr (!is_default_parameter<NamedParameters, decltype(tag)>::value) {
      const double v = double(get_parameter(np, tag));
      if (!(v > 0 && std::isfinite(v)))
        throw Invalid_input(s.who + name + " is " + number(v) + "; it must be finite and > 0.");
      value = v;
    }
  };
  positive(ip::max_offset_radius, "max_offset_radius", s.max_offset_radius);
  positive(ip::grid_spacing, "grid_spacing", s.grid_spacing);
  positive(ip::offset_radius, "offset_radius", s.offset_radius);
  if (s.grid_spacing && s.offset_radius && !(*s.offset_radius >= *s.grid_spacing && *s.offset_radius <= 64 * *s.grid_spacing))
    throw Invalid_input(s.who + "offset_radius is " + number(*s.offset_radius) + " with grid_spacing " +
                        number(*s.grid_spacing) +
                        "; the radius must be 1 to 64 grid spacings, so that every point has band nodes around it.");
  if constexpr (!is_default_parameter<NamedParameters, ip::max_band_nodes_t>::value) {
    // Read in its own type first: a negative int would wrap to no limit at all.
    const auto v = get_parameter(np, ip::max_band_nodes);
    if (!(v >= 1) || !(double(v) < 1.8e19))
      throw Invalid_input(s.who + "max_band_nodes is " + number(double(v)) +
                          "; it must be a number of nodes, at least 1 (default max(10^8, 16 n)).");
    s.max_band_nodes = std::size_t(v);
  }
}

// The outputs asked for, and the curvature's strength; the report is refused where no check
// can make it.
template <class NamedParameters>
void read_output_settings(const NamedParameters& np, Sampling_settings& s)
{
  using CGAL::parameters::get_parameter;
  using CGAL::parameters::is_default_parameter;
  namespace ip = Intrinsic_simplification::internal_np;
  s.wants_borders = !is_default_parameter<NamedParameters, ip::border_points_t>::value;
  s.wants_cells = !is_default_parameter<NamedParameters, ip::voronoi_cells_t>::value;
  s.wants_report = !is_default_parameter<NamedParameters, ip::density_report_t>::value;
  if constexpr (!is_default_parameter<NamedParameters, ip::curvature_sensitivity_t>::value) {
    const double strength = double(get_parameter(np, ip::curvature_sensitivity));
    if (!(strength >= 0 && strength <= 100))
      throw Invalid_input(s.who + "curvature_sensitivity is " + number(strength) +
                          "; it must be in [0, 100] (0: uniform; the most curved points weigh 1 + it).");
    s.curvature_strength = strength;
  }
  // The weighted check (Neighbor_graph_density_checker::set_point_weights()) has no local mode.
  const bool weighted = !is_default_parameter<NamedParameters, ip::point_weights_t>::value;
  if (s.wants_report && s.local_bound && (weighted || s.curvature_strength > 0))
    throw Invalid_input(s.who + "density_report is not available with local_density_bound and " +
                        (weighted ? "point_weights" : "curvature_sensitivity > 0") +
                        " together: the weighted check measures against a constant rho; leave out one of the "
                        "three (insertion_radii gives the weighted distances over the local bounds).");
}

// The settings of `np` for `n` points, each checked with a message naming `function`.
template <class NamedParameters>
Sampling_settings sampling_settings(const NamedParameters& np, std::size_t n, const std::string& function)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  Sampling_settings s;
  s.who = function + "(): ";
  read_stop_settings(np, n, s);
  s.callback = choose_parameter(get_parameter(np, CGAL::internal_np::callback), std::function<bool(double)>());
  s.seed = choose_parameter(get_parameter(np, CGAL::internal_np::random_seed), 42u);
  read_band_settings(np, s);
  read_output_settings(np, s);
  return s;
}

// One value per point of the range, in input order, from `map`: the sampling then takes a plain
// vector, compiled once whatever the map. Each value is checked by `valid`; the first refused
// one throws `who + refusal(i, value)`.
template <class T, class PointRange, class Map, class Valid, class Refusal>
std::vector<T> read_per_point(const PointRange& points, const Map& map, const Valid& valid, const Refusal& refusal,
                              const std::string& who)
{
  std::vector<T> values;
  std::size_t i = 0;
  for (auto it = points.begin(); it != points.end(); ++it, ++i) {
    const double v = double(get(map, *it));
    if (!valid(v)) throw Invalid_input(who + refusal(i, v));
    values.push_back(T(v));
  }
  return values;
}

// The weights of `point_weights` read into `s.weights`, each finite and > 0, within [1e-30,
// 1e30] as grid spacings are (arrival times are floats: all weights 3e38 overflowed them to
// infinity, measured).
template <class PointRange, class NamedParameters>
void read_point_weights(const PointRange& points, const NamedParameters& np, Sampling_settings& s)
{
  namespace ip = Intrinsic_simplification::internal_np;
  if constexpr (!CGAL::parameters::is_default_parameter<NamedParameters, ip::point_weights_t>::value)
    s.weights = read_per_point<float>(
        points, CGAL::parameters::get_parameter(np, ip::point_weights),
        [](double w) { return w >= 1e-30 && w <= 1e30; },
        [](std::size_t i, double w) {
          return "point_weights: the weight of point " + std::to_string(i) + " is " + number(w) +
                 "; weights must be finite and > 0, from 1e-30 to 1e30 (arrival times are floats): "
                 "give that point such a weight, or scale all the weights.";
        },
        s.who);
}

// The local density bounds of `local_density_bound` read into `s.local_rho`, each finite and > 0
// (doubles: a constant bound is density_bound bit for bit).
template <class PointRange, class NamedParameters>
void read_local_density_bound(const PointRange& points, const NamedParameters& np, Sampling_settings& s)
{
  namespace ip = Intrinsic_simplification::internal_np;
  if constexpr (!CGAL::parameters::is_default_parameter<NamedParameters, ip::local_density_bound_t>::value)
    s.local_rho = read_per_point<double>(
        points, CGAL::parameters::get_parameter(np, ip::local_density_bound),
        [](double r) { return r > 0 && std::isfinite(r); },
        [](std::size_t i, double r) {
          return "local_density_bound: the bound of point " + std::to_string(i) + " is " + number(r) +
                 "; every bound must be a finite length > 0: give that point one.";
        },
        s.who);
}

// The outputs of `result` moved to the references `np` holds (the samples stay).
template <class NamedParameters>
void assign_sampling_outputs(const NamedParameters& np, Sampling_result& result)
{
  namespace ip = Intrinsic_simplification::internal_np;
  assign_output(np, ip::insertion_radii, std::move(result.radii));
  assign_output(np, ip::border_points, std::move(result.border));
  assign_output(np, ip::voronoi_cells, std::move(result.cells));
  assign_output(np, ip::number_of_band_nodes, result.band_nodes);
  assign_output(np, ip::density_report, result.report);
}

} // namespace internal
} // namespace Intrinsic_simplification
} // namespace CGAL

#endif // CGAL_INTRINSIC_SIMPLIFICATION_INTERNAL_SAMPLING_SETTINGS_H

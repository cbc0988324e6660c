// Copyright (c) 2026 The Intrinsic_simplification developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_INTRINSIC_SIMPLIFICATION_INTERNAL_SAMPLE_POINTS_H
#define CGAL_INTRINSIC_SIMPLIFICATION_INTERNAL_SAMPLE_POINTS_H

#include <CGAL/Intrinsic_simplification/Curvature_estimation.h>
#include <CGAL/Intrinsic_simplification/Density_guarantee_checker.h>
#include <CGAL/Intrinsic_simplification/Enhanced_neighborhoods.h>
#include <CGAL/Intrinsic_simplification/Farthest_point_sampler_3.h>
#include <CGAL/Intrinsic_simplification/Offset_band_grid_3.h>
#include <CGAL/Intrinsic_simplification/errors.h>
#include <CGAL/Intrinsic_simplification/internal/Band_groups.h>
#include <CGAL/Intrinsic_simplification/internal/Hole_filling.h>
#include <CGAL/Intrinsic_simplification/internal/Sampling_settings.h>
#include <CGAL/Intrinsic_simplification/internal/Scaled_frame.h>
#include <CGAL/Intrinsic_simplification/internal/robust_mean.h>
#include <CGAL/Intrinsic_simplification/parameters.h>

#include <CGAL/assertions.h>

#include <boost/property_map/function_property_map.hpp>
#include <boost/range/irange.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

// The simplification's steps, in order: the band sized for the points and the output
// (plan_band()), one band per group of points that fits one grid (build_group_bands()), the
// holes' points added (hole_points(), Hole_filling.h), the farthest point sampling over the
// groups (farthest_point_sampling()), the density report; sample_points() runs them.

namespace CGAL {
namespace Intrinsic_simplification {
namespace internal {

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

// The offset band's parameters for a sampling, in the scaled frame.
struct Band_plan
{
  Offset_band_parameters prm;
  double s = 0;               // the points' average spacing (0 when both band parameters are given)
  std::size_t node_limit = 0; // max_band_nodes, or its default
  std::string origin;         // how the band was sized, for the messages
};

// The band from the average input spacing s (not needed when both band parameters are given).
// Without a given radius the balls are adaptive (paper 3.3.3): the enhanced neighbourhoods,
// computed into `neighborhoods` when `with_neighborhoods`, give both the radii and the spacing.
template <class ConcurrencyTag, class Kernel, class PointMap>
Band_plan plan_band(std::size_t n, const PointMap& scaled_map, const Sampling_settings& settings,
                    const Scaled_frame& frame, bool with_neighborhoods,
                    std::optional<Enhanced_neighborhoods<Kernel> >& neighborhoods)
{
  const std::string& who = settings.who;
  const bool given_spacing = bool(settings.grid_spacing), given_radius = bool(settings.offset_radius);
  const auto to_frame = [&](double x) { return frame.to_frame(x); }; // user units to the frame's
  const auto to_user = [&](double x) { return frame.to_user(x); };   // and back
  const auto all_points = boost::irange<std::size_t>(0, n);
  Band_plan plan;
  Offset_band_parameters& prm = plan.prm;
  double& s = plan.s;
  if (with_neighborhoods) {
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
    // The expected output spacing: s times the square root of the size ratio, or rho (the
    // smallest local rho: the grid serves the finest cells; a constant one is density_bound).
    const std::optional<double> rho = settings.local_rho.empty()
        ? settings.rho
        : std::optional<double>(*std::min_element(settings.local_rho.begin(), settings.local_rho.end()));
    double output_spacing = settings.has_target ? s * std::sqrt(double(n) / double(settings.target)) : to_frame(*rho);
    if (rho) output_spacing = (std::min)(output_spacing, to_frame(*rho));
    prm = simplification_band_parameters(s, output_spacing,
                                         given_spacing ? std::optional<double>(to_frame(*settings.grid_spacing))
                                                       : std::nullopt);
  } else
    prm.spacing = to_frame(*settings.grid_spacing);
  if (given_radius) prm.radius = to_frame(*settings.offset_radius);
  if (!(prm.radius >= prm.spacing && prm.radius <= 64 * prm.spacing))
    throw Invalid_input(who + (given_spacing ? "grid_spacing is " : "offset_radius is ") +
                        number(to_user(given_spacing ? prm.spacing : prm.radius)) + " with " +
                        (given_spacing ? "offset_radius " : "grid_spacing ") +
                        number(to_user(given_spacing ? prm.radius : prm.spacing)) + " (default: from the average spacing " +
                        number(to_user(s)) + "); the radius must be 1 to 64 grid spacings: change the one given.");
  // The default band holds about 10 nodes per input point at most (13 on a scan as non-uniform as
  // CGAL's radar; user manual, "The Default Band"): its node limit follows the input, so that the
  // limit is never what refuses a default call.
  plan.node_limit = settings.max_band_nodes ? *settings.max_band_nodes : (std::max)(prm.max_nodes, 16 * n);
  plan.origin = !given_spacing && !given_radius
      ? "the default grid spacing is 0.9 to 1.5 times the average spacing of the points (" + number(to_user(s)) +
            "), the radius 2.5 times"
      : std::string("grid_spacing ") + number(to_user(prm.spacing)) + ", offset_radius " + number(to_user(prm.radius));
  // Adaptive radii: from the uniform radius up to max_offset_radius (default 2 times it).
  if (neighborhoods && !given_radius) {
    const double max_radius = settings.max_offset_radius ? to_frame(*settings.max_offset_radius) : 2 * prm.radius;
    prm.radii = adaptive_offset_radii(*neighborhoods, prm.radius, (std::max)(max_radius, prm.radius));
    prm.radius = *std::max_element(prm.radii.begin(), prm.radii.end());
  }
  return plan;
}

// Groups of points that each fit in one band grid (one group unless the points lie far apart),
// one band per group; a group's local point j is the point global(g, j).
template <class Kernel>
struct Group_bands
{
  typedef Offset_band_grid_3<Kernel> Band;
  Band_groups groups;
  std::vector<std::unique_ptr<Band> > bands;
  std::size_t nodes = 0; // in all bands

  std::size_t global(std::size_t g, std::size_t j) const { return groups.members.empty() ? j : groups.members[g][j]; }
};

// The bands of the points 0 .. total-1 (`point_at`, scaled frame), within the plan's node limit;
// with `speeds` (one per point, else empty: uniform), each band's nodes get the speed of their
// nearest point.
template <class ConcurrencyTag, class Kernel, class PointAt>
void build_group_bands(Group_bands<Kernel>& result, std::size_t total, const PointAt& point_at, Band_plan& plan,
                       const Scaled_frame& frame, const Sampling_settings& settings,
                       const std::vector<float>& speeds)
{
  typedef typename Group_bands<Kernel>::Band Band;
  typedef typename Kernel::Point_3 Point_3;
  const std::string& who = settings.who;
  Offset_band_parameters& prm = plan.prm;
  result.bands.clear();
  result.nodes = 0;
  const double h = prm.spacing, r = prm.radius;
  const double max_extent = 0.99 * (double(Band::max_cells_per_axis) * h) - 2 * (r + h);
  result.groups = band_groups(total, point_at, frame.lo, frame.hi, 2 * (r + h), max_extent);
  if (result.groups.oversized_extent > 0)
    throw Invalid_input(who + "a connected part of the points spans " + number(frame.to_user(result.groups.oversized_extent)) +
                        " along an axis, more than the band's " + std::to_string(Band::max_cells_per_axis) +
                        " grid cells (" + plan.origin + "): give a larger grid_spacing, or split the input.");
  const auto points_of_band = boost::make_function_property_map<std::size_t, Point_3>(point_at);
  const std::vector<std::vector<std::size_t> >& members = result.groups.members;
  const std::size_t number_of_groups = members.empty() ? 1 : members.size();
  for (std::size_t g = 0; g < number_of_groups; ++g) {
    prm.max_nodes = plan.node_limit - (std::min)(result.nodes, plan.node_limit);
    try {
      if (members.empty())
        result.bands.push_back(std::make_unique<Band>(boost::irange<std::size_t>(0, total), prm, points_of_band, ConcurrencyTag()));
      else {
        Offset_band_parameters group_prm = prm;
        if (!prm.radii.empty()) {
          group_prm.radii.clear();
          for (std::size_t i : members[g]) group_prm.radii.push_back(prm.radii[i]);
        }
        result.bands.push_back(std::make_unique<Band>(members[g], group_prm, points_of_band, ConcurrencyTag()));
      }
    } catch (const Band_size_exceeded& e) {
      throw Band_size_exceeded(who + "the offset band would hold about " + std::to_string(result.nodes + e.estimated_nodes) +
                                   " nodes, more than max_band_nodes = " + std::to_string(plan.node_limit) + " (" +
                                   plan.origin + "): give a larger grid_spacing" +
                                   (settings.offset_radius ? " or a smaller offset_radius" : "") +
                                   ", a larger max_band_nodes, or split the input.",
                               result.nodes + e.estimated_nodes, plan.node_limit);
    }
    if (!speeds.empty()) {
      if (members.empty())
        result.bands.back()->set_point_speeds(speeds);
      else {
        std::vector<float> group_speeds;
        group_speeds.reserve(members[g].size());
        for (std::size_t i : members[g]) group_speeds.push_back(speeds[i]);
        result.bands.back()->set_point_speeds(std::move(group_speeds));
      }
    }
    result.nodes += result.bands.back()->number_of_nodes();
  }
}

// Farthest point sampling over the groups' bands: while a component has no sample, a point of the
// largest such; then the group of the farthest point. Before every insertion: the target not
// reached, the density bound not reached, and the callback not refusing. With `local_rho` (per
// point of the bands, scaled frame; else empty) the samplers take points by distance over local
// rho, and the bound is reached when every ratio is below 1. Fills the result's indices, radii
// and (when asked for) cells of the n input points; returns the farthest distance left (scaled
// frame), or with `local_rho` the largest ratio left.
template <class Kernel, class PointAt>
double farthest_point_sampling(const Group_bands<Kernel>& bands, const PointAt& point_at, std::size_t n,
                               const Sampling_settings& settings, const Scaled_frame& frame, Sampling_result& result,
                               const std::vector<double>& local_rho = {})
{
  typedef Farthest_point_sampler_3<typename Group_bands<Kernel>::Band> Sampler;
  const std::size_t number_of_groups = bands.bands.size();
  std::vector<std::unique_ptr<Sampler> > samplers;
  for (std::size_t g = 0; g < number_of_groups; ++g)
    samplers.push_back(std::make_unique<Sampler>(
        *bands.bands[g], [&, g](std::size_t j) { return point_at(bands.global(g, j)); },
        settings.seed + 0x9E3779B9u * unsigned(g))); // the seed itself for the first group
  if (!local_rho.empty())
    for (std::size_t g = 0; g < number_of_groups; ++g) {
      std::vector<double> scales(bands.bands[g]->number_of_input_points());
      for (std::size_t j = 0; j < scales.size(); ++j) scales[j] = local_rho[bands.global(g, j)];
      samplers[g]->set_point_scales(std::move(scales));
    }

  const auto next = [&]() -> std::pair<std::size_t, double> {
    std::size_t best = number_of_groups, best_size = 0;
    for (std::size_t g = 0; g < number_of_groups; ++g) {
      const std::size_t c = samplers[g]->largest_unsampled_component();
      if (c > best_size) best = g, best_size = c;
    }
    if (best != number_of_groups) return {best, std::numeric_limits<double>::infinity()};
    double radius = -1;
    for (std::size_t g = 0; g < number_of_groups; ++g) {
      const double t = double(samplers[g]->next_insertion_ratio()); // the radius without local rho
      if (t > radius) best = g, radius = t;
    }
    return {best, radius};
  };
  const std::function<bool(double)>& callback = settings.callback;
  const double rho = settings.rho ? frame.to_frame(*settings.rho) : 0.0;
  std::vector<std::vector<std::size_t> > rank_in_output(number_of_groups); // per group, per local sample
  for (;;) {
    const std::size_t done = result.indices.size();
    if (done >= settings.target) break;
    const auto [g, radius] = next();
    if (!(radius > 0) || (settings.rho && radius < rho) || (!local_rho.empty() && radius < 1)) break;
    if (callback && !callback(double(done) / double(settings.target))) break;
    const auto* sample = samplers[g]->insert_next();
    CGAL_assertion(sample != nullptr);
    if (sample == nullptr) break;
    rank_in_output[g].push_back(done);
    result.indices.push_back(bands.global(g, sample->point));
    result.radii.push_back(frame.to_user(double(sample->insertion_radius)));
  }
  if (callback) callback(1.0);
  if (settings.wants_cells) {
    result.cells.assign(n, no_cell);
    for (std::size_t g = 0; g < number_of_groups; ++g)
      for (std::size_t j = 0, m = bands.bands[g]->number_of_input_points(); j < m; ++j) {
        const std::size_t c = samplers[g]->cell(j), i = bands.global(g, j);
        if (i < n && c < rank_in_output[g].size()) result.cells[i] = rank_in_output[g][c]; // input points only
      }
  }
  return next().second;
}

// Below this a surface variation is the rounding of a plane's covariance (its smallest eigenvalue
// from a closed-form solve; at most 1.1e-15 measured on 20,000 points of the plane x + y + z = 1,
// 95 % below 1.3e-16): 0, so that a flat scan stays uniform (test a_flat_scan_stays_uniform).
constexpr double flat_variation = 1e-9;

// The speeds of a curvature-sensitive sampling: `curvature_weights()` of the surface variation of
// the enhanced neighbourhoods (0 below `flat_variation`), times the point weights if any; all 1
// where there are no neighbourhoods (fewer than 9 distinct positions).
template <class Kernel>
std::vector<float> curvature_speeds(const std::optional<Enhanced_neighborhoods<Kernel> >& neighborhoods, std::size_t n,
                                    const Sampling_settings& settings)
{
  std::vector<double> variation(n, 0.0);
  if (neighborhoods)
    for (std::size_t i = 0; i < n; ++i) {
      const double v = neighborhoods->surface_variation(i);
      variation[i] = v < flat_variation ? 0 : v;
    }
  const std::vector<double> w = curvature_weights(variation, settings.curvature_strength);
  std::vector<float> speeds(n);
  for (std::size_t i = 0; i < n; ++i)
    speeds[i] = float((std::min)(1e30, settings.weights.empty() ? w[i] : w[i] * double(settings.weights[i])));
  return speeds;
}

// Lengths of a density report, computed in the scaled frame, back in user units.
inline void to_user_units(Density_report& r, const Scaled_frame& frame)
{
  for (double* v : {&r.rho, &r.tolerance, &r.coverage_tolerance, &r.neighbor_tolerance, &r.mean_edge_length,
                    &r.neighbor_edge_limit, &r.min_separation, &r.min_close_pair_graph_distance, &r.coverage_radius,
                    &r.coverage_radius_of_reached_points, &r.max_neighbor_distance, &r.min_neighbor_distance})
    *v = frame.to_user(*v);
  r.min_local_rho = frame.to_user(r.min_local_rho);
  r.weight_margin = frame.to_user(r.weight_margin);
  r.min_separation_lower_bound = frame.to_user(r.min_separation_lower_bound);
  r.max_local_rho = frame.to_user(r.max_local_rho);
}

// The local density bound of the n input points and the holes' points (each that of its nearest
// input point, as its weight), in the scaled frame; empty without one.
template <class Kernel>
std::vector<double> local_rho_in_frame(const Sampling_settings& settings, std::size_t n, const Scaled_frame& frame,
                                       const Hole_points<Kernel>* holes)
{
  std::vector<double> rho;
  if (settings.local_rho.empty()) return rho;
  rho.reserve(n + (holes ? holes->nearest.size() : 0)); // extended in place below
  for (std::size_t i = 0; i < n; ++i) {
    rho.push_back(frame.to_frame(settings.local_rho[i])); // times a power of 2: exact unless out of range
    if (!(rho.back() > 0 && std::isfinite(rho.back())))
      throw Invalid_input(settings.who + "local_density_bound: the bound of point " + std::to_string(i) + ", " +
                          number(settings.local_rho[i]) + ", is out of the range of doubles once the points are " +
                          "scaled to a unit box: give bounds closer to the points' extent.");
  }
  return holes ? extended_to_hole_points(std::move(rho), *holes) : rho;
}

// The samples (input indices, in progressive order) of the n points of a range, with the outputs
// the settings ask for. With `holes`, the band's bridged holes are filled (`hole_points()`): the
// samples may then be hole points, of indices `n + k` for `holes->position[k]` (scaled frame, as
// it returns them).
template <class ConcurrencyTag, class Kernel, class PointRange, class PointMap>
Sampling_result sample_points(const Scaled_points<PointRange, PointMap, typename Kernel::Point_3>& scaled_points,
                              const Sampling_settings& settings, Hole_points<Kernel>* holes)
{
  typedef typename Kernel::Point_3 Point_3;
  const std::string& who = settings.who;
  const std::size_t n = scaled_points.size();
  const Scaled_frame& frame = scaled_points.frame();
  const auto point_at = [&](std::size_t i) -> Point_3 { // input points, then the holes' points
    return i < n ? scaled_points(i) : holes->position[i - n];
  };
  const auto scaled_map = boost::make_function_property_map<std::size_t, Point_3>(point_at);

  Sampling_result result;
  std::optional<Enhanced_neighborhoods<Kernel> > neighborhoods;
  const bool curved = settings.curvature_strength > 0;
  Band_plan plan = plan_band<ConcurrencyTag, Kernel>(
      n, scaled_map, settings, frame, !settings.offset_radius || settings.wants_borders || holes != nullptr || curved,
      neighborhoods);
  const std::vector<float> curvature = curved ? curvature_speeds(neighborhoods, n, settings) : std::vector<float>();
  const std::vector<float>& speeds = curved ? curvature : settings.weights;
  if (settings.wants_borders) {
    result.border.assign(n, false);
    if (neighborhoods)
      for (std::size_t i = 0; i < n; ++i) result.border[i] = neighborhoods->is_border(i);
  }
  if (holes == nullptr) neighborhoods.reset(); // freed before the band is built
  Group_bands<Kernel> bands;
  build_group_bands<ConcurrencyTag>(bands, n, point_at, plan, frame, settings, speeds);
  // Hole filling: the band built again with the holes' points, each with the smallest ball of
  // the input points (the band's source radius unchanged); the node limit is the input's.
  if (holes != nullptr && neighborhoods) {
    const auto global = [&](std::size_t g, std::size_t j) { return bands.global(g, j); };
    *holes = hole_points<ConcurrencyTag>(bands.bands, global, *neighborhoods, scaled_map, n,
                                         Enhanced_neighborhood_parameters().max_angle_gap);
    neighborhoods.reset();
    if (n + holes->position.size() >= std::size_t((std::numeric_limits<std::uint32_t>::max)()))
      throw Invalid_input(who + std::to_string(n) + " points and " + std::to_string(holes->position.size()) +
                          " filling holes; at most 4294967294 in all are supported: split the input, or keep the holes.");
    if (!holes->position.empty()) {
      std::vector<double>& radii = plan.prm.radii;
      if (!radii.empty()) radii.resize(n + holes->position.size(), *std::min_element(radii.begin(), radii.end()));
      build_group_bands<ConcurrencyTag>(bands, n + holes->position.size(), point_at, plan, frame, settings,
                                        extended_to_hole_points(speeds, *holes));
    }
  }
  const std::vector<double> local_rho = local_rho_in_frame(settings, n, frame, holes);
  const double farthest_distance = farthest_point_sampling(bands, point_at, n, settings, frame, result, local_rho);
  result.band_nodes = bands.nodes;
  bands.bands.clear(); // freed before the check
  if (settings.wants_report) {
    std::vector<Point_3> samples;
    for (std::size_t i : result.indices) samples.push_back(point_at(i));
    typedef Neighbor_graph_density_checker<Kernel> Checker;
    Checker checker(boost::irange<std::size_t>(0, n), scaled_map, Checker::default_k, ConcurrencyTag());
    if (!speeds.empty()) { // the weights the sampling used, curvature included
      // The separation's margin: a point of a band path is within sqrt(3) h of a node (h the
      // grid spacing), a node within the largest ball radius of its nearest point, and a hole's
      // point weighs as an input point at most `hole_reach` from it.
      double hole_reach = 0;
      if (holes != nullptr)
        for (std::size_t k = 0; k < holes->position.size(); ++k)
          hole_reach = (std::max)(hole_reach, std::sqrt(CGAL::to_double(
                                                  CGAL::squared_distance(holes->position[k], point_at(holes->nearest[k])))));
      const double margin = plan.prm.radius + std::sqrt(3.0) * plan.prm.spacing + hole_reach;
      checker.set_point_weights(std::vector<double>(speeds.begin(), speeds.begin() + std::ptrdiff_t(n)), margin);
    }
    if (local_rho.empty())
      result.report = checker(samples, farthest_distance);
    else { // the claim: every local rho times the largest ratio left (as the farthest distance left)
      std::vector<double> point_rho(local_rho.begin(), local_rho.begin() + std::ptrdiff_t(n)), sample_rho;
      for (double& r : point_rho) r *= farthest_distance;
      for (std::size_t i : result.indices) sample_rho.push_back(local_rho[i] * farthest_distance);
      result.report = checker(samples, point_rho, sample_rho);
      result.report.local_rho_scale = farthest_distance;
    }
    to_user_units(result.report, frame);
  }
  return result;
}

} // namespace internal
} // namespace Intrinsic_simplification
} // namespace CGAL

#endif // CGAL_INTRINSIC_SIMPLIFICATION_INTERNAL_SAMPLE_POINTS_H

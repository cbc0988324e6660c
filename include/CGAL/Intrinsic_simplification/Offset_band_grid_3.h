// Copyright (c) 2026 The Intrinsic_simplification developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_INTRINSIC_SIMPLIFICATION_OFFSET_BAND_GRID_3_H
#define CGAL_INTRINSIC_SIMPLIFICATION_OFFSET_BAND_GRID_3_H

#include <CGAL/Intrinsic_simplification/errors.h>
#include <CGAL/Intrinsic_simplification/internal/Distinct_positions.h>
#include <CGAL/Intrinsic_simplification/internal/parallel.h>
#include <CGAL/Intrinsic_simplification/internal/robust_mean.h>

#include <CGAL/assertions.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/property_map.h>
#include <CGAL/tags.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <sstream>
#include <utility>
#include <vector>

namespace CGAL {
namespace Intrinsic_simplification {

/*!
\ingroup PkgIntrinsicSimplificationRef

The axis directions of a Cartesian grid, in the order used by
`FastMarchingDomain::neighbor()`: `2*axis` is the negative, `2*axis+1` the positive direction.
*/
enum Grid_direction { X_MINUS = 0, X_PLUS, Y_MINUS, Y_PLUS, Z_MINUS, Z_PLUS };

/*!
\ingroup PkgIntrinsicSimplificationRef

Construction parameters of `Offset_band_grid_3`.
*/
struct Offset_band_parameters
{
  /// Grid spacing `h` (> 0).
  double spacing = 0;
  /// Offset radius `r` of every ball; ignored when `radii` is not empty. Must be >= `spacing`.
  double radius = 0;
  /// Per-point radii `r_i` (adaptive band, paper section 3.3.3), in input order, each >= `spacing`.
  std::vector<double> radii;
  /// Refuse (with `Band_size_exceeded`) a band estimated to hold more nodes than this.
  std::size_t max_nodes = 100000000;
};

/*!
\ingroup PkgIntrinsicSimplificationRef

\brief The offset band of a point set: the nodes of a Cartesian grid of spacing `h` that lie
within `r_i` of some input point `p_i` (the union of balls of paper section 2.3), stored
sparsely.

Only band nodes are stored: 28 bytes per node (grid key, nearest input point, the four
neighbours along x and y with two flags for the z neighbours, which are the adjacent nodes in
storage order; at most 2^31 - 2 nodes), plus
4 bytes per input point (its home node), and 4 more each for per-point radii or speeds when given. Nodes are numbered `0 .. number_of_nodes()-1`, grouped in grid columns
along z, so that the z neighbours of a node are the nodes stored just before and after it.

Building costs one pass over the cells of every ball, parallel with `Parallel_tag`; it never
allocates a dense bounding-box array.

\cgalModels `FastMarchingDomain`, `FarthestPointSamplingDomain`

\tparam GeomTraits a model of `Kernel`
*/
template <class GeomTraits>
class Offset_band_grid_3
{
public:
  /// \name Types
  /// @{
  typedef GeomTraits Geom_traits;
  typedef typename GeomTraits::FT FT;
  typedef typename GeomTraits::Point_3 Point_3;
  /// Node handle: an index in `[0, number_of_nodes())`.
  typedef std::uint32_t Node;
  /// Integer grid coordinates of a node.
  typedef std::array<std::int64_t, 3> Grid_coordinates;
  /// @}

  /// The value returned by `neighbor()` at the band boundary.
  static constexpr Node null_node() { return Node(0x7FFFFFFFu); } // no node has this index (the build refuses 2^31 - 1 nodes)

private:
  // Storage key: (x / B, y / B, x % B, y % B, z) packed so that integer order is storage order.
  // Columns (fixed x, y) are contiguous and sorted by z; B is the build block size.
  typedef std::uint64_t Key;
  // Per node, the x and y neighbours in 31 bits each; the top bits of the X_MINUS and X_PLUS
  // entries say whether the z neighbours (the previous and next nodes in storage) exist, so that a
  // neighbour query reads one 16-byte record.
  typedef std::array<std::uint32_t, 4> Linked_node;
  static constexpr std::uint32_t z_flag = 0x80000000u, index_mask = 0x7FFFFFFFu;
  static_assert(null_node() == index_mask, "a missing link decodes to null_node()");
  // A missing link holds index_mask, which is null_node(): decoding is one mask.
  static Node unlink(std::uint32_t link) { return Node(link & index_mask); }
  static constexpr int coordinate_bits = 21;

public:
  /// The most grid cells along an axis: the points' extent plus twice the largest radius, in grid
  /// spacings, must stay below it.
  static constexpr std::int64_t max_cells_per_axis = (std::int64_t(1) << coordinate_bits) - 2;

  /// \name Creation
  /// @{

  /*!
  Builds the band of the points of `points` (accessed through `point_map`) with the
  spacing and radii of `parameters`.

  \throws Invalid_input on an empty or too large point set, a non-finite coordinate,
          a non-positive or non-finite spacing or radius, a radius smaller than the spacing or
          larger than 64 spacings, or more than 2^21 - 2 grid cells along an axis.
  \throws Band_size_exceeded when the band is estimated to exceed `parameters.max_nodes`.
  */
  template <class ConcurrencyTag = CGAL::Sequential_tag, class PointRange,
            class PointMap = CGAL::Identity_property_map<const Point_3> >
  Offset_band_grid_3(const PointRange& points, const Offset_band_parameters& parameters,
                     PointMap point_map = PointMap(), ConcurrencyTag = ConcurrencyTag())
  {
    build<ConcurrencyTag>(points, parameters, point_map);
  }
  /// @}

  /// \name Size and geometry
  /// @{
  std::size_t number_of_nodes() const { return keys_.size(); }
  std::size_t number_of_input_points() const { return home_node_.size(); }
  FT spacing() const { return h_; }
  /// Largest ball radius.
  FT max_radius() const { return r_max_; }
  /*!
  Radius of the ball around a source within which distances are exact at initialisation: the
  smallest ball radius, since every node within `r_i` of `p_i` sees `p_i` along a segment inside the band.
  */
  FT source_radius() const { return r_min_; }
  /// Radius of the ball of input point `i`.
  FT radius(std::size_t i) const { return radii_.empty() ? r_max_ : FT(radii_[i]); }

  Grid_coordinates grid_coordinates(Node n) const { return decode(keys_[n]); }

  /// Position of node `n` in space.
  Point_3 position(Node n) const
  {
    const Grid_coordinates g = grid_coordinates(n);
    return Point_3(origin_[0] + h_ * double(g[0]), origin_[1] + h_ * double(g[1]),
                   origin_[2] + h_ * double(g[2]));
  }

  /// Index (in input order) of the input point nearest to `n` among those whose ball contains `n`.
  std::size_t nearest_point(Node n) const { return nearest_[n]; }

  /// The band node nearest to input point `i` (it always exists: every radius is >= `spacing()`).
  Node home_node(std::size_t i) const { return home_node_[i]; }
  /// @}

  /// \name Topology
  /// @{

  /// Neighbour of `n` along `direction` (a `Grid_direction`), or `null_node()` outside the band.
  Node neighbor(Node n, int direction) const
  {
    const Linked_node& l = links_[n];
    switch (direction) {
    case Z_MINUS: return (l[X_MINUS] & z_flag) ? n - 1 : null_node();
    case Z_PLUS: return (l[X_PLUS] & z_flag) ? n + 1 : null_node();
    default: return unlink(l[direction]);
    }
  }

  /// The six neighbours of `n`, in `Grid_direction` order (`null_node()` outside the band).
  void neighbors(Node n, Node out[6]) const
  {
    const Linked_node& l = links_[n];
    out[X_MINUS] = unlink(l[X_MINUS]);
    out[X_PLUS] = unlink(l[X_PLUS]);
    out[Y_MINUS] = unlink(l[Y_MINUS]);
    out[Y_PLUS] = unlink(l[Y_PLUS]);
    out[Z_MINUS] = (l[X_MINUS] & z_flag) ? n - 1 : null_node();
    out[Z_PLUS] = (l[X_PLUS] & z_flag) ? n + 1 : null_node();
  }


  /// Whether some axis neighbour of `n` is outside the band.
  bool is_on_boundary(Node n) const
  {
    for (int d = 0; d < 6; ++d)
      if (neighbor(n, d) == null_node()) return true;
    return false;
  }

  /// The node at grid coordinates `g`, or `null_node()` when it is not in the band. O(log n).
  Node locate(const Grid_coordinates& g) const
  {
    for (int a = 0; a < 3; ++a)
      if (g[a] < 0 || g[a] > max_cells_per_axis) return null_node();
    return locate_key(encode(g[0], g[1], g[2]));
  }

  /*!
  Writes a pair `(node, distance)` for every band node within distance `radius` of `p`,
  `distance` being the exact Euclidean distance. Used to initialise a front at `p`.
  */
  template <class OutputIterator>
  OutputIterator nodes_around(const Point_3& p, FT radius, OutputIterator out) const
  {
    const double g[3] = {(CGAL::to_double(p.x()) - origin_[0]) / h_,
                         (CGAL::to_double(p.y()) - origin_[1]) / h_,
                         (CGAL::to_double(p.z()) - origin_[2]) / h_};
    const double rg = CGAL::to_double(radius) / h_;
    std::int64_t lo[3], hi[3];
    for (int a = 0; a < 3; ++a) {
      lo[a] = (std::max)(std::int64_t(0), std::int64_t(std::ceil(g[a] - rg)));
      hi[a] = (std::min)(max_cells_per_axis, std::int64_t(std::floor(g[a] + rg)));
    }
    for (std::int64_t x = lo[0]; x <= hi[0]; ++x)
      for (std::int64_t y = lo[1]; y <= hi[1]; ++y) {
        if (lo[2] > hi[2]) continue;
        // One binary search per column, then walk up the column.
        const Key first = encode(x, y, lo[2]), last = encode(x, y, hi[2]);
        for (auto it = std::lower_bound(keys_.begin(), keys_.end(), first);
             it != keys_.end() && *it <= last; ++it) {
          const Grid_coordinates c = decode(*it);
          const double dx = double(c[0]) - g[0], dy = double(c[1]) - g[1], dz = double(c[2]) - g[2];
          const double d2 = dx * dx + dy * dy + dz * dz;
          if (d2 <= rg * rg) *out++ = std::make_pair(Node(it - keys_.begin()), FT(std::sqrt(d2) * h_));
        }
      }
    return out;
  }

  /*!
  Writes the corners of the grid cell containing `p` that are band nodes, as pairs
  `(node, trilinear weight)`, the weights renormalised over the corners present. A function
  sampled at nodes is interpolated at `p` as the weighted sum. Returns the number of corners written.
  */
  template <class OutputIterator>
  int interpolation_weights(const Point_3& p, OutputIterator out) const
  {
    const double g[3] = {(CGAL::to_double(p.x()) - origin_[0]) / h_,
                         (CGAL::to_double(p.y()) - origin_[1]) / h_,
                         (CGAL::to_double(p.z()) - origin_[2]) / h_};
    std::int64_t c[3];
    double f[3];
    for (int a = 0; a < 3; ++a) { c[a] = std::int64_t(std::floor(g[a])); f[a] = g[a] - double(c[a]); }
    std::pair<Node, double> corners[8];
    int found = 0;
    double total = 0;
    for (int k = 0; k < 8; ++k) {
      const int dx = k & 1, dy = (k >> 1) & 1, dz = (k >> 2) & 1;
      const Node nd = locate({c[0] + dx, c[1] + dy, c[2] + dz});
      if (nd == null_node()) continue;
      const double w = (dx ? f[0] : 1 - f[0]) * (dy ? f[1] : 1 - f[1]) * (dz ? f[2] : 1 - f[2]);
      corners[found++] = {nd, w};
      total += w;
    }
    for (int k = 0; k < found; ++k)
      *out++ = std::make_pair(corners[k].first, total > 0 ? corners[k].second / total : 1.0 / found);
    return found;
  }
  /// @}

  /// \name Speed
  /// @{

  /*!
  Sets the propagation speed `F` (the right-hand side of `|grad T| = F`) per input point:
  a node gets the speed of its nearest input point. `F = 1` everywhere (the default) gives
  geodesic distances; larger `F` slows the front down. An empty vector restores `F = 1`.
  \throws Invalid_input when the size is not the number of input points or a value is not finite and > 0.
  */
  void set_point_speeds(std::vector<float> speeds)
  {
    if (!speeds.empty() && speeds.size() != number_of_input_points())
      throw Invalid_input("Offset_band_grid_3::set_point_speeds(): got " + std::to_string(speeds.size()) +
                          " speeds for " + std::to_string(number_of_input_points()) +
                          " input points; give one speed per input point.");
    for (std::size_t i = 0; i < speeds.size(); ++i)
      if (!(speeds[i] > 0) || !std::isfinite(speeds[i]))
        throw Invalid_input("Offset_band_grid_3::set_point_speeds(): speed of point " + std::to_string(i) +
                            " is " + std::to_string(speeds[i]) + "; speeds must be finite and > 0.");
    point_speed_ = std::move(speeds);
  }

  /// Speed `F` at node `n`.
  FT speed(Node n) const { return point_speed_.empty() ? FT(1) : FT(point_speed_[nearest_[n]]); }
  /// Whether a speed other than the uniform `F = 1` is set.
  bool has_uniform_speed() const { return point_speed_.empty(); }
  /// @}

  /// Bytes held by the band (all its arrays, capacity included).
  std::size_t memory_bytes() const
  {
    return keys_.capacity() * sizeof(Key) + nearest_.capacity() * sizeof(std::uint32_t) +
           links_.capacity() * sizeof(Linked_node) +
           home_node_.capacity() * sizeof(Node) + radii_.capacity() * sizeof(float) +
           point_speed_.capacity() * sizeof(float);
  }

  /*!
  A quick estimate (a heuristic, not a bound) of the node count of the band of `n` points with spacing `h` and
  radii `r_i`, computed without allocating per-node memory: the number of cells of size
  `r_max` occupied by points, times the band volume `2 r_max^3` per occupied cell, capped by
  the total volume of the balls. Measured at 0.9 to 1.55 times the actual count on a sphere, a
  plane, the armadillo and the building scan, for `r / h` from 2 to 8 (the build refuses on the
  exact count too, before allocating the node arrays). With `CGAL::Parallel_tag` the sort of the
  occupied cells runs in parallel.
  */
  template <class PointRange, class PointMap, class ConcurrencyTag = CGAL::Sequential_tag>
  static double estimate_number_of_nodes(const PointRange& points, const Offset_band_parameters& prm,
                                         PointMap point_map, ConcurrencyTag = ConcurrencyTag())
  {
    const double h = prm.spacing;
    double r_max = prm.radius, ball_cells = 0;
    const std::size_t n = std::size_t(std::distance(points.begin(), points.end()));
    const double pi = 3.14159265358979323846;
    if (prm.radii.empty())
      ball_cells = double(n) * 4.0 / 3.0 * pi * std::pow(prm.radius / h + 0.87, 3);
    else {
      r_max = 0;
      for (double r : prm.radii) {
        r_max = (std::max)(r_max, r);
        ball_cells += 4.0 / 3.0 * pi * std::pow(r / h + 0.87, 3);
      }
    }
    // Occupied cells of side r_max, counted by sorting their keys: 21 bits per axis from the
    // smallest cell (a wider extent has more cells per axis than a band supports anyway).
    auto cell_of = [&](const auto& item) {
      const auto& p = get(point_map, item);
      const double c[3] = {CGAL::to_double(p.x()) / r_max, CGAL::to_double(p.y()) / r_max, CGAL::to_double(p.z()) / r_max};
      std::array<std::int64_t, 3> cell;
      for (int a = 0; a < 3; ++a) // clamped: non-finite or huge inputs (refused by the build) stay defined
        cell[a] = std::int64_t((std::max)(-4e18, (std::min)(4e18, std::isfinite(c[a]) ? std::floor(c[a]) : 0.0)));
      return cell;
    };
    std::array<std::int64_t, 3> lo, hi;
    lo.fill((std::numeric_limits<std::int64_t>::max)());
    hi.fill((std::numeric_limits<std::int64_t>::min)());
    for (const auto& item : points) {
      const std::array<std::int64_t, 3> cell = cell_of(item);
      for (int a = 0; a < 3; ++a) { lo[a] = (std::min)(lo[a], cell[a]); hi[a] = (std::max)(hi[a], cell[a]); }
    }
    bool packed = true;
    for (int a = 0; a < 3; ++a) packed = packed && n > 0 && double(hi[a]) - double(lo[a]) < double(1 << 21);
    double occupied = 0;
    if (packed) {
      std::vector<std::uint64_t> keys;
      keys.reserve(n);
      for (const auto& item : points) {
        const std::array<std::int64_t, 3> cell = cell_of(item);
        keys.push_back((std::uint64_t(cell[0] - lo[0]) << 42) | (std::uint64_t(cell[1] - lo[1]) << 21) | std::uint64_t(cell[2] - lo[2]));
      }
      internal::sort<ConcurrencyTag>(keys.begin(), keys.end(), std::less<std::uint64_t>());
      occupied = double(std::unique(keys.begin(), keys.end()) - keys.begin());
    } else {
      std::vector<std::array<std::int64_t, 3> > cells;
      cells.reserve(n);
      for (const auto& item : points) cells.push_back(cell_of(item));
      internal::sort<ConcurrencyTag>(cells.begin(), cells.end(), std::less<std::array<std::int64_t, 3> >());
      occupied = double(std::unique(cells.begin(), cells.end()) - cells.begin());
    }
    return (std::min)(ball_cells, occupied * 2.0 * std::pow(r_max / h, 3));
  }

private:
  // The node of storage key k, or null_node(). O(log n).
  Node locate_key(Key k) const
  {
    auto it = std::lower_bound(keys_.begin(), keys_.end(), k);
    return (it != keys_.end() && *it == k) ? Node(it - keys_.begin()) : null_node();
  }

  Key encode(std::int64_t x, std::int64_t y, std::int64_t z) const
  {
    const Key bx = Key(x) >> block_shift_, by = Key(y) >> block_shift_;
    const Key lx = Key(x) & block_mask_, ly = Key(y) & block_mask_;
    const int s = block_shift_;
    return (((((bx << (coordinate_bits - s)) | by) << s | lx) << s | ly) << coordinate_bits) | Key(z);
  }

  Grid_coordinates decode(Key k) const
  {
    const int s = block_shift_;
    const Key z = k & ((Key(1) << coordinate_bits) - 1);
    k >>= coordinate_bits;
    const Key ly = k & block_mask_;
    k >>= s;
    const Key lx = k & block_mask_;
    k >>= s;
    const Key by = k & ((Key(1) << (coordinate_bits - s)) - 1);
    const Key bx = k >> (coordinate_bits - s);
    return {std::int64_t((bx << s) | lx), std::int64_t((by << s) | ly), std::int64_t(z)};
  }

  template <class PointRange, class PointMap>
  void validate(const PointRange& points, const Offset_band_parameters& prm, PointMap point_map,
                std::size_t n) const
  {
    if (n == 0)
      throw Invalid_input("Offset_band_grid_3: the point set is empty; give at least one point.");
    if (n >= std::size_t((std::numeric_limits<std::uint32_t>::max)()))
      throw Invalid_input("Offset_band_grid_3: " + std::to_string(n) +
                          " points; at most 4294967294 points are supported.");
    if (!(prm.spacing > 0) || !std::isfinite(prm.spacing))
      throw Invalid_input("Offset_band_grid_3: grid spacing is " + std::to_string(prm.spacing) +
                          "; it must be finite and > 0.");
    // Arrival times are floats in the points' unit: a grid of 2^21 spacings of at most 1e30 keeps
    // them far from overflow (3.4e38), spacings of at least 1e-30 far from underflow.
    if (!(prm.spacing >= 1e-30 && prm.spacing <= 1e30)) {
      std::ostringstream o;
      o << "Offset_band_grid_3: grid spacing is " << prm.spacing
        << ", outside [1e-30, 1e30], where arrival times (float) keep their precision; scale the points"
           " first (intrinsic_simplify_point_set() does).";
      throw Invalid_input(o.str());
    }
    if (!prm.radii.empty() && prm.radii.size() != n)
      throw Invalid_input("Offset_band_grid_3: got " + std::to_string(prm.radii.size()) + " radii for " +
                          std::to_string(n) + " points; give one radius per point, or none.");
    auto check_radius = [&](double r, const std::string& which) {
      if (!std::isfinite(r) || !(r >= prm.spacing))
        throw Invalid_input("Offset_band_grid_3: offset radius " + which + " is " + std::to_string(r) +
                            " with grid spacing " + std::to_string(prm.spacing) +
                            "; a radius must be finite and at least the spacing, so that every point has"
                            " band nodes around it. Decrease the spacing or increase the radius.");
      if (r > 64 * prm.spacing)
        throw Invalid_input("Offset_band_grid_3: offset radius " + which + " is " + std::to_string(r) +
                            ", more than 64 grid spacings (" + std::to_string(prm.spacing) +
                            "); increase the spacing or decrease the radius.");
    };
    if (prm.radii.empty())
      check_radius(prm.radius, "");
    else
      for (std::size_t i = 0; i < n; ++i) check_radius(prm.radii[i], "of point " + std::to_string(i));
    std::size_t i = 0;
    for (const auto& item : points) {
      const auto& p = get(point_map, item);
      if (!std::isfinite(CGAL::to_double(p.x())) || !std::isfinite(CGAL::to_double(p.y())) ||
          !std::isfinite(CGAL::to_double(p.z())))
        throw Invalid_input("Offset_band_grid_3: point " + std::to_string(i) +
                            " has a non-finite coordinate; remove or repair it first.");
      ++i;
    }
  }

  template <class ConcurrencyTag, class PointRange, class PointMap>
  void build(const PointRange& points, const Offset_band_parameters& prm, PointMap point_map);

  // floor and ceil of grid coordinates, which are positive (all balls lie at least one spacing
  // inside the grid): a truncation, where std::floor may be a libm call in the hot loop.
  static std::int64_t floor_positive(double x) { return std::int64_t(x); }
  static std::int64_t ceil_positive(double x)
  {
    const std::int64_t i = std::int64_t(x);
    return i + (double(i) < x);
  }

  // Grid-unit point with its radius, the input of the block pass.
  struct Grid_point { double x, y, z; float r; std::uint32_t index; };

  double origin_[3] = {0, 0, 0};
  double h_ = 1;
  double r_max_ = 1;
  double r_min_ = 1;
  int block_shift_ = 4;
  Key block_mask_ = 15;
  // Per node; resize() leaves them unwritten (the build writes every element, in parallel).
  template <class T> using Node_array = std::vector<T, internal::Default_init_allocator<T> >;
  Node_array<Key> keys_;                    // sorted storage keys
  Node_array<std::uint32_t> nearest_;       // nearest input point per node
  Node_array<Linked_node> links_;           // X_MINUS, X_PLUS, Y_MINUS, Y_PLUS, with the z flags
  std::vector<Node> home_node_;  // per input point
  std::vector<float> radii_;                // per input point, empty when uniform
  std::vector<float> point_speed_;          // per input point, empty when uniform
};

template <class GeomTraits>
template <class ConcurrencyTag, class PointRange, class PointMap>
void Offset_band_grid_3<GeomTraits>::build(const PointRange& points, const Offset_band_parameters& prm,
                                           PointMap point_map)
{
  const std::size_t n = std::size_t(std::distance(points.begin(), points.end()));
  validate(points, prm, point_map, n);
  h_ = prm.spacing;
  r_max_ = prm.radii.empty() ? prm.radius : *std::max_element(prm.radii.begin(), prm.radii.end());
  r_min_ = prm.radii.empty() ? prm.radius : *std::min_element(prm.radii.begin(), prm.radii.end());

  const double estimate = estimate_number_of_nodes(points, prm, point_map, ConcurrencyTag());
  auto refuse = [&](double nodes, const char* what) {
    std::ostringstream msg;
    msg << "Offset_band_grid_3: the offset band " << what << ' ' << std::size_t(nodes) << " nodes (about "
        << std::size_t(nodes * 48 / (1 << 20)) << " MiB with the solver state) for " << n
        << " points with grid spacing " << h_ << " and offset radius " << r_max_ << "; the limit is "
        << prm.max_nodes << " nodes. Increase the spacing, decrease the radius, or raise the limit"
        << " (Offset_band_parameters::max_nodes, or the named parameter max_band_nodes).";
    throw Band_size_exceeded(msg.str(), std::size_t(nodes), prm.max_nodes);
  };
  if (estimate > double(prm.max_nodes)) refuse(estimate, "is estimated at");

  // Block size: the smallest power of two >= max(16, r_max / h), so a ball spans at most 3 blocks per axis.
  block_shift_ = 4;
  while (double(1 << block_shift_) < r_max_ / h_) ++block_shift_;
  const std::int64_t B = std::int64_t(1) << block_shift_;
  block_mask_ = Key(B - 1);

  // Grid-unit coordinates, with a margin of one spacing beyond the largest ball.
  double lo[3] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                  std::numeric_limits<double>::infinity()};
  double hi[3] = {-lo[0], -lo[0], -lo[0]};
  std::vector<Grid_point> gp;
  gp.reserve(n);
  for (const auto& item : points) {
    const auto& p = get(point_map, item);
    const double c[3] = {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
    for (int a = 0; a < 3; ++a) { lo[a] = (std::min)(lo[a], c[a]); hi[a] = (std::max)(hi[a], c[a]); }
    gp.push_back({c[0], c[1], c[2], 0.f, std::uint32_t(gp.size())});
  }
  for (int a = 0; a < 3; ++a) {
    origin_[a] = lo[a] - r_max_ - h_;
    const double cells = (hi[a] - origin_[a] + r_max_ + h_) / h_;
    if (cells > double(max_cells_per_axis))
      throw Invalid_input("Offset_band_grid_3: the grid would have " + std::to_string(std::size_t(cells)) +
                          " cells along axis " + std::to_string(a) + " (extent " + std::to_string(hi[a] - lo[a]) +
                          ", spacing " + std::to_string(h_) + "); at most " + std::to_string(max_cells_per_axis) +
                          " are supported. Increase the spacing.");
  }
  if (!prm.radii.empty()) radii_.assign(prm.radii.begin(), prm.radii.end());
  for (std::size_t i = 0; i < n; ++i) {
    gp[i].x = (gp[i].x - origin_[0]) / h_;
    gp[i].y = (gp[i].y - origin_[1]) / h_;
    gp[i].z = (gp[i].z - origin_[2]) / h_;
    gp[i].r = float((prm.radii.empty() ? prm.radius : prm.radii[i]) / h_);
  }

  // 1. Bucket the points by home block (the block containing them).
  auto block_of = [&](double c) { return std::int64_t(c) >> block_shift_; };
  auto block_key = [](std::int64_t bx, std::int64_t by, std::int64_t bz) {
    return (Key(bx) << 42) | (Key(by) << 21) | Key(bz);
  };
  std::vector<std::pair<Key, std::uint32_t> > by_block(n);
  internal::for_each_index<ConcurrencyTag>(n, [&](std::size_t i) {
    by_block[i] = {block_key(block_of(gp[i].x), block_of(gp[i].y), block_of(gp[i].z)), std::uint32_t(i)};
  });
  internal::sort<ConcurrencyTag>(by_block.begin(), by_block.end(),
                                 [](const auto& a, const auto& b) { return a < b; });
  std::vector<Key> home_blocks;             // sorted unique
  std::vector<std::size_t> home_begin;      // range of each home block in by_block
  for (std::size_t i = 0; i < n; ++i)
    if (i == 0 || by_block[i].first != by_block[i - 1].first) {
      home_blocks.push_back(by_block[i].first);
      home_begin.push_back(i);
    }
  home_begin.push_back(n);
  // The points in home-block order, so that the block pass reads them sequentially.
  {
    std::vector<Grid_point> sorted(n);
    internal::for_each_index<ConcurrencyTag>(n, [&](std::size_t i) { sorted[i] = gp[by_block[i].second]; });
    gp.swap(sorted);
  }
  decltype(by_block)().swap(by_block); // peak memory: free what is done with

  // 2. Candidate blocks: every block touched by a ball (a ball spans at most the 27 blocks around its home).
  std::vector<Key> blocks;
  for (std::size_t b = 0; b < home_blocks.size(); ++b) {
    std::int64_t blo[3] = {std::numeric_limits<std::int64_t>::max(), std::numeric_limits<std::int64_t>::max(),
                           std::numeric_limits<std::int64_t>::max()};
    std::int64_t bhi[3] = {-1, -1, -1};
    for (std::size_t i = home_begin[b]; i < home_begin[b + 1]; ++i) {
      const Grid_point& q = gp[i];
      const double c[3] = {q.x, q.y, q.z};
      for (int a = 0; a < 3; ++a) {
        blo[a] = (std::min)(blo[a], block_of(std::ceil(c[a] - q.r)));
        bhi[a] = (std::max)(bhi[a], block_of(std::floor(c[a] + q.r)));
      }
    }
    for (std::int64_t bx = blo[0]; bx <= bhi[0]; ++bx)
      for (std::int64_t by = blo[1]; by <= bhi[1]; ++by)
        for (std::int64_t bz = blo[2]; bz <= bhi[2]; ++bz) blocks.push_back(block_key(bx, by, bz));
  }
  std::sort(blocks.begin(), blocks.end());
  blocks.erase(std::unique(blocks.begin(), blocks.end()), blocks.end());

  // Block columns (fixed bx, by): the unit of work, since a grid column never leaves its block column.
  std::vector<std::size_t> column_begin;
  for (std::size_t i = 0; i < blocks.size(); ++i)
    if (i == 0 || (blocks[i] >> 21) != (blocks[i - 1] >> 21)) column_begin.push_back(i);
  column_begin.push_back(blocks.size());
  const std::size_t n_block_columns = column_begin.size() - 1;

  // 3. Per block column: nearest point per cell over the balls reaching it, then the band nodes
  //    in storage order (lx, ly, z).
  struct Node_record { Key key; std::uint32_t nearest; };
  std::vector<std::vector<Node_record> > results(n_block_columns);
  std::atomic<std::size_t> total_nodes(0);
  std::atomic<bool> too_many(false);
  const std::size_t cells_per_block = std::size_t(B * B * B);
  struct Column_scratch { std::vector<float> best; std::vector<std::uint32_t> nearest; };
  {
  internal::Per_thread<Column_scratch> column_scratch; // freed after this step
  internal::for_each_index<ConcurrencyTag>(n_block_columns, [&](std::size_t c) {
    if (too_many) return;
    const std::size_t first = column_begin[c], count = column_begin[c + 1] - first;
    // Per-thread scratch, reused from column to column (a fresh allocation each time costs page faults).
    Column_scratch& scratch = column_scratch.local();
    std::vector<float>& best = scratch.best;
    std::vector<std::uint32_t>& nearest = scratch.nearest;
    best.assign(count * cells_per_block, std::numeric_limits<float>::infinity());
    nearest.resize(count * cells_per_block);
    for (std::size_t k = 0; k < count; ++k) {
      const Key bk = blocks[first + k];
      const std::int64_t bx = std::int64_t(bk >> 42), by = std::int64_t((bk >> 21) & 0x1FFFFF),
                         bz = std::int64_t(bk & 0x1FFFFF);
      const std::int64_t x0 = bx * B, y0 = by * B, z0 = bz * B;
      float* best_k = best.data() + k * cells_per_block;
      std::uint32_t* nearest_k = nearest.data() + k * cells_per_block;
      for (std::int64_t ix = bx - 1; ix <= bx + 1; ++ix)
        for (std::int64_t iy = by - 1; iy <= by + 1; ++iy)
          for (std::int64_t iz = bz - 1; iz <= bz + 1; ++iz) {
            if (ix < 0 || iy < 0 || iz < 0) continue;
            auto hb = std::lower_bound(home_blocks.begin(), home_blocks.end(), block_key(ix, iy, iz));
            if (hb == home_blocks.end() || *hb != block_key(ix, iy, iz)) continue;
            const std::size_t hbi = std::size_t(hb - home_blocks.begin());
            for (std::size_t j = home_begin[hbi]; j < home_begin[hbi + 1]; ++j) {
              const Grid_point& q = gp[j];
              const std::uint32_t pi = q.index;
              // Most points of the 27 home blocks around do not reach this block: reject on the bounding box.
              if (q.x + q.r < double(x0) || q.x - q.r > double(x0 + B - 1) || q.y + q.r < double(y0) ||
                  q.y - q.r > double(y0 + B - 1) || q.z + q.r < double(z0) || q.z - q.r > double(z0 + B - 1))
                continue;
              const double r2 = double(q.r) * double(q.r);
              const std::int64_t xa = (std::max)(x0, ceil_positive(q.x - q.r));
              const std::int64_t xb = (std::min)(x0 + B - 1, floor_positive(q.x + q.r));
              for (std::int64_t x = xa; x <= xb; ++x) {
                const double dx = double(x) - q.x, rx2 = r2 - dx * dx;
                if (rx2 < 0) continue;
                const double ry = std::sqrt(rx2);
                const std::int64_t ya = (std::max)(y0, ceil_positive(q.y - ry));
                const std::int64_t yb = (std::min)(y0 + B - 1, floor_positive(q.y + ry));
                for (std::int64_t y = ya; y <= yb; ++y) {
                  const double dy = double(y) - q.y, ry2 = rx2 - dy * dy;
                  if (ry2 < 0) continue;
                  const double rz = std::sqrt(ry2);
                  const std::int64_t za = (std::max)(z0, ceil_positive(q.z - rz));
                  const std::int64_t zb = (std::min)(z0 + B - 1, floor_positive(q.z + rz));
                  // The column's cells za..zb in block coordinates, in float: small numbers there,
                  // and a loop the compiler vectorises (selects, no branch). The nearest point is
                  // thus the nearest up to float rounding of squared distances in grid units.
                  const std::size_t row = std::size_t(((x - x0) * B + (y - y0)) * B);
                  float* best_row = best_k + row;
                  std::uint32_t* nearest_row = nearest_k + row;
                  const float fz = float(q.z - double(z0)), dxy2 = float(dx * dx + dy * dy);
                  for (int z = int(za - z0); z <= int(zb - z0); ++z) {
                    const float dz = float(z) - fz;
                    const float d2 = dxy2 + dz * dz, old = best_row[z];
                    const std::uint32_t closer = 0u - std::uint32_t(d2 < old);
                    best_row[z] = d2 < old ? d2 : old;
                    nearest_row[z] = (pi & closer) | (nearest_row[z] & ~closer);
                  }
                }
              }
            }
          }
    }
    std::vector<Node_record>& out = results[c];
    const Key bk0 = blocks[first];
    const std::int64_t bx = std::int64_t(bk0 >> 42), by = std::int64_t((bk0 >> 21) & 0x1FFFFF);
    for (std::int64_t lx = 0; lx < B; ++lx)
      for (std::int64_t ly = 0; ly < B; ++ly)
        for (std::size_t k = 0; k < count; ++k) {
          const std::int64_t z0 = std::int64_t(blocks[first + k] & 0x1FFFFF) * B;
          const std::size_t row = k * cells_per_block + std::size_t((lx * B + ly) * B);
          for (std::int64_t lz = 0; lz < B; ++lz)
            if (best[row + std::size_t(lz)] != std::numeric_limits<float>::infinity())
              out.push_back({encode(bx * B + lx, by * B + ly, z0 + lz), nearest[row + std::size_t(lz)]});
        }
    out.shrink_to_fit();
    if ((total_nodes += out.size()) > prm.max_nodes) too_many = true;
  });
  }
  // The key of every point's nearest grid node, for step 6; the points themselves are done with.
  std::vector<std::pair<Key, std::uint32_t> > home_keys(n);
  internal::for_each_index<ConcurrencyTag>(n, [&](std::size_t j) {
    const Grid_point& q = gp[j];
    home_keys[j] = {encode(std::int64_t(std::llround(q.x)), std::int64_t(std::llround(q.y)),
                           std::int64_t(std::llround(q.z))), q.index};
  });
  decltype(gp)().swap(gp);
  if (too_many || total_nodes > prm.max_nodes) refuse(double(total_nodes), "has more than");
  if (total_nodes >= std::size_t(index_mask))
    refuse(double(total_nodes), "has more nodes than a 31-bit index holds:");

  // 4. Concatenate (block columns are in storage order already); the arrays are written once, in
  //    parallel (their resize() does not initialise).
  std::vector<std::size_t> offset(n_block_columns + 1, 0);
  for (std::size_t c = 0; c < n_block_columns; ++c) offset[c + 1] = offset[c] + results[c].size();
  keys_.resize(offset.back());
  nearest_.resize(offset.back());
  internal::for_each_index<ConcurrencyTag>(n_block_columns, [&](std::size_t c) {
    for (std::size_t i = 0; i < results[c].size(); ++i) {
      keys_[offset[c] + i] = results[c][i].key;
      nearest_[offset[c] + i] = results[c][i].nearest;
    }
    std::vector<Node_record>().swap(results[c]);
  });
  results.clear();

  // 5. Links. First no x or y neighbour, and the z flags: consecutive keys in storage are z neighbours.
  const std::size_t n_nodes = keys_.size();
  links_.resize(n_nodes);
  internal::for_each_index<ConcurrencyTag>(n_nodes, [&](std::size_t i) {
    const bool z_minus = i > 0 && keys_[i - 1] + 1 == keys_[i];
    const bool z_plus = i + 1 < n_nodes && keys_[i + 1] == keys_[i] + 1;
    links_[i] = {index_mask | (z_minus ? z_flag : 0u), index_mask | (z_plus ? z_flag : 0u), index_mask, index_mask};
  });
  // Then x and y, column against column: a grid column is a run of keys that share everything
  // above the z bits; its +x and +y columns come later in storage, mostly a few columns later
  // (a block row later across a block boundary): found by a galloping search, then merged by z.
  std::vector<Node> column_start;
  std::vector<Key> column_code;
  for (std::size_t i = 0; i < n_nodes; ++i)
    if (i == 0 || (keys_[i] >> coordinate_bits) != (keys_[i - 1] >> coordinate_bits)) {
      column_start.push_back(Node(i));
      column_code.push_back(keys_[i] >> coordinate_bits);
    }
  const std::size_t n_columns = column_start.size();
  column_start.push_back(Node(n_nodes));
  auto find_column = [&](std::size_t from, Key code) { // the first column >= from with a code >= code
    std::size_t lo = from, hi = from, step = 1;
    while (hi < n_columns && column_code[hi] < code) { lo = hi + 1; hi += step; step *= 2; }
    hi = (std::min)(hi, n_columns);
    return std::size_t(std::lower_bound(column_code.begin() + std::ptrdiff_t(lo), column_code.begin() + std::ptrdiff_t(hi), code) -
                       column_code.begin());
  };
  internal::for_each_index<ConcurrencyTag>(n_columns, [&](std::size_t c) {
    const std::size_t begin = column_start[c], end = column_start[c + 1];
    const Grid_coordinates g = decode(keys_[begin]);
    const int plus_dir[2] = {X_PLUS, Y_PLUS};
    for (int axis = 0; axis < 2; ++axis) {
      const std::int64_t nx = g[0] + (axis == 0), ny = g[1] + (axis == 1);
      if (nx > max_cells_per_axis || ny > max_cells_per_axis) continue;
      const Key code = encode(nx, ny, 0) >> coordinate_bits;
      const std::size_t other = find_column(c + 1, code);
      if (other == n_columns || column_code[other] != code) continue;
      std::size_t i = begin, j = column_start[other];
      const std::size_t j_end = column_start[other + 1];
      const Key z_mask = (Key(1) << coordinate_bits) - 1;
      while (i < end && j < j_end) {
        const Key zi = keys_[i] & z_mask, zj = keys_[j] & z_mask;
        if (zi < zj) ++i;
        else if (zj < zi) ++j;
        else { // the z flags share the X words: keep them
          std::uint32_t& plus = links_[i][plus_dir[axis]];
          std::uint32_t& minus = links_[j][plus_dir[axis] - 1];
          plus = (plus & z_flag) | std::uint32_t(j);
          minus = (minus & z_flag) | std::uint32_t(i);
          ++i; ++j;
        }
      }
    }
  });

  // 6. Home node of every point: the grid node nearest to it (within h*sqrt(3)/2 <= r_i, so in the
  //    band), by merging the sorted home keys with the node keys, in chunks.
  internal::sort<ConcurrencyTag>(home_keys.begin(), home_keys.end(), [](const auto& a, const auto& b) { return a < b; });
  home_node_.resize(n);
  const std::size_t chunk = 4096;
  internal::for_each_index<ConcurrencyTag>((n + chunk - 1) / chunk, [&](std::size_t b) {
    auto it = std::lower_bound(keys_.begin(), keys_.end(), home_keys[b * chunk].first);
    for (std::size_t j = b * chunk; j < (std::min)(n, (b + 1) * chunk); ++j) {
      while (it != keys_.end() && *it < home_keys[j].first) ++it;
      CGAL_assertion(it != keys_.end() && *it == home_keys[j].first);
      home_node_[home_keys[j].second] = Node(it - keys_.begin());
    }
  });
  decltype(home_keys)().swap(home_keys);
  internal::release_free_memory();
}

namespace internal {

// The spacing of each query point `distinct[q * stride]` (q < `queries`): the average distance
// from it to its 7 nearest points (itself, at distance 0, and 6 neighbours, as CGAL's
// compute_average_spacing()), by a kd-tree over every point.
template <class ConcurrencyTag, class Point>
std::vector<double> neighbor_spacings(const std::vector<Point>& distinct, std::size_t stride, std::size_t queries)
{
  typedef typename CGAL::Kernel_traits<Point>::Kernel Kernel;
  typedef CGAL::Search_traits_3<Kernel> Traits;
  typedef CGAL::Orthogonal_k_neighbor_search<Traits> Search;
  // Leaves of 40 points instead of 10: the same neighbours, a 1.3 times faster build (1M points).
  typename Search::Tree tree(distinct.begin(), distinct.end(), typename Search::Splitter(40));
  tree.template build<ConcurrencyTag>();
  std::vector<double> spacing(queries, 0);
  for_each_index<ConcurrencyTag>(queries, [&](std::size_t q) {
    Search search(tree, distinct[q * stride], 7);
    double sum = 0;
    int count = 0;
    for (auto it = search.begin(); it != search.end(); ++it, ++count) sum += std::sqrt(CGAL::to_double(it->second));
    spacing[q] = count > 0 ? sum / count : 0;
  });
  return spacing;
}

// The distinct positions of the points, in lexicographic (Less_xyz_3) order, as points of the
// map's type: what the spacing estimates read. The callers have checked the coordinates.
template <class ConcurrencyTag, class PointRange, class PointMap>
std::vector<typename boost::property_traits<PointMap>::value_type>
sorted_distinct_points(const PointRange& points, PointMap point_map)
{
  typedef typename boost::property_traits<PointMap>::value_type Point;
  const std::vector<Distinct_positions::Point> position =
      distinct_positions<ConcurrencyTag>(points, point_map, Accept_every_point()).position;
  std::vector<Point> distinct;
  distinct.reserve(position.size());
  for (const auto& p : position) distinct.push_back(Point(p[0], p[1], p[2]));
  return distinct;
}

// The spacing of the distinct positions (robust_mean() of their neighbour spacings): exact
// duplicates (merged scans have many) would pull it to 0, and a kd-tree cannot split a pile of
// identical points (CGAL's recursion overflows the stack on 100k copies of one point). Above
// 200,000 distinct points it is taken over 100,000 query points evenly spread in sorted order
// (among every point): the same estimator on a sample, where querying every point costs seconds
// per million.
// Returns 0 when fewer than 7 positions are distinct. (`n`, the number of points, is counted anew.)
template <class ConcurrencyTag, class PointRange, class PointMap>
double average_spacing(const PointRange& points, PointMap point_map, std::size_t /* n */)
{
  const auto distinct = sorted_distinct_points<ConcurrencyTag>(points, point_map);
  const std::size_t m = distinct.size();
  if (m < 7) return 0;
  const std::size_t sample_threshold = 200000, queries = 100000;
  const std::size_t stride = m <= sample_threshold ? 1 : m / queries;
  return robust_mean(neighbor_spacings<ConcurrencyTag>(distinct, stride, m <= sample_threshold ? m : queries));
}

} // namespace internal

/*!
\ingroup PkgIntrinsicSimplificationRef

Band parameters derived from the data. The grid spacing is `spacing_factor` times the average
spacing `s` of the distinct point positions: each point's spacing is its average distance to its
6 nearest neighbours (as `compute_average_spacing()`), and `s` is the mean of those at most 8 times
their median, so that outliers do not inflate it (exact duplicates ignored; above 200,000 distinct
points, over 100,000 evenly spread query points), but no finer than the bounding-box diagonal divided by `cells_per_diagonal`
(0: no limit). The radius is `radius_factor` times the spacing. With the defaults (`h = s`,
`r = 2.5 h`) the balls of neighbouring points overlap and the band is five nodes thick; since
`Fast_marching_3` measures straight segments exactly, the grid only has to keep the band's shape.

\throws Invalid_input when the set has fewer than 7 distinct points or a non-finite point.
*/
template <class ConcurrencyTag = CGAL::Sequential_tag, class PointRange,
          class PointMap = CGAL::Identity_property_map<const typename std::iterator_traits<
              typename PointRange::const_iterator>::value_type> >
Offset_band_parameters default_offset_band_parameters(const PointRange& points, PointMap point_map = PointMap(),
                                                      double spacing_factor = 1.0, double radius_factor = 2.5,
                                                      double cells_per_diagonal = 1000)
{
  const std::size_t n = std::size_t(std::distance(points.begin(), points.end()));
  if (n < 7)
    throw Invalid_input("default_offset_band_parameters(): " + std::to_string(n) +
                        " points; at least 7 are needed to estimate the spacing. Give the spacing and radius.");
  double lo[3] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                  std::numeric_limits<double>::infinity()};
  double hi[3] = {-lo[0], -lo[0], -lo[0]};
  std::size_t i = 0;
  for (const auto& item : points) {
    const auto& p = get(point_map, item);
    const double c[3] = {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
    for (int a = 0; a < 3; ++a) {
      if (!std::isfinite(c[a]))
        throw Invalid_input("default_offset_band_parameters(): point " + std::to_string(i) +
                            " has a non-finite coordinate; remove or repair it first.");
      lo[a] = (std::min)(lo[a], c[a]);
      hi[a] = (std::max)(hi[a], c[a]);
    }
    ++i;
  }
  const double diagonal = std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                                    (hi[2] - lo[2]) * (hi[2] - lo[2]));
  const double s = internal::average_spacing<ConcurrencyTag>(points, point_map, n);
  if (!(s > 0) || !std::isfinite(s))
    throw Invalid_input("default_offset_band_parameters(): the average spacing is " + std::to_string(s) +
                        " (fewer than 7 distinct positions?); give the spacing and radius explicitly.");
  Offset_band_parameters prm;
  prm.spacing = spacing_factor * s;
  if (cells_per_diagonal > 0) prm.spacing = (std::max)(prm.spacing, diagonal / cells_per_diagonal);
  prm.radius = radius_factor * prm.spacing;
  return prm;
}

} // namespace Intrinsic_simplification
} // namespace CGAL

#endif // CGAL_INTRINSIC_SIMPLIFICATION_OFFSET_BAND_GRID_3_H

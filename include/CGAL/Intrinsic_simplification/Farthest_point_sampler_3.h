// Copyright (c) 2026 The Intrinsic_simplification developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_INTRINSIC_SIMPLIFICATION_FARTHEST_POINT_SAMPLER_3_H
#define CGAL_INTRINSIC_SIMPLIFICATION_FARTHEST_POINT_SAMPLER_3_H

#include <CGAL/Intrinsic_simplification/Fast_marching_3.h>
#include <CGAL/Intrinsic_simplification/Mutable_heaps.h>
#include <CGAL/Intrinsic_simplification/errors.h>
#include <CGAL/Intrinsic_simplification/internal/Point_components.h>

#include <CGAL/assertions.h>
#include <CGAL/tags.h>


#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <random>
#include <type_traits>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Intrinsic_simplification {

/*!
\ingroup PkgIntrinsicSimplificationRef

\brief Progressive geodesic farthest point sampling of the input points of a domain (paper
section 3.1), on an incremental geodesic Voronoi diagram.

Every node of the domain holds the arrival time of the nearest sample's front, that sample's label
and the anchor the front saw it from (`Fast_marching_3`). Inserting a sample propagates its front
only where it arrives earlier, so the work is proportional to its new Voronoi cell. The distance
of an input point to the samples is evaluated at the point itself, from its home node's anchor
(`Fast_marching_3::time_at()`), not at the node. The nodes are grouped in tiles of 64 consecutive
nodes, and each tile's farthest input point (among those whose home node lies in it) sits in a
Boost.Heap mutable max-heap (handles in a vector indexed by tile). An insertion marks the tiles of
the nodes it changed and re-evaluates the points of those only: the top of the heap is the input
point farthest from the samples, the next sample, and its distance is its insertion radius. Where
cells are only a few grid spacings across, a point's nearest sample may label no node next to its
home node: the top point is evaluated again from every node within two links before it is taken
(and so is a point whose `distance()` or `cell()` is asked for). (The
paper keeps the Voronoi vertices in that heap; they are the local maxima of this distance, so the
top is the same; tiles of nodes adjacent in memory make the update a short scan instead of one heap
operation per changed node.) Insertion radii never increase: times only go down.

<b>Local scales</b> (`set_point_scales()`): with a scale `rho(p) > 0` per input point (a locally
varying density bound), points are taken in the order of their ratio `distance / rho(p)` instead:
the top of the heap is the point of largest ratio, and `next_insertion_ratio()` is that ratio.
A ratio only goes down as samples are added (distances only go down, scales are fixed), so every
prefix of the samples is a farthest point sampling in ratio, and a sample `b` inserted at ratio
`x` is at distance at least `x rho(b)` from the earlier samples. Insertion radii stay distances
(they may then increase from one sample to the next). Without scales the order is the distance's,
as before: the scales cost nothing when unset.

Each connected component of the domain receives samples: while one has none, it is infinitely
far, and the next sample is a random point (from `seed`) of the largest such component.

Memory: the solver's (16 bytes per node), and per input point 25 bytes (its index, its offset from
its home node and its distance in single precision, its cell, its place in the tile) and a bit;
8 bytes more with scales.

\tparam Domain a model of `FarthestPointSamplingDomain` (for instance `Offset_band_grid_3`)
\tparam HeapSelector a heap selector (see `Mutable_heaps.h`) for the solver's `propagate()`
*/
template <class Domain, class HeapSelector = Default_heap_selector>
class Farthest_point_sampler_3
{
public:
  typedef typename Domain::Node Node;
  typedef typename Domain::Point_3 Point_3;
  typedef Fast_marching_3<Domain, HeapSelector> Solver;
  typedef typename Solver::Time Time;

  /// One sample, in insertion order.
  struct Sample
  {
    std::size_t point;     ///< index of the input point
    Time insertion_radius; ///< its distance to the previous samples when inserted (infinity for the first of a component)
  };

private:
  static constexpr int tile_shift = 6; // 64 nodes per tile
  static constexpr std::size_t verification_links = 2;
  struct Entry { Time t; std::uint32_t slot; }; // slot: the point's place in tile order
  // Strict "a below b" for a max-heap of times; ties: the smaller slot on top.
  struct Lower
  {
    bool operator()(const Entry& a, const Entry& b) const
    {
      return a.t < b.t || (a.t == b.t && a.slot > b.slot);
    }
  };
  // The tile heap needs handles whatever the solver's heap is.
  typedef typename D_ary_heap_selector<4>::template heap<Entry, Lower> Heap;
  typedef typename Heap::handle_type Handle;

public:
  /*!
  Prepares the sampling of the input points of `domain`, whose positions are `point(i)` for
  `i` in `[0, domain.number_of_input_points())` (read here only: the sampler keeps each point's
  offset from its home node).
  */
  template <class PointAccess>
  Farthest_point_sampler_3(const Domain& domain, PointAccess point, unsigned int seed)
    : domain_(domain), fmm_(domain), random_(seed), components_(domain)
  {
    is_sample_.assign(domain.number_of_input_points(), false);
    sort_points_by_tile(point);
  }

  /// Number of connected components of the domain.
  std::size_t number_of_components() const { return components_.number_of_components(); }
  const std::vector<Sample>& samples() const { return samples_; }
  const Solver& solver() const { return fmm_; }

  /*!
  Sets the scale `rho(i) > 0` of every input point `i` (`scales[i]`, one per input point of the
  domain, in its order; finite): points are then taken by largest `distance / rho` (see the class
  documentation). The division is exact enough that `next_insertion_ratio() < 1` if and only if
  the next point's distance is below its scale, and a constant scale gives the order of no
  scales, bit for bit. Call it before the first insertion.
  \pre `samples().empty()`, `scales.size() == domain.number_of_input_points()`, every scale finite and > 0
  */
  void set_point_scales(std::vector<double> scales)
  {
    CGAL_precondition(samples_.empty() && scales.size() == point_of_slot_.size());
    scale_.resize(scales.size());
    for (std::uint32_t k = 0; k < point_of_slot_.size(); ++k) {
      CGAL_precondition(scales[point_of_slot_[k]] > 0 && std::isfinite(scales[point_of_slot_[k]]));
      scale_[k] = scales[point_of_slot_[k]];
    }
    // Tiles enter the heap at their first refresh: none has yet, no key to redo.
  }
  bool has_point_scales() const { return !scale_.empty(); }
  /// The scale of input point `i` (1 without scales).
  double point_scale(std::size_t i) const { return scale_.empty() ? 1.0 : scale_[slot_of_point(i)]; }

  /// The largest distance from an input point to the samples (infinity while a component has none);
  /// with scales, the largest ratio `distance / rho`.
  Time farthest_distance() const
  {
    if (!components_.all_sampled()) return Solver::infinity();
    return farthest_.empty() ? Time(0) : farthest_.top().t;
  }

  /*!
  The insertion radius of the next sample, which `insert_next()` would insert: infinity while a
  component has no sample, 0 when every input point is at distance 0 from the samples. Unlike
  `farthest_distance()` (an upper bound), the top point is evaluated again first (see the class
  documentation), so this is the largest distance from an input point to the samples; with
  `set_point_scales()`, the distance of the point of largest ratio (`next_insertion_ratio()`).
  */
  Time next_insertion_radius()
  {
    if (!components_.all_sampled()) return Solver::infinity();
    if (farthest_.empty()) return Time(0);
    verify_top();
    const Entry top = farthest_.top();
    return is_sample_[point_of_slot_[top.slot]] ? Time(0) : Time(distance_[top.slot]);
  }

  /*!
  The ratio `distance / rho` of the next sample, which `insert_next()` would insert (the largest
  over the input points; below 1 when every point is within its scale of a sample): infinity
  while a component has no sample, 0 when every input point is at distance 0 from the samples.
  Without scales, `next_insertion_radius()`.
  */
  Time next_insertion_ratio()
  {
    if (!components_.all_sampled()) return Solver::infinity();
    if (farthest_.empty()) return Time(0);
    verify_top();
    const Entry top = farthest_.top();
    return is_sample_[point_of_slot_[top.slot]] ? Time(0) : top.t;
  }

  /// The size (in nodes) of the largest component without a sample, 0 when every one has one:
  /// the next sample is a point of it.
  std::size_t largest_unsampled_component() const { return components_.largest_unsampled_size(); }

  /// The distance of input point `i` to the samples.
  Time distance(std::size_t i) const { return Time(nearest(i).first); }
  /// The rank of the sample nearest to input point `i` (the Voronoi cell that holds it), or
  /// `Solver::null_label()` while its component has none.
  std::size_t cell(std::size_t i) const { return nearest(i).second; }

  /*!
  Inserts the next farthest sample and returns a pointer to it, or returns `nullptr` when every
  input point is at distance 0 from the samples (the remaining points repeat sampled positions).
  Work: the nodes of the new Voronoi cell.
  */
  const Sample* insert_next()
  {
    Sample s;
    if (!components_.all_sampled()) {
      s.point = components_.take_unsampled(random_);
      s.insertion_radius = Solver::infinity();
    } else {
      if (farthest_.empty()) return nullptr;
      verify_top();
      const Entry top = farthest_.top();
      s.point = point_of_slot_[top.slot];
      s.insertion_radius = Time(distance_[top.slot]); // top.t without scales
      if (!(top.t > 0) || is_sample_[s.point]) return nullptr;
    }
    is_sample_[s.point] = true;
    samples_.push_back(s);
    // The sample is at distance 0 of itself, even when its home node is nearer to another sample,
    // and so are the points at its position (same home node and offset): where cells are smaller
    // than a node's spacing no front may reach them from it.
    const std::uint32_t slot = slot_of_point(s.point);
    const std::size_t tile = tile_of_slot(slot);
    for (std::uint32_t k = tile_first_slot_[tile]; k != tile_first_slot_[tile + 1]; ++k)
      if (k == slot || (node_in_tile_[k] == node_in_tile_[slot] && offset_[k] == offset_[slot])) {
        distance_[k] = 0;
        cell_[k] = std::uint32_t(samples_.size() - 1);
      }
    mark_tile()(domain_.home_node(s.point));
    fmm_.add_source(point_at_slot(slot), typename Solver::Label(samples_.size() - 1));
    fmm_.sweep(mark_tile(), [this](Node m, Node n) { reach_across(m, n); });
    refresh_dirty_tiles();
    return &samples_.back();
  }

  /// Inserts samples while `go_on()` returns true (it is asked before every insertion), as a loop
  /// of `insert_next()` would, and returns how many it inserted.
  template <class Predicate>
  std::size_t insert_while(Predicate go_on)
  {
    std::size_t inserted = 0;
    while (go_on() && insert_next() != nullptr) ++inserted;
    return inserted;
  }

  /// Bytes held by the sampler: the solver's per-node arrays, per input point and per tile.
  std::size_t memory_bytes() const
  {
    return fmm_.memory_bytes() + is_sample_.capacity() / 8 + components_.memory_bytes() +
           point_of_slot_.capacity() * sizeof(std::uint32_t) + offset_.capacity() * sizeof(offset_[0]) +
           node_in_tile_.capacity() + (distance_.capacity() + cell_.capacity()) * 4 + tile_first_slot_.capacity() * sizeof(std::uint32_t) +
           tile_handle_.capacity() * (sizeof(Handle) + 2 + 48) + // + heap node, as allocated by Boost.Heap
           scale_.capacity() * sizeof(double);
  }
  /// Total number of node visits over all insertions (`Fast_marching_3::sweep()` may visit a node
  /// again when its time drops a second time).
  std::size_t number_of_node_updates() const { return fmm_.number_of_accepted_nodes(); }

private:
  // The visitor of a sweep: marks the tile of every changed node.
  auto mark_tile()
  {
    return [this](Node n) {
      const std::size_t tile = std::size_t(n) >> tile_shift;
      if (!tile_dirty_[tile]) {
        tile_dirty_[tile] = 1;
        dirty_tiles_.push_back(tile);
      }
    };
  }

  // The front of n reached m, of another cell, without lowering it: the points homed at m may
  // still be nearer to n's source than to m's.
  void reach_across(Node m, Node n)
  {
    const std::size_t tile = std::size_t(m) >> tile_shift;
    const std::uint8_t place = std::uint8_t(m & ((1u << tile_shift) - 1));
    bool lowered = false;
    for (std::uint32_t k = tile_first_slot_[tile]; k != tile_first_slot_[tile + 1]; ++k) {
      if (node_in_tile_[k] != place) continue;
      const float t = float(fmm_.time_at_from(point_at(k, m), n));
      if (t < distance_[k]) {
        distance_[k] = t;
        cell_[k] = fmm_.label(n);
        lowered = true;
      }
    }
    if (lowered && !tile_dirty_[tile]) {
      tile_dirty_[tile] = 1;
      dirty_tiles_.push_back(tile);
    }
  }

  // The nearest sample to the point at `slot`, homed at `home`, over every node within
  // `verification_links` links of `home`, from each node's anchor. The fronts evaluate a point from
  // its home node and the nodes next to it only; when cells are a few spacings across, its nearest
  // sample may label none of them. Returns the distance and the sample's label, no larger than the
  // stored ones.
  std::pair<float, std::uint32_t> nearest_over_links(std::uint32_t slot, Node home) const
  {
    const Point_3 p = point_at(slot, home);
    std::pair<float, std::uint32_t> best{distance_[slot], cell_[slot]};
    around_.assign(1, home);
    for (std::size_t first = 0, links = 0; links <= verification_links; ++links) {
      const std::size_t last = around_.size();
      for (std::size_t k = first; k < last; ++k) {
        const Node n = around_[k];
        const float t = float(fmm_.time_at_from(p, n));
        if (t < best.first) best = {t, fmm_.label(n)};
        if (links == verification_links) continue;
        Node next[6];
        domain_.neighbors(n, next);
        for (Node m : next)
          if (m != Domain::null_node() && std::find(around_.begin(), around_.end(), m) == around_.end())
            around_.push_back(m);
      }
      first = last;
    }
    return best;
  }

  std::pair<float, std::uint32_t> nearest(std::size_t i) const
  {
    const std::uint32_t slot = slot_of_point(i);
    return nearest_over_links(slot, domain_.home_node(i));
  }

  // Makes the top of the heap the farthest point after `nearest_over_links()`: distances only go
  // down, so a top that keeps its distance is the farthest.
  void verify_top()
  {
    for (;;) {
      const Entry top = farthest_.top();
      const std::size_t tile = tile_of_slot(top.slot);
      const auto nearest = nearest_over_links(top.slot, home_of_slot(top.slot, tile));
      if (!(nearest.first < distance_[top.slot])) return;
      distance_[top.slot] = nearest.first;
      cell_[top.slot] = nearest.second;
      farthest_.decrease(tile_handle_[tile], farthest_in_tile(tile));
    }
  }

  // Re-evaluates the points of the marked tiles and moves the tiles in the heap.
  void refresh_dirty_tiles()
  {
    for (std::size_t tile : dirty_tiles_) {
      tile_dirty_[tile] = 0;
      if (tile_first_slot_[tile] == tile_first_slot_[tile + 1]) continue;
      const Entry e = farthest_in_tile(tile);
      if (!tile_in_heap_[tile]) {
        tile_handle_[tile] = farthest_.push(e);
        tile_in_heap_[tile] = 1;
      } else
        farthest_.decrease(tile_handle_[tile], e); // distances only go down: away from the top
    }
    dirty_tiles_.clear();
  }

  Node home_of_slot(std::uint32_t slot, std::size_t tile) const { return Node((tile << tile_shift) | node_in_tile_[slot]); }
  std::size_t tile_of_slot(std::uint32_t slot) const
  {
    return std::size_t(std::upper_bound(tile_first_slot_.begin(), tile_first_slot_.end(), slot) - tile_first_slot_.begin()) - 1;
  }
  std::uint32_t slot_of_point(std::size_t i) const
  {
    const Node home = domain_.home_node(i);
    const std::size_t tile = std::size_t(home) >> tile_shift;
    for (std::uint32_t k = tile_first_slot_[tile]; k != tile_first_slot_[tile + 1]; ++k)
      if (point_of_slot_[k] == i) return k;
    CGAL_assertion(false);
    return 0;
  }
  Point_3 point_at(std::uint32_t slot, Node home) const
  {
    const Point_3 c = domain_.position(home);
    return Point_3(CGAL::to_double(c.x()) + double(offset_[slot][0]), CGAL::to_double(c.y()) + double(offset_[slot][1]),
                   CGAL::to_double(c.z()) + double(offset_[slot][2]));
  }
  Point_3 point_at_slot(std::uint32_t slot) const { return point_at(slot, home_of_slot(slot, tile_of_slot(slot))); }

  // The key of the point at `slot` in the heap: its distance, over its scale when there are scales.
  // Double division of a float: distinct distances keep distinct keys under one scale (their
  // relative gap, 2^-24 or more, exceeds the rounding's), and a key is below 1 exactly when the
  // distance is below the scale (IEEE division is correctly rounded and monotone).
  Time key(std::uint32_t slot) const
  {
    return scale_.empty() ? Time(distance_[slot]) : Time(distance_[slot]) / Time(scale_[slot]);
  }

  // The farthest point of a tile with at least one (the smallest slot on ties, as the heap order).
  // A point's distance is the smallest over the fronts that reached its home node: the node's
  // newest anchor may lie farther from the point than an earlier one.
  Entry farthest_in_tile(std::size_t tile)
  {
    Entry best{-1, tile_first_slot_[tile]};
    for (std::uint32_t k = tile_first_slot_[tile]; k != tile_first_slot_[tile + 1]; ++k) {
      const Node home = home_of_slot(k, tile);
      const float t = float(fmm_.time_at(point_at(k, home), home));
      if (t < distance_[k]) {
        distance_[k] = t;
        cell_[k] = fmm_.label(home);
      }
      const Time kt = key(k);
      if (kt > best.t) best = Entry{kt, k};
    }
    return best;
  }

  // The input points in the order of their home nodes, with their offsets from them.
  template <class PointAccess>
  void sort_points_by_tile(const PointAccess& point)
  {
    const std::size_t np = domain_.number_of_input_points();
    const std::size_t tiles = (domain_.number_of_nodes() >> tile_shift) + 1;
    std::vector<std::pair<Node, std::uint32_t> > by_home(np);
    for (std::size_t i = 0; i < np; ++i) by_home[i] = {domain_.home_node(i), std::uint32_t(i)};
    std::sort(by_home.begin(), by_home.end());
    point_of_slot_.resize(np);
    offset_.resize(np);
    node_in_tile_.resize(np);
    distance_.assign(np, std::numeric_limits<float>::infinity());
    cell_.assign(np, Solver::null_label());
    tile_first_slot_.assign(tiles + 1, 0);
    for (std::size_t k = 0; k < np; ++k) {
      const Node home = by_home[k].first;
      const std::uint32_t i = by_home[k].second;
      point_of_slot_[k] = i;
      node_in_tile_[k] = std::uint8_t(home & ((1u << tile_shift) - 1));
      ++tile_first_slot_[(std::size_t(home) >> tile_shift) + 1];
      const Point_3 p = point(i), c = domain_.position(home);
      offset_[k] = {float(CGAL::to_double(p.x()) - CGAL::to_double(c.x())),
                    float(CGAL::to_double(p.y()) - CGAL::to_double(c.y())),
                    float(CGAL::to_double(p.z()) - CGAL::to_double(c.z()))};
    }
    for (std::size_t t = 1; t <= tiles; ++t) tile_first_slot_[t] += tile_first_slot_[t - 1];
    tile_handle_.assign(tiles, Handle());
    tile_in_heap_.assign(tiles, 0);
    tile_dirty_.assign(tiles, 0);
  }

  const Domain& domain_;
  Solver fmm_;
  std::mt19937 random_;
  std::vector<Sample> samples_;
  std::vector<bool> is_sample_;                   // per input point: a bit
  Heap farthest_;                                 // tiles by their farthest point, largest on top
  std::vector<Handle> tile_handle_;               // per tile
  std::vector<char> tile_in_heap_;                // per tile (handles are never compared)
  std::vector<char> tile_dirty_;                  // per tile: changed by the current insertion
  std::vector<std::size_t> dirty_tiles_;
  mutable std::vector<Node> around_;             // nearest_over_links()'s nodes
  std::vector<std::uint32_t> tile_first_slot_;    // per tile and one more: its first point in tile order
  std::vector<std::uint32_t> point_of_slot_;      // per point in tile order: its input index
  std::vector<std::array<float, 3> > offset_;     // per point in tile order: its offset from its home node
  std::vector<std::uint8_t> node_in_tile_;        // per point in tile order: its home node's place in the tile
  std::vector<float> distance_;                   // per point in tile order: its distance to the samples
  std::vector<std::uint32_t> cell_;               // per point in tile order: the label of its nearest sample
  std::vector<double> scale_;                     // per point in tile order: its scale rho; empty without scales
  internal::Point_components<Domain> components_;
};

} // namespace Intrinsic_simplification
} // namespace CGAL

#endif // CGAL_INTRINSIC_SIMPLIFICATION_FARTHEST_POINT_SAMPLER_3_H

// Copyright (c) 2026 The Intrinsic_simplification developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_INTRINSIC_SIMPLIFICATION_FARTHEST_POINT_SAMPLER_3_H
#define CGAL_INTRINSIC_SIMPLIFICATION_FARTHEST_POINT_SAMPLER_3_H

#include <CGAL/Intrinsic_simplification/Fast_marching_3.h>
#include <CGAL/Intrinsic_simplification/Mutable_heaps.h>
#include <CGAL/Intrinsic_simplification/errors.h>
#include <CGAL/Intrinsic_simplification/internal/Point_components.h>
#include <CGAL/Intrinsic_simplification/internal/bits.h>

#include <algorithm>
#include <cstdint>
#include <functional>
#include <limits>
#include <random>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Intrinsic_simplification {

/*!
\ingroup PkgIntrinsicSimplificationRef

\brief Progressive geodesic farthest point sampling of the input points of a domain (paper
section 3.1), on an incremental geodesic Voronoi diagram.

Every node of the domain holds the arrival time `T` of the nearest sample and that sample's label
(`Fast_marching_3`). Inserting a sample propagates its front only where it arrives earlier, so
the work is proportional to its new Voronoi cell. The distance of an input point to the samples
is `T` at its home node (the grid node nearest to it). The nodes are grouped in tiles of 64
consecutive nodes; each tile's farthest home node sits in a Boost.Heap mutable max-heap (handles
in a vector indexed by tile). An insertion marks the tiles of the nodes it changed and re-scans
only those (a bit mask per tile says which of its nodes are home nodes): the top of the heap is the input point farthest from the samples, the next sample. (The
paper keeps the Voronoi vertices in that heap; they are the local maxima of this function, so
the top is the same; tiles of nodes adjacent in memory make the update a short sequential scan
instead of one heap operation per changed node.)

Each connected component of the domain receives samples: while one has none, it is infinitely
far, and the next sample is a random point (from `seed`) of the largest such component.

\tparam Domain a model of `FastMarchingDomain` with `home_node(i)`, `number_of_input_points()`
        and `position(n)` (for instance `Offset_band_grid_3`)
\tparam HeapSelector a heap selector (see `Mutable_heaps.h`)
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
  static constexpr int tile_shift = 6; // 64 nodes per tile, one bit each in a mask
  struct Entry { Time t; Node home; };
  // Strict "a below b" for a max-heap of times; ties: the smaller node on top.
  struct Lower
  {
    bool operator()(const Entry& a, const Entry& b) const
    {
      return a.t < b.t || (a.t == b.t && a.home > b.home);
    }
  };
  // The tile heap needs handles whatever the solver's heap is.
  typedef typename D_ary_heap_selector<4>::template heap<Entry, Lower> Heap;
  typedef typename Heap::handle_type Handle;

public:
  /*!
  Prepares the sampling of the input points of `domain`, whose positions are `point(i)` for
  `i` in `[0, domain.number_of_input_points())`. The sampler keeps `point` (a copy of the
  function object, not of the points): what it reads must outlive the sampler.
  */
  template <class PointAccess>
  Farthest_point_sampler_3(const Domain& domain, PointAccess point, unsigned int seed,
                           Fmm_order order = Fmm_order::first)
    : Farthest_point_sampler_3(domain, point, seed, order, internal::Point_components<Domain>(domain))
  {}

  /// \cond SKIP_IN_MANUAL
  // With the components of `domain` computed already (the coarse-to-fine driver draws the first
  // sample of each before its coarse levels).
  template <class PointAccess>
  Farthest_point_sampler_3(const Domain& domain, PointAccess point, unsigned int seed, Fmm_order order,
                           internal::Point_components<Domain>&& components)
    : domain_(domain), fmm_(domain, order), point_(point), random_(seed), components_(std::move(components))
  {
    is_sample_.assign(domain.number_of_input_points(), false);
    find_home_nodes();
  }
  /// \endcond

  /// Number of connected components of the domain.
  std::size_t number_of_components() const { return components_.number_of_components(); }
  const std::vector<Sample>& samples() const { return samples_; }
  const Solver& solver() const { return fmm_; }

  /// The largest distance from an input point to the samples (infinity while a component has none).
  Time farthest_distance() const
  {
    if (!components_.all_sampled()) return Solver::infinity();
    return farthest_.empty() ? Time(0) : farthest_.top().t;
  }

  /*!
  Inserts the next farthest sample and returns a pointer to it, or returns `nullptr` when the
  farthest input point is a sample already: the grid resolves no denser sampling (use a smaller
  grid spacing). Work: the nodes of the new Voronoi cell.
  */
  const Sample* insert_next()
  {
    Sample s;
    if (!components_.all_sampled()) {
      s.point = components_.take_unsampled(random_);
      s.insertion_radius = Solver::infinity();
    } else {
      if (farthest_.empty()) return nullptr;
      const Entry top = farthest_.top();
      s.point = home_point_[home_rank(top.home)];
      s.insertion_radius = top.t;
      if (is_sample_[s.point]) return nullptr;
    }
    insert(s);
    return &samples_.back();
  }

  /*!
  Adds samples chosen elsewhere (for instance by a sampling of the same surface on a coarser
  grid): input points `points[k]` with insertion radii `radii[k]`, in this order after the
  current samples, all propagated in one sweep (`Fast_marching_3::sweep()`). Their components
  count as sampled.
  */
  void add_samples(const std::vector<std::size_t>& points, const std::vector<Time>& radii)
  {
    CGAL_precondition(points.size() == radii.size());
    for (std::size_t k = 0; k < points.size(); ++k) {
      components_.mark_sampled_point(points[k]);
      add_source(Sample{points[k], radii[k]});
    }
    fmm_.sweep(mark_tile());
    refresh_dirty_tiles();
  }

  /// Bytes held by the sampler: the solver's per-node arrays, and per input point.
  std::size_t memory_bytes() const
  {
    return fmm_.memory_bytes() +
           is_sample_.capacity() / 8 + components_.memory_bytes() +
           home_point_.capacity() * sizeof(std::uint32_t) +
           tile_handle_.capacity() * (sizeof(Handle) + sizeof(std::uint64_t) + sizeof(std::uint32_t) + 2 + 48); // + heap node, as allocated by Boost.Heap
  }
  /// Total number of node updates over all insertions: visits of nodes whose time was lowered
  /// (`Fast_marching_3::sweep()` may visit a node again when its time drops a second time).
  std::size_t number_of_node_updates() const { return fmm_.number_of_accepted_nodes(); }
  std::size_t number_of_home_nodes() const { return home_point_.size(); }

private:
  // The new front by sweep() (first order; the second falls back to propagate()): the same fixed
  // point as propagate(), faster (measured 1.15x on 10,000 insertions into 3.5M nodes, with the
  // same times and labels).
  void insert(const Sample& s)
  {
    add_source(s);
    fmm_.sweep(mark_tile());
    refresh_dirty_tiles();
  }

  void add_source(const Sample& s)
  {
    is_sample_[s.point] = true;
    samples_.push_back(s);
    fmm_.add_source(point_(s.point), typename Solver::Label(samples_.size() - 1));
  }

  // The visitor of a march: marks the tile of every changed node.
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

  // Re-scans the marked tiles and moves them in the heap.
  void refresh_dirty_tiles()
  {
    for (std::size_t tile : dirty_tiles_) {
      tile_dirty_[tile] = 0;
      if (tile_home_mask_[tile] == 0) continue;
      const Entry e = farthest_in_tile(tile);
      if (!tile_in_heap_[tile]) {
        tile_handle_[tile] = farthest_.push(e);
        tile_in_heap_[tile] = 1;
      } else
        farthest_.decrease(tile_handle_[tile], e); // times only go down: away from the top
    }
    dirty_tiles_.clear();
  }

  // Index of the home node n among the home nodes: the home nodes of the tiles before it and of its tile below it.
  std::size_t home_rank(Node n) const
  {
    const std::uint64_t below = (std::uint64_t(1) << (n & 63)) - 1;
    return tile_first_home_[n >> tile_shift] + std::size_t(internal::popcount64(tile_home_mask_[n >> tile_shift] & below));
  }

  // The farthest home node of a tile with at least one (the smallest node on ties, as the heap order).
  Entry farthest_in_tile(std::size_t tile) const
  {
    const Node base = Node(tile << tile_shift);
    std::uint64_t mask = tile_home_mask_[tile];
    Entry best{-1, base};
    for (; mask != 0; mask &= mask - 1) {
      const Node n = base + Node(internal::count_trailing_zeros64(mask));
      const Time t = fmm_.time(n);
      if (t > best.t) best = Entry{t, n};
    }
    return best;
  }

  // The home nodes, sorted, each with the input point nearest to it.
  void find_home_nodes()
  {
    const std::size_t np = domain_.number_of_input_points();
    const std::size_t tiles = (domain_.number_of_nodes() >> tile_shift) + 1;
    tile_home_mask_.assign(tiles, 0);
    for (std::size_t i = 0; i < np; ++i) {
      const Node n = domain_.home_node(i);
      tile_home_mask_[n >> tile_shift] |= std::uint64_t(1) << (n & 63);
    }
    tile_first_home_.assign(tiles, 0);
    for (std::size_t t = 1; t < tiles; ++t)
      tile_first_home_[t] = tile_first_home_[t - 1] + std::uint32_t(internal::popcount64(tile_home_mask_[t - 1]));
    const std::size_t home_nodes = tile_first_home_.back() + std::size_t(internal::popcount64(tile_home_mask_.back()));
    home_point_.assign(home_nodes, 0);
    std::vector<double> best(home_nodes, std::numeric_limits<double>::infinity());
    for (std::size_t i = 0; i < np; ++i) {
      const std::size_t k = home_rank(domain_.home_node(i));
      const double d = CGAL::to_double(CGAL::squared_distance(point_(i), domain_.position(domain_.home_node(i))));
      if (d < best[k]) { best[k] = d; home_point_[k] = std::uint32_t(i); }
    }
    tile_handle_.assign(tiles, Handle());
    tile_in_heap_.assign(tiles, 0);
    tile_dirty_.assign(tiles, 0);
  }

  const Domain& domain_;
  Solver fmm_;
  std::function<Point_3(std::size_t)> point_; // the caller's points: no copy
  std::mt19937 random_;
  std::vector<Sample> samples_;
  std::vector<bool> is_sample_;           // per input point: a bit
  Heap farthest_;                          // tiles by their farthest home node, largest on top
  std::vector<Handle> tile_handle_;        // per tile
  std::vector<char> tile_in_heap_;         // per tile (handles are never compared)
  std::vector<char> tile_dirty_;           // per tile: changed by the current insertion
  std::vector<std::size_t> dirty_tiles_;
  std::vector<std::uint64_t> tile_home_mask_; // per tile: which of its nodes are home nodes
  std::vector<std::uint32_t> tile_first_home_; // per tile: the number of home nodes before it
  std::vector<std::uint32_t> home_point_;  // per home node (in node order, see home_rank()): the input point nearest to it
  internal::Point_components<Domain> components_;
};

} // namespace Intrinsic_simplification
} // namespace CGAL

#endif // CGAL_INTRINSIC_SIMPLIFICATION_FARTHEST_POINT_SAMPLER_3_H

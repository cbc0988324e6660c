// Copyright (c) 2026 The Intrinsic_simplification developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_INTRINSIC_SIMPLIFICATION_FARTHEST_POINT_SAMPLER_3_H
#define CGAL_INTRINSIC_SIMPLIFICATION_FARTHEST_POINT_SAMPLER_3_H

#include <CGAL/Intrinsic_simplification/Fast_marching_3.h>
#include <CGAL/Intrinsic_simplification/Mutable_heaps.h>
#include <CGAL/Intrinsic_simplification/errors.h>
#include <CGAL/Intrinsic_simplification/internal/Point_components.h>
#include <CGAL/Intrinsic_simplification/internal/bits.h>
#include <CGAL/Intrinsic_simplification/internal/Spinning_helper.h>

#include <CGAL/tags.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/task_arena.h>
#endif

#include <algorithm>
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
  Inserts samples while `go_on()` returns true (it is asked before every insertion) and the grid
  resolves them, as a loop of `insert_next()` would, and returns how many it inserted.

  With `CGAL::Parallel_tag` (and TBB, on two threads or more) the front of the next sample may be
  marched together with the front of the sample after it, on another thread: the second sample is
  taken among the next farthest points, far enough from the first that the two fronts cannot
  meet (their distance above twice how far a front can reach, plus four spacings; see the user
  manual), its front is kept if its point is the farthest once the first
  is inserted, and undone otherwise. The samples, their radii, the times and the labels are the
  same as sequentially (tested; the count of node updates may differ by a few per ten thousand);
  measured 1.3 times faster at 1M points to 10,000 samples on 2 cores. `go_on()` is called on the
  calling thread, in the same order as sequentially and with the same `samples()` and
  `farthest_distance()` (the solver may hold the second front already). Pairs need
  `Fmm_order::first` (otherwise the insertions are sequential) and, from `Domain`, `max_radius()`,
  every node lying within that distance of an input point (as in `Offset_band_grid_3`).
  */
  template <class ConcurrencyTag = CGAL::Sequential_tag, class Predicate>
  std::size_t insert_while(Predicate go_on)
  {
    std::size_t inserted = 0;
#ifdef CGAL_LINKED_WITH_TBB
    // Pairs need the first-order sweep on both threads (the second order is propagate()).
    constexpr bool parallel = std::is_convertible<ConcurrencyTag, CGAL::Parallel_tag>::value;
    internal::Spinning_helper helper(parallel && fmm_.order() == Fmm_order::first &&
                                     tbb::this_task_arena::max_concurrency() >= 2);
#endif
    while (go_on()) {
#ifdef CGAL_LINKED_WITH_TBB
      if constexpr (parallel) { // insert_pair() is compiled for Parallel_tag only (it needs max_radius())
        if (helper.active()) {
          const Pair_outcome outcome = insert_pair(go_on, helper);
          inserted += outcome.inserted;
          if (outcome.refused) break;
          if (outcome.inserted > 0) continue;
        }
      }
#endif
      if (insert_next() == nullptr) break;
      ++inserted;
    }
    return inserted;
  }

  /// How many samples were inserted with their front marched beside another one (see `insert_while()`).
  std::size_t number_of_paired_insertions() const { return paired_insertions_; }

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


#ifdef CGAL_LINKED_WITH_TBB
  struct Pair_outcome
  {
    std::size_t inserted; // 0: no pair tried
    bool refused;         // go_on() refused the second sample
  };

  // Inserts the next sample A with, on another thread, the sample B the sampling would take next
  // if A's insertion leaves it the farthest, when their fronts cannot meet; see insert_while().
  template <class Predicate>
  Pair_outcome insert_pair(Predicate& go_on, internal::Spinning_helper& helper)
  {
    if (!components_.all_sampled() || farthest_.size() < 2) return {0, false};
    const Entry a = farthest_.top();
    const Sample sa{home_point_[home_rank(a.home)], a.t};
    if (is_sample_[sa.point] || !(a.t > 0)) return {0, false};
    // How far a front can reach: it lowers only nodes whose old time is above its own, and every
    // old time is at most the farthest radius plus a way from the nearest home node (a ball radius
    // and a spacing, at the largest speed, twice for the first-order error); first-order times are
    // at least the straight distance times the smallest speed (1.25 for rounding).
    const std::pair<double, double> speeds = fmm_.speed_range();
    const double h = double(domain_.spacing());
    const double slack = 2 * speeds.second * (double(domain_.max_radius()) + h);
    auto reach = [&](Time t) { return 1.25 * (double(t) + slack) / speeds.first; };
    const Point_3 pa = point_(sa.point);
    // B's front may lower a node only where its time stays below the old time there, itself below
    // A's radius plus the slack (A's radius is the largest over home nodes, not B's): each front
    // reaches at most reach(a.t).
    const double apart = 2 * reach(a.t) + 4 * h;
    std::optional<Entry> b;
    int looked = 0;
    for (auto it = farthest_.ordered_begin(); it != farthest_.ordered_end() && looked < 16; ++it, ++looked) {
      if (looked == 0) continue; // A
      const Entry& e = *it;
      if (!(e.t > 0) || is_sample_[home_point_[home_rank(e.home)]]) break;
      const double d = std::sqrt(CGAL::to_double(CGAL::squared_distance(pa, point_(home_point_[home_rank(e.home)]))));
      if (d > apart) {
        b = e;
        break;
      }
    }
    if (!b) return {0, false};
    const Sample sb{home_point_[home_rank(b->home)], b->t};

    // B on another thread, A here; B marks its tiles in its own flags.
    if (second_dirty_.size() != tile_dirty_.size()) second_dirty_.assign(tile_dirty_.size(), 0);
    fmm_.open_separate_front(second_front_);
    const typename Solver::Label label_b = typename Solver::Label(samples_.size() + 1);
    const Point_3 pb = point_(sb.point);
    try {
      helper.start([&] { fmm_.march_separate_front(second_front_, pb, label_b, mark_tile_in(second_dirty_, second_dirty_tiles_)); });
      add_source(sa);
      fmm_.sweep(mark_tile());
    } catch (...) {
      try { helper.wait(); } catch (...) {}
      discard_second();
      throw;
    }
    try {
      helper.wait(); // rethrows B's exception (B restored its nodes)
    } catch (...) {
      discard_second(); // the clock, here, now that A is done
      refresh_dirty_tiles();
      throw;
    }
    // A tile changed by both fronts (a tile may span 64 nodes of one column): B is undone first, so
    // that A's tiles are re-scanned on A's times alone.
    bool shared_tile = false;
    for (std::size_t tile : dirty_tiles_) shared_tile = shared_tile || second_dirty_[tile];
    if (shared_tile) {
      discard_second();
    }
    refresh_dirty_tiles(tile_dirty_, dirty_tiles_);
    if (shared_tile) return {1, false};
    // The heap is now as after A alone (B's tiles are not re-scanned yet): B goes on if it is on top.
    const Entry top = farthest_.top();
    const bool b_is_next = top.t == b->t && top.home == b->home;
    bool refused = false;
    try {
      refused = b_is_next && !go_on();
    } catch (...) {
      discard_second();
      throw;
    }
    if (!b_is_next || refused) {
      discard_second();
      return {1, refused};
    }
    try {
      samples_.push_back(sb);
    } catch (...) {
      discard_second();
      throw;
    }
    fmm_.close_separate_front(second_front_);
    is_sample_[sb.point] = true;
    refresh_dirty_tiles(second_dirty_, second_dirty_tiles_);
    paired_insertions_ += 2;
    return {2, false};
  }
#endif

#ifdef CGAL_LINKED_WITH_TBB
  // Undoes the second front of a pair and forgets its tiles.
  void discard_second()
  {
    fmm_.undo_separate_front(second_front_);
    clear_marks(second_dirty_, second_dirty_tiles_);
  }
#endif

  auto mark_tile_in(std::vector<char>& flags, std::vector<std::size_t>& tiles)
  {
    return [&flags, &tiles](Node n) {
      const std::size_t tile = std::size_t(n) >> tile_shift;
      if (!flags[tile]) {
        flags[tile] = 1;
        tiles.push_back(tile);
      }
    };
  }
  // The visitor of a march: marks the tile of every changed node.
  auto mark_tile() { return mark_tile_in(tile_dirty_, dirty_tiles_); }
  static void clear_marks(std::vector<char>& flags, std::vector<std::size_t>& tiles)
  {
    for (std::size_t tile : tiles) flags[tile] = 0;
    tiles.clear();
  }

  void refresh_dirty_tiles() { refresh_dirty_tiles(tile_dirty_, dirty_tiles_); }

  // Re-scans the marked tiles and moves them in the heap.
  void refresh_dirty_tiles(std::vector<char>& flags, std::vector<std::size_t>& tiles)
  {
    for (std::size_t tile : tiles) {
      flags[tile] = 0;
      if (tile_home_mask_[tile] == 0) continue;
      const Entry e = farthest_in_tile(tile);
      if (!tile_in_heap_[tile]) {
        tile_handle_[tile] = farthest_.push(e);
        tile_in_heap_[tile] = 1;
      } else
        farthest_.decrease(tile_handle_[tile], e); // times only go down: away from the top
    }
    tiles.clear();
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
  // insert_while() with CGAL::Parallel_tag: the second front and its tiles.
  typename Solver::Separate_front second_front_;
  std::vector<char> second_dirty_;
  std::vector<std::size_t> second_dirty_tiles_;
  std::size_t paired_insertions_ = 0;
};

} // namespace Intrinsic_simplification
} // namespace CGAL

#endif // CGAL_INTRINSIC_SIMPLIFICATION_FARTHEST_POINT_SAMPLER_3_H

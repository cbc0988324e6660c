// Copyright (c) 2026 The Intrinsic_simplification developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_INTRINSIC_SIMPLIFICATION_FAST_MARCHING_3_H
#define CGAL_INTRINSIC_SIMPLIFICATION_FAST_MARCHING_3_H

#include <CGAL/Intrinsic_simplification/Mutable_heaps.h>
#include <CGAL/Intrinsic_simplification/errors.h>
#include <CGAL/Intrinsic_simplification/internal/Bucket_queue.h>
#include <CGAL/Intrinsic_simplification/internal/bits.h>
#include <CGAL/Intrinsic_simplification/internal/parallel.h>

#include <CGAL/tags.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#endif

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Intrinsic_simplification {

/*!
\ingroup PkgIntrinsicSimplificationRef
Order of the upwind finite differences of `Fast_marching_3`.
*/
enum class Fmm_order {
  first, ///< the classical first-order scheme
  second ///< second-order differences where two upwind nodes are final, first order elsewhere
};

/*!
\ingroup PkgIntrinsicSimplificationRef

\brief Fast Marching solver of the Eikonal equation `|grad T| = F` on a Cartesian domain,
multi-source and incremental.

Every node holds an arrival time `T` and the label of the source whose front reached it first;
a front only uses nodes of its own label, so away from bisectors `T` is the minimum over the
sources of each source's own discrete distance and labels form a discrete geodesic Voronoi
diagram (near bisectors a node may arrive up to one spacing later than that minimum).
Sources are seeded with `add_source()` (exact distances around a point) or `seed()`, then
`propagate()` marches the fronts. Seeding a new source into an existing state propagates it only
where it arrives earlier than the current `T`: the front stops at nodes of the neighbouring
cells, so an insertion costs time proportional to the nodes it changes, not to the domain.
The visitor of `propagate()` is told every node whose time was lowered.

The narrow band lives in a mutable heap of `HeapSelector`, with one handle per node, or in a heap
without handles (`Lazy_d_ary_heap_selector`, `Radix_heap_selector`: a lowered node gets a second
entry and the stale one is skipped), which saves the handles and is faster on large bands.
Memory: 16 bytes and one bit per node (time, label, heap handle, in-heap flag), plus the narrow band;
`sweep()` adds 4 bytes per node at its first call (see there).

\tparam Domain a model of `FastMarchingDomain` (for instance `Offset_band_grid_3`)
\tparam HeapSelector a heap selector (see `Mutable_heaps.h`) whose heaps model `MutableHeap`, or
        one of the selectors without handles above
*/
template <class Domain, class HeapSelector = Default_heap_selector>
class Fast_marching_3
{
public:
  /// \name Types
  /// @{
  typedef typename Domain::Node Node;
  typedef typename Domain::Point_3 Point_3;
  /// Times are returned as `double`, stored as `float` (relative precision 6e-8, ample against the
  /// discretisation error), packed with the label so that an update reads one word per neighbour.
  typedef double Time;
  typedef std::uint32_t Label;
  /// @}

  static constexpr Label null_label() { return (std::numeric_limits<Label>::max)(); }
  static constexpr Time infinity() { return std::numeric_limits<Time>::infinity(); }

private:
  typedef float Stored_time;
  struct State
  {
    Stored_time t;
    Label label;
  };
  // A node's state is one 64-bit word, read and written atomically so that sweep() may run on
  // several threads: the time's float bits (low half), the label in 31 bits, and the sweep's
  // "queued" bit on top.
  typedef std::uint64_t Word;
  static constexpr Word queued_bit = Word(1) << 63;
  static constexpr std::uint32_t null_label_field = 0x7FFFFFFFu;
  static Word pack(Stored_time t, Label l)
  {
    return Word(bits_of(t)) | (Word(l == null_label() ? null_label_field : l) << 32);
  }
  static State unpack(Word w)
  {
    const std::uint32_t l = std::uint32_t(w >> 32) & null_label_field;
    return State{time_of_bits(std::uint32_t(w)), l == null_label_field ? null_label() : Label(l)};
  }
  State state(Node n) const { return unpack(state_[n].load(std::memory_order_relaxed)); }
  void set_state(Node n, Stored_time t, Label l) { state_[n].store(pack(t, l), std::memory_order_relaxed); }
  // A narrow-band entry packs the time's bits above the node index: times are >= 0, so their
  // IEEE bits order as unsigned integers, and one integer comparison orders by time, then node
  // (smaller node first on ties, for reproducibility).
  static_assert(sizeof(Node) <= 4, "Fast_marching_3 packs node indices in 32 bits");
  struct Entry
  {
    std::uint64_t key;
    Entry(Stored_time t, Node n) : key((std::uint64_t(bits_of(t)) << 32) | std::uint64_t(n)) {}
    Stored_time time() const { return time_of_bits(std::uint32_t(key >> 32)); }
    Node node() const { return Node(key & 0xFFFFFFFFu); }
  };
  // Strict "a after b": the top is the smallest key.
  struct Later
  {
    bool operator()(const Entry& a, const Entry& b) const { return a.key > b.key; }
  };
  static std::uint32_t bits_of(Stored_time t)
  {
    std::uint32_t b;
    std::memcpy(&b, &t, sizeof b);
    return b;
  }
  static Stored_time time_of_bits(std::uint32_t b)
  {
    Stored_time t;
    std::memcpy(&t, &b, sizeof t);
    return t;
  }
  typedef typename HeapSelector::template heap<Entry, Later> Heap;
  // A mutable heap lowers an entry through its handle; an immutable one gets a second entry,
  // and the stale one is skipped when it reaches the top (no handles then).
  static constexpr bool mutable_heap =
      !std::is_void<decltype(std::declval<Heap&>().push(std::declval<const Entry&>()))>::value;
  template <class H, bool M> struct Handle_of { typedef typename H::handle_type type; };
  template <class H> struct Handle_of<H, false> { struct type {}; };
  typedef typename Handle_of<Heap, mutable_heap>::type Handle;

public:
  /// \name Creation
  /// @{
  explicit Fast_marching_3(const Domain& domain, Fmm_order order = Fmm_order::first)
    : domain_(domain), order_(order), h_(double(domain.spacing())),
      state_(domain.number_of_nodes()),
      handle_(mutable_heap ? domain.number_of_nodes() : 0), in_heap_(domain.number_of_nodes(), false)
  {
    for (auto& w : state_) w.store(pack(stored_infinity(), null_label()), std::memory_order_relaxed);
  }
  /// @}

  /// Sets every time to infinity and every label to `null_label()`.
  void reset()
  {
    heap_.clear();
    for (auto& w : state_) w.store(pack(stored_infinity(), null_label()), std::memory_order_relaxed);
    std::fill(handle_.begin(), handle_.end(), Handle());
    in_heap_.assign(in_heap_.size(), false);
    clear_stamps();
    min_speed_ = 0; // the domain's speeds may have changed: scanned again at the next sweep
  }

  /// \name Sources
  /// @{

  /*!
  Lowers the time of `node` to `t` with label `label` if `t` is smaller than its current time,
  and puts it in the narrow band. Returns whether the time was lowered.
  \throws Invalid_input when `t` is not >= 0 (NaN included) or `label` is neither `null_label()`
  nor below 2^31 - 1.
  */
  bool seed(Node node, Time t, Label label)
  {
    if (!(t >= 0))
      throw Invalid_input("Fast_marching_3::seed(): time " + std::to_string(t) + " is not >= 0; arrival times are non-negative.");
    if (label != null_label() && label >= null_label_field)
      throw Invalid_input("Fast_marching_3::seed(): label " + std::to_string(label) + " is too large; labels are below 2^31 - 1.");
    const Stored_time ts = stored_time(t);
    if (!(ts < state(node).t)) return false;
    set_state(node, ts, label);
    if (!stamps_.empty()) stamps_[node].store(shared_stamp(), std::memory_order_relaxed);
    push_or_decrease(node, ts);
    return true;
  }

  /*!
  Seeds a source at `p`: every node within `radius` of `p` gets the time `F * |node - p|`
  (exact distance, scaled by the node's speed) where this is smaller than its time.
  `radius` defaults to `domain.source_radius()`; it must reach at least one node. A larger
  initialisation ball lowers the first-order error of the point-source singularity.
  Returns the number of seeded nodes.
  \throws Invalid_input when no node lies within `radius` of `p`.
  */
  std::size_t add_source(const Point_3& p, Label label, double radius = 0)
  {
    if (radius <= 0) radius = double(domain_.source_radius());
    scratch_.clear();
    domain_.nodes_around(p, radius, std::back_inserter(scratch_));
    if (scratch_.empty())
      throw Invalid_input("Fast_marching_3::add_source(): no domain node within " + std::to_string(radius) +
                          " of the source; the source must lie inside the domain.");
    std::size_t seeded = 0;
    for (const auto& nd : scratch_)
      seeded += seed(nd.first, Time(nd.second) * Time(domain_.speed(nd.first)), label);
    return seeded;
  }
  /// @}

  /*!
  Marches the narrow band until it is empty. `on_lowered(node)` is called each time a node
  leaves the narrow band with a lowered time (once per node in the first-order scheme).
  Returns the number of nodes that left the narrow band.
  */
  template <class Visitor>
  std::size_t propagate(Visitor&& on_lowered)
  {
    std::size_t accepted = 0;
    while (!heap_.empty()) {
      const Entry top = heap_.top();
      heap_.pop();
      const Node n = top.node();
      const Stored_time tn = top.time();
      if (!mutable_heap && tn != state(n).t) continue; // stale duplicate
      in_heap_[n] = false;
      ++accepted;
      on_lowered(n);
      const Label l = state(n).label;
      Node around[6];
      domain_.neighbors(n, around);
      for (int d = 0; d < 6; ++d) {
        const Node m = around[d];
        if (m == Domain::null_node() || state(m).t <= tn) continue;
        const Stored_time t = Stored_time(solve(m, l));
        if (t < state(m).t) {
          set_state(m, t, l);
          if (!stamps_.empty()) stamp(m);
          push_or_decrease(m, t);
        }
      }
    }
    updates_ += accepted;
    return accepted;
  }

  /// Same as `propagate(visitor)` with a visitor that does nothing.
  std::size_t propagate() { return propagate([](Node) {}); }

  /*!
  Marches the seeded fronts to completion like `propagate()`, for many fronts at once (a sweep
  from thousands of samples): the narrow band is taken in time buckets of half a spacing and,
  within a bucket, in the order the nodes were queued (a large bucket, many fronts at once, by
  blocks of 4096 nodes), a node being visited again whenever its time drops after a visit (a
  label-correcting sweep). A bucket is a list known in advance, so the data of the nodes a few
  visits ahead is prefetched, and no heap operation is paid per node: several times faster than
  the heap on large domains
  (`doc/Intrinsic_simplification/benchmarks.md`). Same fixed point of the first-order update
  as `propagate()`: from one source the same times; from several, the same up to ties near
  bisectors, where times may differ by less than one spacing (as between incremental and batch
  marching). Buckets are half a spacing times the smallest speed wide (the speeds are scanned
  at the first sweep; the bucket memory is kept from sweep to sweep, so that many small sweeps,
  one per sample of a farthest point sampling, cost no allocations). If `on_lowered` throws, the queued marks are
  cleared before the exception leaves. With `CGAL::Parallel_tag` (and TBB) the nodes of a bucket are visited by several threads (a
  node's state is one word updated by compare-and-swap); `on_lowered` must then be thread-safe.
  `on_lowered(node)` is called at every visit (a node may be visited more than once); it must not
  call `sweep()` of the same solver. The buckets keep their memory (at most the largest bucket
  front seen, a few MB on millions of nodes) until the solver is destroyed.
  With `Fmm_order::second` (whose update reads which nodes are final) it is `propagate()`.
  A sequential visit skips the update of a neighbour of its own label that was updated (or
  seeded) after the visited node last changed (it would compute the same time): half the updates
  of a farthest point sampling, 1.17 times faster (`doc/Intrinsic_simplification/benchmarks.md`).
  For that the first sweep allocates a 32-bit stamp per node (4 bytes), kept until the solver is
  destroyed.
  Returns the number of visits.
  */
  template <class ConcurrencyTag = CGAL::Sequential_tag, class Visitor>
  std::size_t sweep(Visitor&& on_lowered)
  {
    if (order_ != Fmm_order::first) return propagate(on_lowered);
    prepare_sweep();
    internal::Bucket_queue<Node>& queue = sweep_queue_;
    queue.reset(0.5 * h_ * min_speed_);
    std::size_t visits = 0;
    std::vector<Node>& nodes = sweep_nodes_;
    std::int64_t bucket;
    try {
      while (!heap_.empty()) { // the seeds
        const Entry e = heap_.top();
        heap_.pop();
        const Node n = e.node();
        if (!in_heap_[n]) continue; // a stale duplicate of a lazy heap
        in_heap_[n] = false;
        state_[n].fetch_or(queued_bit, std::memory_order_relaxed);
        queue.push(n, queue.bucket_of(e.time()));
      }
      while (queue.pop_bucket(nodes, bucket)) {
        // A large bucket holds the fronts of many sources spread over the band: taken by blocks of
        // 4096 nodes, in queue order within a block, its visits cross memory once (a sweep from
        // 10,000 sources 1.7 times faster than in queue order, 1.1 times than in node order); a
        // small one is left in queue order, closer to time order (10 % fewer visits).
        if (nodes.size() >= large_bucket) internal::order_by_block(nodes, state_.size(), 12, sweep_blocks_);
#ifdef CGAL_LINKED_WITH_TBB
        if (std::is_convertible<ConcurrencyTag, CGAL::Parallel_tag>::value && nodes.size() >= large_bucket) {
          // No skipping here: every lowering gets one shared stamp (read by visit()).
          shared_stamp();
          typedef std::vector<std::pair<std::int64_t, Node> > Pushes;
          tbb::enumerable_thread_specific<Pushes> pushes;
          tbb::enumerable_thread_specific<std::size_t> count(0);
          tbb::parallel_for(tbb::blocked_range<std::size_t>(0, nodes.size(), 2048), [&](const auto& range) {
            Pushes& mine = pushes.local();
            std::size_t& c = count.local();
            auto push = [&](Node m, std::int64_t b) { mine.emplace_back(b, m); };
            for (std::size_t i = range.begin(); i != range.end(); ++i) {
              prefetch_ahead(nodes, i, range.end());
              c += visit<Visit::concurrent>(nodes[i], queue, push, on_lowered);
            }
          });
          for (const Pushes& p : pushes)
            for (const auto& e : p) queue.push(e.second, e.first);
          for (std::size_t c : count) visits += c;
          continue;
        }
#endif
        auto push = [&](Node m, std::int64_t b) { queue.push(m, b); };
        for (std::size_t i = 0; i < nodes.size(); ++i) {
          prefetch_ahead(nodes, i, nodes.size());
          visits += visit<Visit::sequential>(nodes[i], queue, push, on_lowered);
        }
      }
    } catch (...) {
      for (auto& w : state_) w.fetch_and(~queued_bit, std::memory_order_relaxed);
      throw;
    }
    updates_ += visits;
    return visits;
  }

  /// Same as `sweep(visitor)` with a visitor that does nothing.
  template <class ConcurrencyTag = CGAL::Sequential_tag>
  std::size_t sweep() { return sweep<ConcurrencyTag>([](Node) {}); }

  /// \cond SKIP_IN_MANUAL
  // A front marched on another thread beside sweep() (Farthest_point_sampler_3's concurrent
  // insertions), on nodes that the sweep neither reads nor writes -- the caller's promise. It
  // has its own queue, and keeps every word and stamp it overwrites, so that it can be undone.
  class Separate_front
  {
    friend class Fast_marching_3;
    struct Overwritten
    {
      Node node;
      std::uint32_t stamp;
      Word word;
    };
    internal::Bucket_queue<Node> queue_;
    std::vector<Node> nodes_;
    std::vector<Overwritten> overwritten_;
    std::vector<std::pair<Node, typename Domain::FT> > seeds_;
    std::size_t visits_ = 0;
    std::uint32_t clock_ = 0; // its own stamps
  };

  // Readies `front` before it and a sweep start (on this thread). The front skips repeated
  // updates as sweep() does, on a clock of its own started at the solver's, its seeds sharing the
  // first stamp: the sweep beside it ticks the solver's clock through the same values, but a skip
  // compares the stamps of two nodes of one label, so never a stamp of one march with one of the
  // other; afterwards the solver's clock goes on above both. It is kept below 2^31, away from its
  // wrap, which would clear the stamps under the other front.
  void open_separate_front(Separate_front& front)
  {
    prepare_sweep();
    if (clock_ >= std::uint32_t(1) << 31) clear_stamps();
    front.clock_ = tick();
    front.queue_.reset(0.5 * h_ * min_speed_);
    front.overwritten_.clear();
    front.visits_ = 0;
  }

  // Seeds a source at `p` into `front` (as add_source()) and marches it to completion; any thread.
  template <class Visitor>
  void march_separate_front(Separate_front& front, const Point_3& p, Label label, Visitor&& on_lowered)
  {
    CGAL_precondition(label < null_label_field && order_ == Fmm_order::first);
    try {
      front.seeds_.clear();
      domain_.nodes_around(p, domain_.source_radius(), std::back_inserter(front.seeds_));
      for (const auto& nd : front.seeds_) {
        const Stored_time t = stored_time(Time(nd.second) * Time(domain_.speed(nd.first)));
        const Word w = state_[nd.first].load(std::memory_order_relaxed);
        if (!(t < time_of_bits(std::uint32_t(w)))) continue;
        overwrite(front, nd.first, w, pack(t, label) | queued_bit, front.clock_);
        if (!(w & queued_bit)) front.queue_.push(nd.first, front.queue_.bucket_of(t));
      }
      std::int64_t bucket;
      auto push = [&](Node m, std::int64_t b) { front.queue_.push(m, b); };
      while (front.queue_.pop_bucket(front.nodes_, bucket))
        for (std::size_t i = 0; i < front.nodes_.size(); ++i) {
          prefetch_ahead(front.nodes_, i, front.nodes_.size());
          front.visits_ += visit<Visit::separate>(front.nodes_[i], front.queue_, push, on_lowered, &front);
        }
    } catch (...) {
      restore_overwritten(front); // its own nodes only: the clock is the sweep's, still running
      throw;
    }
  }

  // Restores every node `front` changed (on this thread, once it and the sweep beside it ended);
  // does nothing more when it was undone already.
  void undo_separate_front(Separate_front& front)
  {
    restore_overwritten(front);
    clock_after(front);
  }

  // Keeps what `front` did: its visits count as the sweep's.
  void close_separate_front(Separate_front& front)
  {
    updates_ += front.visits_;
    front.overwritten_.clear();
    clock_after(front);
  }

  // The smallest and the largest speed of the domain (scanned once, again after reset()).
  std::pair<double, double> speed_range()
  {
    prepare_sweep();
    return {min_speed_, max_speed_};
  }
  /// \endcond

  /// \name Access
  /// @{
  Time time(Node n) const { return Time(state(n).t); }
  Label label(Node n) const { return state(n).label; }
  /// A copy of the times of all nodes, in node order.
  std::vector<Time> times() const
  {
    std::vector<Time> t(state_.size());
    for (std::size_t i = 0; i < state_.size(); ++i) t[i] = Time(state(Node(i)).t);
    return t;
  }
  const Domain& domain() const { return domain_; }
  Fmm_order order() const { return order_; }
  /// Total number of nodes that left the narrow band since construction.
  std::size_t number_of_accepted_nodes() const { return updates_; }
  /// \cond SKIP_IN_MANUAL
  // For tests: moves the clock of sweep()'s stamps forward to `ticks_left` ticks before it wraps
  // around (stamps stay below the clock, so nothing changes but when the wrap comes).
  void advance_stamp_clock(std::uint32_t ticks_left)
  {
    clock_ = (std::max)(clock_, (std::numeric_limits<std::uint32_t>::max)() - ticks_left);
  }
  /// \endcond

  /// Bytes held per node by the solver state (the narrow band and the stamps of `sweep()` not included).
  static constexpr std::size_t bytes_per_node() { return sizeof(State) + (mutable_heap ? sizeof(Handle) : 0); }
  /// Bytes held by the solver's per-node arrays (states, handles, in-heap bits, the stamps of `sweep()`).
  std::size_t memory_bytes() const
  {
    return state_.capacity() * sizeof(Word) + handle_.capacity() * sizeof(Handle) + in_heap_.capacity() / 8 +
           stamps_.capacity() * sizeof(std::uint32_t);
  }
  /// @}

private:
  static constexpr Stored_time stored_infinity() { return std::numeric_limits<Stored_time>::infinity(); }
  static constexpr std::uint32_t infinity_bits = 0x7F800000u; // of +infinity as a float
  // A sweep bucket of this many nodes or more goes by blocks, and on several threads with Parallel_tag.
  static constexpr std::size_t large_bucket = 8192;
  // Times are stored as floats, -0 as +0 (times compare as their bits).
  static Stored_time stored_time(Time t) { return Stored_time(t + 0.0); }

  // The scans of the first sweep: the smallest speed (the bucket width), the largest, and the stamps.
  void prepare_sweep()
  {
    if (!(min_speed_ > 0)) {
      double min_speed = std::numeric_limits<double>::infinity(), max_speed = 0;
      for (Node n = 0; n < Node(state_.size()); ++n) {
        min_speed = (std::min)(min_speed, double(domain_.speed(n)));
        max_speed = (std::max)(max_speed, double(domain_.speed(n)));
      }
      min_speed_ = std::isfinite(min_speed) ? min_speed : 1.0;
      max_speed_ = max_speed > 0 ? max_speed : 1.0;
    }
    if (stamps_.size() != state_.size()) {
      internal::Large_vector<std::atomic<std::uint32_t> >(state_.size()).swap(stamps_);
      clear_stamps(); // zero: no update recorded, so nothing skipped
    }
  }

  // How a visit reads and writes: alone (skipping repeated updates); with other threads on the
  // same nodes (atomic read-modify-writes, one shared stamp, no skipping); or as a separate front
  // (alone on its nodes, skipping on its own clock, every overwritten word and stamp kept).
  enum class Visit { sequential, concurrent, separate };

  // After a separate front and the sweep beside it: the clock goes on later than every stamp either gave.
  void clock_after(const Separate_front& front)
  {
    clock_ = (std::max)(clock_, front.clock_) + 1;
    sharing_ = false;
  }

  void restore_overwritten(Separate_front& front)
  {
    for (auto it = front.overwritten_.rbegin(); it != front.overwritten_.rend(); ++it) {
      state_[it->node].store(it->word, std::memory_order_relaxed);
      stamps_[it->node].store(it->stamp, std::memory_order_relaxed);
    }
    front.overwritten_.clear();
  }

  // A separate front's write of a node's state and stamp, the old ones kept.
  void overwrite(Separate_front& front, Node m, Word old, Word now, std::uint32_t stamp)
  {
    front.overwritten_.push_back({m, stamps_[m].load(std::memory_order_relaxed), old});
    state_[m].store(now, std::memory_order_relaxed);
    stamps_[m].store(stamp, std::memory_order_relaxed);
  }

  // One visit of a sweep: n's queued bit is cleared before its state is read (so that a lowering
  // after the read queues n again), then every neighbour its front reaches earlier is lowered,
  // queued and pushed (to the bucket of its new time) unless already queued in that bucket.
  // Returns whether n was due.
  template <Visit mode, class Push, class Visitor>
  bool visit(Node n, const internal::Bucket_queue<Node>& queue, Push& push, Visitor& on_lowered,
             Separate_front* front = nullptr)
  {
    constexpr bool concurrent = mode == Visit::concurrent, skipping = !concurrent;
    Word w;
    if constexpr (concurrent)
      w = state_[n].fetch_and(~queued_bit, std::memory_order_acq_rel);
    else {
      w = state_[n].load(std::memory_order_relaxed);
      state_[n].store(w & ~queued_bit, std::memory_order_relaxed);
    }
    if (!(w & queued_bit)) return false; // visited since it was queued
    on_lowered(n);
    const std::uint32_t n_bits = std::uint32_t(w), field = std::uint32_t(w >> 32) & null_label_field;
    const std::uint32_t n_stamp = stamps_[n].load(std::memory_order_relaxed);
    Node around[6];
    domain_.neighbors(n, around);
    for (int d = 0; d < 6; ++d) {
      const Node m = around[d];
      if (m == Domain::null_node()) continue;
      Word current = state_[m].load(std::memory_order_relaxed);
      while (std::uint32_t(current) > n_bits) { // times as bits: later than n
        const bool same_label = (std::uint32_t(current >> 32) & null_label_field) == field;
        // m was updated (or seeded) after n last changed: the update would not lower it.
        if (skipping && same_label && stamps_[m].load(std::memory_order_relaxed) > n_stamp) break;
        const Stored_time t = Stored_time(solve_first_order_field(m, field));
        const Stored_time old = time_of_bits(std::uint32_t(current));
        if (!(t < old)) {
          if constexpr (mode == Visit::separate) {
            if (same_label) overwrite(*front, m, current, current, ++front->clock_);
          } else if (skipping && same_label)
            stamp(m);
          break;
        }
        const Word lowered = Word(bits_of(t)) | (Word(field) << 32) | queued_bit;
        if constexpr (concurrent) {
          if (!state_[m].compare_exchange_weak(current, lowered, std::memory_order_acq_rel)) continue; // solve again
          stamps_[m].store(shared_stamp_, std::memory_order_relaxed);
        } else if constexpr (mode == Visit::separate)
          overwrite(*front, m, current, lowered, ++front->clock_);
        else {
          state_[m].store(lowered, std::memory_order_relaxed);
          stamp(m);
        }
        const std::int64_t b = queue.clamped_bucket_of(t);
        if (!(current & queued_bit) || queue.clamped_bucket_of(old) != b) push(m, b);
        break;
      }
    }
    return true;
  }

  // A visit reads the states, stamps and neighbour records of a node and of its neighbours, which
  // with many fronts lie all over the band: fetched ahead (16 and 8 visits), the misses overlap
  // (1.35-1.6x faster sweeps from 10 and 1000 sources; doc/Intrinsic_simplification/benchmarks.md).
  void prefetch_ahead(const std::vector<Node>& nodes, std::size_t i, std::size_t end) const
  {
    if (i + 16 < end) prefetch_node(nodes[i + 16]);
    if (i + 8 < end) {
      Node around[6];
      domain_.neighbors(nodes[i + 8], around);
      for (int d = 0; d < 6; ++d)
        if (around[d] != Domain::null_node()) prefetch_node(around[d]);
    }
  }
  void prefetch_node(Node n) const
  {
    internal::prefetch(&state_[n]);
    internal::prefetch(&stamps_[n]);
    if constexpr (internal::has_prefetch<Domain>::value) domain_.prefetch(n);
  }

  void push_or_decrease(Node n, Stored_time t)
  {
    if constexpr (mutable_heap) {
      if (!in_heap_[n])
        handle_[n] = heap_.push(Entry(t, n));
      else
        heap_.increase(handle_[n], Entry(t, n)); // "increase" toward the top: the time went down
    } else
      heap_.push(Entry(t, n));
    in_heap_[n] = true;
  }

  // Update stamps (sweep()): when a node was last lowered or updated with its own label, on one
  // clock (zero: never). A node's last lowering is no later than its stamp, and its time is then
  // at most what an update gives, so an update of m from n may be skipped when m's stamp is later
  // than n's: m was updated after n last changed. Lowerings that are not updates in that order --
  // seeds (their time is set) and the lowerings of a parallel bucket -- share one stamp until the
  // next tick, so that none of them skips another; the shared stamp is later than every stamp
  // before it and earlier than every one after. When the clock wraps all are cleared.
  std::uint32_t tick()
  {
    if (clock_ == (std::numeric_limits<std::uint32_t>::max)()) clear_stamps();
    sharing_ = false;
    return ++clock_;
  }
  std::uint32_t shared_stamp()
  {
    if (!sharing_) {
      shared_stamp_ = tick();
      sharing_ = true;
    }
    return shared_stamp_;
  }
  void stamp(Node m) { stamps_[m].store(tick(), std::memory_order_relaxed); }
  void clear_stamps()
  {
    for (auto& st : stamps_) st.store(0, std::memory_order_relaxed);
    clock_ = 0;
    sharing_ = false;
  }

  // A handle is never compared: a default-constructed one may be a singular iterator (d_ary_heap).
  bool is_final(Node n) const { return !in_heap_[n]; }

  // Upwind solution of sum_axes alpha_k (t - b_k)^2 = (F h)^2 at node m for the front of label l:
  // only neighbours reached by that front count, so that T is the minimum over the sources of each
  // source's own distance, and a new source changes nothing outside its Voronoi cell.
  Time solve(Node m, Label l) const
  {
    if (order_ == Fmm_order::first) return solve_first_order(m, l);
    struct Axis { Time a, alpha, b; };
    Axis axes[3];
    int count = 0;
    Node around[6];
    domain_.neighbors(m, around);
    auto time_of = [&](Node k) {
      if (k == Domain::null_node()) return infinity();
      const State st = state(k);
      return st.label != l ? infinity() : Time(st.t);
    };
    for (int axis = 0; axis < 3; ++axis) {
      const Node lo = around[2 * axis], hi = around[2 * axis + 1];
      const Time tlo = time_of(lo), thi = time_of(hi);
      const bool use_lo = tlo <= thi;
      const Node up = use_lo ? lo : hi;
      const Time a = use_lo ? tlo : thi;
      if (a == infinity()) continue;
      Axis ax{a, 1, a};
      if (order_ == Fmm_order::second && is_final(up)) {
        const Node up2 = domain_.neighbor(up, use_lo ? 2 * axis : 2 * axis + 1);
        const Time t2 = time_of(up2);
        if (t2 <= a && is_final(up2)) ax = Axis{a, Time(2.25), (4 * a - t2) / 3};
      }
      axes[count++] = ax;
    }
    if (count == 0) return infinity();
    // Sort the (at most three) axes by upwind time.
    if (count > 1 && axes[1].a < axes[0].a) std::swap(axes[0], axes[1]);
    if (count > 2) {
      if (axes[2].a < axes[1].a) std::swap(axes[1], axes[2]);
      if (axes[1].a < axes[0].a) std::swap(axes[0], axes[1]);
    }
    const Time fh = Time(domain_.speed(m)) * h_;
    Time A = 0, B = 0, C = -fh * fh, t = infinity();
    for (int k = 0; k < count; ++k) {
      A += axes[k].alpha;
      B += axes[k].alpha * axes[k].b;
      C += axes[k].alpha * axes[k].b * axes[k].b;
      const Time disc = B * B - A * C;
      if (disc < 0) break; // keep the solution over the previous axes
      t = (B + std::sqrt(disc)) / A;
      if (k + 1 == count || t <= axes[k + 1].a) break;
    }
    return t;
  }

  // The first-order update with two data-dependent branches (the hot path: the upwind choices and
  // the sorting network are selects). The quadratic of solve() over one, two, three axes.
  Time solve_first_order(Node m, Label l) const
  {
    return solve_first_order_field(m, l == null_label() ? null_label_field : std::uint32_t(l));
  }
  // Same on raw words: `field` is the label as stored. A missing neighbour reads m itself, whose
  // label is not the front's when m is being updated by it (and its time is larger anyway).
  Time solve_first_order_field(Node m, std::uint32_t field) const
  {
    Node around[6];
    domain_.neighbors(m, around);
    auto bits_toward = [&](Node k) -> std::uint32_t {
      const Word w = state_[k == Domain::null_node() ? m : k].load(std::memory_order_relaxed);
      return (k != Domain::null_node() && (std::uint32_t(w >> 32) & null_label_field) == field) ? std::uint32_t(w) : infinity_bits;
    };
    // Non-negative floats order as their bits: the minimum per axis on integers.
    Time a = Time(time_of_bits((std::min)(bits_toward(around[0]), bits_toward(around[1]))));
    Time b = Time(time_of_bits((std::min)(bits_toward(around[2]), bits_toward(around[3]))));
    Time c = Time(time_of_bits((std::min)(bits_toward(around[4]), bits_toward(around[5]))));
    // Sort a <= b <= c.
    const Time lo = (std::min)(a, b), hi = (std::max)(a, b);
    b = (std::max)(lo, (std::min)(hi, c));
    a = (std::min)(lo, c);
    c = (std::max)(hi, c);
    const Time fh = Time(domain_.speed(m)) * h_;
    const Time t1 = a + fh; // one axis (infinity when no neighbour of the front)
    if (t1 <= b) return t1;
    const Time s2 = a + b, t2 = (s2 + std::sqrt((std::max)(Time(0), 2 * fh * fh - (a - b) * (a - b)))) / 2;
    if (t2 <= c) return t2;
    const Time s3 = s2 + c, q3 = a * a + b * b + c * c - fh * fh;
    return (s3 + std::sqrt((std::max)(Time(0), s3 * s3 - 3 * q3))) / 3;
  }

  const Domain& domain_;
  Fmm_order order_;
  double h_;
  internal::Large_vector<std::atomic<Word> > state_;
  std::vector<Handle> handle_;
  std::vector<bool> in_heap_; // one bit per node
  Heap heap_;
  std::vector<std::pair<Node, typename Domain::FT> > scratch_;
  std::size_t updates_ = 0;
  double min_speed_ = 0, max_speed_ = 0; // the domain's smallest and largest speeds, scanned at the first sweep
  internal::Bucket_queue<Node> sweep_queue_; // sweep()'s, kept with its memory between sweeps
  std::vector<Node> sweep_nodes_;
  internal::Block_order_scratch<Node> sweep_blocks_; // order_by_block()'s, kept between sweeps
  internal::Large_vector<std::atomic<std::uint32_t> > stamps_; // sweep()'s, allocated at its first call
  std::uint32_t clock_ = 0, shared_stamp_ = 0;
  bool sharing_ = false; // shared_stamp_ is the stamp of the current seeds or parallel bucket
};

} // namespace Intrinsic_simplification
} // namespace CGAL

#endif // CGAL_INTRINSIC_SIMPLIFICATION_FAST_MARCHING_3_H

// Copyright (c) 2026 The Intrinsic_simplification developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_INTRINSIC_SIMPLIFICATION_FAST_MARCHING_3_H
#define CGAL_INTRINSIC_SIMPLIFICATION_FAST_MARCHING_3_H

#include <CGAL/Intrinsic_simplification/Mutable_heaps.h>
#include <CGAL/Intrinsic_simplification/errors.h>
#include <CGAL/Intrinsic_simplification/internal/Bucket_queue.h>
#include <CGAL/Intrinsic_simplification/internal/parallel.h>

#include <CGAL/number_utils.h>

#include <algorithm>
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

\brief Source-aware front propagation of the Eikonal equation `|grad T| = F` on a Cartesian
domain (virtual sources), multi-source and incremental.

Every node holds an arrival time `T`, the label of the source whose front reached it first, and
its *anchor*: the point the front saw it from in a straight line, with that point's own time. An
anchor is the source point itself, or a node where the shortest path bends. A front moving from a
node `n` to a neighbour `m` first tries `n`'s anchor `a`: `T(m) = T(a) + F |m - a|`, kept when the
straight segment from `m` to `a` stays inside the domain (a walk along the grid links toward `a`,
which stops at the first node already seen from `a` by the same front); otherwise the path bends at
`n`, which becomes `m`'s anchor: `T(m) = T(n) + F h`. (The any-angle rule of Theta* and of virtual
source propagation, Trettner, Bommes and Kobbelt 2021.) So wherever the straight segment from the
source stays inside the domain, `T` is the Euclidean distance (times `F`), whatever the grid
spacing, up to the rounding of single precision; where the path bends around the domain's boundary
`T` is the length of a polyline inside it, never shorter than the straight segment. With a speed
that varies, a segment costs its length times the mean of the speeds at its ends, and the bend at
`n` is taken whenever it is cheaper.

`time_at()` evaluates the distance at any point near a node from that node's anchor: the distance
of an input point, not of its nearest node.

Labels form a discrete geodesic Voronoi diagram. Seeding a new source into an existing state
propagates it only where it arrives earlier than the current `T`: the front stops at nodes of the
neighbouring cells, so an insertion costs time proportional to the nodes it changes, not to the
domain.

`propagate()` marches in exact time order with a heap of `HeapSelector`; `sweep()` takes time
buckets of half a spacing, a node being visited again whenever its time drops after a visit (a
label-correcting sweep, no heap operation per node). Memory: 16 bytes per node (time, label,
anchor, anchor time), plus the heap handles (8 bytes per node) of a mutable heap used by
`propagate()`, and the narrow band.

\tparam Domain a model of `FastMarchingDomain` (for instance `Offset_band_grid_3`)
\tparam HeapSelector a heap selector of `Mutable_heaps.h` for `propagate()`
*/
template <class Domain, class HeapSelector = Default_heap_selector>
class Fast_marching_3
{
public:
  /// \name Types
  /// @{
  typedef typename Domain::Node Node;
  typedef typename Domain::Point_3 Point_3;
  /// Times are returned as `double`, stored as `float` (relative precision 6e-8).
  typedef double Time;
  typedef std::uint32_t Label;
  /// @}

  static constexpr Label null_label() { return (std::numeric_limits<Label>::max)(); }
  static constexpr Time infinity() { return std::numeric_limits<Time>::infinity(); }

private:
  static_assert(sizeof(Node) <= 4, "Fast_marching_3 packs node indices in 32 bits");
  // A node's state. `anchor` is a node index, or source_bit | the index of a source point.
  struct State
  {
    float t;
    std::uint32_t label; // the label in 31 bits, and sweep()'s "queued" bit on top
    std::uint32_t anchor;
    float anchor_t; // negative (its sign bit) when the segment to the anchor cut a corner of the cells
  };
  static constexpr std::uint32_t queued_bit = 0x80000000u, label_mask = 0x7FFFFFFFu;
  static constexpr std::uint32_t null_label_field = label_mask;
  static constexpr std::uint32_t source_bit = 0x80000000u;
  struct Source
  {
    double p[3];
    double speed;
  };

  // A heap entry packs the time's bits above the node index: times are >= 0, so their IEEE bits
  // order as unsigned integers (then smaller node first on ties, for reproducibility).
  struct Entry
  {
    std::uint64_t key;
    Entry(float t, Node n) : key((std::uint64_t(bits_of(t)) << 32) | std::uint64_t(n)) {}
    float time() const { return time_of_bits(std::uint32_t(key >> 32)); }
    Node node() const { return Node(key & 0xFFFFFFFFu); }
  };
  struct Later // strict "a after b": the top is the smallest key
  {
    bool operator()(const Entry& a, const Entry& b) const { return a.key > b.key; }
  };
  static std::uint32_t bits_of(float t)
  {
    std::uint32_t b;
    std::memcpy(&b, &t, sizeof b);
    return b;
  }
  static float time_of_bits(std::uint32_t b)
  {
    float t;
    std::memcpy(&t, &b, sizeof t);
    return t;
  }
  typedef typename HeapSelector::template heap<Entry, Later> Heap;
  // A mutable heap lowers an entry through its handle; an immutable one gets a second entry,
  // and the stale one is skipped when it reaches the top.
  static constexpr bool mutable_heap =
      !std::is_void<decltype(std::declval<Heap&>().push(std::declval<const Entry&>()))>::value;
  template <class H, bool M> struct Handle_of { typedef typename H::handle_type type; };
  template <class H> struct Handle_of<H, false> { struct type {}; };
  typedef typename Handle_of<Heap, mutable_heap>::type Handle;

public:
  /// \name Creation
  /// @{
  explicit Fast_marching_3(const Domain& domain)
    : domain_(domain), h_(double(domain.spacing())), state_(domain.number_of_nodes())
  {
    clear_states();
    scan_speeds();
  }
  /// @}

  /// Sets every time to infinity and every label to `null_label()`, forgets the sources, and reads
  /// the domain's speeds again.
  void reset()
  {
    heap_.clear();
    clear_states();
    std::fill(handle_.begin(), handle_.end(), Handle());
    in_heap_.assign(in_heap_.size(), false);
    sources_.clear();
    scan_speeds();
  }

  /// \name Sources
  /// @{

  /*!
  Lowers the time of `node` to `t` with label `label` if `t` is smaller than its current time,
  and puts it in the narrow band; the node is its own anchor. Returns whether the time was lowered.
  \throws Invalid_input when `t` is not >= 0 (NaN included) or `label` is neither `null_label()`
  nor below 2^31 - 1.
  */
  bool seed(Node node, Time t, Label label)
  {
    check_seed(t, label, "seed");
    return lower_seed(node, float(t + 0.0), label, std::uint32_t(node), float(t + 0.0));
  }

  /*!
  Seeds a source at `p`: every node within `radius` of `p` gets the time `F |node - p|` where
  this is smaller than its time, and `p` itself as its anchor, so that the front goes on with
  straight-line distances from `p`. `radius` defaults to `domain.source_radius()`, the radius
  within which segments from `p` stay inside the domain; it must reach at least one node. Returns
  the number of seeded nodes.
  \throws Invalid_input when no node lies within `radius` of `p`, or on a bad label (see `seed()`).
  */
  std::size_t add_source(const Point_3& p, Label label, double radius = 0)
  {
    check_seed(0, label, "add_source");
    if (radius <= 0) radius = double(domain_.source_radius());
    scratch_.clear();
    domain_.nodes_around(p, radius, std::back_inserter(scratch_));
    if (scratch_.empty())
      throw Invalid_input("Fast_marching_3::add_source(): no domain node within " + std::to_string(radius) +
                          " of the source; the source must lie inside the domain.");
    if (sources_.size() >= std::size_t(label_mask))
      throw Invalid_input("Fast_marching_3::add_source(): more than 2^31 - 1 sources since the last reset().");
    // The source's speed: that of its nearest node.
    const auto nearest = std::min_element(scratch_.begin(), scratch_.end(),
                                          [](const auto& a, const auto& b) { return a.second < b.second; });
    sources_.push_back(Source{{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())},
                              double(domain_.speed(nearest->first))});
    const std::uint32_t anchor = source_bit | std::uint32_t(sources_.size() - 1);
    std::size_t seeded = 0;
    for (const auto& nd : scratch_) {
      const double f = uniform_speed_ ? speed_ : 0.5 * (sources_.back().speed + double(domain_.speed(nd.first)));
      seeded += lower_seed(nd.first, float(double(nd.second) * f), label, anchor, 0.f);
    }
    return seeded;
  }
  /// @}

  /*!
  Marches the narrow band in time order until it is empty. `on_lowered(node)` is called each time
  a node leaves the narrow band with a lowered time. Returns the number of nodes that left it.
  */
  template <class Visitor>
  std::size_t propagate(Visitor&& on_lowered)
  {
    if (in_heap_.size() != state_.size()) in_heap_.assign(state_.size(), false);
    if (mutable_heap && handle_.size() != state_.size()) handle_.assign(state_.size(), Handle());
    for (Node n : pending_) { // seeds queued for a sweep
      state_[n].label &= ~queued_bit;
      push_or_decrease(n, state_[n].t);
    }
    pending_.clear();
    std::size_t accepted = 0;
    while (!heap_.empty()) {
      const Entry top = heap_.top();
      heap_.pop();
      const Node n = top.node();
      if (!mutable_heap && top.time() != state_[n].t) continue; // stale duplicate
      in_heap_[n] = false;
      ++accepted;
      on_lowered(n);
      relax_neighbors(n, [&](Node m, float, float t) { push_or_decrease(m, t); }, [](Node, Node) {});
    }
    accepted_ += accepted;
    return accepted;
  }

  /// Same as `propagate(visitor)` with a visitor that does nothing.
  std::size_t propagate() { return propagate([](Node) {}); }

  /*!
  Marches the seeded fronts to completion like `propagate()`, taking the narrow band in time
  buckets of half a spacing (times the smallest speed), a bucket's nodes in the order they were
  queued; a node is visited again whenever its time drops after a visit. No heap operation per
  node: the faster march of a farthest point sampling. The result is the same as `propagate()`'s
  up to the order of ties, which may change a time by a rounding or a label at a bisector.
  `on_lowered(node)` is called at every visit; `on_reached(m, n)` whenever the front of a visited
  node `n` reaches a neighbour `m` of another label without lowering it (the nodes just across the
  bisector of two cells: a point near `m` may still be nearer to `n`'s source, see
  `time_at_from()`). If a visitor throws, the queued marks are cleared before the exception
  leaves. Returns the number of visits.
  */
  template <class Visitor, class Reached>
  std::size_t sweep(Visitor&& on_lowered, Reached&& on_reached)
  {
    queue_.reset(0.5 * h_ * min_speed_);
    for (Node n : pending_) queue_.push(n, queue_.bucket_of(state_[n].t));
    pending_.clear();
    std::size_t visits = 0;
    std::int64_t bucket;
    try {
      while (queue_.pop_bucket(bucket_nodes_, bucket))
        for (std::size_t i = 0; i < bucket_nodes_.size(); ++i) {
          const Node n = bucket_nodes_[i];
          State& s = state_[n];
          if (!(s.label & queued_bit)) continue; // visited since it was queued
          s.label &= ~queued_bit;
          ++visits;
          on_lowered(n);
          relax_neighbors(n, [&](Node m, float old, float t) {
            State& sm = state_[m];
            const std::int64_t b = queue_.clamped_bucket_of(t);
            if (!(sm.label & queued_bit) || queue_.clamped_bucket_of(old) != b) queue_.push(m, b);
            sm.label |= queued_bit;
          }, on_reached);
        }
    } catch (...) {
      for (auto& s : state_) s.label &= ~queued_bit;
      throw;
    }
    accepted_ += visits;
    return visits;
  }

  /// Same as `sweep(on_lowered, on_reached)` without `on_reached`.
  template <class Visitor>
  std::size_t sweep(Visitor&& on_lowered) { return sweep(on_lowered, [](Node, Node) {}); }
  /// Same as `sweep(on_lowered, on_reached)` with visitors that do nothing.
  std::size_t sweep() { return sweep([](Node) {}); }

  /// \name Access
  /// @{
  Time time(Node n) const { return Time(state_[n].t); }
  Label label(Node n) const
  {
    const std::uint32_t l = state_[n].label & label_mask;
    return l == null_label_field ? null_label() : Label(l);
  }
  /*!
  The distance at `p`, a point within a grid cell of node `n` (an input point and its home node):
  the time of `n`'s anchor plus the straight distance from the anchor to `p`, times the speed.
  Infinity when `n` was not reached.
  */
  Time time_at(const Point_3& p, Node n) const { return time_at_from(p, n); }
  /// Same as `time_at()`, from the anchor of node `from` (for instance a neighbour of `p`'s node).
  Time time_at_from(const Point_3& p, Node n) const
  {
    const State& s = state_[n];
    if (!(s.t < std::numeric_limits<float>::infinity())) return infinity();
    double a[3];
    anchor_point(s.anchor, a);
    const double d = std::sqrt(square(CGAL::to_double(p.x()) - a[0]) + square(CGAL::to_double(p.y()) - a[1]) +
                               square(CGAL::to_double(p.z()) - a[2]));
    if (uniform_speed_) return double(std::abs(s.anchor_t)) + speed_ * d;
    // The node's time, plus the difference of the straight distances at the node's speed.
    const Point_3 q = domain_.position(n);
    const double dn = std::sqrt(square(CGAL::to_double(q.x()) - a[0]) + square(CGAL::to_double(q.y()) - a[1]) +
                                square(CGAL::to_double(q.z()) - a[2]));
    return (std::max)(0.0, double(s.t) + double(domain_.speed(n)) * (d - dn));
  }
  /// A copy of the times of all nodes, in node order.
  std::vector<Time> times() const
  {
    std::vector<Time> t(state_.size());
    for (std::size_t i = 0; i < state_.size(); ++i) t[i] = Time(state_[i].t);
    return t;
  }
  const Domain& domain() const { return domain_; }
  /// Total number of nodes that left the narrow band (or were visited by `sweep()`) since construction.
  std::size_t number_of_accepted_nodes() const { return accepted_; }
  /// The number of straight-segment tests that failed (a path bent at a node) since construction.
  std::size_t number_of_bends() const { return bends_; }
  /// Bytes held per node by the solver state (heap handles and narrow band not included).
  static constexpr std::size_t bytes_per_node() { return sizeof(State); }
  /// Bytes held by the solver's per-node arrays and its sources.
  std::size_t memory_bytes() const
  {
    return state_.capacity() * sizeof(State) + handle_.capacity() * sizeof(Handle) + in_heap_.capacity() / 8 +
           sources_.capacity() * sizeof(Source);
  }
  /// @}

private:
  static double square(double x) { return x * x; }

  void clear_states()
  {
    for (auto& s : state_) s = State{std::numeric_limits<float>::infinity(), null_label_field, 0, 0.f};
    pending_.clear();
  }

  // The smallest speed (the bucket width) and whether the speed is the same everywhere.
  void scan_speeds()
  {
    double lo = std::numeric_limits<double>::infinity(), hi = 0;
    for (Node n = 0; n < Node(state_.size()); ++n) {
      const double f = double(domain_.speed(n));
      lo = (std::min)(lo, f);
      hi = (std::max)(hi, f);
    }
    if (!std::isfinite(lo)) lo = hi = 1;
    min_speed_ = lo;
    uniform_speed_ = lo == hi;
    speed_ = lo;
  }

  void check_seed(Time t, Label label, const char* who) const
  {
    if (!(t >= 0))
      throw Invalid_input(std::string("Fast_marching_3::") + who + "(): time " + std::to_string(t) +
                          " is not >= 0; arrival times are non-negative.");
    if (label != null_label() && label >= null_label_field)
      throw Invalid_input(std::string("Fast_marching_3::") + who + "(): label " + std::to_string(label) +
                          " is too large; labels are below 2^31 - 1.");
  }

  bool lower_seed(Node n, float t, Label label, std::uint32_t anchor, float anchor_t)
  {
    State& s = state_[n];
    if (!(t < s.t)) return false;
    const bool queued = s.label & queued_bit;
    s = State{t, (label == null_label() ? null_label_field : label) | queued_bit, anchor, anchor_t};
    if (!queued) pending_.push_back(n);
    return true;
  }

  void anchor_point(std::uint32_t anchor, double a[3]) const
  {
    if (anchor & source_bit) {
      const Source& s = sources_[anchor & ~source_bit];
      a[0] = s.p[0], a[1] = s.p[1], a[2] = s.p[2];
    } else {
      const Point_3 q = domain_.position(Node(anchor));
      a[0] = CGAL::to_double(q.x()), a[1] = CGAL::to_double(q.y()), a[2] = CGAL::to_double(q.z());
    }
  }

  // Offers every neighbour m of n the time through n's anchor (when m sees it) or through n, and
  // calls lowered(m, old time, new time) for each one lowered.
  template <class Lowered, class Reached>
  void relax_neighbors(Node n, Lowered&& lowered, Reached&& reached)
  {
    const State s = state_[n];
    const std::uint32_t label = s.label & label_mask;
    double a[3];
    anchor_point(s.anchor, a);
    const Point_3 pn = domain_.position(n);
    const double xn[3] = {CGAL::to_double(pn.x()), CGAL::to_double(pn.y()), CGAL::to_double(pn.z())};
    const double fn = uniform_speed_ ? speed_ : double(domain_.speed(n));
    Node around[6];
    domain_.neighbors(n, around);
    for (int d = 0; d < 6; ++d) {
      const Node m = around[d];
      if (m == Domain::null_node()) continue;
      const State& sm = state_[m];
      // Seen from the same anchor by the same front: the same time.
      if ((sm.label & label_mask) == label && sm.anchor == s.anchor) continue;
      double xm[3] = {xn[0], xn[1], xn[2]};
      xm[d >> 1] += (d & 1) ? h_ : -h_;
      const double fm = uniform_speed_ ? speed_ : double(domain_.speed(m));
      const double through_n = double(s.t) + (uniform_speed_ ? speed_ : 0.5 * (fn + fm)) * h_;
      const float old = sm.t;
      float t;
      std::uint32_t anchor;
      float anchor_t;
      double through_anchor;
      Sight sight = Sight::none;
      if (uniform_speed_) {
        through_anchor = double(std::abs(s.anchor_t)) +
                         speed_ * std::sqrt(square(xm[0] - a[0]) + square(xm[1] - a[1]) + square(xm[2] - a[2]));
        if (float(through_anchor) < old) sight = sees(m, xm, a, s.anchor, label, nullptr);
      } else { // the speed integrated over the cells the segment crosses
        double integral = 0;
        sight = sees(m, xm, a, s.anchor, label, &integral);
        through_anchor = double(std::abs(s.anchor_t)) + integral;
      }
      if (sight != Sight::none && float(through_anchor) < old && (uniform_speed_ || through_anchor <= through_n)) {
        t = float(through_anchor), anchor = s.anchor;
        anchor_t = sight == Sight::clear ? std::abs(s.anchor_t) : -std::abs(s.anchor_t);
      } else if (float(through_n) < old) {
        if (float(through_anchor) < old) ++bends_;
        t = float(through_n), anchor = std::uint32_t(n), anchor_t = s.t;
      } else {
        if ((sm.label & label_mask) != label) reached(m, n);
        continue;
      }
      State& w = state_[m];
      w.t = t;
      w.label = label | (w.label & queued_bit);
      w.anchor = anchor;
      w.anchor_t = anchor_t;
      lowered(m, old, t);
    }
  }

  // Whether the straight segment from m (at xm) to the anchor `anchor` at `a` stays inside the
  // domain: a walk along the grid links through the cells the segment crosses (each node the
  // centre of a cube of side h), which succeeds at the anchor's cell, or at the first node seen
  // clearly from the same anchor by the same front (its own segment, verified when it was set,
  // lies within a cell of this one), and fails at a missing link. The cells are a staircase of the
  // band's smooth boundary: in m's own cell, a segment cutting a corner of the staircase goes on
  // through the face it crosses next along another axis, if it runs outside the cells for less
  // than half a spacing; m is then seen, not clearly, and no later walk stops at it (so that such
  // cuts never chain along the boundary).
  enum class Sight { none, cut_corner, clear };
  // With `integral`, the walk goes on to the anchor's cell and adds up the speed of every cell
  // times the length of the segment in it.
  Sight sees(Node m, const double xm[3], const double a[3], std::uint32_t anchor, std::uint32_t label,
             double* integral) const
  {
    double next[3], step[3];
    int dir[3];
    const double length = std::sqrt(square(a[0] - xm[0]) + square(a[1] - xm[1]) + square(a[2] - xm[2]));
    if (!(length > 0)) return Sight::clear; // (an integral of 0)
    for (int k = 0; k < 3; ++k) {
      const double dk = (a[k] - xm[k]) / length; // unit direction
      if (dk == 0) {
        next[k] = step[k] = std::numeric_limits<double>::infinity();
        dir[k] = 0;
      } else {
        step[k] = h_ / std::abs(dk); // arc length between two crossings of this axis
        next[k] = 0.5 * step[k];     // to the first face of m's cell
        dir[k] = 2 * k + (dk > 0 ? 1 : 0);
      }
    }
    Sight sight = Sight::clear;
    Node current = m;
    double outside = 0; // the length of the segment outside the cells walked through
    double walked = 0; // where the segment entered the current cell
    auto add_cell = [&](double to) {
      if (integral) *integral += double(domain_.speed(current)) * (to - walked);
      walked = to;
    };
    for (;;) {
      int k = next[0] <= next[1] ? (next[0] <= next[2] ? 0 : 2) : (next[1] <= next[2] ? 1 : 2);
      if (next[k] >= length) { // in the anchor's cell
        add_cell(length);
        return sight;
      }
      Node ahead = domain_.neighbor(current, dir[k]);
      if (ahead == Domain::null_node()) {
        const int k2 = k == 0 ? (next[1] <= next[2] ? 1 : 2) : k == 1 ? (next[0] <= next[2] ? 0 : 2) : (next[0] <= next[1] ? 0 : 1);
        outside += next[k2] - next[k];
        if (!(outside <= 0.5 * h_) || next[k2] >= length) return Sight::none;
        ahead = domain_.neighbor(current, dir[k2]);
        if (ahead == Domain::null_node()) return Sight::none;
        k = k2;
        sight = Sight::cut_corner;
      }
      add_cell(next[k]);
      current = ahead;
      if (!(anchor & source_bit) && current == Node(anchor)) {
        add_cell(length);
        return sight;
      }
      const State& sc = state_[current];
      if (!integral && sc.anchor == anchor && (sc.label & label_mask) == label && !std::signbit(sc.anchor_t)) return sight;
      next[k] += step[k];
    }
  }

  void push_or_decrease(Node n, float t)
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

  const Domain& domain_;
  double h_;
  std::vector<State> state_;
  std::vector<Source> sources_;
  bool uniform_speed_ = true;
  double speed_ = 1, min_speed_ = 1;
  std::vector<Handle> handle_; // propagate()'s, allocated at its first call
  std::vector<bool> in_heap_;  // propagate()'s, one bit per node
  Heap heap_;
  std::vector<Node> pending_;  // seeded nodes not yet in a queue
  std::vector<std::pair<Node, typename Domain::FT> > scratch_;
  internal::Bucket_queue<Node> queue_; // sweep()'s, kept with its memory between sweeps
  std::vector<Node> bucket_nodes_;
  std::size_t accepted_ = 0, bends_ = 0;
};

} // namespace Intrinsic_simplification
} // namespace CGAL

#endif // CGAL_INTRINSIC_SIMPLIFICATION_FAST_MARCHING_3_H

// Copyright (c) 2026 The Intrinsic_simplification developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_INTRINSIC_SIMPLIFICATION_MUTABLE_HEAPS_H
#define CGAL_INTRINSIC_SIMPLIFICATION_MUTABLE_HEAPS_H

#include <CGAL/Intrinsic_simplification/internal/bits.h>

#include <boost/heap/d_ary_heap.hpp>
#include <boost/heap/fibonacci_heap.hpp>
#include <boost/heap/pairing_heap.hpp>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Intrinsic_simplification {

/*!
\ingroup PkgIntrinsicSimplificationRef
\name Mutable heap selectors

A heap selector maps a value type and a strict comparator to a model of the
`MutableHeap` concept: `Selector::heap<Value, Compare>` (the top is the element `t` for which
`Compare(t, u)` is false for every `u`, as in the Boost.Heap convention). The Fast Marching
narrow band and the farthest-point heap are parameterised by a selector, so that the heaps
of Boost.Heap can be swapped and compared.
*/
/// @{

/// `boost::heap::d_ary_heap` with the given arity, mutable.
template <unsigned Arity = 4>
struct D_ary_heap_selector
{
  template <class Value, class Compare>
  using heap = boost::heap::d_ary_heap<Value, boost::heap::arity<Arity>, boost::heap::mutable_<true>,
                                       boost::heap::compare<Compare> >;
};

/// `boost::heap::d_ary_heap` with the given arity, immutable: `Fast_marching_3` then inserts a
/// second entry instead of lowering one, and skips stale entries at the top. No handles: 8 bytes
/// per node less.
template <unsigned Arity = 4>
struct Lazy_d_ary_heap_selector
{
  template <class Value, class Compare>
  using heap = boost::heap::d_ary_heap<Value, boost::heap::arity<Arity>, boost::heap::compare<Compare> >;
};

/// `boost::heap::pairing_heap`.
struct Pairing_heap_selector
{
  template <class Value, class Compare>
  using heap = boost::heap::pairing_heap<Value, boost::heap::compare<Compare> >;
};

/// `boost::heap::fibonacci_heap`.
struct Fibonacci_heap_selector
{
  template <class Value, class Compare>
  using heap = boost::heap::fibonacci_heap<Value, boost::heap::compare<Compare> >;
};

namespace internal {

// A radix heap (Ahuja, Mehlhorn, Orlin and Tarjan, 1990) on the 64-bit `key` member of its values,
// smallest key on top. It is monotone: a pushed key below the last popped one is served as if it
// were equal to it. A Fast Marching narrow band is monotone up to rounding (a node's time is never
// below the time of the node whose acceptance updated it), so the heap pops in the right order;
// each element moves down at most 64 buckets, and pushes and pops touch contiguous vectors only,
// where a binary heap of a large narrow band makes cache misses at every level.
template <class Value>
class Radix_heap
{
public:
  typedef Value value_type;
  typedef std::size_t size_type;

  bool empty() const { return size_ == 0; }
  size_type size() const { return size_; }
  void clear()
  {
    for (auto& b : buckets_) b.clear();
    size_ = 0;
    last_ = 0;
  }
  void push(const Value& v)
  {
    if (size_ == 0) last_ = 0; // a new march (an incremental insertion) starts from any key
    buckets_[bucket_of(v.key)].push_back(v);
    ++size_;
  }
  const Value& top()
  {
    if (buckets_[0].empty()) refill();
    return buckets_[0].back();
  }
  void pop()
  {
    if (buckets_[0].empty()) refill();
    buckets_[0].pop_back();
    --size_;
  }

private:
  // Keys below the last pop go with it, in bucket 0 (the monotone clamp).
  int bucket_of(std::uint64_t key) const { return key <= last_ ? 0 : 64 - internal::count_leading_zeros64(key ^ last_); }
  // Moves the smallest nonempty bucket down around its minimum, which becomes the new last key.
  void refill()
  {
    int i = 1;
    while (buckets_[i].empty()) ++i;
    std::vector<Value>& b = buckets_[i];
    std::uint64_t smallest = b.front().key;
    for (const Value& v : b) smallest = v.key < smallest ? v.key : smallest;
    last_ = smallest < last_ ? last_ : smallest;
    for (const Value& v : b) buckets_[bucket_of(v.key)].push_back(v);
    b.clear();
  }

  std::vector<Value> buckets_[65];
  size_type size_ = 0;
  std::uint64_t last_ = 0;
};

} // namespace internal

/*!
\ingroup PkgIntrinsicSimplificationRef
A monotone radix heap on the 64-bit `key` member of its values, smallest key on top, without
handles (not a `MutableHeap`: `Fast_marching_3` uses it as a lazy heap, and it ignores `Compare`).
It needs pushes no smaller than the last pop, which a Fast Marching narrow band satisfies; used
by `intrinsic_simplify_point_set()` and `Fast_marching_density_checker`.
*/
struct Radix_heap_selector
{
  template <class Value, class Compare>
  using heap = internal::Radix_heap<Value>;
};

/// The default, chosen by measurement: the fastest of the mutable heaps on full-band sweeps (the
/// radix and lazy heaps, without handles, are faster still; `benchmark_geodesic_engine --heaps`,
/// figures in `doc/Intrinsic_simplification/benchmarks.md`).
typedef D_ary_heap_selector<4> Default_heap_selector;
/// @}

} // namespace Intrinsic_simplification
} // namespace CGAL

#endif // CGAL_INTRINSIC_SIMPLIFICATION_MUTABLE_HEAPS_H

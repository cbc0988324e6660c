// Copyright (c) 2026 The Intrinsic_simplification developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_INTRINSIC_SIMPLIFICATION_MUTABLE_HEAPS_H
#define CGAL_INTRINSIC_SIMPLIFICATION_MUTABLE_HEAPS_H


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
`Compare(t, u)` is false for every `u`, as in the Boost.Heap convention), or to a heap without
handles (`Lazy_d_ary_heap_selector`). The Fast Marching narrow band is parameterised by a
selector (`Fast_marching_3`, and `Farthest_point_sampler_3` for its solver), so that the heaps
of Boost.Heap can be swapped and compared; the sampler's heap of tiles is a 4-ary heap with
handles whatever the selector.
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

/// The default: a 4-ary heap with handles.
typedef D_ary_heap_selector<4> Default_heap_selector;
/// @}

} // namespace Intrinsic_simplification
} // namespace CGAL

#endif // CGAL_INTRINSIC_SIMPLIFICATION_MUTABLE_HEAPS_H

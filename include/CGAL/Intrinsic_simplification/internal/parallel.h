// Copyright (c) 2026 The Intrinsic_simplification developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_INTRINSIC_SIMPLIFICATION_INTERNAL_PARALLEL_H
#define CGAL_INTRINSIC_SIMPLIFICATION_INTERNAL_PARALLEL_H

#include <CGAL/for_each.h>
#include <CGAL/tags.h>

#include <boost/iterator/counting_iterator.hpp>
#include <boost/range/iterator_range.hpp>

#include <algorithm>
#include <cstddef>
#include <type_traits>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/parallel_sort.h>
#endif

namespace CGAL {
namespace Intrinsic_simplification {
namespace internal {

/// Calls `f(i)` for every `i` in `[0, n)`, in parallel with `Parallel_tag` (TBB).
template <class ConcurrencyTag, class Function>
void for_each_index(std::size_t n, const Function& f)
{
  auto indices = boost::make_iterator_range(boost::counting_iterator<std::size_t>(0),
                                            boost::counting_iterator<std::size_t>(n));
  CGAL::for_each<ConcurrencyTag>(indices, [&](std::size_t i) { f(i); return true; });
}

/// `std::sort`, or `tbb::parallel_sort` with `Parallel_tag`.
template <class ConcurrencyTag, class Iterator, class Less>
void sort(Iterator begin, Iterator end, Less less)
{
#ifdef CGAL_LINKED_WITH_TBB
  if (std::is_convertible<ConcurrencyTag, CGAL::Parallel_tag>::value) {
    tbb::parallel_sort(begin, end, less);
    return;
  }
#endif
  std::sort(begin, end, less);
}

/// Returns the heap memory freed by a construction to the system (glibc keeps the many small
/// per-task buffers of a parallel build mapped otherwise: 14 bytes per band node); no-op elsewhere.
inline void release_free_memory()
{
#if defined(__GLIBC__)
  malloc_trim(0);
#endif
}

} // namespace internal
} // namespace Intrinsic_simplification
} // namespace CGAL

#endif // CGAL_INTRINSIC_SIMPLIFICATION_INTERNAL_PARALLEL_H

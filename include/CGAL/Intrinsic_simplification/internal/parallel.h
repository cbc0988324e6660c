// Copyright (c) 2026 The Intrinsic_simplification developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_INTRINSIC_SIMPLIFICATION_INTERNAL_PARALLEL_H
#define CGAL_INTRINSIC_SIMPLIFICATION_INTERNAL_PARALLEL_H

#include <CGAL/tags.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>
#endif

namespace CGAL {
namespace Intrinsic_simplification {
namespace internal {

/// Calls `f(i)` for every `i` in `[0, n)`, in parallel with `Parallel_tag` (TBB, in chunks: no
/// per-index indirection, since the band build runs it over every node).
template <class ConcurrencyTag, class Function>
void for_each_index(std::size_t n, const Function& f)
{
#ifndef CGAL_LINKED_WITH_TBB
  static_assert(!std::is_convertible<ConcurrencyTag, CGAL::Parallel_tag>::value,
                "Parallel_tag is enabled but TBB is unavailable.");
#else
  if (std::is_convertible<ConcurrencyTag, CGAL::Parallel_tag>::value) {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n), [&](const tbb::blocked_range<std::size_t>& range) {
      for (std::size_t i = range.begin(); i != range.end(); ++i) f(i);
    });
    return;
  }
#endif
  for (std::size_t i = 0; i < n; ++i) f(i);
}

/// A scratch object per thread (one object without TBB): `local()` is the calling thread's.
template <class T>
class Per_thread
{
public:
#ifdef CGAL_LINKED_WITH_TBB
  T& local() { return objects_.local(); }
private:
  tbb::enumerable_thread_specific<T> objects_;
#else
  T& local() { return object_; }
private:
  T object_;
#endif
};

/// An allocator whose `construct()` default-initialises: `resize()` of a vector of integers leaves
/// the new elements unwritten, so that a parallel loop writes (and first touches) them once.
template <class T>
struct Default_init_allocator : std::allocator<T>
{
  template <class U> struct rebind { typedef Default_init_allocator<U> other; };
  Default_init_allocator() = default;
  template <class U> Default_init_allocator(const Default_init_allocator<U>&) noexcept {}
  template <class U> void construct(U* p) noexcept(std::is_nothrow_default_constructible<U>::value) { ::new (static_cast<void*>(p)) U; }
  template <class U, class... Args> void construct(U* p, Args&&... args) { ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...); }
};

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

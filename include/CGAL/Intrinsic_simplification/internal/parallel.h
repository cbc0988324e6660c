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
#if defined(__linux__)
#include <sys/mman.h>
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

/// The allocator of the large per-node and per-point arrays: on Linux, an array of 4 MiB or more
/// is mapped on its own (`mmap`), aligned on 2 MiB and advised to transparent huge pages
/// (`madvise(MADV_HUGEPAGE)`, which Debian's default THP mode "madvise" honours): its first touch
/// costs a page fault per 2 MiB instead of per 4 KiB, its random reads fewer TLB misses, and its
/// memory goes back to the system when it is freed (measured: page faults of a 1M-point
/// simplification 95k -> 41k; doc/Intrinsic_simplification/benchmarks.md). Smaller arrays, and
/// other systems, get `std::allocator`.
template <class T>
struct Huge_page_allocator : std::allocator<T>
{
  template <class U> struct rebind { typedef Huge_page_allocator<U> other; };
  Huge_page_allocator() = default;
  template <class U> Huge_page_allocator(const Huge_page_allocator<U>&) noexcept {}

  T* allocate(std::size_t n)
  {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    if (mapped(n)) {
      if (n > ((std::numeric_limits<std::size_t>::max)() - 2 * huge_page) / sizeof(T)) throw std::bad_alloc();
      // Map one huge page more than needed, then unmap what lies outside the aligned range.
      const std::size_t bytes = mapped_bytes(n);
      void* p = mmap(nullptr, bytes + huge_page, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
      if (p == MAP_FAILED) throw std::bad_alloc();
      char* const begin = static_cast<char*>(p);
      char* const aligned = begin + ((huge_page - reinterpret_cast<std::uintptr_t>(begin) % huge_page) % huge_page);
      if (aligned != begin) munmap(begin, std::size_t(aligned - begin));
      munmap(aligned + bytes, std::size_t(begin + huge_page - aligned)); // never empty: aligned < begin + huge_page
      madvise(aligned, bytes, MADV_HUGEPAGE); // advice only: without THP, ordinary pages
      return reinterpret_cast<T*>(aligned);
    }
#endif
    return std::allocator<T>::allocate(n);
  }
  void deallocate(T* p, std::size_t n) noexcept
  {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    if (mapped(n)) {
      munmap(p, mapped_bytes(n));
      return;
    }
#endif
    std::allocator<T>::deallocate(p, n);
  }

private:
  static constexpr std::size_t huge_page = std::size_t(1) << 21, huge_threshold = std::size_t(1) << 22;
  // Whether an array of n elements has its own mapping (allocate() and deallocate() agree on it).
  static bool mapped(std::size_t n) { return n >= huge_threshold / sizeof(T); }
  static std::size_t mapped_bytes(std::size_t n) { return (n * sizeof(T) + huge_page - 1) & ~(huge_page - 1); }
};
template <class T, class U>
bool operator==(const Huge_page_allocator<T>&, const Huge_page_allocator<U>&) noexcept { return true; }
template <class T, class U>
bool operator!=(const Huge_page_allocator<T>&, const Huge_page_allocator<U>&) noexcept { return false; }

/// A large array (`Huge_page_allocator`).
template <class T> using Large_vector = std::vector<T, Huge_page_allocator<T> >;

/// A `Huge_page_allocator` whose `construct()` default-initialises: `resize()` of a vector of integers
/// leaves the new elements unwritten, so that a parallel loop writes (and first touches) them once.
template <class T>
struct Default_init_allocator : Huge_page_allocator<T>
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

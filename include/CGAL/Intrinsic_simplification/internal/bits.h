// Copyright (c) 2026 The Intrinsic_simplification developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_INTRINSIC_SIMPLIFICATION_INTERNAL_BITS_H
#define CGAL_INTRINSIC_SIMPLIFICATION_INTERNAL_BITS_H

#include <cstdint>

#if defined(_MSC_VER) && !defined(__clang__)
#include <intrin.h>
#include <xmmintrin.h>
#endif

#include <type_traits>
#include <utility>

namespace CGAL {
namespace Intrinsic_simplification {
namespace internal {

// Bit counts of 64-bit words (C++20's <bit> in C++17): compiler intrinsics where they exist.

inline int popcount64(std::uint64_t x)
{
#if defined(__GNUC__) || defined(__clang__)
  return __builtin_popcountll(x);
#elif defined(_MSC_VER) && defined(_M_X64)
  return int(__popcnt64(x));
#else
  int n = 0;
  for (; x != 0; x &= x - 1) ++n;
  return n;
#endif
}

// Index of the lowest set bit; x != 0.
inline int count_trailing_zeros64(std::uint64_t x)
{
#if defined(__GNUC__) || defined(__clang__)
  return __builtin_ctzll(x);
#elif defined(_MSC_VER) && defined(_M_X64)
  unsigned long i;
  _BitScanForward64(&i, x);
  return int(i);
#else
  int n = 0;
  for (; (x & 1) == 0; x >>= 1) ++n;
  return n;
#endif
}

// Number of zero bits above the highest set bit; x != 0.
inline int count_leading_zeros64(std::uint64_t x)
{
#if defined(__GNUC__) || defined(__clang__)
  return __builtin_clzll(x);
#elif defined(_MSC_VER) && defined(_M_X64)
  unsigned long i;
  _BitScanReverse64(&i, x);
  return 63 - int(i);
#else
  int n = 0;
  for (std::uint64_t top = std::uint64_t(1) << 63; (x & top) == 0; top >>= 1) ++n;
  return n;
#endif
}

// A hint that the cache line at `p` will be read soon (no effect where there is no intrinsic).
inline void prefetch(const void* p)
{
#if defined(__GNUC__) || defined(__clang__)
  __builtin_prefetch(p);
#elif defined(_MSC_VER) && (defined(_M_X64) || defined(_M_IX86))
  _mm_prefetch(static_cast<const char*>(p), _MM_HINT_T0);
#else
  (void)p;
#endif
}

// Whether a domain has the optional `prefetch(Node)` of the FastMarchingDomain concept.
template <class Domain, class = void>
struct has_prefetch : std::false_type {};
template <class Domain>
struct has_prefetch<Domain, std::void_t<decltype(std::declval<const Domain&>().prefetch(std::declval<typename Domain::Node>()))> >
  : std::true_type {};

} // namespace internal
} // namespace Intrinsic_simplification
} // namespace CGAL

#endif // CGAL_INTRINSIC_SIMPLIFICATION_INTERNAL_BITS_H

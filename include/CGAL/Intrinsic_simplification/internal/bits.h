// Copyright (c) 2026 The Intrinsic_simplification developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_INTRINSIC_SIMPLIFICATION_INTERNAL_BITS_H
#define CGAL_INTRINSIC_SIMPLIFICATION_INTERNAL_BITS_H

#include <cstdint>

#if defined(_MSC_VER) && !defined(__clang__)
#include <intrin.h>
#endif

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

} // namespace internal
} // namespace Intrinsic_simplification
} // namespace CGAL

#endif // CGAL_INTRINSIC_SIMPLIFICATION_INTERNAL_BITS_H

// Copyright (c) 2026 The Intrinsic_simplification developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_INTRINSIC_SIMPLIFICATION_ERRORS_H
#define CGAL_INTRINSIC_SIMPLIFICATION_ERRORS_H

#include <cstddef>
#include <sstream>
#include <stdexcept>
#include <string>

namespace CGAL {
namespace Intrinsic_simplification {

/*!
\ingroup PkgIntrinsicSimplificationRef
Thrown when an input or a parameter cannot be used: empty or non-finite points,
a non-positive spacing, radius, speed or density bound, and so on. The message says
what is wrong and what to change. The caller's data is left untouched.
*/
class Invalid_input : public std::invalid_argument
{
public:
  explicit Invalid_input(const std::string& what) : std::invalid_argument(what) {}
};

/*!
\ingroup PkgIntrinsicSimplificationRef
Thrown when the offset band would hold more grid nodes than the caller allows
(`Offset_band_parameters::max_nodes`, or the named parameter `max_band_nodes`): first on a quick
estimate, before any per-node memory is allocated, then on the exact count, before the band's
arrays are allocated. The message names the spacing, the radius, the count and the limit.
*/
class Band_size_exceeded : public std::length_error
{
public:
  Band_size_exceeded(const std::string& what, std::size_t estimate, std::size_t limit)
    : std::length_error(what), estimated_nodes(estimate), node_limit(limit)
  {}
  std::size_t estimated_nodes; ///< the node count that was refused
  std::size_t node_limit;      ///< the limit in force
};

namespace internal {

// A number in a message: 6 significant digits.
inline std::string number(double v)
{
  std::ostringstream o;
  o.precision(6);
  o << v;
  return o.str();
}

} // namespace internal
} // namespace Intrinsic_simplification
} // namespace CGAL

#endif // CGAL_INTRINSIC_SIMPLIFICATION_ERRORS_H

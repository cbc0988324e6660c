// Copyright (c) 2026 The Intrinsic_simplification developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_INTRINSIC_SIMPLIFICATION_LEVELS_OF_DETAIL_H
#define CGAL_INTRINSIC_SIMPLIFICATION_LEVELS_OF_DETAIL_H

#include <CGAL/Intrinsic_simplification/errors.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Intrinsic_simplification {

/*!
\ingroup PkgIntrinsicSimplificationRef

\brief Cuts a progressive result into levels of detail, at a size or at a radius.

The output of `intrinsic_simplify_point_set()` is in progressive order: sample `k` was the input
point farthest from samples `0 .. k-1`, at the distance `r[k]`, its insertion radius (the named
parameter `insertion_radii`; infinite for the first sample of every connected part), and the
radii never increase. So every prefix of the output is itself a farthest point sampling of the
input: the first `k` samples cover every input point within `coverage_radius(k)` (`r[k]`, and for
the whole output the final farthest distance), and any two of them are at least `separation(k)`
(`r[k-1]`) apart: the density guarantee (manual, "Density Guarantee") with `rho =
coverage_radius(k)`. A level of detail is such a prefix, the first `prefix_size(radius)` points
for a radius, or the first `k` for a size: nothing is copied or computed again, and each level is a
prefix of every finer one. The distances are those of the sampling (integrals of the weights with
`point_weights` or `curvature_sensitivity`). Not for a result of `local_density_bound`, whose
radii may increase and whose prefixes are bounded by their local radii: cut those by size.

The tool `intrinsic_simplify --levels` writes such prefixes, each checked by
`Neighbor_graph_density_checker` for its own coverage radius.
*/
class Levels_of_detail
{
public:
  /*!
  \param insertion_radii the insertion radii of a progressive result, in output order
  \param final_radius the farthest distance from an input point to the whole result, the coverage
  radius of all its samples: `Density_report::rho` of the same call (`density_report`); without the
  report, sample one point more than needed, and pass its insertion radius here and the radii
  before it as `insertion_radii`; 0 when every input point is a sample.
  \throws Invalid_input when a radius is NaN or negative, when the radii increase (not a
  progressive result), or when `final_radius` is above the last insertion radius (infinite
  without samples).
  */
  Levels_of_detail(std::vector<double> insertion_radii, double final_radius)
    : radii_(std::move(insertion_radii)), final_radius_(final_radius)
  {
    for (std::size_t k = 0; k < radii_.size(); ++k) {
      if (!(radii_[k] >= 0))
        throw Invalid_input(who() + "insertion radius " + std::to_string(k) + " is " + internal::number(radii_[k]) +
                            "; radii are distances, >= 0: pass the insertion_radii of one call.");
      if (k > 0 && radii_[k] > radii_[k - 1])
        throw Invalid_input(who() + "insertion radius " + std::to_string(k) + " (" + internal::number(radii_[k]) +
                            ") is above the one before it (" + internal::number(radii_[k - 1]) +
                            "); the radii of a progressive result never increase: pass them in output order "
                            "(a result of local_density_bound may have increasing radii: cut it by size instead).");
    }
    const double last = radii_.empty() ? std::numeric_limits<double>::infinity() : radii_.back();
    if (!(final_radius_ >= 0 && final_radius_ <= last) || (radii_.empty() && final_radius_ != last))
      throw Invalid_input(who() + "final_radius is " + internal::number(final_radius_) + "; it must be from 0 to " +
                          (radii_.empty() ? std::string("infinity only (no samples: nothing is covered)")
                                          : "the last insertion radius, " + internal::number(last)) +
                          ": the farthest distance after the last sample (Density_report::rho).");
  }

  /// The number of samples of the result: the largest prefix.
  std::size_t number_of_samples() const { return radii_.size(); }

  /// The insertion radii, in output order.
  const std::vector<double>& insertion_radii() const { return radii_; }

  /*!
  The farthest distance from an input point to the first `k` samples: infinite for `k = 0`,
  the insertion radius of sample `k` below `number_of_samples()`, the final radius at it.
  \throws Invalid_input when `k > number_of_samples()`.
  */
  double coverage_radius(std::size_t k) const
  {
    check_size(k, "coverage_radius");
    if (k == 0) return std::numeric_limits<double>::infinity();
    return k < radii_.size() ? radii_[k] : final_radius_;
  }

  /*!
  A lower bound of the distance between any two of the first `k` samples: the insertion radius of
  the last of them; infinite below two samples.
  \throws Invalid_input when `k > number_of_samples()`.
  */
  double separation(std::size_t k) const
  {
    check_size(k, "separation");
    return k < 2 ? std::numeric_limits<double>::infinity() : radii_[k - 1];
  }

  /*!
  The size of the smallest prefix whose coverage radius is at most `radius`: at least 1, and its
  samples are more than `radius` apart when it is below `number_of_samples()`.
  \throws Invalid_input when `radius` is NaN, negative or infinite, or below the final radius (no
  prefix of this result is that dense: sample further, to a smaller `density_bound` or more points).
  */
  std::size_t prefix_size(double radius) const
  {
    if (!(radius >= 0 && std::isfinite(radius)))
      throw Invalid_input(who() + "prefix_size: the radius is " + internal::number(radius) +
                          "; it must be finite and >= 0.");
    if (radius < final_radius_)
      throw Invalid_input(who() + "prefix_size: the radius " + internal::number(radius) + " is below the final radius " +
                          internal::number(final_radius_) + " of these " + std::to_string(radii_.size()) +
                          " samples: no prefix covers within it; sample further (a smaller density_bound, or more "
                          "points).");
    if (radii_.size() < 2) return radii_.size();
    // The radii never increase: the first of samples 1 .. m-1 at most `radius` ends the prefix.
    const auto first = std::partition_point(radii_.begin() + 1, radii_.end(), [&](double r) { return r > radius; });
    return std::size_t(first - radii_.begin());
  }

private:
  void check_size(std::size_t k, const char* function) const
  {
    if (k > radii_.size())
      throw Invalid_input(who() + function + ": a prefix of " + std::to_string(k) + " samples, of a result of " +
                          std::to_string(radii_.size()) + "; the size must be from 0 to " +
                          std::to_string(radii_.size()) + ".");
  }

  static std::string who() { return "Levels_of_detail: "; }
  std::vector<double> radii_;
  double final_radius_;
};

} // namespace Intrinsic_simplification
} // namespace CGAL

#endif // CGAL_INTRINSIC_SIMPLIFICATION_LEVELS_OF_DETAIL_H

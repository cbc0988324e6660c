// Copyright (c) 2026 The Intrinsic_simplification developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_INTRINSIC_SIMPLIFICATION_DENSITY_GUARANTEE_CHECKER_H
#define CGAL_INTRINSIC_SIMPLIFICATION_DENSITY_GUARANTEE_CHECKER_H

#include <CGAL/Intrinsic_simplification/Fast_marching_3.h>
#include <CGAL/Intrinsic_simplification/Offset_band_grid_3.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <string>
#include <unordered_map>
#include <vector>

namespace CGAL {
namespace Intrinsic_simplification {

/*!
\ingroup PkgIntrinsicSimplificationRef

What a density-guarantee check measured (paper section 3.4), geodesic distances throughout.
*/
struct Density_report
{
  double rho = 0;                     ///< the density bound claimed by the result
  double tolerance = 0;               ///< discretisation tolerance of the separation and coverage clauses
  double neighbor_tolerance = 0;      ///< discretisation tolerance of the neighbour clause
  std::size_t number_of_samples = 0;
  std::size_t number_of_neighbor_pairs = 0; ///< pairs of samples whose Voronoi cells touch
  double min_separation = 0;          ///< smallest distance between two samples
  double coverage_radius = 0;         ///< largest distance from an input point to the nearest sample
  double coverage_radius_nodes = 0;   ///< largest distance from any band node (off the surface too)
  double max_neighbor_distance = 0;   ///< largest distance between two neighbouring samples
  bool separation_ok = false;         ///< (a) min_separation >= rho - tolerance
  bool coverage_ok = false;           ///< every input point within rho + tolerance of a sample
  bool neighbors_ok = false;          ///< (b) max_neighbor_distance <= 2 rho + neighbor_tolerance

  bool ok() const { return separation_ok && coverage_ok && neighbors_ok; }
  /// The clauses that failed, empty when `ok()`.
  std::string failed_clauses() const
  {
    std::string s;
    if (!separation_ok) s += "separation ";
    if (!coverage_ok) s += "coverage ";
    if (!neighbors_ok) s += "neighbours ";
    if (!s.empty()) s.pop_back();
    return s;
  }
  /// The report as a JSON object.
  std::string to_json() const
  {
    std::ostringstream o;
    o.precision(9);
    auto num = [&](double v) -> std::ostream& { return std::isfinite(v) ? (o << v) : (o << "null"); };
    o << "{\"rho\": ";
    num(rho) << ", \"tolerance\": ";
    num(tolerance) << ", \"neighbor_tolerance\": ";
    num(neighbor_tolerance) << ", \"number_of_samples\": " << number_of_samples
                   << ", \"number_of_neighbor_pairs\": " << number_of_neighbor_pairs << ", \"min_separation\": ";
    num(min_separation) << ", \"coverage_radius\": ";
    num(coverage_radius) << ", \"coverage_radius_nodes\": ";
    num(coverage_radius_nodes) << ", \"max_neighbor_distance\": ";
    num(max_neighbor_distance) << ", \"separation_ok\": " << (separation_ok ? "true" : "false")
                               << ", \"coverage_ok\": " << (coverage_ok ? "true" : "false")
                               << ", \"neighbors_ok\": " << (neighbors_ok ? "true" : "false")
                               << ", \"ok\": " << (ok() ? "true" : "false") << "}";
    return o.str();
  }
};

/*!
\ingroup PkgIntrinsicSimplificationRef

\brief Checks the density guarantee of a sampling independently of how it was built: one fresh
multi-source Fast Marching from the samples over the domain.

From that single run: the coverage radius is the largest arrival time at an input point (its
home node); two samples are neighbours when their Voronoi cells share a grid edge `(n, m)` in the
surface layer of the band (both nodes within `sqrt(3) h` of their nearest input point, so that no
off-surface shortcut or bridge counts), and their distance is estimated by the smallest
`T(n) + T(m)` over their shared edges (the path sample - n - m - sample, less the
edge, whose length is within `h` of it). The closest pair of samples is always a pair of
neighbours (the midpoint of their geodesic is nearer to them than to any other sample), so the
smallest neighbour distance is the separation.

The default tolerance is `3h`: one spacing for the edge estimate above, one for the difference
between an incremental and a batch Fast Marching at bisectors (see `Fast_marching_3`), and one for
the sample being the input point nearest to the farthest node rather than that node. The
neighbour clause adds `2 sqrt(3) h`: its two edge nodes may each lie that far off the surface,
where times exceed the surface's by up to that much.

\cgalModels `DensityGuaranteeChecker`

\tparam Domain a model of `FastMarchingDomain` with `home_node()` and `number_of_input_points()`
*/
template <class Domain>
class Fast_marching_density_checker
{
public:
  typedef typename Domain::Point_3 Point_3;
  typedef typename Domain::Node Node;

  /// Checks samplings of the input points of `domain`, at positions `point(i)`.
  template <class PointAccess>
  Fast_marching_density_checker(const Domain& domain, PointAccess point, Fmm_order order = Fmm_order::first)
    : domain_(domain), order_(order)
  {
    // Surface nodes: within sqrt(3) h of the nearest input point, a layer thick enough to be
    // connected along the grid axes.
    surface_.resize(domain.number_of_nodes());
    const double h = double(domain.spacing()), layer2 = 3 * h * h;
    for (Node n = 0; n < domain.number_of_nodes(); ++n) {
      const double d2 = CGAL::to_double(CGAL::squared_distance(domain.position(n), point(domain.nearest_point(n))));
      surface_[n] = d2 <= layer2;
    }
  }

  /// The default tolerance: 3 grid spacings.
  double default_tolerance() const { return 3 * double(domain_.spacing()); }
  /// The tolerance of the neighbour clause: the default one plus twice the depth of the surface layer, 2 sqrt(3) h.
  double neighbor_tolerance(double tolerance) const { return tolerance + 2 * std::sqrt(3.0) * double(domain_.spacing()); }

  /*!
  Checks samples at positions `samples` (points of the domain) against the bound `rho`.
  A negative `tolerance` means `default_tolerance()`.
  */
  Density_report operator()(const std::vector<Point_3>& samples, double rho, double tolerance = -1) const
  {
    Density_report report;
    report.rho = rho;
    report.tolerance = tolerance < 0 ? default_tolerance() : tolerance;
    report.neighbor_tolerance = neighbor_tolerance(report.tolerance);
    report.number_of_samples = samples.size();
    if (samples.empty()) {
      report.coverage_radius = report.coverage_radius_nodes = std::numeric_limits<double>::infinity();
      report.min_separation = std::numeric_limits<double>::infinity();
      report.separation_ok = report.neighbors_ok = true;
      return report;
    }
    typedef Fast_marching_3<Domain, Radix_heap_selector> Solver;
    Solver fmm(domain_, order_);
    for (std::size_t k = 0; k < samples.size(); ++k) fmm.add_source(samples[k], typename Solver::Label(k));
    fmm.sweep(); // thousands of fronts at once: the bucketed sweep

    std::vector<std::size_t> cell_size(samples.size(), 0);
    std::unordered_map<std::uint64_t, double> pair_distance; // key: (min label, max label)
    double coverage = 0;
    const int plus[3] = {X_PLUS, Y_PLUS, Z_PLUS};
    for (Node n = 0; n < domain_.number_of_nodes(); ++n) {
      const double t = fmm.time(n);
      coverage = (std::max)(coverage, t);
      if (t == Solver::infinity()) continue;
      ++cell_size[fmm.label(n)];
      for (int d : plus) {
        const Node m = domain_.neighbor(n, d);
        if (m == Domain::null_node() || fmm.label(m) == fmm.label(n) || fmm.time(m) == Solver::infinity() ||
            !surface_[n] || !surface_[m])
          continue;
        const std::uint64_t a = (std::min)(fmm.label(n), fmm.label(m)), b = (std::max)(fmm.label(n), fmm.label(m));
        const double estimate = t + fmm.time(m);
        auto it = pair_distance.emplace((a << 32) | b, estimate).first;
        it->second = (std::min)(it->second, estimate);
      }
    }
    double coverage_points = 0;
    for (std::size_t i = 0; i < domain_.number_of_input_points(); ++i)
      coverage_points = (std::max)(coverage_points, double(fmm.time(domain_.home_node(i))));

    report.coverage_radius = coverage_points;
    report.coverage_radius_nodes = coverage;
    report.number_of_neighbor_pairs = pair_distance.size();
    report.min_separation = std::numeric_limits<double>::infinity();
    report.max_neighbor_distance = 0;
    for (const auto& pd : pair_distance) {
      report.min_separation = (std::min)(report.min_separation, pd.second);
      report.max_neighbor_distance = (std::max)(report.max_neighbor_distance, pd.second);
    }
    // A sample with an empty cell lies on another one (within its initialisation ball).
    for (std::size_t k = 0; k < samples.size(); ++k)
      if (cell_size[k] == 0) report.min_separation = 0;
    const double tol = report.tolerance;
    report.separation_ok = samples.size() < 2 || report.min_separation >= rho - tol;
    report.coverage_ok = coverage_points <= rho + tol;
    report.neighbors_ok = report.max_neighbor_distance <= 2 * rho + report.neighbor_tolerance;
    return report;
  }

private:
  const Domain& domain_;
  Fmm_order order_;
  std::vector<char> surface_;
};

} // namespace Intrinsic_simplification
} // namespace CGAL

#endif // CGAL_INTRINSIC_SIMPLIFICATION_DENSITY_GUARANTEE_CHECKER_H

// Simplification to a density bound instead of a size: sampling stops once every input point is
// within rho of a sample (geodesically), so that the output spacing, not its size, is chosen.
// The density report then checks the guarantee independently of the band (along a neighbour graph).
// Usage: density_bound [points.{ply,xyz,off}] [rho]   (default: CGAL's building scan, rho 1 % of its bounding box diagonal)
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/read_points.h>
#include <CGAL/bounding_box.h>
#include <CGAL/intrinsic_simplify_point_set.h>

#include <cmath>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_3 Point_3;
namespace IS = CGAL::Intrinsic_simplification;
namespace ISP = CGAL::Intrinsic_simplification::parameters;

int main(int argc, char** argv)
{
  const std::string file = argc > 1 ? argv[1] : std::string(INTRINSIC_SIMPLIFICATION_DATA) + "/points_3/building.ply";
  std::vector<Point_3> points;
  if (!CGAL::IO::read_points(file, std::back_inserter(points)) || points.empty()) {
    std::cerr << "cannot read points from " << file << '\n';
    return 1;
  }
  const auto box = CGAL::bounding_box(points.begin(), points.end());
  const double rho = argc > 2 ? std::atof(argv[2]) : 0.01 * std::sqrt(CGAL::squared_distance(box.min(), box.max()));

  std::vector<Point_3> kept;
  IS::Density_report report;
  try {
    // No size given: the density bound alone decides (with a size too, whichever comes first).
    CGAL::intrinsic_simplify_point_set<CGAL::Sequential_tag>(
        points, std::back_inserter(kept), ISP::combine(ISP::density_bound(rho), ISP::density_report(std::ref(report))));
  } catch (const std::exception& e) { // rho not finite and > 0, bad input
    std::cerr << e.what() << '\n';
    return 1;
  }
  std::cout << "density bound " << rho << ": kept " << kept.size() << " of " << points.size()
            << " points, every input point within " << report.rho << " of a sample\n"
            << "report: samples at least " << report.min_separation << " apart (Euclidean), coverage radius "
            << report.coverage_radius << " and neighbouring samples at most " << report.max_neighbor_distance
            << " apart along the graph; guarantee " << (report.ok() ? "holds" : "fails (" + report.failed_clauses() + ")")
            << '\n'
            << report.to_json() << '\n';
  return report.ok() && report.rho < rho && report.number_of_samples == kept.size() ? 0 : 3;
}

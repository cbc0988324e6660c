// Intrinsic simplification of a Point_set_3, in place: the kept points come first in progressive
// order, with every property they had; each gets its insertion radius as a new property, and the
// density report says whether the guarantee holds.
// Usage: simplify_point_set [points.{ply,xyz,off}] [percent]   (default: CGAL's kitten scan, 10 %)
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/Point_set_3/IO.h>
#include <CGAL/intrinsic_simplify_point_set.h>

#include <cstdlib>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef CGAL::Point_set_3<Kernel::Point_3> Point_set;
namespace ISP = CGAL::Intrinsic_simplification::parameters;

int main(int argc, char** argv)
{
  const std::string file = argc > 1 ? argv[1] : std::string(INTRINSIC_SIMPLIFICATION_DATA) + "/points_3/kitten.xyz";
  const double percent = argc > 2 ? std::atof(argv[2]) : 10.0;
  Point_set points;
  if (!CGAL::IO::read_point_set(file, points) || points.empty()) {
    std::cerr << "cannot read points from " << file << '\n';
    return 1;
  }
  const std::size_t input_size = points.size();

  std::vector<double> radii; // the insertion radius of every kept point, in progressive order
  CGAL::Intrinsic_simplification::Density_report report;
  try {
    auto first_removed = CGAL::intrinsic_simplify_point_set<CGAL::Sequential_tag>(
        points, ISP::combine(ISP::insertion_radii(std::ref(radii)), ISP::density_report(std::ref(report)),
                             CGAL::parameters::select_percentage(percent)));
    points.remove(first_removed, points.end());
    points.collect_garbage();
  } catch (const std::exception& e) { // bad input or parameters: the point set is left untouched
    std::cerr << e.what() << '\n';
    return 1;
  }

  // Every prefix of the kept points is a coarser farthest point sampling: a level of detail.
  auto radius = points.add_property_map<double>("insertion_radius", 0).first;
  std::size_t k = 0;
  for (auto it = points.begin(); it != points.end(); ++it) radius[*it] = radii[k++];

  std::cout << "kept " << points.size() << " of " << input_size << " points; rho " << report.rho
            << ", samples at least " << report.min_separation << " apart, every input point within "
            << report.coverage_radius << " of a sample along the neighbour graph: guarantee "
            << (report.ok() ? "holds" : "fails (" + report.failed_clauses() + ")") << '\n';
  return report.ok() ? 0 : 3;
}

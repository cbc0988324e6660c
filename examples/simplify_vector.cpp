// Intrinsic simplification of a std::vector<Point_3> to a given number of points, copied in
// progressive order to an output iterator; the input vector is left as it was.
// Usage: simplify_vector [points.{xyz,ply,off}] [number of points]   (default: CGAL's kitten scan, 500)
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/read_points.h>
#include <CGAL/intrinsic_simplify_point_set.h>

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_3 Point_3;

int main(int argc, char** argv)
{
  const std::string file = argc > 1 ? argv[1] : std::string(INTRINSIC_SIMPLIFICATION_DATA) + "/points_3/kitten.xyz";
  const std::size_t size = argc > 2 ? std::size_t(std::atol(argv[2])) : 500;
  std::vector<Point_3> points;
  if (!CGAL::IO::read_points(file, std::back_inserter(points)) || points.empty()) {
    std::cerr << "cannot read points from " << file << '\n';
    return 1;
  }

  std::vector<Point_3> kept;
  try {
    CGAL::intrinsic_simplify_point_set<CGAL::Sequential_tag>(points, std::back_inserter(kept),
                                                             CGAL::parameters::number_of_output_points(size));
  } catch (const std::exception& e) { // bad input or parameters (a size of 0, say)
    std::cerr << e.what() << '\n';
    return 1;
  }

  // The output is a subset of the input: every kept point is one of the input points.
  std::vector<Point_3> sorted = points;
  std::sort(sorted.begin(), sorted.end());
  const bool subset = std::all_of(kept.begin(), kept.end(), [&](const Point_3& p) {
    return std::binary_search(sorted.begin(), sorted.end(), p);
  });
  const std::size_t expected = (std::min)(size, points.size());
  std::cout << "kept " << kept.size() << " of " << points.size() << " points (asked " << size << "); first sample "
            << kept.front() << "; all are input points: " << (subset ? "yes" : "NO") << '\n';
  return kept.size() == expected && subset ? 0 : 3;
}

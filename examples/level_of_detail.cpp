// Levels of detail from one progressive simplification: every prefix of the output is a coarser
// farthest point sampling, and the prefix of k samples covers every input point within the
// insertion radius of sample k + 1 (its distance to the first k, the largest there was). So a cut
// at a size or at a radius needs no new run: here at 100 samples, and at 5 % of the bounding box
// diagonal, each checked along a neighbour graph (Neighbor_graph_density_checker).
// Usage: level_of_detail [points.{xyz,ply,off}]   (default: CGAL's kitten scan)
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/read_points.h>
#include <CGAL/bounding_box.h>
#include <CGAL/intrinsic_simplify_point_set.h>

#include <cmath>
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
  const std::string file = argc > 1 ? argv[1] : std::string(INTRINSIC_SIMPLIFICATION_DATA) + "/points_3/kitten.xyz";
  std::vector<Point_3> points;
  if (!CGAL::IO::read_points(file, std::back_inserter(points)) || points.size() < 200) {
    std::cerr << "cannot read at least 200 points from " << file << '\n';
    return 1;
  }
  // One run, to 20 %: the finest level.
  std::vector<Point_3> samples;
  std::vector<double> radii;
  try {
    CGAL::intrinsic_simplify_point_set<CGAL::Sequential_tag>(
        points, std::back_inserter(samples),
        ISP::combine(ISP::insertion_radii(std::ref(radii)), CGAL::parameters::select_percentage(20)));
  } catch (const std::exception& e) {
    std::cerr << e.what() << '\n';
    return 1;
  }

  //! [cuts]
  // A cut at a size k: the first k samples, within radii[k] of every input point.
  const std::size_t k = 100;
  const double radius_of_k = radii[k];
  // A cut at a radius r: the fewest samples that cover within r, the first k_r with radii[k_r] <= r
  // (radii do not increase). A finer r than the run reached would need a longer run.
  const auto box = CGAL::bounding_box(points.begin(), points.end());
  const double r = 0.05 * std::sqrt(CGAL::squared_distance(box.min(), box.max()));
  std::size_t k_r = 1;
  while (k_r < radii.size() && radii[k_r] > r) ++k_r;
  //! [cuts]
  if (k_r == radii.size()) {
    std::cerr << "the run did not reach radius " << r << ": ask for more samples\n";
    return 1;
  }

  // Each cut checked in a metric independent of the band: separation, coverage and neighbour
  // distances along a k-nearest-neighbour graph of the input.
  const IS::Neighbor_graph_density_checker<Kernel> checker(points);
  bool all_ok = true;
  for (const auto& [size, rho] : {std::make_pair(k, radius_of_k), std::make_pair(k_r, radii[k_r])}) {
    const IS::Density_report report = checker(std::vector<Point_3>(samples.begin(), samples.begin() + long(size)), rho);
    std::cout << "the first " << size << " of " << samples.size() << " samples: every point within " << rho
              << " (coverage along the graph " << report.coverage_radius << "), samples at least "
              << report.min_separation << " apart; guarantee "
              << (report.ok() ? "holds" : "fails (" + report.failed_clauses() + ")") << '\n';
    all_ok = all_ok && report.ok();
  }
  std::cout << "(the cut at radius " << r << " keeps " << k_r << " samples)\n";
  return all_ok && radii[k_r] <= r && radii[k_r - 1] > r ? 0 : 3;
}

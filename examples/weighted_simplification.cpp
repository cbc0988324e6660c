// Weighted simplification: a weight per point, from a Point_set_3 property, is the speed of the
// front (point_weights): distances are integrals of the weight, so samples crowd where it is
// large, a region of weight 2 getting about 4 times the samples per area of a region of weight 1.
// Here the weight is 2 on the half of the points above the median height, 1 below.
// Usage: weighted_simplification [points.{xyz,ply,off}]   (default: CGAL's kitten scan)
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/Point_set_3/IO.h>
#include <CGAL/intrinsic_simplify_point_set.h>

#include <algorithm>
#include <iostream>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef CGAL::Point_set_3<Kernel::Point_3> Point_set;
namespace ISP = CGAL::Intrinsic_simplification::parameters;

int main(int argc, char** argv)
{
  const std::string file = argc > 1 ? argv[1] : std::string(INTRINSIC_SIMPLIFICATION_DATA) + "/points_3/kitten.xyz";
  Point_set points;
  if (!CGAL::IO::read_point_set(file, points) || points.size() < 10) {
    std::cerr << "cannot read at least 10 points from " << file << '\n';
    return 1;
  }
  std::vector<double> heights;
  for (Point_set::Index i : points) heights.push_back(points.point(i).z());
  std::nth_element(heights.begin(), heights.begin() + long(heights.size() / 2), heights.end());
  const double median = heights[heights.size() / 2];
  auto weight = points.add_property_map<double>("weight", 1).first;
  for (Point_set::Index i : points) weight[i] = points.point(i).z() > median ? 2 : 1;

  const std::size_t input_size = points.size();
  try {
    points.remove(CGAL::intrinsic_simplify_point_set<CGAL::Sequential_tag>(
                      points, ISP::combine(ISP::point_weights(weight), CGAL::parameters::select_percentage(5))),
                  points.end());
  } catch (const std::exception& e) { // a weight not finite and > 0 names its point
    std::cerr << e.what() << '\n';
    return 1;
  }
  points.collect_garbage();

  // The kept points keep their weight property: count them per half.
  std::size_t heavy = 0;
  for (Point_set::Index i : points) heavy += weight[i] == 2;
  const std::size_t light = points.size() - heavy;
  const double ratio = double(heavy) / double(std::max<std::size_t>(light, 1));
  std::cout << "kept " << points.size() << " of " << input_size << " points: " << heavy << " of weight 2, " << light
            << " of weight 1, " << ratio << " times as many (about 4 where the two halves are sampled alike)\n";
  // About 4, within a factor 2 (the halves of a scan are not sampled alike); unweighted it is about 1.
  return ratio > 2 && ratio < 8 ? 0 : 3;
}

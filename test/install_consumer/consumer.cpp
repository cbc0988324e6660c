#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/intrinsic_simplify_point_set.h>

#include <cmath>
#include <iostream>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;

int main()
{
  std::vector<K::Point_3> pts; // a 60 x 60 patch of the plane z = 0
  for (int i = 0; i < 60; ++i)
    for (int j = 0; j < 60; ++j) pts.emplace_back(i * 0.01, j * 0.01 + 0.003 * std::sin(i), 0);
  std::vector<K::Point_3> out;
  CGAL::intrinsic_simplify_point_set<CGAL::Sequential_tag>(pts, std::back_inserter(out),
                                                           CGAL::parameters::number_of_output_points(50));
  std::cout << out.size() << " points kept\n";
  return out.size() == 50 ? 0 : 1;
}

// Geodesic distances on a point cloud: offset band + Fast Marching.
// Usage: geodesic_distances points.xyz
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/read_points.h>

#include <CGAL/Intrinsic_simplification/Fast_marching_3.h>
#include <CGAL/Intrinsic_simplification/Offset_band_grid_3.h>

#include <algorithm>
#include <iostream>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_3 Point;
namespace IS = CGAL::Intrinsic_simplification;

int main(int argc, char** argv)
{
  std::vector<Point> points;
  if (argc < 2 || !CGAL::IO::read_points(argv[1], std::back_inserter(points))) {
    std::cerr << "usage: geodesic_distances points.xyz\n";
    return 1;
  }
  // The band: grid spacing and ball radius derived from the average spacing of the points.
  IS::Offset_band_grid_3<Kernel> band(points, IS::default_offset_band_parameters(points));

  // Two sources; each node gets its arrival time and the label of the nearest source.
  IS::Fast_marching_3<IS::Offset_band_grid_3<Kernel> > fmm(band);
  fmm.add_source(points.front(), 0);
  fmm.add_source(points.back(), 1);
  fmm.propagate();

  // The distance at an input point, evaluated at the point from its nearest node's anchor (the
  // point the front saw that node from in a straight line); the label says which source is nearer.
  std::size_t in_cell_0 = 0;
  double farthest = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    in_cell_0 += fmm.label(band.home_node(i)) == 0;
    farthest = (std::max)(farthest, fmm.time_at(points[i], band.home_node(i)));
  }
  std::cout << band.number_of_nodes() << " band nodes; " << in_cell_0 << " of " << points.size()
            << " points are geodesically nearer to the first point than to the last; the farthest point lies "
            << farthest << " from its nearer source.\n";
  return 0;
}

// The outputs insertion_radii and voronoi_cells: the insertion radius of every sample (its
// geodesic distance to the samples before it: non-increasing), and per input point the sample
// whose geodesic Voronoi cell holds it. The range here is of indices into the points, with a
// point map: the output is then the samples' indices.
// Usage: radii_and_cells [points.{xyz,ply,off}] [number of samples]   (default: CGAL's kitten scan, 100)
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/read_points.h>
#include <CGAL/property_map.h>
#include <CGAL/intrinsic_simplify_point_set.h>

#include <algorithm>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <iterator>
#include <numeric>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_3 Point_3;
namespace IS = CGAL::Intrinsic_simplification;
namespace ISP = CGAL::Intrinsic_simplification::parameters;

int main(int argc, char** argv)
{
  const std::string file = argc > 1 ? argv[1] : std::string(INTRINSIC_SIMPLIFICATION_DATA) + "/points_3/kitten.xyz";
  const std::size_t size = argc > 2 ? std::size_t(std::atol(argv[2])) : 100;
  std::vector<Point_3> points;
  if (!CGAL::IO::read_points(file, std::back_inserter(points)) || points.size() < 2 || size < 2) {
    std::cerr << "usage: radii_and_cells [points file] [number of samples]: at least 2 points and 2 samples\n";
    return 1;
  }
  std::vector<std::size_t> indices(points.size());
  std::iota(indices.begin(), indices.end(), std::size_t(0));

  std::vector<std::size_t> samples; // input indices, in progressive order
  std::vector<double> radii;        // radii[r]: the insertion radius of sample r
  std::vector<std::size_t> cells;   // cells[i]: the rank r of the sample whose cell holds point i
  try {
    CGAL::intrinsic_simplify_point_set<CGAL::Sequential_tag>(
        indices, std::back_inserter(samples),
        ISP::combine(ISP::insertion_radii(std::ref(radii)), ISP::voronoi_cells(std::ref(cells)),
                     CGAL::parameters::point_map(CGAL::make_property_map(points)).number_of_output_points(size)));
  } catch (const std::exception& e) {
    std::cerr << e.what() << '\n';
    return 1;
  }

  // Cell sizes; no point is left without a cell (the scan is one component), and every sample lies in its own cell.
  std::vector<std::size_t> cell_size(samples.size(), 0);
  std::size_t no_cell = 0;
  for (std::size_t c : cells) {
    if (c == IS::no_cell) ++no_cell;
    else ++cell_size[c];
  }
  bool own_cell = true;
  for (std::size_t r = 0; r < samples.size(); ++r) own_cell = own_cell && cells[samples[r]] == r;
  const auto [smallest, largest] = std::minmax_element(cell_size.begin(), cell_size.end());
  std::cout << samples.size() << " samples of " << points.size() << " points. Insertion radii: "
            << "the second sample's " << radii[1] << ", the last's " << radii.back() << " (the first's is " << radii[0]
            << ": nothing before it). Cells: from " << *smallest << " to " << *largest << " points (sample "
            << (largest - cell_size.begin()) << ", at " << points[samples[std::size_t(largest - cell_size.begin())]]
            << "), " << no_cell << " points without a cell; every sample in its own cell: " << (own_cell ? "yes" : "NO") << '\n';
  const bool radii_ok = radii.size() == samples.size() && std::is_sorted(radii.rbegin(), radii.rend());
  return samples.size() == (std::min)(size, points.size()) && radii_ok && no_cell == 0 && own_cell ? 0 : 3;
}

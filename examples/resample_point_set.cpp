// Intrinsic resampling: the samples of the simplification, each projected onto a polynomial
// fitted to its neighbourhood, with the polynomial's unit normal there, oriented as the input
// normal of its sample. The output is a new point set (points and normals), in progressive order.
// Usage: resample_point_set [points with normals.{xyz,ply}] [output.ply]   (default: CGAL's kitten scan, no output)
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/Point_set_3/IO.h>
#include <CGAL/intrinsic_resample_point_set.h>

#include <cmath>
#include <functional>
#include <iostream>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_3 Point_3;
typedef Kernel::Vector_3 Vector_3;
typedef CGAL::Point_set_3<Point_3> Point_set;
namespace IS = CGAL::Intrinsic_simplification;
namespace ISP = CGAL::Intrinsic_simplification::parameters;

int main(int argc, char** argv)
{
  const std::string file = argc > 1 ? argv[1] : std::string(INTRINSIC_SIMPLIFICATION_DATA) + "/points_3/kitten.xyz";
  Point_set points;
  if (!CGAL::IO::read_point_set(file, points) || points.empty() || !points.has_normal_map()) {
    std::cerr << "cannot read points with normals from " << file << '\n';
    return 1;
  }

  // The input's normals (the point set's normal map, taken by default) orient the output's.
  std::vector<std::pair<Point_3, Vector_3> > resampled;
  std::vector<std::size_t> sources; // per output point, its input point (or no_source where it fills a hole)
  try {
    CGAL::intrinsic_resample_point_set<CGAL::Sequential_tag>(
        points, std::back_inserter(resampled),
        ISP::combine(ISP::source_indices(std::ref(sources)), CGAL::parameters::select_percentage(10)));
  } catch (const std::exception& e) {
    std::cerr << e.what() << '\n';
    return 1;
  }

  Point_set out(true); // with normals
  for (const auto& [p, n] : resampled) out.insert(p, n);
  // How far the projection moved each sample, and whether its normal agrees with the input one.
  double moved = 0;
  std::size_t filled = 0, agree = 0, unit = 0;
  for (std::size_t j = 0; j < resampled.size(); ++j) {
    const Vector_3& n = resampled[j].second;
    unit += std::abs(n.squared_length() - 1) < 1e-9;
    if (sources[j] == IS::no_source) {
      ++filled;
      continue;
    }
    const Point_set::Index i = *(points.begin() + std::ptrdiff_t(sources[j])); // the sources[j]-th in input order
    moved = (std::max)(moved, std::sqrt(CGAL::squared_distance(points.point(i), resampled[j].first)));
    agree += n * points.normal(i) > 0;
  }
  std::cout << "resampled " << points.size() << " points to " << out.size() << " (" << filled
            << " filling holes); the projection moved a sample by at most " << moved << "; " << unit
            << " unit normals, " << agree << " of " << out.size() - filled << " on the side of their input normal\n";
  if (argc > 2 && !CGAL::IO::write_point_set(argv[2], out)) {
    std::cerr << "cannot write " << argv[2] << '\n';
    return 1;
  }
  return !out.empty() && unit == out.size() && agree == out.size() - filled ? 0 : 3;
}

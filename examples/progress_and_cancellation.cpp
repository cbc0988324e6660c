// Progress and cancellation through the `callback` named parameter: it is called with the
// progress in [0, 1] before each insertion and returns false to stop. Here it prints the progress
// every 10 % and stops halfway; what comes out is then a valid progressive prefix, the same points
// as the first half of a run left to finish.
// Usage: progress_and_cancellation [points.{xyz,ply,off}]   (default: CGAL's kitten scan)
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/read_points.h>
#include <CGAL/intrinsic_simplify_point_set.h>

#include <algorithm>
#include <functional>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_3 Point_3;
namespace ISP = CGAL::Intrinsic_simplification::parameters;

int main(int argc, char** argv)
{
  const std::string file = argc > 1 ? argv[1] : std::string(INTRINSIC_SIMPLIFICATION_DATA) + "/points_3/kitten.xyz";
  std::vector<Point_3> points;
  if (!CGAL::IO::read_points(file, std::back_inserter(points)) || points.size() < 10) {
    std::cerr << "cannot read at least 10 points from " << file << '\n';
    return 1;
  }
  const std::size_t size = points.size() / 5;

  std::vector<Point_3> prefix, full;
  std::vector<double> radii;
  bool stopped = false;
  try {
    //! [callback]
    int printed = -1; // the last tenth printed
    const std::function<bool(double)> halfway = [&](double progress) {
      if (!stopped && int(progress * 10) > printed) {
        printed = int(progress * 10);
        std::cout << "progress " << 10 * printed << " %\n";
      }
      if (progress >= 0.5 && !stopped) { // returning false stops; the call with 1.0 that ends the run comes anyway
        std::cout << "stopping\n";
        stopped = true;
      }
      return !stopped;
    };
    CGAL::intrinsic_simplify_point_set<CGAL::Sequential_tag>(
        points, std::back_inserter(prefix),
        ISP::combine(ISP::insertion_radii(std::ref(radii)),
                     CGAL::parameters::number_of_output_points(size).callback(halfway)));
    //! [callback]

    // The same call without the callback: the interrupted run is its first half.
    CGAL::intrinsic_simplify_point_set<CGAL::Sequential_tag>(points, std::back_inserter(full),
                                                             CGAL::parameters::number_of_output_points(size));
  } catch (const std::exception& e) {
    std::cerr << e.what() << '\n';
    return 1;
  }
  const bool early = stopped && prefix.size() < full.size() && prefix.size() == (size + 1) / 2;
  const bool is_prefix = prefix.size() <= full.size() && std::equal(prefix.begin(), prefix.end(), full.begin());
  std::cout << "stopped after " << prefix.size() << " of " << size << " points (coverage radius of the prefix "
            << radii.back() << " or less); the first " << prefix.size() << " of the full run are the same: "
            << (is_prefix ? "yes" : "NO") << '\n';
  return early && is_prefix && radii.size() == prefix.size() ? 0 : 3;
}

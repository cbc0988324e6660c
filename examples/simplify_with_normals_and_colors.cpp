// A Point_set_3 with normals and colours, simplified in place: the kept points come first with
// every property they had (normals, colours, any other), the removed ones are erased.
// CGAL's ball scan has normals and a segment index per point; colours are added here, one per
// segment, as a viewer would paint them.
// Usage: simplify_with_normals_and_colors [points.ply] [output.ply]   (default: CGAL's ball.ply, no output)
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/Point_set_3/IO.h>
#include <CGAL/intrinsic_simplify_point_set.h>

#include <array>
#include <cstdint>
#include <iostream>
#include <map>
#include <string>

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_3 Point_3;
typedef Kernel::Vector_3 Vector_3;
typedef CGAL::Point_set_3<Point_3> Point_set;
typedef std::array<unsigned char, 3> Color;

int main(int argc, char** argv)
{
  const std::string file = argc > 1 ? argv[1] : std::string(INTRINSIC_SIMPLIFICATION_DATA) + "/points_3/ball.ply";
  Point_set points;
  if (!CGAL::IO::read_point_set(file, points) || points.empty() || !points.has_normal_map()) {
    std::cerr << "cannot read points with normals from " << file << '\n';
    return 1;
  }
  // Colours as PLY's red, green and blue properties: from the segment index where there is one.
  auto segment = points.property_map<int>("segment_index");
  auto red = points.add_property_map<unsigned char>("red", 0).first;
  auto green = points.add_property_map<unsigned char>("green", 0).first;
  auto blue = points.add_property_map<unsigned char>("blue", 0).first;
  for (Point_set::Index i : points) {
    const std::uint32_t s = segment.second ? std::uint32_t(segment.first[i]) : std::uint32_t(i);
    const std::uint32_t hash = (s + 1) * 2654435761u; // a distinct colour per segment
    red[i] = (unsigned char)(hash >> 24), green[i] = (unsigned char)(hash >> 16), blue[i] = (unsigned char)(hash >> 8);
  }
  // What every input position carried, to compare with after the simplification.
  std::multimap<Point_3, std::pair<Vector_3, Color> > before;
  for (Point_set::Index i : points) before.emplace(points.point(i), std::make_pair(points.normal(i), Color{red[i], green[i], blue[i]}));
  const std::size_t input_size = points.size();

  try {
    points.remove(CGAL::intrinsic_simplify_point_set<CGAL::Sequential_tag>(points, CGAL::parameters::select_percentage(5)),
                  points.end());
  } catch (const std::exception& e) {
    std::cerr << e.what() << '\n';
    return 1;
  }
  points.collect_garbage();

  // Every kept point still has the normal and colour it had.
  std::size_t same = 0;
  for (Point_set::Index i : points) {
    const auto range = before.equal_range(points.point(i));
    for (auto it = range.first; it != range.second; ++it)
      if (it->second == std::make_pair(points.normal(i), Color{red[i], green[i], blue[i]})) {
        ++same;
        break;
      }
  }
  const Point_set::Index first = *points.begin();
  std::cout << "kept " << points.size() << " of " << input_size << " points; " << same
            << " have the normal and colour of their input point; the first: " << points.point(first)
            << ", normal " << points.normal(first) << ", colour " << int(red[first]) << ' ' << int(green[first]) << ' '
            << int(blue[first]) << '\n';
  if (argc > 2 && !CGAL::IO::write_point_set(argv[2], points)) {
    std::cerr << "cannot write " << argv[2] << '\n';
    return 1;
  }
  return same == points.size() && !points.empty() ? 0 : 3;
}

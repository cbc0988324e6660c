// Copyright (c) 2026 The Intrinsic_simplification developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// intrinsic_geodesics [INPUT] [-o OUTPUT.ply]
//
// Geodesic distances on a point cloud from one of its points, by Fast Marching in the offset
// band. Without INPUT it runs on CGAL's kitten scan. Prints what it computed; with -o writes the
// points with their distance as a PLY property.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/Point_set_3/IO.h>

#include <CGAL/Intrinsic_simplification/Fast_marching_3.h>
#include <CGAL/Intrinsic_simplification/Offset_band_grid_3.h>

#include <chrono>
#include <cmath>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#ifdef CGAL_LINKED_WITH_TBB
typedef CGAL::Parallel_tag Concurrency_tag;
#else
typedef CGAL::Sequential_tag Concurrency_tag;
#endif

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_3 Point;
typedef CGAL::Point_set_3<Point> Point_set;
namespace IS = CGAL::Intrinsic_simplification;
typedef IS::Offset_band_grid_3<Kernel> Band;

static double seconds_since(std::chrono::steady_clock::time_point t0)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

int main(int argc, char** argv)
{
  std::string input = std::string(INTRINSIC_SIMPLIFICATION_DATA) + "/points_3/kitten.xyz", output;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "-o" && i + 1 < argc) output = argv[++i];
    else if (a == "-h" || a == "--help") {
      std::cout << "usage: intrinsic_geodesics [INPUT.{ply,xyz,off}] [-o OUTPUT.ply]\n";
      return 0;
    } else if (!a.empty() && a[0] == '-') {
      std::cerr << "intrinsic_geodesics: unknown option '" << a << "' (see --help)\n";
      return 2;
    } else input = a;
  }
  try {
    Point_set points;
    if (!CGAL::IO::read_point_set(input, points) || points.empty()) {
      std::cerr << "intrinsic_geodesics: cannot read points from '" << input << "'\n";
      return 1;
    }
    std::cout << "input            " << input << " (" << points.size() << " points)\n";
    auto t0 = std::chrono::steady_clock::now();
    const IS::Offset_band_parameters prm =
        IS::default_offset_band_parameters<Concurrency_tag>(points, points.point_map());
    Band band(points, prm, points.point_map(), Concurrency_tag());
    std::cout << "offset band      h = " << prm.spacing << ", r = " << prm.radius << ": "
              << band.number_of_nodes() << " nodes (" << double(band.number_of_nodes()) / double(points.size())
              << " per point, " << double(band.memory_bytes()) / double(band.number_of_nodes())
              << " bytes per node), built in " << seconds_since(t0) << " s\n";

    IS::Fast_marching_3<Band> fmm(band);
    const Point source = points.point(*points.begin());
    t0 = std::chrono::steady_clock::now();
    fmm.add_source(source, 0);
    const std::size_t accepted = fmm.propagate();
    const double t_fmm = seconds_since(t0);
    std::cout << "front            " << accepted << " nodes in " << t_fmm << " s (" << double(accepted) / t_fmm / 1e6
              << " M nodes/s)\n";

    // Geodesic distance at every input point, evaluated at the point from its home node's anchor.
    auto distance_map = points.add_property_map<double>("geodesic_distance", 0).first;
    double far_geodesic = -1, far_euclidean = 0, sum = 0;
    std::size_t unreached = 0, i = 0;
    for (auto it = points.begin(); it != points.end(); ++it, ++i) {
      const double t = fmm.time_at(points.point(*it), band.home_node(i));
      distance_map[*it] = t;
      if (!std::isfinite(t)) { ++unreached; continue; }
      sum += t;
      if (t > far_geodesic) {
        far_geodesic = t;
        far_euclidean = std::sqrt(CGAL::to_double(CGAL::squared_distance(points.point(*it), source)));
      }
    }
    std::cout << "distances        from point 0: mean " << sum / double(points.size() - unreached)
              << ", farthest " << far_geodesic << " (Euclidean " << far_euclidean << ", ratio "
              << far_geodesic / far_euclidean << "), " << unreached
              << " points in other components (unreached)\n";
    if (!output.empty()) {
      if (!CGAL::IO::write_point_set(output, points)) {
        std::cerr << "intrinsic_geodesics: cannot write '" << output << "'\n";
        return 1;
      }
      std::cout << "written          " << output << " (property geodesic_distance)\n";
    }
  } catch (const std::exception& e) {
    std::cerr << "intrinsic_geodesics: " << e.what() << '\n';
    return 1;
  }
  return 0;
}

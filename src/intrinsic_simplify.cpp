// Copyright (c) 2026 The Intrinsic_simplification developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// intrinsic_simplify [INPUT] -o OUTPUT [--size N | --percent P | --rho R] [--seed S] [--report FILE]
//
// Intrinsic simplification of a point set (PLY / XYZ / OFF, read into a Point_set_3 so that every
// property survives): the kept points in progressive order, each with its insertion radius, and a
// density report (JSON). Without INPUT it runs on CGAL's building scan.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/Point_set_3/IO.h>
#include <CGAL/intrinsic_simplify_point_set.h>

#include <chrono>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#ifdef CGAL_LINKED_WITH_TBB
typedef CGAL::Parallel_tag Concurrency_tag;
#else
typedef CGAL::Sequential_tag Concurrency_tag;
#endif

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef CGAL::Point_set_3<Kernel::Point_3> Point_set;
namespace IS = CGAL::Intrinsic_simplification;
namespace ISP = CGAL::Intrinsic_simplification::parameters;

static int usage(const std::string& error)
{
  if (!error.empty()) std::cerr << "intrinsic_simplify: " << error << '\n';
  std::cerr << "usage: intrinsic_simplify [INPUT.{ply,xyz,off}] -o OUTPUT.{ply,xyz,off}\n"
               "         [--size N | --percent P] [--rho R] [--seed S] [--report REPORT.json]\n"
               "  default INPUT: CGAL's points_3/building.ply; default size: 1% of the input\n";
  return 2;
}

int main(int argc, char** argv)
{
  std::string input = std::string(INTRINSIC_SIMPLIFICATION_DATA) + "/points_3/building.ply", output, report_file;
  double size = 0, percent = 0, rho = 0;
  unsigned int seed = 42;
  auto number = [&](int& i, const std::string& name, double& value) {
    if (i + 1 >= argc) return false;
    char* end = nullptr;
    value = std::strtod(argv[++i], &end);
    if (end == argv[i] || *end != '\0') {
      std::cerr << "intrinsic_simplify: " << name << " takes a number, got '" << argv[i] << "'\n";
      return false;
    }
    return true;
  };
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    double v = 0;
    if (a == "-o" && i + 1 < argc) output = argv[++i];
    else if (a == "--report" && i + 1 < argc) report_file = argv[++i];
    else if (a == "--size") { if (!number(i, a, size)) return usage(""); }
    else if (a == "--percent") { if (!number(i, a, percent)) return usage(""); }
    else if (a == "--rho") { if (!number(i, a, rho)) return usage(""); }
    else if (a == "--seed") { if (!number(i, a, v) || v < 0) return usage("--seed takes a non-negative integer"); seed = unsigned(v); }
    else if (a == "-h" || a == "--help") return usage("");
    else if (!a.empty() && a[0] == '-') return usage("unknown option '" + a + "'");
    else input = a;
  }
  if (output.empty()) return usage("no output file (-o OUTPUT)");
  if (size != 0 && percent != 0) return usage("give --size or --percent, not both");
  if (size == 0 && percent == 0 && rho == 0) percent = 1;
  try {
    Point_set points;
    if (!CGAL::IO::read_point_set(input, points) || points.empty()) {
      std::cerr << "intrinsic_simplify: cannot read points from '" << input << "'\n";
      return 1;
    }
    std::cerr << "intrinsic_simplify: " << input << ", " << points.size() << " points\n";
    std::vector<double> radii;
    IS::Density_report report;
    int last_percent = -1;
    const auto t0 = std::chrono::steady_clock::now();
    auto progress = [&](double p) {
      const int pc = int(p * 100);
      if (pc != last_percent) {
        last_percent = pc;
        std::cerr << "\r[" << std::string(std::size_t(pc / 4), '#') << std::string(std::size_t(25 - pc / 4), ' ')
                  << "] " << pc << "%" << std::flush;
      }
      return true;
    };
    auto common = CGAL::parameters::point_map(points.point_map()).random_seed(seed).callback(std::function<bool(double)>(progress));
    auto outputs = ISP::combine(ISP::insertion_radii(std::ref(radii)), ISP::density_report(std::ref(report)));
    Point_set::iterator first_removed;
    if (rho > 0 && size == 0 && percent == 0)
      first_removed = CGAL::intrinsic_simplify_point_set<Concurrency_tag>(
          points, ISP::combine(ISP::density_bound(rho), outputs, common));
    else if (rho > 0)
      first_removed = CGAL::intrinsic_simplify_point_set<Concurrency_tag>(
          points, ISP::combine(ISP::density_bound(rho), outputs,
                               size > 0 ? common.number_of_output_points(std::size_t(size)).select_percentage(100.0)
                                        : common.number_of_output_points(points.size()).select_percentage(percent)));
    else if (size > 0)
      first_removed = CGAL::intrinsic_simplify_point_set<Concurrency_tag>(
          points, ISP::combine(outputs, common.number_of_output_points(std::size_t(size))));
    else
      first_removed = CGAL::intrinsic_simplify_point_set<Concurrency_tag>(
          points, ISP::combine(outputs, common.select_percentage(percent)));
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::cerr << '\n';
    points.remove(first_removed, points.end());
    points.collect_garbage();
    auto radius_map = points.add_property_map<double>("insertion_radius", 0).first;
    std::size_t k = 0;
    for (auto it = points.begin(); it != points.end(); ++it, ++k) radius_map[*it] = radii[k];
    if (!CGAL::IO::write_point_set(output, points, CGAL::parameters::stream_precision(17))) {
      std::cerr << "intrinsic_simplify: cannot write '" << output << "'\n";
      return 1;
    }
    const std::string json = "{\"input\": \"" + input + "\", \"output\": \"" + output + "\", \"kept\": " +
                             std::to_string(points.size()) + ", \"seconds\": " + std::to_string(seconds) +
                             ", \"density\": " + report.to_json() + "}";
    std::cout << json << '\n';
    if (!report_file.empty()) std::ofstream(report_file) << json << '\n';
    if (!report.ok()) std::cerr << "intrinsic_simplify: density check failed: " << report.failed_clauses() << '\n';
    if (report.number_of_close_pairs > 0)
      std::cerr << "intrinsic_simplify: " << report.number_of_close_pairs
                << " pairs of samples closer than rho - tolerance in Euclidean distance; along the graph "
                << (report.separation_ok ? "none that close (evidence, not a proof)"
                                         : "the nearest " + std::to_string(report.min_close_pair_graph_distance) + " apart")
                << '\n';
  } catch (const std::exception& e) {
    std::cerr << "\nintrinsic_simplify: " << e.what() << '\n';
    return 1;
  }
  return 0;
}

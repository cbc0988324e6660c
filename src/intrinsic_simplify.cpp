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

#include <CLI/CLI.hpp>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <fstream>
#include <functional>
#include <iostream>
#include <regex>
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

namespace {

const char* const program = "intrinsic_simplify: ";

// A plain decimal number: digits with an optional sign, fraction and exponent. No hexadecimal,
// no "inf" or "nan", no leading or trailing blanks.
bool is_decimal(const std::string& s)
{
  static const std::regex decimal("[+-]?([0-9]+\\.?[0-9]*|\\.[0-9]+)([eE][+-]?[0-9]+)?");
  return std::regex_match(s, decimal);
}

bool parse_double(const std::string& s, double& value)
{
  if (!is_decimal(s)) return false;
  errno = 0;
  char* end = nullptr;
  value = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() && std::isfinite(value);
}

// An integer in [lo, hi] written in decimal digits ("+" allowed); integral values in exponent
// notation ("1e6") are accepted when allow_exponent is set.
bool parse_integer(const std::string& s, std::uint64_t lo, std::uint64_t hi, bool allow_exponent, std::uint64_t& value)
{
  static const std::regex digits("\\+?[0-9]+");
  if (std::regex_match(s, digits)) {
    errno = 0;
    char* end = nullptr;
    const unsigned long long v = std::strtoull(s.c_str(), &end, 10);
    if (errno == ERANGE || end != s.c_str() + s.size() || v < lo || v > hi) return false;
    value = v;
    return true;
  }
  double d = 0;
  if (!allow_exponent || !parse_double(s, d) || d != std::floor(d) || d < double(lo) || d > double(hi)) return false;
  value = std::uint64_t(d);
  return true;
}

std::string got(const std::string& s) { return ", got '" + s + "'"; }

}  // namespace

int main(int argc, char** argv)
{
  std::string input = std::string(INTRINSIC_SIMPLIFICATION_DATA) + "/points_3/building.ply", output, report_file;
  std::vector<std::string> inputs;
  std::string size_text, percent_text, rho_text, seed_text;
  std::size_t size = 0;
  double percent = 0, rho = 0;
  unsigned int seed = 42;
  constexpr std::uint64_t max_size = std::uint64_t(1) << 53, max_seed = 0xFFFFFFFFull;

  CLI::App app("Intrinsic simplification of a point set: the kept points in progressive order, each with its\n"
               "insertion radius, and a density report (JSON).", "intrinsic_simplify");
  app.add_option("INPUT", inputs, "input point set {ply,xyz,off}; default: CGAL's points_3/building.ply")
      ->type_name("");
  app.add_option("-o", output, "output point set {ply,xyz,off}")->required()->type_name("OUTPUT");
  auto* size_opt = app.add_option("--size", size_text, "number of points to keep (integer, 1 to 2^53)")
      ->type_name("N")
      ->check(CLI::Validator(
          [&](std::string& s) -> std::string {
            std::uint64_t v = 0;
            if (!parse_integer(s, 1, max_size, true, v))
              return "must be an integer from 1 to 2^53 = " + std::to_string(max_size) + got(s);
            size = std::size_t(v);
            return {};
          },
          "", "size"));
  auto* percent_opt = app.add_option("--percent", percent_text, "percentage of the input to keep, in (0, 100]; default 1")
      ->type_name("P")
      ->check(CLI::Validator(
          [&](std::string& s) -> std::string {
            if (!parse_double(s, percent) || !(percent > 0) || !(percent <= 100))
              return "must be a number greater than 0 and at most 100" + got(s);
            return {};
          },
          "", "percent"));
  size_opt->excludes(percent_opt);
  app.add_option("--rho", rho_text, "density bound: stop when the covering radius drops below R (finite, > 0)")
      ->type_name("R")
      ->check(CLI::Validator(
          [&](std::string& s) -> std::string {
            if (!parse_double(s, rho) || !(rho > 0)) return "must be a finite number greater than 0" + got(s);
            return {};
          },
          "", "rho"));
  app.add_option("--seed", seed_text, "random seed (integer, 0 to 2^32 - 1); default 42")
      ->type_name("S")
      ->check(CLI::Validator(
          [&](std::string& s) -> std::string {
            std::uint64_t v = 0;
            if (!parse_integer(s, 0, max_seed, false, v))
              return "must be an integer from 0 to 2^32 - 1 = " + std::to_string(max_seed) + got(s);
            seed = static_cast<unsigned int>(v);
            return {};
          },
          "", "seed"));
  app.add_option("--report", report_file, "also write the JSON report to this file")->type_name("REPORT.json");
  try {
    app.parse(argc, argv);
    if (inputs.size() > 1) {
      std::string list;
      for (const auto& i : inputs) list += (list.empty() ? "'" : ", '") + i + "'";
      throw CLI::ValidationError("INPUT", "at most one input file, got " + std::to_string(inputs.size()) + ": " + list);
    }
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    return 0;
  } catch (const CLI::ParseError& e) {
    std::cerr << program << e.what() << '\n'
              << "usage: intrinsic_simplify [INPUT.{ply,xyz,off}] -o OUTPUT.{ply,xyz,off}\n"
                 "         [--size N | --percent P] [--rho R] [--seed S] [--report REPORT.json]\n"
                 "  default INPUT: CGAL's points_3/building.ply; default size: 1% of the input; --help for more\n";
    return 2;
  }
  if (!inputs.empty()) input = inputs.front();
  const bool has_size = size_opt->count() > 0, has_percent = percent_opt->count() > 0, has_rho = rho > 0;
  if (!has_size && !has_percent && !has_rho) percent = 1;

  // Open the report and check that the output is writable before the (possibly long) computation.
  std::ofstream report_stream;
  if (!report_file.empty()) {
    report_stream.open(report_file);
    if (!report_stream) {
      std::cerr << program << "cannot open report file '" << report_file << "' for writing: " << std::strerror(errno) << '\n';
      return 1;
    }
  }
  {
    std::ifstream existing(output);
    const bool existed = bool(existing);
    existing.close();
    std::ofstream probe(output, std::ios::app);
    if (!probe) {
      std::cerr << program << "cannot open output file '" << output << "' for writing: " << std::strerror(errno) << '\n';
      return 1;
    }
    probe.close();
    if (!existed) std::remove(output.c_str());
  }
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
    if (has_rho && !has_size && !has_percent)
      first_removed = CGAL::intrinsic_simplify_point_set<Concurrency_tag>(
          points, ISP::combine(ISP::density_bound(rho), outputs, common));
    else if (has_rho)
      first_removed = CGAL::intrinsic_simplify_point_set<Concurrency_tag>(
          points, ISP::combine(ISP::density_bound(rho), outputs,
                               has_size ? common.number_of_output_points(size).select_percentage(100.0)
                                        : common.number_of_output_points(points.size()).select_percentage(percent)));
    else if (has_size)
      first_removed = CGAL::intrinsic_simplify_point_set<Concurrency_tag>(
          points, ISP::combine(outputs, common.number_of_output_points(size)));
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
    if (report_stream.is_open()) {
      report_stream << json << '\n';
      report_stream.close();
      if (!report_stream) {
        std::cerr << program << "cannot write report file '" << report_file << "'\n";
        return 1;
      }
    }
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

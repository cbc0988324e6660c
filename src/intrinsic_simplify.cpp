// Copyright (c) 2026 The Intrinsic_simplification developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// intrinsic_simplify [INPUT] -o OUTPUT [--size N | --percent P] [--rho R] [--seed S] [--report FILE]
//                    [--max-hole-radius R] [--resample [--fit-neighbors K] [--keep-holes]] [--quiet]
//
// Intrinsic simplification of a point set (PLY / XYZ / OFF, read into a Point_set_3 so that every
// property survives in PLY): the kept points in progressive order, each with its insertion radius,
// and a density report (JSON). Without INPUT it runs on CGAL's building scan; without --size,
// --percent or --rho it keeps 10 % of the input. With --resample each kept point is projected onto
// a local jet (intrinsic_resample_point_set) and gets the jet's normal and its source index, and
// the holes the band bridges are filled. The report is printed on stdout (and written to FILE with
// --report); a progress bar on stderr when it is a terminal; --quiet prints neither.
//
// The input is checked before the computation (see point_set_file.h: declared counts against the
// file size, every point read that the file declares, finite coordinates, x, y and z present) and
// is never overwritten; the output and the report are written under temporary names and renamed
// once complete (atomic_output_file.h), so that a failed run leaves no output behind.
//
// Exit codes:
//   0  the output is written and the density report holds
//   1  error (input, output or computation); no output file is left behind
//   2  usage error (an option or its value), with a message naming the option
//   3  the output is written but the density report fails (it says which clause)

#include "atomic_output_file.h"
#include "point_set_file.h"

#include <CGAL/intrinsic_resample_point_set.h>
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
#include <memory>
#include <new>
#include <functional>
#include <iostream>
#include <regex>
#include <string>
#include <vector>

#include <unistd.h> // isatty

#ifdef CGAL_LINKED_WITH_TBB
typedef CGAL::Parallel_tag Concurrency_tag;
#else
typedef CGAL::Sequential_tag Concurrency_tag;
#endif

typedef point_set_file::Point_set Point_set;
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

std::string json_string(const std::string& s)
{
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if ((unsigned char)c < 0x20) {
      char code[8];
      std::snprintf(code, sizeof code, "\\u%04x", (unsigned)(unsigned char)c);
      out += code;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

const char* const exit_codes =
    "Exit codes:\n"
    "  0  the output is written and the density report holds\n"
    "  1  error (input, output or computation); no output file is left behind\n"
    "  2  usage error (an option or its value)\n"
    "  3  the output is written but the density report fails (it says which clause)\n"
    "PLY output keeps every property of the input and adds insertion_radius and border (1 for a\n"
    "border point); with --resample the positions are the projected ones, the normals (nx, ny, nz)\n"
    "the jets' (oriented as the input's normals when it has some, else arbitrarily), and\n"
    "source_index is the input point each came from (4294967295 for a point filling a hole); the\n"
    "density report checks the samples before the projection. XYZ and OFF keep the points and their\n"
    "normals only.";

struct Options
{
  std::string input, output, report_file;
  std::size_t size = 0;
  double percent = 0, rho = 0;
  unsigned int seed = 42;
  bool has_size = false, has_percent = false, has_rho = false;
  bool resample = false, keep_holes = false;
  bool quiet = false;    // nothing on stdout, only errors and warnings on stderr
  bool progress = false; // the progress bar: stderr is a terminal and not --quiet
  unsigned int fit_neighbors = 24;
  double max_hole_radius = 0; // 0: the function's default
};

// Everything that can be refused without reading the points: formats, the input file, the input
// named as an output, and outputs that cannot be created (their temporaries are made here).
struct Files
{
  point_set_file::Format output_format;
  std::unique_ptr<point_set_file::Atomic_output_file> output, report;
};

Files open_files(const Options& o)
{
  namespace PSF = point_set_file;
  Files f;
  PSF::check_input_file(o.input);
  PSF::format_of(o.input, "input");
  f.output_format = PSF::format_of(o.output, "output");
  if (PSF::same_file(o.output, o.input))
    throw PSF::Error("-o " + PSF::in_quotes(o.output) + " names the input file; the input is never overwritten, "
                     "give another output name");
  if (!o.report_file.empty()) {
    if (PSF::same_file(o.report_file, o.input))
      throw PSF::Error("--report " + PSF::in_quotes(o.report_file) + " names the input file; the input is never "
                       "overwritten, give another report name");
    if (PSF::same_file(o.report_file, o.output))
      throw PSF::Error("--report " + PSF::in_quotes(o.report_file) + " names the output file too; give two names");
    f.report = std::make_unique<PSF::Atomic_output_file>(o.report_file, "report");
  }
  f.output = std::make_unique<PSF::Atomic_output_file>(o.output, "output");
  return f;
}

// What the computation gives besides the reordered points.
struct Result
{
  std::vector<double> radii;                           // per kept point
  std::vector<bool> border;                            // per input point
  std::vector<std::pair<Point_set::Point_3, Point_set::Vector_3> > resampled; // per kept point, with --resample
  std::vector<std::size_t> sources;                    // per kept point, with --resample
  IS::Density_report report;
};

// Simplifies (or resamples) `points`, reordered in place: the kept points first, in progressive order.
Point_set::iterator simplify(Point_set& points, const Options& o, Result& result)
{
  int last_percent = -1;
  auto progress = [&](double p) {
    const int pc = int(p * 100);
    if (pc != last_percent) {
      last_percent = pc;
      std::cerr << "\r[" << std::string(std::size_t(pc / 4), '#') << std::string(std::size_t(25 - pc / 4), ' ')
                << "] " << pc << "%" << std::flush;
    }
    return true;
  };
  // The size as the function computes it from a percentage; the whole input when only rho stops.
  const std::size_t target = o.has_size ? o.size
      : o.has_percent || !o.has_rho
          ? (std::max)(std::size_t(1), std::size_t(std::llround(double(points.size()) * o.percent / 100.0)))
          : points.size();
  const auto common = ISP::combine(
      ISP::insertion_radii(std::ref(result.radii)), ISP::border_points(std::ref(result.border)),
      ISP::density_report(std::ref(result.report)),
      CGAL::parameters::point_map(points.point_map()).random_seed(o.seed)
          .callback(o.progress ? std::function<bool(double)>(progress) : std::function<bool(double)>())
          .number_of_output_points(target));
  const auto call = [&](const auto& np) {
    if (!o.resample) return CGAL::intrinsic_simplify_point_set<Concurrency_tag>(points, np);
    const auto fit = ISP::combine(ISP::fitting_neighbors(o.fit_neighbors), ISP::fill_holes(!o.keep_holes),
                                  ISP::source_indices(std::ref(result.sources)), np);
    if (points.has_normal_map())
      CGAL::intrinsic_resample_point_set<Concurrency_tag>(points, std::back_inserter(result.resampled),
                                                          ISP::combine(fit, CGAL::parameters::normal_map(points.normal_map())));
    else
      CGAL::intrinsic_resample_point_set<Concurrency_tag>(points, std::back_inserter(result.resampled), fit);
    // A point filling a hole comes from no input point: a new item, its properties at their defaults.
    std::vector<std::size_t> order = result.sources;
    for (std::size_t& i : order)
      if (i == IS::no_source) {
        i = points.size();
        points.insert();
      }
    result.border.resize(points.size(), false);
    return IS::internal::move_kept_first(points, order);
  };
  const auto with_rho = [&](const auto& np) {
    return o.has_rho ? call(ISP::combine(ISP::density_bound(o.rho), np)) : call(np);
  };
  return o.max_hole_radius > 0 ? with_rho(ISP::combine(ISP::max_offset_radius(o.max_hole_radius), common))
                               : with_rho(common);
}

// With --resample: the kept points moved to their projections, with the jets' normals and the
// index of the input point each came from.
void move_to_projections(Point_set& points, const Result& result)
{
  if (result.resampled.size() != points.size())
    throw std::logic_error("the resampling returned " + std::to_string(result.resampled.size()) + " points for " +
                           std::to_string(points.size()) + " samples");
  if (!points.has_normal_map()) points.add_normal_map();
  point_set_file::remove_property(points, "source_index");
  auto source_map = points.add_property_map<unsigned int>("source_index", 0).first;
  std::size_t k = 0;
  for (auto it = points.begin(); it != points.end(); ++it, ++k) {
    points.point(*it) = result.resampled[k].first;
    points.normal(*it) = result.resampled[k].second;
    source_map[*it] = result.sources[k] == IS::no_source ? 4294967295u : static_cast<unsigned int>(result.sources[k]);
  }
}

// Keeps the points before first_removed, each with its insertion radius and border label (an
// input's own insertion_radius or border, from an earlier run, is replaced, whatever its type: two
// properties of one name would make a PLY that no reader takes). `border` is per input point: a
// point set read from a file has the indices 0 .. n-1, which the in-place simplification reorders
// without moving the properties.
void keep_with_radii(Point_set& points, Point_set::iterator first_removed, const std::vector<double>& radii,
                     const std::vector<bool>& border)
{
  std::vector<unsigned char> kept_border;
  for (auto it = points.begin(); it != first_removed; ++it) kept_border.push_back(border.at(std::size_t(*it)) ? 1 : 0);
  points.remove(first_removed, points.end());
  points.collect_garbage();
  point_set_file::remove_property(points, "insertion_radius");
  point_set_file::remove_property(points, "border");
  auto radius_map = points.add_property_map<double>("insertion_radius", 0).first;
  auto border_map = points.add_property_map<unsigned char>("border", 0).first;
  if (radii.size() != points.size() || kept_border.size() != points.size())
    throw std::logic_error("the simplification returned " + std::to_string(radii.size()) + " radii for " +
                           std::to_string(points.size()) + " points");
  std::size_t k = 0;
  for (auto it = points.begin(); it != points.end(); ++it, ++k) {
    radius_map[*it] = radii[k];
    border_map[*it] = kept_border[k];
  }
}

int run(const Options& o)
{
  namespace PSF = point_set_file;
  Files files = open_files(o);
  Point_set points;
  std::string comments;
  PSF::read(o.input, points, comments);
  if (!o.quiet) std::cerr << program << o.input << ", " << points.size() << " points\n";

  Result result;
  const auto t0 = std::chrono::steady_clock::now();
  const Point_set::iterator first_removed = simplify(points, o, result);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (o.progress) std::cerr << '\n';
  keep_with_radii(points, first_removed, result.radii, result.border);
  if (o.resample) move_to_projections(points, result);
  const std::vector<bool>& border = result.border;
  const IS::Density_report& report = result.report;

  const std::vector<std::string> lost = PSF::properties_lost(points, files.output_format);
  if (!lost.empty()) {
    std::string list;
    for (const auto& name : lost) list += (list.empty() ? "" : ", ") + name;
    std::cerr << program << "note: " << std::filesystem::path(o.output).extension().string()
              << " keeps the points and normals only; not written: " << list << " (write .ply to keep them)\n";
  }
  if (!PSF::write(files.output->stream(), files.output_format, points, comments))
    throw PSF::Error("cannot write output file " + PSF::in_quotes(o.output));
  const std::string json = "{\"input\": " + json_string(o.input) + ", \"output\": " + json_string(o.output) +
                           ", \"kept\": " + std::to_string(points.size()) +
                           ", \"resampled\": " + (o.resample ? "true" : "false") + ", \"hole_points\": " +
                           std::to_string(std::count(result.sources.begin(), result.sources.end(), IS::no_source)) + ", \"border_points\": " +
                           std::to_string(std::count(border.begin(), border.end(), true)) + ", \"seconds\": " + std::to_string(seconds) +
                           ", \"density\": " + report.to_json() + "}";
  if (files.report) files.report->stream() << json << '\n';
  files.output->commit();
  if (files.report) files.report->commit();
  if (!o.quiet) std::cout << json << '\n';

  if (report.number_of_close_pairs > 0)
    std::cerr << program << report.number_of_close_pairs
              << " pairs of samples closer than rho - tolerance in Euclidean distance; along the graph "
              << (report.separation_ok ? "none that close (evidence, not a proof)"
                                       : "the nearest " + std::to_string(report.min_close_pair_graph_distance) + " apart")
              << '\n';
  if (!report.ok()) {
    std::cerr << program << "density check failed: " << report.failed_clauses() << " (the output '" << o.output
              << "' is written; exit code 3)\n";
    return 3;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv)
{
  Options o;
  o.input = std::string(INTRINSIC_SIMPLIFICATION_DATA) + "/points_3/building.ply";
  std::vector<std::string> inputs;
  std::string size_text, percent_text, rho_text, seed_text;
  constexpr std::uint64_t max_size = std::uint64_t(1) << 53, max_seed = 0xFFFFFFFFull;

  CLI::App app("Intrinsic simplification of a point set: the kept points in progressive order, each with its\n"
               "insertion radius, and a density report (JSON).", "intrinsic_simplify");
  app.footer(exit_codes);
  app.add_option("INPUT", inputs, "input point set {ply,xyz,off}; default: CGAL's points_3/building.ply")
      ->type_name("");
  app.add_option("-o", o.output, "output point set {ply,xyz,off}")->required()->type_name("OUTPUT");
  auto* size_opt = app.add_option("--size", size_text, "number of points to keep (integer, 1 to 2^53)")
      ->type_name("N")
      ->check(CLI::Validator(
          [&](std::string& s) -> std::string {
            std::uint64_t v = 0;
            if (!parse_integer(s, 1, max_size, true, v))
              return "must be an integer from 1 to 2^53 = " + std::to_string(max_size) + got(s);
            o.size = std::size_t(v);
            return {};
          },
          "", "size"));
  auto* percent_opt = app.add_option("--percent", percent_text, "percentage of the input to keep, in (0, 100]; default 10")
      ->type_name("P")
      ->check(CLI::Validator(
          [&](std::string& s) -> std::string {
            if (!parse_double(s, o.percent) || !(o.percent > 0) || !(o.percent <= 100))
              return "must be a number greater than 0 and at most 100" + got(s);
            return {};
          },
          "", "percent"));
  size_opt->excludes(percent_opt);
  app.add_option("--rho", rho_text, "density bound: stop when the covering radius drops below R (finite, > 0)")
      ->type_name("R")
      ->check(CLI::Validator(
          [&](std::string& s) -> std::string {
            if (!parse_double(s, o.rho) || !(o.rho > 0)) return "must be a finite number greater than 0" + got(s);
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
            o.seed = static_cast<unsigned int>(v);
            return {};
          },
          "", "seed"));
  app.add_option("--report", o.report_file, "also write the JSON report to this file")->type_name("REPORT.json");
  app.add_flag("--resample", o.resample,
               "project every kept point onto a local jet (denoises; writes normals and source_index) and fill the "
               "holes the band bridges");
  app.add_flag("--keep-holes", o.keep_holes, "with --resample: do not fill holes");
  app.add_flag("-q,--quiet", o.quiet, "print nothing but errors and warnings (no report on stdout, no progress bar)");
  std::string hole_text;
  app.add_option("--max-hole-radius", hole_text,
                 "largest ball of the adaptive band (max_offset_radius, finite, > 0): a hole is bridged, and filled "
                 "with --resample, where its rim's neighbourhoods close across it (within 64 neighbours) and their "
                 "balls, at most R, meet; default 5 times the average spacing")
      ->type_name("R")
      ->check(CLI::Validator(
          [&](std::string& s) -> std::string {
            if (!parse_double(s, o.max_hole_radius) || !(o.max_hole_radius > 0))
              return "must be a finite number greater than 0" + got(s);
            return {};
          },
          "", "max-hole-radius"));
  std::string fit_text;
  auto* fit_opt = app.add_option("--fit-neighbors", fit_text, "with --resample: neighbours of each jet fit (integer, 6 to 1024); default 24")
      ->type_name("K")
      ->check(CLI::Validator(
          [&](std::string& s) -> std::string {
            std::uint64_t v = 0;
            if (!parse_integer(s, 6, 1024, false, v)) return "must be an integer from 6 to 1024" + got(s);
            o.fit_neighbors = static_cast<unsigned int>(v);
            return {};
          },
          "", "fit-neighbors"));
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
                 "         [--max-hole-radius R] [--resample [--fit-neighbors K] [--keep-holes]] [--quiet]\n"
                 "  default INPUT: CGAL's points_3/building.ply; default size: 10% of the input; --help for more\n";
    return 2;
  }
  if (fit_opt->count() > 0 && !o.resample) {
    std::cerr << program << "--fit-neighbors: needs --resample (it sets the neighbours of the jet fits)\n";
    return 2;
  }
  if (o.keep_holes && !o.resample) {
    std::cerr << program << "--keep-holes: needs --resample (only resampling fills holes)\n";
    return 2;
  }
  if (!inputs.empty()) o.input = inputs.front();
  o.progress = !o.quiet && isatty(STDERR_FILENO) == 1;
  o.has_size = size_opt->count() > 0;
  o.has_percent = percent_opt->count() > 0;
  o.has_rho = o.rho > 0;
  if (!o.has_size && !o.has_percent && !o.has_rho) o.percent = 10;
  try {
    return run(o);
  } catch (const std::bad_alloc&) {
    std::cerr << '\n' << program << "out of memory on '" << o.input << "'; no output written\n";
  } catch (const std::exception& e) {
    std::cerr << '\n' << program << e.what() << '\n';
  }
  return 1;
}

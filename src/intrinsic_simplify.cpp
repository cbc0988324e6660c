// Copyright (c) 2026 The Intrinsic_simplification developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// intrinsic_simplify [INPUT] -o OUTPUT [--size N | --percent P | --levels P1,P2,...] [--rho R] [--seed S]
//                    [--weights PROPERTY] [--curvature S] [--report FILE] [--max-hole-radius R]
//                    [--resample [--fit-neighbors K] [--keep-holes]] [--quiet]
//
// Intrinsic simplification of a point set (PLY / XYZ / OFF, read into a Point_set_3 so that every
// property survives in PLY): the kept points in progressive order, each with its insertion radius,
// and a density report (JSON, written with nlohmann-json). Without INPUT it runs on CGAL's building
// scan; without --size, --percent, --levels or --rho it keeps 10 % of the input. With --resample
// each kept point is projected onto a local jet (intrinsic_resample_point_set) and gets the jet's
// normal and its source index, and the holes the band bridges are filled. The report is printed on
// stdout (and written to FILE with --report); a progress bar on stderr when it is a terminal;
// --quiet prints neither.
//
// --levels: one run to the largest level, cut into one file per level (Levels_of_detail), each
// checked by the independent checker for its own coverage radius. One file each rather than one
// file with a `level` property: any viewer or program opens a level on its own, and a coarse
// level is read without the finer ones. --weights: a vertex property of a PLY input as
// point_weights; --curvature S: curvature_sensitivity(S); the tool does not check weighted
// results yet (the library's density_report does), so nothing is checked with either.
//
// The input is checked before the computation (see point_set_file.h: declared counts against the
// file size, every point read that the file declares, finite coordinates, x, y and z present) and
// is never overwritten; the outputs and the report are written under temporary names and renamed
// once complete (atomic_output_file.h), so that a failed run leaves no output behind.
//
// Exit codes (also in --help):
//   0  the output is written and the density report holds (every level's, with --levels); with
//      --weights or --curvature the output is written, unchecked
//   1  error (input, output or computation); no output file is left behind
//   2  usage error (an option or its value), with a message naming the option and its range
//   3  the output is written but the density report fails (it says which clause, and which level)

#include "atomic_output_file.h"
#include "point_set_file.h"

#include <CGAL/Intrinsic_simplification/Density_guarantee_checker.h>
#include <CGAL/Intrinsic_simplification/Levels_of_detail.h>
#include <CGAL/intrinsic_resample_point_set.h>
#include <CGAL/intrinsic_simplify_point_set.h>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <boost/property_map/function_property_map.hpp>

#include <algorithm>
#include <cerrno>
#include <charconv>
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
#include <memory>
#include <new>
#include <optional>
#include <regex>
#include <stdexcept>
#include <string>
#include <vector>

#include <unistd.h> // isatty

#ifdef CGAL_LINKED_WITH_TBB
typedef CGAL::Parallel_tag Concurrency_tag;
#else
typedef CGAL::Sequential_tag Concurrency_tag;
#endif

typedef point_set_file::Point_set Point_set;
typedef nlohmann::ordered_json Json; // the fields in the order written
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

// A usage error found after parsing (an option's value against the input): exit code 2.
struct Usage_error : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

// The shortest text that reads back as `v` ("0.25", "5", "1e-05"): the levels' file names.
std::string shortest(double v)
{
  char buffer[32];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, r.ptr);
}

// The weights' range, as point_weights checks it (arrival times are floats).
constexpr double min_weight = 1e-30, max_weight = 1e30;

const char* const footer =
    "Examples:\n"
    "  intrinsic_simplify scan.ply -o simple.ply --percent 5\n"
    "      keeps 5 % of scan.ply in progressive order; the JSON report on stdout, exit code 3 if it fails\n"
    "  intrinsic_simplify scan.ply -o lod.ply --levels 0.25,1,5 --report lod.json\n"
    "      one run, three files lod_level_0.25.ply, lod_level_1.ply, lod_level_5.ply, each a prefix of\n"
    "      the next and checked for its own coverage radius (the report's \"levels\")\n"
    "  intrinsic_simplify scan.ply -o crowded.ply --size 10000 --weights quality\n"
    "      samples crowd where the vertex property 'quality' is large (distances integrate it)\n"
    "  intrinsic_simplify scan.ply -o features.ply --percent 2 --curvature 3\n"
    "      samples crowd where the surface bends, up to (1 + 3)^2 = 16 times the density of flat parts\n"
    "  intrinsic_simplify scan.xyz -o clean.ply --rho 0.05 --resample\n"
    "      every input point within 0.05 of a sample, samples projected on local jets, holes filled\n"
    "  intrinsic_simplify kitten.xyz -o kitten.ply --size 500 --seed 7 --quiet --report kitten.json\n"
    "\n"
    "Exit codes:\n"
    "  0  the output is written and the density report holds (with --levels every level's); with\n"
    "     --weights or --curvature the output is written and not checked (the tool does not check\n"
    "     weighted distances yet)\n"
    "  1  error (input, output or computation, or a --weights value out of range); no output file is\n"
    "     left behind\n"
    "  2  usage error (an option or its value, including a --weights property the input lacks); the\n"
    "     message names the option and the allowed range\n"
    "  3  the output is written but the density report fails (it says which clause; with --levels,\n"
    "     which level)\n"
    "\n"
    "PLY output keeps every property of the input and adds insertion_radius and border (1 for a\n"
    "border point); with --resample the positions are the projected ones, the normals (nx, ny, nz)\n"
    "the jets' (oriented as the input's normals when it has some, else arbitrarily), and\n"
    "source_index is the input point each came from (4294967295 for a point filling a hole); the\n"
    "density report checks the samples before the projection. XYZ and OFF keep the points and their\n"
    "normals only.\n"
    "\n"
    "LAS (1.2 to 1.4, point data formats 0 to 10, uncompressed; LAZ is refused) is read with its\n"
    "intensity, return numbers, classification and flags, scan angle, user data, point source id,\n"
    "gps_time, colour and nir as properties (not its VLRs, extra bytes or waveforms), and written\n"
    "with the input's version, format, scale and offset; from a non-LAS input as LAS 1.2 format 3\n"
    "with a scale of 0.001 and the offset at the bounding box's minimum (coordinates more than\n"
    "2147483 units above it are refused: write .ply). A PLY output of a LAS input keeps its header\n"
    "in a comment, so a LAS written from that PLY gets the same scale and offset back.";

// One level of --levels: a percentage of the input, its file.
struct Level
{
  double percent = 0;
  std::string file;
};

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
  std::vector<Level> levels;  // --levels, increasing; empty without
  std::string weights;        // --weights: the PLY vertex property; empty without
  double curvature = 0;       // --curvature: the strength of curvature_sensitivity; 0 without

  // Distances are weighted (--weights, --curvature): the tool does not check them yet (its levels'
  // checks would need the curvature weights the library computes inside the call).
  bool weighted() const { return !weights.empty() || curvature > 0; }
};

// The file of a level: OUTPUT's stem, "_level_", the percentage, OUTPUT's extension.
std::string level_file(const std::string& output, double percent)
{
  const std::filesystem::path p(output);
  return (p.parent_path() / (p.stem().string() + "_level_" + shortest(percent) + p.extension().string())).string();
}

// Everything that can be refused without reading the points: formats, the input file, the input
// named as an output, and outputs that cannot be created (their temporaries are made here).
struct Files
{
  point_set_file::Format output_format;
  std::unique_ptr<point_set_file::Atomic_output_file> output, report;
  std::vector<std::unique_ptr<point_set_file::Atomic_output_file> > levels; // with --levels, instead of output
};

Files open_files(const Options& o)
{
  namespace PSF = point_set_file;
  Files f;
  PSF::check_input_file(o.input);
  const PSF::Format input_format = PSF::format_of(o.input, "input");
  if (!o.weights.empty() && input_format != PSF::Format::ply)
    throw Usage_error("--weights: needs a PLY input, whose vertices carry the property " + PSF::in_quotes(o.weights) +
                      "; input " + PSF::in_quotes(o.input) + " is not PLY");
  f.output_format = PSF::format_of(o.output, "output");
  std::vector<std::string> outputs;
  if (o.levels.empty()) outputs.push_back(o.output);
  for (const Level& l : o.levels) outputs.push_back(l.file);
  for (const std::string& out : outputs)
    if (PSF::same_file(out, o.input))
      throw PSF::Error((o.levels.empty() ? "-o " : "--levels: the level file ") + PSF::in_quotes(out) +
                       " names the input file; the input is never overwritten, give another output name");
  if (!o.report_file.empty()) {
    if (PSF::same_file(o.report_file, o.input))
      throw PSF::Error("--report " + PSF::in_quotes(o.report_file) + " names the input file; the input is never "
                       "overwritten, give another report name");
    for (const std::string& out : outputs)
      if (PSF::same_file(o.report_file, out))
        throw PSF::Error("--report " + PSF::in_quotes(o.report_file) + " names the output file too; give two names");
    f.report = std::make_unique<PSF::Atomic_output_file>(o.report_file, "report");
  }
  if (o.levels.empty())
    f.output = std::make_unique<PSF::Atomic_output_file>(o.output, "output");
  else
    for (const Level& l : o.levels) f.levels.push_back(std::make_unique<PSF::Atomic_output_file>(l.file, "output"));
  return f;
}

// The weights of --weights, per point index (a point set read from a file has the indices
// 0 .. n-1), each checked: the property must be a number, each value within the weights' range.
std::vector<double> read_weights(Point_set& points, const Options& o)
{
  namespace PSF = point_set_file;
  const std::string option = "--weights " + PSF::in_quotes(o.weights) + ": ";
  std::vector<double> w(points.size(), 0);
  const bool numeric = PSF::internal::visit_ply_property(points, o.weights, [&](auto& map) {
    for (auto it = points.begin(); it != points.end(); ++it) w.at(std::size_t(*it)) = double(map[*it]);
  });
  if (!numeric) {
    // CGAL leaves list properties out of the point set: the header tells.
    std::ifstream in(o.input, std::ios::binary);
    const PSF::internal::Ply_header header = PSF::internal::read_ply_header(o.input, in);
    for (const PSF::internal::Ply_element& e : header.elements)
      if (PSF::internal::is_vertex_element(e))
        for (const PSF::internal::Ply_property& p : e.properties)
          if (p.name == o.weights && !p.count_type.empty())
            throw Usage_error(option + "a list property (list " + p.count_type + " " + p.type + "); the weights "
                              "must be a scalar property: char, uchar, short, ushort, int, uint, float or double");
    const std::vector<std::string> all = points.properties();
    if (std::find(all.begin(), all.end(), o.weights) != all.end())
      throw Usage_error(option + "this vertex property is not a number (a list?); the weights must be a scalar "
                        "property: char, uchar, short, ushort, int, uint, float or double");
    std::string names;
    for (const std::string& name : all)
      if (PSF::internal::visit_ply_property(points, name, [](auto&) {}))
        names += (names.empty() ? "" : ", ") + name;
    const bool coordinate = o.weights == "x" || o.weights == "y" || o.weights == "z" || o.weights == "nx" ||
                            o.weights == "ny" || o.weights == "nz";
    throw Usage_error(option + "the input's vertices have no such property" +
                      (coordinate ? std::string(" (coordinates and normals are not weights)") : std::string()) +
                      "; their number properties: " + (names.empty() ? std::string("none") : names));
  }
  std::size_t i = 1;
  for (auto it = points.begin(); it != points.end(); ++it, ++i) {
    const double v = w[std::size_t(*it)];
    if (!(v >= min_weight && v <= max_weight))
      throw PSF::Error(option + "vertex " + std::to_string(i) + " (counting from 1) has weight " +
                       IS::internal::number(v) + "; every weight must be a number from 1e-30 to 1e30 (arrival times "
                       "are floats): fix that vertex, or scale all the weights");
  }
  return w;
}

// What the computation gives besides the reordered points.
struct Result
{
  std::vector<double> radii;                           // per kept point
  std::vector<bool> border;                            // per input point
  std::vector<std::pair<Point_set::Point_3, Point_set::Vector_3> > resampled; // per kept point, with --resample
  std::vector<std::size_t> sources;                    // per kept point, with --resample
  IS::Density_report report;                           // without --levels, --weights and --curvature
};

// The size the function computes from a percentage of n points.
std::size_t size_of_percent(std::size_t n, double percent)
{
  return (std::max)(std::size_t(1), std::size_t(std::llround(double(n) * percent / 100.0)));
}

// Simplifies (or resamples) `points`, reordered in place: the kept points first, in progressive
// order. With --levels it samples one point more than the largest level, whose insertion radius is
// that level's coverage radius, and leaves the check to the caller.
Point_set::iterator simplify(Point_set& points, const Options& o, const std::vector<double>& weights, Result& result)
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
  const std::size_t target = !o.levels.empty()
      ? (std::min)(points.size(), size_of_percent(points.size(), o.levels.back().percent) + 1)
      : o.has_size ? o.size
      : o.has_percent || !o.has_rho ? size_of_percent(points.size(), o.percent)
      : points.size();
  const auto common = ISP::combine(
      ISP::insertion_radii(std::ref(result.radii)), ISP::border_points(std::ref(result.border)),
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
  const auto with_hole = [&](const auto& np) {
    return o.max_hole_radius > 0 ? with_rho(ISP::combine(ISP::max_offset_radius(o.max_hole_radius), np))
                                 : with_rho(np);
  };
  // The speed: the weights of --weights, times the curvature's of --curvature. The function's own
  // report at uniform speed only (its distances are unweighted), and not with --levels (checked here).
  const auto weight_map = boost::make_function_property_map<Point_set::Index, double>(
      [&weights](Point_set::Index i) { return weights[std::size_t(i)]; });
  const auto with_curvature = [&](const auto& np) {
    return with_hole(ISP::combine(ISP::curvature_sensitivity(o.curvature), np));
  };
  if (!o.weights.empty()) return with_curvature(ISP::combine(ISP::point_weights(weight_map), common));
  if (o.curvature > 0) return with_curvature(common);
  if (o.levels.empty()) return with_hole(ISP::combine(ISP::density_report(std::ref(result.report)), common));
  return with_hole(common);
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

// A density report as JSON (nlohmann), from its own to_json().
Json report_json(const IS::Density_report& r) { return Json::parse(r.to_json()); }

// Prints the close pairs the Euclidean bound could not certify, as the report measured them.
void note_close_pairs(const IS::Density_report& report, const std::string& what)
{
  if (report.number_of_close_pairs > 0)
    std::cerr << program << what << report.number_of_close_pairs
              << " pairs of samples closer than rho - tolerance in Euclidean distance; along the graph "
              << (report.separation_ok ? "none that close (evidence, not a proof)"
                                       : "the nearest " + std::to_string(report.min_close_pair_graph_distance) + " apart")
              << '\n';
}

typedef IS::Neighbor_graph_density_checker<point_set_file::Kernel> Checker;

// The input as read: the points, the comments its header carries (the outputs keep them), and
// the weights of --weights per point index (empty without).
struct Input
{
  Point_set points;
  std::string comments;
  std::vector<double> weights;
};

Input read_input(const Options& o)
{
  Input in;
  point_set_file::read(o.input, in.points, in.comments);
  if (!o.quiet) std::cerr << program << o.input << ", " << in.points.size() << " points\n";
  if (!o.weights.empty()) in.weights = read_weights(in.points, o);
  return in;
}

// With --levels, out of the points of `n` sampled: the largest level's coverage radius is the
// insertion radius of the point sampled beyond it (0 when every point, or every distinct
// position, is a sample), which is then removed with the rest.
std::unique_ptr<IS::Levels_of_detail> cut_after_largest_level(const Options& o, std::size_t n, Point_set& points,
                                                              Result& result, Point_set::iterator& first_removed)
{
  const std::size_t largest = size_of_percent(n, o.levels.back().percent);
  double final_radius = 0;
  if (result.radii.size() > largest) {
    final_radius = result.radii[largest];
    result.radii.resize(largest);
    first_removed = points.begin() + std::ptrdiff_t(largest);
  }
  return std::make_unique<IS::Levels_of_detail>(result.radii, final_radius);
}

// Says which properties the output format cannot hold.
void note_lost_properties(const Options& o, const Point_set& points, point_set_file::Format format)
{
  namespace PSF = point_set_file;
  const std::vector<std::string> lost = PSF::properties_lost(points, format);
  if (lost.empty()) return;
  std::string list;
  for (const auto& name : lost) list += (list.empty() ? "" : ", ") + name;
  std::cerr << program << "note: " << std::filesystem::path(o.output).extension().string()
            << (format == PSF::Format::las ? " keeps the points and the LAS fields only"
                                           : " keeps the points and normals only")
            << "; not written: " << list << " (write .ply to keep them)\n";
}

// The report's fields before the levels and the density.
Json summary_json(const Options& o, const Point_set& kept, const Result& result, double seconds)
{
  Json json;
  json["input"] = o.input;
  json["output"] = o.levels.empty() ? Json(o.output) : Json(); // the level files are in "levels"
  json["kept"] = kept.size();
  json["resampled"] = o.resample;
  json["hole_points"] = std::count(result.sources.begin(), result.sources.end(), IS::no_source);
  json["border_points"] = std::count(result.border.begin(), result.border.end(), true);
  json["seconds"] = seconds;
  json["curvature"] = o.curvature; // before "weights", which "density" follows (as the tests read it)
  json["weights"] = o.weights.empty() ? Json() : Json(o.weights);
  return json;
}

// What the checks found: the report of the whole output (with --levels, of the largest level),
// and with --levels whether every level holds and which fail.
struct Checks
{
  IS::Density_report report;
  bool levels_ok = true;
  std::string failures;
};

// With --levels: each level, the first points of `points`, checked for its own coverage radius
// (not with a null `checker`: weighted) and written to its file; returns the report's "levels".
Json write_levels(const Options& o, std::size_t n, const Point_set& points, const std::string& comments,
                  const IS::Levels_of_detail& cuts, const Checker* checker, Files& files, Checks& checks)
{
  namespace PSF = point_set_file;
  Json levels = Json::array();
  std::vector<PSF::Kernel::Point_3> samples;
  for (auto it = points.begin(); it != points.end(); ++it) samples.push_back(points.point(*it));
  for (std::size_t l = 0; l < o.levels.size(); ++l) {
    const Level& level = o.levels[l];
    const std::size_t asked = size_of_percent(n, level.percent), k = (std::min)(asked, points.size());
    if (k < asked)
      std::cerr << program << "--levels " << shortest(level.percent) << ": " << asked << " points asked, but the "
                << "input has " << k << " distinct positions: the level has " << k << '\n';
    Json j;
    j["percent"] = level.percent;
    j["file"] = level.file;
    j["size"] = k;
    j["rho"] = cuts.coverage_radius(k);
    j["separation"] = cuts.separation(k);
    if (checker) {
      const IS::Density_report report =
          (*checker)(std::vector<PSF::Kernel::Point_3>(samples.begin(), samples.begin() + std::ptrdiff_t(k)),
                     cuts.coverage_radius(k));
      checks.report = report;
      j["ok"] = report.ok();
      j["failed_clauses"] = report.failed_clauses();
      j["density"] = report_json(report);
      note_close_pairs(report, "level " + shortest(level.percent) + " %: ");
      if (!report.ok())
        checks.failures += (checks.failures.empty() ? "" : "; ") + std::string("level ") + shortest(level.percent) +
                           " % (" + std::to_string(k) + " points, '" + level.file + "'): " + report.failed_clauses();
      checks.levels_ok = checks.levels_ok && report.ok();
    } else {
      j["ok"] = nullptr;
    }
    levels.push_back(j);
    Point_set cut(points);
    cut.remove(cut.begin() + std::ptrdiff_t(k), cut.end());
    cut.collect_garbage();
    if (!PSF::write(files.levels[l]->stream(), files.output_format, cut, comments))
      throw PSF::Error("cannot write output file " + PSF::in_quotes(level.file));
  }
  return levels;
}

// Writes the report, then renames every output from its temporary name at once.
void commit_outputs(const Options& o, const Json& json, Files& files)
{
  // Invalid UTF-8 in a file name is replaced, not refused: the report is still written.
  const auto dump = [&](int indent) { return json.dump(indent, ' ', false, Json::error_handler_t::replace); };
  if (files.report) files.report->stream() << dump(2) << '\n';
  if (files.output) files.output->commit();
  for (auto& f : files.levels) f->commit();
  if (files.report) files.report->commit();
  if (!o.quiet) std::cout << dump(-1) << '\n';
}

// 0, or 3 when a check fails; stderr says which.
int exit_code(const Options& o, const Checks& checks)
{
  if (o.weighted()) {
    if (!o.quiet)
      std::cerr << program << (o.weights.empty() ? "--curvature" : "--weights")
                << ": no density check (the tool does not check weighted distances yet); exit code 0 "
                   "means written, not checked\n";
    return 0;
  }
  if (o.levels.empty()) {
    note_close_pairs(checks.report, "");
    if (!checks.report.ok()) {
      std::cerr << program << "density check failed: " << checks.report.failed_clauses() << " (the output '"
                << o.output << "' is written; exit code 3)\n";
      return 3;
    }
  } else if (!checks.levels_ok) {
    std::cerr << program << "density check failed: " << checks.failures << " (the levels are written; exit code 3)\n";
    return 3;
  }
  return 0;
}

int run(const Options& o)
{
  namespace PSF = point_set_file;
  Files files = open_files(o);
  Input in = read_input(o);
  Point_set& points = in.points;
  const std::size_t n = points.size();

  Result result;
  const auto t0 = std::chrono::steady_clock::now();
  Point_set::iterator first_removed = simplify(points, o, in.weights, result);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (o.progress) std::cerr << '\n';

  // The levels' checker is built on all the input points, before the others are removed.
  std::unique_ptr<IS::Levels_of_detail> cuts;
  std::unique_ptr<Checker> checker;
  if (!o.levels.empty()) {
    cuts = cut_after_largest_level(o, n, points, result, first_removed);
    if (!o.weighted())
      checker = std::make_unique<Checker>(points, points.point_map(), Checker::default_k, Concurrency_tag());
  }
  keep_with_radii(points, first_removed, result.radii, result.border);
  if (o.resample) move_to_projections(points, result);
  note_lost_properties(o, points, files.output_format);

  Json json = summary_json(o, points, result, seconds);
  Checks checks;
  checks.report = result.report;
  if (o.levels.empty()) {
    if (!PSF::write(files.output->stream(), files.output_format, points, in.comments))
      throw PSF::Error("cannot write output file " + PSF::in_quotes(o.output));
  } else {
    json["levels"] = write_levels(o, n, points, in.comments, *cuts, checker.get(), files, checks);
  }
  json["density"] = !o.weighted() ? report_json(checks.report) : Json();
  commit_outputs(o, json, files);
  return exit_code(o, checks);
}

constexpr std::uint64_t max_size = std::uint64_t(1) << 53, max_seed = 0xFFFFFFFFull;

CLI::Validator validator(const char* name, std::function<std::string(std::string&)> f)
{
  return CLI::Validator(std::move(f), "", name);
}

// The value of --levels into `levels`, increasing, with their files left empty; a message when
// it is refused.
std::string parse_levels(const std::string& s, std::vector<Level>& levels)
{
  levels.clear();
  const std::string range = "each level must be a percentage greater than 0 and at most 100";
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = s.find(',', start);
    const std::string item = s.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    Level l;
    if (!parse_double(item, l.percent) || !(l.percent > 0) || !(l.percent <= 100))
      return range + ", got '" + item + "' in '" + s + "' (percentages separated by commas, no blanks)";
    levels.push_back(l);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  std::sort(levels.begin(), levels.end(), [](const Level& a, const Level& b) { return a.percent < b.percent; });
  for (std::size_t i = 1; i < levels.size(); ++i)
    if (levels[i].percent == levels[i - 1].percent)
      return "two levels of " + shortest(levels[i].percent) + " % in '" + s +
             "' (they would write one file); give each percentage once";
  return {};
}

// The command line: the texts CLI11 writes the options' values into (the validators parse them
// into Options), and the options whose presence is read after parsing.
struct Command_line
{
  CLI::App app{"Intrinsic simplification of a point set: the kept points in progressive order, each with its\n"
               "insertion radius, and a density report (JSON) by an independent checker.", "intrinsic_simplify"};
  std::vector<std::string> inputs;
  std::string size_text, percent_text, rho_text, seed_text, levels_text, curvature_text, hole_text, fit_text;
  CLI::Option* size = nullptr;
  CLI::Option* percent = nullptr;
  CLI::Option* fit_neighbors = nullptr;
};

// INPUT, -o and when the sampling stops: --size, --percent, --levels, --rho.
void add_size_options(Command_line& c, Options& o)
{
  CLI::App& app = c.app;
  app.add_option("INPUT", c.inputs, "input point set {ply,xyz,off,las}; default: CGAL's points_3/building.ply")
      ->type_name("");
  app.add_option("-o", o.output,
                 "output point set {ply,xyz,off,las}; with --levels, the stem of the level\n"
                 "files (see --levels)")
      ->required()->type_name("OUTPUT");
  c.size = app.add_option("--size", c.size_text, "number of points to keep, an integer from 1 to 2^53 (more\n"
                                                 "than the input keeps every point)")
      ->type_name("N")
      ->check(validator("size", [&o](std::string& s) -> std::string {
        std::uint64_t v = 0;
        if (!parse_integer(s, 1, max_size, true, v))
          return "must be an integer from 1 to 2^53 = " + std::to_string(max_size) + got(s);
        o.size = std::size_t(v);
        return {};
      }));
  c.percent = app.add_option("--percent", c.percent_text,
                             "percentage of the input to keep, greater than 0 and at most\n"
                             "100; default 10 (unless --size, --levels or --rho)")
      ->type_name("P")
      ->check(validator("percent", [&o](std::string& s) -> std::string {
        if (!parse_double(s, o.percent) || !(o.percent > 0) || !(o.percent <= 100))
          return "must be a number greater than 0 and at most 100" + got(s);
        return {};
      }));
  c.size->excludes(c.percent);
  auto* levels_opt = app.add_option(
      "--levels", c.levels_text,
      "levels of detail: percentages of the input separated by commas,\n"
      "each greater than 0 and at most 100, in any order, no two equal.\n"
      "One run to the largest, then one file per level: OUTPUT's stem,\n"
      "'_level_', the percentage, OUTPUT's extension (-o out.ply, 0.5:\n"
      "out_level_0.5.ply), each a prefix of the next and checked for its\n"
      "own coverage radius; -o OUTPUT itself is not written. Not with\n"
      "--size, --percent, --rho or --resample")
      ->type_name("P1,P2,...")
      ->check(validator("levels", [&o](std::string& s) { return parse_levels(s, o.levels); }));
  levels_opt->excludes(c.size)->excludes(c.percent);
  auto* rho_opt = app.add_option("--rho", c.rho_text,
                                 "density bound: stop once every input point is within R of a\n"
                                 "sample; finite, greater than 0 (with --size or --percent,\n"
                                 "whichever stops first)")
      ->type_name("R")
      ->check(validator("rho", [&o](std::string& s) -> std::string {
        if (!parse_double(s, o.rho) || !(o.rho > 0)) return "must be a finite number greater than 0" + got(s);
        return {};
      }));
  levels_opt->excludes(rho_opt);
}

// --seed, --weights and --curvature.
void add_sampling_options(Command_line& c, Options& o)
{
  CLI::App& app = c.app;
  app.add_option("--seed", c.seed_text, "random seed of the first sample, an integer from 0 to 2^32 - 1;\n"
                                        "default 42")
      ->type_name("S")
      ->check(validator("seed", [&o](std::string& s) -> std::string {
        std::uint64_t v = 0;
        if (!parse_integer(s, 0, max_seed, false, v))
          return "must be an integer from 0 to 2^32 - 1 = " + std::to_string(max_seed) + got(s);
        o.seed = static_cast<unsigned int>(v);
        return {};
      }));
  app.add_option("--weights", o.weights,
                 "a number property of the PLY input's vertices (char to double),\n"
                 "each value from 1e-30 to 1e30: distances integrate it, so that\n"
                 "samples crowd where it is large (point_weights). No density check\n"
                 "then (the tool does not check weighted distances yet): exit code 0 means\n"
                 "written, unchecked, and the report's density is null")
      ->type_name("PROPERTY")
      ->check(validator("weights", [](std::string& s) -> std::string {
        return s.empty() ? "must name a vertex property of the PLY input, got ''" : std::string();
      }));
  app.add_option("--curvature", c.curvature_text,
                 "curvature-sensitive sampling (curvature_sensitivity): points weigh\n"
                 "1 where flat to 1 + S where the surface bends most (its surface\n"
                 "variation), and samples crowd as the square of the weight; S from\n"
                 "0 to 100, default 0 (uniform). Times --weights if given. No density\n"
                 "check then, as with --weights")
      ->type_name("S")
      ->check(validator("curvature", [&o](std::string& s) -> std::string {
        if (!parse_double(s, o.curvature) || !(o.curvature >= 0) || !(o.curvature <= 100))
          return "must be a number from 0 to 100" + got(s);
        return {};
      }));
}

// --report, --resample, --keep-holes, --quiet, --max-hole-radius and --fit-neighbors.
void add_output_options(Command_line& c, Options& o)
{
  CLI::App& app = c.app;
  app.add_option("--report", o.report_file, "also write the JSON report to this file (indented; on stdout,\n"
                                            "one line)")
      ->type_name("REPORT.json");
  app.add_flag("--resample", o.resample,
               "project every kept point onto a local jet (denoises; writes\n"
               "normals and source_index) and fill the holes the band bridges");
  app.add_flag("--keep-holes", o.keep_holes, "with --resample: do not fill holes");
  app.add_flag("-q,--quiet", o.quiet, "print nothing but errors and warnings (no report on stdout, no\n"
                                      "progress bar; the progress bar is drawn only on a terminal)");
  app.add_option("--max-hole-radius", c.hole_text,
                 "largest ball of the adaptive band (max_offset_radius), finite,\n"
                 "greater than 0: a hole is bridged, and filled with --resample,\n"
                 "where its rim's neighbourhoods close across it (within 64\n"
                 "neighbours) and their balls, at most R, meet; default 5 times the\n"
                 "average spacing")
      ->type_name("R")
      ->check(validator("max-hole-radius", [&o](std::string& s) -> std::string {
        if (!parse_double(s, o.max_hole_radius) || !(o.max_hole_radius > 0))
          return "must be a finite number greater than 0" + got(s);
        return {};
      }));
  c.fit_neighbors = app.add_option("--fit-neighbors", c.fit_text,
                                   "with --resample: neighbours of each jet fit, an integer from 6\n"
                                   "to 1024; default 24")
      ->type_name("K")
      ->check(validator("fit-neighbors", [&o](std::string& s) -> std::string {
        std::uint64_t v = 0;
        if (!parse_integer(s, 6, 1024, false, v)) return "must be an integer from 6 to 1024" + got(s);
        o.fit_neighbors = static_cast<unsigned int>(v);
        return {};
      }));
}

const char* const usage =
    "usage: intrinsic_simplify [INPUT.{ply,xyz,off,las}] -o OUTPUT.{ply,xyz,off,las}\n"
    "         [--size N | --percent P | --levels P1,P2,...] [--rho R] [--seed S] [--weights PROPERTY]\n"
    "         [--curvature S] [--report REPORT.json] [--max-hole-radius R] [--resample [--fit-neighbors K] [--keep-holes]]\n"
    "         [--quiet]\n"
    "  default INPUT: CGAL's points_3/building.ply; default size: 10% of the input; --help for more\n";

int usage_error(const std::string& message)
{
  std::cerr << program << message << '\n' << usage;
  return 2;
}

// CLI11's own messages (a value missing, or too many) name the option: its range added.
std::string with_range(std::string message)
{
  const std::pair<const char*, const char*> ranges[] = {
      {"-o", "OUTPUT, a file name ending in .ply, .xyz, .off or .las"},
      {"--size", "N, an integer from 1 to 2^53"},
      {"--percent", "P, a number greater than 0 and at most 100"},
      {"--levels", "P1,P2,..., percentages greater than 0 and at most 100 separated by commas"},
      {"--rho", "R, a finite number greater than 0"},
      {"--seed", "S, an integer from 0 to 2^32 - 1"},
      {"--weights", "PROPERTY, a number property of the PLY input's vertices"},
      {"--curvature", "S, a number from 0 to 100"},
      {"--report", "REPORT.json, a file name"},
      {"--max-hole-radius", "R, a finite number greater than 0"},
      {"--fit-neighbors", "K, an integer from 6 to 1024"}};
  if (message.find("required") != std::string::npos)
    for (const auto& r : ranges)
      if (message.rfind(std::string(r.first) + ":", 0) == 0) message += " (" + std::string(r.first) + " takes " + r.second + ")";
  return message;
}

// Parses the command line into `o`; the exit code when the tool stops there (--help, a usage error).
std::optional<int> parse(Command_line& c, int argc, char** argv)
{
  try {
    c.app.parse(argc, argv);
    if (c.inputs.size() > 1) {
      std::string list;
      for (const auto& i : c.inputs) list += (list.empty() ? "'" : ", '") + i + "'";
      throw CLI::ValidationError("INPUT", "at most one input file, got " + std::to_string(c.inputs.size()) + ": " + list);
    }
  } catch (const CLI::CallForHelp&) {
    std::cout << c.app.help();
    return 0;
  } catch (const CLI::ParseError& e) {
    return usage_error(with_range(e.what()));
  }
  return std::nullopt;
}

// The options that need another one, or exclude one beyond what CLI11 checks; empty if none.
std::string combination_error(const Command_line& c, const Options& o)
{
  if (c.fit_neighbors->count() > 0 && !o.resample)
    return "--fit-neighbors: needs --resample (it sets the neighbours of the jet fits)";
  if (o.keep_holes && !o.resample) return "--keep-holes: needs --resample (only resampling fills holes)";
  if (!o.levels.empty() && o.resample)
    return "--levels: not with --resample (a level's check needs the samples before the projection); "
           "resample one level with --size or --percent";
  return {};
}

// What follows from the options parsed: the input, the levels' files, the progress bar, which
// of size, percentage and bound stop, and the default 10 %.
void complete(const Command_line& c, Options& o)
{
  if (!c.inputs.empty()) o.input = c.inputs.front();
  for (Level& l : o.levels) l.file = level_file(o.output, l.percent);
  o.progress = !o.quiet && isatty(STDERR_FILENO) == 1;
  o.has_size = c.size->count() > 0;
  o.has_percent = c.percent->count() > 0;
  o.has_rho = o.rho > 0;
  if (!o.has_size && !o.has_percent && !o.has_rho && o.levels.empty()) o.percent = 10;
}

}  // namespace

int main(int argc, char** argv)
{
  Options o;
  o.input = std::string(INTRINSIC_SIMPLIFICATION_DATA) + "/points_3/building.ply";
  Command_line c;
  c.app.footer(footer);
  add_size_options(c, o);
  add_sampling_options(c, o);
  add_output_options(c, o);
  if (const std::optional<int> rc = parse(c, argc, argv)) return *rc;
  const std::string wrong = combination_error(c, o);
  if (!wrong.empty()) return usage_error(wrong);
  complete(c, o);
  try {
    return run(o);
  } catch (const Usage_error& e) {
    return usage_error(e.what());
  } catch (const std::bad_alloc&) {
    std::cerr << '\n' << program << "out of memory on '" << o.input << "'; no output written\n";
  } catch (const std::exception& e) {
    std::cerr << '\n' << program << e.what() << '\n';
  }
  return 1;
}

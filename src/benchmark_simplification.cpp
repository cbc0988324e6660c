// Copyright (c) 2026 The Intrinsic_simplification developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Benchmark of intrinsic_simplify_point_set() against the usual simplifications, same output size.
//
//   benchmark_simplification [--cases building,armadillo1m] [--large] [--skip-bruteforce] [--scaling]
//
// 1. Cases: CGAL's points_3/building.ply (100k points) -> 1000 and -> 10000 ("building"); the
//    armadillo sampled to 1,000,000 points -> 10,000 ("armadillo1m"); with --large (or the case
//    "armadillo4m") 4,000,000 -> 40,000.
// 2. Per case, five methods tuned to the same output size M: ours (with and without its density
//    report), CGAL::grid_simplify_point_set (cell size by bisection), CGAL::hierarchy_simplify_point_set
//    (cluster size, then maximum variation, by bisection), a random subset, and a brute-force
//    Euclidean farthest point sampling (O(N M), estimated from 200 iterations when N M > 4e10).
//    Quality of every output measured geodesically by ONE Fast_marching_density_checker on an
//    Offset_band_grid_3 with the band parameters ours uses for the case, plus the coefficient of
//    variation of the Euclidean nearest-neighbour spacing of the output.
// 3. --scaling: time of ours against output size (building 100k -> 250 .. 8000) and against input
//    size at 1% (armadillo sampled to 100k .. 1.6M). With --scaling alone only this section runs;
//    add --cases to run both.
//
// This is a benchmark, not a test: build it in Release. It prints a plain-text report.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/read_points.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Random.h>
#include <CGAL/Polygon_mesh_processing/distance.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/grid_simplify_point_set.h>
#include <CGAL/hierarchy_simplify_point_set.h>
#include <CGAL/property_map.h>
#include <CGAL/tags.h>
#include <CGAL/version.h>

#include <boost/version.hpp>

#include <CGAL/Intrinsic_simplification/Density_guarantee_checker.h>
#include <CGAL/Intrinsic_simplification/Offset_band_grid_3.h>
#include <CGAL/Intrinsic_simplification/internal/Point_components.h>
#include <CGAL/intrinsic_simplify_point_set.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/info.h>
#endif
#ifdef __GLIBC__
#include <malloc.h> // malloc_trim
#endif
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <fstream>
#include <functional>
#include <iterator>
#include <limits>
#include <map>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#ifndef INTRINSIC_SIMPLIFICATION_DATA
#define INTRINSIC_SIMPLIFICATION_DATA "data"
#endif

namespace IS = CGAL::Intrinsic_simplification;
namespace ISP = CGAL::Intrinsic_simplification::parameters;

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef IS::Offset_band_grid_3<K> Band;
typedef IS::Fast_marching_density_checker<Band> Checker;
// Identity_property_map<const Point>: with <Point>, CGAL 5.5's compute_average_spacing() on a const
// range does not compile (see benchmark_geodesic_engine.cpp).
typedef CGAL::Identity_property_map<const Point> Point_map;
typedef CGAL::Search_traits_3<K> Knn_traits;
typedef CGAL::Orthogonal_k_neighbor_search<Knn_traits> Knn;
typedef Knn::Tree Knn_tree;

#ifdef CGAL_LINKED_WITH_TBB
typedef CGAL::Parallel_tag Fast_tag;
static const char* const fast_tag_name = "Parallel_tag";
#else
typedef CGAL::Sequential_tag Fast_tag;
static const char* const fast_tag_name = "Sequential_tag (TBB not linked)";
#endif

namespace {

// ------------------------------------------------------------------------------------------
// Timing and memory (from benchmark_geodesic_engine.cpp)
// ------------------------------------------------------------------------------------------

typedef std::chrono::steady_clock Clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// A field of /proc/self/status in kB, or -1 when unavailable.
long status_kb(const char* key)
{
  std::ifstream in("/proc/self/status");
  std::string line;
  const std::size_t len = std::strlen(key);
  while (std::getline(in, line))
    if (line.compare(0, len, key) == 0 && line.size() > len && line[len] == ':')
      return std::atol(line.c_str() + len + 1);
  return -1;
}

double rss_mib() { const long k = status_kb("VmRSS"); return k < 0 ? -1 : double(k) / 1024.0; }
double hwm_mib() { const long k = status_kb("VmHWM"); return k < 0 ? -1 : double(k) / 1024.0; }

// Resets VmHWM to the current VmRSS (Linux >= 4.0: "5" > /proc/self/clear_refs).
bool reset_peak()
{
  std::FILE* f = std::fopen("/proc/self/clear_refs", "w");
  if (!f) return false;
  const bool ok = std::fputs("5", f) >= 0;
  return (std::fclose(f) == 0) && ok;
}

// CPU used by other processes (the machine is shared): busy time of /proc/stat minus our own.
struct Cpu_snapshot
{
  double busy_s = -1, self_s = 0;
  Clock::time_point t = Clock::now();
};

Cpu_snapshot cpu_snapshot()
{
  Cpu_snapshot c;
  std::ifstream in("/proc/stat");
  std::string cpu;
  unsigned long long v[8] = {0, 0, 0, 0, 0, 0, 0, 0}; // user nice system idle iowait irq softirq steal
  if (in >> cpu && cpu == "cpu") {
    for (auto& x : v) in >> x;
    if (in) c.busy_s = double(v[0] + v[1] + v[2] + v[5] + v[6] + v[7]) / double(sysconf(_SC_CLK_TCK));
  }
  rusage ru;
  if (getrusage(RUSAGE_SELF, &ru) == 0)
    c.self_s = double(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) + 1e-6 * double(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
  return c;
}

// Average number of cores busy with other processes since `from` (-1 when unknown).
double other_cores_since(const Cpu_snapshot& from)
{
  const Cpu_snapshot now = cpu_snapshot();
  const double wall = std::chrono::duration<double>(now.t - from.t).count();
  if (from.busy_s < 0 || now.busy_s < 0 || wall <= 0) return -1;
  return (std::max)(0.0, ((now.busy_s - from.busy_s) - (now.self_s - from.self_s)) / wall);
}

bool peak_resettable = false;
double lifetime_peak_mib = 0; // max of VmHWM over all readings (VmHWM is reset per stage)

// A memory stage: freed heap memory returned to the system (malloc_trim), VmHWM reset, so that
// the peak increase of the stage is VmHWM at its end minus VmRSS at its start.
struct Stage
{
  double rss0_mib = 0;
  Cpu_snapshot cpu;
};

Stage begin_stage()
{
#ifdef __GLIBC__
  malloc_trim(0);
#endif
  lifetime_peak_mib = (std::max)(lifetime_peak_mib, hwm_mib());
  if (peak_resettable) reset_peak();
  Stage s;
  s.rss0_mib = rss_mib();
  s.cpu = cpu_snapshot();
  return s;
}

// Peak VmRSS increase of the stage in bytes (NaN when VmHWM cannot be reset).
double stage_peak_bytes(const Stage& s)
{
  const double h = hwm_mib();
  lifetime_peak_mib = (std::max)(lifetime_peak_mib, h);
  if (!peak_resettable) return std::numeric_limits<double>::quiet_NaN();
  return (std::max)(0.0, (h - s.rss0_mib) * 1048576.0);
}

// ------------------------------------------------------------------------------------------
// Formatting
// ------------------------------------------------------------------------------------------

std::string with_commas(std::size_t v)
{
  std::string s = std::to_string(v), out;
  int k = 0;
  for (auto it = s.rbegin(); it != s.rend(); ++it) {
    if (k && k % 3 == 0) out.push_back(',');
    out.push_back(*it);
    ++k;
  }
  return std::string(out.rbegin(), out.rend());
}

void rule(char c = '-') { std::printf("%s\n", std::string(110, c).c_str()); }

std::string fmt(const char* f, double v)
{
  if (std::isnan(v)) return "n/a";
  if (std::isinf(v)) return "inf";
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

// Least-squares slope of log(y) against log(x).
double loglog_slope(const std::vector<double>& x, const std::vector<double>& y)
{
  const std::size_t n = x.size();
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double a = std::log(x[i]), b = std::log(y[i]);
    sx += a; sy += b; sxx += a * a; sxy += a * b;
  }
  return (double(n) * sxy - sx * sy) / (double(n) * sxx - sx * sx);
}

// ------------------------------------------------------------------------------------------
// Command line
// ------------------------------------------------------------------------------------------

struct Options
{
  std::vector<std::string> cases = {"building", "armadillo1m"};
  bool cases_given = false;
  bool large = false;
  bool skip_bruteforce = false;
  bool scaling = false;
  std::vector<double> resolutions; // --grid-resolutions: extra rows of ours on coarser (or finer) grids
};

void usage(const char* argv0)
{
  std::printf("usage: %s [--cases building,armadillo1m] [--large] [--skip-bruteforce] [--scaling]\n"
              "          [--grid-resolutions K1,K2,...]\n"
              "  --cases            comma-separated among building (100k -> 1000 and -> 10000), armadillo1m\n"
              "                     (1M -> 10k), armadillo4m (4M -> 40k); default building,armadillo1m\n"
              "  --large            adds armadillo4m\n"
              "  --skip-bruteforce  no brute-force farthest point sampling\n"
              "  --scaling          time of ours against output size and input size (figure 7); alone, it\n"
              "                     runs only this section (give --cases to run the cases too)\n"
              "  --grid-resolutions one more row of ours per K, with the grid spacing h = S/K (S the ideal\n"
              "                     output spacing s_avg sqrt(N/M); the default is K = 8): the speed/quality trade\n",
              argv0);
}

Options parse(int argc, char** argv)
{
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--cases" || a.rfind("--cases=", 0) == 0) {
      std::string list;
      if (a == "--cases") {
        if (i + 1 >= argc) throw std::invalid_argument("--cases needs a comma-separated list");
        list = argv[++i];
      } else
        list = a.substr(8);
      o.cases.clear();
      o.cases_given = true;
      std::stringstream ss(list);
      std::string tok;
      while (std::getline(ss, tok, ',')) {
        if (tok != "building" && tok != "armadillo1m" && tok != "armadillo4m")
          throw std::invalid_argument("unknown case '" + tok + "' (building, armadillo1m, armadillo4m)");
        o.cases.push_back(tok);
      }
    } else if (a == "--large")
      o.large = true;
    else if (a == "--skip-bruteforce")
      o.skip_bruteforce = true;
    else if (a == "--scaling")
      o.scaling = true;
    else if (a == "--grid-resolutions") {
      if (i + 1 >= argc) throw std::invalid_argument("--grid-resolutions needs a comma-separated list of numbers");
      const std::string list = argv[++i];
      if (list.empty() || list.back() == ',') throw std::invalid_argument("--grid-resolutions: empty entry in '" + list + "'");
      std::stringstream ss(list);
      std::string tok;
      while (std::getline(ss, tok, ',')) {
        std::size_t used = 0;
        double k = 0;
        try {
          k = std::stod(tok, &used);
        } catch (const std::exception&) {
          used = 0;
        }
        if (tok.empty() || used != tok.size() || !(k >= 1 && k <= 16))
          throw std::invalid_argument("--grid-resolutions: '" + tok + "' is not a number in [1, 16]");
        o.resolutions.push_back(k);
      }
    }
    else if (a == "--help" || a == "-h") {
      usage(argv[0]);
      std::exit(0);
    } else
      throw std::invalid_argument("unknown argument '" + a + "' (see --help)");
  }
  if (o.scaling && !o.cases_given) o.cases.clear();
  if (o.large && std::find(o.cases.begin(), o.cases.end(), "armadillo4m") == o.cases.end())
    o.cases.push_back("armadillo4m");
  return o;
}

// ------------------------------------------------------------------------------------------
// Inputs
// ------------------------------------------------------------------------------------------

std::vector<Point> read_building()
{
  const std::string file = std::string(INTRINSIC_SIMPLIFICATION_DATA) + "/points_3/building.ply";
  std::vector<Point> pts;
  const auto t0 = Clock::now();
  if (!CGAL::IO::read_points(file, std::back_inserter(pts)) || pts.empty())
    throw std::runtime_error("cannot read the points of '" + file + "'");
  std::printf("input: %s: %s points, read in %.3f s (CGAL::IO::read_points)\n", file.c_str(),
              with_commas(pts.size()).c_str(), seconds_since(t0));
  return pts;
}

const Mesh& armadillo_mesh()
{
  static Mesh mesh;
  static bool loaded = false;
  if (!loaded) {
    const std::string file = std::string(INTRINSIC_SIMPLIFICATION_DATA) + "/meshes/armadillo.off";
    const auto t0 = Clock::now();
    if (!CGAL::IO::read_polygon_mesh(file, mesh) || num_faces(mesh) == 0)
      throw std::runtime_error("cannot read the triangle mesh '" + file + "'");
    if (!CGAL::is_triangle_mesh(mesh)) throw std::runtime_error("'" + file + "' is not a triangle mesh");
    std::printf("input: %s: %zu vertices, %zu faces, read in %.3f s\n", file.c_str(), std::size_t(num_vertices(mesh)),
                std::size_t(num_faces(mesh)), seconds_since(t0));
    loaded = true;
  }
  return mesh;
}

std::vector<Point> sample_armadillo(std::size_t N)
{
  const Mesh& mesh = armadillo_mesh();
  std::vector<Point> points;
  points.reserve(N);
  const auto t0 = Clock::now();
  // random_seed(42) only seeds the choice of the triangle: CGAL 5.5's Generic_random_point_generator
  // places the point in it with CGAL::get_default_random(). Seed that too, for reproducible inputs.
  CGAL::get_default_random() = CGAL::Random(42);
  CGAL::Polygon_mesh_processing::sample_triangle_mesh(
      mesh, std::back_inserter(points),
      CGAL::parameters::number_of_points_on_faces(N).do_sample_vertices(false).do_sample_edges(false).random_seed(42u));
  std::printf("input: armadillo sampled with sample_triangle_mesh (random uniform on faces, random_seed 42 and"
              " get_default_random() seeded 42): %s points in"
              " %.3f s [not timed below]\n",
              with_commas(points.size()).c_str(), seconds_since(t0));
  return points;
}

// ------------------------------------------------------------------------------------------
// Methods
// ------------------------------------------------------------------------------------------

struct Quality
{
  bool valid = false;
  double coverage = 0, min_sep = 0, ratio = 0, max_neighbor = 0, tolerance = 0, neighbor_tolerance = 0;
  std::size_t empty_components = 0, uncovered_points = 0; // band components without a sample, their input points
  std::size_t pairs = 0;
  bool sep_ok = false, neighbors_ok = false;
  double nn_mean = 0, nn_cv = 0, nn_min = 0;
  double eval_s = 0;
};

struct Method_result
{
  std::string name;
  std::size_t size = 0;
  double time_s = std::numeric_limits<double>::quiet_NaN();
  bool time_estimated = false;
  double tuning_s = std::numeric_limits<double>::quiet_NaN();
  int tuning_runs = 0;
  double peak_bytes = std::numeric_limits<double>::quiet_NaN();
  double other_cores = -1;
  bool has_samples = false;
  std::vector<Point> samples;
  Quality quality;
  std::string note;
};

// Ours, timed, without or with the density report, on one grid or coarse to fine; `resolution`
// > 0 sets the grid spacing to the ideal output spacing over it (the default is 8).
Method_result run_ours(const std::vector<Point>& points, std::size_t M, bool with_report, IS::Density_report* report,
                       bool coarse_to_fine = false, double resolution = 0, double output_spacing = 0)
{
  Method_result r;
  r.name = with_report ? "ours + density_report" : coarse_to_fine ? "ours, coarse_to_fine" : "ours";
  if (resolution > 0) r.name = fmt("ours, h = S/%g", resolution);
  std::vector<Point> out;
  out.reserve(M);
  const Stage st = begin_stage();
  const auto t0 = Clock::now();
  if (with_report)
    CGAL::intrinsic_simplify_point_set<Fast_tag>(
        points, std::back_inserter(out),
        ISP::combine(ISP::density_report(std::ref(*report)), CGAL::parameters::number_of_output_points(M)));
  else if (resolution > 0)
    CGAL::intrinsic_simplify_point_set<Fast_tag>(
        points, std::back_inserter(out),
        ISP::combine(ISP::grid_spacing(output_spacing / resolution), CGAL::parameters::number_of_output_points(M)));
  else
    CGAL::intrinsic_simplify_point_set<Fast_tag>(
        points, std::back_inserter(out),
        ISP::combine(ISP::coarse_to_fine(coarse_to_fine), CGAL::parameters::number_of_output_points(M)));
  r.time_s = seconds_since(t0);
  r.peak_bytes = stage_peak_bytes(st);
  r.other_cores = other_cores_since(st.cpu);
  r.size = out.size();
  r.samples = std::move(out);
  r.has_samples = true;
  return r;
}

bool within(std::size_t c, std::size_t M) { return std::abs(double(c) - double(M)) <= 0.05 * double(M); }

// grid_simplify_point_set: cell size by bisection (in log space, after power-law steps to bracket
// the target) on a copy, then a final timed run on a fresh copy.
Method_result run_grid(const std::vector<Point>& points, std::size_t M, double s)
{
  Method_result r;
  r.name = "grid_simplify";
  const std::size_t N = points.size();
  const auto t_tune = Clock::now();
  std::vector<Point> work(points);
  // The count does not depend on the order of the range, so the copy is reused.
  auto count = [&](double eps) {
    ++r.tuning_runs;
    return std::size_t(std::distance(work.begin(), CGAL::grid_simplify_point_set(work, eps)));
  };
  double lo = 0, hi = 0; // lo: largest cell size with too many points, hi: smallest with too few
  double eps = s * std::sqrt(double(N) / double(M)), best_eps = eps;
  std::size_t best_c = 0;
  for (int it = 0; it < 60; ++it) {
    const std::size_t c = count(eps);
    if (best_c == 0 || std::abs(double(c) - double(M)) < std::abs(double(best_c) - double(M))) {
      best_c = c;
      best_eps = eps;
    }
    if (within(c, M)) break;
    if (c > M) lo = (std::max)(lo, eps);
    else hi = (hi == 0) ? eps : (std::min)(hi, eps);
    if (lo > 0 && hi > 0) {
      if (hi / lo < 1 + 1e-9) break;
      eps = std::sqrt(lo * hi);
    } else
      eps *= std::pow(double(std::max<std::size_t>(c, 1)) / double(M), 0.5) * (c > M ? 1.02 : 0.98);
  }
  r.tuning_s = seconds_since(t_tune);
  work.clear();
  work.shrink_to_fit();

  std::vector<Point> copy(points); // the in-place method works on the user's range: the copy is not counted
  const Stage st = begin_stage();
  const auto t0 = Clock::now();
  const auto first_removed = CGAL::grid_simplify_point_set(copy, best_eps);
  r.time_s = seconds_since(t0);
  r.peak_bytes = stage_peak_bytes(st);
  r.other_cores = other_cores_since(st.cpu);
  r.samples.assign(copy.begin(), first_removed);
  r.size = r.samples.size();
  r.has_samples = true;
  char buf[160];
  std::snprintf(buf, sizeof buf, "cell size %.6g (= %.3f s_avg), %d tuning runs", best_eps, best_eps / s, r.tuning_runs);
  r.note = buf;
  return r;
}

// hierarchy_simplify_point_set: integer bisection on the cluster size (maximum_variation 1/3, which
// disables the variation criterion); if no integer size lands within 5%, bisection on
// maximum_variation at the smallest size giving too few points.
Method_result run_hierarchy(const std::vector<Point>& points, std::size_t M)
{
  Method_result r;
  r.name = "hierarchy_simplify";
  const std::size_t N = points.size();
  const auto t_tune = Clock::now();
  std::map<std::pair<unsigned, double>, std::size_t> cache;
  auto count = [&](unsigned S, double v) {
    auto it = cache.find({S, v});
    if (it != cache.end()) return it->second;
    ++r.tuning_runs;
    std::vector<Point> work(points);
    const std::size_t c = std::size_t(std::distance(
        work.begin(),
        CGAL::hierarchy_simplify_point_set(work, CGAL::parameters::size(S).maximum_variation(v))));
    cache[{S, v}] = c;
    return c;
  };
  const double v_max = 1.0 / 3.0;
  unsigned S_lo = 0, S_hi = 0; // S_lo: largest size with too many points, S_hi: smallest with too few
  unsigned S = (std::max)(1u, unsigned(std::lround(0.75 * double(N) / double(M))));
  unsigned best_S = S;
  double best_v = v_max;
  std::size_t best_c = 0;
  auto consider = [&](unsigned s_, double v_, std::size_t c) {
    if (best_c == 0 || std::abs(double(c) - double(M)) < std::abs(double(best_c) - double(M))) {
      best_c = c; best_S = s_; best_v = v_;
    }
  };
  bool done = false;
  for (int it = 0; it < 60 && !done; ++it) {
    const std::size_t c = count(S, v_max);
    consider(S, v_max, c);
    if (within(c, M)) { done = true; break; }
    if (c > M) S_lo = (std::max)(S_lo, S);
    else S_hi = (S_hi == 0) ? S : (std::min)(S_hi, S);
    if (S_lo > 0 && S_hi > 0) {
      if (S_hi - S_lo <= 1) break;
      S = (S_lo + S_hi) / 2;
    } else {
      const double f = double(std::max<std::size_t>(c, 1)) / double(M);
      unsigned next = unsigned((std::max)(1.0, std::round(double(S) * f * (c > M ? 1.02 : 0.98))));
      if (next == S) next = c > M ? S + 1 : (std::max)(1u, S - 1);
      if (S == 1 && c < M) break; // cannot give more
      S = next;
    }
  }
  if (!done && S_hi > 0) {
    // Smaller maximum_variation splits more: more points. Bracket, then bisect in log space.
    double v_hi = v_max, v_lo = 0; // v_hi: too few points; v_lo: too many
    double v = v_max / 2;
    for (int it = 0; it < 40; ++it) {
      const std::size_t c = count(S_hi, v);
      consider(S_hi, v, c);
      if (within(c, M)) break;
      if (c > M) v_lo = (std::max)(v_lo, v);
      else v_hi = (std::min)(v_hi, v);
      if (v_lo > 0) {
        if (v_hi / v_lo < 1 + 1e-6) break;
        v = std::sqrt(v_lo * v_hi);
      } else
        v /= 2;
    }
  }
  r.tuning_s = seconds_since(t_tune);

  std::vector<Point> copy(points);
  const Stage st = begin_stage();
  const auto t0 = Clock::now();
  const auto first_removed =
      CGAL::hierarchy_simplify_point_set(copy, CGAL::parameters::size(best_S).maximum_variation(best_v));
  r.time_s = seconds_since(t0);
  r.peak_bytes = stage_peak_bytes(st);
  r.other_cores = other_cores_since(st.cpu);
  r.samples.assign(copy.begin(), first_removed);
  r.size = r.samples.size();
  r.has_samples = true;
  char buf[160];
  std::snprintf(buf, sizeof buf, "size %u, maximum_variation %.4g, %d tuning runs", best_S, best_v, r.tuning_runs);
  r.note = buf;
  return r;
}

Method_result run_random(const std::vector<Point>& points, std::size_t M)
{
  Method_result r;
  r.name = "random subset";
  const Stage st = begin_stage();
  const auto t0 = Clock::now();
  std::vector<std::size_t> idx(points.size());
  for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = i;
  std::mt19937 rng(42);
  std::shuffle(idx.begin(), idx.end(), rng);
  std::vector<Point> out;
  out.reserve(M);
  for (std::size_t i = 0; i < M && i < idx.size(); ++i) out.push_back(points[idx[i]]);
  r.time_s = seconds_since(t0);
  r.peak_bytes = stage_peak_bytes(st);
  r.other_cores = other_cores_since(st.cpu);
  r.samples = std::move(out);
  r.size = r.samples.size();
  r.has_samples = true;
  r.note = "std::shuffle of the indices (std::mt19937, seed 42), first M";
  return r;
}

// Brute-force Euclidean farthest point sampling (Open3D's FarthestPointDownSample, PCL's
// FarthestPointSampling): per-point squared distance to the samples, M passes over the input,
// single thread. Starts at point 0. Runs at most `iterations` passes.
std::vector<std::size_t> brute_force_fps(const std::vector<Point>& points, std::size_t M, std::size_t iterations)
{
  const std::size_t n = points.size();
  std::vector<double> x(n), y(n), z(n), d(n, std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < n; ++i) { x[i] = points[i].x(); y[i] = points[i].y(); z[i] = points[i].z(); }
  std::vector<std::size_t> out;
  out.reserve(M);
  std::size_t cur = 0;
  out.push_back(cur);
  for (std::size_t k = 1; k < M && k <= iterations; ++k) {
    const double cx = x[cur], cy = y[cur], cz = z[cur];
    double best = -1;
    std::size_t arg = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const double dx = x[i] - cx, dy = y[i] - cy, dz = z[i] - cz;
      const double dd = dx * dx + dy * dy + dz * dz;
      const double di = dd < d[i] ? dd : d[i];
      d[i] = di;
      if (di > best) { best = di; arg = i; }
    }
    cur = arg;
    out.push_back(cur);
  }
  return out;
}

Method_result run_bruteforce(const std::vector<Point>& points, std::size_t M)
{
  Method_result r;
  r.name = "brute-force FPS";
  const double work = double(points.size()) * double(M);
  const bool estimate = work > 4e10;
  const std::size_t iterations = estimate ? 200 : M;
  const Stage st = begin_stage();
  const auto t0 = Clock::now();
  const std::vector<std::size_t> idx = brute_force_fps(points, M, iterations);
  const double t = seconds_since(t0);
  r.peak_bytes = stage_peak_bytes(st);
  r.other_cores = other_cores_since(st.cpu);
  if (estimate) {
    r.time_s = t * double(M - 1) / double(iterations);
    r.time_estimated = true;
    r.size = M;
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "N M = %.3g > 4e10: NOT RUN to the end; time ESTIMATED from the first %zu passes (%.3f s) x (M-1)/%zu;"
                  " no output, no quality",
                  work, iterations, t, iterations);
    r.note = buf;
  } else {
    r.time_s = t;
    for (std::size_t i : idx) r.samples.push_back(points[i]);
    r.size = r.samples.size();
    r.has_samples = true;
    char buf[160];
    std::snprintf(buf, sizeof buf, "single thread, SoA doubles, start at point 0; N M = %.3g point updates, %.2f ns each",
                  work, 1e9 * t / (double(points.size()) * double(M - 1)));
    r.note = buf;
  }
  return r;
}

// ------------------------------------------------------------------------------------------
// Quality
// ------------------------------------------------------------------------------------------

// Connected components of the band (internal::label_components()), and the input
// points of each: a sampling that misses a component has an infinite coverage radius.
struct Components
{
  std::vector<std::uint32_t> of_node;
  std::vector<std::size_t> points; // input points per component
};

Components band_components(const Band& band)
{
  Components c;
  c.points.assign(IS::internal::label_components(band, c.of_node).size(), 0);
  for (std::size_t i = 0; i < band.number_of_input_points(); ++i) ++c.points[c.of_node[band.home_node(i)]];
  return c;
}

Quality evaluate(const Checker& checker, const Band& band, const Components& comp, const std::vector<Point>& samples)
{
  Quality q;
  {
    // The component of a sample: that of a band corner of its grid cell (within sqrt(3) h <= r of it).
    std::vector<char> hit(comp.points.size(), 0);
    std::vector<std::pair<Band::Node, double> > corners;
    for (const Point& p : samples) {
      corners.clear();
      if (band.interpolation_weights(p, std::back_inserter(corners)) > 0) hit[comp.of_node[corners.front().first]] = 1;
    }
    for (std::size_t k = 0; k < hit.size(); ++k)
      if (!hit[k]) { ++q.empty_components; q.uncovered_points += comp.points[k]; }
  }
  const auto t0 = Clock::now();
  // The figures of the report do not depend on rho (only its three flags do): one call, then the
  // flags at rho = the sampling's own coverage radius, with the checker's formulas.
  const IS::Density_report rep = checker(samples, 0.0);
  q.coverage = rep.coverage_radius;
  q.min_sep = rep.min_separation;
  q.max_neighbor = rep.max_neighbor_distance;
  q.tolerance = rep.tolerance;
  q.neighbor_tolerance = rep.neighbor_tolerance;
  q.pairs = rep.number_of_neighbor_pairs;
  q.ratio = q.min_sep > 0 ? q.coverage / q.min_sep : std::numeric_limits<double>::infinity();
  const double rho = q.coverage;
  q.sep_ok = samples.size() < 2 || q.min_sep >= rho - q.tolerance;
  q.neighbors_ok = q.max_neighbor <= 2 * rho + q.neighbor_tolerance;
  q.eval_s = seconds_since(t0);

  // Euclidean nearest-neighbour spacing among the samples (kd-tree, 2 neighbours: itself and the nearest).
  if (samples.size() >= 2) {
    Knn_tree tree(samples.begin(), samples.end());
    double sum = 0, sum2 = 0, mn = std::numeric_limits<double>::infinity();
    for (const Point& p : samples) {
      Knn search(tree, p, 2);
      auto it = search.begin();
      ++it;
      const double d = std::sqrt(CGAL::to_double(it->second));
      sum += d;
      sum2 += d * d;
      mn = (std::min)(mn, d);
    }
    const double m = double(samples.size());
    q.nn_mean = sum / m;
    q.nn_cv = q.nn_mean > 0 ? std::sqrt((std::max)(0.0, sum2 / m - q.nn_mean * q.nn_mean)) / q.nn_mean : 0;
    q.nn_min = mn;
  }
  q.valid = true;
  return q;
}

// ------------------------------------------------------------------------------------------
// One case
// ------------------------------------------------------------------------------------------

void run_case(const std::string& title, const std::vector<Point>& points, std::size_t M, const Options& opt)
{
  const std::size_t N = points.size();
  rule('=');
  std::printf("CASE %s: N = %s input points -> M = %s output points (N/M = %.1f)\n", title.c_str(),
              with_commas(N).c_str(), with_commas(M).c_str(), double(N) / double(M));
  rule('=');
  const Cpu_snapshot case_cpu = cpu_snapshot();
  const auto t_case = Clock::now();

  // The band parameters ours uses (intrinsic_simplify_point_set.h): s the average spacing
  // (compute_average_spacing, 6 neighbours), h = s sqrt(N/M) / 8, r = max(2h, 2s).
  auto t0 = Clock::now();
  const IS::Offset_band_parameters p0 = IS::default_offset_band_parameters<Fast_tag>(points, Point_map(), 1.0, 4.0, 0);
  const double t_spacing = seconds_since(t0);
  const double s = p0.spacing;
  const IS::Offset_band_parameters prm =
      IS::internal::simplification_band_parameters(s, s * std::sqrt(double(N) / double(M)));
  std::printf("  average spacing s_avg = %.6g (model units; default_offset_band_parameters<%s>: 6 neighbours, %.3f s);\n"
              "  ideal output spacing s_avg sqrt(N/M) = %.6g; band of ours: h = %.6g, r = %.6g (= %.2f h)\n",
              s, fast_tag_name, t_spacing, s * std::sqrt(double(N) / double(M)), prm.spacing, prm.radius,
              prm.radius / prm.spacing);

  std::vector<Method_result> results;
  IS::Density_report own;
  std::printf("  running: ours"); std::fflush(stdout);
  results.push_back(run_ours(points, M, false, nullptr));
  std::printf(" (%.2f s), ours + density_report", results.back().time_s); std::fflush(stdout);
  results.push_back(run_ours(points, M, true, &own));
  if (results[0].samples != results[1].samples)
    std::printf("\n  WARNING: ours gave different outputs with and without density_report\n");
  results[1].samples.clear();
  results[1].has_samples = false; // same output as "ours"
  std::printf(", ours coarse_to_fine"); std::fflush(stdout);
  results.push_back(run_ours(points, M, false, nullptr, true));
  for (double k : opt.resolutions) {
    std::printf(" (%.2f s), ours h = S/%g", results.back().time_s, k); std::fflush(stdout);
    results.push_back(run_ours(points, M, false, nullptr, false, k, s * std::sqrt(double(N) / double(M))));
  }
  std::printf(" (%.2f s), grid", results.back().time_s); std::fflush(stdout);
  results.push_back(run_grid(points, M, s));
  std::printf(" (%.2f s tuning), hierarchy", results.back().tuning_s); std::fflush(stdout);
  results.push_back(run_hierarchy(points, M));
  std::printf(" (%.2f s tuning), random", results.back().tuning_s); std::fflush(stdout);
  results.push_back(run_random(points, M));
  if (!opt.skip_bruteforce) {
    std::printf(", brute-force FPS"); std::fflush(stdout);
    results.push_back(run_bruteforce(points, M));
    std::printf(" (%.2f s%s)", results.back().time_s, results.back().time_estimated ? " estimated" : "");
  }
  std::printf("\n");

  // ONE band and checker for every method's output.
  Stage st = begin_stage();
  t0 = Clock::now();
  const Band band(points, prm, Point_map(), Fast_tag());
  const double t_band = seconds_since(t0);
  t0 = Clock::now();
  const Checker checker(band, [&](std::size_t i) { return points[i]; });
  const double t_checker = seconds_since(t0);
  std::printf("  quality band: %s nodes (%.2f nodes/input point), built in %.3f s (%s), %.1f MiB; checker setup %.3f s;\n"
              "    checker tolerance 3h = %.6g, neighbour-clause tolerance %.6g\n",
              with_commas(band.number_of_nodes()).c_str(), double(band.number_of_nodes()) / double(N), t_band,
              fast_tag_name, double(band.memory_bytes()) / 1048576.0, t_checker, checker.default_tolerance(),
              checker.neighbor_tolerance(checker.default_tolerance()));
  t0 = Clock::now();
  const Components comp = band_components(band);
  {
    std::vector<std::size_t> sizes = comp.points;
    std::sort(sizes.rbegin(), sizes.rend());
    std::size_t small = 0, small_points = 0;
    for (std::size_t v : sizes)
      if (double(v) < 0.001 * double(N)) { ++small; small_points += v; }
    std::printf("    band components: %zu (largest holds %.2f %% of the input points; %zu components of < 0.1 %% of the"
                " points hold %s points together) [%.3f s]\n",
                sizes.size(), 100.0 * double(sizes.front()) / double(N), small, with_commas(small_points).c_str(),
                seconds_since(t0));
  }
  std::printf("  evaluating:"); std::fflush(stdout);
  for (Method_result& r : results)
    if (r.has_samples) {
      r.quality = evaluate(checker, band, comp, r.samples);
      std::printf(" %s (%.2f s)", r.name.c_str(), r.quality.eval_s); std::fflush(stdout);
    }
  std::printf("\n");
  results[1].quality = results[0].quality;
  (void)stage_peak_bytes(st);

  // Table.
  std::printf("\n  %-22s %8s %10s %15s %9s | %11s %11s %9s %7s %8s %6s\n", "method", "output", "time s",
              "tuning s (runs)", "peak B/pt", "coverage", "min sep", "cov/sep", "NN CV", "guar.", "eval s");
  std::printf("  %-22s %8s %10s %15s %9s | %11s %11s %9s %7s %8s %6s\n", "", "points", "", "", "(VmHWM)",
              "(geodesic)", "(geodesic)", "(lower=", "(Eucl.)", "@own rho", "");
  std::printf("  %-22s %8s %10s %15s %9s | %11s %11s %9s %7s %8s %6s\n", "", "", "", "", "", "", "", "better)", "", "", "");
  for (const Method_result& r : results) {
    const Quality& q = r.quality;
    std::string tuning = "-";
    if (!std::isnan(r.tuning_s)) tuning = fmt("%.3f", r.tuning_s) + " (" + std::to_string(r.tuning_runs) + ")";
    std::string time = fmt("%.3f", r.time_s) + (r.time_estimated ? "~" : "");
    std::string guar = !q.valid ? "n/a" : (q.sep_ok && q.neighbors_ok) ? "ok" : (!q.sep_ok ? "sep FAIL" : "nbr FAIL");
    std::printf("  %-22s %8zu %10s %15s %9s | %11s %11s %9s %7s %8s %6s\n", r.name.c_str(), r.size, time.c_str(),
                tuning.c_str(), fmt("%.1f", r.peak_bytes / double(N)).c_str(),
                q.valid ? fmt("%.5g", q.coverage).c_str() : "n/a", q.valid ? fmt("%.5g", q.min_sep).c_str() : "n/a",
                q.valid ? fmt("%.3f", q.ratio).c_str() : "n/a", q.valid ? fmt("%.3f", q.nn_cv).c_str() : "n/a",
                guar.c_str(), q.valid && &r != &results[1] ? fmt("%.2f", q.eval_s).c_str() : "-");
  }
  const double checker_in_call = results[1].time_s - results[0].time_s;
  std::printf("  units: time in s (steady_clock, wall); peak B/pt = (VmHWM at end - VmRSS at start of the run) / N,"
              " bytes per input point;\n"
              "         coverage radius and minimum separation are geodesic, in model units (same units as s_avg); coverage inf:\n"
              "         some band component (a separate piece of the scan) has no output point;\n"
              "         cov/sep = coverage radius / minimum separation; NN CV = std / mean of the Euclidean"
              " nearest-neighbour distance among the output points;\n"
              "         guar. @own rho: the checker's clauses (separation >= rho - 3h, neighbours <= 2 rho + 3h + 2 sqrt(3) h)"
              " with rho = that output's coverage radius; eval s = checker sweep + kd-tree.\n");
  std::printf("\n  ours: density_report inside the call costs %.3f s (= %.3f s with - %.3f s without; %.1f %% of the"
              " call); the checker alone on the prebuilt band, outside: %.3f s\n",
              checker_in_call, results[1].time_s, results[0].time_s, 100 * checker_in_call / results[1].time_s,
              results[0].quality.eval_s);
  std::printf("  ours: own density report: ok() = %s%s%s; rho = %.6g, tolerance = %.6g (neighbour clause %.6g),"
              " coverage = %.6g,\n        min separation = %.6g (rho - tol = %.6g), max neighbour distance = %.6g"
              " (2 rho + neighbour tol = %.6g), %zu neighbour pairs\n",
              own.ok() ? "true" : "false", own.ok() ? "" : ", failed: ", own.ok() ? "" : own.failed_clauses().c_str(),
              own.rho, own.tolerance, own.neighbor_tolerance, own.coverage_radius, own.min_separation,
              own.rho - own.tolerance, own.max_neighbor_distance, 2 * own.rho + own.neighbor_tolerance,
              own.number_of_neighbor_pairs);
  if (results[0].quality.valid)
    std::printf("  ours: the benchmark's checker on ours' output: coverage %.6g, min separation %.6g, max neighbour %.6g"
                " (%s the own report)\n",
                results[0].quality.coverage, results[0].quality.min_sep, results[0].quality.max_neighbor,
                (std::abs(results[0].quality.coverage - own.coverage_radius) <= 1e-9 * (1 + own.coverage_radius) &&
                 std::abs(results[0].quality.min_sep - own.min_separation) <= 1e-9 * (1 + own.min_separation))
                    ? "same as"
                    : "DIFFERENT from");
  for (const Method_result& r : results) {
    if (!r.note.empty()) std::printf("  %s: %s\n", r.name.c_str(), r.note.c_str());
  }
  for (const Method_result& r : results)
    if (r.quality.valid && &r != &results[1])
      std::printf("  %-22s NN spacing mean %.5g, min %.5g; max neighbour distance %.5g (%s x coverage);"
                  " %zu neighbour pairs; band components without an output point: %zu (%s input points)\n",
                  r.name.c_str(), r.quality.nn_mean, r.quality.nn_min, r.quality.max_neighbor,
                  fmt("%.3f", std::isfinite(r.quality.coverage) ? r.quality.max_neighbor / r.quality.coverage
                                                                : std::numeric_limits<double>::quiet_NaN())
                      .c_str(),
                  r.quality.pairs, r.quality.empty_components, with_commas(r.quality.uncovered_points).c_str());
  for (const Method_result& r : results)
    if (r.other_cores > 0.25)
      std::printf("  NOTE: other processes used %.2f cores on average during the timed run of %s (perturbed)\n",
                  r.other_cores, r.name.c_str());
  std::printf("  case total %.1f s; other processes used %.2f cores on average during the case; process peak %.1f MiB\n",
              seconds_since(t_case), other_cores_since(case_cpu), (std::max)(lifetime_peak_mib, hwm_mib()));
}

// ------------------------------------------------------------------------------------------
// Scaling (figure 7)
// ------------------------------------------------------------------------------------------

struct Scaling_row
{
  std::size_t N, M, out;
  double t, peak, others;
  double s, t_spacing, h, r, band_nodes;
};

// One timed run of ours, then (untimed) the band parameters it used and the size of that band
// (built again, outside the timed run), for the table.
Scaling_row time_ours(const std::vector<Point>& points, std::size_t M)
{
  Method_result r = run_ours(points, M, false, nullptr);
  Scaling_row row{points.size(), M, r.size, r.time_s, r.peak_bytes, r.other_cores, 0, 0, 0, 0, 0};
  const auto t0 = Clock::now();
  const IS::Offset_band_parameters p0 = IS::default_offset_band_parameters<Fast_tag>(points, Point_map(), 1.0, 4.0, 0);
  row.t_spacing = seconds_since(t0);
  row.s = p0.spacing;
  const IS::Offset_band_parameters prm =
      IS::internal::simplification_band_parameters(row.s, row.s * std::sqrt(double(row.N) / double(M)));
  row.h = prm.spacing;
  row.r = prm.radius;
  row.band_nodes = double(Band(points, prm, Point_map(), Fast_tag()).number_of_nodes());
  return row;
}

void print_scaling_header()
{
  std::printf("  %10s %8s %8s %9s %11s %10s %8s | %8s %6s %12s %9s\n", "N", "M", "output", "time s", "us/output pt",
              "peak B/pt", "others", "s_avg s", "r/h", "band nodes", "nodes/pt");
}

void print_scaling_row(const Scaling_row& row)
{
  std::printf("  %10s %8s %8s %9.3f %11.1f %10.1f %8.2f | %8.3f %6.2f %12s %9.2f\n", with_commas(row.N).c_str(),
              with_commas(row.M).c_str(), with_commas(row.out).c_str(), row.t, 1e6 * row.t / double(row.out),
              row.peak / double(row.N), row.others, row.t_spacing, row.r / row.h,
              with_commas(std::size_t(row.band_nodes)).c_str(), row.band_nodes / double(row.N));
}

void scaling()
{
  rule('=');
  std::printf("SCALING (figure 7): ours (%s, no density_report), one timed run per row\n", fast_tag_name);
  rule('=');
  {
    const std::vector<Point> building = read_building();
    std::printf("(a) time against output size, fixed input: building, N = %s\n", with_commas(building.size()).c_str());
    print_scaling_header();
    std::vector<double> xs, ys;
    for (std::size_t M : {250, 500, 1000, 2000, 4000, 8000}) {
      const Scaling_row row = time_ours(building, M);
      print_scaling_row(row);
      xs.push_back(double(row.M));
      ys.push_back(row.t);
    }
    std::printf("  log-log slope of time against M: %.3f (time ~ M^slope)\n", loglog_slope(xs, ys));
  }
  {
    std::printf("(b) time against input size, output 1%% of the input: armadillo sampled to N points\n");
    std::vector<Scaling_row> rows;
    for (std::size_t N : {100000, 200000, 400000, 800000, 1600000}) {
      const std::vector<Point> pts = sample_armadillo(N);
      rows.push_back(time_ours(pts, N / 100));
    }
    print_scaling_header();
    std::vector<double> xs, ys;
    for (const Scaling_row& row : rows) {
      print_scaling_row(row);
      xs.push_back(double(row.N));
      ys.push_back(row.t);
    }
    std::printf("  log-log slope of time against N: %.3f (time ~ N^slope)\n", loglog_slope(xs, ys));
  }
  std::printf("  units: time in s (wall), us/output pt = microseconds per output point; peak B/pt = peak VmRSS increase of"
              " the call / N,\n"
              "         bytes per input point; others = average number of cores used by other processes during the run\n"
              "         (the machine is shared). Right of '|', untimed, after the run: s_avg s = time of\n"
              "         default_offset_band_parameters<%s> (the average spacing, also computed inside the call),\n"
              "         r/h and the node count of the band ours builds (h = s_avg sqrt(N/M) / 8, r = max(2h, 2 s_avg)),\n"
              "         built again after the run.\n",
              fast_tag_name);
}

} // namespace

int main(int argc, char** argv)
{
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  try {
    std::string cmd;
    for (int i = 0; i < argc; ++i) cmd += (i ? " " : "") + std::string(argv[i]);
    std::printf("command line: %s\n", cmd.c_str());
    const Options opt = parse(argc, argv);

    peak_resettable = reset_peak();
    std::printf("build: CGAL %s, Boost %d.%d, %s, %s", CGAL_STRINGIZE(CGAL_VERSION), BOOST_VERSION / 100000,
                BOOST_VERSION / 100 % 1000,
#ifdef NDEBUG
                "NDEBUG (release)",
#else
                "ASSERTIONS ON (not a release build: timings are not meaningful)",
#endif
                fast_tag_name);
#ifdef CGAL_LINKED_WITH_TBB
    std::printf(", TBB %d.%d with %d threads", TBB_VERSION_MAJOR, TBB_VERSION_MINOR, tbb::info::default_concurrency());
#endif
    std::printf("; hardware threads %u\n", std::thread::hardware_concurrency());
    std::printf("timer: std::chrono::steady_clock (wall); memory: VmRSS / VmHWM of /proc/self/status%s\n",
                peak_resettable ? ", VmHWM reset before each timed run (/proc/self/clear_refs), malloc_trim(0) first"
                                : " (VmHWM not resettable: no peak figures)");
    std::printf("kernel: Exact_predicates_inexact_constructions_kernel; ours = intrinsic_simplify_point_set<%s>"
                " (default seed 42, first-order FMM)\n",
                fast_tag_name);
    const auto t_all = Clock::now();
    const Cpu_snapshot run_cpu = cpu_snapshot();

    for (const std::string& c : opt.cases) {
      if (c == "building") {
        const std::vector<Point> building = read_building();
        run_case("building 100k -> 1000", building, 1000, opt);
        run_case("building 100k -> 10000", building, 10000, opt);
      } else if (c == "armadillo1m") {
        const std::vector<Point> pts = sample_armadillo(1000000);
        run_case("armadillo 1M -> 10000", pts, 10000, opt);
      } else if (c == "armadillo4m") {
        const std::vector<Point> pts = sample_armadillo(4000000);
        run_case("armadillo 4M -> 40000", pts, 40000, opt);
      }
    }
    if (opt.scaling) scaling();
    rule('=');
    std::printf("total run time: %.1f s; process peak memory: %.1f MiB; other processes used %.2f cores on average"
                " during the run\n",
                seconds_since(t_all), (std::max)(lifetime_peak_mib, hwm_mib()), other_cores_since(run_cpu));
    return EXIT_SUCCESS;
  } catch (const std::exception& e) {
    std::printf("ERROR: %s\n", e.what());
    std::fflush(stdout);
    std::fprintf(stderr, "benchmark_simplification: error: %s\n", e.what());
  } catch (...) {
    std::printf("ERROR: unknown exception\n");
    std::fflush(stdout);
    std::fprintf(stderr, "benchmark_simplification: error: unknown exception\n");
  }
  return EXIT_FAILURE;
}

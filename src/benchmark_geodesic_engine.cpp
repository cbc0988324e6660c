// Copyright (c) 2026 The Intrinsic_simplification developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Benchmark of the geodesic engine: offset band construction and Fast Marching sweeps.
//
//   benchmark_geodesic_engine [--sizes 1000000,4000000] [--heaps] [--accuracy-only]
//
// 1. Armadillo (CGAL data set) sampled to N points: band size and memory, band build time
//    (Parallel_tag and Sequential_tag), one full-band first-order sweep from 10 sources, by the
//    heap order (propagate()) and by the bucketed sweep (sweep(), one thread and Parallel_tag).
// 2. The same sweep with every heap selector (always for N = 1,000,000; for every N with --heaps).
// 3. Accuracy against the exact great-circle distance on the unit sphere (200,000 points),
//    at the data-derived resolution and at half the spacing, first and second order.
//
// This is a benchmark, not a test: build it in Release. It prints a plain-text report.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/distance.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/property_map.h>
#include <CGAL/tags.h>
#include <CGAL/version.h>

#include <boost/version.hpp>

#include <CGAL/Intrinsic_simplification/Fast_marching_3.h>
#include <CGAL/Intrinsic_simplification/Mutable_heaps.h>
#include <CGAL/Intrinsic_simplification/Offset_band_grid_3.h>

#include "../test/analytic_surfaces.h" // relative: the target does not add test/ to the include path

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
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>
#include <string>
#include <stdexcept>
#include <thread>
#include <type_traits>
#include <utility>
#include <vector>

#ifndef INTRINSIC_SIMPLIFICATION_DATA
#define INTRINSIC_SIMPLIFICATION_DATA "data"
#endif

namespace IS = CGAL::Intrinsic_simplification;

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef IS::Offset_band_grid_3<K> Band;
typedef Band::Node Node;
// The point map of a std::vector<Point>. Identity_property_map<const Point>, not <Point>: with the
// latter, CGAL 5.5's compute_average_spacing() on a const range does not compile.
typedef CGAL::Identity_property_map<const Point> Point_map;

#ifdef CGAL_LINKED_WITH_TBB
typedef CGAL::Parallel_tag Fast_tag;
static const char* const fast_tag_name = "Parallel_tag";
#else
typedef CGAL::Sequential_tag Fast_tag;
static const char* const fast_tag_name = "Sequential_tag (TBB not linked)";
#endif

namespace {

// ------------------------------------------------------------------------------------------
// Timing and memory
// ------------------------------------------------------------------------------------------

typedef std::chrono::steady_clock Clock;

double seconds_since(Clock::time_point t0)
{
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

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

double mib(double bytes) { return bytes / (1024.0 * 1024.0); }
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

Cpu_snapshot stage_cpu, run_cpu;

bool peak_resettable = false;
double lifetime_peak_mib = 0; // max of VmHWM over all readings (VmHWM is reset per stage)

// Starts a memory stage: returns freed heap memory to the system (glibc malloc_trim), so that
// VmRSS deltas are not masked by memory the allocator retained from earlier stages, and resets
// the peak so that VmHWM afterwards is the peak of the stage.
void begin_stage()
{
#ifdef __GLIBC__
  malloc_trim(0);
#endif
  const double h = hwm_mib();
  lifetime_peak_mib = (std::max)(lifetime_peak_mib, h);
  if (peak_resettable) reset_peak();
  stage_cpu = cpu_snapshot();
}

void print_memory(const char* stage)
{
  const double h = hwm_mib(), r = rss_mib();
  lifetime_peak_mib = (std::max)(lifetime_peak_mib, h);
  const double others = other_cores_since(stage_cpu);
  if (others >= 0)
    std::printf("    other processes used %.2f of %u cores on average during this stage%s\n", others,
                std::thread::hardware_concurrency(), others > 0.25 ? " (timings of this stage are perturbed)" : "");
  if (peak_resettable)
    std::printf("    memory after %-28s VmRSS %9.1f MiB | VmHWM (peak during stage) %9.1f MiB | process peak %9.1f MiB\n",
                stage, r, h, lifetime_peak_mib);
  else
    std::printf("    memory after %-28s VmRSS %9.1f MiB | VmHWM (process peak) %9.1f MiB\n", stage, r, h);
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

std::string rate(double count, double seconds)
{
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.2f M nodes/s", seconds > 0 ? count / seconds / 1e6 : 0.0);
  return buf;
}

void rule(char c = '-') { std::printf("%s\n", std::string(100, c).c_str()); }

// ------------------------------------------------------------------------------------------
// Command line
// ------------------------------------------------------------------------------------------

struct Options
{
  std::vector<std::size_t> sizes = {1000000, 4000000};
  bool heaps_for_all = false;
  bool accuracy_only = false;
};

std::size_t parse_size(const std::string& tok)
{
  if (tok.empty()) throw std::invalid_argument("empty size in --sizes");
  std::size_t pos = 0;
  double v = 0;
  try {
    v = std::stod(tok, &pos);
  } catch (const std::exception&) {
    throw std::invalid_argument("cannot read size '" + tok + "' in --sizes (use e.g. 1000000 or 1M)");
  }
  double mult = 1;
  const std::string rest = tok.substr(pos);
  if (rest == "k" || rest == "K") mult = 1e3;
  else if (rest == "m" || rest == "M") mult = 1e6;
  else if (!rest.empty()) throw std::invalid_argument("cannot read size '" + tok + "' (use e.g. 1000000 or 1M)");
  const double n = v * mult;
  if (!(n >= 7) || n > 4e9) throw std::invalid_argument("size '" + tok + "' out of range [7, 4e9]");
  return std::size_t(std::llround(n));
}

void usage(const char* argv0)
{
  std::printf("usage: %s [--sizes N1,N2,...] [--heaps] [--accuracy-only]\n"
              "  --sizes          armadillo sample sizes (default 1000000,4000000; suffixes k, M allowed)\n"
              "  --heaps          compare the heap selectors for every size (default: only for N = 1000000)\n"
              "  --accuracy-only  only the sphere accuracy table\n",
              argv0);
}

Options parse(int argc, char** argv)
{
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--sizes" || a.rfind("--sizes=", 0) == 0) {
      std::string list;
      if (a == "--sizes") {
        if (i + 1 >= argc) throw std::invalid_argument("--sizes needs a comma-separated list");
        list = argv[++i];
      } else
        list = a.substr(8);
      o.sizes.clear();
      std::stringstream ss(list);
      std::string tok;
      while (std::getline(ss, tok, ',')) o.sizes.push_back(parse_size(tok));
      if (o.sizes.empty()) throw std::invalid_argument("--sizes: no size given");
    } else if (a == "--heaps")
      o.heaps_for_all = true;
    else if (a == "--accuracy-only")
      o.accuracy_only = true;
    else if (a == "--help" || a == "-h") {
      usage(argv[0]);
      std::exit(0);
    } else
      throw std::invalid_argument("unknown argument '" + a + "' (see --help)");
  }
  return o;
}

// ------------------------------------------------------------------------------------------
// Sweeps
// ------------------------------------------------------------------------------------------

struct Sweep_result
{
  double init_s = 0;     // construction of the solver state (allocation + fill)
  double sweep_s = 0;    // add_source() of every source + propagate() (or sweep())
  std::size_t accepted = 0;
  std::size_t reached = 0; // nodes with a finite time
  double sum_t = 0, max_t = 0;
  std::size_t bytes_per_node = 0;
  double solver_bytes_per_node = 0; // Fast_marching_3::memory_bytes() / nodes after the march (sweep()'s stamps included)
};

// How the fronts march: the heap order (propagate()) or the bucketed sweep, on one thread or on all.
enum class March { heap_order, bucketed, bucketed_parallel };

template <class HeapSelector, March march = March::heap_order>
Sweep_result sweep(const Band& band, const std::vector<Point>& sources, IS::Fmm_order order)
{
  typedef IS::Fast_marching_3<Band, HeapSelector> Fmm;
  Sweep_result r;
  r.bytes_per_node = Fmm::bytes_per_node();
  const auto t0 = Clock::now();
  Fmm fmm(band, order);
  r.init_s = seconds_since(t0);
  const auto t1 = Clock::now();
  for (std::size_t i = 0; i < sources.size(); ++i) fmm.add_source(sources[i], typename Fmm::Label(i));
  r.accepted = march == March::heap_order ? fmm.propagate()
               : march == March::bucketed ? fmm.sweep()
                                          : fmm.template sweep<Fast_tag>();
  r.sweep_s = seconds_since(t1);
  r.solver_bytes_per_node = double(fmm.memory_bytes()) / double(band.number_of_nodes());
  for (double t : fmm.times())
    if (t < Fmm::infinity()) { ++r.reached; r.sum_t += t; r.max_t = (std::max)(r.max_t, t); }
  return r;
}

// `k` well-spread points: Euclidean farthest-point sampling started at points[0].
std::vector<Point> spread_sources(const std::vector<Point>& points, std::size_t k)
{
  std::vector<Point> out;
  std::vector<double> d2(points.size(), std::numeric_limits<double>::infinity());
  std::size_t next = 0;
  for (std::size_t s = 0; s < k && s < points.size(); ++s) {
    out.push_back(points[next]);
    const double cx = points[next].x(), cy = points[next].y(), cz = points[next].z();
    double best = -1;
    std::size_t arg = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
      const double dx = points[i].x() - cx, dy = points[i].y() - cy, dz = points[i].z() - cz;
      d2[i] = (std::min)(d2[i], dx * dx + dy * dy + dz * dz);
      if (d2[i] > best) { best = d2[i]; arg = i; }
    }
    next = arg;
  }
  return out;
}

// ------------------------------------------------------------------------------------------
// 1 + 2. Armadillo
// ------------------------------------------------------------------------------------------

struct Heap_run
{
  const char* name;
  Sweep_result (*run)(const Band&, const std::vector<Point>&, IS::Fmm_order);
  bool is_default;
};

template <class H>
constexpr bool is_default_heap() { return std::is_same<H, IS::Default_heap_selector>::value; }

// `main_sweep`: the sweep already run with Default_heap_selector, reused as that heap's first run.
void heap_comparison(const Band& band, const std::vector<Point>& sources, const Sweep_result& main_sweep)
{
  const Heap_run heaps[] = {
      {"D_ary_heap_selector<2>", &sweep<IS::D_ary_heap_selector<2> >, is_default_heap<IS::D_ary_heap_selector<2> >()},
      {"D_ary_heap_selector<4>", &sweep<IS::D_ary_heap_selector<4> >, is_default_heap<IS::D_ary_heap_selector<4> >()},
      {"D_ary_heap_selector<8>", &sweep<IS::D_ary_heap_selector<8> >, is_default_heap<IS::D_ary_heap_selector<8> >()},
      {"Pairing_heap_selector", &sweep<IS::Pairing_heap_selector>, is_default_heap<IS::Pairing_heap_selector>()},
      {"Fibonacci_heap_selector", &sweep<IS::Fibonacci_heap_selector>, is_default_heap<IS::Fibonacci_heap_selector>()},
      {"Lazy_d_ary_heap_selector<4>", &sweep<IS::Lazy_d_ary_heap_selector<4> >, is_default_heap<IS::Lazy_d_ary_heap_selector<4> >()},
      {"Radix_heap_selector", &sweep<IS::Radix_heap_selector>, is_default_heap<IS::Radix_heap_selector>()},
  };
  const int n_heaps = int(sizeof heaps / sizeof heaps[0]);
  std::printf("\n  [heaps] full first-order sweep, %zu sources, each heap run twice (best of 2 reported);\n"
              "          time = add_source() x %zu + propagate(), state construction excluded;\n"
              "          run 1 of the default heap is the sweep above\n",
              sources.size(), sources.size());
  begin_stage();
  std::vector<double> best(n_heaps), run1(n_heaps), run2(n_heaps), init(n_heaps);
  std::vector<Sweep_result> res(n_heaps);
  for (int h = 0; h < n_heaps; ++h) {
    Sweep_result a = heaps[h].is_default ? main_sweep : heaps[h].run(band, sources, IS::Fmm_order::first);
    Sweep_result b = heaps[h].run(band, sources, IS::Fmm_order::first);
    run1[h] = a.sweep_s;
    run2[h] = b.sweep_s;
    init[h] = (std::min)(a.init_s, b.init_s);
    best[h] = (std::min)(a.sweep_s, b.sweep_s);
    res[h] = a;
    if (a.accepted != b.accepted || a.sum_t != b.sum_t)
      std::printf("  WARNING: %s gave different results in its two runs\n", heaps[h].name);
  }
  const double fastest = *std::min_element(best.begin(), best.end());
  std::printf("  %-24s %11s %9s %9s %9s %10s %17s %14s  %s\n", "heap selector", "state B/node", "run 1 s",
              "run 2 s", "best s", "vs fastest", "throughput", "state init s", "same result as D_ary<2>");
  for (int h = 0; h < n_heaps; ++h) {
    const bool same = res[h].accepted == res[0].accepted && res[h].sum_t == res[0].sum_t;
    std::printf("  %-24s %9zu B %9.3f %9.3f %9.3f %9.2fx %17s %14.3f  %s\n", heaps[h].name, res[h].bytes_per_node,
                run1[h], run2[h], best[h], best[h] / fastest, rate(double(res[h].accepted), best[h]).c_str(),
                init[h], same ? "yes" : "NO (accepted count or sum of T differ)");
  }
  const int arg = int(std::min_element(best.begin(), best.end()) - best.begin());
  const char* default_name = "(not one of the five above)";
  for (const Heap_run& hr : heaps)
    if (hr.is_default) default_name = hr.name;
  std::printf("  fastest: %s; Default_heap_selector is %s\n", heaps[arg].name, default_name);
  print_memory("heap comparison:");
}

void armadillo(const Mesh& mesh, std::size_t N, bool heaps)
{
  rule('=');
  std::printf("ARMADILLO, N = %s points\n", with_commas(N).c_str());
  rule('=');

  // Sampling (not part of the target).
  begin_stage();
  std::vector<Point> points;
  points.reserve(N);
  auto t0 = Clock::now();
  // random_seed seeds the choice of faces; the points inside a face come from CGAL's default random.
  CGAL::get_default_random() = CGAL::Random(42);
  CGAL::Polygon_mesh_processing::sample_triangle_mesh(
      mesh, std::back_inserter(points),
      CGAL::parameters::number_of_points_on_faces(N).do_sample_vertices(false).do_sample_edges(false).random_seed(
          42u));
  const double t_sample = seconds_since(t0);
  std::printf("  sampling (sample_triangle_mesh, random uniform on faces, random_seed 42, get_default_random() seeded 42): %zu points in %.3f s"
              " [not part of the target]\n",
              points.size(), t_sample);
  print_memory("sampling:");

  // Data-derived parameters.
  begin_stage();
  t0 = Clock::now();
  const IS::Offset_band_parameters prm = IS::default_offset_band_parameters<Fast_tag>(points);
  const double t_defaults = seconds_since(t0);
  const double h = prm.spacing, r = prm.radius;
  std::printf("  default parameters (%s, compute_average_spacing over 6 neighbours): %.3f s\n", fast_tag_name,
              t_defaults);
  std::printf("    grid spacing h = %.6g (mesh units), offset radius r = %.6g (= %.2f h)\n", h, r, r / h);
  {
    double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
    for (const Point& p : points)
      for (int a = 0; a < 3; ++a) { lo[a] = (std::min)(lo[a], p[a]); hi[a] = (std::max)(hi[a], p[a]); }
    const double diag = std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                                  (hi[2] - lo[2]) * (hi[2] - lo[2]));
    std::printf("    bounding-box diagonal = %.6g (mesh units) = %.1f h (a round number here means h is the"
                " cells_per_diagonal floor, not the average spacing)\n",
                diag, diag / h);
    const double area = CGAL::to_double(CGAL::Polygon_mesh_processing::area(mesh));
    std::printf("    surface area A = %.6g (mesh units^2); N h^2 / A = %.3f points per h x h surface patch"
                " (compare with the sphere section, where h is the average spacing)\n",
                area, double(N) * h * h / area);
  }
  print_memory("default parameters:");

  t0 = Clock::now();
  const double estimate = Band::estimate_number_of_nodes(points, prm, Point_map());
  const double t_estimate = seconds_since(t0);

  // Band build, fast tag.
  begin_stage();
  const double rss_before = rss_mib();
  t0 = Clock::now();
  Band band(points, prm, Point_map(), Fast_tag());
  const double t_build = seconds_since(t0);
  const double rss_after = rss_mib(), hwm_build = hwm_mib();
#ifdef __GLIBC__
  malloc_trim(0); // the build's freed temporaries, still held by malloc, are not the band
#endif
  const double rss_after_trim = rss_mib();
  const std::size_t nodes = band.number_of_nodes();
  std::printf("  band build (%s): %.3f s\n", fast_tag_name, t_build);
  std::printf("    (of which the sequential size estimate, re-timed alone: %.3f s; estimate %s nodes = %.2fx actual)\n",
              t_estimate, with_commas(std::size_t(estimate)).c_str(), estimate / double(nodes));
  std::printf("    band nodes              %s\n", with_commas(nodes).c_str());
  std::printf("    nodes per input point   %.2f nodes/point\n", double(nodes) / double(N));
  std::printf("    band memory             %.1f MiB = %.2f bytes/node (memory_bytes(), incl. 4 B/point home nodes)\n",
              mib(double(band.memory_bytes())), double(band.memory_bytes()) / double(nodes));
  std::printf("    FMM state               %zu bytes/node (Fast_marching_3<Band>::bytes_per_node(), narrow band excluded)"
              " = %.1f MiB\n",
              IS::Fast_marching_3<Band>::bytes_per_node(),
              mib(double(IS::Fast_marching_3<Band>::bytes_per_node()) * double(nodes)));
  std::printf("    VmRSS increase caused by the band: %.1f MiB (%.2f bytes/node) after malloc_trim(0), %.1f MiB"
              " (%.2f bytes/node) straight after the build;\n"
              "      peak above pre-build VmRSS during the build: %s\n",
              rss_after_trim - rss_before, (rss_after_trim - rss_before) * 1048576.0 / double(nodes),
              rss_after - rss_before, (rss_after - rss_before) * 1048576.0 / double(nodes),
              peak_resettable ? (std::to_string(int(std::lround(hwm_build - rss_before))) + " MiB (" +
                                 std::to_string(int(std::lround((hwm_build - rss_before) * 1048576.0 / double(nodes)))) +
                                 " bytes/node)")
                                    .c_str()
                              : "n/a (VmHWM not resettable)");
  print_memory("band build:");

  // One full-band multi-source sweep with the default heap.
  const std::vector<Point> sources = spread_sources(points, 10);
  begin_stage();
  const double rss_before_fmm = rss_mib();
  const Sweep_result s = sweep<IS::Default_heap_selector>(band, sources, IS::Fmm_order::first);
  std::printf("  FMM sweep, first order, Default_heap_selector, %zu sources (Euclidean farthest-point spread):\n",
              sources.size());
  std::printf("    state construction      %.3f s\n", s.init_s);
  std::printf("    sweep                   %.3f s (add_source x %zu + propagate), %s nodes accepted, %s\n", s.sweep_s,
              sources.size(), with_commas(s.accepted).c_str(), rate(double(s.accepted), s.sweep_s).c_str());
  std::printf("    reached                 %s of %s nodes (%.4f %%), max T = %.6g (mesh units)\n",
              with_commas(s.reached).c_str(), with_commas(nodes).c_str(), 100.0 * double(s.reached) / double(nodes),
              s.max_t);
  if (peak_resettable)
    std::printf("    peak VmRSS increase during the sweep: %.1f MiB (%.2f bytes/node)\n", hwm_mib() - rss_before_fmm,
                (hwm_mib() - rss_before_fmm) * 1048576.0 / double(nodes));
  print_memory("FMM sweep:");
  std::printf("  TOTAL build + sweep: %.3f s (band build %.3f s + state construction %.3f s + sweep %.3f s);"
              " with default parameters: %.3f s\n",
              t_build + s.init_s + s.sweep_s, t_build, s.init_s, s.sweep_s, t_defaults + t_build + s.init_s + s.sweep_s);

  // The same fronts by the bucketed sweep (Fast_marching_3::sweep(): time buckets, node order).
  {
    const Sweep_result b = sweep<IS::Radix_heap_selector, March::bucketed>(band, sources, IS::Fmm_order::first);
    const Sweep_result p = sweep<IS::Radix_heap_selector, March::bucketed_parallel>(band, sources, IS::Fmm_order::first);
    std::printf("  bucketed sweep (Fast_marching_3::sweep(), Radix_heap_selector state: %.2f B/node with sweep()'s stamps;"
                " band + solver %.2f B/node), same %zu sources:\n"
                "    one thread              %.3f s, %s visits (%.3f per node), %s; reached %s nodes, max T = %.6g\n"
                "    %-23s %.3f s, %s visits (%.3f per node), %s; reached %s nodes, max T = %.6g\n",
                b.solver_bytes_per_node, double(band.memory_bytes()) / double(nodes) + b.solver_bytes_per_node,
                sources.size(), b.sweep_s, with_commas(b.accepted).c_str(), double(b.accepted) / double(nodes),
                rate(double(nodes), b.sweep_s).c_str(), with_commas(b.reached).c_str(), b.max_t, fast_tag_name, p.sweep_s,
                with_commas(p.accepted).c_str(), double(p.accepted) / double(nodes), rate(double(nodes), p.sweep_s).c_str(),
                with_commas(p.reached).c_str(), p.max_t);
    std::printf("  TOTAL build + bucketed sweep (%s): %.3f s (band build %.3f s + state construction %.3f s + sweep %.3f s)\n",
                fast_tag_name, t_build + p.init_s + p.sweep_s, t_build, p.init_s, p.sweep_s);
  }

  if (heaps) heap_comparison(band, sources, s);

  // Sequential build, for the parallel speed-up.
  {
    Band tmp(std::move(band)); // release the fast-tag band before the sequential one
  }
  begin_stage();
  t0 = Clock::now();
  Band seq(points, prm, Point_map(), CGAL::Sequential_tag());
  const double t_seq = seconds_since(t0);
  std::printf("\n  band build (Sequential_tag): %.3f s, %s nodes (%s); %s speed-up %.2fx\n", t_seq,
              with_commas(seq.number_of_nodes()).c_str(),
              seq.number_of_nodes() == nodes ? "same as above" : "DIFFERENT from the parallel build", fast_tag_name,
              t_seq / t_build);
  print_memory("sequential band build:");
}

// ------------------------------------------------------------------------------------------
// 3. Accuracy on the unit sphere
// ------------------------------------------------------------------------------------------

void accuracy()
{
  const std::size_t n = 200000;
  const double R = 1.0, min_distance = 0.2;
  rule('=');
  std::printf("ACCURACY: unit sphere (R = 1), %s uniform points (analytic::sphere, seed 1), one source at pts[0];\n"
              "          T interpolated trilinearly at every point with great-circle distance >= %.1f from the source\n",
              with_commas(n).c_str(), min_distance);
  rule('=');
  const std::vector<Point> pts = analytic::sphere<Point>(n, R, 1);
  std::vector<double> exact(n);
  std::size_t evaluated = 0;
  for (std::size_t i = 0; i < n; ++i) {
    exact[i] = analytic::sphere_geodesic(pts[0], pts[i], R);
    if (exact[i] >= min_distance) ++evaluated;
  }
  std::printf("  evaluation points: %s (distance in [%.1f, pi] units)\n", with_commas(evaluated).c_str(), min_distance);

  // Resolutions: the data-derived defaults; the spacing halved with radius factor 3
  // (default_offset_band_parameters(pts, map, 0.5, 3.0, 0): cells_per_diagonal = 0 so that the
  // bounding-box floor on the spacing does not undo the halving); and the spacing halved with the
  // header's default radius factor, for a like-for-like comparison with the first row.
  begin_stage();
  auto t0 = Clock::now();
  const IS::Offset_band_parameters prm_default = IS::default_offset_band_parameters<Fast_tag>(pts);
  const double t_default = seconds_since(t0);
  const double default_radius_factor = prm_default.radius / prm_default.spacing;
  t0 = Clock::now();
  const IS::Offset_band_parameters prm_half =
      IS::default_offset_band_parameters<Fast_tag>(pts, Point_map(), 0.5, 3.0, 0.0);
  const double t_half = seconds_since(t0);
  IS::Offset_band_parameters prm_half_default_r = prm_half;
  prm_half_default_r.radius = default_radius_factor * prm_half.spacing;
  std::printf("  N h^2 / A = %.3f points per h x h surface patch with the default h\n",
              double(n) * prm_default.spacing * prm_default.spacing / (4 * analytic::pi * R * R));
  std::printf("  default_offset_band_parameters: defaults %.3f s (h = %.6g, radius factor %.2f);"
              " spacing_factor 0.5, radius_factor 3, cells_per_diagonal 0: %.3f s (h = %.6g = %.3f x default h)\n",
              t_default, prm_default.spacing, default_radius_factor, t_half, prm_half.spacing,
              prm_half.spacing / prm_default.spacing);

  struct Resolution { std::string name; IS::Offset_band_parameters prm; };
  std::vector<Resolution> resolutions = {{"default", prm_default}, {"h/2, r=3h", prm_half}};
  if (std::abs(default_radius_factor - 3.0) > 1e-9) {
    char name[64];
    std::snprintf(name, sizeof name, "h/2, r=%.3gh", default_radius_factor);
    resolutions.push_back({name, prm_half_default_r});
  }

  struct Row { std::string name; double h, r; std::size_t nodes; const char* order; double max_rel, mean_rel, mean_signed, mean_abs_h, sweep_s; };
  std::vector<Row> rows;

  for (const Resolution& res : resolutions) {
    begin_stage();
    const IS::Offset_band_parameters& prm = res.prm;
    t0 = Clock::now();
    Band band(pts, prm, Point_map(), Fast_tag());
    const double t_build = seconds_since(t0);
    std::printf("  resolution %-12s h = %.6g, r = %.6g (= %.2f h), %s nodes, build %.3f s\n", res.name.c_str(),
                prm.spacing, prm.radius, prm.radius / prm.spacing, with_commas(band.number_of_nodes()).c_str(),
                t_build);

    // Interpolation weights are the same for both orders: compute them once.
    std::vector<std::pair<Node, double> > weights;
    std::vector<std::size_t> begin(n + 1, 0);
    std::size_t missing = 0;
    for (std::size_t i = 0; i < n; ++i) {
      begin[i] = weights.size();
      if (exact[i] >= min_distance && band.interpolation_weights(pts[i], std::back_inserter(weights)) == 0)
        ++missing;
    }
    begin[n] = weights.size();
    if (missing) std::printf("  WARNING: %zu evaluation points have no band corner\n", missing);

    const std::pair<IS::Fmm_order, const char*> orders[] = {{IS::Fmm_order::first, "first"},
                                                            {IS::Fmm_order::second, "second"}};
    for (const auto& order : orders) {
      IS::Fast_marching_3<Band> fmm(band, order.first);
      t0 = Clock::now();
      fmm.add_source(pts[0], 0);
      fmm.propagate();
      const double t_sweep = seconds_since(t0);
      double max_rel = 0, sum_rel = 0, sum_signed = 0, sum_abs = 0;
      std::size_t count = 0;
      for (std::size_t i = 0; i < n; ++i) {
        if (exact[i] < min_distance || begin[i] == begin[i + 1]) continue;
        double t = 0;
        for (std::size_t k = begin[i]; k < begin[i + 1]; ++k) t += weights[k].second * fmm.time(weights[k].first);
        const double err = t - exact[i];
        const double rel = std::abs(err) / exact[i];
        max_rel = (std::max)(max_rel, rel);
        sum_rel += rel;
        sum_signed += err / exact[i];
        sum_abs += std::abs(err);
        ++count;
      }
      rows.push_back({res.name, prm.spacing, prm.radius, band.number_of_nodes(), order.second, max_rel,
                      sum_rel / double(count), sum_signed / double(count), sum_abs / double(count) / prm.spacing,
                      t_sweep});
    }
    print_memory("accuracy resolution:");
  }

  std::printf("\n  %-13s %-10s %-10s %-11s %-7s %14s %14s %16s %15s %9s\n", "resolution", "h", "r", "band nodes", "order",
              "max rel err", "mean rel err", "mean signed rel", "mean |err| / h", "sweep s");
  for (const Row& r : rows)
    std::printf("  %-13s %-10.5g %-10.4g %-11s %-7s %13.4f%% %13.4f%% %15.4f%% %15.4f %9.3f\n", r.name.c_str(), r.h, r.r,
                with_commas(r.nodes).c_str(), r.order, 100 * r.max_rel, 100 * r.mean_rel, 100 * r.mean_signed,
                r.mean_abs_h, r.sweep_s);
  std::printf("  (relative errors |T - d| / d in %%, d the great-circle distance; 'mean signed rel' is the mean of\n"
              "   (T - d) / d, negative when the band distance is shorter; |err| / h in grid spacings; h, r in units of R)\n");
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
    std::printf(", TBB %d.%d with %d threads", TBB_VERSION_MAJOR, TBB_VERSION_MINOR,
                tbb::info::default_concurrency());
#endif
    std::printf("; hardware threads %u\n", std::thread::hardware_concurrency());
    std::printf("timer: std::chrono::steady_clock; memory: VmRSS / VmHWM of /proc/self/status%s\n",
                peak_resettable ? ", VmHWM reset at each stage (/proc/self/clear_refs)" : " (VmHWM not resettable)");
    std::printf("kernel: Exact_predicates_inexact_constructions_kernel; FMM heap for the main sweep: Default_heap_selector\n");
    const auto t_all = Clock::now();
    run_cpu = cpu_snapshot();

    if (!opt.accuracy_only) {
      const std::string file = std::string(INTRINSIC_SIMPLIFICATION_DATA) + "/meshes/armadillo.off";
      Mesh mesh;
      auto t0 = Clock::now();
      if (!CGAL::IO::read_polygon_mesh(file, mesh) || num_faces(mesh) == 0)
        throw std::runtime_error("cannot read the triangle mesh '" + file + "'");
      std::printf("input: %s: %zu vertices, %zu faces, read in %.3f s\n", file.c_str(), std::size_t(num_vertices(mesh)),
                  std::size_t(num_faces(mesh)), seconds_since(t0));
      if (!CGAL::is_triangle_mesh(mesh)) throw std::runtime_error("'" + file + "' is not a triangle mesh");
      for (std::size_t N : opt.sizes) armadillo(mesh, N, opt.heaps_for_all || N == 1000000);
    }
    accuracy();
    rule('=');
    std::printf("total run time: %.1f s; process peak memory: %.1f MiB; other processes used %.2f cores on average"
                " during the run\n",
                seconds_since(t_all), (std::max)(lifetime_peak_mib, hwm_mib()), other_cores_since(run_cpu));
    return EXIT_SUCCESS;
  } catch (const std::exception& e) {
    std::printf("ERROR: %s\n", e.what());
    std::fflush(stdout);
    std::fprintf(stderr, "benchmark_geodesic_engine: error: %s\n", e.what());
  } catch (...) {
    std::printf("ERROR: unknown exception\n");
    std::fflush(stdout);
    std::fprintf(stderr, "benchmark_geodesic_engine: error: unknown exception\n");
  }
  return EXIT_FAILURE;
}

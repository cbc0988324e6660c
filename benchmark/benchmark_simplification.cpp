// Copyright (c) 2026 The Intrinsic_simplification developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// intrinsic_simplify_point_set() against the usual simplifications, at the same output size.
//
//   benchmark_simplification [--cases LIST|none] [--large] [--repeats R] [--skip-bruteforce] [--scaling]
//                            [--time-vs-output N:M1,M2,...] [--time-vs-input N1,N2,...] [--csv FILE]
//                            [--write-outputs DIR] [--graph-k K1,K2,...] [--scans-at-10]
//
// Cases: building (CGAL's points_3/building.ply, 100k points -> 100, -> 1000 and -> 10000), armadillo1m
// (CGAL's meshes/armadillo.off sampled to 1M points -> 10k), armadillo1m-100k (the same 1M -> 100k,
// 10 %), armadillo4m (sampled to 4M -> 40k; also added by --large). Default: all but armadillo4m.
//
// Per case, in one process, the methods run in turn, R times (--repeats, default 1):
//   ours          intrinsic_simplify_point_set<Parallel_tag>, default parameters, no density report
//   grid          CGAL::grid_simplify_point_set, cell size tuned by bisection to M within 5 %
//   hierarchy     CGAL::hierarchy_simplify_point_set, cluster size (then maximum variation) tuned likewise
//   Euclidean FPS brute-force farthest point sampling, one thread (--skip-bruteforce; skipped at 4M
//                 unless --bruteforce-4m)
// Tuning runs are not timed. Time: the call only (the in-place methods run on a copy made before).
// Memory (measure.h): peak VmRSS increase of the call (VmHWM reset through /proc/self/clear_refs after
// malloc_trim, minus VmRSS at the start), per input point. The first call of ours in a process
// measures more than the next ones (here about 5 MB more on the building, 12 MB on the armadillo
// 1M: pages that a worker thread's malloc arena takes once and keeps). Ours' nodes/pt: the
// number_of_band_nodes output of its timed calls. Quality of every output: one
// Neighbor_graph_density_checker of the input (k = 12, outside the timed calls): graph coverage
// radius, Euclidean minimum separation, their ratio, the clauses at rho = the output's own coverage
// radius, and the coefficient of variation of the Euclidean nearest-neighbour spacing of the output.
//
// --scaling adds ours at 1 % of armadillo samplings of 100k, 300k and 1M points, and ours on the 1M
// sampling to 1k, 10k and 100k points. --cases none runs only that.
//
// --time-vs-output N:M1,M2,... runs ours, grid and hierarchy (tuned as above, no quality) on the
// armadillo sampled to N points, to each M; --time-vs-input N1,N2,... the same on the armadillo
// sampled to each N, to 1 % (the paper's figure 7). --csv FILE writes one line per method and
// output of the cases and these sweeps: case,input,target,method,output,seconds,other_cores
// (seconds: the median of the R runs). --write-outputs DIR writes every case's input and outputs
// as binary PLY files, DIR/CASE_input.ply and DIR/CASE_METHOD.ply (CASE e.g. building-1k,
// METHOD ours, grid, hierarchy, fps).
//
// --scans-at-10 runs ours and Euclidean FPS, alternated R times, at 10 % of every point file of
// CGAL's points_3 (the median time of each, their ratio, ours' own density report).
//
// --graph-k K1,K2,... adds, per case, the coverage radius and sep/cov of every method along the
// K-nearest-neighbour graph of the input for each K (the table's are along 12): how much of a
// difference between two methods is the graph's own zigzag between scan lines, which shrinks as K grows.
//
// A benchmark, not a test: build in Release. It prints markdown tables.

#include "measure.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/write_ply_points.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/grid_simplify_point_set.h>
#include <CGAL/hierarchy_simplify_point_set.h>
#include <CGAL/property_map.h>
#include <CGAL/tags.h>
#include <CGAL/version.h>

#include <CGAL/Intrinsic_simplification/Density_guarantee_checker.h>
#include <CGAL/Intrinsic_simplification/Offset_band_grid_3.h>
#include <CGAL/intrinsic_simplify_point_set.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/info.h>
#endif

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <iterator>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace IS = CGAL::Intrinsic_simplification;
namespace ISP = CGAL::Intrinsic_simplification::parameters;
using namespace Intrinsic_simplification_benchmark;

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef IS::Neighbor_graph_density_checker<K> Checker;
// <const Point>: with <Point>, CGAL 5.5's compute_average_spacing() on a const range does not compile.
typedef CGAL::Identity_property_map<const Point> Point_map;

#ifdef CGAL_LINKED_WITH_TBB
typedef CGAL::Parallel_tag Fast_tag;
static const char* const fast_tag_name = "Parallel_tag";
#else
typedef CGAL::Sequential_tag Fast_tag;
static const char* const fast_tag_name = "Sequential_tag (TBB not linked)";
#endif

namespace {

// ---------------------------------------------------------------------------------------------
// Inputs
// ---------------------------------------------------------------------------------------------

std::vector<Point> read_building()
{
  std::vector<Point> pts = read_data_points<Point>("points_3/building.ply");
  std::printf("input: %s/points_3/building.ply, %s points\n", INTRINSIC_SIMPLIFICATION_DATA, count(pts.size()).c_str());
  return pts;
}

std::vector<Point> sample_armadillo(std::size_t N)
{
  std::vector<Point> points = Intrinsic_simplification_benchmark::sample_armadillo<Point>(N);
  std::printf("input: armadillo.off sampled uniformly on its faces (seed 42), %s points\n", count(points.size()).c_str());
  return points;
}

// ---------------------------------------------------------------------------------------------
// Methods: each returns its output points; `m` receives the measure of the call alone
// ---------------------------------------------------------------------------------------------

// `nodes` receives the number of nodes of the band the call builds (its number_of_band_nodes
// output: the timed call itself reports it, at no measurable cost).
// Ours at the defaults with its own density report (rho = its final farthest distance); untimed.
std::vector<Point> run_ours_with_report(const std::vector<Point>& points, std::size_t M, IS::Density_report& report)
{
  std::vector<Point> out;
  CGAL::intrinsic_simplify_point_set<Fast_tag>(
      points, std::back_inserter(out),
      ISP::combine(ISP::density_report(std::ref(report)), CGAL::parameters::number_of_output_points(M)));
  return out;
}

std::vector<Point> run_ours(const std::vector<Point>& points, std::size_t M, Measure& m, std::size_t& nodes)
{
  std::vector<Point> out;
  out.reserve(M);
  m = measure([&] {
    CGAL::intrinsic_simplify_point_set<Fast_tag>(
        points, std::back_inserter(out),
        ISP::combine(ISP::number_of_band_nodes(std::ref(nodes)), CGAL::parameters::number_of_output_points(M)));
  });
  return out;
}

// The shape of ours' default band for N -> M, relative to the call's own spacing estimate s (the
// robust mean of the spacings of its enhanced neighbourhoods, which the call does not report): the
// grid spacing h and the uniform ball radius r0 (the adaptive balls grow from r0 to at most 2 r0).
// Both ratios depend on N / M only, so they hold for the call whatever its s is.
struct Band_shape
{
  double h = 0, r0 = 0; // in units of s
};

Band_shape ours_band_shape(std::size_t N, std::size_t M)
{
  const IS::Offset_band_parameters prm =
      IS::internal::simplification_band_parameters(1.0, std::sqrt(double(N) / double(M)));
  Band_shape b;
  b.h = prm.spacing;
  b.r0 = prm.radius;
  return b;
}

// The average spacing of the input (default_offset_band_parameters(): the robust mean of each
// distinct position's mean distance to its 6 nearest neighbours and itself, as
// compute_average_spacing(), on a sample above 200k positions): the scale of grid's tuning. It is
// not the spacing estimate of ours' call, which reads its enhanced neighbourhoods instead.
double average_input_spacing(const std::vector<Point>& points)
{
  return IS::default_offset_band_parameters<Fast_tag>(points, Point_map(), 1.0, 2.5, 0).spacing;
}

bool within(std::size_t c, std::size_t M) { return std::abs(double(c) - double(M)) <= 0.05 * double(M); }

struct Tuning
{
  int runs = 0;
  double seconds = 0;
  std::string what;
};

// grid_simplify_point_set: the cell size by bisection in log space (after power-law steps that
// bracket the target).
double tune_grid(const std::vector<Point>& points, std::size_t M, double s, Tuning& tu)
{
  const auto t0 = Clock::now();
  std::vector<Point> work(points); // the count does not depend on the order: the copy is reused
  double lo = 0, hi = 0;           // lo: largest cell size with too many points, hi: smallest with too few
  double eps = s * std::sqrt(double(points.size()) / double(M)), best_eps = eps;
  std::size_t best_c = 0;
  for (int it = 0; it < 60; ++it) {
    ++tu.runs;
    const std::size_t c = std::size_t(std::distance(work.begin(), CGAL::grid_simplify_point_set(work, eps)));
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
  tu.seconds = seconds_since(t0);
  tu.what = fmt("cell size %.5g (%.2f times the average spacing)", best_eps, best_eps / s);
  return best_eps;
}

std::vector<Point> run_grid(const std::vector<Point>& points, double eps, Measure& m)
{
  std::vector<Point> copy(points);
  std::vector<Point>::iterator first_removed;
  m = measure([&] { first_removed = CGAL::grid_simplify_point_set(copy, eps); });
  return std::vector<Point>(copy.begin(), first_removed);
}

// hierarchy_simplify_point_set: integer bisection on the cluster size (maximum_variation 1/3, which
// disables the variation criterion); if no size lands within 5 %, bisection on maximum_variation at
// the smallest size giving too few points.
std::pair<unsigned, double> tune_hierarchy(const std::vector<Point>& points, std::size_t M, Tuning& tu)
{
  const auto t0 = Clock::now();
  std::map<std::pair<unsigned, double>, std::size_t> cache;
  auto count_of = [&](unsigned S, double v) {
    auto it = cache.find({S, v});
    if (it != cache.end()) return it->second;
    ++tu.runs;
    std::vector<Point> work(points);
    const std::size_t c = std::size_t(std::distance(
        work.begin(), CGAL::hierarchy_simplify_point_set(work, CGAL::parameters::size(S).maximum_variation(v))));
    return cache[{S, v}] = c;
  };
  const double v_max = 1.0 / 3.0;
  unsigned S_lo = 0, S_hi = 0; // S_lo: largest size with too many points, S_hi: smallest with too few
  unsigned S = (std::max)(1u, unsigned(std::lround(0.75 * double(points.size()) / double(M))));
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
    const std::size_t c = count_of(S, v_max);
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
    // A smaller maximum_variation splits more: more points. Bracket, then bisect in log space.
    double v_hi = v_max, v_lo = 0; // v_hi: too few points; v_lo: too many
    double v = v_max / 2;
    for (int it = 0; it < 40; ++it) {
      const std::size_t c = count_of(S_hi, v);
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
  tu.seconds = seconds_since(t0);
  tu.what = fmt("size %u, maximum_variation %.4g", best_S, best_v);
  return {best_S, best_v};
}

std::vector<Point> run_hierarchy(const std::vector<Point>& points, std::pair<unsigned, double> prm, Measure& m)
{
  std::vector<Point> copy(points);
  std::vector<Point>::iterator first_removed;
  m = measure([&] {
    first_removed = CGAL::hierarchy_simplify_point_set(copy, CGAL::parameters::size(prm.first).maximum_variation(prm.second));
  });
  return std::vector<Point>(copy.begin(), first_removed);
}

// Brute-force Euclidean farthest point sampling (Open3D's FarthestPointDownSample, PCL's
// FarthestPointSampling): each point's squared distance to the samples, M passes over the input,
// one thread, from point 0.
std::vector<Point> run_bruteforce(const std::vector<Point>& points, std::size_t M, Measure& m)
{
  std::vector<Point> out;
  m = measure([&] {
    const std::size_t n = points.size();
    std::vector<double> x(n), y(n), z(n), d(n, std::numeric_limits<double>::infinity());
    for (std::size_t i = 0; i < n; ++i) { x[i] = points[i].x(); y[i] = points[i].y(); z[i] = points[i].z(); }
    out.reserve(M);
    std::size_t cur = 0;
    out.push_back(points[cur]);
    while (out.size() < (std::min)(M, n)) {
      const double cx = x[cur], cy = y[cur], cz = z[cur];
      double best = -1;
      for (std::size_t i = 0; i < n; ++i) {
        const double dx = x[i] - cx, dy = y[i] - cy, dz = z[i] - cz;
        const double di = (std::min)(dx * dx + dy * dy + dz * dz, d[i]);
        d[i] = di;
        if (di > best) { best = di; cur = i; }
      }
      out.push_back(points[cur]);
    }
  });
  return out;
}

// ---------------------------------------------------------------------------------------------
// Quality
// ---------------------------------------------------------------------------------------------

struct Quality
{
  double coverage = nan_, separation = nan_, ratio = nan_, nn_cv = nan_;
  std::size_t unreached = 0; // input points that no sample reaches along the graph (coverage infinite)
  std::string clauses = "-"; // at rho = the coverage radius
};

// Coefficient of variation of the Euclidean nearest-neighbour distance among the samples.
double nn_cv(const std::vector<Point>& samples)
{
  typedef CGAL::Search_traits_3<K> Traits;
  typedef CGAL::Orthogonal_k_neighbor_search<Traits> Knn;
  if (samples.size() < 2) return nan_;
  Knn::Tree tree(samples.begin(), samples.end());
  double sum = 0, sum2 = 0;
  for (const Point& p : samples) {
    Knn search(tree, p, 2); // itself, then its nearest
    const double d = std::sqrt(CGAL::to_double(std::next(search.begin())->second));
    sum += d;
    sum2 += d * d;
  }
  const double m = double(samples.size()), mean = sum / m;
  return mean > 0 ? std::sqrt((std::max)(0.0, sum2 / m - mean * mean)) / mean : nan_;
}

// The largest Euclidean distance from an input point to its nearest sample.
double euclidean_coverage(const std::vector<Point>& points, const std::vector<Point>& samples)
{
  typedef CGAL::Search_traits_3<K> Traits;
  typedef CGAL::Orthogonal_k_neighbor_search<Traits> Knn;
  Knn::Tree tree(samples.begin(), samples.end());
  double worst = 0;
  for (const Point& p : points) worst = (std::max)(worst, CGAL::to_double(Knn(tree, p, 1).begin()->second));
  return std::sqrt(worst);
}

std::string coverage_cell(const Quality& q)
{
  return q.unreached > 0 ? "inf (" + count(q.unreached) + " pts unreached)" : num("%.5g", q.coverage);
}

// Calls `checker` with rho 0 for the sampling's own coverage radius, then with rho = that radius.
Quality evaluate(const Checker& checker, const std::vector<Point>& samples)
{
  Quality q;
  q.coverage = checker(samples, 0.0).coverage_radius; // the sampling's own rho
  const IS::Density_report r = checker(samples, q.coverage);
  q.separation = r.min_separation;
  q.unreached = r.number_of_unreached_points;
  q.ratio = q.separation / q.coverage;
  q.clauses = r.ok() ? "ok" : "fails " + r.failed_clauses();
  q.nn_cv = nn_cv(samples);
  return q;
}

// ---------------------------------------------------------------------------------------------
// One case
// ---------------------------------------------------------------------------------------------

struct Options
{
  std::vector<std::string> cases = {"building", "armadillo1m", "armadillo1m-100k"};
  int repeats = 1;
  bool skip_bruteforce = false, bruteforce_4m = false, scaling = false, scans_at_10 = false;
  std::size_t vs_output_N = 0;                          // --time-vs-output N:...
  std::vector<std::size_t> vs_output_M, vs_input_N;     // --time-vs-output ...:M1,M2; --time-vs-input
  std::string write_dir;                                // --write-outputs
  std::FILE* csv = nullptr;                             // --csv
  std::vector<std::size_t> graph_k;                     // --graph-k
};

struct Method
{
  std::string name, slug; // slug: in file names and the CSV
  std::function<std::vector<Point>(Measure&)> run;
  std::vector<double> times, others;
  double peak = 0;
  std::vector<Point> out;
  Quality q;
  std::string nodes = "-";
};

// The methods at the same output size M, in turn, R times (--repeats); the tunings untimed.
// `ours_nodes` receives the number_of_band_nodes of every timed call of ours.
std::vector<Method> run_methods(const std::vector<Point>& points, std::size_t M, const Options& opt, bool bruteforce,
                                std::vector<std::size_t>& ours_nodes)
{
  // Untimed: the average input spacing (the scale of grid's tuning), the tunings.
  const double spacing = average_input_spacing(points);
  std::printf("average input spacing %.5g (default_offset_band_parameters(): robust mean of the 6-NN spacings;"
              " the unit of grid's cell size below)\n",
              spacing);
  Tuning tg, th;
  const double eps = tune_grid(points, M, spacing, tg);
  const std::pair<unsigned, double> hprm = tune_hierarchy(points, M, th);
  std::printf("tuning, untimed: grid %s, %d runs, %.1f s; hierarchy %s, %d runs, %.1f s\n", tg.what.c_str(), tg.runs,
              tg.seconds, th.what.c_str(), th.runs, th.seconds);

  std::vector<Method> methods;
  auto add = [&](const char* name, const char* slug, std::function<std::vector<Point>(Measure&)> run) {
    methods.emplace_back();
    methods.back().name = name;
    methods.back().slug = slug;
    methods.back().run = std::move(run);
  };
  add("ours", "ours", [&](Measure& m) {
    ours_nodes.push_back(0);
    return run_ours(points, M, m, ours_nodes.back());
  });
  add("grid_simplify", "grid", [&](Measure& m) { return run_grid(points, eps, m); });
  add("hierarchy_simplify", "hierarchy", [&](Measure& m) { return run_hierarchy(points, hprm, m); });
  if (bruteforce) add("Euclidean FPS", "fps", [&](Measure& m) { return run_bruteforce(points, M, m); });

  for (int rep = 0; rep < opt.repeats; ++rep)
    for (Method& me : methods) {
      Measure m;
      std::vector<Point> out = me.run(m);
      me.times.push_back(m.seconds);
      me.others.push_back(m.other_cores);
      me.peak = (std::max)(me.peak, m.peak_bytes);
      if (rep == 0) me.out = std::move(out);
      else if (out != me.out) std::printf("WARNING: %s gave another output in run %d\n", me.name.c_str(), rep + 1);
    }
  for (std::size_t run = 1; run < ours_nodes.size(); ++run)
    if (ours_nodes[run] != ours_nodes[0])
      std::printf("WARNING: ours built another band in run %zu (%s nodes, not %s)\n", run + 1,
                  count(ours_nodes[run]).c_str(), count(ours_nodes[0]).c_str());
  for (Method& me : methods) me.run = nullptr; // it refers to this frame's tunings
  return methods;
}

// One line per method to --csv: case,input,target,method,output,seconds,other_cores.
void write_csv(const Options& opt, const std::string& name, std::size_t N, std::size_t M,
               const std::vector<Method>& methods)
{
  if (!opt.csv) return;
  for (const Method& me : methods)
    std::fprintf(opt.csv, "%s,%zu,%zu,%s,%zu,%.6f,%.3f\n", name.c_str(), N, M, me.slug.c_str(), me.out.size(),
                 median(me.times), median(me.others));
  std::fflush(opt.csv);
}

void write_ply(const std::string& file, const std::vector<Point>& points)
{
  if (!CGAL::IO::write_PLY(file, points, CGAL::parameters::use_binary_mode(true)))
    throw std::runtime_error("cannot write '" + file + "'");
}

// `slug`: the case's name in --csv and --write-outputs, e.g. building-1k.
void run_case(const std::string& title, const std::string& slug, const std::vector<Point>& points, std::size_t M,
              const Options& opt)
{
  const std::size_t N = points.size();
  std::printf("\n## %s: %s -> %s points\n\n", title.c_str(), count(N).c_str(), count(M).c_str());
  const Cpu case_cpu = cpu_now();
  const auto t_case = Clock::now();

  const bool bruteforce = !opt.skip_bruteforce && (N < 2000000 || opt.bruteforce_4m);
  std::vector<std::size_t> ours_nodes;
  std::vector<Method> methods = run_methods(points, M, opt, bruteforce, ours_nodes);
  write_csv(opt, slug, N, M, methods);
  if (!opt.write_dir.empty()) {
    write_ply(opt.write_dir + "/" + slug + "_input.ply", points);
    for (const Method& me : methods) write_ply(opt.write_dir + "/" + slug + "_" + me.slug + ".ply", me.out);
    std::printf("wrote %s/%s_{input,%s}.ply\n", opt.write_dir.c_str(), slug.c_str(),
                bruteforce ? "ours,grid,hierarchy,fps" : "ours,grid,hierarchy");
  }
  const Band_shape shape = ours_band_shape(N, M);
  std::printf("ours' default band, from the timed call: %s nodes (%.2f per input point, its number_of_band_nodes);"
              " h = %.2f s, ball radii from %.2f s to at most %.2f s, s the call's own spacing estimate"
              " (from its enhanced neighbourhoods; not reported)\n",
              count(ours_nodes[0]).c_str(), double(ours_nodes[0]) / double(N), shape.h, shape.r0, 2 * shape.r0);
  methods[0].nodes = num("%.2f", double(ours_nodes[0]) / double(N));

  const Checker checker(points, Point_map(), Checker::default_k, Fast_tag());
  for (Method& me : methods) me.q = evaluate(checker, me.out);
  // Ours' own density report: one more call, not in the table.
  IS::Density_report own;
  const auto t_own = Clock::now();
  const std::vector<Point> again = run_ours_with_report(points, M, own);
  const double t_with_report = seconds_since(t_own);

  std::vector<std::vector<std::string> > rows;
  for (const Method& me : methods)
    rows.push_back({me.name, count(me.out.size()), times_cell(me.times), num("%.1f", me.peak / double(N)), me.nodes,
                    coverage_cell(me.q), num("%.5g", me.q.separation), num("%.3f", me.q.ratio),
                    num("%.3f", me.q.nn_cv), me.q.clauses,
                    median(me.times) < 0.2 ? "-" : num("%.2f", median(me.others))});
  std::printf("\n");
  print_table({"method", "output", "time s", "peak B/pt", "nodes/pt", "coverage", "min sep", "sep/cov", "NN CV",
               "clauses @ own cov", "load"},
              rows);

  const Method& ours = methods[0];
  std::printf("\nours' own density_report (one more call, %.3f s with the report): %s; rho %.5g, coverage %.5g,"
              " min separation %.5g (%zu pairs below rho - tolerance, nearest along the graph %.5g%s),"
              " max neighbour distance %.5g (2 rho + tolerance %.5g)%s\n",
              t_with_report, own.ok() ? "ok" : ("FAILS " + own.failed_clauses()).c_str(), own.rho,
              own.coverage_radius, own.min_separation, own.number_of_close_pairs, own.min_close_pair_graph_distance,
              own.separation_proven ? "; proven by Euclidean distance" : "", own.max_neighbor_distance,
              2 * own.rho + own.neighbor_tolerance, again == ours.out ? "" : "; WARNING: another output");
  if (bruteforce) { // the same report of the baseline, at its own rho: which clauses the graph decides
    const Method& fps = methods[3];
    const double rho = euclidean_coverage(points, fps.out);
    const IS::Density_report r = checker(fps.out, rho);
    std::printf("Euclidean FPS's density report along the same graph, at its own rho (its farthest Euclidean"
                " distance left, %.5g): %s; coverage %s, max neighbour distance %.5g (2 rho + tolerance %.5g)\n",
                rho, r.ok() ? "ok" : ("FAILS " + r.failed_clauses()).c_str(),
                r.number_of_unreached_points > 0 ? ("inf (" + count(r.number_of_unreached_points) + " pts unreached)").c_str()
                                                 : num("%.5g", r.coverage_radius).c_str(),
                r.max_neighbor_distance, 2 * rho + r.neighbor_tolerance);
  }
  auto ratio = [&](const Method& other) {
    std::printf("ours / %s: time %.3f, peak memory %.3f, sep/cov %.3f\n", other.name.c_str(),
                median(ours.times) / median(other.times), ours.peak / other.peak, ours.q.ratio / other.q.ratio);
  };
  if (!opt.graph_k.empty()) {
    std::vector<std::string> header = {"method"};
    std::vector<std::vector<std::string> > graph_rows(methods.size());
    for (std::size_t j = 0; j < methods.size(); ++j) graph_rows[j] = {methods[j].name};
    for (std::size_t k : opt.graph_k) {
      const Checker checker(points, Point_map(), k, Fast_tag());
      header.push_back("coverage k " + std::to_string(k));
      header.push_back("sep/cov k " + std::to_string(k));
      for (std::size_t j = 0; j < methods.size(); ++j) {
        const Quality q = evaluate(checker, methods[j].out);
        graph_rows[j].push_back(coverage_cell(q));
        graph_rows[j].push_back(num("%.3f", q.ratio));
      }
    }
    std::printf("\nalong other k-nearest-neighbour graphs of the input (min sep: Euclidean, as above):\n\n");
    print_table(header, graph_rows);
    std::printf("\n");
  }
  ratio(methods[2]);
  if (bruteforce) {
    ratio(methods[3]);
    std::printf("Euclidean FPS: %.2f ns per point update (N M updates)\n",
                1e9 * median(methods[3].times) / (double(N) * double(M)));
  }
  if (bruteforce && ours.q.ratio < methods[3].q.ratio)
    std::printf("NOTE: ours' sep/cov is below Euclidean FPS's\n");
  std::printf("case: %.1f s in all; other processes used %.2f cores on average\n", seconds_since(t_case),
              other_cores_since(case_cpu));
}

// ---------------------------------------------------------------------------------------------
// Scaling: ours against input size (1 %) and output size
// ---------------------------------------------------------------------------------------------

void scaling(const Options& opt)
{
  std::printf("\n## Scaling of ours (%s, defaults, median of %d run%s)\n\n", fast_tag_name, opt.repeats,
              opt.repeats > 1 ? "s" : "");
  std::vector<std::vector<std::string> > rows;
  auto row = [&](const std::vector<Point>& points, std::size_t M) {
    const std::size_t N = points.size();
    std::vector<double> times, others;
    double peak = 0;
    std::vector<Point> out;
    std::size_t nodes = 0;
    for (int rep = 0; rep < opt.repeats; ++rep) {
      Measure m;
      std::size_t run_nodes = 0;
      out = run_ours(points, M, m, run_nodes);
      if (rep > 0 && run_nodes != nodes)
        std::printf("WARNING: ours built another band in run %d (%s nodes, not %s)\n", rep + 1,
                    count(run_nodes).c_str(), count(nodes).c_str());
      if (rep == 0) nodes = run_nodes;
      times.push_back(m.seconds);
      others.push_back(m.other_cores);
      peak = (std::max)(peak, m.peak_bytes);
    }
    const Band_shape shape = ours_band_shape(N, M);
    const Checker checker(points, Point_map(), Checker::default_k, Fast_tag());
    const Quality q = evaluate(checker, out);
    const double t = median(times);
    rows.push_back({count(N), count(M), times_cell(times), num("%.2f", 1e6 * t / double(N)),
                    num("%.1f", 1e6 * t / double(out.size())), num("%.1f", peak / double(N)),
                    num("%.2f", double(nodes) / double(N)), num("%.2f", shape.h), num("%.3f", q.ratio),
                    q.clauses, num("%.2f", median(others))});
    std::printf("  done: %s -> %s in %.2f s\n", count(N).c_str(), count(M).c_str(), t);
  };
  for (std::size_t N : {100000, 300000}) row(sample_armadillo(N), N / 100);
  {
    const std::vector<Point> pts = sample_armadillo(1000000);
    for (std::size_t M : {1000, 10000, 100000}) row(pts, M);
  }
  std::printf("\n");
  print_table({"N", "M", "time s", "us / input pt", "us / output pt", "peak B/pt", "nodes/pt", "h / s", "sep/cov",
               "clauses @ own cov", "load"},
              rows);
  std::printf("(rows 1, 2, 4: M = 1 %% of N; rows 3-5: N = 1M; nodes/pt: number_of_band_nodes of the timed call;"
              " h / s: the grid spacing over the call's own spacing estimate, set by N / M alone)\n");
}

// ---------------------------------------------------------------------------------------------
// Every scan of points_3 at 10 %: ours against Euclidean FPS
// ---------------------------------------------------------------------------------------------

void scans_at_10_percent(const Options& opt)
{
  std::printf("\n## Every scan of points_3 at 10 %%: ours and Euclidean FPS (median of %d alternated run%s)\n\n",
              opt.repeats, opt.repeats > 1 ? "s" : "");
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(INTRINSIC_SIMPLIFICATION_DATA) + "/points_3"))
    if (entry.is_regular_file()) files.push_back(entry.path().filename().string());
  std::sort(files.begin(), files.end());
  std::vector<std::vector<std::string> > rows;
  for (const std::string& file : files) {
    std::vector<Point> points;
    try {
      points = read_data_points<Point>("points_3/" + file);
    } catch (const std::exception& e) {
      std::printf("  skipped %s: %s\n", file.c_str(), e.what());
      continue;
    }
    const std::size_t N = points.size(), M = (std::max)(std::size_t(1), (N + 5) / 10);
    std::vector<double> t_ours, t_fps;
    std::size_t nodes = 0;
    for (int rep = 0; rep < opt.repeats; ++rep) {
      Measure m;
      run_ours(points, M, m, nodes);
      t_ours.push_back(m.seconds);
      run_bruteforce(points, M, m);
      t_fps.push_back(m.seconds);
    }
    IS::Density_report own;
    run_ours_with_report(points, M, own);
    rows.push_back({file, count(N), count(M), times_cell(t_ours), times_cell(t_fps),
                    num("%.2f", median(t_ours) / median(t_fps)), own.ok() ? "ok" : "fails " + own.failed_clauses()});
  }
  print_table({"scan", "points", "output", "ours s", "Euclidean FPS s", "ours / FPS", "ours' own report"}, rows);
}

// ---------------------------------------------------------------------------------------------
// Sweeps: time of ours, grid and hierarchy against output size, and against input size at 1 %
// ---------------------------------------------------------------------------------------------

void sweeps(const Options& opt)
{
  std::vector<std::vector<std::string> > rows;
  auto point = [&](const char* name, const std::vector<Point>& points, std::size_t M) {
    std::printf("\n### %s: %s -> %s\n", name, count(points.size()).c_str(), count(M).c_str());
    std::vector<std::size_t> nodes;
    const std::vector<Method> methods = run_methods(points, M, opt, false, nodes);
    write_csv(opt, name, points.size(), M, methods);
    for (const Method& me : methods)
      rows.push_back({name, count(points.size()), count(M), me.name, count(me.out.size()), times_cell(me.times),
                      median(me.times) < 0.2 ? "-" : num("%.2f", median(me.others))});
  };
  if (!opt.vs_output_M.empty()) {
    const std::vector<Point> points = sample_armadillo(opt.vs_output_N);
    for (std::size_t M : opt.vs_output_M) point("vs-output", points, M);
  }
  for (std::size_t N : opt.vs_input_N) point("vs-input", sample_armadillo(N), (std::max)(std::size_t(1), N / 100));
  std::printf("\n## Time against output size and input size (%s for ours, median of %d run%s)\n\n", fast_tag_name,
              opt.repeats, opt.repeats > 1 ? "s" : "");
  print_table({"sweep", "N", "M", "method", "output", "time s", "load"}, rows);
}

// "1000,20000" -> {1000, 20000}; every size positive.
std::vector<std::size_t> sizes(const std::string& list, const std::string& option)
{
  std::vector<std::size_t> v;
  std::stringstream ss(list);
  for (std::string c; std::getline(ss, c, ',');) {
    char* end = nullptr;
    const unsigned long long x = std::strtoull(c.c_str(), &end, 10);
    if (c.empty() || *end != '\0' || x == 0) throw std::invalid_argument(option + ": '" + c + "' is not a positive size");
    v.push_back(std::size_t(x));
  }
  if (v.empty()) throw std::invalid_argument(option + " needs sizes");
  return v;
}

Options parse(int argc, char** argv)
{
  Options o;
  bool large = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument(a + " needs a value");
      return argv[++i];
    };
    if (a == "--cases") {
      o.cases.clear();
      std::stringstream ss(value());
      for (std::string c; std::getline(ss, c, ',');) {
        if (c == "none") continue;
        if (c != "building" && c != "armadillo1m" && c != "armadillo1m-100k" && c != "armadillo4m")
          throw std::invalid_argument("unknown case '" + c + "' (building, armadillo1m, armadillo1m-100k, armadillo4m, none)");
        o.cases.push_back(c);
      }
    } else if (a == "--repeats") {
      o.repeats = std::atoi(value().c_str());
      if (o.repeats < 1) throw std::invalid_argument("--repeats needs a positive count");
    } else if (a == "--large") large = true;
    else if (a == "--skip-bruteforce") o.skip_bruteforce = true;
    else if (a == "--bruteforce-4m") o.bruteforce_4m = true;
    else if (a == "--scaling") o.scaling = true;
    else if (a == "--scans-at-10") o.scans_at_10 = true;
    else if (a == "--time-vs-output") {
      const std::string v = value();
      const std::size_t colon = v.find(':');
      if (colon == std::string::npos) throw std::invalid_argument("--time-vs-output needs N:M1,M2,...");
      o.vs_output_N = sizes(v.substr(0, colon), a).at(0);
      o.vs_output_M = sizes(v.substr(colon + 1), a);
    } else if (a == "--time-vs-input") o.vs_input_N = sizes(value(), a);
    else if (a == "--csv") {
      const std::string file = value();
      o.csv = std::fopen(file.c_str(), "w");
      if (!o.csv) throw std::invalid_argument("cannot write '" + file + "'");
      std::fprintf(o.csv, "case,input,target,method,output,seconds,other_cores\n");
    } else if (a == "--write-outputs") o.write_dir = value();
    else if (a == "--graph-k") o.graph_k = sizes(value(), a);
    else if (a == "--help" || a == "-h") {
      std::printf("usage: %s [--cases building,armadillo1m,armadillo1m-100k,armadillo4m|none] [--large]\n"
                  "          [--repeats R] [--skip-bruteforce] [--bruteforce-4m] [--scaling]\n"
                  "          [--time-vs-output N:M1,M2,...] [--time-vs-input N1,N2,...] [--csv FILE]\n"
                  "          [--write-outputs DIR] [--graph-k K1,K2,...] [--scans-at-10]\n"
                  "(see the comment at the top of benchmark/benchmark_simplification.cpp)\n",
                  argv[0]);
      std::exit(0);
    } else
      throw std::invalid_argument("unknown argument '" + a + "' (see --help)");
  }
  if (large && std::find(o.cases.begin(), o.cases.end(), "armadillo4m") == o.cases.end()) o.cases.push_back("armadillo4m");
  return o;
}

} // namespace

int main(int argc, char** argv)
{
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  try {
    const Options opt = parse(argc, argv);
    std::string cmd;
    for (int i = 0; i < argc; ++i) cmd += (i ? " " : "") + std::string(argv[i]);
    std::printf("# benchmark_simplification\n\ncommand: %s\nbuild: CGAL %s, %s, ours with %s", cmd.c_str(),
                CGAL_STRINGIZE(CGAL_VERSION),
#ifdef NDEBUG
                "release (NDEBUG)",
#else
                "ASSERTIONS ON: timings mean nothing",
#endif
                fast_tag_name);
#ifdef CGAL_LINKED_WITH_TBB
    std::printf(" (TBB %d.%d, %d threads)", TBB_VERSION_MAJOR, TBB_VERSION_MINOR, tbb::info::default_concurrency());
#endif
    std::printf("; %u hardware threads\n", std::thread::hardware_concurrency());
    std::printf("time: wall, the call only; peak B/pt: peak VmRSS increase of the call / input size%s;\n"
                "quality: Neighbor_graph_density_checker (k = %u) of the input; load: cores used by other processes during the call (- below 0.2 s)\n",
                reset_peak() ? "" : " (UNAVAILABLE: VmHWM cannot be reset)", Checker::default_k);
    const Cpu cpu0 = cpu_now();
    const auto t0 = Clock::now();

    std::vector<Point> armadillo1m;
    for (const std::string& c : opt.cases) {
      if (c == "building") {
        const std::vector<Point> pts = read_building();
        run_case("building 100k -> 100 (0.1 %)", "building-100", pts, 100, opt);
        run_case("building 100k -> 1k", "building-1k", pts, 1000, opt);
        run_case("building 100k -> 10k", "building-10k", pts, 10000, opt);
      } else if (c == "armadillo1m" || c == "armadillo1m-100k") {
        if (armadillo1m.empty()) armadillo1m = sample_armadillo(1000000);
        if (c == "armadillo1m") run_case("armadillo 1M -> 10k", "armadillo1m-10k", armadillo1m, 10000, opt);
        else run_case("armadillo 1M -> 100k (10 %)", "armadillo1m-100k", armadillo1m, 100000, opt);
      } else if (c == "armadillo4m") {
        std::vector<Point>().swap(armadillo1m);
        run_case("armadillo 4M -> 40k", "armadillo4m-40k", sample_armadillo(4000000), 40000, opt);
      }
    }
    std::vector<Point>().swap(armadillo1m);
    if (opt.scaling) scaling(opt);
    if (opt.scans_at_10) scans_at_10_percent(opt);
    if (!opt.vs_output_M.empty() || !opt.vs_input_N.empty()) sweeps(opt);
    if (opt.csv) std::fclose(opt.csv);
    std::printf("\ntotal %.1f s; other processes used %.2f cores on average\n", seconds_since(t0), other_cores_since(cpu0));
    return EXIT_SUCCESS;
  } catch (const std::exception& e) {
    std::printf("ERROR: %s\n", e.what());
    std::fprintf(stderr, "benchmark_simplification: %s\n", e.what());
  }
  return EXIT_FAILURE;
}

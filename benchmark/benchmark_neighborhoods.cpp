// Copyright (c) 2026 The Intrinsic_simplification developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The enhanced neighbourhoods and the adaptive radii that intrinsic_simplify_point_set() computes
// by default, beside CGAL's normal estimations on the same points; and what resampling costs per
// output point beside the simplification (issue 15, "Benchmark").
//
//   benchmark_neighborhoods [--cases building,armadillo1m] [--repeats R] [--sequential]
//                           [--skip-resampling] [--skip-100k]
//
// Cases: building (CGAL's points_3/building.ply, 100k points), armadillo1m (CGAL's
// meshes/armadillo.off sampled to 1M points, seed 42, as benchmark_simplification).
//
// Per case, in one process, the methods run in turn, R times (--repeats, default 3):
//   enhanced neighbourhoods  Enhanced_neighborhoods<K> with the default parameters, on the points
//                            in the scaled frame through a function property map over the indices,
//                            as intrinsic_simplify_point_set() builds it (the frame is computed
//                            before the clock starts)
//   adaptive radii           adaptive_offset_radii() of those neighbourhoods, from the uniform radius
//                            of the default band for N -> N/100 up to twice it, as the call does
//   jet k 18, jet k 24       CGAL::jet_estimate_normals, on a copy made before the clock starts
//   pca k 18                 CGAL::pca_estimate_normals, likewise
//   surface variation k 8    estimate_surface_variation() (the estimate of curvature_sensitivity)
//   jet curvature k 24       estimate_jet_curvature(), likewise
// with CGAL::Parallel_tag, and with CGAL::Sequential_tag too under --sequential.
// Then the resampling cost: intrinsic_resample_point_set<Parallel_tag> against
// intrinsic_simplify_point_set<Parallel_tag> (default parameters) at 1 % and 10 % kept, in turn,
// R times; then the resampling once with fill_holes(false). --skip-100k leaves out armadillo 1M ->
// 100k.
//
// Time: wall time of the call only (measure.h). Memory: the peak VmRSS increase during the call
// (VmHWM reset through /proc/self/clear_refs after malloc_trim, minus VmRSS at the start), per
// input point, what the call returns included (the neighbourhoods object, the radii; the normals
// of CGAL's estimations are stored in the copy, made before); "kept": the VmRSS increase from
// before the call to after it, both read after malloc_trim (what the call leaves allocated).
// Load: the cores other processes used during the call (the machine is shared).
//
// A benchmark, not a test: build in Release. It prints markdown tables.

#include "measure.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/jet_estimate_normals.h>
#include <CGAL/pca_estimate_normals.h>
#include <CGAL/property_map.h>
#include <CGAL/tags.h>
#include <CGAL/version.h>

#include <CGAL/Intrinsic_simplification/Curvature_estimation.h>
#include <CGAL/Intrinsic_simplification/Enhanced_neighborhoods.h>
#include <CGAL/intrinsic_resample_point_set.h>
#include <CGAL/intrinsic_simplify_point_set.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/info.h>
#endif

#include <boost/property_map/function_property_map.hpp>
#include <boost/range/irange.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <iterator>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <type_traits>
#include <utility>
#include <vector>

namespace IS = CGAL::Intrinsic_simplification;
namespace ISP = CGAL::Intrinsic_simplification::parameters;
using namespace Intrinsic_simplification_benchmark;

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef K::Vector_3 Vector;
typedef std::pair<Point, Vector> Point_with_normal;
typedef CGAL::Identity_property_map<Point> Point_map;
typedef IS::internal::Scaled_points<std::vector<Point>, Point_map, Point> Scaled;

#ifndef CGAL_LINKED_WITH_TBB
#error "benchmark_neighborhoods compares Parallel_tag runs: it needs TBB"
#endif

namespace {

struct Options
{
  std::vector<std::string> cases = {"building", "armadillo1m"};
  int repeats = 3;
  bool sequential = false, resampling = true, large_resampling = true;
};

// One method of the neighbourhood table: its runs and their measures.
struct Method
{
  std::string name, tag;
  std::function<Measure(double& kept)> run;
  std::vector<double> times, peaks, kept, others;
};

// Runs f() under measure(); `kept` receives what f() leaves allocated: the VmRSS increase from
// before to after, each read after malloc_trim (so that freed pages malloc keeps do not count).
// What f() returns must outlive this call.
double trimmed_rss()
{
#ifdef __GLIBC__
  malloc_trim(0);
#endif
  return status_bytes("VmRSS");
}

template <class F>
Measure measure_kept(F&& f, double& kept)
{
  const double rss0 = trimmed_rss();
  const Measure m = measure(f);
  kept = trimmed_rss() - rss0;
  return m;
}

// The neighbourhoods as the call builds them: its enhanced parameters (the defaults), its
// points (in the scaled frame, by index), its concurrency tag.
template <class Tag>
void build_neighborhoods(const Scaled& scaled, std::size_t n, std::optional<IS::Enhanced_neighborhoods<K> >& out)
{
  const auto scaled_map = boost::make_function_property_map<std::size_t, Point>([&](std::size_t i) { return scaled(i); });
  out.emplace(boost::irange<std::size_t>(0, n), scaled_map, IS::Enhanced_neighborhood_parameters(), Tag());
}

// The uniform ball radius r0 of the call's default band for n -> m (scaled frame): from the
// robust mean of the neighbourhoods' spacings, as the call computes s.
double default_min_radius(const IS::Enhanced_neighborhoods<K>& nb, std::size_t n, std::size_t m)
{
  std::vector<double> spacings(nb.number_of_positions());
  for (std::size_t t = 0; t < spacings.size(); ++t) spacings[t] = nb.position_spacing(t);
  const double s = IS::internal::robust_mean(std::move(spacings));
  return IS::internal::simplification_band_parameters(s, s * std::sqrt(double(n) / double(m))).radius;
}

// Runs `estimate(pairs)`, a CGAL-style estimation writing into the second of (point, value) pairs,
// on a copy of the points made before the clock starts.
template <class Value, class Estimate>
Measure run_on_pairs(const std::vector<Point>& points, const Estimate& estimate, double& kept)
{
  std::vector<std::pair<Point, Value> > pairs(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) pairs[i].first = points[i];
  return measure_kept([&] { estimate(pairs); }, kept);
}

template <class Pair>
auto pair_maps()
{
  return CGAL::parameters::point_map(CGAL::First_of_pair_property_map<Pair>())
      .normal_map(CGAL::Second_of_pair_property_map<Pair>());
}

std::string load_cell(const std::vector<double>& others, const std::vector<double>& times)
{
  return median(times) < 0.2 ? "-" : num("%.2f", median(others));
}

// ---------------------------------------------------------------------------------------------
// (a)-(d): neighbourhoods, radii, CGAL's normal estimations
// ---------------------------------------------------------------------------------------------

void neighborhoods_case(const std::string& title, const std::vector<Point>& points, const Options& opt)
{
  const std::size_t n = points.size(), m = (std::max)(std::size_t(1), n / 100);
  std::printf("\n## %s: neighbourhoods and normals, %s points\n\n", title.c_str(), count(n).c_str());
  const Scaled scaled(points, Point_map(), n, "benchmark_neighborhoods: ");

  // The radii need neighbourhoods: these, built once before the runs (untimed), with r0.
  std::optional<IS::Enhanced_neighborhoods<K> > base;
  build_neighborhoods<CGAL::Parallel_tag>(scaled, n, base);
  const double r0 = default_min_radius(*base, n, m);
  std::size_t borders = 0, reliable = 0, neighbours = 0;
  for (std::size_t i = 0; i < n; ++i) {
    borders += base->is_border(i);
    reliable += base->has_reliable_normal(i);
    neighbours += base->neighbors(i).size();
  }
  std::printf("enhanced neighbourhoods: %s distinct positions, %.2f neighbours per point on average, %s border points,"
              " %s reliable normals; adaptive radii from r0 = %.5g (scaled frame; default band for %s -> %s) to 2 r0\n",
              count(base->number_of_positions()).c_str(), double(neighbours) / double(n), count(borders).c_str(),
              count(reliable).c_str(), r0, count(n).c_str(), count(m).c_str());

  std::vector<Method> methods;
  auto add = [&](std::string name, std::string tag, std::function<Measure(double&)> run) {
    methods.emplace_back();
    methods.back().name = std::move(name);
    methods.back().tag = std::move(tag);
    methods.back().run = std::move(run);
  };
  auto add_tag = [&](auto tag, const std::string& tag_name) {
    typedef decltype(tag) Tag;
    add("enhanced neighbourhoods", tag_name, [&](double& kept) {
      std::optional<IS::Enhanced_neighborhoods<K> > nb;
      const Measure me = measure_kept([&] { build_neighborhoods<Tag>(scaled, n, nb); }, kept);
      return me; // nb freed after the measure
    });
    if (std::is_same<Tag, CGAL::Parallel_tag>::value) // adaptive_offset_radii() has no tag: one loop
      add("adaptive radii", "-", [&](double& kept) {
        std::vector<double> radii;
        return measure_kept([&] { radii = IS::adaptive_offset_radii(*base, r0, 2 * r0); }, kept);
      });
    const auto jet = [&](unsigned k) {
      return [&, k](double& kept) {
        return run_on_pairs<Vector>(points, [&](auto& pairs) {
          CGAL::jet_estimate_normals<Tag>(pairs, k, pair_maps<Point_with_normal>());
        }, kept);
      };
    };
    add("jet_estimate_normals k 18", tag_name, jet(18));
    add("jet_estimate_normals k 24", tag_name, jet(24));
    add("pca_estimate_normals k 18", tag_name, [&](double& kept) {
      return run_on_pairs<Vector>(points, [&](auto& pairs) {
        CGAL::pca_estimate_normals<Tag>(pairs, 18, pair_maps<Point_with_normal>());
      }, kept);
    });
    typedef std::pair<Point, double> Point_with_value;
    const auto values = CGAL::Second_of_pair_property_map<Point_with_value>();
    const auto points_of_pairs = CGAL::parameters::point_map(CGAL::First_of_pair_property_map<Point_with_value>());
    add("estimate_surface_variation k 8", tag_name, [&](double& kept) {
      return run_on_pairs<double>(points, [&](auto& pairs) {
        IS::estimate_surface_variation<Tag>(pairs, 8, values, points_of_pairs);
      }, kept);
    });
    add("estimate_jet_curvature k 24", tag_name, [&](double& kept) {
      return run_on_pairs<double>(points, [&](auto& pairs) {
        IS::estimate_jet_curvature<Tag>(pairs, 24, values, points_of_pairs);
      }, kept);
    });
  };
  add_tag(CGAL::Parallel_tag(), "Parallel");
  if (opt.sequential) add_tag(CGAL::Sequential_tag(), "Sequential");

  for (int rep = 0; rep < opt.repeats; ++rep)
    for (Method& me : methods) {
      double kept = nan_;
      const Measure m = me.run(kept);
      me.kept.push_back(kept);
      me.times.push_back(m.seconds);
      me.peaks.push_back(m.peak_bytes);
      me.others.push_back(m.other_cores);
    }

  // Ratios against the jet estimations of the same tag (the radii: against the parallel ones).
  auto find = [&](const std::string& name, const std::string& tag) -> const Method* {
    for (const Method& me : methods)
      if (me.name == name && me.tag == tag) return &me;
    return nullptr;
  };
  std::vector<std::vector<std::string> > rows;
  const double N = double(n);
  for (const Method& me : methods) {
    const std::string tag = me.tag == "-" ? "Parallel" : me.tag;
    const Method* j18 = find("jet_estimate_normals k 18", tag);
    const Method* j24 = find("jet_estimate_normals k 24", tag);
    const double t = median(me.times), p = median(me.peaks);
    rows.push_back({me.name, me.tag, times_cell(me.times), num("%.2f", 1e6 * t / N), num("%.1f", p / N),
                    num("%.1f", *std::max_element(me.peaks.begin(), me.peaks.end()) / N), num("%.1f", median(me.kept) / N),
                    num("%.3f", t / median(j18->times)), num("%.3f", t / median(j24->times)),
                    num("%.2f", p / median(j18->peaks)), num("%.2f", p / median(j24->peaks)),
                    load_cell(me.others, me.times)});
  }
  std::printf("\n");
  print_table({"method", "tag", "time s", "us/pt", "peak B/pt", "max peak B/pt", "kept B/pt", "time / jet 18",
               "time / jet 24", "peak / jet 18", "peak / jet 24", "load"},
              rows);
  const Method* nb = find("enhanced neighbourhoods", "Parallel");
  const Method* radii = find("adaptive radii", "-");
  const Method* j18 = find("jet_estimate_normals k 18", "Parallel");
  const Method* j24 = find("jet_estimate_normals k 24", "Parallel");
  const double both = median(nb->times) + median(radii->times);
  std::printf("\nneighbourhoods + radii (Parallel, sum of the medians): %.3f s, %.2f us/pt; / jet k 18 %.3f, / jet k 24 %.3f\n",
              both, 1e6 * both / N, both / median(j18->times), both / median(j24->times));
  std::printf("(time: median (runs); peak B/pt: median over the runs of the peak VmRSS increase / input size; kept:"
              " VmRSS increase from before the call to after it, both after malloc_trim, median; ratios: medians, against the jet estimation of the same tag)\n");
}

// ---------------------------------------------------------------------------------------------
// (e): resampling against simplification, per output point
// ---------------------------------------------------------------------------------------------

struct Resampled
{
  std::size_t size = 0, holes = 0;
};

Resampled resample(const std::vector<Point>& points, std::size_t M, bool fill, Measure& m)
{
  std::vector<Point_with_normal> out;
  std::vector<std::size_t> sources;
  out.reserve(M);
  m = measure([&] {
    CGAL::intrinsic_resample_point_set<CGAL::Parallel_tag>(
        points, std::back_inserter(out),
        ISP::combine(ISP::source_indices(std::ref(sources)), ISP::fill_holes(fill),
                     CGAL::parameters::number_of_output_points(M)));
  });
  Resampled r;
  r.size = out.size();
  r.holes = std::size_t(std::count(sources.begin(), sources.end(), IS::no_source));
  return r;
}

std::size_t simplify(const std::vector<Point>& points, std::size_t M, Measure& m)
{
  std::vector<Point> out;
  out.reserve(M);
  m = measure([&] {
    CGAL::intrinsic_simplify_point_set<CGAL::Parallel_tag>(points, std::back_inserter(out),
                                                            CGAL::parameters::number_of_output_points(M));
  });
  return out.size();
}

void resampling_case(const std::string& title, const std::vector<Point>& points, const std::vector<std::size_t>& sizes,
                     const Options& opt)
{
  const double N = double(points.size());
  std::printf("\n## %s: resampling against simplification (Parallel_tag, defaults)\n\n", title.c_str());
  std::vector<std::vector<std::string> > rows;
  for (std::size_t M : sizes) {
    const auto t_row = Clock::now();
    std::vector<double> ts, tr, ps, pr, os, orr;
    Resampled first;
    std::size_t simplified = 0;
    for (int rep = 0; rep < opt.repeats; ++rep) {
      Measure m;
      const std::size_t c = simplify(points, M, m);
      ts.push_back(m.seconds);
      ps.push_back(m.peak_bytes);
      os.push_back(m.other_cores);
      const Resampled r = resample(points, M, true, m);
      tr.push_back(m.seconds);
      pr.push_back(m.peak_bytes);
      orr.push_back(m.other_cores);
      if (rep == 0) {
        first = r;
        simplified = c;
      } else if (r.size != first.size || r.holes != first.holes || c != simplified)
        std::printf("WARNING: run %d gave other sizes (simplify %zu, resample %zu with %zu hole points)\n", rep + 1, c,
                    r.size, r.holes);
    }
    Measure keep;
    const Resampled no_fill = resample(points, M, false, keep);
    const double s = median(ts), r = median(tr);
    rows.push_back({count(M), times_cell(ts), times_cell(tr), num("%.1f", 1e6 * (r - s) / double(M)),
                    count(simplified), count(first.size), count(first.holes),
                    num("%.1f", *std::max_element(ps.begin(), ps.end()) / N),
                    num("%.1f", *std::max_element(pr.begin(), pr.end()) / N), num("%.3f", keep.seconds),
                    count(no_fill.size) + (no_fill.holes ? " (" + count(no_fill.holes) + " holes)" : ""),
                    num("%.1f", 1e6 * (keep.seconds - s) / double(M)), num("%.2f", median(os)),
                    num("%.2f", median(orr))});
    std::printf("  done: %s -> %s in %.1f s\n", count(points.size()).c_str(), count(M).c_str(), seconds_since(t_row));
  }
  std::printf("\n");
  print_table({"M", "simplify s", "resample s", "(res - simp) / M us", "simplify out", "resample out", "hole pts",
               "simplify peak B/pt", "resample peak B/pt", "fill_holes(false) s (1 run)", "its out",
               "(res no fill - simp) / M us", "load simp", "load res"},
              rows);
  std::printf("(times: median (runs), simplify and resample in turn; peak B/pt: the largest of the runs / input size;"
              " hole pts: source_indices equal to no_source; fill_holes(false): one run after the others)\n");
}

Options parse(int argc, char** argv)
{
  Options o;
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
        if (c != "building" && c != "armadillo1m")
          throw std::invalid_argument("unknown case '" + c + "' (building, armadillo1m)");
        o.cases.push_back(c);
      }
    } else if (a == "--repeats") {
      o.repeats = std::atoi(value().c_str());
      if (o.repeats < 1) throw std::invalid_argument("--repeats needs a positive count");
    } else if (a == "--sequential") o.sequential = true;
    else if (a == "--skip-resampling") o.resampling = false;
    else if (a == "--skip-100k") o.large_resampling = false;
    else if (a == "--help" || a == "-h") {
      std::printf("usage: %s [--cases building,armadillo1m] [--repeats R] [--sequential] [--skip-resampling]"
                  " [--skip-100k]\n(see the comment at the top of benchmark/benchmark_neighborhoods.cpp)\n",
                  argv[0]);
      std::exit(0);
    } else
      throw std::invalid_argument("unknown argument '" + a + "' (see --help)");
  }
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
    std::printf("# benchmark_neighborhoods\n\ncommand: %s\nbuild: CGAL %s, %s, TBB %d.%d (%d threads); %u hardware threads\n",
                cmd.c_str(), CGAL_STRINGIZE(CGAL_VERSION),
#ifdef NDEBUG
                "release (NDEBUG)",
#else
                "ASSERTIONS ON: timings mean nothing",
#endif
                TBB_VERSION_MAJOR, TBB_VERSION_MINOR, tbb::info::default_concurrency(),
                std::thread::hardware_concurrency());
    std::printf("time: wall, the call only; peak B/pt: peak VmRSS increase of the call / input size%s;"
                " load: cores used by other processes during the call (- below 0.2 s)\n",
                reset_peak() ? "" : " (UNAVAILABLE: VmHWM cannot be reset)");
    const Cpu cpu0 = cpu_now();
    const auto t0 = Clock::now();
    for (const std::string& c : opt.cases) {
      const auto t_case = Clock::now();
      const Cpu case_cpu = cpu_now();
      if (c == "building") {
        const std::vector<Point> pts = read_data_points<Point>("points_3/building.ply");
        std::printf("\ninput: %s/points_3/building.ply, %s points\n", INTRINSIC_SIMPLIFICATION_DATA,
                    count(pts.size()).c_str());
        neighborhoods_case("building", pts, opt);
        if (opt.resampling) resampling_case("building", pts, {1000, 10000}, opt);
      } else {
        const std::vector<Point> pts = sample_armadillo<Point>(1000000);
        std::printf("\ninput: armadillo.off sampled uniformly on its faces (seed 42), %s points\n",
                    count(pts.size()).c_str());
        neighborhoods_case("armadillo 1M", pts, opt);
        if (opt.resampling)
          resampling_case("armadillo 1M", pts,
                          opt.large_resampling ? std::vector<std::size_t>{10000, 100000} : std::vector<std::size_t>{10000},
                          opt);
      }
      std::printf("case: %.1f s in all; other processes used %.2f cores on average\n", seconds_since(t_case),
                  other_cores_since(case_cpu));
    }
    std::printf("\ntotal %.1f s; other processes used %.2f cores on average\n", seconds_since(t0), other_cores_since(cpu0));
    return EXIT_SUCCESS;
  } catch (const std::exception& e) {
    std::printf("ERROR: %s\n", e.what());
    std::fprintf(stderr, "benchmark_neighborhoods: %s\n", e.what());
  }
  return EXIT_FAILURE;
}

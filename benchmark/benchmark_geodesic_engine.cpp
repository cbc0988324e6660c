// Copyright (c) 2026 The Intrinsic_simplification developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The geodesic engine on the band of a real simplification.
//
//   benchmark_geodesic_engine [--size N] [--repeats R]
//
// CGAL's meshes/armadillo.off sampled to N points (default 1,000,000; seed 42, the sampling of
// benchmark_simplification), the default band of intrinsic_simplify_point_set() for N -> N/100
// (1M -> 10k), and three marches of Fast_marching_3 over it: one source by sweep(), one source by
// propagate(), 1000 sources at once by sweep() (spread by Euclidean farthest point sampling). Per
// march: nodes, visits, time (add_source() calls and the march; the solver's construction excluded;
// median of R runs, default 3), ns per visit, bends (number_of_bends()), solver bytes per node
// (memory_bytes()) and the peak VmRSS increase of the march per node.
//
// Then the insertion loop of a farthest point sampling (Farthest_point_sampler_3, the sampler of
// intrinsic_simplify_point_set()) on the same band, to N/100 samples: visits and time after 1, 10,
// 100, ... samples (one run; the sampler's construction apart). The work grows with the number of
// decades of samples, each about the same, since the k-th sample's front covers about 1/k of the band.
//
// A benchmark, not a test: build in Release.

#include "measure.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/property_map.h>
#include <CGAL/tags.h>

#include <CGAL/Intrinsic_simplification/Farthest_point_sampler_3.h>
#include <CGAL/Intrinsic_simplification/Fast_marching_3.h>
#include <CGAL/Intrinsic_simplification/Offset_band_grid_3.h>
#include <CGAL/intrinsic_simplify_point_set.h> // internal::simplification_band_parameters()

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace IS = CGAL::Intrinsic_simplification;
using namespace Intrinsic_simplification_benchmark;

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef IS::Offset_band_grid_3<K> Band;
typedef IS::Fast_marching_3<Band> Fmm;
typedef CGAL::Identity_property_map<const Point> Point_map;

#ifdef CGAL_LINKED_WITH_TBB
typedef CGAL::Parallel_tag Fast_tag; // the band's construction only
#else
typedef CGAL::Sequential_tag Fast_tag;
#endif

namespace {

// k input points spread by Euclidean farthest point sampling from point 0.
std::vector<Point> spread(const std::vector<Point>& points, std::size_t k)
{
  std::vector<double> d(points.size(), std::numeric_limits<double>::infinity());
  std::vector<Point> out{points[0]};
  while (out.size() < k) {
    std::size_t far = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
      d[i] = (std::min)(d[i], CGAL::to_double(CGAL::squared_distance(points[i], out.back())));
      if (d[i] > d[far]) far = i;
    }
    out.push_back(points[far]);
  }
  return out;
}

struct Row
{
  std::size_t visits = 0, bends = 0;
  double seconds = 0, solver_bytes = 0, peak_bytes = -1;
};

// One march from `sources` on a fresh solver: by sweep() or by propagate().
Row march(const Band& band, const std::vector<Point>& sources, bool by_sweep)
{
  Fmm fmm(band);
  Row r;
  const Measure m = measure([&] {
    for (std::size_t i = 0; i < sources.size(); ++i) fmm.add_source(sources[i], Fmm::Label(i));
    r.visits = by_sweep ? fmm.sweep() : fmm.propagate();
  });
  r.seconds = m.seconds;
  if (!std::isnan(m.peak_bytes)) r.peak_bytes = m.peak_bytes;
  r.bends = fmm.number_of_bends();
  r.solver_bytes = double(fmm.memory_bytes());
  return r;
}

} // namespace

int main(int argc, char** argv)
{
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  try {
    std::size_t N = 1000000;
    int repeats = 3;
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      if ((a == "--size" || a == "--repeats") && i + 1 < argc) {
        const long v = std::atol(argv[++i]);
        if (v < 1000 && a == "--size") throw std::invalid_argument("--size needs at least 1000 points");
        if (v < 1) throw std::invalid_argument(a + " needs a positive count");
        if (a == "--size") N = std::size_t(v); else repeats = int(v);
      } else {
        std::printf("usage: %s [--size N] [--repeats R]\n", argv[0]);
        return a == "--help" || a == "-h" ? EXIT_SUCCESS : EXIT_FAILURE;
      }
    }
#ifndef NDEBUG
    std::printf("WARNING: assertions on (not a release build): timings mean nothing\n");
#endif
    const std::vector<Point> points = sample_armadillo<Point>(N);
    const double s = IS::default_offset_band_parameters<Fast_tag>(points, Point_map(), 1.0, 2.5, 0).spacing;
    const IS::Offset_band_parameters prm = IS::internal::simplification_band_parameters(s, s * std::sqrt(100.0));
    auto t0 = Clock::now();
    const Band band(points, prm, Point_map(), Fast_tag());
    const double t_band = seconds_since(t0);
    const double nodes = double(band.number_of_nodes());
    std::printf("armadillo sampled to %zu points (seed 42); default band of %zu -> %zu: s = %.5g, h = %.5g (%.2f s),"
                " r = %.5g (%.2f s), %zu nodes (%.2f per point), %.1f bytes per node, built in %.2f s; %u hardware"
                " threads; median of %d runs\n\n",
                N, N, N / 100, s, prm.spacing, prm.spacing / s, prm.radius, prm.radius / s, band.number_of_nodes(),
                nodes / double(N), double(band.memory_bytes()) / nodes, t_band, std::thread::hardware_concurrency(),
                repeats);
    const std::vector<Point> one{points[0]}, many = spread(points, 1000);

    std::printf("| march | nodes | visits | visits/node | time s (runs) | ns/visit | bends | solver B/node | march peak B/node |\n"
                "| --- | --- | --- | --- | --- | --- | --- | --- | --- |\n");
    struct Case { const char* name; const std::vector<Point>* sources; bool by_sweep; };
    for (const Case& c : {Case{"1 source, sweep()", &one, true}, Case{"1 source, propagate()", &one, false},
                          Case{"1000 sources, sweep()", &many, true}}) {
      std::vector<Row> rows;
      for (int r = 0; r < repeats; ++r) rows.push_back(march(band, *c.sources, c.by_sweep));
      std::vector<double> t;
      for (const Row& r : rows) t.push_back(r.seconds);
      const double med = median(t);
      std::string runs;
      for (const Row& r : rows) runs += (runs.empty() ? "" : " ") + std::to_string(r.seconds).substr(0, 5);
      const Row& r = rows[0]; // the same counts in every run
      std::printf("| %s | %.0f | %zu | %.3f | %.3f (%s) | %.1f | %zu | %.1f | %.1f |\n", c.name, nodes, r.visits,
                  double(r.visits) / nodes, med, runs.c_str(), 1e9 * med / double(r.visits), r.bends,
                  r.solver_bytes / nodes, r.peak_bytes / nodes);
    }

    // The insertion loop, by decade of samples.
    t0 = Clock::now();
    IS::Farthest_point_sampler_3<Band> sampler(band, [&](std::size_t i) { return points[i]; }, 1u);
    std::printf("\nfarthest point sampling to %zu samples (sampler set up in %.3f s):\n\n", N / 100, seconds_since(t0));
    std::printf("| samples | visits | visits/node | time s | decade's visits/node | decade's time s | insertion radius / s |\n"
                "| --- | --- | --- | --- | --- | --- | --- |\n");
    t0 = Clock::now();
    std::size_t last_visits = 0;
    double last_time = 0;
    for (std::size_t k = 1, next = 1; k <= N / 100; ++k) {
      const auto* sample = sampler.insert_next();
      if (sample == nullptr) break;
      if (k != next && k != N / 100) continue;
      const double t = seconds_since(t0);
      const std::size_t v = sampler.number_of_node_updates();
      std::printf("| %zu | %zu | %.2f | %.3f | %.2f | %.3f | %.4g |\n", k, v, double(v) / nodes, t,
                  double(v - last_visits) / nodes, t - last_time, double(sample->insertion_radius) / s);
      last_visits = v, last_time = t;
      next *= 10;
    }
    std::ifstream load("/proc/loadavg");
    std::string one_minute;
    load >> one_minute;
    std::printf("\nload average over the last minute (this process included): %s on %u hardware threads\n",
                one_minute.c_str(), std::thread::hardware_concurrency());
    return EXIT_SUCCESS;
  } catch (const std::exception& e) {
    std::printf("ERROR: %s\n", e.what());
    std::fprintf(stderr, "benchmark_geodesic_engine: %s\n", e.what());
  }
  return EXIT_FAILURE;
}

// Copyright (c) 2026 The Intrinsic_simplification developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What the benchmark programs share: wall time, peak memory of one call, the cores that other
// processes take meanwhile (the machine is shared), medians and markdown tables, and the inputs
// from CGAL's data set (the building scan; the armadillo mesh sampled to N points).
//
// Linux only for the memory and load figures (/proc); elsewhere they read as unavailable (NaN).

#ifndef INTRINSIC_SIMPLIFICATION_BENCHMARK_MEASURE_H
#define INTRINSIC_SIMPLIFICATION_BENCHMARK_MEASURE_H

#include <CGAL/IO/read_points.h>
#include <CGAL/Polygon_mesh_processing/distance.h>
#include <CGAL/Random.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#ifdef __GLIBC__
#include <malloc.h> // malloc_trim
#endif
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#ifndef INTRINSIC_SIMPLIFICATION_DATA
#define INTRINSIC_SIMPLIFICATION_DATA "data"
#endif

namespace Intrinsic_simplification_benchmark {

inline constexpr double nan_ = std::numeric_limits<double>::quiet_NaN();

// ---------------------------------------------------------------------------------------------
// Timing, memory, load of the machine
// ---------------------------------------------------------------------------------------------

typedef std::chrono::steady_clock Clock;
inline double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// A field of /proc/self/status, in bytes (-1 when unavailable).
inline double status_bytes(const char* key)
{
  std::ifstream in("/proc/self/status");
  const std::size_t len = std::strlen(key);
  for (std::string line; std::getline(in, line);)
    if (line.compare(0, len, key) == 0 && line.size() > len && line[len] == ':')
      return 1024.0 * std::atof(line.c_str() + len + 1);
  return -1;
}

// Resets VmHWM to the current VmRSS (Linux >= 4.0).
inline bool reset_peak()
{
  std::ofstream f("/proc/self/clear_refs");
  return bool(f << "5" << std::flush);
}

// Busy CPU seconds of the machine (/proc/stat) and of this process, to tell how many cores other
// processes took meanwhile (the machine is shared).
struct Cpu
{
  double machine = -1, self = 0;
  Clock::time_point t = Clock::now();
};

inline Cpu cpu_now()
{
  Cpu c;
  std::ifstream in("/proc/stat");
  std::string name;
  unsigned long long v[8] = {}; // user nice system idle iowait irq softirq steal
  if (in >> name && name == "cpu") {
    for (auto& x : v) in >> x;
    if (in) c.machine = double(v[0] + v[1] + v[2] + v[5] + v[6] + v[7]) / double(sysconf(_SC_CLK_TCK));
  }
  rusage ru;
  if (getrusage(RUSAGE_SELF, &ru) == 0)
    c.self = double(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) + 1e-6 * double(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
  return c;
}

inline double other_cores_since(const Cpu& from)
{
  const Cpu now = cpu_now();
  const double wall = std::chrono::duration<double>(now.t - from.t).count();
  if (from.machine < 0 || now.machine < 0 || wall <= 0) return nan_;
  return (std::max)(0.0, ((now.machine - from.machine) - (now.self - from.self)) / wall);
}

struct Measure
{
  double seconds = nan_, peak_bytes = nan_, other_cores = nan_;
};

// Runs f() once: wall time, peak VmRSS increase (what f() keeps allocated at its end included),
// cores used by other processes. malloc_trim first, so that pages freed earlier and kept by
// malloc do not hide the call's own.
template <class F>
Measure measure(F&& f)
{
#ifdef __GLIBC__
  malloc_trim(0);
#endif
  const bool peak_ok = reset_peak();
  const double rss0 = status_bytes("VmRSS");
  const Cpu cpu0 = cpu_now();
  const auto t0 = Clock::now();
  f();
  Measure m;
  m.seconds = seconds_since(t0);
  m.other_cores = other_cores_since(cpu0);
  if (peak_ok && rss0 >= 0) m.peak_bytes = (std::max)(0.0, status_bytes("VmHWM") - rss0);
  return m;
}

inline double median(std::vector<double> v)
{
  if (v.empty()) return nan_;
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

// ---------------------------------------------------------------------------------------------
// Formatting: printf to a string, a markdown table
// ---------------------------------------------------------------------------------------------

inline std::string fmt(const char* f, ...)
{
  char buf[256];
  va_list a;
  va_start(a, f);
  std::vsnprintf(buf, sizeof buf, f, a);
  va_end(a);
  return buf;
}

inline std::string num(const char* f, double v) { return std::isnan(v) ? "-" : std::isinf(v) ? "inf" : fmt(f, v); }

inline std::string count(std::size_t v) // 1234567 -> 1,234,567
{
  std::string s = std::to_string(v);
  for (int i = int(s.size()) - 3; i > 0; i -= 3) s.insert(std::size_t(i), ",");
  return s;
}

inline void print_table(const std::vector<std::string>& head, const std::vector<std::vector<std::string> >& rows)
{
  std::vector<std::size_t> w(head.size());
  for (std::size_t c = 0; c < head.size(); ++c) {
    w[c] = (std::max)(std::size_t(3), head[c].size());
    for (const auto& r : rows) w[c] = (std::max)(w[c], r[c].size());
  }
  auto line = [&](const std::vector<std::string>& cells) {
    std::string s = "|";
    for (std::size_t c = 0; c < cells.size(); ++c) s += " " + cells[c] + std::string(w[c] - cells[c].size(), ' ') + " |";
    std::printf("%s\n", s.c_str());
  };
  line(head);
  std::vector<std::string> rule;
  for (std::size_t c = 0; c < head.size(); ++c) rule.push_back(std::string(w[c], '-'));
  line(rule);
  for (const auto& r : rows) line(r);
}

// "median (run1 run2 ...)" when there are several runs.
inline std::string times_cell(const std::vector<double>& t)
{
  std::string s = num("%.3f", median(t));
  if (t.size() > 1) {
    s += " (";
    for (std::size_t i = 0; i < t.size(); ++i) s += (i ? " " : "") + num("%.3f", t[i]);
    s += ")";
  }
  return s;
}

// ---------------------------------------------------------------------------------------------
// Inputs (CGAL's data set, found through INTRINSIC_SIMPLIFICATION_DATA)
// ---------------------------------------------------------------------------------------------

// The points of a file of the data set, e.g. "points_3/building.ply".
template <class Point>
std::vector<Point> read_data_points(const std::string& relative_path)
{
  const std::string file = std::string(INTRINSIC_SIMPLIFICATION_DATA) + "/" + relative_path;
  std::vector<Point> pts;
  if (!CGAL::IO::read_points(file, std::back_inserter(pts)) || pts.empty())
    throw std::runtime_error("cannot read the points of '" + file + "'");
  return pts;
}

// meshes/armadillo.off sampled uniformly at random on its faces to N points, seed 42: the same
// points on every run. The mesh is read once per process.
template <class Point>
std::vector<Point> sample_armadillo(std::size_t N)
{
  static CGAL::Surface_mesh<Point> mesh;
  if (num_faces(mesh) == 0) {
    const std::string file = std::string(INTRINSIC_SIMPLIFICATION_DATA) + "/meshes/armadillo.off";
    if (!CGAL::IO::read_polygon_mesh(file, mesh) || num_faces(mesh) == 0 || !CGAL::is_triangle_mesh(mesh))
      throw std::runtime_error("cannot read the triangle mesh '" + file + "'");
  }
  std::vector<Point> points;
  points.reserve(N);
  // random_seed(42) only seeds the choice of the triangle: CGAL 5.5's Generic_random_point_generator
  // places the point in it with CGAL::get_default_random(). Seed that too, for reproducible inputs.
  CGAL::get_default_random() = CGAL::Random(42);
  CGAL::Polygon_mesh_processing::sample_triangle_mesh(
      mesh, std::back_inserter(points),
      CGAL::parameters::number_of_points_on_faces(N).do_sample_vertices(false).do_sample_edges(false).random_seed(42u));
  return points;
}

} // namespace Intrinsic_simplification_benchmark

#endif // INTRINSIC_SIMPLIFICATION_BENCHMARK_MEASURE_H

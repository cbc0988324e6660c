// Copyright (c) 2026 The Intrinsic_simplification developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_INTRINSIC_SIMPLIFICATION_DENSITY_GUARANTEE_CHECKER_H
#define CGAL_INTRINSIC_SIMPLIFICATION_DENSITY_GUARANTEE_CHECKER_H

#include <CGAL/Intrinsic_simplification/errors.h>
#include <CGAL/Intrinsic_simplification/internal/Distinct_positions.h>
#include <CGAL/Intrinsic_simplification/internal/Implicit_kd_tree_3.h>
#include <CGAL/Intrinsic_simplification/internal/parallel.h>
#include <CGAL/Intrinsic_simplification/internal/robust_mean.h>

#include <CGAL/number_utils.h>
#include <CGAL/property_map.h>
#include <CGAL/tags.h>

#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <memory>
#include <new>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Intrinsic_simplification {

/*!
\ingroup PkgIntrinsicSimplificationRef

What a density-guarantee check measured (paper section 3.4). Separation is Euclidean (a lower
bound of every surface distance), and along the graph for the pairs that the Euclidean bound
cannot certify; coverage and neighbour distances are distances along the k-nearest-neighbour
graph of the input points (upper bounds of the geodesic distances, up to chord against arc); see
`Neighbor_graph_density_checker`, also for its weighted mode (the Weights fields). Infinite and NaN values are written `null` by `to_json()`.
*/
struct Density_report
{
  double rho = 0;                     ///< the density bound claimed by the result
  double tolerance = 0;               ///< absolute tolerance of the separation clause (Euclidean and along the graph)
  double coverage_tolerance = 0;      ///< absolute tolerance of the coverage clause
  double neighbor_tolerance = 0;      ///< absolute tolerance of the neighbour clause
  unsigned int k = 0;                 ///< neighbours per input point in the graph
  double mean_edge_length = 0;        ///< mean length of the graph's edges (the input's scale), outliers' edges left out: those longer than 8 times the median over points of their mean edge length
  double neighbor_edge_limit = 0;     ///< the longest shared edge that makes two samples neighbours
  std::size_t number_of_input_points = 0;
  std::size_t number_of_samples = 0;
  std::size_t number_of_neighbor_pairs = 0; ///< pairs of samples whose cells share an edge (no longer than `neighbor_edge_limit`)
  std::size_t number_of_unreached_points = 0; ///< input points that no sample reaches along the graph
  double min_separation = 0;          ///< smallest Euclidean distance between two samples (+inf below two)
  std::size_t number_of_close_pairs = 0; ///< pairs of samples closer than `rho - tolerance` in Euclidean distance, which the Euclidean bound cannot certify: checked along the graph
  double min_close_pair_graph_distance = 0; ///< smallest graph distance between the samples of a close pair (+inf when there is none, or none joined within `rho`)
  std::size_t number_of_separation_visits = 0; ///< nodes settled by the graph searches of the close pairs (their cost)
  double coverage_radius = 0;         ///< largest graph distance from an input point to the nearest sample (+inf if one is unreached)
  double coverage_radius_of_reached_points = 0; ///< the same over the reached input points only
  std::size_t farthest_point = 0;     ///< index of an input point at `coverage_radius` (an unreached one first)
  double max_neighbor_distance = 0;   ///< largest graph distance between two neighbouring samples
  double min_neighbor_distance = 0;   ///< smallest one (+inf without pairs): a graph estimate of the separation
  bool separation_proven = false;     ///< min_separation >= rho - tolerance: the Euclidean lower bound alone proves separation
  bool separation_ok = false;         ///< (a) separation_proven, or every close pair at least rho - tolerance apart along the graph (evidence, not proof)
  bool coverage_ok = false;           ///< no unreached point and coverage_radius <= rho + coverage_tolerance
  bool neighbors_ok = false;          ///< (b) max_neighbor_distance <= 2 rho + neighbor_tolerance

  /// \name Local bound
  /// With a bound `rho(p)` per point (`Neighbor_graph_density_checker::operator()()` with local
  /// bounds, `local_density_bound`), the clauses are local and these fields tell them. `rho` and
  /// the three tolerances are then those of the largest local bound, `min_separation`,
  /// `coverage_radius` and `coverage_radius_of_reached_points` stay absolute lengths, and
  /// `min_close_pair_graph_distance`, `max_neighbor_distance` and `min_neighbor_distance` are NaN
  /// (the ratios below replace them).
  /// @{
  bool local = false;                 ///< the clauses were checked against a local bound
  double local_rho_scale = 1;         ///< the factor the caller's local bound was multiplied by (`intrinsic_simplify_point_set()`: the largest ratio distance / rho(p) left, as `rho` is the farthest distance left)
  double min_local_rho = 0;           ///< the smallest local bound of an input point (as checked: times `local_rho_scale`)
  double max_local_rho = 0;           ///< the largest
  double min_separation_ratio = 0;    ///< smallest over pairs of samples of their Euclidean distance over the smaller of their bounds (exact when below 2, else +inf)
  double min_close_pair_graph_ratio = 0; ///< smallest over the close pairs (Euclidean ratio below 1 - 0.02) of their graph distance over the smaller bound (+inf when there is none, or none joined within the bound of the sample searched from)
  double coverage_ratio = 0;          ///< largest over input points of the graph distance to the nearest sample over the point's bound (+inf if one is unreached)
  std::size_t number_of_uncovered_points = 0; ///< reached input points farther than their bound `rho(p)` plus its coverage tolerance
  double max_neighbor_allowance_ratio = 0; ///< largest over neighbouring samples of the smallest over their shared edges `(i, j)` of `d(i) + |ij| + d(j)` over its allowance `rho(i) + rho(j)` plus the neighbour tolerance at their mean: at most 1 where the clause holds
  /// @}

  /// \name Weights
  /// With a weight per input point (`Neighbor_graph_density_checker::set_point_weights()`,
  /// `point_weights`, `curvature_sensitivity`), `rho`, the tolerances and every graph distance are
  /// weighted lengths (an edge `(i, j)` costs `|ij| (w_i + w_j) / 2`); `min_separation` and
  /// `mean_edge_length` stay Euclidean, and `number_of_close_pairs` counts the pairs whose
  /// weighted lower bound (below) is under `rho - tolerance`.
  /// @{
  bool weighted = false;              ///< the clauses were checked in the weighted metric
  double min_weight = 0;              ///< the smallest weight of an input point
  double max_weight = 0;              ///< the largest (the tolerances' edge term is `mean_edge_length` times it)
  double weight_margin = 0;           ///< how far from a path's points their weights' input points may lie (Euclidean)
  double min_separation_lower_bound = 0; ///< smallest over the pairs of samples closer than `(rho - tolerance) / min_weight` of `|ab|` times the smallest weight within `|ab| + weight_margin` of either end (+inf without such pairs): a proven lower bound of their weighted distance
  /// @}

  bool ok() const { return separation_ok && coverage_ok && neighbors_ok; }
  /// The clauses that failed, empty when `ok()`.
  std::string failed_clauses() const
  {
    std::string s;
    if (!separation_ok) s += "separation ";
    if (!coverage_ok) s += "coverage ";
    if (!neighbors_ok) s += "neighbours ";
    if (!s.empty()) s.pop_back();
    return s;
  }
  /// The report as a JSON object, every field and `ok`.
  std::string to_json() const
  {
    std::ostringstream o;
    o.precision(9);
    auto num = [&](const char* name, double v) {
      o << ", \"" << name << "\": ";
      if (std::isfinite(v)) o << v; else o << "null";
    };
    auto count = [&](const char* name, std::size_t v) { o << ", \"" << name << "\": " << v; };
    auto flag = [&](const char* name, bool v) { o << ", \"" << name << "\": " << (v ? "true" : "false"); };
    o << "{\"rho\": ";
    if (std::isfinite(rho)) o << rho; else o << "null";
    num("tolerance", tolerance);
    num("coverage_tolerance", coverage_tolerance);
    num("neighbor_tolerance", neighbor_tolerance);
    count("k", k);
    num("mean_edge_length", mean_edge_length);
    num("neighbor_edge_limit", neighbor_edge_limit);
    count("number_of_input_points", number_of_input_points);
    count("number_of_samples", number_of_samples);
    count("number_of_neighbor_pairs", number_of_neighbor_pairs);
    count("number_of_unreached_points", number_of_unreached_points);
    num("min_separation", min_separation);
    count("number_of_close_pairs", number_of_close_pairs);
    num("min_close_pair_graph_distance", min_close_pair_graph_distance);
    count("number_of_separation_visits", number_of_separation_visits);
    num("coverage_radius", coverage_radius);
    num("coverage_radius_of_reached_points", coverage_radius_of_reached_points);
    count("farthest_point", farthest_point);
    num("max_neighbor_distance", max_neighbor_distance);
    num("min_neighbor_distance", min_neighbor_distance);
    flag("separation_proven", separation_proven);
    flag("separation_ok", separation_ok);
    flag("coverage_ok", coverage_ok);
    flag("neighbors_ok", neighbors_ok);
    flag("ok", ok());
    if (local) { // only then: the report of a constant bound reads as before
      flag("local", local);
      num("local_rho_scale", local_rho_scale);
      num("min_local_rho", min_local_rho);
      num("max_local_rho", max_local_rho);
      num("min_separation_ratio", min_separation_ratio);
      num("min_close_pair_graph_ratio", min_close_pair_graph_ratio);
      num("coverage_ratio", coverage_ratio);
      count("number_of_uncovered_points", number_of_uncovered_points);
      num("max_neighbor_allowance_ratio", max_neighbor_allowance_ratio);
    }
    if (weighted) { // likewise
      flag("weighted", weighted);
      num("min_weight", min_weight);
      num("max_weight", max_weight);
      num("weight_margin", weight_margin);
      num("min_separation_lower_bound", min_separation_lower_bound);
    }
    o << "}";
    return o.str();
  }
};

/*!
\ingroup PkgIntrinsicSimplificationRef

The absolute tolerances of the three clauses of a density check (see `Density_report`).
*/
struct Density_tolerances
{
  double separation = 0; ///< separation holds when `min_separation >= rho - separation`, or when every pair closer than that in Euclidean distance is at least that far apart along the graph
  double coverage = 0;   ///< coverage holds when `coverage_radius <= rho + coverage`
  double neighbor = 0;   ///< the neighbour clause holds when `max_neighbor_distance <= 2 rho + neighbor`
};

namespace internal {

/*
A value per key, +inf until set, in an open-addressing table (linear probing, multiplicative
hashing, at most half full) that `clear()` empties in time proportional to what it holds, keeping
its memory: the tentative distances of a bounded search, or the smallest estimate per pair of
samples. The key with all bits set marks an empty slot and is never used.
*/
template <class Key>
class Distance_per_key
{
public:
  /// The entry of `key` (+inf when new); valid until the next call.
  double& operator[](Key key)
  {
    if (2 * (used_.size() + 1) > keys_.size()) grow();
    for (std::size_t i = slot(key);; i = (i + 1) & (keys_.size() - 1)) {
      if (keys_[i] == key) return values_[i];
      if (keys_[i] == empty) {
        keys_[i] = key;
        values_[i] = std::numeric_limits<double>::infinity();
        used_.push_back(std::uint32_t(i));
        return values_[i];
      }
    }
  }
  /// Keeps the smaller of `value` and the entry of `key`.
  void offer(Key key, double value)
  {
    double& v = (*this)[key];
    if (value < v) v = value;
  }
  template <class Function>
  void for_each(const Function& f) const
  {
    for (std::uint32_t i : used_) f(keys_[i], values_[i]);
  }
  void clear()
  {
    for (std::uint32_t i : used_) keys_[i] = empty;
    used_.clear();
  }

private:
  static constexpr Key empty = ~Key(0);
  std::size_t slot(Key key) const { return std::size_t((std::uint64_t(key) * 0x9E3779B97F4A7C15ull) >> shift_); }
  void grow()
  {
    std::vector<Key> keys;
    std::vector<double> values;
    std::vector<std::uint32_t> used;
    keys.swap(keys_);
    values.swap(values_);
    used.swap(used_);
    const std::size_t capacity = keys.empty() ? 64 : 2 * keys.size();
    shift_ = 64;
    for (std::size_t c = capacity; c > 1; c >>= 1) --shift_;
    keys_.assign(capacity, empty);
    values_.resize(capacity);
    used_.reserve(capacity / 2);
    for (std::uint32_t i : used) (*this)[keys[i]] = values[i];
  }
  std::vector<Key> keys_;
  std::vector<double> values_;
  std::vector<std::uint32_t> used_; // the occupied slots
  int shift_ = 64;
};

} // namespace internal

/*!
\ingroup PkgIntrinsicSimplificationRef

\brief Checks the density guarantee of a sampling (paper section 3.4) in metrics that share
nothing with the offset band or its solver: Euclidean distances, and shortest paths in the
symmetric k-nearest-neighbour graph of the input points.

<b>Graph.</b> The distinct finite input positions are the nodes; each is joined to its `k`
nearest others, and the union of these edges with their Euclidean lengths is the graph
(compressed rows: 32-bit indices, float lengths). A sample, an input point or any position near
the surface, is joined to its `k` nearest nodes (length 0 to a node at its position); one
multi-source shortest-path propagation gives every node its graph distance `d` to the nearest
sample and its cell (that sample; the smaller index at a tie). The graph distance bounds the
geodesic one from above, up to chord against arc (measured below it by under 0.001 l on a unit
sphere, `l` the mean edge length), overestimating it by the stretch of graph paths; where two
sheets of the surface come closer than the edges (about 2 l), edges cross between them and it
falls below.

<b>Clauses.</b>
- separation: the smallest Euclidean distance between two samples (a lower bound of every
  surface distance: a pass is a proof, `separation_proven`) is at least `rho - tol_s`; failing
  that, the pairs closer than `rho - tol_s` in Euclidean distance (`number_of_close_pairs`:
  samples on two sides of a thin part, or on a part curved at the scale of rho) are measured
  along the graph, and the clause holds when each is at least `rho - tol_s` apart there
  (`min_close_pair_graph_distance`). A graph path is longer than the geodesic but for chord
  against arc along its edges, so a failure along the graph is strong evidence of a real
  violation (short of sheets closer than about 2 l, which edges join); it is longer by the
  stretch, though, so a pass is evidence, not proof: with the pair stretch of the table below
  (`1.05 e + 2.3 l` at k = 12) a pair as close as `(0.98 rho - 2.3 l) / 1.05` on the surface
  may pass (0.82 rho at `rho = 20 l`, 0.50 rho at `rho = 5 l`; 0.96 rho at the mean stretch,
  1.02). A sample 0.51 rho from another on a plane (rho = 17 l) measured 0.53 rho along the
  graph, one 0.43 rho from another on a sphere (rho = 5.5 l) 0.49 rho;
- coverage: no input point is unreached (points of a component without a sample are counted
  and fail), and the largest `d` is at most `rho + tol_c`;
- neighbours: samples whose cells share an edge `(i, j)` no longer than `3 l` (or a sample's own
  edge into the other's cell) are neighbours, at distance the smallest `d(i) + |ij| + d(j)`, at
  most `2 rho + tol_n`. Longer edges are gaps of the data (outliers, holes, scan-line gaps; none
  in a uniformly random sampling, whose longest edge measured 2.9 l): no sampling of the data
  covers their middle.

<b>Default tolerances</b> (`default_tolerances()`):
- `tol_s = 0.02 rho`: chord against arc at the output scale (an arc of length `rho` on a circle
  of radius `R` has a chord shorter by `rho^2 / 24R^2`: 2 % at `rho = 0.69 R`), far above the
  float rounding of a sampler's times (1e-6). Exact great-circle farthest point samplings of a
  unit sphere: closest chord 0.9899 rho with 20 samples (rho = 0.63), 0.9990 with 50, 1.0003
  with 1000. Along the graph the same: no allowance for stretch is needed, which only lengthens
  graph paths, and what shortens them below the geodesic (chord against arc along edges, under
  0.001 l on a unit sphere; float sums) is far below 0.02 rho; graph distances being never
  below Euclidean ones, every pair the Euclidean bound passes passes along the graph at the
  same tolerance, and a boundary means the same in both metrics. The coverage's `a rho + b l`
  added there would let that much more pass undetected.
- `tol_c = a rho + b l`, `tol_n = 2 a rho + b_n l`, from the stretch measured on uniformly random
  samplings of a unit square and a unit sphere (20k, 200k, 1M points; graph against exact
  distance from 20 sources, 6 at 1M, to every point; and exact farthest point samplings of
  20-20000 points of the 50k and 200k ones):

  | k  | stretch of pairs > 30 l: mean, largest | `b` covering every pair, at `a` | sampling: largest `(cov - rho)/l`, `(nb - 2 rho)/l` | `a`, `b`, `b_n` |
  | -- | -- | -- | -- | -- |
  | 8  | 1.042-1.052, 1.19 | 6.4, 0.08 | 4.3 (5 % of rho), 3.6 | 0.08, 4, 8 |
  | 12 | 1.021-1.025, 1.10 | 2.3, 0.05 | 1.5 (3 % of rho), 3.1 | 0.05, 2, 4 |
  | 16 | 1.013-1.016, 1.07 | 2.0, 0.05 | 0.9 (2 % of rho), 1.9 | 0.05, 1.5, 3 |
  | 24 | 1.006-1.008, 1.03 | 0.6, 0.03 | 0.4 (1 % of rho), 2.0 | 0.03, 0.75, 2.5 |

  Below k = 8: `0.1, 10, 20` (k = 6 leaves points of a 1M random sampling unreached). The
  default k = 12 costs half of k = 24 in memory and time, for a tolerance larger by about
  0.02 rho + 1 l. The tolerance is what goes undetected: at `rho = 5 l` (about an 80-fold
  reduction) a coverage radius up to 1.45 rho passes. Scans with scan lines stretch more: on
  CGAL's building scan the coverage radius at k = 12 is 1.33 times the k = 48 one (1.05 at
  k = 24), on the radar scan 1.43 (1.10).

<b>Costs</b> at 1M points (random on a unit sphere or on CGAL's armadillo, k = 12, 2 cores with
`CGAL::Parallel_tag`; one core): construction 1.1-1.3 s (1.9-2.1 s), 139-142 bytes per point
kept, 148 at the peak; a check of 10k samples 0.3-0.4 s (0.4-0.5 s) and 20 bytes per point more
at its peak, of 100k samples 0.7 s and 53 bytes. At 4M points: 4.8 s, and 1.3 s for 40k
samples, the same bytes per point.

The separation along the graph searches from the samples that have a Euclidean-close partner
only (their pairs counted by one query each in the samples' kd-tree, which opens no cell wholly
inside or outside the ball): Dijkstra from the sample's attachments (from its node, for an input
point), which settles only nodes nearer than `rho` along the graph, hence within Euclidean
distance `rho` of the sample (no path is shorter than the straight line), and stops at the
nearest close partner met; in parallel over the samples with `CGAL::Parallel_tag`, each thread
reusing its heap and its hash table of the nodes reached. Worst case: `c B` nodes settled, `c`
the close samples and `B` the most nodes within Euclidean distance `rho` of a sample, each
settling a row of the graph (`k` edges and the reverse ones) and a heap operation. On a
uniformly dense surface sampled with separation and coverage `rho`, a ball of radius `rho`
holds 1.2 to 3.6 times `N / n` nodes per sheet it meets (`N` nodes, `n` samples; the thinnest
covering and the densest packing of the plane): at most about `3.6 c N / n` per sheet (measured
2 N on a folded sheet, 40k points, 60 samples, 59 of them close to another across the fold). With
every pair close (an infinite `rho` and a finite tolerance) each search stops at the nearest
other sample along the graph instead: 2.6 nodes settled per node there. On the armadillo,
1M -> 10k: 8 close pairs, 2759 nodes settled in 0.5 ms (3.7 ms on a first call, which sets up
the threads' buffers), against 0.25 s for the whole check.

<b>Local bound</b> (`operator()(samples, point_rho, sample_rho)`): a bound `rho(p)` per input
point and one per sample (for a sampling of the points, the bound of its point), as a
farthest point sampling by ratio `distance / rho(p)` guarantees it (user manual, "Local density
bound"): the Euclidean or graph distance of two samples is at least `(1 - 0.02) min(rho(a),
rho(b))` (the pairs closer than that in Euclidean distance, found by a search within `2 rho(a)`
of each sample `a`, are measured along the graph from each, within its own bound); every input
point `p` is within `rho(p) + tol_c(rho(p))` of a sample along the graph; two neighbouring
samples whose cells share the edge `(i, j)` are at most `rho(i) + rho(j) + tol_n((rho(i) +
rho(j)) / 2)` apart along it (a node's bound is the smallest of its points', a sample's own edge
into another cell uses the sample's bound). The tolerances are the default ones at each local
bound. With a constant bound every clause is the constant one, and the verdicts the same.

<b>Weighted mode</b> (`set_point_weights()`: a weight `w > 0` per input point, a node taking
the smallest of its points', for a sampling whose distances are integrals of `w`, each position
weighing as its nearest input point). An edge `(i, j)` costs `|ij|` times the mean of the weights
at 1/8, 3/8, 5/8 and 7/8 of it, each the weight of the nearest node among `i`, `j` and the nearer
end's `k` nearest nodes (the candidates' common weight when they share one); a sample's
attachments likewise, among its own nearest nodes. With weights smooth at the edges' scale this
is the mean weight of the ends; where they change from point to point, the ends' mean let graph
paths hop through light points across heavier cells (the closest pair of a curvature-sensitive
sampling measured 0.77 rho along the graph with it, 0.88 rho with this rule; user manual,
"Weights").
Separation: a path from `a` to `b` has Euclidean length at least `e = |ab|` inside the ball
`B(a, e)`, each of its points weighing as an input point within the margin of it, so its weighted
length is at least `e` times the smallest weight within `e + margin` of `a` (of `b`: the larger
bound is kept, `min_separation_lower_bound`); the pairs closer than `(rho - tol_s) / min_weight`
get this bound (their partners by one k-nearest query per sample, k doubled until beyond, then the
nodes within the farthest partner's `e + margin` by distance), and those it leaves below `rho -
tol_s` are measured along the weighted graph, as close pairs are. The default margin is the gap
limit `3 l` (an input point farther than that from a surface point leaves a gap no sampling
covers); `intrinsic_simplify_point_set()` gives the band's: its largest ball radius plus
`sqrt(3)` grid spacings plus the farthest a hole's point lies from the input point whose weight it
has. Tolerances: `tol_s = 0.02 rho` (relative, as chord against arc), the edge terms of `tol_c`
and `tol_n` times the largest weight (`edge_scale()`: an edge costs up to `w_max` times its
length); measured excess on a plane of weights 1 and 2 (rho = 9.8 l): coverage 0.43 w_max l,
neighbours 1.54 w_max l, within the unweighted 1.5 l and 3.1 l. Weights all one give the
unweighted values bit for bit. Weighted costs are floats: lengths times weights must stay below
about 1e38 (`intrinsic_simplify_point_set()` scales the points to a unit box). No local bound in
this mode. Cost of `set_point_weights()`: one pass over the edges, four nearest-of-14 queries
each (none where the candidates share one weight), 8 bytes per edge more; on 1M random points of
a unit sphere (one core of a 2-core machine at load 4.5, construction 6.1-6.7 s there) 1.4 s with
weights 1 and 2 by hemisphere and 9.6 s with weights random from point to point; a check of 10k
samples 2.5-3.0 s weighted against 1.6-2.1 s unweighted (more pairs left to the graph).

<b>Bad input</b>: without samples coverage fails (every point unreached, `coverage_radius`
infinite) and the other clauses pass; one sample passes separation (`min_separation` infinite);
a NaN or negative `rho` fails all three; a sample with a non-finite coordinate is not attached
and fails separation (`min_separation` NaN); input points with a non-finite coordinate are not
in the graph and count as unreached; without input points close pairs are not measured
(`min_close_pair_graph_distance` NaN) and separation rests on the Euclidean bound.

\cgalModels `DensityGuaranteeChecker`

\tparam Kernel a CGAL kernel, whose `Point_3` is the type of the samples
*/
template <class Kernel>
class Neighbor_graph_density_checker
{
public:
  typedef typename Kernel::Point_3 Point_3;

  /// The default number of neighbours per input point.
  static constexpr unsigned int default_k = 12;

  /*!
  Builds the graph of the points of `points` (`get(point_map, item)` for each item), each joined
  to its `k` nearest others; on all cores with `CGAL::Parallel_tag`, which the checks then use too.
  \pre fewer than 2^32 distinct points, `k >= 1`, `k * points <  2^32`
  */
  template <class PointRange, class PointMap, class ConcurrencyTag = CGAL::Sequential_tag,
            class = std::enable_if_t<!std::is_arithmetic<PointMap>::value &&
                                     !std::is_convertible<PointMap, CGAL::Sequential_tag>::value &&
                                     !std::is_convertible<PointMap, CGAL::Parallel_tag>::value> >
  Neighbor_graph_density_checker(const PointRange& points, PointMap point_map, unsigned int k = default_k,
                                 ConcurrencyTag = ConcurrencyTag())
  {
    build<ConcurrencyTag>(points, point_map, k);
  }

  /// The same on a vector of points.
  template <class ConcurrencyTag = CGAL::Sequential_tag>
  explicit Neighbor_graph_density_checker(const std::vector<Point_3>& points, unsigned int k = default_k,
                                          ConcurrencyTag = ConcurrencyTag())
  {
    build<ConcurrencyTag>(points, CGAL::Identity_property_map<Point_3>(), k);
  }

  /// Movable, not copyable (the graph takes about 140 bytes per point).
  Neighbor_graph_density_checker(const Neighbor_graph_density_checker&) = delete;
  Neighbor_graph_density_checker& operator=(const Neighbor_graph_density_checker&) = delete;
  Neighbor_graph_density_checker(Neighbor_graph_density_checker&&) = default;
  Neighbor_graph_density_checker& operator=(Neighbor_graph_density_checker&&) = default;

  unsigned int k() const { return k_; }
  std::size_t number_of_input_points() const { return node_of_point_.size(); }
  /// The distinct finite input positions.
  std::size_t number_of_nodes() const { return nodes_.size(); }
  /// The edges of the graph, each counted once.
  std::size_t number_of_edges() const { return number_of_edges_; }
  double mean_edge_length() const { return mean_edge_length_; }
  /// The connected components of the graph (a component without a sample is unreached).
  std::size_t number_of_components() const { return number_of_components_; }

  /// The default tolerances for `rho` at this `k` (see the class documentation).
  Density_tolerances default_tolerances(double rho) const
  {
    const Stretch_bound b = stretch_bound(k_);
    Density_tolerances t;
    t.separation = separation_relative_tolerance * rho;
    t.coverage = b.relative * rho + b.coverage_edges * edge_scale();
    t.neighbor = 2 * b.relative * rho + b.neighbor_edges * edge_scale();
    return t;
  }

  /*!
  The weighted mode (see the class documentation): `weights[i]` is the weight of input point `i`
  (input order), a node taking the smallest of its points'; every check from now on measures
  graph paths with the edge `(i, j)` costing `|ij| (w_i + w_j) / 2`, and separation with the
  weights within `|ab| + margin` of a sample `a` (default: `neighbor_edge_limit()`; give how far
  from a point of a path the input point whose weight it has may lie). Empty `weights` return to
  the unweighted checks.
  \throws std::invalid_argument if there is not one weight per input point, a weight is not in
  [1e-30, 1e30] (weighted lengths are floats), or the margin is negative or not finite
  */
  void set_point_weights(const std::vector<double>& weights, std::optional<double> margin = std::nullopt)
  {
    if (weights.empty()) {
      weighted_ = false;
      Uninit_vector<float>().swap(node_weight_);
      Uninit_vector<float>().swap(knn_cost_);
      Uninit_vector<float>().swap(extra_cost_);
      min_weight_ = max_weight_ = 1;
      weight_margin_ = mean_edge_cost_ = 0;
      return;
    }
    if (weights.size() != number_of_input_points())
      throw std::invalid_argument("Neighbor_graph_density_checker::set_point_weights(): " + std::to_string(weights.size()) +
                                  " weights for " + std::to_string(number_of_input_points()) +
                                  " input points; give one per point (input order).");
    if (margin && !(*margin >= 0 && std::isfinite(*margin))) {
      std::ostringstream o;
      o << "Neighbor_graph_density_checker::set_point_weights(): the margin is " << *margin
        << "; it must be a finite length >= 0.";
      throw std::invalid_argument(o.str());
    }
    set_node_weights(weights);
    weighted_ = true;
    set_edge_costs();
    weight_margin_ = margin ? *margin : neighbor_edge_limit();
    // The mean edge cost, over the edges of the mean edge length and in its order (the same value
    // with weights all one): the width of the propagation's buckets.
    mean_edge_cost_ = mean_over_kept_edges(knn_cost_, extra_cost_);
  }

  /// Whether the checks are weighted (`set_point_weights()`).
  bool weighted() const { return weighted_; }
  /// The smallest and largest weight of an input point in the graph (1 unweighted).
  double min_weight() const { return min_weight_; }
  double max_weight() const { return max_weight_; }
  /// The separation's margin (0 unweighted).
  double weight_margin() const { return weight_margin_; }
  /// The length of the tolerances' edge terms: the mean edge length, times the largest weight when weighted.
  double edge_scale() const { return weighted_ ? mean_edge_length_ * max_weight_ : mean_edge_length_; }

  /// Shared edges longer than this (`gap_edges` mean edge lengths) are gaps of the data: they do not make neighbours.
  double neighbor_edge_limit() const { return gap_edges * mean_edge_length_; }

  /// Checks `samples` against `rho` with the default tolerances.
  Density_report operator()(const std::vector<Point_3>& samples, double rho) const
  {
    return (*this)(samples, rho, default_tolerances(rho));
  }

  /// Checks `samples` against `rho` with the tolerances `tol`.
  Density_report operator()(const std::vector<Point_3>& samples, double rho, const Density_tolerances& tol) const
  {
    Density_report r = report_header(rho, tol, samples.size());

    const std::vector<Sample> s = to_samples(samples);
    const double threshold = rho - tol.separation; // what separation must reach, in any metric
    const Euclidean_separation euclidean =
        weighted_ ? weighted_euclidean_separation(s, threshold) : euclidean_separation(s, threshold);
    r.min_separation = euclidean.min;
    r.number_of_close_pairs = euclidean.pairs;
    if (weighted_) {
      r.weighted = true;
      r.min_weight = min_weight_;
      r.max_weight = max_weight_;
      r.weight_margin = weight_margin_;
      r.min_separation_lower_bound = euclidean.lower_bound;
    }

    Attachments att;
    const States state = propagate(s, att);

    // Coverage, over the nodes, then the input points (unreached ones, non-finite ones).
    const double inf = std::numeric_limits<double>::infinity();
    double reached_max = 0;
    std::size_t farthest_node = none;
    for (std::size_t t = 0; t < nodes_.size(); ++t) {
      const double dt = distance(state, t);
      if (dt != inf && (farthest_node == none || dt > reached_max)) {
        reached_max = dt;
        farthest_node = t;
      }
    }
    std::size_t unreached = 0, first_unreached = none, farthest = 0;
    for (std::size_t i = 0; i < node_of_point_.size(); ++i) {
      const std::uint32_t t = node_of_point_[i];
      if (t == none || distance(state, t) == inf) {
        if (unreached++ == 0) first_unreached = i;
      } else if (t == farthest_node && farthest_node != none) {
        farthest = i;
        farthest_node = none; // the first one
      }
    }
    r.number_of_unreached_points = unreached;
    r.coverage_radius_of_reached_points = reached_max;
    r.coverage_radius = unreached > 0 ? inf : reached_max;
    r.farthest_point = unreached > 0 ? first_unreached : farthest;

    neighbor_pairs(s, state, att, r);
    graph_separation(s, att, euclidean.close, threshold, rho, r, nullptr, weighted_ ? &euclidean.close_pairs : nullptr);

    const bool valid_rho = rho >= 0; // false for NaN
    const bool fewer_than_two = samples.size() < 2 && !std::isnan(r.min_separation);
    r.separation_proven = valid_rho && (fewer_than_two || (weighted_ ? r.min_separation_lower_bound : r.min_separation) >= threshold);
    r.separation_ok = r.separation_proven || (valid_rho && !std::isnan(r.min_separation) &&
                                              r.min_close_pair_graph_distance >= threshold);
    r.coverage_ok = valid_rho && unreached == 0 && r.coverage_radius <= rho + tol.coverage;
    r.neighbors_ok = valid_rho && r.max_neighbor_distance <= 2 * rho + tol.neighbor;
    return r;
  }

  /*!
  Checks `samples` against a local bound (see the class documentation): `point_rho[i]` for input
  point `i` (input order), `sample_rho[j]` for sample `j`, with the default tolerances at each.
  A NaN or negative bound fails all three clauses.
  \throws std::invalid_argument if the sizes do not match the input points and the samples
  */
  Density_report operator()(const std::vector<Point_3>& samples, const std::vector<double>& point_rho,
                            const std::vector<double>& sample_rho) const
  {
    if (point_rho.size() != number_of_input_points() || sample_rho.size() != samples.size())
      throw std::invalid_argument("Neighbor_graph_density_checker: " + std::to_string(point_rho.size()) +
                                  " point bounds and " + std::to_string(sample_rho.size()) + " sample bounds for " +
                                  std::to_string(number_of_input_points()) + " input points and " +
                                  std::to_string(samples.size()) + " samples; give one per point and per sample.");
    if (weighted_)
      throw std::invalid_argument("Neighbor_graph_density_checker: a local bound with point weights is not supported; "
                                  "check against a constant rho, or call set_point_weights({}) first.");
    double min_rho = 0, max_rho = 0;
    const bool valid_rho = local_rho_range(point_rho, sample_rho, min_rho, max_rho);
    Density_report r = report_header(max_rho, default_tolerances(max_rho), samples.size());
    r.local = true;
    r.min_local_rho = min_rho;
    r.max_local_rho = max_rho;

    const std::vector<Sample> s = to_samples(samples);
    const Euclidean_separation euclidean = local_euclidean_separation(s, sample_rho, r.min_separation_ratio);
    r.min_separation = euclidean.min;
    r.number_of_close_pairs = euclidean.pairs;

    Attachments att;
    const States state = propagate(s, att);
    local_coverage(state, point_rho, r);
    local_neighbors(s, state, att, point_rho, sample_rho, r);
    graph_separation(s, att, euclidean.close, 0, 0, r, &sample_rho);
    r.min_close_pair_graph_ratio = r.min_close_pair_graph_distance;
    r.min_close_pair_graph_distance = std::numeric_limits<double>::quiet_NaN();

    const double threshold = 1 - separation_relative_tolerance;
    const bool fewer_than_two = samples.size() < 2 && !std::isnan(r.min_separation);
    r.separation_proven = valid_rho && (fewer_than_two || r.min_separation_ratio >= threshold);
    r.separation_ok = r.separation_proven || (valid_rho && !std::isnan(r.min_separation) &&
                                              r.min_close_pair_graph_ratio >= threshold);
    r.coverage_ok = valid_rho && r.number_of_unreached_points == 0 && r.number_of_uncovered_points == 0;
    r.neighbors_ok = valid_rho && r.max_neighbor_allowance_ratio <= 1;
    return r;
  }

  /*!
  The graph distance from every input point (in input order) to the nearest of `samples`,
  infinite where no sample reaches it: what the coverage clause reads.
  */
  std::vector<double> distances(const std::vector<Point_3>& samples) const
  {
    const std::vector<Sample> s = to_samples(samples);
    Attachments att;
    const States state = propagate(s, att);
    std::vector<double> out(node_of_point_.size(), std::numeric_limits<double>::infinity());
    for (std::size_t i = 0; i < out.size(); ++i)
      if (node_of_point_[i] != none) out[i] = distance(state, node_of_point_[i]);
    return out;
  }

  /// The default separation tolerance, relative to `rho`.
  static constexpr double separation_relative_tolerance = 0.02;
  /// The longest edge, in mean edge lengths, that makes two cells neighbours.
  static constexpr double gap_edges = 3;

  /// The measured excess of graph distances over geodesic ones, `relative * e + edges * l`, at `k`.
  struct Stretch_bound
  {
    double relative, coverage_edges, neighbor_edges;
  };
  static Stretch_bound stretch_bound(unsigned int k)
  {
    if (k >= 24) return Stretch_bound{0.03, 0.75, 2.5};
    if (k >= 16) return Stretch_bound{0.05, 1.5, 3};
    if (k >= 12) return Stretch_bound{0.05, 2, 4};
    if (k >= 8) return Stretch_bound{0.08, 4, 8};
    return Stretch_bound{0.1, 10, 20};
  }

private:
  template <class T> using Large_vector = std::vector<T>;
  template <class T> using Uninit_vector = std::vector<T, internal::Default_init_allocator<T> >;
  typedef internal::Implicit_kd_tree_3 Tree;
  typedef Tree::Point Point;
  static constexpr std::uint32_t none = Tree::none;

  struct Entry // a position and an index, what a tree build moves
  {
    Point p;
    std::uint32_t i;
  };
  struct Sample
  {
    Point p;
    bool finite;
  };

  // Each graph node's weight, the smallest of its points' (a node holds the points of one
  // position), and the range of the weights over the points in the graph; refuses a weight out of
  // range, naming its point.
  void set_node_weights(const std::vector<double>& weights)
  {
    Uninit_vector<float> w(nodes_.size(), std::numeric_limits<float>::infinity());
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (std::size_t i = 0; i < weights.size(); ++i) {
      const double x = weights[i];
      if (!(x >= 1e-30 && x <= 1e30)) {
        std::ostringstream o;
        o << "Neighbor_graph_density_checker::set_point_weights(): the weight of point " << i << " is " << x
          << "; weights must be finite, from 1e-30 to 1e30: give that point such a weight, or scale all the weights.";
        throw std::invalid_argument(o.str());
      }
      if (node_of_point_[i] == none) continue; // not in the graph
      lo = (std::min)(lo, x);
      hi = (std::max)(hi, x);
      float& wt = w[node_of_point_[i]];
      wt = (std::min)(wt, float(x));
    }
    node_weight_.swap(w);
    min_weight_ = nodes_.empty() ? 1 : lo;
    max_weight_ = nodes_.empty() ? 1 : hi;
  }

  // Every edge's cost, from both ends' rows (an edge has the same cost in both).
  void set_edge_costs()
  {
    knn_cost_.resize(knn_length_.size());
    extra_cost_.resize(extra_length_.size());
    for_each(nodes_.size(), [&](std::size_t t) {
      const auto edge = [&](std::uint32_t j, float len) {
        const std::uint32_t a = (std::min)(std::uint32_t(t), j), b = (std::max)(std::uint32_t(t), j); // one order
        // Each half's candidates: both ends and the nearer end's k nearest nodes.
        const auto near = [&](std::uint32_t end) {
          return [&, end](const auto& f) {
            f(a);
            f(b);
            for (std::size_t e = std::size_t(end) * kk_; e < std::size_t(end + 1) * kk_; ++e) f(knn_[e]);
          };
        };
        return segment_cost(nodes_[a], nodes_[b], len, near(a), near(b));
      };
      for (std::size_t e = t * kk_; e < (t + 1) * kk_; ++e) knn_cost_[e] = edge(knn_[e], knn_length_[e]);
      for (std::uint32_t e = extra_first_[t]; e < extra_first_[t + 1]; ++e) extra_cost_[e] = edge(extra_[e], extra_length_[e]);
    });
  }

  // The mean of a per-edge value over the edges no longer than outlier_edge_limit_, in storage
  // order (k-NN rows, then reverse edges): one loop, so that the mean edge cost keeps the mean edge
  // length's edges and order.
  double mean_over_kept_edges(const Uninit_vector<float>& knn_values, const Uninit_vector<float>& extra_values) const
  {
    double sum = 0;
    std::size_t kept = 0;
    const auto add = [&](const Uninit_vector<float>& lengths, const Uninit_vector<float>& values) {
      for (std::size_t e = 0; e < lengths.size(); ++e)
        if (lengths[e] <= outlier_edge_limit_) {
          sum += values[e];
          ++kept;
        }
    };
    add(knn_length_, knn_values);
    add(extra_length_, extra_values);
    return kept > 0 ? sum / double(kept) : 0;
  }

  // Per sample, its k nearest nodes and the distances to them (none past the last).
  struct Attachments
  {
    std::vector<std::uint32_t> node;
    std::vector<float> length;
  };

  template <class F>
  void for_each(std::size_t n, const F& f) const
  {
#ifdef CGAL_LINKED_WITH_TBB
    if (parallel_) {
      internal::for_each_index<CGAL::Parallel_tag>(n, f);
      return;
    }
#endif
    internal::for_each_index<CGAL::Sequential_tag>(n, f);
  }

  static double squared_distance(const Point& a, const Point& b)
  {
    const double dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
    return dx * dx + dy * dy + dz * dz;
  }

  // Where edge lengths (float) keep their precision: coordinates up to 1e30, edges from 1e-30.
  static constexpr double max_coordinate = 1e30, min_edge_length = 1e-30;

  template <class ConcurrencyTag, class PointRange, class PointMap>
  void build(const PointRange& points, PointMap point_map, unsigned int k)
  {
#ifndef CGAL_LINKED_WITH_TBB
    static_assert(!std::is_convertible<ConcurrencyTag, CGAL::Parallel_tag>::value,
                  "Parallel_tag is enabled but TBB is unavailable.");
#endif
    if (k == 0) throw std::invalid_argument("Neighbor_graph_density_checker: k must be at least 1");
    parallel_ = std::is_convertible<ConcurrencyTag, CGAL::Parallel_tag>::value;
    k_ = k;
    build_nodes<ConcurrencyTag>(points, point_map);
    build_nearest(k);
    build_reverse_edges();
    build_components();
    build_mean_edge_length();
    internal::release_free_memory();
  }

  // The distinct positions of the finite points (the others are in no node), in tree order:
  // node t is slot t of the tree (spatially coherent).
  template <class ConcurrencyTag, class PointRange, class PointMap>
  void build_nodes(const PointRange& points, PointMap point_map)
  {
    std::size_t n = 0;
    for (auto it = points.begin(); it != points.end(); ++it) ++n;
    if (n >= std::size_t(none)) throw std::length_error("Neighbor_graph_density_checker: too many points");
    {
      internal::Distinct_positions distinct = internal::distinct_positions<ConcurrencyTag>(
          points, point_map,
          [](const Point& p, std::size_t i) {
            if (!internal::Skip_non_finite()(p, i)) return false;
            if ((std::max)({std::abs(p[0]), std::abs(p[1]), std::abs(p[2])}) > max_coordinate)
              throw Invalid_input("Neighbor_graph_density_checker: point " + std::to_string(i) +
                                  " has a coordinate of magnitude above 1e30, where edge lengths (float) overflow;"
                                  " scale the points and rho first (intrinsic_simplify_point_set() does).");
            return true;
          },
          &tree_);
      node_of_point_ = std::move(distinct.position_of);
      nodes_ = std::move(distinct.position);
    }
  }

  // The k nearest other nodes of every node (fewer when there are fewer nodes).
  void build_nearest(unsigned int k)
  {
    const std::size_t m = nodes_.size();
    kk_ = m == 0 ? 0 : std::size_t((std::min)(std::size_t(k), m - 1));
    if (double(kk_) * double(m) >= double(none)) throw std::length_error("Neighbor_graph_density_checker: k times the number of points must be below 2^32");
    knn_.resize(kk_ * m);
    knn_length_.resize(kk_ * m);
    const std::size_t chunk = 1024;
    if (kk_ > 0)
      for_each((m + chunk - 1) / chunk, [&](std::size_t c) {
        std::vector<double> d2(kk_);
        for (std::size_t t = c * chunk; t < (std::min)(m, (c + 1) * chunk); ++t) {
          std::uint32_t* out = &knn_[t * kk_];
          tree_.nearest_to_slot(nodes_, t, int(kk_), out, d2.data());
          std::sort(out, out + kk_); // rows sorted by index
          float* len = &knn_length_[t * kk_];
          for (std::size_t e = 0; e < kk_; ++e) len[e] = float(std::sqrt(squared_distance(nodes_[t], nodes_[out[e]])));
        }
      });
  }

  // The reverse edges j -> t of the non-mutual ones t -> j, in compressed rows.
  void build_reverse_edges()
  {
    const std::size_t m = nodes_.size();
    auto has = [&](std::size_t j, std::uint32_t t) {
      const std::uint32_t* b = &knn_[j * kk_];
      bool found = false;
      for (std::size_t e = 0; e < kk_; ++e) found |= b[e] == t; // no branch: vectorised
      return found;
    };
    // First pass: which edges are not mutual (a bit each, per node: no two threads share a byte),
    // and how many reverse edges each row receives.
    const std::size_t bytes = (kk_ + 7) / 8;
    std::vector<std::uint8_t> lone(m * bytes, 0);
    std::unique_ptr<std::atomic<std::uint32_t>[]> count(new std::atomic<std::uint32_t>[m + 1]());
    for_each(m, [&](std::size_t t) {
      for (std::size_t e = 0; e < kk_; ++e) {
        const std::uint32_t j = knn_[t * kk_ + e];
        if (!has(j, std::uint32_t(t))) {
          lone[t * bytes + e / 8] = std::uint8_t(lone[t * bytes + e / 8] | (1u << (e % 8)));
          count[j].fetch_add(1, std::memory_order_relaxed);
        }
      }
    });
    extra_first_.resize(m + 1);
    extra_first_[0] = 0;
    for (std::size_t t = 0; t < m; ++t) {
      extra_first_[t + 1] = extra_first_[t] + count[t].load(std::memory_order_relaxed);
      count[t].store(extra_first_[t], std::memory_order_relaxed); // now the row's cursor
    }
    extra_.resize(extra_first_[m]);
    extra_length_.resize(extra_first_[m]);
    for_each(m, [&](std::size_t t) {
      for (std::size_t e = 0; e < kk_; ++e)
        if ((lone[t * bytes + e / 8] >> (e % 8)) & 1u) {
          const std::uint32_t j = knn_[t * kk_ + e];
          extra_[count[j].fetch_add(1, std::memory_order_relaxed)] = std::uint32_t(t);
        }
    });
    std::vector<std::uint8_t>().swap(lone);
    count.reset();
    for_each(m, [&](std::size_t t) { // the same rows whatever the threads' order
      std::sort(extra_.begin() + std::ptrdiff_t(extra_first_[t]), extra_.begin() + std::ptrdiff_t(extra_first_[t + 1]));
      for (std::uint32_t e = extra_first_[t]; e < extra_first_[t + 1]; ++e)
        extra_length_[e] = float(std::sqrt(squared_distance(nodes_[t], nodes_[extra_[e]])));
    });
  }

  // Connected components (union-find over the rows, a root being the smallest node of its set).
  void build_components()
  {
    const std::size_t m = nodes_.size();
    Uninit_vector<std::uint32_t> parent(m);
    for (std::size_t t = 0; t < m; ++t) parent[t] = std::uint32_t(t);
    auto find = [&](std::uint32_t x) {
      while (parent[x] != x) x = parent[x] = parent[parent[x]];
      return x;
    };
    number_of_components_ = m;
    for (std::size_t t = 0; t < m; ++t)
      for (std::size_t e = 0; e < kk_; ++e) {
        const std::uint32_t a = find(std::uint32_t(t)), b = find(knn_[t * kk_ + e]);
        if (a != b) {
          parent[(std::max)(a, b)] = (std::min)(a, b);
          --number_of_components_;
        }
      }
  }

  // Mean edge length (each edge appears in the rows of both its ends), of the edges no longer
  // than internal::outlier_limit() of the nodes' mean neighbour distances: an outlier's edges,
  // as long as its distance to the scan, would inflate the tolerances; too short a mean throws.
  void build_mean_edge_length()
  {
    const std::size_t m = nodes_.size();
    std::vector<double> row_mean(m, 0);
    for (std::size_t t = 0; t < m && kk_ > 0; ++t) {
      for (std::size_t e = t * kk_; e < (t + 1) * kk_; ++e) row_mean[t] += knn_length_[e];
      row_mean[t] /= double(kk_);
    }
    outlier_edge_limit_ = internal::outlier_limit(std::move(row_mean));
    number_of_edges_ = (knn_length_.size() + extra_length_.size()) / 2;
    mean_edge_length_ = mean_over_kept_edges(knn_length_, extra_length_);
    if (m > 1 && !(mean_edge_length_ >= min_edge_length)) {
      std::ostringstream o;
      o << "Neighbor_graph_density_checker: the mean edge length is " << mean_edge_length_
        << ", below 1e-30, where edge lengths (float) underflow; scale the points and rho first"
           " (intrinsic_simplify_point_set() does).";
      throw Invalid_input(o.str());
    }
  }

  std::vector<Sample> to_samples(const std::vector<Point_3>& samples) const
  {
    std::vector<Sample> s(samples.size());
    for (std::size_t i = 0; i < samples.size(); ++i) {
      const Point_3& q = samples[i];
      s[i].p = Point{CGAL::to_double(q.x()), CGAL::to_double(q.y()), CGAL::to_double(q.z())};
      s[i].finite = std::isfinite(s[i].p[0]) && std::isfinite(s[i].p[1]) && std::isfinite(s[i].p[2]);
    }
    return s;
  }

  // What a report says before the samples are measured.
  Density_report report_header(double rho, const Density_tolerances& tol, std::size_t samples) const
  {
    Density_report r;
    r.rho = rho;
    r.tolerance = tol.separation;
    r.coverage_tolerance = tol.coverage;
    r.neighbor_tolerance = tol.neighbor;
    r.k = k_;
    r.mean_edge_length = mean_edge_length_;
    r.neighbor_edge_limit = neighbor_edge_limit();
    r.number_of_input_points = number_of_input_points();
    r.number_of_samples = samples;
    return r;
  }

  // The smallest and largest point bounds (0 and 0 without points); false when a point or sample
  // bound is NaN or negative.
  static bool local_rho_range(const std::vector<double>& point_rho, const std::vector<double>& sample_rho,
                              double& min_rho, double& max_rho)
  {
    const double inf = std::numeric_limits<double>::infinity();
    bool valid_rho = true;
    min_rho = inf;
    max_rho = point_rho.empty() ? 0 : -inf;
    for (double x : point_rho) {
      valid_rho = valid_rho && x >= 0; // false for NaN
      min_rho = (std::min)(min_rho, x);
      max_rho = (std::max)(max_rho, x);
    }
    for (double x : sample_rho) valid_rho = valid_rho && x >= 0;
    return valid_rho;
  }

  // The Euclidean separation of the samples: its minimum, and the pairs closer than `threshold`.
  struct Euclidean_separation
  {
    double min = 0;                   // the smallest distance between two samples (+inf below two, NaN if one is not finite)
    std::vector<std::uint32_t> close; // the samples closer than the threshold to another one, ascending
    std::size_t pairs = 0;            // the pairs closer than the threshold
    double lower_bound = std::numeric_limits<double>::infinity(); // weighted: the smallest bound of a pair within reach
    std::vector<std::uint64_t> close_pairs; // weighted: the pairs the bound does not certify, sorted keys
  };

  // The samples in a tree, for the Euclidean separation: slot t holds sample e[t].i.
  struct Sample_tree
  {
    std::vector<Entry> e;
    Tree tree;
    const Point& operator[](std::size_t t) const { return e[t].p; } // the positions the queries read
  };

  // Builds `st`, unless there is no pair to measure: then false, with `out.min` NaN when a sample
  // is not finite, +inf below two samples.
  bool build_sample_tree(const std::vector<Sample>& s, Sample_tree& st, Euclidean_separation& out) const
  {
    for (const Sample& x : s)
      if (!x.finite) {
        out.min = std::numeric_limits<double>::quiet_NaN();
        return false;
      }
    if (s.size() < 2) {
      out.min = std::numeric_limits<double>::infinity();
      return false;
    }
    st.e.reserve(s.size());
    for (std::size_t i = 0; i < s.size(); ++i) st.e.push_back(Entry{s[i].p, std::uint32_t(i)});
    if (parallel_) {
#ifdef CGAL_LINKED_WITH_TBB
      st.tree.template build<CGAL::Parallel_tag>(st.e);
#endif
    } else
      st.tree.template build<CGAL::Sequential_tag>(st.e);
    return true;
  }

  // The samples nearest to slot t but itself, k doubled from 8 until the k-th is at `reach2`
  // (squared) or farther, or all are found: their slots in `idx`, squared distances in `d2`,
  // ascending; returns how many.
  static int nearest_within(const Sample_tree& st, std::size_t t, double reach2, std::vector<std::uint32_t>& idx,
                            std::vector<double>& d2)
  {
    int found = 0;
    for (std::size_t k = 8;; k *= 2) {
      const int want = int((std::min)({k, st.e.size() - 1, std::size_t((std::numeric_limits<int>::max)())}));
      idx.resize(std::size_t(want));
      d2.resize(std::size_t(want));
      found = st.tree.nearest(st, st.e[t].p, want, idx.data(), d2.data(), std::uint32_t(t));
      if (found < want || std::size_t(want) == st.e.size() - 1 || !(d2[std::size_t(found) - 1] < reach2)) break;
    }
    return found;
  }

  // The close samples (ascending) and the number of close pairs, from the close partners of each
  // slot (each pair counted from both its samples).
  static void close_from_partners(const Sample_tree& st, const std::vector<std::size_t>& partners,
                                  Euclidean_separation& out)
  {
    std::size_t ends = 0;
    for (std::size_t t = 0; t < st.e.size(); ++t)
      if (partners[t] > 0) {
        out.close.push_back(st.e[t].i);
        ends += partners[t];
      }
    out.pairs = ends / 2;
    std::sort(out.close.begin(), out.close.end());
  }

  // A tree of the samples, one nearest-neighbour query each, and a count of the neighbours
  // within the threshold for the samples whose nearest one is.
  Euclidean_separation euclidean_separation(const std::vector<Sample>& s, double threshold) const
  {
    Euclidean_separation out;
    Sample_tree st;
    if (!build_sample_tree(s, st, out)) return out;
    const std::vector<Entry>& e = st.e;
    const double threshold2 = threshold > 0 ? threshold * threshold : 0; // false for NaN
    std::vector<double> nearest(e.size());
    std::vector<std::size_t> partners(e.size(), 0);
    for_each(e.size(), [&](std::size_t t) {
      std::uint32_t idx[2] = {0, 0};
      double d2[2] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
      st.tree.nearest(st, e[t].p, 1, idx, d2, std::uint32_t(t));
      nearest[t] = d2[0];
      if (d2[0] < threshold2) partners[t] = st.tree.count_within(st, e[t].p, threshold2, std::uint32_t(t));
    });
    out.min = std::sqrt(*std::min_element(nearest.begin(), nearest.end()));
    close_from_partners(st, partners, out);
    return out;
  }

  // The weighted cost of the segment from `a` to `b`, of Euclidean length `len`: `len` times the
  // mean of the weights at 1/8, 3/8, 5/8 and 7/8 of it, each the weight of the nearest node among
  // `near_a(f)` for the first half, `near_b(f)` for the second (each calls `f` on its candidate
  // nodes): the band's rule, a node weighing as its nearest input point. The candidates' common
  // weight when they have one (exactly `len` with weights all one).
  template <class Near_a, class Near_b>
  float segment_cost(const Point& a, const Point& b, float len, const Near_a& near_a, const Near_b& near_b) const
  {
    float lo = std::numeric_limits<float>::infinity(), hi = 0;
    const auto range = [&](std::uint32_t c) {
      lo = (std::min)(lo, node_weight_[c]);
      hi = (std::max)(hi, node_weight_[c]);
    };
    near_a(range);
    near_b(range);
    if (lo == hi) return len * lo;
    double sum = 0;
    for (const double f : {0.125, 0.375, 0.625, 0.875}) {
      const Point x{a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1]), a[2] + f * (b[2] - a[2])};
      double best = std::numeric_limits<double>::infinity();
      float w = 0;
      const auto nearest = [&](std::uint32_t c) {
        const double d2 = squared_distance(x, nodes_[c]);
        if (d2 < best || (d2 == best && node_weight_[c] > w)) best = d2, w = node_weight_[c]; // ties: the dearer
      };
      if (f < 0.5) near_a(nearest); else near_b(nearest);
      sum += double(w);
    }
    return len * float(sum / 4);
  }
  float knn_cost(std::size_t e) const { return weighted_ ? knn_cost_[e] : knn_length_[e]; }
  float extra_cost(std::size_t e) const { return weighted_ ? extra_cost_[e] : extra_length_[e]; }
  static std::uint64_t pair_key(std::uint32_t a, std::uint32_t b)
  {
    if (a > b) std::swap(a, b);
    return (std::uint64_t(a) << 32) | b;
  }

  // The weighted separation's lower bounds: a path from sample a to sample b has Euclidean length
  // at least e = |ab| inside the ball B(a, e), every point x of it weighing as an input point
  // within the margin of x, so within e + margin of a: its weighted length is at least e times the
  // smallest weight of the input points within e + margin of a (of b, the same; the larger bound
  // is kept). Only pairs with e below threshold / min_weight can fall below the threshold: per
  // sample those partners (k nearest, k doubled until the k-th is farther), then its nodes within
  // the farthest partner's e + margin, by distance, whose running minimum of weight gives each
  // partner's bound. The pairs left below the threshold are the close ones.
  Euclidean_separation weighted_euclidean_separation(const std::vector<Sample>& s, double threshold) const
  {
    const double inf = std::numeric_limits<double>::infinity();
    Euclidean_separation out;
    Sample_tree st;
    if (!build_sample_tree(s, st, out)) return out;
    const std::vector<Entry>& e = st.e;
    const double reach = threshold > 0 ? threshold / min_weight_ : 0; // false for NaN
    const double reach2 = reach * reach;
    std::vector<double> nearest(e.size());
    std::vector<std::vector<std::pair<std::uint64_t, double> > > bounds(e.size());
    for_each(e.size(), [&](std::size_t t) {
      std::vector<std::uint32_t> idx;
      std::vector<double> d2;
      const int found = nearest_within(st, t, reach2, idx, d2); // the partners within reach
      nearest[t] = found > 0 ? d2[0] : inf;
      int partners = 0;
      while (partners < found && d2[std::size_t(partners)] < reach2) ++partners;
      if (partners == 0 || nodes_.empty()) return;
      const double far = std::sqrt(d2[std::size_t(partners) - 1]) + weight_margin_, far2 = far * far;
      std::vector<std::uint32_t> node;
      std::vector<double> nd2;
      int nodes_found = 0;
      for (std::size_t k = 32;; k *= 2) { // the nodes within the farthest partner's e + margin
        const int want = int((std::min)(k, nodes_.size()));
        node.resize(std::size_t(want));
        nd2.resize(std::size_t(want));
        nodes_found = tree_.nearest(nodes_, e[t].p, want, node.data(), nd2.data());
        if (nodes_found < want || std::size_t(want) == nodes_.size() || !(nd2[std::size_t(nodes_found) - 1] <= far2)) break;
      }
      std::vector<double> running(static_cast<std::size_t>(nodes_found)); // smallest weight of the nearest nodes
      for (int j = 0; j < nodes_found; ++j)
        running[std::size_t(j)] = (std::min)(j > 0 ? running[std::size_t(j) - 1] : inf, double(node_weight_[node[std::size_t(j)]]));
      for (int j = 0; j < partners; ++j) {
        const double d = std::sqrt(d2[std::size_t(j)]), r = d + weight_margin_;
        const std::size_t within = std::size_t(std::upper_bound(nd2.begin(), nd2.begin() + nodes_found, r * r) - nd2.begin());
        // No input point within the margin: the assumption fails there; the smallest weight of all holds.
        const double w = within > 0 ? running[within - 1] : min_weight_;
        bounds[t].emplace_back(pair_key(e[t].i, e[idx[std::size_t(j)]].i), d * (std::max)(w, min_weight_));
      }
    });
    out.min = std::sqrt(*std::min_element(nearest.begin(), nearest.end()));
    std::vector<std::pair<std::uint64_t, double> > all;
    for (auto& b : bounds) {
      all.insert(all.end(), b.begin(), b.end());
      std::vector<std::pair<std::uint64_t, double> >().swap(b);
    }
    sort(all.begin(), all.end(), [](const std::pair<std::uint64_t, double>& x, const std::pair<std::uint64_t, double>& y) {
      return x.first < y.first;
    });
    std::vector<std::uint32_t> close;
    for (std::size_t i = 0; i < all.size();) {
      double bound = all[i].second; // the larger of the two ends' bounds
      std::size_t j = i + 1;
      for (; j < all.size() && all[j].first == all[i].first; ++j) bound = (std::max)(bound, all[j].second);
      out.lower_bound = (std::min)(out.lower_bound, bound);
      if (!(bound >= threshold)) {
        out.close_pairs.push_back(all[i].first);
        close.push_back(std::uint32_t(all[i].first >> 32));
        close.push_back(std::uint32_t(all[i].first));
      }
      i = j;
    }
    out.pairs = out.close_pairs.size();
    std::sort(close.begin(), close.end());
    close.erase(std::unique(close.begin(), close.end()), close.end());
    out.close = std::move(close);
    return out;
  }

  // The local Euclidean separation: per sample `a` the samples within `2 rho(a)` (k nearest, k
  // doubled until the k-th is farther); a pair is close when it is nearer than `(1 - tol)
  // min(rho(a), rho(b))`, found from both its ends. `min_ratio`: the smallest distance over
  // the smaller bound among the pairs found (every pair whose ratio is below 2 is found from its
  // end of smaller bound), +inf if none.
  Euclidean_separation local_euclidean_separation(const std::vector<Sample>& s, const std::vector<double>& rho,
                                                  double& min_ratio) const
  {
    const double inf = std::numeric_limits<double>::infinity();
    min_ratio = inf;
    Euclidean_separation out;
    Sample_tree st;
    if (!build_sample_tree(s, st, out)) {
      if (std::isnan(out.min)) min_ratio = out.min;
      return out;
    }
    const std::vector<Entry>& e = st.e;
    const double keep = 1 - separation_relative_tolerance;
    std::vector<double> nearest(e.size()), ratio(e.size());
    std::vector<std::size_t> partners(e.size(), 0);
    for_each(e.size(), [&](std::size_t t) {
      const double ra = rho[e[t].i], reach2 = 4 * ra * ra;
      std::vector<std::uint32_t> idx;
      std::vector<double> d2;
      const int found = nearest_within(st, t, reach2, idx, d2);
      nearest[t] = found > 0 ? d2[0] : inf;
      ratio[t] = inf;
      for (int j = 0; j < found && d2[std::size_t(j)] < reach2; ++j) {
        const double m = (std::min)(ra, rho[e[idx[std::size_t(j)]].i]), d = std::sqrt(d2[std::size_t(j)]);
        ratio[t] = (std::min)(ratio[t], d / m);
        partners[t] += d < keep * m;
      }
    });
    out.min = std::sqrt(*std::min_element(nearest.begin(), nearest.end()));
    min_ratio = *std::min_element(ratio.begin(), ratio.end());
    close_from_partners(st, partners, out);
    return out;
  }

  // The allowances of the local neighbour clause: per node its bound, per sample its own, and the
  // shared edge (i, j) allowed `relative (rho(i) + rho(j)) + edges`.
  struct Local_allowance
  {
    std::vector<double> node;
    const std::vector<double>& sample;
    double relative, edges;
    double operator()(double a, double b) const { return relative * (a + b) + edges; }
  };

  struct Target // a close sample attached to a node
  {
    std::uint32_t node, sample;
    float length;
  };
  struct Close_pair_search // what the searches from the close samples share
  {
    const std::vector<Sample>& samples;
    const Attachments& att;
    const std::vector<Target>& targets;   // by node
    const std::vector<std::uint64_t>& is_target;
    std::size_t per;                      // attachments per sample
    double threshold2;                    // squared Euclidean distance below which two samples are a close pair
    double bound;                         // no node farther than this along the graph is settled
    const std::vector<double>* rho;       // local: per sample its bound (its search's bound, its pairs' thresholds); else null
    const std::vector<std::uint64_t>* pairs; // weighted: the close pairs (keys a << 32 | b, a < b, sorted); else null
  };
  struct Search_buffers // a thread's, reused from search to search
  {
    internal::Distance_per_key<std::uint32_t> distance;
    std::vector<std::pair<double, std::uint32_t> > heap;
  };

  // The separation along the graph of the close pairs: from each sample of `close`, a bounded
  // search (below) for the nearest sample along the graph among those closer than `threshold`
  // in Euclidean distance; the smallest found and the nodes settled go to `r`. With `rho` (local)
  // the thresholds and bounds are the samples' own, and the smallest is a ratio (see below).
  void graph_separation(const std::vector<Sample>& s, const Attachments& att, const std::vector<std::uint32_t>& close,
                        double threshold, double bound, Density_report& r,
                        const std::vector<double>* rho = nullptr,
                        const std::vector<std::uint64_t>* pairs = nullptr) const
  {
    r.min_close_pair_graph_distance = std::numeric_limits<double>::infinity();
    r.number_of_separation_visits = 0;
    if (close.empty()) return;
    const std::size_t per = att.node.size() / s.size();
    if (per == 0) { // no graph to tell the samples apart: the Euclidean verdict stands
      r.min_close_pair_graph_distance = std::numeric_limits<double>::quiet_NaN();
      return;
    }
    // The close samples' attachments, by node: where a search meets them.
    std::vector<Target> targets;
    for (std::uint32_t i : close)
      for (std::size_t e = 0; e < per && att.node[i * per + e] != none; ++e)
        targets.push_back(Target{att.node[i * per + e], i, att.length[i * per + e]});
    std::sort(targets.begin(), targets.end(), [](const Target& a, const Target& b) {
      return a.node < b.node || (a.node == b.node && a.sample < b.sample);
    });
    std::vector<std::uint64_t> is_target((nodes_.size() + 63) / 64, 0); // a bit per node: most settled nodes are not
    for (const Target& x : targets) is_target[x.node / 64] |= std::uint64_t(1) << (x.node % 64);
    const Close_pair_search search{s, att, targets, is_target, per, threshold > 0 ? threshold * threshold : 0, bound, rho, pairs};

    internal::Per_thread<Search_buffers> buffers;
    std::vector<double> nearest(close.size());
    std::vector<std::size_t> visits(close.size());
    for_each(close.size(), [&](std::size_t c) {
      nearest[c] = nearest_close_sample_along_graph(search, close[c], buffers.local(), visits[c]);
    });
    for (std::size_t c = 0; c < close.size(); ++c) {
      r.min_close_pair_graph_distance = (std::min)(r.min_close_pair_graph_distance, nearest[c]);
      r.number_of_separation_visits += visits[c];
    }
  }

  // The graph distance from sample `i` to the nearest sample along the graph that is closer to
  // it than the threshold in Euclidean distance, +inf if farther than the bound: Dijkstra from
  // i's attachments (its node at length 0 for an input point, and so from that node), which
  // stops when its frontier passes the bound or the nearest such sample met; `visits` counts
  // the nodes it settles. Local: the bound is i's, a pair (i, x) is close below (1 - tol)
  // min(rho(i), rho(x)), and what is returned is the smallest graph distance over that minimum,
  // the search stopping once its frontier over rho(i) passes it (no later pair can be lower).
  double nearest_close_sample_along_graph(const Close_pair_search& q, std::uint32_t i, Search_buffers& b,
                                          std::size_t& visits) const
  {
    typedef std::pair<double, std::uint32_t> Entry_of_heap;
    const auto later = [](const Entry_of_heap& x, const Entry_of_heap& y) { return x > y; }; // a min-heap, ties by node
    b.distance.clear();
    b.heap.clear();
    const bool local = q.rho != nullptr;
    const double unit = local ? (*q.rho)[i] : 1.0, bound = local ? (*q.rho)[i] : q.bound;
    const double keep = 1 - separation_relative_tolerance;
    const auto reach = [&](std::uint32_t t, double d) {
      if (!(d <= bound)) return;
      double& dt = b.distance[t];
      if (d < dt) {
        dt = d;
        b.heap.emplace_back(d, t);
        std::push_heap(b.heap.begin(), b.heap.end(), later);
      }
    };
    for (std::size_t e = 0; e < q.per && q.att.node[i * q.per + e] != none; ++e)
      reach(q.att.node[i * q.per + e], double(q.att.length[i * q.per + e]));
    double nearest = std::numeric_limits<double>::infinity();
    visits = 0;
    while (!b.heap.empty()) {
      const Entry_of_heap top = b.heap.front();
      if (!(top.first / unit < nearest)) break; // any other sample met from here on is farther
      std::pop_heap(b.heap.begin(), b.heap.end(), later);
      b.heap.pop_back();
      const double d = top.first;
      const std::uint32_t t = top.second;
      if (d > b.distance[t]) continue; // reached sooner since
      ++visits;
      if ((q.is_target[t / 64] >> (t % 64)) & 1u) {
        auto x = std::lower_bound(q.targets.begin(), q.targets.end(), t,
                                  [](const Target& a, std::uint32_t node) { return a.node < node; });
        for (; x != q.targets.end() && x->node == t; ++x) {
          if (x->sample == i) continue;
          const double d2 = squared_distance(q.samples[i].p, q.samples[x->sample].p);
          if (!local) {
            const bool close = q.pairs ? std::binary_search(q.pairs->begin(), q.pairs->end(), pair_key(i, x->sample))
                                       : d2 < q.threshold2;
            if (close) nearest = (std::min)(nearest, d + double(x->length));
          } else {
            const double m = (std::min)(unit, (*q.rho)[x->sample]), g = d + double(x->length);
            if (d2 < keep * keep * m * m && g <= bound) nearest = (std::min)(nearest, g / m);
          }
        }
      }
      for (std::size_t e = std::size_t(t) * kk_, end = e + kk_; e < end; ++e) reach(knn_[e], d + double(knn_cost(e)));
      for (std::uint32_t e = extra_first_[t]; e < extra_first_[t + 1]; ++e) reach(extra_[e], d + double(extra_cost(e)));
    }
    if (local) return nearest;
    return nearest <= q.bound ? nearest : std::numeric_limits<double>::infinity();
  }

  // Per node its graph distance to the nearest sample (float bits, high half) and that sample
  // (low half), `unreached` before: the smaller packed value is the nearer sample, or the
  // smaller index at equal distance, so that the propagation ends in the same state whatever
  // the order of its relaxations.
  typedef Large_vector<std::atomic<std::uint64_t> > States;
  static constexpr std::uint64_t unreached = (std::uint64_t(0x7f800000u) << 32) | none; // +inf, no sample
  static std::uint64_t pack(float d, std::uint32_t sample)
  {
    std::uint32_t bits;
    std::memcpy(&bits, &d, sizeof bits);
    return (std::uint64_t(bits) << 32) | sample;
  }
  static float distance_of(std::uint64_t state)
  {
    const std::uint32_t bits = std::uint32_t(state >> 32);
    float d;
    std::memcpy(&d, &bits, sizeof d);
    return d;
  }
  static std::uint32_t sample_of(std::uint64_t state) { return std::uint32_t(state); }
  static double distance(const States& state, std::size_t t) { return double(distance_of(state[t].load(std::memory_order_relaxed))); }
  static std::uint32_t sample(const States& state, std::size_t t) { return sample_of(state[t].load(std::memory_order_relaxed)); }

  // The shortest paths from the samples, each joined to its k nearest nodes (fewer below), by
  // buckets of distance of width half an edge: a bucket's nodes are relaxed together, in node
  // order (a sweep through memory rather than a jump per node between the many fronts), in
  // parallel with Parallel_tag (atomic minimum of the packed state), until the bucket stays
  // empty. Exact shortest paths in float arithmetic whatever the order: a label-correcting
  // method whose every update strictly lowers a packed state.
  States propagate(const std::vector<Sample>& s, Attachments& att) const
  {
    const std::size_t m = nodes_.size();
    States state(m);
    for_each(m, [&](std::size_t t) { state[t].store(unreached, std::memory_order_relaxed); });
    const std::size_t per = attach(s, att);

    // Buckets: a window of `window` buckets from the current one, farther ones in `overflow`.
    const double mean_cost = weighted_ ? mean_edge_cost_ : mean_edge_length_;
    const double inv_width = mean_cost > 0 ? 2 / mean_cost : 1;
    auto bucket_of = [inv_width](float d) -> std::uint64_t {
      const double b = double(d) * inv_width;
      return b < 9e18 ? std::uint64_t(b) : std::uint64_t(9e18);
    };
    const std::size_t window = 1024;
    std::vector<std::vector<std::uint32_t> > buckets(window);
    std::vector<std::uint32_t> overflow;
    std::uint64_t current = (std::numeric_limits<std::uint64_t>::max)(), overflow_min = current;
    std::size_t in_window = 0;
    auto push = [&](std::uint32_t t, float d) {
      const std::uint64_t b = bucket_of(d);
      if (b - current < window) {
        buckets[b % window].push_back(t);
        ++in_window;
      } else {
        overflow.push_back(t);
        overflow_min = (std::min)(overflow_min, b);
      }
    };
    // Sources: each attached node takes its nearest sample (sequentially: no race).
    for (std::size_t i = 0; i < s.size(); ++i)
      for (std::size_t e = 0; e < per && att.node[i * per + e] != none; ++e) {
        const std::uint32_t t = att.node[i * per + e];
        const std::uint64_t v = pack(att.length[i * per + e], std::uint32_t(i));
        if (v < state[t].load(std::memory_order_relaxed)) state[t].store(v, std::memory_order_relaxed);
      }
    std::vector<std::uint32_t> sources;
    for (std::size_t i = 0; i < s.size(); ++i)
      for (std::size_t e = 0; e < per && att.node[i * per + e] != none; ++e) {
        const std::uint32_t t = att.node[i * per + e];
        if (sample(state, t) == std::uint32_t(i)) {
          sources.push_back(t);
          current = (std::min)(current, bucket_of(float(distance(state, t))));
        }
      }
    for (std::uint32_t t : sources) push(t, float(distance(state, t)));
    std::vector<std::uint32_t>().swap(sources);

    // Relaxation of one bucket's nodes in chunks, each collecting its updates.
    const std::size_t chunk = 2048;
    std::vector<std::vector<std::pair<std::uint32_t, float> > > updates;
    std::vector<std::uint32_t> batch;
    auto relax_from = [&](std::uint32_t t, std::vector<std::pair<std::uint32_t, float> >& out) {
      const std::uint64_t st = state[t].load(std::memory_order_relaxed);
      const float dt = distance_of(st);
      if (bucket_of(dt) != current) return; // reached sooner since: relaxed from its own bucket
      const std::uint32_t from = sample_of(st);
      auto relax = [&](std::uint32_t j, float len) {
        const float nd = dt + len;
        const std::uint64_t v = pack(nd, from);
        std::uint64_t old = state[j].load(std::memory_order_relaxed);
        while (v < old)
          if (state[j].compare_exchange_weak(old, v, std::memory_order_relaxed)) {
            out.emplace_back(j, nd);
            break;
          }
      };
      for (std::size_t e = std::size_t(t) * kk_, end = e + kk_; e < end; ++e) relax(knn_[e], knn_cost(e));
      for (std::uint32_t e = extra_first_[t]; e < extra_first_[t + 1]; ++e) relax(extra_[e], extra_cost(e));
    };
    while (in_window > 0 || !overflow.empty()) {
      if (in_window == 0 && overflow_min > current) current = overflow_min; // jump the empty stretch
      if (!overflow.empty() && overflow_min - current < window) { // the window reaches it: move it in
        std::vector<std::uint32_t> far;
        far.swap(overflow);
        overflow_min = (std::numeric_limits<std::uint64_t>::max)();
        for (std::uint32_t t : far) {
          const float d = float(distance(state, t));
          if (bucket_of(d) >= current) push(t, d); // else relaxed already, from a nearer bucket
        }
      }
      std::vector<std::uint32_t>& slot = buckets[current % window];
      if (slot.empty()) {
        ++current;
        continue;
      }
      batch.swap(slot);
      slot.clear();
      in_window -= batch.size();
      std::sort(batch.begin(), batch.end());
      batch.erase(std::unique(batch.begin(), batch.end()), batch.end());
      const std::size_t chunks = (batch.size() + chunk - 1) / chunk;
      if (updates.size() < chunks) updates.resize(chunks);
      auto run = [&](std::size_t c) {
        updates[c].clear();
        for (std::size_t b = c * chunk; b < (std::min)(batch.size(), (c + 1) * chunk); ++b) relax_from(batch[b], updates[c]);
      };
      if (chunks > 1) for_each(chunks, run); else run(0);
      for (std::size_t c = 0; c < chunks; ++c)
        for (const auto& u : updates[c]) push(u.first, u.second);
    }
    return state;
  }

  // Each sample's k nearest nodes (fewer below) and the lengths (or costs) of those attachments;
  // returns the row width k.
  std::size_t attach(const std::vector<Sample>& s, Attachments& att) const
  {
    const std::size_t m = nodes_.size();
    const std::size_t per = (std::min)(std::size_t(k_), m);
    att.node.assign(s.size() * per, none);
    att.length.assign(s.size() * per, 0.f);
    for_each(s.size(), [&](std::size_t i) {
      if (!s[i].finite || per == 0) return;
      std::vector<double> d2(per);
      const int found = tree_.nearest(nodes_, s[i].p, int(per), &att.node[i * per], d2.data());
      for (int e = 0; e < found; ++e) att.length[i * per + std::size_t(e)] = float(std::sqrt(d2[std::size_t(e)]));
      // Weighted: an attachment costs the weights along it, from the sample's nearest nodes.
      if (weighted_) {
        const std::uint32_t* near = &att.node[i * per];
        for (int e = 0; e < found; ++e) {
          float& len = att.length[i * per + std::size_t(e)];
          const auto candidates = [&](const auto& f) { for (int x = 0; x < found; ++x) f(near[x]); };
          len = segment_cost(s[i].p, nodes_[near[e]], len, candidates, candidates);
        }
      }
    });
    return per;
  }

  // Coverage per input point, against its own bound.
  void local_coverage(const States& state, const std::vector<double>& point_rho, Density_report& r) const
  {
    const double inf = std::numeric_limits<double>::infinity();
    const Stretch_bound b = stretch_bound(k_);
    double reached_max = 0;
    std::size_t unreached = 0, uncovered = 0, first_unreached = none, farthest = 0;
    r.coverage_ratio = 0;
    for (std::size_t i = 0; i < node_of_point_.size(); ++i) {
      const std::uint32_t t = node_of_point_[i];
      const double d = t == none ? inf : distance(state, t);
      if (d == inf) {
        if (unreached++ == 0) first_unreached = i;
        continue;
      }
      reached_max = (std::max)(reached_max, d);
      const double ratio = d / point_rho[i]; // NaN for 0 / 0 (a point on a sample, bound 0): not kept
      if (ratio > r.coverage_ratio) {
        r.coverage_ratio = ratio;
        farthest = i;
      }
      uncovered += !(d <= point_rho[i] * (1 + b.relative) + b.coverage_edges * mean_edge_length_);
    }
    r.number_of_unreached_points = unreached;
    r.number_of_uncovered_points = uncovered;
    r.coverage_radius_of_reached_points = reached_max;
    r.coverage_radius = unreached > 0 ? inf : reached_max;
    if (unreached > 0) r.coverage_ratio = inf;
    r.farthest_point = unreached > 0 ? first_unreached : farthest;
  }

  // Neighbours, each shared edge against its own allowance; a node's bound is its points' smallest.
  void local_neighbors(const std::vector<Sample>& s, const States& state, const Attachments& att,
                       const std::vector<double>& point_rho, const std::vector<double>& sample_rho,
                       Density_report& r) const
  {
    const Stretch_bound b = stretch_bound(k_);
    Local_allowance allowance{std::vector<double>(nodes_.size(), std::numeric_limits<double>::infinity()), sample_rho,
                              1 + b.relative, b.neighbor_edges * mean_edge_length_};
    for (std::size_t i = 0; i < node_of_point_.size(); ++i)
      if (node_of_point_[i] != none)
        allowance.node[node_of_point_[i]] = (std::min)(allowance.node[node_of_point_[i]], point_rho[i]);
    neighbor_pairs(s, state, att, r, &allowance);
    r.max_neighbor_allowance_ratio = r.number_of_neighbor_pairs > 0 ? r.max_neighbor_distance : 0;
    r.max_neighbor_distance = r.min_neighbor_distance = std::numeric_limits<double>::quiet_NaN();
  }

  // Neighbour pairs and their distances, over the edges between cells (each once) and the edges
  // of the samples into other cells. With `allow` (local) each edge's estimate is over its
  // allowance, and the report's neighbour distances are these ratios.
  void neighbor_pairs(const std::vector<Sample>& s, const States& state, const Attachments& att, Density_report& r,
                      const Local_allowance* allow = nullptr) const
  {
    typedef internal::Distance_per_key<std::uint64_t> Pairs;
    const double inf = std::numeric_limits<double>::infinity();
    auto offer = [](Pairs& pairs, std::uint32_t a, std::uint32_t b, double est) {
      if (a > b) std::swap(a, b);
      pairs.offer((std::uint64_t(a) << 32) | b, est);
    };
    const double gap = neighbor_edge_limit();
    // Per chunk of nodes a table of its pairs; the tables of a wave of chunks (filled in
    // parallel) poured into one list, which a sort reduces at the end: the transient tables
    // stay small whatever the number of samples.
    const std::size_t m = nodes_.size(), chunk = 8192, chunks = (m + chunk - 1) / chunk, wave = 16;
    std::vector<std::pair<std::uint64_t, double> > list;
    std::vector<Pairs> tables(wave);
    for (std::size_t first = 0; first < chunks; first += wave) {
      const std::size_t count = (std::min)(wave, chunks - first);
      for_each(count, [&](std::size_t w) {
        Pairs& pairs = tables[w];
        const std::size_t c = first + w;
        for (std::size_t t = c * chunk; t < (std::min)(m, (c + 1) * chunk); ++t) {
          const double dt = distance(state, t);
          if (dt == inf) continue;
          const std::uint32_t lt = sample(state, t);
          auto visit = [&](std::uint32_t j, float l, float c) {
            if (j <= t || double(l) > gap) return;
            const std::uint32_t lj = sample(state, j);
            if (lj == lt || lj == none) return;
            const double est = dt + double(c) + distance(state, j);
            offer(pairs, lt, lj, allow ? est / (*allow)(allow->node[t], allow->node[j]) : est);
          };
          for (std::size_t e = 0; e < kk_; ++e) visit(knn_[t * kk_ + e], knn_length_[t * kk_ + e], knn_cost(t * kk_ + e));
          for (std::uint32_t e = extra_first_[t]; e < extra_first_[t + 1]; ++e) visit(extra_[e], extra_length_[e], extra_cost(e));
        }
      });
      for (std::size_t w = 0; w < count; ++w) {
        tables[w].for_each([&](std::uint64_t key, double est) { list.emplace_back(key, est); });
        tables[w].clear();
      }
    }
    const std::size_t per = s.empty() ? 0 : att.node.size() / s.size();
    for (std::size_t i = 0; i < s.size(); ++i)
      for (std::size_t e = 0; e < per && att.node[i * per + e] != none; ++e) {
        const std::uint32_t t = att.node[i * per + e], lt = sample(state, t);
        const double euclidean = weighted_ ? std::sqrt(squared_distance(s[i].p, nodes_[t])) : double(att.length[i * per + e]);
        if (lt != std::uint32_t(i) && euclidean <= gap) {
          const std::uint64_t a = (std::min)(std::uint32_t(i), lt), b = (std::max)(std::uint32_t(i), lt);
          const double est = double(att.length[i * per + e]) + distance(state, t);
          list.emplace_back((a << 32) | b, allow ? est / (*allow)(allow->sample[i], allow->node[t]) : est);
        }
      }
    sort(list.begin(), list.end(), [](const std::pair<std::uint64_t, double>& x, const std::pair<std::uint64_t, double>& y) {
      return x.first < y.first;
    });
    r.number_of_neighbor_pairs = 0;
    r.max_neighbor_distance = 0;
    r.min_neighbor_distance = inf;
    for (std::size_t i = 0; i < list.size();) {
      double est = list[i].second;
      std::size_t j = i + 1;
      for (; j < list.size() && list[j].first == list[i].first; ++j) est = (std::min)(est, list[j].second);
      ++r.number_of_neighbor_pairs;
      r.max_neighbor_distance = (std::max)(r.max_neighbor_distance, est);
      r.min_neighbor_distance = (std::min)(r.min_neighbor_distance, est);
      i = j;
    }
  }

  template <class Iterator, class Less>
  void sort(Iterator begin, Iterator end, Less less) const
  {
#ifdef CGAL_LINKED_WITH_TBB
    if (parallel_) {
      internal::sort<CGAL::Parallel_tag>(begin, end, less);
      return;
    }
#endif
    internal::sort<CGAL::Sequential_tag>(begin, end, less);
  }

  bool parallel_ = false;
  unsigned int k_ = default_k;
  std::size_t kk_ = 0;                       // neighbours per node: min(k, nodes - 1)
  std::size_t number_of_edges_ = 0, number_of_components_ = 0;
  double mean_edge_length_ = 0;
  double outlier_edge_limit_ = 0;             // edges longer than this are left out of the mean
  // Weighted mode (set_point_weights()): per node the smallest weight of its points; empty without.
  bool weighted_ = false;
  Uninit_vector<float> node_weight_;
  Uninit_vector<float> knn_cost_, extra_cost_; // per edge of knn_ and extra_, its weighted cost
  double min_weight_ = 1, max_weight_ = 1, weight_margin_ = 0, mean_edge_cost_ = 0;
  Large_vector<std::uint32_t> node_of_point_; // per input point its node, `none` if not finite
  Large_vector<Point> nodes_;                 // the distinct positions, in tree order
  Tree tree_;
  Uninit_vector<std::uint32_t> knn_;          // row t: the kk_ nearest nodes of t, sorted
  Uninit_vector<float> knn_length_;
  Large_vector<std::uint32_t> extra_first_;   // rows of the reverse edges j -> t of non-mutual t -> j
  Uninit_vector<std::uint32_t> extra_;
  Uninit_vector<float> extra_length_;
};

} // namespace Intrinsic_simplification
} // namespace CGAL

#endif // CGAL_INTRINSIC_SIMPLIFICATION_DENSITY_GUARANTEE_CHECKER_H

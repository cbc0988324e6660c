// Copyright (c) 2026 The Intrinsic_simplification developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Point samplings of surfaces with known geodesics, for the tests and benchmarks; on the torus,
// whose geodesics have no closed form, reference distances from CGAL's exact polyhedral shortest
// paths on an inscribed triangulation.

#ifndef INTRINSIC_SIMPLIFICATION_TEST_ANALYTIC_SURFACES_H
#define INTRINSIC_SIMPLIFICATION_TEST_ANALYTIC_SURFACES_H

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_shortest_path.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <random>
#include <vector>

namespace analytic {

constexpr double pi = 3.14159265358979323846;

// Uniform random points (fixed seed) on the sphere of radius R centred at the origin.
template <class Point>
std::vector<Point> sphere(std::size_t n, double R, std::uint32_t seed = 1)
{
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1, 1), phi(0, 2 * pi);
  std::vector<Point> pts;
  pts.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double z = u(gen), a = phi(gen), s = std::sqrt(1 - z * z);
    pts.emplace_back(R * s * std::cos(a), R * s * std::sin(a), R * z);
  }
  return pts;
}

// Great-circle distance on the sphere of radius R centred at the origin, between the radial
// projections of a and b.
template <class Point>
double sphere_geodesic(const Point& a, const Point& b, double R)
{
  const double na = std::sqrt(a.x() * a.x() + a.y() * a.y() + a.z() * a.z());
  const double nb = std::sqrt(b.x() * b.x() + b.y() * b.y() + b.z() * b.z());
  const double c = (a.x() * b.x() + a.y() * b.y() + a.z() * b.z()) / (na * nb);
  return R * std::acos(std::max(-1.0, std::min(1.0, c)));
}

// Uniform random points on the square [0, L]^2 of the plane z = z0.
template <class Point>
std::vector<Point> plane(std::size_t n, double L, double z0 = 0, std::uint32_t seed = 2)
{
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(0, L);
  std::vector<Point> pts;
  pts.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double x = u(gen), y = u(gen);
    pts.emplace_back(x, y, z0);
  }
  return pts;
}

// Uniform random points on the cylinder x^2 + y^2 = R^2, 0 <= z <= H.
template <class Point>
std::vector<Point> cylinder(std::size_t n, double R, double H, std::uint32_t seed = 3)
{
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> a(0, 2 * pi), u(0, H);
  std::vector<Point> pts;
  pts.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double t = a(gen), z = u(gen);
    pts.emplace_back(R * std::cos(t), R * std::sin(t), z);
  }
  return pts;
}

// Geodesic distance on that cylinder (unrolled: a straight line in (R * angle, z)).
template <class Point>
double cylinder_geodesic(const Point& a, const Point& b, double R)
{
  double d = std::abs(std::atan2(a.y(), a.x()) - std::atan2(b.y(), b.x()));
  d = std::min(d, 2 * pi - d);
  const double dz = a.z() - b.z();
  return std::sqrt(R * R * d * d + dz * dz);
}

// Uniform random points on the torus around the z axis of core radius R and tube radius r: at
// angle u around the axis and v around the tube, (R + r cos v) (cos u, sin u) + r sin v z.
template <class Point>
std::vector<Point> torus(std::size_t n, double R, double r, std::uint32_t seed = 4)
{
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> angle(0, 2 * pi), unit(0, 1);
  std::vector<Point> pts;
  pts.reserve(n);
  while (pts.size() < n) {
    const double u = angle(gen), v = angle(gen), axis_distance = R + r * std::cos(v);
    // The area element is r (R + r cos v) du dv: v kept with probability (R + r cos v) / (R + r).
    if (unit(gen) * (R + r) > axis_distance) continue;
    pts.emplace_back(axis_distance * std::cos(u), axis_distance * std::sin(u), r * std::sin(v));
  }
  return pts;
}

// Geodesic distances on that torus, for reference: the exact shortest paths of CGAL's
// Surface_mesh_shortest_path (Xin and Wang's algorithm) on a triangulation of the torus whose
// vertices lie on it, a grid of cells in (u, v) of sides at most `edge_length`, each cut into two
// triangles. Points are taken to their closest points on the mesh. The inscribed mesh's distances
// differ from the smooth surface's by O(edge_length^2); measured for R = 1, r = 0.4 against the
// geodesic equation integrated by shooting: within 3e-4 (8e-4 relative) at edges 0.04, 7e-5 at
// 0.02, 1.8e-3 (0.6 %) at 0.1, on distances from 0.1 to 0.5.
// A propagation from one point is costly on the whole mesh (its sequence tree covers it: seconds
// at 30k faces), so the distances are found on patches of cells around the sources, large enough
// for every path shorter than a bound.
template <class Kernel>
class Torus_mesh_geodesics
{
public:
  typedef typename Kernel::Point_3 Point_3;
  typedef CGAL::Surface_mesh<Point_3> Mesh;
  typedef CGAL::Surface_mesh_shortest_path_traits<Kernel, Mesh> Traits;
  typedef CGAL::Surface_mesh_shortest_path<Traits> Shortest_path;
  typedef typename Shortest_path::Face_location Face_location;

  Torus_mesh_geodesics(double R, double r, double edge_length)
    : R_(R), r_(r), edge_length_(edge_length), cells_around_axis_(int(std::ceil(2 * pi * (R + r) / edge_length))),
      cells_around_tube_(int(std::ceil(2 * pi * r / edge_length))), whole_{0, cells_around_axis_, 0, cells_around_tube_},
      mesh_(patch(whole_))
  {
    CGAL_precondition(r < R && edge_length < 0.5 * r); // the windows take the mesh within 10 % of r of the torus
  }

  std::size_t number_of_faces() const { return mesh_.number_of_faces(); }

  // The distance from every query point to the nearest source point. One propagation per source
  // (from several at once, Surface_mesh_shortest_path of CGAL 5.5.1 was seen to miss the nearer of
  // two sources), on the patch of a bound a little beyond the farthest straight distance from a
  // query to its nearest source: every path shorter than the bound, hence every distance found
  // below it, is exact. Queries with nothing below the bound get patches of their own.
  std::vector<double> distances_to_nearest(const std::vector<Point_3>& sources, const std::vector<Point_3>& queries) const
  {
    const std::vector<Location> from = locate(sources), at = locate(queries);
    typedef CGAL::Search_traits_3<Kernel> Search_traits;
    typedef CGAL::Orthogonal_k_neighbor_search<Search_traits> Neighbor_search;
    const typename Neighbor_search::Tree source_tree(sources.begin(), sources.end());
    double bound = edge_length_;
    for (const Point_3& q : queries)
      bound = (std::max)(bound, 1.2 * std::sqrt(CGAL::to_double(Neighbor_search(source_tree, q, 1).begin()->second)));
    std::vector<std::vector<std::size_t> > queries_in_cell(std::size_t(whole_.ni) * std::size_t(whole_.nj));
    for (std::size_t i = 0; i < at.size(); ++i) queries_in_cell[cell(at[i].i, at[i].j)].push_back(i);
    std::vector<double> d(queries.size(), std::numeric_limits<double>::infinity());
    for (const Location& s : from) {
      const Window w = window(s, bound);
      const Mesh m = patch(w);
      Shortest_path paths(m);
      paths.add_source_point(*face_location(m, w, s));
      for (int a = 0; a < w.ni; ++a)
        for (int b = 0; b < w.nj; ++b)
          for (std::size_t i : queries_in_cell[cell(w.i0 + a, w.j0 + b)]) {
            const Face_location target = *face_location(m, w, at[i]);
            d[i] = (std::min)(d[i], reached(paths.shortest_distance_to_source_points(target.first, target.second).first));
          }
    }
    for (std::size_t i = 0; i < at.size(); ++i)
      if (!(d[i] < bound)) d[i] = nearest(at[i], from, from.size());
    return d;
  }

  // For every k in [first, last), the distance from pts[k] to the nearest of pts[0..k-1] (none for k = 0: infinity).
  std::vector<double> distances_to_predecessors(const std::vector<Point_3>& pts, std::size_t first, std::size_t last) const
  {
    const std::vector<Location> at = locate(pts);
    std::vector<double> d(last - first, std::numeric_limits<double>::infinity());
    for (std::size_t k = (std::max)(first, std::size_t(1)); k < last; ++k) d[k - first] = nearest(at[k], at, k);
    return d;
  }

private:
  // A point on the mesh, its closest point there: in cell (i, j), triangle 0 or 1 of the cell.
  struct Location { Point_3 point; int i, j, triangle; };

  // Cells [i0, i0 + ni) around the axis by [j0, j0 + nj) around the tube, modulo the rings.
  struct Window { int i0, ni, j0, nj; };

  static double reached(double d) { return d < 0 ? std::numeric_limits<double>::infinity() : d; }
  static double straight(const Location& a, const Location& b) { return std::sqrt(CGAL::to_double(CGAL::squared_distance(a.point, b.point))); }

  std::vector<Location> locate(const std::vector<Point_3>& pts) const
  {
    typedef CGAL::AABB_face_graph_triangle_primitive<Mesh> Primitive;
    const CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive> > tree(faces(mesh_).first, faces(mesh_).second, mesh_);
    std::vector<Location> at;
    at.reserve(pts.size());
    for (const Point_3& p : pts) {
      const auto closest = tree.closest_point_and_primitive(p);
      const int f = int(closest.second); // the whole mesh's faces are numbered as patch() adds them
      at.push_back({closest.first, f / 2 / cells_around_tube_, f / 2 % cells_around_tube_, f % 2});
    }
    return at;
  }

  std::size_t cell(int i, int j) const
  {
    const int a = (i % whole_.ni + whole_.ni) % whole_.ni, b = (j % whole_.nj + whole_.nj) % whole_.nj;
    return std::size_t(a) * std::size_t(whole_.nj) + std::size_t(b);
  }

  // The distance from p to the nearest of targets[0..count-1], on patches around p of a growing
  // bound, from a little beyond the nearest in a straight line (mesh distances are at least
  // straight ones), until a distance is found below the bound or the patch is the whole mesh.
  double nearest(const Location& p, const std::vector<Location>& targets, std::size_t count) const
  {
    double nearest_straight = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < count; ++j) nearest_straight = (std::min)(nearest_straight, straight(p, targets[j]));
    for (double bound = (std::max)(1.2 * nearest_straight, edge_length_);; bound *= 1.5) {
      const Window w = window(p, bound);
      const Mesh m = patch(w);
      Shortest_path paths(m);
      paths.add_source_point(*face_location(m, w, p));
      double d = std::numeric_limits<double>::infinity();
      for (std::size_t j = 0; j < count; ++j) {
        if (straight(p, targets[j]) >= bound) continue;
        if (const std::optional<Face_location> target = face_location(m, w, targets[j]))
          d = (std::min)(d, reached(paths.shortest_distance_to_source_points(target->first, target->second).first));
      }
      // Paths on a patch are only longer; but one shorter than the bound is in the patch.
      if (d < bound || (w.ni == whole_.ni && w.nj == whole_.nj)) return d;
    }
  }

  // Every path on the mesh shorter than `bound` from `centre` stays in the window. A displacement
  // dx turns around the axis by |dx| / (distance to the axis) at most, that distance being at
  // least the centre's less the bound, and at least 0.9 (R - r); a triangle's points turn around
  // the axis no farther than its vertices. Around the tube's core circle a displacement turns by
  // |dx| / (distance to that circle) at most, at least 0.9 r; one more cell each side there, as a
  // triangle's points turn around the tube a hair beyond its vertices (its chords around the axis
  // cut toward the axis).
  Window window(const Location& centre, double bound) const
  {
    const Point_3& c = centre.point;
    const double axis_distance = std::hypot(CGAL::to_double(c.x()), CGAL::to_double(c.y()));
    const double u = std::atan2(CGAL::to_double(c.y()), CGAL::to_double(c.x()));
    const double v = std::atan2(CGAL::to_double(c.z()), axis_distance - R_);
    const double turn_around_axis = bound / (std::max)(axis_distance - bound, 0.9 * (R_ - r_));
    const double turn_around_tube = bound / (0.9 * r_);
    Window w = whole_;
    if (turn_around_axis < pi) {
      const double du = 2 * pi / cells_around_axis_;
      const int first = int(std::floor((u - turn_around_axis) / du)), last = int(std::floor((u + turn_around_axis) / du));
      if (last - first + 1 < cells_around_axis_) w.i0 = first, w.ni = last - first + 1;
    }
    if (turn_around_tube < pi) {
      const double dv = 2 * pi / cells_around_tube_;
      const int first = int(std::floor((v - turn_around_tube) / dv)) - 1, last = int(std::floor((v + turn_around_tube) / dv)) + 1;
      if (last - first + 1 < cells_around_tube_) w.j0 = first, w.nj = last - first + 1;
    }
    return w;
  }

  // The mesh of a window's cells; cell (a, b) of the window holds its faces 2 (a nj + b) and 2 (a nj + b) + 1.
  Mesh patch(const Window& w) const
  {
    const int vi = w.ni == cells_around_axis_ ? w.ni : w.ni + 1, vj = w.nj == cells_around_tube_ ? w.nj : w.nj + 1;
    Mesh m;
    std::vector<typename Mesh::Vertex_index> v(std::size_t(vi) * std::size_t(vj));
    for (int a = 0; a < vi; ++a)
      for (int b = 0; b < vj; ++b) v[std::size_t(a * vj + b)] = m.add_vertex(vertex(w.i0 + a, w.j0 + b));
    for (int a = 0; a < w.ni; ++a)
      for (int b = 0; b < w.nj; ++b) {
        const std::size_t p = std::size_t(a * vj + b), q = std::size_t((a + 1) % vi * vj + b);
        const std::size_t p1 = std::size_t(a * vj + (b + 1) % vj), q1 = std::size_t((a + 1) % vi * vj + (b + 1) % vj);
        m.add_face(v[p], v[q], v[q1]);
        m.add_face(v[p], v[q1], v[p1]);
      }
    return m;
  }

  // A located point on the patch of window w, if its triangle is there.
  std::optional<Face_location> face_location(const Mesh& m, const Window& w, const Location& p) const
  {
    const int a = ((p.i - w.i0) % cells_around_axis_ + cells_around_axis_) % cells_around_axis_;
    const int b = ((p.j - w.j0) % cells_around_tube_ + cells_around_tube_) % cells_around_tube_;
    if (a >= w.ni || b >= w.nj) return std::nullopt;
    const typename Mesh::Face_index f(typename Mesh::size_type(2 * (a * w.nj + b) + p.triangle));
    // Barycentric coordinates in the order of the face's halfedge, as Surface_mesh_shortest_path reads them.
    const auto h = halfedge(f, m);
    const typename Kernel::Triangle_3 t(m.point(source(h, m)), m.point(target(h, m)), m.point(target(next(h, m), m)));
    return Face_location(f, Traits().construct_barycentric_coordinates_in_triangle_3_object()(t, p.point));
  }

  Point_3 vertex(int i, int j) const
  {
    const double u = 2 * pi * i / cells_around_axis_, v = 2 * pi * j / cells_around_tube_, axis_distance = R_ + r_ * std::cos(v);
    return Point_3(axis_distance * std::cos(u), axis_distance * std::sin(u), r_ * std::sin(v));
  }

  double R_, r_, edge_length_;
  int cells_around_axis_, cells_around_tube_;
  Window whole_;
  Mesh mesh_;
};

} // namespace analytic

#endif

// A user-written model of the concept FastMarchingDomain, run by Fast_marching_3: a regular grid
// of one layer of nodes over a rectangle of the plane, its boundary where neighbor() returns
// null_node(). Two sources, labels 0 and 1: every node's time is its distance to the nearer source
// (the domain is convex, so straight segments stay inside it), and its label says which one it is;
// both are compared with the exact values.
// Usage: custom_domain [nodes across] [nodes up]   (default 96 48)
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Intrinsic_simplification/Fast_marching_3.h>
#include <CGAL/Intrinsic_simplification/Offset_band_grid_3.h> // Grid_direction

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <utility>

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
namespace IS = CGAL::Intrinsic_simplification;

// Node v = j * nx + i is at (i h, j h, 0), the centre of a cube of side h as the concept requires.
class Rectangle_grid
{
public:
  typedef std::uint32_t Node;
  typedef Kernel::Point_3 Point_3;
  typedef double FT;

  Rectangle_grid(int nx, int ny, double h) : nx_(nx), ny_(ny), h_(h) {}

  // Nodes
  static Node null_node() { return Node(-1); }
  std::size_t number_of_nodes() const { return std::size_t(nx_) * std::size_t(ny_); }
  Node neighbor(Node v, int direction) const // IS::Grid_direction: X_MINUS, X_PLUS, Y_MINUS, Y_PLUS, Z_MINUS, Z_PLUS
  {
    const int i = int(v % Node(nx_)), j = int(v / Node(nx_));
    switch (direction) {
    case IS::X_MINUS: return i > 0 ? v - 1 : null_node();
    case IS::X_PLUS: return i + 1 < nx_ ? v + 1 : null_node();
    case IS::Y_MINUS: return j > 0 ? v - Node(nx_) : null_node();
    case IS::Y_PLUS: return j + 1 < ny_ ? v + Node(nx_) : null_node();
    default: return null_node(); // one layer: no z neighbours
    }
  }
  void neighbors(Node v, Node out[6]) const
  {
    for (int d = 0; d < 6; ++d) out[d] = neighbor(v, d);
  }
  Point_3 position(Node v) const { return Point_3(h_ * double(v % Node(nx_)), h_ * double(v / Node(nx_)), 0); }

  // Metric and speed: F = 1, times are distances.
  FT spacing() const { return h_; }
  FT speed(Node) const { return 1; }

  // Sources: in a convex domain every segment stays inside, so any radius would do; two cells.
  FT source_radius() const { return 2 * h_; }
  template <class OutputIterator>
  OutputIterator nodes_around(const Point_3& p, FT radius, OutputIterator out) const
  {
    for (Node v = 0; v < Node(number_of_nodes()); ++v) {
      const double d = std::sqrt(CGAL::squared_distance(p, position(v)));
      if (d <= radius) *out++ = std::make_pair(v, d);
    }
    return out;
  }

private:
  int nx_, ny_;
  double h_;
};

int main(int argc, char** argv)
{
  const int nx = argc > 1 ? std::atoi(argv[1]) : 96, ny = argc > 2 ? std::atoi(argv[2]) : 48;
  if (nx < 4 || ny < 4 || double(nx) * ny > 1e8) {
    std::cerr << "usage: custom_domain [nodes across] [nodes up], each at least 4, at most 10^8 nodes\n";
    return 1;
  }
  const double h = 1.0 / ny;
  const Rectangle_grid grid(nx, ny, h);
  IS::Fast_marching_3<Rectangle_grid> fmm(grid);
  const Kernel::Point_3 sources[2] = {Kernel::Point_3(0.3 * nx * h, 0.4, 0), Kernel::Point_3(0.8 * nx * h, 0.7, 0)};
  fmm.add_source(sources[0], 0);
  fmm.add_source(sources[1], 1);
  fmm.propagate();

  double largest_error = 0; // relative
  std::size_t wrong_labels = 0;
  for (Rectangle_grid::Node v = 0; v < grid.number_of_nodes(); ++v) {
    const double d0 = std::sqrt(CGAL::squared_distance(grid.position(v), sources[0]));
    const double d1 = std::sqrt(CGAL::squared_distance(grid.position(v), sources[1]));
    const double exact = (std::min)(d0, d1);
    largest_error = (std::max)(largest_error, std::abs(fmm.time(v) - exact) / (std::max)(exact, h));
    // A node on the bisector, up to the float rounding of the times, may take either label.
    if (std::abs(d0 - d1) > 1e-6 * exact && fmm.label(v) != (d0 < d1 ? 0u : 1u)) ++wrong_labels;
  }
  std::cout << grid.number_of_nodes() << " nodes, spacing " << h << ": largest relative error of the times "
            << largest_error << ", " << wrong_labels << " nodes labelled with the farther source\n";
  // Times are stored as floats: exact up to their rounding (relative 6e-8) and that of the sums.
  return largest_error < 1e-6 && wrong_labels == 0 ? 0 : 3;
}

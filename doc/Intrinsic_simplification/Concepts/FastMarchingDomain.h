/*!
\ingroup PkgIntrinsicSimplificationConcepts
\cgalConcept

\brief The discretised domain on which `CGAL::Intrinsic_simplification::Fast_marching_3`
solves the Eikonal equation `|grad T| = F`: nodes of a Cartesian grid of spacing `h`, each with
at most six axis neighbours, a speed `F` per node, and a query for the nodes around a point.

The members below are exactly those that `Fast_marching_3` calls; nothing else is called.
`Farthest_point_sampler_3` needs input points in the domain as well: `FarthestPointSamplingDomain`
refines this concept with them.

<b>Geometry the solver assumes.</b> `Fast_marching_3` treats `neighbor(n, d)` as the grid node at
distance `spacing()` from `n` along the axis `d / 2`, on the negative side for even `d` and the
positive side for odd `d` (see `Grid_direction`), with the same spacing on the three axes, and
`position(n)` as the centre of a cube of side `spacing()`: it tests whether a straight segment stays
in the domain by walking the links through the cubes the segment crosses. The relation must be
symmetric: `neighbor(neighbor(n, d), d ^ 1) == n` whenever `neighbor(n, d) != null_node()`. The
solver does not check any of this. A domain that is not a Cartesian grid (a k-NN graph, a mesh)
needs another visibility test, not only another model. With a uniform speed the walk stops at the
first node already seen clearly from the same anchor by the same front, trusting that node's own
walk: near a sharp re-entrant corner of the domain (an L-shaped region of the plane, one layer of
nodes) the front then sees past the corner along the nodes next to the wall, and the times behind
the corner come out shorter than the geodesic distance, by an amount that does not shrink with the
spacing. (With a speed that varies, every walk goes on to the anchor's cell.)

<b>Numbers.</b> The values returned by `spacing()`, `source_radius()` and `speed()` and the
distances written by `nodes_around()` are converted with `double(x)`, and `nodes_around()` is
called with a `double` radius: `FT` must be explicitly convertible to `double` and constructible
from `double`. The solver computes in `double` whatever `FT` is. (With
`Offset_band_grid_3<CGAL::Epick>` `FT` is `double`; with `CGAL::Epeck` the solver does not compile.)

<b>Lifetime.</b> `Fast_marching_3` keeps a reference to the domain and sizes its per-node arrays
with `number_of_nodes()` at construction: the domain must outlive the solver and keep its nodes.
`speed()` is scanned at construction (the smallest speed sets `sweep()`'s bucket width, and a
uniform speed takes the fast path) and read during the marches: after changing the speeds call
`Fast_marching_3::reset()`.

A model written by a user, with the required members only: \ref custom_domain.cpp "custom_domain.cpp"
(a one-layer grid over a rectangle, the times compared with exact distances).

\cgalHasModel `CGAL::Intrinsic_simplification::Offset_band_grid_3`

\sa `FarthestPointSamplingDomain`
*/
class FastMarchingDomain
{
public:
  /// \name Types
  /// @{

  /// Node handle: an integral type of at most 32 bits (a `static_assert` of the solver, which
  /// packs a node with a time in 64 bits). The nodes are `0, 1, ..., number_of_nodes() - 1`;
  /// the solver uses them as indices into `std::vector`s, makes them with `Node(i)`, and compares
  /// them with `<` to break ties between equal arrival times. (`Offset_band_grid_3`: `std::uint32_t`.)
  typedef unspecified_type Node;

  /// The point type of the sources and of `position()`, with `x()`, `y()`, `z()` convertible by
  /// `CGAL::to_double()`.
  typedef unspecified_type Point_3;

  /// Number type, explicitly convertible to `double` and constructible from `double`.
  typedef unspecified_type FT;

  /// @}

  /// \name Nodes
  /// @{

  /// A value that is not a node, returned by `neighbor()` where there is no neighbour (the
  /// domain boundary). Static: the solver calls `FastMarchingDomain::null_node()`, and compares
  /// nodes with it using `==`.
  static Node null_node();

  /// The number of nodes, at most 2^31: a node's anchor holds either a node or a source in 32
  /// bits, the top bit telling which. The solver does not check it.
  std::size_t number_of_nodes() const;

  /// The neighbour of `n` along `direction`, from 0 to 5 with the convention of
  /// `CGAL::Intrinsic_simplification::Grid_direction` (declared in
  /// `<CGAL/Intrinsic_simplification/Offset_band_grid_3.h>`): `2*axis` is the negative and
  /// `2*axis+1` the positive direction of `axis` (0: x, 1: y, 2: z); `null_node()` when
  /// that grid node is not in the domain.
  Node neighbor(Node n, int direction) const;

  /// The six neighbours of `n` at once, `out[d] == neighbor(n, d)`: the solver's hot path reads
  /// them together (the band model fetches its stored x and y neighbours in one load).
  void neighbors(Node n, Node out[6]) const;

  /// The position of node `n` in space, the centre of its cell.
  Point_3 position(Node n) const;

  /// @}

  /// \name Metric and speed
  /// @{

  /// The grid spacing `h` (> 0), the distance between a node and each of its neighbours.
  FT spacing() const;

  /// The speed `F` at `n`, the right-hand side of `|grad T| = F`: finite and > 0. `F = 1`
  /// everywhere gives distances; a larger `F` gives a later arrival.
  FT speed(Node n) const;

  /// @}

  /// \name Source initialisation
  /// @{

  /// The default radius of `Fast_marching_3::add_source()` (> 0): the radius around a source
  /// within which the straight-line distance to a node is its distance in the domain, so that
  /// the seeded times are exact. For `Offset_band_grid_3` it is the smallest ball radius, valid
  /// for sources at input points (the segment lies inside that point's ball).
  FT source_radius() const;

  /*!
  Writes, for every node `n` within distance `radius` of `p`, a value convertible to
  `std::pair<Node, FT>`: the node and its Euclidean distance to `p`. The order is free.
  `Fast_marching_3::add_source()` collects them with a `std::back_inserter` into a
  `std::vector<std::pair<Node, FT> >`, seeds each node with its distance times the speed (where the
  speed varies, the mean of the node's speed and of the speed of the nearest node written), and
  throws `Invalid_input` when nothing was written. The returned iterator is not used.
  */
  template <class OutputIterator>
  OutputIterator nodes_around(const Point_3& p, FT radius, OutputIterator out) const;

  /// @}
};

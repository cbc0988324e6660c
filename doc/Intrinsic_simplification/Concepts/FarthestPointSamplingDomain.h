/*!
\ingroup PkgIntrinsicSimplificationConcepts
\cgalConcept

\brief A `FastMarchingDomain` that holds input points: the domain on which
`CGAL::Intrinsic_simplification::Farthest_point_sampler_3` samples them.

<b>Refines</b> `FastMarchingDomain`.

Every input point `i` has a <em>home node</em>, a node next to it: the sampler evaluates the
distance of the point to the samples from the anchors of that node and of the nodes within two
links of it (`Fast_marching_3::time_at_from()`), which is the point's distance when the straight
segment from it to the node lies in the domain. The connected components of the domain are those
of its nodes along `neighbors()`, and a point belongs to the component of its home node: the
sampler gives every component holding an input point a sample before any other.

Besides the members of `FastMarchingDomain` (those `Fast_marching_3` calls), the sampler and its
components call `number_of_nodes()`, `neighbors()`, `null_node()` and `position()` directly, and
the members below; nothing else is called. It keeps each point as its offset, in single
precision, from the position of its home node, and rebuilds the point as
`Point_3(x, y, z)` from three `double`s: `Point_3` must be constructible so.

\cgalHasModel `CGAL::Intrinsic_simplification::Offset_band_grid_3`
*/
class FarthestPointSamplingDomain
{
public:
  /// \name Input points
  /// @{

  /// The number of input points, `0, 1, ..., number_of_input_points() - 1`: at most 2^32 - 1 (the
  /// sampler indexes them in 32 bits).
  std::size_t number_of_input_points() const;

  /// The home node of input point `i`: a node of the domain next to it, the straight segment
  /// between them inside the domain. (`Offset_band_grid_3`: the band node nearest to the point.)
  Node home_node(std::size_t i) const;

  /// @}
};

/*!
\ingroup PkgIntrinsicSimplificationConcepts
\cgalConcept

A density-guarantee checker verifies the guarantee of paper section 3.4 for a sampling of a
surface, independently of how the sampling was computed, and says which clause failed.

It is built once from the input points; given sample positions (input points, or new positions
near the surface) and the claimed bound `rho` (the final farthest distance), it measures the
smallest distance between two samples, the largest distance from an input point to the nearest
sample (coverage radius, with the input points no sample reaches counted apart), and the largest
distance between neighbouring samples (samples whose cells touch), and checks, up to stated
tolerances:

- separation: every two samples are at least `rho - tol_s` apart;
- coverage: every input point is reached and within `rho + tol_c` of a sample;
- neighbours: neighbouring samples are at most `2 rho + tol_n` apart.

A model states in its documentation which metric each measure uses, what bounds it is of the
geodesic distance, and how its default tolerances were obtained. The results go into a
`CGAL::Intrinsic_simplification::Density_report` (`ok()`, `failed_clauses()`, `to_json()`).

\cgalHasModel `CGAL::Intrinsic_simplification::Neighbor_graph_density_checker`
*/
class DensityGuaranteeChecker
{
public:
  /// The point type of the samples.
  typedef unspecified_type Point_3;

  /// The tolerances used when none are given, for the bound `rho`, and the reason for them in the model's documentation.
  CGAL::Intrinsic_simplification::Density_tolerances default_tolerances(double rho) const;

  /*!
  Checks `samples` against `rho` with `default_tolerances(rho)`.
  The report's `ok()` is true when the three clauses hold, `failed_clauses()` names the others.
  */
  CGAL::Intrinsic_simplification::Density_report
  operator()(const std::vector<Point_3>& samples, double rho) const;

  /// Checks `samples` against `rho` with the tolerances `tolerances`.
  CGAL::Intrinsic_simplification::Density_report
  operator()(const std::vector<Point_3>& samples, double rho,
             const CGAL::Intrinsic_simplification::Density_tolerances& tolerances) const;
};

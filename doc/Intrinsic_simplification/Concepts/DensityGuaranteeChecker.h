/*!
\ingroup PkgIntrinsicSimplificationConcepts
\cgalConcept

A density-guarantee checker verifies the guarantee of paper section 3.4 for a sampling of a
surface, independently of how the sampling was computed, and says which clause failed.

Given sample positions and the claimed bound `rho` (the final farthest distance), it measures,
geodesically: the smallest distance between two samples, the largest distance from an input point
to the nearest sample (coverage radius), and the largest distance between neighbouring samples
(samples whose Voronoi cells touch), and checks, up to a stated discretisation tolerance `tol`:

- separation: every two samples are at least `rho - tol` apart;
- coverage: every input point is within `rho + tol` of a sample;
- neighbours: neighbouring samples are at most `2 rho + tol` apart.

\cgalHasModel `CGAL::Intrinsic_simplification::Fast_marching_density_checker`
*/
class DensityGuaranteeChecker
{
public:
  /// The point type of the samples.
  typedef unspecified_type Point_3;

  /// The tolerance used when none is given, and the reason for it, in the model's documentation.
  double default_tolerance() const;

  /*!
  Checks `samples` against `rho`; a negative `tolerance` means `default_tolerance()`.
  The report's `ok()` is true when the three clauses hold, `failed_clauses()` names the others.
  */
  CGAL::Intrinsic_simplification::Density_report
  operator()(const std::vector<Point_3>& samples, double rho, double tolerance = -1) const;
};

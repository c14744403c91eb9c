#pragma once
/// \file path_fitting.hpp
/// Least-squares fitting of PathSurrogate polynomials to the exact MusclePath geometry, and
/// their validation against it.
///
/// **Algorithm.** Over the fitting box of the spanned coordinates (each coordinate's model range,
/// optionally narrowed by a PathFitRange), the exact length is sampled at Halton points
/// mapped to a Chebyshev density \f$x = -\cos(\pi u)\f$ (dense near the faces, where
/// least-squares polynomials err most). For total degree d = 2, 3, ... the coefficients solve
/// the normal equations of the Chebyshev tensor basis (Cholesky with a tiny ridge); the
/// smallest degree whose max error on a separate *validation* sample is below
/// `target_fraction * tolerance` is kept (else the best one up to `max_degree`). The fit is then
/// measured on an independent *test* sample (uniform pseudo-random points, the box corners and
/// points placed on both sides of every conditional-point switch and of its blend band).
///
/// **Switches.** OpenSim's conditional points make the exact length kinked or even
/// discontinuous at the switch (Gait2354 iliacus and psoas jump by up to 16 and 11 mm at 45 deg
/// hip flexion when the hip is abducted); no smooth function can follow a jump. The fit
/// therefore uses a reference that blends each conditional point in over a band of half-width
/// `switch_blend_width` around its switch (blendedPathLength; models.md section 1.4 suggests
/// blending), and reports errors against the exact geometry separately: `max_error` and
/// `rms_error` on the test samples outside the bands (where the reference is exact), and
/// `switch_max_error` inside them (about half the local jump).
///
/// **Cache key.** pathGeometryHash covers everything the exact length depends on (points,
/// their bodies, the joints on the tree paths between them, including splines and frames),
/// the fitting box and the fit options; a cached PathSurrogateSpec is valid while the hashes
/// match.
#include <string>
#include <vector>

#include "bodies/paths/muscle_path.hpp"
#include "bodies/paths/path_surrogate.hpp"

namespace dynopt::bodies {

/// Narrowed fitting range of one coordinate (rad or m).
struct PathFitRange {
  std::string coordinate;
  double min = 0.0;
  double max = 0.0;
};

struct PathFitOptions {
  double tolerance = 1.0e-3;     ///< m: required max length error on the test sample
  double target_fraction = 0.5;  ///< validation max error must be below this x tolerance
  int max_degree = 0;            ///< 0: automatic by number of spanned coordinates
  double samples_per_term = 3.0; ///< fit samples per polynomial term of the max degree
  int min_fit_samples = 300;
  int validation_samples = 1500;
  int test_samples = 3000;
  /// Half-width w (rad or m) of the band around each conditional-point switch inside which the
  /// fitting reference blends the point in smoothly (see blendedPathLength); 0 = no blending.
  double switch_blend_width = 0.35;
  std::vector<PathFitRange> ranges;  ///< narrowed fitting ranges (others: the model range)
};

/// Fitting box of a path: centre and half-width per spanned coordinate (rad or m).
struct PathFitBox {
  std::vector<int> coordinates;  ///< global indices
  std::vector<double> lower, upper;
};

/// Model range of each spanned coordinate intersected with any narrowed range.
/// \throws InputError for an infinite range without a narrowed one, or an empty intersection.
PathFitBox pathFitBox(const SkeletonModel& model, const MusclePath& path,
                      const std::vector<PathFitRange>& ranges);

/// Hex hash of the geometry, the box and the options (see file comment).
std::string pathGeometryHash(const SkeletonModel& model, const MusclePath& path,
                             const PathFitBox& box, const PathFitOptions& options);

/// Default maximum total degree for n spanned coordinates.
int defaultMaxDegree(int num_spanned);

/// Fits a surrogate (fills every field of the spec, including the test errors and the hash).
PathSurrogateSpec fitPathSurrogate(const SkeletonModel& model, const MusclePath& path,
                                   const PathFitOptions& options);

struct PathErrorStats {
  double max_error = 0.0;         ///< m, outside the switch blend bands
  double rms_error = 0.0;         ///< m, outside the bands
  double switch_max_error = 0.0;  ///< m, inside the bands (vs the exact, switching length)
  int samples = 0;                ///< test samples outside the bands
  Eigen::VectorXd worst_q;  ///< spanned coordinates of the worst sample
};

/// Error of `surrogate` against the exact `path` on the independent test sample over `box`
/// (`samples` random points + corners + switch neighbourhoods; deterministic for a seed).
PathErrorStats measurePathError(const SkeletonModel& model, const MusclePath& path,
                                const PathSurrogate& surrogate, const PathFitBox& box,
                                int samples, double blend_width, unsigned seed = 20240611u);

/// Smooth step weight of a conditional point active on [lo, hi]: 1 inside farther than `width`
/// from both ends, 0 outside farther than `width`, a C2 quintic step across each end.
double switchWeight(double v, double lo, double hi, double width);

/// The fitting reference: the exact polyline length, except that a conditional point whose
/// weight a (switchWeight of its coordinate) is strictly between 0 and 1 is placed at
/// \f$F + a (P - F)\f$, F the foot of P on the segment between the previous point and the next
/// non-conditional one. Continuous and C2 across the switches (OpenSim's switches make the
/// length jump by up to 16 mm for iliacus at 45 deg hip flexion with abducted hips); equal to
/// the exact length outside the bands.
double blendedPathLength(const SkeletonModel& model, const MusclePath& path,
                         SkeletonWorkspace<double>& ws, const Eigen::VectorXd& q, double width);

}  // namespace dynopt::bodies

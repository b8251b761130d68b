// Automatic k: the smallest number of proxies whose result is within a
// tolerance of the input (hvsa approximate -k auto --tolerance T).
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "hvsa/approximate.h"
#include "hvsa/distance.h"
#include "hvsa/mesh.h"

namespace hvsa {

/// How the error of a result is measured: the vertex projection
/// (project_vertices, projected.ply) against the input, by measure_distance.
enum class ToleranceMeasure {
  Hausdorff,  ///< DistanceReport::hausdorff (symmetric; the default)
  Rms,        ///< DistanceReport::rms
};

/// One step of the search, as report.json lists them.
struct SearchStep {
  /// "start" (the pipeline at the first k), "grow" (splits of the regions
  /// that miss the tolerance), "bisect" (fewer splits from the last k that
  /// missed), "merge" (one merge from the best k that met it), "confirm" (the
  /// full measurement of the pick).
  std::string action;
  int proxies = 0;
  double error = 0;  ///< relative to the input's bounding-box diagonal
  bool met = false;  ///< error <= tolerance
  bool full = false;  ///< by the full measurement (DistanceOptions of ToleranceOptions); else the fast one
  double seconds = 0;  ///< since the search began
};

struct ToleranceOptions {
  /// The accepted error as a fraction of the input's bounding-box diagonal
  /// (0.005 = 0.5 %); > 0.
  double tolerance = 0.005;
  ToleranceMeasure measure = ToleranceMeasure::Hausdorff;
  /// The search never goes beyond this many proxies (>= the number of
  /// connected components; it is clamped to the input's faces).
  int max_proxies = 500;
  /// The full measurement that judges the pick (report.json's projected
  /// error when the CLI's --error-samples match).
  DistanceOptions distance;
  /// The first k (raised to the number of connected components, lowered to
  /// the cap).
  int start = 4;
  /// Area samples of the fast measurement of the RMS during the search
  /// (vertices and, while they are fewer, edge midpoints are measured too).
  /// The Hausdorff distance is measured fast at the vertices alone, where the
  /// projection moves the surface most.
  std::size_t fast_samples = 20000;
  /// Growth: at most this fraction of k more proxies per step.
  double growth = 0.5;
  /// Merges tried (each from the best result) once the tolerance is met.
  int merge_attempts = 2;
  /// Called after each step; may be empty.
  std::function<void(const SearchStep&)> progress;
};

struct ToleranceResult {
  Result result;            ///< the pick: the smallest k found that meets the tolerance, else the best found
  bool met = false;         ///< the pick meets the tolerance by the full measurement
  double error = 0;         ///< its full measurement, relative to the diagonal
  DistanceReport distance;  ///< that measurement
  std::vector<SearchStep> log;
};

/// Degrees of freedom of a proxy: plane 3, sphere 4, cylinder 5, cone 6,
/// torus 7, blend 3 per control point + 1 (the radius).
int parameter_count(const Proxy& proxy);

/// \throw UsageError when tolerance <= 0 or not finite, max_proxies < 1
void validate(const ToleranceOptions& options);

/// Grows from k = max(tolerance.start, components) (clamped to the cap):
/// the pipeline of approximate() at that k, then in the same engine the
/// regions that miss the tolerance are split (at most growth·k per step)
/// and converged, until the fast measurement meets the
/// tolerance; then fewer splits from the last miss (bisection) and merges
/// from the best (each batch converged and teleported), while the
/// tolerance holds; the pick is confirmed by the
/// full measurement, and the search goes on when that misses (its later
/// merges staying above the k rejected, so it ends). At the cap
/// without success the result with the smallest error is returned, met =
/// false. options.proxies and options.max_teleports are not used (neither
/// the start nor a growth step teleports; a merge of m pairs makes up to m
/// teleport attempts).
/// Same input and options, same result at any thread count.
ToleranceResult approximate_to_tolerance(const Mesh& mesh, const Options& options,
                                         const ToleranceOptions& tolerance);

}  // namespace hvsa

// The strongest plain-QEM baseline we can build from CGAL 5.5: its edge
// collapse under every Garland–Heckbert policy and Lindstrom–Turk, each
// without and with the normal-flip filter, plus `hvsa::simplify_qem`. The
// remeshing comparison takes the best of them per row. CGAL stays in the .cpp.
#pragma once
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "hvsa/mesh.h"

namespace bench {

/// One decimation of the input to the target count.
struct QemVariant {
  std::string name;  ///< "plane", "plane+filter", ..., "hvsa simplify"
  hvsa::Mesh mesh;   ///< the coarse mesh, in the input's coordinates
  std::size_t faces = 0;  ///< triangles reached (at most the target unless stuck)
  /// Median wall time over the timing runs of the decimation alone: CGAL's
  /// edge_collapse call (building the Surface_mesh and the policies not
  /// counted); for "hvsa simplify" the whole hvsa::simplify_qem call.
  double seconds = 0;
};

/// Names of all variants, in the order run_qem_variants returns them.
std::vector<std::string> qem_variant_names();

/// Runs every variant (or only those named in `only`, when not empty) on
/// `input` down to at most `target_faces` triangles; each timing run on a
/// fresh copy of the Surface_mesh. \throw std::invalid_argument for an
/// unknown name in `only`.
std::vector<QemVariant> run_qem_variants(const hvsa::Mesh& input, std::size_t target_faces,
                                         int timing_runs = 3);
std::vector<QemVariant> run_qem_variants(const hvsa::Mesh& input, std::size_t target_faces,
                                         int timing_runs, const std::vector<std::string>& only);

/// Errors of a coarse mesh against the input, in % of the input's
/// bounding-box diagonal.
struct QemError {
  /// hvsa::measure_distance at its defaults (sampled); NaN when it cannot
  /// measure (a coarse mesh without any face of positive area).
  double hausdorff = 0;
  double rms = 0;        ///< hvsa::measure_distance, both sides together
  /// CGAL's bounded_error_symmetric_Hausdorff_distance (bound 1e-4 of the
  /// diagonal); NaN when not computed.
  double crosscheck = std::numeric_limits<double>::quiet_NaN();
  /// The Hausdorff error reported: the larger of the sampled and the
  /// cross-checked value.
  double reported_hausdorff() const;
};

/// \p crosscheck: also run CGAL's bounded-error Hausdorff distance.
QemError measure_error(const hvsa::Mesh& input, const hvsa::Mesh& coarse, bool crosscheck = false);

/// CGAL's PMP::bounded_error_symmetric_Hausdorff_distance between the two
/// meshes (sequential; bound 1e-4 of a's diagonal), in % of a's diagonal.
double cgal_hausdorff_percent(const hvsa::Mesh& a, const hvsa::Mesh& b);

struct MeasuredVariant {
  QemVariant variant;
  QemError error;
};

std::vector<MeasuredVariant> measure_variants(const hvsa::Mesh& input,
                                              std::vector<QemVariant> variants,
                                              bool crosscheck = false);

/// Index of the variant with the lowest reported Hausdorff error (the first
/// of equals; unmeasurable ones, NaN, skipped); -1 when there is none.
int best_by_hausdorff(const std::vector<MeasuredVariant>& variants);

}  // namespace bench

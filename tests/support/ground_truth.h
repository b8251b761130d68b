// Scores a segmentation against ground-truth patches, as the cones-and-tori
// issue defines them, for the tests and the benchmarks alike (hvsa's regions
// or CGAL Efficient RANSAC's shapes).
//  - Type accuracy: the share of the area whose face lies in a region whose
//    type is the face's ground-truth type.
//  - Patch recovery: patches are matched one-to-one to regions by largest
//    shared area (a maximum-weight matching); a patch is recovered when at
//    least 90 % of its area lies in its matched region and that region has
//    the patch's type.
#pragma once
#include <optional>
#include <vector>

#include "hvsa/proxy.h"

namespace hvsa::test {

/// Maximum-weight perfect matching on a square matrix (the Hungarian method).
/// Returns the column of each row.
std::vector<int> max_weight_matching(const std::vector<std::vector<double>>& weight);

struct TruthScore {
  double type_accuracy = 0;   ///< in [0, 1]
  double patch_recovery = 0;  ///< recovered / patches, in [0, 1]
  int patches = 0;
  int recovered = 0;
  std::vector<int> match;          ///< per patch: its matched region, −1 for none
  std::vector<double> coverage;    ///< per patch: share of its area in the matched region
  std::vector<char> patch_recovered;
};

/// `region[f]` is face f's region (−1: in none, e.g. a point the reference
/// left unassigned), `region_type[g]` region g's type (nullopt: a type that
/// matches no ground truth).
TruthScore score_against_truth(const std::vector<double>& face_area, const std::vector<int>& patch,
                               const std::vector<ProxyType>& patch_type, const std::vector<int>& region,
                               const std::vector<std::optional<ProxyType>>& region_type);

/// How far a fitted proxy's parameters are from the true surface's, of the
/// same type (the tolerances are on these):
///  - `length`: the largest error of a position or a length: a plane's offset
///    along the true normal, a sphere's or torus's centre, the distance from
///    the true axis point to the fitted cylinder axis, a cone's apex, and
///    every radius (absolute);
///  - `angle`: the largest angle between directions (radians): normals and
///    axes up to sign, except a cone's axis, which picks its nappe, and a
///    cone's half-angle;
///  - `radius`: the largest relative error of a radius (0 for planes and
///    cones).
/// Blends are not compared (all zero). Different types: all infinite.
struct ParameterError {
  double length = 0;
  double angle = 0;
  double radius = 0;
};
ParameterError parameter_error(const Proxy& fitted, const Proxy& truth);

}  // namespace hvsa::test

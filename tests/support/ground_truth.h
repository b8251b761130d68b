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

}  // namespace hvsa::test

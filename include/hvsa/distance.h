// Distances between two surfaces: one-sided and symmetric Hausdorff, mean and
// RMS, measured from dense samples of each surface to the other one.
#pragma once
#include <cstddef>
#include <cstdint>

#include "hvsa/mesh.h"

namespace hvsa {

struct DistanceOptions {
  /// Points sampled on each surface, spread over its faces by area, on top of
  /// its vertices. Deterministic for a given seed.
  std::size_t samples = 200000;
  std::uint64_t seed = 0;
};

/// Distances from the samples of one surface to the other surface.
struct OneSidedDistance {
  double max = 0;   ///< largest distance (one-sided Hausdorff)
  double mean = 0;
  double rms = 0;
  std::size_t samples = 0;
};

struct DistanceReport {
  OneSidedDistance a_to_b, b_to_a;
  double hausdorff = 0;  ///< max(a_to_b.max, b_to_a.max)
  double rms = 0;        ///< RMS over the samples of both sides together
  double diagonal = 0;   ///< bounding-box diagonal of A: relative values divide by it
};

/// \throw InputError when either mesh has no face of positive area.
DistanceReport measure_distance(const Mesh& a, const Mesh& b, const DistanceOptions& options = {});

}  // namespace hvsa

// Distances between two surfaces: one-sided and symmetric Hausdorff, mean and
// RMS, measured from dense samples of each surface to the other one.
//
// Only faces of positive area count: zero-area faces are neither sampled nor
// measured against. The samples of a surface are its vertices and edge
// midpoints (so that max is exact where it is reached at a vertex, and thin
// features are not missed; the midpoints only while the vertices do not
// outnumber `samples`) plus `samples` points spread over the faces by
// systematic sampling: each face gets floor or ceil of its share of the area,
// each point uniform in its triangle. max is over all samples; mean and rms
// are over the area samples, each weighted equally, which makes them estimates
// of the area-weighted mean and RMS whatever the tessellation (over vertices
// and midpoints when `samples` is 0).
#pragma once
#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "hvsa/mesh.h"

namespace hvsa {

struct DistanceOptions {
  /// Points sampled on each surface, spread over its faces by area, on top of
  /// its vertices and edge midpoints. Deterministic for a given seed, whatever
  /// the number of threads.
  std::size_t samples = 200000;
  std::uint64_t seed = 0;
  /// Called from the calling thread with the part of the measurement done,
  /// in [0, 1]; may be empty.
  std::function<void(double)> progress;
};

/// Distances from the samples of one surface to the other surface.
struct OneSidedDistance {
  double max = 0;   ///< largest distance (one-sided Hausdorff)
  double mean = 0;  ///< over the area samples
  double rms = 0;   ///< over the area samples
  std::size_t samples = 0;  ///< all samples measured: vertices, midpoints, area samples
};

struct DistanceReport {
  OneSidedDistance a_to_b, b_to_a;
  double hausdorff = 0;  ///< max(a_to_b.max, b_to_a.max)
  double rms = 0;        ///< RMS over the area samples of both sides together
  double diagonal = 0;   ///< bounding-box diagonal of A: relative values divide by it
};

/// \throw InputError when either mesh is invalid (see validate) or has no face
/// of positive area (FaceData::area > 0).
DistanceReport measure_distance(const Mesh& a, const Mesh& b, const DistanceOptions& options = {});

/// measure_distance(a, *b) for each b of `others`, with a's search tree and
/// samples built once: the same reports, in less time.
std::vector<DistanceReport> measure_distances(const Mesh& a, std::span<const Mesh* const> others,
                                              const DistanceOptions& options = {});

}  // namespace hvsa

// Multi-resolution (Options::multiresolution): a large mesh is partitioned on
// a coarse copy, and the partition carried to the full mesh and refined.
#pragma once
#include <functional>
#include <optional>

#include "hvsa/approximate.h"

namespace hvsa::detail {

/// Progressive partitioning on the mesh itself (approximate() without
/// multi-resolution); `polish` as run_pipeline's.
Result approximate_directly(const Mesh& mesh, const Options& options, bool polish = true);

/// The coarse copy the partition is converged on: about `target_faces`
/// triangles by quadric edge collapse, which keeps the mesh's topology (a
/// closed manifold stays one). `progress` (may be empty) is told the
/// fraction done, as phase "coarse copy".
Mesh coarse_copy(const Mesh& mesh, std::size_t target_faces, const std::function<void(const Progress&)>& progress);

/// The coarse-to-fine run, or nothing when the mesh is too small for it or
/// the coarse copy cannot stand for it (a part vanished or split, or k does
/// not fit the copy): approximate() then partitions the mesh directly.
std::optional<Result> approximate_coarse_to_fine(const Mesh& mesh, const Options& options);

}  // namespace hvsa::detail

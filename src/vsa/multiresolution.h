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

/// The coarse-to-fine run, or nothing when the mesh is too small for it or
/// the coarse copy cannot stand for it (a part vanished or split, or k does
/// not fit the copy): approximate() then partitions the mesh directly.
std::optional<Result> approximate_coarse_to_fine(const Mesh& mesh, const Options& options);

}  // namespace hvsa::detail

// Edge collapse of a large mesh in two stages (issue 11): blocks of its faces
// decimated side by side, each with the vertices it shares with another block
// locked, then the whole mesh from there. The greedy collapse is sequential;
// on 10^6 triangles nearly all of its collapses are far from any block's
// edge, so the first stage does them on every core, and the second, on a
// mesh a few times the target, moves the seams and balances the blocks.
#pragma once
#include <algorithm>
#include <cstddef>
#include <span>
#include <vector>

#include "approximation/edge_collapse.h"
#include "hvsa/mesh.h"

namespace hvsa::detail {

/// 2^levels blocks of about equal face counts, compact in space: the faces
/// split at the median of their centroids along the longest side of their
/// box, recursively (ties by face index). Per face its block.
std::vector<int> spatial_blocks(const Mesh& mesh, int levels);

/// collapse_edges(mesh, options) after a first stage in which each block
/// (block[f] in [0, num_blocks), per face) is decimated on its own to its
/// share of `first_stage_faces` (by face count), or as far as it can go, with
/// the vertices it shares with other blocks locked (never removed, never
/// moved) and the structure rules never relaxed. The quadrics are the whole
/// mesh's, and a shared vertex gathers what each block merged into it. The
/// result does not depend on the thread count. `source_vertex` is the
/// mesh's vertex index.
/// Where the first stage stops: an eighth of the mesh's triangles, and at
/// least `times_target` times the target. Its last cost cap must stay below
/// the costs the second stage reaches, or a block goes on through costs the
/// whole collapse never reaches (a fillet region's inside collapsed to
/// nothing cuts its corner). Regions as blocks, whose insides run out, need
/// 16: a rounded box (21.8K triangles, 26 regions) to 600 triangles had 1.36
/// times the whole collapse's RMS error from 2,700 triangles (4.5 times the
/// target), 1.06 from 5,500, 1.01 from 8,000, and 8.5 times its Hausdorff
/// error from 2,000 (tests/block_collapse_test.cpp). Eight blocks in space
/// need 2: their insides are most of them.
inline std::size_t first_stage_faces(std::size_t faces, std::size_t target, std::size_t times_target) {
  return std::max(faces / 8, times_target * target);
}

CollapseResult collapse_edges_in_blocks(const Mesh& mesh, const CollapseOptions& options,
                                        std::span<const int> block, int num_blocks,
                                        std::size_t first_stage_faces);

}  // namespace hvsa::detail

// Two-stage edge collapse: blocks side by side, then the whole (see
// block_collapse.h).
#include "approximation/block_collapse.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <memory>
#include <numeric>
#include <thread>

#include "approximation/decimator.h"

namespace hvsa::detail {
namespace {

using collapse::Decimator;
using collapse::DecimatorInput;

void split(std::vector<int>& faces, std::size_t begin, std::size_t end, int levels, int first,
           const std::vector<Eigen::Vector3d>& centroid, std::vector<int>& block) {
  if (levels == 0 || end - begin < 2) {
    for (std::size_t i = begin; i < end; ++i) block[faces[i]] = first;
    return;
  }
  Eigen::Vector3d lo = centroid[faces[begin]], hi = lo;
  for (std::size_t i = begin; i < end; ++i) {
    lo = lo.cwiseMin(centroid[faces[i]]);
    hi = hi.cwiseMax(centroid[faces[i]]);
  }
  int axis;
  (hi - lo).maxCoeff(&axis);
  const std::size_t mid = begin + (end - begin) / 2;
  std::nth_element(faces.begin() + begin, faces.begin() + mid, faces.begin() + end, [&](int a, int b) {
    const double x = centroid[a][axis], y = centroid[b][axis];
    return x != y ? x < y : a < b;
  });
  split(faces, begin, mid, levels - 1, first, centroid, block);
  split(faces, mid, end, levels - 1, first + (1 << (levels - 1)), centroid, block);
}

/// Anchors of the input under the structure rules (three or more regions,
/// a border counting as one), as Decimator::run() counts them.
std::size_t count_anchors(const DecimatorInput& in) {
  if (in.regions.empty()) return 0;
  std::vector<collapse::Labels> labels(in.positions.size());
  for (std::size_t f = 0; f < in.triangles.size(); ++f)
    for (int v : in.triangles[f]) labels[v].add(in.regions[f]);
  std::size_t anchors = 0;
  std::vector<char> used(in.positions.size(), 0);
  for (const auto& t : in.triangles)
    for (int v : t) used[v] = 1;
  for (std::size_t v = 0; v < labels.size(); ++v) {
    if (!used[v]) continue;
    if (in.feature[v]) labels[v].add(collapse::kFeature);
    if (collapse::status_of(labels[v]) == collapse::kAnchor) ++anchors;
  }
  return anchors;
}

}  // namespace

std::vector<int> spatial_blocks(const Mesh& mesh, int levels) {
  std::vector<Eigen::Vector3d> centroid(mesh.num_faces());
  for (std::size_t f = 0; f < mesh.num_faces(); ++f) {
    const auto& t = mesh.triangles[f];
    centroid[f] = (mesh.positions[t[0]] + mesh.positions[t[1]] + mesh.positions[t[2]]) / 3.0;
  }
  std::vector<int> faces(mesh.num_faces()), block(mesh.num_faces(), 0);
  std::iota(faces.begin(), faces.end(), 0);
  split(faces, 0, faces.size(), levels, 0, centroid, block);
  return block;
}

CollapseResult collapse_edges_in_blocks(const Mesh& mesh, const CollapseOptions& options,
                                        std::span<const int> block, int num_blocks,
                                        std::size_t first_stage_faces) {
  DecimatorInput full = collapse::prepare(mesh, options);
  const std::size_t nv = full.positions.size(), nf = full.triangles.size();
  const bool structure = !full.regions.empty();
  const std::size_t anchors = count_anchors(full);

  // Each triangle's block; a vertex in two blocks is shared.
  std::vector<int> tri_block(nf);
  std::vector<int> offset(num_blocks + 1, 0);
  for (std::size_t i = 0; i < nf; ++i) ++offset[(tri_block[i] = block[full.source_face[i]]) + 1];
  for (int b = 0; b < num_blocks; ++b) offset[b + 1] += offset[b];
  std::vector<int> by_block(nf);
  {
    std::vector<int> fill(offset.begin(), offset.end() - 1);
    for (std::size_t i = 0; i < nf; ++i) by_block[fill[tri_block[i]]++] = int(i);
  }
  std::vector<int> first_block(nv, -1);
  std::vector<std::uint8_t> shared(nv, 0);
  for (std::size_t i = 0; i < nf; ++i)
    for (int v : full.triangles[i]) {
      if (first_block[v] < 0) first_block[v] = tri_block[i];
      else if (first_block[v] != tri_block[i]) shared[v] = 1;
    }

  // Progress: the faces the blocks removed, reported from the calling thread.
  std::atomic<std::size_t> removed{0};
  const std::thread::id caller = std::this_thread::get_id();

  // One decimator per block, built side by side (options_ is a reference:
  // each block's options live as long as its decimator). Without the
  // regions, which the inputs hold: a copy per block of the mesh's labels
  // was 1 GB for 200 regions at 1.3M triangles.
  CollapseOptions base = options;
  base.regions = {};
  base.progress = {};
  std::vector<CollapseOptions> block_options(num_blocks, base);
  std::vector<std::unique_ptr<Decimator>> decimator(num_blocks);
  std::vector<std::vector<int>> global_of(num_blocks);
  tbb::parallel_for(0, num_blocks, [&](int b) {
    const std::size_t begin = offset[b], end = offset[b + 1];
    if (begin == end) return;
    std::vector<int>& global = global_of[b];
    for (std::size_t k = begin; k < end; ++k)
      for (int v : full.triangles[by_block[k]]) global.push_back(v);
    std::sort(global.begin(), global.end());
    global.erase(std::unique(global.begin(), global.end()), global.end());
    auto local = [&](int v) { return int(std::lower_bound(global.begin(), global.end(), v) - global.begin()); };
    DecimatorInput sub;
    sub.centre = full.centre;
    sub.diag2 = full.diag2;
    sub.inverse_cost_scale = full.inverse_cost_scale;
    sub.positions.reserve(global.size());
    sub.quadrics.reserve(global.size());
    sub.locked.reserve(global.size());
    for (int v : global) {
      sub.positions.push_back(full.positions[v]);
      sub.quadrics.push_back(full.quadrics[v]);
      sub.locked.push_back(shared[v]);
    }
    sub.triangles.reserve(end - begin);
    for (std::size_t k = begin; k < end; ++k) {
      const auto& t = full.triangles[by_block[k]];
      sub.triangles.push_back({local(t[0]), local(t[1]), local(t[2])});
      if (!full.regions.empty()) sub.regions.push_back(full.regions[by_block[k]]);
    }
    CollapseOptions& bo = block_options[b];
    bo.target_faces = 0;
    bo.relax_for_target = false;
    if (options.progress) {
      bo.progress = [&, last = end - begin](std::size_t faces) mutable {
        removed += last - faces;
        last = faces;
        if (std::this_thread::get_id() == caller) options.progress(mesh.num_faces() - removed.load());
      };
    }
    decimator[b] = std::make_unique<Decimator>(std::move(sub), bo);
  });

  // The merge needs only the shared vertices' places and quadrics.
  full.triangles = {};
  full.regions = {};
  full.source_face = {};
  full.feature = {};
  by_block = {};
  tri_block = {};
  first_block = {};

  // Rounds of a rising cost cap, each on all blocks side by side, until
  // first_stage_faces are left: every collapse of this stage is one the
  // whole mesh's collapse makes before its cost passes the last cap, and
  // the blocks go as far as their costs say, not by a share of faces (a
  // block with a crease would cross it to make its share).
  auto faces_left = [&] {
    std::size_t n = 0;
    for (const auto& d : decimator)
      if (d) n += d->faces();
    return n;
  };
  float cap = -1;  // the first round only fills the heaps
  std::vector<char> open(num_blocks, 1);
  for (int round = 0; round < 200 && faces_left() > first_stage_faces; ++round) {
    tbb::parallel_for(0, num_blocks, [&](int b) {
      if (decimator[b] && open[b]) open[b] = decimator[b]->collapse_below(cap);
    });
    float cheapest = std::numeric_limits<float>::infinity();
    for (int b = 0; b < num_blocks; ++b)
      if (decimator[b] && open[b]) cheapest = std::min(cheapest, decimator[b]->cheapest());
    if (!std::isfinite(cheapest)) break;  // no block can go on
    cap = std::max(2 * cap, cheapest > 0 ? cheapest : std::numeric_limits<float>::min());
  }

  std::vector<CollapseResult> part(num_blocks);
  tbb::parallel_for(0, num_blocks, [&](int b) {
    if (decimator[b]) part[b] = decimator[b]->result();
    decimator[b].reset();
  });

  // The blocks' meshes joined at their shared vertices. A shared vertex
  // keeps its place and its quadric gathers every block's merges.
  DecimatorInput merged;
  merged.centre = full.centre;
  merged.diag2 = full.diag2;
  merged.inverse_cost_scale = full.inverse_cost_scale;
  std::vector<int> index(nv, -1), mesh_vertex;
  std::size_t collapses = 0;
  for (int b = 0; b < num_blocks; ++b) {
    const CollapseResult& r = part[b];
    collapses += r.collapses;
    std::vector<int> to_merged(r.positions.size());
    for (std::size_t j = 0; j < r.positions.size(); ++j) {
      const int g = global_of[b][r.source_vertex[j]];
      if (index[g] < 0) {
        index[g] = int(merged.positions.size());
        mesh_vertex.push_back(g);
        merged.positions.push_back(shared[g] ? full.positions[g] : Eigen::Vector3d(r.positions[j] - r.centre));
        merged.quadrics.push_back(shared[g] ? full.quadrics[g] : r.quadrics[j]);
      }
      if (shared[g]) merged.quadrics[index[g]] += r.quadrics[j] - full.quadrics[g];
      to_merged[j] = index[g];
    }
    for (std::size_t t = 0; t < r.triangles.size(); ++t) {
      const auto& x = r.triangles[t];
      merged.triangles.push_back({to_merged[x[0]], to_merged[x[1]], to_merged[x[2]]});
      if (structure) merged.regions.push_back(r.regions[t]);
    }
    part[b] = CollapseResult{};  // its memory back
  }
  merged.source_face.resize(merged.triangles.size());
  std::iota(merged.source_face.begin(), merged.source_face.end(), 0);
  full = DecimatorInput{};

  Decimator d(std::move(merged), options);
  CollapseResult out = d.run();
  for (int& v : out.source_vertex) v = mesh_vertex[v];
  out.collapses += collapses;
  out.anchors = anchors;
  return out;
}

}  // namespace hvsa::detail

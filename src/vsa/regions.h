// Per-region quantities of a partition: faces, moments, energies, and the
// worst face (where a new proxy goes).
#pragma once
#include <span>
#include <vector>

#include "proxies/plane.h"
#include "vsa/vsa_state.h"

namespace hvsa::detail {

/// Per-face errors, region energies and the total energy.
void evaluate_energy(VsaState& s);

/// Closed-form energy of a region's faces against the best plane.
double fitted_energy(const VsaState& s, const PlaneMoments& m);

/// Faces of each region in compressed rows (a bucket sort by label): the
/// faces of region i are faces[offsets[i] .. offsets[i+1]), ascending.
void faces_by_region(const VsaState& s, std::vector<int>& offsets, std::vector<int>& faces);

/// The faces, in order, of the regions that `marked` marks.
void faces_of_marked(const VsaState& s, const std::vector<char>& marked, std::vector<int>& faces);

/// Number of input polygons in each region.
std::vector<int> polygons_per_region(const VsaState& s);

/// Accumulates s.moments per region.
void accumulate_moments(VsaState& s);

/// The face of largest error in `region` (where a new proxy goes). Near-ties,
/// common on exact CAD faces, go to the face farthest from the region's best
/// face, so that the new seed does not start next to the old one.
int worst_face(const VsaState& s, std::span<const int> region_faces);

int worst_face(const VsaState& s, int region);

/// Up to `want` faces around `face`, breadth first, among those `inside(f)`
/// accepts: the patch a new proxy is first fitted to.
template <class Inside>
std::vector<int> grow_patch(const VsaState& s, int face, std::size_t want, Inside&& inside) {
  std::vector<int> near = {face};
  std::vector<char> seen(s.num_faces(), 0);
  seen[face] = 1;
  for (std::size_t i = 0; i < near.size() && near.size() < want; ++i)
    for (int g : s.adjacency.of(near[i]))
      if (!seen[g] && inside(g) && near.size() < want) seen[g] = 1, near.push_back(g);
  return near;
}

}  // namespace hvsa::detail

// A region's boundary loops in its surface's parameters: projected vertex by
// vertex, unwrapped across the seams of periodic parameters, with their
// windings and signed areas, and split where a loop passes a vertex twice.
#pragma once
#include <functional>
#include <optional>
#include <gp_Pnt.hxx>
#include <gp_Pnt2d.hxx>
#include <map>
#include <vector>

#include "hvsa/mesh.h"
#include "region_boundary.h"
#include "step_surface.h"

namespace hvsa::step_export {

/// x moved by whole periods to within half a period of ref (x itself when
/// the period is 0: not periodic).
double unwrap(double x, double ref, double period);

/// The circular mean of parameters of period `period`, in [0, period) (their
/// plain mean when the period is 0). A face unwrapped around it lies where
/// the surface's parameters start: a STEP reader re-derives the pcurves of
/// a face a period off them (a torus face of mech-holes-shark read back 6 %
/// larger).
double central(const std::vector<double>& xs, double period);

// A boundary chain on the surface: 3D points (the mesh's vertices) and their
// unwrapped parameters.
struct UvChain {
  std::vector<int> ids;
  std::vector<gp_Pnt> xyz;
  std::vector<gp_Pnt2d> uv;
};

struct UvLoop {
  std::vector<UvChain> chains;
  int u_winding = 0, v_winding = 0;
  double area = 0, mean_v = 0;

  void reverse() {
    std::reverse(chains.begin(), chains.end());
    for (auto& c : chains) {
      std::reverse(c.ids.begin(), c.ids.end());
      std::reverse(c.xyz.begin(), c.xyz.end());
      std::reverse(c.uv.begin(), c.uv.end());
    }
    u_winding = -u_winding, v_winding = -v_winding, area = -area;
  }
};

/// The mean of a loop's points.
gp_Pnt2d centroid(const UvLoop& loop);

/// Whether p lies inside the loop (even-odd rule; the loop as it is, not
/// moved by periods).
bool encloses(const UvLoop& loop, const gp_Pnt2d& p);

/// The loop started at its chain m: the chains before m follow the last,
/// moved on by the loop's own turn (its last point less its first).
void rotate(UvLoop& loop, std::size_t m);

/// A chain of `loop` (a loop around the periodic u) whose first point p can
/// start a seam, the straight segment from p to seam_end(p), that crosses
/// no hole loop and no wall, and neither does its copy one period on. Each
/// hole is taken where the face puts it (moved by whole periods to start
/// within half a period of p.u + u_period / 2); each wall (the band's own
/// loops, ragged ones rising past the seam) at every whole period around.
/// A seam across a hole makes the face's wires intersect, across a wall its
/// own wire. The first such chain; none when there is none.
std::optional<std::size_t> free_seam_start(const UvLoop& loop, const std::function<gp_Pnt2d(const gp_Pnt2d&)>& seam_end,
                            const std::vector<const UvLoop*>& holes, const std::vector<const UvLoop*>& walls,
                            double u_period);

class LoopProjector {
 public:
  /// With `untangle`, each projected loop's folds are undone (see untangle).
  LoopProjector(const Mesh& mesh, const FramedSurface& surface, bool untangle = false)
      : mesh_(mesh), s_(surface), untangle_(untangle) {}

  /// The loop's parameters, unwrapped along it from its first vertex, which
  /// goes within half a period of (u_ref, v_ref).
  /// \throw Standard_Failure when a vertex has no finite parameters.
  UvLoop project(const Loop& loop, double u_ref, double v_ref);
  /// Windings, signed area and mean v of a loop whose chains are in place.
  void finish(UvLoop& out) const;
  /// A loop through a vertex twice (the region touches itself there) as two
  /// loops, each closed at that vertex.
  void split_pinches(std::vector<UvLoop>& loops) const;
  /// Where a loosely fitted surface folds a boundary loop over itself in
  /// (u, v) (two of its segments cross), the points of the shorter side of
  /// the crossing go to the crossing point: the pcurve no longer crosses
  /// itself, and the edge's tolerance covers the gap to its 3D points.
  /// Returns the folds undone. O(n²) in the loop's points: only for faces
  /// whose plain trim crossed itself. \throw Standard_Failure when the
  /// shorter side runs through the start of a loop that winds around a
  /// periodic parameter.
  int untangle(UvLoop& loop) const;

 private:
  gp_Pnt2d uv_of(int id);

  const Mesh& mesh_;
  const FramedSurface& s_;
  bool untangle_;
  std::map<int, gp_Pnt2d> uv_cache_;
};

}  // namespace hvsa::step_export

// Fitting a coarse mesh's vertices to the input surface it stands for, its
// connectivity fixed (the "fit" step of Hoppe et al.'s mesh optimization,
// SIGGRAPH 1993): after decimation, each coarse vertex sits where its last
// collapse put it, which is best for that collapse but not for the whole.
#pragma once
#include <Eigen/Core>
#include <array>
#include <functional>
#include <vector>

#include "approximation/quadric.h"
#include "hvsa/mesh.h"

namespace hvsa::detail {

struct CoarseMesh {
  std::vector<Eigen::Vector3d> positions;
  std::vector<std::array<int, 3>> triangles;
  std::vector<int> regions;  ///< per triangle; empty: one region
};

struct FitToInputOptions {
  int rounds = 4;
  /// Weight of each coarse vertex's collapse quadric (a prior that keeps it
  /// on the input planes it absorbed), against the data term.
  double prior_weight = 0;
  /// The fit minimises the sum of |distance|^power (2: least squares;
  /// larger: closer to the largest distance, by reweighting).
  double power = 2;
  /// Match points only against triangles of their own region. Off by
  /// default: where the coarse region boundaries have moved off the input's,
  /// same-region matches are long and drag the mesh away from the input,
  /// while the error that counts (Hausdorff, RMS) takes the nearest point.
  bool by_region = false;
  std::function<void(double fraction)> progress;
};

/// Moves the vertices of `coarse` to bring it closer to the input, in both
/// directions of the distance: the input's vertices (weighted by a third of
/// their triangles' area) against their closest points on the coarse
/// triangles of their own region (`input_regions`, per input triangle;
/// empty: one region), and the corners, edge midpoints and centroid of each
/// coarse triangle against their closest points on the input (of its region
/// with `by_region`). Each round finds the closest points again and solves the
/// (reweighted, for power > 2) linear least squares for all vertices at
/// once, plus prior_weight × each vertex's quadric (`quadrics`, in the frame
/// centred on `centre`). A vertex whose move would turn a coarse triangle by
/// more than 60 degrees from the decimated mesh, or shrink it to zero area,
/// stays where it was. A step is halved until it lowers the energy without
/// raising the largest residual of any correspondence; when it cannot, the
/// fitting ends. Returns the rounds kept. Connectivity and regions are kept.
int fit_to_input(CoarseMesh& coarse, const Mesh& input, const std::vector<int>& input_regions,
                 const std::vector<Quadric>& quadrics, const Eigen::Vector3d& centre,
                 const FitToInputOptions& options);

}  // namespace hvsa::detail

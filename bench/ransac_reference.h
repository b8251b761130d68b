// The reference the hybrid approximation is compared with on annotated CAD
// parts: CGAL 5.5's Efficient RANSAC (Schnabel et al.) with all five shape
// types, run on points sampled from the faces, its shapes mapped back to the
// faces and scored against the ground truth. Its strongest configuration is
// what we compare against, so ransac_best sweeps its parameters and keeps the
// best. CGAL stays in the .cpp.
#pragma once
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "hvsa/mesh.h"
#include "hvsa/proxy.h"
#include "support/ground_truth.h"

namespace hvsa::bench {

/// Where the normal given to RANSAC with each sample comes from.
enum class SampleNormals {
  /// Barycentric blend of area-weighted vertex normals, each corner averaging
  /// only the faces within 30° of its own: near-true on curved patches, no
  /// blur across sharp edges. (Plain vertex normals, averaging every face
  /// around the vertex, were swept too and dropped: on the ABC nut, whose
  /// long CAD triangles reach across the flat faces from edge to edge, they
  /// tilted the planes' normals and scored worst in every configuration.)
  CreaseAware,
  Face,  ///< the face's own normal: exact on planes, faceted on curved patches
};

std::string_view sample_normals_name(SampleNormals normals);

struct RansacResult {
  std::vector<int> face_shape;                             ///< per face: shape index, −1 unassigned
  std::vector<std::optional<hvsa::ProxyType>> shape_type;  ///< Plane, Sphere, Cylinder, Cone, Torus
  hvsa::test::TruthScore score;
  double epsilon = 0;          ///< the chosen distance tolerance, as a fraction of the bbox diagonal
  double cluster_epsilon = 0;  ///< likewise
  double normal_threshold = 0;
  int min_points = 0;
  SampleNormals normals = SampleNormals::CreaseAware;
  int points = 0;              ///< samples actually drawn (at least one per face)
  int shapes = 0;
  double seconds = 0;          ///< of the chosen run (detection only)
  double sweep_seconds = 0;    ///< of the whole sweep
  int runs = 0;                ///< configurations tried
};

/// Samples `points` points on the faces (area-weighted, each face at least
/// one point, deterministic from `seed`), runs Efficient RANSAC with all five
/// shape types over a sweep of its parameters and of the sample normals,
/// maps each face to the shape of most of its points (unassigned points do
/// not vote; a face with no assigned point is −1), scores with
/// score_against_truth against (patch, patch_type) and returns the best by
/// type accuracy (ties: patch recovery). RANSAC's random source is reseeded
/// from `seed` before every run, so the result is reproducible. One line of
/// progress per configuration goes to stderr.
RansacResult ransac_best(const hvsa::Mesh& mesh, const std::vector<int>& patch,
                         const std::vector<hvsa::ProxyType>& patch_type, int points = 100000,
                         unsigned seed = 0);

}  // namespace hvsa::bench

// The state of a variational partition, shared by the flooding, the fitting,
// the seeding and the stepwise engine. All per-face data are flat arrays
// indexed by face. Each step that works on it has its own header.
#pragma once
#include <algorithm>
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "mesh/face_adjacency.h"
#include "vsa/flood_queue.h"
#include "detail/random.h"
#include "hvsa/approximate.h"
#include "mesh/face_data.h"
#include "proxies/plane.h"
#include "proxies/metric.h"
#include "proxies/proxy_types.h"

namespace hvsa::detail {

/// A region's proxy, with the L2,1 normal flip of paper §3 ("Modified
/// Metrics"): N is negated for the whole region when most of its area
/// disagrees with the proxy's outward normal (e.g. the inside of a hole).
struct RegionProxy {
  Proxy shape;
  bool flip = false;
  /// Fingerprint of the face set the proxy was last fitted to (0: none). A
  /// region whose faces did not change keeps its fit: fitting is
  /// deterministic, and late Lloyd iterations move few regions.
  std::uint64_t fitted_to = 0;
  /// Names this proxy for the error cache (0: not cached): a new id for
  /// every fit, kept while the region keeps the proxy.
  std::uint64_t id = 0;
  /// Fits in a row, each to nearly the faces of the one before, in which a
  /// costly type (ProxyTypeTraits::costly) was not tried because it had
  /// lost (or failed) before.
  int costly_skips = 0;
  /// The last costly fit tried for the region lost or failed.
  bool costly_lost = false;
};

/// Which proxy types a fit may choose in the current phase of progressive
/// partitioning (paper §3): the base type (planes) alone at first.
struct AllowedTypes {
  std::array<bool, kProxyTypes> type{true};
  bool operator[](ProxyType t) const { return type[static_cast<int>(t)]; }
  /// Whether any type beyond the base type is allowed (the hybrid phases).
  bool beyond_base() const { return std::find(type.begin() + 1, type.end(), true) != type.end(); }
};

struct VsaState {
  Options options;
  FaceData faces;
  FaceAdjacency adjacency;
  std::vector<int> component;  ///< per face
  /// Input polygons: a polygon cut into triangles is labelled as one piece,
  /// so results per input face stay exact (polygon[f] = its polygon; the
  /// triangles of polygon p are polygon_faces[polygon_offsets[p] .. [p+1])).
  std::vector<int> polygon, polygon_offsets, polygon_faces;
  int num_polygons = 0;
  std::vector<char> component_has_area;
  int num_components = 0;        ///< all, including zero-area ones
  int num_area_components = 0;   ///< those with positive area
  Random random{0};

  std::vector<int> label;        ///< per face: region id
  /// Labels the proxies were fitted to (beyond the planar phase): a region
  /// that lost or gained only a small part of its area since may start its
  /// refinement from its proxy (see fit_proxies).
  std::vector<int> fit_label;
  std::vector<RegionProxy> proxies;  ///< per region, local frame
  AllowedTypes allowed;              ///< of the current phase
  /// Each region keeps the type of its proxy and only refines it (the full
  /// mesh after a coarse copy chose the types, see multiresolution.h).
  bool keep_types = false;
  std::vector<Eigen::Vector3d> least_curvature;  ///< per vertex, filled when a type that needs it is first allowed
  std::vector<double> face_error;    ///< per face: error against its own proxy
  bool face_error_valid = false;     ///< face_error matches label and proxies
  std::vector<double> region_energy; ///< per region
  double energy = 0;

  std::vector<double> history;
  int iterations = 0;

  // Reused work space: no allocation per face in the hot loops.
  FloodQueue heap;
  std::vector<double> queued_error;
  std::vector<Eigen::Vector3d> plane_normal;  ///< flat copies for the planar flooding
  std::vector<double> plane_offset;
  std::vector<PlaneMoments> moments;
  std::vector<int> seeds;

  /// Errors of faces against fitted proxies, kept across Lloyd iterations
  /// (a region that was not refitted gives the same errors), by the proxy's
  /// id: kErrorSlots (id, error) pairs per face, most recent first, in one
  /// cache line per face (a lookup reads one line).
  static constexpr int kErrorSlots = 4;
  struct alignas(64) FaceErrors {
    std::uint64_t key[kErrorSlots] = {};
    double value[kErrorSlots] = {};
  };
  std::uint64_t next_proxy_id = 1;
  std::vector<FaceErrors> error_cache;

  int num_faces() const { return static_cast<int>(faces.size()); }
  std::span<const int> siblings(int f) const {
    const int p = polygon[f];
    return {polygon_faces.data() + polygon_offsets[p], polygon_faces.data() + polygon_offsets[p + 1]};
  }
  int num_proxies() const { return static_cast<int>(proxies.size()); }

  double error(int f, const RegionProxy& proxy) const;
  /// error(f, proxies[i]) through the cache above.
  double cached_error(int f, int i);
  void clear_error_cache() { error_cache.assign(faces.size(), FaceErrors{}); }
};

/// Error of face f against a proxy under the metric (VsaState::error
/// without the state: also for a mesh the engine does not hold).
double face_error(const FaceData& faces, Metric metric, int f, const RegionProxy& proxy);

/// Fills the state for a mesh: face data, adjacency, components, polygons.
/// \throw InputError when k does not fit the mesh (see approximate()).
void initialize(VsaState& s, const Mesh& mesh, const Options& options);

}  // namespace hvsa::detail

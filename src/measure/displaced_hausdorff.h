// The Hausdorff distance between a mesh and a displaced copy of it (the same
// triangles, moved vertices: a vertex projection), from their vertices and
// edge midpoints, as measure_distance reports it with no area samples, but
// with few closest-point queries. A sample's distance to the other surface is
// at most the length its point moved (the moved point lies on that surface
// when a face of positive area holds it), so samples are queried from the
// largest bound down until the bound falls below the largest distance found.
// The tolerance search measures every candidate so (tolerance_search.cpp).
#pragma once

#include <memory>

#include "hvsa/mesh.h"

namespace hvsa::detail {

class ClosestPoint;
struct OnSurface;
struct Samples;
struct Surface;

class DisplacedHausdorff {
 public:
  /// \throw InputError when `original` has no face of positive area.
  explicit DisplacedHausdorff(const Mesh& original);
  ~DisplacedHausdorff();

  /// measure_distance(original, moved, {.samples = 0}).hausdorff (the same
  /// samples and queries: equal up to the rounding of the last digit).
  /// \throw InputError when `moved` has no face of positive area;
  /// std::invalid_argument when its triangles are not the original's.
  double operator()(const Mesh& moved);

  /// Closest-point queries made by the last call (against both surfaces).
  std::size_t last_queries() const { return queries_; }

 private:
  const Mesh& original_;
  std::unique_ptr<Surface> surface_;
  std::unique_ptr<Samples> samples_;
  std::unique_ptr<OnSurface> on_original_;  // the original's vertices and edges on its surface
  std::unique_ptr<ClosestPoint> tree_;  // built when first needed, then kept
  std::size_t queries_ = 0;
};

}  // namespace hvsa::detail

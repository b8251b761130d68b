// The Hausdorff distance the remeshing tests measure with: hvsa's own
// measure_distance on 20,000 samples per surface.
#pragma once
#include "hvsa/distance.h"
#include "hvsa/mesh.h"

namespace hvsa::test {

inline double hausdorff(const Mesh& a, const Mesh& b) {
  DistanceOptions o;
  o.samples = 20000;
  return measure_distance(a, b, o).hausdorff;
}

}  // namespace hvsa::test

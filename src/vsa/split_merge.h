// Split and merge of regions in the stepwise engine (HybridVsa::split and
// HybridVsa::merge document the ids and frames).
#pragma once
#include "vsa/engine.h"

namespace hvsa::detail {

/// Whether some face of region a shares an edge with a face of region b.
bool adjacent(const VsaState& s, int a, int b);

/// Splits `region` into n connected parts: part 0 keeps its id, the others
/// become k .. k+n-2. Returns the energy change. \throw std::invalid_argument
double split_region(Engine& e, int region, int n);

/// Merges two adjacent regions into the smaller id; ids above the larger one
/// move down by one. Returns the energy change. \throw std::invalid_argument
double merge_regions(Engine& e, int a, int b);

}  // namespace hvsa::detail

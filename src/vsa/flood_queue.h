// The priority queue of the flooding: a 4-ary min-heap of (error, face,
// proxy) entries. Flooding pops every face once from a frontier of
// thousands of entries. Ties are broken by the packed key, so the order (and
// the partition) does not depend on the heap's layout.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "detail/quaternary_heap.h"

namespace hvsa::detail {

struct FloodEntry {
  double error;
  std::uint64_t key;  ///< face << 32 | proxy
};

struct FloodBefore {
  bool operator()(const FloodEntry& a, const FloodEntry& b) const {
    return a.error < b.error || (a.error == b.error && a.key < b.key);
  }
};

using FloodQueue = QuaternaryHeap<FloodEntry, FloodBefore>;

}  // namespace hvsa::detail

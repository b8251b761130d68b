// The priority queue of the flooding: a 4-ary min-heap of (error, face,
// proxy) entries. Flooding pops every face once from a frontier of
// thousands of entries, and the pop is most of its cost; four children per
// node halve the depth of a binary heap, and the four are adjacent in memory.
// Ties are broken by the packed key, so the order (and the partition) does
// not depend on the heap's layout.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace hvsa::detail {

struct FloodEntry {
  double error;
  std::uint64_t key;  ///< face << 32 | proxy
};

class FloodQueue {
 public:
  bool empty() const { return heap_.empty(); }
  std::size_t size() const { return heap_.size(); }
  void clear() { heap_.clear(); }

  void push(const FloodEntry& e) {
    std::size_t hole = heap_.size();
    heap_.push_back(e);
    while (hole > 0) {
      const std::size_t parent = (hole - 1) / 4;
      if (!before(e, heap_[parent])) break;
      heap_[hole] = heap_[parent];
      hole = parent;
    }
    heap_[hole] = e;
  }

  /// Removes and returns the entry of least (error, key).
  FloodEntry pop() {
    const FloodEntry top = heap_[0];
    const FloodEntry last = heap_.back();
    heap_.pop_back();
    const std::size_t n = heap_.size();
    if (n == 0) return top;
    std::size_t hole = 0;
    for (;;) {
      const std::size_t first = 4 * hole + 1;
      if (first >= n) break;
      std::size_t best = first;
      const std::size_t end = first + 4 < n ? first + 4 : n;
      for (std::size_t c = first + 1; c < end; ++c)
        if (before(heap_[c], heap_[best])) best = c;
      if (!before(heap_[best], last)) break;
      heap_[hole] = heap_[best];
      hole = best;
    }
    heap_[hole] = last;
    return top;
  }

 private:
  static bool before(const FloodEntry& a, const FloodEntry& b) {
    return a.error < b.error || (a.error == b.error && a.key < b.key);
  }
  std::vector<FloodEntry> heap_;
};

}  // namespace hvsa::detail

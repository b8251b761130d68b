// A 4-ary min-heap on a flat array. The pop is most of the cost of the
// greedy loops that use it (flooding, edge collapse); four children per node
// halve the depth of a binary heap, and the four sit in one or two cache
// lines. `Before` must be a strict total order (ties broken by a key), so
// the order of pops, and every result, does not depend on the layout.
#pragma once
#include <cstddef>
#include <vector>

namespace hvsa::detail {

template <typename Entry, typename Before>
class QuaternaryHeap {
 public:
  bool empty() const { return heap_.empty(); }
  std::size_t size() const { return heap_.size(); }
  void clear() { heap_.clear(); }
  void reserve(std::size_t n) { heap_.reserve(n); }

  void push(const Entry& e) {
    std::size_t hole = heap_.size();
    heap_.push_back(e);
    while (hole > 0) {
      const std::size_t parent = (hole - 1) / 4;
      if (!before_(e, heap_[parent])) break;
      heap_[hole] = heap_[parent];
      hole = parent;
    }
    heap_[hole] = e;
  }

  const Entry& top() const { return heap_[0]; }

  /// Removes and returns the least entry.
  Entry pop() {
    const Entry top = heap_[0];
    const Entry last = heap_.back();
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
        if (before_(heap_[c], heap_[best])) best = c;
      if (!before_(heap_[best], last)) break;
      heap_[hole] = heap_[best];
      hole = best;
    }
    heap_[hole] = last;
    return top;
  }

 private:
  std::vector<Entry> heap_;
  [[no_unique_address]] Before before_;
};

}  // namespace hvsa::detail

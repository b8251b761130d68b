// Grouping by a small integer key in compressed rows (a stable counting
// sort): the values of key k are values[offsets[k] .. offsets[k+1]), in the
// order they were emitted. Flat arrays, two passes, no allocation per key.
#pragma once
#include <cstddef>
#include <vector>

namespace hvsa::detail {

/// `emit_all(emit)` must call emit(key, value) for every pair, the same
/// pairs in the same order each time it is called (it is called twice).
template <class Offset, class Value, class EmitAll>
void group_by_key(std::size_t num_keys, EmitAll&& emit_all, std::vector<Offset>& offsets,
                  std::vector<Value>& values) {
  offsets.assign(num_keys + 1, 0);
  emit_all([&](std::size_t key, const Value&) { ++offsets[key + 1]; });
  for (std::size_t k = 0; k < num_keys; ++k) offsets[k + 1] += offsets[k];
  values.resize(static_cast<std::size_t>(offsets[num_keys]));
  std::vector<Offset> fill(offsets.begin(), offsets.end() - 1);
  emit_all([&](std::size_t key, const Value& value) { values[static_cast<std::size_t>(fill[key]++)] = value; });
}

}  // namespace hvsa::detail

// Flooding (CSAD04 §3.3, paper §2): seeds, then one priority queue grows
// every region from its seed by the error against its proxy.
#pragma once
#include <vector>

#include "vsa/vsa_state.h"

namespace hvsa::detail {

/// Seed face of each region: its face of smallest error density against its
/// proxy; `forced` entries >= 0 fix the seed of a proxy (new proxies).
void choose_seeds(VsaState& s, const std::vector<int>& forced);

/// CSAD04 flooding from s.seeds with a single priority queue; fills s.label.
void flood(VsaState& s);

}  // namespace hvsa::detail

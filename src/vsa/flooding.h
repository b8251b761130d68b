// Flooding (CSAD04 §3.3, paper §2): seeds, then one priority queue grows
// every region from its seed by the error against its proxy.
#pragma once
#include <span>
#include <vector>

#include "vsa/vsa_state.h"

namespace hvsa::detail {

/// Seed face of each region: its face of smallest error density against its
/// proxy; `forced` entries >= 0 fix the seed of a proxy (new proxies).
/// A non-empty `active` seeds only the regions it marks, from their own
/// faces (a local re-convergence, see Engine::judging); the others get -1.
void choose_seeds(VsaState& s, const std::vector<int>& forced, const std::vector<char>& active = {});

/// CSAD04 flooding from s.seeds with a single priority queue; fills s.label.
void flood(VsaState& s);

/// The same flooding of `faces` alone (one region being split), from the
/// seeds s.seeds (-1: none) of the proxies that share them; every other
/// face keeps its label and stops the flood.
void flood_within(VsaState& s, std::span<const int> faces);

}  // namespace hvsa::detail

// Initial seeds (paper §2): hierarchical, farthest (incremental) or random.
#pragma once
#include "vsa/vsa_state.h"

namespace hvsa::detail {

/// Proxies doubled each round, handed out in proportion to region error.
void seed_hierarchical(VsaState& s);
/// One new seed at a time, at the worst face of the worst region.
void seed_farthest(VsaState& s);
/// k random faces, every connected component with area getting one.
void seed_random(VsaState& s);

}  // namespace hvsa::detail

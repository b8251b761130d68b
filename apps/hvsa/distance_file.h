// The JSON form of a distance report, as `hvsa distance` prints it (between
// its "a", "b" and "seconds") and the Python module returns it.
#pragma once
#include <nlohmann/json.hpp>

#include "hvsa/distance.h"

namespace hvsa::cli {

/// "diagonal", "samples", "hausdorff", "a_to_b", "b_to_a", "rms", in that
/// order (ordered: the keys read top-down from inputs to results).
nlohmann::ordered_json distance_json(const DistanceReport& report);

}  // namespace hvsa::cli

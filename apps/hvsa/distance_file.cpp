#include "distance_file.h"

namespace hvsa::cli {
namespace {

nlohmann::ordered_json one_sided(const OneSidedDistance& d, double diagonal) {
  return {{"max", d.max},
          {"mean", d.mean},
          {"rms", d.rms},
          {"max_relative", d.max / diagonal},
          {"rms_relative", d.rms / diagonal}};
}

}  // namespace

nlohmann::ordered_json distance_json(const DistanceReport& r) {
  const double d = r.diagonal;
  return {{"diagonal", d},
          {"samples", {{"a", r.a_to_b.samples}, {"b", r.b_to_a.samples}}},
          {"hausdorff", {{"absolute", r.hausdorff}, {"relative", r.hausdorff / d}}},
          {"a_to_b", one_sided(r.a_to_b, d)},
          {"b_to_a", one_sided(r.b_to_a, d)},
          {"rms", {{"absolute", r.rms}, {"relative", r.rms / d}}}};
}

}  // namespace hvsa::cli

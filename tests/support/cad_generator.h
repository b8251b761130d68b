// Random CAD parts with ground truth, all five analytic types in each: the
// generator that the cones-and-tori issue asks for, shared by the tests and
// the benchmarks (bench/generated_parts). A part is a plate with a turned
// boss on one half and a chamfered hole through the other:
//  - plate [−2w, 2w] × [−w, w] × [0, t]: 6 planes;
//  - boss about (−w, 0): a concave torus fillet onto the plate top, a
//    cylinder, a chamfer (cone) narrowing upwards to a second cylinder, and
//    a spherical dome meeting that cylinder at a crease;
//  - hole about (w, 0): a chamfer (cone) from the top face, the bore
//    (cylinder) and, in some parts, a chamfer on the bottom face.
// Chamfer half-angles are drawn from [20°, 70°], every other dimension from
// a stated range, and the tessellation is anisotropic: the surfaces of
// revolution and the plate's sides are sampled `stretch` ∈ [1, 2.5] times
// more coarsely along their profile than across it, but a curved profile
// (the fillet's, the dome's) at most 15° per segment and a straight one in
// at least two segments (identifiable: see cad_generator.cpp). The same seed gives the
// same part on every platform (mt19937_64's output is standard; no
// std::*_distribution). Sizes: 13 or 14 patches, about 8k–20k faces.
#pragma once
#include <cstdint>
#include <string>

#include "support/cad_shapes.h"

namespace hvsa::test {

/// What random_cad_part drew, for reports.
struct CadPartParameters {
  double w, t;                    ///< plate half-width and thickness
  double boss_radius, fillet_radius, boss_height;
  double chamfer_deg, step_radius, step_height, dome_deg;  ///< dome_deg: the dome's polar half-angle
  double hole_radius, hole_chamfer_deg, hole_chamfer_radius;
  bool bottom_chamfer;
  double bottom_chamfer_deg, bottom_chamfer_radius;
  double res, stretch;
};

/// The parameters of part `seed` (as random_cad_part draws them).
CadPartParameters cad_part_parameters(std::uint64_t seed);

/// Part `seed`, named "part_<seed>". Patches, in order: plate bottom, plate
/// top, x = −2w, x = 2w, y = −w, y = w (planes), fillet (torus, orientation
/// −1), boss cylinder, boss chamfer (cone, apex above), step cylinder, dome
/// (sphere), hole chamfer (cone, −1), bore (cylinder, −1) and, when drawn,
/// the bottom chamfer (cone, −1). Closed, genus 1.
LabelledMesh random_cad_part(std::uint64_t seed);

/// The part with these parameters (\pre as cad_part_parameters draws them).
LabelledMesh cad_part(const CadPartParameters& p, const std::string& name);

}  // namespace hvsa::test

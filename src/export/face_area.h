// The area of a B-rep face on its surface.
#pragma once
#include <TopoDS_Face.hxx>

namespace hvsa::step_export {

/// ∬ |S_u × S_v| du dv over the face's (u, v) domain. On the elementary
/// surfaces (plane, cylinder, cone, sphere, torus), BRepGProp's adaptive
/// integration. On any other surface (a blend's pipe), Gauss–Legendre rules
/// along lines of constant v, over the parts of each inside the face's
/// loops: BRepGProp converges there to areas up to 5 % off a fine (u, v)
/// grid's (mech-holes-shark's pipe faces). Where loops cross themselves,
/// a part counts with its winding number, as in BRepGProp. Returns 0 for a
/// face without a surface or without area in (u, v).
double face_area(const TopoDS_Face& face);

}  // namespace hvsa::step_export

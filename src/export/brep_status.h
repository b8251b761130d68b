// What OpenCASCADE's B-rep check says of a face, in words for the report.
#pragma once
#include <BRepCheck_Analyzer.hxx>
#include <TopoDS_Face.hxx>
#include <string>

namespace hvsa::step_export {

/// The first problem the check finds on the face's wires, edges, vertices or
/// the face itself (the face's own status follows from its wires': a wire
/// that crosses itself makes the face unorientable, the wire says why), as
/// BRepCheck prints it ("BRepCheck_SelfIntersectingWire"); "in context" when
/// none of them holds one.
std::string first_status(const BRepCheck_Analyzer& analyzer, const TopoDS_Face& face);

}  // namespace hvsa::step_export

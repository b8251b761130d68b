#include "brep_status.h"

#include <BRepCheck.hxx>
#include <BRepCheck_Result.hxx>
#include <TopExp_Explorer.hxx>
#include <sstream>

namespace hvsa::step_export {

std::string first_status(const BRepCheck_Analyzer& analyzer, const TopoDS_Face& face) {
  for (TopAbs_ShapeEnum kind : {TopAbs_WIRE, TopAbs_EDGE, TopAbs_VERTEX, TopAbs_FACE})
    for (TopExp_Explorer x(face, kind); x.More(); x.Next()) {
      const Handle(BRepCheck_Result)& r = analyzer.Result(x.Current());
      if (r.IsNull()) continue;
      // Its own status, then (wires and edges) its status on the face.
      const bool in_context = kind != TopAbs_FACE && r->IsStatusOnShape(face);
      for (const BRepCheck_ListOfStatus* list : {&r->Status(), in_context ? &r->StatusOnShape(face) : nullptr})
        if (list)
          for (BRepCheck_Status status : *list)
            if (status != BRepCheck_NoError) {
              std::ostringstream name;
              BRepCheck::Print(status, name);
              std::string text = name.str();
              while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
              if (kind == TopAbs_WIRE) text += " of a wire";
              if (kind == TopAbs_EDGE) text += " of an edge";
              return text;
            }
    }
  return "in context";
}

}  // namespace hvsa::step_export

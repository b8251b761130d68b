#include "face_area.h"

#include <BRepGProp.hxx>
#include <BRepTools_WireExplorer.hxx>
#include <BRep_Tool.hxx>
#include <GProp_GProps.hxx>
#include <Geom2d_BSplineCurve.hxx>
#include <Geom2d_Curve.hxx>
#include <GeomAdaptor_Surface.hxx>
#include <Geom_BSplineSurface.hxx>
#include <Geom_Surface.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Edge.hxx>
#include <TopoDS_Wire.hxx>
#include <algorithm>
#include <array>
#include <cmath>
#include <utility>
#include <vector>

namespace hvsa::step_export {
namespace {

// Five-point Gauss–Legendre on [0, 1]: exact to degree 9.
constexpr std::array<double, 5> kNode = {0.04691007703066800, 0.23076534494715845, 0.5, 0.76923465505284155,
                                         0.95308992296933200};
constexpr std::array<double, 5> kWeight = {0.11846344252809454, 0.23931433524968324, 0.28444444444444444,
                                           0.23931433524968324, 0.11846344252809454};
// Three-point Gauss–Legendre on [0, 1]: exact to degree 5.
constexpr std::array<double, 3> kRowNode = {0.11270166537925831, 0.5, 0.88729833462074169};
constexpr std::array<double, 3> kRowWeight = {5.0 / 18, 8.0 / 18, 5.0 / 18};
// At least kMinRows and at most kMaxRows rows of the scan (equal ones
// beyond); pieces of a line across the face's whole u-extent; segments per
// pcurve that is not a polyline.
constexpr int kMinRows = 64;
constexpr int kMaxRows = 2048;
constexpr int kLinePieces = 8;
constexpr int kCurvePieces = 32;

bool elementary(GeomAbs_SurfaceType type) {
  return type == GeomAbs_Plane || type == GeomAbs_Cylinder || type == GeomAbs_Cone || type == GeomAbs_Sphere ||
         type == GeomAbs_Torus;
}

double adaptive_area(const TopoDS_Face& face) {
  GProp_GProps props;
  BRepGProp::SurfaceProperties(face, props, 1e-6);
  return props.Mass();
}

using Polygon = std::vector<gp_Pnt2d>;

// The face's loops in (u, v) as closed polygons: each pcurve's polyline
// spans (or kCurvePieces equal pieces), in the wire's order. Empty when a
// wire's edges do not connect into one loop.
std::vector<Polygon> uv_polygons(const TopoDS_Face& face) {
  std::vector<Polygon> polygons;
  for (TopExp_Explorer w(face, TopAbs_WIRE); w.More(); w.Next()) {
    Polygon polygon;
    int edges = 0, ordered = 0;
    for (TopExp_Explorer e(w.Current(), TopAbs_EDGE); e.More(); e.Next()) ++edges;
    for (BRepTools_WireExplorer e(TopoDS::Wire(w.Current()), face); e.More(); e.Next(), ++ordered) {
      const TopoDS_Edge& edge = e.Current();
      double first, last;
      const Handle(Geom2d_Curve) curve = BRep_Tool::CurveOnSurface(edge, face, first, last);
      if (curve.IsNull()) continue;
      std::vector<double> cuts{first};
      const auto spline = Handle(Geom2d_BSplineCurve)::DownCast(curve);
      if (spline && spline->Degree() == 1) {
        for (int i = 1; i <= spline->NbKnots(); ++i)
          if (spline->Knot(i) > first && spline->Knot(i) < last) cuts.push_back(spline->Knot(i));
      } else {
        for (int i = 1; i < kCurvePieces; ++i) cuts.push_back(first + (last - first) * i / kCurvePieces);
      }
      if (edge.Orientation() == TopAbs_REVERSED) {
        cuts.push_back(last);
        std::reverse(cuts.begin(), cuts.end());
        cuts.pop_back();
      }
      for (double t : cuts) polygon.push_back(curve->Value(t));
    }
    if (ordered != edges) return {};
    if (polygon.size() >= 3) polygons.push_back(std::move(polygon));
  }
  return polygons;
}

}  // namespace

double face_area(const TopoDS_Face& face) {
  TopLoc_Location location;
  const Handle(Geom_Surface) surface = BRep_Tool::Surface(face, location);
  if (surface.IsNull()) return 0;
  const GeomAdaptor_Surface evaluator(surface);  // caches a B-spline span by span
  if (elementary(evaluator.GetType())) return adaptive_area(face);
  // A scan: lines of constant v at Gauss nodes, each integrated over the
  // u-intervals inside the loops (weighted by their winding number), so
  // that the surface is evaluated inside the face only. Green's theorem
  // (BRepGProp's way) integrates from the edge of the face's box to its
  // loops, outside the face too: on mech-holes-shark's pipe faces that
  // gave areas 1-5 % off a fine (u, v) grid's, and moved with the edge
  // chosen. The rows break at the loops' vertices (between them, a line's
  // integral is smooth in v) and at the surface's knots.
  const std::vector<Polygon> polygons = uv_polygons(face);
  if (polygons.empty()) return adaptive_area(face);  // no loops to scan
  std::vector<double> breaks;
  double u_min = HUGE_VAL, u_max = -HUGE_VAL;
  for (const auto& polygon : polygons)
    for (const auto& p : polygon) {
      breaks.push_back(p.Y());
      u_min = std::min(u_min, p.X()), u_max = std::max(u_max, p.X());
    }
  std::sort(breaks.begin(), breaks.end());
  const double v_min = breaks.front(), v_max = breaks.back();
  if (!(v_max > v_min) || !(u_max > u_min)) return 0;
  for (int i = 1; i < kMinRows; ++i) breaks.push_back(v_min + (v_max - v_min) * i / kMinRows);
  if (evaluator.GetType() == GeomAbs_BSplineSurface) {
    const Handle(Geom_BSplineSurface) spline = evaluator.BSpline();
    for (int i = 1; i <= spline->NbVKnots(); ++i)
      if (spline->VKnot(i) > v_min && spline->VKnot(i) < v_max) breaks.push_back(spline->VKnot(i));
  }
  std::sort(breaks.begin(), breaks.end());
  breaks.erase(std::unique(breaks.begin(), breaks.end()), breaks.end());
  if (breaks.size() > std::size_t{kMaxRows} + 1) {
    breaks.resize(kMaxRows + 1);
    for (int i = 0; i <= kMaxRows; ++i) breaks[i] = v_min + (v_max - v_min) * i / kMaxRows;
  }
  std::vector<std::pair<double, int>> crossings;  // u, winding change
  double area = 0;
  for (std::size_t row = 0; row + 1 < breaks.size(); ++row) {
    const double row_height = breaks[row + 1] - breaks[row];
    for (int node = 0; node < 3; ++node) {
      const double v = breaks[row] + kRowNode[node] * row_height;
      crossings.clear();
      for (const auto& polygon : polygons)
        for (std::size_t i = 0; i < polygon.size(); ++i) {
          const gp_Pnt2d& a = polygon[i];
          const gp_Pnt2d& b = polygon[(i + 1) % polygon.size()];
          if ((a.Y() <= v) == (b.Y() <= v)) continue;
          const double u = a.X() + (v - a.Y()) / (b.Y() - a.Y()) * (b.X() - a.X());
          crossings.emplace_back(u, b.Y() < v ? 1 : -1);  // an anticlockwise loop goes down on its left
        }
      std::sort(crossings.begin(), crossings.end());
      double line = 0;
      int winding = 0;
      for (std::size_t c = 0; c + 1 < crossings.size(); ++c) {
        winding += crossings[c].second;
        const double u0 = crossings[c].first, u1 = crossings[c + 1].first;
        if (winding == 0 || u1 <= u0) continue;
        const int pieces = std::max(1, static_cast<int>(std::ceil(kLinePieces * (u1 - u0) / (u_max - u_min))));
        const double h = (u1 - u0) / pieces;
        double sum = 0;
        for (int k = 0; k < pieces; ++k)
          for (int i = 0; i < 5; ++i) {
            gp_Pnt p;
            gp_Vec du, dv;
            evaluator.D1(u0 + (k + kNode[i]) * h, v, p, du, dv);
            sum += kWeight[i] * du.Crossed(dv).Magnitude();
          }
        line += winding * sum * h;
      }
      area += kRowWeight[node] * line * row_height;
    }
  }
  return std::abs(area);
}

}  // namespace hvsa::step_export

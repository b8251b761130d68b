// The area of a B-rep face on a blend's pipe surface (export/face_area.h)
// against a quadrature of its exact (u, v) domain.
#include <BRepLib.hxx>
#include <BRep_Builder.hxx>
#include <GeomFill_Pipe.hxx>
#include <Geom2d_BSplineCurve.hxx>
#include <Geom_BSplineCurve.hxx>
#include <Geom_Surface.hxx>
#include <TColStd_Array1OfInteger.hxx>
#include <TColStd_Array1OfReal.hxx>
#include <TColgp_Array1OfPnt.hxx>
#include <TColgp_Array1OfPnt2d.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Edge.hxx>
#include <TopoDS_Face.hxx>
#include <TopoDS_Vertex.hxx>
#include <TopoDS_Wire.hxx>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <functional>
#include <vector>

#include "export/face_area.h"

namespace hvsa {
namespace {

// A ball of radius r rolled along a quadratic bend that goes on straight
// before v = 0, as the STEP export extends a blend's path: the path's
// curvature jumps at v = 0 from 0 to 0.5, and the area element
// |S_u × S_v| by up to 0.5 r of itself with it.
Handle(Geom_Surface) bent_pipe(double r) {
  TColgp_Array1OfPnt poles(1, 5);
  poles(1) = gp_Pnt(-2, 0, 0), poles(2) = gp_Pnt(-1, 0, 0), poles(3) = gp_Pnt(0, 0, 0);
  poles(4) = gp_Pnt(1, 0, 0), poles(5) = gp_Pnt(1, 1, 0);
  TColStd_Array1OfReal knots(1, 3);
  TColStd_Array1OfInteger mults(1, 3);
  knots(1) = -1, knots(2) = 0, knots(3) = 1;
  mults(1) = 3, mults(2) = 2, mults(3) = 3;
  Handle(Geom_BSplineCurve) path = new Geom_BSplineCurve(poles, knots, mults, 2);
  path->RemoveKnot(2, 1, 1e-12);  // a C1 joint
  GeomFill_Pipe pipe(path, r);
  pipe.Perform(1e-9, Standard_False, GeomAbs_C2, 11, 100);
  EXPECT_TRUE(pipe.IsDone());
  return pipe.Surface();
}

// A polyline pcurve (degree 1, the export's kind) through `points` on the
// surface, from vertex a to b, with its 3D curve built from it.
TopoDS_Edge polyline_edge(const Handle(Geom_Surface) & surface, const std::vector<gp_Pnt2d>& points,
                          const TopoDS_Vertex& a, const TopoDS_Vertex& b) {
  const int n = static_cast<int>(points.size());
  TColgp_Array1OfPnt2d poles(1, n);
  TColStd_Array1OfReal knots(1, n);
  TColStd_Array1OfInteger mults(1, n);
  for (int i = 0; i < n; ++i) poles(i + 1) = points[i], knots(i + 1) = i, mults(i + 1) = 1;
  mults(1) = mults(n) = 2;
  Handle(Geom2d_BSplineCurve) curve = new Geom2d_BSplineCurve(poles, knots, mults, 1);
  BRep_Builder builder;
  TopoDS_Edge e;
  builder.MakeEdge(e);
  builder.UpdateEdge(e, curve, surface, TopLoc_Location(), 1e-7);
  builder.Add(e, a.Oriented(TopAbs_FORWARD));
  builder.Add(e, b.Oriented(TopAbs_REVERSED));
  builder.Range(e, 0, n - 1);
  BRepLib::BuildCurve3d(e, 1e-7);
  return e;
}

// A closed loop through the corners, each side split into `per_side` spans.
TopoDS_Wire loop(const Handle(Geom_Surface) & surface, const std::vector<gp_Pnt2d>& corners, int per_side) {
  BRep_Builder builder;
  std::vector<TopoDS_Vertex> vertex(corners.size());
  for (std::size_t i = 0; i < corners.size(); ++i)
    builder.MakeVertex(vertex[i], surface->Value(corners[i].X(), corners[i].Y()), 1e-7);
  TopoDS_Wire w;
  builder.MakeWire(w);
  for (std::size_t i = 0; i < corners.size(); ++i) {
    const std::size_t j = (i + 1) % corners.size();
    const gp_Pnt2d a = corners[i], b = corners[j];
    std::vector<gp_Pnt2d> side;
    for (int k = 0; k <= per_side; ++k) side.emplace_back(a.XY() + (b.XY() - a.XY()) * (double(k) / per_side));
    builder.Add(w, polyline_edge(surface, side, vertex[i], vertex[j]));
  }
  w.Closed(Standard_True);
  return w;
}

// ∫ from a to b of f, by 10-point Gauss–Legendre on `pieces` equal pieces.
double integral(const std::function<double(double)>& f, double a, double b, int pieces) {
  static constexpr std::array<double, 5> x = {0.1488743389816312, 0.4333953941292472, 0.6794095682990244,
                                              0.8650633666889845, 0.9739065285171717};
  static constexpr std::array<double, 5> w = {0.2955242247147529, 0.2692667193099963, 0.2190863625159820,
                                              0.1494513491505806, 0.0666713443086881};
  const double h = (b - a) / pieces;
  double sum = 0;
  for (int p = 0; p < pieces; ++p) {
    const double mid = a + (p + 0.5) * h;
    for (int i = 0; i < 5; ++i) sum += w[i] * (f(mid - 0.5 * h * x[i]) + f(mid + 0.5 * h * x[i]));
  }
  return 0.5 * h * sum;
}

double element(const Handle(Geom_Surface) & s, double u, double v) {
  gp_Pnt p;
  gp_Vec du, dv;
  s->D1(u, v, p, du, dv);
  return du.Crossed(dv).Magnitude();
}

TEST(StepFaceArea, AHoledTrapezoidOnABentPipeIsItsSurfaceIntegral) {
  const Handle(Geom_Surface) s = bent_pipe(0.65);
  // The jump the rows must break at, inside the face.
  ASSERT_GT(std::abs(element(s, 0.6, 1e-9) / element(s, 0.6, -1e-9) - 1), 0.2);
  // A trapezoid across v = 0 (its slanted sides cut the rows at every v),
  // with a square hole straddling v = 0 too.
  const double v0 = -0.6, v1 = 0.7;
  auto left = [&](double v) { return 0.5 + 0.5 * (v - v0) / (v1 - v0); };
  auto right = [&](double v) { return 2.5 - 0.5 * (v - v0) / (v1 - v0); };
  BRep_Builder builder;
  TopoDS_Face face;
  builder.MakeFace(face, s, 1e-7);
  builder.Add(face, loop(s, {{left(v0), v0}, {right(v0), v0}, {right(v1), v1}, {left(v1), v1}}, 6));
  builder.Add(face, loop(s, {{1.3, -0.2}, {1.3, 0.2}, {1.7, 0.2}, {1.7, -0.2}}, 3));  // clockwise: a hole

  // The reference: row integrals over the exact domain, split at v = 0
  // and at the hole's rows.
  auto row = [&](double v) {
    const double whole = integral([&](double u) { return element(s, u, v); }, left(v), right(v), 16);
    if (v <= -0.2 || v >= 0.2) return whole;
    return whole - integral([&](double u) { return element(s, u, v); }, 1.3, 1.7, 4);
  };
  double reference = 0;
  for (auto [a, b] : {std::pair{v0, -0.2}, {-0.2, 0.0}, {0.0, 0.2}, {0.2, v1}}) reference += integral(row, a, b, 16);


  const double area = step_export::face_area(face);
  EXPECT_NEAR(area, reference, 1e-7 * reference);
  // Reversed (the export reverses a face whose region faces away from ∂u × ∂v).
  EXPECT_NEAR(step_export::face_area(TopoDS::Face(face.Reversed())), reference, 1e-7 * reference);
  // The hole counts: without it the face is larger by the square's area.
  TopoDS_Face solid;
  builder.MakeFace(solid, s, 1e-7);
  builder.Add(solid, loop(s, {{left(v0), v0}, {right(v0), v0}, {right(v1), v1}, {left(v1), v1}}, 6));
  const double square = integral(
      [&](double v) { return integral([&](double u) { return element(s, u, v); }, 1.3, 1.7, 4); }, -0.2, 0.2, 8);
  EXPECT_NEAR(step_export::face_area(solid), reference + square, 1e-7 * reference);
}

}  // namespace
}  // namespace hvsa

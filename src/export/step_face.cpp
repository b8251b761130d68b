#include "step_face.h"

#include "brep_status.h"
#include "face_area.h"
#include "triangles_outline.h"
#include "seam_path.h"
#include "trim_points.h"
#include "uv_loops.h"

#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepCheck_Analyzer.hxx>
#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <Geom2d_BSplineCurve.hxx>
#include <Geom2d_Line.hxx>
#include <Geom_BSplineCurve.hxx>
#include <Standard_Failure.hxx>
#include <TColStd_Array1OfInteger.hxx>
#include <TColStd_Array1OfReal.hxx>
#include <TColgp_Array1OfPnt.hxx>
#include <TColgp_Array1OfPnt2d.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Edge.hxx>
#include <TopoDS_Vertex.hxx>
#include <TopoDS_Wire.hxx>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>

namespace hvsa::step_export {
namespace {

gp_Pnt pnt(const Eigen::Vector3d& p) { return gp_Pnt(p.x(), p.y(), p.z()); }

class FaceBuilder {
 public:
  /// `adaptive`: chains are simplified by shared.trim_tolerance where it is
  /// set (never below `trim_tolerance`), else by `trim_tolerance` alone.
  FaceBuilder(const Mesh& mesh, const FramedSurface& s, double diagonal, double trim_tolerance,
              SharedTopology& shared, bool adaptive)
      : mesh_(mesh), s_(s), floor_(1e-7 * diagonal), trim_tolerance_(trim_tolerance), adaptive_(adaptive),
        shared_(shared) {}

  TopoDS_Vertex vertex(int id) {
    auto it = shared_.vertices.find(id);
    if (it != shared_.vertices.end()) return it->second;
    TopoDS_Vertex v;
    builder_.MakeVertex(v, pnt(mesh_.positions[id]), floor_);
    shared_.vertices.emplace(id, v);
    return v;
  }

  // Degree-1 edges through the chain's points, their pcurves through their
  // parameters, parametrised by chord length along the chain; the region
  // across adds its own pcurves to the same edges, used reversed. In the
  // chain's order.
  std::vector<TopoDS_Edge> chain_edges(UvChain c) {
    std::vector<int> reversed_ids(c.ids.rbegin(), c.ids.rend());
    const bool reversed = reversed_ids < c.ids;
    if (reversed) {
      c.ids = reversed_ids;
      std::reverse(c.xyz.begin(), c.xyz.end());
      std::reverse(c.uv.begin(), c.uv.end());
    }
    std::vector<gp_Pnt> p;
    std::vector<gp_Pnt2d> q;
    std::vector<double> t;
    for (std::size_t i = 0; i < c.xyz.size(); ++i) {
      const double step = p.empty() ? 0 : c.xyz[i].Distance(p.back());
      if (!p.empty() && !(step > 1e-14 * (1 + t.back()))) {
        if (i + 1 == c.xyz.size()) q.back() = c.uv[i];  // keep the exact closing parameters
        continue;
      }
      t.push_back(p.empty() ? 0 : t.back() + step);
      p.push_back(c.xyz[i]), q.push_back(c.uv[i]);
    }
    if (p.size() < 2) throw Standard_Failure("a boundary chain of zero length");
    auto it = shared_.edges.find(c.ids);
    std::vector<TopoDS_Edge> out;
    if (it == shared_.edges.end()) {
      double tolerance = trim_tolerance_;
      if (adaptive_ && !shared_.trim_tolerance.empty()) {
        tolerance = shared_.trim_tolerance[c.ids.front()];
        for (int id : c.ids) tolerance = std::min(tolerance, shared_.trim_tolerance[id]);
        tolerance = std::max(tolerance, trim_tolerance_);
      }
      const std::vector<int> kept = kept_points(p, c.ids.front() == c.ids.back(), tolerance);
      keep(kept, p, q, t);
      SharedTopology::Edge se;
      const std::vector<int> cuts = piece_cuts(static_cast<int>(p.size()));
      TopoDS_Vertex v0 = vertex(c.ids.front());
      for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
        TopoDS_Vertex v1;
        if (i + 2 == cuts.size()) {
          v1 = vertex(c.ids.back());
        } else {
          builder_.MakeVertex(v1, p[cuts[i + 1]], floor_);
        }
        const int a = cuts[i], b = cuts[i + 1] + 1;
        const TopoDS_Edge e = edge({p.begin() + a, p.begin() + b}, {q.begin() + a, q.begin() + b}, {},
                                   {t.begin() + a, t.begin() + b}, v0, v1);
        se.pieces.push_back(e);
        se.tolerance.push_back(BRep_Tool::Tolerance(e));
        v0 = v1;
      }
      se.knots = t;
      se.kept = kept;
      out = se.pieces;
      shared_.edges[c.ids] = std::move(se);
      shared_.made.push_back(c.ids);
    } else {
      SharedTopology::Edge& se = it->second;
      if (se.kept.empty() || se.kept.back() + 1 != static_cast<int>(p.size()))
        throw Standard_Failure("a shared chain differs from its neighbour's");
      keep(se.kept, p, q, t);
      const std::vector<int> cuts = piece_cuts(static_cast<int>(p.size()));
      for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
        const int a = cuts[i], b = cuts[i + 1] + 1;
        add_pcurve(se.pieces[i], {p.begin() + a, p.begin() + b}, {q.begin() + a, q.begin() + b},
                   {se.knots.begin() + a, se.knots.begin() + b}, se.tolerance[i]);
        shared_.touched.push_back(se.pieces[i]);
      }
      out = se.pieces;
    }
    if (reversed) {
      std::reverse(out.begin(), out.end());
      for (auto& e : out) e = TopoDS::Edge(e.Reversed());
    }
    return out;
  }

  // The seam edge from vertex a to b of a band: a straight pcurve (ua, va) ->
  // (ub, vb) for the reversed use and one period on for the forward use; the
  // 3D curve follows the surface between the two mesh vertices.
  // `path`: the pcurve of the reversed use, a polyline from a to b (two
  // points: straight).
  TopoDS_Edge seam_edge(int a, int b, const std::vector<gp_Pnt2d>& path, double du, double dv) {
    return seam_edge(pnt(mesh_.positions[a]), vertex(a), pnt(mesh_.positions[b]), vertex(b), path, du, dv);
  }

  TopoDS_Edge seam_edge(const gp_Pnt& pa, const TopoDS_Vertex& va, const gp_Pnt& pb, const TopoDS_Vertex& vb,
                        const std::vector<gp_Pnt2d>& path, double du, double dv) {
    const int segments = static_cast<int>(path.size()) - 1;
    const int per = std::max(1, 64 / segments);  // samples per segment
    std::vector<gp_Pnt> p;
    std::vector<gp_Pnt2d> q, q_forward;
    std::vector<double> t;
    for (int j = 0; j < segments; ++j)
      for (int i = 0; i < per || (j + 1 == segments && i == per); ++i) {
        const double s = double(i) / per;
        const gp_Pnt2d uv(path[j].XY() * (1 - s) + path[j + 1].XY() * s);
        const bool first = j == 0 && i == 0, last = j + 1 == segments && i == per;
        p.push_back(first ? pa : last ? pb : s_.surface->Value(uv.X(), uv.Y()));
        q.push_back(uv);
        q_forward.emplace_back(uv.X() + du, uv.Y() + dv);
        t.push_back((j + s) / segments);
      }
    return edge(p, q_forward, q, t, va, vb);
  }

  // A sphere's pole or a cone's apex inside a region: the seam from the
  // loop's vertex a (ua, va) up to the pole at v = vp, and the degenerate
  // edge along v = vp from ua + du back to ua. Returns {seam, degenerate}.
  std::pair<TopoDS_Edge, TopoDS_Edge> pole_edges(int a, gp_Pnt2d from, double vp, double du) {
    const gp_Pnt pole = s_.surface->Value(from.X(), vp);
    TopoDS_Vertex v;
    builder_.MakeVertex(v, pole, floor_);
    const TopoDS_Edge seam =
        seam_edge(pnt(mesh_.positions[a]), vertex(a), pole, v, {from, gp_Pnt2d(from.X(), vp)}, du, 0);
    TopoDS_Edge d;
    builder_.MakeEdge(d);
    builder_.Add(d, v.Oriented(TopAbs_FORWARD));
    builder_.Add(d, v.Oriented(TopAbs_REVERSED));
    Handle(Geom2d_Line) line = new Geom2d_Line(gp_Pnt2d(from.X() + du, vp), gp_Dir2d(du > 0 ? -1 : 1, 0));
    builder_.UpdateEdge(d, line, s_.surface, TopLoc_Location(), BRep_Tool::Tolerance(v));
    builder_.Range(d, 0, std::abs(du));
    builder_.Degenerated(d, Standard_True);
    builder_.UpdateVertex(v, std::max(BRep_Tool::Tolerance(v), BRep_Tool::Tolerance(seam)));
    return {seam, d};
  }

  TopoDS_Face face(const std::vector<std::vector<TopoDS_Edge>>& wires) {
    TopoDS_Face f;
    builder_.MakeFace(f, s_.surface, floor_);
    for (const auto& edges : wires) {
      TopoDS_Wire w;
      builder_.MakeWire(w);
      for (const auto& e : edges) builder_.Add(w, e);
      w.Closed(Standard_True);
      builder_.Add(f, w);
    }
    return f;
  }

  // The edges of a closed (u, v) polyline of this face alone (an outline:
  // no neighbour shares them), its points on the surface, simplified by the
  // trim tolerance and cut as a chain's are.
  std::vector<TopoDS_Edge> loop_edges(const std::vector<gp_Pnt2d>& loop) {
    std::vector<gp_Pnt> p;
    std::vector<gp_Pnt2d> q;
    for (const gp_Pnt2d& uv : loop) p.push_back(s_.surface->Value(uv.X(), uv.Y())), q.push_back(uv);
    p.push_back(p.front()), q.push_back(q.front());
    std::vector<double> t{0.0};
    for (std::size_t i = 1; i < p.size(); ++i) t.push_back(t.back() + p[i].Distance(p[i - 1]));
    const std::vector<int> kept = kept_points(p, true, trim_tolerance_);
    keep(kept, p, q, t);
    for (std::size_t i = 1; i < t.size(); ++i)
      if (!(t[i] > t[i - 1])) throw Standard_Failure("an outline with a repeated point");
    const std::vector<int> cuts = piece_cuts(static_cast<int>(p.size()));
    TopoDS_Vertex first;
    builder_.MakeVertex(first, p.front(), floor_);
    TopoDS_Vertex v0 = first;
    std::vector<TopoDS_Edge> out;
    for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
      TopoDS_Vertex v1 = first;
      if (i + 2 != cuts.size()) builder_.MakeVertex(v1, p[cuts[i + 1]], floor_);
      const int a = cuts[i], b = cuts[i + 1] + 1;
      out.push_back(edge({p.begin() + a, p.begin() + b}, {q.begin() + a, q.begin() + b}, {},
                         {t.begin() + a, t.begin() + b}, v0, v1));
      v0 = v1;
    }
    return out;
  }

  double max_edge_tolerance() const { return max_tol_; }

 private:
  static void keep(const std::vector<int>& kept, std::vector<gp_Pnt>& p, std::vector<gp_Pnt2d>& q,
                   std::vector<double>& t) {
    for (std::size_t j = 0; j < kept.size(); ++j) p[j] = p[kept[j]], q[j] = q[kept[j]], t[j] = t[kept[j]];
    p.resize(kept.size()), q.resize(kept.size()), t.resize(kept.size());
  }

  TopoDS_Edge edge(const std::vector<gp_Pnt>& p, const std::vector<gp_Pnt2d>& q,
                   const std::vector<gp_Pnt2d>& q_reversed, const std::vector<double>& t,
                   const TopoDS_Vertex& v0, const TopoDS_Vertex& v1) {
    const int n = static_cast<int>(p.size());
    TColgp_Array1OfPnt poles(1, n);
    TColgp_Array1OfPnt2d poles2(1, n), poles2r(1, n);
    TColStd_Array1OfReal knots(1, n);
    TColStd_Array1OfInteger mults(1, n);
    for (int i = 0; i < n; ++i) {
      poles.SetValue(i + 1, p[i]);
      poles2.SetValue(i + 1, q[i]);
      if (!q_reversed.empty()) poles2r.SetValue(i + 1, q_reversed[i]);
      knots.SetValue(i + 1, t[i]);
      mults.SetValue(i + 1, (i == 0 || i == n - 1) ? 2 : 1);
    }
    Handle(Geom_BSplineCurve) c3 = new Geom_BSplineCurve(poles, knots, mults, 1);
    Handle(Geom2d_BSplineCurve) c2 = new Geom2d_BSplineCurve(poles2, knots, mults, 1);
    double dev = deviation(p, q);
    if (!q_reversed.empty()) dev = std::max(dev, deviation(p, q_reversed));
    const double tol = std::max(1.5 * dev, floor_);
    TopoDS_Edge e;
    builder_.MakeEdge(e, c3, tol);
    builder_.Add(e, v0.Oriented(TopAbs_FORWARD));
    builder_.Add(e, v1.Oriented(TopAbs_REVERSED));
    if (q_reversed.empty()) {
      builder_.UpdateEdge(e, c2, s_.surface, TopLoc_Location(), tol);
    } else {
      Handle(Geom2d_BSplineCurve) c2r = new Geom2d_BSplineCurve(poles2r, knots, mults, 1);
      builder_.UpdateEdge(e, c2, c2r, s_.surface, TopLoc_Location(), tol);
    }
    builder_.Range(e, t.front(), t.back());
    note_tolerance(e, tol);
    return e;
  }

  // The second region's pcurve on an edge the first one made.
  void add_pcurve(const TopoDS_Edge& e, const std::vector<gp_Pnt>& p, const std::vector<gp_Pnt2d>& q,
                  const std::vector<double>& t, double& tolerance) {
    const int n = static_cast<int>(q.size());
    TColgp_Array1OfPnt2d poles2(1, n);
    TColStd_Array1OfReal knots(1, n);
    TColStd_Array1OfInteger mults(1, n);
    for (int i = 0; i < n; ++i) {
      poles2.SetValue(i + 1, q[i]);
      knots.SetValue(i + 1, t[i]);
      mults.SetValue(i + 1, (i == 0 || i == n - 1) ? 2 : 1);
    }
    Handle(Geom2d_BSplineCurve) c2 = new Geom2d_BSplineCurve(poles2, knots, mults, 1);
    tolerance = std::max(tolerance, std::max(1.5 * deviation(p, q), floor_));
    builder_.UpdateEdge(e, c2, s_.surface, TopLoc_Location(), tolerance);
    builder_.Range(e, t.front(), t.back());
    note_tolerance(e, tolerance);
  }

  // The distance between the 3D polyline and the surface along the pcurve
  // (the mesh's deviation from the proxy), which the edge's tolerance covers.
  double deviation(const std::vector<gp_Pnt>& p, const std::vector<gp_Pnt2d>& uv) const {
    double dev = 0;
    for (std::size_t i = 0; i + 1 < p.size(); ++i)
      for (double s : {0.0, 0.25, 0.5, 0.75, 1.0}) {
        const gp_Pnt a(p[i].XYZ() * (1 - s) + p[i + 1].XYZ() * s);
        const gp_Pnt2d b(uv[i].XY() * (1 - s) + uv[i + 1].XY() * s);
        dev = std::max(dev, a.Distance(s_.surface->Value(b.X(), b.Y())));
      }
    return dev;
  }

  // Its vertices as tolerant as the edge.
  void note_tolerance(const TopoDS_Edge& e, double tol) {
    for (TopExp_Explorer x(e, TopAbs_VERTEX); x.More(); x.Next()) {
      const TopoDS_Vertex& v = TopoDS::Vertex(x.Current());
      if (tol * 1.01 > BRep_Tool::Tolerance(v)) builder_.UpdateVertex(v, tol * 1.01);
    }
    max_tol_ = std::max(max_tol_, tol);
  }

  // Where a chain of n kept points is cut into edges: indices 0 .. n - 1,
  // the pieces as even as they can be, each at most kSpansPerEdge spans.
  static std::vector<int> piece_cuts(int n) {
    const int spans = n - 1;
    const int pieces = (spans + SharedTopology::kSpansPerEdge - 1) / SharedTopology::kSpansPerEdge;
    std::vector<int> cuts;
    for (int i = 0; i <= pieces; ++i) cuts.push_back(static_cast<int>(static_cast<long>(spans) * i / pieces));
    return cuts;
  }

  const Mesh& mesh_;
  const FramedSurface& s_;
  double floor_;
  double trim_tolerance_;
  bool adaptive_;
  SharedTopology& shared_;
  BRep_Builder builder_;
  double max_tol_ = 0;
};

// The u where the polyline `path` first passes height v (interpolated on
// its first segment that spans v); `fallback` when none does.
double seam_u_at(const std::vector<gp_Pnt2d>& path, double v, double fallback) {
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const double v0 = path[i].Y(), v1 = path[i + 1].Y();
    if ((v - v0) * (v - v1) > 0 || v0 == v1) continue;
    return path[i].X() + (path[i + 1].X() - path[i].X()) * (v - v0) / (v1 - v0);
  }
  return fallback;
}

// The region's triangles in (u, v), three corners each, unwrapped about
// (u_ref, v_ref); empty, with `problem` set, when a triangle spans half a
// period (the region wraps around the surface) or beyond
// kMaxOutlineTriangles (the exact union's cost).
constexpr std::size_t kMaxOutlineTriangles = 200000;
// Beyond this share of its (u, v) area turned over, a trimmed region's face
// is checked against its outline, and replaced by it when their areas
// differ by more than kFoldedAreaGap (a noisy region's few tiny folds are
// below both).
constexpr double kFoldedShare = 0.01;
constexpr double kFoldedAreaGap = 0.02;
std::vector<Eigen::Vector2d> region_corners(const Mesh& mesh, const FramedSurface& s, std::span<const int> triangles,
                                            double u_ref, double v_ref, std::string& problem) {
  if (triangles.size() > kMaxOutlineTriangles) {
    problem = "too many triangles for an outline";
    return {};
  }
  std::map<int, Eigen::Vector2d> uv;  // each vertex's parameters once
  std::vector<Eigen::Vector2d> corners;
  corners.reserve(3 * triangles.size());
  for (int t : triangles) {
    for (int j = 0; j < 3; ++j) {
      const int v = mesh.triangles[t][j];
      auto it = uv.find(v);
      if (it == uv.end()) {
        const gp_Pnt2d raw = s.parameters(mesh.positions[v]);
        it = uv.emplace(v, Eigen::Vector2d(unwrap(raw.X(), u_ref, s.u_period), unwrap(raw.Y(), v_ref, s.v_period)))
                 .first;
      }
      corners.push_back(it->second);
    }
    for (int j = 0; j < 3; ++j) {
      const Eigen::Vector2d d = (corners[corners.size() - 3 + j] - corners[corners.size() - 3 + (j + 1) % 3]).cwiseAbs();
      if ((s.u_period > 0 && d.x() > 0.5 * s.u_period) || (s.v_period > 0 && d.y() > 0.5 * s.v_period)) {
        problem = "the region wraps around the surface";
        return {};
      }
    }
  }
  return corners;
}

// The face bounded by the outline of the region's triangles (see
// triangles_outline.h); none, with `problem` extended, when there is no
// outline or its face fails the B-rep check.
std::optional<RegionFace> outline_face(const Mesh& mesh, const FramedSurface& s, std::span<const int> triangles,
                                       double u_ref, double v_ref, double diagonal, double trim_tolerance,
                                       SharedTopology& shared, std::string& problem) {
  try {
    std::string why;
    const std::vector<Eigen::Vector2d> corners = region_corners(mesh, s, triangles, u_ref, v_ref, why);
    const TrianglesOutline outline = corners.empty() ? TrianglesOutline{} : triangles_outline(corners);
    if (!why.empty() || !outline.problem.empty()) {
      problem += "; " + (why.empty() ? outline.problem : why);
      return std::nullopt;
    }
    // Simplified by the trim tolerance, then (when loops simplified apart
    // cut across each other) with every point.
    std::string status;
    for (const double tolerance : {trim_tolerance, 0.0}) {
      FaceBuilder fb(mesh, s, diagonal, tolerance, shared, false);
      std::vector<std::vector<TopoDS_Edge>> wires;
      for (const auto& loop : outline.loops) {
        std::vector<gp_Pnt2d> q;
        for (const Eigen::Vector2d& x : loop) q.emplace_back(x.x(), x.y());
        wires.push_back(fb.loop_edges(q));
      }
      RegionFace out;
      out.face = fb.face(wires);
      const BRepCheck_Analyzer analyzer(out.face);
      if (analyzer.IsValid()) {
        out.outlined = true;
        out.outline_share = outline.kept_share;
        out.edge_tolerance = fb.max_edge_tolerance();
        return out;
      }
      status = first_status(analyzer, out.face);
    }
    problem += "; its outline fails BRepCheck (" + status + ")";
  } catch (const Standard_Failure& e) {
    problem += std::string("; outline: ") + (e.GetMessageString() ? e.GetMessageString() : "OpenCASCADE failure");
  }
  return std::nullopt;
}

// The share of the region's (u, v) area in triangles turned over against
// the rest: where the triangles fold over each other on the surface.
double folded_share(const Mesh& mesh, const FramedSurface& s, std::span<const int> triangles, double u_ref,
                    double v_ref) {
  std::string problem;
  const std::vector<Eigen::Vector2d> c = region_corners(mesh, s, triangles, u_ref, v_ref, problem);
  double plus = 0, minus = 0;
  for (std::size_t t = 0; t + 2 < c.size(); t += 3) {
    const Eigen::Vector2d a = c[t + 1] - c[t], b = c[t + 2] - c[t];
    const double area = 0.5 * (a.x() * b.y() - a.y() * b.x());
    (area > 0 ? plus : minus) += std::abs(area);
  }
  return plus + minus > 0 ? std::min(plus, minus) / (plus + minus) : 0.0;
}

// Trims by the loops; throws Standard_Failure (with the reason) when it cannot.
RegionFace trimmed_face(const Mesh& mesh, const FramedSurface& s, const RegionBoundary& boundary,
                        std::span<const int> triangles, double u_ref, double v_ref, int outward, double diagonal,
                        double trim_tolerance, SharedTopology& shared, bool untangle) {
  FaceBuilder fb(mesh, s, diagonal, trim_tolerance, shared, !untangle);
  LoopProjector projector(mesh, s, untangle);
  std::vector<UvLoop> loops;
  for (const Loop& loop : boundary.loops) loops.push_back(projector.project(loop, u_ref, v_ref));
  projector.split_pinches(loops);
  // Region on the left of its loops seen from its outward normal: on the
  // left in (u, v) when that is the surface's normal.
  if (outward < 0)
    for (auto& l : loops) l.reverse();
  std::vector<int> plus, minus, flat;
  for (std::size_t i = 0; i < loops.size(); ++i) {
    const auto& l = loops[i];
    if (l.v_winding != 0 || std::abs(l.u_winding) > 1)
      throw Standard_Failure("a boundary loop winds around the surface's second parameter");
    (l.u_winding > 0 ? plus : l.u_winding < 0 ? minus : flat).push_back(static_cast<int>(i));
  }
  std::vector<std::vector<TopoDS_Edge>> wires;
  auto add_loop = [&](const UvLoop& l, std::vector<TopoDS_Edge>& edges) {
    for (const auto& c : l.chains)
      for (const TopoDS_Edge& e : fb.chain_edges(c)) edges.push_back(e);
  };
  if (plus.empty() && minus.empty()) {
    // Outer loop anticlockwise, holes clockwise.
    std::size_t outer = 0;
    for (std::size_t i = 1; i < loops.size(); ++i)
      if (std::abs(loops[i].area) > std::abs(loops[outer].area)) outer = i;
    // Clockwise: the region is outside its loops, the rest of a closed
    // surface (a sphere less a cap), which needs the surface's own bounds.
    if (loops[outer].area < 0)
      throw Standard_Failure("the region lies outside its boundary loops (the rest of the surface)");
    for (std::size_t i = 0; i < loops.size(); ++i) {
      // A hole that runs anticlockwise inside the outer loop: the region's
      // triangles fold over an island there (a loose fit turns the island's
      // projection over), so they cover it, and so does the face.
      if (i != outer && loops[i].area > 0) {
        if (!encloses(loops[outer], centroid(loops[i]))) throw Standard_Failure("a hole loop runs anticlockwise");
        continue;
      }
      wires.emplace_back();
      add_loop(loops[i], wires.back());
    }
  } else if (plus.size() == 1 && minus.size() == 1) {
    // A band around the surface: one wire, the lower loop forward, a seam
    // up, the upper loop backward, the seam down.
    if (loops[plus[0]].mean_v > loops[minus[0]].mean_v)
      throw Standard_Failure("the region lies outside the band between its loops");
    UvLoop& lower = loops[plus[0]];
    UvLoop& up0 = loops[minus[0]];
    // The upper loop starts at its chain start nearest in u to the lower's start.
    auto nearest_upper = [&](const gp_Pnt2d& p) {
      std::size_t best = 0;
      double best_du = 1e300;
      for (std::size_t j = 0; j < up0.chains.size(); ++j) {
        const double du = std::abs(unwrap(up0.chains[j].uv.front().X(), p.X(), s.u_period) - p.X());
        if (du < best_du) best_du = du, best = j;
      }
      return best;
    };
    // The seam starts where it crosses no hole.
    std::vector<const UvLoop*> holes;
    for (int i : flat) holes.push_back(&loops[i]);
    const std::optional<std::size_t> free = free_seam_start(lower, [&](const gp_Pnt2d& p) {
      const gp_Pnt2d q = up0.chains[nearest_upper(p)].uv.front();
      return gp_Pnt2d(unwrap(q.X(), p.X(), s.u_period), unwrap(q.Y(), p.Y(), s.v_period));
    }, holes, {&lower, &up0}, s.u_period);
    // Where both loops have a chain start at one vertex (the region touches
    // itself across the band there), the band is cut open at it and needs no
    // seam: the lower loop from it, then the upper from it one period on.
    std::optional<std::pair<std::size_t, std::size_t>> pinch;
    for (std::size_t m = 0; m < lower.chains.size() && !pinch; ++m)
      for (std::size_t j = 0; j < up0.chains.size() && !pinch; ++j)
        if (lower.chains[m].ids.front() == up0.chains[j].ids.front()) pinch = {m, j};
    rotate(lower, pinch ? pinch->first : free.value_or(0));
    const gp_Pnt2d a = lower.chains.front().uv.front();
    const int ia = lower.chains.front().ids.front();
    const std::size_t best = pinch ? pinch->second : nearest_upper(a);
    Loop rotated;
    for (std::size_t j = 0; j < up0.chains.size(); ++j) {
      Chain c{up0.chains[(best + j) % up0.chains.size()].ids};
      rotated.chains.push_back(c);
    }
    const gp_Pnt2d b_raw = up0.chains[best].uv.front();
    UvLoop upper = projector.project(rotated, a.X() + s.u_period, unwrap(b_raw.Y(), a.Y(), s.v_period));
    const gp_Pnt2d b = upper.chains.front().uv.front();  // one period on
    const int ib = upper.chains.front().ids.front();
    const double du = lower.chains.back().uv.back().X() - a.X();  // + one period
    wires.emplace_back();
    auto& w = wires.back();
    add_loop(lower, w);
    const gp_Pnt2d to(b.X() - du, b.Y());
    // No straight seam is clear: one along the region's inner edges.
    const std::vector<gp_Pnt2d> path = free || pinch ? std::vector<gp_Pnt2d>{a, to}
                                                     : inner_seam(mesh, s, boundary, triangles, ia, ib, a, to);
    if (pinch) {
      add_loop(upper, w);
    } else {
      const TopoDS_Edge seam = fb.seam_edge(ia, ib, path, du, 0);
      w.push_back(seam);
      add_loop(upper, w);
      w.push_back(TopoDS::Edge(seam.Reversed()));
    }
    for (int i : flat) {
      if (loops[i].area > 0) continue;  // an island the region folds over (see above)
      // Between the seam's two uses: within a period to the right of the
      // seam where it passes the hole's height (a seam along the inner edges
      // can lean or wander by much of a period).
      const gp_Pnt2d h = loops[i].chains.front().uv.front();
      const double shift = unwrap(h.X(), seam_u_at(path, h.Y(), a.X()) + 0.5 * s.u_period, s.u_period) - h.X();
      for (auto& c : loops[i].chains)
        for (auto& uv : c.uv) uv.SetX(uv.X() + shift);
      wires.emplace_back();
      add_loop(loops[i], wires.back());
    }
  } else if (plus.size() + minus.size() == 1) {
    // A cap around a pole (sphere) or the apex (cone): the loop, the seam to
    // the pole, the degenerate edge there, the seam back.
    const int w = plus.empty() ? -1 : 1;
    UvLoop& loop = loops[plus.empty() ? minus[0] : plus[0]];
    const double vp = w > 0 ? s.v_max : s.v_min;
    if (!std::isfinite(vp)) throw Standard_Failure("a boundary loop winds around the axis away from an apex");
    std::vector<const UvLoop*> holes;
    for (int i : flat) holes.push_back(&loops[i]);
    rotate(loop, free_seam_start(loop, [&](const gp_Pnt2d& p) { return gp_Pnt2d(p.X(), vp); }, holes, {&loop},
                                 s.u_period)
                     .value_or(0));
    const gp_Pnt2d a = loop.chains.front().uv.front();
    const double du = loop.chains.back().uv.back().X() - a.X();  // ± one period
    const auto [seam, degenerate] = fb.pole_edges(loop.chains.front().ids.front(), a, vp, du);
    wires.emplace_back();
    auto& wire = wires.back();
    add_loop(loop, wire);
    wire.push_back(seam);
    wire.push_back(degenerate);
    wire.push_back(TopoDS::Edge(seam.Reversed()));
    for (int i : flat) {
      if (loops[i].area > 0) continue;  // an island the region folds over
      const double shift = unwrap(loops[i].chains.front().uv.front().X(), a.X() + 0.5 * du, s.u_period) -
                           loops[i].chains.front().uv.front().X();
      for (auto& c : loops[i].chains)
        for (auto& uv : c.uv) uv.SetX(uv.X() + shift);
      wires.emplace_back();
      add_loop(loops[i], wires.back());
    }
  } else {
    throw Standard_Failure(("boundary loops wind " + std::to_string(plus.size()) + " and " +
                            std::to_string(minus.size()) + " times around the axis (an apex, a pole?)")
                               .c_str());
  }
  RegionFace out;
  out.face = fb.face(wires);
  out.edge_tolerance = fb.max_edge_tolerance();
  out.trimmed = true;
  const BRepCheck_Analyzer analyzer(out.face);
  if (!analyzer.IsValid()) throw Standard_Failure(("the trimmed face fails BRepCheck (" + first_status(analyzer, out.face) + ")").c_str());
  return out;
}

}  // namespace

RegionFace region_face(const Mesh& mesh, const FramedSurface& s, const RegionBoundary& boundary,
                       std::span<const int> triangles, const std::vector<int>& vertices, int outward,
                       double diagonal, double trim_tolerance, SharedTopology& shared,
                       const std::string& refused) {
  // The region's centre in parameters, where unwrapping starts, from at most
  // 512 of its vertices spread over it (a pipe's parameters are a
  // projection, which costs; a region may have 10^5 vertices).
  std::vector<double> us, vs;
  std::vector<gp_Pnt2d> raw;
  const std::size_t stride = std::max<std::size_t>(1, (vertices.size() + 511) / 512);
  for (std::size_t i = 0; i < vertices.size(); i += stride) {
    const gp_Pnt2d uv = s.parameters(mesh.positions[vertices[i]]);
    raw.push_back(uv), us.push_back(uv.X()), vs.push_back(uv.Y());
  }
  const double u_ref = central(us, s.u_period), v_ref = central(vs, s.v_period);
  std::string problem = refused.empty() ? boundary.problem : refused;
  std::optional<RegionFace> outlined;  // made to check a trim, when it was
  if (problem.empty()) {
    // Plain first; when a loop then crosses itself on the surface (a loose
    // fit folds it, or a simplified chain cuts across another), again with
    // its folds undone and its own chains simplified by the trim tolerance
    // alone.
    for (bool untangle : {false, true}) {
      shared.made.clear();
      shared.touched.clear();
      try {
        RegionFace f = trimmed_face(mesh, s, boundary, triangles, u_ref, v_ref, outward, diagonal, trim_tolerance, shared,
                                    untangle);
        // Where the triangles fold over each other, a valid face trimmed by
        // the boundary may still cover other than they do (a flap folded
        // back over a sheet: the loop runs over itself, and the face is the
        // part beside the flap): the outline then bounds it.
        // (Not on a blend's pipe, whose parameters are a costly projection
        // per vertex: 3/4 of the export of a 1.3M-face mesh.)
        if (s.exact && folded_share(mesh, s, triangles, u_ref, v_ref) > kFoldedShare) {
          std::string why;
          outlined = outline_face(mesh, s, triangles, u_ref, v_ref, diagonal, trim_tolerance, shared, why);
          if (outlined) {
            const double trimmed_area = face_area(f.face), outline_area = face_area(outlined->face);
            if (std::abs(trimmed_area - outline_area) > kFoldedAreaGap * outline_area) {
              char text[200];
              std::snprintf(text, sizeof text,
                            "the triangles fold over each other: the face their boundary trims covers %.1f %% of "
                            "the area they cover",
                            100 * trimmed_area / outline_area);
              throw Standard_Failure(text);
            }
            outlined.reset();
          }
        }
        if (outward < 0) f.face.Reverse();
        return f;
      } catch (const Standard_Failure& e) {
        problem = e.GetMessageString();
        if (problem.empty()) problem = e.DynamicType()->Name();
      } catch (const std::exception& e) {
        problem = e.what();
      }
      // The edges of a face that was not made are not its neighbours' to
      // share, and the pcurves it put on theirs go (a null curve removes the
      // one on its surface): the B-rep check of the shell would check them.
      for (const std::vector<int>& ids : shared.made) shared.edges.erase(ids);
      BRep_Builder builder;
      for (const TopoDS_Edge& e : shared.touched)
        builder.UpdateEdge(e, Handle(Geom2d_Curve)(), s.surface, TopLoc_Location(), BRep_Tool::Tolerance(e));
      if (problem.find("SelfIntersectingWire") == std::string::npos) break;
    }
  }
  // A closed region on a closed surface (a whole ball, a whole ring) is all
  // of it: the surface's natural face, with its seams and poles, trimmed
  // exactly by the region's (empty) boundary.
  if (refused.empty() && boundary.closed && s.closed && !triangles.empty()) {
    BRepBuilderAPI_MakeFace make(s.surface, 1e-7 * diagonal);
    if (make.IsDone()) {
      RegionFace whole;
      whole.face = make.Face();
      whole.trimmed = true;
      if (outward < 0) whole.face.Reverse();
      return whole;
    }
  }
  // Next best: the outline of the region's triangles on the surface, where
  // they fold over each other (its edges are its own, not its neighbours').
  if (!outlined && !triangles.empty())
    outlined = outline_face(mesh, s, triangles, u_ref, v_ref, diagonal, trim_tolerance, shared, problem);
  if (outlined) {
    outlined->problem = problem;
    if (outward < 0) outlined->face.Reverse();
    return *outlined;
  }
  // The parameter box of the region's vertices: those sampled and its
  // boundary's, which hold the rest between them.
  if (stride > 1)
    for (const Loop& loop : boundary.loops)
      for (const Chain& c : loop.chains)
        for (int id : c.vertices) try {
            raw.push_back(s.parameters(mesh.positions[id]));
          } catch (const std::exception&) {
          }
  double u0 = 1e300, u1 = -1e300, v0 = 1e300, v1 = -1e300;
  for (const auto& uv : raw) {
    const double u = unwrap(uv.X(), u_ref, s.u_period), v = unwrap(uv.Y(), v_ref, s.v_period);
    u0 = std::min(u0, u), u1 = std::max(u1, u), v0 = std::min(v0, v), v1 = std::max(v1, v);
  }
  if (raw.empty()) u0 = u1 = u_ref, v0 = v1 = v_ref;
  if (s.u_period > 0 && u1 - u0 > s.u_period) u0 = u_ref - s.u_period / 2, u1 = u_ref + s.u_period / 2;
  if (s.v_period > 0 && v1 - v0 > s.v_period) v0 = v_ref - s.v_period / 2, v1 = v_ref + s.v_period / 2;
  u0 = std::max(u0, s.u_min), u1 = std::min(u1, s.u_max);
  v0 = std::max(v0, s.v_min), v1 = std::min(v1, s.v_max);
  const double eps = 1e-9 * (1 + std::abs(u0) + std::abs(v0));
  if (!(u1 - u0 > eps)) u1 = u0 + eps;
  if (!(v1 - v0 > eps)) v1 = v0 + eps;
  RegionFace out;
  out.problem = problem;
  BRepBuilderAPI_MakeFace make(s.surface, u0, u1, v0, v1, 1e-7 * diagonal);
  if (make.IsDone()) out.face = make.Face();
  if (!out.face.IsNull() && outward < 0) out.face.Reverse();
  return out;
}

}  // namespace hvsa::step_export

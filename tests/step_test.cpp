// STEP export (include/hvsa/step.h, `hvsa approximate` and `hvsa
// export-step`): the file read back with OpenCASCADE has one face per region
// on the region's surface type, oriented outward, whose signed distance at
// 1,000 points per face is the proxy's; BRepCheck accepts it; on closed CAD
// parts every face is trimmed, its area within 2 % of its region's (and of
// its region projected on the proxy, on every mesh), and the sewn shell has
// no free edge.
#include <BRepBuilderAPI_MakeVertex.hxx>
#include <BRepCheck_Analyzer.hxx>
#include <BRepExtrema_DistShapeShape.hxx>
#include <BRep_Builder.hxx>
#include <BRepTools.hxx>
#include <BRep_Tool.hxx>
#include <GeomAPI_ProjectPointOnSurf.hxx>
#include <Geom_BSplineCurve.hxx>
#include <Geom_BSplineSurface.hxx>
#include <Geom_ConicalSurface.hxx>
#include <Geom_CylindricalSurface.hxx>
#include <Geom_OffsetSurface.hxx>
#include <Geom_Plane.hxx>
#include <Geom_RectangularTrimmedSurface.hxx>
#include <Geom_SphericalSurface.hxx>
#include <Geom_ToroidalSurface.hxx>
#include <Interface_Static.hxx>
#include <STEPControl_Controller.hxx>
#include <STEPControl_Reader.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Compound.hxx>
#include <TopoDS_Edge.hxx>
#include <TopoDS_Face.hxx>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>

#include "hvsa/approximate.h"
#include "hvsa/errors.h"
#include "hvsa/io.h"
#include "export/face_area.h"
#include "export/seam_path.h"
#include "export/triangles_outline.h"
#include "export/uv_loops.h"
#include "hvsa/step.h"
#include "support/cad_generator.h"
#include "support/cad_shapes.h"
#include "support/cli_run.h"
#include "support/meshes.h"
#include "support/shapes.h"

namespace hvsa {
namespace {

namespace fs = std::filesystem;

fs::path temp_file(const std::string& name) {
  return fs::temp_directory_path() / ("hvsa_step_test_" + std::to_string(::getpid()) + "_" + name);
}

struct ReadBack {
  StepReport report;
  std::vector<TopoDS_Face> faces;  // file order
  TopoDS_Shape shape;
};

ReadBack export_and_read(const Mesh& mesh, const std::vector<int>& labels, const std::vector<Region>& regions,
                         const std::string& name) {
  const fs::path path = temp_file(name + ".step");
  ReadBack r;
  r.report = write_step(mesh, labels, regions, path.string());
  STEPControl_Reader reader;
  EXPECT_EQ(reader.ReadFile(path.string().c_str()), IFSelect_RetDone);
  reader.TransferRoots();
  r.shape = reader.OneShape();
  for (TopExp_Explorer e(r.shape, TopAbs_FACE); e.More(); e.Next()) r.faces.push_back(TopoDS::Face(e.Current()));
  fs::remove(path);
  return r;
}

Handle(Geom_Surface) basis(Handle(Geom_Surface) s) {
  for (;;) {
    if (auto t = Handle(Geom_RectangularTrimmedSurface)::DownCast(s)) s = t->BasisSurface();
    else if (auto o = Handle(Geom_OffsetSurface)::DownCast(s); o && o->Offset() == 0) s = o->BasisSurface();
    else return s;
  }
}

bool has_type(const Handle(Geom_Surface)& s, ProxyType t) {
  switch (t) {
    case ProxyType::Plane: return s->IsKind(STANDARD_TYPE(Geom_Plane));
    case ProxyType::Sphere: return s->IsKind(STANDARD_TYPE(Geom_SphericalSurface));
    case ProxyType::Cylinder: return s->IsKind(STANDARD_TYPE(Geom_CylindricalSurface));
    case ProxyType::Cone: return s->IsKind(STANDARD_TYPE(Geom_ConicalSurface));
    case ProxyType::Torus: return s->IsKind(STANDARD_TYPE(Geom_ToroidalSurface));
    case ProxyType::Blend: return s->IsKind(STANDARD_TYPE(Geom_BSplineSurface));
  }
  return false;
}

Eigen::Vector3d vec(const gp_XYZ& p) { return {p.X(), p.Y(), p.Z()}; }

// Radius of curvature that bounds how far off the surface a sample may go
// and keep its foot point.
double local_radius(const Proxy& proxy, const Eigen::Vector3d& p, double diag) {
  return std::visit(
      [&](const auto& q) -> double {
        using T = std::decay_t<decltype(q)>;
        if constexpr (std::is_same_v<T, Plane>) return diag;
        else if constexpr (std::is_same_v<T, Sphere>) return q.radius;
        else if constexpr (std::is_same_v<T, Cylinder>) return q.radius;
        else if constexpr (std::is_same_v<T, Cone>) {
          const Eigen::Vector3d d = p - q.apex;
          return (d - q.axis * q.axis.dot(d)).norm() / std::cos(q.half_angle);
        } else if constexpr (std::is_same_v<T, Torus>) return std::min(q.minor_radius, q.major_radius);
        else return q.radius;
      },
      proxy);
}

struct FaceCheck {
  double max_error = 0;  // |STEP signed distance − proxy's|, over the diagonal
  int samples = 0;
};

// 1,000 points per face: on the read-back surface within the face's
// parameter bounds, moved off it along the face normal; the signed distance
// (positive on the face-normal side) from the STEP surface, by projection,
// against the proxy's, negated when its normal is flipped.
FaceCheck check_distances(const TopoDS_Face& face, const Region& region, double diag, unsigned seed) {
  FaceCheck out;
  Handle(Geom_Surface) s = BRep_Tool::Surface(face);
  const double sign_face = face.Orientation() == TopAbs_REVERSED ? -1 : 1;
  double u0, u1, v0, v1;
  BRepTools::UVBounds(face, u0, u1, v0, v1);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0, 1);
  GeomAPI_ProjectPointOnSurf projector;
  double su0, su1, sv0, sv1;
  s->Bounds(su0, su1, sv0, sv1);
  for (int i = 0; i < 1000; ++i) {
    const double u = u0 + (u1 - u0) * unit(rng), v = v0 + (v1 - v0) * unit(rng);
    gp_Pnt p;
    gp_Vec du, dv;
    s->D1(u, v, p, du, dv);
    gp_Vec n = du.Crossed(dv);
    if (n.Magnitude() < 1e-12) continue;
    n.Normalize();
    n *= sign_face;
    const double r = local_radius(region.proxy, vec(p.XYZ()), diag);
    const double delta = (2 * unit(rng) - 1) * std::min(0.25 * r, 0.02 * diag);
    const gp_Pnt q = p.Translated(n * delta);
    // Clamped to the surface's bounds in a direction that is not periodic;
    // in a periodic one the face's box may cross the seam (u in [5.57,
    // 6.51] on a blend's pipe of period 2π, fandisk k = 24), and clamping
    // would cut off the samples beyond it.
    projector.Init(q, s, s->IsUPeriodic() ? u0 - (u1 - u0) : std::max(su0, u0 - (u1 - u0)),
                   s->IsUPeriodic() ? u1 + (u1 - u0) : std::min(su1, u1 + (u1 - u0)),
                   s->IsVPeriodic() ? v0 - (v1 - v0) : std::max(sv0, v0 - (v1 - v0)),
                   s->IsVPeriodic() ? v1 + (v1 - v0) : std::min(sv1, v1 + (v1 - v0)));
    // OpenCASCADE's search in the bounds near the face may find no extremum
    // (seen on a torus of fandisk at k = 200): then over the whole surface.
    if (!projector.IsDone() || projector.NbPoints() == 0) projector.Init(q, s);
    if (!projector.IsDone() || projector.NbPoints() == 0) {
      out.max_error = std::max(out.max_error, 1.0);
      continue;
    }
    double pu, pv;
    projector.LowerDistanceParameters(pu, pv);
    gp_Pnt foot;
    gp_Vec fu, fv;
    s->D1(pu, pv, foot, fu, fv);
    const gp_Vec fn = fu.Crossed(fv) * sign_face;
    const double step = (gp_Vec(foot, q).Dot(fn) >= 0 ? 1 : -1) * projector.LowerDistance();
    const double proxy = signed_distance(region.proxy, vec(q.XYZ())) * (region.normal_flipped ? -1 : 1);
    out.max_error = std::max(out.max_error, std::abs(step - proxy) / diag);
    ++out.samples;
  }
  return out;
}

// The share of a region's triangles whose normal agrees with the face's.
double outward_agreement(const TopoDS_Face& face, const Mesh& mesh, const std::vector<int>& labels, int region) {
  Handle(Geom_Surface) s = BRep_Tool::Surface(face);
  const double sign_face = face.Orientation() == TopAbs_REVERSED ? -1 : 1;
  int agree = 0, total = 0;
  for (std::size_t t = 0; t < mesh.num_faces(); ++t) {
    if (labels[t] != region) continue;
    const auto& tri = mesh.triangles[t];
    const Eigen::Vector3d a = mesh.positions[tri[0]], b = mesh.positions[tri[1]], c = mesh.positions[tri[2]];
    const Eigen::Vector3d n = (b - a).cross(c - a), m = (a + b + c) / 3;
    GeomAPI_ProjectPointOnSurf proj(gp_Pnt(m.x(), m.y(), m.z()), s);
    if (!proj.IsDone() || proj.NbPoints() == 0) continue;
    double u, v;
    proj.LowerDistanceParameters(u, v);
    gp_Pnt p;
    gp_Vec du, dv;
    s->D1(u, v, p, du, dv);
    const gp_Vec fn = du.Crossed(dv) * sign_face;
    agree += fn.X() * n.x() + fn.Y() * n.y() + fn.Z() * n.z() > 0;
    ++total;
    if (total >= 200) break;
  }
  return total ? double(agree) / total : 0.0;
}

struct Expectations {
  double analytic_tolerance = 1e-9;  // × diagonal
  double blend_tolerance = 1e-7;     // × diagonal (measured: 1.5e-8 on the blend strip)
  double min_trimmed = 1.0;          // share of faces
  double area_tolerance = 0.02;      // relative, every trimmed face
  double area_share = 1.0;           // share of trimmed faces within 2 %
  bool closed = true;                // no free edge
};

// Everything the issue asks of one export.
void check_export(const Mesh& mesh, const std::vector<int>& labels, const std::vector<Region>& regions,
                  const std::string& name, const Expectations& want = {}) {
  SCOPED_TRACE(name);
  const ReadBack rb = export_and_read(mesh, labels, regions, name);
  ASSERT_EQ(rb.faces.size(), regions.size()) << "one face per region";
  ASSERT_EQ(rb.report.faces.size(), regions.size());
  EXPECT_TRUE(BRepCheck_Analyzer(rb.shape).IsValid());
  EXPECT_TRUE(rb.report.valid);
  const double diag = bounding_box_diagonal(mesh);
  std::size_t trimmed = 0, within = 0;
  double analytic_error = 0, blend_error = 0;
  for (std::size_t i = 0; i < rb.faces.size(); ++i) {
    const StepFace& f = rb.report.faces[i];
    const Region& region = regions[f.region];
    SCOPED_TRACE("face " + std::to_string(i) + " region " + std::to_string(f.region) + " " + f.type +
                 (f.trimmed ? "" : " untrimmed: " + f.problem) + " pipe error " +
                 std::to_string(f.approximation_error / diag));
    const Handle(Geom_Surface) s = basis(BRep_Tool::Surface(rb.faces[i]));
    EXPECT_TRUE(has_type(s, type_of(region.proxy))) << s->DynamicType()->Name();
    // An untrimmed blend's box may hold a pipe overlapping itself (a ring's
    // path), where the distance to the surface is not the distance to the tube.
    if (f.trimmed || type_of(region.proxy) != ProxyType::Blend) {
      const FaceCheck d = check_distances(rb.faces[i], region, diag, 17 + static_cast<unsigned>(i));
      EXPECT_GE(d.samples, 990);
      double& worst = type_of(region.proxy) == ProxyType::Blend ? blend_error : analytic_error;
      worst = std::max(worst, d.max_error);
      EXPECT_LE(d.max_error, type_of(region.proxy) == ProxyType::Blend ? want.blend_tolerance
                                                                       : want.analytic_tolerance);
    }
    EXPECT_GT(outward_agreement(rb.faces[i], mesh, labels, f.region), 0.9) << "face normal not outward";
    // What a reader gets is what was written and measured (a reader that
    // takes the file's precision for finer than the edges' tolerances, or
    // finds a face a period off its surface's parameters, re-derives the
    // pcurves and bounds another face). 1e-5: the elementary faces' areas
    // are integrated to 1e-6.
    EXPECT_NEAR(step_export::face_area(rb.faces[i]), f.area, 1e-5 * f.area) << "read back";
    if (f.trimmed) {
      ++trimmed;
      EXPECT_NEAR(f.area, f.region_area, want.area_tolerance * f.region_area);
      // The trim alone: against the region projected on its proxy, without
      // the fit's gap, every trimmed face within 2 %.
      EXPECT_NEAR(f.area, f.projected_area, 0.02 * f.projected_area);
      within += std::abs(f.area - f.region_area) <= 0.02 * f.region_area;
    } else {
      EXPECT_FALSE(f.problem.empty());
    }
  }
  EXPECT_EQ(trimmed, rb.report.trimmed);
  EXPECT_GE(double(within), want.area_share * double(trimmed)) << "faces within 2 % of their region's area";
  std::printf("[ figures  ] %s: %zu faces, %zu trimmed, %zu of them within 2 %% of their region's area, "
              "%zu free edges, %zu shells; distance error / diagonal: analytic %.1e, blend %.1e\n",
              name.c_str(), rb.faces.size(), trimmed, within, rb.report.free_edges, rb.report.shells,
              analytic_error, blend_error);
  EXPECT_GE(double(trimmed), want.min_trimmed * double(regions.size()));
  if (want.closed) {
    EXPECT_EQ(rb.report.free_edges, 0u);
  }
}

// A labelled CAD mesh with its exact patch surfaces as the regions.
void ground_truth(const test::LabelledMesh& shape, std::vector<Region>& regions) {
  regions.clear();
  for (int p = 0; p < shape.num_patches(); ++p) {
    Region r;
    r.id = p;
    r.proxy = shape.patch_proxy[p];
    r.normal_flipped = shape.patch_orientation[p] < 0;
    regions.push_back(r);
  }
}

// A boundary loop on the plane z = 0 (parameters x, y) in two chains, whose
// top edge runs back under itself and out again: segment 3-4 crosses 5-6.
std::vector<gp_Pnt2d> untangled(const std::vector<Eigen::Vector2d>& xy, bool untangle) {
  hvsa::Mesh mesh;
  for (const auto& p : xy) mesh.positions.emplace_back(p.x(), p.y(), 0.0);
  hvsa::step_export::FramedSurface plane;
  plane.surface = new Geom_Plane(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1));
  plane.parameters = [](const Eigen::Vector3d& p) { return gp_Pnt2d(p.x(), p.y()); };
  const int n = static_cast<int>(xy.size());
  hvsa::step_export::Loop loop;
  loop.chains.push_back({{0, 1, 2, 3}});
  std::vector<int> rest;
  for (int i = 3; i < n; ++i) rest.push_back(i);
  rest.push_back(0);
  loop.chains.push_back({rest});
  hvsa::step_export::LoopProjector projector(mesh, plane, untangle);
  const hvsa::step_export::UvLoop l = projector.project(loop, 0, 0);
  std::vector<gp_Pnt2d> out(l.chains[0].uv.begin(), l.chains[0].uv.end());
  out.insert(out.end(), l.chains[1].uv.begin() + 1, l.chains[1].uv.end());
  return out;
}

bool segments_cross(const gp_Pnt2d& a, const gp_Pnt2d& b, const gp_Pnt2d& c, const gp_Pnt2d& d) {
  auto side = [](const gp_Pnt2d& o, const gp_Pnt2d& p, const gp_Pnt2d& q) {
    return (p.X() - o.X()) * (q.Y() - o.Y()) - (p.Y() - o.Y()) * (q.X() - o.X());
  };
  return side(a, b, c) * side(a, b, d) < 0 && side(c, d, a) * side(c, d, b) < 0;
}

int crossings(const std::vector<gp_Pnt2d>& p) {
  int count = 0;
  const std::size_t n = p.size() - 1;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 2; j < n; ++j)
      if (!(i == 0 && j + 1 == n) && segments_cross(p[i], p[i + 1], p[j], p[j + 1])) ++count;
  return count;
}

TEST(Step, AFoldedBoundaryLoopIsUntangledAtItsCrossing) {
  const std::vector<Eigen::Vector2d> xy = {{0, 0}, {4, 0}, {4, 4}, {3, 4}, {1.5, 4}, {2, 3.5}, {2.5, 4.3}, {0, 4.3}};
  const std::vector<gp_Pnt2d> plain = untangled(xy, false), fixed = untangled(xy, true);
  ASSERT_EQ(plain.size(), xy.size() + 1);
  ASSERT_EQ(fixed.size(), plain.size());
  EXPECT_EQ(crossings(plain), 1);
  EXPECT_EQ(crossings(fixed), 0);
  // Points 4 and 5 (the fold) go, in order, onto the first thousandth of the
  // way from where segment 3-4 (y = 4) crossed segment 5-6 (y = 3.5 + 1.6
  // (x - 2)), x = (2.3125, 4), to point 6: at 1/3 and 2/3 of it. Distinct
  // points: a pcurve that stands still over a parameter interval meets
  // itself, which the B-rep check rejects. The others stay.
  const gp_XY x(2.3125, 4), to6 = gp_XY(2.5, 4.3) - x;
  EXPECT_NEAR(fixed[4].Distance(gp_Pnt2d(x + to6 * (1e-3 / 3))), 0, 1e-12);
  EXPECT_NEAR(fixed[5].Distance(gp_Pnt2d(x + to6 * (2e-3 / 3))), 0, 1e-12);
  for (std::size_t i = 0; i + 1 < fixed.size(); ++i) EXPECT_GT(fixed[i].Distance(fixed[i + 1]), 1e-6) << "point " << i;
  for (std::size_t i : {0, 1, 2, 3, 6, 7, 8}) EXPECT_EQ(fixed[i].Distance(plain[i]), 0) << "point " << i;
  // A loop without a fold is left as it is.
  const std::vector<Eigen::Vector2d> square = {{0, 0}, {4, 0}, {4, 4}, {2, 4}, {0, 4}};
  const auto a = untangled(square, false), b = untangled(square, true);
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].Distance(b[i]), 0) << "point " << i;
}

TEST(Step, ABandsSeamStartsWhereItCrossesNoHole) {
  // A band's lower loop in (u, v), u of period 2π, in three chains starting
  // at u = 0, 2π/3 and 4π/3; a hole around u = 0 (and so around 2π, where
  // the seam's copy one period on runs). The seam goes straight up to v = 1.
  const double period = 2 * 3.14159265358979323846;
  using hvsa::step_export::UvChain;
  using hvsa::step_export::UvLoop;
  UvLoop lower;
  for (int c = 0; c < 3; ++c) {
    UvChain chain;
    for (int i = 0; i <= 10; ++i) {
      chain.ids.push_back(c * 10 + i);
      chain.uv.emplace_back(period * (c + i / 10.0) / 3, 0.0);
      chain.xyz.emplace_back(0, 0, 0);
    }
    lower.chains.push_back(chain);
  }
  UvLoop hole;
  UvChain ring;
  for (int i = 0; i <= 8; ++i) {
    const double t = -period * i / 8;  // clockwise, as holes run
    ring.ids.push_back(100 + i % 8);
    ring.uv.emplace_back(0.3 * std::cos(t), 0.5 + 0.2 * std::sin(t));
    ring.xyz.emplace_back(0, 0, 0);
  }
  hole.chains.push_back(ring);
  auto up = [](const gp_Pnt2d& p) { return gp_Pnt2d(p.X(), 1.0); };
  EXPECT_EQ(hvsa::step_export::free_seam_start(lower, up, {&hole}, {&lower}, period), std::optional<std::size_t>(1));
  // Taken once the hole moves away from u = 0 (to u = π: chain 1 covers it).
  UvLoop moved = hole;
  for (auto& uv : moved.chains[0].uv) uv.SetX(uv.X() + period / 2);
  EXPECT_EQ(hvsa::step_export::free_seam_start(lower, up, {&moved}, {&lower}, period), std::optional<std::size_t>(0));
  // A hole at every chain's start: no straight seam is clear.
  std::vector<UvLoop> three(3, hole);
  for (int c = 0; c < 3; ++c)
    for (auto& uv : three[c].chains[0].uv) uv.SetX(uv.X() + period * c / 3);
  EXPECT_EQ(hvsa::step_export::free_seam_start(lower, up, {&three[0], &three[1], &three[2]}, {&lower}, period), std::nullopt);
  // Rotated to chain 1: it starts there, each chain where the last ended, and
  // the loop ends one period on.
  UvLoop rotated = lower;
  hvsa::step_export::rotate(rotated, 1);
  ASSERT_EQ(rotated.chains.size(), 3u);
  EXPECT_EQ(rotated.chains[0].ids.front(), 10);
  EXPECT_NEAR(rotated.chains[0].uv.front().X(), period / 3, 1e-12);
  for (std::size_t c = 1; c < 3; ++c)
    EXPECT_NEAR(rotated.chains[c].uv.front().Distance(rotated.chains[c - 1].uv.back()), 0, 1e-12) << c;
  EXPECT_NEAR(rotated.chains[2].uv.back().X(), period / 3 + period, 1e-12);
}

TEST(Step, ASeamPathRunsInsideTheRegionAroundWhatItMustAvoid) {
  // A 5 x 3 grid of vertices (ids y * 5 + x), two triangles per cell. From
  // vertex 0 to vertex 4 along the bottom row, with 1, 2 and 3 avoided: the
  // path climbs to the middle row and comes back down.
  hvsa::Mesh m;
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 5; ++x) m.positions.emplace_back(x, y, 0);
  std::vector<int> triangles;
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 4; ++x) {
      const int v = y * 5 + x;
      m.triangles.push_back({v, v + 1, v + 6});
      m.triangles.push_back({v, v + 6, v + 5});
    }
  for (int t = 0; t < static_cast<int>(m.triangles.size()); ++t) triangles.push_back(t);
  std::vector<char> avoid(m.positions.size(), 0);
  avoid[1] = avoid[2] = avoid[3] = 1;
  avoid[0] = avoid[4] = 1;  // the ends may be marked: they are the ends
  const std::vector<int> path = hvsa::step_export::inner_path(m, triangles, 0, 4, avoid);
  ASSERT_GE(path.size(), 3u);
  EXPECT_EQ(path.front(), 0);
  EXPECT_EQ(path.back(), 4);
  for (std::size_t i = 1; i + 1 < path.size(); ++i) EXPECT_FALSE(avoid[path[i]]) << "vertex " << path[i];
  // Shortest: up the diagonal 0 -> 6, along the middle row, down 9 -> 4 (the
  // cells' diagonals run from (x, y) to (x + 1, y + 1): 8 and 4 share none).
  EXPECT_EQ(path, (std::vector<int>{0, 6, 7, 8, 9, 4}));
  // Walled off: nothing.
  avoid[5] = avoid[6] = avoid[7] = avoid[8] = avoid[9] = 1;
  EXPECT_TRUE(hvsa::step_export::inner_path(m, triangles, 0, 4, avoid).empty());
}

TEST(Step, ASeamThroughTheTrianglesCrossesAStripOneTriangleHigh) {
  // A strip of 6 cells, one triangle high (bottom row ids 0..6, top 7..13):
  // every vertex is on the boundary, so no path over inner vertices runs
  // from 0 (bottom left) to 12 (top, fifth); one through the triangles does,
  // meeting the boundary only at its ends.
  hvsa::Mesh m;
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 7; ++x) m.positions.emplace_back(x, y, 0);
  std::vector<int> triangles;
  for (int x = 0; x < 6; ++x) {
    m.triangles.push_back({x, x + 1, x + 8});
    m.triangles.push_back({x, x + 8, x + 7});
  }
  for (int t = 0; t < static_cast<int>(m.triangles.size()); ++t) triangles.push_back(t);
  std::vector<char> avoid(m.positions.size(), 1);
  EXPECT_TRUE(hvsa::step_export::inner_path(m, triangles, 0, 12, avoid).empty());
  const std::vector<Eigen::Vector3d> path = hvsa::step_export::through_triangles(m, triangles, 0, 12);
  ASSERT_GE(path.size(), 3u);
  EXPECT_EQ(path.front(), m.positions[0]);
  EXPECT_EQ(path.back(), m.positions[12]);
  // Inside: every point between the ends strictly between the strip's rows
  // (centroids at y = 1/3 or 2/3, midpoints of the diagonals at y = 1/2),
  // and each segment inside one triangle: x moves by at most one cell.
  for (std::size_t i = 1; i + 1 < path.size(); ++i) {
    EXPECT_GT(path[i].y(), 0.2) << i;
    EXPECT_LT(path[i].y(), 0.8) << i;
  }
  for (std::size_t i = 0; i + 1 < path.size(); ++i) EXPECT_LE(std::abs(path[i + 1].x() - path[i].x()), 1.0) << i;
  // Shortest by centroids: it runs along the strip, x never going back.
  for (std::size_t i = 0; i + 1 < path.size(); ++i) EXPECT_GE(path[i + 1].x(), path[i].x() - 1e-12) << i;
  // Two cells apart, with no edge between them: no path.
  std::vector<int> apart = {0, 1, 10, 11};  // cells 0 and 5
  EXPECT_TRUE(hvsa::step_export::through_triangles(m, apart, 0, 13).empty());
}

TEST(Step, ALoopEnclosesWhatLiesInsideIt) {
  // An L-shaped loop in two chains: (0,0) (2,0) (2,1) | (1,1) (1,2) (0,2) (0,0).
  using hvsa::step_export::UvChain;
  using hvsa::step_export::UvLoop;
  UvLoop l;
  UvChain a, b;
  for (auto [u, v] : std::vector<std::pair<double, double>>{{0, 0}, {2, 0}, {2, 1}}) a.uv.emplace_back(u, v);
  for (auto [u, v] : std::vector<std::pair<double, double>>{{2, 1}, {1, 1}, {1, 2}, {0, 2}, {0, 0}}) b.uv.emplace_back(u, v);
  l.chains = {a, b};
  EXPECT_TRUE(hvsa::step_export::encloses(l, gp_Pnt2d(0.5, 1.5)));
  EXPECT_TRUE(hvsa::step_export::encloses(l, gp_Pnt2d(1.5, 0.5)));
  EXPECT_FALSE(hvsa::step_export::encloses(l, gp_Pnt2d(1.5, 1.5)));  // the notch
  EXPECT_FALSE(hvsa::step_export::encloses(l, gp_Pnt2d(-0.5, 0.5)));
  // The mean of its 8 points (the shared (2,1) and the closing (0,0) twice).
  const gp_Pnt2d c = hvsa::step_export::centroid(l);
  EXPECT_NEAR(c.X(), 8.0 / 8, 1e-12);
  EXPECT_NEAR(c.Y(), 7.0 / 8, 1e-12);
}

// Outline loops: closed, no point used twice, no two segments (but a loop's
// neighbours) nearer than `gap`.
void expect_separate(const std::vector<std::vector<Eigen::Vector2d>>& loops, double gap) {
  struct Segment {
    std::size_t loop, index;
    Eigen::Vector2d a, b;
  };
  std::vector<Segment> segs;
  for (std::size_t l = 0; l < loops.size(); ++l)
    for (std::size_t i = 0; i < loops[l].size(); ++i)
      segs.push_back({l, i, loops[l][i], loops[l][(i + 1) % loops[l].size()]});
  auto point_segment = [](const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    const Eigen::Vector2d d = b - a;
    const double t = std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
    return (p - a - t * d).norm();
  };
  for (std::size_t x = 0; x < segs.size(); ++x)
    for (std::size_t y = x + 1; y < segs.size(); ++y) {
      const Segment &s = segs[x], &t = segs[y];
      const std::size_t n = loops[s.loop].size();
      if (s.loop == t.loop && (t.index == s.index + 1 || (s.index == 0 && t.index + 1 == n))) continue;
      const double d = std::min({point_segment(s.a, t.a, t.b), point_segment(s.b, t.a, t.b),
                                 point_segment(t.a, s.a, s.b), point_segment(t.b, s.a, s.b)});
      EXPECT_GT(d, gap) << "loop " << s.loop << " segment " << s.index << ", loop " << t.loop << " segment " << t.index;
    }
}

double loop_area(const std::vector<Eigen::Vector2d>& l) {
  double a = 0;
  for (std::size_t i = 0; i < l.size(); ++i) a += l[i].x() * l[(i + 1) % l.size()].y() - l[i].y() * l[(i + 1) % l.size()].x();
  return 0.5 * a;
}

// Two triangles of each unit cell (x, y) listed.
std::vector<Eigen::Vector2d> cells(const std::vector<std::pair<int, int>>& list) {
  std::vector<Eigen::Vector2d> c;
  for (auto [x, y] : list) {
    const Eigen::Vector2d p(x, y);
    for (const Eigen::Vector2d& q : {p, Eigen::Vector2d(p + Eigen::Vector2d(1, 0)), Eigen::Vector2d(p + Eigen::Vector2d(1, 1)),
                                     p, Eigen::Vector2d(p + Eigen::Vector2d(1, 1)), Eigen::Vector2d(p + Eigen::Vector2d(0, 1))})
      c.push_back(q);
  }
  return c;
}

TEST(StepOutline, FoldedTrianglesCountOnce) {
  // A triangle, a second one folded back over it (clockwise, inside it), and
  // one seen edge-on (no area).
  const std::vector<Eigen::Vector2d> c = {{0, 0}, {1, 0}, {0, 1}, {1, 0}, {0, 1}, {0.2, 0.2},
                                          {0, 0}, {0.5, 0.5}, {1, 1}};
  const auto o = hvsa::step_export::triangles_outline(c);
  ASSERT_TRUE(o.problem.empty()) << o.problem;
  ASSERT_EQ(o.loops.size(), 1u);
  EXPECT_NEAR(loop_area(o.loops[0]), 0.5, 1e-15);  // anticlockwise
  EXPECT_EQ(o.kept_share, 1.0);
  // Nothing with area: no outline.
  const std::vector<Eigen::Vector2d> flat = {{0, 0}, {0.5, 0.5}, {1, 1}};
  EXPECT_FALSE(hvsa::step_export::triangles_outline(flat).problem.empty());
}

TEST(StepOutline, AHoleTouchingTheOuterLoopBecomesABay) {
  // A 3 x 3 grid less its centre cell (a hole) and its corner cell (0, 0),
  // whose notch the hole touches at (1, 1): a B-rep face's wires may not
  // meet, so the point opens by a sliver and the hole joins the outside.
  std::vector<std::pair<int, int>> list;
  for (int x = 0; x < 3; ++x)
    for (int y = 0; y < 3; ++y)
      if (!(x == 1 && y == 1) && !(x == 0 && y == 0)) list.emplace_back(x, y);
  const auto o = hvsa::step_export::triangles_outline(cells(list));
  ASSERT_TRUE(o.problem.empty()) << o.problem;
  ASSERT_EQ(o.loops.size(), 1u);
  // The sliver: 1 % of the unit edges each side of (1, 1).
  EXPECT_NEAR(loop_area(o.loops[0]), 7.0, 0.02);
  EXPECT_LT(loop_area(o.loops[0]), 7.0);
  EXPECT_NEAR(o.kept_share, 1.0, 0.01);
  expect_separate(o.loops, 1e-4);
  // Not touching: the ring keeps its hole, exactly.
  list.emplace_back(0, 0);
  const auto ring = hvsa::step_export::triangles_outline(cells(list));
  ASSERT_EQ(ring.loops.size(), 2u);
  EXPECT_DOUBLE_EQ(loop_area(ring.loops[0]), 9.0);
  EXPECT_DOUBLE_EQ(loop_area(ring.loops[1]), -1.0);
  expect_separate(ring.loops, 0.5);
}

TEST(StepOutline, APinchedOutlineKeepsItsLargerPart) {
  // Cells (0, 0), (1, 1) and (2, 1) touch at (1, 1): one face holds one part,
  // the larger, with its share of the area.
  const auto o = hvsa::step_export::triangles_outline(cells({{0, 0}, {1, 1}, {2, 1}}));
  ASSERT_TRUE(o.problem.empty()) << o.problem;
  ASSERT_EQ(o.loops.size(), 1u);
  EXPECT_NEAR(loop_area(o.loops[0]), 2.0, 0.02);
  EXPECT_NEAR(o.kept_share, 2.0 / 3.0, 0.01);
  expect_separate(o.loops, 1e-4);
}

TEST(Step, AFoldedRegionIsBoundedByItsOutline) {
  // A unit square at z = 0 whose edge x = 1 turns up a wall 0.1 high and
  // back over it as a flap to x = 0.5: one region, the plane z = 0. Its
  // boundary, projected on the plane, runs over itself along y = 0 and
  // y = 1 (no face can be trimmed by it); the outline of its triangles is
  // the unit square, the flap over it counted once.
  constexpr int n = 8;
  hvsa::Mesh m;
  // Columns across the sheet: x from 0 to 1 at z = 0, up the wall, back to 0.5 at z = 0.1.
  std::vector<Eigen::Vector2d> xz;
  for (int i = 0; i <= n; ++i) xz.emplace_back(double(i) / n, 0.0);
  xz.emplace_back(1.0, 0.1);
  for (int i = 1; i <= n / 2; ++i) xz.emplace_back(1.0 - 0.5 * i / (n / 2), 0.1);
  for (int j = 0; j <= n; ++j)
    for (const Eigen::Vector2d& p : xz) m.positions.emplace_back(p.x(), double(j) / n, p.y());
  const int cols = static_cast<int>(xz.size());
  for (int j = 0; j < n; ++j)
    for (int i = 0; i + 1 < cols; ++i) {
      const int a = j * cols + i, b = a + 1, c = a + cols + 1, d = a + cols;
      m.triangles.push_back({a, b, c});
      m.triangles.push_back({a, c, d});
    }
  const std::vector<int> labels(m.triangles.size(), 0);
  std::vector<Region> regions(1);
  regions[0].proxy = Plane{Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ()};
  const ReadBack rb = export_and_read(m, labels, regions, "folded");
  ASSERT_EQ(rb.faces.size(), 1u);
  const StepFace& f = rb.report.faces[0];
  EXPECT_FALSE(f.trimmed);
  EXPECT_TRUE(f.outlined) << f.problem;
  EXPECT_FALSE(f.problem.empty()) << "why the boundary could not trim it";
  EXPECT_EQ(rb.report.outlined, 1u);
  EXPECT_TRUE(f.valid);
  EXPECT_TRUE(BRepCheck_Analyzer(rb.shape).IsValid());
  EXPECT_NEAR(f.projected_area, 1.5, 1e-12);  // the flap over the square
  EXPECT_NEAR(f.area, 1.0, 1e-6);             // counted once
  EXPECT_DOUBLE_EQ(f.outline_share, 1.0);
  const FaceCheck d = check_distances(rb.faces[0], regions[0], bounding_box_diagonal(m), 5);
  EXPECT_GE(d.samples, 990);
  EXPECT_LE(d.max_error, 1e-9);
}

TEST(Step, GeneratedPartGroundTruth) {
  // Planes, cylinders (a bore among them), cones, a concave torus fillet and
  // a sphere; closed, genus 1 (the bore's cylinder is a band with a seam).
  for (std::uint64_t seed : {1u, 2u}) {
    const test::LabelledMesh part = test::random_cad_part(seed);
    std::vector<Region> regions;
    ground_truth(part, regions);
    check_export(part.mesh, part.patch, regions, part.name);
  }
}

TEST(Step, RoundedBoxGroundTruth) {
  const test::LabelledMesh box = test::rounded_box(2.0, 1.5, 1.0, 0.2);
  std::vector<Region> regions;
  ground_truth(box, regions);
  check_export(box.mesh, box.patch, regions, box.name);
}

TEST(Step, BallEndedRodGroundTruth) {
  // Hemispheres: caps around a pole (a seam and a degenerate edge there).
  const test::LabelledMesh rod = test::ball_ended_rod(0.4, 1.2);
  std::vector<Region> regions;
  ground_truth(rod, regions);
  check_export(rod.mesh, rod.patch, regions, rod.name);
}

TEST(Step, ConeTipIsTrimmedAtItsApex) {
  // A cone from its apex: the face's loop runs around the axis and closes
  // at the apex with a degenerate edge.
  const double half = 0.5;  // radians
  Mesh m;
  m.positions.push_back(Eigen::Vector3d::Zero());
  const int rings = 12, around = 48;
  for (int j = 1; j <= rings; ++j)
    for (int i = 0; i < around; ++i) {
      const double h = double(j) / rings, phi = 2 * 3.14159265358979323846 * i / around;
      m.positions.emplace_back(h * std::tan(half) * std::cos(phi), h * std::tan(half) * std::sin(phi), h);
    }
  auto id = [&](int j, int i) { return 1 + (j - 1) * around + (i % around); };
  for (int i = 0; i < around; ++i) m.triangles.push_back({0, id(1, i + 1), id(1, i)});
  for (int j = 1; j < rings; ++j)
    for (int i = 0; i < around; ++i) {
      m.triangles.push_back({id(j, i), id(j, i + 1), id(j + 1, i + 1)});
      m.triangles.push_back({id(j, i), id(j + 1, i + 1), id(j + 1, i)});
    }
  Region r;
  r.proxy = Cone{Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), half};
  // Outward (away from the axis) is the cone's positive side.
  const auto& t = m.triangles[around + 5];
  const Eigen::Vector3d n = (m.positions[t[1]] - m.positions[t[0]]).cross(m.positions[t[2]] - m.positions[t[0]]);
  ASSERT_GT(n.dot(normal_at(r.proxy, m.positions[t[0]])), 0);
  Expectations want;
  want.closed = false;
  check_export(m, std::vector<int>(m.num_faces(), 0), {r}, "cone_tip", want);
}

TEST(Step, ABandTouchingItselfAcrossIsTrimmedWithoutASeam) {
  // A tube of 4 rings on the cylinder r = 1 (z = 0, 1, 2, 3; 24 around),
  // three bands: lower (row 0), middle (row 1), upper (row 2). The lower
  // band also takes one row-1 triangle, (1, 5) (1, 6) (2, 6), so that it
  // reaches ring 2 at one vertex, where the upper band's loop passes: the middle
  // band touches itself across there. With a seam, OpenCASCADE walking its
  // wire took the wrong way at that vertex and found it open (the nut of
  // ../shared at k = 60 and couplingdown at k = 20 had such bands); cut open
  // at the vertex, it needs no seam.
  constexpr int around = 24;
  hvsa::Mesh m;
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < around; ++i) {
      const double t = 2 * M_PI * i / around;
      m.positions.emplace_back(std::cos(t), std::sin(t), j);
    }
  auto id = [&](int j, int i) { return j * around + (i % around); };
  std::vector<int> labels;
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < around; ++i) {
      m.triangles.push_back({id(j, i), id(j, i + 1), id(j + 1, i + 1)});
      m.triangles.push_back({id(j, i), id(j + 1, i + 1), id(j + 1, i)});
      labels.push_back(j == 1 && i == 5 ? 0 : j);
      labels.push_back(j);
    }
  std::vector<Region> regions(3);
  for (int k = 0; k < 3; ++k) regions[k].id = k, regions[k].proxy = Cylinder{Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 1.0};
  // The middle band's boundary passes the vertex (2, 6) twice: one loop,
  // which the export splits there into the band's lower and upper loops.
  const auto boundaries = hvsa::step_export::region_boundaries(m, labels, 3);
  ASSERT_EQ(boundaries[1].loops.size(), 1u);
  Expectations want;
  want.closed = false;  // the tube's two ends are open
  check_export(m, labels, regions, "band_touching_itself", want);
  const ReadBack rb = export_and_read(m, labels, regions, "band_touching_itself");
  EXPECT_EQ(rb.report.trimmed, 3u);
}

TEST(Step, WrongRadiusOrFlipIsCaught) {
  // The checks above fail on a plausible wrong export: a flipped normal, a
  // wrong radius, a missing face.
  const test::LabelledMesh rod = test::capped_cylinder(0.5, 2.0);
  std::vector<Region> regions;
  ground_truth(rod, regions);
  const double diag = bounding_box_diagonal(rod.mesh);
  const ReadBack good = export_and_read(rod.mesh, rod.patch, regions, "rod");
  ASSERT_EQ(good.faces.size(), 3u);
  for (std::size_t i = 0; i < good.faces.size(); ++i) {
    const Region& r = regions[good.report.faces[i].region];
    EXPECT_LE(check_distances(good.faces[i], r, diag, 1).max_error, 1e-9);
    Region flipped = r;
    flipped.normal_flipped = !flipped.normal_flipped;
    EXPECT_GT(check_distances(good.faces[i], flipped, diag, 1).max_error, 1e-4);
    EXPECT_LT(outward_agreement(TopoDS::Face(good.faces[i].Reversed()), rod.mesh, rod.patch,
                                good.report.faces[i].region),
              0.1);
  }
  for (std::size_t i = 0; i < good.faces.size(); ++i) {
    Region r = regions[good.report.faces[i].region];
    if (auto* c = std::get_if<Cylinder>(&r.proxy)) {
      c->radius *= 1.001;
      EXPECT_GT(check_distances(good.faces[i], r, diag, 1).max_error, 1e-5);
    }
  }
}

// Poles of the 3D curves of the shape's edges (each edge once), and the
// edges as one compound.
std::size_t edge_poles(const TopoDS_Shape& shape, TopoDS_Compound& edges) {
  BRep_Builder b;
  b.MakeCompound(edges);
  std::size_t poles = 0;
  TopTools_IndexedMapOfShape seen;
  for (TopExp_Explorer x(shape, TopAbs_EDGE); x.More(); x.Next()) {
    if (seen.Contains(x.Current().Oriented(TopAbs_FORWARD))) continue;
    seen.Add(x.Current().Oriented(TopAbs_FORWARD));
    b.Add(edges, x.Current());
    double t0, t1;
    const Handle(Geom_Curve) c = BRep_Tool::Curve(TopoDS::Edge(x.Current()), t0, t1);
    if (const auto bs = Handle(Geom_BSplineCurve)::DownCast(c)) poles += static_cast<std::size_t>(bs->NbPoles());
  }
  return poles;
}

TEST(Step, NoisyFineBoundariesKeepFewPointsWithinTheTrimTolerance) {
  // A fine rounded box with vertex noise of 2e-5 × the diagonal: its region
  // boundaries zigzag through thousands of vertices. The trimming curves keep
  // a third of them at most, and pass within StepOptions::trim_tolerance (1e-4 × the
  // diagonal) of every one; with 0 they keep nearly all.
  test::LabelledMesh box = test::rounded_box(2.0, 1.5, 1.0, 0.2, 70);
  const double diag = bounding_box_diagonal(box.mesh);
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0.0, 2e-5 * diag);
  for (auto& p : box.mesh.positions)
    for (int i = 0; i < 3; ++i) p[i] += noise(rng);
  std::vector<Region> regions;
  ground_truth(box, regions);
  check_export(box.mesh, box.patch, regions, "noisy fine rounded box");

  auto poles_and_edges = [&](double trim, TopoDS_Compound& edges) {
    const fs::path path = temp_file("trim.step");
    StepOptions opt;
    opt.trim_tolerance = trim;
    write_step(box.mesh, box.patch, regions, path.string(), opt);
    STEPControl_Reader reader;
    EXPECT_EQ(reader.ReadFile(path.string().c_str()), IFSelect_RetDone);
    reader.TransferRoots();
    fs::remove(path);
    return edge_poles(reader.OneShape(), edges);
  };
  TopoDS_Compound edges, all_edges;
  const std::size_t poles = poles_and_edges(StepOptions{}.trim_tolerance, edges);
  const std::size_t all_poles = poles_and_edges(0.0, all_edges);
  // Boundary vertices: those of a triangle with a neighbour in another patch.
  std::vector<char> on_boundary(box.mesh.num_vertices(), 0);
  std::map<std::pair<int, int>, int> edge_patch;
  for (std::size_t t = 0; t < box.mesh.num_faces(); ++t)
    for (int i = 0; i < 3; ++i) {
      int a = box.mesh.triangles[t][i], b = box.mesh.triangles[t][(i + 1) % 3];
      if (a > b) std::swap(a, b);
      auto [it, fresh] = edge_patch.emplace(std::make_pair(a, b), box.patch[t]);
      if (!fresh && it->second != box.patch[t]) on_boundary[a] = on_boundary[b] = 1;
    }
  std::size_t boundary_vertices = 0;
  for (char c : on_boundary) boundary_vertices += c;
  std::printf("[ figures  ] %zu boundary vertices; edge poles %zu at the default trim tolerance, %zu at 0\n",
              boundary_vertices, poles, all_poles);
  EXPECT_GE(all_poles, boundary_vertices) << "at 0 every vertex off the curve is kept";
  EXPECT_LE(3 * poles, all_poles);  // measured: 628 against 2424 (the corner arcs keep most)
  double worst = 0;
  for (std::size_t v = 0, n = 0; v < on_boundary.size() && n < 300; v += 7) {
    if (!on_boundary[v]) continue;
    ++n;
    const Eigen::Vector3d& p = box.mesh.positions[v];
    BRepExtrema_DistShapeShape d(BRepBuilderAPI_MakeVertex(gp_Pnt(p.x(), p.y(), p.z())).Vertex(), edges);
    ASSERT_TRUE(d.IsDone());
    worst = std::max(worst, d.Value() / diag);
  }
  std::printf("[ figures  ] farthest sampled boundary vertex from the trimming curves: %.2e x diagonal\n", worst);
  EXPECT_LE(worst, StepOptions{}.trim_tolerance * (1 + 1e-6));
}

TEST(Step, LongBoundaryChainsAreCutIntoShortEdgesThatBothFacesShare) {
  // The fine rounded box at trim tolerance 0 keeps every boundary vertex:
  // chains of dozens of segments. Each is cut into edges of at most 8
  // segments (OpenCASCADE's wire check is quadratic in an edge's points),
  // and the two faces along a chain share those edges: one closed shell, no
  // free edge, a valid shape. Each 3D curve then has at most 9 poles.
  test::LabelledMesh box = test::rounded_box(2.0, 1.5, 1.0, 0.2, 70);
  std::vector<Region> regions;
  ground_truth(box, regions);
  const fs::path path = temp_file("cut.step");
  StepOptions opt;
  opt.trim_tolerance = 0.0;
  const StepReport report = write_step(box.mesh, box.patch, regions, path.string(), opt);
  EXPECT_EQ(report.trimmed, regions.size());
  EXPECT_EQ(report.free_edges, 0u);
  EXPECT_EQ(report.shells, 1u);
  EXPECT_TRUE(report.valid);
  STEPControl_Reader reader;
  ASSERT_EQ(reader.ReadFile(path.string().c_str()), IFSelect_RetDone);
  reader.TransferRoots();
  fs::remove(path);
  int most = 0;
  std::size_t edges = 0;
  for (TopExp_Explorer x(reader.OneShape(), TopAbs_EDGE); x.More(); x.Next()) {
    double t0, t1;
    const Handle(Geom_Curve) c = BRep_Tool::Curve(TopoDS::Edge(x.Current()), t0, t1);
    if (const auto bs = Handle(Geom_BSplineCurve)::DownCast(c)) most = std::max(most, bs->NbPoles()), ++edges;
  }
  std::printf("[ figures  ] %zu polyline edges, at most %d poles each\n", edges, most);
  EXPECT_GT(edges, 0u);
  EXPECT_LE(most, 9);
  EXPECT_TRUE(BRepCheck_Analyzer(reader.OneShape()).IsValid());
}

TEST(Step, FandiskApproximation) {
  const std::string path = test::find_mesh("fandisk.off");
  ASSERT_FALSE(path.empty()) << "fandisk.off not found in " << test::mesh_search_path();
  const Mesh mesh = read_mesh(path);
  Options opt;
  opt.proxies = 24;
  const Result result = approximate(mesh, opt);
  bool has_blend = false;
  for (const auto& r : result.regions) has_blend |= type_of(r.proxy) == ProxyType::Blend;
  EXPECT_TRUE(has_blend);
  // Fitted proxies leave the mesh at some distance: a face's area on its
  // proxy differs from its region's by about −E/(2A) under L2,1 (1.3 % at
  // most here); the distances are still exact.
  Expectations want;
  want.min_trimmed = 0.95;
  check_export(mesh, result.labels, result.regions, "fandisk", want);
}

TEST(Step, FandiskManyRegions) {
  // 200 regions of every type: small ones, regions touching themselves at a
  // vertex (a loop split there), bands on cylinders and tori.
  const std::string path = test::find_mesh("fandisk.off");
  ASSERT_FALSE(path.empty()) << "fandisk.off not found in " << test::mesh_search_path();
  const Mesh mesh = read_mesh(path);
  Options opt;
  opt.proxies = 200;
  opt.primitives = Primitives::all();
  const Result result = approximate(mesh, opt);
  Expectations want;
  want.min_trimmed = 0.95;
  want.closed = false;  // measured: all 200 trimmed, no free edge
  check_export(mesh, result.labels, result.regions, "fandisk k=200", want);
}

// The mesh approximated at k (defaults) and exported: the file holds
// faces, every region has one, and the shape and each face pass the check.
StepReport approximated_valid_shape(const Mesh& mesh, int k) {
  Options opt;
  opt.proxies = k;
  const Result result = approximate(mesh, opt);
  StepReport report;
  const std::string text = step_text(mesh, result.labels, result.regions, &report);
  EXPECT_NE(text.find("ADVANCED_FACE"), std::string::npos);
  EXPECT_EQ(report.faces.size(), result.regions.size());
  EXPECT_TRUE(report.valid);
  for (const StepFace& f : report.faces) EXPECT_TRUE(f.valid) << "region " << f.region << ": " << f.problem;
  return report;
}

TEST(Step, AShapeThatSewingBreaksIsGroupedByItsSharedEdges) {
  // cheese.off at k = 20: plane regions spread over the walls of its
  // spherical holes fold over them, so a dozen faces are bounded by their
  // parameter boxes, and sewing the rest along those free edges rebuilt five
  // valid faces into invalid ones (nested wires). The faces already share
  // their common edges: grouped by them, the shape handed to the STEP writer
  // is valid, every face of it. (Read back, OpenCASCADE's reader rebuilds
  // two of the faces with many holes into invalid ones and splits one: a
  // segmentation this coarse of a part with 133 holes is not a CAD model.)
  const std::string path = test::find_mesh("cheese.off");
  ASSERT_FALSE(path.empty()) << "cheese.off not found in " << test::mesh_search_path();
  const Mesh mesh = read_mesh(path);
  const StepReport report = approximated_valid_shape(mesh, 20);
  std::printf("[ figures  ] cheese k=20: %zu trimmed of %zu, %zu free edges, %zu shells\n", report.trimmed,
              report.faces.size(), report.free_edges, report.shells);
}

TEST(Step, AFaceThatFailsAmongTheOthersIsMadeAgainOnItsOwnEdges) {
  // OpenCASCADE's head.stl (Debian's occt-misc, 117,694 triangles, 2 parts)
  // at k = 30: one trimmed face passed the B-rep check alone and failed it in
  // the shape, once the faces made after it had put their pcurves on the
  // edges they share (BRepCheck_BadOrientationOfSubshape of its wire), and
  // the whole shape was invalid (0edde37: valid = false). Such a face is
  // made again, bounded by its outline or its parameter box on edges of its
  // own, and the shape assembled again.
  const std::string path = "/usr/share/opencascade/data/stl/head.stl";
  if (!fs::is_regular_file(path)) GTEST_SKIP() << path << " not found (Debian's occt-misc; scripts/setup.sh installs it)";
  const Mesh mesh = read_mesh(path);
  const StepReport report = approximated_valid_shape(mesh, 30);
  int remade = 0;
  for (const StepFace& f : report.faces) {
    if (f.problem.find("among the others") != std::string::npos) {
      ++remade;
      EXPECT_FALSE(f.trimmed) << "region " << f.region;
    }
  }
  std::printf("[ figures  ] head.stl k=30: %zu trimmed of %zu, %d made again on their own edges, %zu free edges, "
              "%zu shells\n",
              report.trimmed, report.faces.size(), remade, report.free_edges, report.shells);
}

// A thick-walled tube, consistently oriented (outward of the solid): outer
// wall radius 1, bore radius 0.5, height 2, annular ends.
Mesh thick_tube(int around = 48, int rows = 8) {
  Mesh m;
  const double R = 1.0, r = 0.5, h = 2.0;
  for (double radius : {R, r})
    for (int j = 0; j <= rows; ++j)
      for (int i = 0; i < around; ++i) {
        const double t = 2 * M_PI * i / around;
        m.positions.emplace_back(radius * std::cos(t), radius * std::sin(t), h * j / rows);
      }
  auto outer = [&](int i, int j) { return j * around + (i % around); };
  auto inner = [&](int i, int j) { return (rows + 1) * around + j * around + (i % around); };
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < around; ++i) {
      m.triangles.push_back({outer(i, j), outer(i + 1, j), outer(i + 1, j + 1)});
      m.triangles.push_back({outer(i, j), outer(i + 1, j + 1), outer(i, j + 1)});
      m.triangles.push_back({inner(i, j), inner(i + 1, j + 1), inner(i + 1, j)});
      m.triangles.push_back({inner(i, j), inner(i, j + 1), inner(i + 1, j + 1)});
    }
  for (int i = 0; i < around; ++i) {
    m.triangles.push_back({outer(i, rows), outer(i + 1, rows), inner(i + 1, rows)});
    m.triangles.push_back({outer(i, rows), inner(i + 1, rows), inner(i, rows)});
    m.triangles.push_back({outer(i, 0), inner(i + 1, 0), outer(i + 1, 0)});
    m.triangles.push_back({outer(i, 0), inner(i, 0), inner(i + 1, 0)});
  }
  return m;
}

TEST(Step, UnderL2ABoreIsFlippedAndTrimmedAsUnderL21) {
  // The flip of a proxy's normal is part of the L2,1 error only; under L2
  // the delivered proxy was left unflipped, so the bore's STEP face was
  // oriented against its region and bounded by its parameter box (the
  // tester's tube at k = 4: 32 free edges; fandisk at k = 30: 11 shells).
  const Mesh mesh = thick_tube();
  for (Metric metric : {Metric::L21, Metric::L2}) {
    SCOPED_TRACE(metric == Metric::L2 ? "L2" : "L2,1");
    Options opt;
    opt.proxies = 4;
    opt.metric = metric;
    const Result result = approximate(mesh, opt);
    int cylinders = 0, planes = 0;
    for (const Region& g : result.regions) {
      if (type_of(g.proxy) == ProxyType::Plane) {
        ++planes;
        continue;
      }
      ASSERT_EQ(type_of(g.proxy), ProxyType::Cylinder);
      ++cylinders;
      const double radius = std::get<Cylinder>(g.proxy).radius;
      // The bore's faces face the axis, against the cylinder's outward normal.
      EXPECT_EQ(g.normal_flipped, radius < 0.75) << "radius " << radius;
    }
    EXPECT_EQ(cylinders, 2);
    EXPECT_EQ(planes, 2);
    StepReport report;
    step_text(mesh, result.labels, result.regions, &report);
    EXPECT_TRUE(report.valid);
    EXPECT_EQ(report.trimmed, 4u);
    EXPECT_EQ(report.free_edges, 0u);
    EXPECT_EQ(report.shells, 1u);
  }
}

TEST(Step, GeneratedPartApproximation) {
  const test::LabelledMesh part = test::random_cad_part(3);
  Options opt;
  opt.proxies = part.num_patches();
  opt.primitives = Primitives::all();
  const Result result = approximate(part.mesh, opt);
  Expectations want;
  want.min_trimmed = 0.95;
  check_export(part.mesh, result.labels, result.regions, part.name, want);
}

TEST(Step, GeneratedPartDefaultTypes) {
  // Without tori the boss's fillet takes a sphere (here; 3 % smaller on it
  // than its region: the fit's error) or a blend, whose path running around
  // the boss leaves that face bounded by its box (RingBlendIsBoundedByItsBox).
  const test::LabelledMesh part = test::random_cad_part(3);
  Options opt;
  opt.proxies = part.num_patches();
  const Result result = approximate(part.mesh, opt);
  int blends = 0;
  for (const auto& r : result.regions) blends += type_of(r.proxy) == ProxyType::Blend;
  Expectations want;
  want.min_trimmed = double(result.regions.size() - blends) / result.regions.size();
  want.closed = blends == 0;
  want.area_tolerance = 0.05;
  want.area_share = 0.9;
  check_export(part.mesh, result.labels, result.regions, part.name + " default types", want);
}

// A rolling-ball blend around a curved path (one quadratic span), the mesh
// on its exact surface: the pipe is a B-spline within 1e-7 of the diagonal.
TEST(Step, BlendStripIsATrimmedPipe) {
  Blend blend;
  blend.control = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0.3}};
  blend.radius = 0.2;
  auto c = [&](double t) {
    const auto& P = blend.control;
    return Eigen::Vector3d((1 - t) * (1 - t) * P[0] + 2 * t * (1 - t) * P[1] + t * t * P[2]);
  };
  auto dc = [&](double t) {
    const auto& P = blend.control;
    return Eigen::Vector3d(2 * (1 - t) * (P[1] - P[0]) + 2 * t * (P[2] - P[1]));
  };
  Mesh m;
  const int along = 60, around = 24;
  for (int j = 0; j <= along; ++j) {
    const double t = 0.1 + 0.8 * j / along;
    const Eigen::Vector3d z = dc(t).normalized();
    const Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ()).normalized(), y = z.cross(x);
    for (int i = 0; i <= around; ++i) {
      const double phi = 2.0 * i / around;  // radians: a partial tube
      m.positions.push_back(c(t) + blend.radius * (std::cos(phi) * x + std::sin(phi) * y));
    }
  }
  test::add_grid_triangles(m, 0, around, along);
  // Outward: away from the path.
  for (auto& tri : m.triangles) {
    const Eigen::Vector3d a = m.positions[tri[0]], b = m.positions[tri[1]], d = m.positions[tri[2]];
    const Eigen::Vector3d n = (b - a).cross(d - a);
    if (n.dot(normal_at(blend, (a + b + d) / 3)) < 0) std::swap(tri[1], tri[2]);
  }
  ASSERT_LT(std::abs(signed_distance(blend, m.positions[around * 3 + 5])), 1e-9);
  Region r;
  r.proxy = blend;
  Expectations want;
  want.closed = false;
  check_export(m, std::vector<int>(m.num_faces(), 0), {r}, "blend_strip", want);
}

// A closed component that is one region, on a sphere or a ring torus, is
// the whole surface: its natural face (seams and poles), trimmed exactly, one
// closed shell with no free edge. It was bounded by the parameter box of its
// vertices, a face a little short of closed, with four free edges.
TEST(Step, AWholeSphereOrTorusIsOneClosedFace) {
  const Eigen::Vector3d c(0.3, -0.2, 0.5);
  const int rings = 48, sectors = 96;
  Mesh ball = test::sphere_cap(c, 1.5, M_PI * (rings - 1) / rings, rings - 1, sectors);
  const int pole = static_cast<int>(ball.positions.size());
  ball.positions.push_back(c - Eigen::Vector3d(0, 0, 1.5));
  for (int j = 0; j < sectors; ++j)
    ball.triangles.push_back({pole - sectors + j, pole, pole - sectors + (j + 1) % sectors});
  std::vector<Region> sphere(1);
  sphere[0].proxy = Sphere{c, 1.5};
  check_export(ball, std::vector<int>(ball.num_faces(), 0), sphere, "whole sphere");

  Torus t;
  t.center = c;
  t.axis = Eigen::Vector3d(1, 2, 2).normalized();
  t.major_radius = 2.0;
  t.minor_radius = 0.6;
  const Mesh ring = test::torus_patch(t, 0, 2 * M_PI, 120, 0, 2 * M_PI, 48);
  std::vector<Region> torus(1);
  torus[0].proxy = t;
  check_export(ring, std::vector<int>(ring.num_faces(), 0), torus, "whole torus");
}

TEST(Step, RingBlendIsBoundedByItsBox) {
  // The boss's fillet, without tori, is a rolling-ball blend whose path runs
  // around the boss: its region is a band the open pipe cannot carry, so the
  // face is bounded by its parameter box and the report says so.
  const test::LabelledMesh boss = test::filleted_boss();
  Options opt;
  opt.proxies = boss.num_patches();
  const Result result = approximate(boss.mesh, opt);
  int blends = 0;
  for (const auto& r : result.regions) blends += type_of(r.proxy) == ProxyType::Blend;
  ASSERT_GE(blends, 1);
  Expectations want;
  want.min_trimmed = double(result.regions.size() - blends) / result.regions.size();
  want.closed = false;
  check_export(boss.mesh, result.labels, result.regions, "boss", want);
}

TEST(Step, TheApplicationsOwnStepSettingIsGivenBack) {
  // The export writes its file's uncertainty as the largest tolerance by
  // OpenCASCADE's global setting; an application writing STEP itself keeps
  // what it chose.
  STEPControl_Controller::Init();
  const int mode = Interface_Static::IVal("write.precision.mode");
  const double value = Interface_Static::RVal("write.precision.val");
  ASSERT_TRUE(Interface_Static::SetIVal("write.precision.mode", 2));  // "user": write.precision.val
  ASSERT_TRUE(Interface_Static::SetRVal("write.precision.val", 0.5));
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  m.triangles = {{0, 1, 2}};
  std::vector<Region> regions(1);
  regions[0].proxy = Plane{{0, 0, 0}, {0, 0, 1}};
  const std::string text = step_text(m, {0}, regions);
  // The file's uncertainty is its edges' tolerance (about 1e-7 of the
  // diagonal here), not the application's 0.5.
  const std::size_t at = text.find("UNCERTAINTY_MEASURE_WITH_UNIT(LENGTH_MEASURE(");
  ASSERT_NE(at, std::string::npos);
  const double uncertainty = std::stod(text.substr(at + std::string("UNCERTAINTY_MEASURE_WITH_UNIT(LENGTH_MEASURE(").size()));
  EXPECT_LT(uncertainty, 1e-5);
  EXPECT_EQ(Interface_Static::IVal("write.precision.mode"), 2);
  EXPECT_EQ(Interface_Static::RVal("write.precision.val"), 0.5);
  Interface_Static::SetIVal("write.precision.mode", mode);
  Interface_Static::SetRVal("write.precision.val", value);
}

TEST(Step, TheHeaderTimeStampIsFixedSoTheSameInputGivesTheSameFile) {
  // OpenCASCADE stamps the header with the time of the run; the export
  // writes StepOptions::time_stamp, SOURCE_DATE_EPOCH or 1970-01-01.
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  m.triangles = {{0, 1, 2}};
  std::vector<Region> regions(1);
  regions[0].proxy = Plane{{0, 0, 0}, {0, 0, 1}};
  const auto stamp = [](const std::string& text) {
    const std::size_t at = text.find("FILE_NAME(");
    if (at == std::string::npos) return std::string();
    const std::size_t open = text.find("','", at);
    return open == std::string::npos ? std::string() : text.substr(open + 3, 19);
  };
  unsetenv("SOURCE_DATE_EPOCH");
  const std::string first = step_text(m, {0}, regions);
  EXPECT_EQ(stamp(first), "1970-01-01T00:00:00");
  EXPECT_EQ(step_text(m, {0}, regions), first);
  setenv("SOURCE_DATE_EPOCH", "1766620800", 1);
  EXPECT_EQ(stamp(step_text(m, {0}, regions)), "2025-12-25T00:00:00");
  setenv("SOURCE_DATE_EPOCH", "not a number", 1);
  EXPECT_EQ(stamp(step_text(m, {0}, regions)), "1970-01-01T00:00:00");
  unsetenv("SOURCE_DATE_EPOCH");
  StepOptions options;
  options.time_stamp = "2026-12-25T10:20:30";
  EXPECT_EQ(stamp(step_text(m, {0}, regions, nullptr, options)), "2026-12-25T10:20:30");
}

TEST(Step, DegenerateRegionsDoNotCrash) {
  // A bowtie: two triangles meeting at one vertex, one region (its boundary
  // touches itself), and a one-triangle region.
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}, {1, 1, 0}};
  m.triangles = {{0, 1, 2}, {0, 3, 4}, {1, 5, 2}};
  std::vector<Region> regions(2);
  regions[0].proxy = Plane{{0, 0, 0}, {0, 0, 1}};
  regions[1].proxy = Plane{{0, 0, 0}, {0, 0, 1}};
  regions[1].id = 1;
  const ReadBack rb = export_and_read(m, {0, 0, 1}, regions, "bowtie");
  EXPECT_EQ(rb.faces.size(), 2u);
  for (const auto& f : rb.report.faces) EXPECT_TRUE(f.trimmed || !f.problem.empty());
  EXPECT_THROW(write_step(m, {0, 0, 2}, regions, temp_file("bad.step").string()), InputError);
  EXPECT_FALSE(fs::exists(temp_file("bad.step")));
}

// ---- the command line --------------------------------------------------

class StepCli : public test::CliTest {
 protected:
  // The data section: the header holds the time of writing.
  static std::string data_of(const fs::path& p) {
    const std::string s = test::read_all(p);
    const auto at = s.find("DATA;");
    return at == std::string::npos ? "" : s.substr(at);
  }
  void approximate_part() {
    const test::LabelledMesh part = test::capped_cylinder(0.5, 1.5);
    test::write_off((dir_ / "part.off").string(), part.mesh);
    const auto r = run("approximate " + (dir_ / "part.off").string() + " -k 3 -o " + (dir_ / "out").string() +
                       " --error-samples 0 --quiet");
    ASSERT_EQ(r.code, 0) << r.err;
  }
};

TEST_F(StepCli, ApproximateWritesStepAndExportStepWritesTheSame) {
  approximate_part();
  const fs::path step = dir_ / "out" / "primitives.step";
  ASSERT_TRUE(fs::exists(step));
  const std::string first = data_of(step);
  EXPECT_NE(first.find("CYLINDRICAL_SURFACE"), std::string::npos);
  EXPECT_NE(first.find("PLANE"), std::string::npos);
  fs::remove(step);
  const auto r = run("export-step " + (dir_ / "out").string() + " --quiet");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(data_of(step), first);
  // Without segmentation.ply, the mesh report.json names.
  fs::remove(dir_ / "out" / "segmentation.ply");
  fs::remove(step);
  const auto r2 = run("export-step " + (dir_ / "out").string() + " --quiet");
  ASSERT_EQ(r2.code, 0) << r2.err;
  EXPECT_EQ(data_of(step), first);
  const std::string report = test::read_all(dir_ / "out" / "report.json");
  EXPECT_NE(report.find("\"step\""), std::string::npos);
}

TEST_F(StepCli, MissingFolderIsOneLineError) {
  const auto r = run("export-step " + (dir_ / "nowhere").string());
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("nowhere"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "nowhere"));
}

TEST_F(StepCli, BrokenInputsAreOneLineErrorsAndNoFile) {
  approximate_part();
  const fs::path out = dir_ / "out";
  const std::string proxies = test::read_all(out / "proxies.json");
  fs::remove(out / "primitives.step");
  struct Case {
    std::string name, content, needle;
  };
  const std::string radius_key = "\"radius\":";
  std::string bad_radius = proxies;
  const auto at = bad_radius.find(radius_key);
  ASSERT_NE(at, std::string::npos);
  bad_radius.insert(at + radius_key.size(), " -");
  // A direction that is not of unit length (the tester's [0, 0, 0] normal
  // and [0, 0, 100] axis were accepted: faces bounded by their boxes,
  // "gp_Dir() - input vector has zero norm", exit 0).
  auto with_direction = [&](const char* type, const char* key, std::vector<double> value) {
    nlohmann::json j = nlohmann::json::parse(proxies);
    for (auto& p : j["proxies"])
      if (p["type"] == type) {
        p["parameters"][key] = value;
        return j.dump(1);
      }
    ADD_FAILURE() << "no " << type << " in proxies.json";
    return proxies;
  };
  for (const Case& c : {Case{"truncated", proxies.substr(0, proxies.size() / 2), "proxies.json"},
                        Case{"negative radius", bad_radius, "proxies.json"},
                        Case{"zero plane normal", with_direction("plane", "normal", {0, 0, 0}), "invalid plane"},
                        Case{"long cylinder axis", with_direction("cylinder", "axis", {0, 0, 100}),
                             "invalid cylinder"},
                        Case{"no proxies", "{}", "proxies.json"}}) {
    SCOPED_TRACE(c.name);
    std::ofstream(out / "proxies.json", std::ios::binary) << c.content;
    const auto r = run("export-step " + out.string());
    EXPECT_EQ(r.code, 1) << r.err;
    EXPECT_NE(r.err.find(c.needle), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(out / "primitives.step"));
  }
  std::ofstream(out / "proxies.json", std::ios::binary) << proxies;
  fs::remove(out / "labels.txt");
  const auto r = run("export-step " + out.string());
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("labels.txt"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out / "primitives.step"));
}

}  // namespace
}  // namespace hvsa

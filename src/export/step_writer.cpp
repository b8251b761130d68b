// write_step: one face per region (step_surface, step_face), sewn into shells
// (BRepBuilderAPI_Sewing), written by STEPControl_Writer.
#include <BRepBuilderAPI_Sewing.hxx>
#include <BRepCheck_Analyzer.hxx>
#include <BRepGProp.hxx>
#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <GProp_GProps.hxx>
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <STEPControl_Writer.hxx>
#include <Standard_Failure.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Compound.hxx>
#include <TopoDS_Shell.hxx>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <unistd.h>

#include "hvsa/errors.h"
#include "hvsa/step.h"
#include "region_boundary.h"
#include "step_face.h"
#include "trim_points.h"
#include "step_surface.h"

namespace hvsa {
namespace {

namespace fs = std::filesystem;
using namespace step_export;

double triangle_area(const Mesh& m, int t, Eigen::Vector3d* normal = nullptr) {
  const auto& tri = m.triangles[t];
  const Eigen::Vector3d n =
      (m.positions[tri[1]] - m.positions[tri[0]]).cross(m.positions[tri[2]] - m.positions[tri[0]]);
  if (normal) *normal = n;
  return 0.5 * n.norm();
}

// +1 when the region's outward normal (normal_at, negated when flipped) is
// the surface's ∂u × ∂v, by a vote of its triangles' centroids.
int outward_sign(const Mesh& mesh, const std::vector<int>& triangles, const Region& region,
                 const FramedSurface& s) {
  double vote = 0;
  const std::size_t step = std::max<std::size_t>(1, triangles.size() / 64);
  for (std::size_t i = 0; i < triangles.size(); i += step) {
    const auto& tri = mesh.triangles[triangles[i]];
    const Eigen::Vector3d c = (mesh.positions[tri[0]] + mesh.positions[tri[1]] + mesh.positions[tri[2]]) / 3;
    try {
      const gp_Pnt2d uv = s.parameters(c);
      gp_Pnt p;
      gp_Vec du, dv;
      s.surface->D1(uv.X(), uv.Y(), p, du, dv);
      const gp_Vec n = du.Crossed(dv);
      Eigen::Vector3d want = normal_at(region.proxy, c);
      if (region.normal_flipped) want = -want;
      const double d = n.X() * want.x() + n.Y() * want.y() + n.Z() * want.z();
      if (std::isfinite(d)) vote += d > 0 ? 1 : d < 0 ? -1 : 0;
    } catch (...) {
    }
  }
  return vote < 0 ? -1 : 1;
}

// OpenCASCADE's messages (the writer's statistics) would go to stdout.
void silence_occt() {
  static std::once_flag once;
  std::call_once(once, [] {
    const Handle(Message_Messenger)& m = Message::DefaultMessenger();
    m->ChangePrinters().Clear();
  });
}

}  // namespace

std::string step_text(const Mesh& mesh, const std::vector<int>& triangle_labels,
                      const std::vector<Region>& regions, StepReport* report_out,
                      const StepOptions& options) {
  silence_occt();
  if (triangle_labels.size() != mesh.num_faces())
    throw InputError("STEP export: " + std::to_string(triangle_labels.size()) + " labels for " +
                     std::to_string(mesh.num_faces()) + " triangles");
  const int k = static_cast<int>(regions.size());
  for (int l : triangle_labels)
    if (l < 0 || l >= k)
      throw InputError("STEP export: label " + std::to_string(l) + " is not a region below " + std::to_string(k));
  for (int r = 0; r < k; ++r)
    if (!is_valid(regions[r].proxy))
      throw InputError("STEP export: region " + std::to_string(r) + " has an invalid " +
                       std::string(type_name(regions[r].proxy)));
  StepReport report;
  report.diagonal = bounding_box_diagonal(mesh);
  const double diag = report.diagonal > 0 ? report.diagonal : 1.0;

  std::vector<std::vector<int>> triangles(k);
  for (std::size_t t = 0; t < mesh.num_faces(); ++t) triangles[triangle_labels[t]].push_back(static_cast<int>(t));
  const std::vector<RegionBoundary> boundaries = region_boundaries(mesh, triangle_labels, k);

  std::vector<TopoDS_Face> faces(k);
  SharedTopology shared;
  {
    std::vector<double> area(k, 0.0);
    for (int r = 0; r < k; ++r)
      for (int t : triangles[r]) area[r] += triangle_area(mesh, t);
    if (options.trim_tolerance > 0 && options.trim_edge_fraction > 0)
      shared.trim_tolerance = boundary_trim_tolerances(mesh, boundaries, area, options.trim_tolerance * diag,
                                                       options.trim_edge_fraction);
  }
  std::vector<StepFace> info(k);
  auto tell = [&](double fraction) {
    if (options.progress) options.progress(fraction);
  };
  for (int r = 0; r < k; ++r) {
    tell(0.7 * r / k);
    StepFace& f = info[r];
    f.region = r;
    f.type = std::string(type_name(regions[r].proxy));
    std::vector<int> vertices;
    for (int t : triangles[r]) {
      f.region_area += triangle_area(mesh, t);
      for (int v : mesh.triangles[t]) vertices.push_back(v);
    }
    std::sort(vertices.begin(), vertices.end());
    vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
    // Each vertex projected once (a blend's projection is a search).
    std::vector<Eigen::Vector3d> on_proxy(vertices.size());
    for (std::size_t i = 0; i < vertices.size(); ++i)
      on_proxy[i] = project(regions[r].proxy, mesh.positions[vertices[i]]);
    for (int t : triangles[r]) {
      Eigen::Vector3d q[3];
      for (int j = 0; j < 3; ++j)
        q[j] = on_proxy[std::lower_bound(vertices.begin(), vertices.end(), mesh.triangles[t][j]) - vertices.begin()];
      const double a = 0.5 * (q[1] - q[0]).cross(q[2] - q[0]).norm();
      if (std::isfinite(a)) f.projected_area += a;
    }
    if (vertices.empty()) {
      f.problem = "no triangles";
      continue;
    }
    std::vector<Eigen::Vector3d> points;
    for (int v : vertices) points.push_back(mesh.positions[v]);
    try {
      // A sphere gets other frames when a pole falls inside its region: the
      // poles turned, then a pole at the region's centre (a cap around it).
      const int variants = type_of(regions[r].proxy) == ProxyType::Sphere ? 3 : 1;
      RegionFace rf;
      for (int variant = 0; variant < variants && !rf.trimmed; ++variant) {
        const FramedSurface s =
            framed_surface(regions[r].proxy, points, options.blend_tolerance * diag, variant);
        f.approximation_error = s.approximation_error;
        const int outward = outward_sign(mesh, triangles[r], regions[r], s);
        RegionFace attempt = region_face(mesh, s, boundaries[r], vertices, outward, diag, options.trim_tolerance * diag, shared);
        if (variant == 0 || attempt.trimmed) rf = attempt;
      }
      faces[r] = rf.face;
      f.trimmed = rf.trimmed;
      f.problem = rf.problem;
      f.edge_tolerance = rf.edge_tolerance;
      if (faces[r].IsNull() && f.problem.empty()) f.problem = "no face could be made";
    } catch (const Standard_Failure& e) {
      f.problem = std::string("OpenCASCADE: ") + e.GetMessageString();
    } catch (const std::exception& e) {
      f.problem = e.what();
    }
  }

  tell(0.7);
  // Sew where the boundaries meet: two regions' faces share the same polyline.
  BRepBuilderAPI_Sewing sewing(options.sewing_tolerance * diag);
  int added = 0;
  for (const auto& f : faces)
    if (!f.IsNull()) sewing.Add(f), ++added;
  TopoDS_Shape sewn;
  bool sewn_ok = false;
  if (added > 0) {
    try {
      sewing.Perform();
      sewn = sewing.SewedShape();
      report.free_edges = static_cast<std::size_t>(sewing.NbFreeEdges());
      sewn_ok = true;
    } catch (const Standard_Failure& e) {
      // The faces already share their common edges: keep them unsewn.
      report.sewing_problem = e.GetMessageString();
      BRep_Builder b;
      TopoDS_Compound c;
      b.MakeCompound(c);
      for (const auto& f : faces)
        if (!f.IsNull()) b.Add(c, f);
      sewn = c;
    }
  }
  // The faces in region order, shell by shell.
  BRep_Builder builder;
  std::vector<TopoDS_Shell> shells;
  std::vector<std::vector<std::pair<int, TopoDS_Face>>> shell_faces;
  std::vector<int> face_shell(k, -1);
  std::vector<TopoDS_Face> sewn_face(k);
  for (int r = 0; r < k; ++r)
    if (!faces[r].IsNull())
      try {
        sewn_face[r] = TopoDS::Face(sewn_ok && sewing.IsModified(faces[r]) ? sewing.Modified(faces[r]) : faces[r]);
      } catch (const Standard_Failure&) {
        sewn_face[r] = faces[r];
      }
  if (!sewn.IsNull()) {
    int index = 0;
    for (TopExp_Explorer sh(sewn, TopAbs_SHELL); sh.More(); sh.Next(), ++index) {
      shell_faces.emplace_back();
      for (TopExp_Explorer fe(sh.Current(), TopAbs_FACE); fe.More(); fe.Next())
        for (int r = 0; r < k; ++r)
          if (face_shell[r] < 0 && !sewn_face[r].IsNull() && fe.Current().IsSame(sewn_face[r])) {
            face_shell[r] = index;
            shell_faces.back().emplace_back(r, TopoDS::Face(fe.Current()));
            break;
          }
    }
    for (int r = 0; r < k; ++r)
      if (face_shell[r] < 0 && !sewn_face[r].IsNull()) {
        face_shell[r] = static_cast<int>(shell_faces.size());
        shell_faces.push_back({{r, sewn_face[r]}});
      }
  }
  TopoDS_Compound compound;
  builder.MakeCompound(compound);
  for (auto& list : shell_faces) {
    std::sort(list.begin(), list.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    TopoDS_Shell shell;
    builder.MakeShell(shell);
    for (const auto& [r, f] : list) {
      builder.Add(shell, f);
      report.faces.push_back(info[r]);
    }
    shell.Closed(BRep_Tool::IsClosed(shell));
    builder.Add(compound, shell);
    shells.push_back(shell);
  }
  for (int r = 0; r < k; ++r)
    if (face_shell[r] < 0) report.faces.push_back(info[r]);  // not in the file
  report.shells = shells.size();
  const TopoDS_Shape shape = shells.size() == 1 ? TopoDS_Shape(shells[0]) : TopoDS_Shape(compound);
  tell(0.8);
  // In parallel over the sub-shapes: the check of a large shape costs seconds.
  const BRepCheck_Analyzer analyzer(shape, Standard_True, Standard_True);
  report.valid = !shells.empty() && analyzer.IsValid();
  for (auto& f : report.faces) {
    try {  // Standard_NoSuchObject for a face the shape does not hold
      f.valid = !sewn_face[f.region].IsNull() && analyzer.IsValid(sewn_face[f.region]);
      if (f.valid)
        for (TopExp_Explorer e(sewn_face[f.region], TopAbs_EDGE); e.More(); e.Next())
          f.valid = f.valid && analyzer.IsValid(e.Current());
    } catch (const Standard_Failure&) {
      f.valid = false;
    }
    if (f.trimmed) ++report.trimmed;
    if (!sewn_face[f.region].IsNull()) {
      GProp_GProps props;
      // The adaptive integration: the fixed Gauss rule is off by percents on pipes.
      BRepGProp::SurfaceProperties(sewn_face[f.region], props, 1e-6);
      f.area = props.Mass();
    }
  }

  tell(0.9);
  // STEPControl_Writer writes files only: a private temporary one, read back.
  const fs::path tmp = fs::temp_directory_path() /
                       ("hvsa-step-" + std::to_string(::getpid()) + "-" +
                        std::to_string(reinterpret_cast<std::uintptr_t>(&report)) + ".step");
  std::string text;
  {
    STEPControl_Writer writer;
    if (writer.Transfer(shape, STEPControl_AsIs) != IFSelect_RetDone)
      throw InputError("STEP export: OpenCASCADE could not translate the shape");
    if (writer.Write(tmp.string().c_str()) != IFSelect_RetDone) {
      std::error_code ec;
      fs::remove(tmp, ec);
      throw InputError(tmp.string() + ": OpenCASCADE could not write the STEP file");
    }
    std::ifstream in(tmp, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    text = ss.str();
    std::error_code ec;
    fs::remove(tmp, ec);
  }
  tell(1.0);
  if (report_out) *report_out = std::move(report);
  return text;
}

StepReport write_step(const Mesh& mesh, const std::vector<int>& triangle_labels,
                      const std::vector<Region>& regions, const std::string& path,
                      const StepOptions& options) {
  StepReport report;
  const std::string text = step_text(mesh, triangle_labels, regions, &report, options);
  const std::string tmp = path + ".tmp-" + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    out.close();
    if (!out) {
      std::error_code ec;
      fs::remove(tmp, ec);
      throw InputError(path + ": cannot write");
    }
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw InputError(path + ": cannot write (" + ec.message() + ")");
  }
  return report;
}

}  // namespace hvsa

// write_step: one face per region (step_surface, step_face), sewn into shells
// (BRepBuilderAPI_Sewing), written by STEPControl_Writer.
#include <APIHeaderSection_MakeHeader.hxx>
#include <BRepBuilderAPI_Sewing.hxx>
#include <BRepCheck_Analyzer.hxx>
#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <Geom2d_Curve.hxx>
#include <Geom_Surface.hxx>
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <STEPControl_Controller.hxx>
#include <StepBasic_Product.hxx>
#include <StepData_StepModel.hxx>
#include <STEPControl_Writer.hxx>
#include <Interface_Static.hxx>
#include <Standard_Failure.hxx>
#include <TCollection_HAsciiString.hxx>
#include <TopExp_Explorer.hxx>
#include <memory>
#include <TopTools_ListOfShape.hxx>
#include <TopTools_IndexedDataMapOfShapeListOfShape.hxx>
#include <TopExp.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Compound.hxx>
#include <TopoDS_Shell.hxx>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <unistd.h>

#include "hvsa/errors.h"
#include "hvsa/step.h"
#include "brep_status.h"
#include "face_area.h"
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

// StepOptions::time_stamp, or what it says when empty.
std::string header_time_stamp(const StepOptions& options) {
  if (!options.time_stamp.empty()) return options.time_stamp;
  std::time_t when = 0;
  if (const char* epoch = std::getenv("SOURCE_DATE_EPOCH")) {
    char* end = nullptr;
    const long long s = std::strtoll(epoch, &end, 10);
    if (end != epoch && *end == '\0' && s >= 0) when = static_cast<std::time_t>(s);
  }
  std::tm utc{};
  gmtime_r(&when, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%S", &utc);
  return text;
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

// The file's uncertainty (GLOBAL_UNCERTAINTY_ASSIGNED_CONTEXT) is the
// shape's largest tolerance, not OpenCASCADE's default, the average one. A
// reader takes it for the file's precision and re-derives every pcurve
// farther than it from its edge's 3D curve, within that precision: where
// two proxies do not meet, a shared edge lies off both surfaces, and the
// faces read back then differ from the ones written (mech-holes-shark
// k = 30: four cylinder faces by -0.67 to +2.2 % of their area at the
// average; none by more than 1e-6 at the largest). The setting is
// OpenCASCADE's global one: held, and given back, while the file is
// written, so that an application's own STEP writing keeps its own.
class LargestToleranceAsUncertainty {
 public:
  LargestToleranceAsUncertainty() : lock_(mutex()) {
    static std::once_flag once;
    std::call_once(once, [] { STEPControl_Controller::Init(); });
    previous_ = Interface_Static::IVal("write.precision.mode");
    Interface_Static::SetIVal("write.precision.mode", 1);
  }
  ~LargestToleranceAsUncertainty() { Interface_Static::SetIVal("write.precision.mode", previous_); }
  LargestToleranceAsUncertainty(const LargestToleranceAsUncertainty&) = delete;
  LargestToleranceAsUncertainty& operator=(const LargestToleranceAsUncertainty&) = delete;

 private:
  static std::mutex& mutex() {
    static std::mutex m;
    return m;
  }
  std::lock_guard<std::mutex> lock_;
  int previous_ = 0;
};

// The file's header and its product carry no trace of the run: OpenCASCADE
// stamps the header with the time and numbers its products by a counter of
// the process (the second export of a shape in one process, from Python or
// a batch, differed from the first).
void make_reproducible(const Handle(StepData_StepModel)& model, const StepOptions& options) {
  APIHeaderSection_MakeHeader header(model);
  header.SetTimeStamp(new TCollection_HAsciiString(header_time_stamp(options).c_str()));
  for (Standard_Integer i = 1; i <= model->NbEntities(); ++i)
    if (const auto product = Handle(StepBasic_Product)::DownCast(model->Value(i)); !product.IsNull()) {
      product->SetId(new TCollection_HAsciiString("hvsa primitives"));
      product->SetName(new TCollection_HAsciiString("hvsa primitives"));
    }
}

}  // namespace

// The faces in shells, in region order shell by shell (report.faces in that
// order, then the regions without a face); sewn, or grouped by the edges
// they share. Fills report's free_edges, shells and sewing_problem, and
// face[r], region r's face as the shape holds it.
TopoDS_Shape assemble(const std::vector<TopoDS_Face>& faces, const std::vector<StepFace>& info, double tolerance,
                      bool sew, StepReport& report, std::vector<TopoDS_Face>& face) {
  const int k = static_cast<int>(faces.size());
  BRep_Builder builder;
  face = faces;
  // Per region, the shell it goes in (-1: none yet).
  std::vector<int> shell_of(k, -1);
  int shells = 0;
  if (sew) {
    BRepBuilderAPI_Sewing sewing(tolerance);
    for (const auto& f : faces)
      if (!f.IsNull()) sewing.Add(f);
    try {
      sewing.Perform();
      const TopoDS_Shape sewn = sewing.SewedShape();
      report.free_edges = static_cast<std::size_t>(sewing.NbFreeEdges());
      for (int r = 0; r < k; ++r)
        if (!faces[r].IsNull() && sewing.IsModified(faces[r])) face[r] = TopoDS::Face(sewing.Modified(faces[r]));
      for (TopExp_Explorer sh(sewn, TopAbs_SHELL); sh.More(); sh.Next(), ++shells)
        for (TopExp_Explorer fe(sh.Current(), TopAbs_FACE); fe.More(); fe.Next())
          for (int r = 0; r < k; ++r)
            if (shell_of[r] < 0 && !face[r].IsNull() && fe.Current().IsSame(face[r])) {
              face[r] = TopoDS::Face(fe.Current());
              shell_of[r] = shells;
              break;
            }
    } catch (const Standard_Failure& e) {
      report.sewing_problem = e.GetMessageString();
      face = faces;
      std::fill(shell_of.begin(), shell_of.end(), -1);
      shells = 0;
    }
  } else {
    // Faces that share an edge are in one shell; an edge of one face only
    // (not a seam it uses twice, not a pole's degenerate edge) is free.
    TopoDS_Compound all;
    builder.MakeCompound(all);
    for (const auto& f : faces)
      if (!f.IsNull()) builder.Add(all, f);
    TopTools_IndexedDataMapOfShapeListOfShape by_edge;
    TopExp::MapShapesAndUniqueAncestors(all, TopAbs_EDGE, TopAbs_FACE, by_edge);
    std::vector<int> root(k);
    for (int r = 0; r < k; ++r) root[r] = r;
    auto find = [&](int r) {
      while (root[r] != r) r = root[r] = root[root[r]];
      return r;
    };
    auto region_of = [&](const TopoDS_Shape& f) {
      for (int r = 0; r < k; ++r)
        if (!faces[r].IsNull() && faces[r].IsSame(f)) return r;
      return -1;
    };
    report.free_edges = 0;
    for (int i = 1; i <= by_edge.Extent(); ++i) {
      const TopoDS_Edge& e = TopoDS::Edge(by_edge.FindKey(i));
      const TopTools_ListOfShape& owners = by_edge.FindFromIndex(i);
      if (owners.Extent() == 1) {
        const TopoDS_Face& f = TopoDS::Face(owners.First());
        if (!BRep_Tool::Degenerated(e) && !BRep_Tool::IsClosed(e, f)) ++report.free_edges;
        continue;
      }
      const int first = region_of(owners.First());
      for (TopTools_ListIteratorOfListOfShape it(owners); it.More(); it.Next()) {
        const int r = region_of(it.Value());
        if (first >= 0 && r >= 0) root[find(r)] = find(first);
      }
    }
    std::vector<int> index(k, -1);
    for (int r = 0; r < k; ++r)
      if (!faces[r].IsNull()) {
        int& i = index[find(r)];
        if (i < 0) i = shells++;
        shell_of[r] = i;
      }
  }
  // Faces the shells do not hold (sewing failed, or left one out): one each.
  for (int r = 0; r < k; ++r)
    if (shell_of[r] < 0 && !face[r].IsNull()) shell_of[r] = shells++;
  report.faces.clear();
  TopoDS_Compound compound;
  builder.MakeCompound(compound);
  std::vector<TopoDS_Shell> list;
  for (int i = 0; i < shells; ++i) {
    TopoDS_Shell shell;
    builder.MakeShell(shell);
    for (int r = 0; r < k; ++r)
      if (shell_of[r] == i) {
        builder.Add(shell, face[r]);
        report.faces.push_back(info[r]);
      }
    shell.Closed(BRep_Tool::IsClosed(shell));
    builder.Add(compound, shell);
    list.push_back(shell);
  }
  for (int r = 0; r < k; ++r)
    if (shell_of[r] < 0) report.faces.push_back(info[r]);  // not in the file
  report.shells = list.size();
  return list.size() == 1 ? TopoDS_Shape(list[0]) : TopoDS_Shape(compound);
}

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
  std::vector<double> area(k, 0.0);
  for (int r = 0; r < k; ++r)
    for (int t : triangles[r]) area[r] += triangle_area(mesh, t);
  if (options.trim_tolerance > 0 && options.trim_edge_fraction > 0)
    shared.trim_tolerance =
        boundary_trim_tolerances(mesh, boundaries, area, options.trim_tolerance * diag, options.trim_edge_fraction);
  std::vector<StepFace> info(k);
  auto tell = [&](double fraction) {
    if (options.progress) options.progress(fraction);
  };
  // Region r's face: trimmed by its boundary, sharing its chains with the
  // faces made before; or, when `refused` says why it may not be, bounded by
  // its outline (else its parameter box) on edges of its own.
  auto make_face = [&](int r, const std::string& refused) {
    StepFace& f = info[r];
    f = StepFace{};
    f.region = r;
    f.type = std::string(type_name(regions[r].proxy));
    f.region_area = area[r];
    std::vector<int> vertices;
    for (int t : triangles[r]) {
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
      return;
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
        SharedTopology own;
        RegionFace attempt = region_face(mesh, s, boundaries[r], triangles[r], vertices, outward, diag,
                                         options.trim_tolerance * diag, refused.empty() ? shared : own, refused);
        if (variant == 0 || attempt.trimmed) rf = attempt;
      }
      faces[r] = rf.face;
      f.trimmed = rf.trimmed;
      f.outlined = rf.outlined;
      f.outline_share = rf.outline_share;
      f.problem = rf.problem;
      f.edge_tolerance = rf.edge_tolerance;
      if (faces[r].IsNull() && f.problem.empty()) f.problem = "no face could be made";
    } catch (const Standard_Failure& e) {
      f.problem = std::string("OpenCASCADE: ") + e.GetMessageString();
    } catch (const std::exception& e) {
      f.problem = e.what();
    }
  };
  for (int r = 0; r < k; ++r) {
    tell(0.7 * r / k);
    make_face(r, "");
  }

  tell(0.7);
  // Sew where the boundaries meet: two regions' faces share the same
  // polyline. Sewing may still rebuild a face (on a part whose fallback
  // faces leave many free edges, cheese at k = 20, it made five valid faces
  // invalid); then the faces, which already share their common edges, are
  // grouped into shells by those edges instead, when that passes the check.
  std::vector<TopoDS_Face> sewn_face(k);
  std::unique_ptr<BRepCheck_Analyzer> analyzer;
  TopoDS_Shape shape;
  const StepReport before_assembly = report;
  // Whether region r's face, as the shape holds it, passes the check with
  // its edges.
  auto valid_in_shape = [&](int r) {
    try {  // Standard_NoSuchObject for a face the shape does not hold
      bool valid = !sewn_face[r].IsNull() && analyzer->IsValid(sewn_face[r]);
      for (TopExp_Explorer e(sewn_face[r], TopAbs_EDGE); valid && e.More(); e.Next())
        valid = analyzer->IsValid(e.Current());
      return valid;
    } catch (const Standard_Failure&) {
      return false;
    }
  };
  // A face valid alone may fail among the others (a neighbour made after it
  // added its pcurves to their shared edges: the 1.08M-face subdivided
  // TR12J at k = 200 had one blend face so, BRepCheck_UnorientableShape,
  // and the whole shape failed). Such faces are made again on edges of
  // their own, and the shape assembled again, up to kRounds times.
  constexpr int kRounds = 3;
  for (int round = 0; round < kRounds; ++round) {
    report = before_assembly;
    for (bool sew : {true, false}) {
      StepReport attempt = before_assembly;
      std::vector<TopoDS_Face> attempt_face(k);
      const TopoDS_Shape assembled =
          assemble(faces, info, options.sewing_tolerance * diag, sew, attempt, attempt_face);
      tell(0.8);
      // In parallel over the sub-shapes: the check of a large shape costs seconds.
      auto check = std::make_unique<BRepCheck_Analyzer>(assembled, Standard_True, Standard_True);
      attempt.valid = attempt.shells > 0 && check->IsValid();
      if (sew || attempt.valid) {
        report = std::move(attempt);
        sewn_face = std::move(attempt_face);
        analyzer = std::move(check);
        shape = assembled;
      }
      if (report.valid) break;
    }
    if (report.valid || round + 1 == kRounds) break;
    std::vector<std::pair<int, std::string>> remake;
    for (int r = 0; r < k; ++r)
      if (!faces[r].IsNull() && info[r].trimmed && !valid_in_shape(r))
        remake.emplace_back(r, sewn_face[r].IsNull() ? std::string("not in the shape")
                                                     : first_status(*analyzer, sewn_face[r]));
    if (remake.empty()) break;
    BRep_Builder builder;
    for (const auto& [r, status] : remake) {
      // Its pcurves come off the edges its neighbours keep.
      TopLoc_Location location;
      const Handle(Geom_Surface) surface = BRep_Tool::Surface(faces[r], location);
      for (TopExp_Explorer e(faces[r], TopAbs_EDGE); e.More(); e.Next()) {
        const TopoDS_Edge& edge = TopoDS::Edge(e.Current());
        builder.UpdateEdge(edge, Handle(Geom2d_Curve)(), surface, location, BRep_Tool::Tolerance(edge));
      }
      make_face(r, "the trimmed face fails BRepCheck among the others (" + status + ")");
    }
  }
  for (auto& f : report.faces) {
    f.valid = valid_in_shape(f.region);
    if (f.trimmed) ++report.trimmed;
    if (f.outlined) ++report.outlined;
    if (!sewn_face[f.region].IsNull()) f.area = face_area(sewn_face[f.region]);
  }

  tell(0.9);
  // STEPControl_Writer writes files only: a private temporary one, read back.
  const fs::path tmp = fs::temp_directory_path() /
                       ("hvsa-step-" + std::to_string(::getpid()) + "-" +
                        std::to_string(reinterpret_cast<std::uintptr_t>(&report)) + ".step");
  std::string text;
  {
    const LargestToleranceAsUncertainty uncertainty;
    STEPControl_Writer writer;
    if (writer.Transfer(shape, STEPControl_AsIs) != IFSelect_RetDone)
      throw InputError("STEP export: OpenCASCADE could not translate the shape");
    make_reproducible(writer.Model(), options);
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

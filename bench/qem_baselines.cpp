#include "qem_baselines.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/distance.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Bounded_normal_change_filter.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/GarlandHeckbert_plane_policies.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/GarlandHeckbert_probabilistic_plane_policies.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/GarlandHeckbert_triangle_policies.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/LindstromTurk_cost.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/LindstromTurk_placement.h>
#include <CGAL/Surface_mesh_simplification/edge_collapse.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <utility>

#include "hvsa/distance.h"
#include "hvsa/remesh.h"

namespace bench {
namespace {

namespace SMS = CGAL::Surface_mesh_simplification;
namespace PMP = CGAL::Polygon_mesh_processing;
using K = CGAL::Simple_cartesian<double>;
using SurfaceMesh = CGAL::Surface_mesh<K::Point_3>;
using Clock = std::chrono::steady_clock;

Eigen::Vector3d box_centre(const hvsa::Mesh& mesh) {
  if (mesh.positions.empty()) return Eigen::Vector3d::Zero();
  Eigen::Vector3d lo = mesh.positions[0], hi = lo;
  for (const auto& p : mesh.positions) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return 0.5 * (lo + hi);
}

/// The indexed mesh as a halfedge mesh, coordinates relative to `centre`, as
/// hvsa's remesher builds it: triangles with a repeated vertex dropped, the
/// soup oriented (which splits non-manifold vertices), then every triangle
/// added (only an exact duplicate can still fail, and carries no surface).
template <typename Point>
CGAL::Surface_mesh<Point> to_surface_mesh(const hvsa::Mesh& mesh, const Eigen::Vector3d& centre) {
  std::vector<Point> points;
  points.reserve(mesh.num_vertices());
  for (const auto& p : mesh.positions) {
    const Eigen::Vector3d q = p - centre;
    points.emplace_back(q.x(), q.y(), q.z());
  }
  std::vector<std::array<std::size_t, 3>> polygons;
  polygons.reserve(mesh.num_faces());
  for (const auto& t : mesh.triangles) {
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) continue;
    polygons.push_back({std::size_t(t[0]), std::size_t(t[1]), std::size_t(t[2])});
  }
  PMP::orient_polygon_soup(points, polygons);
  CGAL::Surface_mesh<Point> sm;
  using Vertex = typename CGAL::Surface_mesh<Point>::Vertex_index;
  std::vector<Vertex> vertex;
  vertex.reserve(points.size());
  for (const auto& p : points) vertex.push_back(sm.add_vertex(p));
  for (const auto& p : polygons) sm.add_face(vertex[p[0]], vertex[p[1]], vertex[p[2]]);
  return sm;
}

/// Back to an indexed mesh (removed elements skipped, isolated vertices
/// dropped), `centre` added back.
hvsa::Mesh to_mesh(const SurfaceMesh& sm, const Eigen::Vector3d& centre) {
  hvsa::Mesh out;
  std::vector<int> index(sm.number_of_vertices() + sm.number_of_removed_vertices(), -1);
  out.triangles.reserve(sm.number_of_faces());
  for (const auto f : sm.faces()) {
    std::array<int, 3> t{};
    int i = 0;
    for (const auto v : CGAL::vertices_around_face(sm.halfedge(f), sm)) {
      int& id = index[std::size_t(v)];
      if (id < 0) {
        id = int(out.positions.size());
        const auto& p = sm.point(v);
        out.positions.push_back(Eigen::Vector3d(p.x(), p.y(), p.z()) + centre);
      }
      if (i < 3) t[std::size_t(i)] = id;
      ++i;
    }
    out.triangles.push_back(t);
  }
  return out;
}

/// Stop once the mesh has at most `target` triangles. CGAL 5.5 has no face
/// count predicate (Count_stop_predicate counts edges; Face_count_stop_predicate
/// came with 5.6); Surface_mesh counts its faces in O(1).
class FaceCountStop {
 public:
  FaceCountStop(const SurfaceMesh& sm, std::size_t target) : sm_(&sm), target_(target) {}
  template <typename FT, typename Profile>
  bool operator()(const FT&, const Profile&, std::size_t, std::size_t) const {
    return sm_->number_of_faces() <= target_;
  }

 private:
  const SurfaceMesh* sm_;
  std::size_t target_;
};

/// One run of edge_collapse on `sm`; returns its wall time.
using Collapse = std::function<double(SurfaceMesh& sm, std::size_t target)>;

template <typename Params>
double timed_collapse(SurfaceMesh& sm, std::size_t target, const Params& params) {
  const auto t = Clock::now();
  SMS::edge_collapse(sm, FaceCountStop(sm, target), params);
  return std::chrono::duration<double>(Clock::now() - t).count();
}

/// A Garland–Heckbert policy: constructed on the mesh it decimates (it keeps
/// its quadrics in a property map of that mesh), outside the timed call.
template <typename Policies>
Collapse garland_heckbert(bool filter) {
  return [filter](SurfaceMesh& sm, std::size_t target) {
    Policies policies(sm);
    auto params = CGAL::parameters::get_cost(policies.get_cost()).get_placement(policies.get_placement());
    if (filter) return timed_collapse(sm, target, params.filter(SMS::Bounded_normal_change_filter<>()));
    return timed_collapse(sm, target, params);
  };
}

Collapse lindstrom_turk(bool filter) {
  return [filter](SurfaceMesh& sm, std::size_t target) {
    auto params = CGAL::parameters::get_cost(SMS::LindstromTurk_cost<SurfaceMesh>())
                      .get_placement(SMS::LindstromTurk_placement<SurfaceMesh>());
    if (filter) return timed_collapse(sm, target, params.filter(SMS::Bounded_normal_change_filter<>()));
    return timed_collapse(sm, target, params);
  };
}

struct CgalVariant {
  std::string name;
  Collapse run;
};

const std::vector<CgalVariant>& cgal_variants() {
  static const std::vector<CgalVariant> variants = {
      {"plane", garland_heckbert<SMS::GarlandHeckbert_plane_policies<SurfaceMesh, K>>(false)},
      {"plane+filter", garland_heckbert<SMS::GarlandHeckbert_plane_policies<SurfaceMesh, K>>(true)},
      {"prob-plane",
       garland_heckbert<SMS::GarlandHeckbert_probabilistic_plane_policies<SurfaceMesh, K>>(false)},
      {"prob-plane+filter",
       garland_heckbert<SMS::GarlandHeckbert_probabilistic_plane_policies<SurfaceMesh, K>>(true)},
      {"triangle", garland_heckbert<SMS::GarlandHeckbert_triangle_policies<SurfaceMesh, K>>(false)},
      {"triangle+filter", garland_heckbert<SMS::GarlandHeckbert_triangle_policies<SurfaceMesh, K>>(true)},
      {"LT", lindstrom_turk(false)},
      {"LT+filter", lindstrom_turk(true)},
  };
  return variants;
}

constexpr const char* kHvsaSimplify = "hvsa simplify";

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

std::vector<std::string> qem_variant_names() {
  std::vector<std::string> names;
  for (const auto& v : cgal_variants()) names.push_back(v.name);
  names.push_back(kHvsaSimplify);
  return names;
}

std::vector<QemVariant> run_qem_variants(const hvsa::Mesh& input, std::size_t target_faces,
                                         int timing_runs) {
  return run_qem_variants(input, target_faces, timing_runs, {});
}

std::vector<QemVariant> run_qem_variants(const hvsa::Mesh& input, std::size_t target_faces,
                                         int timing_runs, const std::vector<std::string>& only) {
  const std::vector<std::string> all = qem_variant_names();
  for (const auto& name : only)
    if (std::find(all.begin(), all.end(), name) == all.end())
      throw std::invalid_argument("run_qem_variants: unknown variant '" + name + "'");
  const auto wanted = [&](const std::string& name) {
    return only.empty() || std::find(only.begin(), only.end(), name) != only.end();
  };
  const int runs = std::max(1, timing_runs);
  const Eigen::Vector3d centre = box_centre(input);
  const SurfaceMesh base = to_surface_mesh<K::Point_3>(input, centre);

  std::vector<QemVariant> out;
  for (const auto& v : cgal_variants()) {
    if (!wanted(v.name)) continue;
    std::vector<double> seconds;
    SurfaceMesh sm;
    for (int r = 0; r < runs; ++r) {
      sm = base;  // a fresh copy each run
      seconds.push_back(sm.number_of_faces() > target_faces ? v.run(sm, target_faces) : 0.0);
    }
    QemVariant q;
    q.name = v.name;
    q.mesh = to_mesh(sm, centre);
    q.faces = q.mesh.num_faces();
    q.seconds = median(seconds);
    out.push_back(std::move(q));
  }
  if (wanted(kHvsaSimplify)) {
    std::vector<double> seconds;
    QemVariant q;
    q.name = kHvsaSimplify;
    for (int r = 0; r < runs; ++r) {
      const auto t = Clock::now();
      q.mesh = hvsa::simplify_qem(input, target_faces);
      seconds.push_back(std::chrono::duration<double>(Clock::now() - t).count());
    }
    q.faces = q.mesh.num_faces();
    q.seconds = median(seconds);
    out.push_back(std::move(q));
  }
  return out;
}

double QemError::reported_hausdorff() const {
  return std::isnan(crosscheck) ? hausdorff : std::max(hausdorff, crosscheck);
}

double cgal_hausdorff_percent(const hvsa::Mesh& a, const hvsa::Mesh& b) {
  using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Sm = CGAL::Surface_mesh<Epick::Point_3>;
  const double diag = hvsa::bounding_box_diagonal(a);
  const Eigen::Vector3d centre = box_centre(a);  // the same shift for both
  const Sm sa = to_surface_mesh<Epick::Point_3>(a, centre);
  const Sm sb = to_surface_mesh<Epick::Point_3>(b, centre);
  if (sa.is_empty() || sb.is_empty() || diag <= 0) return std::numeric_limits<double>::quiet_NaN();
  // The parallel version needs TBB and METIS and is not built by Debian's
  // CGAL (USE_PARALLEL_BEHD): sequential.
  const double h =
      PMP::bounded_error_symmetric_Hausdorff_distance<CGAL::Sequential_tag>(sa, sb, 1e-4 * diag);
  return 100.0 * h / diag;
}

QemError measure_error(const hvsa::Mesh& input, const hvsa::Mesh& coarse, bool crosscheck) {
  QemError e;
  const double diag = hvsa::bounding_box_diagonal(input);
  try {
    const hvsa::DistanceReport d = hvsa::measure_distance(input, coarse);
    e.hausdorff = 100.0 * d.hausdorff / diag;
    e.rms = 100.0 * d.rms / diag;
  } catch (const std::exception&) {  // e.g. a coarse mesh without any face of positive area
    e.hausdorff = e.rms = std::numeric_limits<double>::quiet_NaN();
    return e;
  }
  if (crosscheck) e.crosscheck = cgal_hausdorff_percent(input, coarse);
  return e;
}

std::vector<MeasuredVariant> measure_variants(const hvsa::Mesh& input, std::vector<QemVariant> variants,
                                              bool crosscheck) {
  std::vector<MeasuredVariant> out;
  out.reserve(variants.size());
  for (auto& v : variants) {
    MeasuredVariant m;
    m.error = measure_error(input, v.mesh, crosscheck);
    m.variant = std::move(v);
    out.push_back(std::move(m));
  }
  return out;
}

int best_by_hausdorff(const std::vector<MeasuredVariant>& variants) {
  int best = -1;
  for (std::size_t i = 0; i < variants.size(); ++i) {
    const double h = variants[i].error.reported_hausdorff();
    if (std::isnan(h)) continue;  // not measurable: never the best
    if (best < 0 || h < variants[std::size_t(best)].error.reported_hausdorff()) best = int(i);
  }
  return best;
}

}  // namespace bench

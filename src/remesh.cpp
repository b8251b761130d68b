// Structure-weighted QEM remeshing (paper §4) and plain QEM, on CGAL's
// Surface_mesh_simplification. CGAL stays inside this file.
#include "hvsa/remesh.h"

// CGAL's Garland–Heckbert storage default-constructs its per-vertex 4x4
// matrices in a way GCC 12 flags as maybe-uninitialized; they are all
// written by initialize() before use.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Bounded_normal_change_filter.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/GarlandHeckbert_triangle_policies.h>
#include <CGAL/Surface_mesh_simplification/Edge_collapse_visitor_base.h>
#include <CGAL/Surface_mesh_simplification/edge_collapse.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <string>

#include "hvsa/errors.h"
#include "hvsa/projection.h"

namespace hvsa {
namespace {

namespace SMS = CGAL::Surface_mesh_simplification;
namespace PMP = CGAL::Polygon_mesh_processing;
using K = CGAL::Simple_cartesian<double>;
using Point = K::Point_3;
using SurfaceMesh = CGAL::Surface_mesh<Point>;
using VertexIndex = SurfaceMesh::Vertex_index;
using FaceIndex = SurfaceMesh::Face_index;
using HalfedgeIndex = SurfaceMesh::Halfedge_index;
using RegionMap = SurfaceMesh::Property_map<FaceIndex, int>;
using Quadrics = SMS::GarlandHeckbert_triangle_policies<SurfaceMesh, K>;

constexpr int kBorder = -1;  // the "region" beyond a mesh border

Eigen::Vector3d to_eigen(const Point& p) { return {p.x(), p.y(), p.z()}; }
Point to_point(const Eigen::Vector3d& p) { return {p.x(), p.y(), p.z()}; }

/// A halfedge mesh built from an indexed mesh. Triangles with a repeated
/// vertex are left out (they have no surface); CGAL's soup orientation splits
/// non-manifold vertices so that every remaining triangle can be added.
/// Coordinates are relative to the bounding-box centre: quadrics of points
/// far from the origin (1e5 and beyond) lose all their digits otherwise.
struct HalfedgeMesh {
  SurfaceMesh sm;
  RegionMap region;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
};

Eigen::Vector3d bounding_box_centre(const Mesh& mesh) {
  if (mesh.positions.empty()) return Eigen::Vector3d::Zero();
  Eigen::Vector3d lo = mesh.positions[0], hi = lo;
  for (const auto& p : mesh.positions) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return 0.5 * (lo + hi);
}

HalfedgeMesh build_halfedge_mesh(const Mesh& mesh, const std::vector<int>& labels) {
  const Eigen::Vector3d centre = bounding_box_centre(mesh);
  std::vector<Point> points;
  points.reserve(mesh.num_vertices());
  for (const auto& p : mesh.positions) points.push_back(to_point(p - centre));
  std::vector<std::vector<std::size_t>> polygons;
  std::vector<int> polygon_label;
  polygons.reserve(mesh.num_faces());
  for (std::size_t f = 0; f < mesh.num_faces(); ++f) {
    const auto& t = mesh.triangles[f];
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) continue;
    polygons.push_back({std::size_t(t[0]), std::size_t(t[1]), std::size_t(t[2])});
    polygon_label.push_back(labels.empty() ? 0 : labels[f]);
  }
  PMP::orient_polygon_soup(points, polygons);

  HalfedgeMesh out;
  out.centre = centre;
  out.region = out.sm.add_property_map<FaceIndex, int>("f:region", 0).first;
  std::vector<VertexIndex> vertex(points.size());
  for (std::size_t v = 0; v < points.size(); ++v) vertex[v] = out.sm.add_vertex(points[v]);
  for (std::size_t i = 0; i < polygons.size(); ++i) {
    const auto& p = polygons[i];
    const FaceIndex f = out.sm.add_face(vertex[p[0]], vertex[p[1]], vertex[p[2]]);
    // After orientation only an exact duplicate of a triangle can fail; the
    // copy carries no extra surface.
    if (f != SurfaceMesh::null_face()) out.region[f] = polygon_label[i];
  }
  return out;
}

/// The regions around a vertex (kBorder for a mesh border), at most 3 kept:
/// three already make it an anchor.
struct VertexLabels {
  std::array<int, 3> id{};
  int count = 0;
  void add(int r) {
    for (int i = 0; i < count; ++i)
      if (id[i] == r) return;
    if (count < 3) id[count++] = r;
  }
  bool contains(int r) const { return std::find(id.begin(), id.begin() + count, r) != id.begin() + count; }
  bool same_set(const VertexLabels& o) const {
    if (count != o.count) return false;
    for (int i = 0; i < count; ++i)
      if (!o.contains(id[i])) return false;
    return true;
  }
};

enum class Status { Interior = 0, Boundary = 1, Anchor = 2 };

Status status_of(const VertexLabels& l) {
  return l.count <= 1 ? Status::Interior : l.count == 2 ? Status::Boundary : Status::Anchor;
}

int face_label(const RegionMap& region, FaceIndex f) {
  return f == SurfaceMesh::null_face() ? kBorder : region[f];
}

VertexLabels labels_around(const SurfaceMesh& sm, const RegionMap& region, VertexIndex v) {
  VertexLabels l;
  for (HalfedgeIndex h : CGAL::halfedges_around_target(v, sm)) l.add(face_label(region, sm.face(h)));
  return l;
}

/// Point of segment [a, b] minimising the quadric (a 1D quadratic, clamped).
Eigen::Vector4d segment_minimum(const Eigen::Matrix4d& q, const Eigen::Vector4d& a,
                                const Eigen::Vector4d& b) {
  const Eigen::Vector4d d = b - a;
  const double qa = d.dot(q * d), qb = a.dot(q * d);
  double t = 0.5;
  if (qa > 0 && std::isfinite(qa)) t = std::clamp(-qb / qa, 0.0, 1.0);
  return a + t * d;
}

/// A point near x on both proxies: averaged projections, which converge to
/// the nearest point of their intersection when the proxies cross at a
/// clear angle. Where they are nearly tangent (two planes of a smooth part)
/// their intersection may lie far away although both pass close to x; then
/// the move is capped by one averaged projection, which stays within the
/// larger of x's two distances.
Eigen::Vector3d onto_both(const Proxy& a, const Proxy& b, const Eigen::Vector3d& x) {
  const Eigen::Vector3d once = 0.5 * (project(a, x) + project(b, x));
  const double reach = std::max(std::abs(signed_distance(a, x)), std::abs(signed_distance(b, x)));
  Eigen::Vector3d y = once;
  for (int it = 0; it < 50; ++it) {
    const Eigen::Vector3d next = 0.5 * (project(a, y) + project(b, y));
    const double step = (next - y).norm();
    y = next;
    if (step <= 1e-12 * (1.0 + y.norm())) break;
  }
  // Within 3 times the distances (crossing at more than about 20 degrees).
  if (y.allFinite() && (y - x).norm() <= 3 * reach) return y;
  return once.allFinite() ? once : x;
}

/// Cost and placement of a collapse under the structure rules (remesh.h),
/// on top of CGAL's Garland–Heckbert quadrics.
class StructurePolicy {
 public:
  using Update_tag = CGAL::Tag_true;  // edge_collapse calls initialize / update_after_collapse

  /// proxies == nullptr: plain QEM, every collapse allowed at the optimum.
  /// Otherwise the proxy of each region, in the halfedge mesh's coordinates.
  StructurePolicy(SurfaceMesh& sm, RegionMap region, const RemeshOptions& options,
                  const std::vector<Proxy>* proxies)
      : quadrics_(sm), region_(region), options_(&options), proxies_(proxies) {}

  template <typename VertexPointMap, typename Traits>
  void initialize(const SurfaceMesh& sm, const VertexPointMap vpm, const Traits& gt) const {
    quadrics_.initialize(sm, vpm, gt);
  }
  template <typename Profile, typename Vertex>
  void update_after_collapse(const Profile& profile, const Vertex kept) const {
    quadrics_.update_after_collapse(profile, kept);
  }

  // Placement: none when the collapse would cut across the structure.
  template <typename Profile>
  boost::optional<Point> operator()(const Profile& profile) const {
    const Decision d = decide(profile);
    // CGAL asks for the cost right after the placement of the same profile.
    *last_ = {true, profile.v0(), profile.v1(), profile.p0(), profile.p1(), d};
    if (!d.allowed) return {};
    return to_point(d.position);
  }

  // Cost: quadric error at the placement times F of the vertex that moves.
  template <typename Profile>
  boost::optional<double> operator()(const Profile& profile,
                                     const boost::optional<Point>& placement) const {
    if (!placement) return {};
    const LastDecision& last = *last_;
    const bool same = last.valid && last.v0 == profile.v0() && last.v1 == profile.v1() &&
                      last.p0 == profile.p0() && last.p1 == profile.p1();
    last_->valid = false;
    const Decision d = same ? last.decision : decide(profile);
    if (!d.allowed) return {};
    const Eigen::Matrix4d q = quadric(profile);
    const Eigen::Vector4d p(placement->x(), placement->y(), placement->z(), 1.0);
    const double error = std::max(0.0, p.dot(q * p));
    if (!proxies_ || options_->cost == RemeshCost::Quadric) return error * d.factor;
    const double dev = proxy_deviation(profile, to_eigen(*placement));
    if (options_->cost == RemeshCost::ProxyDeviation) return dev * dev * d.factor;
    // Triangle quadrics weigh each face by 4·area², the trace of their 3×3 block.
    const double weight = q.topLeftCorner<3, 3>().trace();
    const double mean_squared = weight > 0 ? error / weight : 0.0;
    return std::max(dev * dev, mean_squared) * d.factor;
  }

 private:
  struct Decision {
    bool allowed = false;
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    double factor = 1;
  };
  struct LastDecision {
    bool valid = false;
    VertexIndex v0, v1;
    Point p0, p1;
    Decision decision;
  };
  // Shared: CGAL copies the policy once as cost and once as placement.
  std::shared_ptr<LastDecision> last_ = std::make_shared<LastDecision>();
  // The fan a collapse leaves, reused between calls (no allocation per edge).
  mutable std::vector<K::Triangle_3> fan_;

  template <typename Profile>
  Eigen::Matrix4d quadric(const Profile& profile) const {
    return Eigen::Matrix4d(get(quadrics_.vcm(), profile.v0())) +
           Eigen::Matrix4d(get(quadrics_.vcm(), profile.v1()));
  }

  /// Largest distance from their regions' proxies of the triangles that the
  /// collapse leaves around the new vertex x, sampled at corners, edge
  /// midpoints and centroids.
  template <typename Profile>
  double proxy_deviation(const Profile& profile, const Eigen::Vector3d& x) const {
    const SurfaceMesh& sm = profile.surface_mesh();
    const VertexIndex v0 = profile.v0(), v1 = profile.v1();
    double worst = 0;
    fan_.clear();
    for (const VertexIndex centre : {v0, v1})
      for (HalfedgeIndex h : CGAL::halfedges_around_target(centre, sm)) {
        const FaceIndex f = sm.face(h);
        if (f == SurfaceMesh::null_face()) continue;
        std::array<Eigen::Vector3d, 3> c;
        int i = 0;
        bool has_other = false;  // the face holds both ends: it goes with the edge
        for (VertexIndex v : CGAL::vertices_around_face(sm.halfedge(f), sm)) {
          if (i == 3) break;
          if (v == v0 || v == v1) {
            has_other = has_other || v != centre;
            c[i++] = x;
          } else {
            c[i++] = to_eigen(sm.point(v));
          }
        }
        if (has_other) continue;
        // The surface the collapse removes must stay close: the two old
        // positions against the new fan (the other direction of Hausdorff).
        const K::Triangle_3 t(to_point(c[0]), to_point(c[1]), to_point(c[2]));
        if (!t.is_degenerate()) fan_.push_back(t);
        const Proxy* pr = proxy(region_[f]);
        if (!pr) continue;
        const Eigen::Vector3d samples[] = {c[0], c[1], c[2], 0.5 * (c[0] + c[1]), 0.5 * (c[1] + c[2]),
                                           0.5 * (c[2] + c[0]), (c[0] + c[1] + c[2]) / 3.0};
        // The distance from a plane is affine, so its largest magnitude over
        // a triangle is at a corner; curved proxies need the inner samples
        // (a chord's midpoint lies inside a sphere).
        const int used = std::holds_alternative<Plane>(*pr) ? 3 : 7;
        for (int j = 0; j < used; ++j) {
          const Eigen::Vector3d& s = samples[j];
          const double dist = std::abs(signed_distance(*pr, s));
          if (std::isfinite(dist)) worst = std::max(worst, dist);
        }
      }
    // Each old position's distance counts only where it exceeds the rest, so
    // the search over the fan stops at the first triangle within `worst`.
    for (const Point& old : {profile.p0(), profile.p1()}) {
      double near = std::numeric_limits<double>::infinity();
      for (const K::Triangle_3& t : fan_) {
        near = std::min(near, CGAL::squared_distance(old, t));
        if (near <= worst * worst) break;
      }
      if (std::isfinite(near)) worst = std::max(worst, std::sqrt(near));
    }
    return worst;
  }

  double factor(Status s) const {
    return s == Status::Interior ? 1.0 : s == Status::Boundary ? options_->boundary_factor
                                                               : options_->anchor_factor;
  }

  const Proxy* proxy(int region) const {
    if (region < 0 || region >= int(proxies_->size())) return nullptr;
    return &(*proxies_)[region];
  }

  template <typename Profile>
  Eigen::Vector3d optimum(const Profile& profile) const {
    const Eigen::Vector3d p0 = to_eigen(profile.p0()), p1 = to_eigen(profile.p1());
    const Eigen::Vector4d opt = quadrics_.construct_optimum(
        quadric(profile), Eigen::Vector4d(p0.x(), p0.y(), p0.z(), 1),
        Eigen::Vector4d(p1.x(), p1.y(), p1.z(), 1));
    const Eigen::Vector3d x = opt.head<3>() / opt(3);
    // A nearly singular quadric (a flat or cylindrical neighbourhood) puts
    // its "optimum" anywhere along a line or plane, possibly far away; such
    // a vertex would tear the mesh. Keep it within the edge's reach, else
    // take the best of the ends and the midpoint.
    const Eigen::Vector3d mid = 0.5 * (p0 + p1);
    if (x.allFinite() && (x - mid).norm() <= (p1 - p0).norm()) return x;
    const Eigen::Matrix4d q = quadric(profile);
    auto error = [&](const Eigen::Vector3d& y) {
      const Eigen::Vector4d h(y.x(), y.y(), y.z(), 1.0);
      return h.dot(q * h);
    };
    Eigen::Vector3d best = mid;
    for (const Eigen::Vector3d& y : {p0, p1})
      if (error(y) < error(best)) best = y;
    return best;
  }

  template <typename Profile>
  Decision decide(const Profile& profile) const {
    if (!proxies_) return {true, optimum(profile), 1.0};
    const SurfaceMesh& sm = profile.surface_mesh();
    const VertexLabels l0 = labels_around(sm, region_, profile.v0());
    const VertexLabels l1 = labels_around(sm, region_, profile.v1());
    const Status s0 = status_of(l0), s1 = status_of(l1);
    VertexLabels edge;
    edge.add(face_label(region_, sm.face(profile.v0_v1())));
    edge.add(face_label(region_, sm.face(profile.v1_v0())));
    const Eigen::Vector3d p0 = to_eigen(profile.p0()), p1 = to_eigen(profile.p1());
    const double length = (p1 - p0).norm();
    Decision d;

    if (s0 == Status::Interior && s1 == Status::Interior) {
      // Inside one region: the QEM optimum (CGAL's, with its singular-case fallback).
      Eigen::Vector3d x = optimum(profile);
      if (options_->placement == RemeshPlacement::OnProxies)
        if (const Proxy* pr = proxy(l0.id[0])) {
          const Eigen::Vector3d y = project(*pr, x);
          if (y.allFinite() && (y - x).norm() <= 2 * length) x = y;
        }
      d = {true, x, 1.0};
    } else if (s0 == Status::Boundary && s1 == Status::Boundary) {
      // Along a boundary only: same two regions, and the edge is on it.
      if (!l0.same_set(l1) || !edge.same_set(l0)) return d;
      const Eigen::Vector4d y = segment_minimum(quadric(profile), Eigen::Vector4d(p0.x(), p0.y(), p0.z(), 1),
                                                Eigen::Vector4d(p1.x(), p1.y(), p1.z(), 1));
      Eigen::Vector3d x = y.head<3>();
      if (options_->placement == RemeshPlacement::OnProxies) {
        const Proxy* a = proxy(l0.id[0]);
        const Proxy* b = proxy(l0.id[1]);
        if (a && b) x = onto_both(*a, *b, x);
        else if (a || b) {
          const Eigen::Vector3d z = project(a ? *a : *b, x);
          if (z.allFinite() && (z - x).norm() <= 2 * length) x = z;
        }
      }
      d = {true, x, factor(Status::Boundary)};
    } else if (s0 == Status::Anchor && s1 == Status::Anchor) {
      return d;  // anchors never move
    } else {
      // Into the vertex of higher status, which stays where it is.
      const bool first_stays = s0 > s1;
      const VertexLabels& moving = first_stays ? l1 : l0;
      const VertexLabels& staying = first_stays ? l0 : l1;
      const Status moving_status = first_stays ? s1 : s0;
      if (moving_status == Status::Boundary) {
        if (!edge.same_set(moving)) return d;
        for (int i = 0; i < moving.count; ++i)
          if (!staying.contains(moving.id[i])) return d;
      }
      d = {true, first_stays ? p0 : p1, factor(moving_status)};
    }
    if (options_->weighting == RemeshWeighting::EitherVertex)
      d.factor = std::max(factor(s0), factor(s1));
    if (!d.position.allFinite()) d.allowed = false;
    return d;
  }

  Quadrics quadrics_;
  RegionMap region_;
  const RemeshOptions* options_;
  const std::vector<Proxy>* proxies_;
};

/// Stops when the mesh has at most `target` triangles (Surface_mesh counts
/// them in O(1); CGAL may remove more than the two faces of an edge, e.g.
/// degenerate ones first).
class FaceCountStop {
 public:
  FaceCountStop(const SurfaceMesh* sm, std::size_t target) : sm_(sm), target_(target) {}
  template <typename F, typename Profile>
  bool operator()(const F&, const Profile&, std::size_t, std::size_t) const {
    return sm_->number_of_faces() <= target_;
  }

 private:
  const SurfaceMesh* sm_;
  std::size_t target_;
};

struct CollapseCounter : SMS::Edge_collapse_visitor_base<SurfaceMesh> {
  std::size_t* collapses = nullptr;
  template <typename Profile>
  void OnCollapsed(const Profile&, VertexIndex) {
    ++*collapses;
  }
};

/// Runs CGAL's edge collapse with `policy` down to `target` triangles;
/// nothing when the mesh is not larger. Returns the number of collapses.
std::size_t collapse(HalfedgeMesh& h, const StructurePolicy& policy, std::size_t target) {
  std::size_t collapses = 0;
  if (h.sm.number_of_faces() <= target) return 0;
  CollapseCounter visitor;
  visitor.collapses = &collapses;
  SMS::edge_collapse(h.sm, FaceCountStop(&h.sm, target),
                     CGAL::parameters::get_cost(policy)
                         .get_placement(policy)
                         .filter(SMS::Bounded_normal_change_filter<>())
                         .visitor(visitor));
  return collapses;
}

struct Extracted {
  Mesh mesh;
  std::vector<int> region;
};

Extracted extract(const HalfedgeMesh& h) {
  Extracted out;
  std::vector<int> index(h.sm.number_of_vertices() + h.sm.number_of_removed_vertices(), -1);
  for (FaceIndex f : h.sm.faces()) {
    std::array<int, 3> t{};
    int i = 0;
    for (VertexIndex v : CGAL::vertices_around_face(h.sm.halfedge(f), h.sm)) {
      int& id = index[std::size_t(v)];
      if (id < 0) {
        id = int(out.mesh.positions.size());
        out.mesh.positions.push_back(to_eigen(h.sm.point(v)) + h.centre);
      }
      if (i < 3) t[i] = id;
      ++i;
    }
    out.mesh.triangles.push_back(t);
    out.region.push_back(h.region[f]);
  }
  return out;
}

}  // namespace

RemeshResult remesh(const Mesh& mesh, const Result& result, const RemeshOptions& options) {
  if (result.labels.size() != mesh.num_faces())
    throw InputError("remesh: " + std::to_string(result.labels.size()) + " labels for " +
                     std::to_string(mesh.num_faces()) + " triangles");
  const Mesh source = options.source == RemeshSource::Projected ? project_vertices(mesh, result) : mesh;
  HalfedgeMesh h = build_halfedge_mesh(source, result.labels);

  RemeshResult out;
  for (VertexIndex v : h.sm.vertices())
    if (!h.sm.is_isolated(v) && status_of(labels_around(h.sm, h.region, v)) == Status::Anchor)
      ++out.anchors;

  std::vector<Proxy> proxies;  // in the halfedge mesh's coordinates
  proxies.reserve(result.regions.size());
  for (const Region& r : result.regions) proxies.push_back(translated(r.proxy, -h.centre));
  const StructurePolicy policy(h.sm, h.region, options, &proxies);
  out.collapses = collapse(h, policy, options.target_faces);
  out.target_reached = h.sm.number_of_faces() <= options.target_faces;
  Extracted e = extract(h);
  out.mesh = std::move(e.mesh);
  out.face_region = std::move(e.region);
  return out;
}

Mesh simplify_qem(const Mesh& mesh, std::size_t target_faces) {
  HalfedgeMesh h = build_halfedge_mesh(mesh, {});
  const RemeshOptions plain;
  const StructurePolicy policy(h.sm, h.region, plain, nullptr);
  collapse(h, policy, target_faces);
  return extract(h).mesh;
}

}  // namespace hvsa

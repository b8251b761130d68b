#include "step_surface.h"

#include "proxies/bspline.h"

#include <ElSLib.hxx>
#include <Extrema_GenLocateExtPS.hxx>
#include <Extrema_POnSurf.hxx>
#include <GeomAdaptor_Surface.hxx>
#include <GeomAPI_ProjectPointOnSurf.hxx>
#include <GeomFill_Pipe.hxx>
#include <Geom_BSplineCurve.hxx>
#include <Geom_BSplineSurface.hxx>
#include <Geom_ConicalSurface.hxx>
#include <Geom_CylindricalSurface.hxx>
#include <Geom_Plane.hxx>
#include <Geom_SphericalSurface.hxx>
#include <Geom_ToroidalSurface.hxx>
#include <TColStd_Array1OfInteger.hxx>
#include <TColStd_Array1OfReal.hxx>
#include <TColgp_Array1OfPnt.hxx>
#include <gp_Ax3.hxx>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

namespace hvsa::step_export {
namespace {

constexpr double kPi = 3.14159265358979323846;

gp_Pnt pnt(const Eigen::Vector3d& p) { return gp_Pnt(p.x(), p.y(), p.z()); }
gp_Dir dir(const Eigen::Vector3d& d) { return gp_Dir(d.x(), d.y(), d.z()); }

Eigen::Vector3d any_perpendicular(const Eigen::Vector3d& a) {
  const Eigen::Vector3d t = std::abs(a.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  return a.cross(t).normalized();
}

// The unit X direction ⟂ axis pointing away from the region's points seen
// from the axis through `origin`: the seam (u = 0) is then on the far side.
Eigen::Vector3d seam_direction(const Eigen::Vector3d& origin, const Eigen::Vector3d& axis,
                               const std::vector<Eigen::Vector3d>& points) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : points) {
    Eigen::Vector3d radial = (p - origin) - axis * axis.dot(p - origin);
    if (radial.norm() > 0) mean += radial.normalized();
  }
  mean -= axis * axis.dot(mean);
  if (mean.norm() < 1e-9 * std::max<std::size_t>(points.size(), 1)) return any_perpendicular(axis);
  return -mean.normalized();
}

// The (u, v) of a point on an elementary surface (ElSLib's own parametrisation).
template <class ElementarySurface>
std::function<gp_Pnt2d(const Eigen::Vector3d&)> elementary_parameters(const ElementarySurface& surface) {
  return [surface](const Eigen::Vector3d& q) {
    double u, v;
    ElSLib::Parameters(surface, pnt(q), u, v);
    return gp_Pnt2d(u, v);
  };
}

gp_Ax3 frame(const Eigen::Vector3d& origin, const Eigen::Vector3d& z, const Eigen::Vector3d& x) {
  return gp_Ax3(pnt(origin), dir(z), dir(x));
}

FramedSurface analytic(const Plane& p, const std::vector<Eigen::Vector3d>& points) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto& q : points) c += q;
  if (!points.empty()) c /= double(points.size());
  c -= p.normal * p.normal.dot(c - p.point);  // on the plane, near the region
  const gp_Pln pln(frame(c, p.normal, any_perpendicular(p.normal)));
  FramedSurface s;
  s.surface = new Geom_Plane(pln);
  s.parameters = elementary_parameters(pln);
  return s;
}

FramedSurface analytic(const Sphere& p, const std::vector<Eigen::Vector3d>& points, int variant) {
  // The region's mean direction on the equator, at u = π; the poles 90° away.
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  std::vector<Eigen::Vector3d> dirs;
  for (const auto& q : points)
    if ((q - p.center).norm() > 0) dirs.push_back((q - p.center).normalized()), mean += dirs.back();
  if (!dirs.empty()) mean /= double(dirs.size());
  Eigen::Vector3d z, x;
  if (mean.norm() > 0.3) {
    x = -mean.normalized();
    // z the direction the region spreads least in, ⟂ x.
    for (const auto& d : dirs) cov += (d - mean) * (d - mean).transpose();
    const Eigen::Matrix3d proj = Eigen::Matrix3d::Identity() - x * x.transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(proj * cov * proj);
    // The largest spread along the equator: z ⟂ x and that direction.
    z = x.cross(eig.eigenvectors().col(2));
    if (!z.allFinite() || z.norm() < 0.5) z = any_perpendicular(x);
    z = (z - x * x.dot(z)).normalized();
  } else {
    // Spread all around the centre (a zone, a whole sphere): the axis of least spread.
    for (const auto& d : dirs) cov += (d - mean) * (d - mean).transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
    z = eig.eigenvectors().col(0).normalized();
    if (!z.allFinite()) z = Eigen::Vector3d::UnitZ();
    x = seam_direction(p.center, z, points);
  }
  if (variant == 1) z = x.cross(z).normalized();
  if (variant == 2) {  // the pole at the region's centre: a cap around it
    z = -x;
    x = any_perpendicular(z);
  }
  const gp_Sphere sphere(frame(p.center, z, x), p.radius);
  FramedSurface s;
  s.surface = new Geom_SphericalSurface(sphere);
  s.parameters = elementary_parameters(sphere);
  s.u_period = 2 * kPi;
  s.v_min = -kPi / 2;
  s.v_max = kPi / 2;
  s.closed = true;
  return s;
}

FramedSurface analytic(const Cylinder& p, const std::vector<Eigen::Vector3d>& points) {
  const gp_Cylinder cyl(frame(p.point, p.axis, seam_direction(p.point, p.axis, points)), p.radius);
  FramedSurface s;
  s.surface = new Geom_CylindricalSurface(cyl);
  s.parameters = elementary_parameters(cyl);
  s.u_period = 2 * kPi;
  return s;
}

FramedSurface analytic(const Cone& p, const std::vector<Eigen::Vector3d>& points) {
  // The reference circle at the region's mean height keeps v small.
  double h = 0;
  for (const auto& q : points) h += p.axis.dot(q - p.apex);
  h = points.empty() ? 1.0 : h / double(points.size());
  if (!(h > 0)) h = 0;
  const double r = h * std::tan(p.half_angle);
  const Eigen::Vector3d origin = p.apex + h * p.axis;
  const gp_Cone cone(frame(origin, p.axis, seam_direction(origin, p.axis, points)), p.half_angle, r);
  FramedSurface s;
  s.surface = new Geom_ConicalSurface(cone);
  s.parameters = elementary_parameters(cone);
  s.u_period = 2 * kPi;
  s.v_min = -h / std::cos(p.half_angle);  // the apex
  return s;
}

FramedSurface analytic(const Torus& p, const std::vector<Eigen::Vector3d>& points) {
  const gp_Torus torus(frame(p.center, p.axis, seam_direction(p.center, p.axis, points)), p.major_radius,
                       p.minor_radius);
  FramedSurface s;
  s.surface = new Geom_ToroidalSurface(torus);
  s.parameters = elementary_parameters(torus);
  s.u_period = 2 * kPi;
  s.v_period = 2 * kPi;
  s.closed = p.major_radius > p.minor_radius;  // a spindle torus passes through itself
  return s;
}

// The centre path with the proxy's end rays as straight quadratic spans,
// long enough for the region's points: control points Q, M before P0 (and
// after Pn) with a double knot at the joint reproduce the original spans and
// keep the path C1.
Handle(Geom_BSplineCurve) extended_path(const Blend& b, const std::vector<Eigen::Vector3d>& points) {
  const auto& P = b.control;
  const int n = static_cast<int>(P.size());
  const int m = n - 2;  // spans of unit length
  auto reach = [&](const Eigen::Vector3d& origin, const Eigen::Vector3d& d) {
    double s = 0;
    for (const auto& q : points) s = std::max(s, d.dot(q - origin));
    return s;
  };
  const Eigen::Vector3d d0 = P[0] - P[1], d1 = P[n - 1] - P[n - 2];
  const double s0 = reach(P[0], d0.normalized()), s1 = reach(P[n - 1], d1.normalized());
  // a: the extension in spans; length 2a|d|.
  const double a = s0 > 0 ? (1.1 * s0 + b.radius) / (2 * d0.norm()) : 0;
  const double c = s1 > 0 ? (1.1 * s1 + b.radius) / (2 * d1.norm()) : 0;
  std::vector<Eigen::Vector3d> poles;
  std::vector<double> knots;
  std::vector<int> mults;
  if (a > 0) {
    poles.push_back(P[0] + 2 * a * d0);
    poles.push_back(P[0] + a * d0);
    knots.push_back(-a), mults.push_back(3);
    knots.push_back(0), mults.push_back(2);
  } else {
    knots.push_back(0), mults.push_back(3);
  }
  for (const auto& q : P) poles.push_back(q);
  for (int i = 1; i < m; ++i) knots.push_back(i), mults.push_back(1);
  if (c > 0) {
    poles.push_back(P[n - 1] + c * d1);
    poles.push_back(P[n - 1] + 2 * c * d1);
    knots.push_back(m), mults.push_back(2);
    knots.push_back(m + c), mults.push_back(3);
  } else {
    knots.push_back(m), mults.push_back(3);
  }
  TColgp_Array1OfPnt cp(1, static_cast<int>(poles.size()));
  for (int i = 0; i < cp.Length(); ++i) cp.SetValue(i + 1, pnt(poles[i]));
  TColStd_Array1OfReal k(1, static_cast<int>(knots.size()));
  TColStd_Array1OfInteger mu(1, static_cast<int>(knots.size()));
  for (int i = 0; i < k.Length(); ++i) k.SetValue(i + 1, knots[i]), mu.SetValue(i + 1, mults[i]);
  Handle(Geom_BSplineCurve) path = new Geom_BSplineCurve(cp, k, mu, 2);
  // The double knots are C1 joints: removing one multiplicity is exact.
  for (int i = path->NbKnots() - 1; i >= 2; --i)
    if (path->Multiplicity(i) == 2) path->RemoveKnot(i, 1, 1e-12 * (1 + b.radius));
  return path;
}

FramedSurface pipe(const Blend& b, const std::vector<Eigen::Vector3d>& points, double tolerance) {
  GeomFill_Pipe pipe(extended_path(b, points), b.radius);
  pipe.Perform(tolerance, Standard_False, GeomAbs_C2, 11, 100);
  if (!pipe.IsDone()) throw std::runtime_error("GeomFill_Pipe failed");
  FramedSurface s;
  s.surface = pipe.Surface();
  s.exact = pipe.ErrorOnSurf() <= 0;
  s.approximation_error = pipe.ErrorOnSurf();
  double u0, u1, v0, v1;
  s.surface->Bounds(u0, u1, v0, v1);
  if (auto bs = Handle(Geom_BSplineSurface)::DownCast(s.surface)) {
    // The tube closes around the path: periodic, so loops may unwrap across it.
    if (bs->IsUClosed() && !bs->IsUPeriodic()) {
      try { bs->SetUPeriodic(); } catch (...) {}
    }
    if (bs->IsVClosed() && !bs->IsVPeriodic()) {
      try { bs->SetVPeriodic(); } catch (...) {}
    }
  }
  s.surface->Bounds(u0, u1, v0, v1);
  if (s.surface->IsUPeriodic()) s.u_period = s.surface->UPeriod(); else s.u_min = u0, s.u_max = u1;
  if (s.surface->IsVPeriodic()) s.v_period = s.surface->VPeriod(); else s.v_min = v0, s.v_max = v1;
  // A point's parameters: the proxy's own closest point on its path gives
  // the start (v is the path's parameter, u the angle about it in the
  // section's frame there) and a local search on the pipe finishes. A
  // result farther than the proxy's distance plus the pipe's approximation
  // error (a wrong branch) falls back to the global search, whose grid over
  // the whole surface was 90 % of the export's time at 10^6 triangles.
  struct Projection {
    Projection(const Blend& b, const Handle(Geom_Surface)& surface, double u0, double u1, double v0,
               double v1)
        : curve(b.control), adaptor(surface), local(adaptor), radius(b.radius),
          spans(double(b.control.size()) - 2), u_lo(u0), u_span(u1 - u0), v_lo(v0), v_hi(v1) {
      global.Init(surface, u0, u1, v0, v1);
    }
    detail::ExtendedCurve curve;
    GeomAdaptor_Surface adaptor;
    Extrema_GenLocateExtPS local;
    GeomAPI_ProjectPointOnSurf global;
    double radius, spans, u_lo, u_span, v_lo, v_hi, error = 0;
  };
  auto projection = std::make_shared<Projection>(b, s.surface, u0, u1, v0, v1);
  projection->error = s.approximation_error;
  s.parameters = [projection](const Eigen::Vector3d& q) {
    Projection& p = *projection;
    const detail::ClosestOnCurve foot = p.curve.closest(q);
    const double v = std::clamp(foot.t * p.spans, p.v_lo, p.v_hi);
    const gp_Pnt a = p.adaptor.Value(p.u_lo, v), c = p.adaptor.Value(p.u_lo + 0.25 * p.u_span, v);
    const Eigen::Vector3d e1 = Eigen::Vector3d(a.X(), a.Y(), a.Z()) - foot.point;
    Eigen::Vector3d e2 = Eigen::Vector3d(c.X(), c.Y(), c.Z()) - foot.point;
    e2 -= e2.dot(e1) / std::max(e1.squaredNorm(), 1e-300) * e1;
    const Eigen::Vector3d d = q - foot.point;
    double angle = std::atan2(d.dot(e2) / std::max(e2.norm(), 1e-300), d.dot(e1) / std::max(e1.norm(), 1e-300));
    if (angle < 0) angle += 2 * kPi;
    const double u = p.u_lo + angle / (2 * kPi) * p.u_span;
    const double expected = std::abs(foot.distance - p.radius);
    p.local.Perform(pnt(q), u, v);
    if (p.local.IsDone() &&
        std::sqrt(p.local.SquareDistance()) <= expected + p.error + 1e-9 * (1 + p.radius)) {
      double lu, lv;
      p.local.Point().Parameter(lu, lv);
      return gp_Pnt2d(lu, lv);
    }
    p.global.Perform(pnt(q));
    if (!p.global.IsDone() || p.global.NbPoints() == 0)
      throw std::runtime_error("a point does not project on the pipe");
    double gu, gv;
    p.global.LowerDistanceParameters(gu, gv);
    return gp_Pnt2d(gu, gv);
  };
  return s;
}

}  // namespace

FramedSurface framed_surface(const Proxy& proxy, const std::vector<Eigen::Vector3d>& points,
                             double tolerance, int variant) {
  return std::visit(
      [&](const auto& p) -> FramedSurface {
        using T = std::decay_t<decltype(p)>;
        if constexpr (std::is_same_v<T, Blend>) return pipe(p, points, tolerance);
        else if constexpr (std::is_same_v<T, Sphere>) return analytic(p, points, variant);
        else return analytic(p, points);
      },
      proxy);
}

}  // namespace hvsa::step_export

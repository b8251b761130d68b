#include "uv_loops.h"

#include <Standard_Failure.hxx>
#include <algorithm>
#include <cmath>
#include <vector>

namespace hvsa::step_export {
namespace {

constexpr double kPi = 3.14159265358979323846;

gp_Pnt pnt(const Eigen::Vector3d& p) { return gp_Pnt(p.x(), p.y(), p.z()); }

double cross(const gp_Pnt2d& o, const gp_Pnt2d& a, const gp_Pnt2d& b) {
  return (a.X() - o.X()) * (b.Y() - o.Y()) - (a.Y() - o.Y()) * (b.X() - o.X());
}

// Where segments ab and cd cross properly (each strictly separates the
// other's ends), as the parameter along ab; negative when they do not.
double crossing(const gp_Pnt2d& a, const gp_Pnt2d& b, const gp_Pnt2d& c, const gp_Pnt2d& d) {
  const double c1 = cross(a, b, c), c2 = cross(a, b, d), c3 = cross(c, d, a), c4 = cross(c, d, b);
  if (!((c1 > 0 && c2 < 0) || (c1 < 0 && c2 > 0)) || !((c3 > 0 && c4 < 0) || (c3 < 0 && c4 > 0))) return -1;
  return c3 / (c3 - c4);
}

// Whether segments ab and cd meet: cross, or touch (an end on the other, or
// overlapping on one line).
bool meet(const gp_Pnt2d& a, const gp_Pnt2d& b, const gp_Pnt2d& c, const gp_Pnt2d& d) {
  const double c1 = cross(a, b, c), c2 = cross(a, b, d), c3 = cross(c, d, a), c4 = cross(c, d, b);
  if ((c1 > 0 && c2 > 0) || (c1 < 0 && c2 < 0) || (c3 > 0 && c4 > 0) || (c3 < 0 && c4 < 0)) return false;
  if (c1 != 0 || c2 != 0 || c3 != 0 || c4 != 0) return true;
  // On one line: overlapping boxes.
  return std::max(std::min(a.X(), b.X()), std::min(c.X(), d.X())) <= std::min(std::max(a.X(), b.X()), std::max(c.X(), d.X())) &&
         std::max(std::min(a.Y(), b.Y()), std::min(c.Y(), d.Y())) <= std::min(std::max(a.Y(), b.Y()), std::max(c.Y(), d.Y()));
}

}  // namespace

double unwrap(double x, double ref, double period) {
  return period > 0 ? x + period * std::round((ref - x) / period) : x;
}

double central(const std::vector<double>& xs, double period) {
  if (xs.empty()) return 0;
  if (period <= 0) {
    double s = 0;
    for (double x : xs) s += x;
    return s / double(xs.size());
  }
  double c = 0, s = 0;
  for (double x : xs) c += std::cos(2 * kPi * x / period), s += std::sin(2 * kPi * x / period);
  if (c == 0 && s == 0) return xs.front();
  const double mean = std::atan2(s, c) * period / (2 * kPi);
  return mean < 0 ? mean + period : mean;
}

gp_Pnt2d centroid(const UvLoop& loop) {
  gp_XY sum(0, 0);
  std::size_t n = 0;
  for (const UvChain& c : loop.chains)
    for (const gp_Pnt2d& uv : c.uv) sum += uv.XY(), ++n;
  return n ? gp_Pnt2d(sum / double(n)) : gp_Pnt2d(0, 0);
}

bool encloses(const UvLoop& loop, const gp_Pnt2d& p) {
  bool in = false;
  for (const UvChain& c : loop.chains)
    for (std::size_t i = 0; i + 1 < c.uv.size(); ++i) {
      const gp_Pnt2d &a = c.uv[i], &b = c.uv[i + 1];
      if ((a.Y() > p.Y()) != (b.Y() > p.Y()) &&
          p.X() < a.X() + (p.Y() - a.Y()) * (b.X() - a.X()) / (b.Y() - a.Y()))
        in = !in;
    }
  return in;
}

void rotate(UvLoop& loop, std::size_t m) {
  if (m == 0 || m >= loop.chains.size()) return;
  const gp_XY turn = loop.chains.back().uv.back().XY() - loop.chains.front().uv.front().XY();
  for (std::size_t c = 0; c < m; ++c)
    for (auto& uv : loop.chains[c].uv) uv.SetXY(uv.XY() + turn);
  std::rotate(loop.chains.begin(), loop.chains.begin() + static_cast<std::ptrdiff_t>(m), loop.chains.end());
}

std::optional<std::size_t> free_seam_start(const UvLoop& loop, const std::function<gp_Pnt2d(const gp_Pnt2d&)>& seam_end,
                            const std::vector<const UvLoop*>& holes, const std::vector<const UvLoop*>& walls,
                            double u_period) {
  // Whether a polyline, moved by `shift`, meets the seam or its copy. The
  // seam is taken less a billionth at either end, where it meets its loops.
  auto crosses = [&](const gp_Pnt2d& p, const gp_Pnt2d& e, const UvLoop& l, double shift) {
    const gp_XY period(u_period, 0), by(shift, 0);
    for (const UvChain& c : l.chains)
      for (std::size_t i = 0; i + 1 < c.uv.size(); ++i) {
        const gp_Pnt2d a(c.uv[i].XY() + by), b(c.uv[i + 1].XY() + by);
        if (meet(p, e, a, b) || meet(gp_Pnt2d(p.XY() + period), gp_Pnt2d(e.XY() + period), a, b)) return true;
      }
    return false;
  };
  for (std::size_t m = 0; m < loop.chains.size(); ++m) {
    const gp_Pnt2d start = loop.chains[m].uv.front(), end = seam_end(start);
    const gp_XY along = (end.XY() - start.XY()) * 1e-9;
    const gp_Pnt2d p(start.XY() + along), e(end.XY() - along);
    bool crossed = false;
    for (const UvLoop* h : holes) {
      const double u0 = h->chains.front().uv.front().X();
      crossed = crossed || crosses(p, e, *h, unwrap(u0, start.X() + 0.5 * u_period, u_period) - u0);
    }
    for (const UvLoop* w : walls)
      for (int turns = -2; turns <= 2 && !crossed && u_period > 0; ++turns) crossed = crosses(p, e, *w, turns * u_period);
    if (!crossed) return m;
  }
  return std::nullopt;
}

UvLoop LoopProjector::project(const Loop& loop, double u_ref, double v_ref) {
  UvLoop out;
  double u = u_ref, v = v_ref;
  bool started = false;
  for (const Chain& chain : loop.chains) {
    UvChain c;
    for (std::size_t i = 0; i < chain.vertices.size(); ++i) {
      const int id = chain.vertices[i];
      // A chain's first vertex is its predecessor's last: the same point.
      if (i == 0 && started) {
        c.ids.push_back(id), c.xyz.push_back(out.chains.back().xyz.back()), c.uv.push_back(out.chains.back().uv.back());
        continue;
      }
      const gp_Pnt2d raw = uv_of(id);
      u = unwrap(raw.X(), u, s_.u_period);
      v = unwrap(raw.Y(), v, s_.v_period);
      started = true;
      c.ids.push_back(id), c.xyz.push_back(pnt(mesh_.positions[id])), c.uv.emplace_back(u, v);
    }
    out.chains.push_back(std::move(c));
  }
  if (untangle_) untangle(out);
  finish(out);
  return out;
}

void LoopProjector::finish(UvLoop& out) const {
  const gp_Pnt2d first = out.chains.front().uv.front();
  const gp_Pnt2d last = out.chains.back().uv.back();
  out.u_winding = out.v_winding = 0;
  if (s_.u_period > 0) out.u_winding = static_cast<int>(std::lround((last.X() - first.X()) / s_.u_period));
  if (s_.v_period > 0) out.v_winding = static_cast<int>(std::lround((last.Y() - first.Y()) / s_.v_period));
  // The closing vertex is the first one: make it exactly so, one winding on.
  out.chains.back().uv.back() =
      gp_Pnt2d(first.X() + out.u_winding * s_.u_period, first.Y() + out.v_winding * s_.v_period);
  out.area = out.mean_v = 0;
  double n = 0;
  for (const auto& c : out.chains)
    for (std::size_t i = 0; i + 1 < c.uv.size(); ++i) {
      out.area += 0.5 * (c.uv[i].X() * c.uv[i + 1].Y() - c.uv[i + 1].X() * c.uv[i].Y());
      out.mean_v += c.uv[i].Y(), n += 1;
    }
  out.mean_v /= std::max(n, 1.0);
}

void LoopProjector::split_pinches(std::vector<UvLoop>& loops) const {
  for (std::size_t l = 0; l < loops.size(); ++l) {
    auto& chains = loops[l].chains;
    bool split = false;
    for (std::size_t i = 0; !split && i < chains.size(); ++i)
      for (std::size_t j = i + 1; !split && j < chains.size(); ++j) {
        if (chains[i].ids.front() != chains[j].ids.front()) continue;
        UvLoop a, b;
        a.chains.assign(chains.begin() + static_cast<long>(i), chains.begin() + static_cast<long>(j));
        b.chains.assign(chains.begin() + static_cast<long>(j), chains.end());
        // The chains before i follow the loop's end: one winding on.
        const gp_Pnt2d end = chains.back().uv.back(), start = chains.front().uv.front();
        for (std::size_t k = 0; k < i; ++k) {
          UvChain c = chains[k];
          for (auto& uv : c.uv) uv.SetCoord(uv.X() + end.X() - start.X(), uv.Y() + end.Y() - start.Y());
          b.chains.push_back(std::move(c));
        }
        finish(a);
        finish(b);
        loops[l] = std::move(a);
        loops.push_back(std::move(b));
        split = true;
        --l;  // look at the first part again
      }
  }
}

gp_Pnt2d LoopProjector::uv_of(int id) {
  auto it = uv_cache_.find(id);
  if (it != uv_cache_.end()) return it->second;
  const gp_Pnt2d uv = s_.parameters(mesh_.positions[id]);
  if (!std::isfinite(uv.X()) || !std::isfinite(uv.Y())) throw Standard_Failure("non-finite parameters");
  uv_cache_.emplace(id, uv);
  return uv;
}

int LoopProjector::untangle(UvLoop& loop) const {
  // The loop's points in order, each once (a chain starts at its
  // predecessor's last point), the closing point last.
  std::vector<gp_Pnt2d*> p;
  for (std::size_t c = 0; c < loop.chains.size(); ++c)
    for (std::size_t i = (c == 0 ? 0 : 1); i < loop.chains[c].uv.size(); ++i) p.push_back(&loop.chains[c].uv[i]);
  const std::size_t n = p.size() - 1;  // segments p[k] -> p[k + 1]
  auto point = [&](std::size_t k) -> gp_Pnt2d& { return *p[k]; };
  // A chain's first point is a copy of its predecessor's last: keep them equal.
  auto sync = [&]() {
    for (std::size_t c = 1; c < loop.chains.size(); ++c) loop.chains[c].uv.front() = loop.chains[c - 1].uv.back();
  };
  int folds = 0;
  for (bool found = true; found && folds < 1000;) {
    found = false;
    for (std::size_t i = 0; i + 2 < n && !found; ++i) {
      if (point(i).SquareDistance(point(i + 1)) == 0) continue;
      for (std::size_t j = i + 2; j < n && !found; ++j) {
        if (i == 0 && j + 1 == n) continue;  // neighbours through the closing point
        const double s = crossing(point(i), point(i + 1), point(j), point(j + 1));
        if (s < 0) continue;
        const gp_Pnt2d x(point(i).XY() + s * (point(i + 1).XY() - point(i).XY()));
        // The shorter side's points go in order onto the first thousandth of
        // the way from the crossing to the point after them: all on the
        // crossing path, none on another (a pcurve that stands still over a
        // parameter interval meets itself, which the B-rep check rejects).
        auto spread = [&](const std::vector<std::size_t>& side, const gp_Pnt2d& towards) {
          const gp_XY step = (towards.XY() - x.XY()) * (1e-3 / static_cast<double>(side.size() + 1));
          for (std::size_t m = 0; m < side.size(); ++m) point(side[m]) = gp_Pnt2d(x.XY() + step * double(m + 1));
        };
        std::vector<std::size_t> side;
        if (2 * (j - i) <= n) {
          for (std::size_t k = i + 1; k <= j; ++k) side.push_back(k);
          spread(side, point(j + 1));
        } else {
          // The shorter side runs through the loop's start: only a loop that
          // closes on itself (no winding) can lose it.
          if (point(0).SquareDistance(point(n)) != 0)
            throw Standard_Failure("a boundary loop that winds around the surface folds over its start");
          for (std::size_t k = j + 1; k <= n; ++k) side.push_back(k);
          for (std::size_t k = 1; k <= i; ++k) side.push_back(k);
          spread(side, point(i + 1));
          point(0) = point(n);
        }
        sync();
        ++folds;
        found = true;
      }
    }
  }
  return folds;
}

}  // namespace hvsa::step_export

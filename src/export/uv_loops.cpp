#include "uv_loops.h"

#include <Standard_Failure.hxx>
#include <algorithm>
#include <cmath>

namespace hvsa::step_export {
namespace {

constexpr double kPi = 3.14159265358979323846;

gp_Pnt pnt(const Eigen::Vector3d& p) { return gp_Pnt(p.x(), p.y(), p.z()); }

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
  return (c == 0 && s == 0) ? xs.front() : std::atan2(s, c) * period / (2 * kPi);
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

}  // namespace hvsa::step_export

// The stepwise engine behind approximate(): the public face of detail::Engine.
#include <stdexcept>

#include <tbb/parallel_for.h>

#include "hvsa/approximate.h"
#include "hvsa/errors.h"
#include "mesh/curvature.h"
#include "vsa/engine.h"
#include "vsa/region_fitting.h"
#include "vsa/regions.h"
#include "vsa/seeding.h"
#include "vsa/split_merge.h"

namespace hvsa {

using detail::VsaState;

struct HybridVsa::Impl : detail::Engine {
  // The steps need a partition: seeds first.
  Impl& seeded(const char* step) {
    check_seeded(step);
    return *this;
  }
  void check_seeded(const char* step) const {
    if (s.proxies.empty())
      throw std::logic_error(std::string("HybridVsa::") + step + " before initialize_seeds()");
  }
};

namespace detail {

Result make_result(const Engine& e, bool polish) {
  const VsaState& s = e.s;
  const int k = s.num_proxies(), nf = s.num_faces();
  // Ids renumbered in order of each region's smallest face: stable, readable.
  std::vector<int> new_id(k, -1);
  int next = 0;
  for (int f = 0; f < nf; ++f)
    if (new_id[s.label[f]] < 0) new_id[s.label[f]] = next++;
  // Each proxy polished by distance to its faces (polish_region); the
  // regions are independent, so any thread count gives the same.
  std::vector<RegionFit> polished(k);
  for (int i = 0; i < k; ++i) polished[i] = {s.proxies[i], s.region_energy[i]};
  const bool orient = s.options.metric == Metric::L2;
  if (polish || orient) {
    std::vector<int> offsets, region_faces;
    faces_by_region(s, offsets, region_faces);
    tbb::parallel_for(0, k, [&](int i) {
      if (new_id[i] < 0) return;
      const std::span<const int> faces(region_faces.data() + offsets[i], offsets[i + 1] - offsets[i]);
      if (polish) polished[i] = polish_region(s, faces, s.proxies[i]);
      // Under L2 the engine never needs the flip (distances have no side):
      // it orients the delivered proxy (proxies.json, the STEP faces) as
      // under L2,1, by its region's normals. A plane's normal is oriented so
      // by its fit already.
      if (orient && polished[i].proxy.shape.index() != 0)
        polished[i].proxy.flip = majority_flip(s, faces, polished[i].proxy.shape);
    });
  }
  Result r;
  r.labels.resize(nf);
  r.regions.resize(next);
  r.energy = 0;
  for (int i = 0; i < k; ++i) {
    if (new_id[i] < 0) continue;
    Region& g = r.regions[new_id[i]];
    g.id = new_id[i];
    g.proxy = translated(polished[i].proxy.shape, s.faces.origin);
    g.normal_flipped = polished[i].proxy.flip;
    g.energy = polished[i].energy;
    r.energy += g.energy;
  }
  for (int f = 0; f < nf; ++f) {
    Region& g = r.regions[new_id[s.label[f]]];
    r.labels[f] = g.id;
    g.faces.push_back(f);
    g.area += s.faces.area[f];
  }
  r.partition_energy = s.energy;
  r.energy_history = s.history;
  r.iterations = s.iterations;
  r.teleports = e.teleports;
  r.teleports_tried = e.teleports_tried;
  r.components = s.num_area_components;
  return r;
}

}  // namespace detail

HybridVsa::HybridVsa(const Mesh& mesh, const Options& options) : impl_(std::make_unique<Impl>()) {
  validate(options);
  validate(mesh);
  detail::initialize(impl_->s, mesh, options);
}

HybridVsa::~HybridVsa() = default;
HybridVsa::HybridVsa(HybridVsa&&) noexcept = default;
HybridVsa& HybridVsa::operator=(HybridVsa&&) noexcept = default;
HybridVsa::HybridVsa(const HybridVsa& other) : impl_(std::make_unique<Impl>(*other.impl_)) {}
HybridVsa& HybridVsa::operator=(const HybridVsa& other) {
  if (this != &other) impl_ = std::make_unique<Impl>(*other.impl_);
  return *this;
}

void HybridVsa::initialize_seeds() {
  VsaState& s = impl_->s;
  if (!s.proxies.empty()) throw std::logic_error("HybridVsa::initialize_seeds() called twice");
  switch (s.options.seeding) {
    case Seeding::Hierarchical: detail::seed_hierarchical(s); break;
    case Seeding::Farthest: detail::seed_farthest(s); break;
    case Seeding::Random: detail::seed_random(s); break;
  }
}

double HybridVsa::step() {
  const double e = impl_->seeded("step()").step();
  impl_->s.history.push_back(e);
  return e;
}

double HybridVsa::set_phase(int phase) {
  VsaState& s = impl_->seeded("set_phase()").s;
  const Primitives& p = s.options.primitives;
  bool curvature = false;
  for (const detail::ProxyTypeTraits& t : detail::proxy_types()) {
    // The base type serves every region at first (phase 0).
    const bool allowed = (phase >= t.phase && p.allows(t.type)) || (t.phase == 0 && phase == 0);
    s.allowed.type[static_cast<int>(t.type)] = allowed;
    curvature = curvature || (allowed && t.needs_curvature);
  }
  if (curvature && s.least_curvature.empty()) {
    Mesh local;
    local.positions = s.faces.positions;
    local.triangles = s.faces.triangles;
    s.least_curvature.reserve(local.positions.size());
    for (const auto& c : curvature_tensor(local, s.options.curvature_rings))
      s.least_curvature.push_back(c.valid ? c.dir_least : Eigen::Vector3d::Zero());
  }
  impl_->rejected.clear();
  impl_->resplit_failed = false;
  impl_->merged_fit.clear();
  for (auto& proxy : s.proxies) proxy.fitted_to = 0;  // new types: every region is refitted
  const double before = s.energy;
  Impl::Snapshot snap = impl_->snapshot();
  detail::fit_proxies(s);
  detail::evaluate_energy(s);
  // Without the base type (planes) allowed the refit may cost energy; with it, it cannot.
  if (s.allowed.type[0] && s.energy > before) impl_->restore(std::move(snap));
  return s.energy;
}

bool HybridVsa::run_to_convergence(int max_iterations) {
  return impl_->seeded("run_to_convergence()").converge(max_iterations, true);
}

bool HybridVsa::teleport() { return teleport(1) > 0; }

int HybridVsa::teleport(int count) { return detail::teleport(impl_->seeded("teleport()"), count); }

double HybridVsa::split(int region, int n) { return detail::split_region(impl_->seeded("split()"), region, n); }

double HybridVsa::merge(int a, int b) { return detail::merge_regions(impl_->seeded("merge()"), a, b); }

int HybridVsa::num_proxies() const { return impl_->s.num_proxies(); }
double HybridVsa::energy() const { return impl_->s.energy; }
const std::vector<int>& HybridVsa::labels() const { return impl_->s.label; }
std::vector<double> HybridVsa::energy_history() const { return impl_->s.history; }
int HybridVsa::iterations() const { return impl_->s.iterations; }

Result HybridVsa::result() const {
  impl_->check_seeded("result()");
  return detail::make_result(*impl_);
}

Result HybridVsa::polished_result() const {
  impl_->check_seeded("polished_result()");
  return detail::make_result(*impl_, true);
}

}  // namespace hvsa

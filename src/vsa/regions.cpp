// Per-region quantities and the error of a face against a proxy.
#include "detail/group_by_key.h"
#include "vsa/regions.h"

#include <algorithm>
#include <cstdint>
#include <limits>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "proxies/metric.h"

namespace hvsa::detail {

double face_error(const FaceData& faces, Metric metric, int f, const RegionProxy& proxy) {
  if (metric == Metric::L21)
    return l21_error(proxy.shape, faces.normal[f], faces.barycenter[f], faces.area[f], proxy.flip);
  const auto& t = faces.triangles[f];
  return l2_error(proxy.shape, faces.positions[t[0]], faces.positions[t[1]], faces.positions[t[2]],
                  faces.area[f]);
}

double VsaState::error(int f, const RegionProxy& proxy) const {
  return detail::face_error(faces, options.metric, f, proxy);
}

double VsaState::cached_error(int f, int i) {
  const RegionProxy& proxy = proxies[i];
  const std::uint64_t key = proxy.id;
  if (key == 0) return error(f, proxy);
  if (error_cache.size() != faces.size()) clear_error_cache();
  std::uint64_t* k = error_cache[f].key;
  double* v = error_cache[f].value;
  for (int j = 0; j < kErrorSlots; ++j)
    if (k[j] == key) return v[j];
  const double e = error(f, proxy);
  for (int j = kErrorSlots - 1; j > 0; --j) k[j] = k[j - 1], v[j] = v[j - 1];
  k[0] = key, v[0] = e;
  return e;
}

std::vector<int> polygons_per_region(const VsaState& s) {
  std::vector<int> count(s.num_proxies(), 0);
  for (int p = 0; p < s.num_polygons; ++p) ++count[s.label[s.polygon_faces[s.polygon_offsets[p]]]];
  return count;
}

void faces_by_region(const VsaState& s, std::vector<int>& offsets, std::vector<int>& faces) {
  group_by_key(s.num_proxies(), [&](auto&& emit) {
    for (int f = 0; f < s.num_faces(); ++f) emit(s.label[f], f);
  }, offsets, faces);
}

void accumulate_moments(VsaState& s) {
  s.moments.assign(s.num_proxies(), PlaneMoments{});
  for (int f = 0; f < s.num_faces(); ++f) s.moments[s.label[f]].add_face(s.faces, f);
}

void faces_of_marked(const VsaState& s, const std::vector<char>& marked, std::vector<int>& faces) {
  faces.clear();
  for (int f = 0; f < s.num_faces(); ++f)
    if (marked[s.label[f]]) faces.push_back(f);
}

void evaluate_energy(VsaState& s) {
  const int nf = s.num_faces();
  s.face_error_valid = true;
  s.face_error.resize(nf);
  s.region_energy.assign(s.num_proxies(), 0.0);
  // Errors in parallel (each face writes only its own cache slots), sums in
  // face order: the same energies for any number of threads.
  if (s.error_cache.size() != s.faces.size()) s.clear_error_cache();
  tbb::parallel_for(tbb::blocked_range<int>(0, nf, 4096), [&](const tbb::blocked_range<int>& r) {
    for (int f = r.begin(); f != r.end(); ++f) s.face_error[f] = s.cached_error(f, s.label[f]);
  });
  for (int f = 0; f < nf; ++f) s.region_energy[s.label[f]] += s.face_error[f];
  double total = 0;
  for (double e : s.region_energy) total += e;
  s.energy = total;
}

int worst_face(const VsaState& s, std::span<const int> region_faces) {
  int best = -1, worst = -1;
  double best_density = std::numeric_limits<double>::infinity(), max_error = -1;
  for (int f : region_faces) {
    const double a = s.faces.area[f];
    if (a > 0 && s.face_error[f] / a < best_density) best_density = s.face_error[f] / a, best = f;
    max_error = std::max(max_error, s.face_error[f]);
  }
  if (best < 0) best = region_faces.empty() ? -1 : region_faces[0];
  double far = -1;
  for (int f : region_faces) {
    if (s.face_error[f] < max_error * (1 - 1e-9)) continue;
    const double d = (s.faces.barycenter[f] - s.faces.barycenter[best]).squaredNorm();
    if (d > far) far = d, worst = f;
  }
  return worst;
}

int worst_face(const VsaState& s, int region) {
  std::vector<int> faces;
  for (int f = 0; f < s.num_faces(); ++f)
    if (s.label[f] == region) faces.push_back(f);
  return worst_face(s, faces);
}

double fitted_energy(const VsaState& s, const PlaneMoments& m) {
  return s.options.metric == Metric::L21 ? plane_fit_energy_l21(m) : plane_fit_energy_l2(m);
}

}  // namespace hvsa::detail

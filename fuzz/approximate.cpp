// Fuzzes hvsa::approximate on small meshes (<= 200 faces) and options decoded
// from the input. On every input approximate() either returns a partition
// that satisfies the invariants below, or throws hvsa::UsageError (options
// out of range) or hvsa::InputError (a mesh that does not fit the request).
// Anything else (another exception, a crash, a sanitizer report, a hang) is
// a bug.
//
// Invariants of a Result (as tests/partition_test.cpp states them):
//   - one label per face, ids contiguous 0..k-1, exactly k non-empty regions;
//   - regions[i].id == i and regions[i].faces are the faces labelled i, ascending;
//   - each region is connected through shared edges (edges of two distinct
//     vertices, non-manifold edges connecting all their faces);
//   - energy, region energies, areas and the energy history are finite, and
//     the total energy is the sum of the region energies (relative 1e-9).
#include <fuzzer/FuzzedDataProvider.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <map>
#include <numeric>
#include <utility>
#include <vector>

#include "hvsa/approximate.h"
#include "hvsa/errors.h"
#include "hvsa/mesh.h"

namespace {

[[noreturn]] void bug(const char* what) {
  std::fprintf(stderr, "fuzz_approximate: invariant violated: %s\n", what);
  std::abort();
}

void check(bool ok, const char* what) {
  if (!ok) bug(what);
}

constexpr int kMaxFaces = 200;

/// Mostly coordinates on a small integer grid (coplanar faces, shared edges,
/// degenerate triangles, spheres and cylinders are all likely), sometimes an
/// arbitrary double, NaN and infinities included.
double coordinate(FuzzedDataProvider& in, int mode) {
  switch (mode) {
    case 0:
      return in.ConsumeIntegralInRange<int>(-4, 4);
    case 1:
      return in.ConsumeIntegralInRange<int>(-64, 64) / 16.0;
    case 2:
      return in.ConsumeFloatingPointInRange<double>(-1.0, 1.0);
    default: {
      const int pick = in.ConsumeIntegralInRange<int>(0, 15);
      if (pick == 0) return in.ConsumeFloatingPoint<double>();  // anything, NaN and inf included
      if (pick == 1) return in.ConsumeFloatingPointInRange<double>(-1e-70, 1e-70);
      if (pick == 2) return 1e8 + in.ConsumeIntegralInRange<int>(-4, 4);
      return in.ConsumeFloatingPointInRange<double>(-10.0, 10.0);
    }
  }
}

hvsa::Mesh decode_mesh(FuzzedDataProvider& in) {
  hvsa::Mesh mesh;
  const int mode = in.ConsumeIntegralInRange<int>(0, 3);
  const int vertices = in.ConsumeIntegralInRange<int>(1, 64);
  const int faces = in.ConsumeIntegralInRange<int>(0, kMaxFaces);
  for (int v = 0; v < vertices; ++v) {
    const double x = coordinate(in, mode), y = coordinate(in, mode), z = coordinate(in, mode);
    mesh.positions.emplace_back(x, y, z);
  }
  // Faces: mostly strips (consecutive vertices share edges), sometimes random
  // triples; indices stay in range (validate() is not what is fuzzed here).
  for (int f = 0; f < faces && in.remaining_bytes() > 0; ++f) {
    std::array<int, 3> t{};
    if (in.ConsumeBool()) {
      const int base = in.ConsumeIntegralInRange<int>(0, vertices - 1);
      t = {base, (base + 1) % vertices, (base + 2) % vertices};
      if (in.ConsumeBool()) std::swap(t[0], t[1]);
    } else {
      for (int& i : t) i = in.ConsumeIntegralInRange<int>(0, vertices - 1);
    }
    mesh.triangles.push_back(t);
  }
  // Sometimes the triangles come from polygons of the input (source_face).
  if (!mesh.triangles.empty() && in.ConsumeIntegralInRange<int>(0, 7) == 0) {
    int polygon = 0;
    for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
      if (f > 0 && in.ConsumeBool()) ++polygon;
      mesh.source_face.push_back(polygon);
    }
    mesh.input_face_count = static_cast<std::size_t>(polygon) + 1;
  }
  return mesh;
}

/// Small values, and now and then one out of range (which must give a
/// UsageError, not a crash).
int small(FuzzedDataProvider& in, int lo, int hi) {
  if (in.ConsumeIntegralInRange<int>(0, 31) == 0) return in.ConsumeIntegralInRange<int>(-3, lo);
  return in.ConsumeIntegralInRange<int>(lo, hi);
}

double real(FuzzedDataProvider& in, double lo, double hi, double usual) {
  const int pick = in.ConsumeIntegralInRange<int>(0, 31);
  if (pick == 0) return std::numeric_limits<double>::quiet_NaN();
  if (pick == 1) return std::numeric_limits<double>::infinity();
  if (pick == 2) return -in.ConsumeFloatingPointInRange<double>(0.0, hi);
  if (pick < 16) return usual;
  return in.ConsumeFloatingPointInRange<double>(lo, hi);
}

hvsa::Options decode_options(FuzzedDataProvider& in) {
  hvsa::Options o;
  o.proxies = small(in, 1, 12);
  o.metric = in.ConsumeBool() ? hvsa::Metric::L21 : hvsa::Metric::L2;
  switch (in.ConsumeIntegralInRange<int>(0, 2)) {
    case 0:
      o.seeding = hvsa::Seeding::Hierarchical;
      break;
    case 1:
      o.seeding = hvsa::Seeding::Farthest;
      break;
    default:
      o.seeding = hvsa::Seeding::Random;
  }
  o.seed = in.ConsumeIntegral<std::uint64_t>();
  o.planar.max_iterations = o.hybrid.max_iterations = small(in, 1, 12);
  o.planar.tolerance = real(in, 0.0, 0.1, 1e-4);
  o.relaxations = small(in, 0, 3);
  // -1: up to k (no limit).
  if (const int teleports = in.ConsumeIntegralInRange<int>(-1, 6); teleports >= 0) o.max_teleports = teleports;
  o.teleport_batch = small(in, 0, 4);
  o.planar.teleport_iterations = small(in, 1, 4);
  o.planar.patience = small(in, 0, 3);
  o.hybrid.tolerance = real(in, 0.0, 0.1, 1e-6);
  o.hybrid.teleport_iterations = small(in, 1, 6);
  o.hybrid.patience = small(in, 0, 6);
  const auto bits = in.ConsumeIntegral<std::uint8_t>();
  o.primitives.allow(hvsa::ProxyType::Sphere, bits & 1);
  o.primitives.allow(hvsa::ProxyType::Cylinder, bits & 2);
  o.primitives.allow(hvsa::ProxyType::Blend, bits & 4);
  o.fit.refine = bits & 8;
  o.fit.max_radius_ratio = real(in, 0.5, 200.0, 50.0);
  o.fit.max_axis_spread = real(in, 0.0, 1.0, 0.25);
  o.fit.blend_max_control_points = small(in, 3, 20);
  o.fit.blend_window = small(in, 1, 40);
  o.fit.blend_max_radius_deviation = real(in, 0.0, 1.0, 0.1);
  o.fit.blend_end_weight = real(in, 0.0, 1000.0, 100.0);
  o.fit.blend_refine_iterations = small(in, 0, 20);
  o.curvature_rings = small(in, 1, 3);
  return o;
}

/// Whether every region is connected. Faces are linked through shared edges
/// (edges of two distinct vertices; at a non-manifold edge all its faces) and
/// through their input polygon (the engine moves a polygon's triangles
/// together). Connected components of zero area are left out: no seed
/// reaches them, and by design their faces join the proxy of least error
/// wherever it is (src/partition.cpp).
bool regions_connected(const hvsa::Mesh& mesh, const std::vector<int>& labels) {
  const int nf = static_cast<int>(mesh.num_faces());
  std::vector<int> parent(nf);
  const auto find = [&](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  std::map<std::pair<int, int>, std::vector<int>> links;  // edges, and polygons as (-1, p)
  for (int f = 0; f < nf; ++f) {
    for (int k = 0; k < 3; ++k) {
      const int u = mesh.triangles[f][k], v = mesh.triangles[f][(k + 1) % 3];
      if (u != v) links[{std::min(u, v), std::max(u, v)}].push_back(f);
    }
    if (!mesh.source_face.empty()) links[{-1, mesh.source_face[f]}].push_back(f);
  }
  // Components of the whole mesh, and which of them have area.
  std::iota(parent.begin(), parent.end(), 0);
  for (const auto& [link, faces] : links)
    for (std::size_t i = 1; i < faces.size(); ++i) parent[find(faces[0])] = find(faces[i]);
  const std::vector<double> area = hvsa::face_areas(mesh);
  std::vector<char> has_area(nf, 0);
  for (int f = 0; f < nf; ++f)
    if (area[f] > 0) has_area[find(f)] = 1;
  std::vector<char> counted(nf);
  for (int f = 0; f < nf; ++f) counted[f] = has_area[find(f)];
  // Components of each region.
  std::iota(parent.begin(), parent.end(), 0);
  for (const auto& [link, faces] : links)
    for (std::size_t i = 0; i < faces.size(); ++i)
      for (std::size_t j = i + 1; j < faces.size(); ++j)
        if (labels[faces[i]] == labels[faces[j]]) parent[find(faces[i])] = find(faces[j]);
  std::map<int, int> root_of_region;
  for (int f = 0; f < nf; ++f) {
    if (!counted[f]) continue;
    const auto [it, inserted] = root_of_region.emplace(labels[f], find(f));
    if (!inserted && it->second != find(f)) return false;
  }
  return true;
}

void check_result(const hvsa::Mesh& mesh, const hvsa::Options& options, const hvsa::Result& r) {
  const int k = options.proxies;
  const std::size_t nf = mesh.num_faces();
  check(r.labels.size() == nf, "one label per face");
  check(static_cast<int>(r.regions.size()) == k, "exactly k regions");
  std::vector<std::vector<int>> faces_of(k);
  for (std::size_t f = 0; f < nf; ++f) {
    check(r.labels[f] >= 0 && r.labels[f] < k, "labels in 0..k-1");
    faces_of[r.labels[f]].push_back(static_cast<int>(f));
  }
  double sum = 0, scale = 0;
  for (int i = 0; i < k; ++i) {
    const hvsa::Region& g = r.regions[i];
    check(g.id == i, "regions[i].id == i");
    check(!faces_of[i].empty(), "every region non-empty (ids contiguous)");
    check(g.faces == faces_of[i], "region face list matches the labels, ascending");
    check(std::isfinite(g.energy) && g.energy >= 0, "region energy finite and >= 0");
    check(std::isfinite(g.area) && g.area >= 0, "region area finite and >= 0");
    sum += g.energy;
    scale += std::abs(g.energy);
  }
  check(std::isfinite(r.energy), "total energy finite");
  check(std::abs(r.energy - sum) <= 1e-9 * std::max(scale, std::abs(r.energy)) + 1e-300,
        "total energy is the sum of the region energies");
  for (double e : r.energy_history) check(std::isfinite(e), "energy history finite");
  check(regions_connected(mesh, r.labels), "every region connected through shared edges");
}

/// HVSA_FUZZ_DUMP=1: prints the decoded mesh and options (to study a report).
void dump(const hvsa::Mesh& mesh, const hvsa::Options& o) {
  std::fprintf(stderr, "k %d metric %d seeding %d seed %llu iters %d teleports %d batch %d\n", o.proxies,
               static_cast<int>(o.metric), static_cast<int>(o.seeding),
               static_cast<unsigned long long>(o.seed), o.planar.max_iterations, o.max_teleports.value_or(-1), o.teleport_batch);
  for (const auto& p : mesh.positions) std::fprintf(stderr, "v %.17g %.17g %.17g\n", p.x(), p.y(), p.z());
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f)
    std::fprintf(stderr, "f %d %d %d  (polygon %d)\n", mesh.triangles[f][0], mesh.triangles[f][1],
                 mesh.triangles[f][2], mesh.source_face.empty() ? static_cast<int>(f) : mesh.source_face[f]);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // One thread: the fuzzer shares the machine, and one thread gives
  // reproducible reports.
  static tbb::global_control one_thread(tbb::global_control::max_allowed_parallelism, 1);
  FuzzedDataProvider in(data, size);
  const hvsa::Options options = decode_options(in);
  const hvsa::Mesh mesh = decode_mesh(in);
  if (std::getenv("HVSA_FUZZ_DUMP")) dump(mesh, options);
  try {
    const hvsa::Result r = hvsa::approximate(mesh, options);
    if (std::getenv("HVSA_FUZZ_DUMP"))
      for (std::size_t f = 0; f < r.labels.size(); ++f) std::fprintf(stderr, "label %zu %d\n", f, r.labels[f]);
    check_result(mesh, options, r);
  } catch (const hvsa::UsageError&) {
  } catch (const hvsa::InputError&) {
  }
  return 0;
}

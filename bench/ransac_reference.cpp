#include "ransac_reference.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Random.h>
#include <CGAL/Shape_detection/Efficient_RANSAC.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <random>
#include <stdexcept>
#include <tuple>

namespace hvsa::bench {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
// A sample: position, normal and its index in sampling order. The index
// travels with the sample because Efficient_RANSAC reorders its input range
// (preprocess() swaps points into its octree subsets).
using Sample = std::tuple<Kernel::Point_3, Kernel::Vector_3, int>;
using Samples = std::vector<Sample>;
using PointMap = CGAL::Nth_of_tuple_property_map<0, Sample>;
using NormalMap = CGAL::Nth_of_tuple_property_map<1, Sample>;
using Traits = CGAL::Shape_detection::Efficient_RANSAC_traits<Kernel, Samples, PointMap, NormalMap>;
using Ransac = CGAL::Shape_detection::Efficient_RANSAC<Traits>;
using Clock = std::chrono::steady_clock;

// Faces meeting at more than this angle are on different sides of a sharp
// edge (CAD parts: 45° chamfers, 90° steps; tessellated cylinders turn a few
// degrees per facet).
constexpr double kCosCreaseAngle = 0.8660254037844387;  // cos 30°

// Uniform in [0, 1) from the top 53 bits: the same numbers on every standard
// library (std::uniform_real_distribution is not specified bit for bit).
double canonical(std::mt19937_64& rng) { return double(rng() >> 11) * 0x1.0p-53; }

// Where the samples lie: face f owns samples [first[f], first[f + 1]), each
// given by its barycentric coordinates in that face.
struct FaceSamples {
  std::vector<int> first;
  std::vector<Eigen::Vector3d> barycentric;
  int count() const { return static_cast<int>(barycentric.size()); }
};

// One sample per face, the rest spread by area with systematic sampling (a
// single random offset along the cumulative area, so each face gets its
// expected count to within one), uniform inside each face.
FaceSamples sample_faces(const std::vector<double>& area, int points, unsigned seed) {
  const int faces = static_cast<int>(area.size());
  const int extra = std::max(points - faces, 0);
  double total = 0;
  for (double a : area) total += a;
  std::mt19937_64 rng(seed);
  const double offset = canonical(rng);
  FaceSamples s;
  s.first.resize(faces + 1);
  s.barycentric.reserve(std::size_t(faces) + std::size_t(extra));
  double cumulative = 0, scaled_before = 0;
  for (int f = 0; f < faces; ++f) {
    cumulative += area[f];
    // The last face closes the total exactly, whatever the rounding.
    const double scaled_after = total <= 0 ? 0.0 : f + 1 == faces ? double(extra) : extra * (cumulative / total);
    const int count = 1 + static_cast<int>(std::floor(scaled_after + offset) - std::floor(scaled_before + offset));
    scaled_before = scaled_after;
    s.first[f] = s.count();
    for (int i = 0; i < count; ++i) {
      const double root = std::sqrt(canonical(rng)), v = canonical(rng);
      s.barycentric.emplace_back(1 - root, root * (1 - v), root * v);
    }
  }
  s.first[faces] = s.count();
  return s;
}

Eigen::Vector3d unit_or(const Eigen::Vector3d& v, const Eigen::Vector3d& fallback) {
  const double n = v.norm();
  return n > 0 && std::isfinite(n) ? Eigen::Vector3d(v / n) : fallback;
}

// The normal at each corner of each face: the sum of the cross products
// (twice the areas, so large faces weigh more) of the faces around the
// corner's vertex whose normal is within the crease angle of this face's.
std::vector<std::array<Eigen::Vector3d, 3>> corner_normals(const hvsa::Mesh& mesh,
                                                           const std::vector<Eigen::Vector3d>& face_cross,
                                                           const std::vector<Eigen::Vector3d>& face_normal,
                                                           double cos_crease) {
  const int faces = static_cast<int>(mesh.num_faces());
  // Faces around each vertex, packed: those of v in [first[v], first[v + 1]).
  std::vector<int> first(mesh.num_vertices() + 1, 0), around(3 * std::size_t(faces));
  for (const auto& t : mesh.triangles)
    for (int v : t) ++first[v + 1];
  for (std::size_t v = 0; v < mesh.num_vertices(); ++v) first[v + 1] += first[v];
  std::vector<int> fill(first.begin(), first.end() - 1);
  for (int f = 0; f < faces; ++f)
    for (int v : mesh.triangles[f]) around[fill[v]++] = f;
  std::vector<std::array<Eigen::Vector3d, 3>> normal(faces);
  for (int f = 0; f < faces; ++f)
    for (int c = 0; c < 3; ++c) {
      const int v = mesh.triangles[f][c];
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      for (int i = first[v]; i < first[v + 1]; ++i) {
        const int g = around[i];
        if (face_normal[g].dot(face_normal[f]) >= cos_crease) sum += face_cross[g];
      }
      normal[f][c] = unit_or(sum, face_normal[f]);
    }
  return normal;
}

// The samples with their normals, in sampling order.
Samples make_samples(const hvsa::Mesh& mesh, const FaceSamples& where, SampleNormals normals) {
  const int faces = static_cast<int>(mesh.num_faces());
  std::vector<Eigen::Vector3d> face_cross(faces), face_normal(faces);
  for (int f = 0; f < faces; ++f) {
    const auto& t = mesh.triangles[f];
    face_cross[f] = (mesh.positions[t[1]] - mesh.positions[t[0]]).cross(mesh.positions[t[2]] - mesh.positions[t[0]]);
    face_normal[f] = unit_or(face_cross[f], Eigen::Vector3d::UnitZ());  // a degenerate face has no area to score
  }
  std::vector<std::array<Eigen::Vector3d, 3>> corner;
  if (normals == SampleNormals::CreaseAware) corner = corner_normals(mesh, face_cross, face_normal, kCosCreaseAngle);
  Samples samples;
  samples.reserve(where.barycentric.size());
  for (int f = 0; f < faces; ++f) {
    const auto& t = mesh.triangles[f];
    for (int s = where.first[f]; s < where.first[f + 1]; ++s) {
      const Eigen::Vector3d& b = where.barycentric[s];
      const Eigen::Vector3d p = b[0] * mesh.positions[t[0]] + b[1] * mesh.positions[t[1]] + b[2] * mesh.positions[t[2]];
      const Eigen::Vector3d n = normals == SampleNormals::Face
                                    ? face_normal[f]
                                    : unit_or(b[0] * corner[f][0] + b[1] * corner[f][1] + b[2] * corner[f][2],
                                              face_normal[f]);
      samples.emplace_back(Kernel::Point_3(p.x(), p.y(), p.z()), Kernel::Vector_3(n.x(), n.y(), n.z()), s);
    }
  }
  return samples;
}

std::optional<hvsa::ProxyType> type_of_shape(const Ransac::Shape& shape) {
  namespace SD = CGAL::Shape_detection;
  if (dynamic_cast<const SD::Plane<Traits>*>(&shape)) return hvsa::ProxyType::Plane;
  if (dynamic_cast<const SD::Sphere<Traits>*>(&shape)) return hvsa::ProxyType::Sphere;
  if (dynamic_cast<const SD::Cylinder<Traits>*>(&shape)) return hvsa::ProxyType::Cylinder;
  if (dynamic_cast<const SD::Cone<Traits>*>(&shape)) return hvsa::ProxyType::Cone;
  if (dynamic_cast<const SD::Torus<Traits>*>(&shape)) return hvsa::ProxyType::Torus;
  return std::nullopt;
}

struct Detection {
  std::vector<int> sample_shape;  // per sample in sampling order: its shape, −1 unassigned
  std::vector<std::optional<hvsa::ProxyType>> shape_type;
  double seconds = 0;
};

Detection detect_shapes(const Samples& input, const Ransac::Parameters& parameters, unsigned seed) {
  Samples samples = input;  // RANSAC reorders its input; every run starts from the same order
  // Efficient_RANSAC draws from CGAL's default random (subsets, samples,
  // score estimates): reseeding it makes the run reproducible.
  CGAL::get_default_random() = CGAL::Random(seed);
  Ransac ransac;
  ransac.set_input(samples);
  ransac.add_shape_factory<CGAL::Shape_detection::Plane<Traits>>();
  ransac.add_shape_factory<CGAL::Shape_detection::Sphere<Traits>>();
  ransac.add_shape_factory<CGAL::Shape_detection::Cylinder<Traits>>();
  ransac.add_shape_factory<CGAL::Shape_detection::Cone<Traits>>();
  ransac.add_shape_factory<CGAL::Shape_detection::Torus<Traits>>();
  const auto start = Clock::now();
  ransac.detect(parameters);  // builds its octrees (for this cluster_epsilon) first
  Detection d;
  d.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  d.sample_shape.assign(samples.size(), -1);
  for (const auto& shape : ransac.shapes()) {
    const int index = static_cast<int>(d.shape_type.size());
    d.shape_type.push_back(type_of_shape(*shape));
    for (std::size_t i : shape->indices_of_assigned_points()) d.sample_shape[std::get<2>(samples[i])] = index;
  }
  return d;
}

// Each face takes the shape most of its samples went to (ties: the shape
// extracted first); unassigned samples do not vote.
std::vector<int> face_shapes(const FaceSamples& where, const std::vector<int>& sample_shape, int shapes) {
  const int faces = static_cast<int>(where.first.size()) - 1;
  std::vector<int> votes(shapes, 0), result(faces, -1);
  for (int f = 0; f < faces; ++f) {
    int best = -1, best_votes = 0;
    for (int s = where.first[f]; s < where.first[f + 1]; ++s) {
      const int g = sample_shape[s];
      if (g < 0) continue;
      const int v = ++votes[g];
      if (v > best_votes || (v == best_votes && g < best)) best = g, best_votes = v;
    }
    for (int s = where.first[f]; s < where.first[f + 1]; ++s)
      if (sample_shape[s] >= 0) votes[sample_shape[s]] = 0;
    result[f] = best;
  }
  return result;
}

// "4P 1Cy 2Co": how many shapes of each type, for the progress lines.
std::string type_counts(const std::vector<std::optional<hvsa::ProxyType>>& shape_type) {
  static constexpr const char* abbreviation[] = {"P", "S", "Cy", "Co", "T"};
  int count[5] = {};
  for (const auto& t : shape_type)
    if (t && int(*t) < 5) ++count[int(*t)];
  std::string text;
  for (int i = 0; i < 5; ++i)
    if (count[i]) {
      if (!text.empty()) text += ' ';
      text += std::to_string(count[i]);
      text += abbreviation[i];
    }
  return text;
}

bool better(const hvsa::test::TruthScore& a, const hvsa::test::TruthScore& b) {
  if (a.type_accuracy != b.type_accuracy) return a.type_accuracy > b.type_accuracy;
  return a.recovered > b.recovered;
}

}  // namespace

std::string_view sample_normals_name(SampleNormals normals) {
  return normals == SampleNormals::Face ? "face" : "crease-aware";
}

RansacResult ransac_best(const hvsa::Mesh& mesh, const std::vector<int>& patch,
                         const std::vector<hvsa::ProxyType>& patch_type, int points, unsigned seed) {
  if (patch.size() != mesh.num_faces())
    throw std::invalid_argument("ransac_best: one patch label per face expected");
  const auto sweep_start = Clock::now();
  const std::vector<double> area = hvsa::face_areas(mesh);
  const double diagonal = hvsa::bounding_box_diagonal(mesh);
  const FaceSamples where = sample_faces(area, points, seed);
  const int n = where.count();
  double total_area = 0;
  for (double a : area) total_area += a;
  const double spacing = std::sqrt(total_area / n);  // mean distance between neighbouring samples

  // The sweep, 96 runs of about a second each with 100k samples. epsilon
  // from tessellation-exact CAD (0.05 % of the diagonal: on the generated parts
  // the best was 0.05 % or 0.1 % on every part) to coarse or noisy
  // input (2 %); cluster_epsilon 2 and 4 mean sample spacings, so that a
  // patch's samples connect (random sampling leaves gaps of about a spacing)
  // without bridging narrow gaps between patches; min_points 0.2 % of the
  // samples is small enough for chamfer-sized patches, 1 % keeps small
  // spurious shapes out. probability 0.05 as CGAL's manual gives its default
  // (the 5.5 header actually defaults to 0.01).
  const double epsilons[] = {0.0005, 0.001, 0.002, 0.005, 0.01, 0.02};  // × diagonal
  const double cluster_spacings[] = {2, 4};                      // × spacing
  const double normal_thresholds[] = {0.9, 0.95};
  const double min_point_shares[] = {0.002, 0.01};  // of the samples
  const SampleNormals normal_sources[] = {SampleNormals::CreaseAware, SampleNormals::Face};
  const int total_runs = int(std::size(normal_sources) * std::size(epsilons) * std::size(cluster_spacings) *
                             std::size(normal_thresholds) * std::size(min_point_shares));

  RansacResult best;
  best.points = n;
  bool have_best = false;
  int run = 0;
  for (SampleNormals normals : normal_sources) {
    const Samples samples = make_samples(mesh, where, normals);
    for (double eps : epsilons)
      for (double cluster : cluster_spacings)
        for (double cosine : normal_thresholds)
          for (double share : min_point_shares) {
            Ransac::Parameters p;
            p.probability = 0.05;
            p.epsilon = eps * diagonal;
            p.cluster_epsilon = cluster * spacing;
            p.normal_threshold = cosine;
            p.min_points = std::max<std::size_t>(10, std::size_t(std::lround(share * n)));
            const Detection d = detect_shapes(samples, p, seed);
            const int shapes = static_cast<int>(d.shape_type.size());
            std::vector<int> face_shape = face_shapes(where, d.sample_shape, shapes);
            hvsa::test::TruthScore score =
                hvsa::test::score_against_truth(area, patch, patch_type, face_shape, d.shape_type);
            ++run;
            std::fprintf(stderr,
                         "[%2d/%d] normals %-12s eps %.3f cluster %gx cos %.2f min_points %5zu -> %3d shapes (%s), "
                         "type %5.1f %%, patches %d/%d, %.2f s\n",
                         run, total_runs, std::string(sample_normals_name(normals)).c_str(), eps, cluster, cosine,
                         p.min_points, shapes, type_counts(d.shape_type).c_str(), 100 * score.type_accuracy, score.recovered, score.patches, d.seconds);
            if (have_best && !better(score, best.score)) continue;
            have_best = true;
            best.face_shape = std::move(face_shape);
            best.shape_type = d.shape_type;
            best.score = std::move(score);
            best.epsilon = eps;
            best.cluster_epsilon = p.cluster_epsilon / diagonal;
            best.normal_threshold = cosine;
            best.min_points = static_cast<int>(p.min_points);
            best.normals = normals;
            best.shapes = shapes;
            best.seconds = d.seconds;
          }
  }
  best.runs = run;
  best.sweep_seconds = std::chrono::duration<double>(Clock::now() - sweep_start).count();
  return best;
}

}  // namespace hvsa::bench

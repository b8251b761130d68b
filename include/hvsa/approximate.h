// Variational shape approximation: partition a mesh into k regions, each with
// a proxy, by Lloyd iteration (Cohen-Steiner, Alliez & Desbrun 2004; Wu &
// Kobbelt 2005 §2). `approximate()` runs it all; `HybridVsa` exposes the steps.
#pragma once
#include <cstdint>
#include <functional>
#include <initializer_list>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "hvsa/mesh.h"
#include "hvsa/proxy.h"

namespace hvsa {

/// Error metrics of a face against a proxy (paper eq. 1 and 2).
enum class Metric {
  L21,  ///< ∫ ||n_T - N||² dA: normal deviation (eq. 2), the default
  L2,   ///< ∫ d(x, P)² dA: squared distance (eq. 1)
};

/// Parameters of the sphere, cylinder and blend fits.
struct FitOptions {
  /// A sphere, cylinder or blend whose radius exceeds this many times the RMS
  /// distance of the region's barycentres to their centroid is rejected: the
  /// region is (nearly) flat and a plane serves it (paper §3.1: A → 0).
  double max_radius_ratio = 50.0;
  /// Cylinder axis from curvature: rejected as isotropic when the spread of the
  /// least-curvature directions, 1 − λ_max/trace of Σ w γγᵀ, exceeds this.
  double max_axis_spread = 0.25;
  /// Refine spheres and cylinders by Levenberg–Marquardt on the geometric distance.
  bool refine = true;
  /// Blends (paper §3.3): at most this many control points of h(t) and c(t)...
  int blend_max_control_points = 15;
  /// ... circles fitted to windows of this many barycentres ...
  int blend_window = 30;
  /// ... and rejected when std(radius)/mean(radius) exceeds this.
  double blend_max_radius_deviation = 0.1;
  /// Weight ω of the end linearity constraints, relative to the data weights.
  double blend_end_weight = 100.0;
  /// At most this many accepted Levenberg–Marquardt steps (and twice as many
  /// trials) on the corners' geometric distance after the paper's three steps
  /// (beyond the paper; 0 = none); it usually stops earlier, on a relative
  /// gain below 1e-6 (inexact data) or a vanishing residual (an exact blend,
  /// reached in about 20 steps). Each trial costs a closest-point query per
  /// corner.
  int blend_refine_iterations = 20;
};

enum class Seeding {
  Hierarchical,  ///< proxies doubled each round, handed out in proportion to region error (default)
  Farthest,      ///< incremental: one new seed at the worst face of the worst region at a time
  Random,        ///< k random faces (every connected component gets at least one)
};

/// What a progress callback is told after each step.
struct Progress {
  std::string phase;  ///< "setup", "seeding", "lloyd", "teleport", "polish"
  int iteration = 0;  ///< Lloyd iterations done so far
  int proxies = 0;    ///< current number of proxies
  double energy = 0;  ///< current total energy
  /// The phase of progressive partitioning ("planes", "spheres+cylinders", "cones+tori",
  /// "blends"), as in Result::phases; empty during seeding.
  std::string stage;
  /// Part of the step's work done, in [0, 1], where it is known in advance
  /// (seeding: proxies placed of k; teleports: attempts made of the most
  /// allowed); -1 for Lloyd iteration, whose length is not known.
  double fraction = -1;
};

/// The proxy types a region may take (paper §3). Planes start every run.
struct Primitives {
  /// The paper's types: cones and tori are opt-in (allow them, or
  /// --primitives plane,sphere,cylinder,cone,torus,blend). On coarse or mixed
  /// regions they lower the energy by covering two patches with one region:
  /// on the generated rounded box at res 14 (26 patches), 12 regions became
  /// tori and 4 cones (README, "Known limitations").
  static constexpr std::uint32_t kDefault =
      ~((1u << static_cast<unsigned>(ProxyType::Cone)) | (1u << static_cast<unsigned>(ProxyType::Torus)));
  std::uint32_t types = kDefault;  ///< bit t allows ProxyType t
  bool allows(ProxyType t) const { return (types >> static_cast<unsigned>(t)) & 1u; }
  void allow(ProxyType t, bool on = true) {
    const std::uint32_t bit = 1u << static_cast<unsigned>(t);
    types = on ? types | bit : types & ~bit;
  }
  /// Every type of the table.
  static Primitives all() { return Primitives{~0u}; }
  /// These types and no other, e.g. only({ProxyType::Plane}) for CSAD04's planar engine.
  static Primitives only(std::initializer_list<ProxyType> allowed) {
    Primitives p{0};
    for (ProxyType t : allowed) p.allow(t);
    return p;
  }
};

/// When one phase of Lloyd iteration stops, and how a teleport is judged.
struct Convergence {
  int max_iterations = 200;     ///< cap on the Lloyd iterations of the phase (>= 1)
  double tolerance = 1e-4;      ///< stop when the lowest energy falls by at most this fraction in a step
  int patience = 2;             ///< Lloyd steps without a new lowest energy before stopping
  int teleport_iterations = 4;  ///< Lloyd iterations that judge a teleport (>= 1)
};

/// Multi-resolution for large meshes: the partition is converged on a coarse
/// copy (vertex clustering: one pass, sharp edges kept), carried to the full
/// mesh by one flooding from the coarse proxies, then refined there by Lloyd
/// iteration in which each region keeps the type the coarse run chose.
struct Multiresolution {
  /// On by default: with the copy made by edge collapse, on fandisk, the
  /// rocker arm and the bunny subdivided (and noised) to 0.2-1.3M triangles
  /// at k = 30 and 200, the energy is 0.97 times the direct run's
  /// (geometric mean; 0.82-1.07, one row 1.38) in 0.32 times its wall time
  /// (0.16-0.75; bench/RESULTS.md, "Multi-resolution against the direct run").
  bool enabled = true;
  std::size_t min_faces = 200000;     ///< meshes with fewer triangles are partitioned directly
  /// About this many triangles in the coarse copy, and at least 250 per proxy.
  std::size_t coarse_faces = 50000;
  /// On the full mesh (no teleports there).
  // 4: on the rocker arm at 1.3M triangles, 8 iterations lowered the energy
  // by 0.05 % more than 4, at 1.7 times the time.
  Convergence fine{.max_iterations = 4, .tolerance = 1e-4, .patience = 1, .teleport_iterations = 1};
};

struct Options {
  int proxies = 20;                        ///< k, the number of regions; 1 <= k <= #faces
  Metric metric = Metric::L21;             ///< error metric for partitioning and energy
  Seeding seeding = Seeding::Hierarchical;  ///< how the initial seeds are placed
  std::uint64_t seed = 0;                  ///< seed of every random choice
  int relaxations = 2;                     ///< Lloyd iterations after each seeding round
  /// Teleport attempts per phase (0: none); empty: up to k. A phase's
  /// teleports also stop after three failures in a row, or when the last 8
  /// attempts together gained less than half an average region's energy.
  std::optional<int> max_teleports;
  int teleport_batch = 0;                  ///< > 0: first batch of k / teleport_batch teleports (0: one at a time)
  /// How the planar phase converges.
  Convergence planar;
  /// How the phases with spheres, cylinders and blends converge. Stricter: a
  /// region changing type moves the energy landscape, the energy often rises
  /// for a few steps before it falls far, and a plateau can hide the right
  /// partition (measured on tests/structure_test.cpp).
  Convergence hybrid{.max_iterations = 200, .tolerance = 1e-6, .patience = 6, .teleport_iterations = 10};
  /// Types allowed after the planar phase (progressive partitioning, paper §3:
  /// planes until stable, then + spheres and cylinders, then + cones and tori,
  /// then + blends).
  Primitives primitives;
  FitOptions fit;                          ///< sphere, cylinder and blend fits
  /// Occam's razor between proxy types, scale-free: a type that generalises
  /// a simpler one (sphere, cylinder ⊃ plane; cone ⊃ plane, cylinder; torus
  /// ⊃ plane, sphere, cylinder, cone; blend ⊃ all five)
  /// replaces it only when max(E, ε)·(1 + type_margin) < max(E_simpler, ε),
  /// ε = 1e-12·A² under L2 and 1e-12·A under L2,1 (A the region's area: two
  /// exact fits tie, and the simpler wins). So a blend on a straight path
  /// stays a cylinder, a cone of tiny angle a cylinder and a sphere of huge
  /// radius a plane, also on noisy faces, where the extra parameters fit the
  /// noise. Types that do not nest (sphere, cylinder, cone) compare by
  /// energy alone. >= 0; 0: the strictly lower energy.
  double type_margin = 0.1;
  int curvature_rings = 2;                 ///< neighbourhood of the curvature tensor (cylinder axes)
  Multiresolution multiresolution;          ///< coarse-to-fine for large meshes
  std::function<void(const Progress&)> progress;  ///< called after each step; may be empty
};

/// Per region of the result.
struct Region {
  int id = 0;
  Proxy proxy;             ///< in input coordinates
  bool normal_flipped = false;  ///< L2,1 uses −normal_at() for this region (paper §3)
  std::vector<int> faces;  ///< mesh triangle indices, ascending
  double area = 0;
  double energy = 0;       ///< under Options::metric
};

/// One phase of progressive partitioning.
struct PhaseReport {
  std::string name;      ///< "planes", "spheres+cylinders", "cones+tori", "blends"
  int iterations = 0;    ///< Lloyd iterations (teleport runs included)
  int teleports = 0;     ///< teleports kept
  double energy = 0;     ///< at the end of the phase
  double seconds = 0;
};

/// Wall seconds of approximate()'s parts.
struct Timings {
  double setup = 0, seeding = 0, lloyd = 0, teleport = 0;
};

struct Result {
  std::vector<int> labels;          ///< #F region id per mesh triangle, ids 0..k-1
  std::vector<Region> regions;      ///< k regions, regions[i].id == i
  /// Total energy under Options::metric of the proxies delivered (regions'
  /// proxies, each polished by distance: HybridVsa::polished_result()).
  double energy = 0;
  /// The energy the engine reached, with its own fits under the metric
  /// (before the polish): what Lloyd iteration minimised, and what the
  /// benchmarks compare with other engines. Equal to `energy` for planes.
  double partition_energy = 0;
  std::vector<double> energy_history;  ///< energy after each Lloyd iteration after seeding
  int iterations = 0;               ///< Lloyd iterations after seeding (including teleport runs)
  bool converged = false;           ///< stopped by the tolerance rather than max_iterations
  int teleports = 0;                ///< teleports kept
  int teleports_tried = 0;
  int components = 0;               ///< connected components of positive area
  std::vector<PhaseReport> phases;  ///< progressive partitioning, in order
  /// Triangles of the coarse copy the partition was converged on (0: the
  /// mesh itself, see Multiresolution); its phases are named "coarse ...",
  /// followed by "fine", the refinement on the full mesh.
  std::size_t coarse_faces = 0;
  Timings timings;                  ///< wall time of each part (the only field that varies between runs)
};

/// Checks every option's range.
/// \throw UsageError naming the option and the value it got.
void validate(const Options& options);

/// Number of connected components (through shared edges) that have positive
/// area: the smallest k `approximate` accepts.
int count_components(const Mesh& mesh);

/// Region id per input face of `mesh` (Mesh::source_face): a polygon cut into
/// several triangles takes the region of its largest triangle.
std::vector<int> input_face_labels(const Mesh& mesh, const Result& result);

/// Runs seeding, Lloyd iteration to convergence and teleportation.
/// \throw UsageError when options are out of range (k < 1, max_iterations < 1, tolerance < 0)
/// \throw InputError when the mesh has no faces, k > #faces or k < count_components()
/// Same mesh + same options = same result.
Result approximate(const Mesh& mesh, const Options& options);

/// The stepwise engine behind approximate(), for tests and interactive use.
/// Every step (and result()) needs the seeds: calling one before
/// initialize_seeds(), or initialize_seeds() twice, throws std::logic_error.
class HybridVsa {
 public:
  HybridVsa(const Mesh& mesh, const Options& options);
  ~HybridVsa();
  HybridVsa(HybridVsa&&) noexcept;
  HybridVsa& operator=(HybridVsa&&) noexcept;

  /// Places options.proxies seeds by options.seeding (with relaxations).
  void initialize_seeds();
  /// One Lloyd iteration: flood from the current proxies, refit; returns the energy.
  double step();
  /// Allows the types of phase `phase` of progressive partitioning and those
  /// before it (each only if options.primitives allows it; see
  /// proxy_type_phase: 1 adds spheres and cylinders, 2 blends), then refits.
  /// Returns the energy.
  double set_phase(int phase);
  /// Steps until the relative energy change is <= tolerance or `max_iterations`;
  /// a step that raises the energy is undone. Returns whether it converged.
  bool run_to_convergence(int max_iterations);
  /// Merges the adjacent pair with the smallest merge cost and re-seeds the
  /// freed proxy at the worst face of the worst region, then converges; kept
  /// only when the energy falls. Returns whether it was kept.
  bool teleport();
  /// Up to `count` teleports at once: the cheapest disjoint merges free
  /// proxies for the `count` worst regions, then one convergence judges them
  /// all together. Returns how many were kept (0 or all of them).
  int teleport(int count);

  /// Splits region `region` into n parts and refits them: the region's faces
  /// go to n proxies started at its worst-served faces (farthest point, then
  /// three rounds of n-means by error), flooded within the region from each
  /// part's best face, so every part is connected and non-empty. Part 0 keeps
  /// the id `region`; the others take the ids k .. k+n-2 (k before the call).
  /// Other regions keep their faces and proxies. Returns the energy change
  /// (after − before, as energy() reports it; usually negative). Ids are the
  /// engine's, those of labels() (result() renumbers them).
  /// 	hrow std::invalid_argument unless 0 <= region < k and 2 <= n <= the
  /// region's faces (input polygons: a cut polygon is one face).
  double split(int region, int n);
  /// Merges regions a and b, which must share an edge, and refits the union.
  /// The union takes the id min(a, b); every id above max(a, b) moves down
  /// by one, so ids stay 0 .. k-2. Returns the energy change (usually
  /// positive). 	hrow std::invalid_argument unless a != b, both exist and
  /// they are adjacent.
  double merge(int a, int b);

  /// A copy of the engine in its current state (to try moves and come back).
  HybridVsa(const HybridVsa&);
  HybridVsa& operator=(const HybridVsa&);

  int num_proxies() const;
  double energy() const;
  const std::vector<int>& labels() const;
  std::vector<double> energy_history() const;
  int iterations() const;
  /// Everything, in input coordinates, with ids renumbered 0..k-1.
  Result result() const;
  /// result() with each curved proxy refined by distance to its region's
  /// faces, its type and the labels kept, where that brings it closer to
  /// them (under L2,1 the metric's own fit leaves a sphere 0.6 % small on
  /// exact data and does not see a cylinder's radius), a cylinder replaced
  /// by the blend grown from it where blends are allowed and tori are not
  /// and the blend wins by Occam's margin (detail::polish_region), and the
  /// energies of those proxies under the metric: what approximate() returns.
  Result polished_result() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hvsa

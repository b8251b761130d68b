// The stepwise engine's state (paper §2): the partition, Lloyd iteration
// with undo, and what teleportation remembers between attempts.
#pragma once
#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>

#include "detail/splitmix.h"
#include "vsa/vsa_state.h"

namespace hvsa::detail {

struct Engine {
  VsaState s;
  int teleports = 0, teleports_tried = 0;
  std::vector<std::pair<int, int>> rejected;  // merge pairs whose teleport failed
  // A re-split of the worst region (teleport.cpp) failed since the last kept
  // teleport: no other is tried until one is kept (each costs a convergence,
  // and a phase would otherwise end only after three of them).
  bool resplit_failed = false;
  // Merge costs beyond the planar phase fit the union of two regions; the
  // fit depends only on the two face sets (in this order) and the phase, so
  // it is kept by the regions' fingerprints (RegionProxy::fitted_to): a
  // rejected teleport restores the partition, and most pairs survive a kept
  // one unchanged.
  struct PairHash {
    std::size_t operator()(const std::pair<std::uint64_t, std::uint64_t>& p) const {
      return std::hash<std::uint64_t>()(p.first * kGoldenGamma ^ p.second);
    }
  };
  std::unordered_map<std::pair<std::uint64_t, std::uint64_t>, double, PairHash> merged_fit;

  // What a step or a teleport may have to undo.
  struct Snapshot {
    std::vector<int> label;
    std::vector<RegionProxy> proxies;
    std::vector<double> face_error, region_energy;
    double energy;
  };
  Snapshot snapshot() const { return {s.label, s.proxies, s.face_error, s.region_energy, s.energy}; }
  void restore(Snapshot&& snap) {
    s.label = std::move(snap.label);
    s.proxies = std::move(snap.proxies);
    s.face_error = std::move(snap.face_error);
    s.region_energy = std::move(snap.region_energy);
    s.energy = snap.energy;
    s.fit_label = s.label;  // the snapshot's proxies were fitted to its labels
    s.face_error_valid = true;  // snapshots are taken right after an evaluation
  }
  // A local re-convergence (the judge of a teleport beyond the planar
  // phase): while `judging`, a step re-seeds and re-floods only the regions
  // `local` marks, every other label and proxy staying as it is. A
  // whole-mesh step costs about k / |local| times as much.
  bool judging = false;
  std::vector<char> local;
  std::vector<int> local_faces;
  bool hybrid() const { return s.allowed.beyond_base(); }
  /// The convergence rules of the current phase.
  const Convergence& convergence() const { return hybrid() ? s.options.hybrid : s.options.planar; }
  void report(const char* phase) const {
    if (s.options.progress) s.options.progress({phase, s.iterations, s.num_proxies(), s.energy, "", -1});
  }
  /// One Lloyd iteration: seeds, flooding, fitting, energy (of the
  /// regions `local` marks alone while `judging`).
  double step();
  // Returns whether it converged; records accepted energies when `record`.
  // Flooding is greedy, so a step may raise the energy and a later one lower
  // it again: up to `patience` steps without a new best are tried, then the
  // best partition seen is restored. Only new bests are recorded, so the
  // recorded energies never increase.
  bool converge(int max_iterations, bool record);
  /// The re-convergence that judges a teleport: converge without recording,
  /// cut short when the energy's decline cannot take it below `to_beat` in
  /// time; returns whether the energy is below `to_beat`.
  bool converge_below(int max_iterations, double to_beat);

 private:
  /// Both: returns whether it converged (by the tolerance or the patience).
  bool settle(int max_iterations, bool record, double to_beat);
};

/// Up to `count` teleports at once (see HybridVsa::teleport); returns how
/// many were kept (0 or all of them).
int teleport(Engine& e, int count);

/// The partition as a Result: regions renumbered in order of their smallest
/// face, proxies in input coordinates; with `polish`, each proxy refined by
/// distance to its faces (polish_region, region_fitting.h), with the
/// energies of the proxies so polished.
Result make_result(const Engine& e, bool polish = false);

}  // namespace hvsa::detail

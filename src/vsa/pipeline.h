// The pipeline of approximate() on a stepwise engine: seeding, then each
// phase of progressive partitioning converged and teleported. Shared with
// the tolerance search, which goes on from where it leaves the engine.
#pragma once
#include <string>
#include <vector>

#include "hvsa/approximate.h"

namespace hvsa::detail {

/// What the progress reports name: the stage, and during teleports the part
/// of the attempts made.
struct PipelineProgress {
  std::string stage;
  double teleport_fraction = -1;
};

/// `options` whose progress callback adds the stage from `progress` (which
/// must outlive the engine built with them).
Options with_stage_progress(const Options& options, PipelineProgress& progress);

struct PhaseRun {
  int kept = 0;  ///< teleports kept
  bool converged = false;
  double lloyd_seconds = 0, teleport_seconds = 0;
};

/// Whether single teleports stopped paying: `energy_before` holds the
/// energy before each attempt of the phase, the current one last; true when
/// the last 8 attempts together lowered it by less than half an average
/// region's energy (E / k). Kept teleports whose gains shrink to a few
/// parts in 10⁴ can go on for a hundred attempts: fandisk subdivided twice
/// and noised, k = 200, L2,1, 105 attempts (43 kept) in the coarse copy's
/// spheres+cylinders phase lowered its energy by 0.7 % in 56 s, and the
/// final partition's energy was 0.2 % higher than with this rule (65 s in
/// all against 15 s).
bool teleports_stopped_paying(const std::vector<double>& energy_before, int proxies);

/// Converges by the current phase's rules, then teleports (batches first
/// when options.teleport_batch > 0) until three attempts in a row fail,
/// they stop paying (teleports_stopped_paying) or `attempts` are made;
/// `hybrid`: a phase beyond the planar one (its convergence rules).
PhaseRun converge_and_teleport(HybridVsa& vsa, const Options& options, bool hybrid, int attempts,
                               PipelineProgress& progress);

/// Seeds `vsa` (built from with_stage_progress(options, progress)) and runs
/// every allowed phase; the result with its phases and timings, its proxies
/// polished by distance (HybridVsa::polished_result) when `polish`, else the
/// engine's own (a coarse run whose proxies seed a finer one).
Result run_pipeline(HybridVsa& vsa, const Options& options, PipelineProgress& progress, double setup_seconds,
                    bool polish = true);

}  // namespace hvsa::detail

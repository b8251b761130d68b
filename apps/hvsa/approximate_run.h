// One `hvsa approximate` run: its arguments and what it derives from the
// partition, shared by the command and its report.
#pragma once
#include <optional>
#include <string>

#include "hvsa/approximate.h"
#include "hvsa/distance.h"
#include "hvsa/mesh.h"
#include "hvsa/remesh.h"
#include "hvsa/tolerance.h"
#include "tolerance_run.h"

namespace hvsa::cli {

// The flags bind to the library's options directly; what is left here has
// no library counterpart (files, spellings, output choices).
struct ApproximateArgs {
  std::string mesh, outdir;
  Options opt;
  RemeshOptions remesh;
  DistanceOptions distance;
  ToleranceArgs tolerance;  // -k (a count or auto) and the search's flags
  std::string primitives;  // empty: every type of the table
  std::string teleports = "all";  // or a count; -1 is the old spelling of all
  std::string faces = "auto";     // or a count; 0 is the old spelling of auto
  std::string color_by = "region";
  std::string remesh_variant = "default";
  bool quiet = false;
  int threads = 0;  // --threads: 0 = every core
};

// What approximate() yields beyond the partition (paper §4), with its errors.
struct Derived {
  Mesh projected;
  RemeshOptions remesh_options;
  RemeshResult remeshed;
  std::optional<DistanceReport> projected_error, remeshed_error;
  double seconds_project = 0, seconds_remesh = 0, seconds_errors = 0;
  std::optional<ToleranceResult> search;  // -k auto
  MeshDefects defects;                     // of the input, as read
};

}  // namespace hvsa::cli

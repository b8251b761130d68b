// STEP export (ISO 10303-21, AP214 via OpenCASCADE): one B-rep face per
// region on the region's analytic surface, trimmed by the region's boundary
// loops and sewn into shells. Linked from the separate library hvsa_step so
// that OpenCASCADE stays out of the core library.
#pragma once
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "hvsa/approximate.h"
#include "hvsa/mesh.h"

namespace hvsa {

struct StepOptions {
  /// Sewing tolerance, times the mesh's bounding-box diagonal. The faces of two
  /// regions meet on the same boundary polyline, so a small value suffices.
  double sewing_tolerance = 1e-6;
  /// Approximation tolerance of a blend's pipe surface, times the diagonal.
  double blend_tolerance = 1e-7;
  /// Trimming tolerance, times the diagonal: a face's boundary curves pass
  /// through the region's boundary vertices, leaving out those within this
  /// distance of the curve through the rest (Douglas-Peucker). A fine mesh's
  /// boundary has thousands of nearly collinear points, which cost the B-rep
  /// check and every reader of the file. 0 keeps every vertex off the curve.
  double trim_tolerance = 1e-4;
  /// Where a region's boundary zigzags along the mesh's edges (a fine or
  /// noisy mesh), its curves may leave out points up to this fraction of
  /// its median boundary edge from them (the boundary is known to about
  /// half an edge): capped by the zigzag's own size, so that a boundary
  /// along a clean feature line keeps its shape, and by a tenth of the
  /// region's area over its boundary length. 0: trim_tolerance alone.
  double trim_edge_fraction = 0.5;
  /// The file header's time stamp (ISO 8601). Empty: SOURCE_DATE_EPOCH
  /// (seconds since 1970, the reproducible-builds convention) when it is set,
  /// else 1970-01-01T00:00:00: the same input and options give the same file,
  /// byte for byte, as every other output does.
  std::string time_stamp;
  /// Told the share of the export done, 0..1 (faces, then sewing, the
  /// B-rep check and the STEP translation); empty: silent.
  std::function<void(double fraction)> progress;
};

/// What became of one region.
struct StepFace {
  int region = 0;
  std::string type;          ///< "plane", ..., "blend"
  bool trimmed = false;      ///< false: bounded by its outline or its parameter box
  /// Not trimmed by its boundary, whose loops cross on the surface where
  /// the region's triangles fold over each other (a plane region spread
  /// over the walls of a bore), but by the outline of its triangles on the
  /// surface, folds counted once: a valid face with its own edges, which
  /// its neighbours do not share.
  bool outlined = false;
  /// Of an outlined face: the share of the outline's area in the face (a
  /// face has one outer loop; the outline's other parts are left out).
  double outline_share = 0;
  std::string problem;       ///< why it is not trimmed (empty when trimmed)
  double area = 0;           ///< of the B-rep face, on its surface
  double region_area = 0;    ///< of the region's triangles
  /// Of the region's triangles with their vertices projected on the proxy:
  /// what a faithful trim covers, less the fit's own gap (a loose L2,1 fit
  /// shrinks a region's area on its proxy by about E/(2A)).
  double projected_area = 0;
  double edge_tolerance = 0; ///< largest tolerance of its edges
  bool valid = false;        ///< BRepCheck_Analyzer accepts it (and its edges) in the shell
  /// Distance bound of the surface from the proxy's (0 for the analytic
  /// types; a blend's pipe is a B-spline approximation).
  double approximation_error = 0;
};

struct StepReport {
  /// One per region, in the order the faces appear in the file.
  std::vector<StepFace> faces;
  std::size_t trimmed = 0;      ///< faces trimmed by their region's boundary
  std::size_t outlined = 0;     ///< faces bounded by their region's outline (StepFace::outlined)
  std::size_t free_edges = 0;   ///< edges of one face only, after sewing (a boundary chain is cut into edges of at most 8 segments)
  std::size_t shells = 0;
  bool valid = false;           ///< BRepCheck_Analyzer accepts the shape
  double diagonal = 0;          ///< of the mesh's bounding box
  std::string sewing_problem;   ///< non-empty: sewing failed, the faces are written unsewn
};

/// The STEP text of the regions' faces. `triangle_labels` holds one region
/// index (into `regions`) per mesh triangle; each region's `proxy` and
/// `normal_flipped` are used (its face normal is normal_at(proxy), negated
/// when flipped), its `faces` and `area` are not.
/// \throw InputError when the labels do not fit the mesh or a proxy is invalid.
std::string step_text(const Mesh& mesh, const std::vector<int>& triangle_labels,
                      const std::vector<Region>& regions, StepReport* report = nullptr,
                      const StepOptions& options = {});

/// step_text written to `path` (a temporary file next to it, then renamed).
StepReport write_step(const Mesh& mesh, const std::vector<int>& triangle_labels,
                      const std::vector<Region>& regions, const std::string& path,
                      const StepOptions& options = {});

}  // namespace hvsa

// `hvsa render`: PNG pictures of an `approximate` output directory (by
// region, by proxy type, projected and remeshed meshes when present), all
// from one camera, or of a single mesh file.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <sstream>

#include "json_file.h"
#include "labels_file.h"
#include "proxies_file.h"
#include "report_file.h"
#include "atomic_file.h"
#include "commands.h"
#include "hvsa/errors.h"
#include "hvsa/io.h"
#include "outputs.h"
#include "png_image.h"
#include "render.h"

namespace hvsa::cli {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

struct RenderArgs {
  std::string path, output, mesh, view;
  int width = 1200, height = 900, supersample = 2;
  bool edges = false, perspective = false, quiet = false;
};

// "X,Y,Z": where the eye is, seen from the mesh centre.
Eigen::Vector3d parse_view(const std::string& text) {
  std::stringstream in(text);
  Eigen::Vector3d eye;
  std::string field;
  int n = 0;
  while (std::getline(in, field, ',')) {
    std::size_t used = 0;
    double x = 0;
    try {
      x = std::stod(field, &used);
    } catch (const std::exception&) {
      used = std::string::npos;
    }
    if (n == 3 || used != field.size() || !std::isfinite(x))
      throw UsageError("--view: expected three finite numbers X,Y,Z, got '" + text + "'");
    eye[n++] = x;
  }
  if (n != 3) throw UsageError("--view: expected three finite numbers X,Y,Z, got '" + text + "'");
  if (eye.squaredNorm() == 0) throw UsageError("--view: the direction 0,0,0 has no direction");
  return -eye;
}

struct Picture {
  std::string name;
  const Mesh* mesh;
  std::vector<Rgb> colors;
  bool edges;
  double edge_width = RenderStyle{}.edge_width;
};

std::vector<Rgb> per_triangle(const Mesh& mesh, const std::function<Rgb(int)>& color_of_face) {
  std::vector<Rgb> colors(mesh.num_faces());
  for (std::size_t t = 0; t < mesh.num_faces(); ++t)
    colors[t] = color_of_face(mesh.source_face.empty() ? int(t) : mesh.source_face[t]);
  return colors;
}

// Writes every picture or none: those this run wrote go on failure.
void write_pictures(const std::vector<Picture>& pictures, const fs::path& outdir, const View& view,
                    const RenderArgs& a) {
  std::error_code ec;
  if (!outdir.empty()) fs::create_directories(outdir, ec);
  if (ec) throw InputError(outdir.string() + ": cannot create directory (" + ec.message() + ")");
  for (const auto& p : pictures) {
    const fs::path file = outdir / p.name;
    if (fs::exists(file) && !fs::is_regular_file(file))
      throw InputError(file.string() + ": exists and is not a regular file");
  }
  std::vector<fs::path> written;
  try {
    auto start = Clock::now();  // the first picture's time includes setting up OpenGL
    Renderer renderer(a.width, a.height, a.supersample);  // one context for all
    for (const auto& p : pictures) {
      RenderStyle style;
      style.edges = p.edges;
      style.edge_width = p.edge_width;
      const fs::path file = outdir / p.name;
      write_file_atomically(file.string(), encode_png(renderer.render(*p.mesh, p.colors, view, style)));
      written.push_back(file);
      if (!a.quiet)
        std::fprintf(stderr, "hvsa: %s (%zu triangles, %.2f s)\n", file.string().c_str(),
                     p.mesh->num_faces(),
                     std::chrono::duration<double>(Clock::now() - start).count());
      start = Clock::now();
    }
  } catch (...) {
    for (const auto& f : written) fs::remove(f, ec);
    throw;
  }
}

View camera(const Mesh& mesh, const RenderArgs& a) {
  return fit_view(mesh, a.view.empty() ? default_view_direction() : parse_view(a.view),
                  a.perspective);
}

int render_directory(const RenderArgs& a) {
  const fs::path dir(a.path);
  const std::string report_path = (dir / "report.json").string();
  std::string mesh_path = a.mesh;
  if (mesh_path.empty())
    mesh_path = mesh_of_report_file(report_path, " (relative to where approximate ran? pass --mesh)");
  const Mesh mesh = read_mesh(mesh_path);
  const std::vector<int> labels = read_labels((dir / "labels.txt").string(), mesh.num_input_faces());
  const std::string proxies_path = (dir / "proxies.json").string();
  const nlohmann::json proxies = read_json_file(proxies_path);
  const std::vector<ProxyType> types =
      face_types_of_proxies(proxies, proxies_path, mesh.num_input_faces());
  check_labels_match_proxies(labels, (dir / "labels.txt").string(), proxies, proxies_path);

  std::vector<Picture> pictures;
  pictures.push_back({"segmentation_region.png", &mesh,
                      per_triangle(mesh, [&](int f) { return region_color(labels[f]); }), a.edges});
  pictures.push_back({"segmentation_type.png", &mesh,
                      per_triangle(mesh, [&](int f) { return type_colour(types[f]); }), a.edges});
  // Written by approximate when it has them; gray, the remeshed one with its
  // (few, large) faces outlined a full pixel wide.
  Mesh projected, remeshed;
  if (fs::exists(dir / "projected.ply")) {
    projected = read_mesh((dir / "projected.ply").string());
    if (projected.num_faces() != mesh.num_faces())
      throw InputError((dir / "projected.ply").string() + ": " +
                       std::to_string(projected.num_faces()) + " triangles, the mesh has " +
                       std::to_string(mesh.num_faces()) + " (projected.ply of another mesh?)");
    pictures.push_back({"projected.png", &projected, {}, a.edges});
  }
  if (fs::exists(dir / "remeshed.ply")) {
    remeshed = read_mesh((dir / "remeshed.ply").string());
    pictures.push_back({"remeshed.png", &remeshed, {}, true, 1.0});
  }
  // One camera, fitted to the input, for every picture.
  write_pictures(pictures, a.output.empty() ? dir : fs::path(a.output), camera(mesh, a), a);
  return 0;
}

int render_mesh(const RenderArgs& a) {
  const Mesh mesh = read_mesh(a.path);
  fs::path out = a.output.empty() ? fs::path(fs::path(a.path).stem().string() + ".png") : fs::path(a.output);
  if (fs::is_directory(out) || !out.has_filename()) out /= fs::path(a.path).stem().string() + ".png";
  if (out.extension() != ".png")
    throw UsageError("-o " + out.string() + ": pictures are written as PNG; name the file *.png");
  write_pictures({{out.filename().string(), &mesh, {}, a.edges}},
                 out.parent_path(), camera(mesh, a), a);
  return 0;
}

int run_render(const RenderArgs& a) {
  if (a.width < 1 || a.height < 1 || a.width > 8192 || a.height > 8192)
    throw UsageError("--width and --height must be between 1 and 8192");
  if (!a.view.empty()) parse_view(a.view);  // a usage error before any reading
  std::error_code ec;
  const auto status = fs::status(a.path, ec);
  if (!fs::exists(status)) throw InputError(a.path + ": no such file or directory");
  return fs::is_directory(status) ? render_directory(a) : render_mesh(a);
}

}  // namespace

Command add_render_command(CLI::App& parent) {
  auto args = std::make_shared<RenderArgs>();
  RenderArgs& a = *args;
  auto* cmd = parent.add_subcommand(
      "render",
      "Draw PNG pictures. PATH an `approximate` output directory: writes "
      "segmentation_region.png (a colour per region, from labels.txt), segmentation_type.png "
      "(" + hvsa::cli::type_colours() + ", from proxies.json), and projected.png "
      "and remeshed.png when projected.ply and remeshed.ply are there, all from one camera; the "
      "mesh is the one report.json names. PATH a mesh file: one gray picture");
  cmd->add_option("PATH", a.path, "An `hvsa approximate` output directory, or a mesh file")
      ->required();
  cmd->add_option("-o,--output", a.output,
                  "Directory of the pictures (default: PATH itself) when PATH is a directory; the "
                  "PNG file (default: MESH's name with .png, in the current directory) or a "
                  "directory for it when PATH is a mesh");
  cmd->add_option("--mesh", a.mesh, "The input mesh, instead of the path in report.json");
  cmd->add_option("--width", a.width, "Image width in pixels")->check(at_least(1))->capture_default_str();
  cmd->add_option("--height", a.height, "Image height in pixels")->check(at_least(1))->capture_default_str();
  cmd->add_option("--view", a.view,
                  "Where the camera is, as a direction X,Y,Z from the mesh centre (default "
                  "1,0.75,1.6: front right, a little above, +y up)");
  cmd->add_option("--supersample", a.supersample,
                  "Anti-aliasing: drawn at N times the size and filtered down (1: none; 3 is "
                  "smoother and about twice as slow)")
      ->check(CLI::Range(1, 4))
      ->capture_default_str();
  cmd->add_flag("--edges", a.edges, "Draw the mesh edges as thin dark lines (always on for remeshed.png)");
  cmd->add_flag("--perspective", a.perspective, "Perspective instead of orthographic projection");
  cmd->add_flag("-q,--quiet", a.quiet, "Nothing on stderr but errors");
  return {cmd, [args] { return run_render(*args); }};
}

}  // namespace hvsa::cli

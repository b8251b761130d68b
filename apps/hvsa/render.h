// Headless pictures of a mesh: offscreen OpenGL (Mesa's OSMesa, fixed
// function) with flat per-face shading, like the figures of the paper.
#pragma once
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "hvsa/mesh.h"

namespace hvsa::cli {

using Rgb = std::array<std::uint8_t, 3>;

/// A camera. Pictures of different meshes taken with the same View line up,
/// so compute it once (from the input mesh) and reuse it.
struct View {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();      ///< looked at
  Eigen::Vector3d direction = -Eigen::Vector3d::UnitZ();  ///< from the eye to the centre
  Eigen::Vector3d up = Eigen::Vector3d::UnitY();
  double radius = 1;  ///< bounding sphere about `center`: sets the depth range
  /// Half width and height of what must be visible, in the view plane through
  /// `center` (0: the bounding sphere). Fitted into the image's aspect ratio.
  Eigen::Vector2d half_extent = Eigen::Vector2d::Zero();
  bool perspective = false;  ///< else orthographic; the eye is 3.9 radii away
};

/// The default three-quarter view: from the front right, a little above (+y up).
Eigen::Vector3d default_view_direction();

/// A view of the whole mesh along `direction` (eye to centre; need not be
/// unit), +y up unless that is the viewing direction (then +z), with a small
/// margin around the mesh. \throw UsageError for a zero or non-finite direction.
View fit_view(const Mesh& mesh, const Eigen::Vector3d& direction = default_view_direction(),
              bool perspective = false);

struct RenderStyle {
  bool edges = false;         ///< thin dark mesh edges over the faces
  Rgb background{255, 255, 255};
  Rgb edge_color{35, 35, 35};
  double edge_width = 0.5;    ///< in output pixels (at least one supersampled pixel)
  Rgb face_color{200, 200, 200};  ///< when no face colours are given
};

/// 8-bit RGB pixels, row by row from the top.
struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;
};

/// An offscreen OpenGL context and buffer of one image size, to reuse for
/// several pictures: setting one up costs more than drawing a 60k-face mesh.
/// Pictures are drawn at `supersample` times the size and box-filtered
/// down (anti-aliasing). Use from one thread at a time.
class Renderer {
 public:
  /// \throw InputError when the size is out of range (1 to 8192 per side) or
  /// no OpenGL context can be made.
  Renderer(int width, int height, int supersample = 2);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// See hvsa::cli::render.
  Image render(const Mesh& mesh, const std::vector<Rgb>& face_colors, const View& view,
               const RenderStyle& style = {});

 private:
  struct Context;
  std::unique_ptr<Context> context_;
  int width_, height_, supersample_;
};

/// Renders `mesh` with one colour per triangle (`face_colors` empty: all
/// style.face_color). Deterministic: the same input gives the same pixels.
/// \throw InputError when face_colors has the wrong size, the size is out of
/// range or no OpenGL context can be made.
Image render(const Mesh& mesh, const std::vector<Rgb>& face_colors, const View& view, int width,
             int height, const RenderStyle& style = {});

/// render() written as a PNG; atomically (temporary file, then rename).
void render_png(const std::string& path, const Mesh& mesh, const std::vector<Rgb>& face_colors,
                const View& view, int width, int height, const RenderStyle& style = {});

}  // namespace hvsa::cli

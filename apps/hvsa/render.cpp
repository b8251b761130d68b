#include "render.h"

#include <GL/osmesa.h>
#include <GL/gl.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>

#include "atomic_file.h"
#include "hvsa/errors.h"
#include "hvsa/io.h"
#include "png_image.h"

namespace hvsa::cli {
namespace {

// Mesa's largest viewport; the supersampling factor shrinks to stay inside.
constexpr int kMaxBufferSide = 16384;
constexpr int kMaxImageSide = 8192;
// Perspective: the eye's distance from the centre, in radii; the bounding
// sphere spans 30 degrees.
constexpr double kEyeDistance = 3.8637033051562732;  // 1 / sin(15°)

// The eye-space frame of a view: right, up, and back towards the eye.
struct Frame {
  Eigen::Vector3d right, up, back;
};

Frame frame_of(const Eigen::Vector3d& direction, const Eigen::Vector3d& up_hint) {
  const Eigen::Vector3d back = -direction.normalized();
  Eigen::Vector3d up = up_hint;
  if (!(up.squaredNorm() > 0) || std::abs(up.normalized().dot(back)) > 0.999)
    up = std::abs(back.y()) > 0.999 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d right = up.cross(back).normalized();
  return {right, back.cross(right), back};
}

// Meshes come from anywhere (tests, other tools): a bad index is an error,
// not a read out of bounds. Empty meshes are fine here (a blank picture).
void check_indices(const Mesh& mesh) {
  const auto n = static_cast<long long>(mesh.num_vertices());
  for (std::size_t f = 0; f < mesh.num_faces(); ++f)
    for (int v : mesh.triangles[f])
      if (v < 0 || v >= n)
        throw InputError("face " + std::to_string(f) + " has vertex index " + std::to_string(v) +
                         " out of range (" + std::to_string(n) + " vertices)");
}

// Per-corner arrays for glDrawArrays; flat shading takes one corner's values.
struct Geometry {
  std::vector<float> positions, normals;
  std::vector<std::uint8_t> colors;
  GLsizei corners() const { return static_cast<GLsizei>(positions.size() / 3); }
};

Geometry build_geometry(const Mesh& mesh, const std::vector<Rgb>& face_colors, const View& view,
                        const Rgb& default_color) {
  // Coordinates relative to the centre, in units of the radius, before the
  // cast to float: meshes far from the origin or at extreme scales keep
  // their precision.
  const double scale = view.radius > 0 ? 1.0 / view.radius : 1.0;
  Geometry g;
  g.positions.reserve(mesh.num_faces() * 9);
  g.normals.reserve(mesh.num_faces() * 9);
  g.colors.reserve(mesh.num_faces() * 9);
  for (std::size_t f = 0; f < mesh.num_faces(); ++f) {
    const auto& t = mesh.triangles[f];
    Eigen::Vector3d q[3];
    for (int i = 0; i < 3; ++i) q[i] = (mesh.positions[t[i]] - view.center) * scale;
    const Eigen::Vector3d n = (q[1] - q[0]).cross(q[2] - q[0]);
    const double length = n.norm();
    if (!(length > 0) || !std::isfinite(length)) continue;  // zero area: covers no pixel
    const Eigen::Vector3d unit = n / length;
    const Rgb& c = face_colors.empty() ? default_color : face_colors[f];
    for (int i = 0; i < 3; ++i) {
      for (int k = 0; k < 3; ++k) {
        g.positions.push_back(static_cast<float>(q[i][k]));
        g.normals.push_back(static_cast<float>(unit[k]));
        g.colors.push_back(c[k]);
      }
    }
  }
  return g;
}

void set_camera(const View& view, double aspect) {
  const Frame fr = frame_of(view.direction, view.up);
  // The scene is in units of the radius about the centre: the bounding
  // sphere is the unit sphere, and the depth range brackets it in double.
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  // Half the visible frame at the centre's depth, in radii, fitted to the
  // aspect ratio.
  const double scale = view.radius > 0 ? 1.0 / view.radius : 1.0;
  double hx = view.half_extent.x() * scale, hy = view.half_extent.y() * scale;
  if (!(hx > 0) && !(hy > 0)) hx = hy = 1.0;  // nothing to fit: the sphere
  const double top = std::max(hx / aspect, hy);
  // Depth: the sphere and half a radius more, for meshes drawn with another
  // mesh's view (projected, remeshed) that stick out a little.
  const double distance = view.perspective ? kEyeDistance : 2.0;
  const double near_plane = distance - 1.5, far_plane = distance + 1.5;
  if (view.perspective) {
    const double t = top * near_plane / distance;
    glFrustum(-t * aspect, t * aspect, -t, t, near_plane, far_plane);
  } else {
    glOrtho(-top * aspect, top * aspect, -top, top, near_plane, far_plane);
  }
  // World (relative, scaled) to eye: rows right, up, back; the eye sits at
  // `distance` along back.
  glMatrixMode(GL_MODELVIEW);
  double m[16] = {};
  for (int k = 0; k < 3; ++k) {
    m[4 * k + 0] = fr.right[k];
    m[4 * k + 1] = fr.up[k];
    m[4 * k + 2] = fr.back[k];
  }
  m[14] = -distance;
  m[15] = 1;
  glLoadMatrixd(m);
}

void set_lights() {
  // Lights are fixed to the eye (identity modelview): a headlight so that
  // faces towards the viewer are bright, and a weaker fill from the upper
  // left so that faces at equal angles to the eye still differ.
  glMatrixMode(GL_MODELVIEW);
  glPushMatrix();
  glLoadIdentity();
  const GLfloat ambient[] = {0.28f, 0.28f, 0.28f, 1};
  const GLfloat black[] = {0, 0, 0, 1};
  const GLfloat head_pos[] = {0, 0, 1, 0}, head[] = {0.58f, 0.58f, 0.58f, 1};
  const GLfloat fill_pos[] = {-0.6f, 0.7f, 0.4f, 0}, fill[] = {0.24f, 0.24f, 0.24f, 1};
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);  // input orientation may be inconsistent
  glLightfv(GL_LIGHT0, GL_POSITION, head_pos);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, head);
  glLightfv(GL_LIGHT0, GL_SPECULAR, black);
  glLightfv(GL_LIGHT0, GL_AMBIENT, black);
  glLightfv(GL_LIGHT1, GL_POSITION, fill_pos);
  glLightfv(GL_LIGHT1, GL_DIFFUSE, fill);
  glLightfv(GL_LIGHT1, GL_SPECULAR, black);
  glLightfv(GL_LIGHT1, GL_AMBIENT, black);
  glEnable(GL_LIGHT0);
  glEnable(GL_LIGHT1);
  glPopMatrix();
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, black);
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  glEnable(GL_COLOR_MATERIAL);
}

void draw(const Geometry& g, const RenderStyle& style, int supersample) {
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDisable(GL_CULL_FACE);
  glShadeModel(GL_FLAT);
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, g.positions.data());
  glEnableClientState(GL_NORMAL_ARRAY);
  glNormalPointer(GL_FLOAT, 0, g.normals.data());
  glEnableClientState(GL_COLOR_ARRAY);
  glColorPointer(3, GL_UNSIGNED_BYTE, 0, g.colors.data());
  glEnable(GL_LIGHTING);
  if (style.edges) {
    // Faces pushed back a little so that their edges win the depth test.
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1.0f, 1.0f);
  }
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  glDrawArrays(GL_TRIANGLES, 0, g.corners());
  if (style.edges) {
    glDisable(GL_POLYGON_OFFSET_FILL);
    glDisable(GL_LIGHTING);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
    glColor3ub(style.edge_color[0], style.edge_color[1], style.edge_color[2]);
    glLineWidth(static_cast<GLfloat>(std::max(1.0, std::round(style.edge_width * supersample))));
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glDrawArrays(GL_TRIANGLES, 0, g.corners());
  }
  glFinish();
}

// Box filter of s×s blocks, flipped to top row first.
Image downsample(const std::vector<std::uint8_t>& rgba, int width, int height, int s) {
  Image image{width, height, std::vector<std::uint8_t>(std::size_t(width) * height * 3)};
  const int big_width = width * s, big_height = height * s, n = s * s;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      unsigned sum[3] = {0, 0, 0};
      for (int dy = 0; dy < s; ++dy) {
        const int row = big_height - 1 - (y * s + dy);
        const std::uint8_t* p = &rgba[(std::size_t(row) * big_width + std::size_t(x) * s) * 4];
        for (int dx = 0; dx < s; ++dx, p += 4)
          for (int k = 0; k < 3; ++k) sum[k] += p[k];
      }
      std::uint8_t* out = &image.rgb[(std::size_t(y) * width + x) * 3];
      for (int k = 0; k < 3; ++k) out[k] = static_cast<std::uint8_t>((sum[k] + n / 2) / n);
    }
  }
  return image;
}

}  // namespace

Eigen::Vector3d default_view_direction() { return -Eigen::Vector3d(1.0, 0.75, 1.6); }

View fit_view(const Mesh& mesh, const Eigen::Vector3d& direction, bool perspective) {
  if (!direction.allFinite() || !(direction.squaredNorm() > 0))
    throw UsageError("the view direction must be a finite, non-zero vector");
  check_indices(mesh);
  View view;
  view.direction = direction.normalized();
  const Frame fr = frame_of(view.direction, Eigen::Vector3d::UnitY());
  view.up = fr.up;

  // Only vertices of triangles count: stray unused points should not shrink
  // the picture.
  std::vector<char> used(mesh.num_vertices(), 0);
  for (const auto& t : mesh.triangles)
    for (int v : t) used[v] = 1;
  if (mesh.triangles.empty()) std::fill(used.begin(), used.end(), 1);
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  for (std::size_t v = 0; v < mesh.num_vertices(); ++v)
    if (used[v]) lo = lo.cwiseMin(mesh.positions[v]), hi = hi.cwiseMax(mesh.positions[v]);
  if (!(lo.array() <= hi.array()).all()) return view;  // no vertices
  const Eigen::Vector3d box_center = 0.5 * (lo + hi);

  // Extent in the view frame, relative to the box centre (precision far
  // from the origin).
  Eigen::Vector3d elo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d ehi = -elo;
  for (std::size_t v = 0; v < mesh.num_vertices(); ++v) {
    if (!used[v]) continue;
    const Eigen::Vector3d d = mesh.positions[v] - box_center;
    const Eigen::Vector3d e(d.dot(fr.right), d.dot(fr.up), d.dot(fr.back));
    elo = elo.cwiseMin(e), ehi = ehi.cwiseMax(e);
  }
  const Eigen::Vector3d mid = 0.5 * (elo + ehi);
  view.center = box_center + mid.x() * fr.right + mid.y() * fr.up + mid.z() * fr.back;
  constexpr double kMargin = 1.04;
  view.half_extent = kMargin * 0.5 * Eigen::Vector2d(ehi.x() - elo.x(), ehi.y() - elo.y());
  double radius = 0;
  for (std::size_t v = 0; v < mesh.num_vertices(); ++v)
    if (used[v]) radius = std::max(radius, (mesh.positions[v] - view.center).norm());
  view.radius = radius > 0 ? radius : 1.0;
  if (perspective) {
    // What the frame must hold at the centre's depth: each point's extent
    // scaled by how much nearer (or farther) than the centre it is.
    view.perspective = true;
    Eigen::Vector2d extent = Eigen::Vector2d::Zero();
    for (std::size_t v = 0; v < mesh.num_vertices(); ++v) {
      if (!used[v]) continue;
      const Eigen::Vector3d d = (mesh.positions[v] - view.center) / view.radius;
      const double depth = kEyeDistance - d.dot(fr.back);  // >= kEyeDistance - 1 > 0
      extent = extent.cwiseMax(Eigen::Vector2d(std::abs(d.dot(fr.right)), std::abs(d.dot(fr.up))) *
                               (kEyeDistance / depth));
    }
    view.half_extent = kMargin * view.radius * extent;
  }
  return view;
}

// The OSMesa context and the colour buffer it draws into.
struct Renderer::Context {
  OSMesaContext context = nullptr;
  std::vector<std::uint8_t> pixels;  ///< RGBA, bottom row first (OSMesa's default)
  ~Context() {
    if (context) OSMesaDestroyContext(context);
  }
  void make_current(int width, int height) {
    if (OSMesaGetCurrentContext() == context) return;
    if (!OSMesaMakeCurrent(context, pixels.data(), GL_UNSIGNED_BYTE, width, height))
      throw InputError("cannot bind a " + std::to_string(width) + "x" + std::to_string(height) +
                       " offscreen OpenGL buffer (OSMesa)");
  }
};

Renderer::Renderer(int width, int height, int supersample) : width_(width), height_(height) {
  if (width < 1 || height < 1 || width > kMaxImageSide || height > kMaxImageSide)
    throw InputError("image size " + std::to_string(width) + "x" + std::to_string(height) +
                     " is out of range (1 to " + std::to_string(kMaxImageSide) + " per side)");
  supersample_ = std::clamp(std::min(supersample, kMaxBufferSide / std::max(width, height)), 1, 8);
  // Mesa 22's OSMesa crashes instead of failing when GALLIUM_DRIVER names a
  // driver it cannot use offscreen.
  if (const char* driver = std::getenv("GALLIUM_DRIVER");
      driver && *driver && std::strcmp(driver, "llvmpipe") != 0 && std::strcmp(driver, "softpipe") != 0)
    throw InputError(std::string("cannot create an offscreen OpenGL context: GALLIUM_DRIVER=") +
                     driver + " (OSMesa draws with llvmpipe or softpipe)");
  context_ = std::make_unique<Context>();
  context_->pixels.resize(std::size_t(width) * supersample_ * height * supersample_ * 4);
  context_->context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  if (!context_->context) throw InputError("cannot create an offscreen OpenGL context (OSMesa)");
  context_->make_current(width * supersample_, height * supersample_);
}

Renderer::~Renderer() = default;

Image Renderer::render(const Mesh& mesh, const std::vector<Rgb>& face_colors, const View& view,
                       const RenderStyle& style) {
  if (!face_colors.empty() && face_colors.size() != mesh.num_faces())
    throw InputError(std::to_string(face_colors.size()) + " face colours for a mesh of " +
                     std::to_string(mesh.num_faces()) + " triangles");
  if (!view.center.allFinite() || !std::isfinite(view.radius) || !view.direction.allFinite() ||
      !(view.direction.squaredNorm() > 0))
    throw InputError("invalid view (non-finite centre, radius or direction)");
  check_indices(mesh);
  const int s = supersample_, big_width = width_ * s, big_height = height_ * s;

  const Geometry geometry = build_geometry(mesh, face_colors, view, style.face_color);
  context_->make_current(big_width, big_height);
  // Every state draw() relies on is set here or there: the context is reused.
  glViewport(0, 0, big_width, big_height);
  glClearColor(style.background[0] / 255.0f, style.background[1] / 255.0f,
               style.background[2] / 255.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  set_camera(view, double(width_) / height_);
  set_lights();
  draw(geometry, style, s);
  return downsample(context_->pixels, width_, height_, s);
}

Image render(const Mesh& mesh, const std::vector<Rgb>& face_colors, const View& view, int width,
             int height, const RenderStyle& style) {
  return Renderer(width, height).render(mesh, face_colors, view, style);
}

void render_png(const std::string& path, const Mesh& mesh, const std::vector<Rgb>& face_colors,
                const View& view, int width, int height, const RenderStyle& style) {
  write_file_atomically(path, encode_png(render(mesh, face_colors, view, width, height, style)));
}

}  // namespace hvsa::cli

#if defined(__SANITIZE_ADDRESS__)
// OSMesa keeps a few hundred bytes of framebuffer bookkeeping until exit,
// out of reach of the caller; without this LeakSanitizer fails every run
// that draws. Quietly: "Suppressions used" would break the one-line stderr.
extern "C" const char* __lsan_default_suppressions() { return "leak:libOSMesa.so\n"; }
extern "C" const char* __lsan_default_options() { return "print_suppressions=0"; }
#endif

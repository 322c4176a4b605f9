// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The contact sheet: legacy fixed-function OpenGL (flat shading, two-sided lighting) on Mesa's OSMesa, which
// renders into memory without any display; PNG written by stb_image_write, labels drawn by stb_easy_font.

#include "contact_sheet.h"

#include <CGAL/number_type_config.h>

#include <GL/osmesa.h>
#include <GL/gl.h>

#define STB_IMAGE_WRITE_STATIC
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb/stb_image_write.h>
#include <stb/stb_easy_font.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>

namespace isometric_morph_preview {

namespace {

namespace fs = std::filesystem;
typedef std::array<double, 3> Vec;

// Each panel is rendered at this multiple of its size and box-filtered down: cheap anti-aliasing, as OSMesa
// has no multisampling.
constexpr int supersampling = 2;

Vec sub(const Vec& a, const Vec& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double dot(const Vec& a, const Vec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec cross(const Vec& a, const Vec& b)
{
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

Vec add(const Vec& a, const Vec& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
Vec scaled(double s, const Vec& a) { return {s * a[0], s * a[1], s * a[2]}; }

// The camera's basis: screen right, screen up, and toward the camera; a right-handed frame, so triangles
// counterclockwise seen from outside stay counterclockwise on screen. A 3/4 view: 30 degrees around the up axis
// from the model's front, 30 degrees above. The front is +z for a y-up (or x-up) model, the glTF convention,
// and -y for a z-up one (the view before --up existed, unchanged bit for bit: its terms in 0 and 1 are exact).
struct Camera
{
  Vec right, up, back;
  explicit Camera(Up_axis up_axis)
  {
    const double sign = up_axis.negative ? -1 : 1;
    Vec world_up = {0, 0, 0}, front = {0, 0, 1};
    world_up[std::size_t(up_axis.axis)] = sign;
    if(up_axis.axis == 2) front = {0, -sign, 0};
    const Vec side = cross(world_up, front);  // +x for the z-up and y-up views
    const double azimuth = CGAL_PI / 6, elevation = CGAL_PI / 6;
    back = add(scaled(std::cos(elevation), add(scaled(std::cos(azimuth), front), scaled(std::sin(azimuth), side))),
               scaled(std::sin(elevation), world_up));
    right = add(scaled(std::cos(azimuth), side), scaled(-std::sin(azimuth), front));
    up = cross(back, right);
  }
  Vec view(const Vec& p) const { return {dot(p, right), dot(p, up), dot(p, back)}; }
};

// Owns the OSMesa context.
struct Context
{
  OSMesaContext context;
  Context() : context(OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr))
  {
    if(!context)
      throw std::runtime_error("cannot create an OSMesa (software OpenGL) context for the preview");
  }
  ~Context() { OSMesaDestroyContext(context); }
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;
};

void check_arguments(const std::vector<std::vector<Vec> >& frames,
                     const std::vector<std::array<std::uint32_t, 3> >& triangles, const std::vector<double>& times,
                     int panel_width, int panel_height)
{
  if(frames.empty())
    throw std::runtime_error("the preview needs at least one frame");
  if(times.size() != frames.size())
    throw std::runtime_error("the preview has " + std::to_string(frames.size()) + " frames but " +
                             std::to_string(times.size()) + " times");
  if(panel_width < 32 || panel_width > 4096 || panel_height < 2 * label_height || panel_height > 4096)
    throw std::runtime_error("preview panels must be 32 to 4096 pixels wide and " + std::to_string(2 * label_height) +
                             " to 4096 pixels high");
  const std::size_t n = frames.front().size();
  for(const auto& frame : frames) {
    if(frame.size() != n)
      throw std::runtime_error("the preview's frames have different numbers of vertices");
    for(const Vec& p : frame)
      if(!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
        throw std::runtime_error("a preview frame has a coordinate that is not a finite number");
  }
  for(const auto& triangle : triangles)
    for(std::uint32_t v : triangle)
      if(v >= n)
        throw std::runtime_error("a preview triangle names vertex " + std::to_string(v) + " of " + std::to_string(n));
}

// Draws one panel into the current context's buffer (width x height, y up): the mesh above the label band.
void draw_panel(const std::vector<Vec>& view_points, const std::vector<std::array<std::uint32_t, 3> >& triangles,
                const std::array<double, 6>& box, double t, int width, int height)
{
  const int band = label_height * supersampling, mesh_height = height - band;
  glClearColor(1, 1, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

  // Orthographic projection of the box of every frame, centered, 6% margin, same scale along x and y.
  glViewport(0, band, width, mesh_height);
  const double dx = std::max(box[3] - box[0], 1e-12), dy = std::max(box[4] - box[1], 1e-12);
  const double scale = 0.88 * std::min(width / dx, mesh_height / dy);  // pixels per unit
  const double cx = (box[0] + box[3]) / 2, cy = (box[1] + box[4]) / 2;
  const double hx = width / (2 * scale), hy = mesh_height / (2 * scale);
  const double depth_pad = 0.01 * std::max({dx, dy, box[5] - box[2]}) + 1e-12;
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  // The eye looks down -z: the nearest points have the largest view z.
  glOrtho(cx - hx, cx + hx, cy - hy, cy + hy, -(box[5] + depth_pad), -(box[2] - depth_pad));
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();

  // A key light from the upper left and a weaker fill light from the right, both in eye coordinates; two-sided
  // lighting with a blue front and an orange back, so folds and turned-over parts read at a glance.
  const GLfloat key[] = {-0.4f, 0.6f, 1.0f, 0.0f}, fill[] = {1.0f, -0.2f, 0.5f, 0.0f};
  const GLfloat key_color[] = {0.8f, 0.8f, 0.8f, 1}, fill_color[] = {0.3f, 0.3f, 0.3f, 1};
  const GLfloat ambient[] = {0.25f, 0.25f, 0.25f, 1}, black[] = {0, 0, 0, 1};
  const GLfloat front[] = {0.45f, 0.62f, 0.9f, 1}, back[] = {0.95f, 0.6f, 0.35f, 1};
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_LIGHT1);
  glLightfv(GL_LIGHT0, GL_POSITION, key);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, key_color);
  glLightfv(GL_LIGHT0, GL_SPECULAR, black);
  glLightfv(GL_LIGHT1, GL_POSITION, fill);
  glLightfv(GL_LIGHT1, GL_DIFFUSE, fill_color);
  glLightfv(GL_LIGHT1, GL_SPECULAR, black);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
  glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, front);
  glMaterialfv(GL_BACK, GL_AMBIENT_AND_DIFFUSE, back);
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, black);
  glShadeModel(GL_FLAT);
  glEnable(GL_DEPTH_TEST);
  glBegin(GL_TRIANGLES);
  for(const auto& f : triangles) {
    const Vec &a = view_points[f[0]], &b = view_points[f[1]], &c = view_points[f[2]];
    Vec n = cross(sub(b, a), sub(c, a));
    const double length = std::sqrt(dot(n, n));
    if(length > 0)
      glNormal3d(n[0] / length, n[1] / length, n[2] / length);
    else
      glNormal3d(0, 0, 1);  // a degenerate face covers no pixel anyway
    glVertex3d(a[0], a[1], a[2]);
    glVertex3d(b[0], b[1], b[2]);
    glVertex3d(c[0], c[1], c[2]);
  }
  glEnd();
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_LIGHTING);

  // The label, centered in the band, in pixel coordinates with y down as stb_easy_font draws.
  char text[64];
  std::snprintf(text, sizeof text, "t = %.4g", t);
  char quads[64 * 270];  // stb_easy_font needs about 270 bytes per character
  const int quad_count = stb_easy_font_print(0, 0, text, nullptr, quads, sizeof quads);
  const float text_scale = 2.0f * supersampling;
  glViewport(0, 0, width, band);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, width, band, 0, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef((width - text_scale * stb_easy_font_width(text)) / 2,
               (band - text_scale * stb_easy_font_height(text)) / 2, 0);
  glScalef(text_scale, text_scale, 1);
  glColor3f(0.2f, 0.2f, 0.2f);
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(2, GL_FLOAT, 16, quads);
  glDrawArrays(GL_QUADS, 0, quad_count * 4);
  glDisableClientState(GL_VERTEX_ARRAY);
  glFinish();
  if(const GLenum error = glGetError())
    throw std::runtime_error("OpenGL error " + std::to_string(error) + " while rendering the preview");
}

} // namespace

Layout contact_sheet_layout(std::size_t panels)
{
  Layout layout;
  if(panels == 0) return layout;
  layout.rows = int((panels + 3) / 4);
  layout.columns = int((panels + layout.rows - 1) / layout.rows);
  return layout;
}

std::vector<std::size_t> evenly_spaced_frames(std::size_t count, std::size_t wanted)
{
  std::vector<std::size_t> indices;
  wanted = std::min(wanted, count);
  if(wanted == 1) indices.push_back(0);
  for(std::size_t i = 0; wanted > 1 && i < wanted; ++i)  // rounded to the nearest frame
    indices.push_back((i * (count - 1) * 2 + (wanted - 1)) / (2 * (wanted - 1)));
  return indices;
}

std::string render_contact_sheet(const std::vector<std::vector<Vec> >& frames,
                                 const std::vector<std::array<std::uint32_t, 3> >& triangles,
                                 const std::vector<double>& times, Up_axis up, int panel_width, int panel_height)
{
  check_arguments(frames, triangles, times, panel_width, panel_height);

  // Every frame in camera coordinates, and the box around all of them: one camera for the whole sheet.
  const Camera camera(up);
  std::vector<std::vector<Vec> > views(frames.size());
  const double inf = std::numeric_limits<double>::infinity();
  std::array<double, 6> box = {inf, inf, inf, -inf, -inf, -inf};
  for(std::size_t k = 0; k < frames.size(); ++k)
    for(const Vec& p : frames[k]) {
      views[k].push_back(camera.view(p));
      for(int i = 0; i < 3; ++i) {
        box[i] = std::min(box[i], views[k].back()[i]);
        box[3 + i] = std::max(box[3 + i], views[k].back()[i]);
      }
    }
  if(frames.front().empty()) box = {0, 0, 0, 1, 1, 1};

  const Layout layout = contact_sheet_layout(frames.size());
  const int sheet_width = layout.columns * panel_width, sheet_height = layout.rows * panel_height;
  std::vector<unsigned char> sheet(std::size_t(sheet_width) * sheet_height * 3, 255);
  {
    const int width = panel_width * supersampling, height = panel_height * supersampling;
    std::vector<unsigned char> buffer(std::size_t(width) * height * 4);
    const Context context;
    if(!OSMesaMakeCurrent(context.context, buffer.data(), GL_UNSIGNED_BYTE, width, height))
      throw std::runtime_error("cannot render the preview: OSMesa refused a " + std::to_string(width) + " x " +
                               std::to_string(height) + " buffer");
    for(std::size_t k = 0; k < frames.size(); ++k) {
      draw_panel(views[k], triangles, box, times[k], width, height);
      // Box-filter down into the sheet, turning the buffer's bottom-up rows top-down.
      const int x0 = int(k % layout.columns) * panel_width, y0 = int(k / layout.columns) * panel_height;
      for(int y = 0; y < panel_height; ++y)
        for(int x = 0; x < panel_width; ++x)
          for(int c = 0; c < 3; ++c) {
            int sum = 0;
            for(int sy = 0; sy < supersampling; ++sy)
              for(int sx = 0; sx < supersampling; ++sx) {
                const int row = height - 1 - (y * supersampling + sy), column = x * supersampling + sx;
                sum += buffer[(std::size_t(row) * width + column) * 4 + c];
              }
            const int samples = supersampling * supersampling;
            sheet[(std::size_t(y0 + y) * sheet_width + x0 + x) * 3 + c] =
              static_cast<unsigned char>((sum + samples / 2) / samples);
          }
    }
  }

  std::string png;
  const auto append = [](void* context, void* data, int size) {
    static_cast<std::string*>(context)->append(static_cast<const char*>(data), std::size_t(size));
  };
  if(!stbi_write_png_to_func(append, &png, sheet_width, sheet_height, 3, sheet.data(), sheet_width * 3))
    throw std::runtime_error("cannot encode the preview image");
  return png;
}

void write_contact_sheet(const std::string& png_path, const std::vector<std::vector<Vec> >& frames,
                         const std::vector<std::array<std::uint32_t, 3> >& triangles, const std::vector<double>& times,
                         Up_axis up, int panel_width, int panel_height)
{
  const std::string png = render_contact_sheet(frames, triangles, times, up, panel_width, panel_height);
  // Written under a temporary name in the same folder and renamed when complete: never a partial image, and a
  // failed write (a full disk) is noticed, which stbi_write_png would not.
  const fs::path path(png_path);
  const fs::path temporary = path.parent_path() / ("." + path.filename().string() + ".partial");
  std::error_code error;
  {
    std::ofstream out(temporary, std::ios::binary);
    if(!out || !out.write(png.data(), std::streamsize(png.size())) || !out.flush()) {
      const std::string reason = std::strerror(errno);  // what the file stream met
      out.close();
      fs::remove(temporary, error);
      throw std::runtime_error("cannot write the preview image '" + png_path + "': " + reason);
    }
  }
  fs::rename(temporary, path, error);
  if(error) {
    std::error_code ignored;
    fs::remove(temporary, ignored);
    throw std::runtime_error("cannot write the preview image '" + png_path + "': " + error.message());
  }
}

} // namespace isometric_morph_preview

// Draws the figures of the user manual from real morphs computed by the package, as SVG files:
//   strip_overlay.svg  the frames of the strip morph seen from above, overlaid (the paper's Figure 2)
//   strip_frames.svg   the frames side by side in an oblique view, flat shaded (the paper's Figure 3)
//   strip_sheet.png    the contact sheet of the tool's --preview for the strip morph (OpenGL, OSMesa)
//   plate_sheet.png    the same for a folded plate, a general mesh morphed by the default (refined) method
//   components_turn.svg a body with two small parts turned rigidly by 120 degrees, seen from above: each part
//                       turned about its own pivot (the rule the package had before) beside the screw placement
// usage: make_figures OUTPUT_DIR

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Isometric_morphing.h>

#include "contact_sheet.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;
namespace IM = CGAL::Isometric_morphing;

namespace {

std::string color(double t)  // blue (source) to red (target)
{
  char text[16];
  std::snprintf(text, sizeof text, "#%02x%02x%02x", int(40 + 200 * t), int(70 + 40 * (1 - t)), int(240 - 200 * t));
  return text;
}

std::vector<std::vector<Eigen::Vector3d> > morph_frames(const Mesh& mesh, const IM::Isometric_morph<Mesh>& morph,
                                                        int count)
{
  std::vector<std::vector<Eigen::Vector3d> > frames;
  std::vector<Point> points(num_vertices(mesh));
  const auto map = boost::make_iterator_property_map(points.begin(), get(boost::vertex_index, mesh));
  for(int k = 0; k < count; ++k) {
    morph.pose_at(double(k) / (count - 1), map);
    frames.emplace_back();
    for(const Point& p : points) frames.back().emplace_back(p.x(), p.y(), p.z());
  }
  return frames;
}

// Renders the morph of `pair` (default method) as the tool's --preview does, `count` frames at t = k/(count-1).
void write_sheet(const std::string& file, const IM::Pose_pair& pair, int count)
{
  Mesh mesh;
  IM::make_mesh(pair.source, pair.triangles, mesh);
  auto target = mesh.add_property_map<Mesh::Vertex_index, Point>("v:target").first;
  IM::set_pose(mesh, pair.target, target);
  const IM::Isometric_morph<Mesh> morph(mesh, mesh.points(), target);
  std::vector<std::vector<std::array<double, 3> > > frames;
  std::vector<double> times;
  for(const auto& frame : morph_frames(mesh, morph, count)) {
    frames.emplace_back();
    for(const Eigen::Vector3d& p : frame) frames.back().push_back({p.x(), p.y(), p.z()});
    times.push_back(double(times.size()) / (count - 1));
  }
  std::vector<std::array<std::uint32_t, 3> > triangles;
  for(const auto& f : pair.triangles) triangles.push_back({std::uint32_t(f[0]), std::uint32_t(f[1]), std::uint32_t(f[2])});
  isometric_morph_preview::write_contact_sheet(file, frames, triangles, times,
                                               isometric_morph_preview::Up_axis{2, false});  // generated: z up
}

// A body with two small parts turned rigidly by 120 degrees about z, seen from above, frames at t = k/4 overlaid:
// left, each component turned about its own pivot (its first vertex moving on a straight line: the placement
// the package had before, computed here), right, the morph's placement by the screw of the whole motion.
void write_components_turn(const std::string& file)
{
  IM::Pose_pair pair = IM::body_with_two_parts(0.4, 0.4);
  const Eigen::AngleAxisd turn(120 * M_PI / 180, Eigen::Vector3d::UnitZ());
  const Eigen::Vector3d shift(6, 1, 0);
  for(auto& p : pair.target) {
    const Eigen::Vector3d q = turn * Eigen::Vector3d(p[0], p[1], p[2]) + shift;
    p = {q.x(), q.y(), q.z()};
  }
  Mesh mesh;
  IM::make_mesh(pair.source, pair.triangles, mesh);
  auto target = mesh.add_property_map<Mesh::Vertex_index, Point>("v:target").first;
  IM::set_pose(mesh, pair.target, target);
  const int count = 5;
  const IM::Isometric_morph<Mesh> morph(mesh, mesh.points(), target);
  const std::vector<std::vector<Eigen::Vector3d> > screw = morph_frames(mesh, morph, count);
  std::vector<std::vector<Eigen::Vector3d> > pivoted(count);
  const std::size_t pivots[3] = {0, 15, 19};  // the first vertex of each component
  for(int k = 0; k < count; ++k) {
    const double t = double(k) / (count - 1);
    const Eigen::AngleAxisd partial(t * turn.angle(), turn.axis());
    for(std::size_t i = 0; i < pair.source.size(); ++i) {
      const std::size_t pivot = pivots[i < 15 ? 0 : i < 19 ? 1 : 2];
      const Eigen::Vector3d p(pair.source[i][0], pair.source[i][1], pair.source[i][2]);
      const Eigen::Vector3d o(pair.source[pivot][0], pair.source[pivot][1], pair.source[pivot][2]);
      pivoted[k].push_back(partial * (p - o) + o + t * (turn * o + shift - o));
    }
  }
  const double scale = 40, width = 480, height = 420;
  std::ofstream svg(file);
  svg << "<svg xmlns='http://www.w3.org/2000/svg' width='" << 2 * width << "' height='" << height << "'>\n";
  for(int panel = 0; panel < 2; ++panel) {
    const auto& frames = panel == 0 ? pivoted : screw;
    const double ox = panel * width + 170, oy = 150;
    for(int k = 0; k < count; ++k)
      for(const auto& f : pair.triangles) {
        svg << "<polygon fill='none' stroke-width='1' stroke='" << color(double(k) / (count - 1)) << "' points='";
        for(std::size_t c : f) svg << ox + scale * frames[k][c].x() << "," << oy + scale * frames[k][c].y() << " ";
        svg << "'/>\n";
      }
    svg << "<text x='" << panel * width + 20 << "' y='" << height - 16 << "' font-family='sans-serif' font-size='15'>"
        << (panel == 0 ? "(a) each part about its own pivot: the parts leave the body"
                       : "(b) screw of the whole motion: the mesh turns as one")
        << "</text>\n";
  }
  svg << "</svg>\n";
}

} // namespace

int main(int argc, char** argv)
{
  if(argc != 2) {
    std::cerr << "usage: make_figures OUTPUT_DIR\n";
    return 2;
  }
  const std::string folder = argv[1];
  const std::size_t segments = 60;
  const IM::Pose_pair strip = IM::sine_strip(segments, 0.5);
  Mesh mesh;
  IM::make_mesh(strip.source, strip.triangles, mesh);
  auto target = mesh.add_property_map<Mesh::Vertex_index, Point>("v:target").first;
  IM::set_pose(mesh, strip.target, target);
  const IM::Isometric_morph<Mesh> morph(mesh, mesh.points(), target);
  const int count = 9;
  const auto frames = morph_frames(mesh, morph, count);

  // Top view of the lower boundary chain (vertices 0 .. segments) of every frame.
  {
    std::ofstream svg(folder + "/strip_overlay.svg");
    const double scale = 60, width = 7.9 * scale + 40, height = 2.6 * scale + 40;  // the straight strip is 7.64 long
    svg << "<svg xmlns='http://www.w3.org/2000/svg' width='" << width << "' height='" << height << "'>\n"
        << "<rect width='100%' height='100%' fill='white'/>\n";
    for(int k = 0; k < count; ++k) {
      svg << "<polyline fill='none' stroke-width='2' stroke='" << color(double(k) / (count - 1)) << "' points='";
      for(std::size_t i = 0; i <= segments; ++i)
        svg << 20 + scale * frames[k][i].x() << "," << height / 2 - scale * frames[k][i].y() << " ";
      svg << "'/>\n";
    }
    svg << "</svg>\n";
  }

  // Oblique views of the frames in a row, triangles drawn back to front, shaded by their normal.
  {
    const Eigen::Matrix3d view = (Eigen::AngleAxisd(-1.0, Eigen::Vector3d::UnitX()) *
                                  Eigen::AngleAxisd(0.35, Eigen::Vector3d::UnitY())).toRotationMatrix();
    const Eigen::Vector3d light = Eigen::Vector3d(0.3, 0.5, 1).normalized();
    const double scale = 28, cell_width = 7.9 * scale + 30, cell_height = 150;
    const int columns = 3;
    std::ofstream svg(folder + "/strip_frames.svg");
    svg << "<svg xmlns='http://www.w3.org/2000/svg' width='" << columns * cell_width << "' height='"
        << (count + columns - 1) / columns * cell_height << "' font-family='sans-serif' font-size='13'>\n"
        << "<rect width='100%' height='100%' fill='white'/>\n";
    for(int k = 0; k < count; ++k) {
      const double ox = (k % columns) * cell_width + 15, oy = (k / columns) * cell_height + cell_height / 2;
      struct Triangle { double depth; Eigen::Vector3d a, b, c; double shade; };
      std::vector<Triangle> triangles;
      for(const auto& f : strip.triangles) {
        const Eigen::Vector3d a = view * frames[k][f[0]], b = view * frames[k][f[1]], c = view * frames[k][f[2]];
        const Eigen::Vector3d n = (b - a).cross(c - a).normalized();
        triangles.push_back({(a.z() + b.z() + c.z()) / 3, a, b, c, 0.25 + 0.75 * std::abs(n.dot(light))});
      }
      std::sort(triangles.begin(), triangles.end(),
                [](const Triangle& x, const Triangle& y) { return x.depth < y.depth; });
      for(const Triangle& tri : triangles) {
        const int gray = int(255 * tri.shade);
        char fill[16];
        std::snprintf(fill, sizeof fill, "#%02x%02x%02x", gray * 3 / 4, gray * 5 / 6, gray);
        svg << "<polygon fill='" << fill << "' stroke='" << fill << "' stroke-width='0.5' points='";
        for(const Eigen::Vector3d* p : {&tri.a, &tri.b, &tri.c})
          svg << ox + scale * p->x() << "," << oy - scale * p->y() << " ";
        svg << "'/>\n";
      }
      svg << "<text x='" << ox << "' y='" << oy + cell_height / 2 - 12 << "'>(" << char('a' + k) << ") t = "
          << double(k) / (count - 1) << "</text>\n";
    }
    svg << "</svg>\n";
  }
  try {
    write_sheet(folder + "/strip_sheet.png", strip, 8);
    write_sheet(folder + "/plate_sheet.png", IM::folded_plate(12, 6, {4, 8}, {0.8, -1.2}, {-0.5, 2.0}), 6);
    write_components_turn(folder + "/components_turn.svg");
  } catch(const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  std::cout << "wrote " << folder << "/strip_overlay.svg, strip_frames.svg, strip_sheet.png, plate_sheet.png and "
            << "components_turn.svg\n";
  return 0;
}

// Shared by the tests of polygon faces: pose pairs of quad and n-gon meshes, the same meshes
// triangulated independently, and writers of the files the tool reads.
#ifndef CGAL_ISOMETRIC_MORPHING_TEST_POLYGON_MESH_PAIRS_H
#define CGAL_ISOMETRIC_MORPHING_TEST_POLYGON_MESH_PAIRS_H

#include "test_support.h"

#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace test {

typedef std::vector<std::vector<std::size_t> > Polygons;

// Two poses of one polygon soup: faces of any degree, counterclockwise seen from outside.
struct Polygon_pose_pair
{
  Points source, target;
  Polygons faces;
};

// A strip of `m` unit squares, vertex i at the bottom and m + 1 + i at the top of rung i, bent at every rung
// by the turning angles `bend(j)` of source and target: every square stays a planar unit square, so the pair
// is isometric (edges and diagonals keep their lengths) and a path of isometric poses joins them.
inline Polygon_pose_pair bent_quad_strip(std::size_t m)
{
  Polygon_pose_pair pair;
  auto pose = [&](double amplitude, double frequency, Points& points) {
    std::vector<std::array<double, 2> > rungs{{0.0, 0.0}};
    double heading = 0;
    for(std::size_t j = 0; j < m; ++j) {
      heading += amplitude * std::sin(frequency * double(j) + 0.4);
      rungs.push_back({rungs.back()[0] + std::cos(heading), rungs.back()[1] + std::sin(heading)});
    }
    points.clear();
    for(double y : {0.0, 1.0})
      for(const auto& r : rungs) points.push_back({r[0], y, r[1]});
  };
  pose(0.3, 1.0, pair.source);
  pose(0.9, 0.7, pair.target);
  for(std::size_t i = 0; i < m; ++i) pair.faces.push_back({i, i + 1, m + 2 + i, m + 1 + i});
  return pair;
}

// A closed box of quads, each side of the cube [0, 1]^3 cut into k x k squares; the target is the source turned
// and stretched (an affine map: the quads stay planar and convex, the lengths change).
inline Polygon_pose_pair closed_quad_box(std::size_t k)
{
  Polygon_pose_pair pair;
  std::map<std::array<long, 3>, std::size_t> index;  // grid point (in units of 1/k) -> vertex
  auto vertex = [&](std::array<long, 3> g) {
    const auto found = index.emplace(g, pair.source.size());
    if(found.second) pair.source.push_back({double(g[0]) / double(k), double(g[1]) / double(k), double(g[2]) / double(k)});
    return found.first->second;
  };
  const long n = long(k);
  for(int axis = 0; axis < 3; ++axis)
    for(long side : {0L, n}) {
      const int u = (axis + 1) % 3, w = (axis + 2) % 3;
      for(long a = 0; a < n; ++a)
        for(long b = 0; b < n; ++b) {
          std::vector<std::size_t> quad;
          for(const auto& c : {std::array<long, 2>{a, b}, {a + 1, b}, {a + 1, b + 1}, {a, b + 1}}) {
            std::array<long, 3> g{};
            g[axis] = side;
            g[u] = c[0];
            g[w] = c[1];
            quad.push_back(vertex(g));
          }
          if(side == 0) std::reverse(quad.begin(), quad.end());  // outward: +axis side counterclockwise
          pair.faces.push_back(quad);
        }
    }
  for(const auto& p : pair.source) {
    const double x = 1.3 * p[0], y = p[1], z = 0.8 * p[2] + 0.2 * p[0];
    pair.target.push_back({0.6 * x - 0.8 * y, 0.8 * x + 0.6 * y, z + 2});
  }
  return pair;
}

// A disk of mixed faces: a hexagon (vertices 0..5, radius 1), a ring of six pentagons out to 12 vertices at
// radius 2 (6..17), a ring of twelve quads out to radius 3 (18..29) and two triangles cut from one quad's place
// (the quad of ring index 11 is split); the target bends it into a dome with a twist (faces slightly
// non-planar, still convex seen along their normals).
inline Polygon_pose_pair mixed_polygon_disk()
{
  Polygon_pose_pair pair;
  auto at = [](double radius, double degrees) {
    const double a = degrees * CGAL_PI / 180;
    return std::array<double, 3>{radius * std::cos(a), radius * std::sin(a), 0.0};
  };
  for(int i = 0; i < 6; ++i) pair.source.push_back(at(1, 60.0 * i));
  for(int j = 0; j < 12; ++j) pair.source.push_back(at(2, 30.0 * j));
  for(int j = 0; j < 12; ++j) pair.source.push_back(at(3, 30.0 * j + 10));
  pair.faces.push_back({0, 1, 2, 3, 4, 5});
  for(std::size_t i = 0; i < 6; ++i)
    pair.faces.push_back({i, 6 + 2 * i, 6 + 2 * i + 1, 6 + (2 * i + 2) % 12, (i + 1) % 6});
  for(std::size_t j = 0; j < 12; ++j) {
    const std::size_t o = 6 + j, o_next = 6 + (j + 1) % 12, p = 18 + j, p_next = 18 + (j + 1) % 12;
    if(j < 11) {
      pair.faces.push_back({o, p, p_next, o_next});
    } else {
      pair.faces.push_back({o, p, p_next});
      pair.faces.push_back({o, p_next, o_next});
    }
  }
  for(const auto& s : pair.source) {
    const double r = std::hypot(s[0], s[1]), twist = 0.15 * r, c = std::cos(twist), d = std::sin(twist);
    pair.target.push_back({c * s[0] - d * s[1], d * s[0] + c * s[1], 0.25 * r * r});
  }
  return pair;
}

inline Surface_mesh polygon_mesh(const Points& points, const Polygons& faces)
{
  std::vector<Point> corners;
  for(const auto& p : points) corners.emplace_back(p[0], p[1], p[2]);
  Surface_mesh mesh;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(corners, faces, mesh);
  return mesh;
}

// The polygon mesh of `pair` (source pose) with the target in "v:target".
struct Polygon_pose_mesh
{
  Surface_mesh mesh;
  Surface_mesh::Property_map<Vertex, Point> target;
  explicit Polygon_pose_mesh(const Polygon_pose_pair& pair) : mesh(polygon_mesh(pair.source, pair.faces))
  {
    target = mesh.add_property_map<Vertex, Point>("v:target").first;
    IM::set_pose(mesh, pair.target, target);
  }
};

// The triangles of `faces` as the manual's rule makes them for faces convex in both poses (the fan from each
// face's first corner), computed here on the soup: the first triangle of every face at the face's index, then
// the others, face after face.
inline Polygons fans_from_first_corners(const Polygons& faces)
{
  Polygons first, others;
  for(const auto& face : faces)
    for(std::size_t i = 1; i + 1 < face.size(); ++i)
      (i == 1 ? first : others).push_back({face[0], face[i], face[i + 1]});
  first.insert(first.end(), others.begin(), others.end());
  return first;
}

// The text of an OFF, OBJ or ASCII PLY file of `points` and `faces`, with 17 significant digits.
inline std::string polygon_file(const std::string& format, const Points& points, const Polygons& faces)
{
  std::ostringstream out;
  out.precision(17);
  if(format == "off") out << "OFF\n" << points.size() << " " << faces.size() << " 0\n";
  if(format == "ply")
    out << "ply\nformat ascii 1.0\nelement vertex " << points.size()
        << "\nproperty double x\nproperty double y\nproperty double z\nelement face " << faces.size()
        << "\nproperty list uchar int vertex_indices\nend_header\n";
  for(const auto& p : points) out << (format == "obj" ? "v " : "") << p[0] << " " << p[1] << " " << p[2] << "\n";
  for(const auto& face : faces) {
    out << (format == "obj" ? "f" : std::to_string(face.size()));
    for(std::size_t v : face) out << " " << v + (format == "obj" ? 1 : 0);
    out << "\n";
  }
  return out.str();
}

} // namespace test

#endif

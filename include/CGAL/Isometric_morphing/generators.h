// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): Isometric_morphing team

#ifndef CGAL_ISOMETRIC_MORPHING_GENERATORS_H
#define CGAL_ISOMETRIC_MORPHING_GENERATORS_H

#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/number_type_config.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <random>
#include <utility>
#include <vector>

namespace CGAL {
namespace Isometric_morphing {

/*!
\ingroup PkgIsometricMorphingGenerators

Two poses of one triangle soup: `source[i]` and `target[i]` are the positions of vertex `i`, and every
triangle lists three vertex indices, counterclockwise seen from outside. Made by the generators below, which
give the package, its tests, examples and benchmarks data of their own.
*/
struct Pose_pair
{
  /// vertex positions of the source pose.
  std::vector<std::array<double, 3> > source;
  /// vertex positions of the target pose.
  std::vector<std::array<double, 3> > target;
  /// the triangles, as vertex indices.
  std::vector<std::array<std::size_t, 3> > triangles;
};

/*!
\ingroup PkgIsometricMorphingGenerators

returns the strip of the paper's Figures 2 and 3: the curve \f$ y = \sin x \f$, \f$ x \in [0, \mathrm{length}] \f$,
sampled at `segments + 1` points and thickened along \f$ z \f$ by `thickness`, each quad cut into two
triangles; the target is the same strip on \f$ y = -\sin x \f$. The two poses are isometric and form a
triangulated 3D polygon with \f$ 2(\mathrm{segments}+1) \f$ vertices. Vertex \f$ i \le \f$ `segments` is
\f$ (x_i, \pm\sin x_i, 0) \f$, vertex `segments + 1 + i` is \f$ (x_i, \pm\sin x_i, \mathrm{thickness}) \f$.
*/
inline Pose_pair sine_strip(std::size_t segments, double thickness = 0.5, double length = 2 * CGAL_PI)
{
  Pose_pair pair;
  const std::size_t k = segments;
  for(double sign : {1.0, -1.0}) {
    auto& pose = sign > 0 ? pair.source : pair.target;
    for(double z : {0.0, thickness})
      for(std::size_t i = 0; i <= k; ++i) {
        const double x = length * double(i) / double(k);
        pose.push_back({x, sign * std::sin(x), z});
      }
  }
  for(std::size_t i = 0; i < k; ++i) {
    const std::size_t b0 = i, b1 = i + 1, t0 = k + 1 + i, t1 = k + 2 + i;
    pair.triangles.push_back({b0, b1, t1});
    pair.triangles.push_back({b0, t1, t0});
  }
  return pair;
}

/*!
\ingroup PkgIsometricMorphingGenerators

returns two isometric poses of a random triangulated polygon with `n` vertices (\f$ n \ge 3 \f$): a convex
polygon inscribed in the unit circle, triangulated by random diagonals, then bent twice independently by
turning the faces on one side of each diagonal about it by a random angle in \f$ (-2.5, 2.5) \f$ radians.
Such a turn moves one side rigidly and leaves both ends of the diagonal in place, so every edge keeps its
length exactly (up to rounding). The same `seed` gives the same pair.
*/
inline Pose_pair random_bent_polygon(std::size_t n, unsigned seed)
{
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  typedef Eigen::Vector3d Vector3;

  Pose_pair pair;
  std::vector<double> angles(n);
  double total = 0;
  for(double& a : angles) total += (a = 0.5 + uniform(random));
  std::vector<Vector3> flat;
  double angle = 0;
  for(double a : angles) {
    flat.emplace_back(std::cos(angle), std::sin(angle), 0.0);
    angle += 2 * CGAL_PI * a / total;
  }

  // Random triangulation: split a sub-polygon (vertex indices in counterclockwise order) at a random diagonal.
  std::vector<std::pair<std::size_t, std::size_t> > diagonals;
  std::vector<std::vector<std::size_t> > pending(1);
  for(std::size_t i = 0; i < n; ++i) pending[0].push_back(i);
  while(!pending.empty()) {
    std::vector<std::size_t> polygon = std::move(pending.back());
    pending.pop_back();
    const std::size_t m = polygon.size();
    if(m == 3) {
      pair.triangles.push_back({polygon[0], polygon[1], polygon[2]});
      continue;
    }
    const std::size_t i = std::size_t(uniform(random) * m) % m;
    const std::size_t j = (i + 2 + std::size_t(uniform(random) * (m - 3)) % (m - 3)) % m;
    const std::size_t lo = std::min(i, j), hi = std::max(i, j);
    diagonals.emplace_back(std::min(polygon[lo], polygon[hi]), std::max(polygon[lo], polygon[hi]));
    pending.emplace_back(polygon.begin() + lo, polygon.begin() + hi + 1);
    std::vector<std::size_t> rest(polygon.begin() + hi, polygon.end());
    rest.insert(rest.end(), polygon.begin(), polygon.begin() + lo + 1);
    pending.push_back(std::move(rest));
  }

  // A chord (a, b), a < b, of the convex polygon separates the vertices a+1 .. b-1 from the others.
  auto bend = [&](std::vector<Vector3> pose) {
    for(const auto& d : diagonals) {
      const Vector3 origin = pose[d.first];
      const Eigen::AngleAxisd turn(5.0 * (uniform(random) - 0.5), (pose[d.second] - origin).normalized());
      for(std::size_t v = d.first + 1; v < d.second; ++v) pose[v] = origin + turn * (pose[v] - origin);
    }
    std::vector<std::array<double, 3> > result;
    for(const Vector3& p : pose) result.push_back({p.x(), p.y(), p.z()});
    return result;
  };
  pair.source = bend(flat);
  pair.target = bend(flat);
  return pair;
}

/*!
\ingroup PkgIsometricMorphingGenerators

returns two isometric poses of a flat grid plate folded along vertical grid lines: `columns` x `rows` unit
squares in the \f$ xy \f$-plane, each cut into two triangles (the diagonal alternating from square to square).
For each fold line \f$ x = \f$ `fold_columns[i]` (in increasing order), the part of the plate to its right is
turned about it by `source_angles[i]` (source pose) or `target_angles[i]` (target pose) radians. Parallel folds
are realizable at any angles, so an isometric morph that interpolates every normal exists. Vertex
`j * (columns + 1) + i` is the grid point \f$ (i, j) \f$.
*/
inline Pose_pair folded_plate(std::size_t columns, std::size_t rows, const std::vector<std::size_t>& fold_columns,
                              const std::vector<double>& source_angles, const std::vector<double>& target_angles)
{
  typedef Eigen::Vector3d Vector3;
  const std::size_t width = columns + 1;
  std::vector<Vector3> flat;
  for(std::size_t j = 0; j <= rows; ++j)
    for(std::size_t i = 0; i <= columns; ++i) flat.emplace_back(double(i), double(j), 0.0);
  Pose_pair pair;
  for(std::size_t j = 0; j < rows; ++j)
    for(std::size_t i = 0; i < columns; ++i) {
      const std::size_t a = j * width + i, b = a + 1, c = a + width + 1, d = a + width;
      if((i + j) % 2 == 0) {
        pair.triangles.push_back({a, b, c});
        pair.triangles.push_back({a, c, d});
      } else {
        pair.triangles.push_back({a, b, d});
        pair.triangles.push_back({b, c, d});
      }
    }
  auto fold = [&](const std::vector<double>& angles) {
    std::vector<Vector3> pose = flat;
    for(std::size_t k = 0; k < fold_columns.size(); ++k) {
      const std::size_t column = fold_columns[k];
      const Vector3 origin = pose[column], axis = (pose[rows * width + column] - origin).normalized();
      const Eigen::AngleAxisd turn(angles[k], axis);
      for(std::size_t v = 0; v < pose.size(); ++v)
        if(v % width > column) pose[v] = origin + turn * (pose[v] - origin);
    }
    std::vector<std::array<double, 3> > result;
    for(const Vector3& p : pose) result.push_back({p.x(), p.y(), p.z()});
    return result;
  };
  pair.source = fold(source_angles);
  pair.target = fold(target_angles);
  return pair;
}

/*!
\ingroup PkgIsometricMorphingGenerators

returns two poses of the plate of `folded_plate()` with `columns` x `rows` unit squares, rolled about axes
parallel to \f$ y \f$: in the source the strip \f$ 0 \le x \le \f$ `columns` wraps an arc of `source_angle`
radians of a circular cylinder, in the target an arc of `target_angle` radians, and the target is also stretched
along \f$ y \f$ by a factor growing linearly from 1 at \f$ x = 0 \f$ to 1 + `stretch` at \f$ x = \f$ `columns`.
With `stretch` 0 the two poses differ by bending only: the edges along the axis keep their lengths, the others
become chords, those across the axis shorter than their arcs by a relative \f$ 1 / (24 R^2) \f$ on a cylinder of
radius \f$ R \f$ (in units of the squares), the diagonals by less. With a stretch no isometric morph exists: a
large test case of any size (about 2 `columns` `rows` faces) for the general methods. Vertex `j * (columns + 1) +
i` is the grid point \f$ (i, j) \f$.
*/
inline Pose_pair rolled_plate(std::size_t columns, std::size_t rows, double source_angle, double target_angle,
                              double stretch)
{
  Pose_pair pair = folded_plate(columns, rows, {}, {}, {});
  auto roll = [&](double angle, double stretch_at_end) {
    std::vector<std::array<double, 3> > pose;
    pose.reserve(pair.source.size());
    for(const std::array<double, 3>& p : pair.source) {
      const double x = p[0], y = p[1] * (1 + stretch_at_end * x / double(columns));
      if(angle == 0) {
        pose.push_back({x, y, 0.0});
        continue;
      }
      const double radius = double(columns) / angle;  // the arc's length is the plate's width
      pose.push_back({radius * std::sin(x / radius), y, radius * (1 - std::cos(x / radius))});
    }
    return pose;
  };
  pair.target = roll(target_angle, stretch);
  pair.source = roll(source_angle, 0);
  return pair;
}

/*!
\ingroup PkgIsometricMorphingGenerators

returns two poses of a closed surface (a torus, no border) with `around` x `across` quads cut into two
triangles: the tube of radius 1 about a circle of radius 3 in the \f$ xy \f$-plane, its radius bumped by
`bumps` x `bumps` waves of height 0.15. In the target the bumps have moved by half a wave along the tube, the
circle's radius is 2.5 and the torus is bent out of its plane (\f$ z \f$ raised by 0.8 \f$ \sin \f$ of twice the
angle around): a non-isometric pair of about 2 `around` `across` faces without border. Vertex
`i * across + j` lies at the angle \f$ 2\pi i / \f$ `around` around the circle and \f$ 2\pi j / \f$ `across`
around the tube.
*/
inline Pose_pair bumpy_torus(std::size_t around, std::size_t across, std::size_t bumps = 6)
{
  Pose_pair pair;
  auto pose = [&](double circle_radius, double phase, double bend) {
    std::vector<std::array<double, 3> > points;
    points.reserve(around * across);
    for(std::size_t i = 0; i < around; ++i)
      for(std::size_t j = 0; j < across; ++j) {
        const double u = 2 * CGAL_PI * double(i) / double(around), v = 2 * CGAL_PI * double(j) / double(across);
        const double r = 1 + 0.15 * std::sin(double(bumps) * u + phase) * std::sin(double(bumps) * v);
        const double ring = circle_radius + r * std::cos(v);
        points.push_back({ring * std::cos(u), ring * std::sin(u), r * std::sin(v) + bend * std::sin(2 * u)});
      }
    return points;
  };
  pair.source = pose(3.0, 0.0, 0.0);
  pair.target = pose(2.5, CGAL_PI, 0.8);
  auto vertex = [&](std::size_t i, std::size_t j) { return (i % around) * across + j % across; };
  for(std::size_t i = 0; i < around; ++i)
    for(std::size_t j = 0; j < across; ++j) {
      const std::size_t a = vertex(i, j), b = vertex(i + 1, j), c = vertex(i + 1, j + 1), d = vertex(i, j + 1);
      pair.triangles.push_back({a, b, c});
      pair.triangles.push_back({a, c, d});
    }
  return pair;
}

/*!
\ingroup PkgIsometricMorphingGenerators

returns a mesh of three connected components in two poses: a body, the plate of `folded_plate()` with 4 x 2
unit squares folded along \f$ x = 2 \f$ by `source_fold` (source) and `target_fold` (target) radians, and two
small tetrahedra (edge 0.4) beside it, at the same place in both poses. Vertices 0..14 are the plate's, 15..18
the first tetrahedron's, 19..22 the second's. Moving parts of the target rigidly makes test cases for the world
placement of several components.
*/
inline Pose_pair body_with_two_parts(double source_fold, double target_fold)
{
  Pose_pair pair = folded_plate(4, 2, {2}, {source_fold}, {target_fold});
  const double offsets[2][3] = {{0.5, -1.0, 0.3}, {1.5, 3.0, -0.2}};
  const double corners[4][3] = {{0, 0, 0}, {0.4, 0, 0}, {0, 0.4, 0}, {0, 0, 0.4}};
  for(const auto& offset : offsets) {
    const std::size_t o = pair.source.size();
    for(const auto& c : corners) {
      pair.source.push_back({offset[0] + c[0], offset[1] + c[1], offset[2] + c[2]});
      pair.target.push_back(pair.source.back());
    }
    for(const std::array<std::size_t, 3>& f : {std::array<std::size_t, 3>{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}})
      pair.triangles.push_back({o + f[0], o + f[1], o + f[2]});
  }
  return pair;
}

/*!
\ingroup PkgIsometricMorphingGenerators

returns two isometric poses of an open tube of height `height` over a parallelogram of unit sides, the
cross-section's angle being `source_angle` in the source and `target_angle` in the target (\f$ \pi/2 \f$: a
square). Each of the four walls is a rectangle cut into two triangles, so the dual graph is one cycle of eight
faces, as in the paper's Figure 4. Shearing the cross-section keeps every edge length: an isometric morph
exists. Vertices 0..3 are the bottom corners, 4..7 the top corners above them.
*/
inline Pose_pair sheared_tube(double source_angle = CGAL_PI / 2, double target_angle = CGAL_PI / 3, double height = 1.0)
{
  auto pose = [height](double angle) {
    const double cx = std::cos(angle), cy = std::sin(angle);
    const double corners[4][2] = {{0, 0}, {1, 0}, {1 + cx, cy}, {cx, cy}};
    std::vector<std::array<double, 3> > points;
    for(double z : {0.0, height})
      for(const auto& c : corners) points.push_back({c[0], c[1], z});
    return points;
  };
  Pose_pair pair;
  pair.source = pose(source_angle);
  pair.target = pose(target_angle);
  for(std::size_t i = 0; i < 4; ++i) {
    const std::size_t a = i, b = (i + 1) % 4, c = 4 + (i + 1) % 4, d = 4 + i;
    pair.triangles.push_back({a, b, c});
    pair.triangles.push_back({a, c, d});
  }
  return pair;
}

/*!
\ingroup PkgIsometricMorphingGenerators

A smooth animation with a known ground truth, isometric at every instant: a flat strip of triangles (a
triangulated polygon, its dual graph a path) whose interior edges are hinges folding by
\f$ \varphi_i(t) = a_i \sin(\omega_i t + c_i) \f$, the whole strip moving rigidly along a smooth path
(a turn by \f$ 0.8 \sin(\pi t) \f$ radians about a fixed axis and a translation
\f$ (t, 0.3 \sin(2 \pi t), 0) \f$). Every pose is the rest shape bent about its hinges and moved rigidly, so
every edge keeps its rest length exactly (up to rounding), and the positions are smooth (analytic) in \f$ t \f$.
Made by `folding_strip_animation()`.
*/
class Folding_strip_animation
{
public:
  /// the triangles, as vertex indices, in the order of the strip (triangle `i` and `i + 1` share the hinge `i`).
  std::vector<std::array<std::size_t, 3> > triangles;
  /// the flat rest shape, in the \f$ xy \f$-plane: its edge lengths are those of every pose.
  std::vector<std::array<double, 3> > rest;

  /// the fold angle of hinge `i` at time `t`, in radians (`triangles.size() - 1` hinges).
  double hinge_angle(std::size_t i, double t) const
  {
    return m_amplitudes[i] * std::sin(m_frequencies[i] * t + m_phases[i]);
  }

  /// returns the vertex positions at time `t` (any real number; the animation is designed for \f$ [0, 1] \f$).
  std::vector<std::array<double, 3> > pose(double t) const
  {
    typedef Eigen::Vector3d Vector3;
    auto point = [this](std::size_t v) { return Vector3(rest[v][0], rest[v][1], rest[v][2]); };
    // Triangle i + 1 is placed by the placement of triangle i times the turn about their hinge (in rest
    // coordinates); that turn fixes both hinge vertices, so the neighbours agree on them. Each triangle after
    // the first brings one new vertex, placed by its triangle.
    const Eigen::Isometry3d world =
      Eigen::Translation3d(t, 0.3 * std::sin(2 * CGAL_PI * t), 0.0) * Eigen::AngleAxisd(0.8 * std::sin(CGAL_PI * t), m_axis);
    std::vector<std::array<double, 3> > result(rest.size());
    if(triangles.empty()) return result;  // a default-constructed animation, or one of no segment
    auto place = [&](std::size_t v, const Eigen::Isometry3d& placement) {
      const Vector3 p = world * (placement * point(v));
      result[v] = {p.x(), p.y(), p.z()};
    };
    Eigen::Isometry3d placement = Eigen::Isometry3d::Identity();
    for(std::size_t v : triangles[0]) place(v, placement);
    for(std::size_t i = 0; i + 1 < triangles.size(); ++i) {
      const Vector3 a = point(m_hinges[i][0]), b = point(m_hinges[i][1]);
      placement = placement * Eigen::Translation3d(a) * Eigen::AngleAxisd(hinge_angle(i, t), (b - a).normalized()) *
                  Eigen::Translation3d(-a);
      place(m_new_vertex[i + 1], placement);
    }
    return result;
  }

private:
  friend Folding_strip_animation folding_strip_animation(std::size_t segments, unsigned seed);

  std::vector<std::array<std::size_t, 2> > m_hinges;  // the edge shared by triangles i and i + 1
  std::vector<std::size_t> m_new_vertex;              // the vertex triangle i adds to the ones before
  std::vector<double> m_amplitudes, m_frequencies, m_phases;
  Eigen::Vector3d m_axis;
};

/*!
\ingroup PkgIsometricMorphingGenerators

returns the folding strip animation of `Folding_strip_animation` with `segments` quads (0 gives an empty one), each cut
into two triangles: \f$ 2(\mathrm{segments}+1) \f$ vertices, vertex `i` \f$ \le \f$ `segments` on the lower side
near \f$ (i, 0, 0) \f$ and vertex `segments + 1 + i` on the upper side near \f$ (i, 1, 0) \f$ in the rest shape
(each moved by up to 0.2 at random, so that the triangles differ), \f$ 2\,\mathrm{segments} - 1 \f$ hinges with
random amplitudes \f$ |a_i| \in [0.1, 0.4] \f$, frequencies \f$ \omega_i \in [\pi, 2\pi] \f$ and phases
\f$ c_i \in [0, 2\pi) \f$, and a random axis for the rigid turn. The same `seed` gives the same animation.
*/
inline Folding_strip_animation folding_strip_animation(std::size_t segments, unsigned seed)
{
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  Folding_strip_animation animation;
  const std::size_t k = segments;
  if(k == 0) return animation;  // no triangle: pose() gives no vertex
  for(double y : {0.0, 1.0})
    for(std::size_t i = 0; i <= k; ++i)
      animation.rest.push_back({double(i) + 0.4 * (uniform(random) - 0.5), y + 0.4 * (uniform(random) - 0.5), 0.0});
  // Along the strip, quad i gives (b_i, t_i+1, t_i) then (b_i, b_i+1, t_i+1), both counterclockwise.
  for(std::size_t i = 0; i < k; ++i) {
    const std::size_t b0 = i, b1 = i + 1, t0 = k + 1 + i, t1 = k + 2 + i;
    animation.triangles.push_back({b0, t1, t0});
    animation.triangles.push_back({b0, b1, t1});
    animation.m_new_vertex.push_back(t1);  // (unused for triangle 0, which brings all three)
    animation.m_new_vertex.push_back(b1);
    animation.m_hinges.push_back({b0, t1});
    if(i + 1 < k) animation.m_hinges.push_back({b1, t1});
  }
  for(std::size_t i = 0; i < animation.m_hinges.size(); ++i) {
    const double sign = uniform(random) < 0.5 ? -1.0 : 1.0;
    animation.m_amplitudes.push_back(sign * (0.1 + 0.3 * uniform(random)));
    animation.m_frequencies.push_back(CGAL_PI * (1.0 + uniform(random)));
    animation.m_phases.push_back(2 * CGAL_PI * uniform(random));
  }
  animation.m_axis = Eigen::Vector3d(uniform(random) - 0.5, uniform(random) - 0.5, uniform(random) - 0.5).normalized();
  return animation;
}

/*!
\ingroup PkgIsometricMorphingGenerators

builds `mesh` (cleared first) from `triangles` with vertex `i` at `points[i]`, through
`CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh()`: vertices are created in index order.
*/
template <class PolygonMesh>
void make_mesh(const std::vector<std::array<double, 3> >& points,
               const std::vector<std::array<std::size_t, 3> >& triangles, PolygonMesh& mesh)
{
  typedef typename boost::property_traits<
    typename boost::property_map<PolygonMesh, CGAL::vertex_point_t>::type>::value_type Point;
  std::vector<Point> soup_points;
  soup_points.reserve(points.size());
  for(const auto& p : points) soup_points.emplace_back(p[0], p[1], p[2]);
  clear(mesh);
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(soup_points, triangles, mesh);
}

/*!
\ingroup PkgIsometricMorphingGenerators

writes `points[i]` into `vpm` for the `i`-th vertex of `mesh` in iteration order.
*/
template <class PolygonMesh, class VertexPointMap>
void set_pose(const PolygonMesh& mesh, const std::vector<std::array<double, 3> >& points, VertexPointMap vpm)
{
  typedef typename boost::property_traits<VertexPointMap>::value_type Point;
  std::size_t i = 0;
  for(auto v : vertices(mesh)) {
    const auto& p = points[i++];
    put(vpm, v, Point(p[0], p[1], p[2]));
  }
}

} // namespace Isometric_morphing
} // namespace CGAL

#endif // CGAL_ISOMETRIC_MORPHING_GENERATORS_H

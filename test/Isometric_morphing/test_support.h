// Shared by the tests: mesh types, building meshes from the generators, and independent checks.
#ifndef CGAL_ISOMETRIC_MORPHING_TEST_SUPPORT_H
#define CGAL_ISOMETRIC_MORPHING_TEST_SUPPORT_H

#include <CGAL/Isometric_morphing.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>
#include <CGAL/boost/graph/properties_Polyhedron_3.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

namespace test {

// Says why a test is skipped on standard error, which shows whatever Boost.Test's log level (ctest keeps it in
// its log).
inline void say_skipped(const std::string& why) { std::cerr << "SKIPPED: " << why << std::endl; }

namespace IM = CGAL::Isometric_morphing;
typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Surface_mesh;
typedef CGAL::Polyhedron_3<Kernel> Polyhedron;
typedef Surface_mesh::Vertex_index Vertex;
typedef std::vector<std::array<double, 3> > Points;

// A Surface_mesh with the source pose as its points and the target in "v:target".
struct Pose_mesh
{
  Surface_mesh mesh;
  Surface_mesh::Property_map<Vertex, Point> target;
  Surface_mesh::Property_map<Vertex, Point> frame;

  Pose_mesh(const Points& source, const Points& target_points,
            const std::vector<std::array<std::size_t, 3> >& triangles)
  {
    IM::make_mesh(source, triangles, mesh);
    target = mesh.add_property_map<Vertex, Point>("v:target").first;
    frame = mesh.add_property_map<Vertex, Point>("v:frame").first;
    IM::set_pose(mesh, target_points, target);
  }
  explicit Pose_mesh(const IM::Pose_pair& pair) : Pose_mesh(pair.source, pair.target, pair.triangles) {}
};

inline Eigen::Vector3d vec(const Point& p) { return Eigen::Vector3d(p.x(), p.y(), p.z()); }

template <class Mesh, class VPM>
double bounding_box_diagonal(const Mesh& mesh, VPM vpm)
{
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  for(auto v : vertices(mesh)) {
    lo = lo.cwiseMin(vec(get(vpm, v)));
    hi = hi.cwiseMax(vec(get(vpm, v)));
  }
  return (hi - lo).norm();
}

// Largest distance between corresponding vertices of two point maps.
template <class Mesh, class VPM1, class VPM2>
double max_distance(const Mesh& mesh, VPM1 a, VPM2 b)
{
  double d = 0;
  for(auto v : vertices(mesh)) d = std::max(d, (vec(get(a, v)) - vec(get(b, v))).norm());
  return d;
}

// Largest distance between the i-th vertices of two meshes (in iteration order), e.g. a Surface_mesh and a
// Polyhedron_3 built from the same soup.
template <class MeshA, class VPMA, class MeshB, class VPMB>
double max_distance_across(const MeshA& a, VPMA a_points, const MeshB& b, VPMB b_points)
{
  auto vb = vertices(b).begin();
  double d = 0;
  for(auto va : vertices(a)) d = std::max(d, (vec(get(a_points, va)) - vec(get(b_points, *vb++))).norm());
  return d;
}

// Residual RMS of the best rigid alignment (Kabsch) of `moving` onto `fixed`, computed here independently.
// `keep(v)` selects the vertices to align (all by default).
template <class Mesh, class VPM1, class VPM2, class Keep>
double rigid_alignment_residual(const Mesh& mesh, VPM1 fixed, VPM2 moving, Keep keep)
{
  std::vector<Eigen::Vector3d> p, q;
  for(auto v : vertices(mesh)) {
    if(!keep(v)) continue;
    p.push_back(vec(get(fixed, v)));
    q.push_back(vec(get(moving, v)));
  }
  Eigen::Vector3d cp = Eigen::Vector3d::Zero(), cq = Eigen::Vector3d::Zero();
  for(std::size_t i = 0; i < p.size(); ++i) { cp += p[i]; cq += q[i]; }
  cp /= double(p.size());
  cq /= double(q.size());
  Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
  for(std::size_t i = 0; i < p.size(); ++i) h += (q[i] - cq) * (p[i] - cp).transpose();
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  d(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() > 0 ? 1 : -1;
  const Eigen::Matrix3d r = svd.matrixV() * d * svd.matrixU().transpose();
  double sum = 0;
  for(std::size_t i = 0; i < p.size(); ++i) sum += (r * (q[i] - cq) + cp - p[i]).squaredNorm();
  return std::sqrt(sum / double(p.size()));
}

template <class Mesh, class VPM1, class VPM2>
double rigid_alignment_residual(const Mesh& mesh, VPM1 fixed, VPM2 moving)
{
  return rigid_alignment_residual(mesh, fixed, moving, [](auto) { return true; });
}


// Checksums of frames: FNV-1a over the raw bits of every coordinate of every vertex, in iteration order. Two
// frames have the same checksum when they are equal bit for bit (up to a 64-bit hash collision).
struct Frame_checksum
{
  std::uint64_t value = 14695981039346656037ull;

  void add_bytes(const void* data, std::size_t size)
  {
    const unsigned char* bytes = static_cast<const unsigned char*>(data);
    for(std::size_t i = 0; i < size; ++i) value = (value ^ bytes[i]) * 1099511628211ull;
  }
  void add(double x) { add_bytes(&x, sizeof x); }
  void add(const std::string& text) { add_bytes(text.data(), text.size()); }

  // Adds the frame of `morph` at time t, or the message of the exception it throws.
  template <class Mesh, class Morph>
  void add_frame(const Mesh& mesh, const Morph& morph, double t)
  {
    auto frame = get(CGAL::dynamic_vertex_property_t<Point>(), mesh);
    try {
      morph.pose_at(t, frame);
    } catch(const std::exception& e) {
      add(std::string("error: ") + e.what());
      return;
    }
    for(auto v : vertices(mesh))
      for(int k = 0; k < 3; ++k) add(get(frame, v)[k]);
  }
};

// E of the frame at t, computed here from the mesh's own edges and dihedral angles (as in ../shared/METRICS.md).
template <class VPM>
double isometric_energy(const Surface_mesh& mesh, VPM source, VPM target, double t, VPM frame, double w)
{
  double sum = 0;
  for(double r : IM::relative_length_errors(mesh, source, target, t, frame, Kernel())) sum += r * r;
  for(auto e : edges(mesh)) {
    if(CGAL::is_border(e, mesh)) continue;
    const double theta0 = IM::signed_dihedral_angle(mesh, source, e, Kernel());
    const double change = std::remainder(IM::signed_dihedral_angle(mesh, target, e, Kernel()) - theta0, 2 * CGAL_PI);
    const double d = std::remainder(IM::signed_dihedral_angle(mesh, frame, e, Kernel()) - (theta0 + t * change), 2 * CGAL_PI);
    sum += w * w * d * d;
  }
  return sum;
}

// How far the morph's frames at t = 0 and 1 are from the source and the target: the largest vertex distance,
// over the source's bounding-box diagonal (the frames go into pm.frame).
template <class Morph>
double endpoint_error(const Pose_mesh& pm, const Morph& morph)
{
  const Surface_mesh& mesh = pm.mesh;
  morph.pose_at(0.0, pm.frame);
  const double at_source = max_distance(mesh, pm.frame, mesh.points());
  morph.pose_at(1.0, pm.frame);
  return std::max(at_source, max_distance(mesh, pm.frame, pm.target)) / bounding_box_diagonal(mesh, mesh.points());
}

// The fan of 6 triangles around vertex 0 (an interior vertex: not a triangulated polygon), its centre lifted by
// `lift` in the target.
inline IM::Pose_pair lifted_fan(double lift)
{
  IM::Pose_pair pair;
  pair.source.push_back({0, 0, 0});
  for(int i = 0; i < 6; ++i) {
    pair.source.push_back({std::cos(i * CGAL_PI / 3), std::sin(i * CGAL_PI / 3), 0});
    pair.triangles.push_back({0, std::size_t(1 + i), std::size_t(1 + (i + 1) % 6)});
  }
  pair.target = pair.source;
  pair.target[0][2] = lift;
  return pair;
}

// A folded plate (6 x 3, folds at x = 2 and 4) whose target is also stretched along y and bulged: no isometric
// path, so the walk cannot close and the fitting methods iterate.
inline IM::Pose_pair stretched_plate()
{
  IM::Pose_pair pair = IM::folded_plate(6, 3, {2, 4}, {0.4, -0.8}, {1.9, 0.5});
  for(auto& p : pair.target) {
    p[1] *= 1.15;
    p[2] += 0.2 * std::sin(1.3 * p[0]) * std::cos(0.9 * p[1]);
  }
  return pair;
}

} // namespace test

#endif

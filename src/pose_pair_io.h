// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Reading a pose pair from two mesh files: shared by the tool, the tests and the benchmarks.

#ifndef ISOMETRIC_MORPHING_SRC_POSE_PAIR_IO_H
#define ISOMETRIC_MORPHING_SRC_POSE_PAIR_IO_H

#include <CGAL/Isometric_morphing/validation.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <filesystem>
#include <stdexcept>
#include <string>

namespace isometric_morph_io {

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef Mesh::Vertex_index Vertex;

// Reads a mesh in any format CGAL reads; throws std::runtime_error naming the file and the problem.
inline Mesh read_mesh(const std::string& file)
{
  std::error_code error;
  if(!std::filesystem::is_regular_file(file, error))
    throw std::runtime_error("cannot read '" + file + "': no such file");
  Mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(file, mesh, CGAL::parameters::verbose(false)))
    throw std::runtime_error("cannot read '" + file +
                             "' as a mesh: unknown extension (use .off, .obj, .ply or .stl), or a file that is "
                             "truncated, malformed or not a manifold polygon mesh");
  if(faces(mesh).empty())
    throw std::runtime_error("'" + file + "' has no faces");
  return mesh;
}

// The source mesh with the target pose in the vertex property "v:target".
struct Pose_pair_mesh
{
  Mesh mesh;
  Mesh::Property_map<Vertex, Point> target;
};

// Reads two files that must have the same connectivity (checked, with the first difference in the message).
inline Pose_pair_mesh read_pose_pair(const std::string& source_file, const std::string& target_file)
{
  Pose_pair_mesh pair;
  pair.mesh = read_mesh(source_file);
  const Mesh target = read_mesh(target_file);
  CGAL::Isometric_morphing::check_same_connectivity(pair.mesh, target);
  pair.target = pair.mesh.add_property_map<Vertex, Point>("v:target").first;
  auto t_vertex = vertices(target).begin();
  for(Vertex v : vertices(pair.mesh)) pair.target[v] = target.point(*t_vertex++);
  return pair;
}

} // namespace isometric_morph_io

#endif

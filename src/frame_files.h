// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The meshes of the tool's frames: each thread's copy of the connectivity, the triangles as index lists, and
// one frame written as a mesh file (OFF, OBJ or PLY) with CGAL's writers, through the run's transactional writer
// (never a partial file).

#ifndef ISOMETRIC_MORPHING_SRC_FRAME_FILES_H
#define ISOMETRIC_MORPHING_SRC_FRAME_FILES_H

#include "output_transaction.h"
#include "pose_pair_io.h"

#include <CGAL/boost/graph/IO/OBJ.h>
#include <CGAL/boost/graph/IO/OFF.h>
#include <CGAL/boost/graph/IO/PLY.h>

#include <array>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace isometric_morph_io {

// A fresh mesh with the same vertices (same indices) and faces and no other property, which each thread copies and
// moves to its frames: CGAL's Surface_mesh writers also write the property maps that a reader may have made
// (normals, colors, any PLY property), which would be stale in a frame.
inline Mesh connectivity_only(const Mesh& mesh)
{
  Mesh plain;
  for(Vertex v : vertices(mesh))
    if(plain.add_vertex(mesh.point(v)) != v)
      throw std::logic_error("the mesh has removed vertices");  // a mesh just read has none
  std::vector<Vertex> corners;
  for(auto f : faces(mesh)) {
    corners.assign(vertices_around_face(halfedge(f, mesh), mesh).begin(),
                   vertices_around_face(halfedge(f, mesh), mesh).end());
    if(plain.add_face(corners) == Mesh::null_face())
      throw std::logic_error("a face of a valid mesh could not be copied");
  }
  return plain;
}

// The faces of the triangle mesh `mesh` as vertex indices, in its order: what the preview draws and the glTF
// asset holds.
inline std::vector<std::array<std::uint32_t, 3> > triangle_indices(const Mesh& mesh)
{
  std::vector<std::array<std::uint32_t, 3> > triangles;
  triangles.reserve(num_faces(mesh));
  for(auto f : faces(mesh)) {
    std::array<std::uint32_t, 3> triangle{};
    std::size_t i = 0;
    for(Vertex v : vertices_around_face(halfedge(f, mesh), mesh))
      if(i < 3) triangle[i++] = std::uint32_t(v.idx());
    triangles.push_back(triangle);
  }
  return triangles;
}

// Writes `mesh` (holding the frame's points and nothing but its connectivity, since CGAL's Surface_mesh PLY
// writer also writes every scalar property map) as `format` (off, obj or ply). Text is written with 17
// significant digits, which read back to the same doubles; binary PLY stores the doubles themselves. `path`
// must be in the plan of `output`.
inline void write_frame_file(const std::filesystem::path& path, const Mesh& mesh, const std::string& format,
                             bool ascii_ply, isometric_morph_tool::Output_transaction& output)
{
  const bool binary = format == "ply" && !ascii_ply;
  output.write(path, binary, [&](std::ostream& out) {
    const auto precision = CGAL::parameters::stream_precision(17);
    if(format == "off") return CGAL::IO::write_OFF(out, mesh, precision);
    if(format == "obj") return CGAL::IO::write_OBJ(out, mesh, precision);
    // The stream's CGAL mode chooses between binary and text PLY (use_binary_mode only acts on file names).
    CGAL::IO::set_mode(out, binary ? CGAL::IO::BINARY : CGAL::IO::ASCII);
    return CGAL::IO::write_PLY(out, mesh, precision.use_binary_mode(binary)) && out.good();
  });
}

} // namespace isometric_morph_io

#endif

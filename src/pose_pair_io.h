// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Reading a pose pair from two mesh files: shared by the tool, the tests, the benchmarks and the fuzzer.
// Every error is a std::runtime_error whose message names the file and says what is wrong and where. The
// readers of each format are in mesh_readers/; none allocates more than the file's content needs.

#ifndef ISOMETRIC_MORPHING_SRC_POSE_PAIR_IO_H
#define ISOMETRIC_MORPHING_SRC_POSE_PAIR_IO_H

#include "mesh_readers/obj_reader.h"
#include "mesh_readers/off_reader.h"
#include "mesh_readers/ply_reader.h"
#include "mesh_readers/reader_support.h"
#include "mesh_readers/stl_reader.h"

#include <CGAL/Isometric_morphing/polygon_faces.h>
#include <CGAL/Isometric_morphing/validation.h>

#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Surface_mesh.h>

#include <cctype>
#include <cerrno>
#include <filesystem>
#include <fstream>
#include <istream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

namespace isometric_morph_io {

typedef CGAL::Surface_mesh<Point> Mesh;
typedef Mesh::Vertex_index Vertex;

/// The formats read_soup() reads, by their file extension without the dot.
inline bool is_readable_format(const std::string& format)
{
  return format == "off" || format == "obj" || format == "ply" || format == "stl";
}

/// Reads the file held in `bytes`, in `format` ("off", "obj", "ply" or "stl"); `name` is used in the messages.
inline Soup read_soup(const std::string& bytes, const std::string& format, const std::string& name)
{
  Soup soup;
  if(format == "off") read_off_soup(bytes, name, soup);
  else if(format == "obj") read_obj_soup(bytes, name, soup);
  else if(format == "ply") read_ply_soup(bytes, name, soup);
  else if(format == "stl") read_stl_soup(bytes, name, soup);
  else throw std::runtime_error("cannot read '" + name + "': unknown format '" + format + "'");
  return soup;
}

// Builds the mesh of `soup` after check_polygon_soup(), as is, without repair: merging or duplicating
// vertices, as CGAL::Polygon_mesh_processing::IO::read_polygon_mesh() does, would break the correspondence of
// the vertices of the two poses. (CGAL::IO::read_polygon_mesh() refuses non-manifold edges and inconsistent
// orientations without saying so, and accepts non-manifold vertices.)
inline Mesh mesh_from_soup(const Soup& soup, const std::string& name)
{
  try {
    CGAL::Isometric_morphing::check_polygon_soup(soup.points, soup.polygons, Soup_names{soup});
  } catch(const CGAL::Isometric_morphing::Invalid_input& e) {
    throw std::runtime_error("'" + name + "': " + e.what());
  }
  CGAL_assertion(CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh(soup.polygons));
  Mesh mesh;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(soup.points, soup.polygons, mesh);
  return mesh;
}

// Reads an OFF text from `in`; `name` is used in the messages.
inline Mesh read_off_mesh(std::istream& in, const std::string& name)
{
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return mesh_from_soup(read_soup(bytes, "off", name), name);
}

// Reads a mesh file in OFF, OBJ, PLY or STL, by its extension, as a polygon soup.
inline Soup read_soup_file(const std::string& file)
{
  std::error_code error;
  if(!std::filesystem::exists(file, error))
    throw std::runtime_error("cannot read '" + file + "': no such file");
  if(!std::filesystem::is_regular_file(file, error))
    throw std::runtime_error("cannot read '" + file + "': not a regular file");
  std::string format = std::filesystem::path(file).extension().string();
  for(char& c : format) c = char(std::tolower(static_cast<unsigned char>(c)));
  if(!format.empty()) format.erase(0, 1);
  if(!is_readable_format(format))
    throw std::runtime_error("cannot read '" + file + "': unknown extension (use .off, .obj, .ply or .stl)");
  std::ifstream in(file, std::ios::binary);
  if(!in)
    throw std::runtime_error("cannot open '" + file + "': " + std::generic_category().message(errno));
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if(in.bad())
    throw std::runtime_error("cannot read '" + file + "': " + std::generic_category().message(errno));
  return read_soup(bytes, format, file);
}

// Reads a mesh file in OFF, OBJ, PLY or STL, by its extension.
inline Mesh read_mesh(const std::string& file) { return mesh_from_soup(read_soup_file(file), file); }

// The source mesh with the target pose in the vertex property "v:target", and the triangulation the morph runs
// on (the mesh itself when all faces are triangles).
struct Pose_pair_mesh
{
  Mesh mesh;  // the faces as the files list them
  Mesh::Property_map<Vertex, Point> target;
  CGAL::Isometric_morphing::Polygon_triangulation<Point> triangulation;  // same vertices as `mesh`
};

// The pair of `source`, `target` (same connectivity, checked, with the first difference in the message),
// triangulated by CGAL::Isometric_morphing::triangulate_polygon_faces(); `names` names the faces in messages.
template <class SoupNames>
Pose_pair_mesh make_pose_pair(const Mesh& source, const Mesh& target, const SoupNames& names)
{
  Pose_pair_mesh pair;
  pair.mesh = source;
  CGAL::Isometric_morphing::check_same_connectivity(pair.mesh, target);
  pair.target = pair.mesh.add_property_map<Vertex, Point>("v:target").first;
  auto t_vertex = vertices(target).begin();
  for(Vertex v : vertices(pair.mesh)) pair.target[v] = target.point(*t_vertex++);
  pair.triangulation = CGAL::Isometric_morphing::triangulate_polygon_faces(pair.mesh, pair.target, names);
  return pair;
}

// Reads two files that must have the same connectivity; faces are named in messages as the source file does.
inline Pose_pair_mesh read_pose_pair(const std::string& source_file, const std::string& target_file)
{
  const Soup source = read_soup_file(source_file);
  const Mesh source_mesh = mesh_from_soup(source, source_file);
  return make_pose_pair(source_mesh, read_mesh(target_file), Soup_names{source});
}

// The keys of a keyframe morph, each a pose of `mesh` (same connectivity, checked), and the triangulation the
// morph runs on (the fans inside the faces in every key).
struct Key_poses_mesh
{
  Mesh mesh;  // the faces as the files list them, key 0's points
  std::vector<Mesh::Property_map<Vertex, Point> > keys;  // every key on the vertices of `mesh`; keys[0] its points
  CGAL::Isometric_morphing::Polygon_triangulation<Point> triangulation;  // same vertices as `mesh`
};

// The keys of `soups` (at least two), named in messages by `names` (file names, or a caller's names for arrays),
// each soup checked. A key whose connectivity differs from the first one's is refused with its name, its key
// number and the first difference; with two keys the triangulation and its messages are those of
// read_pose_pair().
inline Key_poses_mesh key_poses_from_soups(const std::vector<Soup>& soups, const std::vector<std::string>& names)
{
  const Soup& first = soups.at(0);
  Key_poses_mesh poses;
  poses.mesh = mesh_from_soup(first, names.at(0));
  poses.keys.push_back(poses.mesh.points());
  for(std::size_t k = 1; k < soups.size(); ++k) {
    const Mesh key = mesh_from_soup(soups[k], names[k]);
    try {
      CGAL::Isometric_morphing::check_same_connectivity(poses.mesh, key);
    } catch(const CGAL::Isometric_morphing::Invalid_input& e) {
      std::string why = e.what();
      // STL numbers its welded vertices in the order of first use, which an indexed file need not follow.
      if(first.vertices_by_position != soups[k].vertices_by_position) {
        const std::string& stl = first.vertices_by_position ? names[0] : names[k];
        const std::string& indexed = first.vertices_by_position ? names[k] : names[0];
        why += ". '" + stl + "' is STL, which stores no shared vertices: its vertices are the facets' corners " +
               "welded by position, numbered in the order of first use, which need not be the vertex order of '" +
               indexed + "'. Give every pose in STL (with the same facets in the same order) or every pose in " +
               "an indexed format (OFF, OBJ, PLY)";
      }
      if(soups.size() == 2)  // the tool names both files, as for any error of a pair
        throw CGAL::Isometric_morphing::Invalid_input(why);
      throw std::runtime_error("'" + names[k] + "' (key " + std::to_string(k) + ") does not have the connectivity of '" +
                               names[0] + "' (key 0): " + why);
    }
    const std::string name = k + 1 == soups.size() ? "v:target" : "v:key" + std::to_string(k);
    poses.keys.push_back(poses.mesh.add_property_map<Vertex, Point>(name).first);
    auto key_vertex = vertices(key).begin();
    for(Vertex v : vertices(poses.mesh)) poses.keys.back()[v] = key.point(*key_vertex++);
  }
  poses.triangulation = CGAL::Isometric_morphing::triangulate_polygon_faces(poses.mesh, poses.keys, Soup_names{first});
  return poses;
}

// Reads the files of the keys (at least two), in order: key_poses_from_soups() of their soups.
inline Key_poses_mesh read_key_poses(const std::vector<std::string>& files)
{
  std::vector<Soup> soups;
  for(const std::string& file : files) soups.push_back(read_soup_file(file));
  return key_poses_from_soups(soups, files);
}

} // namespace isometric_morph_io

#endif

// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Reading a pose pair from two mesh files: shared by the tool, the tests, the benchmarks and the fuzzer.
// Every error is a std::runtime_error whose message names the file and says what is wrong and where.

#ifndef ISOMETRIC_MORPHING_SRC_POSE_PAIR_IO_H
#define ISOMETRIC_MORPHING_SRC_POSE_PAIR_IO_H

#include <CGAL/Isometric_morphing/validation.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Surface_mesh.h>

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <istream>
#include <new>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

namespace isometric_morph_io {

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef Mesh::Vertex_index Vertex;

struct Soup
{
  std::vector<Point> points;
  std::vector<std::vector<std::size_t> > polygons;
};

namespace internal {

// The tokens of the next line that is not blank or a comment, and its line number; false at the end.
inline bool next_line(std::istream& in, std::size_t& line_number, std::vector<std::string>& tokens)
{
  std::string line;
  while(std::getline(in, line)) {
    ++line_number;
    std::istringstream words(line.substr(0, line.find('#')));
    tokens.clear();
    for(std::string word; words >> word;) tokens.push_back(word);
    if(!tokens.empty()) return true;
  }
  return false;
}

inline double finite_number(const std::string& token, const std::string& where)
{
  char* end = nullptr;
  const double value = std::strtod(token.c_str(), &end);
  if(end != token.c_str() + token.size() || !std::isfinite(value))
    throw std::runtime_error(where + ": '" + token + "' is not a finite number");
  return value;
}

inline std::size_t whole_number(const std::string& token, const std::string& where)
{
  char* end = nullptr;
  const unsigned long long value = std::strtoull(token.c_str(), &end, 10);
  if(token.empty() || token[0] == '-' || token[0] == '+' || end != token.c_str() + token.size())
    throw std::runtime_error(where + ": '" + token + "' is not a whole number");
  return std::size_t(value);
}

} // namespace internal

// Reads a plain ASCII OFF text ("OFF", the counts, one vertex and then one face per line; anything after the
// needed numbers on a line, such as colors, is ignored). Errors give the line. CGAL's reader says only that
// reading failed, and allocates what the header announces before reading it; this reader grows its arrays as
// it reads, so a bogus count costs nothing. Returns false, having read only the header line, for the other
// OFF variants (COFF, NOFF, binary, ...), which CGAL reads.
inline bool read_plain_off(std::istream& in, const std::string& name, Soup& soup)
{
  std::size_t line = 0;
  std::vector<std::string> tokens;
  auto at = [&](const std::string& what) { return "'" + name + "' line " + std::to_string(line) + ": " + what; };
  if(!internal::next_line(in, line, tokens))
    throw std::runtime_error("'" + name + "' is empty");
  const std::string& keyword = tokens[0];
  if(keyword.size() < 3 || keyword.compare(keyword.size() - 3, 3, "OFF") != 0)
    throw std::runtime_error("'" + name + "' does not start with an OFF header");
  if(keyword != "OFF" || (tokens.size() > 1 && tokens[1] == "BINARY"))
    return false;
  tokens.erase(tokens.begin());
  if(tokens.empty() && !internal::next_line(in, line, tokens))
    throw std::runtime_error("'" + name + "' ends after its OFF keyword, without the numbers of vertices and faces");
  if(tokens.size() < 2)
    throw std::runtime_error(at("expected the numbers of vertices and faces"));
  const std::size_t n = internal::whole_number(tokens[0], at("the number of vertices"));
  const std::size_t f = internal::whole_number(tokens[1], at("the number of faces"));
  soup.points.clear();
  soup.polygons.clear();
  for(std::size_t i = 0; i < n; ++i) {
    if(!internal::next_line(in, line, tokens))
      throw std::runtime_error("'" + name + "' is truncated: it ends after " + std::to_string(i) + " of the " +
                               std::to_string(n) + " vertices its header announces");
    const std::string vertex = "vertex " + std::to_string(i);
    if(tokens.size() < 3)
      throw std::runtime_error(at(vertex + " needs 3 coordinates"));
    soup.points.emplace_back(internal::finite_number(tokens[0], at(vertex)),
                             internal::finite_number(tokens[1], at(vertex)),
                             internal::finite_number(tokens[2], at(vertex)));
  }
  for(std::size_t j = 0; j < f; ++j) {
    if(!internal::next_line(in, line, tokens))
      throw std::runtime_error("'" + name + "' is truncated: it ends after " + std::to_string(j) + " of the " +
                               std::to_string(f) + " faces its header announces");
    const std::string face = "face " + std::to_string(j);
    const std::size_t corners = internal::whole_number(tokens[0], at(face + ", its number of corners"));
    if(corners > tokens.size() - 1)
      throw std::runtime_error(at(face + " announces " + tokens[0] + " corners but lists " +
                                  std::to_string(tokens.size() - 1) + " numbers"));
    std::vector<std::size_t> polygon;
    for(std::size_t k = 1; k <= corners; ++k) {
      const std::size_t v = internal::whole_number(tokens[k], at(face));
      if(v >= n)
        throw std::runtime_error(at(face + " refers to vertex " + tokens[k] + ", but there are only " +
                                    std::to_string(n) + " vertices (numbered from 0)"));
      polygon.push_back(v);
    }
    soup.polygons.push_back(std::move(polygon));
  }
  return true;
}

// Builds the mesh of `soup` after check_polygon_soup(), as is, without repair: merging or duplicating
// vertices, as CGAL::Polygon_mesh_processing::IO::read_polygon_mesh() does, would break the correspondence of
// the vertices of the two poses. (CGAL::IO::read_polygon_mesh() refuses non-manifold edges and inconsistent
// orientations without saying so, and accepts non-manifold vertices.)
inline Mesh mesh_from_soup(const Soup& soup, const std::string& name)
{
  try {
    CGAL::Isometric_morphing::check_polygon_soup(soup.points, soup.polygons);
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
  Soup soup;
  const std::streampos start = in.tellg();
  if(!read_plain_off(in, name, soup)) {
    in.clear();
    in.seekg(start);
    bool read = false;
    try {
      read = CGAL::IO::read_OFF(in, soup.points, soup.polygons, CGAL::parameters::verbose(false));
    } catch(const std::bad_alloc&) {  // a count in the header larger than the memory
    } catch(const std::length_error&) {
    }
    if(!read)
      throw std::runtime_error("cannot read '" + name + "' as an OFF file: it is truncated or malformed");
  }
  return mesh_from_soup(soup, name);
}

// Reads a mesh in any format CGAL reads (OFF, OBJ, PLY, STL, ...).
inline Mesh read_mesh(const std::string& file)
{
  std::error_code error;
  if(!std::filesystem::exists(file, error))
    throw std::runtime_error("cannot read '" + file + "': no such file");
  if(!std::filesystem::is_regular_file(file, error))
    throw std::runtime_error("cannot read '" + file + "': not a regular file");
  std::string extension = std::filesystem::path(file).extension().string();
  for(char& c : extension) c = char(std::tolower(static_cast<unsigned char>(c)));
  if(extension == ".off") {
    std::ifstream in(file, std::ios::binary);
    if(!in)
      throw std::runtime_error("cannot open '" + file + "'");
    return read_off_mesh(in, file);
  }
  if(extension != ".obj" && extension != ".ply" && extension != ".stl")
    throw std::runtime_error("cannot read '" + file + "': unknown extension (use .off, .obj, .ply or .stl)");
  if(std::filesystem::file_size(file, error) == 0)
    throw std::runtime_error("'" + file + "' is empty");
  Soup soup;
  bool read = false;
  try {
    read = CGAL::IO::read_polygon_soup(file, soup.points, soup.polygons, CGAL::parameters::verbose(false));
  } catch(const std::bad_alloc&) {
  } catch(const std::length_error&) {
  }
  if(!read)
  {
    std::string format = extension.substr(1);
    for(char& c : format) c = char(std::toupper(static_cast<unsigned char>(c)));
    throw std::runtime_error("cannot read '" + file + "' as " + format + ": it is truncated or malformed");
  }
  return mesh_from_soup(soup, file);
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

// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Wavefront OBJ: `v x y z` (optionally a weight w, or an RGB colour after the coordinates), `f` with corners
// `v`, `v/vt`, `v//vn` or `v/vt/vn`, indices counted from 1 or, when negative, back from the last element
// defined so far; texture coordinates, normals, groups, objects, smoothing groups, materials and the
// attributes of free-form geometry are accepted and ignored (their indices are checked). Elements that are
// not polygons (lines `l`, points `p`, free-form curves and surfaces) are refused with their line: a file
// that holds them is not the surface the user means to morph. Tokens are separated by spaces or tabs. Written
// here rather than taken from CGAL: CGAL's reader splits tokens at spaces only, reads `1.9` as the index 1, and
// says only that reading failed.

#ifndef ISOMETRIC_MORPHING_SRC_MESH_READERS_OBJ_READER_H
#define ISOMETRIC_MORPHING_SRC_MESH_READERS_OBJ_READER_H

#include "reader_support.h"

#include <algorithm>
#include <array>
#include <utility>

namespace isometric_morph_io {

/// Reads the OBJ file held in `bytes` into `soup` (vertices and faces numbered from 1 in the messages);
/// `name` is used in the messages.
inline void read_obj_soup(const std::string& bytes, const std::string& name, Soup& soup)
{
  const internal::Error_location where(name);
  internal::Text_lines lines(bytes, '#');
  std::vector<std::string_view> tokens;
  auto at = [&](const std::string& what) { where.fail_at_line(lines.line(), what); };
  // The statements of the OBJ specification that describe no polygon, accepted as they are.
  static const std::array<std::string_view, 28> ignored = {
    "vp", "o", "g", "s", "mg", "usemtl", "mtllib", "usemap", "maplib", "cstype", "deg", "bmat", "step", "parm",
    "trim", "hole", "scrv", "sp", "end", "con", "shadow_obj", "trace_obj", "ctech", "stech", "lod", "bevel",
    "c_interp", "d_interp"};
  // The elements of the specification that are not polygons, with what they are.
  static const std::array<std::pair<std::string_view, std::string_view>, 5> not_surfaces = {{
    {"l", "a line element (a polyline)"}, {"p", "a point element"}, {"curv", "a free-form curve"},
    {"curv2", "a free-form curve on a surface"}, {"surf", "a free-form surface"}}};
  std::size_t texture_coordinates = 0, normals = 0;
  soup.first_index = 1;
  // Positive indices may refer to vertices defined later: they are checked at the end, with their line.
  struct Reference { std::size_t face; long long index; std::size_t line; };
  std::vector<Reference> forward;
  auto numbers = [&](std::size_t first, const std::string& what) {
    for(std::size_t t = first; t < tokens.size(); ++t) {
      double value = 0;
      if(!internal::parse_number(tokens[t], value))
        at(what + ": " + internal::quoted(tokens[t]) + " is not a number");
    }
  };
  // Resolves a corner's index of `kind` among `count` elements so far (0 when that part is absent).
  auto index_of = [&](std::string_view part, std::size_t count, const std::string& kind, bool& later) {
    long long index = 0;
    if(!internal::parse_integer(part, index))
      at("the face's corner has the " + kind + " index " + internal::quoted(part) + ", not a whole number");
    if(index == 0)
      at("the face's corner has the " + kind + " index 0: index 0 is not valid in OBJ (indices start at 1)");
    later = false;
    if(index < 0) {
      if(std::size_t(-(index + 1)) >= count)
        at("the face's corner has the relative " + kind + " index " + std::string(part) + ", but only " +
           std::to_string(count) + " are defined before this line");
      return std::size_t(static_cast<long long>(count) + index);
    }
    if(std::size_t(index) > count) later = true;
    return std::size_t(index - 1);
  };
  while(lines.next(tokens)) {
    const std::string_view statement = tokens[0];
    if(statement == "v") {
      const std::string vertex = "vertex " + std::to_string(soup.points.size() + 1);
      if(tokens.size() != 4 && tokens.size() != 5 && tokens.size() != 7 && tokens.size() != 8)
        at(vertex + " has " + internal::count_of(tokens.size() - 1, "number") +
           ": expected x y z, optionally followed by w or by a colour r g b");
      double c[3];
      for(std::size_t k = 0; k < 3; ++k)
        if(!internal::parse_number(tokens[1 + k], c[k]) || !std::isfinite(c[k]))
          at(vertex + ": " + internal::quoted(tokens[1 + k]) + " is not a finite number");
      numbers(4, vertex);
      soup.points.emplace_back(c[0], c[1], c[2]);
    } else if(statement == "vt" || statement == "vn") {
      if(tokens.size() < 2 || tokens.size() > 4)
        at("'" + std::string(statement) + "' needs 1 to 3 numbers, the line has " +
           std::to_string(tokens.size() - 1));
      numbers(1, std::string(statement));
      ++(statement == "vt" ? texture_coordinates : normals);
    } else if(statement == "f" || statement == "fo") {
      const std::size_t face = soup.polygons.size();
      std::vector<std::size_t> polygon;
      for(std::size_t t = 1; t < tokens.size(); ++t) {
        const std::string_view corner = tokens[t];
        const std::size_t slash = std::min(corner.find('/'), corner.size());
        bool later = false;
        polygon.push_back(index_of(corner.substr(0, slash), soup.points.size(), "vertex", later));
        if(later) forward.push_back({face, static_cast<long long>(polygon.back() + 1), lines.line()});
        if(slash < corner.size()) {
          const std::string_view rest = corner.substr(slash + 1);
          const std::size_t second = std::min(rest.find('/'), rest.size());
          if(std::count(corner.begin(), corner.end(), '/') > 2)
            at("the face's corner " + internal::quoted(corner) + " has more than 3 parts (v/vt/vn)");
          // Texture coordinates and normals come before the faces that use them (unlike vertices, which
          // some writers list after): an index beyond those defined so far is refused.
          auto defined = [&](std::string_view part, std::size_t count, const std::string& kind) {
            bool beyond = false;
            const std::size_t index = index_of(part, count, kind, beyond);
            if(beyond)
              at("the face's corner " + internal::quoted(corner) + " refers to " + kind + " " +
                 std::to_string(index + 1) + ", but only " + std::to_string(count) + " are defined before this line");
          };
          if(second > 0) defined(rest.substr(0, second), texture_coordinates, "texture coordinate");
          if(second < rest.size()) {
            defined(rest.substr(second + 1), normals, "normal");
          } else if(second == 0) {
            at("the face's corner " + internal::quoted(corner) + " has an empty texture coordinate index");
          }
        }
      }
      if(polygon.size() < 3)
        at("face " + std::to_string(face + 1) + " has " + std::to_string(polygon.size()) +
           " corners, a face needs at least 3");
      soup.polygons.push_back(std::move(polygon));
      soup.face_lines.push_back(lines.line());
    } else if(const auto element = std::find_if(not_surfaces.begin(), not_surfaces.end(),
                                                [&](const auto& e) { return e.first == statement; });
              element != not_surfaces.end()) {
      at(internal::quoted(statement) + " is " + std::string(element->second) + ", which is not read: the tool "
         "morphs surfaces made of faces ('f'); remove the file's '" + std::string(statement) + "' statements or "
         "export the surface alone");
    } else if(std::find(ignored.begin(), ignored.end(), statement) == ignored.end()) {
      at("unknown OBJ statement " + internal::quoted(statement));
    }
  }
  for(const Reference& r : forward)
    if(std::size_t(r.index) > soup.points.size())
      where.fail_at_line(r.line, "face " + std::to_string(r.face + 1) + " refers to vertex " +
                                   std::to_string(r.index) + ", but the file has only " +
                                   internal::count_of(soup.points.size(), "vertex"));
  if(soup.points.empty() && soup.polygons.empty())
    where.fail(bytes.find_first_not_of(" \t\r\n") == std::string::npos ? "the file is empty"
                                                                         : "the file has no vertices and no faces");
}

} // namespace isometric_morph_io

#endif

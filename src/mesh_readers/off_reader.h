// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// OFF, ASCII and binary, as Geomview defines it and CGAL reads it: the keyword [ST][C][N][4][n]OFF (texture
// coordinates, colours, normals, homogeneous coordinates, a dimension), optionally followed by BINARY; the
// numbers of vertices, faces and edges (the last is optional and ignored); one vertex per line, then one face per
// line (its number of corners, its vertex indices from 0 and an optional colour of 1, 3 or 4 numbers).
// Binary files hold 32-bit integers and floats after the keyword's line, in one of the layouts that writers
// use (see Binary_off_layout). Written here rather than taken from CGAL: CGAL's reader allocates what the
// header announces before reading, ignores what follows the announced faces, skips the colour counts of
// binary faces, and says only that reading failed.

#ifndef ISOMETRIC_MORPHING_SRC_MESH_READERS_OFF_READER_H
#define ISOMETRIC_MORPHING_SRC_MESH_READERS_OFF_READER_H

#include "reader_support.h"

#include <utility>

namespace isometric_morph_io {

namespace internal {

struct Off_header
{
  bool textures = false, colors = false, normals = false, homogeneous = false, dimensional = false, binary = false;
};

// The layouts of binary OFF in use. Geomview's specification, which CGAL writes and reads, has big-endian
// values and ends each face with the number of its colour components (CGAL writes 0) and those floats. PMP
// writes big-endian values without that count; OpenMesh writes values in the machine's order (little-endian on
// the common machines) without it. A face without the count has no colour here: a writer that adds colours
// without a count (OpenMesh can) gives a file whose faces cannot be told apart, and no layout reads it whole.
struct Binary_off_layout
{
  bool big_endian;
  bool colour_counts;
  const char* name;
};

constexpr Binary_off_layout binary_off_layouts[] = {
  {true, true, "Geomview's layout (big-endian, a colour count per face, as CGAL writes it)"},
  {true, false, "big-endian without colour counts (as PMP writes it)"},
  {false, true, "little-endian with a colour count per face"},
  {false, false, "little-endian without colour counts (as OpenMesh writes it)"}};

// Reads the binary data from byte `start` in `layout`; throws Error_location::Byte_error (or runtime_error)
// unless the whole rest of the file is that layout's.
inline void read_binary_off_layout(const std::string& bytes, std::size_t start, const Off_header& header,
                                   const Binary_off_layout& layout, const Error_location& where, Soup& soup)
{
  Binary_cursor in(bytes, start, layout.big_endian, where);
  if(header.dimensional) {
    const std::int32_t dimension = in.read<std::int32_t>("the dimension");
    if(dimension != 3)
      where.fail_at_byte(in.offset() - 4, "the vertices have dimension " + std::to_string(dimension) +
                                            "; only 3 can be read");
  }
  const std::int32_t n = in.read<std::int32_t>("the number of vertices");
  const std::int32_t f = in.read<std::int32_t>("the number of faces");
  in.read<std::int32_t>("the number of edges");
  if(n < 0 || f < 0)
    where.fail_at_byte(start, "the header announces a negative number of vertices (" + std::to_string(n) +
                                ") or faces (" + std::to_string(f) + ")");
  const std::size_t vertex_floats = (header.homogeneous ? 4 : 3) + (header.normals ? 3 : 0);
  // Each vertex takes 4 * vertex_floats bytes and each face at least 4 or 8 (its counts): the file's size
  // bounds the counts before anything is allocated.
  const double needed = 4.0 * vertex_floats * n + (layout.colour_counts ? 8.0 : 4.0) * f;
  if(needed > double(in.remaining()))
    where.fail("the header announces " + count_of(std::size_t(n), "vertex") + " and " +
               count_of(std::size_t(f), "face") + ", which need at least " + std::to_string(std::size_t(needed)) +
               " bytes, but only " + std::to_string(in.remaining()) + " follow the header: the file is truncated "
               "or its header is wrong");
  soup.points.reserve(std::size_t(n));
  for(std::int32_t i = 0; i < n; ++i) {
    const std::size_t offset = in.offset();
    const std::string vertex = "vertex " + std::to_string(i);
    float c[4] = {0, 0, 0, 1};
    for(std::size_t k = 0; k < (header.homogeneous ? 4u : 3u); ++k) c[k] = in.read<float>(vertex);
    for(std::size_t k = 0; k < (header.normals ? 3u : 0u); ++k) in.read<float>(vertex);
    if(!std::isfinite(c[0]) || !std::isfinite(c[1]) || !std::isfinite(c[2]) || !std::isfinite(c[3]))
      where.fail_at_byte(offset, vertex + " has a coordinate that is not finite");
    if(c[3] == 0)
      where.fail_at_byte(offset, vertex + " has the homogeneous coordinate 0 (a point at infinity)");
    soup.points.emplace_back(double(c[0]) / c[3], double(c[1]) / c[3], double(c[2]) / c[3]);
  }
  for(std::int32_t j = 0; j < f; ++j) {
    const std::size_t offset = in.offset();
    const std::string face = "face " + std::to_string(j);
    const std::int32_t corners = in.read<std::int32_t>(face);
    if(corners < 0 || 4.0 * corners > double(in.remaining()))
      where.fail_at_byte(offset, face + " announces " + std::to_string(corners) + " corners, more than the rest "
                                 "of the file can hold");
    if(corners < 3)  // also where a layout misreads another's colour count as a face
      where.fail_at_byte(offset, face + " has " + std::to_string(corners) + " corners, a face needs at least 3");
    std::vector<std::size_t> polygon;
    for(std::int32_t k = 0; k < corners; ++k) {
      const std::int32_t v = in.read<std::int32_t>(face);
      if(v < 0 || v >= n)
        where.fail_at_byte(in.offset() - 4, face + " refers to vertex " + std::to_string(v) + ", but there are " +
                                              count_of(std::size_t(n), "vertex") + " (numbered from 0)");
      polygon.push_back(std::size_t(v));
    }
    if(layout.colour_counts) {
      const std::int32_t colors = in.read<std::int32_t>(face + "'s number of colour components");
      if(colors < 0 || colors > 4)
        where.fail_at_byte(in.offset() - 4, face + " has " + std::to_string(colors) +
                                              " colour components (0 to 4 are possible)");
      for(std::int32_t k = 0; k < colors; ++k) in.read<float>(face + "'s colour");
    }
    soup.polygons.push_back(std::move(polygon));
  }
  for(std::size_t at = in.offset(); at < bytes.size(); ++at)
    if(!is_space(bytes[at]) && bytes[at] != '\n')
      where.fail_at_byte(at, "the file goes on after the " + count_of(std::size_t(f), "face") +
                               " its header announces (" + std::to_string(bytes.size() - in.offset()) +
                               " bytes more)");
}

// Reads binary OFF in the one layout that reads the whole file. Where none does, the message is that of the
// layout that read furthest (the most elements, then the most bytes); where two read it into different soups,
// the file is ambiguous and refused.
inline void read_binary_off(const std::string& bytes, std::size_t start, const Off_header& header,
                            const Error_location& where, Soup& soup)
{
  if(header.colors || header.textures)
    where.fail("binary OFF with vertex colours or texture coordinates (C or ST before OFF) is not read: writers "
               "disagree on their layout; write the file as ASCII OFF");
  if(header.normals && header.homogeneous)
    where.fail("binary 4NOFF (homogeneous coordinates with normals) is not read; write the file as ASCII OFF");
  const Binary_off_layout* read_as = nullptr;
  const Binary_off_layout* furthest_layout = nullptr;
  std::pair<std::size_t, std::size_t> furthest(0, 0);  // elements read, byte reached
  std::string furthest_error;
  for(const Binary_off_layout& layout : binary_off_layouts) {
    Soup attempt = soup;
    try {
      read_binary_off_layout(bytes, start, header, layout, where, attempt);
    } catch(const std::runtime_error& e) {
      const auto* at_byte = dynamic_cast<const Error_location::Byte_error*>(&e);
      const std::pair<std::size_t, std::size_t> reached(attempt.points.size() + attempt.polygons.size(),
                                                        at_byte ? at_byte->offset : 0);
      if(!furthest_layout || reached > furthest) {
        furthest = reached;
        furthest_error = e.what();
        furthest_layout = &layout;
      }
      continue;
    }
    if(read_as && (attempt.points != soup.points || attempt.polygons != soup.polygons))
      where.fail(std::string("the binary data reads whole both in ") + read_as->name + " and in " + layout.name +
                 ", with different meshes: the file is ambiguous; write it as ASCII OFF or as PLY");
    if(!read_as) {
      soup = std::move(attempt);
      read_as = &layout;
    }
  }
  if(!read_as)
    throw std::runtime_error(furthest_error + " (read as binary OFF in " + furthest_layout->name +
                             ", the layout that reads furthest; no layout in use reads the whole file)");
}

} // namespace internal

/// Reads the OFF file held in `bytes` into `soup`; `name` is used in the messages.
inline void read_off_soup(const std::string& bytes, const std::string& name, Soup& soup)
{
  const internal::Error_location where(name);
  internal::Text_lines lines(bytes, '#');
  std::vector<std::string_view> tokens;
  if(!lines.next(tokens))
    where.fail("the file is empty");
  // The keyword, as CGAL's File_header_OFF parses it.
  const std::string_view keyword = tokens[0];
  internal::Off_header header;
  std::size_t k = 0;
  if(keyword.substr(k, 2) == "ST") { header.textures = true; k += 2; }
  if(keyword.substr(k, 1) == "C") { header.colors = true; ++k; }
  if(keyword.substr(k, 1) == "N") { header.normals = true; ++k; }
  if(keyword.substr(k, 1) == "4") { header.homogeneous = true; ++k; }
  if(keyword.substr(k, 1) == "n") { header.dimensional = true; ++k; }
  if(keyword.substr(k) != "OFF")
    where.fail_at_line(lines.line(), "the file does not start with an OFF header ([ST][C][N][4][n]OFF), but with " +
                                       internal::quoted(keyword));
  tokens.erase(tokens.begin());
  if(!tokens.empty() && tokens[0] == "BINARY") {
    if(tokens.size() > 1)
      where.fail_at_line(lines.line(), "unexpected " + internal::quoted(tokens[1]) + " after BINARY");
    internal::read_binary_off(bytes, lines.offset(), header, where, soup);
    return;
  }
  if(tokens.empty() && !lines.next(tokens))
    where.fail("the file ends after its OFF keyword, without the numbers of vertices and faces");
  auto at = [&](const std::string& what) { where.fail_at_line(lines.line(), what); };
  auto whole_number = [&](std::string_view token, const std::string& what) {
    long long value = 0;
    if(!internal::parse_integer(token, value) || value < 0)
      at(what + ": " + internal::quoted(token) + " is not a whole number");
    return std::size_t(value);
  };
  std::size_t dimension = 3;
  if(header.dimensional) {
    dimension = whole_number(tokens[0], "the dimension");
    if(dimension != 3)
      at("the vertices have dimension " + std::to_string(dimension) + "; only 3 can be read");
    tokens.erase(tokens.begin());
    if(tokens.empty() && !lines.next(tokens))
      where.fail("the file ends without the numbers of vertices and faces");
  }
  if(tokens.size() < 2 || tokens.size() > 3)
    at("expected the numbers of vertices, faces and (optionally) edges, found " +
       internal::count_of(tokens.size(), "number"));
  const std::size_t n = whole_number(tokens[0], "the number of vertices");
  const std::size_t f = whole_number(tokens[1], "the number of faces");
  if(tokens.size() == 3) whole_number(tokens[2], "the number of edges");
  // The arrays grow as lines are read: a count larger than the file costs nothing.
  const std::size_t coordinates = header.homogeneous ? 4 : 3;
  const std::size_t vertex_numbers = coordinates + (header.normals ? coordinates : 0) + (header.textures ? 2 : 0);
  for(std::size_t i = 0; i < n; ++i) {
    if(!lines.next(tokens))
      where.fail("the file is truncated: it ends after " + std::to_string(i) + " of the " + std::to_string(n) +
                 " vertices its header announces");
    const std::string vertex = "vertex " + std::to_string(i);
    if(tokens.size() < vertex_numbers)
      at(vertex + " needs " + std::to_string(vertex_numbers) + " numbers (" + std::to_string(coordinates) +
         " coordinates" + (header.normals ? ", a normal" : "") + (header.textures ? ", texture coordinates" : "") +
         "), the line has " + std::to_string(tokens.size()));
    double c[4] = {0, 0, 0, 1};
    for(std::size_t t = 0; t < tokens.size(); ++t) {
      double value = 0;
      if(!internal::parse_number(tokens[t], value))
        at(vertex + ": " + internal::quoted(tokens[t]) + " is not a number");
      if(t < coordinates) {
        if(!std::isfinite(value))
          at(vertex + ": " + internal::quoted(tokens[t]) + " is not a finite number");
        c[t] = value;
      }
    }
    if(c[3] == 0)
      at(vertex + " has the homogeneous coordinate 0 (a point at infinity)");
    const double x = c[0] / c[3], y = c[1] / c[3], z = c[2] / c[3];
    if(!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
      at(vertex + ": its coordinates divided by the homogeneous coordinate are not finite");
    soup.points.emplace_back(x, y, z);
  }
  for(std::size_t j = 0; j < f; ++j) {
    if(!lines.next(tokens))
      where.fail("the file is truncated: it ends after " + std::to_string(j) + " of the " + std::to_string(f) +
                 " faces its header announces");
    const std::string face = "face " + std::to_string(j);
    const std::size_t corners = whole_number(tokens[0], face + ", its number of corners");
    if(corners > tokens.size() - 1)
      at(face + " announces " + std::string(tokens[0]) + " corners but lists " +
         internal::count_of(tokens.size() - 1, "number"));
    const std::size_t color = tokens.size() - 1 - corners;
    if(color == 2 || color > 4)
      at(face + " lists " + internal::count_of(tokens.size() - 1, "number") + " after its number of corners (" +
         std::string(tokens[0]) + "): the corners and a colour of 0, 1, 3 or 4 numbers cannot make " +
         std::to_string(tokens.size() - 1));
    std::vector<std::size_t> polygon;
    for(std::size_t t = 1; t <= corners; ++t) {
      const std::size_t v = whole_number(tokens[t], face);
      if(v >= n)
        at(face + " refers to vertex " + std::string(tokens[t]) + ", but there are only " +
           internal::count_of(n, "vertex") + " (numbered from 0)");
      polygon.push_back(v);
    }
    for(std::size_t t = corners + 1; t < tokens.size(); ++t) {
      double value = 0;
      if(!internal::parse_number(tokens[t], value))
        at(face + "'s colour: " + internal::quoted(tokens[t]) + " is not a number");
    }
    soup.polygons.push_back(std::move(polygon));
  }
  if(lines.next(tokens))
    at("the file goes on after the " + internal::count_of(n, "vertex") + " and " + internal::count_of(f, "face") +
       " its header announces: its header does not match its content");
}

} // namespace isometric_morph_io

#endif

// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// STL, ASCII (`solid`, then `facet normal` / `outer loop` / three `vertex x y z` / `endloop` / `endfacet`,
// `endsolid`; several solids in a row) and binary (an 80-byte header, the number of facets, 50 bytes per facet:
// a normal, three corners as little-endian floats and a 16-bit attribute). STL lists corners, not vertices:
// equal corners (same coordinates) are one vertex, numbered in the order of first appearance, so two poses
// written facet by facet in the same order have the same connectivity. A file that starts with "solid" is
// binary when its size is exactly that of the binary facets its header announces.

#ifndef ISOMETRIC_MORPHING_SRC_MESH_READERS_STL_READER_H
#define ISOMETRIC_MORPHING_SRC_MESH_READERS_STL_READER_H

#include "reader_support.h"

#include <array>
#include <cctype>
#include <map>

namespace isometric_morph_io {

namespace internal {

class Stl_vertices
{
public:
  explicit Stl_vertices(Soup& soup) : m_soup(soup) { m_soup.vertices_by_position = true; }
  std::size_t index(double x, double y, double z)
  {
    const auto inserted = m_index.emplace(std::array<double, 3>{x, y, z}, m_soup.points.size());
    if(inserted.second) m_soup.points.emplace_back(x, y, z);
    return inserted.first->second;
  }

private:
  Soup& m_soup;
  std::map<std::array<double, 3>, std::size_t> m_index;
};

inline bool same_word(std::string_view token, std::string_view word)
{
  if(token.size() != word.size()) return false;
  for(std::size_t i = 0; i < token.size(); ++i)
    if(std::tolower(static_cast<unsigned char>(token[i])) != word[i]) return false;
  return true;
}

inline void read_binary_stl(const std::string& bytes, const Error_location& where, Soup& soup)
{
  Binary_cursor in(bytes, 80, false, where);
  const std::uint32_t facets = in.read<std::uint32_t>("the number of facets");
  if(bytes.size() != 84 + 50.0 * facets)
    where.fail("a binary STL file with " + count_of(facets, "facet") + " (as its header says) has " +
               std::to_string(84 + 50 * std::uint64_t(facets)) + " bytes, this one has " +
               std::to_string(bytes.size()) + ": the file is truncated or its header is wrong");
  Stl_vertices vertices(soup);
  for(std::uint32_t f = 0; f < facets; ++f) {
    const std::size_t offset = in.offset();
    const std::string facet = "facet " + std::to_string(f);
    float c[12];
    for(float& value : c) value = in.read<float>(facet);
    in.read<std::uint16_t>(facet);
    std::vector<std::size_t> polygon;
    for(int k = 1; k <= 3; ++k) {
      if(!std::isfinite(c[3 * k]) || !std::isfinite(c[3 * k + 1]) || !std::isfinite(c[3 * k + 2]))
        where.fail_at_byte(offset, facet + ": corner " + std::to_string(k - 1) + " has a coordinate that is not finite");
      polygon.push_back(vertices.index(c[3 * k], c[3 * k + 1], c[3 * k + 2]));
    }
    soup.polygons.push_back(std::move(polygon));
  }
}

inline void read_ascii_stl(const std::string& bytes, const Error_location& where, Soup& soup)
{
  Text_lines lines(bytes, 0);
  std::vector<std::string_view> tokens;
  auto at = [&](const std::string& what) { where.fail_at_line(lines.line(), what); };
  // The next line, which must start with `words`; returns false at the end of the file if `end_allowed`.
  auto expect = [&](std::initializer_list<std::string_view> words, bool end_allowed = false) {
    std::string wanted;
    for(std::string_view w : words) wanted += (wanted.empty() ? "" : " ") + std::string(w);
    if(!lines.next(tokens)) {
      if(end_allowed) return false;
      where.fail("the file is truncated: it ends where '" + wanted + "' is expected");
    }
    std::size_t k = 0;
    for(std::string_view w : words)
      if(k >= tokens.size() || !same_word(tokens[k++], w))
        at("expected '" + wanted + "', found " + quoted(tokens[0]));
    return true;
  };
  Stl_vertices vertices(soup);
  std::size_t facet = 0;
  while(expect({"solid"}, facet > 0)) {
    for(;;) {
      if(!lines.next(tokens))
        where.fail("the file is truncated: it ends inside a solid, without 'endsolid'");
      if(same_word(tokens[0], "endsolid")) break;
      if(!same_word(tokens[0], "facet") || tokens.size() != 5 || !same_word(tokens[1], "normal"))
        at("expected 'facet normal nx ny nz' or 'endsolid', found " + quoted(tokens[0]));
      const std::string name = "facet " + std::to_string(facet);
      soup.face_lines.push_back(lines.line());
      for(std::size_t k = 2; k < 5; ++k) {
        double value = 0;
        if(!parse_number(tokens[k], value)) at(name + "'s normal: " + quoted(tokens[k]) + " is not a number");
      }
      expect({"outer", "loop"});
      std::vector<std::size_t> polygon;
      for(;;) {
        if(!lines.next(tokens)) where.fail("the file is truncated: it ends inside " + name);
        if(same_word(tokens[0], "endloop")) break;
        if(!same_word(tokens[0], "vertex") || tokens.size() != 4)
          at(name + ": expected 'vertex x y z' or 'endloop', found " + quoted(tokens[0]));
        double c[3];
        for(std::size_t k = 0; k < 3; ++k)
          if(!parse_number(tokens[1 + k], c[k]) || !std::isfinite(c[k]))
            at(name + ": " + quoted(tokens[1 + k]) + " is not a finite number");
        polygon.push_back(vertices.index(c[0], c[1], c[2]));
      }
      if(polygon.size() != 3)
        at(name + " has " + std::to_string(polygon.size()) + " corners, not 3");
      expect({"endfacet"});
      soup.polygons.push_back(std::move(polygon));
      ++facet;
    }
    if(facet == 0)
      at("the solid has no facets");
  }
}

} // namespace internal

/// Reads the STL file held in `bytes` into `soup`; `name` is used in the messages.
inline void read_stl_soup(const std::string& bytes, const std::string& name, Soup& soup)
{
  const internal::Error_location where(name);
  if(bytes.empty()) where.fail("the file is empty");
  const std::size_t first = bytes.find_first_not_of(" \t\r\n");
  const bool starts_with_solid = first != std::string::npos && bytes.size() - first >= 5 &&
                                 internal::same_word(std::string_view(bytes).substr(first, 5), "solid");
  bool binary = !starts_with_solid;
  if(starts_with_solid && bytes.size() >= 84) {  // "solid" may begin a binary header too
    std::uint32_t facets = 0;
    internal::Binary_cursor(bytes, 80, false, where).read_bytes(&facets, 4, "the number of facets");
    binary = bytes.size() == 84 + 50.0 * facets;
  }
  if(!binary) {
    internal::read_ascii_stl(bytes, where, soup);
    return;
  }
  if(bytes.size() < 84)
    where.fail("the file has " + std::to_string(bytes.size()) + " bytes: too short for a binary STL file (84 "
               "bytes of header and facet count) and it does not start with 'solid' (ASCII STL)");
  internal::read_binary_stl(bytes, where, soup);
}

} // namespace isometric_morph_io

#endif

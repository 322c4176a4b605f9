// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// PLY, ASCII and binary (little and big endian): the elements of the header in their order, each property of
// any PLY type; the vertices are the `vertex` element's x, y, z properties (in any order, among others), the
// faces the `face` element's list `vertex_indices` (or `vertex_index`) of any integer type; other elements and
// properties are read and ignored. An ASCII element is one line. The content must match the header exactly.
// Written here rather than taken from CGAL: CGAL's reader says only that reading failed, and reads what a
// header announces without comparing it with the file's size.

#ifndef ISOMETRIC_MORPHING_SRC_MESH_READERS_PLY_READER_H
#define ISOMETRIC_MORPHING_SRC_MESH_READERS_PLY_READER_H

#include "reader_support.h"

#include <algorithm>

namespace isometric_morph_io {

namespace internal {

enum class Ply_type { int8, uint8, int16, uint16, int32, uint32, float32, float64 };

inline bool ply_type_of(std::string_view name, Ply_type& type)
{
  static const std::pair<std::string_view, Ply_type> names[] = {
    {"char", Ply_type::int8},     {"int8", Ply_type::int8},       {"uchar", Ply_type::uint8},
    {"uint8", Ply_type::uint8},   {"short", Ply_type::int16},     {"int16", Ply_type::int16},
    {"ushort", Ply_type::uint16}, {"uint16", Ply_type::uint16},   {"int", Ply_type::int32},
    {"int32", Ply_type::int32},   {"uint", Ply_type::uint32},     {"uint32", Ply_type::uint32},
    {"float", Ply_type::float32}, {"float32", Ply_type::float32}, {"double", Ply_type::float64},
    {"float64", Ply_type::float64}};
  for(const auto& entry : names)
    if(entry.first == name) {
      type = entry.second;
      return true;
    }
  return false;
}

inline std::size_t ply_size(Ply_type type)
{
  switch(type) {
  case Ply_type::int8: case Ply_type::uint8: return 1;
  case Ply_type::int16: case Ply_type::uint16: return 2;
  case Ply_type::int32: case Ply_type::uint32: case Ply_type::float32: return 4;
  default: return 8;
  }
}

inline bool is_integer_type(Ply_type type) { return type != Ply_type::float32 && type != Ply_type::float64; }

struct Ply_property
{
  std::string name;
  bool list = false;
  Ply_type count_type = Ply_type::uint8, type = Ply_type::float32;
};

struct Ply_element
{
  std::string name;
  std::size_t count = 0, line = 0;
  std::vector<Ply_property> properties;
  std::size_t property_index(std::string_view property_name) const
  {
    for(std::size_t i = 0; i < properties.size(); ++i)
      if(properties[i].name == property_name) return i;
    return properties.size();
  }
  std::string property_names() const
  {
    std::string names;
    for(const Ply_property& p : properties) names += (names.empty() ? "" : ", ") + p.name;
    return names.empty() ? "none" : names;
  }
};

// The values of the elements, from the tokens of ASCII lines or from the bytes of a binary body.
class Ply_values
{
public:
  Ply_values(const std::string& bytes, std::size_t start, std::size_t header_lines, int format,
             const Error_location& where)
    : m_lines(bytes, 0, start, header_lines), m_binary(bytes, start, format == 2, where), m_ascii(format == 0), m_where(where)
  {}
  bool ascii() const { return m_ascii; }
  std::size_t remaining_bytes() const { return m_binary.remaining(); }
  // Starts element `index` of `element` (the next line of an ASCII file).
  void start(const std::string& what)
  {
    m_what = what;
    if(m_ascii) {
      if(!m_lines.next(m_tokens))
        m_where.fail("the file is truncated: it ends before " + what + ", which its header announces");
      m_next = 0;
    } else {
      m_offset = m_binary.offset();
    }
  }
  // Ends the element: an ASCII line must hold no more values.
  void finish()
  {
    if(m_ascii && m_next != m_tokens.size())
      fail("has " + count_of(m_tokens.size(), "value") + " on its line, its properties take " +
           std::to_string(m_next));
  }
  // The next value, of `type`, as a double (exact for every PLY type).
  double number(Ply_type type, const std::string& property)
  {
    if(!m_ascii) {
      switch(type) {
      case Ply_type::int8: return m_binary.read<std::int8_t>(m_what + "'s " + property);
      case Ply_type::uint8: return m_binary.read<std::uint8_t>(m_what + "'s " + property);
      case Ply_type::int16: return m_binary.read<std::int16_t>(m_what + "'s " + property);
      case Ply_type::uint16: return m_binary.read<std::uint16_t>(m_what + "'s " + property);
      case Ply_type::int32: return m_binary.read<std::int32_t>(m_what + "'s " + property);
      case Ply_type::uint32: return m_binary.read<std::uint32_t>(m_what + "'s " + property);
      case Ply_type::float32: return m_binary.read<float>(m_what + "'s " + property);
      default: return m_binary.read<double>(m_what + "'s " + property);
      }
    }
    if(m_next == m_tokens.size())
      fail("ends before its property " + property);
    const std::string_view token = m_tokens[m_next++];
    double value = 0;
    long long integer = 0;
    if(is_integer_type(type) ? !parse_integer(token, integer) : !parse_number(token, value))
      fail("has the " + property + " " + quoted(token) + ", not " + (is_integer_type(type) ? "an integer" : "a number"));
    if(!is_integer_type(type))  // the value the file means is of the declared type, as in a binary file
      return type == Ply_type::float32 ? double(float(value)) : value;
    const std::size_t bits = 8 * ply_size(type);
    const bool is_signed = type == Ply_type::int8 || type == Ply_type::int16 || type == Ply_type::int32;
    const long long lowest = is_signed ? -(1LL << (bits - 1)) : 0;
    const long long highest = is_signed ? (1LL << (bits - 1)) - 1 : (1LL << bits) - 1;
    if(integer < lowest || integer > highest)
      fail("has the " + property + " " + quoted(token) + ", out of the range of its type");
    return double(integer);
  }
  [[noreturn]] void fail(const std::string& what) const
  {
    if(m_ascii) m_where.fail_at_line(m_lines.line(), m_what + " " + what);
    m_where.fail_at_byte(m_offset, m_what + " " + what);
  }
  // After the last element: nothing may follow.
  void check_end(const std::string& announced)
  {
    if(m_ascii ? m_lines.next(m_tokens) : m_binary.remaining() > 0) {
      if(m_ascii) m_where.fail_at_line(m_lines.line(), "the file goes on after the " + announced +
                                                         " its header announces: its header does not match its content");
      m_where.fail_at_byte(m_binary.offset(), "the file goes on for " + std::to_string(m_binary.remaining()) +
                                                " bytes after the " + announced + " its header announces: its "
                                                "header does not match its content");
    }
  }

private:
  Text_lines m_lines;
  Binary_cursor m_binary;
  bool m_ascii;
  const Error_location& m_where;
  std::vector<std::string_view> m_tokens;
  std::size_t m_next = 0, m_offset = 0;
  std::string m_what;
};

} // namespace internal

/// Reads the PLY file held in `bytes` into `soup`; `name` is used in the messages.
inline void read_ply_soup(const std::string& bytes, const std::string& name, Soup& soup)
{
  using namespace internal;
  const Error_location where(name);
  Text_lines lines(bytes, 0);
  std::vector<std::string_view> tokens;
  auto at = [&](const std::string& what) { where.fail_at_line(lines.line(), what); };
  if(!lines.next(tokens))
    where.fail("the file is empty");
  if(tokens.size() != 1 || tokens[0] != "ply")
    at("the file does not start with the line 'ply'");
  int format = -1;  // 0 ascii, 1 binary little endian, 2 binary big endian
  std::vector<Ply_element> elements;
  for(;;) {
    if(!lines.next(tokens))
      where.fail("the header ends without 'end_header'");
    const std::string_view keyword = tokens[0];
    if(keyword == "end_header") break;
    if(keyword == "comment" || keyword == "obj_info") continue;
    if(keyword == "format") {
      if(tokens.size() != 3 || tokens[2] != "1.0")
        at("expected 'format ascii 1.0', 'format binary_little_endian 1.0' or 'format binary_big_endian 1.0'");
      format = tokens[1] == "ascii" ? 0 : tokens[1] == "binary_little_endian" ? 1 : tokens[1] == "binary_big_endian" ? 2 : -1;
      if(format < 0) at("unknown format " + quoted(tokens[1]));
    } else if(keyword == "element") {
      long long count = 0;
      if(tokens.size() != 3 || !parse_integer(tokens[2], count) || count < 0)
        at("expected 'element NAME COUNT' with a whole number COUNT");
      for(const Ply_element& e : elements)
        if(e.name == tokens[1]) at("a second element " + quoted(tokens[1]));
      elements.push_back({std::string(tokens[1]), std::size_t(count), lines.line(), {}});
    } else if(keyword == "property") {
      if(elements.empty()) at("a property before the first element");
      Ply_property property;
      const bool list = tokens.size() == 5 && tokens[1] == "list";
      if(!(list || tokens.size() == 3))
        at("expected 'property TYPE NAME' or 'property list COUNT_TYPE TYPE NAME'");
      property.list = list;
      if(!ply_type_of(tokens[list ? 3 : 1], property.type)) at("unknown property type " + quoted(tokens[list ? 3 : 1]));
      if(list && (!ply_type_of(tokens[2], property.count_type) || !is_integer_type(property.count_type)))
        at("the count of a list must have an integer type, not " + quoted(tokens[2]));
      property.name = std::string(tokens.back());
      elements.back().properties.push_back(property);
    } else {
      at("unknown header line " + quoted(keyword));
    }
  }
  if(format < 0) where.fail("the header has no 'format' line");
  const std::size_t body = lines.offset();

  // Where the vertices and faces are.
  auto element_named = [&](const std::string& element_name) {
    return std::find_if(elements.begin(), elements.end(), [&](const Ply_element& e) { return e.name == element_name; });
  };
  const auto vertex_element = element_named("vertex"), face_element = element_named("face");
  if(vertex_element == elements.end()) where.fail("the header has no vertex element");
  if(face_element == elements.end()) where.fail("the header has no face element: the file has no faces");
  std::size_t xyz[3];
  for(int k = 0; k < 3; ++k) {
    xyz[k] = vertex_element->property_index(std::string(1, char('x' + k)));
    if(xyz[k] == vertex_element->properties.size() || vertex_element->properties[xyz[k]].list)
      where.fail_at_line(vertex_element->line, "the vertex element has no x/y/z vertex properties (its "
                                               "properties: " + vertex_element->property_names() + ")");
  }
  std::size_t corners_property = face_element->property_index("vertex_indices");
  if(corners_property == face_element->properties.size()) corners_property = face_element->property_index("vertex_index");
  if(corners_property == face_element->properties.size() || !face_element->properties[corners_property].list ||
     !is_integer_type(face_element->properties[corners_property].type))
    where.fail_at_line(face_element->line, "the face element has no integer list property vertex_indices or "
                                           "vertex_index (its properties: " + face_element->property_names() + ")");

  Ply_values values(bytes, body, lines.line(), format, where);
  std::string announced;
  for(const Ply_element& element : elements) {
    if(element.count > 0 && element.properties.empty())
      where.fail_at_line(element.line, "the element " + element.name + " has no properties");
    // The smallest size of an element bounds, in a binary file, how many the rest of the file can hold.
    std::size_t smallest = 0;
    for(const Ply_property& p : element.properties) smallest += ply_size(p.list ? p.count_type : p.type);
    if(!values.ascii() && double(element.count) * double(smallest) > double(values.remaining_bytes()))
      where.fail_at_line(element.line, "the header announces " + std::to_string(element.count) + " " +
                                         element.name + " elements of at least " + std::to_string(smallest) +
                                         " bytes, but only " + std::to_string(values.remaining_bytes()) +
                                         " bytes of the file are left for them: the file is truncated or its "
                                         "header is wrong");
    const bool is_vertex = &element == &*vertex_element, is_face = &element == &*face_element;
    for(std::size_t i = 0; i < element.count; ++i) {
      values.start(element.name + " " + std::to_string(i));
      double c[3] = {0, 0, 0};
      std::vector<std::size_t> polygon;
      for(std::size_t p = 0; p < element.properties.size(); ++p) {
        const Ply_property& property = element.properties[p];
        if(!property.list) {
          const double value = values.number(property.type, property.name);
          for(int k = 0; k < 3; ++k)
            if(is_vertex && p == xyz[k]) c[k] = value;
          continue;
        }
        const double count = values.number(property.count_type, "number of " + property.name);
        if(count < 0) values.fail("has a list " + property.name + " of negative length");
        if(!values.ascii() && count * ply_size(property.type) > double(values.remaining_bytes()))
          values.fail("has a list " + property.name + " of " + std::to_string(std::size_t(count)) +
                      " entries, more than the rest of the file holds");
        for(std::size_t k = 0; k < std::size_t(count); ++k) {
          const double value = values.number(property.type, property.name);
          if(is_face && p == corners_property) {
            if(value < 0 || value >= double(vertex_element->count))
              values.fail("refers to vertex " + std::to_string(static_cast<long long>(value)) + ", but the "
                          "vertex element has " + std::to_string(vertex_element->count) + " (numbered from 0)");
            polygon.push_back(std::size_t(value));
          }
        }
      }
      values.finish();
      if(is_vertex) soup.points.emplace_back(c[0], c[1], c[2]);
      if(is_face) soup.polygons.push_back(std::move(polygon));
    }
    announced += (announced.empty() ? "" : ", ") + std::to_string(element.count) + " " + element.name + " elements";
  }
  values.check_end(announced);
}

} // namespace isometric_morph_io

#endif

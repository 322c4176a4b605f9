// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What the mesh readers share: the polygon soup they fill, the names its elements have in the file, and the
// scanning of text lines and binary values over a file held in memory. Every reader reads the whole file into
// one string first: its size bounds what the counts of a header may claim, and messages can give lines and
// byte offsets.

#ifndef ISOMETRIC_MORPHING_SRC_MESH_READERS_READER_SUPPORT_H
#define ISOMETRIC_MORPHING_SRC_MESH_READERS_READER_SUPPORT_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace isometric_morph_io {

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_3 Point;

/// A polygon soup as a file lists it, with what the messages need to name its elements as the file does.
struct Soup
{
  std::vector<Point> points;
  std::vector<std::vector<std::size_t> > polygons;
  std::size_t first_index = 0;         // how the file numbers vertices and faces: from 0 (OFF, PLY) or 1 (OBJ)
  std::vector<std::size_t> face_lines;  // the line of each face in a text file, when the file has no face numbers
  bool vertices_by_position = false;    // STL has no vertex numbers: vertices are named by their coordinates
};

/// The names of the elements of a soup in its file's terms, for CGAL::Isometric_morphing::check_polygon_soup().
struct Soup_names
{
  const Soup& soup;
  std::string vertex(std::size_t i) const
  {
    if(soup.vertices_by_position && i < soup.points.size()) {
      std::ostringstream at;
      at.precision(17);
      at << "at (" << soup.points[i].x() << ", " << soup.points[i].y() << ", " << soup.points[i].z() << ")";
      return at.str();
    }
    return std::to_string(i + soup.first_index);
  }
  std::string face(std::size_t f) const
  {
    std::string name = std::to_string(f + soup.first_index);
    if(f < soup.face_lines.size()) name += " (line " + std::to_string(soup.face_lines[f]) + ")";
    return name;
  }
};

namespace internal {

// Builds messages: "'file' line 12: what" or "'file' byte 80 (facet 0): what".
class Error_location
{
public:
  explicit Error_location(const std::string& file_name) : m_name(file_name) {}
  const std::string& name() const { return m_name; }
  [[noreturn]] void fail(const std::string& what) const { throw std::runtime_error("'" + m_name + "': " + what); }
  [[noreturn]] void fail_at_line(std::size_t line, const std::string& what) const
  {
    throw std::runtime_error("'" + m_name + "' line " + std::to_string(line) + ": " + what);
  }
  [[noreturn]] void fail_at_byte(std::size_t offset, const std::string& what) const
  {
    throw Byte_error("'" + m_name + "' byte " + std::to_string(offset) + ": " + what, offset);
  }
  // A refusal at a byte offset, which says how far a reader got (readers that try several layouts keep the
  // one that went furthest).
  struct Byte_error : std::runtime_error
  {
    Byte_error(const std::string& message, std::size_t at) : std::runtime_error(message), offset(at) {}
    std::size_t offset;
  };

private:
  std::string m_name;
};

inline std::string quoted(std::string_view token)
{
  std::string text(token.substr(0, 40));
  for(char& c : text)
    if(static_cast<unsigned char>(c) < 32 || static_cast<unsigned char>(c) > 126) c = '?';
  return "'" + text + (token.size() > 40 ? "...'" : "'");
}

// A number of the file: all of `token`, as strtod reads it (the file is null-terminated, and tokens end at
// white space, a comment or the end, where strtod stops too).
inline bool parse_number(std::string_view token, double& value)
{
  if(token.empty()) return false;
  char* end = nullptr;
  value = std::strtod(token.data(), &end);
  return end == token.data() + token.size();
}

// An integer of the file: all of `token`, optionally signed.
inline bool parse_integer(std::string_view token, long long& value)
{
  const char* first = token.data();
  if(!token.empty() && token[0] == '+') ++first;
  const auto result = std::from_chars(first, token.data() + token.size(), value);
  return result.ec == std::errc() && result.ptr == token.data() + token.size() && first != result.ptr;
}

inline bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

// The lines of a text, split into tokens at white space (spaces, tabs, a carriage return), without what
// follows `comment` (if not 0); blank lines are skipped.
class Text_lines
{
public:
  // Reads from byte `start`, which is on line `lines_before` + 1.
  Text_lines(std::string_view text, char comment, std::size_t start = 0, std::size_t lines_before = 0)
    : m_text(text), m_at(start), m_line(lines_before), m_comment(comment)
  {}

  // The next line that has a token; false at the end.
  bool next(std::vector<std::string_view>& tokens)
  {
    while(m_at < m_text.size()) {
      const std::size_t end = std::min(m_text.find('\n', m_at), m_text.size());
      std::string_view line = m_text.substr(m_at, end - m_at);
      m_at = end + 1;
      ++m_line;
      if(m_comment != 0) line = line.substr(0, line.find(m_comment));
      tokens.clear();
      for(std::size_t i = 0; i < line.size();) {
        while(i < line.size() && is_space(line[i])) ++i;
        std::size_t j = i;
        while(j < line.size() && !is_space(line[j])) ++j;
        if(j > i) tokens.push_back(line.substr(i, j - i));
        i = j;
      }
      if(!tokens.empty()) return true;
    }
    m_at = m_text.size();
    return false;
  }
  std::size_t line() const { return m_line; }
  std::size_t offset() const { return std::min(m_at, m_text.size()); }  // where the next line starts

private:
  std::string_view m_text;
  std::size_t m_at, m_line;
  char m_comment;
};

// Values of fixed size read from the bytes of a binary file, in either byte order.
class Binary_cursor
{
public:
  Binary_cursor(std::string_view bytes, std::size_t start, bool big_endian, const Error_location& where)
    : m_bytes(bytes), m_at(start), m_big_endian(big_endian), m_where(where)
  {}
  std::size_t offset() const { return m_at; }
  std::size_t remaining() const { return m_bytes.size() - m_at; }

  // Reads a value of `size` bytes into `out` (in native order); `what` names it in the message if it is missing.
  void read_bytes(void* out, std::size_t size, const std::string& what)
  {
    if(remaining() < size)
      m_where.fail_at_byte(m_at, "the file ends in " + what + " (" + std::to_string(remaining()) + " of its " +
                                   std::to_string(size) + " bytes are there)");
    unsigned char* target = static_cast<unsigned char*>(out);
    std::memcpy(target, m_bytes.data() + m_at, size);
    const std::uint16_t one = 1;
    const bool native_big_endian = *reinterpret_cast<const unsigned char*>(&one) == 0;
    if(native_big_endian != m_big_endian)
      for(std::size_t i = 0; i < size / 2; ++i) std::swap(target[i], target[size - 1 - i]);
    m_at += size;
  }
  template <class T>
  T read(const std::string& what)
  {
    T value;
    read_bytes(&value, sizeof value, what);
    return value;
  }

private:
  std::string_view m_bytes;
  std::size_t m_at;
  bool m_big_endian;
  const Error_location& m_where;
};

// "3 vertices", "1 face".
inline std::string count_of(std::size_t n, const std::string& noun)
{
  return std::to_string(n) + " " + (n == 1 ? noun : noun == "vertex" ? "vertices" : noun + "s");
}

} // namespace internal
} // namespace isometric_morph_io

#endif

// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Writing one frame of the tool as a mesh file (OFF, OBJ or PLY) with CGAL's writers, never leaving a partial file.

#ifndef ISOMETRIC_MORPHING_SRC_FRAME_FILES_H
#define ISOMETRIC_MORPHING_SRC_FRAME_FILES_H

#include "pose_pair_io.h"

#include <CGAL/boost/graph/IO/OBJ.h>
#include <CGAL/boost/graph/IO/OFF.h>
#include <CGAL/boost/graph/IO/PLY.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <stdexcept>
#include <string>

namespace isometric_morph_io {

// Writes `path` through `write` into a temporary file of the same folder, renamed to `path` once complete and
// flushed, so that a reader (or an interrupted run) never sees a partial file. Throws std::runtime_error.
inline void write_atomically(const std::filesystem::path& path, bool binary,
                             const std::function<bool(std::ostream&)>& write)
{
  namespace fs = std::filesystem;
  const fs::path temporary = path.parent_path() / ("." + path.filename().string() + ".partial");
  bool written = false;
  {
    std::ofstream out(temporary, binary ? std::ios::out | std::ios::binary : std::ios::out);
    written = out && write(out) && out.flush();
  }
  std::error_code error;
  if(written) fs::rename(temporary, path, error);
  if(!written || error) {
    fs::remove(temporary, error);
    throw std::runtime_error("cannot write '" + path.string() + "'");
  }
}

// Whether `format` is written as one mesh file per frame, with `format` as the file extension.
inline bool is_frame_file_format(const std::string& format)
{
  return format == "off" || format == "obj" || format == "ply";
}

// Writes `mesh` (holding the frame's points and nothing but its connectivity, since CGAL's Surface_mesh PLY
// writer also writes every scalar property map) as `format` (off, obj or ply). Text is written with 17
// significant digits, which read back to the same doubles; binary PLY stores the doubles themselves.
inline void write_frame_file(const std::filesystem::path& path, const Mesh& mesh, const std::string& format,
                             bool ascii_ply)
{
  const bool binary = format == "ply" && !ascii_ply;
  write_atomically(path, binary, [&](std::ostream& out) {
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

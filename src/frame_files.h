// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Writing one frame of the tool as a mesh file (OFF, OBJ or PLY) with CGAL's writers, through the run's
// transactional writer (never a partial file).

#ifndef ISOMETRIC_MORPHING_SRC_FRAME_FILES_H
#define ISOMETRIC_MORPHING_SRC_FRAME_FILES_H

#include "output_transaction.h"
#include "pose_pair_io.h"

#include <CGAL/boost/graph/IO/OBJ.h>
#include <CGAL/boost/graph/IO/OFF.h>
#include <CGAL/boost/graph/IO/PLY.h>

#include <filesystem>
#include <string>

namespace isometric_morph_io {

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

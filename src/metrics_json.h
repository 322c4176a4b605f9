// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The metrics file of isometric-morph (--metrics): timings and the quality of every frame, as JSON written with
// nlohmann-json, so that it is valid JSON whatever the numbers.

#ifndef ISOMETRIC_MORPHING_SRC_METRICS_JSON_H
#define ISOMETRIC_MORPHING_SRC_METRICS_JSON_H

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace isometric_morph_tool {

// The measures of one frame.
struct Frame_report
{
  double t = 0;
  double seconds = 0;
  double rms_error = 0, max_error = 0;  // relative edge-length errors
  double off_tree_share = 0;      // share of the squared relative length error on edges off the tree; NaN: none
  double dihedral_deviation = 0;  // mean, in degrees
  bool self_intersects = false;   // with --check-intersections only
};

// A frame that cannot be written (a coordinate or a measure that is not finite): the tool names the input
// files in its message, since the cause lies in them.
struct Frame_error : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

// Throws Frame_error naming frame `k` if a measure of `report` that is written is not finite (NaN for
// the off-tree share means "no tree" and is written as null).
void check_finite(const Frame_report& report, std::size_t k);

// The sizes of the pair: its faces as the files list them, how many of them had more than 3 corners, and the
// triangles of the triangulation the morph and every measure work on (its edges include the diagonals).
struct Mesh_counts
{
  std::size_t vertices = 0, faces = 0, triangulated_faces = 0, triangles = 0;
};

// The frames' records of the metrics file, as one compact JSON array.
std::string frame_records_json(const std::vector<Frame_report>& frames, bool with_intersections);

// The text of the metrics file; `key_times` are the times of the poses (0 and 1 for two), "keys" their number.
std::string metrics_json(const std::string& method, const Mesh_counts& counts, const std::vector<double>& key_times,
                         double setup_seconds,
                         const std::vector<Frame_report>& frames, bool with_intersections);

} // namespace isometric_morph_tool

#endif

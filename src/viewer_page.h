// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The viewer page of isometric-morph (--viewer DIR): a folder that shows the morph in a browser from the file
// system, with no network at all. index.html loads three.js, OrbitControls, morph-data.js and viewer.js as
// classic scripts (file:// pages may not fetch their neighbours nor load modules in Chromium), and morph-data.js
// holds every morph of the page: its glTF asset and the per-vertex errors of its frames, in base64, and the
// metrics of its frames. The asset is also written as morph.glb.

#ifndef ISOMETRIC_MORPHING_SRC_VIEWER_PAGE_H
#define ISOMETRIC_MORPHING_SRC_VIEWER_PAGE_H

#include "gltf_animation_writer.h"
#include "metrics_json.h"
#include "output_transaction.h"
#include "pose_pair_io.h"

#include <filesystem>
#include <string>
#include <vector>

namespace isometric_morph_tool {

// One morph of the page.
struct Viewer_morph
{
  std::string method;
  isometric_morph_io::Gltf_animation animation;  // its frames
  std::vector<float> errors;                     // frames x vertices (vertex_errors() of each frame)
  std::vector<Frame_report> reports;             // the metrics of its frames
};

// The page: one morph, or two shown side by side (--compare), with the same frames' times.
struct Viewer_page
{
  std::string title;
  std::string up;  // the model's up axis for the first view: "y", "-z", ...
  bool with_intersections = false;
  std::vector<Viewer_morph> morphs;
};

// The files --viewer writes into its folder.
std::vector<std::string> viewer_file_names();

// The error of every vertex of `mesh` at a frame whose edges (in the order of edges(mesh)) have the relative
// length errors `edge_errors`: the mean of its edges' absolute errors. Written to row[0 .. vertices).
void vertex_errors(const isometric_morph_io::Mesh& mesh, const std::vector<double>& edge_errors, float* row);

// The top of the page's colour map: the 99th percentile of all the morphs' vertex errors (a few outliers do not
// flatten the rest), 0 when it is below 1e-9 (rounding: an exact morph is drawn in one colour).
double error_scale(const Viewer_page& page);

// Writes the page's files into `folder` through `output` (every name of viewer_file_names() in its plan).
void write_viewer(const Viewer_page& page, const std::filesystem::path& folder, Output_transaction& output);

} // namespace isometric_morph_tool

#endif
